//! The ground and test side of the HERA IPU: image I/O, scene generation, campaigns, the client library.
pub mod cli;
pub mod client;
pub mod imageio;
pub mod replay;

//! The ground and test side of the HERA IPU: image I/O, scene generation, campaigns, ground replay,
//! the client library.
pub mod campaign;
pub mod cli;
pub mod client;
pub mod hil;
pub mod imageio;
pub mod interop;
pub mod replay;
pub mod scene;

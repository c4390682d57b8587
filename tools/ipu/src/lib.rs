//! The HERA IPU operator tools behind the `ipu` CLI: offline processing of image files, ground
//! replay through a running IPU, Monte Carlo campaigns with the paper's tables and figures, the
//! mock GNC-ASW closed loop, and the ground segment's mission database for Yamcs ([`xtce`]). The
//! scene generator is the `ipu-scene` crate, the client library the `ipu-client` crate.
pub mod campaign;
pub mod cli;
pub mod figures;
pub mod hil;
pub mod imageio;
pub mod replay;
pub mod stats;
pub mod xtce;

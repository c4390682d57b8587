//! Subcommands of the `ipu` binary: each has its clap arguments and its `run` function here.

pub mod campaign;
pub mod common;
pub mod demo;
pub mod hil;
pub mod process;
pub mod replay;
pub mod scene;
pub mod xtce;

//! The `ipu` subcommands as library modules: each has its clap `Args` and a `run`.
pub mod replay;

//! `ipu xtce`: writes the IPU's mission database for Yamcs (XTCE 1.2), generated from the `pus`
//! crate's definitions (see [`crate::xtce`]).

use std::path::PathBuf;

use anyhow::Context;

use super::common::Completion;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output file (`ground/yamcs/mdb/ipu.xml` is what Yamcs loads); `-` or absent: standard output.
    #[arg(short, long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: &Args) -> anyhow::Result<Completion> {
    let xml = crate::xtce::mission_database();
    match &args.out {
        Some(path) if path.as_os_str() != "-" => {
            std::fs::write(path, xml).with_context(|| format!("cannot write {}", path.display()))?
        }
        _ => print!("{xml}"),
    }
    Ok(Completion::Done)
}

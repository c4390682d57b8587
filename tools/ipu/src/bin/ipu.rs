//! `ipu`: the ground and test CLI of the HERA IPU emulator (see `ipu --help`).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::{CommandFactory, Parser, Subcommand};
use ipu_tools::cli;
use ipu_tools::cli::common::Completion;

#[derive(Debug, Parser)]
#[command(
    name = "ipu",
    version,
    about = "HERA IPU emulator: ground and test tools"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The main job on built-in defaults: an IPU in this process, fly-by frames through it, results.
    Demo(cli::demo::Args),
    /// Run an image-processing algorithm offline on image files.
    Process(cli::process::ProcessArgs),
    /// Render synthetic Didymos scenes with ground truth.
    Scene(cli::scene::Args),
    /// Evaluate an algorithm over a scenario: the paper's tables, plots and a CSV.
    Campaign(cli::campaign::Args),
    /// Replay downlinked images through a running IPU and collect its reports.
    Replay(cli::replay::Args),
    /// Mock GNC-ASW closed loop: render, measure through the IPU, steer the camera.
    Hil(cli::hil::Args),
    /// Write the mission database for Yamcs (XTCE 1.2), generated from the ICD in code.
    Xtce(cli::xtce::Args),
    /// Print the shell completion script for `ipu` (`ipu completions bash > /etc/bash_completion.d/ipu`).
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Write the man pages of `ipu` and of each subcommand (`ipu.1`, `ipu-process.1`, ...).
    Man {
        /// Output folder (created if missing).
        #[arg(short, long, default_value = "man")]
        out: PathBuf,
    },
}

/// The shell completion script on stdout.
fn completions(shell: clap_complete::Shell) -> anyhow::Result<Completion> {
    clap_complete::generate(shell, &mut Cli::command(), "ipu", &mut std::io::stdout());
    Ok(Completion::Done)
}

/// The man pages, one per command, into `out`.
fn man_pages(out: &std::path::Path) -> anyhow::Result<Completion> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    clap_mangen::generate_to(Cli::command(), out)
        .with_context(|| format!("cannot write the man pages into {}", out.display()))?;
    Ok(Completion::Done)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (name, result) = match cli.command {
        Command::Demo(args) => ("demo", cli::demo::run(args)),
        Command::Process(args) => ("process", cli::process::run(&args)),
        Command::Scene(args) => ("scene", cli::scene::run(args)),
        Command::Campaign(args) => ("campaign", cli::campaign::run(args)),
        Command::Replay(args) => ("replay", cli::replay::run(args)),
        Command::Hil(args) => ("hil", cli::hil::run(args)),
        Command::Xtce(args) => ("xtce", cli::xtce::run(&args)),
        Command::Completions { shell } => ("completions", completions(shell)),
        Command::Man { out } => ("man", man_pages(&out)),
    };
    cli::common::exit_code(name, result)
}

//! `ipu campaign`: runs an algorithm over a scenario (generated on the fly, or a folder written by
//! `ipu scene`) and writes the paper's tables (`tables.md`, `metrics.json`), the per-frame CSV and
//! the figures. `--shard K/N` runs one slice; `ipu campaign merge` joins the slices.

use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::{Subcommand, ValueEnum};

use super::common::Completion;
use super::scene::{SceneArgs, progress_bar};
use crate::campaign::estimators::{IpswEstimator, ThresholdCentroid, clamb_calibration};
use crate::campaign::{
    CentreReference, Estimator, FrameSource, Shard, klt, records, run as run_campaign,
    write_outputs,
};
use ipu_scene::SceneGenerator;

/// The estimators a campaign can evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CampaignAlgorithm {
    /// CLAMB, the improved chain (radius scan, then a fit of the sun-facing limb).
    Clamb,
    /// The improved chain told Didymos' spin pole in the camera frame (from the truth: what the
    /// GNC knows from its attitude and the ephemeris), as `ipu process --pole` is.
    ClambPole,
    /// CLAMB as the paper describes it (section 4).
    ClambPaper,
    /// The IP-SW's centre of brightness with masking, on Didymos (TM 220,2): no range, the
    /// radius of its Lambert fit.
    Cob,
    /// Thresholded centre of brightness with the Lambert phase correction (a baseline).
    ThresholdCentroid,
    /// The IP-SW's KLT tracker over every consecutive frame pair (frame k against k + 1),
    /// scored against the generator's true image motion: tracked fraction, error median and 95th
    /// percentile, outliers (`tools/docs/campaign.md`). Use it on `--scenario close-approach`.
    Klt,
}

#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub run: RunArgs,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Joins the outputs of `--shard` runs into one campaign.
    Merge {
        /// Output folder of the merged campaign.
        #[arg(long, short)]
        out: PathBuf,
        /// The shard output folders.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Algorithm name for the tables.
        #[arg(long, default_value = "merged")]
        name: String,
        /// No tables on the terminal.
        #[arg(short, long)]
        quiet: bool,
    },
}

#[derive(Debug, clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Read frames from a folder written by `ipu scene` instead of generating them.
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// The algorithm under evaluation.
    #[arg(long, value_enum, default_value = "clamb")]
    pub algorithm: CampaignAlgorithm,
    /// Run only frames with index % N == K.
    #[arg(long, default_value = "0/1")]
    pub shard: String,
    /// Compare with the undistorted (default) or the distorted truth centre.
    #[arg(long, value_enum, default_value = "undistorted")]
    pub centre_truth: CentreReference,
    /// Output folder.
    #[arg(long, short, default_value = "campaign")]
    pub out: PathBuf,
    /// No progress bar and no tables on the terminal (the outputs are written all the same).
    #[arg(short, long)]
    pub quiet: bool,
}

pub fn run(args: Args) -> anyhow::Result<Completion> {
    match args.command {
        Some(Command::Merge {
            out,
            shards,
            name,
            quiet,
        }) => {
            let records = records::merge(&shards)?;
            // The Figure 11 overlay belongs to the shard holding the earliest frame.
            let first_dir = shards.iter().find(|d| {
                std::fs::read_to_string(d.join("frames.csv"))
                    .ok()
                    .and_then(|t| records::from_csv(&t, "").ok())
                    .and_then(|r| r.first().map(|r| r.index))
                    == records.first().map(|r| r.index)
            });
            let metrics = write_outputs(&out, &name, &records, None)?;
            if let Some(dir) = first_dir {
                let overlay = dir.join("fig11_first_frame.png");
                if overlay.exists() {
                    std::fs::copy(&overlay, out.join("fig11_first_frame.png"))?;
                }
            }
            if !quiet {
                print!("{}", metrics.tables());
            }
            Ok(Completion::Done)
        }
        None => run_one(args.run),
    }
}

fn run_one(args: RunArgs) -> anyhow::Result<Completion> {
    let shard: Shard = args.shard.parse()?;
    if args.algorithm == CampaignAlgorithm::Klt {
        return run_klt(&args, shard);
    }
    let (source, focal_px, calibration) = match &args.input {
        Some(dir) => {
            let source = FrameSource::folder(dir)?;
            let focal = match &source {
                FrameSource::Folder { truths, .. } => truths.first().map(|t| t.focal_px),
                FrameSource::Generated(_) => None,
            }
            .context("the input folder has no frames")?;
            (source, focal, folder_calibration(dir)?)
        }
        None => {
            let generator = SceneGenerator::new(args.scene.config()?)?;
            let focal = generator.config().camera.focal_px;
            let calibration = clamb_calibration(generator.calibration());
            (
                FrameSource::Generated(Box::new(generator)),
                focal,
                calibration,
            )
        }
    };
    let clamb = |mode, with_pole| {
        Box::new(IpswEstimator::clamb(
            mode,
            focal_px,
            calibration.clone(),
            with_pole,
        ))
    };
    let mut estimator: Box<dyn Estimator> = match args.algorithm {
        CampaignAlgorithm::Clamb => clamb(clamb_core::ClambMode::Improved, false),
        CampaignAlgorithm::ClambPole => clamb(clamb_core::ClambMode::Improved, true),
        CampaignAlgorithm::ClambPaper => clamb(clamb_core::ClambMode::Paper, false),
        CampaignAlgorithm::Cob => Box::new(IpswEstimator::cob(
            clamb_core::cob::CobConfig::default(),
            focal_px,
        )),
        CampaignAlgorithm::ThresholdCentroid => Box::new(ThresholdCentroid {
            threshold: 30,
            focal_px,
            mean_radius_m: 382.5,
        }),
        CampaignAlgorithm::Klt => bail!("KLT gives no centre: its campaign runs over frame pairs"),
    };
    let total = (0..source.len()).filter(|&k| shard.contains(k)).count();
    let bar = progress_bar(total, estimator.name(), args.quiet);
    let (records, first) = run_campaign(
        &source,
        estimator.as_mut(),
        shard,
        args.centre_truth,
        |_| bar.inc(1),
    )?;
    bar.finish();
    let name = estimator.name().to_string();
    let metrics = write_outputs(&args.out, &name, &records, first.as_ref())?;
    if !args.quiet {
        print!("{}", metrics.tables());
        eprintln!("outputs in {}", args.out.display());
    }
    Ok(Completion::Done)
}

/// A KLT campaign: the frames generated or read from `--input`, whose `scene.toml` then rebuilds
/// the scene for the truth motion (its meshes and body attitudes).
fn run_klt(args: &RunArgs, shard: Shard) -> anyhow::Result<Completion> {
    let folder_scene = match &args.input {
        Some(dir) => {
            let toml_path = dir.join("scene.toml");
            let text = std::fs::read_to_string(&toml_path).with_context(|| {
                format!(
                    "reading {} (a KLT campaign's truth motion needs the scene that made the \
                     frames)",
                    toml_path.display()
                )
            })?;
            let config = toml::from_str(&text)
                .with_context(|| format!("parsing {}", toml_path.display()))?;
            Some(SceneGenerator::new(config)?)
        }
        None => None,
    };
    let source = match &args.input {
        Some(dir) => FrameSource::folder(dir)?,
        None => FrameSource::Generated(Box::new(SceneGenerator::new(args.scene.config()?)?)),
    };
    let scene = folder_scene
        .as_ref()
        .or(source.generator())
        .context("no scene to take the truth motion from")?;
    let total = (0..source.len().saturating_sub(1))
        .filter(|&k| shard.contains(k))
        .count();
    let bar = progress_bar(total, "klt", args.quiet);
    let settings = clamb_core::IpswSettings::default();
    let (pairs, features) = klt::run(&source, scene, &settings, shard, |_| bar.inc(1))?;
    bar.finish();
    let metrics = klt::write_outputs(&args.out, "klt", &pairs, &features)?;
    if !args.quiet {
        print!("{}", metrics.tables());
        eprintln!("outputs in {}", args.out.display());
    }
    Ok(Completion::Done)
}

/// The calibration files `ipu scene` writes beside its images (`calibration.json` with the size,
/// `bias.f32`, `gain.f32`, `bad_pixels.csv`); identity when there are none.
fn folder_calibration(dir: &std::path::Path) -> anyhow::Result<clamb_core::Calibration> {
    let header = dir.join("calibration.json");
    if !header.exists() {
        return Ok(clamb_core::Calibration::identity());
    }
    let text = std::fs::read_to_string(&header).with_context(|| header.display().to_string())?;
    let json: serde_json::Value = serde_json::from_str(&text)?;
    let side = |key: &str| {
        json[key]
            .as_u64()
            .map(|v| v as usize)
            .with_context(|| format!("{}: no {key}", header.display()))
    };
    let existing = |name: &str| Some(dir.join(name)).filter(|p| p.exists());
    Ok(ipu_service::calibration::load_calibration_files(
        existing("bias.f32").as_deref(),
        existing("gain.f32").as_deref(),
        existing("bad_pixels.csv").as_deref(),
        side("width")?,
        side("height")?,
    )?)
}

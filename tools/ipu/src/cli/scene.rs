//! `ipu scene`: writes a synthetic Didymos scenario to a folder: one image per frame, `truth.jsonl`
//! (one [`FrameTruth`] per line), the detector calibration (`bias.f32`, `gain.f32`,
//! `calibration.json`, `bad_pixels.csv`), the effective configuration (`scene.toml`) and, with
//! `--motion`, the true image motion from each frame to the next (`motion/flow_NNNNN.flo`,
//! [`ipu_scene::motion::FlowMap`]).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::ValueEnum;

use super::common::Completion;

use crate::imageio::{write_pgm, write_png};
use ipu_scene::motion::FlowMap;
use ipu_scene::photometry::Reflectance;
use ipu_scene::scenario::{
    CloseApproachConfig, FlybyConfig, HoverConfig, MonteCarloConfig, MutualEventsConfig, Trajectory,
};
use ipu_scene::{FrameTruth, SceneConfig, SceneGenerator, ShapeSource};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Scenario {
    /// The paper's close fly-by: 20 -> 8.5 km, phase 90 -> 70 deg, 100 frames.
    Flyby,
    /// 30 km hover at 45 deg phase, 60 frames 10 min apart.
    Hover,
    /// Close approach for feature tracking: Didymos fills the field of view, the range going
    /// 7 -> 3.5 -> 7 km in steps of 1.5 % a frame, 2 s apart, 200 frames.
    CloseApproach,
    /// Dimorphos over three orbits from 22 km near the orbit plane, 50 deg phase, 600 frames:
    /// beside Didymos' limb, in front of it, behind it, its shadow on it; 15 % of the frames with
    /// Didymos cut by the image border.
    MutualEvents,
    /// Random geometry, illumination and camera errors per frame.
    MonteCarlo,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ImageFormat {
    Png,
    Pgm,
}

/// How a scene is chosen on the command line (shared with `ipu campaign`).
#[derive(Debug, Clone, clap::Args)]
pub struct SceneArgs {
    /// Built-in scenario (ignored when --config gives a trajectory).
    #[arg(long, value_enum, default_value = "flyby")]
    pub scenario: Scenario,
    /// A TOML scene configuration (the format `scene.toml` is written in); overrides --scenario.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Number of frames (overrides the scenario's).
    #[arg(long)]
    pub frames: Option<usize>,
    /// Seed of the trajectory draws and the noise.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Surface reflectance law.
    #[arg(long, value_enum)]
    pub reflectance: Option<Reflectance>,
    /// Sub-samples per pixel side (1 to 4).
    #[arg(long)]
    pub supersampling: Option<usize>,
    /// Smooth ellipsoids of the bodies' extents and sizes instead of the rough procedural
    /// shapes (ridge, craters, boulders): what the other body does to an algorithm, apart from
    /// what the shape does.
    #[arg(long)]
    pub smooth_bodies: bool,
}

impl SceneArgs {
    /// The configuration these arguments describe.
    pub fn config(&self) -> anyhow::Result<SceneConfig> {
        let mut config = match &self.config {
            Some(path) => {
                let text = std::fs::read_to_string(path)
                    .with_context(|| format!("reading {}", path.display()))?;
                toml::from_str::<SceneConfig>(&text)
                    .with_context(|| format!("parsing {}", path.display()))?
            }
            None => SceneConfig {
                trajectory: match self.scenario {
                    Scenario::Flyby => Trajectory::Flyby(FlybyConfig::default()),
                    Scenario::Hover => Trajectory::Hover(HoverConfig::default()),
                    Scenario::CloseApproach => {
                        Trajectory::CloseApproach(CloseApproachConfig::default())
                    }
                    Scenario::MutualEvents => {
                        Trajectory::MutualEvents(MutualEventsConfig::default())
                    }
                    Scenario::MonteCarlo => Trajectory::MonteCarlo(MonteCarloConfig::default()),
                },
                ..SceneConfig::default()
            },
        };
        if let Some(n) = self.frames {
            *config.trajectory.frames_mut() = n;
        }
        if self.smooth_bodies {
            for body in [&mut config.didymos, &mut config.dimorphos] {
                match &mut body.shape {
                    ShapeSource::Procedural(shape) => *shape = shape.smoothed(),
                    ShapeSource::Obj { path, .. } => anyhow::bail!(
                        "--smooth-bodies needs procedural shapes, not the mesh {}",
                        path.display()
                    ),
                }
            }
        }
        if let Some(seed) = self.seed {
            config.seed = seed;
        }
        if let Some(law) = self.reflectance {
            config.render.reflectance = law;
        }
        if let Some(s) = self.supersampling {
            config.render.supersampling = s;
        }
        Ok(config)
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output folder.
    #[arg(long, short)]
    pub out: PathBuf,
    /// No progress bar and no summary line.
    #[arg(short, long)]
    pub quiet: bool,
    /// Image file format.
    #[arg(long, value_enum, default_value = "png")]
    pub format: ImageFormat,
    /// Print the effective configuration as TOML and exit.
    #[arg(long)]
    pub print_config: bool,
    /// Also write the true motion of every pixel from frame N to frame N + 1 as
    /// `motion/flow_NNNNN.flo` (Middlebury optical-flow format; 1e10 where the surface point is
    /// not seen, lit, in both frames).
    #[arg(long)]
    pub motion: bool,
}

/// A progress bar for `n` frames (hidden when `quiet`, or when stderr is not a terminal).
pub fn progress_bar(n: usize, what: &str, quiet: bool) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(n as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} (eta {eta})",
        )
        .expect("a valid template"),
    );
    bar.set_message(what.to_string());
    bar
}

pub fn run(args: Args) -> anyhow::Result<Completion> {
    let config = args.scene.config()?;
    let toml_text = toml::to_string(&config).context("writing the configuration as TOML")?;
    if args.print_config {
        print!("{toml_text}");
        return Ok(Completion::Done);
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let generator = SceneGenerator::new(config)?;
    std::fs::write(args.out.join("scene.toml"), &toml_text)?;
    generator.calibration().write(&args.out)?;
    write_frames(&generator, &args.out, args.format, args.quiet)?;
    if args.motion {
        write_motion(&generator, &args.out, args.quiet)?;
    }
    Ok(Completion::Done)
}

/// `motion/flow_NNNNN.flo`: the true motion of every pixel of frame N into frame N + 1.
fn write_motion(generator: &SceneGenerator, out: &Path, quiet: bool) -> anyhow::Result<()> {
    let dir = out.join("motion");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let pairs = generator.frame_count().saturating_sub(1);
    let bar = progress_bar(pairs, "motion", quiet);
    let mut first = generator.surface_view(0)?;
    for index in 0..pairs {
        let second = generator.surface_view(index + 1)?;
        let path = dir.join(format!("flow_{index:05}.flo"));
        std::fs::write(&path, FlowMap::between(&first, &second).to_flo())
            .with_context(|| format!("writing {}", path.display()))?;
        first = second;
        bar.inc(1);
    }
    bar.finish();
    if !quiet {
        eprintln!("{pairs} flow maps written to {}", dir.display());
    }
    Ok(())
}

fn write_frames(
    generator: &SceneGenerator,
    out: &Path,
    format: ImageFormat,
    quiet: bool,
) -> anyhow::Result<()> {
    let truth_path = out.join("truth.jsonl");
    let mut truth_file = std::io::BufWriter::new(
        std::fs::File::create(&truth_path)
            .with_context(|| format!("creating {}", truth_path.display()))?,
    );
    let n = generator.frame_count();
    let bar = progress_bar(n, "rendering", quiet);
    for index in 0..n {
        let frame = generator.render(index)?;
        let name = match format {
            ImageFormat::Png => format!("frame_{index:05}.png"),
            ImageFormat::Pgm => format!("frame_{index:05}.pgm"),
        };
        let path = out.join(&name);
        match format {
            ImageFormat::Png => write_png(&path, &frame.image)?,
            ImageFormat::Pgm => write_pgm(&path, &frame.image)?,
        }
        let truth = FrameTruth {
            image: name,
            ..frame.truth
        };
        serde_json::to_writer(&mut truth_file, &truth)?;
        truth_file.write_all(b"\n")?;
        bar.inc(1);
    }
    bar.finish();
    truth_file.flush()?;
    if !quiet {
        eprintln!("{n} frames written to {}", out.display());
    }
    Ok(())
}

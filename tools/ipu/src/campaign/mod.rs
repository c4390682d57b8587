//! Evaluation campaigns: run an image-processing algorithm over a scenario (generated on the fly or
//! read from a folder of images with `truth.jsonl`), and turn the runs into the paper's tables and
//! figures (section 6: Tables 1-3, Figures 8-12), a per-frame CSV and `metrics.json`.
//!
//! The campaign is generic over the algorithm ([`Estimator`]); it sees only the image, the sun
//! vector and the frame index, never the truth. `--shard K/N` runs frames with `index % N == K`,
//! and [`records::merge`] joins shard outputs, so a batch scheduler can spread a campaign.
//!
//! KLT, which gives no centre, has a campaign of its own over frame pairs ([`klt`]), scored
//! against the generator's true image motion.

pub mod estimators;
pub mod klt;
pub mod metrics;
pub mod plots;
pub mod records;

use std::path::{Path, PathBuf};
use std::time::Instant;

use clamb_core::{GrayImage, Vec3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::imageio::{ImageIoError, read_image};
use ipu_scene::situation::Situation;
use ipu_scene::{FrameTruth, SceneError, SceneGenerator};

pub use metrics::Metrics;

#[derive(Debug, Error)]
pub enum CampaignError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Image(#[from] ImageIoError),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}:{line}: {reason}")]
    Parse {
        path: String,
        line: usize,
        reason: String,
    },
    #[error("shard '{0}' is not K/N with 0 <= K < N")]
    Shard(String),
    #[error("plot {path}: {reason}")]
    Plot { path: String, reason: String },
    #[error("merge: {0}")]
    Merge(String),
    /// The algorithm could not run at all (not a per-frame failure).
    #[error("{0}")]
    Algorithm(String),
    /// The truth does not belong to the frames.
    #[error("truth: {0}")]
    TruthMismatch(String),
}

/// What an algorithm is given: no truth.
#[derive(Debug, Clone, Copy)]
pub struct FrameInput<'a> {
    pub index: usize,
    pub image: &'a GrayImage,
    /// Unit vector towards the Sun in the camera frame (what the GNC provides).
    pub sun_camera: Vec3,
    /// Didymos' spin pole in the camera frame (what the GNC knows from attitude and ephemeris).
    pub pole_camera: Vec3,
}

/// What an algorithm returns for one frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Estimated centre, px (undistorted if the algorithm corrects the distortion).
    pub centre_px: [f64; 2],
    /// Radius, px; `None` for an algorithm that estimates none (the tables then say n/a).
    pub radius_px: Option<f64>,
    /// The coarse, lit-area radius.
    pub coarse_radius_px: Option<f64>,
    /// Apparent range, m.
    pub range_m: Option<f64>,
    /// The ICD validity word (`pus::tm::Validity` bits) the IPU would send with this result.
    pub validity: u16,
    /// How good the result says it is (TM 220,1 revision 1.1); `None` when the algorithm
    /// computes no uncertainty.
    pub uncertainty: Option<Uncertainty>,
}

/// The quality fields of TM 220,1 revision 1.1, as the algorithm reports them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Uncertainty {
    /// 1-sigma uncertainty of the centre (x, y), px.
    pub centre_sigma_px: [f64; 2],
    /// 1-sigma uncertainty of the range, m.
    pub range_sigma_m: f64,
    /// RMS residual of the limb fit, px.
    pub limb_rms_px: f64,
    /// Fraction of the expected lit limb the fit used.
    pub limb_coverage: f64,
}

/// An image-processing algorithm under evaluation.
pub trait Estimator {
    fn name(&self) -> &str;
    /// Estimates one frame; an `Err` is counted as a failure with its message.
    fn estimate(&mut self, frame: &FrameInput) -> Result<Estimate, String>;
}

/// An [`Estimator`] from a closure.
pub struct FnEstimator<F> {
    pub name: String,
    pub f: F,
}

impl<F: FnMut(&FrameInput) -> Result<Estimate, String>> Estimator for FnEstimator<F> {
    fn name(&self) -> &str {
        &self.name
    }
    fn estimate(&mut self, frame: &FrameInput) -> Result<Estimate, String> {
        (self.f)(frame)
    }
}

/// Which truth centre the estimates are compared with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum CentreReference {
    /// The undistorted pinhole projection (DESIGN.md's truth; for algorithms that correct the
    /// distortion).
    Undistorted,
    /// Where the centre appears on the raw image.
    Distorted,
}

/// One frame's truth and result (one CSV row).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameRecord {
    pub index: usize,
    pub true_centre_px: [f64; 2],
    pub true_radius_px: f64,
    pub true_range_m: f64,
    pub phase_deg: f64,
    pub sun_image_azimuth_deg: f64,
    pub focal_px: f64,
    pub dimorphos_in_view: bool,
    /// Didymos' situation beside Dimorphos, and the fraction of its lit limb that is clear
    /// (`None` for truth files written before the labels existed).
    pub situation: Option<Situation>,
    pub lit_limb_clear: Option<f64>,
    pub estimate: Option<Estimate>,
    /// The failure message when `estimate` is `None`.
    pub error: String,
    pub elapsed_s: f64,
}

impl FrameRecord {
    pub fn new(
        truth: &FrameTruth,
        reference: CentreReference,
        result: Result<Estimate, String>,
        elapsed_s: f64,
    ) -> Self {
        let (estimate, error) = match result {
            Ok(e) => (Some(e), String::new()),
            Err(e) => (None, e),
        };
        Self {
            index: truth.index,
            true_centre_px: match reference {
                CentreReference::Undistorted => truth.didymos.centre_px,
                CentreReference::Distorted => truth.didymos.centre_distorted_px,
            },
            true_radius_px: truth.didymos.radius_px,
            true_range_m: truth.didymos.range_m,
            phase_deg: truth.didymos.phase_deg,
            sun_image_azimuth_deg: truth.sun_image_azimuth_deg,
            focal_px: truth.focal_px,
            dimorphos_in_view: truth.dimorphos.in_view,
            situation: truth.didymos.situation,
            lit_limb_clear: truth.didymos.lit_limb_clear,
            estimate,
            error,
            elapsed_s,
        }
    }
}

/// A slice `K/N` of a campaign: the frames with `index % N == K`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn contains(&self, frame: usize) -> bool {
        frame % self.count == self.index
    }
}

impl std::str::FromStr for Shard {
    type Err = CampaignError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = || CampaignError::Shard(s.to_string());
        let (k, n) = s.split_once('/').ok_or_else(err)?;
        let (index, count): (usize, usize) = (
            k.trim().parse().map_err(|_| err())?,
            n.trim().parse().map_err(|_| err())?,
        );
        if count == 0 || index >= count {
            return Err(err());
        }
        Ok(Self { index, count })
    }
}

/// Where the frames come from.
pub enum FrameSource {
    Generated(Box<SceneGenerator>),
    /// A folder written by `ipu scene`: `truth.jsonl` and the images it names.
    Folder {
        dir: PathBuf,
        truths: Vec<FrameTruth>,
    },
}

impl FrameSource {
    /// Opens a folder of images with `truth.jsonl`.
    pub fn folder(dir: &Path) -> Result<Self, CampaignError> {
        let path = dir.join("truth.jsonl");
        let text = std::fs::read_to_string(&path).map_err(|source| CampaignError::Io {
            path: path.display().to_string(),
            source,
        })?;
        let mut truths = Vec::new();
        for (n, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let truth: FrameTruth =
                serde_json::from_str(line).map_err(|e| CampaignError::Parse {
                    path: path.display().to_string(),
                    line: n + 1,
                    reason: e.to_string(),
                })?;
            truths.push(truth);
        }
        Ok(Self::Folder {
            dir: dir.to_path_buf(),
            truths,
        })
    }

    pub fn len(&self) -> usize {
        match self {
            FrameSource::Generated(g) => g.frame_count(),
            FrameSource::Folder { truths, .. } => truths.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The scene generator of generated frames.
    pub fn generator(&self) -> Option<&SceneGenerator> {
        match self {
            FrameSource::Generated(g) => Some(g),
            FrameSource::Folder { .. } => None,
        }
    }

    /// The `k`-th frame (image and truth).
    pub fn load(&self, k: usize) -> Result<(GrayImage, FrameTruth), CampaignError> {
        match self {
            FrameSource::Generated(g) => {
                let frame = g.render(k)?;
                Ok((frame.image, frame.truth))
            }
            FrameSource::Folder { dir, truths } => {
                let truth = truths.get(k).cloned().ok_or(SceneError::NoSuchFrame {
                    index: k,
                    count: truths.len(),
                })?;
                let image = read_image(&dir.join(&truth.image), None)?;
                Ok((image, truth))
            }
        }
    }
}

/// The first frame of a run, kept for the Figure 11 overlay.
pub struct FirstFrame {
    pub image: GrayImage,
    pub record: FrameRecord,
}

/// Runs `estimator` over the frames of `source` in `shard`, calling `progress` after each.
pub fn run(
    source: &FrameSource,
    estimator: &mut dyn Estimator,
    shard: Shard,
    reference: CentreReference,
    mut progress: impl FnMut(usize),
) -> Result<(Vec<FrameRecord>, Option<FirstFrame>), CampaignError> {
    let mut records = Vec::new();
    let mut first = None;
    for k in (0..source.len()).filter(|&k| shard.contains(k)) {
        let (image, truth) = source.load(k)?;
        let sun = Vec3::new(
            truth.sun_camera[0],
            truth.sun_camera[1],
            truth.sun_camera[2],
        );
        let input = FrameInput {
            index: truth.index,
            image: &image,
            sun_camera: sun,
            pole_camera: truth.didymos_pole_camera(),
        };
        let start = Instant::now();
        let result = estimator.estimate(&input);
        let elapsed = start.elapsed().as_secs_f64();
        let record = FrameRecord::new(&truth, reference, result, elapsed);
        if first.is_none() {
            first = Some(FirstFrame {
                image,
                record: record.clone(),
            });
        }
        records.push(record);
        progress(k);
    }
    Ok((records, first))
}

/// Writes `frames.csv`, `metrics.json`, `tables.md` and the figures into `dir`; returns the metrics.
pub fn write_outputs(
    dir: &Path,
    algorithm: &str,
    records: &[FrameRecord],
    first: Option<&FirstFrame>,
) -> Result<Metrics, CampaignError> {
    std::fs::create_dir_all(dir).map_err(|source| CampaignError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let io = |path: &Path| {
        let name = path.display().to_string();
        move |source| CampaignError::Io { path: name, source }
    };
    let csv = dir.join("frames.csv");
    std::fs::write(&csv, records::to_csv(records)).map_err(io(&csv))?;
    let metrics = Metrics::compute(algorithm, records);
    let json = dir.join("metrics.json");
    std::fs::write(
        &json,
        serde_json::to_string_pretty(&metrics).expect("metrics serialise"),
    )
    .map_err(io(&json))?;
    let tables = dir.join("tables.md");
    std::fs::write(&tables, metrics.tables()).map_err(io(&tables))?;
    plots::figures(dir, records)?;
    if let Some(first) = first {
        plots::overlay(&dir.join("fig11_first_frame.png"), first)?;
    }
    Ok(metrics)
}

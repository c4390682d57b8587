//! KLT campaigns (issue 15): the IP-SW's tracker over every consecutive frame pair of a scenario
//! (frame k the reference, frame k + 1 the current image), each selected feature judged against
//! the scene generator's true image motion ([`ipu_scene::motion::true_position`]: the surface
//! point seen at the feature's reference position, placed in the second frame).
//!
//! What is scored, over all pairs:
//!
//! - features **with truth**: selected features whose surface point is lit in both frames, in
//!   the second image and not occluded there (the others are counted by reason, sky included);
//! - **tracked fraction**: of the features with truth, those the tracker kept (status `tracked`);
//! - **error**: distance of each tracked feature's position from its true position, px: median,
//!   95th percentile (nearest rank), mean, maximum;
//! - **outliers**: forward tracks (kept, or dropped by the quality, forward-backward or consensus
//!   checks, which all see a measured position) more than [`OUTLIER_PX`] from the truth, and
//!   whether the tracker flagged them (dropped them, by status) or kept them (`unflagged`: the
//!   errors a user of the report would take). [`OUTLIER_PX`] is 1 px, over three times the
//!   goal's 95th percentile (0.3 px): no error of a working track is that large.
//!
//! The goals are issue 15's: at least 90 % of the features tracked, median error at most 0.1 px,
//! 95th percentile at most 0.3 px, outliers flagged.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use clamb_core::klt::TrackStatus;
use clamb_core::{
    Algorithm, CancelToken, GrayImage, Ipsw, IpswReport, IpswRequest, IpswSettings, Target,
};
use ipu_scene::SceneGenerator;
use ipu_scene::motion::{NoMotionTruth, SurfaceView, true_position};
use serde::{Deserialize, Serialize};

use super::estimators::clamb_calibration;
use super::metrics::TimeStats;
use super::{CampaignError, FrameSource, Shard, plots};
use crate::stats::percentile;

/// A measured track further than this from the truth (px) is an outlier.
pub const OUTLIER_PX: f64 = 1.0;
/// Issue 15's goals.
pub const GOAL_TRACKED_FRACTION: f64 = 0.9;
pub const GOAL_MEDIAN_PX: f64 = 0.1;
pub const GOAL_P95_PX: f64 = 0.3;

/// One selected feature of one pair: what the tracker reported, and the truth.
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureRecord {
    /// The pair's first frame.
    pub pair: usize,
    pub x_ref: f64,
    pub y_ref: f64,
    /// The tracker's position in the second frame (NaN where it measured none).
    pub x: f64,
    pub y: f64,
    pub quality: f64,
    pub fb_error: f64,
    pub status: TrackStatus,
    /// Where the surface point is in the second frame, or why there is no truth.
    pub truth: Result<[f64; 2], NoMotionTruth>,
}

impl FeatureRecord {
    /// Whether the forward track was measured: the tracker's own criteria passed (the checks
    /// after it may still have dropped the track).
    pub fn measured(&self) -> bool {
        matches!(
            self.status,
            TrackStatus::Tracked
                | TrackStatus::LowQuality
                | TrackStatus::ForwardBackward
                | TrackStatus::Outlier
        )
    }

    /// Distance of the measured position from the true one, px.
    pub fn error_px(&self) -> Option<f64> {
        let truth = self.truth.ok()?;
        (self.measured() && self.x.is_finite() && self.y.is_finite())
            .then(|| (self.x - truth[0]).hypot(self.y - truth[1]))
    }

    /// Length of the true motion, px.
    pub fn true_motion_px(&self) -> Option<f64> {
        let truth = self.truth.ok()?;
        Some((truth[0] - self.x_ref).hypot(truth[1] - self.y_ref))
    }
}

/// One frame pair's report.
#[derive(Debug, Clone, PartialEq)]
pub struct PairRecord {
    /// The pair's first frame (the reference).
    pub index: usize,
    /// The TM 220,3 validity flags (`clamb_core::klt::KltFlags` bits).
    pub flags: u16,
    pub detected: usize,
    pub tracked: usize,
    pub elapsed_s: f64,
}

/// Runs the IP-SW's KLT with `settings` over the consecutive pairs of `source` whose first frame
/// is in `shard`; `scene` gives the truth (the generator of `source`'s frames) and the detector's
/// defective pixels, which the IP-SW replaces as the IPU does with its calibration. Calls
/// `progress` after each pair.
pub fn run(
    source: &FrameSource,
    scene: &SceneGenerator,
    settings: &IpswSettings,
    shard: Shard,
    mut progress: impl FnMut(usize),
) -> Result<(Vec<PairRecord>, Vec<FeatureRecord>), CampaignError> {
    if scene.frame_count() != source.len() {
        return Err(CampaignError::TruthMismatch(format!(
            "the scene has {} frames, the images {}",
            scene.frame_count(),
            source.len()
        )));
    }
    let mut ipsw = Ipsw::with_calibration(clamb_calibration(scene.calibration()));
    let mut pairs = Vec::new();
    let mut features = Vec::new();
    // The second frame of a pair is the first of the next one.
    let mut kept: Option<(usize, GrayImage, SurfaceView<'_>)> = None;
    for k in (0..source.len().saturating_sub(1)).filter(|&k| shard.contains(k)) {
        let (first_image, first_view) = match kept.take() {
            Some((index, image, view)) if index == k => (image, view),
            _ => (source.load(k)?.0, scene.surface_view(k)?),
        };
        let second_image = source.load(k + 1)?.0;
        let second_view = scene.surface_view(k + 1)?;
        let request = IpswRequest {
            reference: Some(&first_image),
            ..IpswRequest::new(Algorithm::Klt, Target::Didymos, &second_image, settings)
        };
        let start = Instant::now();
        let report = ipsw
            .process(&request, &CancelToken::new())
            .map_err(|e| CampaignError::Algorithm(format!("pair {k}: {e}")))?;
        let elapsed_s = start.elapsed().as_secs_f64();
        let IpswReport::Klt(report) = report else {
            return Err(CampaignError::Algorithm(format!(
                "pair {k}: a KLT request answered by {:?}",
                report.algorithm()
            )));
        };
        for f in report.selected {
            let at = [f64::from(f.x_ref), f64::from(f.y_ref)];
            features.push(FeatureRecord {
                pair: k,
                x_ref: at[0],
                y_ref: at[1],
                x: f64::from(f.x),
                y: f64::from(f.y),
                quality: f64::from(f.quality),
                fb_error: f64::from(f.fb_error),
                status: f.status,
                truth: true_position(&first_view, &second_view, at),
            });
        }
        pairs.push(PairRecord {
            index: k,
            flags: report.flags.bits(),
            detected: report.selected.len(),
            tracked: report.features.len(),
            elapsed_s,
        });
        kept = Some((k + 1, second_image, second_view));
        progress(k);
    }
    Ok((pairs, features))
}

/// Median, 95th percentile (nearest rank), mean and maximum of a series; NaN (null in JSON)
/// for an empty one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quantiles {
    pub count: usize,
    pub median: f64,
    pub p95: f64,
    pub mean: f64,
    pub max: f64,
}

impl Quantiles {
    pub fn of(values: &mut [f64]) -> Self {
        values.sort_by(f64::total_cmp);
        let n = values.len();
        Self {
            count: n,
            median: percentile(values, 0.5).unwrap_or(f64::NAN),
            p95: percentile(values, 0.95).unwrap_or(f64::NAN),
            mean: if n == 0 {
                f64::NAN
            } else {
                values.iter().sum::<f64>() / n as f64
            },
            max: values.last().copied().unwrap_or(f64::NAN),
        }
    }
}

/// The measured tracks far from the truth, and what the tracker made of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct OutlierScore {
    /// Measured forward tracks of features with truth.
    pub measured: usize,
    /// Of those, further than the threshold from the truth.
    pub outliers: usize,
    /// Outliers the tracker dropped, and by which check.
    pub flagged: usize,
    pub flagged_by_status: BTreeMap<String, usize>,
    /// Outliers the tracker kept as tracked: wrong tracks the report passes on.
    pub unflagged: usize,
    /// Measured tracks within the threshold that the tracker dropped all the same.
    pub dropped_within_threshold: usize,
}

/// Whether each of issue 15's goals is met.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Goals {
    pub tracked_fraction: bool,
    pub median: bool,
    pub p95: bool,
    pub outliers_flagged: bool,
}

/// A KLT campaign's figures (`metrics.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KltMetrics {
    pub algorithm: String,
    pub pairs: usize,
    /// Pairs whose report is flagged VALID.
    pub pairs_valid: usize,
    /// Features selected in the pairs' first frames.
    pub features_detected: usize,
    /// Selected features on a body (all but the sky ones).
    pub features_on_body: usize,
    /// Selected features without usable truth, by reason.
    pub without_truth: BTreeMap<String, usize>,
    pub features_with_truth: usize,
    /// Features with truth the tracker kept.
    pub tracked: usize,
    pub tracked_fraction: f64,
    /// Features with truth the tracker did not keep, by status.
    pub lost_by_status: BTreeMap<String, usize>,
    /// Error of the tracked features with truth, px.
    pub error_px: Quantiles,
    pub outlier_threshold_px: f64,
    pub outliers: OutlierScore,
    /// Length of the true motion of the features with truth, px.
    pub true_motion_px: Quantiles,
    /// The tracker's time per pair.
    pub time: TimeStats,
    pub goals: Goals,
}

/// The name serde gives a status or reason (snake case).
fn name_of(value: impl Serialize) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => s,
        other => format!("{other:?}"),
    }
}

impl KltMetrics {
    pub fn compute(algorithm: &str, pairs: &[PairRecord], features: &[FeatureRecord]) -> Self {
        let mut without_truth = BTreeMap::new();
        let mut lost_by_status = BTreeMap::new();
        let mut outliers = OutlierScore::default();
        let (mut errors, mut motions) = (Vec::new(), Vec::new());
        let (mut with_truth, mut tracked) = (0, 0);
        for f in features {
            match f.truth {
                Err(reason) => *without_truth.entry(name_of(reason)).or_insert(0) += 1,
                Ok(_) => {
                    with_truth += 1;
                    motions.extend(f.true_motion_px());
                    if f.status == TrackStatus::Tracked {
                        tracked += 1;
                    } else {
                        *lost_by_status.entry(name_of(f.status)).or_insert(0) += 1;
                    }
                }
            }
            let Some(error) = f.error_px() else { continue };
            outliers.measured += 1;
            let kept = f.status == TrackStatus::Tracked;
            if kept {
                errors.push(error);
            }
            match (error > OUTLIER_PX, kept) {
                (true, true) => {
                    outliers.outliers += 1;
                    outliers.unflagged += 1;
                }
                (true, false) => {
                    outliers.outliers += 1;
                    outliers.flagged += 1;
                    *outliers
                        .flagged_by_status
                        .entry(name_of(f.status))
                        .or_insert(0) += 1;
                }
                (false, false) => outliers.dropped_within_threshold += 1,
                (false, true) => {}
            }
        }
        let sky = without_truth.get(&name_of(NoMotionTruth::Sky)).copied();
        let tracked_fraction = if with_truth == 0 {
            f64::NAN
        } else {
            tracked as f64 / with_truth as f64
        };
        let error_px = Quantiles::of(&mut errors);
        let times: Vec<f64> = pairs.iter().map(|p| p.elapsed_s).collect();
        Self {
            algorithm: algorithm.to_string(),
            pairs: pairs.len(),
            pairs_valid: pairs
                .iter()
                .filter(|p| p.flags & clamb_core::klt::KltFlags::VALID.bits() != 0)
                .count(),
            features_detected: features.len(),
            features_on_body: features.len() - sky.unwrap_or(0),
            without_truth,
            features_with_truth: with_truth,
            tracked,
            tracked_fraction,
            lost_by_status,
            error_px,
            outlier_threshold_px: OUTLIER_PX,
            goals: Goals {
                tracked_fraction: tracked_fraction >= GOAL_TRACKED_FRACTION,
                median: error_px.median <= GOAL_MEDIAN_PX,
                p95: error_px.p95 <= GOAL_P95_PX,
                outliers_flagged: outliers.unflagged == 0,
            },
            outliers,
            true_motion_px: Quantiles::of(&mut motions),
            time: TimeStats {
                mean_s: times.iter().sum::<f64>() / times.len().max(1) as f64,
                max_s: times.iter().copied().fold(0.0, f64::max),
            },
        }
    }

    /// The figures beside the goals, as Markdown.
    pub fn tables(&self) -> String {
        let yes = |met: bool| if met { "met" } else { "**not met**" };
        let o = &self.outliers;
        let counts = |map: &BTreeMap<String, usize>| {
            if map.is_empty() {
                "none".to_string()
            } else {
                map.iter()
                    .map(|(k, v)| format!("{k} {v}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        };
        let e = &self.error_px;
        let m = &self.true_motion_px;
        format!(
            "{algorithm}: {pairs} frame pairs ({valid} reported VALID), {detected} features \
             selected, {on_body} on a body, {with_truth} with truth\n\
             \n\
             | | this run | goal (issue 15) | |\n\
             | --- | --- | --- | --- |\n\
             | tracked, of the features with truth | {tracked} of {with_truth} ({fraction:.1} %) | >= 90 % | {g1} |\n\
             | error median against the true motion | {median:.3} px | <= 0.1 px | {g2} |\n\
             | error 95th percentile | {p95:.3} px | <= 0.3 px | {g3} |\n\
             | outliers (measured tracks > {thr} px from the truth) kept as tracked | {unflagged} of {outliers} | all flagged | {g4} |\n\
             \n\
             Error of the tracked features: mean {mean:.3} px, max {max:.3} px over {count}. \
             True motion of the features with truth: median {m_median:.1} px, 95th percentile \
             {m_p95:.1} px, max {m_max:.1} px.\n\
             Outliers flagged, by check: {flagged_by}; measured tracks within {thr} px dropped \
             all the same: {dropped}.\n\
             Features with truth lost, by status: {lost}.\n\
             Features without truth, by reason: {no_truth}.\n\
             Tracker time per pair: mean {t_mean:.4} s, max {t_max:.4} s.\n",
            algorithm = self.algorithm,
            pairs = self.pairs,
            valid = self.pairs_valid,
            detected = self.features_detected,
            on_body = self.features_on_body,
            with_truth = self.features_with_truth,
            tracked = self.tracked,
            fraction = 100.0 * self.tracked_fraction,
            g1 = yes(self.goals.tracked_fraction),
            median = e.median,
            g2 = yes(self.goals.median),
            p95 = e.p95,
            g3 = yes(self.goals.p95),
            thr = self.outlier_threshold_px,
            unflagged = o.unflagged,
            outliers = o.outliers,
            g4 = yes(self.goals.outliers_flagged),
            mean = e.mean,
            max = e.max,
            count = e.count,
            m_median = m.median,
            m_p95 = m.p95,
            m_max = m.max,
            flagged_by = counts(&o.flagged_by_status),
            dropped = o.dropped_within_threshold,
            lost = counts(&self.lost_by_status),
            no_truth = counts(&self.without_truth),
            t_mean = self.time.mean_s,
            t_max = self.time.max_s,
        )
    }
}

/// One pair's figures for the plots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairSummary {
    pub index: usize,
    pub tracked_fraction: f64,
    pub median_px: f64,
    pub p95_px: f64,
}

/// Each pair's tracked fraction and error quantiles.
pub fn pair_summaries(pairs: &[PairRecord], features: &[FeatureRecord]) -> Vec<PairSummary> {
    let mut by_pair: BTreeMap<usize, Vec<&FeatureRecord>> = BTreeMap::new();
    for f in features {
        by_pair.entry(f.pair).or_default().push(f);
    }
    pairs
        .iter()
        .map(|p| {
            let of_pair = by_pair.get(&p.index).map_or(&[][..], Vec::as_slice);
            let with_truth = of_pair.iter().filter(|f| f.truth.is_ok()).count();
            let mut errors: Vec<f64> = of_pair
                .iter()
                .filter(|f| f.status == TrackStatus::Tracked)
                .filter_map(|f| f.error_px())
                .collect();
            let q = Quantiles::of(&mut errors);
            PairSummary {
                index: p.index,
                tracked_fraction: if with_truth == 0 {
                    f64::NAN
                } else {
                    q.count as f64 / with_truth as f64
                },
                median_px: q.median,
                p95_px: q.p95,
            }
        })
        .collect()
}

/// One row of `features.csv`.
#[derive(Serialize)]
struct FeatureRow {
    pair: usize,
    x_ref: f64,
    y_ref: f64,
    x: f64,
    y: f64,
    quality: f64,
    fb_error: f64,
    status: TrackStatus,
    true_x: Option<f64>,
    true_y: Option<f64>,
    no_truth: Option<NoMotionTruth>,
    error_px: Option<f64>,
}

/// One row of `pairs.csv`.
#[derive(Serialize)]
struct PairRow {
    index: usize,
    flags: u16,
    detected: usize,
    tracked: usize,
    tracked_fraction_with_truth: f64,
    median_error_px: f64,
    p95_error_px: f64,
    elapsed_s: f64,
}

fn csv_text<T: Serialize>(rows: impl Iterator<Item = T>) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer
            .serialize(row)
            .expect("a row of plain values serialises to memory");
    }
    let bytes = writer.into_inner().expect("writing to memory cannot fail");
    String::from_utf8(bytes).expect("the CSV writer writes the UTF-8 it is given")
}

/// Writes `pairs.csv`, `features.csv`, `metrics.json`, `tables.md` and the figures
/// (`klt_error.png`, `klt_tracked.png`, each with an SVG) into `dir`; returns the metrics.
pub fn write_outputs(
    dir: &Path,
    algorithm: &str,
    pairs: &[PairRecord],
    features: &[FeatureRecord],
) -> Result<KltMetrics, CampaignError> {
    std::fs::create_dir_all(dir).map_err(|source| CampaignError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let write = |name: &str, text: String| {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|source| CampaignError::Io {
            path: path.display().to_string(),
            source,
        })
    };
    let summaries = pair_summaries(pairs, features);
    write(
        "pairs.csv",
        csv_text(pairs.iter().zip(&summaries).map(|(p, s)| PairRow {
            index: p.index,
            flags: p.flags,
            detected: p.detected,
            tracked: p.tracked,
            tracked_fraction_with_truth: s.tracked_fraction,
            median_error_px: s.median_px,
            p95_error_px: s.p95_px,
            elapsed_s: p.elapsed_s,
        })),
    )?;
    write(
        "features.csv",
        csv_text(features.iter().map(|f| FeatureRow {
            pair: f.pair,
            x_ref: f.x_ref,
            y_ref: f.y_ref,
            x: f.x,
            y: f.y,
            quality: f.quality,
            fb_error: f.fb_error,
            status: f.status,
            true_x: f.truth.ok().map(|t| t[0]),
            true_y: f.truth.ok().map(|t| t[1]),
            no_truth: f.truth.err(),
            error_px: f.error_px(),
        })),
    )?;
    let metrics = KltMetrics::compute(algorithm, pairs, features);
    write(
        "metrics.json",
        serde_json::to_string_pretty(&metrics).expect("metrics serialise"),
    )?;
    write("tables.md", metrics.tables())?;
    plots::klt_figures(dir, &summaries)?;
    Ok(metrics)
}

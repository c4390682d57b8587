//! The paper's performance figures (section 6, Tables 1-3) from per-frame records: the statistics
//! of [`crate::stats`] (mean absolute error, standard deviation of the absolute errors), in pixels
//! and in metres at the target (pixel error x range / focal length), range also relative; plus the
//! centre error along and across the image sun direction, failures, the ICD validity flags scored
//! against the error ([`ValidityScore`]), the error with and without Dimorphos in view, and run
//! time. A series
//! with no value (an algorithm that estimates no radius or range) is NaN in the statistics (null in
//! `metrics.json`) and "n/a" in the tables.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use pus::tm::Validity;

use super::FrameRecord;
use crate::stats::{ErrorStats, along_across_sun, nan_from_null};
use ipu_scene::situation::Situation;

/// A table figure with `decimals`, or "n/a" for a series without values (NaN).
fn num(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        "n/a".into()
    }
}

/// Fractions within 1, 2, 3 sigma as "a / b / c" percent, or "n/a".
fn percents(f: Option<[f64; 3]>) -> String {
    f.map_or("n/a".into(), |f| f.map(|v| num(100.0 * v, 1)).join(" / "))
}

/// A signed table figure with two decimals, or "n/a".
fn signed(v: f64) -> String {
    if v.is_finite() {
        format!("{v:+.2}")
    } else {
        "n/a".into()
    }
}

/// A centre-error component in pixels and in metres at the target.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct PxM {
    pub px: ErrorStats,
    pub m: ErrorStats,
}

/// Range accuracy (Table 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct RangeStats {
    pub m: ErrorStats,
    /// Mean of |e| / true range, percent.
    #[serde(deserialize_with = "nan_from_null")]
    pub relative_mean_percent: f64,
}

/// Run time per frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct TimeStats {
    #[serde(deserialize_with = "nan_from_null")]
    pub mean_s: f64,
    pub max_s: f64,
}

/// A centre this far from the truth (px) is wrong, whatever the flags say: the bound the GNC
/// cannot take at full weight (issue 13's "valid results more than 5 px off").
pub const WRONG_CENTRE_PX: f64 = 5.0;

/// The validity flag as a claim, scored against the centre error: a result flagged
/// CENTRE_VALID that is more than [`WRONG_CENTRE_PX`] off is the worst output a GNC can get.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ValidityScore {
    /// Results flagged CENTRE_VALID.
    pub valid: usize,
    /// Valid results over all frames (failures count as unavailable).
    pub availability: f64,
    /// Valid results more than [`WRONG_CENTRE_PX`] off.
    pub valid_but_wrong: usize,
    /// Results not flagged valid whose centre is within [`WRONG_CENTRE_PX`] (lost availability).
    pub invalid_but_right: usize,
    /// The centre error (distance to the truth, px) of the valid results.
    pub valid_centre_px: ErrorStats,
}

/// The reported uncertainty scored against the error: over the valid results that carry one,
/// the fraction whose error lies within 1, 2 and 3 sigma (a calibrated Gaussian sigma gives
/// 68.3, 95.4 and 99.7 %). The centre counts each axis as one sample (`|dx| / sigma_x` and
/// `|dy| / sigma_y`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct SigmaCalibration {
    /// Valid results with an uncertainty.
    pub results: usize,
    /// Fractions of the centre's axis errors within 1, 2, 3 sigma (`None`: no such result).
    pub centre_within: Option<[f64; 3]>,
    /// Fractions of the range errors within 1, 2, 3 sigma.
    pub range_within: Option<[f64; 3]>,
    /// The median of the centre's reported sigma (mean of the two axes), px.
    pub centre_sigma_median_px: Option<f64>,
}

impl SigmaCalibration {
    /// From the errors normalised by their sigma (`|error| / sigma`).
    fn of(centre: &[f64], range: &[f64], sigmas: &mut [f64]) -> Self {
        let within = |z: &[f64]| {
            (!z.is_empty()).then(|| {
                [1.0, 2.0, 3.0]
                    .map(|k| z.iter().filter(|&&v| v <= k).count() as f64 / z.len() as f64)
            })
        };
        sigmas.sort_unstable_by(f64::total_cmp);
        Self {
            results: sigmas.len(),
            centre_within: within(centre),
            range_within: within(range),
            centre_sigma_median_px: sigmas.get(sigmas.len() / 2).copied(),
        }
    }
}

/// A frame whose lit limb is at least this clear (in the image, unhidden, unshadowed) should get
/// a valid result: the bar availability is measured against (issue 13).
pub const MOSTLY_CLEAR_LIMB: f64 = 0.5;

/// One estimate judged against its truth.
struct Judged {
    /// Distance of the centre from the truth, px.
    distance: f64,
    valid: bool,
    radius_error_px: Option<f64>,
    range_relative_percent: Option<f64>,
    /// `|dx| / sigma_x`, `|dy| / sigma_y`, `|range error| / sigma_range`, and the mean centre
    /// sigma, for a valid result that carries an uncertainty.
    centre_z: Option<[f64; 2]>,
    range_z: Option<f64>,
    centre_sigma_px: Option<f64>,
}

impl Judged {
    fn of(r: &FrameRecord) -> Option<Self> {
        let e = r.estimate.as_ref()?;
        let (dx, dy) = (
            e.centre_px[0] - r.true_centre_px[0],
            e.centre_px[1] - r.true_centre_px[1],
        );
        let valid = Validity::from_bits_retain(e.validity).contains(Validity::CENTRE_VALID);
        let range_error = e.range_m.map(|range| range - r.true_range_m);
        let u = e.uncertainty.filter(|_| valid);
        Some(Self {
            distance: dx.hypot(dy),
            valid,
            radius_error_px: e.radius_px.map(|radius| radius - r.true_radius_px),
            range_relative_percent: range_error.map(|d| 100.0 * d.abs() / r.true_range_m),
            centre_z: u.map(|u| {
                [
                    dx.abs() / u.centre_sigma_px[0],
                    dy.abs() / u.centre_sigma_px[1],
                ]
            }),
            range_z: u.and_then(|u| range_error.map(|d| d.abs() / u.range_sigma_m)),
            centre_sigma_px: u.map(|u| 0.5 * (u.centre_sigma_px[0] + u.centre_sigma_px[1])),
        })
    }
}

/// The mean of `v`, NaN when empty.
fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// How an algorithm fares on the frames of one situation (or all of them): availability, the
/// valid results' accuracy, the valid results that are wrong, and the uncertainty's calibration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct SituationScore {
    pub frames: usize,
    /// Frames flagged CENTRE_VALID, and their share of `frames`.
    pub valid: usize,
    pub availability: f64,
    /// Frames with at least [`MOSTLY_CLEAR_LIMB`] of the lit limb clear, and the share of them
    /// flagged valid (NaN / null when there is none).
    pub clear_frames: usize,
    #[serde(deserialize_with = "nan_from_null")]
    pub clear_availability: f64,
    /// Valid results more than [`WRONG_CENTRE_PX`] off.
    pub valid_but_wrong: usize,
    /// Over the valid results: centre distance, radius error, mean relative range error.
    pub valid_centre_px: ErrorStats,
    pub valid_radius_px: ErrorStats,
    #[serde(deserialize_with = "nan_from_null")]
    pub valid_range_relative_mean_percent: f64,
    pub sigma_calibration: SigmaCalibration,
}

impl SituationScore {
    fn of<'a>(records: impl IntoIterator<Item = &'a FrameRecord>) -> Self {
        let (mut frames, mut clear_frames, mut clear_valid) = (0, 0, 0);
        let (mut distance, mut radius, mut range) = (Vec::new(), Vec::new(), Vec::new());
        let (mut centre_z, mut range_z, mut sigmas) = (Vec::new(), Vec::new(), Vec::new());
        let mut valid_but_wrong = 0;
        for r in records {
            frames += 1;
            let judged = Judged::of(r);
            let valid = judged.as_ref().is_some_and(|j| j.valid);
            if r.lit_limb_clear.is_some_and(|c| c >= MOSTLY_CLEAR_LIMB) {
                clear_frames += 1;
                clear_valid += usize::from(valid);
            }
            let Some(j) = judged.filter(|j| j.valid) else {
                continue;
            };
            distance.push(j.distance);
            valid_but_wrong += usize::from(j.distance > WRONG_CENTRE_PX);
            radius.extend(j.radius_error_px);
            range.extend(j.range_relative_percent);
            centre_z.extend(j.centre_z.into_iter().flatten());
            range_z.extend(j.range_z);
            sigmas.extend(j.centre_sigma_px);
        }
        Self {
            frames,
            valid: distance.len(),
            availability: distance.len() as f64 / frames.max(1) as f64,
            clear_frames,
            clear_availability: if clear_frames == 0 {
                f64::NAN
            } else {
                clear_valid as f64 / clear_frames as f64
            },
            valid_but_wrong,
            valid_centre_px: ErrorStats::of(&distance),
            valid_radius_px: ErrorStats::of(&radius),
            valid_range_relative_mean_percent: mean(&range),
            sigma_calibration: SigmaCalibration::of(&centre_z, &range_z, &mut sigmas),
        }
    }
}

/// The scores over all frames and per situation (by [`Situation::name`]; frames from truth
/// without labels under "unlabelled").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct SituationTable {
    pub all: SituationScore,
    pub by_situation: BTreeMap<String, SituationScore>,
}

impl SituationTable {
    fn of(records: &[FrameRecord]) -> Self {
        let mut groups: BTreeMap<String, Vec<&FrameRecord>> = BTreeMap::new();
        for r in records {
            let name = r.situation.map_or("unlabelled", Situation::name);
            groups.entry(name.to_string()).or_default().push(r);
        }
        Self {
            all: SituationScore::of(records),
            by_situation: groups
                .into_iter()
                .map(|(name, group)| (name, SituationScore::of(group)))
                .collect(),
        }
    }
}

/// The centre error (distance, px) of every estimate, split by whether Dimorphos is in view.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct DimorphosSplit {
    pub in_view: ErrorStats,
    pub not_in_view: ErrorStats,
}

/// Everything `metrics.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub algorithm: String,
    pub frames: usize,
    /// Frames with an estimate.
    pub succeeded: usize,
    /// Frames where the estimator returned an error.
    pub failed: usize,
    /// How many successful frames carried each ICD validity flag, by its ICD name.
    pub validity_counts: BTreeMap<String, usize>,
    /// CENTRE_VALID against the centre error.
    pub validity: ValidityScore,
    /// The reported uncertainty against the error.
    #[serde(default)]
    pub sigma_calibration: SigmaCalibration,
    /// The centre error with and without Dimorphos in view.
    pub centre_by_dimorphos: DimorphosSplit,
    /// Availability, accuracy, wrong valid results and calibration per situation.
    #[serde(default)]
    pub situations: SituationTable,
    /// Table 1.
    pub range: RangeStats,
    /// Table 2.
    pub centre_x: PxM,
    pub centre_y: PxM,
    /// Centre error projected on the image sun direction (positive sunwards) and across it.
    pub centre_along_sun: PxM,
    pub centre_across_sun: PxM,
    /// Table 3.
    pub radius_px: ErrorStats,
    /// The coarse (lit-area) radius the range comes from.
    pub coarse_radius_px: ErrorStats,
    pub time: TimeStats,
}

impl Metrics {
    /// Computes the metrics over the successful records.
    pub fn compute(algorithm: &str, records: &[FrameRecord]) -> Self {
        let ok: Vec<&FrameRecord> = records.iter().filter(|r| r.estimate.is_some()).collect();
        let mut ex = Vec::new();
        let mut ey = Vec::new();
        let mut ex_m = Vec::new();
        let mut ey_m = Vec::new();
        let mut along = Vec::new();
        let mut across = Vec::new();
        let mut along_m = Vec::new();
        let mut across_m = Vec::new();
        let mut range = Vec::new();
        let mut range_rel = Vec::new();
        let mut radius = Vec::new();
        let mut coarse = Vec::new();
        let mut validity_counts = BTreeMap::new();
        let (mut with_dimorphos, mut without_dimorphos) = (Vec::new(), Vec::new());
        for r in &ok {
            let e = r.estimate.as_ref().expect("filtered");
            let (dx, dy) = (
                e.centre_px[0] - r.true_centre_px[0],
                e.centre_px[1] - r.true_centre_px[1],
            );
            let gsd = r.true_range_m / r.focal_px;
            let az = r.sun_image_azimuth_deg.to_radians();
            let (a, c) = along_across_sun(dx, dy, [az.cos(), az.sin()]);
            ex.push(dx);
            ey.push(dy);
            ex_m.push(dx * gsd);
            ey_m.push(dy * gsd);
            along.push(a);
            across.push(c);
            along_m.push(a * gsd);
            across_m.push(c * gsd);
            if let Some(range_m) = e.range_m {
                range.push(range_m - r.true_range_m);
                range_rel.push(100.0 * (range_m - r.true_range_m).abs() / r.true_range_m);
            }
            if let Some(radius_px) = e.radius_px {
                radius.push(radius_px - r.true_radius_px);
            }
            if let Some(coarse_px) = e.coarse_radius_px {
                coarse.push(coarse_px - r.true_radius_px);
            }
            for name in Validity::from_bits_retain(e.validity).names() {
                *validity_counts.entry(name.to_string()).or_insert(0) += 1;
            }
            if r.dimorphos_in_view {
                with_dimorphos.push(dx.hypot(dy));
            } else {
                without_dimorphos.push(dx.hypot(dy));
            }
        }
        let situations = SituationTable::of(records);
        let all = &situations.all;
        let invalid_but_right = ok
            .iter()
            .filter_map(|r| Judged::of(r))
            .filter(|j| !j.valid && j.distance <= WRONG_CENTRE_PX)
            .count();
        let times: Vec<f64> = records.iter().map(|r| r.elapsed_s).collect();
        Self {
            algorithm: algorithm.to_string(),
            frames: records.len(),
            succeeded: ok.len(),
            failed: records.len() - ok.len(),
            validity_counts,
            validity: ValidityScore {
                valid: all.valid,
                availability: all.availability,
                valid_but_wrong: all.valid_but_wrong,
                invalid_but_right,
                valid_centre_px: all.valid_centre_px,
            },
            sigma_calibration: all.sigma_calibration,
            centre_by_dimorphos: DimorphosSplit {
                in_view: ErrorStats::of(&with_dimorphos),
                not_in_view: ErrorStats::of(&without_dimorphos),
            },
            situations,
            range: RangeStats {
                m: ErrorStats::of(&range),
                relative_mean_percent: mean(&range_rel),
            },
            centre_x: PxM {
                px: ErrorStats::of(&ex),
                m: ErrorStats::of(&ex_m),
            },
            centre_y: PxM {
                px: ErrorStats::of(&ey),
                m: ErrorStats::of(&ey_m),
            },
            centre_along_sun: PxM {
                px: ErrorStats::of(&along),
                m: ErrorStats::of(&along_m),
            },
            centre_across_sun: PxM {
                px: ErrorStats::of(&across),
                m: ErrorStats::of(&across_m),
            },
            radius_px: ErrorStats::of(&radius),
            coarse_radius_px: ErrorStats::of(&coarse),
            time: TimeStats {
                mean_s: mean(&times),
                max_s: times.iter().copied().fold(0.0, f64::max),
            },
        }
    }

    /// The per-situation table (issue 13's split), in [`Situation::ALL`]'s order, then "all".
    fn situation_table(&self, s: &mut String) {
        s.push_str(&format!(
            "Table 4: by situation of Didymos beside Dimorphos (valid: flagged CENTRE_VALID; clear: at least {:.0} % of the lit limb in the image, unhidden and unshadowed)\n",
            100.0 * MOSTLY_CLEAR_LIMB
        ));
        s.push_str("| situation | frames | available [%] | clear frames | available when clear [%] | valid > 5 px off | valid centre error mean / max [px] | valid radius error mean [px] | valid range error mean [%] | centre within 1 / 2 / 3 sigma [%] |\n");
        s.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        let named = Situation::ALL
            .iter()
            .map(|s| s.name())
            .chain(["unlabelled"])
            .filter_map(|name| Some((name, self.situations.by_situation.get(name)?)));
        for (name, score) in named.chain([("all", &self.situations.all)]) {
            let within = percents(score.sigma_calibration.centre_within);
            s.push_str(&format!(
                "| {name} | {} | {} | {} | {} | {} | {} / {} | {} | {} | {within} |\n",
                score.frames,
                num(100.0 * score.availability, 1),
                score.clear_frames,
                num(100.0 * score.clear_availability, 1),
                score.valid_but_wrong,
                num(score.valid_centre_px.mean_abs, 2),
                num(score.valid_centre_px.max_abs, 2),
                num(score.valid_radius_px.mean_abs, 2),
                num(score.valid_range_relative_mean_percent, 2),
            ));
        }
    }

    /// The paper's three tables, ours beside the paper's values.
    pub fn tables(&self) -> String {
        let mut s = String::new();
        let line = |s: &mut String, t: String| {
            s.push_str(&t);
            s.push('\n');
        };
        line(
            &mut s,
            format!(
                "{}: {} frames, {} estimated, {} failed",
                self.algorithm, self.frames, self.succeeded, self.failed
            ),
        );
        line(&mut s, String::new());
        line(
            &mut s,
            "Table 1: apparent range estimation performance".into(),
        );
        line(
            &mut s,
            "| | Range absolute mean error [m] | Range absolute error STD [m] | Range relative mean error [%] |".into(),
        );
        line(&mut s, "| --- | --- | --- | --- |".into());
        line(
            &mut s,
            format!(
                "| this run | {} | {} | {} |",
                num(self.range.m.mean_abs, 1),
                num(self.range.m.std_abs, 1),
                num(self.range.relative_mean_percent, 2)
            ),
        );
        line(&mut s, "| paper | 427.6 | 305.1 | 2.9 |".into());
        line(&mut s, String::new());
        line(&mut s, "Table 2: centre estimation performance".into());
        line(
            &mut s,
            "| Axis | Centre absolute mean error [pix] / [m] | Centre absolute error STD [pix] / [m] | paper mean [pix] / [m] | paper STD [pix] / [m] |".into(),
        );
        line(&mut s, "| --- | --- | --- | --- | --- |".into());
        for (axis, c, paper) in [
            ("x", &self.centre_x, "13.4 / 18 | 9.9 / 13.5"),
            ("y", &self.centre_y, "7.6 / 9.5 | 7.3 / 7.6"),
            ("along sun", &self.centre_along_sun, "- | -"),
            ("across sun", &self.centre_across_sun, "- | -"),
        ] {
            line(
                &mut s,
                format!(
                    "| {axis} | {} / {} | {} / {} | {paper} |",
                    num(c.px.mean_abs, 2),
                    num(c.m.mean_abs, 2),
                    num(c.px.std_abs, 2),
                    num(c.m.std_abs, 2)
                ),
            );
        }
        line(&mut s, String::new());
        line(&mut s, "Table 3: radius estimation performance".into());
        line(
            &mut s,
            "| | Radius absolute mean error [pix] | Radius absolute error STD [pix] |".into(),
        );
        line(&mut s, "| --- | --- | --- |".into());
        line(
            &mut s,
            format!(
                "| this run | {} | {} |",
                num(self.radius_px.mean_abs, 2),
                num(self.radius_px.std_abs, 2)
            ),
        );
        line(&mut s, "| paper | 24.83 | 14.33 |".into());
        line(&mut s, String::new());
        line(
            &mut s,
            format!(
                "Bias: along-sun {} px, radius {} px, coarse radius {} px; run time mean {:.3} s, max {:.3} s per frame",
                signed(self.centre_along_sun.px.mean),
                signed(self.radius_px.mean),
                signed(self.coarse_radius_px.mean),
                self.time.mean_s,
                self.time.max_s
            ),
        );
        line(&mut s, String::new());
        let v = &self.validity;
        line(
            &mut s,
            format!(
                "Validity scored against the error: {} of {} frames flagged CENTRE_VALID (availability {:.1} %); valid but more than {WRONG_CENTRE_PX} px off: {}; not flagged valid but within {WRONG_CENTRE_PX} px: {}; centre error of the valid results: mean {} px, max {} px",
                v.valid,
                self.frames,
                100.0 * v.availability,
                v.valid_but_wrong,
                v.invalid_but_right,
                num(v.valid_centre_px.mean_abs, 2),
                num(v.valid_centre_px.max_abs, 2),
            ),
        );
        let c = &self.sigma_calibration;
        if c.results > 0 {
            line(
                &mut s,
                format!(
                    "Uncertainty scored against the error, over {} valid results: centre within 1 / 2 / 3 sigma {} % (Gaussian 68.3 / 95.4 / 99.7), range {} %; median centre sigma {} px",
                    c.results,
                    percents(c.centre_within),
                    percents(c.range_within),
                    num(c.centre_sigma_median_px.unwrap_or(f64::NAN), 2),
                ),
            );
        }
        if self
            .situations
            .by_situation
            .keys()
            .any(|k| k != "unlabelled")
        {
            line(&mut s, String::new());
            self.situation_table(&mut s);
            line(&mut s, String::new());
        }
        let d = &self.centre_by_dimorphos;
        line(
            &mut s,
            format!(
                "Centre error (distance) with Dimorphos in view: mean {} px over {} frames; without: mean {} px over {} frames",
                num(d.in_view.mean_abs, 2),
                d.in_view.count,
                num(d.not_in_view.mean_abs, 2),
                d.not_in_view.count,
            ),
        );
        if !self.validity_counts.is_empty() {
            let flags: Vec<String> = self
                .validity_counts
                .iter()
                .map(|(name, n)| format!("{name}: {n}"))
                .collect();
            line(
                &mut s,
                format!("Validity flags raised: {}", flags.join(", ")),
            );
        }
        s
    }
}

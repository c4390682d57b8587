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
use crate::stats::{ErrorStats, along_across_sun};

/// A table figure with `decimals`, or "n/a" for a series without values (NaN).
fn num(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        "n/a".into()
    }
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
    pub relative_mean_percent: f64,
}

/// Run time per frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct TimeStats {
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
        let mut valid_distance = Vec::new();
        let mut valid_but_wrong = 0;
        let mut invalid_but_right = 0;
        let (mut with_dimorphos, mut without_dimorphos) = (Vec::new(), Vec::new());
        let (mut centre_z, mut range_z, mut sigmas) = (Vec::new(), Vec::new(), Vec::new());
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
            let validity = Validity::from_bits_retain(e.validity);
            for name in validity.names() {
                *validity_counts.entry(name.to_string()).or_insert(0) += 1;
            }
            let distance = dx.hypot(dy);
            let valid = validity.contains(Validity::CENTRE_VALID);
            if let (true, Some(u)) = (valid, e.uncertainty) {
                centre_z.push(dx.abs() / u.centre_sigma_px[0]);
                centre_z.push(dy.abs() / u.centre_sigma_px[1]);
                sigmas.push(0.5 * (u.centre_sigma_px[0] + u.centre_sigma_px[1]));
                if let Some(range_m) = e.range_m {
                    range_z.push((range_m - r.true_range_m).abs() / u.range_sigma_m);
                }
            }
            if valid {
                valid_distance.push(distance);
                valid_but_wrong += usize::from(distance > WRONG_CENTRE_PX);
            } else {
                invalid_but_right += usize::from(distance <= WRONG_CENTRE_PX);
            }
            if r.dimorphos_in_view {
                with_dimorphos.push(distance);
            } else {
                without_dimorphos.push(distance);
            }
        }
        let times: Vec<f64> = records.iter().map(|r| r.elapsed_s).collect();
        let relative_mean_percent = if range_rel.is_empty() {
            f64::NAN
        } else {
            range_rel.iter().sum::<f64>() / range_rel.len() as f64
        };
        Self {
            algorithm: algorithm.to_string(),
            frames: records.len(),
            succeeded: ok.len(),
            failed: records.len() - ok.len(),
            validity_counts,
            validity: ValidityScore {
                valid: valid_distance.len(),
                availability: valid_distance.len() as f64 / records.len().max(1) as f64,
                valid_but_wrong,
                invalid_but_right,
                valid_centre_px: ErrorStats::of(&valid_distance),
            },
            sigma_calibration: SigmaCalibration::of(&centre_z, &range_z, &mut sigmas),
            centre_by_dimorphos: DimorphosSplit {
                in_view: ErrorStats::of(&with_dimorphos),
                not_in_view: ErrorStats::of(&without_dimorphos),
            },
            range: RangeStats {
                m: ErrorStats::of(&range),
                relative_mean_percent,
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
                mean_s: if times.is_empty() {
                    f64::NAN
                } else {
                    times.iter().sum::<f64>() / times.len() as f64
                },
                max_s: times.iter().copied().fold(0.0, f64::max),
            },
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
            let pct = |f: Option<[f64; 3]>| {
                f.map_or("n/a".into(), |f| f.map(|v| num(100.0 * v, 1)).join(" / "))
            };
            line(
                &mut s,
                format!(
                    "Uncertainty scored against the error, over {} valid results: centre within 1 / 2 / 3 sigma {} % (Gaussian 68.3 / 95.4 / 99.7), range {} %; median centre sigma {} px",
                    c.results,
                    pct(c.centre_within),
                    pct(c.range_within),
                    num(c.centre_sigma_median_px.unwrap_or(f64::NAN), 2),
                ),
            );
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

//! What `ipu process` prints for one image: a JSON object (`--json`) or a table row, per report.
//! Every report says `image`, `algorithm`, `valid`, `validity` and `validity_names` (the ICD's
//! validity flags of the 220,x the IPU would send, `docs/icd.md` section 3.6), `flags` and
//! `flag_names` (the algorithm's own diagnostic flags) and `elapsed_ms`; each algorithm adds its
//! own keys (README, "ipu process").

use std::path::Path;

use clamb_core::cob::CobReport;
use clamb_core::klt::{KltReport, TrackStatus, TrackedFeature};
use clamb_core::{ClambReport, IpswReport, IpswSettings, Target, Vec3};
use ipu_service::processing::validity;
use serde_json::{Value, json};

/// What a request was asked, echoed in its output.
#[derive(Debug, Clone, Copy)]
pub struct Asked<'a> {
    /// The image file.
    pub image: &'a Path,
    /// The target body.
    pub target: Target,
    /// The sun direction given, if any.
    pub sun: Option<Vec3>,
    /// Centre of brightness: the predicted position given, if any.
    pub predicted: Option<(f64, f64)>,
    /// KLT: the reference image.
    pub reference: Option<&'a Path>,
}

/// The JSON object of one report.
pub fn report_json(asked: &Asked<'_>, report: &IpswReport<'_>, settings: &IpswSettings) -> Value {
    let v = validity(report, settings);
    let mut line = json!({
        "image": asked.image.display().to_string(),
        "algorithm": report.algorithm().as_str(),
        "valid": report.valid(),
        "validity": v.bits(),
        "validity_names": v.names().collect::<Vec<_>>(),
        "flags": report.flag_bits(),
        "flag_names": report.flag_names().map(str::to_ascii_lowercase).collect::<Vec<_>>(),
        "elapsed_ms": report.elapsed().as_secs_f64() * 1e3,
    });
    let own = match report {
        IpswReport::Clamb(r) => clamb_keys(r),
        IpswReport::Cob(r) => cob_keys(asked, r),
        IpswReport::Klt(r) => klt_keys(asked, settings.klt.max_features, r),
    };
    if let (Value::Object(line), Value::Object(own)) = (&mut line, own) {
        line.extend(own);
    }
    line
}

/// The 220,1's keys; the quality ones (revision 1.1) are null where the chain computed none.
fn clamb_keys(r: &ClambReport) -> Value {
    let q = r.quality;
    json!({
        "mode": r.mode.as_str(),
        "centre_x": r.centre_x,
        "centre_y": r.centre_y,
        "radius_px": r.radius_px,
        "coarse_radius_px": r.coarse_radius_px,
        "range_m": r.range_m,
        "peak_correlation": r.peak_correlation,
        "sun_estimated": r.sun_estimated,
        "sun": [r.sun.x, r.sun.y, r.sun.z],
        "pole": r.pole.map(|p| [p.x, p.y, p.z]),
        "phase_deg": r.phase_deg,
        "lit_pixels": r.lit_pixels,
        "scan_binning": r.scan_binning,
        "sigma_x": q.map(|q| q.sigma_x_px),
        "sigma_y": q.map(|q| q.sigma_y_px),
        "sigma_range_m": q.map(|q| q.sigma_range_m),
        "limb_rms_px": q.map(|q| q.limb_rms_px),
        "limb_coverage": q.map(|q| q.limb_coverage),
    })
}

/// The centre is null when no body was found; `radius_px` (the Lambert fit of the phase
/// correction, not in TM 220,2) is null without a sun.
fn cob_keys(asked: &Asked<'_>, r: &CobReport) -> Value {
    json!({
        "target": asked.target.as_str(),
        "centre_x": finite(f64::from(r.centre_x)),
        "centre_y": finite(f64::from(r.centre_y)),
        "radius_px": finite(r.radius_px),
        "lit_pixels": r.lit_pixels,
        "masked_pixels": r.masked_pixels,
        "bodies": r.bodies,
        "brightness_x": finite(r.brightness_x),
        "brightness_y": finite(r.brightness_y),
        "sun": asked.sun.map(|s| [s.x, s.y, s.z]),
        "phase_deg": finite(r.phase_angle_rad.to_degrees()),
        "predicted": asked.predicted.map(|(x, y)| [x, y]),
    })
}

/// One feature of a KLT report: reference and current position, quality (NCC),
/// forward-backward error and status (values not measured, NaN in the report, are null).
fn klt_feature(f: &TrackedFeature) -> Value {
    json!({
        "x_ref": f.x_ref,
        "y_ref": f.y_ref,
        "x": f.x,
        "y": f.y,
        "quality": f.quality,
        "fb_error": f.fb_error,
        "status": f.status,
    })
}

/// Every tracked feature (the 220,3's) and every lost one with why it was lost, the losses per
/// criterion, the consensus motion (null when skipped or with too few tracks) and the mean
/// displacement (null without features).
fn klt_keys(asked: &Asked<'_>, features_asked: u16, r: &KltReport<'_>) -> Value {
    let features: Vec<Value> = r.features.iter().map(klt_feature).collect();
    let lost: Vec<Value> = r
        .selected
        .iter()
        .filter(|f| f.status != TrackStatus::Tracked)
        .map(klt_feature)
        .collect();
    let motion = r.motion.map(|m| {
        json!({
            "matrix": m.matrix,
            "shift": m.shift,
            "scale": m.scale(),
            "rotation_rad": m.rotation(),
        })
    });
    let mean = mean_displacement(r.features);
    json!({
        "reference": asked.reference.map(|p| p.display().to_string()),
        "features_asked": features_asked,
        "features_detected": r.detected,
        "features_tracked": r.features.len(),
        "features_lost": r.lost,
        "features_fb_rejected": r.fb_rejected,
        "losses": r.losses,
        "motion": motion,
        "mean_dx": mean.map(|m| m.0),
        "mean_dy": mean.map(|m| m.1),
        "mean_displacement_px": mean.map(|(dx, dy)| dx.hypot(dy)),
        "mean_quality": finite(mean_quality(r.features)),
        "features": features,
        "lost_features": lost,
    })
}

/// The table's header line for `algorithm`'s reports.
pub fn header(algorithm: clamb_core::Algorithm) -> String {
    let own = match algorithm {
        clamb_core::Algorithm::Clamb => format!(
            "{:>10} {:>10} {:>9} {:>9} {:>10} {:>7} {:>5}",
            "centre_x", "centre_y", "radius", "coarse", "range_m", "peak", "sun"
        ),
        clamb_core::Algorithm::CentreOfBrightness => format!(
            "{:>9} {:>10} {:>10} {:>9} {:>8} {:>8} {:>6}",
            "target", "centre_x", "centre_y", "radius", "lit", "masked", "bodies"
        ),
        clamb_core::Algorithm::Klt => format!(
            "{:>7} {:>5} {:>9} {:>9} {:>8}",
            "tracked", "asked", "mean_dx", "mean_dy", "quality"
        ),
    };
    format!(
        "{:<32} {:>5} {own} {:>9}  validity flags",
        "image", "valid", "ms"
    )
}

/// One table row: the image, valid, the algorithm's figures, the time, the ICD validity word
/// (its names are in the JSON) and the algorithm's own flags, which say why.
pub fn report_row(asked: &Asked<'_>, report: &IpswReport<'_>, settings: &IpswSettings) -> String {
    let own = match report {
        IpswReport::Clamb(r) => format!(
            "{:>10.3} {:>10.3} {:>9.3} {:>9.3} {:>10.1} {:>7.4} {:>5}",
            r.centre_x,
            r.centre_y,
            r.radius_px,
            r.coarse_radius_px,
            r.range_m,
            r.peak_correlation,
            if r.sun_estimated { "est" } else { "given" },
        ),
        IpswReport::Cob(r) => format!(
            "{:>9} {} {} {} {:>8} {:>8} {:>6}",
            asked.target.as_str(),
            cell(f64::from(r.centre_x), 10, 3),
            cell(f64::from(r.centre_y), 10, 3),
            cell(r.radius_px, 9, 3),
            r.lit_pixels,
            r.masked_pixels,
            r.bodies,
        ),
        IpswReport::Klt(r) => {
            let (dx, dy) = mean_displacement(r.features).unwrap_or((f64::NAN, f64::NAN));
            format!(
                "{:>7} {:>5} {} {} {}",
                r.features.len(),
                settings.klt.max_features,
                cell(dx, 9, 4),
                cell(dy, 9, 4),
                cell(mean_quality(r.features), 8, 4),
            )
        }
    };
    let v = validity(report, settings);
    format!(
        "{:<32} {:>5} {own} {:>9.2}  {:#06x}   {}",
        asked.image.display().to_string(),
        if report.valid() { "yes" } else { "NO" },
        report.elapsed().as_secs_f64() * 1e3,
        v.bits(),
        report
            .flag_names()
            .map(str::to_ascii_lowercase)
            .collect::<Vec<_>>()
            .join(",")
    )
}

/// A JSON number, or null for NaN and infinities (JSON has neither).
fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { json!(null) }
}

/// A table cell: the value with `decimals`, or `n/a` when there is none.
fn cell(v: f64, width: usize, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:>width$.decimals$}")
    } else {
        format!("{:>width$}", "n/a")
    }
}

/// Mean displacement (dx, dy) in px of tracked features, current minus reference; `None` without
/// features.
pub fn mean_displacement(features: &[TrackedFeature]) -> Option<(f64, f64)> {
    if features.is_empty() {
        return None;
    }
    let n = features.len() as f64;
    let (sx, sy) = features.iter().fold((0.0, 0.0), |(sx, sy), f| {
        (
            sx + f64::from(f.x) - f64::from(f.x_ref),
            sy + f64::from(f.y) - f64::from(f.y_ref),
        )
    });
    Some((sx / n, sy / n))
}

fn mean_quality(features: &[TrackedFeature]) -> f64 {
    if features.is_empty() {
        return f64::NAN;
    }
    features.iter().map(|f| f64::from(f.quality)).sum::<f64>() / features.len() as f64
}

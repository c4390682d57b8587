//! The error statistics of the paper's section 6, defined once for every tool that prints them
//! (`ipu campaign`'s tables, `ipu replay`'s error table, the hil summary).
//!
//! The paper (Tables 1-3) reports, for each output, the **mean absolute error** and the
//! **standard deviation of the absolute errors** ("Range absolute error STD"): here the sample
//! standard deviation (n - 1), as MATLAB's `std`, of |e|. Beside them: the mean of the signed
//! errors (the bias), the largest |e| and the count. Errors are estimate minus truth.
//!
//! DESIGN.md asks for the centre error also along and across the image sun direction, since
//! CLAMB's centre error is mostly its radius error projected on the sun direction:
//! [`along_across_sun`] splits it (positive along = sunwards).

use serde::{Deserialize, Deserializer, Serialize};

/// A number, or NaN for null (serde_json writes NaN as null).
pub(crate) fn nan_from_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Statistics of one error series (estimate minus truth). An empty series' NaN figures are
/// written to JSON as null and read back as NaN.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ErrorStats {
    /// Mean of |e|.
    #[serde(deserialize_with = "nan_from_null")]
    pub mean_abs: f64,
    /// Sample standard deviation (n - 1) of |e|; 0 for one value.
    #[serde(deserialize_with = "nan_from_null")]
    pub std_abs: f64,
    /// Mean of e (the bias).
    #[serde(deserialize_with = "nan_from_null")]
    pub mean: f64,
    /// Largest |e|.
    #[serde(deserialize_with = "nan_from_null")]
    pub max_abs: f64,
    /// How many errors the series holds.
    pub count: usize,
}

impl ErrorStats {
    /// The statistics of `errors`; every figure is NaN (and `count` 0) for an empty series, so a
    /// series an algorithm does not estimate (a range from the centre of brightness) reads "n/a".
    pub fn of(errors: &[f64]) -> Self {
        let n = errors.len();
        if n == 0 {
            return Self {
                mean_abs: f64::NAN,
                std_abs: f64::NAN,
                mean: f64::NAN,
                max_abs: f64::NAN,
                count: 0,
            };
        }
        let nf = n as f64;
        let mean_abs = errors.iter().map(|e| e.abs()).sum::<f64>() / nf;
        let mean = errors.iter().sum::<f64>() / nf;
        let std_abs = if n > 1 {
            (errors
                .iter()
                .map(|e| (e.abs() - mean_abs).powi(2))
                .sum::<f64>()
                / (nf - 1.0))
                .sqrt()
        } else {
            0.0
        };
        let max_abs = errors.iter().map(|e| e.abs()).fold(0.0, f64::max);
        Self {
            mean_abs,
            std_abs,
            mean,
            max_abs,
            count: n,
        }
    }
}

/// Nearest-rank percentile (`p` from 0 to 1) of sorted values; None for none.
pub fn percentile(sorted: &[f64], p: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let rank = (p * sorted.len() as f64).ceil() as usize;
    Some(sorted[rank.clamp(1, sorted.len()) - 1])
}

/// The unit image direction towards the sun from the sun vector's image components (x right,
/// y down); `None` when the sun is along the line of sight (no image direction).
pub fn image_sun_axis(sun_x: f64, sun_y: f64) -> Option<[f64; 2]> {
    let norm = sun_x.hypot(sun_y);
    (norm > 1e-9).then(|| [sun_x / norm, sun_y / norm])
}

/// The centre error `(dx, dy)` along the unit image sun direction `axis` (positive sunwards) and
/// across it (positive 90 degrees clockwise from it on the image, y being down).
pub fn along_across_sun(dx: f64, dy: f64, axis: [f64; 2]) -> (f64, f64) {
    (dx * axis[0] + dy * axis[1], -dx * axis[1] + dy * axis[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_match_hand_computation() {
        // -1 and 3: |e| = 1, 3, mean 2, sample std sqrt(((1-2)^2 + (3-2)^2) / 1) = sqrt(2);
        // bias (−1 + 3) / 2 = 1.
        let s = ErrorStats::of(&[-1.0, 3.0]);
        assert_eq!(s.mean_abs, 2.0);
        assert!((s.std_abs - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(s.mean, 1.0);
        assert_eq!(s.max_abs, 3.0);
        assert_eq!(s.count, 2);
        assert_eq!(ErrorStats::of(&[-4.0]).std_abs, 0.0);
        let empty = ErrorStats::of(&[]);
        assert!(empty.mean_abs.is_nan() && empty.std_abs.is_nan() && empty.count == 0);
    }

    #[test]
    fn centre_errors_split_along_and_across_the_sun() {
        // Sun towards +y on the image: along = dy, across = -dx.
        let axis = image_sun_axis(0.0, 0.6).unwrap();
        let (along, across) = along_across_sun(2.0, 3.0, axis);
        assert!((along - 3.0).abs() < 1e-12 && (across + 2.0).abs() < 1e-12);
        // Sun towards +x: along = dx, across = dy.
        let (along, across) = along_across_sun(2.0, 3.0, image_sun_axis(5.0, 0.0).unwrap());
        assert!((along - 2.0).abs() < 1e-12 && (across - 3.0).abs() < 1e-12);
        assert_eq!(image_sun_axis(0.0, 0.0), None);
    }
}

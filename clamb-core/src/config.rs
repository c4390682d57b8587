//! CLAMB configuration: thresholds, radius scan, binning, opening, body sizes, camera geometry and
//! distortion (paper section 4; defaults from the paper and DESIGN.md's reference scenario).
//!
//! The configuration is a plain struct so the service can change single fields from PUS parameters
//! and call [`ClambConfig::validate`]; it loads from TOML with every field optional (missing fields
//! take the documented default). `ClambConfig::flight()` is the flight preset: 1020 x 1020 binned by
//! 2 to 510 x 510 (padded 512 x 512 in the paper's flight build).
//!
//! Example TOML (all keys optional):
//! ```toml
//! mode = "improved"          # or "paper"
//! target = "didymos"         # or "dimorphos"
//! bright_threshold = 20.0    # 8-bit DN (scaled by 257 for 16-bit images)
//! radius_factor_min = 0.75
//! radius_factor_max = 1.25
//! radius_count = 9
//! binning = 1
//! opening = true
//! [camera]
//! fov_deg = 5.5
//! [camera.distortion]
//! k1 = 0.0
//! [didymos]
//! mean_diameter_m = 765.0
//! equatorial_diameter_m = 850.0
//! ```

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::Target;
use crate::geometry::focal_length_px;

/// Which processing chain runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum ClambMode {
    /// The paper's chain (section 4): every correlation at the working resolution, centre and radius
    /// from the correlation, apparent range from the coarse radius.
    Paper,
    /// Radius scan on a reduced image, then a sub-pixel fit of the sun-facing (sharp) limb at the
    /// working resolution: removes the sphere-circumscribing radius bias and the centre shift along
    /// the sun direction that follows from it.
    #[default]
    Improved,
}

impl ClambMode {
    /// The mode's name in configuration files, on the command line and in JSON.
    pub const fn as_str(self) -> &'static str {
        match self {
            ClambMode::Paper => "paper",
            ClambMode::Improved => "improved",
        }
    }
}

impl std::fmt::Display for ClambMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Brown-Conrady coefficients on normalised coordinates ((u - cx) / f, (v - cy) / f).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct DistortionConfig {
    /// Radial coefficient of r^2.
    pub k1: f64,
    /// Radial coefficient of r^4.
    pub k2: f64,
    /// Radial coefficient of r^6.
    pub k3: f64,
    /// First tangential coefficient.
    pub p1: f64,
    /// Second tangential coefficient.
    pub p2: f64,
}

/// Camera geometry. The focal length follows from the field of view across the image width
/// ([`focal_length_px`]: 10 617 px for 1020 px and 5.5 deg), unless given explicitly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CameraConfig {
    /// Full field of view across the image width, degrees.
    pub fov_deg: f64,
    /// Focal length in full-resolution pixels; `None` derives it from `fov_deg` and the image width.
    pub focal_length_px: Option<f64>,
    /// Principal point in full-resolution pixels; `None` is the image centre ((w - 1) / 2, (h - 1) / 2).
    pub principal_point: Option<[f64; 2]>,
    /// Lens distortion (none by default).
    pub distortion: DistortionConfig,
}

impl Default for CameraConfig {
    fn default() -> Self {
        Self {
            fov_deg: 5.5,
            focal_length_px: None,
            principal_point: None,
            distortion: DistortionConfig::default(),
        }
    }
}

impl CameraConfig {
    /// Focal length in full-resolution pixels for an image `width` pixels wide.
    pub fn focal_length(&self, width: usize) -> f64 {
        self.focal_length_px
            .unwrap_or_else(|| focal_length_px(self.fov_deg, width))
    }

    /// Principal point in full-resolution pixels for a `width` x `height` image.
    pub fn principal(&self, width: usize, height: usize) -> (f64, f64) {
        match self.principal_point {
            Some([x, y]) => (x, y),
            None => ((width as f64 - 1.0) / 2.0, (height as f64 - 1.0) / 2.0),
        }
    }
}

/// Size of a target body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyConfig {
    /// Volume-equivalent (mean) diameter, metres: the truth radius is its half, projected.
    pub mean_diameter_m: f64,
    /// Equatorial (largest) diameter, metres: what the silhouette's major axis shows. Equal to
    /// `mean_diameter_m` for a sphere, in which case the improved chain fits a circle to the limb.
    pub equatorial_diameter_m: f64,
}

impl BodyConfig {
    /// Didymos: 765 m volume-equivalent diameter (DESIGN.md), 850 m across the equator.
    pub const DIDYMOS: Self = Self {
        mean_diameter_m: 765.0,
        equatorial_diameter_m: 850.0,
    };
    /// Dimorphos: 151 m volume-equivalent diameter, 175.5 m across the equator.
    pub const DIMORPHOS: Self = Self {
        mean_diameter_m: 151.0,
        equatorial_diameter_m: 175.5,
    };

    /// A spherical body of `diameter_m`.
    pub fn sphere(diameter_m: f64) -> Self {
        Self {
            mean_diameter_m: diameter_m,
            equatorial_diameter_m: diameter_m,
        }
    }

    /// True when the improved chain treats the body as a sphere (circle fit on the limb).
    pub fn is_spherical(&self) -> bool {
        (self.equatorial_diameter_m - self.mean_diameter_m).abs() <= 1e-9 * self.mean_diameter_m
    }
}

/// All CLAMB settings. Every field has a documented default ([`ClambConfig::default`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClambConfig {
    /// Processing chain (default: improved).
    pub mode: ClambMode,
    /// Which body's size is used for the range (default: Didymos).
    pub target: Target,
    /// A pixel is "bright" above this value, in 8-bit DN (scaled by 257 for 16-bit images). Default 20.
    pub bright_threshold: f64,
    /// Fewer bright pixels than this: the report is flagged `FEW_LIT_PIXELS` (default 50).
    pub min_lit_pixels: u32,
    /// A fraction of saturated pixels above this makes the image unusable (default 0.5).
    pub max_saturated_fraction: f64,
    /// Template radii span `[min, max] * r_coarse` (default 0.75 .. 1.25, the paper's +-25 %):
    /// the lower factor.
    pub radius_factor_min: f64,
    /// The upper factor of the template radii (default 1.25).
    pub radius_factor_max: f64,
    /// Number of template radii (default 9, at least 3).
    pub radius_count: u32,
    /// Block binning of the input before everything else (1 = full resolution, flight preset 2).
    pub binning: u32,
    /// 3 x 3 grey morphological opening (removes bright objects smaller than 3 px). Default on.
    pub opening: bool,
    /// A peak normalised correlation below this flags `LOW_PEAK` (default 0.5).
    pub min_peak_correlation: f64,
    /// Improved chain: side of the square FFT the radius scan runs on; the working image is binned
    /// by the smallest integer factor that fits it with the template reach (default 256).
    pub scan_fft_size: usize,
    /// Improved chain: limb directions are used when the limb's Lambert incidence (limb normal .
    /// sun) is at least this (default 0.35; the terminator side is excluded).
    pub limb_min_incidence: f64,
    /// Improved chain: a limb fit that used less than this fraction of the expected lit limb's
    /// directions flags `LIMB_INCONSISTENT`, which invalidates the result (default 0.3).
    pub min_limb_coverage: f64,
    /// Improved chain: so does a limb fit whose RMS residual exceeds this fraction of the
    /// radius (default 0.03).
    pub max_limb_rms: f64,
    /// The camera's geometry (default: the AFC as the paper gives it).
    pub camera: CameraConfig,
    /// Didymos' size (default [`BodyConfig::DIDYMOS`]).
    pub didymos: BodyConfig,
    /// Dimorphos' size (default [`BodyConfig::DIMORPHOS`]).
    pub dimorphos: BodyConfig,
    /// Improved chain: the centre's model-error floor, a fraction of the radius, added in
    /// quadrature to the limb fit's own sigma (what the fit's residuals cannot show: the body's
    /// shape against the model). Calibrated by `ipu campaign`; see the README for the command.
    pub centre_sigma_floor: f64,
    /// Improved chain: the range's model-error floor, a fraction of the range.
    pub range_sigma_floor: f64,
    /// Improved chain, a rough oblate body of unknown pole, sized by its lit area: the centre's
    /// added uncertainty along the image sun direction, a fraction of the radius (the lit
    /// area's bias moves the fitted outline along the sun).
    pub lit_area_centre_sigma: f64,
    /// The same case: the range's added uncertainty, a fraction of the range.
    pub lit_area_range_sigma: f64,
}

impl Default for ClambConfig {
    fn default() -> Self {
        Self {
            mode: ClambMode::Improved,
            target: Target::Didymos,
            bright_threshold: 20.0,
            min_lit_pixels: 50,
            max_saturated_fraction: 0.5,
            radius_factor_min: 0.75,
            radius_factor_max: 1.25,
            radius_count: 9,
            binning: 1,
            opening: true,
            min_peak_correlation: 0.5,
            scan_fft_size: 256,
            limb_min_incidence: 0.35,
            // On the 1000-frame mutual-events scene (README), border cuts that leave a third of
            // the lit limb still measure the centre within a pixel or two.
            min_limb_coverage: 0.3,
            // On the rough 1000-frame fly-by every fit above 3 % was more than 5 px off (20
            // frames, 71.6 px on average); below it the rough limb's own residuals reach 2.5-3 %.
            max_limb_rms: 0.03,
            camera: CameraConfig::default(),
            didymos: BodyConfig::DIDYMOS,
            dimorphos: BodyConfig::DIMORPHOS,
            // Calibrated on the 1000-frame fly-by told the pole (README, "The uncertainty"):
            // 1-sigma holds about 70 % of the valid centre errors per axis and of the range errors.
            centre_sigma_floor: 0.013,
            range_sigma_floor: 0.012,
            // Calibrated on the same fly-by without the pole: 1-sigma holds about 70 % of the
            // range errors; the centre's, biased along the sun, are 35 % / 85 % / 98 % within 1 /
            // 2 / 3 sigma (a bias is not Gaussian; see the README).
            lit_area_centre_sigma: 0.07,
            lit_area_range_sigma: 0.065,
        }
    }
}

/// Why CLAMB cannot be configured or planned: a configuration value out of its valid range, or
/// an image geometry or calibration it cannot work with.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// A field is outside its valid range (or not finite).
    #[error("{field} = {value} is outside its valid range ({range})")]
    OutOfRange {
        /// The field's TOML path, e.g. `camera.fov_deg`.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Its valid range, in words.
        range: &'static str,
    },
    /// The template radius factors are not in increasing order.
    #[error("radius_factor_min {min} must be below radius_factor_max {max}")]
    RadiusFactorOrder {
        /// `radius_factor_min`.
        min: f64,
        /// `radius_factor_max`.
        max: f64,
    },
    /// The binned image would be smaller than 16 x 16.
    #[error(
        "image {width} x {height} is too small for binning {binning} (needs at least 16 x 16 after binning)"
    )]
    ImageTooSmall {
        /// Image width, pixels.
        width: usize,
        /// Image height, pixels.
        height: usize,
        /// The configured binning.
        binning: u32,
    },
    /// The image is larger than 8192 pixels a side.
    #[error("image {width} x {height} is too large (at most 8192 x 8192)")]
    ImageTooLarge {
        /// Image width, pixels.
        width: usize,
        /// Image height, pixels.
        height: usize,
    },
    /// A calibration matrix has another size than the image.
    #[error("calibration {what} has {actual} values, the image needs {expected}")]
    CalibrationSize {
        /// `bias` or `gain`.
        what: &'static str,
        /// Pixels of the image.
        expected: usize,
        /// Values of the matrix.
        actual: usize,
    },
    /// A calibration matrix holds a NaN or an infinity.
    #[error("calibration {what} value {index} is not finite")]
    CalibrationNotFinite {
        /// `bias` or `gain`.
        what: &'static str,
        /// Row-major index of the first such value.
        index: usize,
    },
    /// A listed bad pixel lies outside the image.
    #[error("bad pixel ({x}, {y}) is outside the {width} x {height} image")]
    BadPixelOutside {
        /// Its column.
        x: usize,
        /// Its row.
        y: usize,
        /// Image width, pixels.
        width: usize,
        /// Image height, pixels.
        height: usize,
    },
    /// The TOML text does not parse as a configuration (the parser's message).
    #[error("TOML: {0}")]
    Toml(String),
}

fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), ConfigError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field,
            value,
            range,
        })
    }
}

impl ClambConfig {
    /// The flight preset: full AFC frames binned by 2 (510 x 510), as the paper's 3 MB flight build.
    pub fn flight() -> Self {
        Self {
            binning: 2,
            ..Self::default()
        }
    }

    /// A named preset: `default` or `flight`.
    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "default" => Some(Self::default()),
            "flight" => Some(Self::flight()),
            _ => None,
        }
    }

    /// Parses TOML (missing keys take their defaults) and validates.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let config: Self = toml::from_str(text).map_err(|e| ConfigError::Toml(e.to_string()))?;
        config.validate()?;
        Ok(config)
    }

    /// The configuration as TOML.
    pub fn to_toml_string(&self) -> String {
        // Serialising a plain struct of numbers, enums and options cannot fail.
        toml::to_string(self).expect("ClambConfig serialises to TOML")
    }

    /// The size of the body named by `target`.
    pub fn body(&self) -> BodyConfig {
        match self.target {
            Target::Didymos => self.didymos,
            Target::Dimorphos => self.dimorphos,
        }
    }

    /// Checks every field; the first violation is returned.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let t = self.bright_threshold;
        check(
            "bright_threshold",
            t,
            (0.0..255.0).contains(&t),
            "0 <= t < 255",
        )?;
        let m = self.min_lit_pixels as f64;
        check("min_lit_pixels", m, m >= 1.0, ">= 1")?;
        let s = self.max_saturated_fraction;
        check(
            "max_saturated_fraction",
            s,
            s > 0.0 && s <= 1.0,
            "0 < f <= 1",
        )?;
        let (lo, hi) = (self.radius_factor_min, self.radius_factor_max);
        check(
            "radius_factor_min",
            lo,
            lo > 0.1 && lo <= 1.0,
            "0.1 < f <= 1",
        )?;
        check(
            "radius_factor_max",
            hi,
            (1.0..=3.0).contains(&hi),
            "1 <= f <= 3",
        )?;
        if lo >= hi {
            return Err(ConfigError::RadiusFactorOrder { min: lo, max: hi });
        }
        let n = self.radius_count as f64;
        check("radius_count", n, (3.0..=64.0).contains(&n), "3 ..= 64")?;
        let b = self.binning as f64;
        check("binning", b, (1.0..=8.0).contains(&b), "1 ..= 8")?;
        let p = self.min_peak_correlation;
        check(
            "min_peak_correlation",
            p,
            (0.0..1.0).contains(&p),
            "0 <= p < 1",
        )?;
        let f = self.scan_fft_size as f64;
        check(
            "scan_fft_size",
            f,
            self.scan_fft_size.is_power_of_two() && (64.0..=1024.0).contains(&f),
            "power of two, 64 ..= 1024",
        )?;
        let w = self.limb_min_incidence;
        check("limb_min_incidence", w, w > 0.0 && w < 1.0, "0 < w < 1")?;
        let r = self.max_limb_rms;
        check("max_limb_rms", r, r > 0.0 && r <= 1.0, "0 < r <= 1")?;
        let c = self.min_limb_coverage;
        check(
            "min_limb_coverage",
            c,
            (0.0..=1.0).contains(&c),
            "0 <= c <= 1",
        )?;
        for (name, floor) in [
            ("centre_sigma_floor", self.centre_sigma_floor),
            ("range_sigma_floor", self.range_sigma_floor),
            ("lit_area_centre_sigma", self.lit_area_centre_sigma),
            ("lit_area_range_sigma", self.lit_area_range_sigma),
        ] {
            check(name, floor, (0.0..1.0).contains(&floor), "0 <= f < 1")?;
        }
        let fov = self.camera.fov_deg;
        check(
            "camera.fov_deg",
            fov,
            fov > 0.01 && fov < 170.0,
            "0.01 < fov < 170",
        )?;
        if let Some(fl) = self.camera.focal_length_px {
            check("camera.focal_length_px", fl, fl > 0.0, "> 0")?;
        }
        if let Some([x, y]) = self.camera.principal_point {
            check("camera.principal_point[0]", x, true, "finite")?;
            check("camera.principal_point[1]", y, true, "finite")?;
        }
        let d = self.camera.distortion;
        for (name, v) in [
            ("camera.distortion.k1", d.k1),
            ("camera.distortion.k2", d.k2),
            ("camera.distortion.k3", d.k3),
            ("camera.distortion.p1", d.p1),
            ("camera.distortion.p2", d.p2),
        ] {
            check(name, v, v.abs() < 1e6, "|c| < 1e6")?;
        }
        for (mean, eq, names) in [
            (
                self.didymos.mean_diameter_m,
                self.didymos.equatorial_diameter_m,
                ("didymos.mean_diameter_m", "didymos.equatorial_diameter_m"),
            ),
            (
                self.dimorphos.mean_diameter_m,
                self.dimorphos.equatorial_diameter_m,
                (
                    "dimorphos.mean_diameter_m",
                    "dimorphos.equatorial_diameter_m",
                ),
            ),
        ] {
            check(names.0, mean, mean > 0.0, "> 0")?;
            check(
                names.1,
                eq,
                eq >= mean && eq <= 2.0 * mean,
                "mean ..= 2 * mean",
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_match_the_paper_geometry() {
        let c = ClambConfig::default();
        c.validate().unwrap();
        let f = c.camera.focal_length(1020);
        assert!((f - 510.0 / 2.75f64.to_radians().tan()).abs() < 1e-9);
        assert!((f - 10_617.0).abs() < 1.0, "f = {f}");
        assert_eq!(c.camera.principal(1020, 1020), (509.5, 509.5));
        assert_eq!(ClambConfig::flight().binning, 2);
    }

    #[test]
    fn toml_round_trip_and_partial_files() {
        let c = ClambConfig::flight();
        let back = ClambConfig::from_toml_str(&c.to_toml_string()).unwrap();
        assert_eq!(back, c);
        let partial = ClambConfig::from_toml_str("mode = \"paper\"\nradius_count = 5\n").unwrap();
        assert_eq!(partial.mode, ClambMode::Paper);
        assert_eq!(partial.radius_count, 5);
        assert_eq!(partial.binning, 1);
        assert!(matches!(
            ClambConfig::from_toml_str("radius_cont = 5"),
            Err(ConfigError::Toml(_))
        ));
    }

    #[test]
    fn validate_names_the_bad_field() {
        let mut c = ClambConfig {
            radius_count: 2,
            ..ClambConfig::default()
        };
        assert!(matches!(
            c.validate(),
            Err(ConfigError::OutOfRange {
                field: "radius_count",
                ..
            })
        ));
        c.radius_count = 9;
        c.radius_factor_min = 1.0;
        c.radius_factor_max = 1.0;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::RadiusFactorOrder { .. })
        ));
        c.radius_factor_min = 0.75;
        c.camera.fov_deg = f64::NAN;
        assert!(matches!(
            c.validate(),
            Err(ConfigError::OutOfRange {
                field: "camera.fov_deg",
                ..
            })
        ));
    }
}

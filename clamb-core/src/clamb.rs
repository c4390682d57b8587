//! The CLAMB pipeline (paper section 4, steps 1-6), in two modes:
//!
//! - **paper**: preprocessing (equation 1, bad pixels, opening, binning); coarse radius from the
//!   bright-pixel count corrected by the Lambert lit fraction `(1 + cos phase) / 2`; apparent range
//!   from the coarse radius; correlation with Lambert spheres at `radius_count` radii spanning
//!   `[radius_factor_min, radius_factor_max] * r_coarse` at the working resolution; `r_best` from
//!   the quadratic of equations (4)-(5); a final correlation at `r_best` gives the centre;
//!   Brown-Conrady correction of the centre.
//! - **improved** (default): the same steps, but the radius scan and final correlation run on the
//!   working image binned to fit a small FFT (`scan_fft_size`), and the result seeds a sub-pixel fit
//!   of the sun-facing limb at the working resolution ([`crate::limb`]): a circle for a spherical
//!   body, an ellipse for an oblate one, whose major axis is the equatorial diameter. Radius
//!   (major axis scaled by mean / equatorial diameter) and range come from that fit (from the lit
//!   area when a free ellipse's limb is rough to more than half a pixel), and so does
//!   the centre, except that for the ellipse its across-sun coordinate comes from the cusps of
//!   the lit region ([`crate::limb::CuspLocator`]). Given the body's spin pole in the camera
//!   frame ([`Clamb::process_with_pole`]), an oblate body's silhouette is known but for its size:
//!   the cusps, its extremes across the sun, size it (unless the limb is smooth enough to size
//!   itself), and the limb gives the centre.
//!
//! Without a sun vector the illumination is estimated from the lit region's moments: the lit
//! region of a Lambert sphere has area `pi r^2 (1 + cos a) / 2` and a width across the sun
//! direction of the full diameter (variance `r^2 / 4`), and its brightness is skewed sunward.
//!
//! Frames: output centre in full-resolution, undistorted pixels (DESIGN.md: origin top-left, x
//! right, y down, centre of pixel (0, 0) at (0.0, 0.0)).

use std::time::{Duration, Instant};

use thiserror::Error;

use crate::CancelToken;
use crate::bodies::BodySeparator;
use crate::calibration::Calibration;
use crate::config::{ClambConfig, ClambMode, ConfigError};
use crate::correlate::{CorrelationEngine, CorrelationPeak, SearchWindow};
use crate::distortion::BrownConrady;
use crate::geometry::Vec3;
use crate::image::GrayImage;
use crate::limb::{BodyLimb, BodyLimbFitter, LimbSearch, LimbSizing};
use crate::peak::best_radius;
use crate::preprocess::{
    OPENING_SCRATCH_ROWS, bad_pixel_replacements, bin_into, calibrate_bin_into, open3x3,
};
use crate::template::SphereTemplate;

bitflags::bitflags! {
    /// Validity flags of a [`ClambReport`]: CLAMB's own bits, from which the service derives the
    /// ICD's TM 220,1 validity bits. Flags in [`ClambFlags::INVALIDATING`] make the result
    /// invalid; the others are information.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
    pub struct ClambFlags: u16 {
        /// Lit pixels touch the image border, or the fitted disc extends outside the image.
        const BODY_AT_BORDER = 1 << 0;
        /// Fewer bright pixels than `min_lit_pixels`.
        const FEW_LIT_PIXELS = 1 << 1;
        /// The quadratic radius fit had no maximum inside the scan; the best sampled radius was
        /// used.
        const RADIUS_FIT_FALLBACK = 1 << 2;
        /// The peak normalised correlation is below `min_peak_correlation`.
        const LOW_PEAK = 1 << 3;
        /// The sun direction was estimated from the image.
        const SUN_ESTIMATED = 1 << 4;
        /// Improved mode: the limb fit failed (too few lit limb points, e.g. near zero phase);
        /// the correlation result is reported.
        const LIMB_FALLBACK = 1 << 5;
        /// Template radii were clamped to what the FFT frame holds without wrap-around.
        const RADIUS_CLAMPED = 1 << 6;
        /// Some pixels are saturated (below the fraction that rejects the image).
        const SATURATED_PIXELS = 1 << 7;
        /// The distortion model could not be inverted at the centre; the distorted centre is
        /// reported.
        const DISTORTION_FAILED = 1 << 8;
        /// The centre lies farther than half a radius outside the bounding box of the bright
        /// pixels: no Lambert sphere lit from any direction has its centre there.
        const CENTRE_OFF_LIT = 1 << 9;
        /// Improved mode: a lit body apart from the target was blanked before measuring it
        /// ([`crate::bodies`]).
        const OTHER_BODY_MASKED = 1 << 10;
        /// Improved chain: the limb fit cannot place the centre: it used less than
        /// `min_limb_coverage` of the expected lit limb's directions (a body mostly cut by the
        /// border, hidden or in shadow), or its RMS residual exceeds `max_limb_rms` of the radius
        /// (a stretch of foreign edge, another body's outline or shadow, dragged it), or nothing
        /// could size a rough limb's silhouette (its cusps or its lit area cut by the border).
        const LIMB_INCONSISTENT = 1 << 11;
    }
}

impl ClambFlags {
    /// Flags that make a result invalid. Not a named flag of its own, so that
    /// [`iter_names`](Self::iter_names) lists single flags only.
    pub const INVALIDATING: Self = Self::BODY_AT_BORDER
        .union(Self::FEW_LIT_PIXELS)
        .union(Self::LOW_PEAK)
        .union(Self::DISTORTION_FAILED)
        .union(Self::CENTRE_OFF_LIT)
        .union(Self::LIMB_INCONSISTENT);
}

/// Everything TM 220,1 needs, plus diagnostics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClambReport {
    /// Validity flags.
    pub flags: ClambFlags,
    /// Body centre x, full-resolution undistorted pixels.
    pub centre_x: f64,
    /// Body centre y, full-resolution undistorted pixels.
    pub centre_y: f64,
    /// Best radius (full-resolution pixels): the paper's `r_best`, or the improved chain's limb radius.
    pub radius_px: f64,
    /// Coarse radius from the bright-pixel count (full-resolution pixels).
    pub coarse_radius_px: f64,
    /// Apparent range to the body centre, metres.
    pub range_m: f64,
    /// Peak normalised correlation of the final correlation (0..1).
    pub peak_correlation: f64,
    /// Wall time of `process`.
    pub elapsed: Duration,
    /// The sun direction used (given, or estimated when `sun_estimated`).
    pub sun: Vec3,
    /// The sun direction was estimated from the image (none was given).
    pub sun_estimated: bool,
    /// The unit spin pole the silhouette was fitted with; `None` when none was given or it was
    /// not used (the paper chain, a spherical body, no limb fit).
    pub pole: Option<Vec3>,
    /// Phase angle of the sun direction used, degrees.
    pub phase_deg: f64,
    /// The chain that ran.
    pub mode: ClambMode,
    /// Binning of the input into the working image (`ClambConfig::binning`; 1 = full
    /// resolution).
    pub binning: u32,
    /// Binning of the working image that the radius scan and the final correlation ran on: 1 in
    /// paper mode; in the improved chain the smallest factor whose image fits the scan FFT (4 to
    /// 6 for a 1020 px frame and the default 256 FFT). The limb fit, when it succeeds, works on
    /// the working image again: see [`binned`](Self::binned).
    pub scan_binning: u32,
    /// Bright pixels counted (working resolution).
    pub lit_pixels: u32,
    /// How good the centre and range are (TM 220,1 revision 1.1): the improved chain's limb fit
    /// computes it; `None` in the paper chain and when the limb fit fell back.
    pub quality: Option<ClambQuality>,
}

/// The uncertainty of a CLAMB measurement, in the report's units (full-resolution pixels,
/// metres). The sigmas are the limb fit's covariance (scaled by its residuals and their
/// correlation along the limb) plus the model-error floors of [`ClambConfig`], which the
/// campaign calibrates (`ipu campaign` reports how often the error lies within 1, 2, 3 sigma).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClambQuality {
    /// 1-sigma uncertainty of the centre's x, pixels.
    pub sigma_x_px: f64,
    /// 1-sigma uncertainty of the centre's y, pixels.
    pub sigma_y_px: f64,
    /// 1-sigma uncertainty of the apparent range, metres.
    pub sigma_range_m: f64,
    /// RMS residual of the limb points the fit kept, pixels.
    pub limb_rms_px: f64,
    /// Fraction (0..1) of the expected lit limb's directions whose edge point the fit used.
    pub limb_coverage: f64,
    /// What set the silhouette's size, and so the range.
    pub sizing: LimbSizing,
}

impl ClambReport {
    /// True when no invalidating flag is set. A body the border cuts is measured from the
    /// limb inside the image when the limb fit ran (`quality` is there): then BODY_AT_BORDER
    /// is information, and the fit's own coverage decides (LIMB_INCONSISTENT). The correlation alone,
    /// a disc template against a cut body, is not a measurement.
    pub fn valid(&self) -> bool {
        let mut invalidating = ClambFlags::INVALIDATING;
        if self.quality.is_some() {
            invalidating.remove(ClambFlags::BODY_AT_BORDER);
        }
        !self.flags.intersects(invalidating)
    }

    /// True when the centre and radius were measured on a binned image: the input was binned
    /// (`binning > 1`), or the improved chain's limb fit failed
    /// ([`ClambFlags::LIMB_FALLBACK`]) and they are the correlation's on the binned scan image.
    /// The improved chain bins its scan image on every frame, but that only seeds the limb
    /// fit, which runs at the working resolution.
    pub fn binned(&self) -> bool {
        self.binning > 1
            || (self.flags.contains(ClambFlags::LIMB_FALLBACK) && self.scan_binning > 1)
    }

    /// Names of the flags set, in bit order (the [`ClambFlags`] constant names).
    pub fn flag_names(&self) -> impl Iterator<Item = &'static str> {
        self.flags.iter_names().map(|(name, _)| name)
    }
}

/// Why no result could be computed. The ground sees these as algorithm failures; their reason
/// codes are the `pus` crate's.
#[derive(Debug, Clone, PartialEq, Error)]
// Exhaustive on purpose: the service maps every variant to an ICD failure reason, and a new
// variant must make that mapping fail to compile rather than fall into a catch-all.
pub enum ClambError {
    /// The image is not the size this instance was planned for.
    #[error("image is {actual_width} x {actual_height}, CLAMB was planned for {width} x {height}")]
    ImageSizeMismatch {
        /// Planned width, pixels.
        width: usize,
        /// Planned height, pixels.
        height: usize,
        /// Width of the image given.
        actual_width: usize,
        /// Height of the image given.
        actual_height: usize,
    },
    /// No pixel is bright: nothing to centre on.
    #[error("blank image: no pixel above the bright threshold {threshold} (maximum {max})")]
    BlankImage {
        /// The brightest preprocessed pixel (working image, full-scale DN).
        max: f64,
        /// The bright threshold in the image's DN.
        threshold: f64,
    },
    /// More pixels are at full scale than `max_saturated_fraction` allows.
    #[error("saturated image: {:.1} % of the pixels are at full scale", fraction * 100.0)]
    SaturatedImage {
        /// The fraction of pixels at full scale.
        fraction: f64,
    },
    /// No template correlates positively with the image.
    #[error("body not found: no template correlates positively with the image")]
    BodyNotFound,
    /// The sun vector given is zero, infinite or NaN.
    #[error("invalid sun vector ({x}, {y}, {z}): must be finite and non-zero")]
    InvalidSunVector {
        /// Its x component.
        x: f64,
        /// Its y component.
        y: f64,
        /// Its z component.
        z: f64,
    },
    /// The pole vector given is zero, infinite or NaN.
    #[error("invalid pole vector ({x}, {y}, {z}): must be finite and non-zero")]
    InvalidPoleVector {
        /// Its x component.
        x: f64,
        /// Its y component.
        y: f64,
        /// Its z component.
        z: f64,
    },
    /// The cancel token was set.
    #[error("cancelled")]
    Cancelled,
}

/// CLAMB planned for one image geometry: FFT plans and all buffers are made here, once.
#[derive(Debug)]
pub struct Clamb {
    config: ClambConfig,
    calibration: Calibration,
    /// Row-major indices of the bad pixels, sorted, and their replacement values per frame.
    bad_indices: Vec<usize>,
    bad_values: Vec<f32>,
    width: usize,
    height: usize,
    binning: usize,
    work_width: usize,
    work_height: usize,
    /// The preprocessed image at the working resolution.
    work: Vec<f32>,
    /// Scratch rows of the streaming opening.
    opening_scratch: Vec<f32>,
    /// Improved mode: tells the target's lit pixels from the other body's.
    bodies: BodySeparator,
    /// Improved mode: the binned scan image (`scan_fft_size^2`); empty in paper mode.
    scan: Vec<f32>,
    engine: CorrelationEngine,
    radii: Vec<f64>,
    scores: Vec<f64>,
    limb: BodyLimbFitter,
    distortion: BrownConrady,
    focal_length: f64,
}

/// Image-plane statistics of the bright pixels.
struct LitStats {
    count: u32,
    at_border: bool,
    max: f32,
    /// Bounding box of the bright pixels (working pixels): x min, x max, y min, y max.
    bounds: [usize; 4],
}

/// The sun direction a frame is processed with.
struct Illumination {
    /// Unit vector from the body towards the Sun, camera frame.
    sun: Vec3,
    /// Estimated from the image (none was given).
    estimated: bool,
    /// Cosine of the phase angle.
    cos_phase: f64,
}

impl Illumination {
    /// The coarse radius (working pixels) from the bright-pixel count: a Lambert sphere's lit
    /// area is `pi r^2 (1 + cos phase) / 2`.
    fn coarse_radius(&self, lit_count: u32) -> f64 {
        let lit_fraction = (0.5 * (1.0 + self.cos_phase)).max(0.05);
        (lit_count as f64 / (std::f64::consts::PI * lit_fraction)).sqrt()
    }
}

/// The image the radius scan correlates, loaded into the engine, and where it searches.
struct ScanImage {
    /// Binning of the working image (1 in paper mode).
    binning: usize,
    width: usize,
    height: usize,
    /// The placements the scan scores.
    window: SearchWindow,
    /// [`ClambFlags::RADIUS_CLAMPED`] when the template radii were clamped.
    flags: ClambFlags,
}

/// The radius scan's result, in scan pixels.
struct ScanResult {
    /// Binning of the working image the scan ran on (1 in paper mode).
    binning: usize,
    /// `r_best`.
    radius: f64,
    /// The final correlation's peak.
    peak: CorrelationPeak,
    /// What the scan raised: radii clamped, the quadratic fit's fallback.
    flags: ClambFlags,
}

/// A body estimate in working pixels.
struct Estimate {
    x: f64,
    y: f64,
    radius: f64,
    /// Apparent range, metres.
    range: f64,
}

impl Clamb {
    /// Plans CLAMB for `width x height` images with identity calibration.
    pub fn new(config: &ClambConfig, width: usize, height: usize) -> Result<Self, ConfigError> {
        Self::with_calibration(config, width, height, Calibration::identity())
    }

    /// Plans CLAMB with calibration data (bias, gain at full resolution; bad pixels).
    pub fn with_calibration(
        config: &ClambConfig,
        width: usize,
        height: usize,
        calibration: Calibration,
    ) -> Result<Self, ConfigError> {
        config.validate()?;
        if width > 8192 || height > 8192 {
            return Err(ConfigError::ImageTooLarge { width, height });
        }
        let binning = config.binning as usize;
        let (work_width, work_height) = (width / binning, height / binning);
        if work_width < 16 || work_height < 16 {
            return Err(ConfigError::ImageTooSmall {
                width,
                height,
                binning: config.binning,
            });
        }
        for (what, matrix) in [("bias", &calibration.bias), ("gain", &calibration.gain)] {
            let Some(m) = matrix else { continue };
            if m.len() != width * height {
                return Err(ConfigError::CalibrationSize {
                    what,
                    expected: width * height,
                    actual: m.len(),
                });
            }
            // Finite calibration keeps the working image free of NaN, which the opening's
            // plain-comparison min and max rely on.
            if let Some(index) = m.iter().position(|v| !v.is_finite()) {
                return Err(ConfigError::CalibrationNotFinite { what, index });
            }
        }
        let mut bad_indices = Vec::with_capacity(calibration.bad_pixels.len());
        for &(x, y) in &calibration.bad_pixels {
            if x >= width || y >= height {
                return Err(ConfigError::BadPixelOutside {
                    x,
                    y,
                    width,
                    height,
                });
            }
            bad_indices.push(y * width + x);
        }
        bad_indices.sort_unstable();
        bad_indices.dedup();
        let largest = work_width.max(work_height);
        let (engine, scan) = match config.mode {
            ClambMode::Paper => {
                // Templates up to the factor-max of a body filling the frame fit without wrap.
                let reach =
                    SphereTemplate::reach_for(0.5 * largest as f64 * config.radius_factor_max);
                let n = (largest + reach).max(2 * reach + 1).next_power_of_two();
                (
                    CorrelationEngine::new(n, work_width, work_height),
                    Vec::new(),
                )
            }
            ClambMode::Improved => {
                let n = config.scan_fft_size;
                (CorrelationEngine::new(n, n, n), vec![0.0; n * n])
            }
        };
        let focal_length = config.camera.focal_length(width);
        let principal = config.camera.principal(width, height);
        let count = config.radius_count as usize;
        Ok(Self {
            bad_values: vec![0.0; bad_indices.len()],
            bad_indices,
            calibration,
            width,
            height,
            binning,
            work_width,
            work_height,
            work: vec![0.0; work_width * work_height],
            opening_scratch: vec![0.0; OPENING_SCRATCH_ROWS * work_width],
            bodies: BodySeparator::new(work_width, work_height),
            scan,
            engine,
            radii: vec![0.0; count],
            scores: vec![0.0; count],
            limb: BodyLimbFitter::new(config.body(), 1440, work_width.max(work_height)),
            distortion: BrownConrady::new(config.camera.distortion, focal_length, principal),
            focal_length,
            config: config.clone(),
        })
    }

    /// The configuration this instance was planned with.
    pub fn config(&self) -> &ClambConfig {
        &self.config
    }

    /// The image size this instance was planned for.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Runs CLAMB on `image`. `sun` is the unit vector from the body towards the Sun in the camera
    /// frame (it is normalised here); `None` estimates it from the image.
    pub fn process(
        &mut self,
        image: &GrayImage,
        sun: Option<Vec3>,
        cancel: &CancelToken,
    ) -> Result<ClambReport, ClambError> {
        self.process_with_pole(image, sun, None, cancel)
    }

    /// [`process`](Self::process), knowing also the target's spin pole in the camera frame
    /// (not necessarily unit; its sign does not matter). For an oblate body the improved chain
    /// then fits the silhouette that pole implies, sized by the cusps (see the module
    /// documentation); the paper chain and a spherical body do not use it.
    ///
    /// The stages, each a method below: the request's checks, saturation, preprocessing, the
    /// lit pixels' statistics, the illumination and the coarse radius, the radius scan and the
    /// final correlation, (improved chain) the limb fit, then the placement checks and the
    /// centre at full resolution.
    pub fn process_with_pole(
        &mut self,
        image: &GrayImage,
        sun: Option<Vec3>,
        pole: Option<Vec3>,
        cancel: &CancelToken,
    ) -> Result<ClambReport, ClambError> {
        let started = Instant::now();
        let (given_sun, pole) = self.check_request(image, sun, pole)?;
        let mut flags = self.saturation_flags(image)?;
        self.preprocess(image);
        let full_scale = image.bit_depth().max_value();
        let threshold = (self.config.bright_threshold * full_scale as f64 / 255.0) as f32;
        if self.config.mode == ClambMode::Improved {
            let separation = self
                .bodies
                .keep_target(&mut self.work, threshold, self.config.target);
            if separation.masked_pixels > 0 {
                flags |= ClambFlags::OTHER_BODY_MASKED;
            }
        }
        let lit = self.lit_stats(threshold);
        flags |= self.lit_flags(&lit, threshold)?;
        let light = self.illumination(given_sun, threshold);
        if light.estimated {
            flags |= ClambFlags::SUN_ESTIMATED;
        }
        let coarse_work = light.coarse_radius(lit.count);
        let scan = self.radius_scan(&lit.bounds, light.sun, coarse_work, cancel)?;
        flags |= scan.flags;
        let mut estimate = self.correlation_estimate(&scan, coarse_work);
        let mut pole_used = None;
        let mut quality = None;
        if self.config.mode == ClambMode::Improved {
            match self.limb_estimate(
                &estimate,
                scan.binning,
                light.sun,
                pole,
                coarse_work,
                threshold,
            ) {
                Some((limb_estimate, limb)) => {
                    let q = self.quality(&limb, &limb_estimate, light.sun);
                    let radius = limb_estimate.radius * self.binning as f64;
                    // A lit area cut by the border sizes nothing.
                    let cut_lit_area = limb.sizing == LimbSizing::LitArea
                        && flags.contains(ClambFlags::BODY_AT_BORDER);
                    if q.limb_coverage < self.config.min_limb_coverage
                        || q.limb_rms_px > self.config.max_limb_rms * radius
                        || limb.rough_curvature
                        || cut_lit_area
                    {
                        flags |= ClambFlags::LIMB_INCONSISTENT;
                    }
                    quality = Some(q);
                    estimate = limb_estimate;
                    pole_used = limb.pole;
                }
                None => flags |= ClambFlags::LIMB_FALLBACK,
            }
        }
        flags |= self.placement_flags(&estimate, &lit.bounds);
        let ((centre_x, centre_y), distortion_flags) = self.full_resolution_centre(&estimate);
        flags |= distortion_flags;
        if scan.peak.score < self.config.min_peak_correlation {
            flags |= ClambFlags::LOW_PEAK;
        }
        let b = self.binning as f64;
        Ok(ClambReport {
            flags,
            centre_x,
            centre_y,
            radius_px: estimate.radius * b,
            coarse_radius_px: coarse_work * b,
            range_m: estimate.range,
            peak_correlation: scan.peak.score,
            elapsed: started.elapsed(),
            sun: light.sun,
            sun_estimated: light.estimated,
            pole: pole_used,
            phase_deg: light.cos_phase.acos().to_degrees(),
            mode: self.config.mode,
            binning: self.binning as u32,
            scan_binning: scan.binning as u32,
            lit_pixels: lit.count,
            quality,
        })
    }

    /// The request's checks, before any work: the image is the planned size, and the sun and
    /// pole, when given, are finite and non-zero. Returns them normalised.
    fn check_request(
        &self,
        image: &GrayImage,
        sun: Option<Vec3>,
        pole: Option<Vec3>,
    ) -> Result<(Option<Vec3>, Option<Vec3>), ClambError> {
        if image.width() != self.width || image.height() != self.height {
            return Err(ClambError::ImageSizeMismatch {
                width: self.width,
                height: self.height,
                actual_width: image.width(),
                actual_height: image.height(),
            });
        }
        let sun = sun
            .map(|s @ Vec3 { x, y, z }| {
                s.normalized()
                    .ok_or(ClambError::InvalidSunVector { x, y, z })
            })
            .transpose()?;
        let pole = pole
            .map(|p @ Vec3 { x, y, z }| {
                p.normalized()
                    .ok_or(ClambError::InvalidPoleVector { x, y, z })
            })
            .transpose()?;
        Ok((sun, pole))
    }

    /// [`ClambFlags::SATURATED_PIXELS`] when some pixels are at full scale; an error when more
    /// than `max_saturated_fraction` of them are.
    fn saturation_flags(&self, image: &GrayImage) -> Result<ClambFlags, ClambError> {
        let full_scale = image.bit_depth().max_value();
        // Counted in u16 lanes over chunks short enough not to overflow them.
        let saturated: usize = image
            .pixels()
            .chunks(u16::MAX as usize)
            .map(|c| c.iter().map(|&p| (p == full_scale) as u16).sum::<u16>() as usize)
            .sum();
        let saturated_fraction = saturated as f64 / image.pixels().len() as f64;
        if saturated_fraction > self.config.max_saturated_fraction {
            return Err(ClambError::SaturatedImage {
                fraction: saturated_fraction,
            });
        }
        Ok(if saturated > 0 {
            ClambFlags::SATURATED_PIXELS
        } else {
            ClambFlags::empty()
        })
    }

    /// The flags the lit pixels raise by themselves (too few, at the border); an error when
    /// there are none.
    fn lit_flags(&self, lit: &LitStats, threshold: f32) -> Result<ClambFlags, ClambError> {
        if lit.count == 0 {
            return Err(ClambError::BlankImage {
                max: lit.max as f64,
                threshold: threshold as f64,
            });
        }
        let mut flags = ClambFlags::empty();
        if lit.count < self.config.min_lit_pixels {
            flags |= ClambFlags::FEW_LIT_PIXELS;
        }
        if lit.at_border {
            flags |= ClambFlags::BODY_AT_BORDER;
        }
        Ok(flags)
    }

    /// The sun direction given, or estimated from the lit pixels (see the module documentation).
    fn illumination(&self, given: Option<Vec3>, threshold: f32) -> Illumination {
        let (sun, estimated) = match given {
            Some(s) => (s, false),
            None => (self.estimate_sun(threshold), true),
        };
        Illumination {
            sun,
            estimated,
            cos_phase: (-sun.z).clamp(-1.0, 1.0),
        }
    }

    /// Paper section 4, steps 3-5: the templates of `radius_count` radii around the coarse
    /// radius (working pixels) correlated with the scan image, `r_best` from the quadratic of
    /// equations (4)-(5), and the final correlation at `r_best`. Checks `cancel` before each
    /// correlation.
    fn radius_scan(
        &mut self,
        lit_bounds: &[usize; 4],
        sun: Vec3,
        coarse_work: f64,
        cancel: &CancelToken,
    ) -> Result<ScanResult, ClambError> {
        let scan = self.load_scan_image(lit_bounds, coarse_work);
        let mut flags = scan.flags;
        for i in 0..self.radii.len() {
            if cancel.is_cancelled() {
                return Err(ClambError::Cancelled);
            }
            self.scores[i] = self
                .correlate_scan(&scan, self.radii[i], sun)
                .map_or(0.0, |p| p.score);
        }
        let (radius, fallback) = best_radius(&self.radii, &self.scores);
        if fallback.is_some() {
            flags |= ClambFlags::RADIUS_FIT_FALLBACK;
        }
        if cancel.is_cancelled() {
            return Err(ClambError::Cancelled);
        }
        let peak = self
            .correlate_scan(&scan, radius, sun)
            .ok_or(ClambError::BodyNotFound)?;
        Ok(ScanResult {
            binning: scan.binning,
            radius,
            peak,
            flags,
        })
    }

    /// Loads the scan image into the correlation engine (the working image in paper mode, its
    /// binned copy in the improved chain), sets the template radii in scan pixels, clamped to
    /// what the FFT frame holds, and the placements the scan searches (every one in paper mode,
    /// those near the lit pixels in the improved chain).
    fn load_scan_image(&mut self, lit_bounds: &[usize; 4], coarse_work: f64) -> ScanImage {
        let (binning, width, height) = match self.config.mode {
            ClambMode::Paper => {
                self.engine
                    .load_image(&self.work, self.work_width, self.work_height);
                (1, self.work_width, self.work_height)
            }
            ClambMode::Improved => {
                let binning = self.bin_for_scan(coarse_work);
                let (w, h) = bin_into(
                    &self.work,
                    self.work_width,
                    self.work_height,
                    binning,
                    &mut self.scan,
                );
                self.engine.load_image(&self.scan[..w * h], w, h);
                (binning, w, h)
            }
        };
        let max_radius = {
            let reach = self.engine.max_reach(width, height);
            // The largest radius whose reach_for() fits.
            ((reach.saturating_sub(3)) as f64 / (1.0 + SphereTemplate::MARGIN)).max(1.0)
        };
        let coarse_scan = coarse_work / binning as f64;
        let count = self.radii.len();
        let (fmin, fmax) = (self.config.radius_factor_min, self.config.radius_factor_max);
        let mut flags = ClambFlags::empty();
        for i in 0..count {
            let f = fmin + (fmax - fmin) * i as f64 / (count - 1) as f64;
            let mut r = (coarse_scan * f).max(1.0);
            if r > max_radius {
                r = max_radius;
                flags |= ClambFlags::RADIUS_CLAMPED;
            }
            self.radii[i] = r;
        }
        let window = match self.config.mode {
            ClambMode::Paper => SearchWindow::whole(width, height),
            ClambMode::Improved => {
                let r_max = self.radii.iter().fold(0.0f64, |m, &r| m.max(r));
                search_window(lit_bounds, binning, r_max)
            }
        };
        ScanImage {
            binning,
            width,
            height,
            window,
            flags,
        }
    }

    /// The correlation peak of the sphere of `radius` (scan pixels) lit from `sun` with the
    /// loaded scan image.
    fn correlate_scan(
        &mut self,
        scan: &ScanImage,
        radius: f64,
        sun: Vec3,
    ) -> Option<CorrelationPeak> {
        let template = SphereTemplate::new(radius, sun);
        let pixels = match self.config.mode {
            ClambMode::Paper => &self.work[..],
            ClambMode::Improved => &self.scan[..scan.width * scan.height],
        };
        self.engine.correlate(pixels, &template, scan.window)
    }

    /// The correlation's result in working pixels, with the range from the coarse radius.
    fn correlation_estimate(&self, scan: &ScanResult, coarse_work: f64) -> Estimate {
        let sb = scan.binning as f64;
        let body = self.config.body();
        Estimate {
            x: (scan.peak.x + 0.5) * sb - 0.5,
            y: (scan.peak.y + 0.5) * sb - 0.5,
            radius: scan.radius * sb,
            range: self.working_focal_length() * 0.5 * body.mean_diameter_m / coarse_work,
        }
    }

    /// Improved chain: the limb fit around the correlation's estimate `seed` (see
    /// [`BodyLimbFitter::fit`]) gives the centre, the radius (the fitted major axis scaled by
    /// mean / equatorial diameter) and the range; also returns the limb. `None` when the limb
    /// fit fails.
    fn limb_estimate(
        &mut self,
        seed: &Estimate,
        scan_binning: usize,
        sun: Vec3,
        pole: Option<Vec3>,
        coarse_work: f64,
        threshold: f32,
    ) -> Option<(Estimate, BodyLimb)> {
        let sb = scan_binning as f64;
        let radius = seed.radius;
        let search = LimbSearch {
            x: seed.x,
            y: seed.y,
            radius,
            inner: 0.4 * radius + 2.0 * sb,
            outer: 0.15 * radius + 2.0 * sb + 2.0,
            sun_x: sun.x,
            sun_y: sun.y,
            min_incidence: self.config.limb_min_incidence,
            bright_threshold: threshold,
        };
        let limb = self.limb.fit(
            &self.work,
            self.work_width,
            self.work_height,
            &search,
            pole,
            coarse_work,
        )?;
        let body = self.config.body();
        let (x, y) = limb.centre();
        let semi_major = limb.fit.semi_major;
        let estimate = Estimate {
            x,
            y,
            radius: semi_major * body.mean_diameter_m / body.equatorial_diameter_m,
            range: self.working_focal_length() * 0.5 * body.equatorial_diameter_m / semi_major,
        };
        Some((estimate, limb))
    }

    /// The uncertainty of the limb estimate `e` in the report's units: the fit's covariance
    /// (working pixels, scaled to full resolution) with the model-error floors added in
    /// quadrature. The range's own part is the semi-major axis' relative variance when the
    /// curvature sized the silhouette; sized by the cusps, it is the floor alone; sized by the
    /// lit area, the lit area's own uncertainty is added, to the range and to the centre along
    /// the image `sun` direction.
    fn quality(&self, limb: &BodyLimb, e: &Estimate, sun: Vec3) -> ClambQuality {
        let c = &self.config;
        let b = self.binning as f64;
        let radius = e.radius * b;
        let fit = &limb.fit;
        let (along_sun, lit_area_range) = match limb.sizing {
            LimbSizing::LitArea => (c.lit_area_centre_sigma * radius, c.lit_area_range_sigma),
            LimbSizing::Curvature | LimbSizing::Cusps => (0.0, 0.0),
        };
        let image_sun = sun.x.hypot(sun.y);
        let (ux, uy) = if image_sun > 0.0 {
            (sun.x / image_sun, sun.y / image_sun)
        } else {
            (0.0, 0.0)
        };
        let floor = c.centre_sigma_floor * radius;
        let sigma = |variance: f64, u: f64| {
            (variance * b * b + floor * floor + (along_sun * u).powi(2)).sqrt()
        };
        let relative_size = match (limb.sizing, fit.semi_major_variance) {
            (LimbSizing::Curvature, Some(v)) => v / (fit.semi_major * fit.semi_major),
            _ => 0.0,
        };
        let range_floor = c.range_sigma_floor;
        ClambQuality {
            sigma_x_px: sigma(fit.centre_covariance[0][0], ux),
            sigma_y_px: sigma(fit.centre_covariance[1][1], uy),
            sigma_range_m: e.range
                * (relative_size + range_floor * range_floor + lit_area_range * lit_area_range)
                    .sqrt(),
            limb_rms_px: fit.rms * b,
            limb_coverage: fit.points_used as f64 / fit.rays.max(1) as f64,
            sizing: limb.sizing,
        }
    }

    /// The flags the estimate's placement raises: the disc extends outside the image, or the
    /// centre lies where no lit Lambert sphere has its centre.
    fn placement_flags(&self, e: &Estimate, lit_bounds: &[usize; 4]) -> ClambFlags {
        let (x, y, radius) = (e.x, e.y, e.radius);
        let mut flags = ClambFlags::empty();
        if x - radius < -0.5
            || y - radius < -0.5
            || x + radius > self.work_width as f64 - 0.5
            || y + radius > self.work_height as f64 - 0.5
        {
            flags |= ClambFlags::BODY_AT_BORDER;
        }
        // The lit region of a Lambert sphere spans its full diameter across the sun direction and
        // reaches at least -cos(phase) r from the centre towards the sun (0.17 r at 100 deg): the
        // centre lies within half a radius of the lit bounding box unless the fit went astray.
        let [x_min, x_max, y_min, y_max] = *lit_bounds;
        let slack = 0.5 * radius + 2.0;
        if x < x_min as f64 - slack
            || x > x_max as f64 + slack
            || y < y_min as f64 - slack
            || y > y_max as f64 + slack
        {
            flags |= ClambFlags::CENTRE_OFF_LIT;
        }
        flags
    }

    /// The estimate's centre in full-resolution pixels, undistorted; the distorted centre and
    /// [`ClambFlags::DISTORTION_FAILED`] when the distortion model cannot be inverted there.
    fn full_resolution_centre(&self, e: &Estimate) -> ((f64, f64), ClambFlags) {
        let b = self.binning as f64;
        let (xd, yd) = ((e.x + 0.5) * b - 0.5, (e.y + 0.5) * b - 0.5);
        match self.distortion.undistort(xd, yd) {
            Some(centre) => (centre, ClambFlags::empty()),
            None => ((xd, yd), ClambFlags::DISTORTION_FAILED),
        }
    }

    /// The focal length in working pixels.
    fn working_focal_length(&self) -> f64 {
        self.focal_length / self.binning as f64
    }

    /// The smallest integer binning of the working image whose scan image and largest template
    /// fit the scan FFT without wrap-around.
    fn bin_for_scan(&self, coarse_work: f64) -> usize {
        let n = self.engine.size();
        let largest = self.work_width.max(self.work_height);
        let r_max = coarse_work * self.config.radius_factor_max;
        let mut b = (largest.div_ceil(n)).max(1);
        loop {
            let (w, h) = (self.work_width / b, self.work_height / b);
            let reach = SphereTemplate::reach_for(r_max / b as f64);
            if (w < 8 || h < 8) || self.engine.fits(w, h, reach) {
                return b;
            }
            b += 1;
        }
    }

    /// Equation (1) and the bad-pixel correction at full resolution, streamed into the working
    /// image with the configured binning, then the opening (at the working resolution).
    fn preprocess(&mut self, image: &GrayImage) {
        bad_pixel_replacements(
            image,
            &self.calibration,
            &self.bad_indices,
            &mut self.bad_values,
        );
        calibrate_bin_into(
            image,
            &self.calibration,
            &self.bad_indices,
            &self.bad_values,
            self.binning,
            &mut self.work,
        );
        if self.config.opening {
            open3x3(
                &mut self.work,
                self.work_width,
                self.work_height,
                &mut self.opening_scratch,
            );
        }
    }

    /// Row by row: the row maximum as independent lane maxima and the lit count as a branch-free
    /// sum (both vectorise), then the first and last lit pixel only on rows that have one.
    fn lit_stats(&self, threshold: f32) -> LitStats {
        const LANES: usize = 8;
        let (w, h) = (self.work_width, self.work_height);
        let mut count = 0u32;
        let mut at_border = false;
        let mut lanes = [f32::MIN; LANES];
        let mut bounds = [usize::MAX, 0, usize::MAX, 0];
        for (y, row) in self.work.chunks_exact(w).enumerate() {
            let mut chunks = row.chunks_exact(LANES);
            for chunk in &mut chunks {
                for (m, &v) in lanes.iter_mut().zip(chunk) {
                    *m = m.max(v);
                }
            }
            for (m, &v) in lanes.iter_mut().zip(chunks.remainder()) {
                *m = m.max(v);
            }
            let lit = row.iter().map(|&v| (v > threshold) as u32).sum::<u32>();
            if lit == 0 {
                continue;
            }
            count += lit;
            let first = row.iter().position(|&v| v > threshold).unwrap_or(0);
            let last = row.iter().rposition(|&v| v > threshold).unwrap_or(w - 1);
            at_border |= y == 0 || y + 1 == h || first == 0 || last + 1 == w;
            bounds = [
                bounds[0].min(first),
                bounds[1].max(last),
                bounds[2].min(y),
                bounds[3].max(y),
            ];
        }
        LitStats {
            count,
            at_border,
            max: lanes.iter().fold(f32::MIN, |m, &v| m.max(v)),
            bounds,
        }
    }

    /// Illumination from the lit region's moments (see the module documentation). A first pass
    /// finds the lit centroid; the second keeps only lit pixels within 1.6 radii of it (a radius
    /// from the lit count at 90 deg phase), so that a second body farther away does not count.
    fn estimate_sun(&self, threshold: f32) -> Vec3 {
        let all = self.lit_moments(threshold, None);
        let reach = 1.6 * (2.0 * all.n / std::f64::consts::PI).sqrt();
        let m = self.lit_moments(threshold, Some((all.mx, all.my, reach)));
        let mean = 0.5 * (m.cxx + m.cyy);
        let spread = (0.25 * (m.cxx - m.cyy).powi(2) + m.cxy * m.cxy).sqrt();
        let major = mean + spread;
        // Eigenvector of the minor eigenvalue: the sun axis.
        let minor = mean - spread;
        let (mut ex, mut ey) = if m.cxy.abs() > 1e-12 {
            (minor - m.cyy, m.cxy)
        } else if m.cxx <= m.cyy {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        let norm = ex.hypot(ey);
        ex /= norm;
        ey /= norm;
        if (m.bx - m.mx) * ex + (m.by - m.my) * ey < 0.0 {
            ex = -ex;
            ey = -ey;
        }
        let radius2 = 4.0 * major;
        let cos_phase = (2.0 * m.n / (std::f64::consts::PI * radius2) - 1.0).clamp(-1.0, 1.0);
        let sin_phase = (1.0 - cos_phase * cos_phase).sqrt();
        Vec3::new(sin_phase * ex, sin_phase * ey, -cos_phase)
    }

    /// Count, centroid, covariance and brightness centroid of the lit pixels, optionally only
    /// those within `(x, y, radius)`.
    fn lit_moments(&self, threshold: f32, within: Option<(f64, f64, f64)>) -> Moments {
        let w = self.work_width;
        let (mut n, mut sx, mut sy, mut sxx, mut syy, mut sxy) = (0.0f64, 0.0, 0.0, 0.0, 0.0, 0.0);
        let (mut bw, mut bx, mut by) = (0.0f64, 0.0, 0.0);
        for (y, row) in self.work.chunks_exact(w).enumerate() {
            let yf = y as f64;
            for (x, &v) in row.iter().enumerate() {
                let xf = x as f64;
                if v <= threshold || within.is_some_and(|(cx, cy, r)| (xf - cx).hypot(yf - cy) > r)
                {
                    continue;
                }
                n += 1.0;
                sx += xf;
                sy += yf;
                sxx += xf * xf;
                syy += yf * yf;
                sxy += xf * yf;
                let v = v as f64;
                bw += v;
                bx += v * xf;
                by += v * yf;
            }
        }
        let n = n.max(1.0);
        let (mx, my) = (sx / n, sy / n);
        Moments {
            n,
            mx,
            my,
            cxx: sxx / n - mx * mx,
            cyy: syy / n - my * my,
            cxy: sxy / n - mx * my,
            bx: bx / bw.max(1e-30),
            by: by / bw.max(1e-30),
        }
    }
}

/// The scan placements where a sphere centre can lie: the bright pixels' bounding box (working
/// pixels, `[x min, x max, y min, y max]`) in scan pixels, widened by the slack of
/// [`ClambFlags::CENTRE_OFF_LIT`] for the largest scanned radius plus a pixel for the sub-pixel
/// peak. Outside it a centre would be flagged invalid anyway, so the scan spends nothing there.
fn search_window(bounds: &[usize; 4], scan_binning: usize, max_radius_scan: f64) -> SearchWindow {
    let sb = scan_binning as f64;
    let slack = 0.5 * max_radius_scan + 3.0;
    let low = |v: usize| ((v as f64 + 0.5) / sb - 0.5 - slack).floor().max(0.0) as usize;
    let high = |v: usize| ((v as f64 + 0.5) / sb - 0.5 + slack).ceil().max(0.0) as usize + 1;
    SearchWindow {
        x0: low(bounds[0]),
        x1: high(bounds[1]),
        y0: low(bounds[2]),
        y1: high(bounds[3]),
    }
}

struct Moments {
    n: f64,
    mx: f64,
    my: f64,
    cxx: f64,
    cyy: f64,
    cxy: f64,
    bx: f64,
    by: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_keep_their_bits_and_names() {
        // The bits TM 220,1 consumers and stored campaign outputs have seen since the first build.
        assert_eq!(ClambFlags::BODY_AT_BORDER.bits(), 0x0001);
        assert_eq!(ClambFlags::CENTRE_OFF_LIT.bits(), 0x0200);
        assert_eq!(ClambFlags::OTHER_BODY_MASKED.bits(), 0x0400);
        assert_eq!(ClambFlags::LIMB_INCONSISTENT.bits(), 0x0800);
        assert_eq!(ClambFlags::all().bits(), 0x0fff);
        assert_eq!(ClambFlags::INVALIDATING.bits(), 0x0b0b);
        let names: Vec<&str> = ClambFlags::INVALIDATING
            .iter_names()
            .map(|(name, _)| name)
            .collect();
        assert_eq!(
            names,
            [
                "BODY_AT_BORDER",
                "FEW_LIT_PIXELS",
                "LOW_PEAK",
                "DISTORTION_FAILED",
                "CENTRE_OFF_LIT",
                "LIMB_INCONSISTENT"
            ]
        );
        assert_eq!(
            ClambFlags::from_name("SUN_ESTIMATED"),
            Some(ClambFlags::SUN_ESTIMATED)
        );
    }
}

//! The IP-SW entry point (paper, section 2: one image-processing software behind which the three
//! techniques sit). An [`IpswRequest`] names the algorithm, the target, the illumination and the
//! settings; [`Ipsw::process`] runs it on plans it keeps across requests and answers with the
//! algorithm's report ([`IpswReport`]) or a typed error ([`IpswError`]).
//!
//! Every caller goes through it: the IPU service maps a PUS request to an [`IpswRequest`] and the
//! report back to TM, the ground tools map their files and scenes; none of them dispatches on the
//! algorithm or caches a plan itself.
//!
//! Plans: [`Ipsw`] holds at most one [`Clamb`], one [`CobProcessor`] and one [`KltTracker`], each
//! with its FFT plans and buffers, and makes a new one only when the image size or that
//! algorithm's settings differ from the last request's (the old plan is dropped first, so two
//! never hold memory at once). A request on an unchanged plan allocates nothing.
//!
//! Calibration: CLAMB applies all of it (bias, gain, defective pixels). KLT sees the images with
//! the defective pixels replaced by the median of their good 8-neighbours (as CLAMB's
//! preprocessing does), when every listed pixel is inside the images: a hot or cold pixel is a
//! sharp corner fixed to the detector, which the tracker would select and follow at zero motion.
//! The corrected copies live in buffers kept across requests. The centre of brightness runs on
//! the image as given.
//!
//! The camera: `settings.clamb.camera` is the camera of every algorithm. The centre of brightness
//! takes its focal length from it ([`CameraConfig::focal_length`](crate::config::CameraConfig::focal_length)),
//! in place of its own `focal_length_px`.
//!
//! ```
//! use clamb_core::cob::CobFlags;
//! use clamb_core::{Algorithm, CancelToken, GrayImage, Ipsw, IpswReport, IpswRequest};
//! use clamb_core::{IpswSettings, Target, Vec3};
//!
//! let settings = IpswSettings::default();
//! let mut ipsw = Ipsw::new();
//! let dark = GrayImage::from_u8(64, 64, &[0; 64 * 64]).unwrap();
//! let mut request = IpswRequest::new(Algorithm::CentreOfBrightness, Target::Didymos, &dark, &settings);
//! request.sun = Some(Vec3::new(0.0, 1.0, 0.0));
//! match ipsw.process(&request, &CancelToken::new()) {
//!     Ok(IpswReport::Cob(report)) => assert!(report.flags.contains(CobFlags::NOTHING_FOUND)),
//!     other => panic!("{other:?}"),
//! }
//! ```
//!
//! Adding an algorithm: a variant of [`Algorithm`] (with its name in [`Algorithm::as_str`]), its
//! settings in [`IpswSettings`], its plan in [`Ipsw`], its report in [`IpswReport`] (and the
//! report's accessors), its errors in [`IpswError`], and one arm in [`Ipsw::process`]. The
//! service then needs its PUS code and TM report, the tools its output.

use std::time::Duration;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::cob::{CobConfig, CobError, CobProcessor, CobReport};
use crate::config::{ClambConfig, ConfigError};
use crate::klt::{KltConfig, KltError, KltReport, KltTracker};
use crate::{
    Algorithm, Calibration, CancelToken, Clamb, ClambError, ClambReport, GrayImage, Target, Vec3,
};

/// Every algorithm's settings, as one request runs with them.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IpswSettings {
    /// CLAMB, and the camera of every algorithm. Its `target` is replaced by the request's.
    pub clamb: ClambConfig,
    /// The centre of brightness. Its `focal_length_px` is replaced by the camera's.
    pub cob: CobConfig,
    /// The KLT tracker.
    pub klt: KltConfig,
}

/// One process-image request.
#[derive(Debug, Clone, Copy)]
pub struct IpswRequest<'a> {
    /// The algorithm to run.
    pub algorithm: Algorithm,
    /// The body sought: CLAMB's body size, the centre of brightness's body (the other one is
    /// masked). KLT does not use it.
    pub target: Target,
    /// The image to process (KLT: the current image).
    pub image: &'a GrayImage,
    /// KLT: the reference image the current one is tracked from. Required by KLT, unused by
    /// the others.
    pub reference: Option<&'a GrayImage>,
    /// The unit vector from the target towards the Sun in the camera frame (normalised by the
    /// algorithms). CLAMB without it estimates the illumination; the centre of brightness
    /// without it applies no phase correction. KLT does not use it.
    pub sun: Option<Vec3>,
    /// CLAMB: the target's spin pole in the camera frame (either sign; see
    /// [`Clamb::process_with_pole`]). The others do not use it.
    pub pole: Option<Vec3>,
    /// Centre of brightness: the target's predicted pixel position (x, y), which picks the body
    /// nearest to it. The others do not use it.
    pub predicted: Option<(f64, f64)>,
    /// The settings the request runs with.
    pub settings: &'a IpswSettings,
}

impl<'a> IpswRequest<'a> {
    /// A request for `algorithm` on `target` in `image`, with no reference, sun, pole or
    /// predicted position (set the fields that apply).
    pub fn new(
        algorithm: Algorithm,
        target: Target,
        image: &'a GrayImage,
        settings: &'a IpswSettings,
    ) -> Self {
        Self {
            algorithm,
            target,
            image,
            reference: None,
            sun: None,
            pole: None,
            predicted: None,
            settings,
        }
    }
}

/// The result of one request: the report of the algorithm that ran.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum IpswReport<'a> {
    /// CLAMB's report (TM 220,1 and diagnostics).
    Clamb(ClambReport),
    /// The centre of brightness's report (TM 220,2 and diagnostics).
    Cob(CobReport),
    /// KLT's report (TM 220,3). Its features are the tracker's, borrowed from the [`Ipsw`]
    /// until its next request: map or copy them before.
    Klt(KltReport<'a>),
}

impl IpswReport<'_> {
    /// The algorithm that made this report.
    pub fn algorithm(&self) -> Algorithm {
        match self {
            IpswReport::Clamb(_) => Algorithm::Clamb,
            IpswReport::Cob(_) => Algorithm::CentreOfBrightness,
            IpswReport::Klt(_) => Algorithm::Klt,
        }
    }

    /// True when the algorithm's result is usable (CLAMB: no invalidating flag; the others:
    /// their `VALID` flag).
    pub fn valid(&self) -> bool {
        match self {
            IpswReport::Clamb(r) => r.valid(),
            IpswReport::Cob(r) => r.flags.contains(crate::cob::CobFlags::VALID),
            IpswReport::Klt(r) => r.flags.contains(crate::klt::KltFlags::VALID),
        }
    }

    /// The algorithm's flags as bits (of [`ClambFlags`](crate::ClambFlags),
    /// [`CobFlags`](crate::cob::CobFlags) or [`KltFlags`](crate::klt::KltFlags)).
    pub fn flag_bits(&self) -> u16 {
        match self {
            IpswReport::Clamb(r) => r.flags.bits(),
            IpswReport::Cob(r) => r.flags.bits(),
            IpswReport::Klt(r) => r.flags.bits(),
        }
    }

    /// The names of the flags set, in bit order: the flags types' constant names.
    pub fn flag_names(&self) -> impl Iterator<Item = &'static str> {
        let (clamb, cob, klt) = match self {
            IpswReport::Clamb(r) => (Some(r.flags), None, None),
            IpswReport::Cob(r) => (None, Some(r.flags), None),
            IpswReport::Klt(r) => (None, None, Some(r.flags)),
        };
        // One of the three is set; the flags types differ, so each has its own iterator.
        let clamb = clamb.into_iter().flat_map(|f| f.iter_names());
        let cob = cob.into_iter().flat_map(|f| f.iter_names());
        let klt = klt.into_iter().flat_map(|f| f.iter_names());
        clamb
            .map(|(name, _)| name)
            .chain(cob.map(|(name, _)| name))
            .chain(klt.map(|(name, _)| name))
    }

    /// The algorithm's wall time on this request.
    pub fn elapsed(&self) -> Duration {
        match self {
            IpswReport::Clamb(r) => r.elapsed,
            IpswReport::Cob(r) => r.elapsed,
            IpswReport::Klt(r) => r.elapsed,
        }
    }
}

/// Why a request gave no report. Nothing else changes: the next request runs as if this one had
/// not been made (a plan that could not be made is made again when asked).
#[derive(Debug, PartialEq, Error)]
// Exhaustive on purpose: the service maps every variant to an ICD failure reason, and a new
// variant must make that mapping fail to compile rather than fall into a catch-all.
pub enum IpswError {
    /// The cancel token was set, before the request or during it. (The algorithms' own
    /// `Cancelled` errors come out as this.)
    #[error("cancelled")]
    Cancelled,
    /// A KLT request without a reference image.
    #[error("KLT needs a reference image")]
    NoReference,
    /// CLAMB cannot be planned with these settings for this image (and calibration).
    #[error("CLAMB cannot be planned: {0}")]
    ClambPlan(ConfigError),
    /// CLAMB found no result.
    #[error(transparent)]
    Clamb(ClambError),
    /// The centre of brightness could not be planned or found no result.
    #[error(transparent)]
    Cob(CobError),
    /// KLT could not be planned or could not track.
    #[error(transparent)]
    Klt(KltError),
}

impl From<ClambError> for IpswError {
    fn from(e: ClambError) -> Self {
        match e {
            ClambError::Cancelled => IpswError::Cancelled,
            e => IpswError::Clamb(e),
        }
    }
}

impl From<CobError> for IpswError {
    fn from(e: CobError) -> Self {
        match e {
            CobError::Cancelled => IpswError::Cancelled,
            e => IpswError::Cob(e),
        }
    }
}

impl From<KltError> for IpswError {
    fn from(e: KltError) -> Self {
        match e {
            KltError::Cancelled => IpswError::Cancelled,
            e => IpswError::Klt(e),
        }
    }
}

/// The IP-SW: runs requests, keeping each algorithm's plan while the image size and its settings
/// stay the same (see the module documentation).
#[derive(Debug, Default)]
pub struct Ipsw {
    /// CLAMB's calibration data, for every CLAMB plan.
    calibration: Calibration,
    clamb: Option<Clamb>,
    cob: Option<CobProcessor>,
    klt: Option<KltTracker>,
    /// KLT's defect-corrected copies of the reference and current images.
    klt_defects: DefectScratch,
}

/// The defective pixels as sorted row-major indices for one image size, and the buffers the
/// corrected images are made in (rebuilt only when the size changes).
#[derive(Debug, Default)]
struct DefectScratch {
    size: (usize, usize),
    /// Every listed pixel is inside images of `size`.
    inside: bool,
    sorted_bad: Vec<usize>,
    replacements: Vec<f32>,
    buffers: [Vec<u16>; 2],
}

impl DefectScratch {
    /// Readies the indices of `bad_pixels` for `width` x `height` images; false when there are
    /// none or one is outside.
    fn prepare(&mut self, bad_pixels: &[(usize, usize)], width: usize, height: usize) -> bool {
        if self.size != (width, height) {
            self.size = (width, height);
            self.inside = bad_pixels.iter().all(|&(x, y)| x < width && y < height);
            self.sorted_bad = bad_pixels.iter().map(|&(x, y)| y * width + x).collect();
            self.sorted_bad.sort_unstable();
            self.sorted_bad.dedup();
            self.replacements = vec![0.0; self.sorted_bad.len()];
        }
        self.inside && !self.sorted_bad.is_empty()
    }

    /// `image` (of the prepared size) with the defective pixels replaced, in buffer `slot`.
    fn corrected(&mut self, slot: usize, image: &GrayImage) -> Option<GrayImage> {
        let (w, h) = (image.width(), image.height());
        // Neighbours as they are: KLT takes no bias or gain.
        crate::preprocess::bad_pixel_replacements(
            image,
            &Calibration::identity(),
            &self.sorted_bad,
            &mut self.replacements,
        );
        let mut pixels = std::mem::take(&mut self.buffers[slot]);
        pixels.clear();
        pixels.extend_from_slice(image.pixels());
        for (&index, &value) in self.sorted_bad.iter().zip(&self.replacements) {
            pixels[index] = value.round() as u16;
        }
        GrayImage::new(w, h, image.bit_depth(), pixels).ok()
    }

    /// Takes an image's buffer back for the next request.
    fn keep(&mut self, slot: usize, image: Option<GrayImage>) {
        if let Some(image) = image {
            self.buffers[slot] = image.into_pixels();
        }
    }
}

impl Ipsw {
    /// An IP-SW without calibration data (the identity: no bias, unit gain, no bad pixels).
    pub fn new() -> Self {
        Self::default()
    }

    /// An IP-SW whose CLAMB preprocessing applies `calibration` (at full resolution: CLAMB
    /// requests on images of another size fail with [`IpswError::ClambPlan`]) and whose KLT
    /// replaces its defective pixels (see the module documentation). The centre of brightness
    /// runs on the images as given.
    pub fn with_calibration(calibration: Calibration) -> Self {
        Self {
            calibration,
            ..Self::default()
        }
    }

    /// Runs `request`. `cancel` is checked first and between the algorithms' stages.
    pub fn process(
        &mut self,
        request: &IpswRequest<'_>,
        cancel: &CancelToken,
    ) -> Result<IpswReport<'_>, IpswError> {
        if cancel.is_cancelled() {
            return Err(IpswError::Cancelled);
        }
        match request.algorithm {
            Algorithm::Clamb => self.clamb(request, cancel).map(IpswReport::Clamb),
            Algorithm::CentreOfBrightness => self.cob(request, cancel).map(IpswReport::Cob),
            Algorithm::Klt => self.klt(request, cancel).map(IpswReport::Klt),
        }
    }

    fn clamb(
        &mut self,
        request: &IpswRequest<'_>,
        cancel: &CancelToken,
    ) -> Result<ClambReport, IpswError> {
        let (width, height) = (request.image.width(), request.image.height());
        let config = ClambConfig {
            target: request.target,
            ..request.settings.clamb.clone()
        };
        let calibration = &self.calibration;
        let clamb = planned(
            &mut self.clamb,
            |c| c.config() == &config && c.size() == (width, height),
            || {
                Clamb::with_calibration(&config, width, height, calibration.clone())
                    .map_err(IpswError::ClambPlan)
            },
        )?;
        Ok(clamb.process_with_pole(request.image, request.sun, request.pole, cancel)?)
    }

    fn cob(
        &mut self,
        request: &IpswRequest<'_>,
        cancel: &CancelToken,
    ) -> Result<CobReport, IpswError> {
        let (width, height) = (request.image.width(), request.image.height());
        let config = CobConfig {
            focal_length_px: request.settings.clamb.camera.focal_length(width),
            ..request.settings.cob.clone()
        };
        let cob = planned(
            &mut self.cob,
            |c| c.config() == &config && c.size() == (width, height),
            || CobProcessor::new(width, height, config.clone()),
        )?;
        let report = cob.process(
            request.image,
            request.sun,
            request.target,
            request.predicted,
            cancel,
        )?;
        Ok(report)
    }

    fn klt(
        &mut self,
        request: &IpswRequest<'_>,
        cancel: &CancelToken,
    ) -> Result<KltReport<'_>, IpswError> {
        let reference = request.reference.ok_or(IpswError::NoReference)?;
        let (width, height) = (request.image.width(), request.image.height());
        let config = &request.settings.klt;
        let klt = planned(
            &mut self.klt,
            |k| k.config() == config && k.size() == (width, height),
            || KltTracker::new(width, height, config.clone()),
        )?;
        let defects = &mut self.klt_defects;
        let correct = (reference.width(), reference.height()) == (width, height)
            && defects.prepare(&self.calibration.bad_pixels, width, height);
        let fixed_reference = correct.then(|| defects.corrected(0, reference)).flatten();
        let fixed_current = correct
            .then(|| defects.corrected(1, request.image))
            .flatten();
        let report = klt.process(
            fixed_reference.as_ref().unwrap_or(reference),
            fixed_current.as_ref().unwrap_or(request.image),
            cancel,
        );
        defects.keep(0, fixed_reference);
        defects.keep(1, fixed_current);
        Ok(report?)
    }
}

/// The plan in `slot` when `fits` accepts it, else a new one from `plan`. The old plan is
/// dropped before the new one is made, so that two plans never hold memory at once; when
/// planning fails the slot stays empty.
fn planned<P, E>(
    slot: &mut Option<P>,
    fits: impl FnOnce(&P) -> bool,
    plan: impl FnOnce() -> Result<P, E>,
) -> Result<&mut P, E> {
    if slot.as_ref().is_some_and(|p| !fits(p)) {
        *slot = None;
    }
    match slot {
        Some(p) => Ok(p),
        None => Ok(slot.insert(plan()?)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_read_from_partial_toml() {
        let settings: IpswSettings =
            toml::from_str("[clamb]\nbinning = 2\n[klt]\nmax_features = 50\n").unwrap();
        assert_eq!(settings.clamb, ClambConfig::flight());
        assert_eq!(settings.cob, CobConfig::default());
        assert_eq!(settings.klt.max_features, 50);
        assert_eq!(
            settings.klt,
            KltConfig {
                max_features: 50,
                ..KltConfig::default()
            }
        );
        assert!(toml::from_str::<IpswSettings>("[kl]\nmax_features = 50\n").is_err());
    }
}

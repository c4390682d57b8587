//! What the processing worker runs: a process-image request with its images and the algorithm
//! settings in force when it was accepted, and the failures it can end with.

use std::sync::Arc;

use clamb_core::clamb::{ClambError, ClambFlags};
use clamb_core::cob::{CobError, CobFlags};
use clamb_core::config::{BodyConfig, ClambConfig, DistortionConfig};
use clamb_core::klt::{KltError, KltFlags};
use clamb_core::{
    Calibration, CancelToken, GrayImage, Ipsw, IpswError, IpswReport, IpswRequest, IpswSettings,
    Vec3,
};
use pus::ids::{Algorithm, AlgorithmReason, Target};
use pus::params::Parameters;
use pus::tm::{KltFeature, MAX_KLT_FEATURES, TmReport, Validity};

use crate::worker::Processor;

/// A process-image request, ready for the worker (images resolved from the store at acceptance, so
/// a later delete or replace does not change what runs).
#[derive(Debug, Clone)]
pub struct ProcessJob {
    /// The image's ID (its report names it).
    pub image_id: u16,
    /// The image.
    pub image: Arc<GrayImage>,
    /// KLT only: the reference image and its ID.
    pub reference: Option<(u16, Arc<GrayImage>)>,
    /// The algorithm to run.
    pub algorithm: Algorithm,
    /// The body to measure.
    pub target: Target,
    /// Unit vector from the target towards the Sun in the camera frame; `None`: estimate it.
    pub sun: Option<Vec3>,
    /// The algorithm parameters at acceptance: a later 20,3 applies to later requests only.
    pub parameters: Arc<Parameters>,
}

/// Why a request did not produce a report.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ProcessFailure {
    /// The cancel token was set (abort, deadline, shutdown).
    #[error("cancelled")]
    Cancelled,
    /// The algorithm could not compute a result, for `reason` (docs/icd.md, section 3.2).
    #[error("algorithm failure: {reason}")]
    Algorithm {
        /// Why, as the ground sees it.
        reason: AlgorithmReason,
    },
}

/// A processor's result: the 220,x report.
pub type ProcessOutcome = Result<TmReport, ProcessFailure>;

/// The IP-SW on the worker thread: maps each PUS request to a [`clamb_core::IpswRequest`] and its
/// report back to TM, and nothing else. The algorithms, their dispatch and their plans are
/// `clamb_core::Ipsw`'s.
pub struct IpswProcessor {
    /// The settings PUS parameters do not cover (CLAMB mode, scan size, limb settings, the
    /// centre-of-brightness segmentation, the KLT tracker), from the service configuration.
    base: IpswSettings,
    ipsw: Ipsw,
}

impl IpswProcessor {
    /// A processor whose requests run with `base`, their PUS parameters applied
    /// ([`request_settings`]), CLAMB's preprocessing applying `calibration` (the identity for
    /// none).
    pub fn new(base: IpswSettings, calibration: Calibration) -> Self {
        Self {
            base,
            ipsw: Ipsw::with_calibration(calibration),
        }
    }
}

impl Processor for IpswProcessor {
    type Request = ProcessJob;
    type Report = TmReport;
    type Error = ProcessFailure;

    fn process(&mut self, job: &ProcessJob, cancel: &CancelToken) -> ProcessOutcome {
        let settings = request_settings(&self.base, &job.parameters);
        let mut request = IpswRequest::new(
            ipsw_algorithm(job.algorithm),
            ipsw_target(job.target),
            &job.image,
            &settings,
        );
        request.sun = job.sun;
        request.pole = job
            .parameters
            .target_pole()
            .map(|[x, y, z]| Vec3::new(f64::from(x), f64::from(y), f64::from(z)));
        request.reference = job.reference.as_ref().map(|(_, image)| &**image);
        let reference_id = job.reference.as_ref().map_or(0, |(id, _)| *id);
        let report = self.ipsw.process(&request, cancel).map_err(failure)?;
        Ok(tm_report(job.image_id, reference_id, &report, &settings))
    }
}

/// The algorithm a PUS request names, as the IP-SW knows it (the one conversion between the
/// wire's enums and the algorithms').
pub fn ipsw_algorithm(algorithm: Algorithm) -> clamb_core::Algorithm {
    match algorithm {
        Algorithm::Clamb => clamb_core::Algorithm::Clamb,
        Algorithm::CentreOfBrightness => clamb_core::Algorithm::CentreOfBrightness,
        Algorithm::Klt => clamb_core::Algorithm::Klt,
    }
}

/// The PUS code of an IP-SW algorithm (what a ground tool puts in its TC 8,1).
pub fn pus_algorithm(algorithm: clamb_core::Algorithm) -> Algorithm {
    match algorithm {
        clamb_core::Algorithm::Clamb => Algorithm::Clamb,
        clamb_core::Algorithm::CentreOfBrightness => Algorithm::CentreOfBrightness,
        clamb_core::Algorithm::Klt => Algorithm::Klt,
    }
}

/// The target a PUS request names, as the IP-SW knows it.
pub fn ipsw_target(target: Target) -> clamb_core::Target {
    match target {
        Target::Didymos => clamb_core::Target::Didymos,
        Target::Dimorphos => clamb_core::Target::Dimorphos,
    }
}

/// The PUS code of an IP-SW target.
pub fn pus_target(target: clamb_core::Target) -> Target {
    match target {
        clamb_core::Target::Didymos => Target::Didymos,
        clamb_core::Target::Dimorphos => Target::Dimorphos,
    }
}

/// The 220,x of an IP-SW report. A 220,3 carries at most [`MAX_KLT_FEATURES`] features
/// (FEW_FEATURES is set when some are left out).
pub fn tm_report(
    image_id: u16,
    reference_image_id: u16,
    report: &IpswReport<'_>,
    settings: &IpswSettings,
) -> TmReport {
    let validity = validity(report, settings);
    match report {
        IpswReport::Clamb(r) => {
            let [sigma_x, sigma_y, sigma_range, limb_rms, limb_coverage] =
                r.quality.map_or(pus::tm::ClambReport::NO_QUALITY, |q| {
                    [
                        q.sigma_x_px,
                        q.sigma_y_px,
                        q.sigma_range_m,
                        q.limb_rms_px,
                        q.limb_coverage,
                    ]
                    .map(|v| v as f32)
                });
            TmReport::Clamb(pus::tm::ClambReport {
                image_id,
                validity,
                centre: [r.centre_x as f32, r.centre_y as f32],
                radius: r.radius_px as f32,
                coarse_radius: r.coarse_radius_px as f32,
                apparent_range_m: r.range_m as f32,
                peak_correlation: r.peak_correlation as f32,
                processing_time_us: micros(r.elapsed),
                centre_sigma: [sigma_x, sigma_y],
                range_sigma_m: sigma_range,
                limb_rms_px: limb_rms,
                limb_coverage,
            })
        }
        IpswReport::Cob(r) => TmReport::CentreOfBrightness(pus::tm::CobReport {
            image_id,
            validity,
            centre: [r.centre_x, r.centre_y],
            lit_pixels: r.lit_pixels,
            masked_pixels: r.masked_pixels,
            processing_time_us: micros(r.elapsed),
        }),
        IpswReport::Klt(r) => {
            let features: Vec<KltFeature> = r
                .features
                .iter()
                .take(MAX_KLT_FEATURES)
                .map(|f| KltFeature {
                    x_ref: f.x_ref,
                    y_ref: f.y_ref,
                    x: f.x,
                    y: f.y,
                    quality: f.quality,
                })
                .collect();
            let truncated = features.len() < r.features.len();
            TmReport::Klt(pus::tm::KltReport {
                image_id,
                reference_image_id,
                validity: if truncated {
                    validity | Validity::FEW_FEATURES
                } else {
                    validity
                },
                features,
                processing_time_us: micros(r.elapsed),
            })
        }
    }
}

/// The ICD validity bits of each KLT flag, every flag listed (a test checks it). The losses
/// (`FEATURES_LOST`, `FB_REJECTED`, `OUTLIERS`) are information and set none: the features they
/// drop are not in the 220,3, and `VALID` already counts only the features kept.
const KLT_VALIDITY: [(KltFlags, Validity); 6] = [
    (KltFlags::VALID, Validity::CENTRE_VALID),
    (KltFlags::NO_FEATURES, Validity::FEW_FEATURES),
    (KltFlags::FEWER_FEATURES, Validity::FEW_FEATURES),
    (KltFlags::FEATURES_LOST, Validity::empty()),
    (KltFlags::FB_REJECTED, Validity::empty()),
    (KltFlags::OUTLIERS, Validity::empty()),
];

/// The ICD validity flags (docs/icd.md section 3.6) of an IP-SW report run with `settings`: what
/// the 220,x carries, and what `ipu process` and `ipu campaign` print.
pub fn validity(report: &IpswReport<'_>, settings: &IpswSettings) -> Validity {
    let mut v = Validity::empty();
    match report {
        IpswReport::Clamb(r) => {
            let has = |flag: ClambFlags| r.flags.contains(flag);
            let valid = r.valid();
            let radius_fallback =
                has(ClambFlags::RADIUS_FIT_FALLBACK) || has(ClambFlags::RADIUS_CLAMPED);
            let d = settings.clamb.camera.distortion;
            let distorted = [d.k1, d.k2, d.k3, d.p1, d.p2].iter().any(|&k| k != 0.0);
            v.set(Validity::CENTRE_VALID, valid);
            v.set(Validity::RADIUS_VALID, valid && !radius_fallback);
            v.set(
                Validity::RANGE_VALID,
                valid && !has(ClambFlags::FEW_LIT_PIXELS),
            );
            v.set(
                Validity::DISTORTION_CORRECTED,
                distorted && !has(ClambFlags::DISTORTION_FAILED),
            );
            v.set(Validity::TARGET_AT_EDGE, has(ClambFlags::BODY_AT_BORDER));
            v.set(Validity::LOW_CORRELATION, has(ClambFlags::LOW_PEAK));
            v.set(Validity::BINNED, r.binned());
            v.set(Validity::SUN_ESTIMATED, r.sun_estimated);
            v.set(Validity::RADIUS_FIT_FALLBACK, radius_fallback);
            v.set(
                Validity::OTHER_BODY_MASKED,
                has(ClambFlags::OTHER_BODY_MASKED),
            );
        }
        IpswReport::Cob(r) => {
            v.set(Validity::CENTRE_VALID, r.flags.contains(CobFlags::VALID));
            v.set(
                Validity::TARGET_AT_EDGE,
                r.flags.contains(CobFlags::TOUCHES_BORDER),
            );
            v.set(Validity::OTHER_BODY_MASKED, r.masked_pixels > 0);
            v.set(
                Validity::BODIES_MERGED,
                r.flags.contains(CobFlags::BODIES_MERGED),
            );
        }
        IpswReport::Klt(r) => {
            for (flag, bits) in KLT_VALIDITY {
                if r.flags.contains(flag) {
                    v |= bits;
                }
            }
        }
    }
    v
}

/// Why an IP-SW request ended without a report, as the ground sees it (docs/icd.md, section 3.2):
/// one explicit arm per error variant, so that a new variant has to be given its reason here.
fn failure(e: IpswError) -> ProcessFailure {
    let reason = match e {
        IpswError::Cancelled => return ProcessFailure::Cancelled,
        IpswError::NoReference => AlgorithmReason::NoReferenceImage,
        IpswError::ClambPlan(_) => AlgorithmReason::InvalidConfiguration,
        IpswError::Clamb(e) => match e {
            ClambError::Cancelled => return ProcessFailure::Cancelled,
            ClambError::BlankImage { .. } => AlgorithmReason::BlankImage,
            ClambError::SaturatedImage { .. } => AlgorithmReason::SaturatedImage,
            ClambError::BodyNotFound => AlgorithmReason::BodyNotFound,
            ClambError::InvalidSunVector { .. } => AlgorithmReason::InvalidSunDirection,
            ClambError::ImageSizeMismatch { .. } => AlgorithmReason::ImageSizeMismatch,
            ClambError::InvalidPoleVector { .. } => AlgorithmReason::InvalidPole,
        },
        IpswError::Cob(e) => match e {
            CobError::Cancelled => return ProcessFailure::Cancelled,
            CobError::InvalidConfig(_) => AlgorithmReason::InvalidConfiguration,
            CobError::GeometryMismatch { .. } => AlgorithmReason::ImageSizeMismatch,
            CobError::InvalidSunDirection(_) => AlgorithmReason::InvalidSunDirection,
            CobError::InvalidPrediction(..) => AlgorithmReason::InvalidPrediction,
        },
        IpswError::Klt(e) => match e {
            KltError::Cancelled => return ProcessFailure::Cancelled,
            KltError::InvalidConfig(_) => AlgorithmReason::InvalidConfiguration,
            KltError::ImageTooSmall { .. } => AlgorithmReason::ImageTooSmall,
            KltError::GeometryMismatch { .. } => AlgorithmReason::ImageSizeMismatch,
            KltError::SizeMismatch { .. } => AlgorithmReason::ReferenceSizeMismatch,
        },
    };
    ProcessFailure::Algorithm { reason }
}

fn micros(d: std::time::Duration) -> u32 {
    u32::try_from(d.as_micros()).unwrap_or(u32::MAX)
}

/// The settings a request runs with: `base`, with every setting that is a PUS parameter taken
/// from `parameters` (docs/icd.md, ST[20]). The camera (field of view, distortion) is every
/// algorithm's: the centre of brightness takes its focal length from it.
pub fn request_settings(base: &IpswSettings, parameters: &Parameters) -> IpswSettings {
    let mut settings = base.clone();
    let clamb = &mut settings.clamb;
    clamb.bright_threshold = f64::from(parameters.bright_pixel_threshold);
    clamb.radius_factor_min = f64::from(parameters.radius_factor_min);
    clamb.radius_factor_max = f64::from(parameters.radius_factor_max);
    clamb.radius_count = u32::from(parameters.radius_factor_count);
    clamb.binning = u32::from(parameters.binning);
    clamb.opening = parameters.morphological_opening;
    clamb.didymos = scaled_body(base.clamb.didymos, parameters.didymos_diameter_m);
    clamb.dimorphos = scaled_body(base.clamb.dimorphos, parameters.dimorphos_diameter_m);
    clamb.camera.fov_deg = f64::from(parameters.field_of_view_deg);
    let [k1, k2, k3] = parameters.distortion_k.map(f64::from);
    let [p1, p2] = parameters.distortion_p.map(f64::from);
    clamb.camera.distortion = DistortionConfig { k1, k2, k3, p1, p2 };
    settings
}

/// The initial PUS parameters: the `pus` table defaults, with the algorithm settings of `base`.
pub fn initial_parameters(base: &ClambConfig) -> Parameters {
    let d = &base.camera.distortion;
    Parameters {
        bright_pixel_threshold: base.bright_threshold.round().clamp(0.0, 65_535.0) as u16,
        radius_factor_min: base.radius_factor_min as f32,
        radius_factor_max: base.radius_factor_max as f32,
        radius_factor_count: u16::try_from(base.radius_count).unwrap_or(u16::MAX),
        binning: u8::try_from(base.binning).unwrap_or(u8::MAX),
        morphological_opening: base.opening,
        didymos_diameter_m: base.didymos.mean_diameter_m as f32,
        dimorphos_diameter_m: base.dimorphos.mean_diameter_m as f32,
        field_of_view_deg: base.camera.fov_deg as f32,
        distortion_k: [d.k1, d.k2, d.k3].map(|v| v as f32),
        distortion_p: [d.p1, d.p2].map(|v| v as f32),
        ..Parameters::default()
    }
}

/// A body with its mean diameter set to `mean_diameter_m`, its shape (equatorial to mean ratio) kept.
fn scaled_body(body: BodyConfig, mean_diameter_m: f32) -> BodyConfig {
    let mean = f64::from(mean_diameter_m);
    let ratio = body.equatorial_diameter_m / body.mean_diameter_m;
    BodyConfig {
        mean_diameter_m: mean,
        equatorial_diameter_m: mean * ratio,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bright disc of radius `r` on black, centred in a `size` x `size` image.
    fn disc(size: usize, r: f64) -> Arc<GrayImage> {
        let c = (size as f64 - 1.0) / 2.0;
        let pixels: Vec<u8> = (0..size * size)
            .map(|i| {
                let (x, y) = ((i % size) as f64 - c, (i / size) as f64 - c);
                if x.hypot(y) <= r { 200 } else { 0 }
            })
            .collect();
        Arc::new(GrayImage::from_u8(size, size, &pixels).unwrap())
    }

    fn job(
        algorithm: Algorithm,
        sun: Option<Vec3>,
        reference: Option<Arc<GrayImage>>,
    ) -> ProcessJob {
        ProcessJob {
            image_id: 1,
            image: disc(128, 30.0),
            reference: reference.map(|image| (2, image)),
            algorithm,
            target: Target::Didymos,
            sun,
            parameters: Arc::new(Parameters::default()),
        }
    }

    fn reason_of(job: &ProcessJob) -> Option<u16> {
        let mut processor = IpswProcessor::new(IpswSettings::default(), Calibration::identity());
        match processor.process(job, &CancelToken::new()) {
            Err(ProcessFailure::Algorithm { reason }) => Some(reason.value()),
            _ => None,
        }
    }

    /// Every PUS parameter of the CLAMB configuration set to a value no other one has and no
    /// default has: a parameter mapped to another field, or two swapped, shows as a wrong value.
    #[test]
    fn request_settings_maps_each_parameter_to_its_own_field() {
        let parameters = Parameters {
            bright_pixel_threshold: 37,
            radius_factor_min: 0.6,
            radius_factor_max: 1.7,
            radius_factor_count: 13,
            binning: 3,
            morphological_opening: false,
            didymos_diameter_m: 800.0,
            dimorphos_diameter_m: 160.0,
            field_of_view_deg: 7.25,
            distortion_k: [0.011, -0.022, 0.033],
            distortion_p: [0.0044, -0.0055],
            ..Parameters::default()
        };
        let base = IpswSettings::default();
        let clamb = request_settings(&base, &parameters).clamb;
        // Written out from the values above (f32 widened), not from the mapping.
        assert_eq!(clamb.bright_threshold, 37.0);
        assert_eq!(clamb.radius_factor_min, f64::from(0.6_f32));
        assert_eq!(clamb.radius_factor_max, f64::from(1.7_f32));
        assert_eq!(clamb.radius_count, 13);
        assert_eq!(clamb.binning, 3);
        assert!(!clamb.opening);
        assert_eq!(clamb.camera.fov_deg, 7.25);
        let d = clamb.camera.distortion;
        assert_eq!(
            [d.k1, d.k2, d.k3, d.p1, d.p2],
            [0.011_f32, -0.022, 0.033, 0.0044, -0.0055].map(f64::from)
        );
        // The diameters set the mean size and keep each body's shape: Didymos 765 m mean, 850 m
        // across the equator (BodyConfig::DIDYMOS), so 800 m mean is 800 x 850 / 765 m across.
        assert_eq!(clamb.didymos.mean_diameter_m, 800.0);
        assert!((clamb.didymos.equatorial_diameter_m - 800.0 * 850.0 / 765.0).abs() < 1e-9);
        assert_eq!(clamb.dimorphos.mean_diameter_m, 160.0);
        assert!((clamb.dimorphos.equatorial_diameter_m - 160.0 * 175.5 / 151.0).abs() < 1e-9);
        // What no parameter covers is the base's.
        let untouched = ClambConfig {
            bright_threshold: clamb.bright_threshold,
            radius_factor_min: clamb.radius_factor_min,
            radius_factor_max: clamb.radius_factor_max,
            radius_count: clamb.radius_count,
            binning: clamb.binning,
            opening: clamb.opening,
            didymos: clamb.didymos,
            dimorphos: clamb.dimorphos,
            camera: clamb_core::config::CameraConfig {
                fov_deg: clamb.camera.fov_deg,
                distortion: clamb.camera.distortion,
                ..base.clamb.camera
            },
            ..base.clamb.clone()
        };
        assert_eq!(clamb, untouched);
    }

    /// A fresh IPU's parameters are the ICD's defaults (docs/icd.md section 3.9, written out
    /// here), and mapped back they give the configuration they came from.
    #[test]
    fn initial_parameters_are_the_icd_defaults_and_map_back_to_their_configuration() {
        let base = ClambConfig::default();
        let p = initial_parameters(&base);
        assert_eq!(p.bright_pixel_threshold, 20);
        assert_eq!((p.radius_factor_min, p.radius_factor_max), (0.75, 1.25));
        assert_eq!(p.radius_factor_count, 9);
        assert_eq!(p.binning, 1);
        assert!(p.morphological_opening);
        assert_eq!(
            (p.didymos_diameter_m, p.dimorphos_diameter_m),
            (765.0, 151.0)
        );
        assert_eq!(p.field_of_view_deg, 5.5);
        assert_eq!((p.distortion_k, p.distortion_p), ([0.0; 3], [0.0; 2]));
        assert_eq!(p, Parameters::default());
        let settings = IpswSettings::default();
        let mut mapped = request_settings(&settings, &p);
        // The equatorial diameters come back through the mean one and the shape's ratio.
        let (didymos, dimorphos) = (mapped.clamb.didymos, mapped.clamb.dimorphos);
        assert!((didymos.equatorial_diameter_m - 850.0).abs() < 1e-9);
        assert!((dimorphos.equatorial_diameter_m - 175.5).abs() < 1e-9);
        mapped.clamb.didymos = settings.clamb.didymos;
        mapped.clamb.dimorphos = settings.clamb.dimorphos;
        assert_eq!(mapped, settings);
        // The flight profile's binning becomes the BINNING parameter.
        assert_eq!(initial_parameters(&ClambConfig::flight()).binning, 2);
    }

    // The expected values are the ICD's (docs/icd.md, section 3.2), written out as the ground reads them.

    #[test]
    fn a_zero_sun_direction_is_reason_invalid_sun_direction_for_clamb_and_cob() {
        let zero = Some(Vec3::new(0.0, 0.0, 0.0));
        assert_eq!(reason_of(&job(Algorithm::Clamb, zero, None)), Some(0x0004));
        assert_eq!(
            reason_of(&job(Algorithm::CentreOfBrightness, zero, None)),
            Some(0x0004)
        );
    }

    #[test]
    fn klt_reports_its_reference_faults_by_their_own_reasons() {
        let other_size = Some(disc(96, 20.0));
        assert_eq!(
            reason_of(&job(Algorithm::Klt, None, other_size)),
            Some(0x0102)
        );
        assert_eq!(reason_of(&job(Algorithm::Klt, None, None)), Some(0x0105));
    }

    #[test]
    fn every_klt_flag_has_its_validity_and_the_losses_are_information() {
        let listed = KLT_VALIDITY
            .iter()
            .fold(KltFlags::empty(), |all, (flag, _)| all | *flag);
        assert_eq!(listed, KltFlags::all());
        assert_eq!(KLT_VALIDITY.len(), KltFlags::all().iter().count());

        let settings = IpswSettings::default();
        let validity_of = |flags: KltFlags| {
            let report = clamb_core::klt::KltReport {
                flags,
                features: &[],
                selected: &[],
                detected: 0,
                lost: 0,
                fb_rejected: 0,
                losses: Default::default(),
                motion: None,
                noise_dn: 0.0,
                elapsed: std::time::Duration::ZERO,
            };
            validity(&IpswReport::Klt(report), &settings)
        };
        let losses = KltFlags::FEATURES_LOST | KltFlags::FB_REJECTED | KltFlags::OUTLIERS;
        assert_eq!(validity_of(KltFlags::VALID), Validity::CENTRE_VALID);
        assert_eq!(
            validity_of(KltFlags::VALID | losses),
            Validity::CENTRE_VALID
        );
        assert_eq!(validity_of(losses), Validity::empty());
        assert_eq!(
            validity_of(KltFlags::FEWER_FEATURES | KltFlags::OUTLIERS),
            Validity::FEW_FEATURES
        );
        assert_eq!(validity_of(KltFlags::NO_FEATURES), Validity::FEW_FEATURES);
    }
}

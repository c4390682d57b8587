//! The campaign's estimators: the IP-SW's CLAMB (paper section 4, either chain) and centre of
//! brightness with masking (paper section 2, `clamb_core::cob`, on Didymos) through the entry
//! point the service runs, and a plain thresholded
//! centre of brightness with the Lambert-sphere phase correction (the classic baseline; the offset
//! formula `3 pi r / 16 * sin a (1 + cos a) / (sin a + (pi - a) cos a)` and the lit-area radius
//! `sqrt(2 N / (pi (1 + cos a)))` are in reference/algorithm-notes.md section 1.2).

use clamb_core::cob::{CobConfig, CobFlags};
use clamb_core::{Calibration, Ipsw, IpswReport, IpswRequest, IpswSettings};
use ipu_service::processing::validity;
use pus::tm::Validity;

use super::{Estimate, Estimator, FrameInput, Uncertainty};

/// Thresholded centre of brightness, phase-corrected along the image sun direction.
pub struct ThresholdCentroid {
    /// Pixels above this value are lit.
    pub threshold: u16,
    /// Focal length (px) and mean radius (m) for the apparent range.
    pub focal_px: f64,
    pub mean_radius_m: f64,
}

impl Estimator for ThresholdCentroid {
    fn name(&self) -> &str {
        "threshold-centroid"
    }

    fn estimate(&mut self, frame: &FrameInput) -> Result<Estimate, String> {
        let img = frame.image;
        let w = img.width();
        let (mut n, mut sum, mut sx, mut sy) = (0usize, 0.0, 0.0, 0.0);
        for (i, &v) in img.pixels().iter().enumerate() {
            if v > self.threshold {
                let weight = (v - self.threshold) as f64;
                n += 1;
                sum += weight;
                sx += weight * (i % w) as f64;
                sy += weight * (i / w) as f64;
            }
        }
        if n < 20 {
            return Err(format!("only {n} lit pixels"));
        }
        let sun = frame.sun_camera;
        // Phase angle: the camera looks along +z, so target->camera is about -z.
        let phase = (-sun.z).clamp(-1.0, 1.0).acos();
        let radius = (2.0 * n as f64 / (std::f64::consts::PI * (1.0 + phase.cos()))).sqrt();
        let offset = 3.0 * std::f64::consts::PI * radius / 16.0 * phase.sin() * (1.0 + phase.cos())
            / (phase.sin() + (std::f64::consts::PI - phase) * phase.cos());
        let image_sun = (sun.x.hypot(sun.y) > 1e-9).then(|| {
            let k = sun.x.hypot(sun.y);
            (sun.x / k, sun.y / k)
        });
        let (ux, uy) = image_sun.unwrap_or((0.0, 0.0));
        Ok(Estimate {
            centre_px: [sx / sum - offset * ux, sy / sum - offset * uy],
            radius_px: Some(radius),
            coarse_radius_px: Some(radius),
            range_m: Some(self.mean_radius_m * self.focal_px / radius),
            // It has no test of its own result: every estimate claims to be valid.
            validity: (Validity::CENTRE_VALID | Validity::RADIUS_VALID | Validity::RANGE_VALID)
                .bits(),
            uncertainty: None,
        })
    }
}

/// The IP-SW as the service runs it ([`clamb_core::Ipsw`]): CLAMB (either chain, told the
/// frame's spin pole or not) or the centre of brightness with masking on Didymos, with the
/// frame's sun vector. Its estimate carries the ICD validity word the IPU would send
/// (`ipu_service::processing::validity`), so that the campaign scores the flags a GNC would read.
/// The centre of brightness estimates no range; its radius is the Lambert-sphere fit of the phase
/// correction (a diagnostic the TM does not carry), and a frame where it finds no body is a failure.
pub struct IpswEstimator {
    name: &'static str,
    algorithm: clamb_core::Algorithm,
    settings: IpswSettings,
    calibration: Calibration,
    /// Tell CLAMB the frame's spin pole ([`FrameInput::pole_camera`]).
    with_pole: bool,
    /// The IP-SW, with the calibration that fits the images of its size.
    ipsw: Option<((usize, usize), Ipsw)>,
}

impl IpswEstimator {
    /// CLAMB in `mode` on a camera of focal length `focal_px`, calibrated by `calibration`
    /// (full-resolution frames of its size; frames of another size run uncalibrated).
    pub fn clamb(
        mode: clamb_core::ClambMode,
        focal_px: f64,
        calibration: Calibration,
        with_pole: bool,
    ) -> Self {
        let name = match (mode, with_pole) {
            (clamb_core::ClambMode::Paper, _) => "clamb-paper",
            (clamb_core::ClambMode::Improved, false) => "clamb",
            (clamb_core::ClambMode::Improved, true) => "clamb-pole",
        };
        let mut settings = settings_for(focal_px);
        settings.clamb.mode = mode;
        Self {
            name,
            algorithm: clamb_core::Algorithm::Clamb,
            settings,
            calibration,
            with_pole,
            ipsw: None,
        }
    }

    /// The centre of brightness with `config` on a camera of focal length `focal_px`.
    pub fn cob(config: CobConfig, focal_px: f64) -> Self {
        let mut settings = settings_for(focal_px);
        settings.cob = config;
        Self {
            name: "cob",
            algorithm: clamb_core::Algorithm::CentreOfBrightness,
            settings,
            calibration: Calibration::identity(),
            with_pole: false,
            ipsw: None,
        }
    }
}

/// The default settings on a camera of focal length `focal_px` (every algorithm takes its focal
/// length from CLAMB's camera).
fn settings_for(focal_px: f64) -> IpswSettings {
    let mut settings = IpswSettings::default();
    settings.clamb.camera.focal_length_px = Some(focal_px);
    settings
}

/// The CLAMB calibration (bias, gain, defective pixels) from the scene generator's fixed pattern:
/// what the camera calibration of the real AFC would deliver.
pub fn clamb_calibration(scene: &ipu_scene::sensor::Calibration) -> Calibration {
    Calibration {
        bias: Some(scene.bias.clone()),
        gain: Some(scene.gain.clone()),
        bad_pixels: scene.bad_pixels.iter().map(|p| (p.x, p.y)).collect(),
    }
}

impl Estimator for IpswEstimator {
    fn name(&self) -> &str {
        self.name
    }

    fn estimate(&mut self, frame: &FrameInput) -> Result<Estimate, String> {
        let size = (frame.image.width(), frame.image.height());
        if self.ipsw.as_ref().is_none_or(|(s, _)| *s != size) {
            let fits = self
                .calibration
                .bias
                .as_ref()
                .is_none_or(|b| b.len() == size.0 * size.1);
            let calibration = if fits {
                self.calibration.clone()
            } else {
                Calibration::identity()
            };
            self.ipsw = Some((size, Ipsw::with_calibration(calibration)));
        }
        let (_, ipsw) = self.ipsw.as_mut().expect("made above");
        let request = IpswRequest {
            sun: Some(frame.sun_camera),
            pole: self.with_pole.then_some(frame.pole_camera),
            ..IpswRequest::new(
                self.algorithm,
                clamb_core::Target::Didymos,
                frame.image,
                &self.settings,
            )
        };
        let report = ipsw
            .process(&request, &clamb_core::CancelToken::new())
            .map_err(|e| e.to_string())?;
        let validity = validity(&report, &self.settings).bits();
        match report {
            IpswReport::Clamb(r) => Ok(Estimate {
                centre_px: [r.centre_x, r.centre_y],
                radius_px: Some(r.radius_px),
                coarse_radius_px: Some(r.coarse_radius_px),
                range_m: Some(r.range_m),
                validity,
                uncertainty: r.quality.map(|q| Uncertainty {
                    centre_sigma_px: [q.sigma_x_px, q.sigma_y_px],
                    range_sigma_m: q.sigma_range_m,
                    limb_rms_px: q.limb_rms_px,
                    limb_coverage: q.limb_coverage,
                }),
            }),
            IpswReport::Cob(r) if r.flags.contains(CobFlags::NOTHING_FOUND) => Err(format!(
                "no body of {} lit pixels or more",
                self.settings.cob.min_body_pixels
            )),
            IpswReport::Cob(r) => Ok(Estimate {
                centre_px: [f64::from(r.centre_x), f64::from(r.centre_y)],
                radius_px: r.radius_px.is_finite().then_some(r.radius_px),
                coarse_radius_px: None,
                range_m: None,
                validity,
                uncertainty: None,
            }),
            IpswReport::Klt(_) => Err("KLT gives no centre".into()),
        }
    }
}

//! Estimators the campaign can run besides the IP-SW algorithms: a plain thresholded centre of
//! brightness with the Lambert-sphere phase correction (the classic baseline; the offset formula
//! `3 pi r / 16 * sin a (1 + cos a) / (sin a + (pi - a) cos a)` and the lit-area radius
//! `sqrt(2 N / (pi (1 + cos a)))` are in reference/algorithm-notes.md section 1.2).

use super::{Estimate, Estimator, FrameInput};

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
            radius_px: radius,
            coarse_radius_px: radius,
            range_m: self.mean_radius_m * self.focal_px / radius,
            flags: 0,
        })
    }
}

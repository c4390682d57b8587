//! The camera model: a pinhole with Brown-Conrady lens distortion (Brown 1966, "Decentering
//! distortion of lenses"; the OpenCV k1, k2, k3, p1, p2 convention).
//!
//! Pixel convention (DESIGN.md): the centre of pixel (0, 0) is at (0.0, 0.0), x right, y down; the
//! principal point defaults to the image centre ((1020 - 1) / 2 = 509.5). The distortion acts on
//! normalised coordinates `(u - cx) / f, (v - cy) / f`.

use clamb_core::Vec3;
use serde::{Deserialize, Serialize};

/// Brown-Conrady coefficients: radial k1, k2, k3 and tangential p1, p2.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BrownConrady {
    pub k1: f64,
    pub k2: f64,
    pub k3: f64,
    pub p1: f64,
    pub p2: f64,
}

impl BrownConrady {
    pub fn is_identity(&self) -> bool {
        *self == Self::default()
    }

    /// Distorts normalised coordinates.
    pub fn distort(&self, x: f64, y: f64) -> (f64, f64) {
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        (
            x * radial + 2.0 * self.p1 * x * y + self.p2 * (r2 + 2.0 * x * x),
            y * radial + self.p1 * (r2 + 2.0 * y * y) + 2.0 * self.p2 * x * y,
        )
    }

    /// Inverts [`Self::distort`] by Newton iteration on the 2 x 2 Jacobian (converges to 1e-15
    /// in a few steps for the small distortions of a narrow-angle camera).
    pub fn undistort(&self, xd: f64, yd: f64) -> (f64, f64) {
        let (mut x, mut y) = (xd, yd);
        for _ in 0..20 {
            let (fx, fy) = self.distort(x, y);
            let (ex, ey) = (fx - xd, fy - yd);
            if ex.abs() < 1e-16 && ey.abs() < 1e-16 {
                break;
            }
            let h = 1e-7;
            let (ax, ay) = self.distort(x + h, y);
            let (bx, by) = self.distort(x, y + h);
            let (j11, j21, j12, j22) = ((ax - fx) / h, (ay - fy) / h, (bx - fx) / h, (by - fy) / h);
            let det = j11 * j22 - j12 * j21;
            if det.abs() < 1e-12 {
                break;
            }
            x -= (j22 * ex - j12 * ey) / det;
            y -= (-j21 * ex + j11 * ey) / det;
        }
        (x, y)
    }
}

/// A pinhole camera with optional distortion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    pub width: usize,
    pub height: usize,
    /// Focal length in pixels.
    pub focal_px: f64,
    /// Principal point, px.
    pub cx: f64,
    pub cy: f64,
    #[serde(default)]
    pub distortion: BrownConrady,
}

impl Camera {
    /// The AFC as the paper gives it: 5.5 deg square field over 1020 x 1020 pixels, no distortion.
    pub fn afc() -> Self {
        Self::square_fov(1020, 5.5)
    }

    /// A square camera of `side` pixels with a full field of view of `fov_deg`.
    pub fn square_fov(side: usize, fov_deg: f64) -> Self {
        let half = side as f64 / 2.0;
        Self {
            width: side,
            height: side,
            focal_px: half / (fov_deg.to_radians() / 2.0).tan(),
            cx: (side as f64 - 1.0) / 2.0,
            cy: (side as f64 - 1.0) / 2.0,
            distortion: BrownConrady::default(),
        }
    }

    /// The undistorted pinhole projection of a camera-frame point, or `None` behind the camera.
    pub fn project(&self, p: Vec3) -> Option<[f64; 2]> {
        (p.z > 0.0).then(|| {
            [
                self.cx + self.focal_px * p.x / p.z,
                self.cy + self.focal_px * p.y / p.z,
            ]
        })
    }

    /// Undistorted pixel to distorted pixel.
    pub fn distort_px(&self, u: [f64; 2]) -> [f64; 2] {
        let (x, y) = self.distortion.distort(
            (u[0] - self.cx) / self.focal_px,
            (u[1] - self.cy) / self.focal_px,
        );
        [self.cx + self.focal_px * x, self.cy + self.focal_px * y]
    }

    /// Distorted pixel to undistorted pixel.
    pub fn undistort_px(&self, d: [f64; 2]) -> [f64; 2] {
        let (x, y) = self.distortion.undistort(
            (d[0] - self.cx) / self.focal_px,
            (d[1] - self.cy) / self.focal_px,
        );
        [self.cx + self.focal_px * x, self.cy + self.focal_px * y]
    }

    /// The undistorted pixel region (lowest and highest x, y) the raw image's pixels cover,
    /// edges included: the frame itself without distortion, else the undistorted footprint of
    /// its border (the distortion is smooth and small, so the border's image bounds the whole
    /// frame's), never beyond half a frame outside it whatever the model.
    pub fn undistorted_bounds(&self) -> ([f64; 2], [f64; 2]) {
        let (w, h) = (self.width as f64, self.height as f64);
        let (mut lo, mut hi) = ([-0.5f64, -0.5], [w - 0.5, h - 0.5]);
        if self.distortion.is_identity() {
            return (lo, hi);
        }
        let steps = 64;
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            for p in [
                [t * w - 0.5, -0.5],
                [t * w - 0.5, h - 0.5],
                [-0.5, t * h - 0.5],
                [w - 0.5, t * h - 0.5],
            ] {
                let u = self.undistort_px(p);
                for i in 0..2 {
                    lo[i] = lo[i].min(u[i]);
                    hi[i] = hi[i].max(u[i]);
                }
            }
        }
        (
            [lo[0].max(-w / 2.0), lo[1].max(-h / 2.0)],
            [hi[0].min(1.5 * w), hi[1].min(1.5 * h)],
        )
    }

    /// The instantaneous field of view of one pixel at the principal point, rad.
    pub fn ifov(&self) -> f64 {
        1.0 / self.focal_px
    }

    /// The apparent radius in pixels of a sphere of `radius_m` whose centre is `range_m` away on
    /// the boresight: the tangent cone's half-angle `asin(R / d)`, projected: `f tan(asin(R / d))`.
    pub fn sphere_radius_px(&self, radius_m: f64, range_m: f64) -> f64 {
        self.focal_px * radius_m / (range_m * range_m - radius_m * radius_m).max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn afc_focal_length_matches_design() {
        // DESIGN.md: 510 / tan(2.75 deg) = 10 617 px.
        let cam = Camera::afc();
        assert!((cam.focal_px - 10_617.0).abs() < 1.0, "{}", cam.focal_px);
        assert_eq!(cam.cx, 509.5);
    }

    #[test]
    fn distortion_inverts() {
        let d = BrownConrady {
            k1: -0.3,
            k2: 0.1,
            k3: 0.02,
            p1: 1e-3,
            p2: -5e-4,
        };
        for &(x, y) in &[(0.0, 0.0), (0.04, -0.03), (-0.048, 0.048), (0.01, 0.0)] {
            let (xd, yd) = d.distort(x, y);
            let (xu, yu) = d.undistort(xd, yd);
            assert!((xu - x).abs() < 1e-14 && (yu - y).abs() < 1e-14);
        }
    }

    #[test]
    fn radial_distortion_by_hand() {
        // k1 only: x_d = x (1 + k1 r^2). At x = 0.04, y = 0.03: r^2 = 0.0025.
        let d = BrownConrady {
            k1: 0.2,
            ..Default::default()
        };
        let (xd, yd) = d.distort(0.04, 0.03);
        assert!((xd - 0.04 * 1.0005).abs() < 1e-15);
        assert!((yd - 0.03 * 1.0005).abs() < 1e-15);
    }
}

//! What several of the tools' black-box tests share.

use clamb_core::{BitDepth, GrayImage};

/// Lambertian spheres `(cx, cy, r)` on a black `side x side` 8-bit sky, lit from the unit
/// `sun` (camera frame), `peak` DN at normal incidence, 4 x 4 supersampled; where bodies
/// overlap, the first listed is in front. The tools' analytic renderer, independent of
/// clamb-core.
pub fn lambert_spheres(
    side: usize,
    bodies: &[(f64, f64, f64)],
    sun: [f64; 3],
    peak: f64,
) -> GrayImage {
    const SS: usize = 4;
    let mut pixels = vec![0u16; side * side];
    for y in 0..side {
        for x in 0..side {
            let mut sum = 0.0;
            for sy in 0..SS {
                for sx in 0..SS {
                    let px = x as f64 - 0.5 + (sx as f64 + 0.5) / SS as f64;
                    let py = y as f64 - 0.5 + (sy as f64 + 0.5) / SS as f64;
                    for &(cx, cy, r) in bodies {
                        let (u, v) = ((px - cx) / r, (py - cy) / r);
                        let rr = u * u + v * v;
                        if rr < 1.0 {
                            let n = [u, v, -(1.0 - rr).sqrt()];
                            sum += (n[0] * sun[0] + n[1] * sun[1] + n[2] * sun[2]).max(0.0);
                            break;
                        }
                    }
                }
            }
            pixels[y * side + x] = (peak * sum / (SS * SS) as f64).round().clamp(0.0, 255.0) as u16;
        }
    }
    GrayImage::new(side, side, BitDepth::Eight, pixels).unwrap()
}

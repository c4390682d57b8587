//! The cusps of a body's lit region: where its limb meets its terminator.

/// The centre across the sun direction from the cusps of the lit region.
///
/// Why: on a half-limb the ellipse fit trades its centre against its orientation and axis ratio,
/// and on a rough body its across-sun centre wanders by a tenth of a radius. For an ellipsoid the
/// limb and the terminator are both central sections, so the two cusps where they meet are
/// symmetric about the centre at any phase: the midpoint of the lit region's extremes across the
/// sun direction is the centre's across-sun coordinate, whatever the shape's orientation. The
/// extremes are robust quantiles (a fixed small fraction of the lit pixels at each end), so a few
/// pixels of roughness or noise at one tip do not move them.
#[derive(Debug)]
pub struct CuspLocator {
    /// Lit-pixel counts per 1 px bin of across-sun offset, `-reach ..= reach`.
    histogram: Vec<u32>,
}

/// The cusps of the lit region, from [`CuspLocator::locate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cusps {
    /// Unit across-sun axis `(-sun_y, sun_x)` normalised.
    pub axis: (f64, f64),
    /// A point on the line through the cusps' midpoint, along the sun direction.
    pub midpoint: (f64, f64),
    /// Half the distance between the cusps across the sun: the body outline's half-width in
    /// that direction (its support function there, for an ellipsoid).
    pub half_width: f64,
}

impl Cusps {
    /// The shift, across the sun, that moves `(x, y)` onto the cusps' midpoint.
    pub fn shift_from(&self, x: f64, y: f64) -> (f64, f64) {
        let (ax, ay) = self.axis;
        let t = (self.midpoint.0 - x) * ax + (self.midpoint.1 - y) * ay;
        (t * ax, t * ay)
    }
}

/// Fraction of the lit pixels taken as each cusp's tail for the midpoint: the tips are clipped
/// alike at both ends, and a deep tail ignores a few pixels of roughness or noise.
const CUSP_QUANTILE: f64 = 0.002;
/// The same for the half-width, which wants the tips' true reach: the tips taper (Lambert
/// brightness falls to zero at the terminator). On the Lambert ellipsoids of tests/clamb_oblate.rs,
/// sized by the cusps alone (measured with the smoothness switch disabled), a 0.2 % tail left the
/// ranges 3.3 % long (the widths as much short), a 0.05 % tail 1.7 %.
const CUSP_WIDTH_QUANTILE: f64 = 0.0005;

impl CuspLocator {
    /// Buffers for offsets up to `max_reach` pixels.
    pub fn new(max_reach: usize) -> Self {
        Self {
            histogram: vec![0; 2 * max_reach + 2],
        }
    }

    /// The cusps of the bright pixels (`> threshold`) of `img` (`w x h`) within `reach` of
    /// `(x, y)` (so that a second body farther away does not count). `(sun_x, sun_y)` is the
    /// image-plane sun direction (not necessarily unit). `None` when the sun is too close to
    /// the line of sight for the across direction to mean anything, too few pixels are lit, or
    /// the lit region within reach touches the image border (a cusp may lie beyond it).
    #[allow(clippy::too_many_arguments)]
    pub fn locate(
        &mut self,
        img: &[f32],
        w: usize,
        h: usize,
        (x, y): (f64, f64),
        reach: f64,
        (sun_x, sun_y): (f64, f64),
        threshold: f32,
    ) -> Option<Cusps> {
        let norm = sun_x.hypot(sun_y);
        // Below about 12 deg phase the disc is lit all round and the limb fit is well posed.
        if norm < 0.2 || !(reach.is_finite() && reach > 1.0) {
            return None;
        }
        let (ax, ay) = (-sun_y / norm, sun_x / norm);
        let bins = ((reach.ceil() as usize) * 2 + 2).min(self.histogram.len());
        let half = (bins / 2) as f64;
        let histogram = &mut self.histogram[..bins];
        histogram.fill(0);
        let reach = reach.min(half - 1.0);
        let (y0, y1) = (
            (y - reach).floor().max(0.0),
            (y + reach).ceil().min(h as f64 - 1.0),
        );
        let (x0, x1) = (
            (x - reach).floor().max(0.0),
            (x + reach).ceil().min(w as f64 - 1.0),
        );
        if y0 > y1 || x0 > x1 {
            return None;
        }
        let mut lit = 0u32;
        for py in y0 as usize..=y1 as usize {
            let dy = py as f64 - y;
            let (first, last) = (x0 as usize, x1 as usize);
            for (px, &v) in (first..=last).zip(&img[py * w + first..=py * w + last]) {
                let dx = px as f64 - x;
                if v > threshold && dx * dx + dy * dy <= reach * reach {
                    if px == 0 || py == 0 || px + 1 == w || py + 1 == h {
                        return None;
                    }
                    // Offsets lie in [-reach, reach] with reach < half, so the bin is in range.
                    let bin = (dx * ax + dy * ay + half).floor() as usize;
                    histogram[bin] += 1;
                    lit += 1;
                }
            }
        }
        if lit < 20 {
            return None;
        }
        let extremes = |quantile: f64| {
            let tail = quantile * lit as f64;
            let low = quantile_offset(histogram.iter().copied(), tail)? - half;
            let high = half - quantile_offset(histogram.iter().rev().copied(), tail)?;
            Some((low, high))
        };
        let (low, high) = extremes(CUSP_QUANTILE)?;
        let (outer_low, outer_high) = extremes(CUSP_WIDTH_QUANTILE)?;
        let offset = 0.5 * (low + high);
        Some(Cusps {
            axis: (ax, ay),
            midpoint: (x + offset * ax, y + offset * ay),
            half_width: 0.5 * (outer_high - outer_low),
        })
    }
}

/// The position (in bins from the start) where the running count of `bins` reaches `count`, with
/// the pixels of a bin spread evenly over it.
fn quantile_offset(bins: impl Iterator<Item = u32>, count: f64) -> Option<f64> {
    let mut seen = 0.0;
    for (i, n) in bins.enumerate() {
        let n = n as f64;
        if n > 0.0 && seen + n >= count {
            return Some(i as f64 + (count - seen) / n);
        }
        seen += n;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limb::test_images::{coverage, in_tilted_ellipse};

    #[test]
    fn cusps_give_the_centre_across_the_sun_for_a_tilted_ellipse_lit_from_the_side() {
        // An ellipsoid at 90 deg phase seen as an ellipse (semi-axes 60 and 40, major axis at 30
        // deg), the sun from 20 deg in the image: the cusps are the silhouette points whose
        // tangent is along the sun (the limb normal there is perpendicular to the sun), p and -p,
        // and the terminator projects onto the chord between them; the lit part is the sun side
        // of that chord, which is not perpendicular to the sun.
        let (w, h, cx, cy) = (200, 180, 101.3, 88.6);
        let (a, b, tilt) = (60.0f64, 40.0f64, 30f64.to_radians());
        let sun = 20f64.to_radians();
        let (ux, uy) = (sun.cos(), sun.sin());
        // Support point of the ellipse in the across-sun direction: M M^T n / |M^T n|.
        let (c, s) = (tilt.cos(), tilt.sin());
        let (nx, ny) = (-uy, ux);
        let (mx, my) = (a * (c * nx + s * ny), b * (-s * nx + c * ny)); // M^T n
        let norm = mx.hypot(my);
        let (px, py) = (
            (c * a * mx - s * b * my) / norm,
            (s * a * mx + c * b * my) / norm,
        );
        // Normal of the chord, towards the sun.
        let (mut chord_x, mut chord_y) = (-py, px);
        if chord_x * ux + chord_y * uy < 0.0 {
            (chord_x, chord_y) = (-chord_x, -chord_y);
        }
        let inside = in_tilted_ellipse(a, b, tilt);
        let img = coverage(w, h, cx, cy, |dx, dy| {
            inside(dx, dy) && dx * chord_x + dy * chord_y >= 0.0
        });
        let mut cusps = CuspLocator::new(300);
        // Start 6 px off across the sun and 9 px along it: only the across offset is measured.
        let (ax, ay) = (-uy, ux);
        let start = (cx + 6.0 * ax + 9.0 * ux, cy + 6.0 * ay + 9.0 * uy);
        let found = cusps
            .locate(&img, w, h, start, 80.0, (0.9 * ux, 0.9 * uy), 100.0)
            .unwrap();
        let (sx, sy) = found.shift_from(start.0, start.1);
        let (along, across) = (sx * ux + sy * uy, sx * ax + sy * ay);
        assert!(along.abs() < 1e-12, "along {along}");
        assert!((across + 6.0).abs() < 0.3, "across {across}");
        // The half-width is the silhouette's support across the sun, |M^T n|; the quantile
        // tails (2 of the 3800 lit pixels here) clip the pointed tips by a fraction of a pixel.
        assert!(
            found.half_width < norm && found.half_width > norm - 0.6,
            "{} vs {norm}",
            found.half_width
        );
        // Sun along the line of sight: no across direction.
        assert_eq!(
            cusps.locate(&img, w, h, start, 80.0, (0.05, 0.0), 100.0),
            None
        );
        // Nothing lit within reach.
        assert_eq!(
            cusps.locate(&img, w, h, (5.0, 5.0), 3.0, (ux, uy), 100.0),
            None
        );
    }
}

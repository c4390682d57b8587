//! Lit-limb refinement (beyond the paper): sub-pixel edge points on the sun-facing limb, fitted
//! with a circle (spherical body) or an ellipse (oblate body), with iterative outlier rejection.
//!
//! Why: the paper's CLAMB (section 6) is biased because a sphere template circumscribes an oblate,
//! irregular body, and its centre then shifts along the sun direction by about the radius error.
//! The sun-facing limb is a sharp step (brightness `limb normal . sun` times albedo) and its
//! silhouette is centred on the body's centre of mass for an ellipsoid; the terminator side is soft
//! and is excluded by requiring a Lambert incidence of at least `min_incidence` at the limb.
//! Points disturbed by Dimorphos or bad pixels are rejected by a 3-MAD test on the fit residuals.

/// Shape fitted to the limb points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimbShape {
    Circle,
    Ellipse,
}

/// Result of a limb fit, in the fitted image's pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimbFit {
    pub x: f64,
    pub y: f64,
    /// Semi-major and semi-minor axes (equal for a circle).
    pub semi_major: f64,
    pub semi_minor: f64,
    /// Edge points kept after outlier rejection, and found in total.
    pub points_used: usize,
    pub points_found: usize,
    /// RMS geometric residual of the kept points, pixels.
    pub rms: f64,
}

/// Where to look and what the image looks like.
#[derive(Debug, Clone, Copy)]
pub struct LimbSearch {
    /// Initial centre and radius (from the correlation).
    pub x: f64,
    pub y: f64,
    pub radius: f64,
    /// Search span along each ray, as radii: `[radius - inner, radius + outer]`.
    pub inner: f64,
    pub outer: f64,
    /// Image-plane components of the unit sun vector.
    pub sun_x: f64,
    pub sun_y: f64,
    pub min_incidence: f64,
    /// A pixel above this is lit.
    pub bright_threshold: f32,
}

/// Buffers for up to `max_rays` edge points; made once, reused per frame.
#[derive(Debug)]
pub struct LimbFitter {
    max_rays: usize,
    points: Vec<(f64, f64)>,
    active: Vec<bool>,
    residuals: Vec<f64>,
    sorted: Vec<f64>,
}

const COARSE_STEP: f64 = 1.0;
const FINE_STEP: f64 = 0.25;
/// Fine samples either side of the coarse crossing (in FINE_STEP units): 4 px inside, 3 px out.
const FINE_INSIDE: usize = 16;
const FINE_OUTSIDE: usize = 12;
const MIN_POINTS: usize = 12;

fn bilinear(img: &[f32], w: usize, h: usize, x: f64, y: f64) -> Option<f32> {
    if !(x >= 0.0 && y >= 0.0 && x <= (w - 1) as f64 && y <= (h - 1) as f64) {
        return None;
    }
    let (x0, y0) = (x.floor() as usize, y.floor() as usize);
    let (x1, y1) = ((x0 + 1).min(w - 1), (y0 + 1).min(h - 1));
    let (fx, fy) = ((x - x0 as f64) as f32, (y - y0 as f64) as f32);
    let top = img[y0 * w + x0] * (1.0 - fx) + img[y0 * w + x1] * fx;
    let bottom = img[y1 * w + x0] * (1.0 - fx) + img[y1 * w + x1] * fx;
    Some(top * (1.0 - fy) + bottom * fy)
}

/// Solves the `N x N` system `m x = rhs` (augmented in column N) by Gaussian elimination with
/// partial pivoting; `None` if singular.
#[allow(clippy::needless_range_loop)] // index arithmetic reads clearer on a small matrix
fn solve<const N: usize>(mut m: [[f64; 6]; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let pivot = (col..N).max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))?;
        if m[pivot][col].abs() < 1e-300 {
            return None;
        }
        m.swap(col, pivot);
        for row in col + 1..N {
            let k = m[row][col] / m[col][col];
            for c in col..=N {
                m[row][c] -= k * m[col][c];
            }
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let mut s = m[row][N];
        for c in row + 1..N {
            s -= m[row][c] * x[c];
        }
        x[row] = s / m[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// A conic `A x^2 + B xy + C y^2 + D x + E y - 1 = 0` in coordinates centred at (ox, oy) and
/// scaled by `s`.
#[derive(Debug, Clone, Copy)]
struct Conic {
    c: [f64; 5],
    ox: f64,
    oy: f64,
    s: f64,
}

impl Conic {
    fn local(&self, x: f64, y: f64) -> (f64, f64) {
        ((x - self.ox) / self.s, (y - self.oy) / self.s)
    }

    /// Sampson (first-order geometric) distance in pixels.
    fn distance(&self, x: f64, y: f64) -> f64 {
        let (u, v) = self.local(x, y);
        let [a, b, c, d, e] = self.c;
        let q = a * u * u + b * u * v + c * v * v + d * u + e * v - 1.0;
        let gx = 2.0 * a * u + b * v + d;
        let gy = b * u + 2.0 * c * v + e;
        let g = (gx * gx + gy * gy).sqrt();
        if g > 0.0 {
            self.s * q / g
        } else {
            f64::INFINITY
        }
    }

    /// Centre and semi-axes, if the conic is a real ellipse.
    fn ellipse(&self) -> Option<(f64, f64, f64, f64)> {
        let [a, b, c, d, e] = self.c;
        let det = 4.0 * a * c - b * b;
        if det <= 0.0 {
            return None;
        }
        let u0 = (b * e - 2.0 * c * d) / det;
        let v0 = (b * d - 2.0 * a * e) / det;
        let f0 = a * u0 * u0 + b * u0 * v0 + c * v0 * v0 + d * u0 + e * v0 - 1.0;
        let mean = 0.5 * (a + c);
        let spread = (0.25 * (a - c) * (a - c) + 0.25 * b * b).sqrt();
        let (l1, l2) = (mean - spread, mean + spread);
        if !(l1 > 0.0 && l2 > 0.0 && f0 < 0.0) {
            return None;
        }
        let major = (-f0 / l1).sqrt() * self.s;
        let minor = (-f0 / l2).sqrt() * self.s;
        Some((self.ox + u0 * self.s, self.oy + v0 * self.s, major, minor))
    }
}

impl LimbFitter {
    pub fn new(max_rays: usize) -> Self {
        Self {
            max_rays,
            points: Vec::with_capacity(max_rays),
            active: Vec::with_capacity(max_rays),
            residuals: Vec::with_capacity(max_rays),
            sorted: Vec::with_capacity(max_rays),
        }
    }

    /// The sub-pixel edge found along one ray, as a distance from the search centre.
    fn edge_on_ray(
        img: &[f32],
        w: usize,
        h: usize,
        s: &LimbSearch,
        cos: f64,
        sin: f64,
    ) -> Option<f64> {
        let start = (s.radius - s.inner).max(1.0);
        let end = s.radius + s.outer;
        let sample = |rho: f64| bilinear(img, w, h, s.x + rho * cos, s.y + rho * sin);
        // Coarse: enter the lit body, then find where it first goes dark.
        let mut rho = start;
        let mut inside = false;
        let mut crossing = None;
        while rho <= end {
            let v = sample(rho)?;
            if v >= s.bright_threshold {
                inside = true;
            } else if inside {
                crossing = Some(rho);
                break;
            }
            rho += COARSE_STEP;
        }
        let crossing = crossing?;
        // Fine: half level between the local lit and dark levels.
        let first = crossing - FINE_INSIDE as f64 * FINE_STEP;
        let mut fine = [0f32; FINE_INSIDE + FINE_OUTSIDE + 1];
        for (i, f) in fine.iter_mut().enumerate() {
            *f = sample(first + i as f64 * FINE_STEP)?;
        }
        let lit = fine[..=FINE_INSIDE]
            .iter()
            .copied()
            .fold(f32::MIN, f32::max);
        let dark = fine[FINE_INSIDE..].iter().copied().fold(f32::MAX, f32::min);
        if lit - dark < s.bright_threshold {
            return None;
        }
        let level = 0.5 * (lit + dark);
        // The last downward crossing of the level before the coarse crossing.
        (0..FINE_INSIDE + FINE_OUTSIDE)
            .rev()
            .find(|&i| fine[i] >= level && fine[i + 1] < level)
            .map(|i| {
                let t = (fine[i] - level) / (fine[i] - fine[i + 1]);
                first + (i as f64 + t as f64) * FINE_STEP
            })
    }

    /// Finds edge points on the lit limb of `img` (`w x h`) and fits `shape`.
    /// Returns `None` when too few points are found or the fit is degenerate.
    pub fn fit(
        &mut self,
        img: &[f32],
        w: usize,
        h: usize,
        search: &LimbSearch,
        shape: LimbShape,
    ) -> Option<LimbFit> {
        self.points.clear();
        let rays = ((2.0 * std::f64::consts::PI * search.radius / 1.5).round() as usize)
            .clamp(64, self.max_rays);
        for i in 0..rays {
            let phi = 2.0 * std::f64::consts::PI * i as f64 / rays as f64;
            let (sin, cos) = phi.sin_cos();
            if search.sun_x * cos + search.sun_y * sin < search.min_incidence {
                continue;
            }
            if let Some(rho) = Self::edge_on_ray(img, w, h, search, cos, sin) {
                self.points
                    .push((search.x + rho * cos, search.y + rho * sin));
            }
        }
        let found = self.points.len();
        if found < MIN_POINTS {
            return None;
        }
        self.active.clear();
        self.active.resize(found, true);
        let mut result = None;
        for _ in 0..5 {
            let fit = match shape {
                LimbShape::Circle => self.fit_circle(search),
                LimbShape::Ellipse => self.fit_ellipse(search),
            }?;
            // Residuals and a 3-MAD rejection.
            self.residuals.clear();
            self.sorted.clear();
            for (i, &(x, y)) in self.points.iter().enumerate() {
                let r = fit.distance(x, y).abs();
                self.residuals.push(r);
                if self.active[i] {
                    self.sorted.push(r);
                }
            }
            self.sorted.sort_unstable_by(f64::total_cmp);
            let mad = self.sorted[self.sorted.len() / 2];
            let limit = (3.0 * 1.4826 * mad).max(0.25);
            let mut changed = false;
            let mut sum2 = 0.0;
            let mut used = 0;
            for (i, &r) in self.residuals.iter().enumerate() {
                let keep = r <= limit;
                changed |= keep != self.active[i];
                self.active[i] = keep;
                if keep {
                    sum2 += r * r;
                    used += 1;
                }
            }
            if used < MIN_POINTS {
                return None;
            }
            let (x, y, semi_major, semi_minor) = fit.geometry();
            result = Some(LimbFit {
                x,
                y,
                semi_major,
                semi_minor,
                points_used: used,
                points_found: found,
                rms: (sum2 / used as f64).sqrt(),
            });
            if !changed {
                break;
            }
        }
        let fit = result?;
        let plausible = fit.semi_minor > 0.4 * search.radius
            && fit.semi_major < 1.6 * search.radius
            && (fit.x - search.x).hypot(fit.y - search.y) < 0.5 * search.radius;
        plausible.then_some(fit)
    }

    #[allow(clippy::needless_range_loop)]
    fn fit_circle(&self, s: &LimbSearch) -> Option<Fitted> {
        // Kasa: x^2 + y^2 + D x + E y + F = 0, in coordinates around the initial centre.
        let mut m = [[0.0; 6]; 3];
        for (&(px, py), _) in self.points.iter().zip(&self.active).filter(|(_, a)| **a) {
            let (x, y) = ((px - s.x) / s.radius, (py - s.y) / s.radius);
            let row = [x, y, 1.0];
            let rhs = -(x * x + y * y);
            for i in 0..3 {
                for j in 0..3 {
                    m[i][j] += row[i] * row[j];
                }
                m[i][3] += row[i] * rhs;
            }
        }
        let [d, e, f] = solve(m)?;
        let (mut cx, mut cy) = (-0.5 * d, -0.5 * e);
        let r2 = cx * cx + cy * cy - f;
        if r2 <= 0.0 {
            return None;
        }
        let mut r = r2.sqrt();
        // Gauss-Newton on the geometric distance |p - c| - r.
        for _ in 0..10 {
            let mut n = [[0.0; 6]; 3];
            for (&(px, py), _) in self.points.iter().zip(&self.active).filter(|(_, a)| **a) {
                let (x, y) = ((px - s.x) / s.radius, (py - s.y) / s.radius);
                let dist = (x - cx).hypot(y - cy);
                if dist == 0.0 {
                    continue;
                }
                let res = dist - r;
                let jac = [-(x - cx) / dist, -(y - cy) / dist, -1.0];
                for i in 0..3 {
                    for j in 0..3 {
                        n[i][j] += jac[i] * jac[j];
                    }
                    n[i][3] -= jac[i] * res;
                }
            }
            let [dx, dy, dr] = solve(n)?;
            cx += dx;
            cy += dy;
            r += dr;
            if dx.abs().max(dy.abs()).max(dr.abs()) < 1e-9 {
                break;
            }
        }
        Some(Fitted::Circle {
            x: s.x + cx * s.radius,
            y: s.y + cy * s.radius,
            r: r * s.radius,
        })
    }

    #[allow(clippy::needless_range_loop)]
    fn fit_ellipse(&self, s: &LimbSearch) -> Option<Fitted> {
        let mut m = [[0.0; 6]; 5];
        for (&(px, py), _) in self.points.iter().zip(&self.active).filter(|(_, a)| **a) {
            let (x, y) = ((px - s.x) / s.radius, (py - s.y) / s.radius);
            let row = [x * x, x * y, y * y, x, y];
            for i in 0..5 {
                for j in 0..5 {
                    m[i][j] += row[i] * row[j];
                }
                m[i][5] += row[i];
            }
        }
        let c = solve(m)?;
        let conic = Conic {
            c,
            ox: s.x,
            oy: s.y,
            s: s.radius,
        };
        let (x, y, major, minor) = conic.ellipse()?;
        Some(Fitted::Ellipse {
            conic,
            x,
            y,
            major,
            minor,
        })
    }
}

enum Fitted {
    Circle {
        x: f64,
        y: f64,
        r: f64,
    },
    Ellipse {
        conic: Conic,
        x: f64,
        y: f64,
        major: f64,
        minor: f64,
    },
}

impl Fitted {
    fn distance(&self, px: f64, py: f64) -> f64 {
        match self {
            Fitted::Circle { x, y, r } => (px - x).hypot(py - y) - r,
            Fitted::Ellipse { conic, .. } => conic.distance(px, py),
        }
    }

    fn geometry(&self) -> (f64, f64, f64, f64) {
        match *self {
            Fitted::Circle { x, y, r } => (x, y, r, r),
            Fitted::Ellipse {
                x, y, major, minor, ..
            } => (x, y, major, minor),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A uniformly bright disc, anti-aliased by 8 x 8 supersampling.
    fn disc(w: usize, h: usize, cx: f64, cy: f64, a: f64, b: f64) -> Vec<f32> {
        let mut img = vec![0.0f32; w * h];
        for y in 0..h {
            for x in 0..w {
                let mut hits = 0;
                for sy in 0..8 {
                    for sx in 0..8 {
                        let u = (x as f64 - 0.5 + (sx as f64 + 0.5) / 8.0 - cx) / a;
                        let v = (y as f64 - 0.5 + (sy as f64 + 0.5) / 8.0 - cy) / b;
                        hits += (u * u + v * v <= 1.0) as u32;
                    }
                }
                img[y * w + x] = 200.0 * hits as f32 / 64.0;
            }
        }
        img
    }

    fn search(x: f64, y: f64, radius: f64) -> LimbSearch {
        LimbSearch {
            x,
            y,
            radius,
            inner: 0.4 * radius,
            outer: 0.2 * radius,
            sun_x: 1.0,
            sun_y: 0.0,
            min_incidence: 0.35,
            bright_threshold: 20.0,
        }
    }

    #[test]
    fn circle_fit_on_the_lit_half_recovers_the_disc() {
        let (w, h) = (160, 140);
        let img = disc(w, h, 70.3, 66.8, 40.0, 40.0);
        let mut fitter = LimbFitter::new(1440);
        let fit = fitter
            .fit(&img, w, h, &search(68.0, 68.0, 43.0), LimbShape::Circle)
            .unwrap();
        assert!(
            (fit.x - 70.3).abs() < 0.05 && (fit.y - 66.8).abs() < 0.05,
            "{fit:?}"
        );
        assert!((fit.semi_major - 40.0).abs() < 0.05, "{fit:?}");
    }

    #[test]
    fn ellipse_fit_recovers_axes_and_rejects_a_blob_on_the_limb() {
        let (w, h) = (200, 160);
        let mut img = disc(w, h, 95.2, 80.6, 60.0, 45.0);
        // A bright blob just outside the right limb (a moon touching the limb).
        for y in 76..86 {
            for x in 154..162 {
                img[y * w + x] = 180.0;
            }
        }
        let mut fitter = LimbFitter::new(1440);
        let fit = fitter
            .fit(&img, w, h, &search(93.0, 82.0, 62.0), LimbShape::Ellipse)
            .unwrap();
        assert!(fit.points_used < fit.points_found);
        // A half arc pins an ellipse less tightly than a circle: 0.2 px with the blob rejected.
        assert!(
            (fit.x - 95.2).abs() < 0.2 && (fit.y - 80.6).abs() < 0.2,
            "{fit:?}"
        );
        assert!(
            (fit.semi_major - 60.0).abs() < 0.2 && (fit.semi_minor - 45.0).abs() < 0.2,
            "{fit:?}"
        );
    }

    #[test]
    fn a_dark_image_gives_no_fit() {
        let img = vec![0.0f32; 64 * 64];
        assert!(
            LimbFitter::new(256)
                .fit(&img, 64, 64, &search(32.0, 32.0, 20.0), LimbShape::Circle)
                .is_none()
        );
    }
}

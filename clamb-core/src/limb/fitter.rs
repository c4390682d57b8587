//! Edge points on the sun-facing limb and the fit of one [`LimbShape`] to them.

use super::{LimbFit, LimbSearch, LimbShape};

/// Buffers for up to `max_rays` edge points; made once, reused per frame.
#[derive(Debug)]
pub struct LimbFitter {
    max_rays: usize,
    /// Rays the last [`fit`](LimbFitter::fit) searched (the expected lit limb's directions).
    rays: usize,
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
/// The ellipse replaces the circle only if it lowers the sum of squared residuals below this
/// fraction of the circle's.
const ROUND_PREFERENCE: f64 = 0.8;

fn bilinear(img: &[f32], w: usize, h: usize, x: f64, y: f64) -> Option<f32> {
    if !(x >= 0.0 && y >= 0.0 && x <= (w - 1) as f64 && y <= (h - 1) as f64) {
        return None;
    }
    // Non-negative here, so truncation is the floor (without a libm call on baseline x86-64).
    let (x0, y0) = (x as usize, y as usize);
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

/// An ellipse with centre `(x, y)`, semi-major axis `a`, axis ratio `q = b / a` and the major
/// axis at angle `theta` from the x axis.
#[derive(Debug, Clone, Copy)]
struct Ellipse {
    x: f64,
    y: f64,
    a: f64,
    q: f64,
    theta: f64,
}

impl Ellipse {
    fn from_params(p: [f64; 5]) -> Self {
        Self {
            x: p[0],
            y: p[1],
            a: p[2],
            q: p[3],
            theta: p[4],
        }
    }

    fn params(&self) -> [f64; 5] {
        [self.x, self.y, self.a, self.q, self.theta]
    }

    /// The rotation and axes of this ellipse, computed once for many distance evaluations.
    fn frame(&self) -> EllipseFrame {
        let (sin, cos) = self.theta.sin_cos();
        EllipseFrame {
            x: self.x,
            y: self.y,
            sin,
            cos,
            a: self.a,
            q: self.q,
            b: self.q * self.a,
        }
    }
}

/// An [`Ellipse`] prepared for distance evaluations (see [`Ellipse::frame`]).
struct EllipseFrame {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
    a: f64,
    q: f64,
    /// The semi-minor axis `q a`.
    b: f64,
}

impl EllipseFrame {
    /// For `(px, py)`: the ellipse coordinates `(u, v)` (axes scaled to 1), the implicit value
    /// `F = u^2 + v^2 - 1` and `|grad F|^2` in image coordinates (the (u, v) gradient scaled back
    /// by the axes).
    fn implicit_terms(&self, px: f64, py: f64) -> (f64, f64, f64, f64) {
        let (dx, dy) = (px - self.x, py - self.y);
        let u = (self.cos * dx + self.sin * dy) / self.a;
        let v = (-self.sin * dx + self.cos * dy) / self.b;
        let f = u * u + v * v - 1.0;
        let gu = 2.0 * u / self.a;
        let gv = 2.0 * v / self.b;
        (u, v, f, gu * gu + gv * gv)
    }

    /// Sampson (first-order geometric) distance of `(px, py)` to the ellipse, in the same units.
    fn distance(&self, px: f64, py: f64) -> f64 {
        let (_, _, f, g2) = self.implicit_terms(px, py);
        let g = g2.sqrt();
        if g > 0.0 { f / g } else { f64::INFINITY }
    }

    /// [`distance`](Self::distance) and its derivatives by the parameters `(x, y, a, q, theta)`
    /// of [`Ellipse::params`], analytically (the quotient rule on `d = F / |grad F|`).
    fn distance_and_gradient(&self, px: f64, py: f64) -> (f64, [f64; 5]) {
        let (a, b, q) = (self.a, self.b, self.q);
        let (u, v, f, g2) = self.implicit_terms(px, py);
        let g = g2.sqrt();
        if g <= 0.0 {
            return (f64::INFINITY, [0.0; 5]);
        }
        // d(u, v) / d(x, y, a, q, theta); b = q a.
        let du = [-self.cos / a, -self.sin / a, -u / a, 0.0, v * q];
        let dv = [self.sin / b, -self.cos / b, -v / a, -v / q, -u / q];
        // Explicit dependence of g^2 = 4 u^2 / a^2 + 4 v^2 / b^2 on the axes.
        let da = [0.0, 0.0, 1.0, 0.0, 0.0];
        let db = [0.0, 0.0, q, a, 0.0];
        let mut gradient = [0.0; 5];
        for k in 0..5 {
            let df = 2.0 * (u * du[k] + v * dv[k]);
            let dg2 = 8.0 * (u * du[k] / (a * a) + v * dv[k] / (b * b))
                - 8.0 * (u * u * da[k] / (a * a * a) + v * v * db[k] / (b * b * b));
            let dg = dg2 / (2.0 * g);
            gradient[k] = (df * g - f * dg) / g2;
        }
        (f / g, gradient)
    }
}

impl LimbFitter {
    /// Buffers for up to `max_rays` rays (edge points).
    pub fn new(max_rays: usize) -> Self {
        Self {
            max_rays,
            rays: 0,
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
        // Coarse: walk in from the outer end to the first lit sample; the dark sample just
        // outside it is the crossing. The limb is the body's outermost lit-to-dark step: walking
        // out from inside would stop at the first dark region within the body instead (another
        // body's shadow or dark side in front of it, a crater's shadow near the limb). A lit
        // sample next to the image border is no edge: the body may go on beyond it.
        let steps = ((end - start) / COARSE_STEP) as usize;
        let mut outer_dark = None;
        let mut crossing = None;
        for k in (0..=steps).rev() {
            let rho = start + k as f64 * COARSE_STEP;
            match sample(rho) {
                None => outer_dark = None,
                Some(v) if v >= s.bright_threshold => {
                    crossing = outer_dark;
                    break;
                }
                Some(_) => outer_dark = Some(rho),
            }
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
        self.rays = 0;
        let rays = ((2.0 * std::f64::consts::PI * search.radius / 1.5).round() as usize)
            .clamp(64, self.max_rays);
        for i in 0..rays {
            let phi = 2.0 * std::f64::consts::PI * i as f64 / rays as f64;
            let (sin, cos) = phi.sin_cos();
            if search.sun_x * cos + search.sun_y * sin < search.min_incidence {
                continue;
            }
            self.rays += 1;
            if let Some(rho) = Self::edge_on_ray(img, w, h, search, cos, sin) {
                self.points
                    .push((search.x + rho * cos, search.y + rho * sin));
            }
        }
        self.refit(search, shape)
    }

    /// Fits `shape` to the edge points of the last [`fit`](Self::fit) (same search), rejecting
    /// outliers, and gives the fit's covariance (see [`Self::covariance`]).
    pub fn refit(&mut self, search: &LimbSearch, shape: LimbShape) -> Option<LimbFit> {
        let found = self.points.len();
        if found < MIN_POINTS {
            return None;
        }
        self.active.clear();
        self.active.resize(found, true);
        let mut result = None;
        for _ in 0..5 {
            let fitted = match shape {
                LimbShape::Circle => self.fit_circle(search),
                LimbShape::Ellipse { min_axis_ratio } => self.fit_ellipse(search, min_axis_ratio),
                LimbShape::Oriented {
                    axis_ratio,
                    theta,
                    semi_major,
                } => self.fit_oriented(search, axis_ratio, theta, semi_major),
            }?;
            // Residuals and a 3-MAD rejection.
            self.residuals.clear();
            self.sorted.clear();
            for (i, &(x, y)) in self.points.iter().enumerate() {
                let r = fitted.distance(x, y).abs();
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
            result = Some((fitted, used, (sum2 / used as f64).sqrt()));
            if !changed {
                break;
            }
        }
        let (fitted, points_used, rms) = result?;
        // A fit whose normal matrix cannot be inverted still has its centre; its precision is
        // unknown (NaN), which the report carries as such.
        let (centre_covariance, semi_major_variance) = self
            .covariance(&fitted, fitted.free_parameters(shape))
            .unwrap_or(([[f64::NAN; 2]; 2], Some(f64::NAN)));
        let (x, y, semi_major, semi_minor, theta) = fitted.geometry();
        let fit = LimbFit {
            x,
            y,
            semi_major,
            semi_minor,
            theta,
            points_used,
            points_found: found,
            rms,
            rays: self.rays,
            centre_covariance,
            semi_major_variance,
        };
        let plausible = fit.semi_minor > 0.4 * search.radius
            && fit.semi_major < 1.6 * search.radius
            && (fit.x - search.x).hypot(fit.y - search.y) < 0.5 * search.radius;
        plausible.then_some(fit)
    }

    /// The covariance of the centre and (when `free`) the semi-major axis of `fitted`, from the
    /// points the fit kept: `tau s^2 (J^T J)^-1` over the `free` parameters `(x, y, a, q,
    /// theta)`, with `s^2` the residuals' variance and `tau = 1 + 2 sum rho_k` their integrated
    /// autocorrelation along the limb (initial positive sequence). A rough limb's residuals run
    /// in stretches of one sign, several points long; counted as independent they would make
    /// the fit look several times more precise than it is.
    #[allow(clippy::needless_range_loop)]
    fn covariance(
        &mut self,
        fitted: &Fitted,
        free: [bool; 5],
    ) -> Option<([[f64; 2]; 2], Option<f64>)> {
        let mut normal = [[0.0; 6]; 5];
        self.residuals.clear();
        for (&(px, py), _) in self.points.iter().zip(&self.active).filter(|(_, a)| **a) {
            let (d, jac) = fitted.distance_and_gradient(px, py);
            for i in 0..5 {
                for j in 0..5 {
                    normal[i][j] += jac[i] * jac[j];
                }
            }
            self.residuals.push(d);
        }
        let n = self.residuals.len();
        let parameters = free.iter().filter(|&&f| f).count();
        if n <= parameters {
            return None;
        }
        for k in (0..5).filter(|&k| !free[k]) {
            for i in 0..5 {
                normal[i][k] = 0.0;
                normal[k][i] = 0.0;
            }
            normal[k][k] = 1.0;
        }
        let r = &self.residuals;
        let sum2: f64 = r.iter().map(|v| v * v).sum();
        let variance = sum2 / (n - parameters) as f64;
        let mut tau = 1.0;
        if sum2 > 0.0 {
            for lag in 1..n / 2 {
                let rho = r.iter().zip(&r[lag..]).map(|(a, b)| a * b).sum::<f64>() / sum2;
                if rho <= 0.0 {
                    break;
                }
                tau += 2.0 * rho;
            }
        }
        let scale = tau.min(n as f64 / parameters as f64) * variance;
        // Columns 0..3 of the inverse normal matrix.
        let column = |k: usize| {
            let mut m = normal;
            for (i, row) in m.iter_mut().enumerate() {
                row[5] = (i == k) as u8 as f64;
            }
            solve(m)
        };
        let (cx, cy) = (column(0)?, column(1)?);
        let centre = [
            [scale * cx[0], scale * cx[1]],
            [scale * cy[0], scale * cy[1]],
        ];
        let semi_major = if free[2] {
            Some(scale * column(2)?[2])
        } else {
            None
        };
        Some((centre, semi_major))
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

    /// Bounded Levenberg-Marquardt fit of an [`Ellipse`] with `q` in `[min_ratio, 1]`, started
    /// from the circle fit with the major axis along and across the sun direction; the start with
    /// the smaller residual wins. A free conic (5 unconstrained coefficients) wanders far off on
    /// a rough half-limb, which alone cannot tell an elongated ellipse from a round one; the
    /// axis-ratio bound is what the body's shape allows (an oblate spheroid seen equator-on to
    /// pole-on).
    fn fit_ellipse(&self, s: &LimbSearch, min_ratio: f64) -> Option<Fitted> {
        let Fitted::Circle { x, y, r } = self.fit_circle(s)? else {
            return None;
        };
        // Normalised coordinates around the search centre keep the normal matrix well scaled.
        let norm = |p: f64, o: f64| (p - o) / s.radius;
        let sun_angle = s.sun_y.atan2(s.sun_x);
        let q0 = 0.5 * (1.0 + min_ratio);
        let mut best: Option<(f64, Ellipse)> = None;
        for theta in [sun_angle, sun_angle + std::f64::consts::FRAC_PI_2] {
            let start = Ellipse {
                x: norm(x, s.x),
                y: norm(y, s.y),
                a: r / s.radius,
                q: q0,
                theta,
            };
            if let Some(fit) = self.levenberg_marquardt(s, start, min_ratio, [true; 5])
                && best.is_none_or(|(cost, _)| fit.0 < cost)
            {
                best = Some(fit);
            }
        }
        let (cost, e) = best?;
        // Occam: a round limb (a sphere, or an oblate body seen pole-on) is reported as the
        // circle unless the ellipse explains the points clearly better; on a half-limb the extra
        // two parameters otherwise trade the centre against the axis ratio at the sub-pixel level.
        let round = Ellipse {
            x: norm(x, s.x),
            y: norm(y, s.y),
            a: r / s.radius,
            q: 1.0,
            theta: 0.0,
        };
        let e = if cost > ROUND_PREFERENCE * self.ellipse_cost(s, &round) {
            round
        } else {
            e
        };
        let ellipse = Ellipse {
            x: s.x + e.x * s.radius,
            y: s.y + e.y * s.radius,
            a: e.a * s.radius,
            ..e
        };
        Some(Fitted::Ellipse(ellipse))
    }

    /// Levenberg-Marquardt fit of the centre (and the semi-major axis unless given) of an
    /// ellipse of fixed axis ratio and orientation, started from the circle fit's centre.
    fn fit_oriented(
        &self,
        s: &LimbSearch,
        axis_ratio: f64,
        theta: f64,
        semi_major: Option<f64>,
    ) -> Option<Fitted> {
        let Fitted::Circle { x, y, r } = self.fit_circle(s)? else {
            return None;
        };
        let start = Ellipse {
            x: (x - s.x) / s.radius,
            y: (y - s.y) / s.radius,
            a: semi_major.unwrap_or(r) / s.radius,
            q: axis_ratio,
            theta,
        };
        let free = [true, true, semi_major.is_none(), false, false];
        let (_, e) = self.levenberg_marquardt(s, start, axis_ratio, free)?;
        Some(Fitted::Ellipse(Ellipse {
            x: s.x + e.x * s.radius,
            y: s.y + e.y * s.radius,
            a: e.a * s.radius,
            ..e
        }))
    }

    /// Sum of squared distances of the active points (normalised coordinates) to `e`.
    fn ellipse_cost(&self, s: &LimbSearch, e: &Ellipse) -> f64 {
        let e = e.frame();
        self.points
            .iter()
            .zip(&self.active)
            .filter(|(_, a)| **a)
            .map(|(&(px, py), _)| {
                let d = e.distance((px - s.x) / s.radius, (py - s.y) / s.radius);
                d * d
            })
            .sum()
    }

    /// Levenberg-Marquardt with the analytic Jacobian over the parameters marked `free` (the
    /// others keep their start values); returns the final cost and fit.
    #[allow(clippy::needless_range_loop)]
    fn levenberg_marquardt(
        &self,
        s: &LimbSearch,
        start: Ellipse,
        min_ratio: f64,
        free: [bool; 5],
    ) -> Option<(f64, Ellipse)> {
        let clamp = |mut p: [f64; 5]| {
            p[2] = p[2].max(1e-3);
            p[3] = p[3].clamp(min_ratio, 1.0);
            p
        };
        let mut e = start;
        let mut cost = self.ellipse_cost(s, &e);
        let mut lambda = 1e-3;
        for _ in 0..60 {
            let p = e.params();
            let frame = e.frame();
            let mut m = [[0.0; 6]; 5];
            for (&(px, py), _) in self.points.iter().zip(&self.active).filter(|(_, a)| **a) {
                let (u, v) = ((px - s.x) / s.radius, (py - s.y) / s.radius);
                let (d, jac) = frame.distance_and_gradient(u, v);
                for i in 0..5 {
                    for j in 0..5 {
                        m[i][j] += jac[i] * jac[j];
                    }
                    m[i][5] -= jac[i] * d;
                }
            }
            for k in (0..5).filter(|&k| !free[k]) {
                for i in 0..5 {
                    m[i][k] = 0.0;
                    m[k][i] = 0.0;
                }
                m[k][k] = 1.0;
                m[k][5] = 0.0;
            }
            let mut improved = false;
            while lambda < 1e8 {
                let mut damped = m;
                for i in 0..5 {
                    damped[i][i] += lambda * (m[i][i] + 1e-9);
                }
                let Some(mut step) = solve(damped) else {
                    lambda *= 10.0;
                    continue;
                };
                // Active set: a ratio at its bound that the step would push outside stays there,
                // and the other four parameters take the step that is best with it held.
                let at_bound = p[3] <= min_ratio || p[3] >= 1.0;
                let q_next = p[3] + step[3];
                if at_bound && (q_next < min_ratio || q_next > 1.0) {
                    for i in 0..5 {
                        damped[i][3] = 0.0;
                        damped[3][i] = 0.0;
                    }
                    damped[3][3] = 1.0;
                    damped[3][5] = 0.0;
                    let Some(held) = solve(damped) else {
                        lambda *= 10.0;
                        continue;
                    };
                    step = held;
                }
                let mut trial = p;
                for k in 0..5 {
                    trial[k] += step[k];
                }
                let candidate = Ellipse::from_params(clamp(trial));
                let trial_cost = self.ellipse_cost(s, &candidate);
                if trial_cost.is_finite() && trial_cost < cost {
                    let gain = cost - trial_cost;
                    e = candidate;
                    cost = trial_cost;
                    lambda = (lambda * 0.3).max(1e-9);
                    improved = gain > 1e-12 * cost.max(1e-30);
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
        }
        cost.is_finite().then_some((cost, e))
    }
}

enum Fitted {
    Circle { x: f64, y: f64, r: f64 },
    Ellipse(Ellipse),
}

impl Fitted {
    fn distance(&self, px: f64, py: f64) -> f64 {
        match self {
            Fitted::Circle { x, y, r } => (px - x).hypot(py - y) - r,
            Fitted::Ellipse(e) => e.frame().distance(px, py),
        }
    }

    /// [`distance`](Self::distance) and its derivatives by `(x, y, a, q, theta)` (a circle's
    /// radius is its `a`; it has no `q` or `theta`).
    fn distance_and_gradient(&self, px: f64, py: f64) -> (f64, [f64; 5]) {
        match *self {
            Fitted::Circle { x, y, r } => {
                let dist = (px - x).hypot(py - y);
                if dist == 0.0 {
                    return (-r, [0.0; 5]);
                }
                let gradient = [-(px - x) / dist, -(py - y) / dist, -1.0, 0.0, 0.0];
                (dist - r, gradient)
            }
            Fitted::Ellipse(e) => e.frame().distance_and_gradient(px, py),
        }
    }

    /// Which of `(x, y, a, q, theta)` the fit of `shape` was free to move: an axis ratio at its
    /// bound is held (a round outline then has no orientation either).
    fn free_parameters(&self, shape: LimbShape) -> [bool; 5] {
        match (self, shape) {
            (Fitted::Circle { .. }, _) => [true, true, true, false, false],
            (Fitted::Ellipse(e), LimbShape::Ellipse { min_axis_ratio }) => {
                let round = e.q >= 1.0;
                let interior = !round && e.q > min_axis_ratio;
                [true, true, true, interior, !round]
            }
            (Fitted::Ellipse(_), LimbShape::Oriented { semi_major, .. }) => {
                [true, true, semi_major.is_none(), false, false]
            }
            (Fitted::Ellipse(_), LimbShape::Circle) => [true, true, true, false, false],
        }
    }

    fn geometry(&self) -> (f64, f64, f64, f64, f64) {
        match *self {
            Fitted::Circle { x, y, r } => (x, y, r, r, 0.0),
            Fitted::Ellipse(e) => (e.x, e.y, e.a, e.q * e.a, e.theta),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limb::test_images::{coverage, in_tilted_ellipse};

    /// A uniformly bright, axis-aligned elliptic disc.
    fn disc(w: usize, h: usize, cx: f64, cy: f64, a: f64, b: f64) -> Vec<f32> {
        coverage(w, h, cx, cy, in_tilted_ellipse(a, b, 0.0))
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
            .fit(
                &img,
                w,
                h,
                &search(93.0, 82.0, 62.0),
                LimbShape::Ellipse {
                    min_axis_ratio: 0.6,
                },
            )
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
    fn oriented_fit_recovers_the_centre_with_or_without_the_semi_major_axis() {
        // A tilted ellipse (semi-axes 60 and 45, major axis at 25 deg), its sun-facing limb.
        let (w, h, cx, cy) = (200, 180, 97.4, 91.7);
        let (a, b, tilt) = (60.0f64, 45.0f64, 25f64.to_radians());
        let img = coverage(w, h, cx, cy, in_tilted_ellipse(a, b, tilt));
        let mut fitter = LimbFitter::new(1440);
        for semi_major in [None, Some(60.0)] {
            let fit = fitter
                .fit(
                    &img,
                    w,
                    h,
                    &search(92.0, 95.0, 55.0),
                    LimbShape::Oriented {
                        axis_ratio: 0.75,
                        theta: tilt,
                        semi_major,
                    },
                )
                .unwrap();
            assert!(
                (fit.x - cx).abs() < 0.1 && (fit.y - cy).abs() < 0.1,
                "{semi_major:?}: {fit:?}"
            );
            assert!(
                (fit.semi_major - 60.0).abs() < 0.1 && (fit.semi_minor - 45.0).abs() < 0.1,
                "{semi_major:?}: {fit:?}"
            );
        }
    }

    #[test]
    fn analytic_jacobian_matches_central_differences() {
        let e = Ellipse {
            x: 0.1,
            y: -0.2,
            a: 1.1,
            q: 0.8,
            theta: 0.7,
        };
        let p = e.params();
        for (px, py) in [(1.3, 0.2), (-0.4, 0.9), (0.2, -1.2), (0.9, 0.95)] {
            let (d, gradient) = e.frame().distance_and_gradient(px, py);
            assert!((d - e.frame().distance(px, py)).abs() < 1e-15);
            for k in 0..5 {
                let h = 1e-6;
                let (mut plus, mut minus) = (p, p);
                plus[k] += h;
                minus[k] -= h;
                let numeric = (Ellipse::from_params(plus).frame().distance(px, py)
                    - Ellipse::from_params(minus).frame().distance(px, py))
                    / (2.0 * h);
                assert!(
                    (gradient[k] - numeric).abs() < 1e-7 * numeric.abs().max(1.0),
                    "point ({px}, {py}) parameter {k}: {} vs {numeric}",
                    gradient[k]
                );
            }
        }
    }

    /// The reported covariance against the scatter of the fit over noise realisations: on a
    /// noisy disc, the centre's error divided by its reported sigma has a spread near 1 (a
    /// sigma neither inflated nor optimistic), and the coverage of a clean lit limb is full.
    #[test]
    fn covariance_matches_the_scatter_over_noise_realisations() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let (w, h, cx, cy, r) = (160, 140, 70.3, 66.8, 40.0);
        let clean = disc(w, h, cx, cy, r, r);
        let noise = Normal::new(0.0f32, 12.0).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut fitter = LimbFitter::new(1440);
        let (mut z2, mut n) = (0.0, 0);
        for _ in 0..60 {
            let img: Vec<f32> = clean.iter().map(|v| v + noise.sample(&mut rng)).collect();
            let fit = fitter
                .fit(&img, w, h, &search(68.0, 68.0, 43.0), LimbShape::Circle)
                .unwrap();
            assert!(fit.points_used as f64 >= 0.8 * fit.rays as f64, "{fit:?}");
            let [[vxx, _], [_, vyy]] = fit.centre_covariance;
            z2 += (fit.x - cx).powi(2) / vxx + (fit.y - cy).powi(2) / vyy;
            n += 2;
            assert!(fit.semi_major_variance.is_some_and(|v| v > 0.0));
        }
        // Measured 0.94 with this seed.
        let spread = (z2 / n as f64).sqrt();
        assert!(
            (0.6..1.6).contains(&spread),
            "error / sigma spread {spread}"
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

//! Procedural small-body shapes: a triaxial ellipsoid, roughened by a Gaussian random sphere
//! (Muinonen 1996; Muinonen & Lagerros 1998, A&A 333:753: `r = a exp(s - beta^2 / 2)`, `s` a sum
//! of real spherical harmonics with variances `beta^2 c_l 4 pi / (2l + 1)`, `c_l ~ l^-nu`), with
//! an equatorial ridge (Didymos' spinning top), and craters and boulders stamped with power-law
//! size distributions. The mesh is stretched along its axes to the configured extents' proportions
//! and scaled to the configured volume-equivalent radius.

use clamb_core::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal, UnitSphere};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::SceneError;
use super::mesh::{Mesh, direction};

/// Everything that defines one procedural body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeConfig {
    /// Full extents along x, y, z (z = spin pole), m: those of the base ellipsoid, and the
    /// proportions of the finished body's bounding box (its size comes from `mean_radius_m`).
    pub extents_m: [f64; 3],
    /// The volume-equivalent radius the final mesh is scaled to, m.
    pub mean_radius_m: f64,
    /// Relative standard deviation of the Gaussian random sphere radius (0 = smooth).
    pub grs_sigma: f64,
    /// Power-law index of the Legendre weights `c_l ~ l^-nu`.
    pub grs_nu: f64,
    /// Lowest and highest spherical-harmonic degree. Degree 2 is an ellipsoid's own: a body
    /// whose base ellipsoid is its measured shape starts at 3, so that the roughening does not
    /// turn the published axes into other ones.
    #[serde(default = "grs_min_degree_irregular")]
    pub grs_min_degree: usize,
    pub grs_max_degree: usize,
    /// Relative height of the equatorial ridge and its half-width in latitude (deg).
    pub ridge_height: f64,
    pub ridge_width_deg: f64,
    /// Number of craters, smallest and largest diameter (m), cumulative power-law index.
    pub craters: usize,
    pub crater_diameter_m: [f64; 2],
    pub crater_slope: f64,
    /// Number of boulders, smallest and largest diameter (m), cumulative power-law index.
    pub boulders: usize,
    pub boulder_diameter_m: [f64; 2],
    pub boulder_slope: f64,
    /// Mesh resolution: colatitude rows and longitude columns.
    pub grid: [usize; 2],
    /// Seed of the shape's random draws.
    pub seed: u64,
}

impl ShapeConfig {
    /// Didymos: oblate spinning top (851 x 849 x 620 m, mean radius 382.5 m, DESIGN.md).
    pub fn didymos() -> Self {
        Self {
            extents_m: [851.0, 849.0, 620.0],
            mean_radius_m: 382.5,
            grs_sigma: 0.02,
            grs_nu: 3.0,
            grs_min_degree: 3,
            grs_max_degree: 16,
            ridge_height: 0.02,
            ridge_width_deg: 14.0,
            craters: 80,
            crater_diameter_m: [15.0, 160.0],
            crater_slope: 2.0,
            boulders: 400,
            boulder_diameter_m: [4.0, 30.0],
            boulder_slope: 2.5,
            grid: [320, 640],
            seed: 65803,
        }
    }

    /// Dimorphos: 177 x 174 x 116 m, volume-equivalent diameter 151 m, irregular.
    pub fn dimorphos() -> Self {
        Self {
            extents_m: [177.0, 174.0, 116.0],
            mean_radius_m: 75.5,
            grs_sigma: 0.1,
            grs_nu: 3.0,
            grs_min_degree: grs_min_degree_irregular(),
            grs_max_degree: 10,
            ridge_height: 0.0,
            ridge_width_deg: 10.0,
            craters: 15,
            crater_diameter_m: [5.0, 40.0],
            crater_slope: 2.0,
            boulders: 120,
            boulder_diameter_m: [2.0, 10.0],
            boulder_slope: 2.5,
            grid: [128, 256],
            seed: 2022,
        }
    }

    /// The same body without roughness, ridge, craters or boulders: the smooth ellipsoid of its
    /// extents' proportions and its volume-equivalent radius.
    pub fn smoothed(&self) -> Self {
        Self {
            grs_sigma: 0.0,
            ridge_height: 0.0,
            craters: 0,
            boulders: 0,
            ..self.clone()
        }
    }

    /// A smooth sphere of `radius_m` (for analytic checks).
    pub fn sphere(radius_m: f64) -> Self {
        let d = 2.0 * radius_m;
        Self {
            extents_m: [d, d, d],
            mean_radius_m: radius_m,
            grs_sigma: 0.0,
            grs_nu: 3.0,
            grs_min_degree: 2,
            grs_max_degree: 2,
            ridge_height: 0.0,
            ridge_width_deg: 10.0,
            craters: 0,
            crater_diameter_m: [1.0, 2.0],
            crater_slope: 2.0,
            boulders: 0,
            boulder_diameter_m: [1.0, 2.0],
            boulder_slope: 2.5,
            grid: [256, 512],
            seed: 0,
        }
    }

    fn validate(&self) -> Result<(), SceneError> {
        let bad = |what: &str| Err(SceneError::Config(format!("shape: {what}")));
        if !self.extents_m.iter().all(|e| e.is_finite() && *e > 0.0) {
            return bad("extents must be positive");
        }
        if !(self.mean_radius_m.is_finite() && self.mean_radius_m > 0.0) {
            return bad("mean radius must be positive");
        }
        if !(0.0..=1.0).contains(&self.grs_sigma) || !self.grs_nu.is_finite() {
            return bad("grs_sigma must be in 0..=1");
        }
        if self.grs_max_degree > 64 || !(2..=self.grs_max_degree).contains(&self.grs_min_degree) {
            return bad("grs degrees need 2 <= grs_min_degree <= grs_max_degree <= 64");
        }
        if !(0.0..=0.5).contains(&self.ridge_height)
            || self.ridge_width_deg.is_nan()
            || self.ridge_width_deg <= 0.0
        {
            return bad("ridge_height in 0..=0.5 and a positive ridge width");
        }
        for (name, [lo, hi], slope) in [
            ("crater", self.crater_diameter_m, self.crater_slope),
            ("boulder", self.boulder_diameter_m, self.boulder_slope),
        ] {
            if !(lo > 0.0 && hi > lo && hi.is_finite() && slope > 0.0) {
                return bad(&format!(
                    "{name} diameters need 0 < min < max and a positive slope"
                ));
            }
        }
        if self.craters > 100_000 || self.boulders > 100_000 {
            return bad("at most 100 000 craters and boulders");
        }
        let [rows, cols] = self.grid;
        if !(8..=4096).contains(&rows) || !(16..=8192).contains(&cols) {
            return bad("grid rows in 8..=4096, columns in 16..=8192");
        }
        Ok(())
    }

    /// Builds the body's mesh (centroid at the origin, scaled to the mean radius).
    pub fn build(&self) -> Result<Mesh, SceneError> {
        self.validate()?;
        let [rows, cols] = self.grid;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let grs = GaussianRandomSphere::draw(self, &mut rng);
        let features = draw_features(self, &mut rng);
        let [a, b, c] = self.extents_m.map(|e| e / 2.0);
        let ridge_width = self.ridge_width_deg.to_radians();
        let radius_at = |theta: f64, phi: f64, s: f64, near: &[&Feature]| {
            let u = direction(theta, phi);
            let ellipsoid =
                1.0 / ((u.x / a).powi(2) + (u.y / b).powi(2) + (u.z / c).powi(2)).sqrt();
            let latitude = std::f64::consts::FRAC_PI_2 - theta;
            let ridge = 1.0 + self.ridge_height * (-(latitude / ridge_width).powi(2)).exp();
            let base = ellipsoid * ridge * (s - grs.beta2 / 2.0).exp();
            base + features.relief(near, u)
        };
        let longitudes = Longitudes::new(grs.max_degree, cols);
        let mut grid = vec![0.0; rows * cols];
        // Rows are independent: each one sums in the same order whatever thread computes it.
        grid.par_chunks_mut(cols).enumerate().for_each(|(i, out)| {
            let theta = std::f64::consts::PI * (i as f64 + 0.5) / rows as f64;
            let row = grs.row(theta, &longitudes);
            let near = features.near_colatitude(theta);
            for (j, r) in out.iter_mut().enumerate() {
                let phi = 2.0 * std::f64::consts::PI * j as f64 / cols as f64;
                *r = radius_at(theta, phi, row[j], &near).max(0.05 * c);
            }
        });
        let pole_longitude = Longitudes::new(grs.max_degree, 1);
        let poles = [0.0, std::f64::consts::PI].map(|theta| {
            let s = grs.row(theta, &pole_longitude)[0];
            radius_at(theta, 0.0, s, &features.near_colatitude(theta)).max(0.05 * c)
        });
        let mesh = Mesh::from_radius_grid(&grid, rows, cols, poles);
        // The ridge and the boulders stand out of the base ellipsoid by different amounts along
        // the axes: restore the configured proportions, then the size.
        let extents = mesh.extents();
        let reference = self.extents_m[0];
        let mut mesh = mesh.stretched(std::array::from_fn(|k| {
            self.extents_m[k] / reference * extents[0] / extents[k]
        }));
        let scale = self.mean_radius_m / mesh.volume_equivalent_radius();
        mesh.scale(scale);
        Ok(mesh)
    }
}

/// The lowest roughening degree of an irregular body (and of configurations written before the
/// setting existed): degree 2 included.
fn grs_min_degree_irregular() -> usize {
    2
}

/// `sin(m phi)` and `cos(m phi)` for every order `m` up to the highest degree at `cols` equally
/// spaced longitudes from 0: the same for every colatitude row, so computed once.
struct Longitudes {
    orders: usize,
    /// `(sin, cos)` of `m phi_j`, indexed `[j * orders + m]`.
    sin_cos: Vec<(f64, f64)>,
}

impl Longitudes {
    fn new(max_degree: usize, cols: usize) -> Self {
        let orders = max_degree + 1;
        let sin_cos = (0..cols)
            .flat_map(|j| {
                let phi = 2.0 * std::f64::consts::PI * j as f64 / cols as f64;
                (0..orders).map(move |m| (m as f64 * phi).sin_cos())
            })
            .collect();
        Self { orders, sin_cos }
    }
}

/// The random harmonic part `s(theta, phi)` of a Gaussian random sphere.
struct GaussianRandomSphere {
    /// `beta^2 = ln(1 + sigma^2)`.
    beta2: f64,
    max_degree: usize,
    /// Coefficients of `cos(m phi)` and `sin(m phi)`, indexed `[l][m]`.
    cos: Vec<Vec<f64>>,
    sin: Vec<Vec<f64>>,
}

impl GaussianRandomSphere {
    fn draw(config: &ShapeConfig, rng: &mut ChaCha8Rng) -> Self {
        let beta2 = (1.0 + config.grs_sigma.powi(2)).ln();
        let lmax = config.grs_max_degree;
        let weights: Vec<f64> = (0..=lmax)
            .map(|l| {
                if l >= config.grs_min_degree {
                    (l as f64).powf(-config.grs_nu)
                } else {
                    0.0
                }
            })
            .collect();
        let total: f64 = weights.iter().sum();
        let mut cos = vec![vec![0.0; lmax + 1]; lmax + 1];
        let mut sin = vec![vec![0.0; lmax + 1]; lmax + 1];
        for l in config.grs_min_degree..=lmax {
            let variance =
                beta2 * weights[l] / total * 4.0 * std::f64::consts::PI / (2 * l + 1) as f64;
            let normal = Normal::new(0.0, variance.sqrt()).expect("finite variance");
            for m in 0..=l {
                cos[l][m] = normal.sample(rng);
                if m > 0 {
                    sin[l][m] = normal.sample(rng);
                }
            }
        }
        Self {
            beta2,
            max_degree: lmax,
            cos,
            sin,
        }
    }

    /// `s` along one colatitude at the longitudes of `longitudes`.
    #[allow(clippy::needless_range_loop)] // the (l, m) indices are the maths
    fn row(&self, theta: f64, longitudes: &Longitudes) -> Vec<f64> {
        let lmax = self.max_degree;
        debug_assert_eq!(longitudes.orders, lmax + 1);
        let p = normalized_legendre(lmax, theta.cos());
        // Per order m: A_m = sum_l c_lm P_lm, B_m = sum_l s_lm P_lm (orthonormal real harmonics
        // carry sqrt(2) for m > 0).
        let mut a = vec![0.0; lmax + 1];
        let mut b = vec![0.0; lmax + 1];
        for m in 0..=lmax {
            let k = if m == 0 {
                1.0
            } else {
                std::f64::consts::SQRT_2
            };
            for l in m.max(2)..=lmax {
                a[m] += k * self.cos[l][m] * p[l][m];
                b[m] += k * self.sin[l][m] * p[l][m];
            }
        }
        longitudes
            .sin_cos
            .chunks_exact(longitudes.orders)
            .map(|orders| {
                orders
                    .iter()
                    .enumerate()
                    .map(|(m, &(s, c))| a[m] * c + b[m] * s)
                    .sum()
            })
            .collect()
    }
}

/// Orthonormal associated Legendre functions `P_lm(x) sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!)`, indexed
/// `[l][m]` for `0 <= m <= l <= lmax`, by the standard stable recurrences in `l`.
#[allow(clippy::needless_range_loop)] // the (l, m) indices are the maths
pub fn normalized_legendre(lmax: usize, x: f64) -> Vec<Vec<f64>> {
    let mut p = vec![vec![0.0; lmax + 1]; lmax + 1];
    let s = (1.0 - x * x).max(0.0).sqrt();
    p[0][0] = (1.0 / (4.0 * std::f64::consts::PI)).sqrt();
    for m in 1..=lmax {
        p[m][m] = -((2 * m + 1) as f64 / (2 * m) as f64).sqrt() * s * p[m - 1][m - 1];
    }
    for m in 0..lmax {
        p[m + 1][m] = x * ((2 * m + 3) as f64).sqrt() * p[m][m];
    }
    for m in 0..=lmax {
        for l in m + 2..=lmax {
            let (lf, mf) = (l as f64, m as f64);
            let a = ((4.0 * lf * lf - 1.0) / (lf * lf - mf * mf)).sqrt();
            let b = (((lf - 1.0).powi(2) - mf * mf) / (4.0 * (lf - 1.0).powi(2) - 1.0)).sqrt();
            p[l][m] = a * (x * p[l - 1][m] - b * p[l - 2][m]);
        }
    }
    p
}

/// A crater or boulder: centre direction, radius (m) and kind.
struct Feature {
    centre: Vec3,
    radius: f64,
    crater: bool,
    /// Colatitude of the centre, rad.
    colatitude: f64,
    /// Angular radius of the relief, rad, and the cosine of its rejection angle (reach capped at pi).
    reach: f64,
    cos_reach: f64,
}

impl Feature {
    fn new(centre: Vec3, radius: f64, crater: bool, body_radius: f64) -> Self {
        let reach = if crater { 2.0 } else { 3.0 } * radius / body_radius;
        Self {
            centre,
            radius,
            crater,
            colatitude: centre.z.clamp(-1.0, 1.0).acos(),
            reach,
            cos_reach: reach.min(std::f64::consts::PI).cos(),
        }
    }
}

struct Features {
    list: Vec<Feature>,
    /// The body's nominal radius, to turn angles into arc lengths.
    body_radius: f64,
}

/// Draws a diameter from a cumulative power law `N(>D) ~ D^-slope` truncated to `[lo, hi]`.
fn power_law(rng: &mut ChaCha8Rng, [lo, hi]: [f64; 2], slope: f64) -> f64 {
    let u: f64 = rng.r#gen();
    let (a, b) = (lo.powf(-slope), hi.powf(-slope));
    (a - u * (a - b)).powf(-1.0 / slope)
}

fn draw_features(config: &ShapeConfig, rng: &mut ChaCha8Rng) -> Features {
    let mut list = Vec::with_capacity(config.craters + config.boulders);
    for crater in
        std::iter::repeat_n(true, config.craters).chain(std::iter::repeat_n(false, config.boulders))
    {
        let (range, slope) = if crater {
            (config.crater_diameter_m, config.crater_slope)
        } else {
            (config.boulder_diameter_m, config.boulder_slope)
        };
        let d = power_law(rng, range, slope);
        let [x, y, z]: [f64; 3] = UnitSphere.sample(rng);
        list.push(Feature::new(
            Vec3::new(x, y, z),
            d / 2.0,
            crater,
            config.mean_radius_m,
        ));
    }
    Features {
        list,
        body_radius: config.mean_radius_m,
    }
}

impl Features {
    /// The features whose relief can reach colatitude `theta`, in drawing order (so that the
    /// relief sums over them in the same order as over the whole list). The angle between two
    /// directions is at least their colatitude difference; the margin keeps every feature the
    /// dot-product test in [`Self::relief`] could accept despite rounding.
    fn near_colatitude(&self, theta: f64) -> Vec<&Feature> {
        const MARGIN_RAD: f64 = 1e-4;
        self.list
            .iter()
            .filter(|f| (f.colatitude - theta).abs() <= f.reach + MARGIN_RAD)
            .collect()
    }

    /// The radial relief (m) at direction `u` of the features in `near` (those of
    /// [`Self::near_colatitude`] at `u`'s colatitude).
    fn relief(&self, near: &[&Feature], u: Vec3) -> f64 {
        let mut h = 0.0;
        for f in near {
            // Cheap rejection on the chord before the arc-cosine.
            let cos = u.dot(f.centre);
            if cos < f.cos_reach {
                continue;
            }
            let x = cos.clamp(-1.0, 1.0).acos() * self.body_radius / f.radius;
            h += if f.crater {
                // Paraboloid bowl of depth 0.2 D, a raised rim of 0.04 D (Pike 1977 proportions).
                let depth = 0.4 * f.radius;
                let rim = 0.08 * f.radius;
                if x < 1.0 {
                    (depth + rim) * (x * x - 1.0) + rim
                } else {
                    rim * (-((x - 1.0) / 0.35).powi(2)).exp()
                }
            } else {
                // Gaussian bump as tall as its radius.
                f.radius * (-2.0 * x * x).exp()
            };
        }
        h
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legendre_matches_closed_forms() {
        let x: f64 = 0.3;
        let p = normalized_legendre(3, x);
        let k = |v: f64| v / (4.0 * std::f64::consts::PI).sqrt();
        assert!((p[0][0] - k(1.0)).abs() < 1e-14);
        assert!((p[1][0] - k(3f64.sqrt() * x)).abs() < 1e-14);
        assert!((p[2][0] - k(5f64.sqrt() * 0.5 * (3.0 * x * x - 1.0))).abs() < 1e-14);
        // |P_11| = sqrt(3/2) sin(theta) / sqrt(4 pi) (Condon-Shortley sign negative).
        assert!((p[1][1] + k((1.5f64).sqrt() * (1.0 - x * x).sqrt())).abs() < 1e-14);
        // P_33 = -sqrt(35/16) sin^3 / sqrt(4 pi) with our sqrt(2)-free convention.
        let s3 = (1.0 - x * x).powf(1.5);
        assert!((p[3][3] + k((35.0f64 / 16.0).sqrt() * s3)).abs() < 1e-14);
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn harmonics_are_orthonormal() {
        // Gauss-free check: midpoint quadrature of P_lm P_l'm over the sphere (times 2 pi, with the
        // sqrt(2) of m > 0 folded in as a factor 1/2 of the longitude integral of cos^2).
        let lmax = 6;
        let n = 4000;
        let mut gram = vec![vec![0.0; lmax + 1]; lmax + 1];
        let m = 2;
        for i in 0..n {
            let theta = std::f64::consts::PI * (i as f64 + 0.5) / n as f64;
            let p = normalized_legendre(lmax, theta.cos());
            let w = theta.sin() * std::f64::consts::PI / n as f64 * std::f64::consts::PI * 2.0;
            for l in m..=lmax {
                for l2 in m..=lmax {
                    gram[l][l2] += p[l][m] * p[l2][m] * w;
                }
            }
        }
        for l in m..=lmax {
            for l2 in m..=lmax {
                let expected = if l == l2 { 1.0 } else { 0.0 };
                assert!((gram[l][l2] - expected).abs() < 1e-5, "{l} {l2}");
            }
        }
    }

    #[test]
    fn sphere_config_builds_a_sphere() {
        let mesh = ShapeConfig::sphere(100.0).build().unwrap();
        assert!((mesh.volume_equivalent_radius() - 100.0).abs() < 1e-9);
        let r: Vec<f64> = mesh.vertices.iter().map(|v| v.norm()).collect();
        let (lo, hi) = r
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        // The inscribed polyhedron is scaled up by a hair to keep the volume, and stretched by a
        // few 1e-5 to equal extents (its poles are vertices, its equator falls between rows).
        assert!(hi - lo < 5e-3 && (hi - 100.0).abs() < 0.05, "{lo} {hi}");
    }

    #[test]
    fn didymos_is_an_oblate_top_of_the_configured_size() {
        let mut config = ShapeConfig::didymos();
        config.grid = [96, 192];
        let mesh = config.build().unwrap();
        assert!((mesh.volume_equivalent_radius() - 382.5).abs() < 1e-6);
        assert!(mesh.centroid().norm() < 1e-6);
        // The published proportions (851 x 849 x 620 m), whatever the roughening added.
        let [x, y, z] = mesh.extents();
        assert!((x / y - 851.0 / 849.0).abs() < 1e-3, "{x} {y} {z}");
        assert!((z / x - 620.0 / 851.0).abs() < 1e-3, "{x} {y} {z}");
        assert!((840.0..900.0).contains(&x), "{x} {y} {z}");
    }

    #[test]
    fn didymos_at_the_default_grid_keeps_the_proportions_and_its_equator_is_round_to_a_few_percent()
    {
        // The mesh the scenes render (`--nocapture` prints the figures docs/campaign.md quotes).
        let mesh = ShapeConfig::didymos().build().unwrap();
        let [x, y, z] = mesh.extents();
        assert!((x / y - 851.0 / 849.0).abs() < 1e-3 && (z / x - 620.0 / 851.0).abs() < 1e-3);
        // Equatorial half-widths (support along the equator, both ways) every 15 deg.
        let widths: Vec<f64> = (0..24)
            .map(|k| {
                let (s, c) = (k as f64 * 15f64.to_radians()).sin_cos();
                mesh.vertices
                    .iter()
                    .map(|v| v.x * c + v.y * s)
                    .fold(f64::MIN, f64::max)
            })
            .collect();
        let (lo, hi) = widths
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &w| (a.min(w), b.max(w)));
        println!(
            "Didymos mesh: extents {x:.0} x {y:.0} x {z:.0} m, volume-equivalent radius {:.1} m, \
             equatorial half-widths {lo:.0}-{hi:.0} m",
            mesh.volume_equivalent_radius()
        );
        // A spinning top, not an elongated body: the old degree-2 roughening spread them 400-469 m.
        assert!(hi / lo < 1.1, "{lo} {hi}");
    }

    #[test]
    fn same_seed_same_shape_other_seed_other_shape() {
        let mut config = ShapeConfig::dimorphos();
        config.grid = [32, 64];
        let a = config.build().unwrap();
        let b = config.build().unwrap();
        config.seed += 1;
        let c = config.build().unwrap();
        assert_eq!(a.vertices, b.vertices);
        assert_ne!(a.vertices, c.vertices);
    }

    #[test]
    fn relief_of_the_nearby_features_is_the_relief_of_all() {
        // The colatitude pre-selection must drop only features the full test rejects: the sums
        // agree to the bit, poles and band edges included.
        let config = ShapeConfig::didymos();
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let features = draw_features(&config, &mut rng);
        let all: Vec<&Feature> = features.list.iter().collect();
        let mut nonzero = 0;
        for i in 0..=400 {
            let theta = std::f64::consts::PI * i as f64 / 400.0;
            let near = features.near_colatitude(theta);
            assert!(near.len() <= all.len());
            for j in 0..97 {
                let u = direction(theta, 2.0 * std::f64::consts::PI * j as f64 / 97.0);
                let expected = features.relief(&all, u);
                assert_eq!(features.relief(&near, u).to_bits(), expected.to_bits());
                nonzero += usize::from(expected != 0.0);
            }
        }
        assert!(nonzero > 5000, "{nonzero}");
    }

    #[test]
    fn power_law_stays_in_range_and_favours_small_sizes() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let draws: Vec<f64> = (0..10_000)
            .map(|_| power_law(&mut rng, [10.0, 100.0], 2.0))
            .collect();
        assert!(draws.iter().all(|d| (10.0..=100.0).contains(d)));
        // P(D > 20) = (20^-2 - 100^-2) / (10^-2 - 100^-2) = 0.2424...
        let frac = draws.iter().filter(|&&d| d > 20.0).count() as f64 / 1e4;
        assert!((frac - 0.2424).abs() < 0.015, "{frac}");
    }
}

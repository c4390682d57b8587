//! Lit-limb refinement (beyond the paper): sub-pixel edge points on the sun-facing limb, fitted
//! with a circle (spherical body) or an ellipse (oblate body), with iterative outlier rejection.
//!
//! Why: the paper's CLAMB (section 6) is biased because a sphere template circumscribes an oblate,
//! irregular body, and its centre then shifts along the sun direction by about the radius error.
//! The sun-facing limb is a sharp step (brightness `limb normal . sun` times albedo) and its
//! silhouette is centred on the body's centre of mass for an ellipsoid; the terminator side is soft
//! and is excluded by requiring a Lambert incidence of at least `min_incidence` at the limb.
//! Points disturbed by Dimorphos or bad pixels are rejected by a 3-MAD test on the fit residuals.
//!
//! The ellipse is parametric (centre, semi-major axis, axis ratio, orientation) with the axis
//! ratio bounded below by what the body allows, fitted by Levenberg-Marquardt on the Sampson
//! distance: a free conic on a half-limb of a rough body is ill-posed (on the fly-by it fell back
//! in 70 of 100 frames, or drifted hundreds of pixels). When the body's pole is known, the axis
//! ratio and orientation are too ([`LimbShape::Oriented`]), and only the centre (and perhaps the
//! size) is fitted.
//!
//! Parts: [`LimbFitter`] finds the edge points and fits one shape (`fitter.rs`);
//! [`CuspLocator`] finds the cusps of the lit region (`cusps.rs`); the silhouette of an oblate
//! spheroid of known pole is in `outline.rs`; [`BodyLimbFitter`], here, fits a body's limb with
//! them as the improved CLAMB chain uses it.

mod cusps;
mod fitter;
mod outline;

pub use cusps::{CuspLocator, Cusps};
pub use fitter::LimbFitter;

use crate::config::BodyConfig;
use crate::geometry::Vec3;
use outline::Outline;

/// Shape fitted to the limb points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LimbShape {
    /// A circle (a spherical body).
    Circle,
    /// An ellipse of free orientation whose minor / major axis ratio is at least `min_axis_ratio`.
    Ellipse {
        /// The smallest minor / major axis ratio allowed, in `(0, 1]`.
        min_axis_ratio: f64,
    },
    /// An ellipse of known axis ratio and major-axis angle, as an oblate body of known pole
    /// outlines: the centre is fitted, and the semi-major axis unless given.
    Oriented {
        /// Minor / major axis ratio.
        axis_ratio: f64,
        /// Angle of the major axis from the image x axis, rad.
        theta: f64,
        /// The semi-major axis, pixels; `None` fits it.
        semi_major: Option<f64>,
    },
}

/// Result of a limb fit, in the fitted image's pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimbFit {
    /// Centre x.
    pub x: f64,
    /// Centre y.
    pub y: f64,
    /// Semi-major axis (the radius for a circle).
    pub semi_major: f64,
    /// Semi-minor axis (the radius for a circle).
    pub semi_minor: f64,
    /// Angle of the major axis from the image x axis, rad (0 for a circle).
    pub theta: f64,
    /// Edge points kept after outlier rejection.
    pub points_used: usize,
    /// Edge points found.
    pub points_found: usize,
    /// RMS geometric residual of the kept points, pixels.
    pub rms: f64,
    /// Rays searched for an edge: the directions of the expected lit limb (incidence at least
    /// [`LimbSearch::min_incidence`]). `points_used / rays` is the fraction of it the fit used.
    pub rays: usize,
    /// Covariance of the centre `(x, y)`, pixels squared: the least-squares covariance scaled by
    /// the residuals and by their correlation along the limb (see [`LimbFitter::refit`]).
    pub centre_covariance: [[f64; 2]; 2],
    /// Variance of the semi-major axis, pixels squared; `None` when the size was given, not
    /// fitted.
    pub semi_major_variance: Option<f64>,
}

/// Where to look and what the image looks like.
#[derive(Debug, Clone, Copy)]
pub struct LimbSearch {
    /// Initial centre x (from the correlation).
    pub x: f64,
    /// Initial centre y.
    pub y: f64,
    /// Initial radius: the rays search `[radius - inner, radius + outer]` from the centre.
    pub radius: f64,
    /// Search span inside the initial radius, pixels.
    pub inner: f64,
    /// Search span outside the initial radius, pixels.
    pub outer: f64,
    /// Image-plane x component of the unit sun vector.
    pub sun_x: f64,
    /// Image-plane y component of the unit sun vector.
    pub sun_y: f64,
    /// Rays are used where the limb's Lambert incidence (ray direction . image sun) is at
    /// least this.
    pub min_incidence: f64,
    /// A pixel above this is lit.
    pub bright_threshold: f32,
}

/// A body's limb as the improved CLAMB chain fits it (see [`BodyLimbFitter::fit`]), in the
/// fitted image's pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyLimb {
    /// The limb fit: a circle for a spherical body, an ellipse for an oblate one.
    pub fit: LimbFit,
    /// Oblate body: the cusps of the lit region, when found.
    pub cusps: Option<Cusps>,
    /// The unit spin pole the silhouette was fitted with; `None` when none was given or the body
    /// is spherical.
    pub pole: Option<Vec3>,
    /// What set the silhouette's size.
    pub sizing: LimbSizing,
    /// The limb is too rough for its curvature to size the silhouette (RMS above
    /// `SMOOTH_LIMB_RMS`), yet the curvature sized it: the other sizing was not possible (the
    /// cusps cut by the image border). The size and the centre along the sun are then guesses.
    pub rough_curvature: bool,
}

/// What sets the size of a fitted silhouette (see [`BodyLimbFitter::fit`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimbSizing {
    /// The limb's own curvature: the fit's semi-major axis is a free parameter.
    Curvature,
    /// The cusps' separation across the sun (an oblate body of known pole, rough limb).
    Cusps,
    /// The lit area (an oblate body of unknown pole, rough limb).
    LitArea,
}

impl BodyLimb {
    /// The body centre: the fit's, moved across the sun onto the cusps' midpoint when they were
    /// found (the ellipse's across-sun centre is its weak coordinate; the cusps fix it), except
    /// for the known pole's silhouette fitted to a smooth limb by its own curvature: that fit
    /// places the centre across the sun from both ends of the lit limb, better than the cusps'
    /// tapered tips, and a cusp cut by the border or touched by the other body cannot move it.
    pub fn centre(&self) -> (f64, f64) {
        let (mut x, mut y) = (self.fit.x, self.fit.y);
        if self.pole.is_some() && self.sizing == LimbSizing::Curvature {
            return (x, y);
        }
        if let Some(c) = self.cusps {
            let (dx, dy) = c.shift_from(x, y);
            x += dx;
            y += dy;
        }
        (x, y)
    }
}

/// A limb-fit RMS residual (working pixels) below which the limb is smooth enough for its own
/// curvature to size the silhouette (the known-pole one, or a free ellipse). Measured with a
/// temporary print of `LimbFit::rms` (the report does not carry it): about 0.1 px on the rendered
/// ellipsoids of tests/clamb_oblate.rs, 1 to 11 px on the rough fly-by frames.
const SMOOTH_LIMB_RMS: f64 = 0.5;

/// Lit pixels within this many semi-major axes of the limb-fit centre count for the cusps: the
/// body's rough limb reaches a few per cent past the fitted ellipse, a second body farther out
/// does not count.
const CUSP_REACH: f64 = 1.1;

/// Fits the limb of one body (its size and shape from [`BodyConfig`]); buffers made once.
#[derive(Debug)]
pub struct BodyLimbFitter {
    body: BodyConfig,
    /// Polar / equatorial axis ratio of the body as an oblate spheroid.
    polar_ratio: f64,
    fitter: LimbFitter,
    cusps: CuspLocator,
}

impl BodyLimbFitter {
    /// Buffers for up to `max_rays` limb points and cusp offsets up to `max_reach` pixels.
    pub fn new(body: BodyConfig, max_rays: usize, max_reach: usize) -> Self {
        Self {
            body,
            // An oblate spheroid of equatorial diameter D and mean (volume-equivalent) diameter d
            // has polar / equatorial = (d / D)^3; its silhouette's axis ratio lies between that
            // (equator-on) and 1 (pole-on).
            polar_ratio: (body.mean_diameter_m / body.equatorial_diameter_m).powi(3),
            fitter: LimbFitter::new(max_rays),
            cusps: CuspLocator::new(max_reach),
        }
    }

    /// Fits the body's sun-facing limb in `img` (`w x h`) from `search`: a circle for a
    /// spherical body; for an oblate one the silhouette the unit `pole` implies (when given) or
    /// a free ellipse of bounded axis ratio, with the cusps of the lit region. `coarse_radius`
    /// is the radius from the lit area (the paper's coarse radius, `img` pixels). `None` when
    /// the limb fit fails.
    ///
    /// A limb the ellipse fits to a fraction of a pixel sizes the silhouette by its curvature,
    /// better than the tapered cusp tips do (1.7 % short on Lambert ellipsoids, see the width
    /// tail in `cusps.rs`). A rougher limb cannot, and the silhouette is sized again, then
    /// refitted for the centre alone:
    /// - with the pole, whose silhouette is known but for its size, by the cusps: they are its
    ///   extremes across the sun, so their half-width is its support there;
    /// - without it, by the lit area: a free ellipse cannot tell an elongated outline from a
    ///   round one on a half-limb (on the rough fly-by 14 of 100 fits came out 18-33 % small);
    ///   its axis ratio and orientation are kept.
    pub fn fit(
        &mut self,
        img: &[f32],
        w: usize,
        h: usize,
        search: &LimbSearch,
        pole: Option<Vec3>,
        coarse_radius: f64,
    ) -> Option<BodyLimb> {
        if self.body.is_spherical() {
            let fit = self.fitter.fit(img, w, h, search, LimbShape::Circle)?;
            return Some(BodyLimb {
                fit,
                cusps: None,
                pole: None,
                sizing: LimbSizing::Curvature,
                rough_curvature: false,
            });
        }
        let outline = pole.map(|p| Outline::of_spheroid(p, self.polar_ratio));
        let shape = outline.map_or(
            LimbShape::Ellipse {
                min_axis_ratio: self.polar_ratio,
            },
            |o| o.shape(None),
        );
        let fit = self.fitter.fit(img, w, h, search, shape)?;
        let cusps = self.cusps.locate(
            img,
            w,
            h,
            (fit.x, fit.y),
            CUSP_REACH * fit.semi_major,
            (search.sun_x, search.sun_y),
            search.bright_threshold,
        );
        if fit.rms <= SMOOTH_LIMB_RMS {
            return Some(BodyLimb {
                fit,
                cusps,
                pole,
                sizing: LimbSizing::Curvature,
                rough_curvature: false,
            });
        }
        let sized = match outline {
            Some(o) => cusps.map(|c| o.shape(Some(o.semi_major_for(c.half_width, c.axis)))),
            None => Some(LimbShape::Oriented {
                axis_ratio: fit.semi_minor / fit.semi_major,
                theta: fit.theta,
                semi_major: Some(
                    coarse_radius * self.body.equatorial_diameter_m / self.body.mean_diameter_m,
                ),
            }),
        };
        let sizing = if outline.is_some() {
            LimbSizing::Cusps
        } else {
            LimbSizing::LitArea
        };
        Some(
            match sized.and_then(|shape| self.fitter.refit(search, shape)) {
                Some(fit) => BodyLimb {
                    fit,
                    cusps,
                    pole,
                    sizing,
                    rough_curvature: false,
                },
                None => BodyLimb {
                    fit,
                    cusps,
                    pole,
                    sizing: LimbSizing::Curvature,
                    rough_curvature: true,
                },
            },
        )
    }
}

/// Synthetic limb images for the tests of this module's parts.
#[cfg(test)]
mod test_images {

    /// 200 DN times the fraction of each pixel inside the region `inside(dx, dy)` (offsets from
    /// `(cx, cy)`), by 8 x 8 supersampling.
    pub(super) fn coverage(
        w: usize,
        h: usize,
        cx: f64,
        cy: f64,
        inside: impl Fn(f64, f64) -> bool,
    ) -> Vec<f32> {
        let mut img = vec![0.0f32; w * h];
        for y in 0..h {
            for x in 0..w {
                let mut hits = 0;
                for sy in 0..8 {
                    for sx in 0..8 {
                        let dx = x as f64 - 0.5 + (sx as f64 + 0.5) / 8.0 - cx;
                        let dy = y as f64 - 0.5 + (sy as f64 + 0.5) / 8.0 - cy;
                        hits += inside(dx, dy) as u32;
                    }
                }
                img[y * w + x] = 200.0 * hits as f32 / 64.0;
            }
        }
        img
    }

    /// Inside an ellipse of semi-axes `a`, `b` with the major axis at `tilt` (offsets from the
    /// centre).
    pub(super) fn in_tilted_ellipse(a: f64, b: f64, tilt: f64) -> impl Fn(f64, f64) -> bool {
        move |dx, dy| {
            let u = (dx * tilt.cos() + dy * tilt.sin()) / a;
            let v = (-dx * tilt.sin() + dy * tilt.cos()) / b;
            u * u + v * v <= 1.0
        }
    }
}

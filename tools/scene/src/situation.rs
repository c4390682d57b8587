//! What a frame shows of the binary system, from each body's point of view: whether the other body
//! is out of view, apart, beside this one's outline, crossing in front of it, partly behind it or
//! casting its shadow on it, or whether this body is cut by the image border; and how much of this
//! body's lit limb is clear (in the image, not hidden by the other body, not in its shadow). The
//! campaign splits its tables by [`Situation`] and scores availability on the frames whose lit limb
//! is mostly clear.
//!
//! The labels come from each body's bounding-box ellipsoid (the mesh's extents, scaled to its
//! volume-equivalent radius) in the true geometry, with exact perspective silhouettes: the limb of
//! an ellipsoid `x = c + R D u` (`u` on the unit sphere) seen from the camera at the origin is the
//! circle of tangency `u . u_cam = 1` around `u_cam = D^-1 R^T (-c)`. They do not depend on any
//! image or algorithm; craters and boulders on the real outline shift it by a pixel or two, which
//! matters for nothing but the labels' edges.

use clamb_core::Vec3;
use serde::{Deserialize, Serialize};

use super::camera::Camera;
use super::frame::Mat3;

/// Samples along each silhouette.
const LIMB_SAMPLES: usize = 720;

/// One body's situation in a frame (see the module doc). When several hold, the first in this
/// order wins: a body crossing in front is the hardest case, the border the mildest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Situation {
    /// The other body overlaps this one's outline and is nearer the camera (for Didymos:
    /// Dimorphos' transit; its limb, terminator and often its shadow lie on Didymos' lit side).
    OtherInFront,
    /// The other body overlaps this one's outline and is farther: it peeks out from behind.
    OtherBehind,
    /// The other body's shadow falls on this one's visible sunlit side; the outlines are apart.
    Shadowed,
    /// The outlines are apart by less than the smaller body's apparent diameter.
    Beside,
    /// This body's outline is cut by the image border (the other body, if in view, is farther off
    /// than the smaller body's apparent diameter).
    AtBorder,
    /// Both bodies in view, well apart.
    Apart,
    /// The other body is not in the image.
    Alone,
}

impl Situation {
    pub const ALL: [Situation; 7] = [
        Situation::OtherInFront,
        Situation::OtherBehind,
        Situation::Shadowed,
        Situation::Beside,
        Situation::AtBorder,
        Situation::Apart,
        Situation::Alone,
    ];

    /// The name used in truth files, CSV columns and tables.
    pub fn name(self) -> &'static str {
        match self {
            Situation::OtherInFront => "other-in-front",
            Situation::OtherBehind => "other-behind",
            Situation::Shadowed => "shadowed",
            Situation::Beside => "beside",
            Situation::AtBorder => "at-border",
            Situation::Apart => "apart",
            Situation::Alone => "alone",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// A body's ellipsoid in the camera frame.
#[derive(Debug, Clone, Copy)]
pub struct Ellipsoid {
    /// Centre, camera frame, m.
    pub centre: Vec3,
    /// Body-to-camera rotation.
    pub rotation: Mat3,
    /// Semi-axes along the body axes, m.
    pub semi_axes: [f64; 3],
}

impl Ellipsoid {
    /// The body frame's ellipsoid of a mesh of `extents` (full, m) scaled to the
    /// volume-equivalent radius `radius`.
    pub fn semi_axes_for(extents: [f64; 3], radius: f64) -> [f64; 3] {
        let k = radius / (extents[0] * extents[1] * extents[2] / 8.0).cbrt();
        extents.map(|e| 0.5 * e * k)
    }

    /// Camera-frame point to the unit-sphere parameter.
    fn unit_of(&self, p: Vec3) -> Vec3 {
        let b = self.rotation.transpose().apply(p - self.centre);
        Vec3::new(
            b.x / self.semi_axes[0],
            b.y / self.semi_axes[1],
            b.z / self.semi_axes[2],
        )
    }

    /// Camera-frame direction to the unit-sphere parameter space (no translation).
    fn direction_to_unit(&self, d: Vec3) -> Vec3 {
        let b = self.rotation.transpose().apply(d);
        Vec3::new(
            b.x / self.semi_axes[0],
            b.y / self.semi_axes[1],
            b.z / self.semi_axes[2],
        )
    }

    fn point_at(&self, u: Vec3) -> Vec3 {
        let [a, b, c] = self.semi_axes;
        self.centre + self.rotation.apply(Vec3::new(a * u.x, b * u.y, c * u.z))
    }

    /// The outward unit normal at the surface point of parameter `u`.
    fn normal(&self, u: Vec3) -> Vec3 {
        let [a, b, c] = self.semi_axes;
        self.rotation
            .apply(Vec3::new(u.x / a, u.y / b, u.z / c))
            .normalized()
            .expect("a point on the surface")
    }

    /// The smallest `t > 0` with `origin + t dir` on the surface, if the line meets it.
    fn ray_hit(&self, origin: Vec3, dir: Vec3) -> Option<f64> {
        let (o, d) = (self.unit_of(origin), self.direction_to_unit(dir));
        let (a, b, c) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 || a == 0.0 {
            return None;
        }
        let root = disc.sqrt();
        [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
            .into_iter()
            .find(|&t| t > 1e-9)
    }

    /// `n` points of the silhouette seen from the camera (at the origin), with their normals;
    /// empty when the camera is inside.
    fn limb(&self, n: usize) -> Vec<(Vec3, Vec3)> {
        let cam = self.unit_of(Vec3::default());
        let d = cam.norm();
        if d <= 1.0 {
            return Vec::new();
        }
        let axis = cam.scale(1.0 / d);
        let rho = (1.0 - 1.0 / (d * d)).sqrt();
        circle(axis, axis.scale(1.0 / d), rho, n)
            .map(|u| (self.point_at(u), self.normal(u)))
            .collect()
    }

    /// `n` points of the outline seen from the Sun (`sun` unit, towards it): where the shadow
    /// cylinder touches the body.
    fn outline_towards(&self, sun: Vec3, n: usize) -> Vec<Vec3> {
        match self.direction_to_unit(sun).normalized() {
            Some(axis) => circle(axis, Vec3::default(), 1.0, n)
                .map(|u| self.point_at(u))
                .collect(),
            None => Vec::new(),
        }
    }
}

/// `n` points of the circle of `radius` about `centre` in the plane normal to unit `axis`.
fn circle(axis: Vec3, centre: Vec3, radius: f64, n: usize) -> impl Iterator<Item = Vec3> {
    let helper = if axis.x.abs() < 0.9 {
        Vec3::new(1.0, 0.0, 0.0)
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    };
    let e1 = axis.cross(helper).normalized().expect("independent axes");
    let e2 = axis.cross(e1);
    (0..n).map(move |k| {
        let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
        centre + e1.scale(radius * c) + e2.scale(radius * s)
    })
}

/// What [`describe`] finds for one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySituation {
    pub situation: Situation,
    /// Fraction of the lit limb in the image, not hidden by the other body and not in its
    /// shadow (0 when no limb is lit).
    pub lit_limb_clear: f64,
}

/// Where a camera-frame point appears on the raw (distorted) image, if in front of the camera.
fn pixel(camera: &Camera, p: Vec3) -> Option<[f64; 2]> {
    camera.project(p).map(|u| camera.distort_px(u))
}

fn in_image(camera: &Camera, px: Option<[f64; 2]>) -> bool {
    px.is_some_and(|[x, y]| {
        (-0.5..camera.width as f64 - 0.5).contains(&x)
            && (-0.5..camera.height as f64 - 0.5).contains(&y)
    })
}

/// The situation of `body` beside `other` (both in the camera frame), with the Sun along the unit
/// vector `sun` (camera frame, towards the Sun).
pub fn describe(body: &Ellipsoid, other: &Ellipsoid, sun: Vec3, camera: &Camera) -> BodySituation {
    let limb = body.limb(LIMB_SAMPLES);
    let other_limb = other.limb(LIMB_SAMPLES);
    // Hidden by the other body: the sight line meets it before this point.
    let hidden = |p: Vec3| other.ray_hit(Vec3::default(), p).is_some_and(|t| t < 1.0);
    let in_shadow = |p: Vec3| other.ray_hit(p, sun).is_some();
    let lit: Vec<Vec3> = limb
        .iter()
        .filter(|(_, n)| n.dot(sun) > 0.0)
        .map(|&(p, _)| p)
        .collect();
    let clear = lit
        .iter()
        .filter(|&&p| in_image(camera, pixel(camera, p)) && !hidden(p) && !in_shadow(p))
        .count();
    let lit_limb_clear = if lit.is_empty() {
        0.0
    } else {
        clear as f64 / lit.len() as f64
    };

    let other_in_view = other_limb
        .iter()
        .any(|&(p, _)| in_image(camera, pixel(camera, p)));
    let overlap = other_limb
        .iter()
        .any(|&(p, _)| body.ray_hit(Vec3::default(), p).is_some())
        || limb
            .iter()
            .any(|&(p, _)| other.ray_hit(Vec3::default(), p).is_some());
    let situation = if other_in_view && overlap {
        if other.centre.norm() < body.centre.norm() {
            Situation::OtherInFront
        } else {
            Situation::OtherBehind
        }
    } else if other_in_view && shadow_on_visible_side(body, other, sun) {
        Situation::Shadowed
    } else if other_in_view && outlines_closer_than_smaller_diameter(camera, &limb, &other_limb) {
        Situation::Beside
    } else if !limb
        .iter()
        .all(|&(p, _)| in_image(camera, pixel(camera, p)))
    {
        Situation::AtBorder
    } else if other_in_view {
        Situation::Apart
    } else {
        Situation::Alone
    };
    BodySituation {
        situation,
        lit_limb_clear,
    }
}

/// Whether the shadow of `other` reaches a point of `body` that faces the camera and the Sun and
/// is not hidden behind `other`.
fn shadow_on_visible_side(body: &Ellipsoid, other: &Ellipsoid, sun: Vec3) -> bool {
    let mut edge = other.outline_towards(sun, LIMB_SAMPLES / 4);
    edge.push(other.centre);
    edge.into_iter().any(|start| {
        body.ray_hit(start, -sun).is_some_and(|t| {
            let p = start - sun.scale(t);
            let n = body.normal(body.unit_of(p));
            let faces_camera = n.dot(-p) > 0.0;
            let hidden = other.ray_hit(Vec3::default(), p).is_some_and(|s| s < 1.0);
            faces_camera && n.dot(sun) > 0.0 && !hidden
        })
    })
}

/// Whether the two outlines come closer on the image plane than the smaller body's apparent
/// diameter (undistorted pixels).
fn outlines_closer_than_smaller_diameter(
    camera: &Camera,
    a: &[(Vec3, Vec3)],
    b: &[(Vec3, Vec3)],
) -> bool {
    let project = |l: &[(Vec3, Vec3)]| -> Vec<[f64; 2]> {
        l.iter().filter_map(|&(p, _)| camera.project(p)).collect()
    };
    let (pa, pb) = (project(a), project(b));
    let diameter = |pts: &[[f64; 2]]| {
        pts.iter()
            .flat_map(|p| pts.iter().map(move |q| (p[0] - q[0]).hypot(p[1] - q[1])))
            .fold(0.0, f64::max)
    };
    // Every fourth sample is enough for a diameter and a gap of a pixel's accuracy.
    let thin = |pts: &[[f64; 2]]| pts.iter().step_by(4).copied().collect::<Vec<_>>();
    let (ta, tb) = (thin(&pa), thin(&pb));
    let smaller = diameter(&ta).min(diameter(&tb));
    let gap = ta
        .iter()
        .flat_map(|p| tb.iter().map(move |q| (p[0] - q[0]).hypot(p[1] - q[1])))
        .fold(f64::INFINITY, f64::min);
    gap < smaller
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(centre: Vec3, r: f64) -> Ellipsoid {
        Ellipsoid {
            centre,
            rotation: Mat3::IDENTITY,
            semi_axes: [r; 3],
        }
    }

    fn camera() -> Camera {
        Camera::afc()
    }

    /// The Sun from the camera's side, a little to +x (phase about 30 deg).
    fn sun() -> Vec3 {
        Vec3::new(0.5, 0.0, -0.866).normalized().unwrap()
    }

    #[test]
    fn the_limb_of_a_sphere_is_its_tangent_circle() {
        // A sphere of 400 m at 20 km: the tangency points lie at sqrt(d^2 - r^2) from the camera,
        // their normals perpendicular to the sight line.
        let s = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        let limb = s.limb(64);
        assert_eq!(limb.len(), 64);
        let tangent = (20_000f64.powi(2) - 400f64.powi(2)).sqrt();
        for (p, n) in limb {
            assert!((p.norm() - tangent).abs() < 1e-6, "{}", p.norm());
            assert!(n.dot(p).abs() < 1e-9);
            assert!(((p - s.centre).norm() - 400.0).abs() < 1e-9);
        }
    }

    #[test]
    fn an_ellipsoid_limb_is_tangent_to_the_sight_lines() {
        let e = Ellipsoid {
            centre: Vec3::new(300.0, -200.0, 15_000.0),
            rotation: Mat3::axis_angle(Vec3::new(0.3, 0.5, 0.8).normalized().unwrap(), 0.7),
            semi_axes: [425.0, 420.0, 310.0],
        };
        for (p, n) in e.limb(90) {
            let u = e.unit_of(p);
            assert!((u.norm() - 1.0).abs() < 1e-12);
            assert!(n.dot(p.normalized().unwrap()).abs() < 1e-9);
        }
    }

    #[test]
    fn a_lone_centred_body_is_alone_and_fully_clear() {
        let didymos = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        // Dimorphos far outside the 5.5 deg field of view.
        let dimorphos = sphere(Vec3::new(5_000.0, 0.0, 20_000.0), 80.0);
        let s = describe(&didymos, &dimorphos, sun(), &camera());
        assert_eq!(s.situation, Situation::Alone);
        assert_eq!(s.lit_limb_clear, 1.0);
    }

    #[test]
    fn a_moon_crossing_the_lit_limb_in_front_hides_part_of_it() {
        // The lit limb is towards +x (sun at +x); Dimorphos in front, on Didymos' +x limb.
        let didymos = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        let dimorphos = sphere(Vec3::new(400.0, 0.0, 19_000.0), 80.0);
        let s = describe(&didymos, &dimorphos, sun(), &camera());
        assert_eq!(s.situation, Situation::OtherInFront);
        assert!(s.lit_limb_clear < 0.95 && s.lit_limb_clear > 0.5, "{s:?}");
        // Seen from Dimorphos, Didymos is behind it.
        let t = describe(&dimorphos, &didymos, sun(), &camera());
        assert_eq!(t.situation, Situation::OtherBehind);
    }

    #[test]
    fn a_moon_behind_is_other_behind_and_hides_nothing() {
        let didymos = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        let dimorphos = sphere(Vec3::new(430.0, 0.0, 21_000.0), 80.0);
        let s = describe(&didymos, &dimorphos, sun(), &camera());
        assert_eq!(s.situation, Situation::OtherBehind);
        assert_eq!(s.lit_limb_clear, 1.0);
    }

    #[test]
    fn beside_and_apart_follow_the_gap_in_diameters() {
        // At 20 km the AFC's 10 617.6 px focal length makes Dimorphos' 160 m 85 px across.
        let didymos = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        let near = sphere(Vec3::new(400.0 + 80.0 + 120.0, 0.0, 20_000.0), 80.0);
        let far = sphere(Vec3::new(400.0 + 80.0 + 300.0, 0.0, 20_000.0), 80.0);
        let cam = camera();
        assert_eq!(
            describe(&didymos, &near, sun(), &cam).situation,
            Situation::Beside
        );
        assert_eq!(
            describe(&didymos, &far, sun(), &cam).situation,
            Situation::Apart
        );
    }

    #[test]
    fn a_moon_between_sun_and_body_shadows_it() {
        // The Sun straight behind the camera's left shoulder; Dimorphos 1.2 km sunwards of
        // Didymos and off the sight line, so its shadow falls on Didymos' visible face.
        let sun = Vec3::new(-0.6, 0.0, -0.8);
        let didymos = sphere(Vec3::new(0.0, 0.0, 20_000.0), 400.0);
        let shadow_caster = didymos.centre + sun.scale(1_200.0);
        let dimorphos = sphere(shadow_caster, 80.0);
        let s = describe(&didymos, &dimorphos, sun, &camera());
        assert_eq!(s.situation, Situation::Shadowed, "{s:?}");
    }

    #[test]
    fn a_body_cut_by_the_border_is_at_border_with_part_of_its_limb_out() {
        // Centre 60 px inside the right edge of the 1020 px image, radius 212 px.
        let f = camera().focal_px;
        let x = (1019.0 - 60.0 - 509.5) / f * 20_000.0;
        let didymos = sphere(Vec3::new(x, 0.0, 20_000.0), 400.0);
        let dimorphos = sphere(Vec3::new(-9_000.0, 0.0, 20_000.0), 80.0);
        let s = describe(&didymos, &dimorphos, Vec3::new(1.0, 0.0, 0.0), &camera());
        assert_eq!(s.situation, Situation::AtBorder);
        // Sun along +x: the lit limb is the right half, of which the part beyond x = 1019.5 is
        // out: the arc where cos(angle) > 60.5 / 212.
        let r = 400.0 * f / 20_000.0;
        let out = 2.0 * (60.5 / r).acos() / std::f64::consts::PI;
        assert!(
            (s.lit_limb_clear - (1.0 - out)).abs() < 0.02,
            "{s:?} vs {out}"
        );
    }

    #[test]
    fn names_round_trip() {
        for s in Situation::ALL {
            assert_eq!(Situation::from_name(s.name()), Some(s));
        }
    }
}

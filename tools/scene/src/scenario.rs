//! The Didymos system's motion and the observation geometries: the paper's close fly-by (section 6:
//! range about 20 km down to 8.5 km, phase 90 deg down to about 70 deg, first frame off-centre), a
//! 30 km hover (early characterisation phase), a close approach where Didymos fills the field of
//! view (for feature tracking), Dimorphos' mutual events seen from a station near its orbit
//! plane, and a seeded Monte Carlo draw.
//!
//! Frames: the inertial system frame has its origin at Didymos' centre of mass (the barycentre's
//! 11 m offset is neglected), z along Didymos' spin pole, which is also the pole of Dimorphos'
//! circular, tidally locked orbit; the Sun is far away along a fixed unit vector.

use clamb_core::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use super::SceneError;
use super::camera::Camera;
use super::frame::Mat3;

/// Spin and orbit of the two bodies, and the Sun.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemConfig {
    pub spin_period_h: f64,
    pub orbit_radius_m: f64,
    pub orbit_period_h: f64,
    /// Didymos' rotation angle and Dimorphos' orbit angle at t = 0, deg.
    pub spin_phase_deg: f64,
    pub orbit_phase_deg: f64,
    /// The Sun's elevation above the orbit plane, deg, within +-89 (its azimuth defines inertial
    /// +x; the viewing planes are built around the pole, which must not be the Sun direction).
    pub sun_elevation_deg: f64,
}

impl Default for SystemConfig {
    fn default() -> Self {
        Self {
            spin_period_h: 2.26,
            orbit_radius_m: 1190.0,
            orbit_period_h: 11.37,
            spin_phase_deg: 0.0,
            orbit_phase_deg: 150.0,
            sun_elevation_deg: 8.0,
        }
    }
}

impl SystemConfig {
    pub fn sun(&self) -> Vec3 {
        let e = self.sun_elevation_deg.to_radians();
        Vec3::new(e.cos(), 0.0, e.sin())
    }

    /// Didymos' body-to-inertial rotation at time `t` (s).
    pub fn didymos_attitude(&self, t: f64) -> Mat3 {
        Mat3::rot_z(
            self.spin_phase_deg.to_radians()
                + 2.0 * std::f64::consts::PI * t / (self.spin_period_h * 3600.0),
        )
    }

    fn orbit_angle(&self, t: f64) -> f64 {
        self.orbit_phase_deg.to_radians()
            + 2.0 * std::f64::consts::PI * t / (self.orbit_period_h * 3600.0)
    }

    /// Dimorphos' centre of mass at time `t`, inertial, m.
    pub fn dimorphos_position(&self, t: f64) -> Vec3 {
        let (s, c) = self.orbit_angle(t).sin_cos();
        Vec3::new(c, s, 0.0).scale(self.orbit_radius_m)
    }

    /// Dimorphos' body-to-inertial rotation: tidally locked, its long (x) axis towards Didymos.
    pub fn dimorphos_attitude(&self, t: f64) -> Mat3 {
        Mat3::rot_z(self.orbit_angle(t) + std::f64::consts::PI)
    }

    fn validate(&self) -> Result<(), SceneError> {
        if [self.spin_period_h, self.orbit_radius_m, self.orbit_period_h]
            .iter()
            .all(|v| v.is_finite() && *v > 0.0)
            && self.spin_phase_deg.is_finite()
            && self.orbit_phase_deg.is_finite()
            && (-89.0..=89.0).contains(&self.sun_elevation_deg)
        {
            Ok(())
        } else {
            Err(SceneError::Config(
                "system: periods and orbit radius must be positive, sun elevation in -89..=89"
                    .into(),
            ))
        }
    }
}

/// The paper's close fly-by.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlybyConfig {
    pub frames: usize,
    pub range_km: [f64; 2],
    pub phase_deg: [f64; 2],
    /// Seconds between frames.
    pub interval_s: f64,
    /// Tilt of the viewing plane out of the Sun-pole plane, deg.
    pub view_tilt_deg: f64,
    /// Direction of the Sun in the image, deg from +x towards +y.
    pub sun_azimuth_deg: f64,
    /// Where Didymos' centre appears on the first frame, px from the principal point.
    pub initial_offset_px: [f64; 2],
    /// Pointing jitter of the later frames, px RMS per axis.
    pub jitter_px: f64,
}

impl Default for FlybyConfig {
    fn default() -> Self {
        Self {
            frames: 100,
            range_km: [20.0, 8.5],
            phase_deg: [90.0, 70.0],
            interval_s: 100.0,
            view_tilt_deg: 20.0,
            sun_azimuth_deg: 30.0,
            initial_offset_px: [-240.0, 170.0],
            jitter_px: 4.0,
        }
    }
}

/// Station keeping at a fixed range and phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoverConfig {
    pub frames: usize,
    pub range_km: f64,
    pub phase_deg: f64,
    pub interval_s: f64,
    pub view_tilt_deg: f64,
    pub sun_azimuth_deg: f64,
    pub jitter_px: f64,
}

impl Default for HoverConfig {
    fn default() -> Self {
        Self {
            frames: 60,
            range_km: 30.0,
            phase_deg: 45.0,
            interval_s: 600.0,
            view_tilt_deg: 15.0,
            sun_azimuth_deg: 30.0,
            jitter_px: 3.0,
        }
    }
}

/// Close approach for feature tracking: Didymos fills the field of view while the camera goes in
/// and out between two ranges, the range changing by the same factor every frame (the image
/// scale changes by `range_step` between any two consecutive frames, growing on the way in and
/// shrinking on the way out), the body spinning under the camera, the camera pointed at
/// Didymos' centre with jitter. Every consecutive pair is a tracking pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CloseApproachConfig {
    pub frames: usize,
    /// The farthest and the nearest range, km (the first frame is at the farthest).
    pub range_km: [f64; 2],
    /// Relative range change per frame, 0.001 to 0.1 (0.015: 1.5 %).
    pub range_step: f64,
    pub phase_deg: f64,
    /// Seconds between frames. Didymos turns 1 deg per 22.6 s, and the Sun with it over the
    /// surface: the shading and the shadows, the texture a tracker follows, then move across
    /// the surface (the default 2 s turns it by 0.09 deg a frame).
    pub interval_s: f64,
    pub view_tilt_deg: f64,
    pub sun_azimuth_deg: f64,
    /// Pointing jitter, px RMS per axis.
    pub jitter_px: f64,
}

impl Default for CloseApproachConfig {
    fn default() -> Self {
        Self {
            frames: 200,
            range_km: [7.0, 3.5],
            range_step: 0.015,
            phase_deg: 45.0,
            interval_s: 2.0,
            view_tilt_deg: 15.0,
            sun_azimuth_deg: 30.0,
            jitter_px: 3.0,
        }
    }
}

/// Dimorphos around its orbit seen from a station near the orbit plane: apart, beside Didymos'
/// limb, crossing in front of it (its shadow on Didymos near the eclipses), behind it; and a share
/// of the frames pointed so that Didymos is cut by the image border. The frames are spread evenly
/// in time over `orbits` orbits while the viewing plane's tilt sweeps from the first to the second
/// value: near zero tilt Dimorphos crosses Didymos' middle, at larger tilts it grazes the limb or
/// passes beside it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MutualEventsConfig {
    pub frames: usize,
    pub range_km: f64,
    pub phase_deg: f64,
    pub view_tilt_deg: [f64; 2],
    /// Dimorphos orbits covered by the run.
    pub orbits: f64,
    pub sun_azimuth_deg: f64,
    /// Pointing jitter, px RMS per axis.
    pub jitter_px: f64,
    /// Fraction of the frames (drawn at random) pointed near an image edge.
    pub border_fraction: f64,
    /// On those frames, the distance of Didymos' centre inside a random edge, px (uniform over
    /// this interval; negative: beyond the edge), at a random place along the middle 60 % of it.
    pub border_centre_from_edge_px: [f64; 2],
}

impl Default for MutualEventsConfig {
    fn default() -> Self {
        Self {
            frames: 600,
            range_km: 22.0,
            phase_deg: 50.0,
            view_tilt_deg: [-18.0, 18.0],
            orbits: 3.0,
            sun_azimuth_deg: 30.0,
            jitter_px: 3.0,
            border_fraction: 0.15,
            border_centre_from_edge_px: [-40.0, 160.0],
        }
    }
}

impl CloseApproachConfig {
    /// The range of frame `i`, m: steps of `range_step` in from the farthest range to the
    /// nearest, then out again, and so on.
    pub fn range_m(&self, i: usize) -> f64 {
        let [far, near] = self.range_km;
        let ratio = 1.0 + self.range_step;
        // Whole steps between the two ranges (at least one).
        let leg = ((far / near).ln() / ratio.ln()).round().max(1.0) as usize;
        let phase = i % (2 * leg);
        let steps = if phase <= leg { phase } else { 2 * leg - phase };
        1e3 * far / ratio.powi(steps as i32)
    }
}

/// Independent random frames: geometry, illumination and camera errors drawn per frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloConfig {
    pub frames: usize,
    /// Uniform ranges.
    pub range_km: [f64; 2],
    pub phase_deg: [f64; 2],
    pub view_tilt_deg: [f64; 2],
    /// Pointing error, px RMS per axis.
    pub pointing_sigma_px: f64,
    /// Relative focal-length error RMS, and radial distortion k1 RMS, of the true camera.
    pub focal_error_sigma: f64,
    pub k1_sigma: f64,
}

impl Default for MonteCarloConfig {
    fn default() -> Self {
        Self {
            frames: 200,
            range_km: [9.5, 30.0],
            phase_deg: [20.0, 100.0],
            view_tilt_deg: [-40.0, 40.0],
            pointing_sigma_px: 50.0,
            focal_error_sigma: 0.002,
            k1_sigma: 0.0,
        }
    }
}

/// Which observation geometry to generate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum Trajectory {
    Flyby(FlybyConfig),
    Hover(HoverConfig),
    CloseApproach(CloseApproachConfig),
    MutualEvents(MutualEventsConfig),
    MonteCarlo(MonteCarloConfig),
}

/// One frame's geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameGeometry {
    pub index: usize,
    pub time_s: f64,
    /// Camera position, inertial, m.
    pub camera_position: Vec3,
    /// Camera-to-inertial rotation (columns: camera x, y, z axes in the inertial frame).
    pub attitude: Mat3,
    /// The true camera of this frame (the nominal one unless Monte Carlo perturbs it).
    pub camera: Camera,
}

/// A zero-mean Gaussian draw of `sigma` (zero when `sigma` is zero).
fn normal(rng: &mut ChaCha8Rng, sigma: f64) -> f64 {
    if sigma > 0.0 {
        Normal::new(0.0, sigma).expect("positive sigma").sample(rng)
    } else {
        0.0
    }
}

/// Builds the attitude looking from `position` at the origin with the Sun at `sun_azimuth` in the
/// image, then turned so the origin appears `offset` px from the principal point.
fn pointing(position: Vec3, sun: Vec3, sun_azimuth: f64, offset: [f64; 2], focal: f64) -> Mat3 {
    let z = (-position)
        .normalized()
        .expect("camera away from the origin");
    // At zero phase the Sun is behind the camera and gives no image direction: use the pole,
    // or any axis, instead.
    let perpendicular = |v: Vec3| (v - z.scale(v.dot(z))).normalized();
    let s_perp = perpendicular(sun)
        .filter(|_| sun.cross(z).norm() > 1e-9)
        .or_else(|| perpendicular(Vec3::new(0.0, 0.0, 1.0)))
        .or_else(|| perpendicular(Vec3::new(1.0, 0.0, 0.0)))
        .expect("two independent axes");
    let t = z.cross(s_perp);
    let (sa, ca) = sun_azimuth.sin_cos();
    let x = s_perp.scale(ca) - t.scale(sa);
    let y = z.cross(x);
    let nominal = Mat3::from_columns(x, y, z);
    let v = Vec3::new(offset[0] / focal, offset[1] / focal, 1.0)
        .normalized()
        .expect("finite offset");
    nominal.mul(&Mat3::between(Vec3::new(0.0, 0.0, 1.0), v).transpose())
}

/// Frame `index` at `time_s`, seen from `position` with the nominal `camera` pointed at Didymos,
/// the Sun at `sun_azimuth_deg` in the image, Didymos `offset` px from the principal point.
fn aimed(
    index: usize,
    time_s: f64,
    position: Vec3,
    sun: Vec3,
    sun_azimuth_deg: f64,
    offset: [f64; 2],
    camera: &Camera,
) -> FrameGeometry {
    FrameGeometry {
        index,
        time_s,
        camera_position: position,
        attitude: pointing(
            position,
            sun,
            sun_azimuth_deg.to_radians(),
            offset,
            camera.focal_px,
        ),
        camera: *camera,
    }
}

/// The viewing direction (from Didymos towards the camera) at phase `phase` from the Sun. With
/// `tilt` zero it lies in the plane of the Sun and the equator (Dimorphos' orbit seen edge-on);
/// `tilt` turns that plane about the Sun direction towards the pole.
fn view_direction(sun: Vec3, phase: f64, tilt: f64) -> Vec3 {
    let pole = Vec3::new(0.0, 0.0, 1.0);
    let w0 = (pole - sun.scale(pole.dot(sun)))
        .normalized()
        .expect("sun elevation below 90 deg");
    let w = Mat3::axis_angle(sun, tilt).apply(w0);
    sun.scale(phase.cos()) + w.cross(sun).scale(phase.sin())
}

impl Trajectory {
    pub fn frames(&self) -> usize {
        match self {
            Trajectory::Flyby(c) => c.frames,
            Trajectory::Hover(c) => c.frames,
            Trajectory::CloseApproach(c) => c.frames,
            Trajectory::MutualEvents(c) => c.frames,
            Trajectory::MonteCarlo(c) => c.frames,
        }
    }

    /// The number of frames, for a caller that overrides the scenario's.
    pub fn frames_mut(&mut self) -> &mut usize {
        match self {
            Trajectory::Flyby(c) => &mut c.frames,
            Trajectory::Hover(c) => &mut c.frames,
            Trajectory::CloseApproach(c) => &mut c.frames,
            Trajectory::MutualEvents(c) => &mut c.frames,
            Trajectory::MonteCarlo(c) => &mut c.frames,
        }
    }

    pub fn validate(&self) -> Result<(), SceneError> {
        let bad = |what: &str| Err(SceneError::Config(format!("trajectory: {what}")));
        let ok_range = |r: f64| r.is_finite() && r > 1.0;
        let ok_phase = |p: f64| (0.0..=170.0).contains(&p);
        let ok_step = |v: f64| v.is_finite() && v >= 0.0;
        if !(1..=1_000_000).contains(&self.frames()) {
            return bad("frames must be in 1..=1000000");
        }
        match self {
            Trajectory::Flyby(c) => {
                let ok = c.range_km.iter().all(|&r| ok_range(r))
                    && c.phase_deg.iter().all(|&p| ok_phase(p))
                    && ok_step(c.interval_s)
                    && ok_step(c.jitter_px)
                    && c.initial_offset_px.iter().all(|v| v.is_finite());
                if !ok {
                    return bad("fly-by ranges > 1 km, phases in 0..=170 deg, finite offsets");
                }
            }
            Trajectory::Hover(c) => {
                let ok = ok_range(c.range_km)
                    && ok_phase(c.phase_deg)
                    && ok_step(c.interval_s)
                    && ok_step(c.jitter_px);
                if !ok {
                    return bad("hover range > 1 km, phase in 0..=170 deg");
                }
            }
            Trajectory::CloseApproach(c) => {
                let ok = c.range_km.iter().all(|&r| ok_range(r))
                    && c.range_km[0] > c.range_km[1]
                    && (0.001..=0.1).contains(&c.range_step)
                    && ok_phase(c.phase_deg)
                    && ok_step(c.interval_s)
                    && ok_step(c.jitter_px);
                if !ok {
                    return bad(
                        "close approach: ranges > 1 km, the first the farther, range_step \
                                in 0.001..=0.1, phase in 0..=170 deg",
                    );
                }
            }
            Trajectory::MutualEvents(c) => {
                let ok = ok_range(c.range_km)
                    && ok_phase(c.phase_deg)
                    && c.view_tilt_deg.iter().all(|t| (-80.0..=80.0).contains(t))
                    && c.orbits.is_finite()
                    && c.orbits > 0.0
                    && c.sun_azimuth_deg.is_finite()
                    && ok_step(c.jitter_px)
                    && (0.0..=1.0).contains(&c.border_fraction)
                    && c.border_centre_from_edge_px[0] <= c.border_centre_from_edge_px[1]
                    && c.border_centre_from_edge_px.iter().all(|d| d.is_finite());
                if !ok {
                    return bad(
                        "mutual events: range > 1 km, phase in 0..=170 deg, tilts in \
                                -80..=80 deg, positive orbits, border fraction in 0..=1, an \
                                ordered border interval",
                    );
                }
            }
            Trajectory::MonteCarlo(c) => {
                if !c.range_km.iter().all(|&r| ok_range(r))
                    || c.range_km[0] > c.range_km[1]
                    || !c.phase_deg.iter().all(|&p| ok_phase(p))
                    || c.phase_deg[0] > c.phase_deg[1]
                    || c.view_tilt_deg[0] > c.view_tilt_deg[1]
                    || !(c.pointing_sigma_px >= 0.0 && c.pointing_sigma_px.is_finite())
                    || !(0.0..0.1).contains(&c.focal_error_sigma)
                    || !(0.0..1.0).contains(&c.k1_sigma)
                {
                    return bad("Monte Carlo intervals must be ordered, ranges > 1 km, \
                                phases in 0..=170 deg, error sigmas small and non-negative");
                }
            }
        }
        Ok(())
    }

    /// The geometry of every frame, deterministic for a seed.
    pub fn geometries(
        &self,
        system: &SystemConfig,
        camera: &Camera,
        seed: u64,
    ) -> Result<Vec<FrameGeometry>, SceneError> {
        self.validate()?;
        system.validate()?;
        let sun = system.sun();
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed_f0e0_e7e7);
        let n = self.frames();
        let mut frames = Vec::with_capacity(n);
        match self {
            Trajectory::Flyby(c) => {
                for i in 0..n {
                    let u = if n > 1 {
                        i as f64 / (n - 1) as f64
                    } else {
                        0.0
                    };
                    let range = 1e3 * (c.range_km[0] + u * (c.range_km[1] - c.range_km[0]));
                    let phase =
                        (c.phase_deg[0] + u * (c.phase_deg[1] - c.phase_deg[0])).to_radians();
                    let position =
                        view_direction(sun, phase, c.view_tilt_deg.to_radians()).scale(range);
                    let offset = if i == 0 {
                        c.initial_offset_px
                    } else {
                        [normal(&mut rng, c.jitter_px), normal(&mut rng, c.jitter_px)]
                    };
                    frames.push(aimed(
                        i,
                        i as f64 * c.interval_s,
                        position,
                        sun,
                        c.sun_azimuth_deg,
                        offset,
                        camera,
                    ));
                }
            }
            Trajectory::Hover(c) => {
                let position =
                    view_direction(sun, c.phase_deg.to_radians(), c.view_tilt_deg.to_radians())
                        .scale(c.range_km * 1e3);
                for i in 0..n {
                    let offset = [normal(&mut rng, c.jitter_px), normal(&mut rng, c.jitter_px)];
                    frames.push(aimed(
                        i,
                        i as f64 * c.interval_s,
                        position,
                        sun,
                        c.sun_azimuth_deg,
                        offset,
                        camera,
                    ));
                }
            }
            Trajectory::CloseApproach(c) => {
                let direction =
                    view_direction(sun, c.phase_deg.to_radians(), c.view_tilt_deg.to_radians());
                for i in 0..n {
                    let position = direction.scale(c.range_m(i));
                    let offset = [normal(&mut rng, c.jitter_px), normal(&mut rng, c.jitter_px)];
                    frames.push(aimed(
                        i,
                        i as f64 * c.interval_s,
                        position,
                        sun,
                        c.sun_azimuth_deg,
                        offset,
                        camera,
                    ));
                }
            }
            Trajectory::MutualEvents(c) => {
                let step = c.orbits * system.orbit_period_h * 3600.0 / n as f64;
                let (w, h) = (camera.width as f64, camera.height as f64);
                for i in 0..n {
                    let u = if n > 1 {
                        i as f64 / (n - 1) as f64
                    } else {
                        0.0
                    };
                    let tilt = c.view_tilt_deg[0] + u * (c.view_tilt_deg[1] - c.view_tilt_deg[0]);
                    let position = view_direction(sun, c.phase_deg.to_radians(), tilt.to_radians())
                        .scale(c.range_km * 1e3);
                    let mut offset = [normal(&mut rng, c.jitter_px), normal(&mut rng, c.jitter_px)];
                    if rng.gen_bool(c.border_fraction) {
                        let [lo, hi] = c.border_centre_from_edge_px;
                        let inside = if lo < hi { rng.gen_range(lo..=hi) } else { lo };
                        let along = rng.gen_range(0.2..=0.8);
                        // Pixel position of the centre, then its offset from the principal point.
                        let centre = match rng.gen_range(0..4) {
                            0 => [inside - 0.5, along * h],
                            1 => [w - 0.5 - inside, along * h],
                            2 => [along * w, inside - 0.5],
                            _ => [along * w, h - 0.5 - inside],
                        };
                        offset = [centre[0] - camera.cx, centre[1] - camera.cy];
                    }
                    frames.push(aimed(
                        i,
                        i as f64 * step,
                        position,
                        sun,
                        c.sun_azimuth_deg,
                        offset,
                        camera,
                    ));
                }
            }
            Trajectory::MonteCarlo(c) => {
                let period = system.orbit_period_h * 3600.0;
                for i in 0..n {
                    let range = 1e3 * rng.gen_range(c.range_km[0]..=c.range_km[1]);
                    let phase = rng.gen_range(c.phase_deg[0]..=c.phase_deg[1]).to_radians();
                    let tilt = rng
                        .gen_range(c.view_tilt_deg[0]..=c.view_tilt_deg[1])
                        .to_radians();
                    let azimuth = rng.gen_range(0.0..std::f64::consts::TAU);
                    let time = rng.gen_range(0.0..period);
                    let position = view_direction(sun, phase, tilt).scale(range);
                    let offset = [
                        normal(&mut rng, c.pointing_sigma_px),
                        normal(&mut rng, c.pointing_sigma_px),
                    ];
                    let mut true_camera = *camera;
                    true_camera.focal_px *= 1.0 + normal(&mut rng, c.focal_error_sigma);
                    true_camera.distortion.k1 += normal(&mut rng, c.k1_sigma);
                    frames.push(FrameGeometry {
                        index: i,
                        time_s: time,
                        camera_position: position,
                        attitude: pointing(position, sun, azimuth, offset, true_camera.focal_px),
                        camera: true_camera,
                    });
                }
            }
        }
        Ok(frames)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flyby_range_phase_and_first_frame_offset() {
        let system = SystemConfig::default();
        let camera = Camera::afc();
        let flyby = Trajectory::Flyby(FlybyConfig::default());
        let frames = flyby.geometries(&system, &camera, 1).unwrap();
        assert_eq!(frames.len(), 100);
        let sun = system.sun();
        for (f, (range, phase)) in [(0, (20e3, 90.0)), (99, (8.5e3, 70.0))] {
            let p = frames[f].camera_position;
            assert!((p.norm() - range).abs() < 1e-6);
            let alpha = p.normalized().unwrap().dot(sun).acos().to_degrees();
            assert!((alpha - phase).abs() < 1e-9, "{alpha}");
        }
        // Didymos' centre on the first frame lands at the configured offset.
        let g = &frames[0];
        let c = g.attitude.transpose().apply(-g.camera_position);
        let px = camera.project(c).unwrap();
        assert!((px[0] - (509.5 - 240.0)).abs() < 1e-9 && (px[1] - (509.5 + 170.0)).abs() < 1e-9);
        // The Sun appears at +30 deg in the image of the nominal attitude; the 1.5 deg pointing
        // offset of the first frame turns it by a few hundredths of a degree.
        let nominal = pointing(g.camera_position, sun, 30f64.to_radians(), [0.0; 2], 1e4);
        let s = nominal.transpose().apply(sun);
        assert!((s.y.atan2(s.x).to_degrees() - 30.0).abs() < 1e-9);
        let s = g.attitude.transpose().apply(sun);
        assert!((s.y.atan2(s.x).to_degrees() - 30.0).abs() < 0.05);
    }

    #[test]
    fn attitude_is_a_proper_rotation() {
        let m = pointing(
            Vec3::new(1e4, 2e3, -3e3),
            Vec3::new(1.0, 0.0, 0.0),
            0.7,
            [30.0, -50.0],
            10_000.0,
        );
        let (x, y, z) = (m.column(0), m.column(1), m.column(2));
        assert!((x.cross(y) - z).norm() < 1e-12 && (x.norm() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn close_approach_steps_the_range_in_and_out_by_the_same_factor() {
        let c = CloseApproachConfig::default();
        // 7 km to 3.5 km in steps of 1.5 %: ln 2 / ln 1.015 = 46.6, so 47 steps each way.
        assert_eq!(c.range_m(0), 7000.0);
        assert!((c.range_m(47) - 7000.0 / 1.015f64.powi(47)).abs() < 1e-9);
        assert!((c.range_m(47) / 3500.0 - 1.0).abs() < 0.01);
        assert_eq!(c.range_m(94), 7000.0);
        for i in 0..300 {
            let ratio = c.range_m(i) / c.range_m(i + 1);
            let step = ratio.max(1.0 / ratio) - 1.0;
            assert!((step - 0.015).abs() < 1e-12, "frame {i}: {ratio}");
        }
        let frames = Trajectory::CloseApproach(c)
            .geometries(&SystemConfig::default(), &Camera::afc(), 1)
            .unwrap();
        assert_eq!(frames.len(), 200);
        let sun = SystemConfig::default().sun();
        for g in &frames {
            let alpha = g.camera_position.normalized().unwrap().dot(sun).acos();
            assert!((alpha.to_degrees() - 45.0).abs() < 1e-9);
        }
        let bad = Trajectory::CloseApproach(CloseApproachConfig {
            range_km: [3.0, 7.0],
            ..CloseApproachConfig::default()
        });
        assert!(bad.validate().is_err());
    }

    #[test]
    fn monte_carlo_is_deterministic_for_a_seed() {
        let system = SystemConfig::default();
        let mc = Trajectory::MonteCarlo(MonteCarloConfig {
            frames: 5,
            ..Default::default()
        });
        let a = mc.geometries(&system, &Camera::afc(), 3).unwrap();
        let b = mc.geometries(&system, &Camera::afc(), 3).unwrap();
        let c = mc.geometries(&system, &Camera::afc(), 4).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}

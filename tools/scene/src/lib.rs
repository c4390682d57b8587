//! Synthetic images of the Didymos system with ground truth, for judging the image-processing
//! algorithms (paper section 3 uses PANGU for the same purpose).
//!
//! A [`SceneGenerator`] builds the two bodies once ([`shape`] procedural shapes or OBJ meshes), lays
//! out every frame's geometry ([`scenario`]), and renders each frame on demand ([`render`]: meshes,
//! reflectance laws, cast and self shadows, Brown-Conrady distortion) through the detector model
//! ([`sensor`]), returning the 8-bit image and its [`FrameTruth`]. Nothing here is shared with the
//! CLAMB template renderer, so judging CLAMB on these images is not circular.

pub mod camera;
pub mod frame;
pub mod mesh;
pub mod motion;
pub mod photometry;
pub mod render;
pub mod scenario;
pub mod sensor;
pub mod shape;
pub mod situation;

use std::path::PathBuf;

use clamb_core::{GrayImage, Vec3};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use camera::Camera;
use frame::{Mat3, Quaternion};
use mesh::Mesh;
use motion::SurfaceView;
use render::{PlacedBody, RenderSettings, Renderer};
use scenario::{FlybyConfig, FrameGeometry, SystemConfig, Trajectory};
use sensor::{Calibration, SensorConfig};
use shape::ShapeConfig;
use situation::{Ellipsoid, Situation};

#[derive(Debug, Error)]
pub enum SceneError {
    #[error("scene configuration: {0}")]
    Config(String),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}: not a usable mesh: {reason}")]
    Mesh { path: String, reason: String },
    #[error("frame {index}: the camera is inside {body}'s bounding sphere")]
    CameraInsideBody { index: usize, body: &'static str },
    #[error("frame {index} does not exist (the scene has {count})")]
    NoSuchFrame { index: usize, count: usize },
}

/// Where a body's shape comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "source")]
pub enum ShapeSource {
    Procedural(ShapeConfig),
    /// A Wavefront OBJ in metres, body frame (z = spin pole); re-centred on its volume centroid,
    /// and scaled to `mean_radius_m` (volume-equivalent) when given.
    Obj {
        path: PathBuf,
        mean_radius_m: Option<f64>,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyConfig {
    pub shape: ShapeSource,
    /// Geometric albedo (the reflectance laws are normalised to it).
    pub albedo: f64,
}

/// Everything that defines a scene: bodies, motion, camera, detector, trajectory and seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneConfig {
    pub seed: u64,
    pub camera: Camera,
    pub render: RenderSettings,
    pub sensor: SensorConfig,
    pub system: SystemConfig,
    pub didymos: BodyConfig,
    pub dimorphos: BodyConfig,
    pub trajectory: Trajectory,
}

impl Default for SceneConfig {
    /// The paper's close fly-by with the AFC, albedo 0.15, lunar-Lambert surfaces.
    fn default() -> Self {
        Self {
            seed: 1,
            camera: Camera::afc(),
            render: RenderSettings::default(),
            sensor: SensorConfig::default(),
            system: SystemConfig::default(),
            didymos: BodyConfig {
                shape: ShapeSource::Procedural(ShapeConfig::didymos()),
                albedo: 0.15,
            },
            dimorphos: BodyConfig {
                shape: ShapeSource::Procedural(ShapeConfig::dimorphos()),
                albedo: 0.15,
            },
            trajectory: Trajectory::Flyby(FlybyConfig::default()),
        }
    }
}

/// A body's truth in one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyTruth {
    /// Undistorted pinhole projection of the centre of mass, px.
    pub centre_px: [f64; 2],
    /// The same point through the lens distortion, px (where it appears on the raw image).
    pub centre_distorted_px: [f64; 2],
    /// Apparent radius of the mean (volume-equivalent) radius at the true range, px.
    pub radius_px: f64,
    /// Camera to centre of mass, m.
    pub range_m: f64,
    /// Sun-body-camera angle, deg.
    pub phase_deg: f64,
    /// At least one pixel shows the body.
    pub in_view: bool,
    /// Pixels where the body is the nearest surface (sub-sample counts / s^2).
    pub visible_px: f64,
    /// The body's situation beside the other one ([`situation`]; `None` in truth files written
    /// before it existed).
    #[serde(default)]
    pub situation: Option<Situation>,
    /// The fraction of its lit limb in the image, not hidden by the other body and not in its
    /// shadow.
    #[serde(default)]
    pub lit_limb_clear: Option<f64>,
}

/// The truth of one frame (one JSON line of `truth.jsonl`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTruth {
    pub index: usize,
    /// The image file, relative to the truth file (empty when not written).
    pub image: String,
    pub time_s: f64,
    /// Unit vector from the target towards the Sun, camera frame.
    pub sun_camera: [f64; 3],
    /// Direction of the Sun in the image plane, deg from +x towards +y.
    pub sun_image_azimuth_deg: f64,
    /// Camera position in the system frame (origin Didymos' centre of mass), m.
    pub camera_position_m: [f64; 3],
    /// Rotation from the camera frame to the system frame.
    pub camera_attitude: Quaternion,
    /// The true focal length of this frame, px.
    pub focal_px: f64,
    pub didymos: BodyTruth,
    pub dimorphos: BodyTruth,
}

impl FrameTruth {
    /// Didymos' spin pole (the system frame's z axis) in the camera frame: what the GNC knows
    /// from its attitude and the body's ephemeris.
    pub fn didymos_pole_camera(&self) -> Vec3 {
        self.camera_attitude
            .to_matrix()
            .transpose()
            .apply(Vec3::new(0.0, 0.0, 1.0))
    }
}

/// An image and its truth.
#[derive(Debug, Clone)]
pub struct Frame {
    pub image: GrayImage,
    pub truth: FrameTruth,
}

/// Builds the bodies and geometries once, renders frames on demand.
pub struct SceneGenerator {
    config: SceneConfig,
    didymos: Mesh,
    dimorphos: Mesh,
    didymos_radius: f64,
    dimorphos_radius: f64,
    /// The bodies' bounding-box ellipsoids' semi-axes, m (for the situation labels).
    didymos_semi_axes: [f64; 3],
    dimorphos_semi_axes: [f64; 3],
    geometries: Vec<FrameGeometry>,
    calibration: Calibration,
    renderer: Renderer,
}

fn build_body(config: &BodyConfig) -> Result<(Mesh, f64), SceneError> {
    if !(config.albedo > 0.0 && config.albedo <= 1.0) {
        return Err(SceneError::Config("albedo must be in (0, 1]".into()));
    }
    match &config.shape {
        ShapeSource::Procedural(shape) => Ok((shape.build()?, shape.mean_radius_m)),
        ShapeSource::Obj {
            path,
            mean_radius_m,
        } => {
            let mut mesh = Mesh::from_obj(path)?;
            if let Some(r) = mean_radius_m {
                if !(r.is_finite() && *r > 0.0) {
                    return Err(SceneError::Config("mean_radius_m must be positive".into()));
                }
                mesh.scale(r / mesh.volume_equivalent_radius());
            }
            let r = mesh.volume_equivalent_radius();
            Ok((mesh, r))
        }
    }
}

fn validate_camera(c: &Camera) -> Result<(), SceneError> {
    let ok = (16..=8192).contains(&c.width)
        && (16..=8192).contains(&c.height)
        && c.focal_px.is_finite()
        && c.focal_px > 1.0
        && c.cx.is_finite()
        && c.cy.is_finite();
    if !ok {
        return Err(SceneError::Config(
            "camera: sides in 16..=8192, a finite focal length above 1 px".into(),
        ));
    }
    Ok(())
}

impl SceneGenerator {
    pub fn new(config: SceneConfig) -> Result<Self, SceneError> {
        validate_camera(&config.camera)?;
        if !(1..=4).contains(&config.render.supersampling) {
            return Err(SceneError::Config("render: supersampling in 1..=4".into()));
        }
        config.sensor.validate()?;
        let (didymos, didymos_radius) = build_body(&config.didymos)?;
        let (dimorphos, dimorphos_radius) = build_body(&config.dimorphos)?;
        let geometries =
            config
                .trajectory
                .geometries(&config.system, &config.camera, config.seed)?;
        for g in &geometries {
            validate_camera(&g.camera)?;
        }
        let calibration =
            Calibration::draw(&config.sensor, config.camera.width, config.camera.height);
        let renderer = Renderer::new(config.camera, config.render.clone());
        Ok(Self {
            didymos_semi_axes: Ellipsoid::semi_axes_for(didymos.extents(), didymos_radius),
            dimorphos_semi_axes: Ellipsoid::semi_axes_for(dimorphos.extents(), dimorphos_radius),
            config,
            didymos,
            dimorphos,
            didymos_radius,
            dimorphos_radius,
            geometries,
            calibration,
            renderer,
        })
    }

    pub fn config(&self) -> &SceneConfig {
        &self.config
    }

    pub fn frame_count(&self) -> usize {
        self.geometries.len()
    }

    pub fn geometry(&self, index: usize) -> Option<&FrameGeometry> {
        self.geometries.get(index)
    }

    pub fn calibration(&self) -> &Calibration {
        &self.calibration
    }

    pub fn didymos_mesh(&self) -> &Mesh {
        &self.didymos
    }

    /// The truth of frame `index`, without rendering (visibility then counts as unknown: zero
    /// visible pixels, `in_view` from the projected disc).
    pub fn truth(&self, index: usize) -> Result<FrameTruth, SceneError> {
        let g = self.geometries.get(index).ok_or(SceneError::NoSuchFrame {
            index,
            count: self.geometries.len(),
        })?;
        Ok(self.truth_of(g, None))
    }

    fn truth_of(&self, g: &FrameGeometry, visible: Option<&[f64]>) -> FrameTruth {
        let to_cam = g.attitude.transpose();
        let sun = to_cam.apply(self.config.system.sun());
        let cam = &g.camera;
        let body = |position: Vec3, radius: f64, k: usize| {
            let p = to_cam.apply(position - g.camera_position);
            let range = p.norm();
            let centre = cam.project(p).unwrap_or([f64::NAN, f64::NAN]);
            let radius_px = cam.sphere_radius_px(radius, range);
            let to_camera = (-p).normalized().unwrap_or(Vec3::new(0.0, 0.0, -1.0));
            let (visible_px, in_view) = match visible {
                Some(v) => (v[k], v[k] >= 1.0),
                None => {
                    let inside = |c: f64, side: usize| {
                        c + radius_px > -0.5 && c - radius_px < side as f64 - 0.5
                    };
                    (
                        0.0,
                        p.z > 0.0 && inside(centre[0], cam.width) && inside(centre[1], cam.height),
                    )
                }
            };
            BodyTruth {
                centre_px: centre,
                centre_distorted_px: cam.distort_px(centre),
                radius_px,
                range_m: range,
                phase_deg: sun.dot(to_camera).clamp(-1.0, 1.0).acos().to_degrees(),
                in_view,
                visible_px,
                situation: None,
                lit_limb_clear: None,
            }
        };
        let t = g.time_s;
        let sys = &self.config.system;
        let ellipsoid = |position: Vec3, attitude: Mat3, semi_axes| Ellipsoid {
            centre: to_cam.apply(position - g.camera_position),
            rotation: to_cam.mul(&attitude),
            semi_axes,
        };
        let didymos_shape = ellipsoid(
            Vec3::default(),
            sys.didymos_attitude(t),
            self.didymos_semi_axes,
        );
        let dimorphos_shape = ellipsoid(
            sys.dimorphos_position(t),
            sys.dimorphos_attitude(t),
            self.dimorphos_semi_axes,
        );
        let labelled = |truth: BodyTruth, body: &Ellipsoid, other: &Ellipsoid| {
            let s = situation::describe(body, other, sun, cam);
            BodyTruth {
                situation: Some(s.situation),
                lit_limb_clear: Some(s.lit_limb_clear),
                ..truth
            }
        };
        FrameTruth {
            index: g.index,
            image: String::new(),
            time_s: t,
            sun_camera: [sun.x, sun.y, sun.z],
            sun_image_azimuth_deg: sun.y.atan2(sun.x).to_degrees(),
            camera_position_m: [
                g.camera_position.x,
                g.camera_position.y,
                g.camera_position.z,
            ],
            camera_attitude: g.attitude.to_quaternion(),
            focal_px: cam.focal_px,
            didymos: labelled(
                body(Vec3::default(), self.didymos_radius, 0),
                &didymos_shape,
                &dimorphos_shape,
            ),
            dimorphos: labelled(
                body(sys.dimorphos_position(t), self.dimorphos_radius, 1),
                &dimorphos_shape,
                &didymos_shape,
            ),
        }
    }

    /// Renders frame `index`: image and truth. Deterministic for the configuration's seed.
    pub fn render(&self, index: usize) -> Result<Frame, SceneError> {
        let g = self.geometries.get(index).ok_or(SceneError::NoSuchFrame {
            index,
            count: self.geometries.len(),
        })?;
        self.render_geometry(g)
    }

    /// Frame `index` ready for ray casts onto its bodies: the truth of the image motion between
    /// two frames is [`motion::true_position`] of their views (`tools/docs/campaign.md`).
    pub fn surface_view(&self, index: usize) -> Result<SurfaceView<'_>, SceneError> {
        let g = self.geometries.get(index).ok_or(SceneError::NoSuchFrame {
            index,
            count: self.geometries.len(),
        })?;
        self.surface_view_geometry(g)
    }

    /// [`Self::surface_view`] at a caller-given geometry (as [`Self::render_geometry`]).
    pub fn surface_view_geometry(&self, g: &FrameGeometry) -> Result<SurfaceView<'_>, SceneError> {
        validate_camera(&g.camera)?;
        let sun = g.attitude.transpose().apply(self.config.system.sun());
        Ok(SurfaceView::new(g.camera, self.placed_bodies(g)?, sun))
    }

    /// Didymos and Dimorphos (in that order) placed in the camera frame of geometry `g`.
    fn placed_bodies(&self, g: &FrameGeometry) -> Result<[PlacedBody<'_>; 2], SceneError> {
        let t = g.time_s;
        let sys = &self.config.system;
        fn place<'a>(
            g: &FrameGeometry,
            body: &'static str,
            mesh: &'a Mesh,
            attitude: Mat3,
            position: Vec3,
            albedo: f64,
        ) -> Result<PlacedBody<'a>, SceneError> {
            let to_cam = g.attitude.transpose();
            let position = to_cam.apply(position - g.camera_position);
            if position.norm() <= mesh.bounding_radius {
                return Err(SceneError::CameraInsideBody {
                    index: g.index,
                    body,
                });
            }
            Ok(PlacedBody {
                mesh,
                rotation: to_cam.mul(&attitude),
                position,
                albedo,
            })
        }
        Ok([
            place(
                g,
                "Didymos",
                &self.didymos,
                sys.didymos_attitude(t),
                Vec3::default(),
                self.config.didymos.albedo,
            )?,
            place(
                g,
                "Dimorphos",
                &self.dimorphos,
                sys.dimorphos_attitude(t),
                sys.dimorphos_position(t),
                self.config.dimorphos.albedo,
            )?,
        ])
    }

    /// Renders a frame at a caller-given geometry (camera position, attitude, time and camera)
    /// instead of one of the scenario's: the mock GNC-ASW points the camera itself. `g.index`
    /// seeds the sensor noise and names the frame in errors and truth. Deterministic for the
    /// configuration's seed and `g`.
    pub fn render_geometry(&self, g: &FrameGeometry) -> Result<Frame, SceneError> {
        let index = g.index;
        validate_camera(&g.camera)?;
        let nominal = &self.config.camera;
        if (g.camera.width, g.camera.height) != (nominal.width, nominal.height) {
            return Err(SceneError::Config(format!(
                "frame {index}: a {} x {} camera on the scene's {} x {} detector",
                g.camera.width, g.camera.height, nominal.width, nominal.height
            )));
        }
        let bodies = self.placed_bodies(g)?;
        let to_cam = g.attitude.transpose();
        let sun = to_cam.apply(self.config.system.sun());
        let radiance = if g.camera == self.config.camera {
            self.renderer.render(&bodies, sun)
        } else {
            Renderer::new(g.camera, self.config.render.clone()).render(&bodies, sun)
        };
        let noise_seed = self
            .config
            .seed
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(index as u64);
        let image = sensor::expose(
            &radiance,
            &self.config.sensor,
            &self.calibration,
            noise_seed,
        );
        Ok(Frame {
            image,
            truth: self.truth_of(g, Some(&radiance.visible_px)),
        })
    }
}

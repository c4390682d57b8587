//! Scene generator against analytic truth: a sphere's projected centre and radius, the Lambert
//! centre-of-brightness offset, the phase angle from the truth vectors, cast shadows, lens
//! distortion, exposure level and determinism for a seed.

#![allow(clippy::field_reassign_with_default)] // configurations read best as default-then-tweak
use clamb_core::{GrayImage, Vec3};
use ipu_scene::camera::{BrownConrady, Camera};
use ipu_scene::frame::Mat3;
use ipu_scene::photometry::Reflectance;
use ipu_scene::render::{PlacedBody, RenderSettings, Renderer};
use ipu_scene::scenario::{
    FlybyConfig, HoverConfig, MonteCarloConfig, MutualEventsConfig, Trajectory,
};
use ipu_scene::sensor::SensorConfig;
use ipu_scene::shape::ShapeConfig;
use ipu_scene::situation::Situation;
use ipu_scene::{BodyConfig, FrameTruth, SceneConfig, SceneGenerator, ShapeSource};

const R: f64 = 382.5;

/// A lone sphere (Dimorphos parked 1000 km away), ideal detector, one fly-by frame.
fn sphere_scene(
    side: usize,
    range_km: f64,
    phase_deg: f64,
    offset: [f64; 2],
    law: Reflectance,
    exposure_dn: f64,
) -> SceneConfig {
    let mut config = SceneConfig {
        camera: Camera::square_fov(side, 5.5),
        sensor: SensorConfig {
            exposure_dn,
            ..SensorConfig::ideal()
        },
        didymos: BodyConfig {
            shape: ShapeSource::Procedural(ShapeConfig::sphere(R)),
            albedo: 0.15,
        },
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 1,
            range_km: [range_km; 2],
            phase_deg: [phase_deg; 2],
            initial_offset_px: offset,
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    };
    config.render = RenderSettings {
        supersampling: 4,
        reflectance: law,
        shadows: true,
    };
    config.system.orbit_radius_m = 1e6;
    if let ShapeSource::Procedural(s) = &mut config.dimorphos.shape {
        s.grid = [16, 32];
    }
    config
}

/// Sum, and first moments, of the pixel values.
fn moments(image: &GrayImage) -> (f64, f64, f64) {
    let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for y in 0..image.height() {
        for x in 0..image.width() {
            let v = image.get(x, y) as f64;
            s += v;
            sx += v * x as f64;
            sy += v * y as f64;
        }
    }
    (s, sx / s, sy / s)
}

#[test]
fn sphere_on_axis_has_the_analytic_radius() {
    // Lommel-Seeliger at zero phase is a uniformly bright disc: its flux / level is its area.
    let config = sphere_scene(
        400,
        15.0,
        0.0,
        [0.0, 0.0],
        Reflectance::LommelSeeliger,
        200.0,
    );
    let scene = SceneGenerator::new(config.clone()).unwrap();
    let frame = scene.render(0).unwrap();
    let (_, cx, cy) = moments(&frame.image);
    // Cone half-angle asin(R/d), projected: f tan(asin(R/d)).
    let f = config.camera.focal_px;
    let expected = f * (R / 15e3).asin().tan();
    assert!((frame.truth.didymos.radius_px - expected).abs() < 1e-9);
    // The disc: pixels at least half covered. (Its flux is no measure of its area: at zero phase
    // Lommel-Seeliger still brightens a thin limb annulus through the camera's parallax.)
    let half = frame.image.pixels().iter().filter(|&&v| v >= 100).count() as f64;
    let radius = (half / std::f64::consts::PI).sqrt();
    assert!((radius - expected).abs() < 0.1, "{radius} vs {expected}");
    assert!(
        (cx - 199.5).abs() < 0.02 && (cy - 199.5).abs() < 0.02,
        "{cx} {cy}"
    );
    assert_eq!(frame.truth.didymos.centre_px, [199.5, 199.5]);
    // Visible pixels count the disc area too.
    let area = std::f64::consts::PI * expected * expected;
    assert!((frame.truth.didymos.visible_px / area - 1.0).abs() < 2e-3);
    assert!(!frame.truth.dimorphos.in_view && frame.truth.dimorphos.visible_px == 0.0);
}

#[test]
fn sphere_off_axis_centre_is_the_projected_centre_of_mass() {
    let offset = [61.3, -37.8];
    let config = sphere_scene(400, 15.0, 0.0, offset, Reflectance::LommelSeeliger, 200.0);
    let scene = SceneGenerator::new(config.clone()).unwrap();
    let frame = scene.render(0).unwrap();
    let truth = &frame.truth.didymos;
    assert!((truth.centre_px[0] - (199.5 + offset[0])).abs() < 1e-9);
    assert!((truth.centre_px[1] - (199.5 + offset[1])).abs() < 1e-9);
    // The image of an off-axis sphere is an ellipse centred slightly outwards of the projected
    // centre: along the radial direction its ends are at f tan(theta +- rho).
    let f = config.camera.focal_px;
    let rho = (R / 15e3).asin();
    let d = offset[0].hypot(offset[1]);
    let theta = (d / f).atan();
    let mid = f * ((theta + rho).tan() + (theta - rho).tan()) / 2.0;
    let (_, cx, cy) = moments(&frame.image);
    let expected = [199.5 + offset[0] * mid / d, 199.5 + offset[1] * mid / d];
    assert!(
        (cx - expected[0]).abs() < 0.02 && (cy - expected[1]).abs() < 0.02,
        "({cx}, {cy}) vs {expected:?}"
    );
}

#[test]
fn lambert_sphere_brightness_centroid_follows_the_phase_law() {
    // Centre-of-brightness offset of a Lambert sphere towards the Sun:
    // 3 pi r / 16 * sin a (1 + cos a) / (sin a + (pi - a) cos a); at 90 deg: 3 pi r / 16.
    for phase in [60.0f64, 90.0] {
        let config = sphere_scene(400, 15.0, phase, [0.0, 0.0], Reflectance::Lambert, 250.0);
        let scene = SceneGenerator::new(config).unwrap();
        let frame = scene.render(0).unwrap();
        let (_, cx, cy) = moments(&frame.image);
        let t = &frame.truth;
        let az = t.sun_image_azimuth_deg.to_radians();
        let (ex, ey) = (cx - t.didymos.centre_px[0], cy - t.didymos.centre_px[1]);
        let along = ex * az.cos() + ey * az.sin();
        let across = -ex * az.sin() + ey * az.cos();
        let a = phase.to_radians();
        let r = t.didymos.radius_px;
        let expected = 3.0 * std::f64::consts::PI * r / 16.0 * a.sin() * (1.0 + a.cos())
            / (a.sin() + (std::f64::consts::PI - a) * a.cos());
        assert!(
            (along / expected - 1.0).abs() < 0.01,
            "phase {phase}: {along} vs {expected}"
        );
        assert!(across.abs() < 0.05, "{across}");
    }
}

#[test]
fn phase_angle_agrees_with_the_truth_vectors() {
    let mut config = SceneConfig::default();
    config.camera = Camera::square_fov(200, 5.5);
    let scene = SceneGenerator::new(config.clone()).unwrap();
    let flyby = FlybyConfig::default();
    for i in [0, 37, 99] {
        let t = scene.truth(i).unwrap();
        let f = t.focal_px;
        let c = t.didymos.centre_px;
        let ray = Vec3::new((c[0] - 99.5) / f, (c[1] - 99.5) / f, 1.0)
            .normalized()
            .unwrap();
        let sun = Vec3::new(t.sun_camera[0], t.sun_camera[1], t.sun_camera[2]);
        assert!((sun.norm() - 1.0).abs() < 1e-12);
        let phase = sun.dot(-ray).acos().to_degrees();
        let u = i as f64 / 99.0;
        let nominal = flyby.phase_deg[0] + u * (flyby.phase_deg[1] - flyby.phase_deg[0]);
        assert!((phase - nominal).abs() < 1e-6, "{phase} vs {nominal}");
        assert!((t.didymos.phase_deg - nominal).abs() < 1e-6);
        // Range from the truth position.
        let p = t.camera_position_m;
        let range = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        assert!((range - t.didymos.range_m).abs() < 1e-6);
        let nominal_range = 1e3 * (20.0 + u * (8.5 - 20.0));
        assert!((range - nominal_range).abs() < 1e-6);
        // The attitude turns the boresight ray to Didymos into the inertial line of sight.
        let los = t.camera_attitude.to_matrix().apply(ray);
        let to_didymos = Vec3::new(-p[0], -p[1], -p[2]).normalized().unwrap();
        assert!((los - to_didymos).norm() < 1e-9);
    }
}

#[test]
fn dimorphos_casts_a_shadow_on_didymos() {
    let big = ShapeConfig::sphere(R).build().unwrap();
    let mut small_config = ShapeConfig::sphere(80.0);
    small_config.grid = [64, 128];
    let small = small_config.build().unwrap();
    let camera = Camera::square_fov(400, 11.0);
    let settings = RenderSettings {
        supersampling: 1,
        reflectance: Reflectance::Lambert,
        shadows: true,
    };
    let sun = Vec3::new(1.0, 0.0, 0.0);
    let centre = Vec3::new(0.0, 0.0, 10_000.0);
    // The small body sits sunwards of the big one, on the camera side of its terminator plane:
    // its shadow falls where the sun ray through it meets the big sphere.
    let occluder = centre + Vec3::new(600.0, 0.0, -250.0);
    let bodies = |with_occluder: bool| {
        let mut b = vec![PlacedBody {
            mesh: &big,
            rotation: Mat3::IDENTITY,
            position: centre,
            albedo: 0.15,
        }];
        if with_occluder {
            b.push(PlacedBody {
                mesh: &small,
                rotation: Mat3::IDENTITY,
                position: occluder,
                albedo: 0.15,
            });
        }
        b
    };
    let renderer = Renderer::new(camera, settings.clone());
    let lit = renderer.render(&bodies(false), sun);
    let shadowed = renderer.render(&bodies(true), sun);
    let shadow_point = centre + Vec3::new((R * R - 250.0f64 * 250.0).sqrt(), 0.0, -250.0);
    let px = camera.project(shadow_point).unwrap();
    let at = |r: &ipu_scene::render::Radiance| {
        r.values[px[1].round() as usize * 400 + px[0].round() as usize]
    };
    assert!(at(&lit) > 0.05, "lit side is bright: {}", at(&lit));
    assert!(at(&shadowed) == 0.0, "in the shadow: {}", at(&shadowed));
    // Without shadow maps the same point stays lit.
    let no_shadows = Renderer::new(
        camera,
        RenderSettings {
            shadows: false,
            ..settings
        },
    );
    assert!(at(&no_shadows.render(&bodies(true), sun)) > 0.05);
    // The occluder itself is visible, sunlit on its sunward half.
    assert!(shadowed.visible_px[1] > 100.0);
}

#[test]
fn distorted_truth_centre_is_where_the_body_appears() {
    let offset = [140.0, 90.0];
    let mut config = sphere_scene(400, 60.0, 0.0, offset, Reflectance::LommelSeeliger, 200.0);
    config.camera.distortion = BrownConrady {
        k1: 20.0,
        p1: 0.01,
        ..Default::default()
    };
    let scene = SceneGenerator::new(config).unwrap();
    let frame = scene.render(0).unwrap();
    let t = &frame.truth.didymos;
    let (_, cx, cy) = moments(&frame.image);
    let shift = (t.centre_distorted_px[0] - t.centre_px[0])
        .hypot(t.centre_distorted_px[1] - t.centre_px[1]);
    assert!(shift > 3.0, "the distortion must matter here: {shift}");
    // The distorted disc's centroid sits off the distorted centre by the second-order term of
    // x (1 + k1 r^2) averaged over a disc of normalised radius a, area-weighted by the Jacobian
    // 1 + 4 k1 r^2: 3 k1 a^2 (x0, y0) (the tangential term's share is below 0.002 px here).
    let f = frame.truth.focal_px;
    let a = t.radius_px / f;
    let (x0, y0) = ((t.centre_px[0] - 199.5) / f, (t.centre_px[1] - 199.5) / f);
    let expected = [
        t.centre_distorted_px[0] + 3.0 * 20.0 * a * a * x0 * f,
        t.centre_distorted_px[1] + 3.0 * 20.0 * a * a * y0 * f,
    ];
    assert!(
        (cx - expected[0]).abs() < 0.03 && (cy - expected[1]).abs() < 0.03,
        "({cx}, {cy}) vs {expected:?}"
    );
}

#[test]
fn default_flyby_exposes_the_lit_side_at_80_to_90_percent() {
    let scene = SceneGenerator::new(SceneConfig::default()).unwrap();
    for i in [0, 99] {
        let frame = scene.render(i).unwrap();
        let mut lit: Vec<u16> = frame
            .image
            .pixels()
            .iter()
            .copied()
            .filter(|&v| v > 30)
            .collect();
        lit.sort_unstable();
        let p999 = lit[lit.len() * 999 / 1000] as f64 / 255.0;
        assert!((0.78..=0.95).contains(&p999), "frame {i}: {p999}");
        assert!(frame.truth.didymos.in_view);
    }
}

#[test]
fn same_seed_same_frames_other_seed_other_noise() {
    let mut config = SceneConfig::default();
    config.camera = Camera::square_fov(256, 5.5);
    let a = SceneGenerator::new(config.clone())
        .unwrap()
        .render(3)
        .unwrap();
    let b = SceneGenerator::new(config.clone())
        .unwrap()
        .render(3)
        .unwrap();
    assert_eq!(a.image, b.image);
    assert_eq!(a.truth, b.truth);
    config.seed += 1;
    let c = SceneGenerator::new(config).unwrap().render(3).unwrap();
    assert_ne!(a.image, c.image);
    // The truth line round-trips through JSON.
    let line = serde_json::to_string(&a.truth).unwrap();
    let back: FrameTruth = serde_json::from_str(&line).unwrap();
    // serde_json parses floats to within an ulp, not always bit-exactly.
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
    assert_eq!(back.index, a.truth.index);
    assert!(close(
        back.didymos.centre_px[0],
        a.truth.didymos.centre_px[0]
    ));
    assert!(close(back.didymos.radius_px, a.truth.didymos.radius_px));
    assert!(close(back.sun_camera[1], a.truth.sun_camera[1]));
    assert!(close(back.camera_attitude.w, a.truth.camera_attitude.w));
    assert_eq!(back.dimorphos.in_view, a.truth.dimorphos.in_view);
}

#[test]
fn hover_and_monte_carlo_geometries() {
    let mut config = SceneConfig::default();
    config.camera = Camera::square_fov(128, 5.5);
    config.trajectory = Trajectory::Hover(HoverConfig::default());
    let hover = SceneGenerator::new(config.clone()).unwrap();
    for i in 0..hover.frame_count() {
        let t = hover.truth(i).unwrap();
        assert!((t.didymos.range_m - 30e3).abs() < 1e-6);
        assert!((t.didymos.phase_deg - 45.0).abs() < 0.1);
    }
    config.trajectory = Trajectory::MonteCarlo(MonteCarloConfig {
        frames: 50,
        ..Default::default()
    });
    let mc = SceneGenerator::new(config).unwrap();
    for i in 0..mc.frame_count() {
        let t = mc.truth(i).unwrap();
        assert!((9.5e3..=30e3).contains(&t.didymos.range_m));
        assert!((20.0 - 1e-6..=100.0 + 1e-6).contains(&t.didymos.phase_deg));
    }
}

#[test]
fn mutual_events_show_every_situation_and_the_renders_agree_with_the_labels() {
    let mut config = SceneConfig {
        trajectory: Trajectory::MutualEvents(MutualEventsConfig::default()),
        ..SceneConfig::default()
    };
    for body in [&mut config.didymos, &mut config.dimorphos] {
        if let ShapeSource::Procedural(shape) = &mut body.shape {
            *shape = shape.smoothed();
        }
    }
    let scene = SceneGenerator::new(config).unwrap();
    let truths: Vec<FrameTruth> = (0..scene.frame_count())
        .map(|i| scene.truth(i).unwrap())
        .collect();
    let frames_of = |s: Situation| -> Vec<usize> {
        truths
            .iter()
            .filter(|t| t.didymos.situation == Some(s))
            .map(|t| t.index)
            .collect()
    };
    // Every situation is sampled by a few frames (Dimorphos' widest elongation, 574 px, is just
    // beyond the image's half width: it is out of view on only a few).
    for s in Situation::ALL
        .into_iter()
        .filter(|&s| s != Situation::Alone)
    {
        assert!(frames_of(s).len() >= 10, "{s:?}: {:?}", frames_of(s));
    }
    // Crossing in front hides part of the lit limb on some frames; behind never does.
    assert!(
        frames_of(Situation::OtherInFront)
            .iter()
            .any(|&i| { truths[i].didymos.lit_limb_clear.unwrap() < 0.95 })
    );
    let inside = |t: &ipu_scene::BodyTruth| {
        t.centre_px
            .iter()
            .all(|&c| c - 1.2 * t.radius_px > 0.0 && c + 1.2 * t.radius_px < 1019.0)
    };
    for i in frames_of(Situation::OtherBehind) {
        let t = &truths[i].didymos;
        assert!(
            !inside(t) || t.lit_limb_clear.unwrap() > 0.999,
            "{i}: {t:?}"
        );
        // Seen from Dimorphos, Didymos is in front.
        assert_eq!(truths[i].dimorphos.situation, Some(Situation::OtherInFront));
    }
    // The renderer, which shares nothing with the labels, agrees: no Dimorphos pixel when it is
    // out of view, some when it is beside; fewer Didymos pixels when the border cuts it.
    let median = |v: Vec<usize>| v[v.len() / 2];
    let alone = scene.render(frames_of(Situation::Alone)[0]).unwrap();
    assert_eq!(alone.truth.dimorphos.visible_px, 0.0);
    let beside = scene.render(median(frames_of(Situation::Beside))).unwrap();
    assert!(beside.truth.dimorphos.visible_px > 1000.0);
    // A border frame whose lit limb is cut by a tenth or more shows fewer Didymos pixels than the
    // nearest frame with Didymos whole and apart (seen at nearly the same tilt, so the same
    // outline).
    let apart = frames_of(Situation::Apart);
    let cut_frames: Vec<usize> = frames_of(Situation::AtBorder)
        .into_iter()
        .filter(|&i| truths[i].didymos.lit_limb_clear.unwrap() < 0.9)
        .collect();
    assert!(cut_frames.len() >= 5, "{cut_frames:?}");
    for &i in cut_frames.iter().step_by(cut_frames.len() / 5) {
        let whole = *apart.iter().min_by_key(|&&k| k.abs_diff(i)).unwrap();
        let (cut, whole) = (scene.render(i).unwrap(), scene.render(whole).unwrap());
        assert!(
            cut.truth.didymos.visible_px < 0.98 * whole.truth.didymos.visible_px,
            "frame {i}: {} against {} in frame {}",
            cut.truth.didymos.visible_px,
            whole.truth.didymos.visible_px,
            whole.truth.index
        );
    }
}

#[test]
fn bad_configuration_is_an_error() {
    let mut config = SceneConfig::default();
    config.render.supersampling = 9;
    assert!(SceneGenerator::new(config).is_err());
    let mut config = SceneConfig::default();
    config.trajectory = Trajectory::Flyby(FlybyConfig {
        range_km: [0.1, 0.1],
        ..FlybyConfig::default()
    });
    assert!(SceneGenerator::new(config).is_err());
    let mut config = SceneConfig::default();
    config.system.sun_elevation_deg = 90.0;
    assert!(SceneGenerator::new(config).is_err());
    let mut config = SceneConfig::default();
    config.didymos.albedo = -1.0;
    assert!(SceneGenerator::new(config).is_err());
    let mut config = SceneConfig::default();
    config.didymos.shape = ShapeSource::Obj {
        path: "/nonexistent/shape.obj".into(),
        mean_radius_m: None,
    };
    assert!(SceneGenerator::new(config).is_err());
    let scene = SceneGenerator::new(SceneConfig {
        camera: Camera::square_fov(64, 5.5),
        ..SceneConfig::default()
    })
    .unwrap();
    assert!(scene.render(1000).is_err());
}

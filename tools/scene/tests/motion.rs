//! The true image motion (`ipu_scene::motion`) against an independent computation: a sphere
//! seen from a translated camera (the analytic ray-sphere intersection, projected), a rough
//! spinning body tracked there and back, a cast shadow, an occluding body, the sky, the
//! renderer's own light, and the `.flo` file.

use clamb_core::Vec3;
use ipu_scene::camera::Camera;
use ipu_scene::frame::Mat3;
use ipu_scene::mesh::Mesh;
use ipu_scene::motion::{FlowMap, NoMotionTruth, SurfaceView, true_position};
use ipu_scene::photometry::Reflectance;
use ipu_scene::render::{PlacedBody, RenderSettings, Renderer};
use ipu_scene::shape::ShapeConfig;

const R: f64 = 382.5;

fn placed(mesh: &Mesh, rotation: Mat3, position: Vec3) -> PlacedBody<'_> {
    PlacedBody {
        mesh,
        rotation,
        position,
        albedo: 0.15,
    }
}

/// A second body too far away to be seen or to shadow anything.
fn parked(mesh: &Mesh) -> PlacedBody<'_> {
    placed(mesh, Mat3::IDENTITY, Vec3::new(0.0, 0.0, -1e7))
}

#[test]
fn a_translated_camera_moves_sphere_points_as_the_analytic_sphere_does() {
    let sphere = ShapeConfig::sphere(R).build().unwrap();
    let small = ShapeConfig {
        grid: [16, 32],
        ..ShapeConfig::sphere(10.0)
    }
    .build()
    .unwrap();
    let camera = Camera::square_fov(400, 20.0);
    let centre = Vec3::new(40.0, -30.0, 2700.0);
    // Camera B is camera A moved by `shift` (A's frame), same attitude: 8 px sideways and a 2 %
    // scale change, as between close-approach frames.
    let shift = Vec3::new(20.0, -10.0, 60.0);
    let sun = Vec3::new(0.5, -0.3, -1.0).normalized().unwrap();
    let a = SurfaceView::new(
        camera,
        [placed(&sphere, Mat3::IDENTITY, centre), parked(&small)],
        sun,
    );
    let b = SurfaceView::new(
        camera,
        [
            placed(&sphere, Mat3::IDENTITY, centre - shift),
            parked(&small),
        ],
        sun,
    );
    let (f, c) = (camera.focal_px, camera.cx);
    let (mut checked, mut largest) = (0, 0.0f64);
    for y in (0..400).step_by(5) {
        for x in (0..400).step_by(5) {
            let (x, y) = (x as f64 + 0.3, y as f64 - 0.2);
            let got = true_position(&a, &b, [x, y]);
            // The analytic sphere: nearest root of |t d - C| = R along the pixel's ray.
            let d = Vec3::new((x - c) / f, (y - c) / f, 1.0);
            let (dd, dc) = (d.dot(d), d.dot(centre));
            let disc = dc * dc - dd * (centre.dot(centre) - R * R);
            if disc < 0.0 {
                // Off the sphere, with a margin for the mesh's facets.
                if disc < -1e-3 * dc * dc {
                    assert_eq!(got, Err(NoMotionTruth::Sky), "({x}, {y})");
                }
                continue;
            }
            let p = d.scale((dc - disc.sqrt()) / dd);
            let normal = (p - centre).scale(1.0 / R);
            let lit = normal.dot(sun);
            let towards_b = (shift - p).normalized().unwrap();
            let seen = normal.dot(towards_b);
            // Near the limb and the terminator the mesh and the sphere may disagree.
            if disc < 1e-2 * dc * dc || lit.abs() < 0.02 || seen.abs() < 0.02 {
                continue;
            }
            if lit < 0.0 {
                assert_eq!(got, Err(NoMotionTruth::UnlitInFirst), "({x}, {y})");
                continue;
            }
            if seen < 0.0 {
                assert_eq!(got, Err(NoMotionTruth::OccludedInSecond), "({x}, {y})");
                continue;
            }
            let q = camera.project(p - shift).unwrap();
            let inside = q.iter().all(|v| (-0.5..=399.5).contains(v));
            if !inside {
                assert_eq!(got, Err(NoMotionTruth::OutsideSecond), "({x}, {y})");
                continue;
            }
            let got = got.unwrap_or_else(|e| panic!("({x}, {y}): {e:?}"));
            let error = (got[0] - q[0]).hypot(got[1] - q[1]);
            // The mesh's facets lie within about 1 cm of the sphere: 2e-4 px here.
            assert!(error < 1e-3, "({x}, {y}): {got:?} against {q:?}");
            largest = largest.max((q[0] - x).hypot(q[1] - y));
            checked += 1;
        }
    }
    assert!(checked > 1000, "{checked} points checked");
    assert!(largest > 8.0, "motion of {largest} px at most");
}

/// A rough Didymos at a coarser grid (fast), turned about its pole by `spin` rad.
fn rough_view<'a>(
    body: &'a Mesh,
    small: &'a Mesh,
    camera: Camera,
    spin: f64,
    sun: Vec3,
) -> SurfaceView<'a> {
    // Pole tilted towards the camera so the spin moves the surface across the image.
    let attitude = Mat3::axis_angle(Vec3::new(1.0, 0.0, 0.0), -1.2).mul(&Mat3::rot_z(spin));
    SurfaceView::new(
        camera,
        [
            placed(body, attitude, Vec3::new(0.0, 0.0, 3000.0)),
            parked(small),
        ],
        sun,
    )
}

#[test]
fn a_spinning_rough_body_tracks_there_and_back_and_the_renderer_lights_what_is_lit() {
    let body = ShapeConfig {
        grid: [160, 320],
        ..ShapeConfig::didymos()
    }
    .build()
    .unwrap();
    let small = ShapeConfig::sphere(10.0).build().unwrap();
    let camera = Camera::square_fov(300, 12.0);
    let sun = Vec3::new(0.7, -0.2, -0.7).normalized().unwrap();
    let a = rough_view(&body, &small, camera, 0.0, sun);
    let b = rough_view(&body, &small, camera, 0.03, sun);
    let (mut there_and_back, mut unusable, mut moved) = (0, 0, 0.0f64);
    for y in (0..300).step_by(3) {
        for x in (0..300).step_by(3) {
            let p = [x as f64 + 0.25, y as f64 + 0.5];
            match true_position(&a, &b, p) {
                Ok(q) => {
                    let back = true_position(&b, &a, q).expect("seen both ways");
                    assert!(
                        (back[0] - p[0]).hypot(back[1] - p[1]) < 1e-6,
                        "{p:?} -> {q:?} -> {back:?}"
                    );
                    moved = moved.max((q[0] - p[0]).hypot(q[1] - p[1]));
                    there_and_back += 1;
                }
                Err(NoMotionTruth::Sky) => {}
                Err(_) => unusable += 1,
            }
        }
    }
    assert!(there_and_back > 3000, "{there_and_back}");
    assert!(moved > 5.0, "{moved} px");
    // The rough surface shadows itself: some points are unusable.
    assert!(unusable > 0);

    // The renderer (z-buffer and shadow maps, not ray casts) shows light where the ray caster
    // finds lit surface and none where it finds the surface unlit, but at edges.
    let renderer = Renderer::new(
        camera,
        RenderSettings {
            supersampling: 1,
            reflectance: Reflectance::Lambert,
            shadows: true,
        },
    );
    let attitude = Mat3::axis_angle(Vec3::new(1.0, 0.0, 0.0), -1.2);
    let radiance = renderer.render(
        &[
            placed(&body, attitude, Vec3::new(0.0, 0.0, 3000.0)),
            parked(&small),
        ],
        sun,
    );
    let (mut agree, mut total) = (0, 0);
    for y in 0..300 {
        for x in 0..300 {
            let lit = a.point_at([x as f64, y as f64]).map(|p| a.is_lit(&p));
            let Some(lit) = lit else { continue };
            total += 1;
            agree += usize::from(lit == (radiance.values[y * 300 + x] > 0.0));
        }
    }
    assert!(total > 30_000, "{total}");
    assert!(agree as f64 > 0.98 * total as f64, "{agree} of {total}");
}

#[test]
fn a_cast_shadow_and_the_sky_have_no_truth() {
    let big = ShapeConfig::sphere(R).build().unwrap();
    let small = ShapeConfig {
        grid: [64, 128],
        ..ShapeConfig::sphere(80.0)
    }
    .build()
    .unwrap();
    let camera = Camera::square_fov(400, 11.0);
    let sun = Vec3::new(1.0, 0.0, 0.0);
    let centre = Vec3::new(0.0, 0.0, 10_000.0);
    // The small body sunwards of the big one: its shadow falls where the sun ray through it
    // meets the big sphere.
    let occluder = centre + Vec3::new(600.0, 0.0, -250.0);
    let first = placed(&big, Mat3::IDENTITY, centre);
    let shadowed = SurfaceView::new(
        camera,
        [first, placed(&small, Mat3::IDENTITY, occluder)],
        sun,
    );
    let open = SurfaceView::new(camera, [first, parked(&small)], sun);
    let shadow_point = centre + Vec3::new((R * R - 250.0f64 * 250.0).sqrt(), 0.0, -250.0);
    let px = camera.project(shadow_point).unwrap();
    assert_eq!(
        true_position(&shadowed, &shadowed, px),
        Err(NoMotionTruth::UnlitInFirst)
    );
    // Unshadowed in the first frame, shadowed in the second.
    assert_eq!(
        true_position(&open, &shadowed, px),
        Err(NoMotionTruth::UnlitInSecond)
    );
    // The small body between the camera and the point in the second frame hides it.
    let in_front = SurfaceView::new(
        camera,
        [
            first,
            placed(
                &small,
                Mat3::IDENTITY,
                shadow_point.normalized().unwrap().scale(5000.0),
            ),
        ],
        sun,
    );
    assert_eq!(
        true_position(&open, &in_front, px),
        Err(NoMotionTruth::OccludedInSecond)
    );
    // A frame against itself: every lit point stays exactly where it is.
    let same = true_position(&open, &open, px).unwrap();
    assert!((same[0] - px[0]).abs() < 1e-9 && (same[1] - px[1]).abs() < 1e-9);
    assert_eq!(
        true_position(&open, &open, [2.0, 2.0]),
        Err(NoMotionTruth::Sky)
    );
    assert_eq!(
        true_position(&open, &open, [-3.0, 200.0]),
        Err(NoMotionTruth::Sky)
    );
}

#[test]
fn the_flow_map_is_the_true_motion_and_reads_back_from_its_flo_file() {
    let sphere = ShapeConfig {
        grid: [64, 128],
        ..ShapeConfig::sphere(R)
    }
    .build()
    .unwrap();
    let small = ShapeConfig {
        grid: [16, 32],
        ..ShapeConfig::sphere(10.0)
    }
    .build()
    .unwrap();
    let camera = Camera::square_fov(64, 20.0);
    let sun = Vec3::new(0.0, 0.0, -1.0);
    let at = |z: f64| {
        SurfaceView::new(
            camera,
            [
                placed(&sphere, Mat3::rot_z(0.0), Vec3::new(0.0, 0.0, z)),
                parked(&small),
            ],
            sun,
        )
    };
    let (a, b) = (at(3000.0), at(2950.0));
    let map = FlowMap::between(&a, &b);
    let bytes = map.to_flo();
    assert_eq!(&bytes[..4], b"PIEH");
    assert_eq!(bytes.len(), 12 + 8 * 64 * 64);
    let back = FlowMap::from_flo(&bytes).unwrap();
    assert_eq!(back, map);
    let mut known = 0;
    for y in 0..64 {
        for x in 0..64 {
            let truth = true_position(&a, &b, [x as f64, y as f64]);
            match (map.at(x, y), truth) {
                (Some(f), Ok(q)) => {
                    assert!((f64::from(f[0]) - (q[0] - x as f64)).abs() < 1e-4);
                    assert!((f64::from(f[1]) - (q[1] - y as f64)).abs() < 1e-4);
                    known += 1;
                }
                (None, Err(_)) => {}
                other => panic!("({x}, {y}): {other:?}"),
            }
        }
    }
    assert!(known > 1000, "{known}");
    assert!(FlowMap::from_flo(b"PIEH").is_err());
    assert!(FlowMap::from_flo(&bytes[..bytes.len() - 1]).is_err());
    assert!(FlowMap::from_flo(&[0u8; 20]).is_err());
}

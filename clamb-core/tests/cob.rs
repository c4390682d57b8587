//! Centre of brightness with masking against analytic Lambert-sphere renders.
//!
//! The renderer here is independent of the algorithm: orthographic view along +z (the camera on
//! the -z side), Lambert brightness `max(0, n . s)`, 8 x 8 supersampling per pixel, nearest body in
//! front, Gaussian read noise, 8-bit quantisation. Truth is the sphere centre given to it.

use clamb_core::cob::{CobConfig, CobError, CobFlags, CobProcessor};
use clamb_core::{CancelToken, GrayImage, Target, Vec3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

const SIZE: usize = 1020;
const CENTRE: f64 = (SIZE as f64 - 1.0) / 2.0;

#[derive(Clone, Copy)]
struct Sphere {
    x: f64,
    y: f64,
    r: f64,
    /// Distance along the boresight; the smaller one is in front.
    depth: f64,
    /// Normal albedo relative to the render's peak (0 makes a black occluder).
    albedo: f64,
}

/// Sun direction for phase angle `phase_deg` and image azimuth `azimuth_deg` (from +x towards +y).
fn sun(phase_deg: f64, azimuth_deg: f64) -> Vec3 {
    let (a, t) = (phase_deg.to_radians(), azimuth_deg.to_radians());
    Vec3::new(a.sin() * t.cos(), a.sin() * t.sin(), -a.cos())
}

fn render(spheres: &[Sphere], sun: Vec3, peak: f64, noise: f64, seed: u64) -> GrayImage {
    const SS: usize = 8;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let normal = Normal::new(0.0, noise.max(1e-12)).unwrap();
    let mut pixels = vec![0u16; SIZE * SIZE];
    for (i, p) in pixels.iter_mut().enumerate() {
        let (px, py) = ((i % SIZE) as f64, (i / SIZE) as f64);
        let near = spheres
            .iter()
            .any(|s| (px - s.x).abs() <= s.r + 1.0 && (py - s.y).abs() <= s.r + 1.0);
        let mut sum = 0.0;
        if near {
            for sy in 0..SS {
                for sx in 0..SS {
                    let u = px - 0.5 + (sx as f64 + 0.5) / SS as f64;
                    let v = py - 0.5 + (sy as f64 + 0.5) / SS as f64;
                    let mut best: Option<(f64, f64)> = None;
                    for s in spheres {
                        let (nx, ny) = ((u - s.x) / s.r, (v - s.y) / s.r);
                        let q = 1.0 - nx * nx - ny * ny;
                        if q < 0.0 {
                            continue;
                        }
                        let nz = -q.sqrt();
                        let front = s.depth + nz * s.r;
                        let mu0 = (nx * sun.x + ny * sun.y + nz * sun.z).max(0.0) * s.albedo;
                        if best.is_none_or(|(d, _)| front < d) {
                            best = Some((front, mu0));
                        }
                    }
                    sum += best.map_or(0.0, |(_, mu0)| mu0);
                }
            }
        }
        let value = sum / (SS * SS) as f64 * peak
            + if noise > 0.0 {
                normal.sample(&mut rng)
            } else {
                0.0
            };
        *p = value.round().clamp(0.0, 255.0) as u16;
    }
    GrayImage::new(SIZE, SIZE, clamb_core::BitDepth::Eight, pixels).unwrap()
}

fn processor() -> CobProcessor {
    CobProcessor::new(SIZE, SIZE, CobConfig::default()).unwrap()
}

fn error(report: &clamb_core::cob::CobReport, s: &Sphere) -> f64 {
    (report.centre_x as f64 - s.x).hypot(report.centre_y as f64 - s.y)
}

#[test]
fn corrected_centre_of_analytic_spheres_within_half_a_pixel() {
    let mut cob = processor();
    let cancel = CancelToken::new();
    let cases = [
        (150.0, 0.0, 0.0),
        (150.0, 30.0, 20.0),
        (150.0, 60.0, 200.0),
        (150.0, 90.0, -45.0),
        (150.0, 75.0, 135.0),
        (60.0, 45.0, 90.0),
        (60.0, 90.0, 300.0),
        (300.0, 70.0, 30.0),
    ];
    for (k, &(r, phase, azimuth)) in cases.iter().enumerate() {
        let s = Sphere {
            x: CENTRE + 0.3,
            y: CENTRE - 0.2,
            r,
            depth: 1e5,
            albedo: 1.0,
        };
        let sun = sun(phase, azimuth);
        let image = render(&[s], sun, 220.0, 1.5, k as u64);
        let report = cob
            .process(&image, Some(sun), Target::Didymos, None, &cancel)
            .unwrap();
        let err = error(&report, &s);
        let raw = (report.brightness_x - s.x).hypot(report.brightness_y - s.y);
        println!(
            "r {r} phase {phase} az {azimuth}: raw offset {raw:.2} px, corrected error {err:.3} px, \
             radius {:.2}",
            report.radius_px
        );
        assert!(err < 0.1, "r {r} phase {phase}: error {err}");
        assert!(
            report
                .flags
                .contains(CobFlags::VALID | CobFlags::PHASE_CORRECTED)
        );
        assert!((report.phase_angle_rad.to_degrees() - phase).abs() < 0.01);
        assert_eq!(report.masked_pixels, 0);
        assert!(!report.flags.contains(CobFlags::SHAPE_MISMATCH));
        if phase >= 30.0 {
            // The correction does real work: the raw brightness centroid is far off.
            assert!(raw > 0.1 * r, "raw offset {raw}");
        }
    }
}

#[test]
fn without_sun_direction_the_centre_is_the_uncorrected_brightness_centroid() {
    let mut cob = processor();
    let s = Sphere {
        x: CENTRE,
        y: CENTRE,
        r: 100.0,
        depth: 1e5,
        albedo: 1.0,
    };
    let sun = sun(60.0, 0.0);
    let image = render(&[s], sun, 220.0, 0.0, 1);
    let report = cob
        .process(&image, None, Target::Didymos, None, &CancelToken::new())
        .unwrap();
    assert!(!report.flags.contains(CobFlags::PHASE_CORRECTED));
    assert!(report.flags.contains(CobFlags::VALID));
    // Theory: 3 pi r / 16 sin a (1 + cos a) / (sin a + (pi - a) cos a) along +x.
    let a = 60f64.to_radians();
    let expected = 3.0 * std::f64::consts::PI / 16.0 * 100.0 * a.sin() * (1.0 + a.cos())
        / (a.sin() + (std::f64::consts::PI - a) * a.cos());
    assert!((report.centre_x as f64 - (s.x + expected)).abs() < 0.5);
    assert!((report.centre_y as f64 - s.y).abs() < 0.05);
}

fn didymos() -> Sphere {
    Sphere {
        x: 480.0,
        y: 500.0,
        r: 180.0,
        depth: 20_000.0,
        albedo: 1.0,
    }
}

#[test]
fn separate_dimorphos_does_not_bias_didymos_and_is_found_as_target() {
    let mut cob = processor();
    let cancel = CancelToken::new();
    let sun = sun(70.0, 10.0);
    let didymos = didymos();
    let dimorphos = Sphere {
        x: 480.0 + 40.0,
        y: 500.0 + 290.0,
        r: 40.0,
        depth: 19_900.0,
        albedo: 1.0,
    };
    let alone = render(&[didymos], sun, 200.0, 1.5, 7);
    let both = render(&[didymos, dimorphos], sun, 200.0, 1.5, 7);
    let reference = cob
        .process(&alone, Some(sun), Target::Didymos, None, &cancel)
        .unwrap();
    let with_moon = cob
        .process(&both, Some(sun), Target::Didymos, None, &cancel)
        .unwrap();
    assert!(with_moon.flags.contains(CobFlags::VALID));
    assert_eq!(with_moon.bodies, 2);
    assert!(
        with_moon.masked_pixels > 1500,
        "masked {}",
        with_moon.masked_pixels
    );
    let shift = ((with_moon.centre_x - reference.centre_x) as f64)
        .hypot((with_moon.centre_y - reference.centre_y) as f64);
    assert!(shift < 0.05, "moon shifted the Didymos centre by {shift}");
    assert!(error(&with_moon, &didymos) < 0.6);

    let moon = cob
        .process(&both, Some(sun), Target::Dimorphos, None, &cancel)
        .unwrap();
    assert!(moon.flags.contains(CobFlags::VALID));
    assert!(
        error(&moon, &dimorphos) < 0.5,
        "Dimorphos error {}",
        error(&moon, &dimorphos)
    );
    assert_eq!(moon.masked_pixels, with_moon.lit_pixels);

    // With a predicted position the nearest body is chosen, whichever the target.
    let predicted = cob
        .process(
            &both,
            Some(sun),
            Target::Didymos,
            Some((530.0, 780.0)),
            &cancel,
        )
        .unwrap();
    assert!(
        predicted
            .flags
            .contains(CobFlags::PREDICTION_USED | CobFlags::VALID)
    );
    assert_eq!(predicted.centre_x, moon.centre_x);
}

/// Dimorphos overlapping Didymos in projection, in front of it or behind it. The best any masking
/// can do is the centre found on the same render with Dimorphos black (it still hides what it hides):
/// that is the reference the masked result is held to.
#[test]
fn dimorphos_overlapping_didymos_in_projection_is_masked() {
    let mut cob = processor();
    let mut unmasked = CobProcessor::new(
        SIZE,
        SIZE,
        CobConfig {
            split_ratio: 0.0,
            ..CobConfig::default()
        },
    )
    .unwrap();
    let cancel = CancelToken::new();
    let sun = sun(60.0, 0.0);
    let didymos = didymos();
    for (dx, dy, depth) in [
        (0.0, 205.0, 19_500.0),
        (60.0, -190.0, 19_500.0),
        (120.0, 140.0, 19_500.0),
        (0.0, 205.0, 20_500.0),
        (60.0, 200.0, 20_500.0),
    ] {
        let dimorphos = Sphere {
            x: didymos.x + dx,
            y: didymos.y + dy,
            r: 45.0,
            depth,
            albedo: 1.0,
        };
        let black = Sphere {
            albedo: 0.0,
            ..dimorphos
        };
        let image = render(&[didymos, dimorphos], sun, 200.0, 1.5, 11);
        let ideal_image = render(&[didymos, black], sun, 200.0, 1.5, 11);
        let report = cob
            .process(&image, Some(sun), Target::Didymos, None, &cancel)
            .unwrap();
        let ideal = cob
            .process(&ideal_image, Some(sun), Target::Didymos, None, &cancel)
            .unwrap();
        let naive = unmasked
            .process(&image, Some(sun), Target::Didymos, None, &cancel)
            .unwrap();
        let vs_ideal = ((report.centre_x - ideal.centre_x) as f64)
            .hypot((report.centre_y - ideal.centre_y) as f64);
        println!(
            "moon at ({dx}, {dy}) depth {depth}: masked error {:.3} px ({} px masked), \
             {vs_ideal:.3} px from ideal masking (itself {:.3} px off), unmasked error {:.3} px",
            error(&report, &didymos),
            report.masked_pixels,
            error(&ideal, &didymos),
            error(&naive, &didymos)
        );
        assert!(report.flags.contains(CobFlags::BODIES_MERGED));
        assert!(report.masked_pixels > 1000);
        assert!(vs_ideal < 1.0);
        let naive_vs_ideal = ((naive.centre_x - ideal.centre_x) as f64)
            .hypot((naive.centre_y - ideal.centre_y) as f64);
        assert!(
            naive_vs_ideal > 3.0 * vs_ideal,
            "unmasked only {naive_vs_ideal} from ideal"
        );
        if depth > didymos.depth {
            // Behind Didymos, Dimorphos hides nothing: the masked centre is held to the truth.
            assert!(error(&report, &didymos) < 0.5);
        }
        let moon = cob
            .process(&image, Some(sun), Target::Dimorphos, None, &cancel)
            .unwrap();
        println!("  Dimorphos error {:.3} px", error(&moon, &dimorphos));
        assert!(moon.flags.contains(CobFlags::BODIES_MERGED));
        // Partly hidden behind Didymos, Dimorphos shows only part of its disc.
        let bound = if depth < didymos.depth {
            3.0
        } else {
            0.25 * dimorphos.r
        };
        assert!(error(&moon, &dimorphos) < bound);
    }
}

/// Dimorphos behind Didymos with its visible part joined along a wide chord leaves no neck to
/// split at: the result must say so instead of passing for a clean sphere.
#[test]
fn dimorphos_joined_without_a_neck_is_flagged() {
    let mut cob = processor();
    let sun = sun(60.0, 0.0);
    let didymos = didymos();
    let dimorphos = Sphere {
        x: didymos.x + 70.0,
        y: didymos.y + 195.0,
        r: 45.0,
        depth: 20_500.0,
        albedo: 1.0,
    };
    let image = render(&[didymos, dimorphos], sun, 200.0, 1.5, 12);
    let report = cob
        .process(
            &image,
            Some(sun),
            Target::Didymos,
            None,
            &CancelToken::new(),
        )
        .unwrap();
    println!(
        "joined without neck: error {:.3} px, flags {:#06x}",
        error(&report, &didymos),
        report.flags.bits()
    );
    assert!(
        report.flags.contains(CobFlags::SHAPE_MISMATCH)
            || report.flags.contains(CobFlags::BODIES_MERGED)
    );
}

#[test]
fn dark_image_is_flagged_nothing_found() {
    let mut cob = processor();
    let image = render(&[], sun(45.0, 0.0), 200.0, 1.5, 3);
    let report = cob
        .process(
            &image,
            Some(sun(45.0, 0.0)),
            Target::Didymos,
            None,
            &CancelToken::new(),
        )
        .unwrap();
    assert_eq!(report.flags, CobFlags::NOTHING_FOUND);
    assert!(report.centre_x.is_nan() && report.centre_y.is_nan());
    assert_eq!(report.lit_pixels, 0);
}

#[test]
fn dimorphos_asked_with_one_body_in_view_is_flagged() {
    let mut cob = processor();
    let s = sun(50.0, 0.0);
    let image = render(&[didymos()], s, 200.0, 1.5, 4);
    let report = cob
        .process(
            &image,
            Some(s),
            Target::Dimorphos,
            None,
            &CancelToken::new(),
        )
        .unwrap();
    assert!(report.flags.contains(CobFlags::ONE_BODY_ONLY));
    assert!(!report.flags.contains(CobFlags::VALID));
}

#[test]
fn target_on_the_border_is_flagged_and_not_valid() {
    let mut cob = processor();
    let s = sun(50.0, 0.0);
    let body = Sphere {
        x: 60.0,
        y: 500.0,
        r: 120.0,
        depth: 1e5,
        albedo: 1.0,
    };
    let image = render(&[body], s, 200.0, 1.5, 5);
    let report = cob
        .process(&image, Some(s), Target::Didymos, None, &CancelToken::new())
        .unwrap();
    assert!(report.flags.contains(CobFlags::TOUCHES_BORDER));
    assert!(!report.flags.contains(CobFlags::VALID));
}

#[test]
fn bad_arguments_are_precise_errors() {
    let mut cob = processor();
    let cancel = CancelToken::new();
    let image = render(&[didymos()], sun(50.0, 0.0), 200.0, 0.0, 6);
    for bad in [Vec3::new(0.0, 0.0, 0.0), Vec3::new(f64::NAN, 0.0, 1.0)] {
        assert!(matches!(
            cob.process(&image, Some(bad), Target::Didymos, None, &cancel),
            Err(CobError::InvalidSunDirection(_))
        ));
    }
    assert!(matches!(
        cob.process(
            &image,
            None,
            Target::Didymos,
            Some((f64::NAN, 1.0)),
            &cancel
        ),
        Err(CobError::InvalidPrediction(..))
    ));
    let small = GrayImage::from_u8(10, 10, &[0; 100]).unwrap();
    assert_eq!(
        cob.process(&small, None, Target::Didymos, None, &cancel),
        Err(CobError::GeometryMismatch {
            expected_width: SIZE,
            expected_height: SIZE,
            width: 10,
            height: 10
        })
    );
    cancel.cancel();
    assert_eq!(
        cob.process(&image, None, Target::Didymos, None, &cancel),
        Err(CobError::Cancelled)
    );
    for config in [
        CobConfig {
            cell_size: 0,
            ..CobConfig::default()
        },
        CobConfig {
            threshold: f64::NAN,
            ..CobConfig::default()
        },
        CobConfig {
            focal_length_px: -1.0,
            ..CobConfig::default()
        },
    ] {
        assert!(matches!(
            CobProcessor::new(SIZE, SIZE, config),
            Err(CobError::InvalidConfig(_))
        ));
    }
}

#[test]
fn config_round_trips_through_toml_and_defaults_fill_gaps() {
    let text = toml::to_string(&CobConfig::default()).unwrap();
    assert_eq!(
        toml::from_str::<CobConfig>(&text).unwrap(),
        CobConfig::default()
    );
    let partial: CobConfig = toml::from_str("cell_size = 2").unwrap();
    assert_eq!(partial.cell_size, 2);
    assert_eq!(partial.threshold, CobConfig::default().threshold);
    assert!(toml::from_str::<CobConfig>("bogus = 1").is_err());
}

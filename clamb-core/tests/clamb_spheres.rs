//! CLAMB on analytic Lambertian spheres (independent supersampled renderer): several radii,
//! positions, phase angles 0-100 deg and azimuths, with noise, hot pixels (unlisted), cold
//! pixels (in the bad-pixel list) and Dimorphos in view.

mod render;

use clamb_core::config::BodyConfig;
use clamb_core::{Calibration, CancelToken, Clamb, ClambConfig, ClambMode, Vec3};
use clamb_core::{ClambFlags, ClambQuality};
use render::{ImageSphere, Noise, random_pixels, render_ortho, set_pixels, sun_from};

const SIZE: usize = 1020;

struct Case {
    x: f64,
    y: f64,
    r: f64,
    phase: f64,
    azimuth: f64,
    dimorphos: bool,
}

const CASES: [Case; 8] = [
    Case {
        x: 300.3,
        y: 420.7,
        r: 80.0,
        phase: 30.0,
        azimuth: 10.0,
        dimorphos: false,
    },
    Case {
        x: 500.6,
        y: 480.2,
        r: 150.0,
        phase: 45.0,
        azimuth: 135.0,
        dimorphos: true,
    },
    Case {
        x: 420.8,
        y: 560.4,
        r: 250.0,
        phase: 60.0,
        azimuth: 200.0,
        dimorphos: false,
    },
    Case {
        x: 620.1,
        y: 430.6,
        r: 200.0,
        phase: 90.0,
        azimuth: 300.0,
        dimorphos: true,
    },
    Case {
        x: 510.2,
        y: 505.9,
        r: 400.0,
        phase: 100.0,
        azimuth: 120.0,
        dimorphos: false,
    },
    Case {
        x: 700.4,
        y: 300.5,
        r: 120.0,
        phase: 75.0,
        azimuth: 250.0,
        dimorphos: true,
    },
    Case {
        x: 480.9,
        y: 530.1,
        r: 300.0,
        phase: 15.0,
        azimuth: 60.0,
        dimorphos: false,
    },
    Case {
        x: 350.5,
        y: 650.5,
        r: 180.0,
        phase: 0.0,
        azimuth: 0.0,
        dimorphos: false,
    },
];

fn scene(case: &Case, seed: u64) -> (clamb_core::GrayImage, Vec3, Vec<(usize, usize)>) {
    let sun = sun_from(case.phase, case.azimuth);
    let mut spheres = vec![ImageSphere {
        x: case.x,
        y: case.y,
        r: case.r,
        albedo_dn: 200.0,
    }];
    if case.dimorphos {
        // Behind Didymos' limb region is avoided: 2.3 radii away, opposite the sun.
        let a = (case.azimuth + 160.0).to_radians();
        spheres.push(ImageSphere {
            x: case.x + 2.3 * case.r * a.cos(),
            y: case.y + 2.3 * case.r * a.sin(),
            r: 0.2 * case.r,
            albedo_dn: 200.0,
        });
    }
    let noise = Noise {
        background_dn: 3.0,
        sigma_dn: 2.0,
        seed,
    };
    let image = render_ortho(SIZE, SIZE, &spheres, sun, 4, &noise);
    let hot = random_pixels(SIZE, SIZE, 40, seed + 1);
    let cold = random_pixels(SIZE, SIZE, 40, seed + 2);
    let image = set_pixels(&set_pixels(&image, &hot, 255), &cold, 0);
    (image, sun, cold)
}

fn sphere_config(mode: ClambMode) -> ClambConfig {
    ClambConfig {
        mode,
        didymos: BodyConfig::sphere(765.0),
        ..ClambConfig::default()
    }
}

fn run(mode: ClambMode) -> Vec<(f64, f64, f64, ClambFlags, Option<ClambQuality>)> {
    let config = sphere_config(mode);
    let mut out = Vec::new();
    for (i, case) in CASES.iter().enumerate() {
        let (image, sun, cold) = scene(case, 100 + i as u64);
        let calibration = Calibration {
            bad_pixels: cold,
            ..Calibration::identity()
        };
        let mut clamb = Clamb::with_calibration(&config, SIZE, SIZE, calibration).unwrap();
        let report = clamb
            .process(&image, Some(sun), &CancelToken::new())
            .unwrap();
        let (ex, ey, er) = (
            report.centre_x - case.x,
            report.centre_y - case.y,
            report.radius_px - case.r,
        );
        println!(
            "{mode:?} r={:5.0} phase={:5.1} az={:5.1}: centre err ({ex:+.3}, {ey:+.3}) px, radius err {er:+.3} px, \
             peak {:.4}, flags {:#06x}, scan binning {}",
            case.r,
            case.phase,
            case.azimuth,
            report.peak_correlation,
            report.flags,
            report.scan_binning
        );
        assert!(report.valid(), "flags {:#06x}", report.flags);
        out.push((ex, ey, er, report.flags, report.quality));
    }
    out
}

#[test]
fn improved_chain_on_spheres_within_a_quarter_pixel() {
    let results = run(ClambMode::Improved);
    for ((ex, ey, er, flags_set, quality), case) in results.iter().zip(&CASES) {
        // TM 220,1 revision 1.1: the limb fit says how good it is; a fallback computes nothing.
        assert_eq!(
            quality.is_some(),
            !flags_set.contains(ClambFlags::LIMB_FALLBACK)
        );
        if let Some(q) = quality {
            // A clean sphere's lit limb: every searched direction gives an edge point, sharp
            // to a small fraction of a pixel, and the error lies well within the sigma.
            assert!(q.limb_coverage > 0.9, "{q:?} at phase {}", case.phase);
            assert!(q.limb_rms_px < 0.2, "{q:?}");
            assert!(ex.abs() < 3.0 * q.sigma_x_px && ey.abs() < 3.0 * q.sigma_y_px);
            assert!(
                q.sigma_range_m > 0.0 && q.sigma_range_m.is_finite(),
                "{q:?}"
            );
        }
        if case.phase >= 25.0 {
            assert!(!flags_set.contains(ClambFlags::LIMB_FALLBACK));
            assert!(
                ex.abs() < 0.25 && ey.abs() < 0.25,
                "centre ({ex}, {ey}) at phase {}",
                case.phase
            );
            assert!(er.abs() < 0.5, "radius {er} at phase {}", case.phase);
        } else {
            // Below about 20 deg the lit limb is too dim for the limb fit (incidence < 0.35): the
            // correlation result is reported and flagged.
            assert!(flags_set.contains(ClambFlags::LIMB_FALLBACK));
            assert!(
                ex.abs() < 1.0 && ey.abs() < 1.0,
                "centre ({ex}, {ey}) at low phase"
            );
            assert!(er.abs() < 1.0, "radius {er} at low phase");
        }
    }
}

#[test]
fn paper_chain_on_spheres() {
    let results = run(ClambMode::Paper);
    for ((ex, ey, er, _, quality), case) in results.iter().zip(&CASES) {
        // The paper chain computes no uncertainty (NaN in TM 220,1 revision 1.1).
        assert!(quality.is_none());
        // The paper's chain: quadratic radius fit over +-25 % in 9 steps; the centre follows the
        // radius error along the sun direction.
        assert!(
            er.abs() < 0.03 * case.r + 1.0,
            "radius {er} for r {}",
            case.r
        );
        assert!(
            ex.hypot(*ey) < 0.03 * case.r + 1.0,
            "centre ({ex}, {ey}) for r {}",
            case.r
        );
    }
}

#[test]
fn estimated_sun_direction_when_none_is_given() {
    let config = sphere_config(ClambMode::Improved);
    for (i, case) in CASES.iter().enumerate().filter(|(_, c)| c.phase >= 45.0) {
        let (image, sun, cold) = scene(case, 200 + i as u64);
        let calibration = Calibration {
            bad_pixels: cold,
            ..Calibration::identity()
        };
        let mut clamb = Clamb::with_calibration(&config, SIZE, SIZE, calibration).unwrap();
        let report = clamb.process(&image, None, &CancelToken::new()).unwrap();
        assert!(report.sun_estimated && report.flags.contains(ClambFlags::SUN_ESTIMATED));
        let angle = report.sun.dot(sun).clamp(-1.0, 1.0).acos().to_degrees();
        let (ex, ey) = (report.centre_x - case.x, report.centre_y - case.y);
        println!(
            "estimated sun r={} phase={}: {angle:.1} deg off, phase {:.1}, centre err ({ex:+.3}, {ey:+.3})",
            case.r, case.phase, report.phase_deg
        );
        assert!(angle < 15.0, "sun estimated {angle} deg off");
        assert!(ex.abs() < 0.5 && ey.abs() < 0.5, "centre ({ex}, {ey})");
    }
}

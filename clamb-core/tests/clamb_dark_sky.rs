//! Regression: the improved chain on noise-free Lambert spheres over a perfectly dark (0 DN) sky.
//!
//! Over an exactly dark background the normalised correlation's denominator (the image energy
//! under the template window) is zero or a round-off residue at most placements of the binned
//! scan image, and the f32 FFT's round-off in the numerator then made scores far above 1 near the
//! scan image's edges: the peak landed there (e.g. centre (720, 932) for a sphere at (431, 563)),
//! flagged only `body_at_border | limb_fallback`. Truth: the analytic sphere renderer of
//! `render/mod.rs`, which shares no code with the templates.

mod render;

use clamb_core::ClambFlags;
use clamb_core::config::BodyConfig;
use clamb_core::{CancelToken, Clamb, ClambConfig, GrayImage, Vec3};
use render::{ImageSphere, Noise, render_ortho, sun_from};

const SIZE: usize = 1020;

/// (x, y, radius, phase, azimuth): several positions (centred and off-centre), radii 80-300 px,
/// phases 30-90 deg, azimuths all round.
const CASES: [(f64, f64, f64, f64, f64); 7] = [
    (431.3, 562.8, 180.0, 60.0, 30.0),
    (510.0, 510.0, 180.0, 60.0, 30.0),
    (250.4, 780.6, 80.0, 30.0, 120.0),
    (700.2, 320.9, 120.0, 90.0, 250.0),
    (480.7, 530.3, 300.0, 45.0, 330.0),
    (820.5, 760.1, 150.0, 75.0, 200.0),
    (180.2, 190.8, 100.0, 90.0, 45.0),
];

fn dark_sky_sphere(x: f64, y: f64, r: f64, sun: Vec3) -> GrayImage {
    let noise = Noise {
        background_dn: 0.0,
        sigma_dn: 0.0,
        seed: 0,
    };
    let sphere = ImageSphere {
        x,
        y,
        r,
        albedo_dn: 220.0,
    };
    render_ortho(SIZE, SIZE, &[sphere], sun, 2, &noise)
}

/// Runs every case with `config`; `radius_scale` is the reported radius of a sphere of radius 1
/// under the configured body model.
fn check_all(config: &ClambConfig, radius_scale: f64, cases: &[(f64, f64, f64, f64, f64)]) {
    let mut clamb = Clamb::new(config, SIZE, SIZE).unwrap();
    let mut failures = Vec::new();
    for &(x, y, r, phase, azimuth) in cases {
        let sun = sun_from(phase, azimuth);
        let image = dark_sky_sphere(x, y, r, sun);
        let report = clamb
            .process(&image, Some(sun), &CancelToken::new())
            .unwrap();
        let (ex, ey) = (report.centre_x - x, report.centre_y - y);
        let er = report.radius_px - r * radius_scale;
        println!(
            "r={r:5.0} at ({x:6.1}, {y:6.1}) phase {phase:4.0} az {azimuth:4.0}: centre err \
             ({ex:+.3}, {ey:+.3}), radius err {er:+.3}, peak {:.4}, flags {:#06x}, scan binning {}",
            report.peak_correlation, report.flags, report.scan_binning
        );
        if !report.valid()
            || report.flags.contains(ClambFlags::LIMB_FALLBACK)
            || report.peak_correlation > 1.0 + 1e-3
            || ex.abs() >= 0.5
            || ey.abs() >= 0.5
            || er.abs() >= 1.0
        {
            failures.push((x, y, r, phase, azimuth));
        }
    }
    assert!(failures.is_empty(), "failed cases {failures:?}");
}

#[test]
fn default_config_ellipse_fit_on_dark_sky_spheres() {
    let config = ClambConfig::default();
    let body = config.body();
    assert!(!body.is_spherical());
    // A sphere read as Didymos: the limb ellipse's semi-major axis is the sphere's radius, and the
    // report gives the mean radius, semi-major * mean / equatorial diameter.
    // All but the small low-phase sphere, which the next test runs on its own.
    let cases: Vec<_> = CASES.iter().copied().filter(|c| c.2 != 80.0).collect();
    check_all(
        &config,
        body.mean_diameter_m / body.equatorial_diameter_m,
        &cases,
    );
}

/// The small low-phase sphere: its short lit arc once left a free 5-coefficient conic (1.4, -2.0)
/// px off; the axis-ratio-bounded ellipse, which keeps the circle unless the ellipse fits clearly
/// better, meets the same tolerance as the other cases.
#[test]
fn default_config_ellipse_fit_on_a_small_low_phase_sphere() {
    let config = ClambConfig::default();
    let body = config.body();
    let cases: Vec<_> = CASES.iter().copied().filter(|c| c.2 == 80.0).collect();
    check_all(
        &config,
        body.mean_diameter_m / body.equatorial_diameter_m,
        &cases,
    );
}

#[test]
fn spherical_body_circle_fit_on_dark_sky_spheres() {
    let config = ClambConfig {
        didymos: BodyConfig::sphere(765.0),
        ..ClambConfig::default()
    };
    check_all(&config, 1.0, &CASES);
}

#[test]
fn zero_phase_dark_sky_sphere_falls_back_to_the_correct_correlation_peak() {
    let (x, y, r) = (431.3, 562.8, 180.0);
    let sun = sun_from(0.0, 0.0);
    let image = dark_sky_sphere(x, y, r, sun);
    let mut clamb = Clamb::new(&ClambConfig::default(), SIZE, SIZE).unwrap();
    let report = clamb
        .process(&image, Some(sun), &CancelToken::new())
        .unwrap();
    let (ex, ey) = (report.centre_x - x, report.centre_y - y);
    println!(
        "phase 0: centre err ({ex:+.3}, {ey:+.3}), flags {:#06x}",
        report.flags
    );
    // The lit limb is too dim at zero phase for the limb fit: the correlation's peak is reported,
    // measured on the binned scan image.
    assert!(report.flags.contains(ClambFlags::LIMB_FALLBACK));
    assert!(report.binned() && report.binning == 1 && report.scan_binning > 1);
    assert!(report.valid(), "flags {:#06x}", report.flags);
    assert!(ex.abs() < 1.0 && ey.abs() < 1.0, "centre ({ex}, {ey})");
    assert!((report.radius_px - r).abs() < 0.02 * r + 1.0);
}

#[test]
fn binned_says_whether_the_result_was_measured_on_a_binned_image() {
    let (x, y, r) = (431.3, 562.8, 180.0);
    let sun = sun_from(60.0, 30.0);
    let image = dark_sky_sphere(x, y, r, sun);
    for (config, binned) in [
        // The scan image is binned, but the limb fit measures the full-resolution image.
        (ClambConfig::default(), false),
        (ClambConfig::flight(), true),
        (
            ClambConfig {
                mode: clamb_core::ClambMode::Paper,
                ..ClambConfig::default()
            },
            false,
        ),
    ] {
        let report = Clamb::new(&config, SIZE, SIZE)
            .unwrap()
            .process(&image, Some(sun), &CancelToken::new())
            .unwrap();
        println!(
            "{:?} binning {}: scan binning {}, flags {:#06x}",
            config.mode, config.binning, report.scan_binning, report.flags
        );
        assert!(!report.flags.contains(ClambFlags::LIMB_FALLBACK));
        assert_eq!(report.binning, config.binning);
        assert_eq!(
            report.scan_binning > 1,
            config.mode == clamb_core::ClambMode::Improved
        );
        assert_eq!(report.binned(), binned);
    }
}

#[test]
fn a_centre_far_outside_the_lit_region_is_not_valid() {
    // Light far from where the given sun direction says the body's lit side must be cannot move
    // the reported centre off the lit region silently: either the centre is on the lit region (a
    // pixel above the bright threshold) or the result is invalid. Measured (`cargo test -p
    // clamb-core --test clamb_dark_sky far_outside -- --nocapture`): all three results valid,
    // 58 to 127 px off the true centre, each on a lit pixel (134 to 220 DN).
    let (x, y, r) = (510.0, 510.0, 150.0);
    let image = dark_sky_sphere(x, y, r, sun_from(60.0, 30.0));
    let mut clamb = Clamb::new(&ClambConfig::default(), SIZE, SIZE).unwrap();
    for (phase, azimuth) in [(60.0, 210.0), (90.0, 120.0), (0.0, 0.0)] {
        let report = clamb
            .process(&image, Some(sun_from(phase, azimuth)), &CancelToken::new())
            .unwrap();
        let off = (report.centre_x - x).hypot(report.centre_y - y);
        // The lit region itself: the image's pixel under the reported centre, against the
        // default 20 DN bright-pixel threshold.
        let (px, py) = (report.centre_x.round(), report.centre_y.round());
        let inside = (0.0..SIZE as f64).contains(&px) && (0.0..SIZE as f64).contains(&py);
        let value = if inside {
            image.pixels()[py as usize * SIZE + px as usize]
        } else {
            0
        };
        println!(
            "wrong sun ({phase}, {azimuth}): centre {off:.1} px off, on a {value} DN pixel, \
             flags {:#06x}",
            report.flags
        );
        assert!(
            value > 20 || !report.valid(),
            "centre {off} px off on a {value} DN pixel, reported valid"
        );
    }
}

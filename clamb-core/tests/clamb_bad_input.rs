//! Bad input never panics: each gives a precise error or a report flagged invalid. Also other
//! image sizes and 16-bit images.

mod render;

use clamb_core::ClambFlags;
use clamb_core::config::BodyConfig;
use clamb_core::{
    BitDepth, Calibration, CancelToken, Clamb, ClambConfig, ClambError, ConfigError, GrayImage,
    Vec3,
};
use render::{ImageSphere, Noise, render_ortho, sun_from};

fn config() -> ClambConfig {
    ClambConfig {
        didymos: BodyConfig::sphere(765.0),
        ..ClambConfig::default()
    }
}

fn sphere(size: usize, x: f64, y: f64, r: f64) -> GrayImage {
    render_ortho(
        size,
        size,
        &[ImageSphere {
            x,
            y,
            r,
            albedo_dn: 200.0,
        }],
        sun_from(60.0, 30.0),
        2,
        &Noise {
            background_dn: 3.0,
            sigma_dn: 2.0,
            seed: 5,
        },
    )
}

#[test]
fn blank_and_saturated_images_are_errors() {
    let mut clamb = Clamb::new(&config(), 256, 256).unwrap();
    let sun = Some(sun_from(60.0, 0.0));
    let blank = GrayImage::from_u8(256, 256, &vec![4; 256 * 256]).unwrap();
    let err = clamb.process(&blank, sun, &CancelToken::new()).unwrap_err();
    assert!(matches!(err, ClambError::BlankImage { .. }), "{err}");
    let white = GrayImage::from_u8(256, 256, &vec![255; 256 * 256]).unwrap();
    let err = clamb.process(&white, sun, &CancelToken::new()).unwrap_err();
    assert!(matches!(err, ClambError::SaturatedImage { fraction } if fraction == 1.0));
}

#[test]
fn wrong_size_bad_sun_and_cancellation_are_errors() {
    let mut clamb = Clamb::new(&config(), 300, 300).unwrap();
    let image = sphere(300, 150.0, 140.0, 60.0);
    let other = sphere(320, 150.0, 140.0, 60.0);
    let err = clamb
        .process(&other, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap_err();
    assert_eq!(
        err,
        ClambError::ImageSizeMismatch {
            width: 300,
            height: 300,
            actual_width: 320,
            actual_height: 320
        }
    );
    for bad in [
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(f64::NAN, 0.0, 1.0),
        Vec3::new(f64::INFINITY, 1.0, 0.0),
    ] {
        let err = clamb
            .process(&image, Some(bad), &CancelToken::new())
            .unwrap_err();
        assert!(matches!(err, ClambError::InvalidSunVector { .. }), "{err}");
        let err = clamb
            .process_with_pole(
                &image,
                Some(sun_from(60.0, 30.0)),
                Some(bad),
                &CancelToken::new(),
            )
            .unwrap_err();
        assert!(matches!(err, ClambError::InvalidPoleVector { .. }), "{err}");
    }
    let cancel = CancelToken::new();
    cancel.cancel();
    assert_eq!(
        clamb.process(&image, Some(sun_from(60.0, 30.0)), &cancel),
        Err(ClambError::Cancelled)
    );
    // Not a unit vector: normalised, same answer as the unit vector.
    let unit = clamb
        .process(&image, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap();
    let scaled = clamb
        .process(
            &image,
            Some(sun_from(60.0, 30.0).scale(7.0)),
            &CancelToken::new(),
        )
        .unwrap();
    assert_eq!(unit.centre_x, scaled.centre_x);
    assert!(
        unit.valid()
            && (unit.centre_x - 150.0).abs() < 0.25
            && (unit.centre_y - 140.0).abs() < 0.25
    );
}

#[test]
fn a_body_cut_by_the_border_is_measured_from_its_limb_and_too_little_limb_is_invalid() {
    let mut clamb = Clamb::new(&config(), 400, 400).unwrap();
    let sun = Some(sun_from(60.0, 30.0));
    // Cut on the left, lit from the right (azimuth 30 deg): the lit limb is all in the image.
    let cut = sphere(400, 30.0, 200.0, 80.0);
    let r = clamb.process(&cut, sun, &CancelToken::new()).unwrap();
    assert!(
        r.valid() && r.flags.contains(ClambFlags::BODY_AT_BORDER),
        "{:#06x}",
        r.flags
    );
    assert!(
        (r.centre_x - 30.0).abs() < 0.5 && (r.centre_y - 200.0).abs() < 0.5,
        "{r:?}"
    );
    // Cut on the right, where its lit limb is. With 40 % of the lit limb's directions left
    // (those from 42 to 99 deg of the 138 deg at incidence 0.35 or more), the fit still places
    // the centre; with 20 % (from 68 deg) it cannot, and says so.
    let cut = sphere(400, 340.0, 200.0, 80.0);
    let r = clamb.process(&cut, sun, &CancelToken::new()).unwrap();
    assert!(
        r.valid() && r.flags.contains(ClambFlags::BODY_AT_BORDER),
        "{:#06x}",
        r.flags
    );
    assert!(
        (r.centre_x - 340.0).abs() < 0.5 && (r.centre_y - 200.0).abs() < 0.5,
        "{r:?}"
    );
    let cut = sphere(400, 370.0, 200.0, 80.0);
    let r = clamb.process(&cut, sun, &CancelToken::new()).unwrap();
    assert!(
        !r.valid()
            && r.flags.contains(ClambFlags::BODY_AT_BORDER)
            && (r.flags.contains(ClambFlags::LIMB_INCONSISTENT)
                || r.flags.contains(ClambFlags::LIMB_FALLBACK)),
        "{:#06x}",
        r.flags
    );
}

#[test]
fn few_lit_pixels_are_flagged_invalid() {
    let mut clamb = Clamb::new(&config(), 400, 400).unwrap();
    let sun = Some(sun_from(60.0, 30.0));
    let tiny = sphere(400, 200.0, 200.0, 2.5);
    match clamb.process(&tiny, sun, &CancelToken::new()) {
        Ok(r) => assert!(!r.valid() && r.flags.contains(ClambFlags::FEW_LIT_PIXELS)),
        Err(e) => assert!(matches!(
            e,
            ClambError::BodyNotFound | ClambError::BlankImage { .. }
        )),
    }
    // Random noise: whatever comes out is finite, flagged or an error.
    let noise: Vec<u8> = (0..400 * 400u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8)
        .collect();
    let noise = GrayImage::from_u8(400, 400, &noise).unwrap();
    if let Ok(r) = clamb.process(&noise, sun, &CancelToken::new()) {
        assert!(r.centre_x.is_finite() && r.centre_y.is_finite());
        assert!(!r.valid());
    }
}

#[test]
fn other_sizes_and_sixteen_bit_images_work() {
    // 1024 x 1024, 8-bit.
    let image = sphere(1024, 600.4, 420.6, 230.0);
    let mut clamb = Clamb::new(&config(), 1024, 1024).unwrap();
    let r = clamb
        .process(&image, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap();
    assert!(r.valid() && (r.centre_x - 600.4).abs() < 0.25 && (r.centre_y - 420.6).abs() < 0.25);
    // The same scene as 16-bit (x 257): the threshold scales with the bit depth.
    let small = sphere(300, 140.3, 160.7, 70.0);
    let wide: Vec<u16> = small.pixels().iter().map(|&p| p * 257).collect();
    let wide = GrayImage::new(300, 300, BitDepth::Sixteen, wide).unwrap();
    let mut clamb = Clamb::new(&config(), 300, 300).unwrap();
    let a = clamb
        .process(&small, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap();
    let b = clamb
        .process(&wide, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap();
    assert!((a.centre_x - b.centre_x).abs() < 0.01 && (a.radius_px - b.radius_px).abs() < 0.01);
    assert!((b.centre_x - 140.3).abs() < 0.25 && (b.centre_y - 160.7).abs() < 0.25);
    // Rectangular frames.
    let rect = render_ortho(
        640,
        480,
        &[ImageSphere {
            x: 300.2,
            y: 250.9,
            r: 120.0,
            albedo_dn: 180.0,
        }],
        sun_from(70.0, 200.0),
        2,
        &Noise {
            background_dn: 2.0,
            sigma_dn: 1.5,
            seed: 9,
        },
    );
    let mut clamb = Clamb::new(&config(), 640, 480).unwrap();
    let r = clamb
        .process(&rect, Some(sun_from(70.0, 200.0)), &CancelToken::new())
        .unwrap();
    assert!(r.valid() && (r.centre_x - 300.2).abs() < 0.25 && (r.centre_y - 250.9).abs() < 0.25);
}

#[test]
fn planning_errors_are_precise() {
    assert!(matches!(
        Clamb::new(&config(), 10, 10),
        Err(ConfigError::ImageTooSmall { binning: 1, .. })
    ));
    assert!(matches!(
        Clamb::new(&ClambConfig::flight(), 30, 30),
        Err(ConfigError::ImageTooSmall { binning: 2, .. })
    ));
    assert!(matches!(
        Clamb::new(&config(), 9000, 10),
        Err(ConfigError::ImageTooLarge { .. })
    ));
    let cal = Calibration {
        gain: Some(vec![1.0; 10]),
        ..Calibration::identity()
    };
    assert!(matches!(
        Clamb::with_calibration(&config(), 64, 64, cal),
        Err(ConfigError::CalibrationSize {
            what: "gain",
            expected: 4096,
            actual: 10
        })
    ));
    let mut bias = vec![0.0; 64 * 64];
    bias[130] = f32::NAN;
    let cal = Calibration {
        bias: Some(bias),
        ..Calibration::identity()
    };
    assert!(matches!(
        Clamb::with_calibration(&config(), 64, 64, cal),
        Err(ConfigError::CalibrationNotFinite {
            what: "bias",
            index: 130
        })
    ));
    let cal = Calibration {
        bad_pixels: vec![(64, 3)],
        ..Calibration::identity()
    };
    assert!(matches!(
        Clamb::with_calibration(&config(), 64, 64, cal),
        Err(ConfigError::BadPixelOutside { x: 64, y: 3, .. })
    ));
    let bad = ClambConfig {
        binning: 0,
        ..config()
    };
    assert!(matches!(
        Clamb::new(&bad, 64, 64),
        Err(ConfigError::OutOfRange {
            field: "binning",
            ..
        })
    ));
}

#[test]
fn bias_and_gain_are_applied() {
    // The raw frame is the scene halved plus a bias ramp; the calibration undoes it.
    let scene = sphere(300, 150.5, 140.5, 70.0);
    let (w, h) = (300, 300);
    let bias: Vec<f32> = (0..w * h).map(|i| 10.0 + (i % w) as f32 * 0.05).collect();
    let raw: Vec<u16> = scene
        .pixels()
        .iter()
        .zip(&bias)
        .map(|(&p, &b)| ((p as f32 * 0.5) + b).round() as u16)
        .collect();
    let raw = GrayImage::new(w, h, BitDepth::Eight, raw).unwrap();
    let cal = Calibration {
        bias: Some(bias),
        gain: Some(vec![2.0; w * h]),
        bad_pixels: vec![],
    };
    let mut clamb = Clamb::with_calibration(&config(), w, h, cal).unwrap();
    let r = clamb
        .process(&raw, Some(sun_from(60.0, 30.0)), &CancelToken::new())
        .unwrap();
    assert!(
        r.valid() && (r.centre_x - 150.5).abs() < 0.3 && (r.centre_y - 140.5).abs() < 0.3,
        "{r:?}"
    );
}

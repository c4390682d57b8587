//! The IP-SW entry point against the algorithms called directly and against rendered truth: each
//! request gives the report its algorithm gives alone, the plans are kept (a counting allocator
//! sees no allocation on a repeated request) until the image size or the settings change, and
//! bad requests are typed errors that leave the next request unchanged.

mod render;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::time::Duration;

use clamb_core::cob::{CobConfig, CobError, CobFlags, CobProcessor};
use clamb_core::geometry::focal_length_px;
use clamb_core::klt::{KltError, KltTracker};
use clamb_core::{
    Algorithm, CancelToken, Clamb, ClambError, ClambFlags, ClambMode, ConfigError, GrayImage, Ipsw,
    IpswError, IpswReport, IpswRequest, IpswSettings, Target, Vec3,
};
use render::{ImageSphere, Noise, render_ortho, sun_from};

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

struct Counting;

// SAFETY: forwards to the system allocator; the counter is a const-initialised thread local
// without destructor, so touching it never allocates or re-enters.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.with(|c| c.get());
    let out = f();
    (out, ALLOCATIONS.with(|c| c.get()) - before)
}

const SIZE: usize = 400;
/// Didymos-like sphere and a moon, image space.
const BODY: ImageSphere = ImageSphere {
    x: 180.4,
    y: 205.7,
    r: 90.0,
    albedo_dn: 200.0,
};
const MOON: ImageSphere = ImageSphere {
    x: 320.2,
    y: 300.9,
    r: 20.0,
    albedo_dn: 200.0,
};

fn scene(spheres: &[ImageSphere], sun: Vec3, seed: u64) -> GrayImage {
    render_ortho(
        SIZE,
        SIZE,
        spheres,
        sun,
        2,
        &Noise {
            background_dn: 3.0,
            sigma_dn: 2.0,
            seed,
        },
    )
}

/// Smooth pseudo-random texture (a few plane waves), shifted by (dx, dy) px.
fn texture(size: usize, dx: f64, dy: f64) -> GrayImage {
    let waves = [
        (0.21, 0.13, 0.3),
        (-0.17, 0.29, 1.1),
        (0.37, -0.08, 2.0),
        (0.05, 0.41, 0.7),
    ];
    let pixels = (0..size * size)
        .map(|i| {
            let (x, y) = ((i % size) as f64 - dx, (i / size) as f64 - dy);
            let v: f64 = waves
                .iter()
                .map(|&(kx, ky, p)| 25.0 * (kx * x + ky * y + p).cos())
                .sum();
            (128.0 + v).round().clamp(0.0, 255.0) as u16
        })
        .collect();
    GrayImage::new(size, size, clamb_core::BitDepth::Eight, pixels).unwrap()
}

/// Every algorithm, and whether it runs on the texture pair (KLT) or the scene.
const ALGORITHMS: [(Algorithm, bool); 3] = [
    (Algorithm::Clamb, false),
    (Algorithm::CentreOfBrightness, false),
    (Algorithm::Klt, true),
];

/// The report with its wall time zeroed, for comparisons with another run.
fn untimed(report: IpswReport<'_>) -> IpswReport<'_> {
    match report {
        IpswReport::Clamb(mut r) => {
            r.elapsed = Duration::ZERO;
            IpswReport::Clamb(r)
        }
        IpswReport::Cob(mut r) => {
            r.elapsed = Duration::ZERO;
            IpswReport::Cob(r)
        }
        IpswReport::Klt(mut r) => {
            r.elapsed = Duration::ZERO;
            IpswReport::Klt(r)
        }
    }
}

#[test]
fn each_request_gives_what_its_algorithm_gives_alone() {
    let cancel = CancelToken::new();
    let sun = sun_from(70.0, 30.0);
    let image = scene(&[BODY, MOON], sun, 1);
    let mut ipsw = Ipsw::new();
    let mut settings = IpswSettings::default();
    settings.clamb.camera.fov_deg = 5.47;

    // CLAMB, both chains, with and without the sun and the pole.
    for mode in [ClambMode::Improved, ClambMode::Paper] {
        settings.clamb.mode = mode;
        let mut alone = Clamb::new(&settings.clamb, SIZE, SIZE).unwrap();
        for (given_sun, pole) in [
            (Some(sun), None),
            (None, None),
            (Some(sun), Some(Vec3::new(0.0, -0.34, -0.94))),
        ] {
            let mut request =
                IpswRequest::new(Algorithm::Clamb, Target::Didymos, &image, &settings);
            request.sun = given_sun;
            request.pole = pole;
            let report = ipsw.process(&request, &cancel).unwrap();
            let mut expected = alone
                .process_with_pole(&image, given_sun, pole, &cancel)
                .unwrap();
            expected.elapsed = Duration::ZERO;
            assert_eq!(untimed(report), IpswReport::Clamb(expected));
            // And the truth, the rendered sphere's centre, where the inputs fit the scene: told
            // the sun (estimated with the moon in view, it is off) and no pole (Didymos' pole
            // implies an oblate silhouette, not this sphere's).
            if given_sun.is_none() || pole.is_some() {
                continue;
            }
            let (ex, ey) = (expected.centre_x - BODY.x, expected.centre_y - BODY.y);
            let tolerance = if mode == ClambMode::Improved {
                1.0
            } else {
                6.0
            };
            println!(
                "{mode:?} sun {} pole {}: centre error ({ex:+.3}, {ey:+.3})",
                given_sun.is_some(),
                pole.is_some()
            );
            assert!(
                ex.hypot(ey) < tolerance,
                "{mode:?}: centre error ({ex}, {ey})"
            );
        }
    }

    // The centre of brightness, with the camera's focal length, on either body.
    let cob_config = CobConfig {
        focal_length_px: focal_length_px(5.47, SIZE),
        ..CobConfig::default()
    };
    let mut alone = CobProcessor::new(SIZE, SIZE, cob_config).unwrap();
    for (target, predicted, truth) in [
        (Target::Didymos, None, BODY),
        (Target::Dimorphos, Some((318.0, 302.0)), MOON),
    ] {
        let mut request =
            IpswRequest::new(Algorithm::CentreOfBrightness, target, &image, &settings);
        request.sun = Some(sun);
        request.predicted = predicted;
        let report = ipsw.process(&request, &cancel).unwrap();
        let mut expected = alone
            .process(&image, Some(sun), target, predicted, &cancel)
            .unwrap();
        expected.elapsed = Duration::ZERO;
        assert_eq!(untimed(report), IpswReport::Cob(expected));
        assert!(expected.flags.contains(CobFlags::PHASE_CORRECTED));
        let error = f64::from(expected.centre_x - truth.x as f32)
            .hypot(f64::from(expected.centre_y - truth.y as f32));
        println!("cob {target:?}: centre {error:.3} px off");
        // Measured: 0.54 px (Didymos), 0.43 px (Dimorphos).
        assert!(error < 1.0, "{target:?}: centre {error} px off");
    }

    // KLT: a texture moved by (1.7, -0.6) px.
    let reference = texture(SIZE, 0.0, 0.0);
    let current = texture(SIZE, 1.7, -0.6);
    let mut request = IpswRequest::new(Algorithm::Klt, Target::Didymos, &current, &settings);
    request.reference = Some(&reference);
    let report = untimed(ipsw.process(&request, &cancel).unwrap());
    let mut alone = KltTracker::new(SIZE, SIZE, settings.klt.clone()).unwrap();
    let mut expected = alone.process(&reference, &current, &cancel).unwrap();
    expected.elapsed = Duration::ZERO;
    assert_eq!(report, IpswReport::Klt(expected));
    assert!(report.valid());
    let n = expected.features.len() as f32;
    let (mut mean_x, mut mean_y, mut worst) = (0.0, 0.0, 0.0f32);
    for f in expected.features {
        let (ex, ey) = (f.x - f.x_ref - 1.7, f.y - f.y_ref + 0.6);
        mean_x += ex / n;
        mean_y += ey / n;
        worst = worst.max(ex.hypot(ey));
    }
    println!("klt: {n} features, mean error ({mean_x:+.4}, {mean_y:+.4}), worst {worst:.4} px");
    // Measured: 168 features, mean error (+0.004, -0.001) px, worst 0.16 px (one near the border).
    assert!(n > 50.0 && mean_x.abs() < 0.02 && mean_y.abs() < 0.02 && worst < 0.3);
}

#[test]
fn the_report_names_its_algorithm_and_flags() {
    let cancel = CancelToken::new();
    let image = scene(&[BODY], sun_from(70.0, 30.0), 2);
    let settings = IpswSettings::default();
    let mut ipsw = Ipsw::new();
    let report = ipsw
        .process(
            &IpswRequest::new(Algorithm::Clamb, Target::Didymos, &image, &settings),
            &cancel,
        )
        .unwrap();
    let IpswReport::Clamb(clamb) = report else {
        panic!("{report:?}")
    };
    assert_eq!(report.algorithm(), Algorithm::Clamb);
    assert!(report.valid() && clamb.valid());
    // No sun given: the illumination was estimated, and only that is flagged.
    assert_eq!(report.flag_bits(), ClambFlags::SUN_ESTIMATED.bits());
    assert_eq!(report.flag_names().collect::<Vec<_>>(), ["SUN_ESTIMATED"]);
    assert_eq!(report.elapsed(), clamb.elapsed);

    let report = ipsw
        .process(
            &IpswRequest::new(
                Algorithm::CentreOfBrightness,
                Target::Dimorphos,
                &image,
                &settings,
            ),
            &cancel,
        )
        .unwrap();
    // One body in view and no prediction: Dimorphos cannot be told from Didymos.
    assert_eq!(report.algorithm(), Algorithm::CentreOfBrightness);
    assert!(!report.valid());
    assert!(report.flag_names().any(|name| name == "ONE_BODY_ONLY"));
    assert_eq!(
        report.flag_names().count(),
        report.flag_bits().count_ones() as usize
    );
}

#[test]
fn the_request_target_sets_clambs_body() {
    // Paper chain: the range is the focal length times the body's mean radius over the coarse
    // radius, which does not depend on the body, so the two ranges are in the diameters' ratio.
    let cancel = CancelToken::new();
    let sun = sun_from(70.0, 30.0);
    let image = scene(&[BODY], sun, 3);
    let mut settings = IpswSettings::default();
    settings.clamb.mode = ClambMode::Paper;
    // The settings' own target is replaced by the request's.
    settings.clamb.target = Target::Dimorphos;
    let mut ipsw = Ipsw::new();
    let mut range = |target| {
        let mut request = IpswRequest::new(Algorithm::Clamb, target, &image, &settings);
        request.sun = Some(sun);
        match ipsw.process(&request, &cancel).unwrap() {
            IpswReport::Clamb(r) => r.range_m,
            other => panic!("{other:?}"),
        }
    };
    let (didymos, dimorphos) = (range(Target::Didymos), range(Target::Dimorphos));
    let ratio = settings.clamb.dimorphos.mean_diameter_m / settings.clamb.didymos.mean_diameter_m;
    assert!(
        (dimorphos / didymos - ratio).abs() < 1e-12 * ratio,
        "{didymos} {dimorphos}"
    );
}

#[test]
fn plans_are_kept_until_the_image_size_or_the_settings_change() {
    let cancel = CancelToken::new();
    let sun = sun_from(70.0, 30.0);
    let image = scene(&[BODY, MOON], sun, 4);
    let reference = texture(SIZE, 0.0, 0.0);
    let current = texture(SIZE, 0.8, 1.3);
    let mut settings = IpswSettings::default();
    let mut ipsw = Ipsw::new();
    let run = |ipsw: &mut Ipsw, settings: &IpswSettings, algorithm, texture_pair: bool| {
        let image = if texture_pair { &current } else { &image };
        let mut request = IpswRequest::new(algorithm, Target::Didymos, image, settings);
        request.sun = Some(sun);
        request.reference = Some(&reference);
        let (report, n) = allocations_during(|| ipsw.process(&request, &cancel).map(untimed));
        (format!("{:?}", report.unwrap()), n)
    };
    for (algorithm, pair) in ALGORITHMS {
        let (first, planned) = run(&mut ipsw, &settings, algorithm, pair);
        assert!(planned > 0, "{algorithm}: the first request plans");
        let (again, n) = run(&mut ipsw, &settings, algorithm, pair);
        assert_eq!(n, 0, "{algorithm}: a repeated request allocated {n} times");
        assert_eq!(again, first);
    }
    // Other settings: a new plan, which gives what a fresh IP-SW gives.
    settings.clamb.radius_count = 7;
    settings.cob.cell_size = 2;
    settings.klt.max_features = 100;
    for (algorithm, pair) in ALGORITHMS {
        let (replanned, n) = run(&mut ipsw, &settings, algorithm, pair);
        assert!(n > 0, "{algorithm}: new settings re-plan");
        let (fresh, _) = run(&mut Ipsw::new(), &settings, algorithm, pair);
        assert_eq!(replanned, fresh);
    }
    // Another image size: a new plan too.
    let small = scene(&[BODY], sun, 5).pixels()[..300 * 300].to_vec();
    let small = GrayImage::new(300, 300, clamb_core::BitDepth::Eight, small).unwrap();
    let mut request = IpswRequest::new(Algorithm::Clamb, Target::Didymos, &small, &settings);
    request.sun = Some(sun);
    let (report, n) = allocations_during(|| ipsw.process(&request, &cancel).map(untimed));
    assert!(n > 0);
    let expected = Clamb::new(&settings.clamb, 300, 300)
        .unwrap()
        .process(&small, Some(sun), &cancel)
        .map(|mut r| {
            r.elapsed = Duration::ZERO;
            IpswReport::Clamb(r)
        });
    assert_eq!(report.unwrap(), expected.unwrap());
}

#[test]
fn bad_requests_are_typed_errors_and_change_nothing() {
    let cancel = CancelToken::new();
    let sun = sun_from(70.0, 30.0);
    let image = scene(&[BODY, MOON], sun, 6);
    let settings = IpswSettings::default();
    let mut ipsw = Ipsw::new();
    let good = |ipsw: &mut Ipsw| {
        let mut request = IpswRequest::new(Algorithm::Clamb, Target::Didymos, &image, &settings);
        request.sun = Some(sun);
        format!(
            "{:?}",
            ipsw.process(&request, &cancel).map(untimed).unwrap()
        )
    };
    let before = good(&mut ipsw);

    let cancelled = CancelToken::new();
    cancelled.cancel();
    let request = IpswRequest::new(Algorithm::Clamb, Target::Didymos, &image, &settings);
    assert_eq!(
        ipsw.process(&request, &cancelled).unwrap_err(),
        IpswError::Cancelled
    );

    let mut request = IpswRequest::new(Algorithm::Clamb, Target::Didymos, &image, &settings);
    request.sun = Some(Vec3::new(0.0, 0.0, 0.0));
    assert!(matches!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::Clamb(ClambError::InvalidSunVector { .. })
    ));
    assert_eq!(good(&mut ipsw), before);

    let tiny = GrayImage::from_u8(12, 12, &[0; 144]).unwrap();
    let request = IpswRequest::new(Algorithm::Clamb, Target::Didymos, &tiny, &settings);
    assert!(matches!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::ClambPlan(ConfigError::ImageTooSmall { .. })
    ));
    assert_eq!(good(&mut ipsw), before);

    let mut request = IpswRequest::new(
        Algorithm::CentreOfBrightness,
        Target::Didymos,
        &image,
        &settings,
    );
    request.predicted = Some((f64::NAN, 3.0));
    assert!(matches!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::Cob(CobError::InvalidPrediction(..))
    ));

    let mut request = IpswRequest::new(Algorithm::Klt, Target::Didymos, &image, &settings);
    assert_eq!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::NoReference
    );
    let other_size = GrayImage::from_u8(300, 400, &vec![100; 300 * 400]).unwrap();
    request.reference = Some(&other_size);
    assert!(matches!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::Klt(KltError::SizeMismatch { .. })
    ));
    let speck = GrayImage::from_u8(4, 4, &[100; 16]).unwrap();
    request.image = &speck;
    request.reference = Some(&speck);
    assert!(matches!(
        ipsw.process(&request, &cancel).unwrap_err(),
        IpswError::Klt(KltError::ImageTooSmall { .. })
    ));
    assert_eq!(good(&mut ipsw), before);

    // An algorithm's own cancellation is the entry point's.
    assert_eq!(IpswError::from(ClambError::Cancelled), IpswError::Cancelled);
    assert_eq!(IpswError::from(CobError::Cancelled), IpswError::Cancelled);
    assert_eq!(IpswError::from(KltError::Cancelled), IpswError::Cancelled);
}

#[test]
fn klt_tracks_through_the_calibrations_defective_pixels() {
    let cancel = CancelToken::new();
    let shift = (0.8, 1.3);
    // Hot and cold pixels fixed to the detector, in both images.
    let defects = [
        (60, 70),
        (200, 150),
        (310, 95),
        (123, 321),
        (250, 260),
        (90, 200),
    ];
    let with_defects = |image: GrayImage| {
        let mut pixels = image.pixels().to_vec();
        for (k, &(x, y)) in defects.iter().enumerate() {
            pixels[y * SIZE + x] = if k % 2 == 0 { 255 } else { 0 };
        }
        GrayImage::new(SIZE, SIZE, clamb_core::BitDepth::Eight, pixels).unwrap()
    };
    let reference = with_defects(texture(SIZE, 0.0, 0.0));
    let current = with_defects(texture(SIZE, shift.0, shift.1));
    let settings = IpswSettings::default();
    let request = IpswRequest {
        reference: Some(&reference),
        ..IpswRequest::new(Algorithm::Klt, Target::Didymos, &current, &settings)
    };
    // How many features sit on a defect, and how many tracks whose window holds one miss the
    // true shift by 0.1 px (the image borders, where the texture moves in, are left out).
    let near = |x: f32, y: f32, reach: f32| {
        defects
            .iter()
            .any(|&(dx, dy)| (x - dx as f32).abs() <= reach && (y - dy as f32).abs() <= reach)
    };
    let score = |report: IpswReport<'_>| {
        let IpswReport::Klt(r) = report else {
            panic!("{report:?}")
        };
        let on_defect = r
            .selected
            .iter()
            .filter(|f| near(f.x_ref, f.y_ref, 2.0))
            .count();
        let wrong = r
            .features
            .iter()
            .filter(|f| near(f.x_ref, f.y_ref, 12.0))
            .filter(|f| {
                let (dx, dy) = (f.x - f.x_ref, f.y - f.y_ref);
                (f64::from(dx) - shift.0).hypot(f64::from(dy) - shift.1) > 0.1
            })
            .count();
        (on_defect, wrong, r.features.len())
    };
    let (on_defect, _, _) = score(Ipsw::new().process(&request, &cancel).unwrap());
    assert!(on_defect > 0, "the defects are corners the tracker selects");
    let calibration = clamb_core::Calibration {
        bad_pixels: defects.to_vec(),
        ..clamb_core::Calibration::identity()
    };
    let mut ipsw = Ipsw::with_calibration(calibration);
    let (on_defect, wrong, tracked) = score(ipsw.process(&request, &cancel).unwrap());
    assert_eq!((on_defect, wrong), (0, 0), "{tracked} tracked");
    assert!(tracked >= 100, "{tracked}");
    // The corrected copies reuse their buffers.
    let (_, n) = allocations_during(|| ipsw.process(&request, &cancel).map(untimed).is_ok());
    assert_eq!(n, 0);
}

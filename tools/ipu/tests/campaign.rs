//! Campaign metrics on a hand-made set of results (figures computed by hand), the CSV round trip,
//! and sharded runs that merge back into the single run.

use ipu_scene::camera::Camera;
use ipu_scene::scenario::{FlybyConfig, Trajectory};
use ipu_scene::situation::Situation;
use ipu_scene::{SceneConfig, SceneGenerator};
use ipu_tools::campaign::records::{from_csv, merge, to_csv};
use ipu_tools::campaign::{
    CentreReference, Estimate, FnEstimator, FrameInput, FrameRecord, FrameSource, Metrics, Shard,
    run, write_outputs,
};

fn record(index: usize, d: [f64; 2], dr: f64, drange: f64, validity: u16, az: f64) -> FrameRecord {
    FrameRecord {
        index,
        true_centre_px: [500.0, 400.0],
        true_radius_px: 200.0,
        true_range_m: 10_000.0,
        phase_deg: 80.0,
        sun_image_azimuth_deg: az,
        // 2 m per pixel at the target.
        focal_px: 5_000.0,
        dimorphos_in_view: index.is_multiple_of(2),
        // Frames 0, 1 and 4 apart, 2 and 3 with Dimorphos in front; the odd ones with 40 % of
        // the lit limb clear, the even ones with all of it.
        situation: Some(if (2..=3).contains(&index) {
            Situation::OtherInFront
        } else {
            Situation::Apart
        }),
        lit_limb_clear: Some(if index % 2 == 1 { 0.4 } else { 1.0 }),
        estimate: Some(Estimate {
            centre_px: [500.0 + d[0], 400.0 + d[1]],
            radius_px: Some(200.0 + dr),
            coarse_radius_px: Some(190.0),
            range_m: Some(10_000.0 + drange),
            validity,
            uncertainty: None,
        }),
        error: String::new(),
        elapsed_s: 0.1 * (index + 1) as f64,
    }
}

fn hand_made(az: f64) -> Vec<FrameRecord> {
    let mut r = vec![
        record(0, [1.0, 0.0], 5.0, 100.0, 0b1, az),
        record(1, [-3.0, 2.0], 5.0, -200.0, 0, az),
        record(2, [2.0, -2.0], -5.0, 300.0, 0b1001, az),
        record(3, [4.0, 0.0], 15.0, 0.0, 0, az),
    ];
    let mut failed = record(4, [0.0; 2], 0.0, 0.0, 0, az);
    failed.estimate = None;
    failed.error = "no body, in \"view\"".into();
    r.push(failed);
    r
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn metrics_match_hand_computation() {
    let m = Metrics::compute("hand", &hand_made(0.0));
    assert_eq!((m.frames, m.succeeded, m.failed), (5, 4, 1));
    // |dx| = 1, 3, 2, 4: mean 2.5, sample std sqrt(5/3).
    assert!(close(m.centre_x.px.mean_abs, 2.5));
    assert!(close(m.centre_x.px.std_abs, (5.0f64 / 3.0).sqrt()));
    assert!(close(m.centre_x.px.mean, 1.0));
    assert!(close(m.centre_x.px.max_abs, 4.0));
    // In metres: times the 2 m/px ground sample.
    assert!(close(m.centre_x.m.mean_abs, 5.0));
    assert!(close(m.centre_x.m.std_abs, 2.0 * (5.0f64 / 3.0).sqrt()));
    // |dy| = 0, 2, 2, 0: mean 1, std sqrt(4/3).
    assert!(close(m.centre_y.px.mean_abs, 1.0));
    assert!(close(m.centre_y.px.std_abs, (4.0f64 / 3.0).sqrt()));
    // Sun along +x: along = dx, across = dy.
    assert!(close(m.centre_along_sun.px.mean_abs, 2.5));
    assert!(close(m.centre_across_sun.px.mean_abs, 1.0));
    // Range: |e| = 100, 200, 300, 0: mean 150 m, std sqrt(50000/3), relative 1.5 %.
    assert!(close(m.range.m.mean_abs, 150.0));
    assert!(close(m.range.m.std_abs, (50_000.0f64 / 3.0).sqrt()));
    assert!(close(m.range.relative_mean_percent, 1.5));
    // Radius: 5, 5, -5, 15: mean |e| 7.5, std of |e| sqrt(75/3) = 5, bias 5.
    assert!(close(m.radius_px.mean_abs, 7.5));
    assert!(close(m.radius_px.std_abs, 5.0));
    assert!(close(m.radius_px.mean, 5.0));
    assert!(close(m.coarse_radius_px.mean, -10.0));
    // Validity: 0b1 is CENTRE_VALID, 0b1000 DISTORTION_CORRECTED (ICD names).
    assert_eq!(m.validity_counts.get("CENTRE_VALID"), Some(&2));
    assert_eq!(m.validity_counts.get("DISTORTION_CORRECTED"), Some(&1));
    assert_eq!(m.validity_counts.len(), 2);
    // Frames 0 and 2 are valid (1 and 2.83 px off), 1 and 3 are not though within 5 px (3.61,
    // 4 px); the failed frame counts as unavailable: 2 of 5.
    let v = &m.validity;
    assert_eq!((v.valid, v.valid_but_wrong, v.invalid_but_right), (2, 0, 2));
    assert!(close(v.availability, 0.4));
    assert!(close(v.valid_centre_px.mean_abs, (1.0 + 8f64.sqrt()) / 2.0));
    // Dimorphos is in view on the even frames (0, 2), not on 1 and 3.
    let d = &m.centre_by_dimorphos;
    assert_eq!((d.in_view.count, d.not_in_view.count), (2, 2));
    assert!(close(d.not_in_view.mean_abs, (13f64.sqrt() + 4.0) / 2.0));
    // Time over all five frames: 0.1 .. 0.5 s.
    assert!(close(m.time.mean_s, 0.3) && close(m.time.max_s, 0.5));
    let tables = m.tables();
    assert!(
        tables.contains("| this run | 150.0 | 129.1 | 1.50 |"),
        "{tables}"
    );
    assert!(
        tables.contains("| x | 2.50 / 5.00 | 1.29 / 2.58 |"),
        "{tables}"
    );
}

#[test]
fn situations_are_scored_apart_by_hand() {
    let m = Metrics::compute("hand", &hand_made(0.0));
    let t = &m.situations;
    let apart = &t.by_situation["apart"];
    // Frames 0, 1 and the failed 4; only 0 is valid. Clear: 0 and 4.
    assert_eq!((apart.frames, apart.valid, apart.clear_frames), (3, 1, 2));
    assert!(close(apart.availability, 1.0 / 3.0) && close(apart.clear_availability, 0.5));
    assert!(close(apart.valid_centre_px.mean_abs, 1.0));
    assert!(close(apart.valid_radius_px.mean_abs, 5.0));
    assert!(close(apart.valid_range_relative_mean_percent, 1.0));
    let front = &t.by_situation["other-in-front"];
    // Frames 2 (valid, clear) and 3.
    assert_eq!((front.frames, front.valid, front.clear_frames), (2, 1, 1));
    assert!(close(front.availability, 0.5) && close(front.clear_availability, 1.0));
    assert!(close(front.valid_centre_px.mean_abs, 8f64.sqrt()));
    assert!(close(front.valid_range_relative_mean_percent, 3.0));
    assert_eq!(t.by_situation.len(), 2);
    assert_eq!((t.all.frames, t.all.valid, t.all.clear_frames), (5, 2, 3));
    assert!(close(t.all.clear_availability, 2.0 / 3.0));
    let tables = m.tables();
    assert!(
        tables.contains("| other-in-front | 2 | 50.0 | 1 | 100.0 | 0 | 2.83 / 2.83 |"),
        "{tables}"
    );
    assert!(
        tables.contains("| all | 5 | 40.0 | 3 | 66.7 | 0 |"),
        "{tables}"
    );
}

#[test]
fn a_valid_result_far_off_is_counted_as_a_wrong_claim() {
    let records = vec![
        // Valid and 6 px off: wrong. Valid and 5 px off: right (the bound is inclusive).
        record(0, [6.0, 0.0], 0.0, 0.0, 0b1, 0.0),
        record(1, [3.0, 4.0], 0.0, 0.0, 0b1, 0.0),
        // Not valid within 5 px: availability lost; not valid 8 px off: an honest flag.
        record(2, [0.0, 3.0], 0.0, 0.0, 0, 0.0),
        record(3, [0.0, 8.0], 0.0, 0.0, 0, 0.0),
    ];
    let m = Metrics::compute("claims", &records);
    let v = &m.validity;
    assert_eq!((v.valid, v.valid_but_wrong, v.invalid_but_right), (2, 1, 1));
    assert!(close(v.availability, 0.5));
    assert!(close(v.valid_centre_px.max_abs, 6.0));
    let tables = m.tables();
    assert!(
        tables.contains("valid but more than 5 px off: 1;"),
        "{tables}"
    );
}

#[test]
fn sun_direction_rotates_the_along_across_split() {
    // Sun towards +y in the image: along = dy, across = -dx.
    let m = Metrics::compute("hand", &hand_made(90.0));
    assert!(close(m.centre_along_sun.px.mean_abs, 1.0));
    assert!(close(m.centre_across_sun.px.mean_abs, 2.5));
    assert!(close(m.centre_across_sun.px.mean, -1.0));
}

#[test]
fn csv_round_trips_exactly() {
    let records = hand_made(33.3);
    let text = to_csv(&records);
    let back = from_csv(&text, "mem").unwrap();
    assert_eq!(back.len(), records.len());
    for (a, b) in records.iter().zip(&back) {
        assert_eq!(a.estimate, b.estimate);
        assert_eq!(a.true_centre_px, b.true_centre_px);
        assert_eq!(a.elapsed_s, b.elapsed_s);
        assert_eq!(a.dimorphos_in_view, b.dimorphos_in_view);
    }
    // The failure message keeps its comma and quotes (quoted in the file).
    assert_eq!(back[4].error, records[4].error);
    assert!(from_csv("index,foo\n", "mem").is_err());
    let broken = text.replacen(",ok,", ",maybe,", 1);
    assert!(from_csv(&broken, "mem").is_err());
}

#[test]
fn shard_parsing() {
    assert_eq!(
        "2/5".parse::<Shard>().unwrap(),
        Shard { index: 2, count: 5 }
    );
    for bad in ["5/5", "1/0", "x/3", "3", "-1/2"] {
        assert!(bad.parse::<Shard>().is_err(), "{bad}");
    }
    let s: Shard = "1/3".parse().unwrap();
    assert!(s.contains(4) && !s.contains(3));
}

/// A simple estimator for the runner's sake: centroid and lit-area radius of pixels above 40 DN.
fn threshold_centroid(frame: &FrameInput) -> Result<Estimate, String> {
    let (w, img) = (frame.image.width(), frame.image);
    let (mut n, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for (i, &v) in img.pixels().iter().enumerate() {
        if v > 40 {
            n += 1.0;
            sx += (i % w) as f64;
            sy += (i / w) as f64;
        }
    }
    if n < 10.0 {
        return Err("nothing lit".into());
    }
    let r = (n / std::f64::consts::PI).sqrt();
    Ok(Estimate {
        centre_px: [sx / n, sy / n],
        radius_px: Some(r),
        coarse_radius_px: Some(r),
        range_m: Some(382.5 * 2664.8 / r),
        validity: u16::from(frame.sun_camera.z > 0.0),
        uncertainty: None,
    })
}

#[test]
fn sharded_campaign_merges_into_the_single_run() {
    let config = SceneConfig {
        camera: Camera::square_fov(256, 5.5),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 6,
            // The default first-frame offset is meant for 1020 px; keep Didymos in this frame.
            initial_offset_px: [-40.0, 30.0],
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    };
    let source = FrameSource::Generated(Box::new(SceneGenerator::new(config).unwrap()));
    let mut estimator = FnEstimator {
        name: "threshold-centroid".to_string(),
        f: threshold_centroid,
    };
    let (whole, first) = run(
        &source,
        &mut estimator,
        Shard::ALL,
        CentreReference::Undistorted,
        |_| {},
    )
    .unwrap();
    assert_eq!(whole.len(), 6);
    assert!(whole.iter().all(|r| r.estimate.is_some()));
    let dir = tempfile::tempdir().unwrap();
    let mut shard_dirs = Vec::new();
    for k in 0..3 {
        let shard = Shard { index: k, count: 3 };
        let (records, first) = run(
            &source,
            &mut estimator,
            shard,
            CentreReference::Undistorted,
            |_| {},
        )
        .unwrap();
        assert_eq!(records.len(), 2);
        let out = dir.path().join(format!("shard{k}"));
        write_outputs(&out, "threshold-centroid", &records, first.as_ref()).unwrap();
        shard_dirs.push(out);
    }
    let merged = merge(&shard_dirs).unwrap();
    assert_eq!(merged.len(), whole.len());
    for (a, b) in merged.iter().zip(&whole) {
        assert_eq!(a.index, b.index);
        assert_eq!(a.estimate, b.estimate);
        assert_eq!(a.true_centre_px, b.true_centre_px);
    }
    // The same shard twice is refused.
    assert!(merge(&[&shard_dirs[0], &shard_dirs[0]]).is_err());
    // A whole run writes every output.
    let out = dir.path().join("whole");
    let metrics = write_outputs(&out, "threshold-centroid", &whole, first.as_ref()).unwrap();
    assert_eq!(metrics.succeeded, 6);
    for name in [
        "frames.csv",
        "metrics.json",
        "tables.md",
        "fig8_range.png",
        "fig9_centre_x.png",
        "fig10_centre_y.png",
        "fig12_radius.png",
        "fig13_error_by_situation.png",
        "fig11_first_frame.png",
    ] {
        let bytes = std::fs::read(out.join(name)).unwrap();
        if name.ends_with(".png") {
            assert!(bytes.starts_with(b"\x89PNG"), "{name}");
        }
    }
    let json: Metrics =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(json.frames, 6);
}

/// Bound on the centre of brightness's error on each frame of the fly-by below, twice the worst
/// measured (`cargo test -p ipu-tools --test campaign cob -- --nocapture` prints them): 5.59 px
/// (frame 0; Didymos is 57 to 120 px in radius there).
const COB_CENTRE_BOUND_PX: f64 = 11.2;

/// The centre of brightness on a generated fly-by (the scene renderer shares no code with
/// clamb-core): every frame estimated, the centre near the truth, and the outputs it has none for
/// (range, coarse radius) "n/a" in the tables, null in metrics.json and empty in the CSV.
#[test]
fn cob_campaign_says_n_a_for_what_it_does_not_estimate() {
    let config = SceneConfig {
        camera: Camera::square_fov(256, 5.5),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 4,
            initial_offset_px: [-40.0, 30.0],
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    };
    let generator = SceneGenerator::new(config).unwrap();
    let focal = generator.config().camera.focal_px;
    let source = FrameSource::Generated(Box::new(generator));
    let mut estimator = ipu_tools::campaign::estimators::IpswEstimator::cob(
        clamb_core::cob::CobConfig::default(),
        focal,
    );
    let (records, first) = run(
        &source,
        &mut estimator,
        Shard::ALL,
        CentreReference::Undistorted,
        |_| {},
    )
    .unwrap();
    assert_eq!(records.len(), 4);
    for r in &records {
        let e = r.estimate.as_ref().unwrap_or_else(|| panic!("{}", r.error));
        assert_eq!((e.range_m, e.coarse_radius_px), (None, None));
        let err =
            (e.centre_px[0] - r.true_centre_px[0]).hypot(e.centre_px[1] - r.true_centre_px[1]);
        println!("cob frame {}: centre {err:.2} px off", r.index);
        assert!(err < COB_CENTRE_BOUND_PX, "frame {}: {err:.2} px", r.index);
    }
    let dir = tempfile::tempdir().unwrap();
    let metrics = write_outputs(dir.path(), "cob", &records, first.as_ref()).unwrap();
    assert_eq!(metrics.range.m.count, 0);
    assert!(metrics.centre_x.px.count == 4 && metrics.centre_x.px.mean_abs.is_finite());
    let tables = std::fs::read_to_string(dir.path().join("tables.md")).unwrap();
    let table1 = tables
        .lines()
        .find(|l| l.starts_with("| this run |"))
        .unwrap();
    assert_eq!(table1, "| this run | n/a | n/a | n/a |");
    assert!(tables.contains("coarse radius n/a px"), "{tables}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("metrics.json")).unwrap())
            .unwrap();
    assert!(
        json["range"]["m"]["mean_abs"].is_null(),
        "{}",
        json["range"]
    );
    let csv = std::fs::read_to_string(dir.path().join("frames.csv")).unwrap();
    let back = from_csv(&csv, "frames.csv").unwrap();
    assert_eq!(
        back.iter().map(|r| r.estimate).collect::<Vec<_>>(),
        records.iter().map(|r| r.estimate).collect::<Vec<_>>()
    );
}

/// Bounds on CLAMB's accuracy through `ipu campaign` on the small fly-by below, twice the figures
/// measured on it (`cargo test -p ipu-tools --test campaign clamb -- --nocapture` prints the
/// tables): centre x / y mean absolute error 1.13 / 0.90 px, radius 0.44 px, range 0.59 %; 29 of
/// the 30 results flagged CENTRE_VALID, none of them more than 5 px off (so at most two lost).
const CLAMB_CENTRE_X_BOUND_PX: f64 = 2.26;
const CLAMB_CENTRE_Y_BOUND_PX: f64 = 1.8;
const CLAMB_RADIUS_BOUND_PX: f64 = 0.88;
const CLAMB_RANGE_BOUND_PERCENT: f64 = 1.18;
const CLAMB_MIN_VALID: usize = 28;

/// CLAMB told the spin pole (`--algorithm clamb-pole`, what `ipu hil` and the demo run), through
/// the `ipu campaign` binary on a seeded 30-frame fly-by at a quarter of the AFC's resolution
/// (256 px, the same 5.5 deg field, so the same geometry at a quarter scale): the metrics it
/// writes are the truth's distance from CLAMB's results, and they hold the measured accuracy.
#[test]
fn clamb_campaign_on_a_small_seeded_flyby_holds_its_measured_accuracy() {
    let dir = tempfile::tempdir().unwrap();
    let scene = SceneConfig {
        camera: Camera::square_fov(256, 5.5),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 30,
            initial_offset_px: [-40.0, 30.0],
            ..FlybyConfig::default()
        }),
        seed: 7,
        ..SceneConfig::default()
    };
    let scene_file = dir.path().join("scene.toml");
    std::fs::write(&scene_file, toml::to_string(&scene).unwrap()).unwrap();
    let out = dir.path().join("clamb-pole");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_ipu"))
        .args(["campaign", "--config"])
        .arg(&scene_file)
        .args(["--algorithm", "clamb-pole", "--out"])
        .arg(&out)
        .output()
        .expect("ipu runs");
    let stdout = String::from_utf8_lossy(&run.stdout);
    println!("{stdout}");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let m: Metrics =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!((m.frames, m.failed), (30, 0));
    // The metrics are the records' errors against the truth the scene generator wrote.
    let records = from_csv(
        &std::fs::read_to_string(out.join("frames.csv")).unwrap(),
        "csv",
    )
    .unwrap();
    let mean_dx = records
        .iter()
        .map(|r| (r.estimate.unwrap().centre_px[0] - r.true_centre_px[0]).abs())
        .sum::<f64>()
        / records.len() as f64;
    assert!((mean_dx - m.centre_x.px.mean_abs).abs() < 1e-9);
    println!(
        "clamb-pole: centre x / y {:.2} / {:.2} px, radius {:.2} px, range {:.2} %, valid {}",
        m.centre_x.px.mean_abs,
        m.centre_y.px.mean_abs,
        m.radius_px.mean_abs,
        m.range.relative_mean_percent,
        m.validity.valid
    );
    assert!(m.centre_x.px.mean_abs < CLAMB_CENTRE_X_BOUND_PX);
    assert!(m.centre_y.px.mean_abs < CLAMB_CENTRE_Y_BOUND_PX);
    assert!(m.radius_px.mean_abs < CLAMB_RADIUS_BOUND_PX);
    assert!(m.range.relative_mean_percent < CLAMB_RANGE_BOUND_PERCENT);
    assert!(m.validity.valid >= CLAMB_MIN_VALID, "{:?}", m.validity);
    assert_eq!(m.validity.valid_but_wrong, 0, "{:?}", m.validity);
}

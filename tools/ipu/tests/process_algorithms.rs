//! `ipu process --algorithm clamb|cob|klt` (the binary, run as a user would) against the
//! clamb-core processors run directly on the same images, against analytic truth (Lambert spheres
//! of known centre, radius and range; a smooth texture shifted by a known sub-pixel amount),
//! against an in-process IPU service (TC 8,1 gives the same result), and `ipu replay` with every
//! algorithm against `ipu process`. Bad input: an empty image, one body when the moon is asked, a
//! flat reference, a reference of another size, options that do not apply.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use clamb_core::cob::{CobConfig, CobProcessor};
use clamb_core::config::BodyConfig;
use clamb_core::geometry::focal_length_px;
use clamb_core::klt::{KltConfig, KltTracker};
use clamb_core::{BitDepth, CancelToken, GrayImage, Target, Vec3};
use ipu_client::{IpuClient, ProcessRequest};
use ipu_service::ServiceConfig;
use ipu_tools::imageio::write_png;
use ipu_tools::replay::{self, ReplayConfig, SunChoice};
use pus::tm::TmReport;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::Value;

const SIDE: usize = 256;
/// The sun vector as f32 widened to f64, written so the CLI parses exactly what a TC carries.
const SUN_F32: [f32; 3] = [0.6, 0.0, -0.8];
const DIDYMOS: (f64, f64, f64) = (110.4, 130.7, 45.0);
const DIMORPHOS: (f64, f64, f64) = (200.2, 60.3, 12.0);
/// The texture shift of the KLT scene, px.
const SHIFT: (f64, f64) = (1.37, -0.62);

fn sun_f64() -> [f64; 3] {
    SUN_F32.map(f64::from)
}

fn sun_arg() -> String {
    let s = sun_f64();
    format!("{},{},{}", s[0], s[1], s[2])
}

/// Lambertian spheres `(cx, cy, r)` lit from `sun`, 200 DN at normal incidence, on the tests'
/// 256 x 256 black sky.
fn spheres(bodies: &[(f64, f64, f64)], sun: [f64; 3]) -> GrayImage {
    common::lambert_spheres(SIDE, bodies, sun, 200.0)
}

/// A smooth random texture (Gaussian blobs on grey) sampled at `(x - dx, y - dy)`: the content
/// moves by exactly `(dx, dy)`.
fn texture(width: usize, height: usize, dx: f64, dy: f64) -> GrayImage {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let blobs: Vec<(f64, f64, f64, f64)> = (0..400)
        .map(|_| {
            (
                rng.gen_range(-10.0..width as f64 + 10.0),
                rng.gen_range(-10.0..height as f64 + 10.0),
                rng.gen_range(2.5..4.5),
                rng.gen_range(-70.0..70.0),
            )
        })
        .collect();
    let mut pixels = vec![0u16; width * height];
    for y in 0..height {
        for x in 0..width {
            let (px, py) = (x as f64 - dx, y as f64 - dy);
            let mut v = 128.0;
            for &(bx, by, s, a) in &blobs {
                let d2 = (px - bx).powi(2) + (py - by).powi(2);
                if d2 < 36.0 * s * s {
                    v += a * (-d2 / (2.0 * s * s)).exp();
                }
            }
            pixels[y * width + x] = v.round().clamp(0.0, 255.0) as u16;
        }
    }
    GrayImage::new(width, height, BitDepth::Eight, pixels).unwrap()
}

fn write(dir: &Path, name: &str, image: &GrayImage) -> PathBuf {
    let path = dir.join(name);
    write_png(&path, image).unwrap();
    path
}

struct Run {
    code: i32,
    lines: Vec<Value>,
    stdout: String,
    stderr: String,
}

fn ipu(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_ipu"))
        .args(args)
        .output()
        .expect("ipu runs");
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines = if args.contains(&"--json") {
        stdout
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect()
    } else {
        Vec::new()
    };
    Run {
        code: out.status.code().unwrap_or(-1),
        lines,
        stdout,
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} not a number in {v}"))
}

fn direct_cob(
    image: &GrayImage,
    target: Target,
    predicted: Option<(f64, f64)>,
) -> clamb_core::cob::CobReport {
    let config = CobConfig {
        focal_length_px: focal_length_px(5.5, SIDE),
        ..CobConfig::default()
    };
    let mut cob = CobProcessor::new(SIDE, SIDE, config).unwrap();
    cob.process(
        image,
        Some(Vec3::new(sun_f64()[0], sun_f64()[1], sun_f64()[2])),
        target,
        predicted,
        &CancelToken::new(),
    )
    .unwrap()
}

/// `--target`, `--predicted` (as typed and as numbers), the body expected `(cx, cy, r)`.
type CobCase<'a> = (
    &'a str,
    Option<&'a str>,
    Target,
    Option<(f64, f64)>,
    (f64, f64, f64),
);

#[test]
fn cob_equals_clamb_core_finds_each_body_and_flags_bad_scenes() {
    let dir = tempfile::tempdir().unwrap();
    let pair = spheres(&[DIDYMOS, DIMORPHOS], sun_f64());
    let pair_path = write(dir.path(), "pair.png", &pair);
    let single = spheres(&[DIDYMOS], sun_f64());
    let single_path = write(dir.path(), "single.png", &single);
    let black = GrayImage::from_u8(SIDE, SIDE, &vec![0; SIDE * SIDE]).unwrap();
    let black_path = write(dir.path(), "black.png", &black);
    let sun = sun_arg();

    let cases: [CobCase; 3] = [
        ("didymos", None, Target::Didymos, None, DIDYMOS),
        ("dimorphos", None, Target::Dimorphos, None, DIMORPHOS),
        // The prediction picks the moon even when Didymos is the nominal target.
        (
            "didymos",
            Some("195,65"),
            Target::Didymos,
            Some((195.0, 65.0)),
            DIMORPHOS,
        ),
    ];
    for (target, predicted, target_enum, predicted_xy, truth) in cases {
        let mut args = vec![
            "process",
            "--algorithm",
            "cob",
            "--target",
            target,
            "--sun",
            &sun,
            "--json",
        ];
        if let Some(pr) = predicted {
            args.extend(["--predicted", pr]);
        }
        args.push(p(&pair_path));
        let run = ipu(&args);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let line = &run.lines[0];
        for key in [
            "image",
            "algorithm",
            "target",
            "valid",
            "flags",
            "flag_names",
            "centre_x",
            "centre_y",
            "radius_px",
            "lit_pixels",
            "masked_pixels",
            "bodies",
            "phase_deg",
            "elapsed_ms",
        ] {
            assert!(line.get(key).is_some(), "missing {key} in {line}");
        }
        assert_eq!(line["algorithm"], "cob");
        assert_eq!(line["target"], target);
        let direct = direct_cob(&pair, target_enum, predicted_xy);
        assert_eq!(num(line, "centre_x"), f64::from(direct.centre_x));
        assert_eq!(num(line, "centre_y"), f64::from(direct.centre_y));
        assert_eq!(line["lit_pixels"], direct.lit_pixels);
        assert_eq!(line["masked_pixels"], direct.masked_pixels);
        assert_eq!(line["flags"], direct.flags.bits());
        assert_eq!(line["valid"], true, "{line}");
        assert_eq!(line["bodies"], 2);
        assert!(direct.masked_pixels > 0, "the other body is masked");
        // The phase-corrected centre against the analytic truth.
        let (ex, ey) = (
            num(line, "centre_x") - truth.0,
            num(line, "centre_y") - truth.1,
        );
        assert!(
            ex.hypot(ey) < 1.0,
            "{target} {predicted:?}: centre error ({ex:.3}, {ey:.3})"
        );
        // The line of sight through a body 100 px off the centre turns by up to 2.2 deg.
        assert!((num(line, "phase_deg") - 0.8f64.acos().to_degrees()).abs() < 2.5);
    }

    // The moon asked, only Didymos in view: a flagged result, exit 0.
    let run = ipu(&[
        "process",
        "--algorithm",
        "cob",
        "--target",
        "dimorphos",
        "--json",
        p(&single_path),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let names = run.lines[0]["flag_names"].as_array().unwrap();
    assert!(names.iter().any(|n| n == "one_body_only"), "{names:?}");
    assert_eq!(run.lines[0]["valid"], false);

    // An empty image: nothing found, no centre (null, not NaN), exit 0; no sun: radius n/a.
    let run = ipu(&["process", "--algorithm", "cob", "--json", p(&black_path)]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let line = &run.lines[0];
    assert!(
        line["centre_x"].is_null() && line["centre_y"].is_null(),
        "{line}"
    );
    assert!(line["radius_px"].is_null() && line["sun"].is_null());
    assert!(
        line["flag_names"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n == "nothing_found")
    );
    let table = ipu(&["process", "--algorithm", "cob", p(&black_path)]);
    assert_eq!(table.code, 0);
    let row = table.stdout.lines().nth(1).unwrap();
    assert!(
        row.contains("n/a") && row.contains("nothing_found"),
        "{row}"
    );
}

#[test]
fn klt_tracks_a_known_shift_and_equals_clamb_core() {
    let dir = tempfile::tempdir().unwrap();
    let reference = texture(SIDE, SIDE, 0.0, 0.0);
    let current = texture(SIDE, SIDE, SHIFT.0, SHIFT.1);
    let ref_path = write(dir.path(), "ref.png", &reference);
    let cur_path = write(dir.path(), "cur.png", &current);
    let run = ipu(&[
        "process",
        "--algorithm",
        "klt",
        "--reference",
        p(&ref_path),
        "--json",
        p(&cur_path),
        p(&ref_path),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let line = &run.lines[0];
    for key in [
        "image",
        "algorithm",
        "reference",
        "valid",
        "flags",
        "flag_names",
        "features_asked",
        "features_detected",
        "features_tracked",
        "mean_dx",
        "mean_dy",
        "mean_displacement_px",
        "losses",
        "motion",
        "features",
        "lost_features",
        "elapsed_ms",
    ] {
        assert!(line.get(key).is_some(), "missing {key}");
    }
    assert_eq!(line["algorithm"], "klt");
    assert_eq!(line["valid"], true);
    assert_eq!(line["features_asked"], KltConfig::default().max_features);
    let (dx, dy) = (num(line, "mean_dx"), num(line, "mean_dy"));
    assert!(
        (dx - SHIFT.0).abs() < 0.05 && (dy - SHIFT.1).abs() < 0.05,
        "mean displacement ({dx:.4}, {dy:.4}), truth {SHIFT:?}"
    );

    let mut tracker = KltTracker::new(SIDE, SIDE, KltConfig::default()).unwrap();
    let direct = tracker
        .process(&reference, &current, &CancelToken::new())
        .unwrap();
    let features = line["features"].as_array().unwrap();
    assert!(features.len() >= 50, "{} features", features.len());
    assert_eq!(features.len(), direct.features.len());
    assert_eq!(line["features_tracked"], direct.features.len());
    assert_eq!(line["flags"], direct.flags.bits());
    for (json, f) in features.iter().zip(direct.features) {
        for (key, v) in [
            ("x_ref", f.x_ref),
            ("y_ref", f.y_ref),
            ("x", f.x),
            ("y", f.y),
            ("quality", f.quality),
        ] {
            // f32 values print in their shortest f32 form: compare them as f32.
            assert_eq!(num(json, key) as f32, v, "{key}");
        }
        assert_eq!(json["status"], "tracked");
    }
    // Why the others were lost: one entry per lost feature with its status, the counters per
    // criterion, and the consensus motion (the shift, no scale or rotation).
    let l = direct.losses;
    assert_eq!(
        line["losses"],
        serde_json::json!({
            "flat_window": l.flat_window,
            "left_image": l.left_image,
            "not_converged": l.not_converged,
            "low_quality": l.low_quality,
            "forward_backward": l.forward_backward,
            "outliers": l.outliers,
        })
    );
    let lost = line["lost_features"].as_array().unwrap();
    assert_eq!(lost.len(), direct.selected.len() - direct.features.len());
    for json in lost {
        assert!(
            json["status"].is_string() && json["status"] != "tracked",
            "{json}"
        );
    }
    let motion = &line["motion"];
    let shift = [0, 1].map(|i| motion["shift"][i].as_f64().unwrap());
    assert!(
        (shift[0] - SHIFT.0).abs() < 0.05 && (shift[1] - SHIFT.1).abs() < 0.05,
        "{motion}"
    );
    assert!((num(motion, "scale") - 1.0).abs() < 1e-3, "{motion}");
    assert!(num(motion, "rotation_rad").abs() < 1e-3, "{motion}");
    // The reference against itself: no motion.
    let still = &run.lines[1];
    assert!(num(still, "mean_displacement_px") < 0.01, "{still}");
}

#[test]
fn klt_bad_input_is_a_flag_or_a_precise_error() {
    let dir = tempfile::tempdir().unwrap();
    let reference = texture(SIDE, SIDE, 0.0, 0.0);
    let ref_path = write(dir.path(), "ref.png", &reference);
    let narrow_path = write(dir.path(), "narrow.png", &texture(200, SIDE, 0.5, 0.0));
    let cur_path = write(dir.path(), "cur.png", &texture(SIDE, SIDE, 0.5, 0.0));
    let flat = GrayImage::from_u8(SIDE, SIDE, &vec![90; SIDE * SIDE]).unwrap();
    let flat_path = write(dir.path(), "flat.png", &flat);

    // A reference of another size: an error line for that image, the others processed, exit 1.
    let run = ipu(&[
        "process",
        "--algorithm",
        "klt",
        "--reference",
        p(&ref_path),
        "--json",
        p(&narrow_path),
        p(&cur_path),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    let error = run.lines[0]["error"].as_str().unwrap();
    assert!(
        error.contains("200 x 256") && error.contains("256 x 256") && error.contains("reference"),
        "{error}"
    );
    assert!(run.stderr.contains("narrow.png"), "{}", run.stderr);
    assert_eq!(run.lines[1]["valid"], true);

    // A flat reference: no corner to track, a flagged result, exit 0.
    let run = ipu(&[
        "process",
        "--algorithm",
        "klt",
        "--reference",
        p(&flat_path),
        "--json",
        p(&cur_path),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let line = &run.lines[0];
    assert_eq!(line["valid"], false);
    assert_eq!(line["features_tracked"], 0);
    assert!(line["mean_dx"].is_null());
    assert!(
        line["flag_names"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n == "no_features"),
        "{line}"
    );

    // Arguments that do not fit the algorithm: exit 2 with the reason.
    let run = ipu(&["process", "--algorithm", "klt", p(&cur_path)]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("--reference"), "{}", run.stderr);
    let run = ipu(&[
        "process",
        "--algorithm",
        "cob",
        "--bias",
        p(&flat_path),
        p(&cur_path),
    ]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("--bias"), "{}", run.stderr);
    let missing = dir.path().join("missing.png");
    let run = ipu(&[
        "process",
        "--algorithm",
        "klt",
        "--reference",
        p(&missing),
        p(&cur_path),
    ]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("reference image"), "{}", run.stderr);
}

fn quiet_config() -> ServiceConfig {
    let mut config = ServiceConfig::ephemeral();
    config.timing.hk_enabled = false;
    config
}

fn f32_of(v: &Value, key: &str) -> f32 {
    num(v, key) as f32
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_service_and_replay_give_what_process_gives() {
    let dir = tempfile::tempdir().unwrap();
    let pair = spheres(&[DIDYMOS, DIMORPHOS], sun_f64());
    let pair_path = write(dir.path(), "pair.png", &pair);
    let reference = texture(SIDE, SIDE, 0.0, 0.0);
    let current = texture(SIDE, SIDE, SHIFT.0, SHIFT.1);
    let ref_path = write(dir.path(), "ref.png", &reference);
    let cur_path = write(dir.path(), "cur.png", &current);
    let sun = sun_arg();
    let cob_cli: Vec<Value> = ["didymos", "dimorphos"]
        .iter()
        .map(|target| {
            let run = ipu(&[
                "process",
                "--algorithm",
                "cob",
                "--target",
                target,
                "--sun",
                &sun,
                "--json",
                p(&pair_path),
            ]);
            assert_eq!(run.code, 0, "{}", run.stderr);
            run.lines[0].clone()
        })
        .collect();
    let klt_run = ipu(&[
        "process",
        "--algorithm",
        "klt",
        "--reference",
        p(&ref_path),
        "--json",
        p(&cur_path),
    ]);
    assert_eq!(klt_run.code, 0, "{}", klt_run.stderr);
    let klt_cli = &klt_run.lines[0];

    let service = ipu_service::start_ipsw(&quiet_config()).await.unwrap();
    let mut client = IpuClient::connect(service.addrs.nominal).await.unwrap();
    client.ping().await.unwrap();
    client.drain_pending();

    // TC 8,1 centre of brightness on each target.
    client.upload_image(1, &pair).await.unwrap();
    for (cli, target) in cob_cli
        .iter()
        .zip([pus::ids::Target::Didymos, pus::ids::Target::Dimorphos])
    {
        let result = client
            .process(ProcessRequest::cob(1, target, SUN_F32))
            .await
            .unwrap();
        let TmReport::CentreOfBrightness(r) = result.report else {
            panic!("not a 220,2: {:?}", result.report);
        };
        assert_eq!(
            r.centre,
            [f32_of(cli, "centre_x"), f32_of(cli, "centre_y")],
            "{target:?}"
        );
        assert_eq!(Some(u64::from(r.lit_pixels)), cli["lit_pixels"].as_u64());
        assert_eq!(
            Some(u64::from(r.masked_pixels)),
            cli["masked_pixels"].as_u64()
        );
        assert_eq!(
            r.validity.contains(pus::tm::Validity::CENTRE_VALID),
            cli["valid"] == true
        );
    }

    // TC 8,1 KLT: image 3 tracked against the stored reference 2.
    client.upload_image(2, &reference).await.unwrap();
    client.upload_image(3, &current).await.unwrap();
    let result = client.process(ProcessRequest::klt(3, 2)).await.unwrap();
    let TmReport::Klt(r) = result.report else {
        panic!("not a 220,3: {:?}", result.report);
    };
    assert_eq!(r.reference_image_id, 2);
    let cli_features = klt_cli["features"].as_array().unwrap();
    assert_eq!(r.features.len(), cli_features.len());
    for (tm, json) in r.features.iter().zip(cli_features) {
        assert_eq!(
            [tm.x_ref, tm.y_ref, tm.x, tm.y, tm.quality],
            ["x_ref", "y_ref", "x", "y", "quality"].map(|k| f32_of(json, k))
        );
    }
    client.close().await;

    // `ipu replay` through the same IPU: centre of brightness (fixed sun) on the redundant link
    // (the nominal one may still be held by the client just closed: one client per link), then
    // KLT on the nominal link.
    let out = dir.path().join("replay-cob");
    let mut config = ReplayConfig::new(
        service.addrs.redundant,
        vec![pair_path.clone()],
        out.clone(),
    );
    config.algorithm = pus::ids::Algorithm::CentreOfBrightness;
    config.target = pus::ids::Target::Dimorphos;
    config.sun = SunChoice::Fixed(SUN_F32);
    let summary = replay::replay(&config).await.unwrap();
    assert_eq!((summary.ok, summary.failed), (1, 0));
    let records = replay::load_results(&out.join(replay::RESULTS_JSONL)).unwrap();
    let cli = &cob_cli[1];
    assert_eq!(records[0].algorithm, "cob");
    assert_eq!(records[0].centre_x, Some(f32_of(cli, "centre_x")));
    assert_eq!(records[0].centre_y, Some(f32_of(cli, "centre_y")));
    assert_eq!(
        records[0].masked_pixels.map(u64::from),
        cli["masked_pixels"].as_u64()
    );

    let out = dir.path().join("replay-klt");
    let narrow_path = write(dir.path(), "narrow.png", &texture(200, SIDE, 0.0, 0.0));
    let mut config = ReplayConfig::new(
        service.addrs.nominal,
        vec![cur_path.clone(), narrow_path.clone()],
        out.clone(),
    );
    config.algorithm = pus::ids::Algorithm::Klt;
    config.reference = Some(ref_path.clone());
    config.reference_image_id = 5;
    let summary = replay::replay(&config).await.unwrap();
    assert_eq!((summary.ok, summary.failed), (1, 1));
    let records = replay::load_results(&out.join(replay::RESULTS_JSONL)).unwrap();
    let tracked = &records[0];
    assert!(tracked.is_ok(), "{tracked:?}");
    assert_eq!(tracked.reference_image_id, Some(5));
    let features = tracked.features.as_ref().unwrap();
    assert_eq!(features.len(), cli_features.len());
    for (f, json) in features.iter().zip(cli_features) {
        assert_eq!(
            *f,
            ["x_ref", "y_ref", "x", "y", "quality"].map(|k| f32_of(json, k))
        );
    }
    let (dx, dy) = (tracked.mean_dx.unwrap(), tracked.mean_dy.unwrap());
    assert!((dx - SHIFT.0).abs() < 0.05 && (dy - SHIFT.1).abs() < 0.05);
    let narrow = &records[1];
    assert!(!narrow.is_ok());
    assert!(
        narrow
            .failure_detail
            .as_deref()
            .unwrap()
            .contains("200 x 256"),
        "{narrow:?}"
    );
    let csv = std::fs::read_to_string(out.join(replay::RESULTS_CSV)).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with("features_tracked,mean_dx,mean_dy")
    );

    // A KLT replay without a reference is refused before anything is sent.
    let mut config = ReplayConfig::new(service.addrs.nominal, vec![cur_path], out);
    config.algorithm = pus::ids::Algorithm::Klt;
    assert!(matches!(
        replay::replay(&config).await,
        Err(replay::ReplayError::NoReference)
    ));
    service.shutdown();
    service.stopped().await;
}

/// Bounds on CLAMB's error against the analytic geometry of Didymos alone and of Didymos beside
/// Dimorphos (the improved chain blanks the moon), at most twice the worst of the two measured
/// (`cargo test -p ipu-tools --test process_algorithms clamb -- --nocapture` prints them):
/// centre 0.38 px, radius 0.37 px, range 0.93 % (the same on both frames).
const CLAMB_CENTRE_BOUND_PX: f64 = 0.75;
const CLAMB_RADIUS_BOUND_PX: f64 = 0.74;
const CLAMB_RANGE_BOUND: f64 = 0.0185;

/// `ipu process`, `ipu replay` and TC 8,1 on the same CLAMB frames give the same 220,1, and it is
/// the scene's geometry: the centre of the drawn sphere, its limb radius scaled to Didymos' mean
/// size (the default target's outline is its equator, `BodyConfig::DIDYMOS`), and the range at
/// which that limb subtends its radius at the default 5.5 deg field.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn clamb_process_replay_and_the_service_agree_and_match_the_truth() {
    let dir = tempfile::tempdir().unwrap();
    let frames = [
        ("single.png", spheres(&[DIDYMOS], sun_f64())),
        ("pair.png", spheres(&[DIDYMOS, DIMORPHOS], sun_f64())),
    ];
    let paths: Vec<PathBuf> = frames
        .iter()
        .map(|(name, image)| write(dir.path(), name, image))
        .collect();
    let sun = sun_arg();
    let mut args = vec!["process", "--sun", &sun, "--json"];
    args.extend(paths.iter().map(|path| p(path)));
    let run = ipu(&args);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(run.lines.len(), 2);

    let didymos = BodyConfig::DIDYMOS;
    let (cx, cy, limb) = DIDYMOS;
    let radius = limb * didymos.mean_diameter_m / didymos.equatorial_diameter_m;
    let range = didymos.equatorial_diameter_m / 2.0 * focal_length_px(5.5, SIDE) / limb;
    for (line, (name, _)) in run.lines.iter().zip(&frames) {
        assert_eq!(line["algorithm"], "clamb");
        assert_eq!(line["valid"], true, "{line}");
        assert_eq!(line["sun_estimated"], false);
        let (dx, dy) = (num(line, "centre_x") - cx, num(line, "centre_y") - cy);
        let dr = num(line, "radius_px") - radius;
        let drange = (num(line, "range_m") - range) / range;
        println!(
            "clamb {name}: centre error ({dx:+.3}, {dy:+.3}) px, radius {dr:+.3} px, range {:+.3} %",
            100.0 * drange
        );
        assert!(dx.hypot(dy) < CLAMB_CENTRE_BOUND_PX, "{name}: ({dx}, {dy})");
        assert!(dr.abs() < CLAMB_RADIUS_BOUND_PX, "{name}: radius {dr}");
        assert!(drange.abs() < CLAMB_RANGE_BOUND, "{name}: range {drange}");
    }
    // The moon is blanked in the pair, and said so; the single frame has nothing to blank.
    let masked = pus::tm::Validity::OTHER_BODY_MASKED.bits();
    assert_eq!(
        run.lines[0]["validity"].as_u64().unwrap() & u64::from(masked),
        0
    );
    assert_ne!(
        run.lines[1]["validity"].as_u64().unwrap() & u64::from(masked),
        0
    );

    let service = ipu_service::start_ipsw(&quiet_config()).await.unwrap();
    let mut client = IpuClient::connect(service.addrs.nominal).await.unwrap();
    client.ping().await.unwrap();
    client.drain_pending();
    for (n, ((_, image), cli)) in frames.iter().zip(&run.lines).enumerate() {
        let id = 1 + n as u16;
        client.upload_image(id, image).await.unwrap();
        let result = client
            .process(ProcessRequest::clamb(id, SUN_F32))
            .await
            .unwrap();
        let TmReport::Clamb(r) = result.report else {
            panic!("not a 220,1: {:?}", result.report);
        };
        assert_eq!(r.centre, [f32_of(cli, "centre_x"), f32_of(cli, "centre_y")]);
        assert_eq!(r.radius, f32_of(cli, "radius_px"));
        assert_eq!(r.coarse_radius, f32_of(cli, "coarse_radius_px"));
        assert_eq!(r.apparent_range_m, f32_of(cli, "range_m"));
        assert_eq!(Some(u64::from(r.validity.bits())), cli["validity"].as_u64());
        // The score's last bits depend on FFT summation order (each side plans its own FFTs).
        assert!((r.peak_correlation - f32_of(cli, "peak_correlation")).abs() < 1e-5);
    }
    client.close().await;

    let out = dir.path().join("replay-clamb");
    let mut config = ReplayConfig::new(service.addrs.redundant, paths.clone(), out.clone());
    config.sun = SunChoice::Fixed(SUN_F32);
    let summary = replay::replay(&config).await.unwrap();
    assert_eq!((summary.ok, summary.failed), (2, 0));
    let records = replay::load_results(&out.join(replay::RESULTS_JSONL)).unwrap();
    for (record, cli) in records.iter().zip(&run.lines) {
        assert_eq!(record.algorithm, "clamb");
        assert_eq!(record.centre_x, Some(f32_of(cli, "centre_x")));
        assert_eq!(record.centre_y, Some(f32_of(cli, "centre_y")));
        assert_eq!(record.radius_px, Some(f32_of(cli, "radius_px")));
        assert_eq!(record.range_m, Some(f32_of(cli, "range_m")));
        assert_eq!(record.validity.map(u64::from), cli["validity"].as_u64());
    }
    service.shutdown();
    service.stopped().await;
}

/// The camera calibration of [`calibration_files_mean_the_same_to_process_and_the_service`]: a
/// gain that differs between the image's halves, a bias band over the sky at the left border,
/// and a dead 6-pixel row segment inside the lit disc.
struct CameraFiles {
    bias: Vec<f32>,
    gain: Vec<f32>,
    dead: Vec<(usize, usize)>,
}

impl CameraFiles {
    fn new() -> Self {
        let (cx, cy, _) = DIDYMOS;
        Self {
            // 30 DN over the 40 leftmost columns: above the 20 DN bright threshold.
            bias: (0..SIDE * SIDE)
                .map(|i| if i % SIDE < 40 { 30.0 } else { 0.0 })
                .collect(),
            gain: (0..SIDE * SIDE)
                .map(|i| if i / SIDE < SIDE / 2 { 0.8 } else { 1.25 })
                .collect(),
            // On the sun-facing side of Didymos (the sun is towards +x).
            dead: (0..6)
                .map(|k| (cx as usize + 20 + k, cy as usize - 5))
                .collect(),
        }
    }

    /// What the detector reads of `scene`: `raw = scene / gain + bias`, the dead pixels 0, so
    /// that the calibration `(raw - bias) x gain` gives the scene back (to the DN rounding).
    fn raw(&self, scene: &GrayImage) -> GrayImage {
        let mut pixels: Vec<u16> = scene
            .pixels()
            .iter()
            .zip(self.bias.iter().zip(&self.gain))
            .map(|(&s, (&b, &g))| (f32::from(s) / g + b).round().clamp(0.0, 255.0) as u16)
            .collect();
        for &(x, y) in &self.dead {
            pixels[y * SIDE + x] = 0;
        }
        GrayImage::new(SIDE, SIDE, BitDepth::Eight, pixels).unwrap()
    }

    /// The three files, in the formats of `clamb_core::calibration`.
    fn write(&self, dir: &Path) -> [PathBuf; 3] {
        let matrix =
            |values: &[f32]| -> Vec<u8> { values.iter().flat_map(|v| v.to_le_bytes()).collect() };
        let paths = [
            dir.join("bias.f32"),
            dir.join("gain.f32"),
            dir.join("bad_pixels.csv"),
        ];
        std::fs::write(&paths[0], matrix(&self.bias)).unwrap();
        std::fs::write(&paths[1], matrix(&self.gain)).unwrap();
        let list: String = self
            .dead
            .iter()
            .map(|(x, y)| format!("{x},{y}\n"))
            .collect();
        std::fs::write(&paths[2], format!("# dead pixels\n{list}")).unwrap();
        paths
    }

    fn calibration(&self) -> clamb_core::Calibration {
        clamb_core::Calibration {
            bias: Some(self.bias.clone()),
            gain: Some(self.gain.clone()),
            bad_pixels: self.dead.clone(),
        }
    }
}

/// Bound on the calibrated CLAMB centre's error against the scene's geometry, twice the measured
/// (`cargo test -p ipu-tools --test process_algorithms calibration -- --nocapture`): 0.38 px.
const CALIBRATED_CENTRE_BOUND_PX: f64 = 0.76;

/// `ipu process --bias --gain --bad-pixels` and an IPU whose configuration names the same files
/// (`[calibration]`) give the same 220,1, which is clamb-core's with that calibration and the
/// scene's geometry; without the calibration the result is another one. The IPU refuses a CLAMB
/// image of another size than its calibration with the ICD's reason "invalid configuration", and
/// does not start on a calibration file it cannot read.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn calibration_files_mean_the_same_to_process_and_the_service() {
    let dir = tempfile::tempdir().unwrap();
    let files = CameraFiles::new();
    let scene = spheres(&[DIDYMOS], sun_f64());
    let raw = files.raw(&scene);
    let raw_path = write(dir.path(), "raw.png", &raw);
    let [bias, gain, bad] = files.write(dir.path());
    let sun = sun_arg();
    let run = ipu(&[
        "process",
        "--sun",
        &sun,
        "--bias",
        p(&bias),
        "--gain",
        p(&gain),
        "--bad-pixels",
        p(&bad),
        "--json",
        p(&raw_path),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let cli = &run.lines[0];
    assert_eq!(cli["valid"], true, "{cli}");

    let sun_vec = Vec3::new(sun_f64()[0], sun_f64()[1], sun_f64()[2]);
    let direct = |calibration: clamb_core::Calibration| {
        clamb_core::Clamb::with_calibration(
            &clamb_core::ClambConfig::default(),
            SIDE,
            SIDE,
            calibration,
        )
        .unwrap()
        .process(&raw, Some(sun_vec), &CancelToken::new())
    };
    let calibrated = direct(files.calibration()).unwrap();
    assert_eq!(num(cli, "centre_x"), calibrated.centre_x);
    assert_eq!(num(cli, "centre_y"), calibrated.centre_y);
    assert_eq!(num(cli, "radius_px"), calibrated.radius_px);
    // Each file matters: without any one of them CLAMB measures something else.
    let without = [
        clamb_core::Calibration {
            bias: None,
            ..files.calibration()
        },
        clamb_core::Calibration {
            gain: None,
            ..files.calibration()
        },
        clamb_core::Calibration {
            bad_pixels: Vec::new(),
            ..files.calibration()
        },
    ];
    for (what, calibration) in ["bias", "gain", "bad pixels"].iter().zip(without) {
        let other = direct(calibration).map(|r| (r.centre_x, r.centre_y, r.radius_px));
        assert_ne!(
            other,
            Ok((
                calibrated.centre_x,
                calibrated.centre_y,
                calibrated.radius_px
            )),
            "without the {what}"
        );
    }
    let (cx, cy, _) = DIDYMOS;
    let (dx, dy) = (calibrated.centre_x - cx, calibrated.centre_y - cy);
    println!("calibration: centre error ({dx:+.3}, {dy:+.3}) px");
    assert!(dx.hypot(dy) < CALIBRATED_CENTRE_BOUND_PX, "({dx}, {dy})");

    let mut config = quiet_config();
    config.calibration = ipu_service::calibration::CalibrationSettings {
        bias: Some(bias.clone()),
        gain: Some(gain),
        bad_pixels: Some(bad),
        width: SIDE,
        height: SIDE,
    };
    let service = ipu_service::start_ipsw(&config).await.unwrap();
    let mut client = IpuClient::connect(service.addrs.nominal).await.unwrap();
    client.ping().await.unwrap();
    client.upload_image(1, &raw).await.unwrap();
    let result = client
        .process(ProcessRequest::clamb(1, SUN_F32))
        .await
        .unwrap();
    let TmReport::Clamb(r) = result.report else {
        panic!("not a 220,1: {:?}", result.report);
    };
    assert_eq!(r.centre, [f32_of(cli, "centre_x"), f32_of(cli, "centre_y")]);
    assert_eq!(r.radius, f32_of(cli, "radius_px"));
    assert_eq!(r.apparent_range_m, f32_of(cli, "range_m"));
    // An image of another size than the calibration: 1,8 algorithm failure (0x0020), reason
    // invalid configuration (0x0100, docs/icd.md section 3.2).
    let small = GrayImage::new(
        128,
        128,
        BitDepth::Eight,
        scene.pixels()[..128 * 128].to_vec(),
    )
    .unwrap();
    client.upload_image(2, &small).await.unwrap();
    match client.process(ProcessRequest::clamb(2, SUN_F32)).await {
        Err(ipu_client::ClientError::Failed(notice)) => assert_eq!(
            notice,
            pus::failure::FailureNotice::AlgorithmFailure { reason: 0x0100 }
        ),
        other => panic!("expected 1,8 invalid configuration, got {other:?}"),
    }
    client.close().await;
    service.shutdown();
    service.stopped().await;

    // A file that cannot be read: the IPU does not start, and says which file.
    config.calibration.bias = Some(dir.path().join("missing.f32"));
    let error = match ipu_service::start_ipsw(&config).await {
        Ok(_) => panic!("started without its bias file"),
        Err(error) => error,
    };
    assert_eq!(error.kind(), std::io::ErrorKind::InvalidInput);
    assert!(error.to_string().contains("missing.f32"), "{error}");
}

//! `ipu replay` against a live IPU on 127.0.0.1:0: a small generated set (sidecar sun and truth,
//! no sidecar so the IPU estimates the sun, a blank frame the algorithm refuses, a file that is not
//! an image), checked against the analytic scenes' geometry (centre, radius, range), against CLAMB
//! run directly with its documented default configuration (not the service's mapping of its
//! parameters), the output files, resumption, the TM archive walked by `pus`, and the CLI's exit
//! status.

mod common;

use std::f64::consts::FRAC_1_SQRT_2;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};

use clamb_core::clamb::Clamb;
use clamb_core::config::{BodyConfig, ClambConfig};
use clamb_core::geometry::focal_length_px;
use clamb_core::{CancelToken, GrayImage, Vec3};
use clap::Parser;
use ipu_service::ServiceConfig;
use ipu_tools::replay::{self, ReplayConfig, ReplayRecord};
use pus::ids::{FailureCode, MessageType};
use pus::tm::{TmReport, parse_tm};

const SIDE: usize = 256;

fn quiet_config() -> ServiceConfig {
    let mut config = ServiceConfig::ephemeral();
    config.timing.hk_enabled = false;
    config
}

struct Scene {
    file: &'static str,
    centre: [f64; 2],
    radius: f64,
    sun: [f64; 3],
}

const SCENES: [Scene; 3] = [
    Scene {
        file: "f1.png",
        centre: [120.3, 131.7],
        radius: 50.0,
        sun: [0.5, 0.0, -0.866_025_403_784_438_6],
    },
    Scene {
        file: "f2.png",
        centre: [140.6, 110.2],
        radius: 40.0,
        sun: [0.0, FRAC_1_SQRT_2, -FRAC_1_SQRT_2],
    },
    Scene {
        file: "f3.png",
        centre: [128.0, 128.0],
        radius: 60.0,
        sun: [0.0, 0.0, -1.0],
    },
];

/// The set: f1 with an `IMAGE.json` sidecar (sun and full truth), f2 with a `stem.json` sidecar
/// (sun and centre), f3 without one (the IPU estimates the sun), a black frame, a broken file.
fn write_set(dir: &Path) -> Vec<GrayImage> {
    let mut images = Vec::new();
    for s in &SCENES {
        let image =
            common::lambert_spheres(SIDE, &[(s.centre[0], s.centre[1], s.radius)], s.sun, 220.0);
        ipu_tools::imageio::write_png(&dir.join(s.file), &image).unwrap();
        images.push(image);
    }
    let [f1, f2, _] = &SCENES;
    std::fs::write(
        dir.join("f1.png.json"),
        serde_json::json!({"sun": f1.sun, "centre": f1.centre, "radius_px": f1.radius, "range_m": 9000.0})
            .to_string(),
    )
    .unwrap();
    std::fs::write(
        dir.join("f2.json"),
        serde_json::json!({"sun": f2.sun, "centre": f2.centre}).to_string(),
    )
    .unwrap();
    let black = GrayImage::from_u8(SIDE, SIDE, &vec![0; SIDE * SIDE]).unwrap();
    ipu_tools::imageio::write_png(&dir.join("f4_black.png"), &black).unwrap();
    images.push(black);
    std::fs::write(dir.join("f5_broken.png"), b"\x89PNG\r\n\x1a\nnot really").unwrap();
    images
}

/// CLAMB run directly with its documented defaults (`ClambConfig::default()`, the ICD's
/// parameter defaults), which a fresh IPU must run with: written independently of the service's
/// mapping of its parameters, so a mapping fault shows as a difference.
fn direct(
    image: &GrayImage,
    sun: Option<[f64; 3]>,
) -> Result<clamb_core::ClambReport, clamb_core::ClambError> {
    let mut clamb = Clamb::new(&ClambConfig::default(), image.width(), image.height()).unwrap();
    clamb.process(
        image,
        sun.map(|s| Vec3::new(s[0], s[1], s[2])),
        &CancelToken::new(),
    )
}

/// Bounds on the IPU's errors against the analytic geometry, at most twice the worst measured
/// over the three scenes (`cargo test -p ipu-tools --test replay -- --nocapture` prints each
/// error): centre 0.46 px (f1), radius 0.44 px and range 0.98 % (f1; the radius and range of the
/// sun-given frames only, see [`check_truth`]).
const CENTRE_BOUND_PX: f64 = 0.9;
const RADIUS_BOUND_PX: f64 = 0.85;
const RANGE_BOUND: f64 = 0.019;

/// The 220,1 of `scene` against its geometry. The truth of a Lambert sphere drawn with a limb of
/// `radius` px, taken as Didymos (the default target, `BodyConfig::DIDYMOS`): the limb is the
/// equatorial outline, so the reported radius (the mean size's) is `radius` x mean / equatorial
/// diameter, and the range is the equatorial radius over the limb's angular radius at the
/// default 5.5 deg field of view.
fn check_truth(scene: &Scene, r: &ReplayRecord) {
    let didymos = BodyConfig::DIDYMOS;
    let radius = scene.radius * didymos.mean_diameter_m / didymos.equatorial_diameter_m;
    let range = didymos.equatorial_diameter_m / 2.0 * focal_length_px(5.5, SIDE) / scene.radius;
    let dx = f64::from(r.centre_x.unwrap()) - scene.centre[0];
    let dy = f64::from(r.centre_y.unwrap()) - scene.centre[1];
    let dr = f64::from(r.radius_px.unwrap()) - radius;
    let drange = (f64::from(r.range_m.unwrap()) - range) / range;
    println!(
        "{}: centre error ({dx:+.3}, {dy:+.3}) px, radius {dr:+.3} px, range {:+.3} %",
        scene.file,
        100.0 * drange
    );
    assert!(
        dx.hypot(dy) < CENTRE_BOUND_PX,
        "{}: centre ({dx}, {dy})",
        scene.file
    );
    let binned = r.validity.unwrap() & pus::tm::Validity::BINNED.bits() != 0;
    if scene.sun[2] == -1.0 {
        // f3 is lit from the camera (zero phase, its sun estimated): the lit limb is too dim for
        // the limb fit, and the 220,1 says it is CLAMB's correlation on the binned scan image
        // (BINNED). That result's radius is the limb's, not the mean size's (+6.1 px, range
        // -9.5 % measured by the command above): only its centre is bounded.
        assert!(
            binned,
            "{}: the correlation fallback is flagged",
            scene.file
        );
        return;
    }
    assert!(!binned, "{}", scene.file);
    assert!(dr.abs() < RADIUS_BOUND_PX, "{}: radius {dr}", scene.file);
    assert!(drange.abs() < RANGE_BOUND, "{}: range {drange}", scene.file);
}

fn record<'a>(records: &'a [ReplayRecord], dir: &Path, file: &str) -> &'a ReplayRecord {
    let name = dir.join(file).display().to_string();
    records
        .iter()
        .find(|r| r.image == name)
        .unwrap_or_else(|| panic!("no record for {name}"))
}

/// Every packet of a TM archive, split by its CCSDS length field and decoded by `pus`.
fn archive_packets(path: &Path) -> Vec<pus::tm::ParsedTm> {
    let bytes = std::fs::read(path).unwrap();
    let mut packets = Vec::new();
    let mut pos = 0;
    while pos < bytes.len() {
        let len = 7 + usize::from(u16::from_be_bytes([bytes[pos + 4], bytes[pos + 5]]));
        packets.push(parse_tm(&bytes[pos..pos + len]).expect("archived TM decodes"));
        pos += len;
    }
    assert_eq!(pos, bytes.len(), "the archive ends on a packet boundary");
    packets
}

fn lines(path: &Path) -> usize {
    std::fs::read_to_string(path).unwrap().lines().count()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn replay_matches_direct_clamb_reports_failures_and_resumes() {
    let ipu = ipu_service::start_ipsw(&quiet_config()).await.unwrap();
    let work = tempfile::tempdir().unwrap();
    let input = work.path().join("downlink");
    std::fs::create_dir(&input).unwrap();
    let images = write_set(&input);
    let out = work.path().join("out");

    let files = replay::collect_images(std::slice::from_ref(&input), false).unwrap();
    assert_eq!(files.len(), 5, "sidecars are not images: {files:?}");
    let config = ReplayConfig::new(ipu.addrs.nominal, files, out.clone());
    let summary = replay::replay(&config).await.unwrap();
    assert_eq!((summary.processed, summary.skipped), (5, 0));
    assert_eq!((summary.ok, summary.failed), (3, 2));

    let records = replay::load_results(&out.join(replay::RESULTS_JSONL)).unwrap();
    assert_eq!(records.len(), 5);
    for (scene, image) in SCENES.iter().zip(&images) {
        let r = record(&records, &input, scene.file);
        assert!(r.is_ok(), "{r:?}");
        // f3 has no sidecar: the all-zero vector went out and the IPU estimated the sun.
        let sent = if scene.file == "f3.png" {
            None
        } else {
            Some(scene.sun)
        };
        let expected_source = match scene.file {
            "f3.png" => "none",
            _ => "sidecar",
        };
        assert_eq!(r.sun_source.as_deref(), Some(expected_source));
        assert_eq!(r.sun, Some(sent.unwrap_or([0.0; 3]).map(|v| v as f32)));
        // The IPU received the sun as f32 (ICD): run CLAMB directly on the same values.
        let sent_f32 = sent.map(|s| s.map(|v| f64::from(v as f32)));
        let d = direct(image, sent_f32).expect("direct CLAMB succeeds");
        assert_eq!(
            (r.centre_x, r.centre_y),
            (Some(d.centre_x as f32), Some(d.centre_y as f32)),
            "{}",
            scene.file
        );
        assert_eq!(r.radius_px, Some(d.radius_px as f32));
        assert_eq!(r.coarse_radius_px, Some(d.coarse_radius_px as f32));
        assert_eq!(r.range_m, Some(d.range_m as f32));
        assert_eq!(r.peak_correlation, Some(d.peak_correlation as f32));
        // The 220,1 carries the ICD validity bits (docs/icd.md 3.6), mapped from CLAMB's flags.
        assert_eq!(
            r.validity
                .map(|v| v & pus::tm::Validity::CENTRE_VALID.bits() != 0),
            Some(d.valid())
        );
        assert_eq!((r.width, r.height), (Some(SIDE), Some(SIDE)));
    }
    // Against the analytic truth, every frame (f3's sun estimated by the IPU too).
    for scene in &SCENES {
        let r = record(&records, &input, scene.file);
        check_truth(scene, r);
    }
    // errors.md holds exactly the differences from the sidecars' truth.
    let errors = std::fs::read_to_string(out.join(replay::ERRORS_MD)).unwrap();
    for scene in &SCENES[..2] {
        let r = record(&records, &input, scene.file);
        let dx = f64::from(r.centre_x.unwrap()) - scene.centre[0];
        let dy = f64::from(r.centre_y.unwrap()) - scene.centre[1];
        let row = format!("{} | {dx:.3} | {dy:.3} |", r.image);
        assert!(errors.contains(&row), "{row} not in\n{errors}");
        assert_eq!(r.truth_centre_x, Some(scene.centre[0]));
    }

    // The blank frame: the IPU's own failure code, and the same reason CLAMB gives directly.
    let black = record(&records, &input, "f4_black.png");
    let refusal = direct(&images[3], None).expect_err("CLAMB refuses a blank frame");
    assert!(matches!(refusal, clamb_core::ClambError::BlankImage { .. }));
    // The ICD's reason code of a blank image (docs/icd.md, algorithm failure reasons).
    let reason = 1;
    assert_eq!(black.status, "failed");
    assert_eq!(black.failure_stage.as_deref(), Some("process"));
    assert_eq!(
        black.failure_code,
        Some(FailureCode::AlgorithmFailure.value())
    );
    assert_eq!(black.failure_name.as_deref(), Some("algorithm failure"));
    let detail = black.failure_detail.as_deref().unwrap();
    assert!(
        detail.ends_with(&format!(
            "algorithm failure (0x0020): blank image (0x{reason:04X})"
        )),
        "{detail}"
    );
    assert!(black.failure_line().contains("IPU failure code 0x0020"));
    let broken = record(&records, &input, "f5_broken.png");
    assert_eq!(broken.failure_stage.as_deref(), Some("read"));
    assert_eq!(broken.failure_code, None);

    // results.csv: a header and a row per image, same order as results.jsonl.
    let csv = std::fs::read_to_string(out.join(replay::RESULTS_CSV)).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    // The columns docs/replay.md lists, in order.
    assert_eq!(
        rows[0],
        "image,status,algorithm,width,height,sun_x,sun_y,sun_z,sun_source,validity,centre_x,\
         centre_y,radius_px,coarse_radius_px,range_m,peak_correlation,sigma_x,sigma_y,\
         sigma_range_m,limb_rms_px,limb_coverage,lit_pixels,masked_pixels,\
         processing_time_us,round_trip_ms,failure_stage,failure_code,failure_name,failure_detail,\
         truth_centre_x,truth_centre_y,truth_radius_px,reference,features_tracked,mean_dx,mean_dy"
    );
    assert_eq!(rows.len(), 6);
    let f1 = record(&records, &input, "f1.png");
    let f1_row = rows.iter().find(|l| l.contains("f1.png")).unwrap();
    assert!(
        f1_row.contains(&format!(",{},", f1.centre_x.unwrap())),
        "{f1_row}"
    );
    assert!(
        rows.iter()
            .any(|l| l.contains("f4_black.png") && l.contains(",0x0020,"))
    );

    // errors.md: the two images with a true centre, and the statistics over them.
    assert!(
        errors.contains("f1.png |") && errors.contains("f2.png |"),
        "{errors}"
    );
    assert!(!errors.contains("f3.png |"), "f3 has no truth");
    assert!(errors.contains("| centre x | 2 |"), "{errors}");
    assert!(errors.contains("| radius | 1 |"), "{errors}");

    // Overlay of f1: estimated centre (cross) and circle in the estimate colour on the frame.
    let overlay = std::fs::File::open(out.join("overlays/f1.png")).unwrap();
    let mut reader = png::Decoder::new(std::io::BufReader::new(overlay))
        .read_info()
        .unwrap();
    let mut rgb = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut rgb).unwrap();
    assert_eq!((info.width, info.height), (SIDE as u32, SIDE as u32));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let at = |x: f64, y: f64| {
        let i = 3 * (y.round() as usize * SIDE + x.round() as usize);
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    let (cx, cy, r) = (
        f64::from(f1.centre_x.unwrap()),
        f64::from(f1.centre_y.unwrap()),
        f64::from(f1.radius_px.unwrap()),
    );
    assert_eq!(at(cx, cy), ipu_tools::figures::ESTIMATE_COLOUR);
    assert_eq!(at(cx - r, cy), ipu_tools::figures::ESTIMATE_COLOUR);
    assert_eq!(at(cx, cy + r), ipu_tools::figures::ESTIMATE_COLOUR);
    let corner = at(2.0, 2.0);
    assert_eq!(corner, [0, 0, 0], "sky stays black");
    assert!(
        !out.join("overlays/f4_black.png").exists(),
        "no overlay without a result"
    );

    // The archive: every TM of the run, decodable, with one 220,1 per successful image whose
    // values are the recorded ones.
    let archive = out.join(replay::TM_ARCHIVE);
    let packets = archive_packets(&archive);
    let clamb: Vec<_> = packets
        .iter()
        .filter_map(|tm| match tm.report {
            TmReport::Clamb(r) => Some(r),
            _ => None,
        })
        .collect();
    assert_eq!(clamb.len(), 3);
    for (c, scene) in clamb.iter().zip(&SCENES) {
        assert_eq!(
            c.centre[0],
            record(&records, &input, scene.file).centre_x.unwrap()
        );
    }
    assert!(
        packets
            .iter()
            .any(|tm| tm.header.message_type == MessageType::ARE_YOU_ALIVE_REPORT)
    );
    let failures = packets
        .iter()
        .filter(|tm| tm.header.message_type == MessageType::COMPLETION_FAILURE)
        .count();
    assert_eq!(failures, 1, "the blank frame's 1,8");

    // Resume: nothing left to do; the failures are still reported in the summary.
    let archive_len = std::fs::metadata(&archive).unwrap().len();
    let again = replay::replay(&config).await.unwrap();
    assert_eq!(
        (again.processed, again.skipped, again.ok, again.failed),
        (0, 5, 3, 2)
    );
    assert_eq!(lines(&out.join(replay::RESULTS_JSONL)), 5);
    assert_eq!(
        std::fs::metadata(&archive).unwrap().len(),
        archive_len,
        "no link opened"
    );

    // Retrying the failures appends their new records; the last record of an image wins.
    let retry = ReplayConfig {
        retry_failed: true,
        ..config.clone()
    };
    let retried = replay::replay(&retry).await.unwrap();
    assert_eq!(
        (retried.processed, retried.skipped, retried.failed),
        (2, 3, 2)
    );
    assert_eq!(lines(&out.join(replay::RESULTS_JSONL)), 7);
    assert_eq!(
        replay::load_results(&out.join(replay::RESULTS_JSONL))
            .unwrap()
            .len(),
        5
    );
    assert!(
        std::fs::metadata(&archive).unwrap().len() > archive_len,
        "archive appended"
    );
    archive_packets(&archive);

    ipu.shutdown();
    ipu.stopped().await;
}

#[derive(Parser)]
struct Cli {
    #[command(flatten)]
    replay: ipu_tools::cli::replay::Args,
}

fn cli(args: &[&str]) -> ipu_tools::cli::replay::Args {
    Cli::try_parse_from(std::iter::once("replay").chain(args.iter().copied()))
        .unwrap()
        .replay
}

#[test]
fn cli_uses_a_truth_file_and_exits_non_zero_when_an_image_fails() {
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let ipu = runtime
        .block_on(ipu_service::start_ipsw(&quiet_config()))
        .unwrap();
    let addr: SocketAddr = ipu.addrs.nominal;
    let work = tempfile::tempdir().unwrap();
    let input = work.path().join("campaign");
    std::fs::create_dir(&input).unwrap();
    let s = &SCENES[1];
    let image =
        common::lambert_spheres(SIDE, &[(s.centre[0], s.centre[1], s.radius)], s.sun, 220.0);
    ipu_tools::imageio::write_png(&input.join("frame_001.png"), &image).unwrap();
    // A truth file in the layout `ipu scene` writes (the truth nested per body).
    let truth = input.join(replay::FOLDER_TRUTH_FILE);
    std::fs::write(
        &truth,
        serde_json::json!({"image": "frame_001.png", "sun_camera": s.sun,
                           "didymos": {"centre_px": s.centre, "radius_px": s.radius,
                                       "range_m": 10_000.0}})
        .to_string(),
    )
    .unwrap();
    let out = work.path().join("out");
    let pattern: PathBuf = input.join("frame_*.png");
    let (addr, out_s, pattern_s) = (
        addr.to_string(),
        out.display().to_string(),
        pattern.display().to_string(),
    );

    let truth_s = truth.display().to_string();
    ipu_tools::cli::replay::run(cli(&[
        &pattern_s, "--ipu", &addr, "--out", &out_s, "--quiet", "--truth", &truth_s,
    ]))
    .expect("one good image: success");
    let records = replay::load_results(&out.join(replay::RESULTS_JSONL)).unwrap();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].sun_source.as_deref(), Some("truth"));
    assert_eq!(records[0].truth_radius_px, Some(s.radius));
    let d = direct(&image, Some(s.sun.map(|v| f64::from(v as f32)))).unwrap();
    assert_eq!(records[0].centre_x, Some(d.centre_x as f32));
    check_truth(s, &records[0]);

    // Centre of brightness through the same IPU, with the frame's sun vector given as a flag.
    let out_cob = work.path().join("out-cob").display().to_string();
    let sun_arg = format!("{},{},{}", s.sun[0], s.sun[1], s.sun[2]);
    ipu_tools::cli::replay::run(cli(&[
        &pattern_s,
        "--ipu",
        &addr,
        "--out",
        &out_cob,
        "--quiet",
        "--algorithm",
        "cob",
        "--sun",
        &sun_arg,
    ]))
    .expect("centre of brightness succeeds");
    let cob = replay::load_results(&Path::new(&out_cob).join(replay::RESULTS_JSONL)).unwrap();
    assert_eq!(cob[0].failure_code, None);
    assert_eq!(cob[0].sun_source.as_deref(), Some("flag"));
    let (cx, cy) = (cob[0].centre_x.unwrap(), cob[0].centre_y.unwrap());
    assert!(
        (cx - d.centre_x as f32).abs() < 1.0 && (cy - d.centre_y as f32).abs() < 1.0,
        "centre of brightness ({cx}, {cy}) against CLAMB ({}, {})",
        d.centre_x,
        d.centre_y
    );

    ipu.shutdown();
    runtime.block_on(ipu.stopped());
}

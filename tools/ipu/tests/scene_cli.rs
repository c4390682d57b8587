//! The `ipu scene` and `ipu campaign` subcommands end to end on a small camera: a scene folder
//! with truth and calibration, a campaign over it, and sharded runs merged.

use clap::Parser;
use ipu_scene::camera::Camera;
use ipu_scene::scenario::{FlybyConfig, Trajectory};
use ipu_scene::{FrameTruth, SceneConfig};
use ipu_tools::campaign::records::from_csv;

#[derive(Parser)]
struct SceneCli {
    #[command(flatten)]
    args: ipu_tools::cli::scene::Args,
}

#[derive(Parser)]
struct CampaignCli {
    #[command(flatten)]
    args: ipu_tools::cli::campaign::Args,
}

fn scene(argv: &[&str]) {
    let cli =
        SceneCli::try_parse_from(std::iter::once("scene").chain(argv.iter().copied())).unwrap();
    ipu_tools::cli::scene::run(cli.args).unwrap();
}

fn campaign(argv: &[&str]) {
    let cli = CampaignCli::try_parse_from(std::iter::once("campaign").chain(argv.iter().copied()))
        .unwrap();
    ipu_tools::cli::campaign::run(cli.args).unwrap();
}

#[test]
fn scene_folder_campaign_and_merge() {
    let dir = tempfile::tempdir().unwrap();
    let config = SceneConfig {
        camera: Camera::square_fov(200, 5.5),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 4,
            initial_offset_px: [-30.0, 20.0],
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    };
    let config_path = dir.path().join("small.toml");
    std::fs::write(&config_path, toml::to_string(&config).unwrap()).unwrap();
    let config_arg = config_path.to_str().unwrap();
    let scene_dir = dir.path().join("scene");
    let scene_arg = scene_dir.to_str().unwrap();
    scene(&["--config", config_arg, "--out", scene_arg, "--frames", "3"]);

    // Truth lines name the images; calibration files have the detector's size.
    let truth: Vec<FrameTruth> = std::fs::read_to_string(scene_dir.join("truth.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(truth.len(), 3);
    for t in &truth {
        let img = ipu_tools::imageio::read_image(&scene_dir.join(&t.image), None).unwrap();
        assert_eq!((img.width(), img.height()), (200, 200));
    }
    assert_eq!(
        std::fs::metadata(scene_dir.join("bias.f32")).unwrap().len(),
        200 * 200 * 4
    );
    assert_eq!(
        std::fs::metadata(scene_dir.join("gain.f32")).unwrap().len(),
        200 * 200 * 4
    );
    let bad = std::fs::read_to_string(scene_dir.join("bad_pixels.csv")).unwrap();
    assert!(bad.starts_with('#'));
    // The written configuration reproduces the scene.
    let written: SceneConfig =
        toml::from_str(&std::fs::read_to_string(scene_dir.join("scene.toml")).unwrap()).unwrap();
    assert_eq!(written.camera, config.camera);
    assert_eq!(written.trajectory.frames(), 3);

    // A campaign over the folder, then the same in two shards, merged.
    let whole = dir.path().join("whole");
    campaign(&["--input", scene_arg, "--out", whole.to_str().unwrap()]);
    let mut shards = Vec::new();
    for k in 0..2 {
        let out = dir.path().join(format!("shard{k}"));
        let shard = format!("{k}/2");
        campaign(&[
            "--input",
            scene_arg,
            "--shard",
            &shard,
            "--out",
            out.to_str().unwrap(),
        ]);
        shards.push(out.to_str().unwrap().to_string());
    }
    let merged = dir.path().join("merged");
    let mut argv = vec!["merge", "--out", merged.to_str().unwrap()];
    argv.extend(shards.iter().map(String::as_str));
    campaign(&argv);
    let read = |d: &std::path::Path| {
        from_csv(&std::fs::read_to_string(d.join("frames.csv")).unwrap(), "").unwrap()
    };
    let (a, b) = (read(&whole), read(&merged));
    assert_eq!(a.len(), 3);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((x.index, x.estimate), (y.index, y.estimate));
    }
    assert!(merged.join("fig11_first_frame.png").exists());
    assert!(merged.join("metrics.json").exists());
}

#[derive(Parser)]
struct ReplayCli {
    #[command(flatten)]
    args: ipu_tools::cli::replay::Args,
}

/// `ipu scene` then `ipu replay` on its folder: the replay finds the scene's truth (nested per body
/// in `truth.jsonl`) and its error table is the estimate minus that truth.
#[test]
fn scene_then_replay_gives_the_error_table_against_the_scene_truth() {
    let dir = tempfile::tempdir().unwrap();
    let config = SceneConfig {
        camera: Camera::square_fov(256, 5.5),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: 3,
            initial_offset_px: [-20.0, 10.0],
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    };
    let config_path = dir.path().join("small.toml");
    std::fs::write(&config_path, toml::to_string(&config).unwrap()).unwrap();
    let scene_dir = dir.path().join("scene");
    let scene_arg = scene_dir.to_str().unwrap();
    scene(&[
        "--config",
        config_path.to_str().unwrap(),
        "--out",
        scene_arg,
    ]);
    let truth: Vec<FrameTruth> = std::fs::read_to_string(scene_dir.join("truth.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();

    let runtime = tokio::runtime::Runtime::new().unwrap();
    let mut service = ipu_service::ServiceConfig::ephemeral();
    service.timing.hk_enabled = false;
    let ipu = runtime.block_on(ipu_service::start_ipsw(&service)).unwrap();
    let out = dir.path().join("replay");
    let (addr, out_arg) = (ipu.addrs.nominal.to_string(), out.display().to_string());
    let argv = [scene_arg, "--ipu", &addr, "--out", &out_arg, "--quiet"];
    let cli = ReplayCli::try_parse_from(std::iter::once("replay").chain(argv)).unwrap();
    ipu_tools::cli::replay::run(cli.args).expect("every scene frame is processed");
    ipu.shutdown();
    runtime.block_on(ipu.stopped());

    let records =
        ipu_tools::replay::load_results(&out.join(ipu_tools::replay::RESULTS_JSONL)).unwrap();
    assert_eq!(records.len(), truth.len());
    let errors = std::fs::read_to_string(out.join(ipu_tools::replay::ERRORS_MD)).unwrap();
    for (record, t) in records.iter().zip(&truth) {
        // The truth the record carries is the scene's Didymos, and the sun sent is the truth's.
        assert_eq!(record.truth_centre_x, Some(t.didymos.centre_px[0]));
        assert_eq!(record.truth_centre_y, Some(t.didymos.centre_px[1]));
        assert_eq!(record.truth_radius_px, Some(t.didymos.radius_px));
        assert_eq!(record.sun_source.as_deref(), Some("truth"));
        let dx = f64::from(record.centre_x.unwrap()) - t.didymos.centre_px[0];
        let dy = f64::from(record.centre_y.unwrap()) - t.didymos.centre_px[1];
        // Each frame is a row of the error table, with the estimate-minus-truth it computes.
        let row = format!("| {} | {dx:.3} | {dy:.3} |", record.image);
        assert!(errors.contains(&row), "{row} not in\n{errors}");
        eprintln!(
            "{}: dx {dx:.2} dy {dy:.2} px, radius {:.1} px",
            t.image, t.didymos.radius_px
        );
    }
    assert!(
        errors.contains(&format!("| centre x | {} |", truth.len())),
        "{errors}"
    );
}

/// A close approach written with its true motion, then KLT over it: issue 15's goals (at least
/// 90 % of the features with truth tracked, error median at most 0.1 px and 95th percentile at
/// most 0.3 px against the true motion, every outlier flagged) hold on its frame pairs.
#[test]
fn close_approach_motion_files_and_klt_campaign_meet_the_goal() {
    use ipu_scene::motion::{FlowMap, true_position};
    use ipu_tools::campaign::klt::{GOAL_MEDIAN_PX, GOAL_P95_PX, GOAL_TRACKED_FRACTION};

    let dir = tempfile::tempdir().unwrap();
    let scene_dir = dir.path().join("close");
    let scene_arg = scene_dir.to_str().unwrap();
    scene(&[
        "--scenario",
        "close-approach",
        "--frames",
        "6",
        "--motion",
        "--quiet",
        "--out",
        scene_arg,
    ]);
    // One flow map per pair, each the true motion the scene crate computes.
    let config: SceneConfig =
        toml::from_str(&std::fs::read_to_string(scene_dir.join("scene.toml")).unwrap()).unwrap();
    let generator = ipu_scene::SceneGenerator::new(config).unwrap();
    let (first, second) = (
        generator.surface_view(2).unwrap(),
        generator.surface_view(3).unwrap(),
    );
    let flow = FlowMap::from_flo(&std::fs::read(scene_dir.join("motion/flow_00002.flo")).unwrap())
        .unwrap();
    assert!(!scene_dir.join("motion/flow_00005.flo").exists());
    let mut known = 0;
    for (x, y) in [(100, 100), (509, 509), (900, 300), (300, 900), (700, 700)] {
        if let Ok(q) = true_position(&first, &second, [x as f64, y as f64]) {
            let f = flow.at(x, y).expect("known where the truth is");
            assert!((f64::from(f[0]) - (q[0] - x as f64)).abs() < 1e-3);
            assert!((f64::from(f[1]) - (q[1] - y as f64)).abs() < 1e-3);
            known += 1;
        }
    }
    assert!(known >= 3, "{known}");

    let out = dir.path().join("klt");
    campaign(&[
        "--input",
        scene_arg,
        "--algorithm",
        "klt",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let value = |path: &[&str]| {
        path.iter()
            .fold(&metrics, |v, k| &v[*k])
            .as_f64()
            .unwrap_or_else(|| panic!("{path:?} in {metrics}"))
    };
    assert_eq!(value(&["pairs"]), 5.0);
    assert!(value(&["features_with_truth"]) >= 300.0, "{metrics}");
    assert!(
        value(&["tracked_fraction"]) >= GOAL_TRACKED_FRACTION,
        "{metrics}"
    );
    assert!(
        value(&["error_px", "median"]) <= GOAL_MEDIAN_PX,
        "{metrics}"
    );
    assert!(value(&["error_px", "p95"]) <= GOAL_P95_PX, "{metrics}");
    assert_eq!(value(&["outliers", "unflagged"]), 0.0, "{metrics}");
    for name in [
        "pairs.csv",
        "features.csv",
        "tables.md",
        "klt_error.png",
        "klt_tracked.png",
    ] {
        assert!(out.join(name).exists(), "{name}");
    }
}

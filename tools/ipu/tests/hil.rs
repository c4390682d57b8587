//! `ipu hil` closed loop against an IPU started in the test (both links on 127.0.0.1:0), on a
//! reduced camera: 256 x 256 px with a focal length of 1600 px (9.15 deg field), so Didymos is
//! 31 px in radius at 20 km and 72 px at 8.5 km, over a 20-step fly-by that starts with Didymos
//! (-60, +42) px off the principal point (the full fly-by's (-240, +170) at a quarter scale).
//!
//! Truth is the scene generator's: the undistorted projection of Didymos' centre of mass for the
//! attitude the GNC actually had. The checks: the frame rendered at a caller-given geometry is
//! the scenario's own frame when the geometry is the scenario's; the loop converges from a large
//! initial error and holds a steady-state bound; it converges through a cut of the nominal link
//! and the IPU serves the later steps over the redundant link (its own housekeeping says so); a
//! flagged result never steers; every step has its CSV row.

use std::time::Duration;

use ipu_scene::SceneConfig;
use ipu_scene::SceneGenerator;
use ipu_scene::camera::Camera;
use ipu_scene::scenario::{FlybyConfig, FrameGeometry, Trajectory};
use ipu_tools::hil::{self, HilConfig, HilReport, Measurement};
use pus::hk::Link;

const STEPS: usize = 20;
const FOCAL_PX: f64 = 1600.0;

fn camera() -> Camera {
    Camera::square_fov(256, 2.0 * (128.0f64 / FOCAL_PX).atan().to_degrees())
}

fn scene() -> SceneConfig {
    SceneConfig {
        camera: camera(),
        trajectory: Trajectory::Flyby(FlybyConfig {
            frames: STEPS,
            initial_offset_px: [-60.0, 42.0],
            ..FlybyConfig::default()
        }),
        ..SceneConfig::default()
    }
}

fn config() -> HilConfig {
    let mut config = HilConfig::new(scene());
    // The fly-by's 4 px RMS attitude error at the AFC's scale, a quarter here.
    config.controller.disturbance_px = 1.0;
    // Steps count as converged within the steady-state bound.
    config.converge_px = STEADY_BOUND_PX;
    config.timing.timeout = Duration::from_secs(60);
    // Five uplink parts per image, so the cut falls in the middle of a transfer.
    config.timing.part_len = 16_384;
    config
}

/// Bound on the steady-state pointing error, px, from the measured estimator error. To first
/// order the loop error is e' = (1 - g) e - g n + w (docs/hil.md): with g = 0.6 its RMS is
/// 0.65 x the estimator's RMS error n plus 1.09 x the 1 px disturbance w. Measured on these
/// frames told the pole (seed 1; `cargo test -p ipu-tools --test hil -- --nocapture` prints the
/// summary and every step): the loop converges at step 2, the steady state from there is 2.51 px
/// mean and 12.15 px worst (step 2 itself, the end of the transient), the second half 2.69 px
/// worst. The convergence threshold and the worst steady-state bound are 16 px (tighter than twice
/// the measured worst); the mean's bound and the second half's are twice the measured. Without
/// the pole (the loop's 20,3 left out, same command) the steady state is 6.34 px mean, the second
/// half 12.81 px worst: a GNC that stops telling the pole fails both bounds. The initial error is
/// 73 px and an uncorrected fly-by drifts by 29 px a step.
const STEADY_BOUND_PX: f64 = 16.0;
const STEADY_MEAN_BOUND_PX: f64 = 5.0;
const SECOND_HALF_BOUND_PX: f64 = 5.4;

/// Bounds on the IPU's own centre error over the steps that steered, px: twice the figures
/// measured told the pole (1.23 px mean, 1.76 px worst; the command above prints them). Without
/// the pole they are 5.09 px mean and 13.07 px worst, so a GNC that stops telling the IPU the pole
/// fails here although the loop still converges.
const ESTIMATE_MEAN_BOUND_PX: f64 = 2.46;
const ESTIMATE_WORST_BOUND_PX: f64 = 3.52;

fn check_converged(report: &HilReport) {
    let s = &report.summary;
    // The figures the bound is judged on, shown with `--nocapture`.
    eprint!("{}", hil::output::summary_text(s));
    for r in &report.records {
        eprintln!(
            "step {:>2}: pointing {:>6.2} px, estimate error {:?}, {:?}",
            r.step,
            r.pointing_error_px(),
            r.estimate_error_px(),
            r.measurement
        );
    }
    assert_eq!(report.records.len(), STEPS);
    // The loop starts far off: the configured (-60, 42) px offset is 73 px.
    assert!(
        (s.initial_error_px - 60f64.hypot(42.0)).abs() < 0.01,
        "{}",
        s.initial_error_px
    );
    let k = s.converged_at.expect("the loop converges");
    assert!(k <= 6, "converged at step {k}");
    // The steady state is the second half at least, and within the bound.
    let tail = &report.records[STEPS / 2..];
    let worst = tail
        .iter()
        .map(|r| r.pointing_error_px())
        .fold(0.0, f64::max);
    assert!(
        worst < SECOND_HALF_BOUND_PX,
        "second half's worst {worst:.2} px"
    );
    assert!(s.steady_max_px.unwrap() < STEADY_BOUND_PX);
    assert!(s.steady_mean_px.unwrap() < STEADY_MEAN_BOUND_PX);
    // The IPU's centre itself, where it steered the loop.
    let estimate_errors: Vec<f64> = report
        .records
        .iter()
        .filter(|r| r.steered)
        .filter_map(|r| r.estimate_error_px())
        .collect();
    assert!(!estimate_errors.is_empty());
    let estimate_mean = estimate_errors.iter().sum::<f64>() / estimate_errors.len() as f64;
    let estimate_worst = estimate_errors.iter().copied().fold(0.0, f64::max);
    assert!(
        estimate_mean < ESTIMATE_MEAN_BOUND_PX,
        "estimator error mean {estimate_mean:.2} px"
    );
    assert!(
        estimate_worst < ESTIMATE_WORST_BOUND_PX,
        "estimator error worst {estimate_worst:.2} px"
    );
    // Holding figures: from the first step below the threshold, recomputed from the records.
    let errors: Vec<f64> = report
        .records
        .iter()
        .map(|r| r.pointing_error_px())
        .collect();
    let first = errors
        .iter()
        .position(|&e| e < s.converge_px)
        .expect("below the threshold once");
    assert_eq!(s.first_within_at, Some(first));
    assert!(first <= k);
    let held = &errors[first..];
    let mean = held.iter().sum::<f64>() / held.len() as f64;
    assert!((s.holding_mean_px.unwrap() - mean).abs() < 1e-9);
    assert_eq!(s.holding_max_px, held.iter().copied().reduce(f64::max));
    // A step steers exactly when its report says the centre is a measurement.
    for r in &report.records {
        let valid =
            matches!(r.measurement, Measurement::Report { validity, .. } if hil::steers(validity));
        assert_eq!(r.steered, valid, "step {}", r.step);
    }
    assert_eq!(
        s.held_steps,
        report.records.iter().filter(|r| !r.steered).count()
    );
}

#[test]
fn render_geometry_at_the_scenario_geometry_is_the_scenario_frame() {
    let generator = SceneGenerator::new(scene()).unwrap();
    let g = generator.geometry(3).unwrap().clone();
    let a = generator.render(3).unwrap();
    let b = generator.render_geometry(&g).unwrap();
    assert_eq!(a.image, b.image);
    assert_eq!(a.truth, b.truth);
    // A different detector size is refused, not rendered.
    let wrong = FrameGeometry {
        camera: Camera::square_fov(128, 5.0),
        ..g
    };
    assert!(generator.render_geometry(&wrong).is_err());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_flyby_loop_brings_didymos_to_the_centre_and_holds_it() {
    let config = config();
    let report = hil::run(&config).await.unwrap();
    check_converged(&report);
    let s = &report.summary;
    assert_eq!(s.failover_step, None);
    assert_eq!(s.redundant_steps, 0);
    assert_eq!(s.ipu_active_link, Some(Link::Nominal));
    assert_eq!(s.ipu_link_switches, Some(0));
    // The pointing error of each step follows from the previous step's measurement: with the
    // feed-forward the line-of-sight motion is cancelled, so the error after a steered step is
    // (1 - g) x the previous error plus the estimator's share and the disturbance.
    for w in report.records.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        // A held step (result flagged) leaves the attitude as it was.
        let est = a.estimated_centre().unwrap();
        let g = if a.steered { 0.6 } else { 0.0 };
        let predicted = [
            a.true_centre[0] - g * (est[0] - 127.5),
            a.true_centre[1] - g * (est[1] - 127.5),
        ];
        let off = (b.true_centre[0] - predicted[0]).hypot(b.true_centre[1] - predicted[1]);
        // 1 px RMS per axis disturbance: 5 sigma, plus the small-angle and roll terms.
        assert!(
            off < 6.0,
            "step {}: {off:.2} px from the prediction",
            b.step
        );
    }
    // Every step has one CSV row, in order, carrying the record's numbers.
    let dir = tempfile::tempdir().unwrap();
    hil::output::write_outputs(dir.path(), &report, &config.scene.camera).unwrap();
    let csv = std::fs::read_to_string(dir.path().join("hil.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(csv.as_bytes());
    // The columns docs/hil.md lists, in order.
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(
        header.join(","),
        "step,time_s,range_m,link,true_x,true_y,estimated_x,estimated_y,validity,failure_code,\
         steered,pointing_error_x,pointing_error_y,pointing_error_px,estimate_error_px,upload_ms,\
         latency_ms,processing_ms"
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), STEPS);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for (row, record) in rows.iter().zip(&report.records) {
        assert_eq!(row.len(), header.len());
        assert_eq!(row[col("step")].parse::<usize>().unwrap(), record.step);
        let e: f64 = row[col("pointing_error_px")].parse().unwrap();
        assert!((e - record.pointing_error_px()).abs() < 1e-3);
        assert_eq!(&row[col("link")], "nominal");
    }
    for png in ["pointing_error.png", "centre_estimated_vs_true.png"] {
        let bytes = std::fs::read(dir.path().join(png)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{png}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_loop_converges_through_a_cut_of_the_nominal_link() {
    let mut config = config();
    config.kill_nominal_at = Some(3);
    let report = hil::run(&config).await.unwrap();
    check_converged(&report);
    let s = &report.summary;
    assert_eq!(s.failover_step, Some(3));
    // Steps 0..3 were served on the nominal link, 3.. on the redundant one.
    for r in &report.records {
        let expected = if r.step < 3 {
            Link::Nominal
        } else {
            Link::Redundant
        };
        assert_eq!(r.link, expected, "step {}", r.step);
        assert!(matches!(r.measurement, Measurement::Report { .. }));
    }
    assert_eq!(s.redundant_steps, STEPS - 3);
    // The IPU's own view: it lost the nominal link and serves on the redundant one.
    assert_eq!(s.ipu_active_link, Some(Link::Redundant));
    assert!(s.ipu_link_switches.unwrap() >= 1);
}

#[test]
fn flagged_results_do_not_steer() {
    use pus::tm::Validity;
    assert!(hil::steers(Validity::CENTRE_VALID | Validity::RADIUS_VALID));
    assert!(hil::steers(
        Validity::CENTRE_VALID | Validity::TARGET_AT_EDGE
    ));
    assert!(!hil::steers(Validity::RADIUS_VALID));
    assert!(!hil::steers(
        Validity::CENTRE_VALID | Validity::LOW_CORRELATION
    ));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_blank_sky_is_held_not_steered() {
    // Didymos far outside a 256 px field: every result fails or is flagged, the attitude holds
    // (the disturbance off, the feed-forward keeps the line of sight where it was: off the image).
    let mut config = config();
    config.scene.trajectory = Trajectory::Flyby(FlybyConfig {
        frames: 3,
        initial_offset_px: [-900.0, 0.0],
        ..FlybyConfig::default()
    });
    config.controller.disturbance_px = 0.0;
    let report = hil::run(&config).await.unwrap();
    assert_eq!(report.summary.held_steps, 3);
    for r in &report.records {
        assert!(!r.steered);
        assert!(
            (r.pointing_error[0] + 900.0).abs() < 0.5,
            "{:?}",
            r.pointing_error
        );
    }
}

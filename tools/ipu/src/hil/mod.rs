//! `ipu hil`: the mock GNC-ASW closed loop, the GNC side of the paper's Figure 2 (section 2: the
//! IP-SW measures, the GNC-ASW steers) and the behaviour of its Figure 11 (the asteroid starts
//! well off the image centre, is brought to it and held there).
//!
//! Each step the GNC takes its position from the scenario's trajectory (fly-by or hover) and its
//! camera attitude from its own state, renders the frame with the scene generator at that
//! geometry ([`SceneGenerator::render_geometry`]), uploads it to the IPU over SpaceWire (ST[13]),
//! asks for the centre with the sun vector (8,1 process image, ICD v1 section 3), and turns the
//! boresight towards the returned centre ([`controller`]). A result whose validity bits say the
//! centre is not a measurement does not steer: the attitude is held and the step counted. The
//! nominal link can be cut at a chosen step ([`relay`]); the GNC then goes on over the redundant
//! link with the resend rules of `docs/service.md` ([`links`]). The law and its gain are stated
//! in `docs/hil.md`.

pub mod controller;
pub mod links;
pub mod output;
pub mod relay;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::{Duration, Instant};

use clamb_core::Algorithm;
use ipu_service::ServiceConfig;
use pus::hk::Link;
use pus::ids::Target;
use pus::time::CucTime;
use pus::tm::{TmReport, Validity};
use pus::verification::FailureNotice;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use thiserror::Error;

use crate::stats::percentile;
use clamb_core::Vec3;
use ipu_client::{ClientError, DEFAULT_PART_LEN, Outcome, ProcessRequest};
use ipu_scene::camera::Camera;
use ipu_scene::frame::Mat3;
use ipu_scene::scenario::FrameGeometry;
use ipu_scene::{Frame, SceneConfig, SceneError, SceneGenerator};
use links::{IpuLinks, LinkTiming};

#[derive(Debug, Error)]
pub enum HilError {
    #[error("hil configuration: {0}")]
    Config(String),
    #[error("scene: {0}")]
    Scene(#[from] SceneError),
    #[error("IPU link: {0}")]
    Client(#[from] ClientError),
    #[error("starting the IPU: {0}")]
    StartIpu(std::io::Error),
    #[error("starting the nominal-link relay: {0}")]
    Relay(std::io::Error),
    #[error("step {step}: both links to the IPU are lost")]
    LinksLost { step: usize },
    #[error("step {step}: rendering stopped: {reason}")]
    Render { step: usize, reason: String },
    #[error("step {step}: the IPU refused the target pole: {outcome:?}")]
    PoleRefused { step: usize, outcome: Outcome },
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}: plot: {reason}")]
    Plot { path: String, reason: String },
}

/// Which IPU the GNC talks to.
#[derive(Debug, Clone, PartialEq)]
pub enum IpuTarget {
    /// Start one in this process (both links on 127.0.0.1, free ports), as `ipu demo` does.
    InProcess(Box<ServiceConfig>),
    /// A running IPU's nominal and redundant link.
    Remote {
        nominal: SocketAddr,
        redundant: SocketAddr,
    },
}

/// The pointing law (see [`controller`] and `docs/hil.md`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerConfig {
    /// Fraction of the measured angular offset corrected per step, in (0, 2) for stability.
    pub gain: f64,
    /// Add the line-of-sight rotation predicted from the GNC's own trajectory.
    pub feed_forward: bool,
    /// Attitude control error per step, px RMS per axis (seeded, a random walk the loop rejects).
    pub disturbance_px: f64,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            gain: 0.6,
            feed_forward: true,
            disturbance_px: 4.0,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct HilConfig {
    /// Bodies, camera, detector and trajectory; one loop step per trajectory frame.
    pub scene: SceneConfig,
    pub ipu: IpuTarget,
    pub algorithm: Algorithm,
    pub controller: ControllerConfig,
    /// Where Didymos appears on the first frame, px from the principal point; `None` keeps the
    /// scenario's first attitude (the fly-by's is well off-centre).
    pub initial_offset_px: Option<[f64; 2]>,
    /// Cut the nominal link at this step, with the middle uplink part in flight.
    pub kill_nominal_at: Option<usize>,
    /// Tell the IPU Didymos' spin pole in the camera frame before each CLAMB request (20,3 of
    /// the target_pole parameters), as the GNC knows it from its attitude and the ephemeris.
    pub tell_pole: bool,
    /// Scenario seconds per wall-clock second; 0 runs as fast as possible.
    pub realtime: f64,
    /// A step is converged when its pointing error is below this, px.
    pub converge_px: f64,
    pub timing: LinkTiming,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

impl HilConfig {
    /// A loop on `scene` against an IPU started in this process with the scene's camera.
    pub fn new(scene: SceneConfig) -> Self {
        let ipu = IpuTarget::InProcess(Box::new(service_config_for(&scene.camera)));
        Self {
            scene,
            ipu,
            algorithm: Algorithm::Clamb,
            controller: ControllerConfig::default(),
            initial_offset_px: None,
            kill_nominal_at: None,
            tell_pole: true,
            realtime: 0.0,
            converge_px: 20.0,
            timing: LinkTiming {
                timeout: ipu_client::DEFAULT_TIMEOUT,
                resend_wait: Duration::from_secs(2),
                part_len: DEFAULT_PART_LEN,
            },
            progress: false,
        }
    }

    fn validate(&self, steps: usize) -> Result<(), HilError> {
        let c = &self.controller;
        let bad = |what: &str| Err(HilError::Config(what.to_string()));
        if self.algorithm == Algorithm::Klt {
            return bad("the loop steers from a centre: --algorithm clamb or cob, not klt");
        }
        if !(c.gain > 0.0 && c.gain < 2.0) {
            return bad("gain must be in (0, 2) (the loop is unstable outside)");
        }
        if !(c.disturbance_px.is_finite() && c.disturbance_px >= 0.0) {
            return bad("disturbance must be finite and non-negative");
        }
        if !(self.realtime.is_finite() && self.realtime >= 0.0) {
            return bad(
                "real-time factor must be finite and non-negative (0: as fast as possible)",
            );
        }
        if !(self.converge_px.is_finite() && self.converge_px > 0.0) {
            return bad("convergence threshold must be positive");
        }
        if self
            .initial_offset_px
            .is_some_and(|o| !o.iter().all(|v| v.is_finite()))
        {
            return bad("initial offset must be finite");
        }
        if self.kill_nominal_at.is_some_and(|k| k >= steps) {
            return Err(HilError::Config(format!(
                "kill-nominal-at must be a step in 0..{steps}"
            )));
        }
        if self.timing.part_len == 0 || self.timing.part_len > ipu_client::DEFAULT_PART_LEN {
            return bad("uplink part length must be in 1..=65280 bytes");
        }
        Ok(())
    }
}

/// The IPU configuration matching a scene camera: its field of view across the width, principal
/// point and distortion (the IPU's CLAMB and centre of brightness derive the focal length from
/// the field of view as `(w / 2) / tan(fov / 2)`, as [`Camera::square_fov`] does), HK off.
pub fn service_config_for(camera: &Camera) -> ServiceConfig {
    let mut config = ServiceConfig::ephemeral();
    config.timing.hk_enabled = false;
    let c = &mut config.clamb.camera;
    c.fov_deg = 2.0
        * (camera.width as f64 / 2.0 / camera.focal_px)
            .atan()
            .to_degrees();
    c.principal_point = Some([camera.cx, camera.cy]);
    let d = camera.distortion;
    c.distortion = clamb_core::config::DistortionConfig {
        k1: d.k1,
        k2: d.k2,
        k3: d.k3,
        p1: d.p1,
        p2: d.p2,
    };
    config
}

/// What the IPU said about one step's image.
#[derive(Debug, Clone, PartialEq)]
pub enum Measurement {
    /// A 220,x with its centre and validity bits.
    Report {
        centre: [f64; 2],
        validity: Validity,
    },
    /// The request failed (1,2, 1,4 or 1,8) with this notice.
    Failed(FailureNotice),
}

/// One loop step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    pub step: usize,
    /// Scenario time, s.
    pub time_s: f64,
    pub range_m: f64,
    /// The link that carried the step's result.
    pub link: Link,
    /// Didymos' true (undistorted) centre, px.
    pub true_centre: [f64; 2],
    pub measurement: Measurement,
    /// The result moved the camera (a valid centre).
    pub steered: bool,
    /// True centre minus principal point, px.
    pub pointing_error: [f64; 2],
    /// Image upload, all parts, ms.
    pub upload_ms: f64,
    /// Process-image TC sent to its completion report, ms (the IPU latency seen by the GNC).
    pub latency_ms: f64,
    /// The IPU's own processing time from the report, ms.
    pub processing_ms: Option<f64>,
}

impl StepRecord {
    pub fn pointing_error_px(&self) -> f64 {
        self.pointing_error[0].hypot(self.pointing_error[1])
    }

    /// The measured centre, when the IPU sent one.
    pub fn estimated_centre(&self) -> Option<[f64; 2]> {
        match self.measurement {
            Measurement::Report { centre, .. } => Some(centre),
            Measurement::Failed(_) => None,
        }
    }

    /// Measured minus true centre, px.
    pub fn estimate_error_px(&self) -> Option<f64> {
        self.estimated_centre()
            .map(|c| (c[0] - self.true_centre[0]).hypot(c[1] - self.true_centre[1]))
    }
}

/// The figures of a run (printed by the CLI, asserted by the tests).
#[derive(Debug, Clone, PartialEq)]
pub struct HilSummary {
    pub steps: usize,
    pub initial_error_px: f64,
    /// The first step from which every pointing error is below the threshold.
    pub converged_at: Option<usize>,
    pub converge_px: f64,
    /// Pointing error over the converged steps, px.
    pub steady_mean_px: Option<f64>,
    pub steady_max_px: Option<f64>,
    /// The first step whose pointing error is below the threshold (the initial error is gone),
    /// and the pointing error from that step on: how well the loop holds the target when the
    /// estimator's own error keeps it from staying below the threshold.
    pub first_within_at: Option<usize>,
    pub holding_mean_px: Option<f64>,
    pub holding_max_px: Option<f64>,
    /// Estimated minus true centre over the steps with a report, px.
    pub estimate_mean_px: Option<f64>,
    pub estimate_max_px: Option<f64>,
    pub latency_median_ms: Option<f64>,
    pub latency_p95_ms: Option<f64>,
    /// Steps whose result did not steer (failed or flagged invalid).
    pub held_steps: usize,
    pub failover_step: Option<usize>,
    /// Steps whose result came over the redundant link.
    pub redundant_steps: usize,
    /// TCs resent and uplinks restarted after the failover.
    pub resent_tcs: u32,
    pub upload_restarts: u32,
    /// The IPU's own view at the end (one-shot HK): active link and link switches.
    pub ipu_active_link: Option<Link>,
    pub ipu_link_switches: Option<u32>,
    /// Steps that started later than the real-time schedule.
    pub late_steps: usize,
    pub wall_s: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct HilReport {
    pub records: Vec<StepRecord>,
    pub summary: HilSummary,
}

/// Seed stream of the attitude disturbance (independent of the scene's streams).
const DISTURBANCE_STREAM: u64 = 0x9111_c0de;

/// Runs the closed loop to the end of the trajectory.
pub async fn run(config: &HilConfig) -> Result<HilReport, HilError> {
    let wall = Instant::now();
    let scene = Arc::new(SceneGenerator::new(config.scene.clone())?);
    let steps = scene.frame_count();
    config.validate(steps)?;
    let camera = config.scene.camera;

    let (ipu, nominal, redundant) = match &config.ipu {
        IpuTarget::InProcess(service) => {
            let ipu = ipu_service::start_ipsw(service)
                .await
                .map_err(HilError::StartIpu)?;
            let (n, r) = (ipu.addrs.nominal, ipu.addrs.redundant);
            (Some(ipu), n, r)
        }
        IpuTarget::Remote { nominal, redundant } => (None, *nominal, *redundant),
    };
    let result = run_loop(config, &scene, steps, camera, nominal, redundant).await;
    if let Some(ipu) = ipu {
        ipu.shutdown();
        ipu.stopped().await;
    }
    let (records, mut summary) = result?;
    summary.wall_s = wall.elapsed().as_secs_f64();
    Ok(HilReport { records, summary })
}

async fn run_loop(
    config: &HilConfig,
    scene: &Arc<SceneGenerator>,
    steps: usize,
    camera: Camera,
    nominal: SocketAddr,
    redundant: SocketAddr,
) -> Result<(Vec<StepRecord>, HilSummary), HilError> {
    let mut links = IpuLinks::connect(
        nominal,
        redundant,
        config.kill_nominal_at.is_some(),
        config.timing,
    )
    .await?;
    let geometry = |k: usize| {
        scene
            .geometry(k)
            .ok_or(HilError::Config(format!("trajectory has no frame {k}")))
    };
    let first = geometry(0)?;
    let mut pointing = Pointing::start(config, &camera, first)?;
    let bar = progress_bar(config.progress, steps);
    let start = tokio::time::Instant::now();
    let mut late_steps = 0;
    let mut records = Vec::with_capacity(steps);

    for k in 0..steps {
        let g = geometry(k)?;
        if config.realtime > 0.0 {
            let due = start + Duration::from_secs_f64((g.time_s - first.time_s) / config.realtime);
            if tokio::time::Instant::now() > due {
                late_steps += 1;
            }
            tokio::time::sleep_until(due).await;
        }
        let here = FrameGeometry {
            index: k,
            time_s: g.time_s,
            camera_position: g.camera_position,
            attitude: pointing.attitude,
            camera,
        };
        let frame = render(scene, here, k).await?;
        let step = measure(config, &mut links, &frame, k).await?;
        let steered = pointing.steer(&camera, &step.measurement, config.controller.gain);
        pointing.disturb(&camera);
        if let Some(next) = scene
            .geometry(k + 1)
            .filter(|_| config.controller.feed_forward)
        {
            pointing.feed_forward(g.camera_position, next.camera_position);
        }
        let truth = &frame.truth;
        let centre = truth.didymos.centre_px;
        records.push(StepRecord {
            step: k,
            time_s: g.time_s,
            range_m: truth.didymos.range_m,
            link: links.active(),
            true_centre: centre,
            measurement: step.measurement,
            steered,
            pointing_error: [centre[0] - camera.cx, centre[1] - camera.cy],
            upload_ms: step.upload.as_secs_f64() * 1e3,
            latency_ms: step.latency.as_secs_f64() * 1e3,
            processing_ms: step.processing_us.map(|us| f64::from(us) / 1e3),
        });
        bar.inc(1);
        let last = records.last().map_or(0.0, StepRecord::pointing_error_px);
        bar.set_message(format!("pointing error {last:.1} px"));
    }
    bar.finish_and_clear();

    let mut summary = summarise(&records, config.converge_px);
    summary.late_steps = late_steps;
    finish(&mut links, steps, &mut summary).await?;
    links.close().await;
    Ok((records, summary))
}

/// The mock GNC's camera pointing: the attitude it commands, and the seeded attitude noise.
struct Pointing {
    attitude: Mat3,
    rng: ChaCha8Rng,
    noise: Option<Normal<f64>>,
}

impl Pointing {
    /// The first frame's attitude, offset as configured.
    fn start(config: &HilConfig, camera: &Camera, first: &FrameGeometry) -> Result<Self, HilError> {
        let attitude = match config.initial_offset_px {
            Some(offset) => {
                controller::offset_attitude(camera, first.attitude, first.camera_position, offset)
            }
            None => first.attitude,
        };
        let noise = (config.controller.disturbance_px > 0.0)
            .then(|| Normal::new(0.0, config.controller.disturbance_px))
            .transpose()
            .map_err(|e| HilError::Config(format!("disturbance: {e}")))?;
        Ok(Self {
            attitude,
            rng: ChaCha8Rng::seed_from_u64(config.scene.seed ^ DISTURBANCE_STREAM),
            noise,
        })
    }

    /// Turns the camera towards a centre the IPU reports valid ([`steers`]); true if it did.
    fn steer(&mut self, camera: &Camera, measurement: &Measurement, gain: f64) -> bool {
        match *measurement {
            Measurement::Report { centre, validity } if steers(validity) => {
                self.attitude = self
                    .attitude
                    .mul(&controller::correction(camera, centre, gain));
                true
            }
            _ => false,
        }
    }

    /// The attitude noise of one step (none when the disturbance is zero).
    fn disturb(&mut self, camera: &Camera) {
        if let Some(noise) = &self.noise {
            let (dx, dy) = (noise.sample(&mut self.rng), noise.sample(&mut self.rng));
            self.attitude = self.attitude.mul(&controller::disturbance(camera, dx, dy));
        }
    }

    /// Follows the spacecraft's motion to the next frame's position.
    fn feed_forward(&mut self, here: Vec3, next: Vec3) {
        self.attitude = controller::feed_forward(here, next).mul(&self.attitude);
    }
}

/// What the IPU said about one frame, and how long it took.
struct StepMeasurement {
    measurement: Measurement,
    processing_us: Option<u32>,
    upload: Duration,
    latency: Duration,
}

/// Uploads `frame` (cutting the nominal link at the configured step), tells the IPU the spin pole
/// if configured, and asks for the centre.
async fn measure(
    config: &HilConfig,
    links: &mut IpuLinks,
    frame: &Frame,
    k: usize,
) -> Result<StepMeasurement, HilError> {
    let truth = &frame.truth;
    let image_id = 1 + (k % 2) as u16;
    let acquisition = CucTime::new(truth.time_s.max(0.0) as u32, 0);
    let cut = config.kill_nominal_at == Some(k);
    let upload = links
        .upload(image_id, &frame.image, acquisition, cut, k)
        .await?;
    if config.tell_pole && config.algorithm == Algorithm::Clamb {
        let pole = truth.didymos_pole_camera();
        let set = ProcessRequest::target_pole([pole.x, pole.y, pole.z].map(|v| v as f32));
        let verification = links.execute(&set, false, k).await?;
        if verification.outcome != Outcome::Completed {
            return Err(HilError::PoleRefused {
                step: k,
                outcome: verification.outcome,
            });
        }
    }
    let sun = truth.sun_camera.map(|v| v as f32);
    let request = match config.algorithm {
        Algorithm::Clamb => ProcessRequest::clamb(image_id, sun),
        Algorithm::CentreOfBrightness => ProcessRequest::cob(image_id, Target::Didymos, sun),
        Algorithm::Klt => unreachable!("refused by HilConfig::validate"),
    };
    let sent = Instant::now();
    let verification = links.execute(&request.telecommand(), false, k).await?;
    let latency = sent.elapsed();
    let (measurement, processing_us) = measurement_of(&verification)?;
    Ok(StepMeasurement {
        measurement,
        processing_us,
        upload,
        latency,
    })
}

/// The end of a run: the IPU's own view of its links (a final HK report) and the client's
/// failover figures go into the summary.
async fn finish(
    links: &mut IpuLinks,
    steps: usize,
    summary: &mut HilSummary,
) -> Result<(), HilError> {
    let hk = links.housekeeping(steps).await?;
    let status = hk.reports.iter().find_map(|tm| match &tm.report {
        TmReport::Housekeeping(s) => Some((s.active_link, s.link_switches)),
        _ => None,
    });
    summary.failover_step = links.failover_step();
    summary.resent_tcs = links.resent();
    summary.upload_restarts = links.restarts();
    summary.ipu_active_link = status.map(|s| s.0);
    summary.ipu_link_switches = status.map(|s| s.1);
    Ok(())
}

/// A centre steers the camera when the IPU calls it a measurement and its correlation passed.
pub fn steers(validity: Validity) -> bool {
    validity.contains(Validity::CENTRE_VALID) && !validity.contains(Validity::LOW_CORRELATION)
}

async fn render(
    scene: &Arc<SceneGenerator>,
    geometry: FrameGeometry,
    step: usize,
) -> Result<Frame, HilError> {
    let scene = Arc::clone(scene);
    tokio::task::spawn_blocking(move || scene.render_geometry(&geometry))
        .await
        .map_err(|e| HilError::Render {
            step,
            reason: e.to_string(),
        })?
        .map_err(HilError::from)
}

fn measurement_of(v: &ipu_client::Verification) -> Result<(Measurement, Option<u32>), HilError> {
    let notice = match &v.outcome {
        Outcome::Completed => None,
        Outcome::Rejected(n) | Outcome::StartFailed(n) | Outcome::Failed(n) => Some(*n),
    };
    if let Some(notice) = notice {
        return Ok((Measurement::Failed(notice), None));
    }
    let found = v.reports.iter().find_map(|tm| match &tm.report {
        TmReport::Clamb(r) => Some((r.centre, r.validity, r.processing_time_us)),
        TmReport::CentreOfBrightness(r) => Some((r.centre, r.validity, r.processing_time_us)),
        _ => None,
    });
    let (centre, validity, us) = found.ok_or(HilError::Client(ClientError::MissingReport(
        pus::ids::MessageType::CLAMB_REPORT,
    )))?;
    Ok((
        Measurement::Report {
            centre: centre.map(f64::from),
            validity,
        },
        Some(us),
    ))
}

/// The summary figures of a run (links and wall time filled in by the caller).
pub fn summarise(records: &[StepRecord], converge_px: f64) -> HilSummary {
    let errors: Vec<f64> = records.iter().map(StepRecord::pointing_error_px).collect();
    let converged_at = (0..errors.len()).find(|&k| errors[k..].iter().all(|&e| e < converge_px));
    let steady = converged_at.map(|k| &errors[k..]);
    let first_within_at = errors.iter().position(|&e| e < converge_px);
    let holding = first_within_at.map(|k| &errors[k..]);
    let estimates: Vec<f64> = records
        .iter()
        .filter_map(StepRecord::estimate_error_px)
        .collect();
    let mut latencies: Vec<f64> = records
        .iter()
        .filter(|r| r.estimated_centre().is_some())
        .map(|r| r.latency_ms)
        .collect();
    latencies.sort_by(f64::total_cmp);
    HilSummary {
        steps: records.len(),
        initial_error_px: errors.first().copied().unwrap_or(f64::NAN),
        converged_at,
        converge_px,
        steady_mean_px: steady.map(mean),
        steady_max_px: steady.map(max),
        first_within_at,
        holding_mean_px: holding.map(mean),
        holding_max_px: holding.map(max),
        estimate_mean_px: (!estimates.is_empty()).then(|| mean(&estimates)),
        estimate_max_px: (!estimates.is_empty()).then(|| max(&estimates)),
        latency_median_ms: percentile(&latencies, 0.5),
        latency_p95_ms: percentile(&latencies, 0.95),
        held_steps: records.iter().filter(|r| !r.steered).count(),
        failover_step: None,
        redundant_steps: records.iter().filter(|r| r.link == Link::Redundant).count(),
        resent_tcs: 0,
        upload_restarts: 0,
        ipu_active_link: None,
        ipu_link_switches: None,
        late_steps: 0,
        wall_s: 0.0,
    }
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn progress_bar(visible: bool, steps: usize) -> indicatif::ProgressBar {
    if !visible {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(steps as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "hil [{elapsed_precise}] {wide_bar} {pos}/{len} (eta {eta}) {msg}",
        )
        .expect("a valid template"),
    );
    bar
}

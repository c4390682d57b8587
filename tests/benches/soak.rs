//! Soak of the IPU (issue 16): mixed traffic on both links at once for a fixed time (pings,
//! 20,1 parameter reports, 3,27 housekeeping, image uploads in ST[13] parts, each followed by a
//! CLAMB or centre-of-brightness request on it), then checks:
//!
//! - exactly-once verification: every TC gets one acceptance and one completion report (and a
//!   process-image one start report), each request its one reply (17,2, 20,2, 3,25, 220,x),
//!   nothing fails and no verification report names a request that has already ended;
//! - the TM sequence counts the two links received together are contiguous from the first TM
//!   of the IPU, each exactly once, through every 14-bit wrap;
//! - resident memory (this process: IPU and clients) does not grow after the warm-up.
//!
//! The clients read every TM as it comes off the socket (no deduplication, unlike `IpuClient`)
//! and keep no per-request history, so that their own memory stays flat.
//!
//! Run: `cargo bench -p ipu-tests --bench soak` (two minutes; `IPU_SOAK_SECS=N` for N seconds).
//! Built as a test (`cargo test --benches`), it runs for 3 s. It prints its figures and panics
//! if a check fails.

use std::collections::{BTreeSet, HashMap};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

#[path = "../tests/common/mod.rs"]
mod common;

use clamb_core::GrayImage;
use ipu_client::image_parts;
use ipu_service::ServiceConfig;
use pus::ids::{Algorithm, Target};
use pus::packet::{MAX_SEQUENCE_COUNT, RequestId};
use pus::tc::{TcBuilder, Telecommand};
use pus::time::CucTime;
use pus::tm::{TmReport, parse_tm};
use transport::client::{ClientConfig, SpwClient};

/// TCs in flight per link.
const WINDOW: usize = 32;
/// How long a client waits for the next TM before it declares a report lost.
const PATIENCE: Duration = Duration::from_secs(30);
/// An upload and its process request start every this many TCs on a link.
const UPLOAD_EVERY: u64 = 400;
const PARAMETERS_EVERY: u64 = 50;
const HK_EVERY: u64 = 200;
/// Part length of the uploads (a 128 x 128 8-bit record: five parts).
const PART_LEN: usize = 4_000;
/// Resident memory is sampled this often.
const RSS_PERIOD: Duration = Duration::from_millis(500);

const COUNTS: u64 = MAX_SEQUENCE_COUNT as u64 + 1;

/// The TM sequence counts of both links: all counts below `next` were received once, `ahead`
/// holds those received beyond a gap (the other link's share not read yet).
#[derive(Debug, Default)]
struct Sequence {
    next: u64,
    ahead: BTreeSet<u64>,
    duplicates: u64,
}

impl Sequence {
    fn admit(&mut self, count: u64) {
        if count < self.next || !self.ahead.insert(count) {
            self.duplicates += 1;
            return;
        }
        while self.ahead.remove(&self.next) {
            self.next += 1;
        }
    }
}

/// One link's position in the count space: its counts rise (mod 2^14) in the order it gets
/// them, which unwraps them as long as the other link does not take 2^14 TM in between.
#[derive(Debug, Default)]
struct Unwrap {
    last: Option<u64>,
}

impl Unwrap {
    fn unwrap(&mut self, raw: u16) -> u64 {
        let raw = u64::from(raw);
        let count = match self.last {
            // The IPU's first TM on a fresh start: counts from 0.
            None => raw,
            Some(last) => last + (raw + COUNTS - last % COUNTS) % COUNTS,
        };
        self.last = Some(count);
        count
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Ping,
    Parameters,
    Housekeeping,
    Part,
    Process,
}

/// A TC in flight: what it is and the verification it got so far.
#[derive(Debug)]
struct InFlight {
    kind: Kind,
    accepted: u32,
    started: u32,
}

/// What a link sent and got.
#[derive(Debug, Default)]
struct Tally {
    tcs: u64,
    tms: u64,
    pings: u64,
    parameters: u64,
    housekeeping: u64,
    parts: u64,
    processes: u64,
    alive: u64,
    parameter_reports: u64,
    hk_reports: u64,
    results: u64,
    events: u64,
    /// What went wrong (the first few kept).
    faults: Vec<String>,
    fault_count: u64,
}

impl Tally {
    fn fault(&mut self, what: String) {
        self.fault_count += 1;
        if self.faults.len() < 10 {
            self.faults.push(what);
        }
    }
}

/// One link's client and its traffic script.
struct Driver {
    name: &'static str,
    spw: SpwClient,
    source_id: u16,
    seq: u16,
    unwrap: Unwrap,
    in_flight: HashMap<RequestId, InFlight>,
    tally: Tally,
    sequence: Arc<Mutex<Sequence>>,
    /// The two image IDs this link uploads to, in turn.
    image_ids: [u16; 2],
    image: GrayImage,
    sun: [f32; 3],
    uploads: u64,
    /// The parts of the upload under way, and then its process request.
    script: Vec<Telecommand>,
    process_in_flight: bool,
}

impl Driver {
    async fn connect(
        name: &'static str,
        addr: std::net::SocketAddr,
        source_id: u16,
        image_ids: [u16; 2],
        sequence: Arc<Mutex<Sequence>>,
    ) -> Self {
        let spw = SpwClient::connect(addr, ClientConfig::default())
            .await
            .expect("link connects");
        let sun = common::sun_at(40.0, 20.0);
        Self {
            name,
            spw,
            source_id,
            seq: 0,
            unwrap: Unwrap::default(),
            in_flight: HashMap::new(),
            tally: Tally::default(),
            sequence,
            image_ids,
            image: common::lambert_sphere(128, 128, 64.0, 60.0, 40.0, sun, 220.0),
            sun: common::sun_f32(sun),
            uploads: 0,
            script: Vec::new(),
            process_in_flight: false,
        }
    }

    /// The next TC of the mix, or `None` while the next one must wait (a process request behind
    /// the one running).
    fn next_tc(&mut self) -> Option<(Kind, Telecommand)> {
        if let Some(command) = self.script.first() {
            let kind = if matches!(command, Telecommand::ProcessImage { .. }) {
                Kind::Process
            } else {
                Kind::Part
            };
            if kind == Kind::Process && self.process_in_flight {
                return None;
            }
            return Some((kind, self.script.remove(0)));
        }
        let n = self.tally.tcs;
        if n.is_multiple_of(UPLOAD_EVERY) && !self.process_in_flight {
            self.start_upload();
            return self.next_tc();
        }
        Some(if n.is_multiple_of(HK_EVERY) {
            let structure_ids = vec![pus::ids::HK_STRUCTURE_IPU_STATUS];
            (Kind::Housekeeping, Telecommand::HkOneShot { structure_ids })
        } else if n.is_multiple_of(PARAMETERS_EVERY) {
            let ids = Vec::new(); // every parameter
            (Kind::Parameters, Telecommand::ReportParameters { ids })
        } else {
            (Kind::Ping, Telecommand::Ping)
        })
    }

    /// Queues an upload to the next of this link's image IDs, then a CLAMB or centre-of-brightness
    /// request on it (in turn).
    fn start_upload(&mut self) {
        let image_id = self.image_ids[(self.uploads % 2) as usize];
        let algorithm = if self.uploads % 4 < 2 {
            Algorithm::Clamb
        } else {
            Algorithm::CentreOfBrightness
        };
        self.uploads += 1;
        self.script = image_parts(image_id, &self.image, CucTime::new(0, 0), PART_LEN)
            .expect("a valid record");
        self.script.push(Telecommand::ProcessImage {
            image_id,
            algorithm,
            target: Target::Didymos,
            sun: self.sun,
            reference_image_id: 0,
        });
    }

    async fn send(&mut self, kind: Kind, command: &Telecommand) {
        let packet = TcBuilder::new(self.seq, self.source_id)
            .build(command)
            .expect("a valid TC");
        self.seq = (self.seq + 1) & MAX_SEQUENCE_COUNT;
        let request_id = RequestId([packet[0], packet[1], packet[2], packet[3]]);
        let fresh = InFlight {
            kind,
            accepted: 0,
            started: 0,
        };
        if self.in_flight.insert(request_id, fresh).is_some() {
            self.tally
                .fault(format!("request ID {request_id:?} reused in flight"));
        }
        self.spw.feed_packet(&packet).await.expect("TC sent");
        self.tally.tcs += 1;
        let counter = match kind {
            Kind::Ping => &mut self.tally.pings,
            Kind::Parameters => &mut self.tally.parameters,
            Kind::Housekeeping => &mut self.tally.housekeeping,
            Kind::Part => &mut self.tally.parts,
            Kind::Process => {
                self.process_in_flight = true;
                &mut self.tally.processes
            }
        };
        *counter += 1;
    }

    /// Reads one TM and accounts for it.
    async fn receive(&mut self) {
        let bytes = match tokio::time::timeout(PATIENCE, self.spw.recv_packet()).await {
            Ok(Ok(bytes)) => bytes,
            Ok(Err(e)) => panic!("{}: link lost: {e}", self.name),
            Err(_) => panic!(
                "{}: no TM for {PATIENCE:?} with {} TCs in flight",
                self.name,
                self.in_flight.len()
            ),
        };
        let tm = match parse_tm(&bytes) {
            Ok(tm) => tm,
            Err(e) => return self.tally.fault(format!("TM that does not parse: {e:?}")),
        };
        self.tally.tms += 1;
        let count = self.unwrap.unwrap(tm.header.sequence_count);
        self.sequence.lock().expect("sequence lock").admit(count);
        match tm.report {
            TmReport::AcceptanceSuccess { request_id } => self.step(request_id, |f| {
                f.accepted += 1;
                f.accepted == 1
            }),
            TmReport::StartSuccess { request_id } => self.step(request_id, |f| {
                f.started += 1;
                f.kind == Kind::Process && f.started == 1 && f.accepted == 1
            }),
            TmReport::CompletionSuccess { request_id } => self.complete(request_id),
            TmReport::AcceptanceFailure { request_id, notice }
            | TmReport::StartFailure { request_id, notice }
            | TmReport::CompletionFailure { request_id, notice } => {
                self.end(request_id);
                self.tally
                    .fault(format!("{}: {request_id:?} failed: {notice}", self.name));
            }
            TmReport::AliveReport => self.tally.alive += 1,
            TmReport::ParameterReport(_) => self.tally.parameter_reports += 1,
            TmReport::Housekeeping(_) => self.tally.hk_reports += 1,
            TmReport::Clamb(_) | TmReport::CentreOfBrightness(_) => self.tally.results += 1,
            TmReport::Event(_) if tm.header.destination_id == 0 => self.tally.events += 1,
            ref other => self
                .tally
                .fault(format!("{}: unexpected TM {other:?}", self.name)),
        }
    }

    /// A verification step of a request in flight; `ok` says whether it is its first of its kind.
    fn step(&mut self, request_id: RequestId, ok: impl FnOnce(&mut InFlight) -> bool) {
        let Some(flight) = self.in_flight.get_mut(&request_id) else {
            return self.stray(request_id);
        };
        if !ok(flight) {
            let what = format!("{}: {request_id:?} out of order: {flight:?}", self.name);
            self.tally.fault(what);
        }
    }

    fn complete(&mut self, request_id: RequestId) {
        let Some(flight) = self.end(request_id) else {
            return;
        };
        let started = if flight.kind == Kind::Process { 1 } else { 0 };
        if (flight.accepted, flight.started) != (1, started) {
            let what = format!("{}: {request_id:?} completed after {flight:?}", self.name);
            self.tally.fault(what);
        }
    }

    /// The request's final report: it is no longer in flight.
    fn end(&mut self, request_id: RequestId) -> Option<InFlight> {
        let Some(flight) = self.in_flight.remove(&request_id) else {
            self.stray(request_id);
            return None;
        };
        if flight.kind == Kind::Process {
            self.process_in_flight = false;
        }
        Some(flight)
    }

    fn stray(&mut self, request_id: RequestId) {
        let what = format!("{}: report for {request_id:?}, not in flight", self.name);
        self.tally.fault(what);
    }

    /// The mix until `end`, then every TC in flight to its end.
    async fn run(mut self, end: Instant) -> Self {
        // An upload under way is finished (and its request sent) after the end.
        let sending = |d: &Self| Instant::now() < end || !d.script.is_empty();
        loop {
            let mut fed = false;
            while self.in_flight.len() < WINDOW && sending(&self) {
                let Some((kind, command)) = self.next_tc() else {
                    break;
                };
                self.send(kind, &command).await;
                fed = true;
            }
            if fed {
                self.spw.flush().await.expect("TCs sent");
            }
            if !sending(&self) && self.in_flight.is_empty() {
                return self;
            }
            self.receive().await;
        }
    }

    /// A last ping, read to its 1,7: every TM the IPU queued for this link before it is in.
    async fn marker(&mut self) {
        self.send(Kind::Ping, &Telecommand::Ping).await;
        self.spw.flush().await.expect("marker sent");
        while !self.in_flight.is_empty() {
            self.receive().await;
        }
    }
}

/// Resident memory of this process, bytes (VmRSS of /proc/self/status).
fn resident() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let kib = status
        .lines()
        .find_map(|line| line.strip_prefix("VmRSS:"))
        .and_then(|rest| rest.trim().strip_suffix("kB"))
        .and_then(|kib| kib.trim().parse::<u64>().ok())
        .expect("a VmRSS line in kB");
    kib * 1024
}

fn duration() -> Duration {
    let as_bench = std::env::args().any(|arg| arg == "--bench");
    let secs = match std::env::var("IPU_SOAK_SECS") {
        Ok(secs) => secs
            .parse::<u64>()
            .unwrap_or_else(|_| panic!("IPU_SOAK_SECS={secs}: whole seconds expected")),
        Err(_) if as_bench => 120,
        Err(_) => 3,
    };
    Duration::from_secs(secs.max(1))
}

/// Resident memory over the run: the warm-up (a sixth of the run, at least `MIN_WARM_UP`: the
/// packet store, the queues and the allocator's arenas fill in it), then the mean of the first
/// and of the last quarter of the samples after it. Their difference is the growth; the samples
/// swing by about 0.5 MiB either way on a plateau, which a mean of many samples evens out.
struct Rss {
    warm_up: Duration,
    /// The means of the first and last quarters after the warm-up, if the run was long enough.
    quarters: Option<(f64, f64)>,
    peak: u64,
}

/// Shortest warm-up.
const MIN_WARM_UP: Duration = Duration::from_secs(5);
/// Growth of the mean resident memory from the first to the last quarter after the warm-up that
/// counts as growing: 1 MiB, which a leak of one octet per TC passes within 20 s at 50 000 TCs/s.
const RSS_GROWTH_ALLOWED: f64 = 1.0;

impl Rss {
    fn of(samples: &[(Duration, u64)], elapsed: Duration) -> Self {
        let warm_up = (elapsed / 6).max(MIN_WARM_UP);
        let after: Vec<f64> = samples
            .iter()
            .filter(|(at, _)| *at > warm_up)
            .map(|(_, rss)| mib(*rss))
            .collect();
        let quarter = after.len() / 4;
        let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
        Self {
            warm_up,
            quarters: (quarter >= 2).then(|| {
                (
                    mean(&after[..quarter]),
                    mean(&after[after.len() - quarter..]),
                )
            }),
            peak: samples.iter().map(|(_, rss)| *rss).max().unwrap_or(0),
        }
    }

    /// MiB from the first quarter after the warm-up to the last.
    fn growth(&self) -> Option<f64> {
        self.quarters.map(|(first, last)| last - first)
    }
}

impl std::fmt::Display for Rss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let warm_up = self.warm_up.as_secs_f64();
        match self.quarters {
            Some((first, last)) => write!(
                f,
                "RSS after a {warm_up:.0} s warm-up: {first:.2} MiB mean in the first quarter, \
                 {last:.2} MiB in the last ({:+.2} MiB), peak {:.2} MiB",
                last - first,
                mib(self.peak)
            ),
            None => write!(
                f,
                "RSS peak {:.2} MiB (run too short to judge growth after a {warm_up:.0} s warm-up)",
                mib(self.peak)
            ),
        }
    }
}

fn mib(bytes: u64) -> f64 {
    bytes as f64 / f64::from(1 << 20)
}

fn main() {
    let duration = duration();
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    runtime.block_on(soak(duration));
}

async fn soak(duration: Duration) {
    let mut config = ServiceConfig::ephemeral();
    // Periodic HK would come after the last marker; 3,27 stands for it in the mix.
    config.timing.hk_enabled = false;
    let ipu = ipu_service::start_ipsw(&config).await.expect("IPU starts");
    let sequence = Arc::new(Mutex::new(Sequence::default()));
    let a = Driver::connect("nominal", ipu.addrs.nominal, 1, [1, 2], sequence.clone()).await;
    let b = Driver::connect(
        "redundant",
        ipu.addrs.redundant,
        2,
        [3, 4],
        sequence.clone(),
    )
    .await;

    let start = Instant::now();
    let done = Arc::new(AtomicBool::new(false));
    let sampler = tokio::spawn({
        let done = done.clone();
        async move {
            let mut samples = Vec::new();
            while !done.load(Ordering::Relaxed) {
                samples.push((start.elapsed(), resident()));
                tokio::time::sleep(RSS_PERIOD).await;
            }
            samples
        }
    });
    let end = start + duration;
    let (a, b) = tokio::join!(tokio::spawn(a.run(end)), tokio::spawn(b.run(end)));
    let (mut a, mut b) = (a.expect("nominal driver"), b.expect("redundant driver"));
    let elapsed = start.elapsed();
    done.store(true, Ordering::Relaxed);
    let samples = sampler.await.expect("sampler");
    // In turn, after both have stopped: the last TM the other link's TCs raised is in too.
    a.marker().await;
    b.marker().await;
    ipu.shutdown();
    ipu.stopped().await;

    let sequence = sequence.lock().expect("sequence lock");
    let tms = a.tally.tms + b.tally.tms;
    let tcs = a.tally.tcs + b.tally.tcs;
    let rss = Rss::of(&samples, elapsed);
    for d in [&a, &b] {
        let t = &d.tally;
        println!(
            "{}: {} TCs ({} pings, {} 20,1, {} 3,27, {} upload parts, {} process-image), {} TM \
             ({} 17,2, {} 20,2, {} 3,25, {} 220,x, {} events)",
            d.name,
            t.tcs,
            t.pings,
            t.parameters,
            t.housekeeping,
            t.parts,
            t.processes,
            t.tms,
            t.alive,
            t.parameter_reports,
            t.hk_reports,
            t.results,
            t.events,
        );
    }
    println!(
        "soak {:.1} s: {tcs} TCs ({:.0}/s), {tms} TM, sequence counts 0..{} contiguous: {} \
         ({} gaps left, {} duplicates, {} wraps); {rss}",
        elapsed.as_secs_f64(),
        tcs as f64 / elapsed.as_secs_f64(),
        sequence.next,
        sequence.ahead.is_empty() && sequence.duplicates == 0,
        sequence.ahead.len(),
        sequence.duplicates,
        sequence.next / COUNTS,
    );

    let mut faults = Vec::new();
    for d in [&a, &b] {
        let t = &d.tally;
        if t.fault_count > 0 {
            faults.push(format!(
                "{}: {} faults: {:?}",
                d.name, t.fault_count, t.faults
            ));
        }
        // Each request's one reply.
        let replies = [
            ("17,2", t.alive, t.pings),
            ("20,2", t.parameter_reports, t.parameters),
            ("3,25", t.hk_reports, t.housekeeping),
            ("220,x", t.results, t.processes),
        ];
        for (name, got, asked) in replies {
            if got != asked {
                faults.push(format!("{}: {got} {name} for {asked} requests", d.name));
            }
        }
    }
    if !sequence.ahead.is_empty() || sequence.duplicates > 0 {
        let first_gap = sequence.next;
        faults.push(format!(
            "sequence counts: gap at {first_gap}, {} received beyond it, {} duplicates",
            sequence.ahead.len(),
            sequence.duplicates
        ));
    }
    if sequence.next != tms {
        faults.push(format!("{tms} TM received, counts up to {}", sequence.next));
    }
    if let Some(growth) = rss.growth()
        && growth > RSS_GROWTH_ALLOWED
    {
        faults.push(format!("RSS grew after the warm-up: {rss}"));
    }
    assert!(faults.is_empty(), "soak failed: {faults:#?}");
}

//! Load: 10 000 pings and 200 image requests from clients on both links at once. Every TC gets
//! exactly one acceptance and exactly one completion; no TM is lost or duplicated; the IPU still
//! answers afterwards.

mod common;

use std::collections::HashMap;

use common::*;
use ipu_client::{IpuClient, ProcessRequest};
use pus::packet::RequestId;
use pus::tc::Telecommand;
use pus::tm::{ParsedTm, TmReport};

const PINGS_PER_LINK: usize = 5_000;
const REQUESTS_PER_LINK: usize = 100;
/// TCs in flight per client: enough to keep the IPU busy, within the inbound queue.
const WINDOW: usize = 64;

#[derive(Default, Debug)]
struct Tally {
    acceptances: u32,
    starts: u32,
    completions: u32,
    failures: u32,
    alive: u32,
    clamb_reports: u32,
}

/// Sends the pings with at most `WINDOW` TCs outstanding, and the process requests one at a time
/// among them (so the processing queue never fills: every image request must run), and tallies
/// every TM that comes back.
async fn drive(
    obc: &mut IpuClient,
    pings: usize,
    processes: Vec<Telecommand>,
) -> (HashMap<RequestId, Tally>, Tally) {
    let mut per_request: HashMap<RequestId, Tally> = HashMap::new();
    let mut answers = Tally::default();
    let total = pings + processes.len();
    let (mut pings_sent, mut completed, mut outstanding) = (0, 0, 0);
    let mut processes = processes.into_iter().peekable();
    let mut process_running: Option<RequestId> = None;
    while completed < total {
        while outstanding < WINDOW {
            let command = if process_running.is_none() && processes.peek().is_some() {
                processes.next().unwrap()
            } else if pings_sent < pings {
                pings_sent += 1;
                Telecommand::Ping
            } else {
                break;
            };
            let is_process = command != Telecommand::Ping;
            let request = obc.send(&command).await.unwrap();
            assert!(
                per_request.insert(request, Tally::default()).is_none(),
                "request IDs unique"
            );
            if is_process {
                process_running = Some(request);
            }
            outstanding += 1;
        }
        let tm: ParsedTm = obc.wait_for(WAIT, |_| true).await.unwrap();
        let mut finish = |request_id: RequestId| {
            outstanding -= 1;
            completed += 1;
            if process_running == Some(request_id) {
                process_running = None;
            }
        };
        match tm.report {
            TmReport::AcceptanceSuccess { request_id } => {
                per_request.get_mut(&request_id).unwrap().acceptances += 1
            }
            TmReport::StartSuccess { request_id } => {
                per_request.get_mut(&request_id).unwrap().starts += 1
            }
            TmReport::CompletionSuccess { request_id } => {
                per_request.get_mut(&request_id).unwrap().completions += 1;
                finish(request_id);
            }
            TmReport::AcceptanceFailure { request_id, .. }
            | TmReport::StartFailure { request_id, .. }
            | TmReport::CompletionFailure { request_id, .. } => {
                per_request.get_mut(&request_id).unwrap().failures += 1;
                finish(request_id);
            }
            TmReport::AliveReport => answers.alive += 1,
            TmReport::Clamb(_) => answers.clamb_reports += 1,
            // Link events of the other client's connection are unsolicited and expected.
            TmReport::Event(_) if tm.header.destination_id == 0 => {}
            ref other => panic!("unexpected TM under load: {other:?}"),
        }
    }
    (per_request, answers)
}

async fn run_link(mut obc: IpuClient, image_id: u16, sun: [f32; 3]) -> (usize, usize) {
    let processes = vec![ProcessRequest::clamb(image_id, sun).telecommand(); REQUESTS_PER_LINK];
    let (per_request, answers) = drive(&mut obc, PINGS_PER_LINK, processes).await;
    assert_eq!(per_request.len(), PINGS_PER_LINK + REQUESTS_PER_LINK);
    for (request, t) in &per_request {
        assert_eq!(
            (t.acceptances, t.completions, t.failures),
            (1, 1, 0),
            "request {request:?}: {t:?}"
        );
    }
    assert_eq!(answers.alive as usize, PINGS_PER_LINK, "one 17,2 per ping");
    let done = answers.clamb_reports as usize;
    assert_eq!(
        done, REQUESTS_PER_LINK,
        "each image request ends with one 220,1"
    );
    // Nothing else is left for this client (only unsolicited events): what comes before a
    // marker sent now. Every request it sent has ended, so the worker owes it nothing.
    let rest = until_marker(&mut obc).await;
    assert!(
        rest.iter()
            .all(|tm| matches!(tm.report, TmReport::Event(_)) && tm.header.destination_id == 0),
        "{rest:?}"
    );
    // An orderly close, complete before the next connection to this link: a client dropped
    // without one may still look live to the IPU, which then refuses the newcomer (ICD 1.1).
    obc.close().await;
    (PINGS_PER_LINK, done)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ten_thousand_pings_and_two_hundred_images_on_both_links() {
    let mut config = quiet_config();
    config.storage.queue_depth = 16;
    let ipu = start_ipu_with(config).await;
    let sun = sun_at(75.0, 60.0);
    let image = lambert_sphere(256, 256, 120.0, 130.0, 60.0, sun, 200.0);
    let mut a = nominal(&ipu).await;
    let mut b = redundant(&ipu).await;
    a.upload_image(1, &image).await.unwrap();
    b.upload_image(2, &image).await.unwrap();
    let (ra, rb) = tokio::join!(run_link(a, 1, sun_f32(sun)), run_link(b, 2, sun_f32(sun)));
    assert_eq!(ra.0 + rb.0, 10_000);
    assert_eq!(ra.1 + rb.1, 200);
    let mut after = nominal(&ipu).await;
    after.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

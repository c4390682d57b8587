//! Shared pieces of the black-box tests: an IPU on 127.0.0.1:0, clients on its links, and an
//! analytic Lambert-sphere scene with known geometry (rendered here, independent of clamb-core).

#![allow(dead_code)] // each test binary uses a different subset

use std::time::Duration;

use clamb_core::GrayImage;
use ipu_client::IpuClient;
use ipu_service::{RunningIpu, ServiceConfig};
use pus::tc::Telecommand;
use pus::tm::{ParsedTm, TmReport};

pub const WAIT: Duration = Duration::from_secs(30);

/// An IPU on ephemeral ports with periodic HK off (so the TM of a test is exactly its own).
pub async fn start_ipu() -> RunningIpu {
    start_ipu_with(quiet_config()).await
}

pub fn quiet_config() -> ServiceConfig {
    let mut config = ServiceConfig::ephemeral();
    config.timing.hk_enabled = false;
    config
}

pub async fn start_ipu_with(config: ServiceConfig) -> RunningIpu {
    ipu_service::start_ipsw(&config)
        .await
        .expect("IPU binds its listeners")
}

pub async fn nominal(ipu: &RunningIpu) -> IpuClient {
    connect(ipu.addrs.nominal).await
}

pub async fn redundant(ipu: &RunningIpu) -> IpuClient {
    connect(ipu.addrs.redundant).await
}

pub async fn connect(addr: std::net::SocketAddr) -> IpuClient {
    let mut client = IpuClient::connect(addr).await.expect("link connects");
    // The link-up and service events are unsolicited: wait until the link is served.
    client.ping().await.expect("the IPU answers a ping");
    client.drain_pending();
    client
}

/// Runs `command` to its end and returns its verification; panics unless it completed.
pub async fn execute_ok(
    obc: &mut IpuClient,
    command: &pus::tc::Telecommand,
) -> ipu_client::Verification {
    obc.execute(command, WAIT)
        .await
        .expect("the IPU answers")
        .into_result()
        .unwrap_or_else(|e| panic!("{} did not complete: {e}", command.message_type()))
}

/// A Lambertian sphere of `radius` px centred at (`cx`, `cy`) lit from `sun` (unit vector from the
/// body to the Sun, camera frame), `peak` DN at normal incidence, 4 x 4 supersampled, on a black sky.
pub fn lambert_sphere(
    width: usize,
    height: usize,
    cx: f64,
    cy: f64,
    radius: f64,
    sun: [f64; 3],
    peak: f64,
) -> GrayImage {
    const SS: usize = 4;
    let mut pixels = vec![0u16; width * height];
    // Samples reach 3/8 px from a pixel's centre: pixels a whole pixel beyond the disc stay 0,
    // so only the disc's bounding box is rendered (large images cost no more than small ones).
    let span = |centre: f64, len: usize| {
        let lo = (centre - radius - 1.0).floor().max(0.0) as usize;
        let hi = ((centre + radius + 1.0).ceil().max(0.0) as usize).min(len);
        lo.min(hi)..hi
    };
    for y in span(cy, height) {
        for x in span(cx, width) {
            let mut sum = 0.0;
            for sy in 0..SS {
                for sx in 0..SS {
                    let u = (x as f64 - 0.5 + (sx as f64 + 0.5) / SS as f64 - cx) / radius;
                    let v = (y as f64 - 0.5 + (sy as f64 + 0.5) / SS as f64 - cy) / radius;
                    let rr = u * u + v * v;
                    if rr < 1.0 {
                        // Surface normal of the visible hemisphere (z towards the camera is -z).
                        let n = [u, v, -(1.0 - rr).sqrt()];
                        let cos = n[0] * sun[0] + n[1] * sun[1] + n[2] * sun[2];
                        sum += cos.max(0.0);
                    }
                }
            }
            let value = peak * sum / (SS * SS) as f64;
            pixels[y * width + x] = value.round().clamp(0.0, 255.0) as u16;
        }
    }
    GrayImage::new(width, height, clamb_core::BitDepth::Eight, pixels).unwrap()
}

/// A unit sun vector at `phase_deg` from the line of sight, towards image azimuth `azimuth_deg`
/// (0 = +x, 90 = +y).
pub fn sun_at(phase_deg: f64, azimuth_deg: f64) -> [f64; 3] {
    let (p, a) = (phase_deg.to_radians(), azimuth_deg.to_radians());
    // The camera looks along +z; the direction to the camera from the body is -z.
    [p.sin() * a.cos(), p.sin() * a.sin(), -p.cos()]
}

pub fn sun_f32(sun: [f64; 3]) -> [f32; 3] {
    sun.map(|v| v as f32)
}

/// Every TM that arrives before the 1,7 of a ping sent now (the marker), the marker's own
/// reports excluded, and what was pending before it.
///
/// This proves that nothing else comes for the TCs sent on this link before the marker: the IPU
/// handles a link's TCs one at a time and in order (the link's reader hands each complete packet
/// to the core's one inbound channel and waits for it to be taken, `transport::links::deliver`;
/// the core handles one TC at a time, `Core::on_packet`), and a TC's handler queues all its TM
/// before the next TC is taken (`TmSender::send` never blocks; each port's queue is FIFO). The
/// unsolicited TM a TC raises (events, the 13,16 of a dropped transfer) follows the link of the
/// last valid TC, so it comes before the marker too while this client is the only one sending.
/// What the processing worker reports later (220,x, 1,7 of a process-image) is not covered.
///
/// The marker takes the client's next sequence count: packets built elsewhere must not reuse the
/// client's counts (their request IDs would be taken for the marker's).
pub async fn until_marker(obc: &mut IpuClient) -> Vec<ParsedTm> {
    let marker = obc.send(&Telecommand::Ping).await.expect("marker sent");
    let mut before = obc.drain_pending();
    // The marker's 17,2 is the TM right after its 1,1 (the core sends a ping's three reports
    // in one go).
    let mut accepted = false;
    loop {
        let tm = obc
            .wait_for(WAIT, |_| true)
            .await
            .expect("the marker's 1,7");
        match tm.report {
            TmReport::CompletionSuccess { request_id } if request_id == marker => return before,
            TmReport::AcceptanceSuccess { request_id } if request_id == marker => accepted = true,
            TmReport::AliveReport if accepted => accepted = false,
            _ => before.push(tm),
        }
    }
}

/// The 220,1 of a list of TM, if there is one.
pub fn clamb_report(tms: &[ParsedTm]) -> Option<pus::tm::ClambReport> {
    tms.iter().find_map(|tm| match tm.report {
        TmReport::Clamb(r) => Some(r),
        _ => None,
    })
}

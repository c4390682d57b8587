//! `ipu demo`: the main job on built-in defaults. Starts an IPU in this process (both SpaceWire
//! links on 127.0.0.1, free ports), renders frames of the paper's close fly-by with their truth,
//! and acts as the OBC: pings, uploads each frame in large-packet parts over the nominal link,
//! tells the IPU Didymos' spin pole (20,3, as the GNC knows it from its attitude and the
//! ephemeris), asks for CLAMB with the frame's sun vector, and prints each 220,1 beside the truth.
//! It ends with a one-shot housekeeping report.

use std::time::Instant;

use anyhow::{Context, bail};
use ipu_service::ServiceConfig;
use pus::tc::Telecommand;
use pus::tm::TmReport;

use super::common::Completion;
use ipu_client::{DEFAULT_TIMEOUT, IpuClient, ProcessRequest};
use ipu_scene::{SceneConfig, SceneGenerator};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Fly-by frames to process, spread evenly over the 100-frame scenario.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u16).range(1..=100))]
    pub frames: u16,
}

pub fn run(args: Args) -> anyhow::Result<Completion> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(demo(args))?;
    Ok(Completion::Done)
}

async fn demo(args: Args) -> anyhow::Result<()> {
    let mut config = ServiceConfig::ephemeral();
    config.timing.hk_enabled = false;
    let ipu = ipu_service::start_ipsw(&config)
        .await
        .context("starting the IPU")?;
    println!(
        "IPU up: nominal link {}, redundant link {} (SpaceWire over TCP, PUS-C, APID 0x065)",
        ipu.addrs.nominal, ipu.addrs.redundant
    );

    let scene = SceneGenerator::new(SceneConfig::default()).context("building the fly-by scene")?;
    let total = scene.frame_count();
    let mut obc = IpuClient::connect(ipu.addrs.nominal).await?;
    let ping = obc.ping().await?;
    println!(
        "ping: 17,1 -> 1,1 17,2 1,7 in {:.2} ms",
        ping.as_secs_f64() * 1e3
    );
    println!(
        "\nCLAMB on the close fly-by ({} of {total} frames, 1020 x 1020 8-bit, sun vector and spin \
         pole from the scenario):\n",
        args.frames
    );
    println!(
        "{:>5} {:>8} {:>6} | {:>17} {:>17} {:>7} {:>11} | {:>13} | {:>15} | {:>6} {:>8} {:>8}",
        "frame",
        "range km",
        "phase",
        "truth centre px",
        "CLAMB centre px",
        "err px",
        "sigma x/y",
        "radius px t/e",
        "range m t/e",
        "flags",
        "CLAMB ms",
        "TC->TM ms"
    );
    let step = (total.saturating_sub(1)) / usize::from(args.frames.max(2) - 1).max(1);
    let indices: Vec<usize> = if args.frames == 1 {
        vec![0]
    } else {
        (0..usize::from(args.frames))
            .map(|k| (k * step).min(total - 1))
            .collect()
    };
    let mut worst: f64 = 0.0;
    let mut sum_abs = [0.0f64; 2];
    for (n, &index) in indices.iter().enumerate() {
        let frame = scene.render(index)?;
        let image_id = 1 + (n % 2) as u16;
        let upload = Instant::now();
        obc.upload_image(image_id, &frame.image).await?;
        let upload = upload.elapsed();
        let pole = frame.truth.didymos_pole_camera();
        obc.execute(
            &ProcessRequest::target_pole([pole.x, pole.y, pole.z].map(|v| v as f32)),
            DEFAULT_TIMEOUT,
        )
        .await?
        .into_result()?;
        let sun = frame.truth.sun_camera.map(|v| v as f32);
        let result = obc.process(ProcessRequest::clamb(image_id, sun)).await?;
        let TmReport::Clamb(r) = result.report else {
            bail!("expected a 220,1, got {:?}", result.report);
        };
        let t = &frame.truth.didymos;
        let (ex, ey) = (
            f64::from(r.centre[0]) - t.centre_px[0],
            f64::from(r.centre[1]) - t.centre_px[1],
        );
        let err = ex.hypot(ey);
        worst = worst.max(err);
        sum_abs[0] += ex.abs();
        sum_abs[1] += ey.abs();
        println!(
            "{:>5} {:>8.2} {:>6.1} | {:>8.1},{:>8.1} {:>8.1},{:>8.1} {:>7.2} {:>5.1}/{:<5.1} | {:>6.1}/{:<6.1} | {:>7.0}/{:<7.0} | {:#06x} {:>8.1} {:>8.1}",
            index,
            t.range_m / 1e3,
            t.phase_deg,
            t.centre_px[0],
            t.centre_px[1],
            r.centre[0],
            r.centre[1],
            err,
            r.centre_sigma[0],
            r.centre_sigma[1],
            t.radius_px,
            r.radius,
            t.range_m,
            r.apparent_range_m,
            r.validity,
            f64::from(r.processing_time_us) / 1e3,
            result.round_trip.as_secs_f64() * 1e3,
        );
        tracing::debug!(
            index,
            upload_ms = upload.as_secs_f64() * 1e3,
            "frame uploaded"
        );
    }
    let n = indices.len() as f64;
    println!(
        "\nmean centre error x / y: {:.2} / {:.2} px, worst {worst:.2} px (the paper's fly-by \
         means: 13.4 / 7.6 px)",
        sum_abs[0] / n,
        sum_abs[1] / n
    );
    let hk = obc
        .execute(
            &Telecommand::HkOneShot {
                structure_ids: vec![1],
            },
            DEFAULT_TIMEOUT,
        )
        .await?
        .into_result()?;
    if let Some(TmReport::Housekeeping(s)) = hk.reports.first().map(|tm| &tm.report) {
        println!(
            "housekeeping 3,25: {} TCs accepted, {} rejected, {} TMs sent, {} requests done, {} failed, \
             {} images stored, active link {:?}",
            s.tcs_accepted,
            s.tcs_rejected,
            s.tms_sent,
            s.requests_done,
            s.requests_failed,
            s.images_stored,
            s.active_link
        );
    }
    obc.close().await;
    ipu.shutdown();
    ipu.stopped().await;
    println!("IPU stopped cleanly.");
    Ok(())
}

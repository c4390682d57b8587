//! The emulated HERA Image Processing Unit: the composition root.
//!
//! [`start`] binds the SpaceWire links (`transport`), spawns the link tasks and the IPU core
//! ([`core`]), whose processing worker ([`worker`]) runs the algorithms of `clamb-core` on its own
//! thread. Shutdown is graceful: the core finishes or aborts what is in flight, then the links flush
//! the last TM and close.

#![warn(missing_docs)]

pub mod calibration;
pub mod clock;
pub mod config;
pub mod core;
pub mod limits;
pub mod packet_store;
pub mod processing;
mod services;
pub mod store;
pub mod tm_sink;
pub mod worker;

use pus::params::Parameters;
use pus::tm::TmReport;
use tokio::task::JoinHandle;
use transport::{CancellationToken, LinkStatus, Links, LocalAddrs};

pub use config::ServiceConfig;
use processing::{ProcessFailure, ProcessJob};
use worker::Processor;

/// A running IPU: where it listens, and how to stop it.
pub struct RunningIpu {
    /// The addresses the links listen on (their ports, when the configuration asked for 0).
    pub addrs: LocalAddrs,
    shutdown: CancellationToken,
    links: LinkStatus,
    task: JoinHandle<()>,
}

impl RunningIpu {
    /// Asks the IPU to stop (as SIGINT/SIGTERM do).
    pub fn shutdown(&self) {
        self.shutdown.cancel();
    }

    /// The token that stops the IPU.
    pub fn shutdown_token(&self) -> CancellationToken {
        self.shutdown.clone()
    }

    /// A handle on the link layer's counters (packets in and out per port, refusals, link
    /// switches), which stays readable after the IPU has stopped.
    pub fn link_status(&self) -> LinkStatus {
        self.links.clone()
    }

    /// Waits until the IPU has flushed its TM and closed its links.
    pub async fn stopped(self) {
        if let Err(error) = self.task.await {
            tracing::error!(%error, "the IPU task ended abnormally");
        }
    }
}

/// Binds the links and starts the IPU running the flight algorithms (`clamb-core`), with the PUS
/// parameters initialised from `config.clamb` and CLAMB calibrated by the files of
/// `config.calibration` (read here: a file that cannot be used is an `InvalidInput` error naming
/// it). The plans the algorithms make for an image larger than
/// `config.limits.retain_plan_max_pixels` are dropped when its request ends.
pub async fn start_ipsw(config: &ServiceConfig) -> std::io::Result<RunningIpu> {
    let settings = clamb_core::IpswSettings {
        clamb: config.clamb.clone(),
        cob: config.cob.clone(),
        klt: config.klt.clone(),
    };
    let calibration = config
        .calibration
        .load()
        .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidInput, e.to_string()))?;
    let processor = limits::ReleasingProcessor::new(
        move || processing::IpswProcessor::new(settings.clone(), calibration.clone()),
        config.limits.retain_plan_max_pixels,
    );
    start(
        config,
        processor,
        processing::initial_parameters(&config.clamb),
    )
    .await
}

/// Binds the links and starts the IPU with `processor` on its worker thread.
pub async fn start<P>(
    config: &ServiceConfig,
    processor: P,
    parameters: Parameters,
) -> std::io::Result<RunningIpu>
where
    P: Processor<Request = ProcessJob, Report = TmReport, Error = ProcessFailure>,
{
    let (links, channels) = Links::bind(config.link_config()).await?;
    let addrs = links.local_addrs();
    let link_status = channels.status.clone();
    let store = packet_store::PacketStore::new(
        config.packet_store.max_packets,
        config.packet_store.max_bytes,
    );
    let sink = tm_sink::TmSink::new(channels.tm.clone(), clock::MissionClock::start(), store);
    let (core, worker_events) =
        core::Core::new(config.core_config(), processor, parameters, &channels, sink)?;
    let shutdown = CancellationToken::new();
    let link_shutdown = CancellationToken::new();
    let links_task = tokio::spawn(links.run(link_shutdown.clone()));
    let core_shutdown = shutdown.clone();
    let task = tokio::spawn(async move {
        let transport::LinkChannels {
            inbound, events, ..
        } = channels;
        core.run(inbound, events, worker_events, core_shutdown)
            .await;
        link_shutdown.cancel();
        if let Err(error) = links_task.await {
            tracing::error!(%error, "the link task ended abnormally");
        }
    });
    tracing::info!(nominal = %addrs.nominal, redundant = %addrs.redundant,
        raw_ccsds = ?addrs.raw_ccsds, "IPU listening");
    Ok(RunningIpu {
        addrs,
        shutdown,
        links: link_status,
        task,
    })
}

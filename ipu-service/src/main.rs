//! `ipu-service`: the emulated HERA IPU as a process. Defaults need no arguments (ICD ports
//! 127.0.0.1:5600 nominal, 127.0.0.1:5601 redundant); `--config FILE` and flags override.

use std::net::SocketAddr;
use std::path::PathBuf;

use anyhow::Context;
use clap::{Parser, ValueEnum};
use ipu_service::ServiceConfig;

#[derive(Debug, Parser)]
#[command(
    version,
    about = "Emulated HERA Image Processing Unit: PUS-C over SpaceWire-over-TCP"
)]
struct Cli {
    /// TOML configuration file (every key optional; see docs/service.md).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Nominal SpaceWire link listener [default: 127.0.0.1:5600].
    #[arg(long, value_name = "ADDR")]
    nominal: Option<SocketAddr>,
    /// Redundant SpaceWire link listener [default: 127.0.0.1:5601].
    #[arg(long, value_name = "ADDR")]
    redundant: Option<SocketAddr>,
    /// Raw-CCSDS ground port (packets back to back, no SpaceWire framing) [default: off].
    #[arg(long, value_name = "ADDR")]
    raw_ccsds: Option<SocketAddr>,
    /// Execute TCs that arrive on the raw-CCSDS port (read-only otherwise).
    #[arg(long)]
    raw_ccsds_commanding: bool,
    /// Ground tap: the raw-CCSDS port also gets a copy of every TM sent to the OBC (the 220,x
    /// results included).
    #[arg(long)]
    ground_tap: bool,
    /// Allow listener addresses other than loopback (clients beyond this host).
    #[arg(long)]
    allow_remote: bool,
    /// Unix-domain socket serving the nominal link besides its TCP port.
    #[arg(long, value_name = "PATH")]
    nominal_unix: Option<PathBuf>,
    /// Unix-domain socket serving the redundant link besides its TCP port.
    #[arg(long, value_name = "PATH")]
    redundant_unix: Option<PathBuf>,
    /// The IPU's SpaceWire logical address [default: 0xFE].
    #[arg(long, value_parser = parse_address)]
    ipu_address: Option<u8>,
    /// The OBC's SpaceWire logical address, target of every TM [default: 0xFE].
    #[arg(long, value_parser = parse_address)]
    obc_address: Option<u8>,
    /// Image store slots [default: 4].
    #[arg(long)]
    image_slots: Option<usize>,
    /// Start with periodic housekeeping disabled (3,5 enables it).
    #[arg(long)]
    no_hk: bool,
    /// Processing preset: `default` (full resolution) or `flight` (binned, like the flight build).
    #[arg(long)]
    profile: Option<String>,
    /// Log format.
    #[arg(long, value_enum, default_value_t = LogFormat::Human)]
    log: LogFormat,
    /// Print the effective configuration as TOML and exit.
    #[arg(long)]
    print_config: bool,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum LogFormat {
    Human,
    Json,
}

fn parse_address(s: &str) -> Result<u8, String> {
    let parsed = match s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
        Some(hex) => u8::from_str_radix(hex, 16),
        None => s.parse(),
    };
    parsed.map_err(|_| format!("'{s}' is not a logical address (0..255, decimal or 0x..)"))
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let subscriber = tracing_subscriber::fmt().with_env_filter(filter);
    match cli.log {
        LogFormat::Human => subscriber.init(),
        LogFormat::Json => subscriber.json().init(),
    }

    let mut config = match &cli.config {
        Some(path) => ServiceConfig::load(path)?,
        None => ServiceConfig::default(),
    };
    apply_overrides(&cli, &mut config)?;
    config.validate()?;
    if cli.print_config {
        print!("{}", toml::to_string(&config)?);
        return Ok(());
    }

    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(async {
        let signal = stop_signal();
        let ipu = ipu_service::start_ipsw(&config)
            .await
            .context("binding the SpaceWire link listeners")?;
        let token = ipu.shutdown_token();
        tokio::spawn(async move {
            signal.await;
            tracing::info!("signal received: shutting down");
            token.cancel();
        });
        ipu.stopped().await;
        tracing::info!("IPU stopped");
        Ok(())
    })
}

fn apply_overrides(cli: &Cli, config: &mut ServiceConfig) -> anyhow::Result<()> {
    let links = &mut config.links;
    if let Some(a) = cli.nominal {
        links.nominal = a;
    }
    if let Some(a) = cli.redundant {
        links.redundant = a;
    }
    if cli.raw_ccsds.is_some() {
        links.raw_ccsds = cli.raw_ccsds;
    }
    if cli.raw_ccsds_commanding {
        links.raw_ccsds_commanding = true;
    }
    if cli.ground_tap {
        links.ground_tap = true;
    }
    if cli.allow_remote {
        links.allow_remote = true;
    }
    if cli.nominal_unix.is_some() {
        links.nominal_unix.clone_from(&cli.nominal_unix);
    }
    if cli.redundant_unix.is_some() {
        links.redundant_unix.clone_from(&cli.redundant_unix);
    }
    if let Some(a) = cli.ipu_address {
        links.ipu_logical_address = a;
    }
    if let Some(a) = cli.obc_address {
        links.obc_logical_address = a;
    }
    if let Some(n) = cli.image_slots {
        config.storage.image_slots = n;
    }
    if cli.no_hk {
        config.timing.hk_enabled = false;
    }
    if let Some(name) = &cli.profile {
        config.clamb = clamb_core::config::ClambConfig::preset(name)
            .with_context(|| format!("unknown profile '{name}' (try 'default' or 'flight')"))?;
    }
    Ok(())
}

/// Returns on SIGINT or SIGTERM. The handlers are installed by this call, before the links
/// listen: installed on the signal task's first poll instead, a SIGTERM soon after start could
/// still end the process at once on a loaded machine. A signal whose handler cannot be installed
/// is logged and not waited for (the service then runs until the other signal, or until killed).
#[cfg(unix)]
fn stop_signal() -> impl std::future::Future<Output = ()> {
    use tokio::signal::unix::{Signal, SignalKind, signal};
    let install = |kind: SignalKind, name: &str| -> Option<Signal> {
        signal(kind)
            .inspect_err(|error| tracing::warn!(%error, signal = name, "no signal handler"))
            .ok()
    };
    let term = install(SignalKind::terminate(), "SIGTERM");
    let int = install(SignalKind::interrupt(), "SIGINT");
    async move {
        let received = |s: Option<Signal>| async move {
            match s {
                Some(mut s) => {
                    s.recv().await;
                }
                None => std::future::pending::<()>().await,
            }
        };
        tokio::select! {
            () = received(term) => {}
            () = received(int) => {}
        }
    }
}

#[cfg(not(unix))]
fn stop_signal() -> impl std::future::Future<Output = ()> {
    async {
        if let Err(error) = tokio::signal::ctrl_c().await {
            tracing::warn!(%error, "no SIGINT handler");
            std::future::pending::<()>().await;
        }
    }
}

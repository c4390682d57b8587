//! Service configuration: a TOML file (every key optional, defaults from the ICD) and command-line
//! overrides applied on top in `main.rs`.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::time::Duration;

use serde::{Deserialize, Serialize};

use clamb_core::cob::CobConfig;
use clamb_core::config::ClambConfig;
use clamb_core::klt::KltConfig;

use crate::calibration::CalibrationSettings;
use crate::core::CoreConfig;
use crate::limits::RequestLimits;

/// The IPU's configuration file (TOML, every key optional; `ipu-service --print-config` prints
/// the defaults).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ServiceConfig {
    /// `[links]`: the SpaceWire links and the ground port.
    pub links: LinkSettings,
    /// `[storage]`: image slots, queue depth, uplink bounds.
    pub storage: StorageSettings,
    /// `[timing]`: periodic HK at start, shutdown grace.
    pub timing: TimingSettings,
    /// `[access]`: who may command the IPU.
    pub access: AccessSettings,
    /// `[packet_store]`: the ST[15] store of the TM sent.
    pub packet_store: PacketStoreSettings,
    /// `[limits]`: memory per processing request.
    pub limits: LimitSettings,
    /// `[calibration]`: the bias, gain and defective-pixel files CLAMB's preprocessing applies.
    pub calibration: CalibrationSettings,
    /// CLAMB settings; those that are PUS parameters are the parameters' initial values (ST[20]).
    pub clamb: ClambConfig,
    /// Centre of brightness with masking.
    pub cob: CobConfig,
    /// KLT feature tracking.
    pub klt: KltConfig,
}

/// ICD section 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinkSettings {
    /// Listener of the nominal link.
    pub nominal: SocketAddr,
    /// Listener of the redundant link.
    pub redundant: SocketAddr,
    /// Raw CCSDS ground port (packets back to back, no SpaceWire framing); off when absent.
    pub raw_ccsds: Option<SocketAddr>,
    /// Execute TCs arriving on the raw-CCSDS port; by default the port is read-only (its TCs are
    /// discarded and counted in HK `packets_discarded`).
    pub raw_ccsds_commanding: bool,
    /// The ground tap: the raw-CCSDS port also gets a copy of every TM sent on the SpaceWire
    /// links (replies to the OBC, the 220,x results), not only unsolicited TM.
    pub ground_tap: bool,
    /// Allow listener addresses other than loopback (the IPU then accepts clients beyond this
    /// host).
    pub allow_remote: bool,
    /// Unix-domain socket serving the nominal link besides its TCP port; off when absent.
    pub nominal_unix: Option<PathBuf>,
    /// Unix-domain socket serving the redundant link besides its TCP port; off when absent.
    pub redundant_unix: Option<PathBuf>,
    /// File mode of the Unix-domain sockets (a client needs write permission to connect).
    pub unix_mode: u32,
    /// The IPU's logical address: the target address of every packet it accepts.
    pub ipu_logical_address: u8,
    /// The OBC's logical address: the target address of every TM.
    pub obc_logical_address: u8,
    /// Largest SpaceWire packet (fragments joined), bytes.
    pub max_packet_len: usize,
    /// Most TM packets the link layer holds at once.
    pub tm_queue_depth: usize,
    /// A TM write that takes longer declares the link lost (a client that does not read).
    pub write_timeout_ms: u64,
    /// A packet begun and not ended within this time cuts the connection.
    pub partial_frame_timeout_ms: u64,
    /// A client that sends nothing for this long is cut; 0 (the default) never cuts a quiet one.
    pub idle_timeout_ms: u64,
    /// TCP keepalive: silence before the first probe; 0 leaves keepalive off.
    pub keepalive_idle_ms: u64,
    /// TCP keepalive: time between unanswered probes.
    pub keepalive_interval_ms: u64,
    /// TCP keepalive: unanswered probes before the connection is dropped.
    pub keepalive_retries: u32,
    /// After a link's connection ends, the newest connection within this time gets the link.
    pub reconnect_grace_ms: u64,
    /// At most one "second connection refused" event per link in this time.
    pub refusal_event_interval_ms: u64,
}

/// ICD section 3, ST[13] and ST[8]: fixed slots, bounded queues.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StorageSettings {
    /// Images the store holds at once (a full store answers "busy").
    pub image_slots: usize,
    /// Process-image requests waiting for the worker (a full queue answers "busy").
    pub queue_depth: usize,
    /// Uplink transfers in progress at once.
    pub max_transfers: usize,
    /// Largest image record accepted, bytes (12-byte header included).
    pub max_image_record_len: usize,
}

/// Who may command the IPU (ICD section 1.1).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AccessSettings {
    /// The PUS source IDs whose TCs the IPU executes; empty (the default): every source. A TC
    /// from another source is refused with 1,2 "source not allowed".
    pub allowed_source_ids: Vec<u16>,
}

/// The ST[15] packet store (ICD section 3.10).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PacketStoreSettings {
    /// Most TM packets held, 1 to 8192.
    pub max_packets: usize,
    /// Most bytes held, at least one maximum-size packet (65 542).
    pub max_bytes: usize,
}

/// Memory per processing request (ICD section 3.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LimitSettings {
    /// Most pixels of a CLAMB image.
    pub clamb_max_pixels: usize,
    /// Most pixels of a centre-of-brightness image.
    pub cob_max_pixels: usize,
    /// Most pixels of a KLT image and of its reference.
    pub klt_max_pixels: usize,
    /// Most bytes the two KLT image pyramids may take (the IPU's estimate).
    pub klt_max_pyramid_bytes: usize,
    /// Plans made for an image of more pixels than this are dropped when the request ends.
    pub retain_plan_max_pixels: usize,
}

/// Periodic housekeeping and shutdown.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimingSettings {
    /// Periodic housekeeping at start (3,5 / 3,6 change it); the period is parameter HK_PERIOD_MS.
    pub hk_enabled: bool,
    /// On SIGINT/SIGTERM, how long a running request may go on before it is aborted.
    pub shutdown_grace_ms: u64,
}

impl Default for LinkSettings {
    fn default() -> Self {
        let d = transport::LinkConfig::default();
        let ms = |d: Duration| d.as_millis() as u64;
        let keepalive = d.keepalive.unwrap_or_default();
        Self {
            nominal: d.nominal,
            redundant: d.redundant,
            raw_ccsds: d.raw_ccsds,
            raw_ccsds_commanding: d.raw_ccsds_commanding,
            ground_tap: d.ground_tap,
            allow_remote: d.allow_remote,
            nominal_unix: d.nominal_unix,
            redundant_unix: d.redundant_unix,
            unix_mode: d.unix_mode,
            ipu_logical_address: d.ipu_logical_address,
            obc_logical_address: d.obc_logical_address,
            max_packet_len: d.max_packet_len,
            // Room for a full window of replies on both links under load (transport's default is
            // sized for one client).
            tm_queue_depth: d.tm_queue_depth.max(2048),
            write_timeout_ms: ms(d.write_timeout),
            partial_frame_timeout_ms: ms(d.partial_frame_timeout),
            idle_timeout_ms: d.idle_timeout.map_or(0, ms),
            keepalive_idle_ms: d.keepalive.map_or(0, |k| ms(k.idle)),
            keepalive_interval_ms: ms(keepalive.interval),
            keepalive_retries: keepalive.retries,
            reconnect_grace_ms: ms(d.reconnect_grace),
            refusal_event_interval_ms: ms(d.refusal_event_interval),
        }
    }
}

impl Default for StorageSettings {
    fn default() -> Self {
        Self {
            image_slots: 4,
            queue_depth: 4,
            max_transfers: 2,
            // A 2048 x 2048 16-bit image.
            max_image_record_len: pus::image_record::IMAGE_RECORD_HEADER_LEN + 2048 * 2048 * 2,
        }
    }
}

impl Default for PacketStoreSettings {
    fn default() -> Self {
        Self {
            max_packets: 4096,
            max_bytes: 16 << 20,
        }
    }
}

impl Default for LimitSettings {
    fn default() -> Self {
        // Every image the default largest record holds (8-bit pixels of a 2048 x 2048 16-bit
        // record) is admitted: the bounds are there to be lowered for a deployment.
        let record_pixels = 2048 * 2048 * 2;
        Self {
            clamb_max_pixels: record_pixels,
            cob_max_pixels: record_pixels,
            klt_max_pixels: record_pixels,
            klt_max_pyramid_bytes: 256 << 20,
            retain_plan_max_pixels: 1024 * 1024,
        }
    }
}

impl Default for TimingSettings {
    fn default() -> Self {
        Self {
            hk_enabled: true,
            shutdown_grace_ms: 5_000,
        }
    }
}

/// Why a configuration could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not a valid configuration (TOML syntax, unknown key, wrong type).
    #[error("{path}: {source}")]
    Parse {
        /// The file.
        path: String,
        /// The TOML error.
        source: toml::de::Error,
    },
    /// A value is out of its range (the message names it).
    #[error("invalid configuration: {0}")]
    Invalid(String),
}

impl ServiceConfig {
    /// Reads and checks the configuration file at `path`.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
            path: name.clone(),
            source,
        })?;
        let config: Self =
            toml::from_str(&text).map_err(|source| ConfigError::Parse { path: name, source })?;
        config.validate()?;
        Ok(config)
    }

    /// Every listener on 127.0.0.1 port 0 (tests, the demo), the raw ground port on.
    pub fn ephemeral() -> Self {
        let e = transport::LinkConfig::ephemeral();
        let mut config = Self::default();
        config.links.nominal = e.nominal;
        config.links.redundant = e.redundant;
        config.links.raw_ccsds = e.raw_ccsds;
        config
    }

    /// Checks the values against their ranges.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let s = &self.storage;
        let positive = [
            ("storage.image_slots", s.image_slots),
            ("storage.queue_depth", s.queue_depth),
            ("storage.max_transfers", s.max_transfers),
            ("links.tm_queue_depth", self.links.tm_queue_depth),
        ];
        if let Some((name, _)) = positive.iter().find(|(_, v)| *v == 0) {
            return Err(ConfigError::Invalid(format!("{name} must be at least 1")));
        }
        let store = &self.packet_store;
        if store.max_packets == 0 || store.max_packets > usize::from(pus::ids::MAX_RETRIEVAL_SPAN) {
            return Err(ConfigError::Invalid(format!(
                "packet_store.max_packets must be between 1 and {}",
                pus::ids::MAX_RETRIEVAL_SPAN
            )));
        }
        if store.max_bytes < pus::ids::MAX_PACKET_LEN {
            return Err(ConfigError::Invalid(format!(
                "packet_store.max_bytes must be at least {} (one maximum-size packet)",
                pus::ids::MAX_PACKET_LEN
            )));
        }
        let l = &self.limits;
        let limits = [
            ("limits.clamb_max_pixels", l.clamb_max_pixels),
            ("limits.cob_max_pixels", l.cob_max_pixels),
            ("limits.klt_max_pixels", l.klt_max_pixels),
            ("limits.klt_max_pyramid_bytes", l.klt_max_pyramid_bytes),
        ];
        if let Some((name, _)) = limits.iter().find(|(_, v)| *v == 0) {
            return Err(ConfigError::Invalid(format!("{name} must be at least 1")));
        }
        if s.max_image_record_len <= pus::image_record::IMAGE_RECORD_HEADER_LEN {
            return Err(ConfigError::Invalid(
                "storage.max_image_record_len must exceed the 12-byte record header".into(),
            ));
        }
        self.clamb
            .validate()
            .map_err(|e| ConfigError::Invalid(format!("clamb: {e}")))?;
        let c = &self.calibration;
        if (c.bias.is_some() || c.gain.is_some()) && (c.width == 0 || c.height == 0) {
            return Err(ConfigError::Invalid(
                "calibration.width and calibration.height (the detector's size) must be given \
                 with a bias or gain matrix"
                    .into(),
            ));
        }
        let l = &self.links;
        if l.partial_frame_timeout_ms == 0 {
            return Err(ConfigError::Invalid(
                "links.partial_frame_timeout_ms must be at least 1".into(),
            ));
        }
        // The kernel counts keepalive times in whole seconds.
        if l.keepalive_idle_ms != 0
            && (l.keepalive_idle_ms < 1000 || l.keepalive_interval_ms < 1000)
        {
            return Err(ConfigError::Invalid(
                "links.keepalive_idle_ms (unless 0, off) and links.keepalive_interval_ms must be \
                 at least 1000"
                    .into(),
            ));
        }
        if l.keepalive_idle_ms != 0 && l.keepalive_retries == 0 {
            return Err(ConfigError::Invalid(
                "links.keepalive_retries must be at least 1".into(),
            ));
        }
        self.link_config()
            .check_listen_addresses()
            .map_err(|e| ConfigError::Invalid(e.to_string()))?;
        let min_packet = pus::ids::MAX_PACKET_LEN + 4;
        if self.links.max_packet_len < min_packet {
            return Err(ConfigError::Invalid(format!(
                "links.max_packet_len must be at least {min_packet} (a maximum TC plus the \
                 packet-transfer header)"
            )));
        }
        Ok(())
    }

    /// The link layer's configuration.
    pub fn link_config(&self) -> transport::LinkConfig {
        let l = &self.links;
        transport::LinkConfig {
            nominal: l.nominal,
            redundant: l.redundant,
            raw_ccsds: l.raw_ccsds,
            raw_ccsds_commanding: l.raw_ccsds_commanding,
            ground_tap: l.ground_tap,
            allow_remote: l.allow_remote,
            nominal_unix: l.nominal_unix.clone(),
            redundant_unix: l.redundant_unix.clone(),
            unix_mode: l.unix_mode,
            ipu_logical_address: l.ipu_logical_address,
            obc_logical_address: l.obc_logical_address,
            max_packet_len: l.max_packet_len,
            tm_queue_depth: l.tm_queue_depth,
            write_timeout: Duration::from_millis(l.write_timeout_ms),
            partial_frame_timeout: Duration::from_millis(l.partial_frame_timeout_ms),
            idle_timeout: (l.idle_timeout_ms != 0)
                .then(|| Duration::from_millis(l.idle_timeout_ms)),
            keepalive: (l.keepalive_idle_ms != 0).then(|| transport::Keepalive {
                idle: Duration::from_millis(l.keepalive_idle_ms),
                interval: Duration::from_millis(l.keepalive_interval_ms),
                retries: l.keepalive_retries,
            }),
            reconnect_grace: Duration::from_millis(l.reconnect_grace_ms),
            refusal_event_interval: Duration::from_millis(l.refusal_event_interval_ms),
            ..transport::LinkConfig::default()
        }
    }

    /// The core's configuration.
    pub fn core_config(&self) -> CoreConfig {
        CoreConfig {
            image_slots: self.storage.image_slots,
            queue_depth: self.storage.queue_depth,
            max_transfers: self.storage.max_transfers,
            max_image_record_len: self.storage.max_image_record_len,
            shutdown_grace: Duration::from_millis(self.timing.shutdown_grace_ms),
            hk_enabled: self.timing.hk_enabled,
            allowed_source_ids: self.access.allowed_source_ids.clone(),
            limits: self.request_limits(),
        }
    }

    /// The bounds of one processing request.
    pub fn request_limits(&self) -> RequestLimits {
        let l = &self.limits;
        RequestLimits {
            clamb_max_pixels: l.clamb_max_pixels,
            cob_max_pixels: l.cob_max_pixels,
            klt_max_pixels: l.klt_max_pixels,
            klt_max_pyramid_bytes: l.klt_max_pyramid_bytes,
            klt: self.klt.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_icd_values_and_round_trip_through_toml() {
        let config = ServiceConfig::default();
        assert_eq!(config.links.nominal.to_string(), "127.0.0.1:5600");
        assert_eq!(config.links.redundant.to_string(), "127.0.0.1:5601");
        assert_eq!(config.links.ipu_logical_address, 0xFE);
        assert_eq!(config.links.max_packet_len, 70_000);
        assert_eq!(config.storage.image_slots, 4);
        let text = toml::to_string(&config).unwrap();
        assert_eq!(toml::from_str::<ServiceConfig>(&text).unwrap(), config);
        config.validate().unwrap();
    }

    #[test]
    fn partial_files_keep_defaults_and_bad_values_are_named() {
        let config: ServiceConfig = toml::from_str("[storage]\nimage_slots = 8\n").unwrap();
        assert_eq!(config.storage.image_slots, 8);
        assert_eq!(config.storage.queue_depth, 4);
        let bad: ServiceConfig = toml::from_str("[storage]\nqueue_depth = 0\n").unwrap();
        let err = bad.validate().unwrap_err().to_string();
        assert!(err.contains("storage.queue_depth"), "{err}");
        assert!(toml::from_str::<ServiceConfig>("[storage]\nslots = 1\n").is_err());
        let store: ServiceConfig = toml::from_str("[packet_store]\nmax_packets = 8193\n").unwrap();
        let err = store.validate().unwrap_err().to_string();
        assert!(err.contains("packet_store.max_packets"), "{err}");
        let store: ServiceConfig = toml::from_str("[packet_store]\nmax_bytes = 1000\n").unwrap();
        let err = store.validate().unwrap_err().to_string();
        assert!(err.contains("packet_store.max_bytes"), "{err}");
        let access: ServiceConfig =
            toml::from_str("[access]\nallowed_source_ids = [1, 0x42]\n").unwrap();
        assert_eq!(access.core_config().allowed_source_ids, vec![1, 0x42]);
        assert!(
            ServiceConfig::default()
                .access
                .allowed_source_ids
                .is_empty()
        );
    }

    #[test]
    fn link_settings_reach_the_link_layer_with_the_documented_defaults() {
        let config = ServiceConfig::default();
        let links = config.link_config();
        assert!(!links.raw_ccsds_commanding, "the ground port is read-only");
        assert!(!links.allow_remote);
        assert_eq!(links.partial_frame_timeout, Duration::from_secs(5));
        assert_eq!(links.idle_timeout, None, "a quiet OBC keeps its link");
        assert_eq!(
            links.keepalive,
            Some(transport::Keepalive {
                idle: Duration::from_secs(10),
                interval: Duration::from_secs(5),
                retries: 3
            })
        );
        assert_eq!(links.reconnect_grace, Duration::from_millis(100));
        assert_eq!(links.refusal_event_interval, Duration::from_secs(1));
        let text = "[links]\nidle_timeout_ms = 60000\nkeepalive_idle_ms = 0\n\
                    nominal_unix = \"/run/ipu/nominal.sock\"\nunix_mode = 0o660\n";
        let custom: ServiceConfig = toml::from_str(text).unwrap();
        custom.validate().unwrap();
        let links = custom.link_config();
        assert_eq!(links.idle_timeout, Some(Duration::from_secs(60)));
        assert_eq!(links.keepalive, None);
        assert_eq!(
            links.nominal_unix.as_deref(),
            Some(Path::new("/run/ipu/nominal.sock"))
        );
        assert_eq!(links.unix_mode, 0o660);
    }

    #[test]
    fn a_listener_beyond_loopback_needs_allow_remote() {
        let mut config = ServiceConfig::default();
        config.links.nominal = "0.0.0.0:5600".parse().unwrap();
        let err = config.validate().unwrap_err().to_string();
        assert!(
            err.contains("0.0.0.0:5600") && err.contains("--allow-remote"),
            "{err}"
        );
        config.links.allow_remote = true;
        config.validate().unwrap();
        let mut config = ServiceConfig::default();
        config.links.keepalive_interval_ms = 10;
        let err = config.validate().unwrap_err().to_string();
        assert!(err.contains("keepalive_interval_ms"), "{err}");
    }
}

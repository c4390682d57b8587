//! Link configuration and identifiers, with the defaults of the IPU ICD section 1 and the link
//! ownership rules of `docs/icd.md` section 1.1.

use std::net::{IpAddr, Ipv4Addr, SocketAddr, SocketAddrV4};
use std::path::PathBuf;
use std::time::Duration;

use crate::{frame, ptp};

/// One of the IPU's ports: the two SpaceWire links and the optional raw-CCSDS ground port.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LinkId {
    /// The nominal SpaceWire link (ICD default 127.0.0.1:5600).
    Nominal,
    /// The redundant SpaceWire link (ICD default 127.0.0.1:5601).
    Redundant,
    /// The raw-CCSDS ground port: no SpaceWire framing, not part of the failover pair.
    RawCcsds,
}

impl LinkId {
    /// All ports, in index order.
    pub const ALL: [LinkId; 3] = [LinkId::Nominal, LinkId::Redundant, LinkId::RawCcsds];

    /// Dense index (0 nominal, 1 redundant, 2 raw CCSDS), for tables and housekeeping.
    pub fn index(self) -> usize {
        match self {
            LinkId::Nominal => 0,
            LinkId::Redundant => 1,
            LinkId::RawCcsds => 2,
        }
    }

    /// True for the two SpaceWire links.
    pub fn is_spacewire(self) -> bool {
        self != LinkId::RawCcsds
    }

    /// The other link of the SpaceWire pair; the raw port has no partner and returns itself.
    pub fn partner(self) -> LinkId {
        match self {
            LinkId::Nominal => LinkId::Redundant,
            LinkId::Redundant => LinkId::Nominal,
            LinkId::RawCcsds => LinkId::RawCcsds,
        }
    }
}

impl std::fmt::Display for LinkId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            LinkId::Nominal => "nominal",
            LinkId::Redundant => "redundant",
            LinkId::RawCcsds => "raw-ccsds",
        })
    }
}

/// Where a TM packet should go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// A reply to a TC: out on the link the TC came in on (failing over if that link is down).
    ReplyTo(LinkId),
    /// Unsolicited TM (HK, events): on the active link, the one that last carried a valid TC.
    Unsolicited,
}

impl std::fmt::Display for Route {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Route::ReplyTo(link) => write!(f, "reply on {link}"),
            Route::Unsolicited => f.write_str("unsolicited"),
        }
    }
}

/// TCP keepalive on accepted link sockets: a peer that vanished without a close (power cut, cable,
/// crashed host) is declared lost after about `idle + interval * retries`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Keepalive {
    /// Silence on the connection before the first probe.
    pub idle: Duration,
    /// Time between unanswered probes.
    pub interval: Duration,
    /// Unanswered probes before the connection is dropped by the kernel.
    pub retries: u32,
}

impl Default for Keepalive {
    fn default() -> Self {
        Self {
            idle: Duration::from_secs(10),
            interval: Duration::from_secs(5),
            retries: 3,
        }
    }
}

/// Configuration of the link layer. [`LinkConfig::default`] gives the ICD values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkConfig {
    /// Nominal SpaceWire link listener (port 0 picks a free port).
    pub nominal: SocketAddr,
    /// Redundant SpaceWire link listener.
    pub redundant: SocketAddr,
    /// Optional raw-CCSDS ground port listener (none by default).
    pub raw_ccsds: Option<SocketAddr>,
    /// TCs arriving on the raw-CCSDS port are handed to the service; when false (the default)
    /// the port is read-only: its TCs are discarded and counted, never executed.
    pub raw_ccsds_commanding: bool,
    /// The ground tap: the raw-CCSDS port also gets a copy of every TM sent on the SpaceWire
    /// links (replies and the 220,x results), besides its unsolicited TM. Off by default.
    pub ground_tap: bool,
    /// Listeners may be bound to addresses other than loopback. When false (the default),
    /// [`Links::bind`](crate::Links::bind) refuses them (see [`LinkConfig::check_listen_addresses`]).
    pub allow_remote: bool,
    /// Optional Unix-domain socket serving the nominal link as well as its TCP listener.
    pub nominal_unix: Option<PathBuf>,
    /// Optional Unix-domain socket serving the redundant link as well as its TCP listener.
    pub redundant_unix: Option<PathBuf>,
    /// File mode given to the Unix-domain sockets (connecting needs write permission).
    pub unix_mode: u32,
    /// The IPU's logical address: target address of every TC accepted.
    pub ipu_logical_address: u8,
    /// The OBC's logical address: target address written on every TM.
    pub obc_logical_address: u8,
    /// Largest SpaceWire packet accepted or sent (PTP header included, fragments joined).
    pub max_packet_len: usize,
    /// Most TM packets held by the link layer at once (all queues together).
    pub tm_queue_depth: usize,
    /// A TM write that does not complete in this time declares the link lost (stalled client).
    pub write_timeout: Duration,
    /// A packet begun (first byte of its first frame received) and not ended within this time
    /// cuts the connection: nobody can hold a link with half a frame.
    pub partial_frame_timeout: Duration,
    /// A connection that sends nothing at all for this long is cut; `None` (the default) never
    /// cuts a quiet client.
    pub idle_timeout: Option<Duration>,
    /// TCP keepalive on accepted sockets; `None` leaves the system default (off).
    pub keepalive: Option<Keepalive>,
    /// After a link's connection ends, how long the link waits for the newest connection to
    /// arrive before giving it the link (the handover of `docs/icd.md` section 1.1).
    pub reconnect_grace: Duration,
    /// At most one [`LinkEvent::BusyRefused`](crate::LinkEvent::BusyRefused) per port in this
    /// time; the refusals in between are counted in the next event.
    pub refusal_event_interval: Duration,
    /// Capacity of the inbound TC channel to the service (back-pressure onto the TCP stream).
    pub inbound_queue_depth: usize,
    /// Capacity of the link event channel; events beyond it are counted and dropped.
    pub event_queue_depth: usize,
}

impl Default for LinkConfig {
    fn default() -> Self {
        let localhost = |port| SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::LOCALHOST, port));
        Self {
            nominal: localhost(5600),
            redundant: localhost(5601),
            raw_ccsds: None,
            raw_ccsds_commanding: false,
            ground_tap: false,
            allow_remote: false,
            nominal_unix: None,
            redundant_unix: None,
            unix_mode: 0o600,
            ipu_logical_address: ptp::DEFAULT_LOGICAL_ADDRESS,
            obc_logical_address: ptp::DEFAULT_LOGICAL_ADDRESS,
            max_packet_len: frame::DEFAULT_MAX_PACKET_LEN,
            tm_queue_depth: 256,
            write_timeout: Duration::from_secs(2),
            partial_frame_timeout: Duration::from_secs(5),
            idle_timeout: None,
            keepalive: Some(Keepalive::default()),
            reconnect_grace: Duration::from_millis(100),
            refusal_event_interval: Duration::from_secs(1),
            inbound_queue_depth: 32,
            event_queue_depth: 256,
        }
    }
}

/// A listener address that is not loopback, in a configuration that does not allow it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the {link} listener address {addr} is not a loopback address: listening beyond this host \
     needs allow_remote (ipu-service: --allow-remote or links.allow_remote = true)"
)]
pub struct RemoteListenError {
    pub link: LinkId,
    pub addr: SocketAddr,
}

impl LinkConfig {
    /// The ICD defaults with every listener on 127.0.0.1 port 0 (tests), raw port enabled.
    pub fn ephemeral() -> Self {
        let any = SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::LOCALHOST, 0));
        Self {
            nominal: any,
            redundant: any,
            raw_ccsds: Some(any),
            ..Self::default()
        }
    }

    /// Refuses a listener address that is not loopback (127.0.0.0/8, ::1, or ::ffff:127.x.x.x)
    /// unless [`LinkConfig::allow_remote`] is set.
    pub fn check_listen_addresses(&self) -> Result<(), RemoteListenError> {
        if self.allow_remote {
            return Ok(());
        }
        let listeners = [
            (LinkId::Nominal, Some(self.nominal)),
            (LinkId::Redundant, Some(self.redundant)),
            (LinkId::RawCcsds, self.raw_ccsds),
        ];
        match listeners
            .into_iter()
            .find_map(|(link, addr)| addr.filter(|a| !is_loopback(a.ip())).map(|a| (link, a)))
        {
            Some((link, addr)) => Err(RemoteListenError { link, addr }),
            None => Ok(()),
        }
    }
}

fn is_loopback(ip: IpAddr) -> bool {
    ip.to_canonical().is_loopback()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_loopback_listeners_pass_without_allow_remote() {
        let mut config = LinkConfig::default();
        config.check_listen_addresses().unwrap();
        for ok in [
            "127.0.0.1:1",
            "127.5.6.7:1",
            "[::1]:1",
            "[::ffff:127.0.0.1]:1",
        ] {
            config.redundant = ok.parse().unwrap();
            assert_eq!(config.check_listen_addresses(), Ok(()), "{ok}");
        }
        for bad in [
            "0.0.0.0:5601",
            "192.168.1.4:5601",
            "[::]:5601",
            "[::ffff:10.0.0.1]:1",
        ] {
            config.redundant = bad.parse().unwrap();
            assert_eq!(
                config.check_listen_addresses(),
                Err(RemoteListenError {
                    link: LinkId::Redundant,
                    addr: bad.parse().unwrap()
                }),
                "{bad}"
            );
        }
        config.redundant = "127.0.0.1:5601".parse().unwrap();
        config.raw_ccsds = Some("0.0.0.0:5602".parse().unwrap());
        let err = config.check_listen_addresses().unwrap_err();
        assert_eq!(err.link, LinkId::RawCcsds);
        assert!(err.to_string().contains("--allow-remote"), "{err}");
        config.allow_remote = true;
        assert_eq!(config.check_listen_addresses(), Ok(()));
    }
}

//! Link configuration and identifiers, with the defaults of the IPU ICD section 1.

use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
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

/// Configuration of the link layer. [`LinkConfig::default`] gives the ICD values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkConfig {
    /// Nominal SpaceWire link listener (port 0 picks a free port).
    pub nominal: SocketAddr,
    /// Redundant SpaceWire link listener.
    pub redundant: SocketAddr,
    /// Optional raw-CCSDS ground port listener (none by default).
    pub raw_ccsds: Option<SocketAddr>,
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
            ipu_logical_address: ptp::DEFAULT_LOGICAL_ADDRESS,
            obc_logical_address: ptp::DEFAULT_LOGICAL_ADDRESS,
            max_packet_len: frame::DEFAULT_MAX_PACKET_LEN,
            tm_queue_depth: 256,
            write_timeout: Duration::from_secs(2),
            inbound_queue_depth: 32,
            event_queue_depth: 256,
        }
    }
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
}

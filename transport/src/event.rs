//! Link events raised to the service (which turns them into PUS ST[5] events), ICD section 1.

use std::net::SocketAddr;

use crate::config::LinkId;
use crate::frame::FrameError;
use crate::ptp::PtpError;
use crate::raw::RawStreamError;

/// Something the link layer saw that the IPU must report.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LinkEvent {
    /// A client connected: the link is in Run state.
    Up { link: LinkId, peer: Peer },
    /// The link was lost (or closed at shutdown).
    Down { link: LinkId, reason: DownReason },
    /// The active link (for unsolicited TM) changed.
    Switched { from: LinkId, to: LinkId },
    /// A client tried a busy link and was closed at once (or lost a handover to a newer
    /// connection). Raised at most once per [`LinkConfig::refusal_event_interval`] per port:
    /// `suppressed` counts the refusals since the previous event that raised none.
    ///
    /// [`LinkConfig::refusal_event_interval`]: crate::LinkConfig::refusal_event_interval
    BusyRefused {
        link: LinkId,
        peer: Peer,
        suppressed: u64,
    },
    /// A packet ended with EEP, or the link was lost in the middle of a packet (which a SpaceWire
    /// receiver also terminates with EEP): discarded.
    EepDiscarded {
        link: LinkId,
        len: usize,
        at_link_loss: bool,
    },
    /// A framing error: the link is closed.
    FramingError { link: LinkId, fault: FramingFault },
    /// A well-framed packet not for this node (address, protocol ID, header), or a TC on the
    /// read-only ground port: discarded.
    Discarded { link: LinkId, reason: DiscardReason },
    /// A time-code frame from the client.
    TimeCode { link: LinkId, code: u8 },
    /// A TM packet was dropped because the TM queues were full (see the crate docs for the policy).
    TmDropped {
        route: crate::config::Route,
        len: usize,
    },
}

/// The client end of a connection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Peer {
    /// A TCP client at this address.
    Tcp(SocketAddr),
    /// A client of a Unix-domain socket (such clients are normally unnamed).
    Unix,
}

impl std::fmt::Display for Peer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Peer::Tcp(addr) => addr.fmt(f),
            Peer::Unix => f.write_str("unix"),
        }
    }
}

/// Why a well-framed packet was discarded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DiscardReason {
    /// The packet-transfer header is not for this node.
    Header(PtpError),
    /// A TC on the raw-CCSDS ground port while commanding there is disabled (the default).
    ReadOnlyPort,
}

impl std::fmt::Display for DiscardReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DiscardReason::Header(err) => err.fmt(f),
            DiscardReason::ReadOnlyPort => f.write_str("TC on the read-only ground port"),
        }
    }
}

/// Why a link went down.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DownReason {
    /// The client closed the connection.
    Closed,
    /// The IPU closed it after a framing error.
    FramingError,
    /// The client did not take its TM within the write timeout.
    WriteStalled,
    /// The client began a packet and did not end it within the partial-frame timeout.
    PartialFrameTimeout,
    /// The client sent nothing within the idle timeout.
    IdleTimeout,
    /// The socket failed.
    Io(std::io::ErrorKind),
    /// The service stopped taking inbound packets.
    ServiceGone,
    /// Graceful shutdown.
    Shutdown,
}

impl std::fmt::Display for DownReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DownReason::Closed => f.write_str("closed by the client"),
            DownReason::FramingError => f.write_str("framing error"),
            DownReason::WriteStalled => f.write_str("client does not read its TM"),
            DownReason::PartialFrameTimeout => f.write_str("partial-frame timeout"),
            DownReason::IdleTimeout => f.write_str("idle timeout"),
            DownReason::Io(kind) => write!(f, "socket error: {kind}"),
            DownReason::ServiceGone => f.write_str("service gone"),
            DownReason::Shutdown => f.write_str("shutdown"),
        }
    }
}

/// A framing error, without the I/O cases (which are link losses, not framing errors).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FramingFault {
    UnknownFlag(u8),
    ReservedNotZero(u8),
    PacketTooLong {
        len: u128,
    },
    TimeCodeLength(u128),
    /// Raw-CCSDS port only: a primary header with a version number other than 0.
    PacketVersion(u8),
}

impl FramingFault {
    /// The framing fault behind a decoder error, if it is one.
    pub fn from_frame_error(err: &FrameError) -> Option<Self> {
        match *err {
            FrameError::UnknownFlag(flag) => Some(Self::UnknownFlag(flag)),
            FrameError::ReservedNotZero(byte) => Some(Self::ReservedNotZero(byte)),
            FrameError::PacketTooLong { len, .. } => Some(Self::PacketTooLong { len }),
            FrameError::TimeCodeLength(len) => Some(Self::TimeCodeLength(len)),
            FrameError::Truncated { .. } | FrameError::Io(_) => None,
        }
    }

    /// The framing fault behind a raw-CCSDS stream error, if it is one.
    pub fn from_raw_error(err: &RawStreamError) -> Option<Self> {
        match *err {
            RawStreamError::Version(version) => Some(Self::PacketVersion(version)),
            RawStreamError::TooLong { len, .. } => Some(Self::PacketTooLong { len: len as u128 }),
            RawStreamError::Truncated(_) | RawStreamError::Io(_) => None,
        }
    }
}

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
    Up { link: LinkId, peer: SocketAddr },
    /// The link was lost (or closed at shutdown).
    Down { link: LinkId, reason: DownReason },
    /// The active link (for unsolicited TM) changed.
    Switched { from: LinkId, to: LinkId },
    /// A second client tried a busy link and was closed (after a 100 ms grace for the link's
    /// connection to end).
    BusyRefused { link: LinkId, peer: SocketAddr },
    /// A packet ended with EEP, or the link was lost in the middle of a packet (which a SpaceWire
    /// receiver also terminates with EEP): discarded.
    EepDiscarded {
        link: LinkId,
        len: usize,
        at_link_loss: bool,
    },
    /// A framing error: the link is closed.
    FramingError { link: LinkId, fault: FramingFault },
    /// A well-framed packet not for this node (address, protocol ID, header): discarded.
    Discarded { link: LinkId, reason: PtpError },
    /// A time-code frame from the client.
    TimeCode { link: LinkId, code: u8 },
    /// A TM packet was dropped because the TM queues were full (see the crate docs for the policy).
    TmDropped {
        route: crate::config::Route,
        len: usize,
    },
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
    /// The socket failed.
    Io(std::io::ErrorKind),
    /// The service stopped taking inbound packets.
    ServiceGone,
    /// Graceful shutdown.
    Shutdown,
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

//! Link counters for housekeeping (ICD section 3, ST[3]: active link, EEP and framing error counts,
//! link switches): lock-free cells updated by the link tasks, and the snapshot the service reads.

use std::sync::atomic::{AtomicU64, Ordering};

use crate::config::LinkId;

/// Live counters of one port.
#[derive(Debug, Default)]
pub(crate) struct LinkCells {
    pub packets_in: AtomicU64,
    pub packets_out: AtomicU64,
    pub eep_discarded: AtomicU64,
    pub framing_errors: AtomicU64,
    pub discarded: AtomicU64,
    pub time_codes: AtomicU64,
    pub busy_refused: AtomicU64,
    pub connections: AtomicU64,
}

/// Adds one to a counter.
pub(crate) fn bump(cell: &AtomicU64) {
    cell.fetch_add(1, Ordering::Relaxed);
}

impl LinkCells {
    pub fn snapshot(&self, up: bool, queued: usize) -> PortCounters {
        let read = |cell: &AtomicU64| cell.load(Ordering::Relaxed);
        PortCounters {
            up,
            tm_queued: queued,
            packets_in: read(&self.packets_in),
            packets_out: read(&self.packets_out),
            eep_discarded: read(&self.eep_discarded),
            framing_errors: read(&self.framing_errors),
            discarded: read(&self.discarded),
            time_codes: read(&self.time_codes),
            busy_refused: read(&self.busy_refused),
            connections: read(&self.connections),
        }
    }
}

/// Counters of one port at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PortCounters {
    /// A client is connected (link in Run state).
    pub up: bool,
    /// TM packets waiting in this port's write queue.
    pub tm_queued: usize,
    /// Valid packets handed to the service.
    pub packets_in: u64,
    /// TM packets written to the socket.
    pub packets_out: u64,
    /// Packets ended by EEP (or cut by link loss) and discarded.
    pub eep_discarded: u64,
    /// Framing errors (each one closed the link).
    pub framing_errors: u64,
    /// Packets discarded for a wrong address, protocol ID or header.
    pub discarded: u64,
    /// Time-code frames received.
    pub time_codes: u64,
    /// Connections refused because the link was busy.
    pub busy_refused: u64,
    /// Connections accepted.
    pub connections: u64,
}

/// Snapshot of the whole link layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LinkCounters {
    /// Per port, indexed by [`LinkId::index`].
    pub ports: [PortCounters; 3],
    /// The link unsolicited TM goes out on.
    pub active_link: LinkId,
    /// Changes of the active link.
    pub link_switches: u64,
    /// TM packets dropped by the queue policy (or for a ground port that is down).
    pub tm_dropped: u64,
    /// TM packets held waiting for any SpaceWire link to come up.
    pub tm_held: usize,
    /// Link events that did not fit the event channel.
    pub events_dropped: u64,
}

impl LinkCounters {
    /// Counters of one port.
    pub fn port(&self, link: LinkId) -> &PortCounters {
        &self.ports[link.index()]
    }
}

//! The TM sink: every report the services emit goes through here, is packed as a PUS-C TM (time
//! stamp, sequence and message type counters from `pus`), kept in the ST[15] packet store and
//! handed to the link layer with its route. The services never see a socket.

use std::sync::Arc;

use bytes::Bytes;
use pus::packet::{BuildError, MAX_SEQUENCE_COUNT};
use pus::tm::{TmCounters, TmMessage};
use tracing::{debug, error};
use transport::{Route, TmSender};

use crate::clock::MissionClock;
use crate::packet_store::{PacketStore, Selection};

/// Packs the services' reports as TM, stores and sends them; counts what it sent.
pub struct TmSink {
    links: TmSender,
    counters: Arc<TmCounters>,
    clock: MissionClock,
    store: PacketStore,
    sent: u32,
}

impl TmSink {
    /// A sink onto `links`, time-stamping from `clock`, with its own TM counters, keeping what it
    /// sends in `store`.
    pub fn new(links: TmSender, clock: MissionClock, store: PacketStore) -> Self {
        Self {
            links,
            counters: Arc::new(TmCounters::new()),
            clock,
            store,
            sent: 0,
        }
    }

    /// Packs and sends one TM, or says why it could not be packed (a report too large for one
    /// packet); nothing is sent then and no sequence count is taken.
    pub fn try_send(&mut self, route: Route, message: TmMessage) -> Result<(), BuildError> {
        let message_type = message.report.message_type();
        let time = self.clock.now();
        let packet = Bytes::from(message.to_vec(&self.counters, time)?);
        debug!(%message_type, len = packet.len(), dest = message.destination_id, %route, "TM");
        let sequence_count = u16::from_be_bytes([packet[2], packet[3]]) & MAX_SEQUENCE_COUNT;
        match self.links.send(route, packet.clone()) {
            Ok(()) => {
                self.sent = self.sent.wrapping_add(1);
                self.store.push(sequence_count, time, packet);
            }
            // The link layer frames every packet up to the PUS maximum (the configuration checks
            // its limit), so this is a defect, logged rather than a panic on the wire path.
            Err(e) => error!(%message_type, error = %e, "TM refused by the link layer"),
        }
        Ok(())
    }

    /// Packs and sends one TM. Every report but a 20,2 naming very many parameters is bounded
    /// below the packet limit, and the services send that one with [`TmSink::try_send`], so a
    /// failure here is a defect: logged, not a panic on the wire path.
    pub fn send(&mut self, route: Route, message: TmMessage) {
        let message_type = message.report.message_type();
        if let Err(e) = self.try_send(route, message) {
            error!(%message_type, error = %e, "TM could not be packed");
        }
    }

    /// Sends `message` if there is one (success reports the TC's ack flags did not ask for are `None`).
    pub fn send_opt(&mut self, route: Route, message: Option<TmMessage>) {
        if let Some(message) = message {
            self.send(route, message);
        }
    }

    /// The stored packets `selection` names, oldest first (ST[15] retrieval).
    pub fn stored(&self, selection: Selection) -> Vec<Bytes> {
        self.store.select(selection)
    }

    /// Sends packets from the store again, as they are: not stored again, not counted as sent.
    pub fn replay(&mut self, route: Route, packets: Vec<Bytes>) {
        for packet in packets {
            if let Err(e) = self.links.send(route, packet) {
                error!(error = %e, "replayed TM refused by the link layer");
            }
        }
    }

    /// The packet store.
    pub fn store(&self) -> &PacketStore {
        &self.store
    }

    /// TM packets handed to the link layer (replays not included).
    pub fn sent(&self) -> u32 {
        self.sent
    }

    /// The clock that stamps the TM.
    pub fn clock(&self) -> &MissionClock {
        &self.clock
    }
}

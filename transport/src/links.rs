//! The link tasks: listeners for the nominal and redundant SpaceWire links (and the optional
//! raw-CCSDS ground port), one client per link, a reader and a writer per connection, and the
//! handles the service uses (IPU ICD section 1).
//!
//! - A connection is the link in Run state; its end is link loss. A second client on a busy link is
//!   closed ([`LinkEvent::BusyRefused`]) unless the link's connection ends within
//!   [`RECONNECT_GRACE`]: a client that closes and reconnects at once must not lose the race with
//!   the reader that has yet to see the close.
//! - The reader decodes SSDTP2 frames ([`crate::frame`]), checks the ECSS-E-ST-50-53C header
//!   ([`crate::ptp`]) and hands each CCSDS packet to the service on a bounded channel: a service that
//!   is slow to take TCs slows the client down through TCP, it never grows a queue.
//! - The writer takes batches of TM from the [router](crate::router), frames and writes them. A write
//!   that does not finish within [`LinkConfig::write_timeout`] declares the client stalled: the link is
//!   closed as lost and its TM (the unfinished batch included) is re-routed, so a client that does not
//!   read can neither stall the IPU nor grow memory. A TM whose write was cut may thus be sent twice
//!   (once on each link): the link layer prefers a duplicate to a loss.
//! - Graceful shutdown: on cancellation the listeners and readers stop, the writers flush what is
//!   queued for them (each write still bounded by the write timeout) and close.

use std::io;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex, MutexGuard};

use bytes::{Bytes, BytesMut};
use futures::StreamExt;
use tokio::io::AsyncWriteExt;
use tokio::net::tcp::{OwnedReadHalf, OwnedWriteHalf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{Notify, mpsc};
use tokio_util::codec::FramedRead;
use tokio_util::sync::CancellationToken;
use tokio_util::task::TaskTracker;
use tracing::{debug, info, warn};

use crate::config::{LinkConfig, LinkId, Route};
use crate::counters::{LinkCells, LinkCounters, bump};
use crate::event::{DownReason, FramingFault, LinkEvent};
use crate::frame::{self, Frame, FrameError, SsdtpCodec};
use crate::ptp;
use crate::raw::{CcsdsStreamCodec, RawStreamError};
use crate::router::{Batch, QueuedTm, Router};

/// Most bytes of TM a writer frames into one socket write.
const WRITE_BATCH_BYTES: usize = 256 * 1024;
/// Read buffer of a connection: a few maximum-size packets.
const READ_BUFFER_BYTES: usize = 256 * 1024;

/// A CCSDS space packet received on a link (the packet-transfer header already removed).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Inbound {
    pub link: LinkId,
    pub packet: Bytes,
}

/// Why a TM packet was refused by [`TmSender::send`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TmSendError {
    #[error("TM packet of {len} bytes does not fit a SpaceWire packet of at most {max} bytes")]
    TooLong { len: usize, max: usize },
    #[error("empty TM packet")]
    Empty,
}

/// Addresses the listeners are actually bound to (port 0 resolved).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LocalAddrs {
    pub nominal: SocketAddr,
    pub redundant: SocketAddr,
    pub raw_ccsds: Option<SocketAddr>,
}

/// What the service holds: inbound TCs, link events, the TM sender and the counters.
#[derive(Debug)]
pub struct LinkChannels {
    pub inbound: mpsc::Receiver<Inbound>,
    pub events: mpsc::Receiver<LinkEvent>,
    pub tm: TmSender,
    pub status: LinkStatus,
}

/// State shared by the handles and the link tasks.
#[derive(Debug)]
struct Shared {
    config: LinkConfig,
    router: Mutex<Router>,
    cells: [LinkCells; 3],
    /// One per port: wakes that port's writer when TM is queued for it.
    wakers: [Notify; 3],
    events: mpsc::Sender<LinkEvent>,
    events_dropped: std::sync::atomic::AtomicU64,
}

impl Shared {
    fn router(&self) -> MutexGuard<'_, Router> {
        // A panic while holding the lock cannot leave the router half-updated in a way that matters
        // more than stopping the link layer would: recover the state.
        self.router
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Raises an event without ever blocking a link task. Frequent per-packet events (EEP,
    /// discards, time-codes, TM drops) only take the first half of the channel, so that a flood of
    /// them cannot crowd out the link state events (up, down, switch, refusal, framing error).
    fn emit(&self, event: LinkEvent) {
        debug!(?event, "link event");
        let per_packet = matches!(
            event,
            LinkEvent::EepDiscarded { .. }
                | LinkEvent::Discarded { .. }
                | LinkEvent::TimeCode { .. }
                | LinkEvent::TmDropped { .. }
        );
        let room = self.events.capacity();
        let reserve = self.events.max_capacity() / 2;
        if (per_packet && room <= reserve) || self.events.try_send(event).is_err() {
            bump(&self.events_dropped);
        }
    }

    fn emit_all(&self, events: Vec<LinkEvent>) {
        for event in events {
            self.emit(event);
        }
    }

    fn wake(&self, wake: [bool; 3]) {
        for link in LinkId::ALL {
            if wake[link.index()] {
                self.wakers[link.index()].notify_one();
            }
        }
    }

    fn cells(&self, link: LinkId) -> &LinkCells {
        &self.cells[link.index()]
    }
}

/// Cloneable handle through which the service sends TM and reports valid TCs.
#[derive(Debug, Clone)]
pub struct TmSender {
    shared: Arc<Shared>,
}

impl TmSender {
    /// Queues one CCSDS TM packet for `route`. Never blocks; the packet-transfer header is added
    /// by the writer. Errors only for a packet that cannot be framed.
    pub fn send(&self, route: Route, packet: Bytes) -> Result<(), TmSendError> {
        let max = self
            .shared
            .config
            .max_packet_len
            .saturating_sub(ptp::HEADER_LEN);
        if packet.len() > max {
            return Err(TmSendError::TooLong {
                len: packet.len(),
                max,
            });
        }
        if packet.is_empty() {
            return Err(TmSendError::Empty);
        }
        let mut events = Vec::new();
        let wake = self.shared.router().submit(route, packet, &mut events);
        self.shared.wake(wake);
        self.shared.emit_all(events);
        Ok(())
    }

    /// Tells the link layer that `link` carried a valid TC: unsolicited TM follows that link.
    pub fn mark_valid_tc(&self, link: LinkId) {
        let mut events = Vec::new();
        self.shared.router().mark_valid_tc(link, &mut events);
        self.shared.emit_all(events);
    }
}

/// Cloneable handle for reading the link counters.
#[derive(Debug, Clone)]
pub struct LinkStatus {
    shared: Arc<Shared>,
}

impl LinkStatus {
    /// A consistent snapshot of the routing state and the per-port counters.
    pub fn counters(&self) -> LinkCounters {
        let router = self.shared.router();
        let ports = LinkId::ALL.map(|link| {
            self.shared
                .cells(link)
                .snapshot(router.is_up(link), router.queued(link))
        });
        LinkCounters {
            ports,
            active_link: router.active(),
            link_switches: router.switches(),
            tm_dropped: router.dropped(),
            tm_held: router.held(),
            events_dropped: self
                .shared
                .events_dropped
                .load(std::sync::atomic::Ordering::Relaxed),
        }
    }
}

/// The bound listeners, ready to [`run`](Links::run).
#[derive(Debug)]
pub struct Links {
    shared: Arc<Shared>,
    listeners: Vec<(LinkId, TcpListener)>,
    inbound: mpsc::Sender<Inbound>,
    local: LocalAddrs,
}

impl Links {
    /// Binds the listeners of `config` (port 0 allowed) and creates the service's channels.
    pub async fn bind(config: LinkConfig) -> io::Result<(Links, LinkChannels)> {
        let nominal = TcpListener::bind(config.nominal).await?;
        let redundant = TcpListener::bind(config.redundant).await?;
        let raw = match config.raw_ccsds {
            Some(addr) => Some(TcpListener::bind(addr).await?),
            None => None,
        };
        let local = LocalAddrs {
            nominal: nominal.local_addr()?,
            redundant: redundant.local_addr()?,
            raw_ccsds: raw.as_ref().map(TcpListener::local_addr).transpose()?,
        };
        let mut listeners = vec![(LinkId::Nominal, nominal), (LinkId::Redundant, redundant)];
        listeners.extend(raw.map(|listener| (LinkId::RawCcsds, listener)));

        let (inbound_tx, inbound_rx) = mpsc::channel(config.inbound_queue_depth.max(1));
        let (events_tx, events_rx) = mpsc::channel(config.event_queue_depth.max(1));
        let shared = Arc::new(Shared {
            router: Mutex::new(Router::new(config.tm_queue_depth)),
            config,
            cells: Default::default(),
            wakers: Default::default(),
            events: events_tx,
            events_dropped: Default::default(),
        });
        let channels = LinkChannels {
            inbound: inbound_rx,
            events: events_rx,
            tm: TmSender {
                shared: shared.clone(),
            },
            status: LinkStatus {
                shared: shared.clone(),
            },
        };
        let links = Links {
            shared,
            listeners,
            inbound: inbound_tx,
            local,
        };
        Ok((links, channels))
    }

    /// The addresses actually bound.
    pub fn local_addrs(&self) -> LocalAddrs {
        self.local
    }

    /// Serves the links until `shutdown` is cancelled, then flushes queued TM and closes.
    pub async fn run(self, shutdown: CancellationToken) {
        let tracker = TaskTracker::new();
        for (link, listener) in self.listeners {
            let context = Context {
                shared: self.shared.clone(),
                inbound: self.inbound.clone(),
                shutdown: shutdown.clone(),
                tracker: tracker.clone(),
            };
            tracker.spawn(accept_loop(context, link, listener));
        }
        drop(self.inbound);
        tracker.close();
        tracker.wait().await;
        let held = self.shared.router().held();
        if held > 0 {
            warn!(held, "link layer stopped with TM held for no link");
        }
    }
}

/// What every link task needs.
#[derive(Debug, Clone)]
struct Context {
    shared: Arc<Shared>,
    inbound: mpsc::Sender<Inbound>,
    shutdown: CancellationToken,
    tracker: TaskTracker,
}

/// How long a new client on a busy link waits for the link's connection to end before it is
/// refused (see the module documentation).
const RECONNECT_GRACE: std::time::Duration = std::time::Duration::from_millis(100);

/// Connects `link` in the router, waiting up to [`RECONNECT_GRACE`] for a busy link to come free.
/// Returns the connection's generation, or `None` if the link is still busy (or at shutdown).
async fn connect_within_grace(
    context: &Context,
    link: LinkId,
    events: &mut Vec<LinkEvent>,
) -> Option<u64> {
    const POLL: std::time::Duration = std::time::Duration::from_millis(5);
    let deadline = tokio::time::Instant::now() + RECONNECT_GRACE;
    loop {
        if let Some(generation) = context.shared.router().connect(link, events) {
            return Some(generation);
        }
        if tokio::time::Instant::now() >= deadline {
            return None;
        }
        tokio::select! {
            _ = context.shutdown.cancelled() => return None,
            _ = tokio::time::sleep(POLL) => {}
        }
    }
}

async fn accept_loop(context: Context, link: LinkId, listener: TcpListener) {
    loop {
        let accepted = tokio::select! {
            _ = context.shutdown.cancelled() => return,
            accepted = listener.accept() => accepted,
        };
        let (stream, peer) = match accepted {
            Ok(accepted) => accepted,
            Err(err) => {
                // Out of descriptors and the like: back off instead of spinning.
                warn!(%link, %err, "accept failed");
                tokio::time::sleep(std::time::Duration::from_millis(100)).await;
                continue;
            }
        };
        let shared = &context.shared;
        let mut events = Vec::new();
        let Some(generation) = connect_within_grace(&context, link, &mut events).await else {
            drop(stream);
            bump(&shared.cells(link).busy_refused);
            warn!(%link, %peer, "second client on a busy link refused");
            shared.emit(LinkEvent::BusyRefused { link, peer });
            continue;
        };
        bump(&shared.cells(link).connections);
        info!(%link, %peer, "link up");
        shared.emit(LinkEvent::Up { link, peer });
        shared.emit_all(events);
        // The writer may have had TM flushed to it from the hold queue.
        shared.wakers[link.index()].notify_one();
        if let Err(err) = stream.set_nodelay(true) {
            debug!(%link, %err, "set_nodelay failed");
        }
        context
            .tracker
            .spawn(serve_connection(context.clone(), link, generation, stream));
    }
}

/// Runs the reader and the writer of one connection, then declares the link down.
async fn serve_connection(context: Context, link: LinkId, generation: u64, stream: TcpStream) {
    let (read_half, write_half) = stream.into_split();
    let connection = CancellationToken::new();
    let reader = read_loop(&context, link, read_half, &connection);
    let writer = write_loop(&context, link, generation, write_half, &connection);
    let (read_end, (write_end, unsent)) = tokio::join!(reader, writer);
    // The first side to stop says why the link went down.
    let reason = match (read_end, write_end) {
        (Some(reason), _) | (None, Some(reason)) => reason,
        (None, None) => DownReason::Closed,
    };
    let shared = &context.shared;
    let mut events = Vec::new();
    let unsent_count = unsent.len();
    let current = shared
        .router()
        .disconnect(link, generation, unsent, &mut events);
    if current {
        info!(%link, ?reason, unsent_count, "link down");
        shared.emit(LinkEvent::Down { link, reason });
        shared.emit_all(events);
        shared.wakers[link.partner().index()].notify_one();
    }
}

/// Reads until the link ends. Returns the reason if the reader ended the connection, `None` if it
/// stopped because the writer did.
async fn read_loop(
    context: &Context,
    link: LinkId,
    read_half: OwnedReadHalf,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let max = context.shared.config.max_packet_len;
    let reason = if link.is_spacewire() {
        let codec = SsdtpCodec::new(max);
        let frames = FramedRead::with_capacity(read_half, codec, READ_BUFFER_BYTES);
        read_spacewire(context, link, frames, connection).await
    } else {
        let codec = CcsdsStreamCodec::new(max.min(crate::raw::MAX_SPACE_PACKET_LEN));
        let packets = FramedRead::with_capacity(read_half, codec, READ_BUFFER_BYTES);
        read_raw(context, link, packets, connection).await
    };
    // At shutdown the writer still flushes its queue, so only a real link end stops it.
    if reason.is_some_and(|reason| reason != DownReason::Shutdown) {
        connection.cancel();
    }
    reason
}

/// Hands a packet to the service unless the connection or the service goes away first.
async fn deliver(
    context: &Context,
    connection: &CancellationToken,
    inbound: Inbound,
) -> Result<(), Option<DownReason>> {
    let len = inbound.packet.len();
    let link = inbound.link;
    tokio::select! {
        sent = context.inbound.send(inbound) => match sent {
            Ok(()) => {
                bump(&context.shared.cells(link).packets_in);
                debug!(%link, len, "packet in");
                Ok(())
            }
            Err(_) => Err(Some(DownReason::ServiceGone)),
        },
        _ = connection.cancelled() => Err(None),
        _ = context.shutdown.cancelled() => Err(Some(DownReason::Shutdown)),
    }
}

async fn read_spacewire(
    context: &Context,
    link: LinkId,
    mut frames: FramedRead<OwnedReadHalf, SsdtpCodec>,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let shared = &context.shared;
    let cells = shared.cells(link);
    let own_address = shared.config.ipu_logical_address;
    loop {
        let next = tokio::select! {
            _ = connection.cancelled() => return None,
            _ = context.shutdown.cancelled() => return Some(DownReason::Shutdown),
            next = frames.next() => next,
        };
        match next {
            None => return Some(DownReason::Closed),
            Some(Ok(Frame::Packet(spw_packet))) => match ptp::unwrap(spw_packet, own_address) {
                Ok(packet) => {
                    if let Err(reason) =
                        deliver(context, connection, Inbound { link, packet }).await
                    {
                        return reason;
                    }
                }
                Err(reason) => {
                    bump(&cells.discarded);
                    warn!(%link, %reason, "packet discarded");
                    shared.emit(LinkEvent::Discarded { link, reason });
                }
            },
            Some(Ok(Frame::ErrorEnd(spw_packet))) => {
                bump(&cells.eep_discarded);
                warn!(%link, len = spw_packet.len(), "EEP packet discarded");
                shared.emit(LinkEvent::EepDiscarded {
                    link,
                    len: spw_packet.len(),
                    at_link_loss: false,
                });
            }
            Some(Ok(Frame::TimeCode { code, .. })) => {
                bump(&cells.time_codes);
                shared.emit(LinkEvent::TimeCode { link, code });
            }
            Some(Err(FrameError::Truncated { buffered })) => {
                // A SpaceWire receiver ends a packet cut by link loss with EEP.
                bump(&cells.eep_discarded);
                warn!(%link, len = buffered, "link lost inside a packet");
                shared.emit(LinkEvent::EepDiscarded {
                    link,
                    len: buffered,
                    at_link_loss: true,
                });
                return Some(DownReason::Closed);
            }
            Some(Err(FrameError::Io(err))) => return Some(DownReason::Io(err.kind())),
            Some(Err(err)) => {
                bump(&cells.framing_errors);
                warn!(%link, %err, "framing error: closing the link");
                if let Some(fault) = FramingFault::from_frame_error(&err) {
                    shared.emit(LinkEvent::FramingError { link, fault });
                }
                return Some(DownReason::FramingError);
            }
        }
    }
}

async fn read_raw(
    context: &Context,
    link: LinkId,
    mut packets: FramedRead<OwnedReadHalf, CcsdsStreamCodec>,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let shared = &context.shared;
    let cells = shared.cells(link);
    loop {
        let next = tokio::select! {
            _ = connection.cancelled() => return None,
            _ = context.shutdown.cancelled() => return Some(DownReason::Shutdown),
            next = packets.next() => next,
        };
        match next {
            None => return Some(DownReason::Closed),
            Some(Ok(packet)) => {
                if let Err(reason) = deliver(context, connection, Inbound { link, packet }).await {
                    return reason;
                }
            }
            Some(Err(RawStreamError::Truncated(len))) => {
                bump(&cells.eep_discarded);
                shared.emit(LinkEvent::EepDiscarded {
                    link,
                    len,
                    at_link_loss: true,
                });
                return Some(DownReason::Closed);
            }
            Some(Err(RawStreamError::Io(err))) => return Some(DownReason::Io(err.kind())),
            Some(Err(err)) => {
                bump(&cells.framing_errors);
                warn!(%link, %err, "raw stream error: closing the port");
                if let Some(fault) = FramingFault::from_raw_error(&err) {
                    shared.emit(LinkEvent::FramingError { link, fault });
                }
                return Some(DownReason::FramingError);
            }
        }
    }
}

/// Appends one TM packet, framed for `link`, to `dst`.
fn encode_tm(link: LinkId, obc_address: u8, packet: &[u8], dst: &mut BytesMut) {
    if link.is_spacewire() {
        let spw_len = ptp::HEADER_LEN + packet.len();
        frame::write_frame_header(frame::FLAG_EOP, 0, spw_len as u128, dst);
        ptp::wrap_into(obc_address, packet, dst);
    } else {
        dst.extend_from_slice(packet);
    }
}

/// Writes TM until the connection ends. Returns why the writer ended it (if it did) and the TM it
/// had taken but not finished writing.
async fn write_loop(
    context: &Context,
    link: LinkId,
    generation: u64,
    mut write_half: OwnedWriteHalf,
    connection: &CancellationToken,
) -> (Option<DownReason>, Vec<QueuedTm>) {
    let shared = &context.shared;
    let waker = &shared.wakers[link.index()];
    let write_timeout = shared.config.write_timeout;
    let obc_address = shared.config.obc_logical_address;
    let mut buffer = BytesMut::with_capacity(WRITE_BATCH_BYTES + 2 * frame::HEADER_LEN);
    let end = loop {
        let batch = shared
            .router()
            .take_batch(link, generation, WRITE_BATCH_BYTES);
        let batch = match batch {
            Batch::Stale => break None,
            Batch::Work(batch) if batch.is_empty() => {
                if context.shutdown.is_cancelled() {
                    break Some(DownReason::Shutdown);
                }
                tokio::select! {
                    _ = waker.notified() => continue,
                    _ = connection.cancelled() => break None,
                    _ = context.shutdown.cancelled() => continue,
                }
            }
            Batch::Work(batch) => batch,
        };
        buffer.clear();
        for tm in &batch {
            encode_tm(link, obc_address, &tm.packet, &mut buffer);
        }
        let written = tokio::select! {
            written = tokio::time::timeout(write_timeout, write_half.write_all(&buffer)) => written,
            _ = connection.cancelled() => {
                connection.cancel();
                return (None, batch);
            }
        };
        match written {
            Ok(Ok(())) => {
                let cells = shared.cells(link);
                for tm in &batch {
                    bump(&cells.packets_out);
                    debug!(%link, len = tm.packet.len(), "TM out");
                }
            }
            Ok(Err(err)) => {
                connection.cancel();
                return (Some(DownReason::Io(err.kind())), batch);
            }
            Err(_elapsed) => {
                warn!(%link, ?write_timeout, "client does not read its TM: link declared lost");
                connection.cancel();
                return (Some(DownReason::WriteStalled), batch);
            }
        }
    };
    // Best effort: the peer sees an orderly close after the last TM.
    let _ = tokio::time::timeout(write_timeout, write_half.shutdown()).await;
    connection.cancel();
    (end, Vec::new())
}

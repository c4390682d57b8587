//! The link tasks: listeners for the nominal and redundant SpaceWire links (TCP, and optionally a
//! Unix-domain socket each) and the optional raw-CCSDS ground port, one client per link, a reader
//! and a writer per connection, and the handles the service uses (IPU ICD section 1).
//!
//! - A connection is the link in Run state; its end is link loss. Who gets a link follows
//!   [`crate::ownership`] (`docs/icd.md` section 1.1): a connection on a busy link is refused and
//!   closed at once, never queued and never holding the accept loop; after a link's connection
//!   ends, the newest connection within the reconnect grace gets it. The IPU looks at the serving
//!   connection's socket when another connection arrives, so a client that closes and reconnects
//!   at once is served even before the reader has seen its close. Refusal events are limited to
//!   one per [`LinkConfig::refusal_event_interval`] per port.
//! - The reader decodes SSDTP2 frames ([`crate::frame`]), checks the ECSS-E-ST-50-53C header
//!   ([`crate::ptp`]) and hands each CCSDS packet to the service on a bounded channel: a service that
//!   is slow to take TCs slows the client down through TCP, it never grows a queue. A packet begun
//!   and not ended within [`LinkConfig::partial_frame_timeout`] cuts the connection (as a link loss
//!   inside a packet: EEP), and so does silence beyond [`LinkConfig::idle_timeout`] if one is set.
//!   Accepted TCP sockets get TCP keepalive ([`LinkConfig::keepalive`]).
//! - The raw-CCSDS ground port is read-only unless [`LinkConfig::raw_ccsds_commanding`]: its TCs
//!   are discarded and counted ([`DiscardReason::ReadOnlyPort`]), never handed to the service.
//! - The writer takes batches of TM from the [router](crate::router), frames and writes them. A write
//!   that does not finish within [`LinkConfig::write_timeout`] declares the client stalled: the link is
//!   closed as lost and its TM (the unfinished batch included) is re-routed, so a client that does not
//!   read can neither stall the IPU nor grow memory. A TM whose write was cut may thus be sent twice
//!   (once on each link): the link layer prefers a duplicate to a loss.
//! - Graceful shutdown, in two steps. [`Intake::stop`] (the service's first step) stops the
//!   readers: each hands over the complete packets it has already read from its socket, then reads
//!   no more, and the inbound channel closes once the last reader has stopped, so the service can
//!   answer every TC that was read before it lets the link layer go. Then, on cancellation of the
//!   token given to [`Links::run`], the listeners stop, the writers flush what is queued for them
//!   (each write still bounded by the write timeout) and close.

use std::io;
use std::mem::MaybeUninit;
use std::net::SocketAddr;
use std::os::fd::{AsFd, OwnedFd};
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use bytes::{Bytes, BytesMut};
use tokio::io::{AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream, UnixListener, UnixStream};
use tokio::sync::{Notify, mpsc};
use tokio::time::{Instant, sleep_until};
use tokio_util::codec::Decoder;
use tokio_util::sync::CancellationToken;
use tokio_util::task::TaskTracker;
use tracing::{debug, info, warn};

use crate::config::{LinkConfig, LinkId, Route};
use crate::counters::{LinkCells, LinkCounters, bump};
use crate::event::{DiscardReason, DownReason, FramingFault, LinkEvent, Peer};
use crate::frame::{self, Frame, FrameError, SsdtpCodec};
use crate::ownership::Ticket;
use crate::ptp;
use crate::raw::{CcsdsStreamCodec, RawStreamError};
use crate::router::{Admission, Batch, QueuedTm, Router};

/// Most bytes of TM a writer frames into one socket write.
const WRITE_BATCH_BYTES: usize = 256 * 1024;
/// Read buffer of a connection: a few maximum-size packets.
const READ_BUFFER_BYTES: usize = 256 * 1024;
/// Free room below which the read buffer grows before the next read.
const MIN_READ_ROOM: usize = 4096;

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

/// What the service holds: inbound TCs, link events, the TM sender, the counters, and the switch
/// that stops the readers.
#[derive(Debug)]
pub struct LinkChannels {
    pub inbound: mpsc::Receiver<Inbound>,
    pub events: mpsc::Receiver<LinkEvent>,
    pub tm: TmSender,
    pub status: LinkStatus,
    pub intake: Intake,
}

/// A second handle on the socket of the connection serving a port, to see whether its client
/// has closed before the reader has (see [`peer_has_closed`]).
#[derive(Debug)]
struct Probe {
    generation: u64,
    socket: OwnedFd,
}

/// State shared by the handles and the link tasks.
#[derive(Debug)]
struct Shared {
    config: LinkConfig,
    router: Mutex<Router>,
    /// One per port, locked before the router: the probe of the connection serving it.
    probes: [Mutex<Option<Probe>>; 3],
    cells: [LinkCells; 3],
    /// One per port: wakes that port's writer when TM is queued for it.
    wakers: [Notify; 3],
    /// One per port: wakes the port's handover candidates when its ownership changes.
    handovers: [Notify; 3],
    events: mpsc::Sender<LinkEvent>,
    events_dropped: std::sync::atomic::AtomicU64,
    /// The readers' way to the service; taken away by [`Intake::stop`], so that the channel
    /// closes when the last reader has dropped its clone.
    inbound: Mutex<Option<mpsc::Sender<Inbound>>>,
    /// Cancelled by [`Intake::stop`]: readers read no more.
    intake: CancellationToken,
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

    /// A reader's sender of inbound packets, unless the intake has stopped.
    fn inbound(&self) -> Option<mpsc::Sender<Inbound>> {
        self.inbound
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .clone()
    }

    fn probe(&self, link: LinkId) -> MutexGuard<'_, Option<Probe>> {
        // A probe is replaced whole; a poisoned lock holds a consistent one.
        self.probes[link.index()]
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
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
    /// This is no link switch (ICD section 1: the switch is the failover when a link is lost).
    pub fn mark_valid_tc(&self, link: LinkId) {
        self.shared.router().mark_valid_tc(link);
    }
}

/// Cloneable handle that stops the readers of every link (the first step of a graceful shutdown).
#[derive(Debug, Clone)]
pub struct Intake {
    shared: Arc<Shared>,
}

impl Intake {
    /// Stops reading from the links: every reader hands over the complete packets it has already
    /// read, then stops, and the inbound channel closes when the last one has. Connections stay
    /// up and their writers keep writing TM; a connection arriving from now on is served for TM
    /// only.
    pub fn stop(&self) {
        self.shared.intake.cancel();
        self.shared
            .inbound
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .take();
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

/// A listener of one port: TCP, or a Unix-domain socket (whose file is removed at the end).
#[derive(Debug)]
enum Listener {
    Tcp(TcpListener),
    Unix {
        listener: UnixListener,
        path: PathBuf,
    },
}

/// An accepted connection.
#[derive(Debug)]
enum Connection {
    Tcp(TcpStream),
    Unix(UnixStream),
}

impl Listener {
    async fn accept(&self) -> io::Result<(Connection, Peer)> {
        match self {
            Listener::Tcp(listener) => {
                let (stream, peer) = listener.accept().await?;
                Ok((Connection::Tcp(stream), Peer::Tcp(peer)))
            }
            Listener::Unix { listener, .. } => {
                let (stream, _unnamed) = listener.accept().await?;
                Ok((Connection::Unix(stream), Peer::Unix))
            }
        }
    }
}

impl Connection {
    /// A probe on this connection's socket, for when it serves a port as `generation`. `None` if
    /// the socket cannot be duplicated (out of descriptors): the connection is then taken as live
    /// until its reader sees its end.
    fn probe(&self, generation: u64) -> Option<Probe> {
        let fd = match self {
            Connection::Tcp(stream) => stream.as_fd(),
            Connection::Unix(stream) => stream.as_fd(),
        };
        let socket = fd
            .try_clone_to_owned()
            .inspect_err(|err| debug!(%err, "cannot duplicate a link socket"))
            .ok()?;
        // Shared with the original descriptor already (tokio's sockets are non-blocking); set
        // again so that a peek can never block.
        socket2::SockRef::from(&socket).set_nonblocking(true).ok()?;
        Some(Probe { generation, socket })
    }
}

/// True if the client of `probe`'s connection has closed it (end of stream or reset) with
/// nothing left unread. Never blocks.
fn peer_has_closed(probe: &Probe) -> bool {
    let mut byte = [MaybeUninit::<u8>::uninit(); 1];
    match socket2::SockRef::from(&probe.socket).peek(&mut byte) {
        Ok(0) => true,
        Ok(_) => false,
        Err(err) => !matches!(
            err.kind(),
            io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted
        ),
    }
}

/// Disables Nagle and sets TCP keepalive on an accepted link socket.
fn configure_tcp(stream: &TcpStream, config: &LinkConfig) -> io::Result<()> {
    stream.set_nodelay(true)?;
    if let Some(keepalive) = config.keepalive {
        let params = socket2::TcpKeepalive::new()
            .with_time(keepalive.idle)
            .with_interval(keepalive.interval)
            .with_retries(keepalive.retries);
        socket2::SockRef::from(stream).set_tcp_keepalive(&params)?;
    }
    Ok(())
}

/// Binds a Unix-domain socket at `path` with file mode `mode`. A socket file left by an IPU that
/// is gone is replaced; one that still accepts connections, or any other file, is an error.
fn bind_unix(path: &Path, mode: u32) -> io::Result<UnixListener> {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_socket() => {
            if std::os::unix::net::UnixStream::connect(path).is_ok() {
                return Err(io::Error::new(
                    io::ErrorKind::AddrInUse,
                    format!("{}: another process serves this socket", path.display()),
                ));
            }
            std::fs::remove_file(path)?;
        }
        Ok(_) => {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!("{}: exists and is not a socket", path.display()),
            ));
        }
        Err(err) if err.kind() == io::ErrorKind::NotFound => {}
        Err(err) => return Err(err),
    }
    let listener = UnixListener::bind(path)?;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode))?;
    Ok(listener)
}

/// The bound listeners, ready to [`run`](Links::run).
#[derive(Debug)]
pub struct Links {
    shared: Arc<Shared>,
    listeners: Vec<(LinkId, Listener)>,
    local: LocalAddrs,
}

impl Links {
    /// Binds the listeners of `config` (port 0 allowed) and creates the service's channels.
    /// A listener address that is not loopback is refused (`InvalidInput`, with a
    /// [`RemoteListenError`](crate::RemoteListenError)) unless [`LinkConfig::allow_remote`].
    pub async fn bind(config: LinkConfig) -> io::Result<(Links, LinkChannels)> {
        config
            .check_listen_addresses()
            .map_err(|err| io::Error::new(io::ErrorKind::InvalidInput, err))?;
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
        let mut listeners = vec![
            (LinkId::Nominal, Listener::Tcp(nominal)),
            (LinkId::Redundant, Listener::Tcp(redundant)),
        ];
        listeners.extend(raw.map(|listener| (LinkId::RawCcsds, Listener::Tcp(listener))));
        let unix_paths = [
            (LinkId::Nominal, &config.nominal_unix),
            (LinkId::Redundant, &config.redundant_unix),
        ];
        for (link, path) in unix_paths {
            if let Some(path) = path {
                let listener = bind_unix(path, config.unix_mode)?;
                let path = path.clone();
                listeners.push((link, Listener::Unix { listener, path }));
            }
        }

        let (inbound_tx, inbound_rx) = mpsc::channel(config.inbound_queue_depth.max(1));
        let (events_tx, events_rx) = mpsc::channel(config.event_queue_depth.max(1));
        let shared = Arc::new(Shared {
            router: Mutex::new(
                Router::new(config.tm_queue_depth, config.reconnect_grace)
                    .with_ground_tap(config.ground_tap),
            ),
            config,
            probes: Default::default(),
            cells: Default::default(),
            wakers: Default::default(),
            handovers: Default::default(),
            events: events_tx,
            events_dropped: Default::default(),
            inbound: Mutex::new(Some(inbound_tx)),
            intake: CancellationToken::new(),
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
            intake: Intake {
                shared: shared.clone(),
            },
        };
        let links = Links {
            shared,
            listeners,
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
                shutdown: shutdown.clone(),
                tracker: tracker.clone(),
            };
            tracker.spawn(accept_loop(context, link, listener));
        }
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
    shutdown: CancellationToken,
    tracker: TaskTracker,
}

async fn accept_loop(context: Context, link: LinkId, listener: Listener) {
    loop {
        let accepted = tokio::select! {
            _ = context.shutdown.cancelled() => break,
            accepted = listener.accept() => accepted,
        };
        match accepted {
            Ok((connection, peer)) => admit(&context, link, connection, peer),
            Err(err) => {
                // Out of descriptors and the like: back off instead of spinning.
                warn!(%link, %err, "accept failed");
                tokio::time::sleep(Duration::from_millis(100)).await;
            }
        }
    }
    if let Listener::Unix { path, .. } = &listener
        && let Err(err) = std::fs::remove_file(path)
    {
        debug!(%link, path = %path.display(), %err, "socket file not removed");
    }
}

/// Decides at once what becomes of a connection that has just arrived: it serves the link, waits
/// in the link's handover (in a task of its own), or is refused.
fn admit(context: &Context, link: LinkId, connection: Connection, peer: Peer) {
    let shared = &context.shared;
    let mut events = Vec::new();
    let mut probe = shared.probe(link);
    let owner_closed = probe
        .as_ref()
        .map(|probe| (probe.generation, peer_has_closed(probe)));
    let admission = shared
        .router()
        .arrive(link, Instant::now(), owner_closed, &mut events);
    match admission {
        Admission::Serve(generation) => {
            *probe = connection.probe(generation);
            drop(probe);
            serve(context, link, generation, connection, peer, events);
        }
        Admission::Wait(ticket) => {
            drop(probe);
            // An earlier candidate, if any, has just been replaced: let it see that.
            shared.handovers[link.index()].notify_waiters();
            let context_for_task = context.clone();
            context.tracker.spawn(async move {
                wait_for_handover(context_for_task, link, ticket, connection, peer).await;
            });
        }
        Admission::Pending(_) | Admission::Refuse => {
            drop(probe);
            refuse(context, link, connection, peer);
        }
    }
}

/// Waits in the handover of `link` until the candidate `ticket` is served or refused.
async fn wait_for_handover(
    context: Context,
    link: LinkId,
    ticket: Ticket,
    connection: Connection,
    peer: Peer,
) {
    let shared = &context.shared;
    // The old connection's client has closed: its tasks end as soon as they run.
    let patience = Instant::now() + shared.config.reconnect_grace + shared.config.write_timeout;
    loop {
        let changed = shared.handovers[link.index()].notified();
        tokio::pin!(changed);
        changed.as_mut().enable();
        let mut events = Vec::new();
        let now = Instant::now();
        let mut probe = shared.probe(link);
        let promotion = shared.router().promote(link, ticket, now, &mut events);
        let until = match promotion {
            Admission::Serve(generation) => {
                *probe = connection.probe(generation);
                drop(probe);
                serve(&context, link, generation, connection, peer, events);
                return;
            }
            Admission::Pending(until) => until,
            Admission::Wait(_) | Admission::Refuse => {
                drop(probe);
                refuse(&context, link, connection, peer);
                return;
            }
        };
        drop(probe);
        if now >= patience {
            shared.router().withdraw(link, ticket);
            refuse(&context, link, connection, peer);
            return;
        }
        let wake = until.map_or(patience, |until| until.min(patience));
        tokio::select! {
            () = &mut changed => {}
            () = sleep_until(wake) => {}
            () = context.shutdown.cancelled() => {
                shared.router().withdraw(link, ticket);
                return;
            }
        }
    }
}

/// Closes a refused connection and counts it; raises the refusal event within its rate limit.
fn refuse(context: &Context, link: LinkId, connection: Connection, peer: Peer) {
    drop(connection);
    let shared = &context.shared;
    bump(&shared.cells(link).busy_refused);
    let interval = shared.config.refusal_event_interval;
    match shared.router().refused(link, Instant::now(), interval) {
        Some(suppressed) => {
            warn!(%link, %peer, suppressed, "client on a busy link refused");
            shared.emit(LinkEvent::BusyRefused {
                link,
                peer,
                suppressed,
            });
        }
        None => debug!(%link, %peer, "client on a busy link refused"),
    }
}

/// Starts serving `connection` as the link's connection `generation`.
fn serve(
    context: &Context,
    link: LinkId,
    generation: u64,
    connection: Connection,
    peer: Peer,
    events: Vec<LinkEvent>,
) {
    let shared = &context.shared;
    bump(&shared.cells(link).connections);
    info!(%link, %peer, "link up");
    shared.emit(LinkEvent::Up { link, peer });
    shared.emit_all(events);
    // The writer may have had TM flushed to it from the hold queue.
    shared.wakers[link.index()].notify_one();
    let context = context.clone();
    context.tracker.clone().spawn(async move {
        match connection {
            Connection::Tcp(stream) => {
                if let Err(err) = configure_tcp(&stream, &context.shared.config) {
                    debug!(%link, %err, "socket options not set");
                }
                let (read_half, write_half) = stream.into_split();
                serve_connection(&context, link, generation, read_half, write_half).await;
            }
            Connection::Unix(stream) => {
                let (read_half, write_half) = stream.into_split();
                serve_connection(&context, link, generation, read_half, write_half).await;
            }
        }
    });
}

/// Runs the reader and the writer of one connection, then declares the link down.
async fn serve_connection<R, W>(
    context: &Context,
    link: LinkId,
    generation: u64,
    read_half: R,
    write_half: W,
) where
    R: AsyncRead + Unpin,
    W: AsyncWrite + Unpin,
{
    let connection = CancellationToken::new();
    let reader = read_loop(context, link, read_half, &connection);
    let writer = write_loop(context, link, generation, write_half, &connection);
    let (read_end, (write_end, unsent)) = tokio::join!(reader, writer);
    // The first side to stop says why the link went down.
    let reason = match (read_end, write_end) {
        (Some(reason), _) | (None, Some(reason)) => reason,
        (None, None) => DownReason::Closed,
    };
    let shared = &context.shared;
    let mut events = Vec::new();
    let unsent_count = unsent.len();
    let mut probe = shared.probe(link);
    let current = shared
        .router()
        .disconnect(link, generation, unsent, Instant::now(), &mut events);
    if current {
        // The last handle on the socket: the client sees the close now.
        *probe = None;
    }
    drop(probe);
    if current {
        info!(%link, %reason, unsent_count, "link down");
        shared.emit(LinkEvent::Down { link, reason });
        shared.emit_all(events);
        shared.wakers[link.partner().index()].notify_one();
        shared.handovers[link.index()].notify_waiters();
    }
}

/// A decoder that can tell whether it holds part of a packet it has not returned yet.
trait PacketDecoder: Decoder {
    fn is_mid_packet(&self) -> bool;
}

impl PacketDecoder for SsdtpCodec {
    fn is_mid_packet(&self) -> bool {
        SsdtpCodec::is_mid_packet(self)
    }
}

impl PacketDecoder for CcsdsStreamCodec {
    fn is_mid_packet(&self) -> bool {
        // It leaves an unfinished packet in the caller's buffer.
        false
    }
}

/// What [`PacketReader::next`] found.
enum Next<T, E> {
    /// A complete unit (packet or time-code).
    Unit(T),
    /// The client closed the stream after its last complete unit.
    Closed,
    /// The decoder refused the stream, the socket failed, or the stream ended inside a packet.
    Error(E),
    /// A timeout cut the connection; the decoder's truncation error if a packet was cut short.
    TimedOut(DownReason, Option<E>),
    /// The connection (`None`) or the IPU (`Some(Shutdown)`) is stopping.
    Stopped(Option<DownReason>),
}

/// Reads units off a stream with the link's partial-frame and idle timeouts.
struct PacketReader<R, D> {
    reader: R,
    decoder: D,
    buffer: BytesMut,
    /// When the oldest packet not yet ended began (approximately: the read that brought it).
    packet_since: Option<Instant>,
    last_input: Instant,
    partial_frame_timeout: Duration,
    idle_timeout: Option<Duration>,
}

impl<R: AsyncRead + Unpin, D: PacketDecoder> PacketReader<R, D> {
    fn new(reader: R, decoder: D, config: &LinkConfig) -> Self {
        Self {
            reader,
            decoder,
            buffer: BytesMut::with_capacity(READ_BUFFER_BYTES),
            packet_since: None,
            last_input: Instant::now(),
            partial_frame_timeout: config.partial_frame_timeout,
            idle_timeout: config.idle_timeout,
        }
    }

    /// Notes whether a packet is in progress now, keeping the start of one already running.
    fn track_partial(&mut self) {
        let partial = !self.buffer.is_empty() || self.decoder.is_mid_packet();
        self.packet_since = match self.packet_since {
            Some(since) if partial => Some(since),
            None if partial => Some(Instant::now()),
            _ => None,
        };
    }

    /// The earliest timeout ahead, and what it would cut.
    fn deadline(&self) -> Option<(Instant, DownReason)> {
        let partial = self.packet_since.map(|since| {
            (
                since + self.partial_frame_timeout,
                DownReason::PartialFrameTimeout,
            )
        });
        let idle = self
            .idle_timeout
            .map(|idle| (self.last_input + idle, DownReason::IdleTimeout));
        match (partial, idle) {
            (Some(p), Some(i)) => Some(if i.0 < p.0 { i } else { p }),
            (p, i) => p.or(i),
        }
    }

    /// The next unit. Once `shutdown` or `intake` is cancelled, the units already in the buffer
    /// are still returned, and nothing more is read.
    async fn next(
        &mut self,
        connection: &CancellationToken,
        shutdown: &CancellationToken,
        intake: &CancellationToken,
    ) -> Next<D::Item, D::Error> {
        loop {
            match self.decoder.decode(&mut self.buffer) {
                Ok(Some(unit)) => {
                    // A unit that ends a packet (or a time-code between packets) ends its timer.
                    if !self.decoder.is_mid_packet() {
                        self.packet_since = None;
                    }
                    self.track_partial();
                    return Next::Unit(unit);
                }
                Ok(None) => self.track_partial(),
                Err(err) => return Next::Error(err),
            }
            if shutdown.is_cancelled() || intake.is_cancelled() {
                return Next::Stopped(Some(DownReason::Shutdown));
            }
            if self.buffer.capacity() - self.buffer.len() < MIN_READ_ROOM {
                self.buffer.reserve(READ_BUFFER_BYTES);
            }
            let deadline = self.deadline();
            tokio::select! {
                read = self.reader.read_buf(&mut self.buffer) => match read {
                    Ok(0) => return self.end_of_stream(),
                    Ok(_) => self.last_input = Instant::now(),
                    Err(err) => return Next::Error(err.into()),
                },
                () = sleep_until(deadline.map_or_else(Instant::now, |(at, _)| at)),
                    if deadline.is_some() =>
                {
                    let reason = deadline.map_or(DownReason::Closed, |(_, reason)| reason);
                    let truncated = self.decoder.decode_eof(&mut self.buffer).err();
                    return Next::TimedOut(reason, truncated);
                }
                () = connection.cancelled() => return Next::Stopped(None),
                () = shutdown.cancelled() => return Next::Stopped(Some(DownReason::Shutdown)),
                () = intake.cancelled() => return Next::Stopped(Some(DownReason::Shutdown)),
            }
        }
    }

    fn end_of_stream(&mut self) -> Next<D::Item, D::Error> {
        match self.decoder.decode_eof(&mut self.buffer) {
            Ok(Some(unit)) => Next::Unit(unit),
            Ok(None) => Next::Closed,
            Err(err) => Next::Error(err),
        }
    }
}

/// Reads until the link ends. Returns the reason if the reader ended the connection, `None` if it
/// stopped because the writer did.
async fn read_loop<R: AsyncRead + Unpin>(
    context: &Context,
    link: LinkId,
    read_half: R,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let config = &context.shared.config;
    let max = config.max_packet_len;
    // The intake has stopped (graceful shutdown): this connection is served for TM only.
    let Some(inbound) = context.shared.inbound() else {
        return Some(DownReason::Shutdown);
    };
    let reason = if link.is_spacewire() {
        let frames = PacketReader::new(read_half, SsdtpCodec::new(max), config);
        read_spacewire(context, &inbound, link, frames, connection).await
    } else {
        let codec = CcsdsStreamCodec::new(max.min(crate::raw::MAX_SPACE_PACKET_LEN));
        let packets = PacketReader::new(read_half, codec, config);
        read_raw(context, &inbound, link, packets, connection).await
    };
    // At shutdown the writer still flushes its queue, so only a real link end stops it.
    if reason.is_some_and(|reason| reason != DownReason::Shutdown) {
        connection.cancel();
    }
    reason
}

/// Hands a packet to the service unless the connection or the service goes away first. A stopped
/// intake does not stop the delivery of a packet already read: the service drains the channel.
async fn deliver(
    context: &Context,
    sender: &mpsc::Sender<Inbound>,
    connection: &CancellationToken,
    inbound: Inbound,
) -> Result<(), Option<DownReason>> {
    let len = inbound.packet.len();
    let link = inbound.link;
    tokio::select! {
        sent = sender.send(inbound) => match sent {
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

/// Counts and raises a packet cut short by the end of its connection: a SpaceWire receiver ends
/// such a packet with EEP.
fn packet_cut_at_link_loss(shared: &Shared, link: LinkId, len: usize) {
    bump(&shared.cells(link).eep_discarded);
    warn!(%link, len, "link lost inside a packet");
    shared.emit(LinkEvent::EepDiscarded {
        link,
        len,
        at_link_loss: true,
    });
}

fn discard(shared: &Shared, link: LinkId, reason: DiscardReason) {
    bump(&shared.cells(link).discarded);
    warn!(%link, %reason, "packet discarded");
    shared.emit(LinkEvent::Discarded { link, reason });
}

async fn read_spacewire<R: AsyncRead + Unpin>(
    context: &Context,
    sender: &mpsc::Sender<Inbound>,
    link: LinkId,
    mut frames: PacketReader<R, SsdtpCodec>,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let shared = &context.shared;
    let cells = shared.cells(link);
    let own_address = shared.config.ipu_logical_address;
    loop {
        match frames
            .next(connection, &context.shutdown, &shared.intake)
            .await
        {
            Next::Unit(Frame::Packet(spw_packet)) => match ptp::unwrap(spw_packet, own_address) {
                Ok(packet) => {
                    if let Err(reason) =
                        deliver(context, sender, connection, Inbound { link, packet }).await
                    {
                        return reason;
                    }
                }
                Err(reason) => discard(shared, link, DiscardReason::Header(reason)),
            },
            Next::Unit(Frame::ErrorEnd(spw_packet)) => {
                bump(&cells.eep_discarded);
                warn!(%link, len = spw_packet.len(), "EEP packet discarded");
                shared.emit(LinkEvent::EepDiscarded {
                    link,
                    len: spw_packet.len(),
                    at_link_loss: false,
                });
            }
            Next::Unit(Frame::TimeCode { code, .. }) => {
                bump(&cells.time_codes);
                shared.emit(LinkEvent::TimeCode { link, code });
            }
            Next::Closed => return Some(DownReason::Closed),
            Next::Error(FrameError::Truncated { buffered }) => {
                packet_cut_at_link_loss(shared, link, buffered);
                return Some(DownReason::Closed);
            }
            Next::Error(FrameError::Io(err)) => return Some(DownReason::Io(err.kind())),
            Next::Error(err) => {
                bump(&cells.framing_errors);
                warn!(%link, %err, "framing error: closing the link");
                if let Some(fault) = FramingFault::from_frame_error(&err) {
                    shared.emit(LinkEvent::FramingError { link, fault });
                }
                return Some(DownReason::FramingError);
            }
            Next::TimedOut(reason, truncated) => {
                warn!(%link, %reason, "link cut");
                if let Some(FrameError::Truncated { buffered }) = truncated {
                    packet_cut_at_link_loss(shared, link, buffered);
                }
                return Some(reason);
            }
            Next::Stopped(reason) => return reason,
        }
    }
}

async fn read_raw<R: AsyncRead + Unpin>(
    context: &Context,
    sender: &mpsc::Sender<Inbound>,
    link: LinkId,
    mut packets: PacketReader<R, CcsdsStreamCodec>,
    connection: &CancellationToken,
) -> Option<DownReason> {
    let shared = &context.shared;
    let commanding = shared.config.raw_ccsds_commanding;
    loop {
        match packets
            .next(connection, &context.shutdown, &shared.intake)
            .await
        {
            Next::Unit(packet) if commanding => {
                let inbound = Inbound { link, packet };
                if let Err(reason) = deliver(context, sender, connection, inbound).await {
                    return reason;
                }
            }
            Next::Unit(_) => discard(shared, link, DiscardReason::ReadOnlyPort),
            Next::Closed => return Some(DownReason::Closed),
            Next::Error(RawStreamError::Truncated(len)) => {
                packet_cut_at_link_loss(shared, link, len);
                return Some(DownReason::Closed);
            }
            Next::Error(RawStreamError::Io(err)) => return Some(DownReason::Io(err.kind())),
            Next::Error(err) => {
                bump(&shared.cells(link).framing_errors);
                warn!(%link, %err, "raw stream error: closing the port");
                if let Some(fault) = FramingFault::from_raw_error(&err) {
                    shared.emit(LinkEvent::FramingError { link, fault });
                }
                return Some(DownReason::FramingError);
            }
            Next::TimedOut(reason, truncated) => {
                warn!(%link, %reason, "port cut");
                if let Some(RawStreamError::Truncated(len)) = truncated {
                    packet_cut_at_link_loss(shared, link, len);
                }
                return Some(reason);
            }
            Next::Stopped(reason) => return reason,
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
async fn write_loop<W: AsyncWrite + Unpin>(
    context: &Context,
    link: LinkId,
    generation: u64,
    mut write_half: W,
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
                warn!(
                    %link,
                    write_timeout_ms = write_timeout.as_millis(),
                    "client does not read its TM: link declared lost"
                );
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A connected loopback pair: (client, accepted server side).
    async fn tcp_pair() -> (TcpStream, TcpStream) {
        let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
        let client = TcpStream::connect(listener.local_addr().unwrap())
            .await
            .unwrap();
        let (server, _) = listener.accept().await.unwrap();
        (client, server)
    }

    /// Polls `probe` until it reports the client's close (the close is asynchronous).
    async fn wait_closed(probe: &Probe) {
        tokio::time::timeout(Duration::from_secs(10), async {
            while !peer_has_closed(probe) {
                tokio::time::sleep(Duration::from_millis(1)).await;
            }
        })
        .await
        .expect("the close is seen at the socket");
    }

    #[tokio::test]
    async fn accepted_sockets_get_the_configured_keepalive() {
        let (_client, server) = tcp_pair().await;
        let config = LinkConfig {
            keepalive: Some(crate::Keepalive {
                idle: Duration::from_secs(7),
                interval: Duration::from_secs(3),
                retries: 4,
            }),
            ..LinkConfig::default()
        };
        configure_tcp(&server, &config).unwrap();
        let socket = socket2::SockRef::from(&server);
        assert!(socket.keepalive().unwrap());
        assert_eq!(socket.tcp_keepalive_time().unwrap(), Duration::from_secs(7));
        assert_eq!(
            socket.tcp_keepalive_interval().unwrap(),
            Duration::from_secs(3)
        );
        assert_eq!(socket.tcp_keepalive_retries().unwrap(), 4);
        assert!(server.nodelay().unwrap());
    }

    #[tokio::test]
    async fn the_probe_sees_a_close_and_a_reset_but_not_a_live_or_talking_client() {
        let (mut client, server) = tcp_pair().await;
        let probe = Connection::Tcp(server).probe(1).unwrap();
        assert!(!peer_has_closed(&probe), "live and silent");
        client.write_all(&[1]).await.unwrap();
        // Unread data: the client may still be live; the reader decides.
        tokio::time::sleep(Duration::from_millis(20)).await;
        assert!(!peer_has_closed(&probe), "data waiting");
        drop(client);
        tokio::time::sleep(Duration::from_millis(20)).await;
        assert!(
            !peer_has_closed(&probe),
            "data still waiting before the close"
        );

        let (client, server) = tcp_pair().await;
        let probe = Connection::Tcp(server).probe(2).unwrap();
        drop(client);
        wait_closed(&probe).await;

        let (client, server) = tcp_pair().await;
        let probe = Connection::Tcp(server).probe(3).unwrap();
        socket2::SockRef::from(&client)
            .set_linger(Some(Duration::ZERO))
            .unwrap();
        drop(client); // linger 0: a reset
        wait_closed(&probe).await;
    }

    #[tokio::test]
    async fn unix_sockets_get_their_mode_and_a_live_one_is_not_replaced() {
        let dir = std::env::temp_dir().join(format!("transport-unix-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("link.sock");
        let _ = std::fs::remove_file(&path);
        let listener = bind_unix(&path, 0o620).unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o620);
        let err = bind_unix(&path, 0o600).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::AddrInUse);
        // Once its listener is gone, the socket file is stale and replaced.
        drop(listener);
        let _listener = bind_unix(&path, 0o600).unwrap();
        let plain = dir.join("not-a-socket");
        std::fs::write(&plain, b"x").unwrap();
        assert_eq!(
            bind_unix(&plain, 0o600).unwrap_err().kind(),
            io::ErrorKind::AlreadyExists
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

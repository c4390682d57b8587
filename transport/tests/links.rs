//! Black-box tests of the link layer on 127.0.0.1:0: real sockets, the public API only.
//! Timeouts here only stop a hung test; nothing asserts on elapsed time.

use std::time::Duration;

use bytes::{BufMut, Bytes, BytesMut};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use tokio::task::JoinHandle;
use transport::client::{ClientConfig, ClientError, RawCcsdsClient, SpwClient};
use transport::frame::{self, Frame};
use transport::{
    CancellationToken, DiscardReason, DownReason, FramingFault, LinkChannels, LinkConfig,
    LinkEvent, LinkId, Links, LocalAddrs, Peer, Route, TmSendError, ptp,
};

const PATIENCE: Duration = Duration::from_secs(10);

/// A CCSDS space packet with a correct primary header (APID 0x65) around `data`.
fn space_packet(tag: u16, data_len: usize) -> Bytes {
    let data_len = data_len.max(2);
    let mut packet = BytesMut::with_capacity(6 + data_len);
    packet.put_slice(&[0x18, 0x65, 0xC0, 0x00]);
    packet.put_u16((data_len - 1) as u16);
    packet.put_u16(tag);
    packet.put_bytes(0x5A, data_len - 2);
    packet.freeze()
}

fn tag_of(packet: &[u8]) -> u16 {
    u16::from_be_bytes([packet[6], packet[7]])
}

struct Harness {
    addrs: LocalAddrs,
    channels: LinkChannels,
    shutdown: CancellationToken,
    task: JoinHandle<()>,
}

impl Harness {
    async fn start(config: LinkConfig) -> Self {
        let (links, channels) = Links::bind(config).await.expect("bind");
        let addrs = links.local_addrs();
        let shutdown = CancellationToken::new();
        let task = tokio::spawn(links.run(shutdown.clone()));
        Harness {
            addrs,
            channels,
            shutdown,
            task,
        }
    }

    async fn default() -> Self {
        Self::start(LinkConfig::ephemeral()).await
    }

    async fn connect(&mut self, link: LinkId) -> SpwClient {
        let addr = match link {
            LinkId::Nominal => self.addrs.nominal,
            LinkId::Redundant => self.addrs.redundant,
            LinkId::RawCcsds => panic!("not a SpaceWire link"),
        };
        let client = SpwClient::connect(addr, ClientConfig::default())
            .await
            .unwrap();
        self.wait_up(link).await;
        client
    }

    /// Waits until `link` reports up (a client connected to it).
    async fn wait_up(&mut self, link: LinkId) {
        self.wait_event(|e| matches!(e, LinkEvent::Up { link: l, .. } if *l == link))
            .await;
    }

    /// Reads events until one matches; returns it.
    async fn wait_event(&mut self, wanted: impl Fn(&LinkEvent) -> bool) -> LinkEvent {
        let events = &mut self.channels.events;
        tokio::time::timeout(PATIENCE, async {
            loop {
                let event = events.recv().await.expect("event channel open");
                if wanted(&event) {
                    return event;
                }
            }
        })
        .await
        .expect("expected event did not come")
    }

    async fn inbound(&mut self) -> transport::Inbound {
        tokio::time::timeout(PATIENCE, self.channels.inbound.recv())
            .await
            .expect("no inbound packet")
            .expect("inbound channel open")
    }

    /// The counters of one port now.
    fn port(&self, link: LinkId) -> transport::PortCounters {
        *self.channels.status.counters().port(link)
    }

    fn send_tm(&self, route: Route, packet: Bytes) {
        self.channels.tm.send(route, packet).unwrap();
    }

    async fn stop(self) {
        self.shutdown.cancel();
        tokio::time::timeout(PATIENCE, self.task)
            .await
            .unwrap()
            .unwrap();
    }
}

async fn recv_tm<S>(client: &mut SpwClient<S>) -> Bytes
where
    S: tokio::io::AsyncRead + tokio::io::AsyncWrite + Unpin,
{
    tokio::time::timeout(PATIENCE, client.recv_packet())
        .await
        .expect("no TM")
        .expect("TM")
}

/// Waits until the IPU closes the client's link (EOF or reset).
async fn expect_closed(client: &mut SpwClient) {
    let end = tokio::time::timeout(PATIENCE, async {
        loop {
            match client.recv_frame().await {
                Ok(Some(_)) => continue,
                Ok(None) | Err(ClientError::Frame(frame::FrameError::Io(_))) => return,
                Err(other) => panic!("unexpected {other}"),
            }
        }
    });
    end.await.expect("link not closed");
}

#[tokio::test]
async fn tm_goes_out_on_the_link_its_tc_came_in_on() {
    let mut ipu = Harness::default().await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;

    let tc = space_packet(7, 20);
    redundant.send_packet(&tc).await.unwrap();
    let inbound = ipu.inbound().await;
    assert_eq!(inbound.link, LinkId::Redundant);
    assert_eq!(inbound.packet, tc, "the packet-transfer header is removed");

    ipu.send_tm(Route::ReplyTo(inbound.link), space_packet(100, 10));
    ipu.send_tm(Route::Unsolicited, space_packet(200, 10));
    assert_eq!(tag_of(&recv_tm(&mut redundant).await), 100);
    assert_eq!(
        tag_of(&recv_tm(&mut nominal).await),
        200,
        "nominal is active at start"
    );

    // Once the service says the redundant link carried a valid TC, unsolicited TM follows it:
    // the OBC's choice, not a link switch (no event, no count).
    ipu.channels.tm.mark_valid_tc(LinkId::Redundant);
    ipu.send_tm(Route::Unsolicited, space_packet(201, 10));
    assert_eq!(tag_of(&recv_tm(&mut redundant).await), 201);
    let counters = ipu.channels.status.counters();
    assert_eq!(counters.active_link, LinkId::Redundant);
    assert_eq!(counters.link_switches, 0);
    assert_eq!(counters.port(LinkId::Redundant).packets_in, 1);
    assert_eq!(counters.port(LinkId::Redundant).packets_out, 2);
    assert_eq!(counters.port(LinkId::Nominal).packets_out, 1);
    ipu.stop().await;
}

#[tokio::test]
async fn tm_bytes_on_the_wire_are_exact() {
    let mut config = LinkConfig::ephemeral();
    config.obc_logical_address = 0x43;
    let mut ipu = Harness::start(config).await;
    let mut raw = TcpStream::connect(ipu.addrs.nominal).await.unwrap();
    ipu.wait_event(|e| matches!(e, LinkEvent::Up { .. })).await;
    let tm = Bytes::from_static(&[0x08, 0x65, 0xC0, 0x00, 0x00, 0x01, 0xAB, 0xCD]);
    ipu.send_tm(Route::Unsolicited, tm);
    let mut wire = [0u8; 12 + 4 + 8];
    raw.read_exact(&mut wire).await.unwrap();
    let expected = [
        0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 12, // EOP frame, 12 payload bytes
        0x43, 0x02, 0x00, 0x00, // OBC logical address, CCSDS PTP, reserved, user application
        0x08, 0x65, 0xC0, 0x00, 0x00, 0x01, 0xAB, 0xCD,
    ];
    assert_eq!(wire, expected);
    ipu.stop().await;
}

#[tokio::test]
async fn losing_the_active_link_fails_over_and_loses_no_queued_tm() {
    let mut ipu = Harness::default().await;
    let nominal = ipu.connect(LinkId::Nominal).await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    nominal.close().await.unwrap();
    let down = ipu
        .wait_event(|e| matches!(e, LinkEvent::Down { .. }))
        .await;
    assert_eq!(
        down,
        LinkEvent::Down {
            link: LinkId::Nominal,
            reason: DownReason::Closed
        }
    );
    ipu.wait_event(|e| {
        matches!(
            e,
            LinkEvent::Switched {
                to: LinkId::Redundant,
                ..
            }
        )
    })
    .await;
    ipu.send_tm(Route::ReplyTo(LinkId::Nominal), space_packet(1, 10));
    ipu.send_tm(Route::Unsolicited, space_packet(2, 10));
    assert_eq!(tag_of(&recv_tm(&mut redundant).await), 1);
    assert_eq!(tag_of(&recv_tm(&mut redundant).await), 2);

    // Both links down: TM is held, then flushed in order to the first link back up.
    drop(redundant);
    ipu.wait_event(|e| {
        matches!(
            e,
            LinkEvent::Down {
                link: LinkId::Redundant,
                ..
            }
        )
    })
    .await;
    for tag in 10..20 {
        ipu.send_tm(Route::Unsolicited, space_packet(tag, 1000));
    }
    assert_eq!(ipu.channels.status.counters().tm_held, 10);
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    for tag in 10..20 {
        assert_eq!(tag_of(&recv_tm(&mut nominal).await), tag);
    }
    // The reconnected link is served again.
    nominal.send_packet(&space_packet(3, 4)).await.unwrap();
    assert_eq!(ipu.inbound().await.link, LinkId::Nominal);
    assert_eq!(ipu.port(LinkId::Nominal).connections, 2);
    ipu.stop().await;
}

#[tokio::test]
async fn a_client_that_reconnects_at_once_after_closing_is_served() {
    let mut ipu = Harness::default().await;
    for round in 0..20u16 {
        // No wait between the close and the next connect: the new client may reach the
        // listener before the reader of the old connection has seen its end.
        let mut client = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
            .await
            .unwrap();
        client.send_packet(&space_packet(round, 4)).await.unwrap();
        assert_eq!(ipu.inbound().await.link, LinkId::Nominal, "round {round}");
        drop(client);
    }
    assert_eq!(ipu.port(LinkId::Nominal).busy_refused, 0);
    ipu.stop().await;
}

#[tokio::test]
async fn second_client_on_a_busy_link_is_closed_and_counted() {
    let mut ipu = Harness::default().await;
    let mut first = ipu.connect(LinkId::Nominal).await;
    let mut second = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
        .await
        .unwrap();
    let refused = ipu
        .wait_event(|e| matches!(e, LinkEvent::BusyRefused { .. }))
        .await;
    assert!(matches!(
        refused,
        LinkEvent::BusyRefused {
            link: LinkId::Nominal,
            ..
        }
    ));
    expect_closed(&mut second).await;
    first.send_packet(&space_packet(1, 4)).await.unwrap();
    assert_eq!(ipu.inbound().await.link, LinkId::Nominal);
    ipu.send_tm(Route::ReplyTo(LinkId::Nominal), space_packet(2, 4));
    assert_eq!(tag_of(&recv_tm(&mut first).await), 2);
    assert_eq!(ipu.port(LinkId::Nominal).busy_refused, 1);
    ipu.stop().await;
}

#[tokio::test]
async fn framing_errors_close_only_their_link() {
    let cases: Vec<(&str, Vec<u8>, FramingFault)> = vec![
        (
            "unknown flag",
            frame_bytes(0x31, 0, &[0, 0]),
            FramingFault::UnknownFlag(0x31),
        ),
        (
            "reserved byte",
            frame_bytes(0x00, 0x01, &[0xFE, 2, 0, 0]),
            FramingFault::ReservedNotZero(1),
        ),
        (
            "over-long header",
            header_only(0x00, 70_001),
            FramingFault::PacketTooLong { len: 70_001 },
        ),
        (
            "time-code length",
            frame_bytes(0x30, 0, &[1, 2, 3]),
            FramingFault::TimeCodeLength(3),
        ),
    ];
    let mut ipu = Harness::default().await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    for (expected_errors, (name, bytes, fault)) in (1..).zip(cases) {
        let mut nominal = ipu.connect(LinkId::Nominal).await;
        nominal.send_raw(&bytes).await.unwrap();
        let event = ipu
            .wait_event(|e| matches!(e, LinkEvent::FramingError { .. }))
            .await;
        assert_eq!(
            event,
            LinkEvent::FramingError {
                link: LinkId::Nominal,
                fault
            },
            "{name}"
        );
        let down = ipu
            .wait_event(|e| matches!(e, LinkEvent::Down { .. }))
            .await;
        assert_eq!(
            down,
            LinkEvent::Down {
                link: LinkId::Nominal,
                reason: DownReason::FramingError
            },
            "{name}"
        );
        expect_closed(&mut nominal).await;
        let counters = ipu.channels.status.counters();
        assert_eq!(
            counters.port(LinkId::Nominal).framing_errors,
            expected_errors
        );
        // The other link is not affected.
        redundant.send_packet(&space_packet(9, 4)).await.unwrap();
        assert_eq!(ipu.inbound().await.link, LinkId::Redundant, "{name}");
    }
    assert_eq!(ipu.port(LinkId::Redundant).framing_errors, 0);
    ipu.stop().await;
}

/// An over-long packet built from fragments that are each small is refused too.
#[tokio::test]
async fn over_long_fragmented_packet_is_a_framing_error() {
    let mut config = LinkConfig::ephemeral();
    config.max_packet_len = 1000;
    let mut ipu = Harness::start(config).await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    nominal
        .send_fragmented(&space_packet(1, 1000), 300)
        .await
        .unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::FramingError { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::FramingError {
            link: LinkId::Nominal,
            fault: FramingFault::PacketTooLong { len: 1010 }
        }
    );
    expect_closed(&mut nominal).await;
    ipu.stop().await;
}

fn frame_bytes(flag: u8, reserved: u8, payload: &[u8]) -> Vec<u8> {
    let mut wire = BytesMut::new();
    frame::write_frame_header(flag, reserved, payload.len() as u128, &mut wire);
    wire.put_slice(payload);
    wire.to_vec()
}

fn header_only(flag: u8, length: u128) -> Vec<u8> {
    let mut wire = BytesMut::new();
    frame::write_frame_header(flag, 0, length, &mut wire);
    wire.to_vec()
}

#[tokio::test]
async fn bad_packets_are_discarded_and_counted_without_closing_the_link() {
    let mut ipu = Harness::default().await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let tc = space_packet(5, 30);

    // EEP-terminated packet.
    nominal
        .send_frame(Frame::ErrorEnd(ptp::wrap(0xFE, &tc)))
        .await
        .unwrap();
    let eep = ipu
        .wait_event(|e| matches!(e, LinkEvent::EepDiscarded { .. }))
        .await;
    assert_eq!(
        eep,
        LinkEvent::EepDiscarded {
            link: LinkId::Nominal,
            len: 4 + tc.len(),
            at_link_loss: false
        }
    );
    // Wrong logical address, wrong protocol ID.
    let mut wrong_address = ptp::wrap(0xFE, &tc).to_vec();
    wrong_address[0] = 0x20;
    nominal
        .send_frame(Frame::Packet(wrong_address.into()))
        .await
        .unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::Discarded { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::Discarded {
            link: LinkId::Nominal,
            reason: DiscardReason::Header(ptp::PtpError::WrongAddress {
                found: 0x20,
                expected: 0xFE
            })
        }
    );
    let mut rmap = ptp::wrap(0xFE, &tc).to_vec();
    rmap[1] = 0x01;
    nominal
        .send_frame(Frame::Packet(rmap.into()))
        .await
        .unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::Discarded { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::Discarded {
            link: LinkId::Nominal,
            reason: DiscardReason::Header(ptp::PtpError::WrongProtocol(1))
        }
    );
    // Time-code: counted and raised.
    nominal
        .send_frame(Frame::TimeCode {
            code: 0x17,
            reserved: 0,
        })
        .await
        .unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::TimeCode { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::TimeCode {
            link: LinkId::Nominal,
            code: 0x17
        }
    );
    // Fragments are reassembled into the one packet, and the link still works.
    nominal.send_fragmented(&tc, 7).await.unwrap();
    let inbound = ipu.inbound().await;
    assert_eq!(inbound.packet, tc);

    let counters = ipu.channels.status.counters();
    let port = counters.port(LinkId::Nominal);
    assert_eq!(
        (
            port.eep_discarded,
            port.discarded,
            port.time_codes,
            port.packets_in,
            port.framing_errors
        ),
        (1, 2, 1, 1, 0)
    );
    assert!(port.up);
    ipu.stop().await;
}

#[tokio::test]
async fn half_a_frame_then_close_is_an_eep_and_a_link_loss() {
    let mut ipu = Harness::default().await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let mut wire = BytesMut::new();
    frame::write_frame(
        frame::FLAG_EOP,
        &ptp::wrap(0xFE, &space_packet(1, 100)),
        &mut wire,
    );
    nominal.send_raw(&wire[..50]).await.unwrap();
    nominal.close().await.unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::EepDiscarded { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::EepDiscarded {
            link: LinkId::Nominal,
            len: 50,
            at_link_loss: true
        }
    );
    ipu.wait_event(|e| {
        matches!(
            e,
            LinkEvent::Down {
                link: LinkId::Nominal,
                ..
            }
        )
    })
    .await;
    assert!(
        ipu.channels.inbound.try_recv().is_err(),
        "nothing delivered"
    );
    ipu.stop().await;
}

#[tokio::test]
async fn half_frame_then_stall_does_not_block_the_other_link() {
    let mut ipu = Harness::default().await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    nominal.send_raw(&[0x00, 0x00, 0, 0, 0]).await.unwrap();
    for tag in 0..20 {
        redundant
            .send_packet(&space_packet(tag, 500))
            .await
            .unwrap();
        let inbound = ipu.inbound().await;
        assert_eq!(
            (inbound.link, tag_of(&inbound.packet)),
            (LinkId::Redundant, tag)
        );
        ipu.send_tm(Route::ReplyTo(LinkId::Redundant), space_packet(tag, 10));
        assert_eq!(tag_of(&recv_tm(&mut redundant).await), tag);
    }
    // And TM still reaches the stalled sender, which is a reader too.
    ipu.send_tm(Route::ReplyTo(LinkId::Nominal), space_packet(99, 10));
    assert_eq!(tag_of(&recv_tm(&mut nominal).await), 99);
    ipu.stop().await;
}

/// Sends 60 kB TM to the silent nominal client, as long as `may_send` allows, until the IPU
/// declares that link stalled, checking the TM bound `depth` all along. Returns the number sent.
async fn feed_until_stalled(
    ipu: &mut Harness,
    depth: usize,
    may_send: impl Fn(&Harness) -> bool,
) -> u16 {
    let mut sent = 0u16;
    loop {
        while let Ok(event) = ipu.channels.events.try_recv() {
            if let LinkEvent::Down { link, reason } = event {
                assert_eq!((link, reason), (LinkId::Nominal, DownReason::WriteStalled));
                return sent;
            }
        }
        if may_send(ipu) {
            ipu.send_tm(Route::Unsolicited, space_packet(sent, 60_000));
            sent += 1;
        }
        let counters = ipu.channels.status.counters();
        assert!(counters.tm_held <= depth, "TM held beyond the bound");
        assert!(sent < 5_000, "a 300 MB backlog and still no stall");
        tokio::time::sleep(Duration::from_millis(1)).await;
    }
}

#[tokio::test]
async fn a_client_that_does_not_read_is_bounded_then_declared_lost() {
    let mut config = LinkConfig::ephemeral();
    config.tm_queue_depth = 16;
    config.write_timeout = Duration::from_millis(300);
    let mut ipu = Harness::start(config).await;
    let _silent = ipu.connect(LinkId::Nominal).await;
    let sent = feed_until_stalled(&mut ipu, 16, |_| true).await;
    let counters = ipu.channels.status.counters();
    assert!(counters.tm_dropped > 0, "the bound was hit");
    assert_eq!(
        counters.tm_held, 16,
        "what was not written is held, not lost"
    );

    // The held TM is the newest: it goes out on the next link to come up, in order.
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    let mut tags = Vec::new();
    for _ in 0..16 {
        tags.push(tag_of(&recv_tm(&mut redundant).await));
    }
    assert_eq!(tags, (sent - 16..sent).collect::<Vec<_>>());
    ipu.stop().await;
}

#[tokio::test]
async fn stalled_active_link_hands_its_queue_to_the_partner() {
    let mut config = LinkConfig::ephemeral();
    config.tm_queue_depth = 16;
    config.write_timeout = Duration::from_millis(300);
    let mut ipu = Harness::start(config).await;
    let _silent = ipu.connect(LinkId::Nominal).await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    // Keep the queue under the bound, so nothing may be dropped.
    let sent =
        feed_until_stalled(&mut ipu, 16, |ipu| ipu.port(LinkId::Nominal).tm_queued < 8).await;
    let written = ipu.port(LinkId::Nominal).packets_out;
    // Everything not fully written on the lost link arrives on the partner, in order. The batch
    // cut mid-write may be sent again: the first tag received is at most the count written.
    let first = tag_of(&recv_tm(&mut redundant).await);
    assert!(
        u64::from(first) <= written,
        "first {first}, written {written}"
    );
    for tag in first + 1..sent {
        assert_eq!(tag_of(&recv_tm(&mut redundant).await), tag);
    }
    assert_eq!(ipu.channels.status.counters().tm_dropped, 0);
    ipu.stop().await;
}

#[tokio::test]
async fn shutdown_flushes_queued_tm_then_closes() {
    let mut ipu = Harness::default().await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    for tag in 0..50 {
        ipu.send_tm(Route::Unsolicited, space_packet(tag, 30_000));
    }
    let Harness { shutdown, task, .. } = ipu;
    shutdown.cancel();
    for tag in 0..50 {
        assert_eq!(tag_of(&recv_tm(&mut nominal).await), tag);
    }
    expect_closed(&mut nominal).await;
    tokio::time::timeout(PATIENCE, task).await.unwrap().unwrap();
}

#[tokio::test]
async fn raw_ccsds_port_carries_tc_and_tm_without_spacewire_framing() {
    let mut config = LinkConfig::ephemeral();
    config.raw_ccsds_commanding = true;
    let mut ipu = Harness::start(config).await;
    let raw_addr = ipu.addrs.raw_ccsds.expect("raw port enabled");
    let mut ground = RawCcsdsClient::connect(raw_addr).await.unwrap();
    ipu.wait_up(LinkId::RawCcsds).await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let tc = space_packet(4, 40);
    ground.send_packet(tc.clone()).await.unwrap();
    let inbound = ipu.inbound().await;
    assert_eq!((inbound.link, inbound.packet), (LinkId::RawCcsds, tc));
    ipu.send_tm(Route::ReplyTo(LinkId::RawCcsds), space_packet(41, 8));
    ipu.send_tm(Route::Unsolicited, space_packet(42, 8));
    let reply = recv_raw(&mut ground).await;
    assert_eq!(
        reply,
        space_packet(41, 8),
        "exact bytes, no frame, no PTP header"
    );
    let copy = recv_raw(&mut ground).await;
    assert_eq!(tag_of(&copy), 42);
    assert_eq!(
        tag_of(&recv_tm(&mut nominal).await),
        42,
        "the SpaceWire link still gets it"
    );
    // A ground TC does not make the ground port the active link.
    ipu.channels.tm.mark_valid_tc(LinkId::RawCcsds);
    assert_eq!(ipu.channels.status.counters().active_link, LinkId::Nominal);
    ipu.stop().await;
}

async fn recv_raw(client: &mut RawCcsdsClient) -> Bytes {
    tokio::time::timeout(PATIENCE, client.recv_packet())
        .await
        .expect("no TM")
        .expect("TM")
        .expect("port open")
}

#[tokio::test]
async fn tm_that_cannot_be_framed_is_refused_at_the_sender() {
    let ipu = Harness::default().await;
    let max = 70_000 - 4;
    let too_long = Bytes::from(vec![0u8; max + 1]);
    assert_eq!(
        ipu.channels.tm.send(Route::Unsolicited, too_long),
        Err(TmSendError::TooLong { len: max + 1, max })
    );
    assert_eq!(
        ipu.channels.tm.send(Route::Unsolicited, Bytes::new()),
        Err(TmSendError::Empty)
    );
    assert!(
        ipu.channels
            .tm
            .send(Route::Unsolicited, Bytes::from(vec![0u8; max]))
            .is_ok()
    );
    ipu.stop().await;
}

#[tokio::test]
async fn raw_port_closes_on_a_stream_it_cannot_split() {
    let mut ipu = Harness::default().await;
    let raw_addr = ipu.addrs.raw_ccsds.expect("raw port enabled");
    let mut stream = TcpStream::connect(raw_addr).await.unwrap();
    ipu.wait_up(LinkId::RawCcsds).await;
    // Packet version number 1 in the first three bits: not a CCSDS space packet.
    stream
        .write_all(&[0x20, 0x65, 0xC0, 0, 0, 1, 0, 0])
        .await
        .unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::FramingError { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::FramingError {
            link: LinkId::RawCcsds,
            fault: FramingFault::PacketVersion(1)
        }
    );
    let mut rest = Vec::new();
    let read = tokio::time::timeout(PATIENCE, stream.read_to_end(&mut rest))
        .await
        .unwrap();
    assert!(read.is_err() || rest.is_empty(), "closed without data");
    ipu.stop().await;
}

/// The frame bytes of one EOP packet carrying `space_packet`.
fn eop_frame(space_packet: &[u8]) -> BytesMut {
    let mut wire = BytesMut::new();
    frame::write_frame(frame::FLAG_EOP, &ptp::wrap(0xFE, space_packet), &mut wire);
    wire
}

#[tokio::test]
async fn a_packet_not_ended_within_the_partial_frame_timeout_cuts_the_link_even_if_it_trickles() {
    let mut config = LinkConfig::ephemeral();
    config.partial_frame_timeout = Duration::from_millis(300);
    let mut ipu = Harness::start(config).await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let wire = eop_frame(&space_packet(1, 100));
    // One byte every 20 ms: always progressing, never done within 300 ms.
    let trickle = async {
        for byte in wire.iter().take(60) {
            if nominal.send_raw(&[*byte]).await.is_err() {
                return;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    };
    let down = async {
        ipu.wait_event(|e| matches!(e, LinkEvent::Down { .. }))
            .await
    };
    let ((), down) = tokio::join!(trickle, down);
    assert_eq!(
        down,
        LinkEvent::Down {
            link: LinkId::Nominal,
            reason: DownReason::PartialFrameTimeout
        }
    );
    let port = ipu.port(LinkId::Nominal);
    assert_eq!(port.eep_discarded, 1, "the cut packet counts as EEP");
    assert_eq!(port.packets_in, 0);
    ipu.stop().await;
}

#[tokio::test]
async fn back_to_back_packets_for_longer_than_the_partial_frame_timeout_are_not_cut() {
    let mut config = LinkConfig::ephemeral();
    config.partial_frame_timeout = Duration::from_millis(200);
    let mut ipu = Harness::start(config).await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let started = std::time::Instant::now();
    let mut packets = 0;
    // Each write ends one packet and begins the next, so the reader always holds part of one.
    let wire = eop_frame(&space_packet(0, 50));
    let (first, second) = wire.split_at(30);
    nominal.send_raw(first).await.unwrap();
    // At least ten packets and four timeouts' time, however slowly a loaded machine runs the
    // loop (a fixed time alone could end after too few packets to show anything).
    while packets < 10 || started.elapsed() < Duration::from_millis(800) {
        let mut chunk = second.to_vec();
        chunk.extend_from_slice(first);
        nominal.send_raw(&chunk).await.unwrap();
        assert_eq!(tag_of(&ipu.inbound().await.packet), 0);
        packets += 1;
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    nominal.send_raw(second).await.unwrap();
    ipu.inbound().await;
    assert!(ipu.port(LinkId::Nominal).up);
    ipu.stop().await;
}

#[tokio::test]
async fn a_silent_client_is_cut_by_the_idle_timeout_only_when_one_is_set() {
    let mut config = LinkConfig::ephemeral();
    config.idle_timeout = Some(Duration::from_millis(300));
    let mut ipu = Harness::start(config).await;
    let mut silent = ipu.connect(LinkId::Nominal).await;
    let down = ipu
        .wait_event(|e| matches!(e, LinkEvent::Down { .. }))
        .await;
    assert_eq!(
        down,
        LinkEvent::Down {
            link: LinkId::Nominal,
            reason: DownReason::IdleTimeout
        }
    );
    expect_closed(&mut silent).await;
    assert_eq!(ipu.port(LinkId::Nominal).eep_discarded, 0);
    ipu.stop().await;

    // Default: no idle timeout. The marker: a packet sent after a quiet spell still arrives.
    let mut ipu = Harness::default().await;
    let mut quiet = ipu.connect(LinkId::Nominal).await;
    tokio::time::sleep(Duration::from_millis(600)).await;
    quiet.send_packet(&space_packet(5, 4)).await.unwrap();
    assert_eq!(tag_of(&ipu.inbound().await.packet), 5);
    ipu.stop().await;
}

#[tokio::test]
async fn refusals_are_immediate_and_their_events_rate_limited_with_the_suppressed_count() {
    let mut config = LinkConfig::ephemeral();
    config.refusal_event_interval = Duration::from_secs(3600);
    let mut ipu = Harness::start(config).await;
    let _owner = ipu.connect(LinkId::Nominal).await;
    for _ in 0..50 {
        let mut refused = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
            .await
            .unwrap();
        expect_closed(&mut refused).await;
    }
    assert_eq!(ipu.port(LinkId::Nominal).busy_refused, 50);
    let first = ipu
        .wait_event(|e| matches!(e, LinkEvent::BusyRefused { .. }))
        .await;
    assert!(matches!(
        first,
        LinkEvent::BusyRefused {
            link: LinkId::Nominal,
            suppressed: 0,
            ..
        }
    ));
    // Marker: a link event raised after the refusals; no other refusal event came before it.
    let _redundant = SpwClient::connect(ipu.addrs.redundant, ClientConfig::default())
        .await
        .unwrap();
    let next = ipu
        .wait_event(|e| matches!(e, LinkEvent::BusyRefused { .. } | LinkEvent::Up { .. }))
        .await;
    assert!(
        matches!(
            next,
            LinkEvent::Up {
                link: LinkId::Redundant,
                ..
            }
        ),
        "{next:?}"
    );
    ipu.stop().await;
}

#[tokio::test]
async fn a_connection_waiting_while_the_link_was_busy_cannot_take_it_from_the_reconnecting_obc() {
    let mut ipu = Harness::default().await;
    let obc = ipu.connect(LinkId::Nominal).await;
    // The attacker connects while the OBC holds the link: closed at once, never waiting.
    let mut attacker = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
        .await
        .unwrap();
    expect_closed(&mut attacker).await;
    // The OBC closes and reconnects at once: the link is its own again.
    obc.close().await.unwrap();
    let mut obc = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
        .await
        .unwrap();
    ipu.wait_up(LinkId::Nominal).await;
    obc.send_packet(&space_packet(8, 4)).await.unwrap();
    assert_eq!(tag_of(&ipu.inbound().await.packet), 8);
    assert_eq!(ipu.port(LinkId::Nominal).connections, 2);
    ipu.stop().await;
}

#[tokio::test]
async fn tcs_on_the_read_only_ground_port_are_discarded_and_counted() {
    let mut ipu = Harness::default().await;
    let mut ground = RawCcsdsClient::connect(ipu.addrs.raw_ccsds.unwrap())
        .await
        .unwrap();
    ground.send_packet(space_packet(3, 20)).await.unwrap();
    let event = ipu
        .wait_event(|e| matches!(e, LinkEvent::Discarded { .. }))
        .await;
    assert_eq!(
        event,
        LinkEvent::Discarded {
            link: LinkId::RawCcsds,
            reason: DiscardReason::ReadOnlyPort
        }
    );
    let port = ipu.port(LinkId::RawCcsds);
    assert_eq!((port.discarded, port.packets_in), (1, 0));
    assert!(
        ipu.channels.inbound.try_recv().is_err(),
        "nothing delivered"
    );
    ipu.stop().await;
}

#[tokio::test]
async fn a_unix_socket_serves_the_link_under_the_same_ownership() {
    let dir = std::env::temp_dir().join(format!("transport-links-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("redundant.sock");
    let mut config = LinkConfig::ephemeral();
    config.redundant_unix = Some(path.clone());
    let mut ipu = Harness::start(config).await;
    let mut unix = SpwClient::connect_unix(&path, ClientConfig::default())
        .await
        .unwrap();
    let up = ipu.wait_event(|e| matches!(e, LinkEvent::Up { .. })).await;
    assert_eq!(
        up,
        LinkEvent::Up {
            link: LinkId::Redundant,
            peer: Peer::Unix
        }
    );
    unix.send_packet(&space_packet(6, 10)).await.unwrap();
    let inbound = ipu.inbound().await;
    assert_eq!(
        (inbound.link, tag_of(&inbound.packet)),
        (LinkId::Redundant, 6)
    );
    ipu.send_tm(Route::ReplyTo(LinkId::Redundant), space_packet(60, 10));
    assert_eq!(tag_of(&recv_tm(&mut unix).await), 60);
    // The TCP port of the same link is busy.
    let mut tcp = SpwClient::connect(ipu.addrs.redundant, ClientConfig::default())
        .await
        .unwrap();
    expect_closed(&mut tcp).await;
    ipu.stop().await;
    assert!(!path.exists(), "removed at shutdown");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[tokio::test]
async fn a_remote_listen_address_is_refused_at_bind() {
    let mut config = LinkConfig::ephemeral();
    config.raw_ccsds = Some("0.0.0.0:0".parse().unwrap());
    let err = Links::bind(config).await.unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidInput);
    assert!(err.to_string().contains("raw-ccsds"), "{err}");
}

#[tokio::test]
async fn a_stopped_intake_hands_over_every_packet_read_then_closes_the_channel_and_tm_still_flows()
{
    let mut config = LinkConfig::ephemeral();
    config.inbound_queue_depth = 4;
    let mut ipu = Harness::start(config).await;
    let mut nominal = ipu.connect(LinkId::Nominal).await;
    let mut redundant = ipu.connect(LinkId::Redundant).await;
    // A burst larger than the inbound channel: the readers hold what does not fit, in their
    // buffers or in hand.
    for tag in 0..200 {
        nominal.feed_packet(&space_packet(tag, 40)).await.unwrap();
    }
    nominal.flush().await.unwrap();
    let first = ipu.inbound().await;
    assert_eq!(tag_of(&first.packet), 0);
    ipu.channels.intake.stop();
    // Sent after the stop: never read.
    redundant.send_packet(&space_packet(999, 40)).await.unwrap();
    let mut tags = vec![0];
    let drained = tokio::time::timeout(PATIENCE, async {
        while let Some(inbound) = ipu.channels.inbound.recv().await {
            tags.push(tag_of(&inbound.packet));
        }
    });
    drained
        .await
        .expect("the channel closes once every reader has stopped");
    // What was handed over is exactly what the link layer counted in, in order, and nothing
    // after the stop on the other link.
    let counters = ipu.channels.status.counters();
    let delivered = counters.port(LinkId::Nominal).packets_in;
    assert_eq!(tags.len() as u64, delivered);
    assert!(tags.iter().copied().eq(0..delivered as u16), "{tags:?}");
    assert_eq!(counters.port(LinkId::Redundant).packets_in, 0);
    // The connections stay up for TM.
    ipu.send_tm(Route::ReplyTo(LinkId::Nominal), space_packet(300, 10));
    assert_eq!(tag_of(&recv_tm(&mut nominal).await), 300);
    ipu.stop().await;
}

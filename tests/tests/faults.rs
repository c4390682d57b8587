//! Fault injection on the links: a link killed in the middle of an upload and of a processing
//! request, EEP packets, framing errors, a client that sends half a frame and stalls, and a client
//! that does not read its TM. The IPU keeps serving on the other link and loses no TM.
//!
//! What a client must resend after a failover (also in docs/service.md): nothing the IPU received
//! is lost and every TM still queued goes out on the other link, so the client reads the reports
//! that arrive there and resends only the TCs that have none (they never reached the IPU).

mod common;

use std::time::Duration;

use common::*;
use ipu_client::{ClientError, ProcessRequest, image_parts};
use pus::events::{Event, FramingReason};
use pus::hk::Link;
use pus::tc::{TcBuilder, Telecommand};
use pus::time::CucTime;
use pus::tm::TmReport;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use transport::client::{ClientConfig, SpwClient};
use transport::frame::Frame;

#[tokio::test]
async fn nominal_link_lost_mid_upload_the_redundant_link_finishes_it() {
    let ipu = start_ipu().await;
    let mut nominal_obc = nominal(&ipu).await;
    let sun = sun_at(70.0, 300.0);
    let (cx, cy, r) = (600.0, 380.0, 150.0);
    let image = lambert_sphere(1020, 1020, cx, cy, r, sun, 210.0);
    let parts = image_parts(6, &image, CucTime::new(0, 0), 65_280).unwrap();
    for part in &parts[..7] {
        execute_ok(&mut nominal_obc, part).await;
    }
    // Part 8 goes out and the link dies before its verification is read.
    let in_flight = nominal_obc.send(&parts[7]).await.unwrap();
    let next_seq = nominal_obc.next_sequence_count();
    drop(nominal_obc);

    let mut obc = redundant(&ipu).await;
    obc.set_next_sequence_count(next_seq);
    // The client's rule (docs/service.md): TM still queued in the IPU follows the failover, so
    // part 8's reports arrive here unless the IPU had already written them to the dead link. With
    // no report, resend part 8: a 1,7 means it had not arrived; a 1,8 with a 13,16 means it had
    // (a repeat drops the transfer), and the image goes again from its first part.
    let confirmed = match obc.follow(in_flight, Duration::from_secs(2)).await {
        Ok(v) => v.into_result().is_ok(),
        Err(ClientError::Timeout(_)) => false,
        Err(e) => panic!("{e}"),
    };
    let restart = !confirmed
        && obc
            .execute(&parts[7], WAIT)
            .await
            .unwrap()
            .into_result()
            .is_err();
    let rest = if restart { &parts[..] } else { &parts[8..] };
    for part in rest {
        execute_ok(&mut obc, part).await;
    }
    let result = obc
        .process(ProcessRequest::clamb(6, sun_f32(sun)))
        .await
        .unwrap();
    let TmReport::Clamb(report) = result.report else {
        panic!("{:?}", result.report)
    };
    assert!(
        (f64::from(report.centre[0]) - cx).abs() < 0.5,
        "{:?}",
        report.centre
    );
    assert!(
        (f64::from(report.centre[1]) - cy).abs() < 0.5,
        "{:?}",
        report.centre
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn nominal_link_lost_mid_processing_the_report_arrives_on_the_redundant_link() {
    let ipu = start_ipu().await;
    let mut nominal_obc = nominal(&ipu).await;
    let sun = sun_at(80.0, 45.0);
    let image = lambert_sphere(1020, 1020, 510.0, 505.0, 300.0, sun, 200.0);
    nominal_obc.upload_image(1, &image).await.unwrap();
    let request = nominal_obc
        .send(&ProcessRequest::clamb(1, sun_f32(sun)).telecommand())
        .await
        .unwrap();
    let next_seq = nominal_obc.next_sequence_count();
    drop(nominal_obc);
    let mut obc = ipu_client::IpuClient::connect(ipu.addrs.redundant)
        .await
        .unwrap();
    obc.set_next_sequence_count(next_seq);
    let v = obc
        .follow(request, WAIT)
        .await
        .unwrap()
        .into_result()
        .unwrap();
    assert!(
        v.reports
            .iter()
            .any(|tm| matches!(tm.report, TmReport::Clamb(_))),
        "the 220,1 followed the failover: {:?}",
        v.reports
    );
    obc.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn eep_packets_are_discarded_and_reported() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let mut raw = SpwClient::connect(ipu.addrs.redundant, ClientConfig::default())
        .await
        .unwrap();
    let ping = TcBuilder::new(500, 1).build(&Telecommand::Ping).unwrap();
    let spw_packet = transport::ptp::wrap(0xFE, &ping);
    raw.send_frame(Frame::ErrorEnd(spw_packet)).await.unwrap();
    // The EEP event goes out on the active link (the nominal one carried the last valid TC).
    let event = obc
        .wait_for(WAIT, |tm| {
            matches!(tm.report, TmReport::Event(Event::EepReceived { .. }))
        })
        .await
        .unwrap();
    assert_eq!(
        event.report,
        TmReport::Event(Event::EepReceived {
            link: Link::Redundant
        })
    );
    // The discarded ping was never answered: a marker ping sent after it on the same link
    // (handled in order, `common::until_marker`) gets the first TM there, before any report of
    // the discarded one could come. Unsolicited TM follows the nominal link until the marker.
    let marker = TcBuilder::new(501, 1).build(&Telecommand::Ping).unwrap();
    raw.send_packet(&marker).await.unwrap();
    let first = tokio::time::timeout(WAIT, raw.recv_packet())
        .await
        .expect("the marker is answered")
        .unwrap();
    let tm = pus::tm::parse_tm(&first).unwrap();
    let marker_id = pus::packet::RequestId([marker[0], marker[1], marker[2], marker[3]]);
    assert_eq!(
        tm.report,
        TmReport::AcceptanceSuccess {
            request_id: marker_id
        }
    );
    // Both links still serve.
    obc.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_framing_error_closes_only_that_link() {
    let ipu = start_ipu().await;
    let mut obc = redundant(&ipu).await;
    let mut bad = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
        .await
        .unwrap();
    // Flag 0x07 does not exist.
    bad.send_raw(&[0x07, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0xAA])
        .await
        .unwrap();
    assert!(
        matches!(bad.recv_frame().await, Ok(None) | Err(_)),
        "link closed"
    );
    let event = obc
        .wait_for(WAIT, |tm| {
            matches!(tm.report, TmReport::Event(Event::FramingError { .. }))
        })
        .await
        .unwrap();
    assert_eq!(
        event.report,
        TmReport::Event(Event::FramingError {
            link: Link::Nominal,
            reason: FramingReason::UnknownFlag
        })
    );
    obc.ping().await.unwrap();
    // The nominal link serves a new client again.
    let mut again = nominal(&ipu).await;
    again.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn half_a_frame_then_silence_does_not_block_the_other_link() {
    let ipu = start_ipu().await;
    let mut staller = tokio::net::TcpStream::connect(ipu.addrs.nominal)
        .await
        .unwrap();
    staller.write_all(&[0x00, 0x00, 0, 0, 0]).await.unwrap();
    let mut obc = redundant(&ipu).await;
    for _ in 0..20 {
        obc.ping().await.unwrap();
    }
    drop(staller);
    obc.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_client_that_does_not_read_is_dropped_and_its_tm_rerouted() {
    let mut config = quiet_config();
    config.links.write_timeout_ms = 300;
    let ipu = start_ipu_with(config).await;
    let mut obc = redundant(&ipu).await;

    // A nominal client with a tiny receive window that sends TCs and never reads.
    let socket = tokio::net::TcpSocket::new_v4().unwrap();
    socket.set_recv_buffer_size(4096).unwrap();
    let mut deaf = socket.connect(ipu.addrs.nominal).await.unwrap();
    let report_all = Telecommand::ReportParameters { ids: vec![] };
    let mut wire = bytes::BytesMut::new();
    for seq in 0..20_000u16 {
        let tc = TcBuilder::new(seq & 0x3FFF, 9).build(&report_all).unwrap();
        let spw = transport::ptp::wrap(0xFE, &tc);
        transport::frame::write_frame(transport::frame::FLAG_EOP, &spw, &mut wire);
    }
    // The writes may fail once the IPU gives up on this link; either way the IPU goes on.
    let _ = tokio::time::timeout(WAIT, deaf.write_all(&wire)).await;

    // The redundant client is served throughout, and receives the deaf client's TM rerouted.
    for _ in 0..10 {
        obc.ping().await.unwrap();
    }
    let rerouted = obc
        .wait_for(WAIT, |tm| tm.header.destination_id == 9)
        .await
        .unwrap();
    assert!(matches!(
        rerouted.report,
        TmReport::AcceptanceSuccess { .. }
            | TmReport::ParameterReport(_)
            | TmReport::CompletionSuccess { .. }
    ));
    // The IPU closed the stalled link: reading it ends.
    let mut sink = vec![0u8; 1 << 16];
    let closed = tokio::time::timeout(WAIT, async {
        loop {
            match deaf.read(&mut sink).await {
                Ok(0) | Err(_) => break,
                Ok(_) => continue,
            }
        }
    })
    .await;
    assert!(closed.is_ok(), "the stalled link was closed");
    ipu.shutdown();
    ipu.stopped().await;
}

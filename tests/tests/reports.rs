//! Every TC gets its report (issue 16): a TC from a source not allowed to command is refused; a
//! report too large for one packet ends its TC with 1,8 "report too large", not a lost report and
//! a 1,7; a part after its transfer timed out is "transfer timed out"; every "busy" is a 1,2; at
//! shutdown every TC the IPU has read is answered; the refusals the link layer suppresses reach
//! the ground in the next refusal event; and an image beyond its algorithm's bound (pixels, KLT
//! pyramids) is refused. Absence is proven with a marker: a ping sent after, whose reports must
//! come first (`common::until_marker`).

mod common;

use std::collections::BTreeMap;
use std::time::Duration;

use common::*;
use ipu_client::{IpuClient, Outcome, ProcessRequest, image_parts};
use pus::events::Event;
use pus::failure::{BusyResource, FailureNotice};
use pus::hk::Link;
use pus::ids::{FailureCode, MessageType, Target};
use pus::params::{ParamId, ParamValue};
use pus::tc::{TcBuilder, Telecommand};
use pus::time::CucTime;
use pus::tm::{ParsedTm, TmReport, TransferState, parse_tm};
use tokio::net::TcpStream;
use transport::LinkId;
use transport::client::{ClientConfig, SpwClient};

fn hk_status(tms: &[ParsedTm]) -> pus::hk::IpuStatus {
    tms.iter()
        .find_map(|tm| match tm.report {
            TmReport::Housekeeping(s) => Some(s),
            _ => None,
        })
        .expect("a 3,25")
}

#[tokio::test]
async fn a_tc_from_a_source_not_allowed_is_refused_and_changes_nothing() {
    let mut config = quiet_config();
    config.access.allowed_source_ids = vec![1];
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await; // source 1
    let mut intruder = IpuClient::connect_with(ipu.addrs.redundant, ClientConfig::default(), 0x99)
        .await
        .unwrap();
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::BrightPixelThreshold, ParamValue::U16(99))],
    };
    let v = intruder.execute(&set, WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        Outcome::Rejected(FailureNotice::SourceNotAllowed { source_id: 0x99 })
    );
    assert_eq!(v.steps.len(), 1, "the 1,2 alone: {:?}", v.steps);
    assert_eq!(v.steps[0].header.destination_id, 0x99);
    let v = intruder.execute(&Telecommand::Ping, WAIT).await.unwrap();
    assert!(v.reports.is_empty(), "no 17,2 for the intruder");
    // Nothing else happened: the parameter keeps its value, no "parameter changed" event, and
    // unsolicited TM still follows the allowed source's link (the nominal one).
    let read = Telecommand::ReportParameters {
        ids: vec![ParamId::BrightPixelThreshold],
    };
    let v = execute_ok(&mut obc, &read).await;
    assert_eq!(
        v.reports[0].report,
        TmReport::ParameterReport(vec![(ParamId::BrightPixelThreshold, ParamValue::U16(20))])
    );
    let hk = Telecommand::HkOneShot {
        structure_ids: vec![1],
    };
    let v = execute_ok(&mut obc, &hk).await;
    let status = hk_status(&v.reports);
    assert_eq!(status.active_link, Link::Nominal);
    assert_eq!(status.tcs_rejected, 2);
    let seen = until_marker(&mut obc).await;
    assert!(
        !seen
            .iter()
            .any(|tm| matches!(tm.report, TmReport::Event(Event::ParameterChanged { .. }))),
        "{seen:?}"
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_parameter_report_too_large_for_a_packet_ends_with_1_8_report_too_large() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    // Each f32 parameter is 6 octets of a 20,2: 2 + 6 N octets of source data, at most 65 520.
    let report_of = |n: usize| Telecommand::ReportParameters {
        ids: vec![ParamId::FieldOfView; n],
    };
    let v = execute_ok(&mut obc, &report_of(10_919)).await;
    match &v.reports[..] {
        [tm] => match &tm.report {
            TmReport::ParameterReport(values) => assert_eq!(values.len(), 10_919),
            other => panic!("{other:?}"),
        },
        other => panic!("one 20,2 expected: {other:?}"),
    }
    let v = obc.execute(&report_of(10_920), WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        Outcome::Failed(FailureNotice::ReportTooLarge {
            service: 20,
            subtype: 2,
            // 22 octets of headers and CRC around 2 + 6 x 10 920.
            len: 22 + 2 + 6 * 10_920,
        })
    );
    let kinds: Vec<_> = v.steps.iter().map(|tm| tm.header.message_type).collect();
    assert_eq!(
        kinds,
        [
            MessageType::ACCEPTANCE_SUCCESS,
            MessageType::COMPLETION_FAILURE
        ]
    );
    assert!(v.reports.is_empty(), "{:?}", v.reports);
    assert!(until_marker(&mut obc).await.is_empty());
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_part_after_its_transfer_timed_out_is_refused_as_timed_out() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::TransferTimeoutMs, ParamValue::U32(200))],
    };
    execute_ok(&mut obc, &set).await;
    let image = lambert_sphere(100, 100, 50.0, 50.0, 20.0, sun_at(30.0, 0.0), 200.0);
    let parts = image_parts(4, &image, CucTime::new(0, 0), 4_000).unwrap();
    execute_ok(&mut obc, &parts[0]).await;
    let status = obc.uplink_status(4).await.unwrap();
    assert_eq!(
        (status.state, status.last_part, status.received),
        (TransferState::InProgress, 1, 4_000)
    );
    // The IPU's expiry check drops the transfer: its 13,16 comes unsolicited.
    obc.wait_for(WAIT, |tm| {
        tm.report
            == TmReport::LargeUplinkAbort {
                transaction_id: 4,
                reason: FailureCode::TransferTimedOut,
            }
    })
    .await
    .unwrap();
    let v = obc.execute(&parts[1], WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        Outcome::Failed(FailureNotice::TransferTimedOut { transaction_id: 4 })
    );
    // No second 13,16 for the transfer already dropped.
    let seen = until_marker(&mut obc).await;
    assert!(
        !seen
            .iter()
            .any(|tm| tm.header.message_type == MessageType::LARGE_UPLINK_ABORT),
        "{seen:?}"
    );
    let status = obc.uplink_status(4).await.unwrap();
    assert_eq!(
        (status.state, status.reason),
        (TransferState::Aborted, Some(FailureCode::TransferTimedOut))
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn every_busy_is_an_acceptance_failure_with_its_resource() {
    let mut config = quiet_config();
    config.storage.image_slots = 3;
    config.storage.max_transfers = 2;
    config.storage.max_image_record_len = 12 + 100 * 100;
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await;
    let image = lambert_sphere(100, 100, 50.0, 50.0, 20.0, sun_at(30.0, 0.0), 200.0);
    let first_part = |id| image_parts(id, &image, CucTime::new(0, 0), 4_000).unwrap()[0].clone();
    let busy = |resource| Outcome::Rejected(FailureNotice::Busy { resource });
    let rejected_alone = |v: &ipu_client::Verification| {
        let kinds: Vec<_> = v.steps.iter().map(|tm| tm.header.message_type).collect();
        assert_eq!(kinds, [MessageType::ACCEPTANCE_FAILURE], "no 1,1 first");
    };
    // A record larger than the bound: reassembly, refused at acceptance.
    let large = lambert_sphere(101, 100, 50.0, 50.0, 20.0, sun_at(30.0, 0.0), 200.0);
    let too_large = image_parts(9, &large, CucTime::new(0, 0), 4_000).unwrap();
    let v = obc.execute(&too_large[0], WAIT).await.unwrap();
    assert_eq!(v.outcome, busy(BusyResource::Reassembly));
    rejected_alone(&v);
    // One image stored, two transfers in progress: the third slot is promised, so a third
    // transfer finds the store full, and the transfers' bound too.
    obc.upload_image(1, &image).await.unwrap();
    execute_ok(&mut obc, &first_part(2)).await;
    execute_ok(&mut obc, &first_part(3)).await;
    let v = obc.execute(&first_part(4), WAIT).await.unwrap();
    assert_eq!(v.outcome, busy(BusyResource::ImageStore));
    rejected_alone(&v);
    // Replacing the stored image needs no new slot, but a third transfer is one too many.
    let v = obc.execute(&first_part(1), WAIT).await.unwrap();
    assert_eq!(v.outcome, busy(BusyResource::Reassembly));
    rejected_alone(&v);
    // The transfers in progress both complete: their slots were kept for them.
    for id in [2, 3] {
        let parts = image_parts(id, &image, CucTime::new(0, 0), 4_000).unwrap();
        for part in &parts[1..] {
            execute_ok(&mut obc, part).await;
        }
    }
    let hk = Telecommand::HkOneShot {
        structure_ids: vec![1],
    };
    let status = hk_status(&execute_ok(&mut obc, &hk).await.reports);
    assert_eq!((status.images_stored, status.transfers_in_progress), (3, 0));
    ipu.shutdown();
    ipu.stopped().await;
}

/// What a burst of pings got back, by TC sequence count: the TM types, in order.
type Answers = BTreeMap<u16, Vec<(MessageType, Option<FailureNotice>)>>;

#[tokio::test]
async fn at_shutdown_every_tc_already_read_is_answered() {
    let mut config = quiet_config();
    config.timing.shutdown_grace_ms = 3_000;
    let ipu = start_ipu_with(config).await;
    let links = ipu.link_status();
    let mut obc = SpwClient::connect(ipu.addrs.nominal, ClientConfig::default())
        .await
        .unwrap();
    // The link is served once the first ping is answered.
    let ping = |seq| TcBuilder::new(seq, 1).build(&Telecommand::Ping).unwrap();
    obc.send_packet(&ping(0)).await.unwrap();
    loop {
        let tm = parse_tm(&obc.recv_packet().await.unwrap()).unwrap();
        if tm.header.message_type == MessageType::COMPLETION_SUCCESS {
            break;
        }
    }
    // A burst the core cannot have handled when the shutdown comes.
    const BURST: u16 = 3_000;
    for seq in 1..=BURST {
        obc.feed_packet(&ping(seq)).await.unwrap();
    }
    obc.flush().await.unwrap();
    ipu.shutdown();
    let mut answers = Answers::new();
    let read_all = tokio::time::timeout(WAIT, async {
        while let Ok(bytes) = obc.recv_packet().await {
            let tm = parse_tm(&bytes).unwrap();
            let (request_id, notice) = match tm.report {
                TmReport::AcceptanceSuccess { request_id }
                | TmReport::CompletionSuccess { request_id } => (request_id, None),
                TmReport::AcceptanceFailure { request_id, notice } => (request_id, Some(notice)),
                _ => continue,
            };
            let entry = answers.entry(request_id.sequence_count()).or_default();
            entry.push((tm.header.message_type, notice));
        }
    });
    read_all
        .await
        .expect("the IPU closes the link after its last TM");
    ipu.stopped().await;
    // The TCs the link layer handed to the service: the first ping and those of the burst.
    let read = links.counters().port(LinkId::Nominal).packets_in - 1;
    answers.remove(&0);
    let answered = answers.len() as u64;
    let refused = answers
        .values()
        .filter(|a| {
            a[..]
                == [(
                    MessageType::ACCEPTANCE_FAILURE,
                    Some(FailureNotice::ShuttingDown),
                )]
        })
        .count();
    println!(
        "burst of {BURST}: {read} read by the IPU, {answered} answered ({refused} refused as shutting down)"
    );
    assert_eq!(answered, read, "every TC read got its answer, and no other");
    assert!(
        answers.keys().copied().eq(1..=read as u16),
        "the answered TCs are the first ones"
    );
    for (seq, answer) in &answers {
        let complete = [
            (MessageType::ACCEPTANCE_SUCCESS, None),
            (MessageType::COMPLETION_SUCCESS, None),
        ];
        let refusal = [(
            MessageType::ACCEPTANCE_FAILURE,
            Some(FailureNotice::ShuttingDown),
        )];
        assert!(
            answer[..] == complete || answer[..] == refusal,
            "TC {seq}: {answer:?}"
        );
    }
}

#[tokio::test]
async fn the_refusals_a_refusal_event_suppressed_are_counted_in_the_next_one() {
    let mut config = quiet_config();
    let interval = Duration::from_millis(200);
    config.links.refusal_event_interval_ms = interval.as_millis() as u64;
    let ipu = start_ipu_with(config).await;
    let mut owner = nominal(&ipu).await;
    // Unsolicited TM (the events) follows the observer's link.
    let mut observer = redundant(&ipu).await;
    let refuse_one = || async {
        let mut refused = TcpStream::connect(ipu.addrs.nominal).await.unwrap();
        let mut byte = [0u8; 1];
        use tokio::io::AsyncReadExt;
        let _ = refused.read(&mut byte).await; // closed by the IPU at once
    };
    let mut refusals = 0u64;
    for _ in 0..40 {
        refuse_one().await;
        refusals += 1;
    }
    // Past the interval since the last event, the next refusal raises one for certain; it
    // carries the refusals since the one before.
    tokio::time::sleep(interval + Duration::from_millis(50)).await;
    refuse_one().await;
    refusals += 1;
    let mut raised = 0u64;
    let mut suppressed = 0u64;
    while raised + suppressed < refusals {
        let tm = observer
            .wait_for(WAIT, |tm| {
                matches!(
                    tm.report,
                    TmReport::Event(Event::SecondConnectionRefused { .. })
                )
            })
            .await
            .expect("the refusal events account for every refusal");
        if let TmReport::Event(Event::SecondConnectionRefused {
            link: Link::Nominal,
            suppressed: n,
        }) = tm.report
        {
            raised += 1;
            suppressed += u64::from(n);
        }
    }
    println!("{refusals} refusals: {raised} events, {suppressed} suppressed");
    assert_eq!(raised + suppressed, refusals);
    assert!(suppressed > 0, "the burst was rate-limited");
    let hk = Telecommand::HkOneShot {
        structure_ids: vec![1],
    };
    let status = hk_status(&execute_ok(&mut observer, &hk).await.reports);
    assert_eq!(u64::from(status.connections_refused), refusals);
    owner.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn an_image_beyond_its_algorithms_bound_is_refused_at_acceptance() {
    let mut config = quiet_config();
    config.limits.clamb_max_pixels = 100 * 100 - 1;
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(30.0, 0.0);
    let image = lambert_sphere(100, 100, 50.0, 50.0, 20.0, sun, 200.0);
    obc.upload_image(1, &image).await.unwrap();
    obc.drain_pending(); // the "image stored" event
    let clamb = ProcessRequest::clamb(1, sun_f32(sun)).telecommand();
    let v = obc.execute(&clamb, WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        Outcome::Rejected(FailureNotice::ImageTooLarge {
            image_id: 1,
            width: 100,
            height: 100
        })
    );
    let kinds: Vec<_> = v.steps.iter().map(|tm| tm.header.message_type).collect();
    assert_eq!(kinds, [MessageType::ACCEPTANCE_FAILURE], "the 1,2 alone");
    // Nothing started: no 220,1 nor a start report comes later.
    let seen = until_marker(&mut obc).await;
    assert!(seen.is_empty(), "{seen:?}");
    // The centre of brightness has its own bound, which admits the image.
    let cob = ProcessRequest::cob(1, Target::Didymos, sun_f32(sun)).telecommand();
    let v = execute_ok(&mut obc, &cob).await;
    assert!(
        matches!(v.reports[..], [ref tm] if matches!(tm.report, TmReport::CentreOfBrightness(_))),
        "{:?}",
        v.reports
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_klt_pair_beyond_the_pyramid_bound_is_refused_naming_the_image_at_fault() {
    let mut config = quiet_config();
    // A bound that admits two 200 x 100 images' pyramids exactly (the estimate of ICD section
    // 3.5), and not a column more.
    config.limits.klt_max_pyramid_bytes =
        ipu_service::limits::klt_pyramid_bytes(200, 100, &config.klt);
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(30.0, 0.0);
    obc.upload_image(1, &lambert_sphere(200, 100, 100.0, 50.0, 30.0, sun, 200.0))
        .await
        .unwrap();
    obc.upload_image(2, &lambert_sphere(200, 100, 101.0, 50.5, 30.0, sun, 200.0))
        .await
        .unwrap();
    obc.upload_image(3, &lambert_sphere(201, 100, 100.0, 50.0, 30.0, sun, 200.0))
        .await
        .unwrap();
    obc.drain_pending(); // the "image stored" events
    let v = execute_ok(&mut obc, &ProcessRequest::klt(2, 1).telecommand()).await;
    assert!(
        matches!(v.reports[..], [ref tm] if matches!(tm.report, TmReport::Klt(_))),
        "at the bound: {:?}",
        v.reports
    );
    // The image or the reference beyond the bound: 1,2 0x0108 naming it, and nothing else.
    let too_large = FailureNotice::ImageTooLarge {
        image_id: 3,
        width: 201,
        height: 100,
    };
    for (image, reference) in [(3, 1), (1, 3)] {
        let v = obc
            .execute(&ProcessRequest::klt(image, reference).telecommand(), WAIT)
            .await
            .unwrap();
        assert_eq!(
            v.outcome,
            Outcome::Rejected(too_large),
            "{image} on {reference}"
        );
        let kinds: Vec<_> = v.steps.iter().map(|tm| tm.header.message_type).collect();
        assert_eq!(kinds, [MessageType::ACCEPTANCE_FAILURE], "the 1,2 alone");
    }
    let seen = until_marker(&mut obc).await;
    assert!(seen.is_empty(), "nothing started: {seen:?}");
    ipu.shutdown();
    ipu.stopped().await;
}

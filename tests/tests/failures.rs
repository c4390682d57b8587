//! Every failure path of the ICD, through the running IPU: each bad TC gets exactly the expected
//! reports (and nothing else), and leaves the IPU serving.

mod common;

use common::*;
use ipu_client::{IpuClient, ProcessRequest, image_parts};
use pus::events::Event;
use pus::ids::{Algorithm, FailureCode, MessageType, Target};
use pus::params::{ParamId, ParamValue};
use pus::tc::{PartKind, TcBuilder, Telecommand};
use pus::time::CucTime;
use pus::tm::{ParsedTm, TmReport};
use pus::verification::{BusyResource, FailureNotice};

/// Sends `packet` and returns every TM it caused: what comes before a marker sent after it
/// (`common::until_marker`; the TCs here are all handled by the core alone, no worker).
async fn exchange(obc: &mut IpuClient, packet: Vec<u8>) -> Vec<ParsedTm> {
    obc.send_packet(packet).await.unwrap();
    until_marker(obc).await
}

/// [`exchange`] of `command` as the client's next TC.
async fn exchange_tc(obc: &mut IpuClient, command: &Telecommand) -> Vec<ParsedTm> {
    let packet = tc(obc, command);
    exchange(obc, packet).await
}

fn types(tms: &[ParsedTm]) -> Vec<MessageType> {
    tms.iter().map(|tm| tm.header.message_type).collect()
}

fn notice_of(tm: &ParsedTm) -> FailureNotice {
    match tm.report {
        TmReport::AcceptanceFailure { notice, .. }
        | TmReport::StartFailure { notice, .. }
        | TmReport::CompletionFailure { notice, .. } => notice,
        ref other => panic!("not a failure report: {other:?}"),
    }
}

/// A TC builder on the client's own numbering, so that request IDs (the markers' too) stay
/// unique.
fn builder(obc: &mut IpuClient) -> TcBuilder {
    let seq = obc.next_sequence_count();
    obc.set_next_sequence_count(seq + 1);
    TcBuilder::new(seq, 0x42)
}

fn tc(obc: &mut IpuClient, command: &Telecommand) -> Vec<u8> {
    builder(obc).build(command).unwrap()
}

#[tokio::test]
async fn malformed_tcs_get_one_acceptance_failure_each() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;

    // CRC error.
    let mut bad_crc = tc(&mut obc, &Telecommand::Ping);
    *bad_crc.last_mut().unwrap() ^= 0xFF;
    let tms = exchange(&mut obc, bad_crc).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(notice_of(&tms[0]).code(), FailureCode::CrcError);

    // Illegal APID.
    let mut wrong_apid = builder(&mut obc);
    wrong_apid.apid = 0x066;
    let tms = exchange(&mut obc, wrong_apid.build(&Telecommand::Ping).unwrap()).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(
        notice_of(&tms[0]),
        FailureNotice::IllegalApid { apid: 0x066 }
    );

    // Length field disagreeing with the bytes received.
    let mut long = tc(&mut obc, &Telecommand::Ping);
    long.push(0);
    let tms = exchange(&mut obc, long).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(notice_of(&tms[0]).code(), FailureCode::InvalidLength);

    // Unknown message type.
    let unknown = builder(&mut obc)
        .build_raw(MessageType::new(17, 9), &[])
        .unwrap();
    let tms = exchange(&mut obc, unknown).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(
        notice_of(&tms[0]),
        FailureNotice::UnsupportedMessageType {
            service: 17,
            subtype: 9
        }
    );

    // Invalid application data: algorithm code 9.
    let mut app = vec![0x00, 0x01, 0x00, 0x05, 9, 0];
    app.extend([0u8; 14]);
    let bad_algorithm = builder(&mut obc)
        .build_raw(MessageType::PERFORM_FUNCTION, &app)
        .unwrap();
    let tms = exchange(&mut obc, bad_algorithm).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(
        notice_of(&tms[0]).code(),
        FailureCode::InvalidApplicationData
    );

    // A NaN sun vector.
    let nan_sun = Telecommand::ProcessImage {
        image_id: 1,
        algorithm: Algorithm::Clamb,
        target: Target::Didymos,
        sun: [f32::NAN, 0.0, 1.0],
        reference_image_id: 0,
    };
    let tms = exchange_tc(&mut obc, &nan_sun).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(
        notice_of(&tms[0]).code(),
        FailureCode::InvalidApplicationData
    );

    // No such image.
    let tms = exchange_tc(&mut obc, &Telecommand::DeleteImage { image_id: 77 }).await;
    assert_eq!(types(&tms), [MessageType::ACCEPTANCE_FAILURE]);
    assert_eq!(
        notice_of(&tms[0]),
        FailureNotice::NoSuchImage { image_id: 77 }
    );

    // The IPU still serves.
    obc.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn broken_transfers_are_dropped_with_13_16_and_1_8() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let image = lambert_sphere(200, 200, 100.0, 100.0, 40.0, sun_at(30.0, 0.0), 200.0);
    let parts = image_parts(3, &image, CucTime::new(0, 0), 10_000).unwrap();
    assert!(parts.len() >= 4);

    // First part, then part 3 (gap): 1,1 1,7 for the first; 1,1 13,16 5,x 1,8 for the gap.
    let tms = exchange_tc(&mut obc, &parts[0]).await;
    assert_eq!(
        types(&tms),
        [
            MessageType::ACCEPTANCE_SUCCESS,
            MessageType::COMPLETION_SUCCESS
        ]
    );
    let tms = exchange_tc(&mut obc, &parts[2]).await;
    let kinds = types(&tms);
    assert_eq!(kinds[0], MessageType::ACCEPTANCE_SUCCESS);
    assert!(
        kinds.contains(&MessageType::LARGE_UPLINK_ABORT),
        "{kinds:?}"
    );
    assert!(
        kinds.contains(&MessageType::COMPLETION_FAILURE),
        "{kinds:?}"
    );
    assert_eq!(kinds.len(), 4, "{kinds:?}");
    let abort = tms
        .iter()
        .find_map(|tm| match tm.report {
            TmReport::LargeUplinkAbort {
                transaction_id,
                reason,
            } => Some((transaction_id, reason)),
            _ => None,
        })
        .unwrap();
    assert_eq!(abort, (3, FailureCode::PartOutOfSequence));
    assert!(tms.iter().any(|tm| matches!(
        tm.report,
        TmReport::Event(Event::TransferAborted {
            transaction_id: 3,
            ..
        })
    )));
    let failure = tms
        .iter()
        .find(|tm| tm.header.message_type == MessageType::COMPLETION_FAILURE)
        .unwrap();
    assert_eq!(notice_of(failure).code(), FailureCode::PartOutOfSequence);

    // The transfer is gone: an intermediate part now is out of sequence, without a 13,16.
    let tms = exchange_tc(&mut obc, &parts[1]).await;
    assert_eq!(
        types(&tms),
        [
            MessageType::ACCEPTANCE_SUCCESS,
            MessageType::COMPLETION_FAILURE
        ]
    );

    // A repeated first part on a busy transaction aborts it.
    exchange_tc(&mut obc, &parts[0]).await;
    let tms = exchange_tc(&mut obc, &parts[0]).await;
    assert!(types(&tms).contains(&MessageType::LARGE_UPLINK_ABORT));

    // Nothing was stored.
    let missing = Telecommand::DeleteImage { image_id: 3 };
    let tms = exchange_tc(&mut obc, &missing).await;
    assert_eq!(notice_of(&tms[0]).code(), FailureCode::NoSuchImage);
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_stalled_transfer_times_out_with_an_unsolicited_13_16() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::TransferTimeoutMs, ParamValue::U32(200))],
    };
    execute_ok(&mut obc, &set).await;
    obc.drain_pending();
    let image = lambert_sphere(100, 100, 50.0, 50.0, 20.0, sun_at(30.0, 0.0), 200.0);
    let parts = image_parts(4, &image, CucTime::new(0, 0), 4_000).unwrap();
    execute_ok(&mut obc, &parts[0]).await;
    let abort = obc
        .wait_for(WAIT, |tm| {
            tm.header.message_type == MessageType::LARGE_UPLINK_ABORT
        })
        .await
        .unwrap();
    assert_eq!(abort.header.destination_id, 0, "unsolicited");
    assert_eq!(
        abort.report,
        TmReport::LargeUplinkAbort {
            transaction_id: 4,
            reason: FailureCode::TransferTimedOut
        }
    );
    // The next part of the dead transfer fails with the ICD's code (section 3.4): 1,8 0x0012
    // alone, the 13,16 having gone out unsolicited.
    let v = obc.execute(&parts[1], WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        ipu_client::Outcome::Failed(FailureNotice::TransferTimedOut { transaction_id: 4 })
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn full_store_and_full_queue_answer_busy() {
    let mut config = quiet_config();
    config.storage.image_slots = 2;
    config.storage.queue_depth = 1;
    // The paper's chain at full resolution with many radii: slow enough to keep the worker busy.
    config.clamb.mode = clamb_core::config::ClambMode::Paper;
    config.clamb.radius_count = 40;
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(40.0, 10.0);
    let image = lambert_sphere(1020, 1020, 500.0, 500.0, 200.0, sun, 200.0);
    obc.upload_image(1, &image).await.unwrap();
    obc.upload_image(2, &image).await.unwrap();
    let parts = image_parts(3, &image, CucTime::new(0, 0), 65_000).unwrap();
    let v = obc.execute(&parts[0], WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::Busy {
            resource: BusyResource::ImageStore
        })
    );

    // One request runs, one waits; the third finds the queue full.
    let process = |id| Telecommand::ProcessImage {
        image_id: id,
        algorithm: Algorithm::Clamb,
        target: Target::Didymos,
        sun: sun_f32(sun),
        reference_image_id: 0,
    };
    let first = obc.send(&process(1)).await.unwrap();
    obc.wait_for(WAIT, |tm| {
        tm.report == TmReport::StartSuccess { request_id: first }
    })
    .await
    .unwrap();
    let second = obc.send(&process(2)).await.unwrap();
    let third = obc.execute(&process(1), WAIT).await.unwrap();
    assert_eq!(
        third.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::Busy {
            resource: BusyResource::ProcessingQueue
        })
    );
    obc.follow(first, WAIT)
        .await
        .unwrap()
        .into_result()
        .unwrap();
    obc.follow(second, WAIT)
        .await
        .unwrap()
        .into_result()
        .unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn blank_image_deadline_and_abort_fail_the_request_and_leave_the_ipu_healthy() {
    let mut config = quiet_config();
    config.clamb.mode = clamb_core::config::ClambMode::Paper;
    config.clamb.radius_count = 60;
    let ipu = start_ipu_with(config).await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(50.0, 120.0);

    // Blank image: algorithm failure with CLAMB's reason code, and a processing-failed event.
    let blank = clamb_core::GrayImage::from_u8(256, 256, &[0u8; 256 * 256]).unwrap();
    obc.upload_image(1, &blank).await.unwrap();
    let v = obc
        .execute(&ProcessRequest::clamb(1, sun_f32(sun)).telecommand(), WAIT)
        .await
        .unwrap();
    let ipu_client::Outcome::Failed(notice) = v.outcome else {
        panic!("{:?}", v.outcome)
    };
    assert_eq!(notice, FailureNotice::AlgorithmFailure { reason: 1 });
    let event = obc
        .wait_for(WAIT, |tm| {
            matches!(tm.report, TmReport::Event(Event::ProcessingFailed { .. }))
        })
        .await
        .unwrap();
    assert_eq!(
        event.report,
        TmReport::Event(Event::ProcessingFailed {
            image_id: 1,
            code: FailureCode::AlgorithmFailure,
            reason: 1
        })
    );

    // Deadline: 100 ms (the table's minimum) against a slow full-resolution paper chain.
    let image = lambert_sphere(1020, 1020, 500.0, 480.0, 300.0, sun, 200.0);
    obc.upload_image(2, &image).await.unwrap();
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::DeadlineMs, ParamValue::U32(100))],
    };
    execute_ok(&mut obc, &set).await;
    let v = obc
        .execute(&ProcessRequest::clamb(2, sun_f32(sun)).telecommand(), WAIT)
        .await
        .unwrap();
    assert_eq!(
        v.outcome,
        ipu_client::Outcome::Failed(FailureNotice::DeadlineExceeded { deadline_ms: 100 })
    );
    assert!(
        v.reports.is_empty(),
        "no 220,1 after a deadline: {:?}",
        v.reports
    );

    // Abort a running request.
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::DeadlineMs, ParamValue::U32(48_000))],
    };
    execute_ok(&mut obc, &set).await;
    let running = obc
        .send(&ProcessRequest::clamb(2, sun_f32(sun)).telecommand())
        .await
        .unwrap();
    obc.wait_for(WAIT, |tm| {
        tm.report
            == TmReport::StartSuccess {
                request_id: running,
            }
    })
    .await
    .unwrap();
    execute_ok(&mut obc, &Telecommand::AbortProcessing).await;
    let v = obc.follow(running, WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        ipu_client::Outcome::Failed(FailureNotice::Aborted)
    );

    // Healthy: a new request on the same image completes.
    let result = obc
        .process(ProcessRequest::clamb(2, sun_f32(sun)))
        .await
        .unwrap();
    assert!(matches!(result.report, TmReport::Clamb(_)));
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn invalid_parameter_sets_change_nothing() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let report_all = Telecommand::ReportParameters {
        ids: vec![ParamId::RadiusFactorCount, ParamId::DeadlineMs],
    };
    let before = execute_ok(&mut obc, &report_all).await;

    // One good value and one out of range: the whole TC is rejected.
    let set = Telecommand::SetParameters {
        values: vec![
            (ParamId::DeadlineMs, ParamValue::U32(20_000)),
            (ParamId::RadiusFactorCount, ParamValue::U16(0)),
        ],
    };
    let v = obc.execute(&set, WAIT).await.unwrap();
    assert!(matches!(
        v.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::ParameterOutOfRange { .. })
    ));
    let after = execute_ok(&mut obc, &report_all).await;
    assert_eq!(before.reports[0].report, after.reports[0].report);

    // A good set changes exactly what it names.
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::DeadlineMs, ParamValue::U32(20_000))],
    };
    execute_ok(&mut obc, &set).await;
    let after = execute_ok(&mut obc, &report_all).await;
    let TmReport::ParameterReport(values) = &after.reports[0].report else {
        panic!()
    };
    assert!(values.contains(&(ParamId::DeadlineMs, ParamValue::U32(20_000))));
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn part_kinds_are_checked_before_storage() {
    // A first part for a transaction whose record header declares more bytes than the IPU
    // accepts is refused without touching the store.
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let mut record = vec![0u8, 0, 0xFF, 0xFF, 0xFF, 0xFF];
    record.extend([0u8; 6]);
    record.extend([1u8; 100]);
    let first = Telecommand::LargeUplinkPart {
        kind: PartKind::First,
        transaction_id: 8,
        part_seq: 1,
        data: record,
    };
    // Refused at acceptance as the ICD says (1,2 0x0006, resource 3: reassembly), no 13,16.
    let v = obc.execute(&first, WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::Busy {
            resource: BusyResource::Reassembly
        })
    );
    obc.ping().await.unwrap();
    ipu.shutdown();
    ipu.stopped().await;
}

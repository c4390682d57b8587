//! Housekeeping, ST[3] (docs/icd.md section 3.7): the one-shot 3,27 and the periodic 3,25 that
//! 3,5 enables and 3,6 disables, each field checked against what the test did to the IPU (TCs
//! accepted and refused, images stored, requests done and failed, TM sent as the TM's own
//! sequence counts number them, the packet store's content, the uptime the test allows).

mod common;

use std::time::{Duration, Instant};

use common::*;
use ipu_client::{ClientError, IpuClient, ProcessRequest};
use pus::failure::FailureNotice;
use pus::hk::{IpuStatus, Link, Mode};
use pus::params::{ParamId, ParamValue};
use pus::tc::Telecommand;
use pus::tm::{ParsedTm, TmReport};

fn structure_1() -> Vec<u16> {
    vec![1]
}

/// The 3,25 of a one-shot 3,27, with its TM (for the sequence count).
async fn one_shot(obc: &mut IpuClient) -> (IpuStatus, ParsedTm) {
    let v = execute_ok(
        obc,
        &Telecommand::HkOneShot {
            structure_ids: structure_1(),
        },
    )
    .await;
    let tm = v.reports[0].clone();
    let TmReport::Housekeeping(status) = tm.report else {
        panic!("3,27 is answered by a 3,25, got {:?}", tm.report)
    };
    assert_eq!(tm.header.destination_id, obc.source_id(), "a reply");
    (status, tm)
}

/// The counters every report must agree with: the TM it is, as the shared 14-bit sequence count
/// numbers the IPU's TM from 0 (this report included), and every TM sent before it is in the
/// packet store (the default store holds 4096, nothing dropped).
fn check_tm_counters(status: &IpuStatus, tm: &ParsedTm) {
    let sent = u32::from(tm.header.sequence_count) + 1;
    assert_eq!(status.tms_sent, sent, "{status:?}");
    assert_eq!(status.tm_stored, sent - 1, "{status:?}");
    assert_eq!(status.tm_store_dropped, 0);
}

#[tokio::test]
async fn a_one_shot_report_counts_what_the_test_did() {
    let started = Instant::now();
    let ipu = start_ipu().await;
    // `nominal` pings once: TC 1 accepted.
    let mut obc = nominal(&ipu).await;
    let sun = sun_f32(sun_at(45.0, 30.0));
    let sphere = lambert_sphere(256, 256, 120.2, 130.7, 40.0, sun_at(45.0, 30.0), 200.0);
    let black = clamb_core::GrayImage::from_u8(256, 256, &vec![0; 256 * 256]).unwrap();
    let parts = |image: &clamb_core::GrayImage| {
        ipu_client::image_parts(
            1,
            image,
            pus::time::CucTime::new(0, 0),
            ipu_client::DEFAULT_PART_LEN,
        )
        .unwrap()
        .len() as u32
    };
    let uploaded = parts(&sphere) + parts(&black);
    obc.upload_image(1, &sphere).await.unwrap();
    obc.upload_image(2, &black).await.unwrap();
    let done = obc.process(ProcessRequest::clamb(1, sun)).await.unwrap();
    let TmReport::Clamb(report) = done.report else {
        panic!("{:?}", done.report)
    };
    // A blank image: accepted, then 1,8 (requests_failed).
    match obc.process(ProcessRequest::clamb(2, sun)).await {
        Err(ClientError::Failed(FailureNotice::AlgorithmFailure { reason: 1 })) => {}
        other => panic!("the blank image fails as blank: {other:?}"),
    }
    // Two refusals: deleting an image that is not stored (1,2 0x0010), and a 3,27 naming a
    // structure that does not exist (1,2 0x0005).
    let refused = obc
        .execute(&Telecommand::DeleteImage { image_id: 9 }, WAIT)
        .await
        .unwrap();
    assert!(matches!(
        refused.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::NoSuchImage { image_id: 9 })
    ));
    let bad_structure = obc
        .execute(
            &Telecommand::HkOneShot {
                structure_ids: vec![2],
            },
            WAIT,
        )
        .await
        .unwrap();
    // The structure ID is the application data's octets 2-3.
    assert_eq!(
        bad_structure.outcome,
        ipu_client::Outcome::Rejected(FailureNotice::InvalidApplicationData { offset: 2 })
    );
    let rejected = 2;

    let (status, tm) = one_shot(&mut obc).await;
    // Accepted: the ping, the parts, two process-image requests, and this 3,27.
    assert_eq!(status.tcs_accepted, 1 + uploaded + 2 + 1, "{status:?}");
    assert_eq!(status.tcs_rejected, rejected);
    assert_eq!((status.requests_done, status.requests_failed), (1, 1));
    assert_eq!((status.images_stored, status.transfers_in_progress), (2, 0));
    assert_eq!(status.mode, Mode::Idle);
    assert_eq!(status.active_link, Link::Nominal);
    assert!(status.last_processing_time_us > 0);
    assert!(report.processing_time_us > 0);
    assert_eq!(
        (
            status.eep_count,
            status.framing_errors,
            status.packets_discarded,
            status.link_switches,
            status.connections_refused
        ),
        (0, 0, 0, 0, 0)
    );
    assert!(u64::from(status.uptime_s) <= started.elapsed().as_secs() + 1);
    check_tm_counters(&status, &tm);

    // The next one-shot counts itself and the TM in between: the first one's 1,7, its own
    // 1,1 and 3,25.
    let (again, tm) = one_shot(&mut obc).await;
    assert_eq!(again.tcs_accepted, status.tcs_accepted + 1);
    assert_eq!(again.tms_sent, status.tms_sent + 3);
    check_tm_counters(&again, &tm);
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn periodic_reports_come_while_enabled_and_stop_when_disabled() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let period_ms = 200;
    execute_ok(
        &mut obc,
        &Telecommand::SetParameters {
            values: vec![(ParamId::HkPeriodMs, ParamValue::U32(period_ms))],
        },
    )
    .await;
    let enable = obc
        .execute(
            &Telecommand::HkEnablePeriodic {
                structure_ids: structure_1(),
            },
            WAIT,
        )
        .await
        .unwrap()
        .into_result()
        .unwrap();
    assert!(enable.reports.is_empty(), "3,5 answers with its 1,x only");
    // The ping, the 20,3 and the 3,5 accepted; the reports are unsolicited (destination 0).
    let accepted = 3;
    let periodic = |tm: &ParsedTm| {
        matches!(tm.report, TmReport::Housekeeping(_)) && tm.header.destination_id == 0
    };
    let mut reports = Vec::new();
    while reports.len() < 3 {
        reports.push(obc.wait_for(WAIT, periodic).await.expect("periodic 3,25"));
    }
    for tm in &reports {
        let TmReport::Housekeeping(status) = tm.report else {
            unreachable!()
        };
        assert_eq!(status.tcs_accepted, accepted, "{status:?}");
        assert_eq!(status.tcs_rejected, 0);
        check_tm_counters(&status, tm);
    }
    // Nothing but the reports themselves between them: consecutive sequence counts.
    for w in reports.windows(2) {
        assert_eq!(w[1].header.sequence_count, w[0].header.sequence_count + 1);
        assert!(w[1].header.time > w[0].header.time, "time-stamped in order");
    }
    // The period is the parameter's: the IPU's own time stamps at least 200 ms apart (a tick
    // delayed by a loaded machine is late, never early), and far less than the default 10 s.
    for w in reports.windows(2) {
        let dt = w[1].header.time.as_seconds() - w[0].header.time.as_seconds();
        assert!(
            (0.199..2.0).contains(&dt),
            "periodic reports {dt:.3} s apart"
        );
    }

    let disable = execute_ok(
        &mut obc,
        &Telecommand::HkDisablePeriodic {
            structure_ids: structure_1(),
        },
    )
    .await;
    let completion = disable.steps.last().unwrap().header.sequence_count;
    // Absence: over ten periods after the 3,6 (the periods measured above are the window's
    // unit), then a marker ping whose 17,2 must come before any later 3,25. A periodic report
    // the core had already sent before handling the 3,6 has a sequence count before its 1,7.
    let window = Duration::from_millis(10 * u64::from(period_ms));
    let until = Instant::now() + window;
    let mut late = Vec::new();
    while Instant::now() < until {
        if let Ok(tm) = obc.wait_for(until - Instant::now(), periodic).await {
            late.push(tm);
        }
    }
    obc.ping().await.unwrap();
    late.extend(obc.drain_pending().into_iter().filter(periodic));
    assert!(
        late.iter().all(|tm| tm.header.sequence_count < completion),
        "periodic 3,25 after the 3,6: {late:?}"
    );
    // A one-shot still answers while periodic reporting is off.
    let (status, tm) = one_shot(&mut obc).await;
    check_tm_counters(&status, &tm);
    ipu.shutdown();
    ipu.stopped().await;
}

//! On-board storage and retrieval, ST[15] (ICD section 3.10), and the client's resume after a
//! lost link (issue 16): a retrieval replays the stored TM octet for octet, by sequence-count
//! range and by time span; the store keeps its newest packets within its bound and counts what it
//! dropped; and a client whose link is reset mid-processing 20 times recovers every completion
//! from the store, none duplicated.

mod common;

use std::time::Duration;

use common::*;
use ipu_client::{IpuClient, Outcome, ProcessRequest, Resume};
use pus::failure::FailureNotice;
use pus::ids::{MessageType, PACKET_STORE_ID};
use pus::packet::RequestId;
use pus::tc::{TcBuilder, Telecommand};
use pus::time::CucTime;
use pus::tm::{ParsedTm, RetrievalReport, TmReport, parse_tm};
use transport::client::{ClientConfig, SpwClient};

/// A raw client on one link: every TM it reads, as bytes and parsed.
struct Raw {
    spw: SpwClient,
    seq: u16,
}

impl Raw {
    async fn connect(addr: std::net::SocketAddr) -> Self {
        let spw = SpwClient::connect(addr, ClientConfig::default())
            .await
            .expect("link connects");
        Self { spw, seq: 0 }
    }

    /// Sends `command` and reads every TM up to its completion (1,7 or 1,2), in order.
    async fn run(&mut self, command: &Telecommand) -> Vec<(Vec<u8>, ParsedTm)> {
        let packet = TcBuilder::new(self.seq, 1).build(command).unwrap();
        self.seq += 1;
        let request_id = RequestId([packet[0], packet[1], packet[2], packet[3]]);
        self.spw.send_packet(&packet).await.unwrap();
        let mut tms = Vec::new();
        loop {
            let bytes = tokio::time::timeout(WAIT, self.spw.recv_packet())
                .await
                .expect("TM within the wait")
                .expect("link up")
                .to_vec();
            let tm = parse_tm(&bytes).expect("valid TM");
            let end = matches!(
                tm.report,
                TmReport::CompletionSuccess { request_id: r }
                | TmReport::AcceptanceFailure { request_id: r, .. } if r == request_id
            );
            tms.push((bytes, tm));
            if end {
                return tms;
            }
        }
    }
}

fn seq_of(tms: &[(Vec<u8>, ParsedTm)], i: usize) -> u16 {
    tms[i].1.header.sequence_count
}

fn time_of(tms: &[(Vec<u8>, ParsedTm)], i: usize) -> CucTime {
    tms[i].1.header.time
}

/// The IPU sent nothing this client did not get: the counts follow each other.
fn assert_contiguous(tms: &[(Vec<u8>, ParsedTm)]) {
    for i in 1..tms.len() {
        assert_eq!(
            seq_of(tms, i),
            (seq_of(tms, i - 1) + 1) & 0x3FFF,
            "{:?}",
            types(tms)
        );
    }
}

fn types(tms: &[(Vec<u8>, ParsedTm)]) -> Vec<MessageType> {
    tms.iter().map(|(_, tm)| tm.header.message_type).collect()
}

fn retrieval_report(tms: &[(Vec<u8>, ParsedTm)]) -> RetrievalReport {
    match tms[tms.len() - 2].1.report {
        TmReport::Retrieval(r) => r,
        ref other => panic!("15,129 before the 1,7 expected: {other:?}"),
    }
}

#[tokio::test]
async fn a_retrieval_replays_the_stored_tm_octet_for_octet_by_count_range_and_by_time() {
    let ipu = start_ipu().await;
    let mut obc = Raw::connect(ipu.addrs.nominal).await;
    // Every TM the IPU sent this client, as sent (the link-up event and the first ping's TM).
    let mut originals = Vec::new();
    for _ in 0..5 {
        originals.extend(obc.run(&Telecommand::Ping).await);
    }
    assert!(originals.len() >= 15, "{:?}", types(&originals));
    assert_contiguous(&originals);
    // A range of seven packets in the middle.
    let (first, last) = (seq_of(&originals, 2), seq_of(&originals, 8));
    let got = obc
        .run(&Telecommand::RetrieveBySequence {
            store_id: PACKET_STORE_ID,
            first,
            last,
        })
        .await;
    assert_eq!(got.len(), 1 + 7 + 2, "{:?}", types(&got));
    assert_eq!(
        got[0].1.header.message_type,
        MessageType::ACCEPTANCE_SUCCESS
    );
    for (replayed, original) in got[1..8].iter().zip(&originals[2..=8]) {
        assert_eq!(replayed.0, original.0, "replayed octet for octet");
    }
    let report = retrieval_report(&got);
    let newest = seq_of(&originals, originals.len() - 1);
    assert_eq!(report.store_id, PACKET_STORE_ID);
    assert_eq!(report.replayed, 7);
    assert_eq!(
        report.newest, newest,
        "the retrieval's own 1,1 is not in it"
    );
    assert!(usize::from(report.stored) >= originals.len());
    assert_eq!(report.dropped, 0);
    // The retrieval's own 1,1, 15,129 and 1,7 were stored; the replays were not, and took no
    // new sequence count.
    assert_eq!(got[0].1.header.sequence_count, (newest + 1) & 0x3FFF);
    assert_eq!(got[8].1.header.sequence_count, (newest + 2) & 0x3FFF);
    originals.push(got[0].clone());
    originals.extend(got[8..].iter().cloned());

    // By time: the packets stamped from the fourth to the sixth original, both ends included.
    let (start, end) = (time_of(&originals, 3), time_of(&originals, 5));
    let expected: Vec<_> = originals
        .iter()
        .filter(|(_, tm)| (start..=end).contains(&tm.header.time))
        .map(|(bytes, _)| bytes.clone())
        .collect();
    assert!(expected.len() >= 3);
    let got = obc
        .run(&Telecommand::RetrieveByTime {
            store_id: PACKET_STORE_ID,
            start,
            end,
        })
        .await;
    let replayed: Vec<_> = got[1..got.len() - 2]
        .iter()
        .map(|(b, _)| b.clone())
        .collect();
    assert_eq!(replayed, expected);
    assert_eq!(usize::from(retrieval_report(&got).replayed), expected.len());

    // Malformed requests are refused at acceptance with the offset of the field at fault.
    let refusals = [
        (
            Telecommand::RetrieveBySequence {
                store_id: 2,
                first: 0,
                last: 1,
            },
            0,
        ),
        (
            Telecommand::RetrieveBySequence {
                store_id: PACKET_STORE_ID,
                first: 10,
                last: 10 + 8192,
            },
            4,
        ),
        (
            Telecommand::RetrieveBySequence {
                store_id: PACKET_STORE_ID,
                first: 0x4000,
                last: 0x4001,
            },
            2,
        ),
        (
            Telecommand::RetrieveByTime {
                store_id: PACKET_STORE_ID,
                start: end,
                end: CucTime::new(0, 0),
            },
            8,
        ),
    ];
    for (command, offset) in refusals {
        let got = obc.run(&command).await;
        assert_eq!(got.len(), 1, "the 1,2 alone: {:?}", types(&got));
        assert!(
            matches!(
                got[0].1.report,
                TmReport::AcceptanceFailure {
                    notice: FailureNotice::InvalidApplicationData { offset: o },
                    ..
                } if o == offset
            ),
            "{command:?}: {:?}",
            got[0].1.report
        );
    }
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn the_store_keeps_its_newest_packets_within_its_bound_and_counts_those_dropped() {
    let mut config = quiet_config();
    config.packet_store.max_packets = 8;
    let ipu = start_ipu_with(config).await;
    let mut obc = Raw::connect(ipu.addrs.nominal).await;
    let mut originals = Vec::new();
    for _ in 0..6 {
        originals.extend(obc.run(&Telecommand::Ping).await);
    }
    assert_contiguous(&originals);
    let sent = originals.len();
    // Everything newer than a count long gone: only the eight newest are left.
    let newest = seq_of(&originals, sent - 1);
    let got = obc
        .run(&Telecommand::RetrieveBySequence {
            store_id: PACKET_STORE_ID,
            first: newest.wrapping_sub(100) & 0x3FFF,
            last: newest,
        })
        .await;
    // The retrieval's 1,1 was stored (dropping one more) after the selection was taken.
    let replayed: Vec<_> = got[1..got.len() - 2]
        .iter()
        .map(|(b, _)| b.clone())
        .collect();
    let expected: Vec<_> = originals[sent - 8..]
        .iter()
        .map(|(b, _)| b.clone())
        .collect();
    assert_eq!(replayed, expected);
    let report = retrieval_report(&got);
    assert_eq!((report.replayed, report.stored), (8, 8));
    assert_eq!(report.oldest, seq_of(&originals, sent - 8));
    assert_eq!(u64::from(report.dropped), sent as u64 - 8);
    // HK counts the same (its own 1,1 was stored before the report was made).
    let got = obc
        .run(&Telecommand::HkOneShot {
            structure_ids: vec![1],
        })
        .await;
    let status = got
        .iter()
        .find_map(|(_, tm)| match tm.report {
            TmReport::Housekeeping(s) => Some(s),
            _ => None,
        })
        .expect("a 3,25");
    assert_eq!(status.tm_stored, 8);
    // Stored since the selection, each dropping the oldest: the retrieval's 1,1, 15,129 and
    // 1,7, and the HK request's 1,1.
    assert_eq!(u64::from(status.tm_store_dropped), sent as u64 - 8 + 4);
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn twenty_resets_mid_processing_lose_no_completion_and_duplicate_none() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let image = lambert_sphere(200, 200, 100.0, 100.0, 40.0, sun_at(30.0, 0.0), 200.0);
    obc.upload_image(1, &image).await.unwrap();
    let mut resume = Resume::to(vec![ipu.addrs.nominal, ipu.addrs.redundant]);
    resume.give_up_after = Duration::from_secs(20);
    obc.set_resume(Some(resume));
    const RESETS: u32 = 20;
    for round in 0..RESETS {
        // The link is cut when the request starts: its 1,3 and everything after it is lost on
        // this connection and must come from the packet store.
        obc.cut_link_when(|tm| tm.header.message_type == MessageType::START_SUCCESS);
        let sun = sun_f32(sun_at(30.0, 0.0));
        let result = obc
            .process(ProcessRequest::clamb(1, sun))
            .await
            .unwrap_or_else(|e| panic!("round {round}: {e}"));
        assert!(matches!(result.report, TmReport::Clamb(_)), "round {round}");
        let v = &result.verification;
        assert_eq!(v.outcome, Outcome::Completed, "round {round}");
        let kinds: Vec<_> = v.steps.iter().map(|tm| tm.header.message_type).collect();
        assert_eq!(
            kinds,
            [
                MessageType::ACCEPTANCE_SUCCESS,
                MessageType::START_SUCCESS,
                MessageType::COMPLETION_SUCCESS
            ],
            "round {round}: each report exactly once"
        );
        assert_eq!(v.reports.len(), 1, "round {round}: one 220,1");
    }
    let stats = obc.resume_stats();
    println!("{RESETS} resets: {stats:?}");
    assert_eq!(stats.reconnects, RESETS);
    assert!(stats.retrievals >= RESETS);
    // Each cut lost at least the 1,3, which came back from the store.
    assert!(stats.recovered >= u64::from(RESETS), "{stats:?}");
    // Nothing that belongs to a request comes again: no report came twice (what a marker
    // sent now finds before it, retrievals' replays included).
    let left = until_marker(&mut obc).await;
    assert!(
        !left.iter().any(|tm| matches!(
            tm.report,
            TmReport::Clamb(_)
                | TmReport::AcceptanceSuccess { .. }
                | TmReport::StartSuccess { .. }
                | TmReport::CompletionSuccess { .. }
        )),
        "{left:?}"
    );
    obc.close().await;
    ipu.shutdown();
    ipu.stopped().await;
}

/// The client with no resume configured keeps its old behaviour: a lost link ends the wait.
#[tokio::test]
async fn without_resume_a_reset_link_ends_the_wait_with_closed() {
    let ipu = start_ipu().await;
    let mut obc: IpuClient = nominal(&ipu).await;
    obc.reset_link().await;
    let err = obc.execute(&Telecommand::Ping, WAIT).await.unwrap_err();
    assert!(matches!(err, ipu_client::ClientError::Closed), "{err}");
    ipu.shutdown();
    ipu.stopped().await;
}

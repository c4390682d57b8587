//! Byte-exact golden packets for every TC and TM type. The expected bytes were written from the
//! ICD field by field, with the CRC from Python's `binascii.crc_hqx(packet, 0xFFFF)`, which is
//! CRC-16/CCITT-FALSE and independent of this crate.

use pus::events::Event;
use pus::failure::{BusyResource, FailureNotice};
use pus::hk::{IpuStatus, Link, Mode};
use pus::ids::{Algorithm, FailureCode, Target};
use pus::packet::RequestId;
use pus::params::{ParamId, ParamValue};
use pus::tc::{PartKind, TcBuilder, Telecommand, parse_tc};
use pus::time::CucTime;
use pus::tm::{
    ClambReport, CobReport, KltFeature, KltReport, RetrievalReport, TmCounters, TmMessage,
    TmReport, TransferState, UplinkStatusReport, Validity, parse_tm,
};

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).expect("hex"))
        .collect()
}

#[test]
fn golden_telecommands() {
    // Image record header (8-bit, 2 x 1, CUC 0x000F4240.8000) and one pixel.
    let time_part = {
        let mut d = hex("000000020001");
        d.extend_from_slice(&CucTime::new(0x000F_4240, 0x8000).t_field());
        d.push(0xAA);
        d
    };
    let cases: Vec<(u16, Telecommand, &str)> = vec![
        (1, Telecommand::Ping, "1865c00100062f11010042df6a"),
        (
            2,
            Telecommand::HkEnablePeriodic {
                structure_ids: vec![1],
            },
            "1865c002000a2f03050042000100019663",
        ),
        (
            3,
            Telecommand::HkDisablePeriodic {
                structure_ids: vec![1],
            },
            "1865c003000a2f03060042000100014d94",
        ),
        (
            4,
            Telecommand::HkOneShot {
                structure_ids: vec![1],
            },
            "1865c004000a2f031b00420001000198ae",
        ),
        (
            5,
            Telecommand::ProcessImage {
                image_id: 7,
                algorithm: Algorithm::Clamb,
                target: Target::Didymos,
                sun: [0.6, 0.0, 0.8],
                reference_image_id: 0,
            },
            "1865c005001a2f080100420001000701003f19999a000000003f4ccccd0000b3b5",
        ),
        (
            6,
            Telecommand::AbortProcessing,
            "1865c00600082f080100420002383a",
        ),
        (
            7,
            Telecommand::DeleteImage { image_id: 7 },
            "1865c007000a2f0801004200030007810d",
        ),
        (
            8,
            Telecommand::LargeUplinkPart {
                kind: PartKind::First,
                transaction_id: 7,
                part_seq: 1,
                data: time_part,
            },
            "1865c00800172f0d09004200070001000000020001000f42408000aa25d8",
        ),
        (
            9,
            Telecommand::LargeUplinkPart {
                kind: PartKind::Intermediate,
                transaction_id: 7,
                part_seq: 2,
                data: vec![0xBB],
            },
            "1865c009000b2f0d0a004200070002bb5206",
        ),
        (
            10,
            Telecommand::LargeUplinkPart {
                kind: PartKind::Last,
                transaction_id: 7,
                part_seq: 3,
                data: vec![0xCC],
            },
            "1865c00a000b2f0d0b004200070003cce731",
        ),
        (
            11,
            Telecommand::ReportParameters {
                ids: vec![ParamId::BrightPixelThreshold, ParamId::FieldOfView],
            },
            "1865c00b000c2f140100420002000100091ec4",
        ),
        (
            12,
            Telecommand::SetParameters {
                values: vec![
                    (ParamId::Binning, ParamValue::U8(2)),
                    (ParamId::MorphologicalOpening, ParamValue::Bool(true)),
                ],
            },
            "1865c00c000e2f140300420002000502000601c722",
        ),
        (
            13,
            Telecommand::UplinkStatus { transaction_id: 7 },
            "1865c00d00082f0d8000420007589b",
        ),
        (
            14,
            Telecommand::RetrieveByTime {
                store_id: 1,
                start: CucTime::new(0x000F_4240, 0x8000),
                end: CucTime::new(0x000F_4250, 0),
            },
            "1865c00e00142f0f0900420001000f42408000000f4250000064ff",
        ),
        (
            15,
            // A range across the wrap of the 14-bit count: 0x3FF0 ..= 0x0010.
            Telecommand::RetrieveBySequence {
                store_id: 1,
                first: 0x3FF0,
                last: 0x0010,
            },
            "1865c00f000c2f0f80004200013ff00010994d",
        ),
    ];
    for mt in pus::ids::MessageType::TELECOMMANDS {
        assert!(
            cases.iter().any(|(_, c, _)| c.message_type() == mt),
            "no golden packet for {mt}"
        );
    }
    for (seq, command, expected) in cases {
        let bytes = TcBuilder::new(seq, 0x42).build(&command).expect("build");
        assert_eq!(bytes, hex(expected), "{command:?}");
        let parsed = parse_tc(&bytes).expect("parse");
        assert_eq!(parsed.command, command);
        assert_eq!(parsed.header.sequence_count, seq);
        assert_eq!(parsed.header.source_id, 0x42);
        assert_eq!(parsed.header.request_id.0, bytes[..4]);
        assert_eq!(parsed.header.message_type, command.message_type());
    }
}

#[test]
fn golden_telemetry() {
    let rid = RequestId([0x18, 0x65, 0xC0, 0x05]);
    let t = CucTime::new(0x000F_4240, 0x8000);
    let status = IpuStatus {
        mode: Mode::Processing,
        active_link: Link::Redundant,
        images_stored: 3,
        transfers_in_progress: 1,
        tcs_accepted: 4,
        tcs_rejected: 5,
        tms_sent: 6,
        requests_done: 7,
        requests_failed: 8,
        last_processing_time_us: 9,
        eep_count: 10,
        framing_errors: 11,
        packets_discarded: 12,
        link_switches: 13,
        uptime_s: 14,
        connections_refused: 15,
        tm_stored: 16,
        tm_store_dropped: 17,
    };
    let cases: Vec<(u16, TmReport, &str)> = vec![
        (
            0x42,
            TmReport::AcceptanceSuccess { request_id: rid },
            "0865c0000013200101000000421e000f424080001865c005fa07",
        ),
        (
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice: FailureNotice::CrcError {
                    received: 0xABCD,
                    computed: 0x1234,
                },
            },
            "0865c0000019200102000000421e000f424080001865c0050003abcd12342d53",
        ),
        (
            0x42,
            TmReport::StartSuccess { request_id: rid },
            "0865c0000013200103000000421e000f424080001865c005ba6e",
        ),
        (
            0x42,
            TmReport::StartFailure {
                request_id: rid,
                notice: FailureNotice::Busy {
                    resource: BusyResource::ImageStore,
                },
            },
            "0865c0000016200104000000421e000f424080001865c0050006026b79",
        ),
        (
            0x42,
            TmReport::CompletionSuccess { request_id: rid },
            "0865c0000013200107000000421e000f424080001865c0053abc",
        ),
        (
            0x42,
            TmReport::CompletionFailure {
                request_id: rid,
                notice: FailureNotice::DeadlineExceeded {
                    deadline_ms: 48_000,
                },
            },
            "0865c0000019200108000000421e000f424080001865c00500210000bb803401",
        ),
        (
            0,
            TmReport::Housekeeping(status),
            "0865c000004d200319000000001e000f424080000001010103010000000400000005000000060000000700000008000000090000000a0000000b0000000c0000000d0000000e0000000f0000001000000011db66",
        ),
        (
            0,
            TmReport::Event(Event::ImageStored {
                image_id: 7,
                width: 1020,
                height: 1020,
            }),
            "0865c0000017200501000000001e000f424080000013000703fc03fcd737",
        ),
        (
            0,
            TmReport::Event(Event::EepReceived {
                link: Link::Redundant,
            }),
            "0865c0000012200502000000001e000f424080000004018082",
        ),
        (
            0,
            TmReport::Event(Event::LinkSwitch {
                from: Link::Nominal,
                to: Link::Redundant,
            }),
            "0865c0000013200503000000001e000f4240800000030001c333",
        ),
        (
            0,
            TmReport::Event(Event::DeadlineExceeded {
                image_id: 7,
                deadline_ms: 48_000,
            }),
            "0865c0000017200504000000001e000f42408000001100070000bb8071fb",
        ),
        (
            0x42,
            TmReport::LargeUplinkAbort {
                transaction_id: 7,
                reason: FailureCode::PartOutOfSequence,
            },
            "0865c0000013200d10000000421e000f42408000000700119a3f",
        ),
        (
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice: FailureNotice::SourceNotAllowed { source_id: 0x42 },
            },
            "0865c0000017200102000000421e000f424080001865c005010500425d6c",
        ),
        (
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice: FailureNotice::ShuttingDown,
            },
            "0865c0000015200102000000421e000f424080001865c0050106031e",
        ),
        (
            0x42,
            TmReport::CompletionFailure {
                request_id: rid,
                notice: FailureNotice::ReportTooLarge {
                    service: 20,
                    subtype: 2,
                    len: 65_548,
                },
            },
            "0865c000001b200108000000421e000f424080001865c005010714020001000c0132",
        ),
        (
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice: FailureNotice::ImageTooLarge {
                    image_id: 7,
                    width: 65_535,
                    height: 128,
                },
            },
            "0865c000001b200102000000421e000f424080001865c00501080007ffff00809162",
        ),
        (
            0,
            TmReport::Event(Event::SecondConnectionRefused {
                link: Link::Nominal,
                suppressed: 199,
            }),
            "0865c0000016200502000000001e000f42408000000600000000c7a7f9",
        ),
        (
            0x42,
            TmReport::UplinkStatus(UplinkStatusReport {
                transaction_id: 7,
                state: TransferState::InProgress,
                last_part: 2,
                received: 100,
                declared: 212,
                reason: None,
            }),
            "0865c000001e200d81000000421e000f42408000000701000200000064000000d400001b0b",
        ),
        (
            0x42,
            TmReport::Retrieval(RetrievalReport {
                store_id: 1,
                replayed: 3,
                stored: 40,
                oldest: 0x3FF0,
                newest: 0x0017,
                dropped: 5,
            }),
            "0865c000001d200f81000000421e000f424080000001000300283ff0001700000005e1fb",
        ),
        (
            0x42,
            TmReport::AliveReport,
            "0865c000000f201102000000421e000f424080006bd2",
        ),
        (
            0x42,
            TmReport::ParameterReport(vec![
                (ParamId::BrightPixelThreshold, ParamValue::U16(20)),
                (ParamId::FieldOfView, ParamValue::F32(5.5)),
            ]),
            "0865c000001b201402000000421e000f42408000000200010014000940b000004088",
        ),
        (
            0x42,
            TmReport::Clamb(ClambReport {
                image_id: 7,
                validity: Validity::CENTRE_VALID
                    .union(Validity::RADIUS_VALID)
                    .union(Validity::RANGE_VALID),
                centre: [510.25, 400.5],
                radius: 60.0,
                coarse_radius: 58.5,
                apparent_range_m: 12_000.0,
                peak_correlation: 0.875,
                processing_time_us: 1_234_567,
                centre_sigma: [0.25, 0.5],
                range_sigma_m: 30.0,
                limb_rms_px: 0.125,
                limb_coverage: 0.75,
            }),
            // Revision 1.1: the five quality f32 after the processing time.
            "0865c000004320dc01000000421e000f424080000007000743ff200043c8400042700000426a0000463b80003f6000000012d6873e8000003f00000041f000003e0000003f400000e4ba",
        ),
        (
            0x42,
            TmReport::CentreOfBrightness(CobReport {
                image_id: 7,
                validity: Validity::CENTRE_VALID.union(Validity::OTHER_BODY_MASKED),
                centre: [510.25, 400.5],
                lit_pixels: 3000,
                masked_pixels: 150,
                processing_time_us: 2500,
            }),
            "0865c000002720dc02000000421e000f424080000007004143ff200043c8400000000bb800000096000009c4ad2f",
        ),
        (
            0x42,
            TmReport::Klt(KltReport {
                image_id: 8,
                reference_image_id: 7,
                validity: Validity::CENTRE_VALID,
                features: vec![
                    KltFeature {
                        x_ref: 1.0,
                        y_ref: 2.0,
                        x: 3.0,
                        y: 4.0,
                        quality: 0.5,
                    },
                    KltFeature {
                        x_ref: 10.0,
                        y_ref: 20.0,
                        x: 30.0,
                        y: 40.0,
                        quality: 0.25,
                    },
                ],
                processing_time_us: 999,
            }),
            "0865c000004320dc03000000421e000f4240800000080007000100023f8000004000000040400000408000003f0000004120000041a0000041f00000422000003e800000000003e7c473",
        ),
    ];
    let mut seen = Vec::new();
    for (destination_id, report, expected) in cases {
        let msg = TmMessage {
            destination_id,
            report: report.clone(),
        };
        let bytes = msg.to_vec(&TmCounters::new(), t).expect("build");
        assert_eq!(bytes, hex(expected), "{report:?}");
        // Same bytes through the caller-buffer path.
        let mut buf = [0u8; 256];
        let n = msg.write(&TmCounters::new(), t, &mut buf).expect("write");
        assert_eq!(&buf[..n], &bytes[..]);
        let parsed = parse_tm(&bytes).expect("parse");
        assert_eq!(parsed.report, report);
        assert_eq!(parsed.header.destination_id, destination_id);
        assert_eq!(parsed.header.time, t);
        seen.push(report.message_type());
    }
    for mt in pus::ids::MessageType::TELEMETRY {
        assert!(seen.contains(&mt), "no golden packet for {mt}");
    }
}

/// A revision 1.0 220,1 (32 bytes of source data, without the quality fields) still decodes:
/// ground archives from before revision 1.1 replay, their quality fields NaN ("not computed").
#[test]
fn clamb_report_of_revision_1_0_decodes_without_quality() {
    let bytes = hex(
        "0865c000002f20dc01000000421e000f424080000007000743ff200043c8400042700000426a0000463b80003f6000000012d687f002",
    );
    let TmReport::Clamb(c) = parse_tm(&bytes).expect("parse").report else {
        panic!("not a CLAMB report")
    };
    assert_eq!((c.image_id, c.centre, c.radius), (7, [510.25, 400.5], 60.0));
    assert_eq!(
        (c.apparent_range_m, c.processing_time_us),
        (12_000.0, 1_234_567)
    );
    let quality = [
        c.centre_sigma[0],
        c.centre_sigma[1],
        c.range_sigma_m,
        c.limb_rms_px,
        c.limb_coverage,
    ];
    assert!(quality.iter().all(|v| v.is_nan()), "{quality:?}");
}

#[test]
fn counters_advance_per_type_and_wrap() {
    let counters = TmCounters::starting_at(0x3FFE);
    let t = CucTime::default();
    let ping = TmMessage::unsolicited(TmReport::AliveReport);
    let hk_like = TmMessage::unsolicited(TmReport::Event(Event::ServiceStarted));
    let a = parse_tm(&ping.to_vec(&counters, t).unwrap())
        .unwrap()
        .header;
    let b = parse_tm(&hk_like.to_vec(&counters, t).unwrap())
        .unwrap()
        .header;
    let c = parse_tm(&ping.to_vec(&counters, t).unwrap())
        .unwrap()
        .header;
    assert_eq!((a.sequence_count, a.message_counter), (0x3FFE, 0));
    assert_eq!((b.sequence_count, b.message_counter), (0x3FFF, 0));
    assert_eq!((c.sequence_count, c.message_counter), (0, 1));
    // A buffer too small leaves the counters untouched.
    let mut small = [0u8; 10];
    assert!(ping.write(&counters, t, &mut small).is_err());
    let d = parse_tm(&ping.to_vec(&counters, t).unwrap())
        .unwrap()
        .header;
    assert_eq!((d.sequence_count, d.message_counter), (1, 2));
}

#[test]
fn counters_are_shared_across_threads() {
    let counters = std::sync::Arc::new(TmCounters::new());
    let handles: Vec<_> = (0..4)
        .map(|_| {
            let c = counters.clone();
            std::thread::spawn(move || {
                (0..1000)
                    .map(|_| c.next(pus::ids::MessageType::HK_REPORT))
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    let mut all: Vec<(u16, u16)> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    all.sort();
    all.dedup();
    assert_eq!(
        all.len(),
        4000,
        "every (sequence, counter) pair handed out once"
    );
}

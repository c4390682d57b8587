//! Property tests: round trips of every TC and TM through bytes, arbitrary bytes never panic any
//! reader, every single-bit corruption of a TC is rejected, and the reassembler rebuilds any
//! record from any in-order split and never completes a broken transfer.

use proptest::prelude::*;

use pus::events::{Event, FramingReason};
use pus::failure::{BusyResource, FailureNotice};
use pus::hk::{IpuStatus, Link, Mode};
use pus::ids::{Algorithm, FailureCode, MAX_RETRIEVAL_SPAN, MessageType, PACKET_STORE_ID, Target};
use pus::image_record::{ImageRecord, ImageRecordHeader, PixelFormat, split_into_parts};
use pus::packet::RequestId;
use pus::params::{PARAMETER_TABLE, ParamType, ParamValue};
use pus::reassembly::{PartOutcome, Reassembler, ReassemblyConfig};
use pus::tc::{AckFlags, PartKind, TcBuilder, Telecommand, parse_tc};
use pus::time::CucTime;
use pus::tm::{
    ClambReport, CobReport, KltFeature, KltReport, RetrievalReport, TmCounters, TmMessage,
    TmReport, TransferState, UplinkStatusReport, Validity, parse_tm,
};

fn param_value() -> impl Strategy<Value = (pus::params::ParamId, ParamValue)> {
    (0..PARAMETER_TABLE.len(), 0.0f64..=1.0).prop_map(|(i, t)| {
        let d = &PARAMETER_TABLE[i];
        let x = d.min + t * (d.max - d.min);
        let v = match d.param_type {
            ParamType::Bool => ParamValue::Bool(t >= 0.5),
            ParamType::U8 => ParamValue::U8(x.round() as u8),
            ParamType::U16 => ParamValue::U16(x.round() as u16),
            ParamType::U32 => ParamValue::U32(x.round() as u32),
            // The f32 nearest each bound of the table lies inside it.
            ParamType::F32 => ParamValue::F32((x as f32).clamp(d.min as f32, d.max as f32)),
        };
        (d.id, v)
    })
}

fn telecommand() -> impl Strategy<Value = Telecommand> {
    let ids = prop::collection::vec(Just(1u16), 1..4);
    let sun = (-1.0f32..1.0, -1.0f32..1.0, 0.1f32..1.0).prop_map(|(x, y, z)| {
        let n = (x * x + y * y + z * z).sqrt();
        [x / n, y / n, z / n]
    });
    prop_oneof![
        Just(Telecommand::Ping),
        ids.clone()
            .prop_map(|structure_ids| Telecommand::HkEnablePeriodic { structure_ids }),
        ids.clone()
            .prop_map(|structure_ids| Telecommand::HkDisablePeriodic { structure_ids }),
        ids.prop_map(|structure_ids| Telecommand::HkOneShot { structure_ids }),
        (any::<u16>(), 1u8..=3, 0u8..=1, sun, any::<u16>()).prop_filter_map(
            "KLT needs another image",
            |(image_id, a, t, sun, r)| {
                let algorithm = Algorithm::from_value(a)?;
                let reference_image_id = if algorithm == Algorithm::Klt { r } else { 0 };
                (algorithm != Algorithm::Klt || r != image_id).then_some(
                    Telecommand::ProcessImage {
                        image_id,
                        algorithm,
                        target: Target::from_value(t)?,
                        sun,
                        reference_image_id,
                    },
                )
            }
        ),
        Just(Telecommand::AbortProcessing),
        any::<u16>().prop_map(|image_id| Telecommand::DeleteImage { image_id }),
        (
            0usize..3,
            any::<u16>(),
            any::<u16>(),
            prop::collection::vec(any::<u8>(), 1..300)
        )
            .prop_map(|(k, transaction_id, part_seq, data)| {
                let kind = [PartKind::First, PartKind::Intermediate, PartKind::Last][k];
                Telecommand::LargeUplinkPart {
                    kind,
                    transaction_id,
                    part_seq,
                    data,
                }
            }),
        prop::collection::vec(0..PARAMETER_TABLE.len(), 1..20).prop_map(|ix| {
            Telecommand::ReportParameters {
                ids: ix.into_iter().map(|i| PARAMETER_TABLE[i].id).collect(),
            }
        }),
        prop::collection::vec(param_value(), 1..20)
            .prop_map(|values| Telecommand::SetParameters { values }),
        any::<u16>().prop_map(|transaction_id| Telecommand::UplinkStatus { transaction_id }),
        (any::<[u32; 2]>(), any::<[u16; 2]>()).prop_map(|(c, f)| {
            let (a, b) = (CucTime::new(c[0], f[0]), CucTime::new(c[1], f[1]));
            Telecommand::RetrieveByTime {
                store_id: PACKET_STORE_ID,
                start: a.min(b),
                end: a.max(b),
            }
        }),
        (0u16..=0x3FFF, 0..MAX_RETRIEVAL_SPAN).prop_map(|(first, span)| {
            Telecommand::RetrieveBySequence {
                store_id: PACKET_STORE_ID,
                first,
                last: (first + span) & 0x3FFF,
            }
        }),
    ]
}

fn notice() -> impl Strategy<Value = FailureNotice> {
    prop_oneof![
        any::<u16>().prop_map(|apid| FailureNotice::IllegalApid { apid }),
        (any::<u32>(), any::<u32>())
            .prop_map(|(declared, actual)| FailureNotice::InvalidLength { declared, actual }),
        (any::<u16>(), any::<u16>())
            .prop_map(|(received, computed)| FailureNotice::CrcError { received, computed }),
        (any::<u8>(), any::<u8>()).prop_map(|(service, subtype)| {
            FailureNotice::UnsupportedMessageType { service, subtype }
        }),
        any::<u16>().prop_map(|offset| FailureNotice::InvalidApplicationData { offset }),
        Just(FailureNotice::Busy {
            resource: BusyResource::Reassembly
        }),
        any::<u16>().prop_map(|image_id| FailureNotice::NoSuchImage { image_id }),
        (any::<u16>(), any::<u16>(), any::<u16>()).prop_map(
            |(transaction_id, expected, received)| FailureNotice::PartOutOfSequence {
                transaction_id,
                expected,
                received
            }
        ),
        any::<u16>().prop_map(|transaction_id| FailureNotice::TransferTimedOut { transaction_id }),
        any::<u16>().prop_map(|reason| FailureNotice::AlgorithmFailure { reason }),
        any::<u32>().prop_map(|deadline_ms| FailureNotice::DeadlineExceeded { deadline_ms }),
        Just(FailureNotice::Aborted),
        Just(FailureNotice::InvalidPacketHeader),
        (any::<u32>(), any::<u32>()).prop_map(|(declared, received)| {
            FailureNotice::InvalidImageRecord { declared, received }
        }),
        any::<u16>().prop_map(|id| FailureNotice::UnknownParameter { id }),
        any::<u16>().prop_map(|id| FailureNotice::ParameterOutOfRange { id }),
        any::<u16>().prop_map(|source_id| FailureNotice::SourceNotAllowed { source_id }),
        Just(FailureNotice::ShuttingDown),
        (any::<u8>(), any::<u8>(), any::<u32>()).prop_map(|(service, subtype, len)| {
            FailureNotice::ReportTooLarge {
                service,
                subtype,
                len,
            }
        }),
        any::<[u16; 3]>().prop_map(|[image_id, width, height]| FailureNotice::ImageTooLarge {
            image_id,
            width,
            height
        }),
    ]
}

fn finite() -> impl Strategy<Value = f32> {
    prop::num::f32::NORMAL | prop::num::f32::ZERO | prop::num::f32::SUBNORMAL
}

fn link() -> impl Strategy<Value = Link> {
    prop_oneof![Just(Link::Nominal), Just(Link::Redundant)]
}

fn event() -> impl Strategy<Value = Event> {
    let code = (0..FailureCode::ALL.len()).prop_map(|i| FailureCode::ALL[i]);
    prop_oneof![
        link().prop_map(|link| Event::LinkUp { link }),
        link().prop_map(|link| Event::LinkDown { link }),
        (link(), link()).prop_map(|(from, to)| Event::LinkSwitch { from, to }),
        link().prop_map(|link| Event::EepReceived { link }),
        link().prop_map(|link| Event::FramingError {
            link,
            reason: FramingReason::Oversize
        }),
        (link(), any::<u32>())
            .prop_map(|(link, suppressed)| Event::SecondConnectionRefused { link, suppressed }),
        (any::<u16>(), code.clone(), any::<u16>()).prop_map(|(image_id, code, reason)| {
            Event::ProcessingFailed {
                image_id,
                code,
                reason,
            }
        }),
        (any::<u16>(), any::<u32>()).prop_map(|(image_id, deadline_ms)| Event::DeadlineExceeded {
            image_id,
            deadline_ms
        }),
        (any::<u16>(), code).prop_map(|(transaction_id, reason)| Event::TransferAborted {
            transaction_id,
            reason
        }),
        (any::<u16>(), any::<u16>(), any::<u16>()).prop_map(|(image_id, width, height)| {
            Event::ImageStored {
                image_id,
                width,
                height,
            }
        }),
        any::<u16>().prop_map(|count| Event::ParameterChanged { count }),
        Just(Event::ServiceStarted),
    ]
}

fn tm_report() -> impl Strategy<Value = TmReport> {
    let rid = any::<[u8; 4]>().prop_map(RequestId);
    let status = (any::<bool>(), link(), any::<[u8; 2]>(), any::<[u32; 14]>()).prop_map(
        |(p, active_link, b, v)| IpuStatus {
            mode: if p { Mode::Processing } else { Mode::Idle },
            active_link,
            images_stored: b[0],
            transfers_in_progress: b[1],
            tcs_accepted: v[0],
            tcs_rejected: v[1],
            tms_sent: v[2],
            requests_done: v[3],
            requests_failed: v[4],
            last_processing_time_us: v[5],
            eep_count: v[6],
            framing_errors: v[7],
            packets_discarded: v[8],
            link_switches: v[9],
            uptime_s: v[10],
            connections_refused: v[11],
            tm_stored: v[12],
            tm_store_dropped: v[13],
        },
    );
    let feature = (finite(), finite(), finite(), finite(), finite()).prop_map(
        |(x_ref, y_ref, x, y, quality)| KltFeature {
            x_ref,
            y_ref,
            x,
            y,
            quality,
        },
    );
    prop_oneof![
        rid.clone()
            .prop_map(|request_id| TmReport::AcceptanceSuccess { request_id }),
        (rid.clone(), notice())
            .prop_map(|(request_id, notice)| TmReport::AcceptanceFailure { request_id, notice }),
        rid.clone()
            .prop_map(|request_id| TmReport::StartSuccess { request_id }),
        (rid.clone(), notice())
            .prop_map(|(request_id, notice)| TmReport::StartFailure { request_id, notice }),
        rid.clone()
            .prop_map(|request_id| TmReport::CompletionSuccess { request_id }),
        (rid, notice())
            .prop_map(|(request_id, notice)| TmReport::CompletionFailure { request_id, notice }),
        status.prop_map(TmReport::Housekeeping),
        event().prop_map(TmReport::Event),
        (any::<u16>(), 0..FailureCode::ALL.len()).prop_map(|(transaction_id, i)| {
            TmReport::LargeUplinkAbort {
                transaction_id,
                reason: FailureCode::ALL[i],
            }
        }),
        (
            any::<u16>(),
            0usize..4,
            any::<u16>(),
            any::<[u32; 2]>(),
            0..=FailureCode::ALL.len()
        )
            .prop_map(|(transaction_id, s, last_part, [received, declared], r)| {
                TmReport::UplinkStatus(UplinkStatusReport {
                    transaction_id,
                    state: [
                        TransferState::Unknown,
                        TransferState::InProgress,
                        TransferState::Stored,
                        TransferState::Aborted,
                    ][s],
                    last_part,
                    received,
                    declared,
                    reason: FailureCode::ALL.get(r).copied(),
                })
            }),
        (any::<[u16; 5]>(), any::<u32>()).prop_map(|(v, dropped)| {
            TmReport::Retrieval(RetrievalReport {
                store_id: v[0],
                replayed: v[1],
                stored: v[2],
                oldest: v[3],
                newest: v[4],
                dropped,
            })
        }),
        Just(TmReport::AliveReport),
        prop::collection::vec(param_value(), 0..20).prop_map(TmReport::ParameterReport),
        (
            any::<[u16; 2]>(),
            prop::array::uniform6(finite()),
            any::<u32>(),
            prop::array::uniform5(finite()),
        )
            .prop_map(|(a, f, t, q)| TmReport::Clamb(ClambReport {
                image_id: a[0],
                validity: Validity::from_bits_retain(a[1]),
                centre: [f[0], f[1]],
                radius: f[2],
                coarse_radius: f[3],
                apparent_range_m: f[4],
                peak_correlation: f[5],
                processing_time_us: t,
                centre_sigma: [q[0], q[1]],
                range_sigma_m: q[2],
                limb_rms_px: q[3],
                limb_coverage: q[4],
            })),
        (any::<[u16; 2]>(), finite(), finite(), any::<[u32; 3]>()).prop_map(|(a, x, y, v)| {
            TmReport::CentreOfBrightness(CobReport {
                image_id: a[0],
                validity: Validity::from_bits_retain(a[1]),
                centre: [x, y],
                lit_pixels: v[0],
                masked_pixels: v[1],
                processing_time_us: v[2],
            })
        }),
        (
            any::<[u16; 3]>(),
            prop::collection::vec(feature, 0..50),
            any::<u32>()
        )
            .prop_map(|(a, features, t)| TmReport::Klt(KltReport {
                image_id: a[0],
                reference_image_id: a[1],
                validity: Validity::from_bits_retain(a[2]),
                features,
                processing_time_us: t,
            })),
    ]
}

proptest! {
    #[test]
    fn tc_round_trip(cmd in telecommand(), seq in 0u16..=0x3FFF, src in any::<u16>(), ack in 0u8..16) {
        let mut b = TcBuilder::new(seq, src);
        b.ack = AckFlags::from_bits(ack);
        let bytes = b.build(&cmd).unwrap();
        let parsed = parse_tc(&bytes).unwrap();
        prop_assert_eq!(parsed.command, cmd);
        prop_assert_eq!(parsed.header.sequence_count, seq);
        prop_assert_eq!(parsed.header.source_id, src);
        prop_assert_eq!(parsed.header.ack.bits(), ack);
    }

    #[test]
    fn every_single_bit_flip_of_a_tc_is_rejected(cmd in telecommand(), bit in any::<prop::sample::Index>()) {
        let mut bytes = TcBuilder::new(1, 2).build(&cmd).unwrap();
        let i = bit.index(bytes.len() * 8);
        bytes[i / 8] ^= 1 << (i % 8);
        prop_assert!(parse_tc(&bytes).is_err());
    }

    #[test]
    fn tm_round_trip(report in tm_report(), dest in any::<u16>(), coarse in any::<u32>(), fine in any::<u16>()) {
        let msg = TmMessage { destination_id: dest, report };
        let time = CucTime::new(coarse, fine);
        let bytes = msg.to_vec(&TmCounters::new(), time).unwrap();
        let parsed = parse_tm(&bytes).unwrap();
        prop_assert_eq!(parsed.header.destination_id, dest);
        prop_assert_eq!(parsed.header.time, time);
        prop_assert_eq!(parsed.header.message_type, msg.report.message_type());
        prop_assert_eq!(parsed.report, msg.report);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let _ = parse_tc(&bytes);
        let _ = parse_tm(&bytes);
        let _ = ImageRecord::parse(&bytes);
        let _ = FailureNotice::decode(&bytes);
        let _ = Event::decode(&bytes);
        let _ = IpuStatus::decode(&bytes);
    }

    #[test]
    fn arbitrary_app_data_never_panics(i in 0..MessageType::TELECOMMANDS.len(), app in prop::collection::vec(any::<u8>(), 0..200)) {
        let bytes = TcBuilder::new(0, 0).build_raw(MessageType::TELECOMMANDS[i], &app).unwrap();
        if let Err(rej) = parse_tc(&bytes) {
            prop_assert!(rej.request_id.is_some());
            let _ = rej.error.notice();
        }
    }

    #[test]
    fn arbitrary_source_data_never_panics(i in 0..MessageType::TELEMETRY.len(), data in prop::collection::vec(any::<u8>(), 0..200)) {
        let _ = TmReport::decode(MessageType::TELEMETRY[i], &data);
    }

    #[test]
    fn reassembly_rebuilds_any_in_order_split(w in 4u16..40, h in 3u16..40, wide in any::<bool>(), part_len in 1usize..400, seed in any::<u8>()) {
        let header = ImageRecordHeader {
            format: if wide { PixelFormat::Gray16 } else { PixelFormat::Gray8 },
            width: w, height: h, acquisition_time: CucTime::new(5, 6),
        };
        let mut bytes = header.to_bytes().to_vec();
        bytes.extend((0..header.record_len() - 12).map(|i| (i as u8).wrapping_mul(seed)));
        // The first part must hold the header: at least 12 pixels make a record of 24 bytes or
        // more, whose first half does.
        let part_len = part_len.max(12);
        let parts = split_into_parts(3, &bytes, part_len).unwrap();
        let mut r = Reassembler::new(ReassemblyConfig::default());
        let mut done = None;
        for p in &parts {
            if let Telecommand::LargeUplinkPart { kind, transaction_id, part_seq, data } = p {
                match r.on_part(0, *kind, *transaction_id, *part_seq, data) {
                    Ok(PartOutcome::Complete { image, .. }) => done = Some(image),
                    Ok(PartOutcome::InProgress { .. }) => {}
                    Err(e) => prop_assert!(false, "{e}"),
                }
            }
        }
        prop_assert_eq!(done.map(|i| i.to_bytes()), Some(bytes));
    }

    #[test]
    fn reassembly_never_completes_a_shuffled_transfer(order in Just((0..6usize).collect::<Vec<_>>()).prop_shuffle(), drop in 0usize..7) {
        let header = ImageRecordHeader { format: PixelFormat::Gray8, width: 10, height: 10, acquisition_time: CucTime::default() };
        let mut bytes = header.to_bytes().to_vec();
        bytes.extend(0u8..100);
        let parts = split_into_parts(1, &bytes, 20).unwrap();
        prop_assert_eq!(parts.len(), 6);
        let mut r = Reassembler::new(ReassemblyConfig::default());
        let mut completed = Vec::new();
        for &i in order.iter().filter(|&&i| i != drop) {
            if let Telecommand::LargeUplinkPart { kind, transaction_id, part_seq, data } = &parts[i]
                && let Ok(PartOutcome::Complete { image, .. }) = r.on_part(0, *kind, *transaction_id, *part_seq, data)
            {
                completed.push(image.to_bytes());
            }
        }
        let in_order = order == (0..6).collect::<Vec<_>>() && drop == 6;
        prop_assert!(completed.iter().all(|c| c == &bytes), "a completed image is always the right one");
        prop_assert_eq!(completed.len(), usize::from(in_order));
    }
}

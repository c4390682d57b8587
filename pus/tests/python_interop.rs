//! Interop with an independent implementation: Python `spacepackets` (PyPI) builds TCs that `pus`
//! must accept, and parses (CRC included) every TM that `pus` emits; the script decodes the source
//! data from the ICD layouts with `struct`, and the 220,1 reports once more with `ccsdspy`.
//!
//! Runs `python3 tests/python/pus_interop.py` from the workspace root. If Python or a module is
//! missing the test fails when the `CI` environment variable is set, else it prints a loud note and
//! passes (`pip install -r tests/python/requirements.txt` to run it locally).

use std::io::Write;
use std::path::PathBuf;
use std::process::Command;

use serde_json::{Value, json};

use pus::events::Event;
use pus::failure::{BusyResource, FailureNotice};
use pus::hk::{IpuStatus, Link, Mode};
use pus::ids::{Algorithm, FailureCode, Target};
use pus::image_record::{ImageRecordHeader, PixelFormat};
use pus::packet::RequestId;
use pus::params::{PARAMETER_TABLE, ParamId, ParamValue};
use pus::tc::{MAX_TC_APP_DATA_LEN, PartKind, TcError, Telecommand, parse_tc};
use pus::time::CucTime;
use pus::tm::{
    ClambReport, CobReport, KltFeature, KltReport, MAX_KLT_FEATURES, RetrievalReport, TmCounters,
    TmMessage, TmReport, TransferState, UplinkStatusReport, Validity,
};

fn to_hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

fn from_hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).expect("hex"))
        .collect()
}

fn telemetry() -> Vec<TmMessage> {
    let rid = RequestId([0x18, 0x65, 0xC1, 0x23]);
    let notice = FailureNotice::PartOutOfSequence {
        transaction_id: 7,
        expected: 3,
        received: 5,
    };
    let status = IpuStatus {
        mode: Mode::Idle,
        active_link: Link::Nominal,
        images_stored: 4,
        transfers_in_progress: 0,
        tcs_accepted: 100,
        tcs_rejected: 3,
        tms_sent: 250,
        requests_done: 20,
        requests_failed: 1,
        last_processing_time_us: 812_345,
        eep_count: 2,
        framing_errors: 1,
        packets_discarded: 5,
        link_switches: 1,
        uptime_s: 3600,
        connections_refused: 200,
        tm_stored: 4096,
        tm_store_dropped: 70_000,
    };
    let features: Vec<KltFeature> = (0..MAX_KLT_FEATURES)
        .map(|i| {
            let f = i as f32;
            KltFeature {
                x_ref: f * 0.25,
                y_ref: -f,
                x: f + 0.5,
                y: f * 2.0,
                quality: 1.0 / (f + 1.0),
            }
        })
        .collect();
    let to = |destination_id, report| TmMessage {
        destination_id,
        report,
    };
    vec![
        to(0x42, TmReport::AcceptanceSuccess { request_id: rid }),
        to(
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice,
            },
        ),
        to(0x42, TmReport::StartSuccess { request_id: rid }),
        to(
            0x42,
            TmReport::StartFailure {
                request_id: rid,
                notice: FailureNotice::Busy {
                    resource: BusyResource::ProcessingQueue,
                },
            },
        ),
        to(0x42, TmReport::CompletionSuccess { request_id: rid }),
        to(
            0x42,
            TmReport::CompletionFailure {
                request_id: rid,
                notice: FailureNotice::Aborted,
            },
        ),
        to(0, TmReport::Housekeeping(status)),
        to(
            0,
            TmReport::Event(Event::LinkUp {
                link: Link::Nominal,
            }),
        ),
        to(
            0,
            TmReport::Event(Event::SecondConnectionRefused {
                link: Link::Redundant,
                suppressed: 199,
            }),
        ),
        to(
            0,
            TmReport::Event(Event::TransferAborted {
                transaction_id: 7,
                reason: FailureCode::TransferTimedOut,
            }),
        ),
        to(
            0,
            TmReport::Event(Event::ProcessingFailed {
                image_id: 3,
                code: FailureCode::AlgorithmFailure,
                reason: 9,
            }),
        ),
        to(
            0x42,
            TmReport::LargeUplinkAbort {
                transaction_id: 7,
                reason: FailureCode::PartOutOfSequence,
            },
        ),
        to(
            0x42,
            TmReport::AcceptanceFailure {
                request_id: rid,
                notice: FailureNotice::SourceNotAllowed { source_id: 0x42 },
            },
        ),
        to(
            0x42,
            TmReport::CompletionFailure {
                request_id: rid,
                notice: FailureNotice::ReportTooLarge {
                    service: 20,
                    subtype: 2,
                    len: 65_544,
                },
            },
        ),
        to(
            0x42,
            TmReport::UplinkStatus(UplinkStatusReport {
                transaction_id: 7,
                state: TransferState::Aborted,
                last_part: 0,
                received: 0,
                declared: 0,
                reason: Some(FailureCode::TransferTimedOut),
            }),
        ),
        to(
            0x42,
            TmReport::UplinkStatus(UplinkStatusReport {
                transaction_id: 9,
                state: TransferState::InProgress,
                last_part: 8,
                received: 522_240,
                declared: 1_040_412,
                reason: None,
            }),
        ),
        to(
            0x42,
            TmReport::Retrieval(RetrievalReport {
                store_id: 1,
                replayed: 12,
                stored: 4096,
                oldest: 0x3F00,
                newest: 0x00FF,
                dropped: 70_000,
            }),
        ),
        to(0x42, TmReport::AliveReport),
        to(
            0x42,
            TmReport::ParameterReport(PARAMETER_TABLE.iter().map(|d| (d.id, d.default)).collect()),
        ),
        to(
            0x42,
            TmReport::Clamb(ClambReport {
                image_id: 7,
                validity: Validity::from_bits_retain(0x000F),
                centre: [509.5, -3.25],
                radius: 41.37,
                coarse_radius: 39.0,
                apparent_range_m: 10_123.4,
                peak_correlation: 0.93,
                processing_time_us: 6_400_000,
                centre_sigma: [0.31, 0.27],
                range_sigma_m: 42.5,
                limb_rms_px: 0.18,
                limb_coverage: 0.82,
            }),
        ),
        // The paper chain computes no quality: NaN on the wire.
        to(
            0x42,
            TmReport::Clamb(ClambReport {
                image_id: 8,
                validity: Validity::from_bits_retain(0x0007),
                centre: [400.0, 300.5],
                radius: 60.25,
                coarse_radius: 58.0,
                apparent_range_m: 9_876.5,
                peak_correlation: 0.8,
                processing_time_us: 1_160_000,
                centre_sigma: [f32::NAN; 2],
                range_sigma_m: f32::NAN,
                limb_rms_px: f32::NAN,
                limb_coverage: f32::NAN,
            }),
        ),
        to(
            0x42,
            TmReport::CentreOfBrightness(CobReport {
                image_id: 9,
                validity: Validity::from_bits_retain(0x0041),
                centre: [100.125, 900.75],
                lit_pixels: 5000,
                masked_pixels: 321,
                processing_time_us: 12_000,
            }),
        ),
        to(
            0x42,
            TmReport::Klt(KltReport {
                image_id: 8,
                reference_image_id: 7,
                validity: Validity::from_bits_retain(0x0001),
                features,
                processing_time_us: 77,
            }),
        ),
    ]
}

fn f(v: f32) -> Value {
    json!(f64::from(v))
}

fn expected_fields(report: &TmReport) -> Value {
    let rid = |r: &RequestId| to_hex(&r.0);
    let failure = |r: &RequestId, n: &FailureNotice| {
        let mut bytes = Vec::new();
        n.write(&mut bytes);
        json!({"request_id": rid(r), "code": n.code().value(), "data": to_hex(&bytes[2..])})
    };
    match report {
        TmReport::AcceptanceSuccess { request_id }
        | TmReport::StartSuccess { request_id }
        | TmReport::CompletionSuccess { request_id } => json!({"request_id": rid(request_id)}),
        TmReport::AcceptanceFailure { request_id, notice }
        | TmReport::StartFailure { request_id, notice }
        | TmReport::CompletionFailure { request_id, notice } => failure(request_id, notice),
        TmReport::Housekeeping(s) => json!({"sid": 1, "values": [
            s.mode as u8, s.active_link as u8, s.images_stored, s.transfers_in_progress,
            s.tcs_accepted, s.tcs_rejected, s.tms_sent, s.requests_done, s.requests_failed,
            s.last_processing_time_us, s.eep_count, s.framing_errors, s.packets_discarded,
            s.link_switches, s.uptime_s, s.connections_refused, s.tm_stored,
            s.tm_store_dropped]}),
        TmReport::Event(e) => {
            let mut bytes = Vec::new();
            e.write(&mut bytes);
            json!({"event": e.id().value(), "aux": to_hex(&bytes[2..])})
        }
        TmReport::LargeUplinkAbort {
            transaction_id,
            reason,
        } => {
            json!({"transaction_id": transaction_id, "reason": reason.value()})
        }
        TmReport::UplinkStatus(u) => json!({"transaction_id": u.transaction_id,
            "state": u.state as u8, "last_part": u.last_part, "received": u.received,
            "declared": u.declared, "reason": u.reason.map_or(0, FailureCode::value)}),
        TmReport::Retrieval(r) => json!({"store_id": r.store_id, "replayed": r.replayed,
            "stored": r.stored, "oldest": r.oldest, "newest": r.newest, "dropped": r.dropped}),
        TmReport::AliveReport => json!({}),
        TmReport::ParameterReport(values) => {
            let v: Vec<Value> = values
                .iter()
                .map(|(id, v)| {
                    let x = match *v {
                        ParamValue::Bool(b) => json!(u8::from(b)),
                        ParamValue::U8(x) => json!(x),
                        ParamValue::U16(x) => json!(x),
                        ParamValue::U32(x) => json!(x),
                        ParamValue::F32(x) => f(x),
                    };
                    json!([id.value(), x])
                })
                .collect();
            json!({"values": v})
        }
        TmReport::Clamb(c) => json!({"image_id": c.image_id, "validity": c.validity.bits(),
            "floats": [f(c.centre[0]), f(c.centre[1]), f(c.radius), f(c.coarse_radius),
                       f(c.apparent_range_m), f(c.peak_correlation)],
            "time_us": c.processing_time_us,
            "quality": ([c.centre_sigma[0], c.centre_sigma[1], c.range_sigma_m, c.limb_rms_px,
                        c.limb_coverage].map(|q| if q.is_nan() { Value::Null } else { f(q) }))}),
        TmReport::CentreOfBrightness(c) => {
            json!({"image_id": c.image_id, "validity": c.validity.bits(),
            "centre": [f(c.centre[0]), f(c.centre[1])], "lit": c.lit_pixels,
            "masked": c.masked_pixels, "time_us": c.processing_time_us})
        }
        TmReport::Klt(k) => {
            json!({"image_id": k.image_id, "reference_image_id": k.reference_image_id,
            "validity": k.validity.bits(),
            "features": k.features.iter().map(|x| json!([f(x.x_ref), f(x.y_ref), f(x.x), f(x.y), f(x.quality)])).collect::<Vec<_>>(),
            "time_us": k.processing_time_us})
        }
    }
}

fn expected_command(name: &str) -> Option<Telecommand> {
    let record = {
        let h = ImageRecordHeader {
            format: PixelFormat::Gray8,
            width: 4,
            height: 2,
            acquisition_time: CucTime::new(0x000F_4240, 0x8000),
        };
        let mut r = h.to_bytes().to_vec();
        r.extend(0u8..8);
        r
    };
    let part = |kind, part_seq, data: &[u8]| Telecommand::LargeUplinkPart {
        kind,
        transaction_id: 7,
        part_seq,
        data: data.to_vec(),
    };
    let sun = [0.0, 0.6, 0.8];
    Some(match name {
        "ping" => Telecommand::Ping,
        "hk_enable" => Telecommand::HkEnablePeriodic {
            structure_ids: vec![1],
        },
        "hk_disable" => Telecommand::HkDisablePeriodic {
            structure_ids: vec![1],
        },
        "hk_one_shot" => Telecommand::HkOneShot {
            structure_ids: vec![1, 1],
        },
        "process_clamb" => Telecommand::ProcessImage {
            image_id: 7,
            algorithm: Algorithm::Clamb,
            target: Target::Didymos,
            sun,
            reference_image_id: 0,
        },
        "process_klt" => Telecommand::ProcessImage {
            image_id: 8,
            algorithm: Algorithm::Klt,
            target: Target::Dimorphos,
            sun,
            reference_image_id: 7,
        },
        "abort" => Telecommand::AbortProcessing,
        "delete" => Telecommand::DeleteImage { image_id: 7 },
        "first" => part(PartKind::First, 1, &record[..14]),
        "intermediate" => part(PartKind::Intermediate, 2, &record[14..17]),
        "last" => part(PartKind::Last, 3, &record[17..]),
        "report_params" => Telecommand::ReportParameters {
            ids: vec![ParamId::FieldOfView, ParamId::DeadlineMs],
        },
        "report_all" => Telecommand::ReportParameters {
            ids: PARAMETER_TABLE.iter().map(|d| d.id).collect(),
        },
        "set_params" => Telecommand::SetParameters {
            values: vec![
                (ParamId::Binning, ParamValue::U8(2)),
                (ParamId::DeadlineMs, ParamValue::U32(30_000)),
                (ParamId::DistortionK1, ParamValue::F32(-0.125)),
            ],
        },
        "uplink_status" => Telecommand::UplinkStatus { transaction_id: 7 },
        "retrieve_time" => Telecommand::RetrieveByTime {
            store_id: 1,
            start: CucTime::new(2_000_000_000, 0x4000),
            end: CucTime::new(2_000_000_100, 0),
        },
        "retrieve_seq" => Telecommand::RetrieveBySequence {
            store_id: 1,
            first: 0x3FF8,
            last: 0x1FF7,
        },
        "max_size" => Telecommand::LargeUplinkPart {
            kind: PartKind::Intermediate,
            transaction_id: 9,
            part_seq: 2,
            data: vec![0x5A; MAX_TC_APP_DATA_LEN - 4],
        },
        _ => return None,
    })
}

#[test]
fn python_spacepackets_interop() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let script = root.join("tests/python/pus_interop.py");
    let counters = TmCounters::starting_at(0x3FF0);
    let messages = telemetry();
    let times: Vec<CucTime> = (0..messages.len())
        .map(|i| CucTime::new(2_000_000_000 + i as u32, 0x4000))
        .collect();
    let packets: Vec<Vec<u8>> = messages
        .iter()
        .zip(&times)
        .map(|(m, t)| m.to_vec(&counters, *t).expect("build TM"))
        .collect();
    let dir = tempfile::tempdir().expect("temp dir");
    let tm_file = dir.path().join("tms.json");
    let hexes: Vec<String> = packets.iter().map(|p| to_hex(p)).collect();
    std::fs::write(&tm_file, serde_json::to_string(&hexes).unwrap()).unwrap();

    let run = Command::new("python3")
        .arg(&script)
        .arg(&tm_file)
        .current_dir(&root)
        .output();
    let missing = match &run {
        Err(e) => Some(format!("python3 could not be run: {e}")),
        Ok(o) if o.status.code() == Some(3) => {
            Some(String::from_utf8_lossy(&o.stderr).into_owned())
        }
        Ok(_) => None,
    };
    if let Some(why) = missing {
        if std::env::var_os("CI").is_some() {
            panic!("Python interop cannot run under CI: {why}");
        }
        // Written straight to stderr: the test harness captures eprintln! of passing tests.
        let _ = writeln!(
            std::io::stderr(),
            "\n!!!!! NOTE: Python interop test SKIPPED: {why}\n!!!!! run `pip install -r tests/python/requirements.txt`\n"
        );
        return;
    }
    let out = run.unwrap();
    assert!(
        out.status.success(),
        "script failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let result: Value = serde_json::from_slice(&out.stdout).expect("JSON from the script");

    // Every TM parses in Python with the header we wrote and the source data we meant.
    let tms = result["tms"].as_array().expect("tms");
    assert_eq!(tms.len(), messages.len());
    for (i, ((m, py), p)) in messages.iter().zip(tms).zip(&packets).enumerate() {
        let mt = m.report.message_type();
        let expected = json!({
            "apid": 0x065, "seq_count": (0x3FF0 + i) & 0x3FFF, "service": mt.service, "subtype": mt.subtype,
            "counter": messages[..i].iter().filter(|o| o.report.message_type() == mt).count(),
            "dest": m.destination_id, "time": times[i].as_seconds(), "len": p.len(),
            "fields": expected_fields(&m.report),
        });
        // serde_json's default float parser may be one ulp off; pass ours through it as well.
        let expected: Value = serde_json::from_str(&expected.to_string()).unwrap();
        if py != &expected {
            let keys: Vec<_> = expected.as_object().unwrap().keys().cloned().collect();
            for k in keys {
                if py[&k] != expected[&k] {
                    let (a, b) = (py[&k].to_string(), expected[&k].to_string());
                    let at = a
                        .bytes()
                        .zip(b.bytes())
                        .position(|(x, y)| x != y)
                        .unwrap_or(0);
                    let lo = at.saturating_sub(80);
                    panic!(
                        "TM {i} ({mt}) field {k}: python {} / pus {}",
                        &a[lo..(at + 80).min(a.len())],
                        &b[lo..(at + 80).min(b.len())]
                    );
                }
            }
        }
    }
    assert!(
        packets.last().map(|p| p.len()).unwrap_or(0) > 65_500,
        "a near-maximum TM is included"
    );

    // ccsdspy agrees on the 220,1 report.
    let clamb = &result["ccsdspy_220_1"][0];
    assert_eq!(clamb["image_id"], json!(7));
    assert_eq!(clamb["radius"], f(41.37));
    assert_eq!(clamb["time_us"], json!(6_400_000));
    assert_eq!(clamb["sigma_x"], f(0.31));
    assert_eq!(clamb["limb_coverage"], f(0.82));
    let paper = &result["ccsdspy_220_1"][1];
    assert_eq!(paper["image_id"], json!(8));
    assert_eq!(paper["sigma_range"], Value::Null);

    // Every TC built by Python is accepted as the command it names, or rejected as it should be.
    let tcs = result["tcs"].as_array().expect("tcs");
    let mut accepted = 0;
    for tc in tcs {
        let name = tc["name"].as_str().unwrap();
        let bytes = from_hex(tc["hex"].as_str().unwrap());
        let parsed = parse_tc(&bytes);
        match (name, expected_command(name)) {
            (_, Some(cmd)) => {
                let p = parsed.unwrap_or_else(|e| panic!("{name}: {e}"));
                assert_eq!(p.command, cmd, "{name}");
                assert_eq!(p.header.source_id, 0x42);
                accepted += 1;
            }
            ("wrong_apid", None) => assert_eq!(
                parsed.unwrap_err().error,
                TcError::IllegalApid { apid: 0x066 }
            ),
            ("unknown_type", None) => assert_eq!(
                parsed.unwrap_err().error.notice().code(),
                FailureCode::UnsupportedMessageType
            ),
            ("bad_crc", None) => assert!(matches!(parsed.unwrap_err().error, TcError::Crc { .. })),
            (other, None) => panic!("unexpected TC {other}"),
        }
    }
    assert_eq!(accepted, 18);
    assert_eq!(tcs.len(), 21);
}

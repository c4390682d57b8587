//! Cross-check against the Rust `spacepackets` 0.19 crate: its TC creator writes the same bytes
//! as [`TcBuilder`] (up to the exact maximum, where its automatic length must be bypassed), and
//! its readers accept every TM `pus` emits.

use arbitrary_int::{u11, u14};
use spacepackets::SpHeader;
use spacepackets::ecss::tc::{AckFlags, PusTcCreator, PusTcReader, PusTcSecondaryHeader};
use spacepackets::ecss::tm::PusTmReader;
use spacepackets::ecss::{CreatorConfig, MessageTypeId};

use pus::ids::{Algorithm, MessageType, Target};
use pus::params::{ParamId, ParamValue};
use pus::tc::{MAX_TC_APP_DATA_LEN, PartKind, TcBuilder, Telecommand, parse_tc};
use pus::time::CucTime;
use pus::tm::{TmCounters, TmMessage, TmReport};

fn sp_tc(seq: u16, mt: MessageType, app: &[u8]) -> Vec<u8> {
    let sph = SpHeader::new_for_unseg_tc(u11::new(0x065), u14::new(seq), 0);
    let sec = PusTcSecondaryHeader::new(
        MessageTypeId::new(mt.service, mt.subtype),
        AckFlags::ALL,
        0x42,
    );
    PusTcCreator::new(sph, sec, app, CreatorConfig::default())
        .to_vec()
        .expect("spacepackets TC")
}

#[test]
fn tc_bytes_match_spacepackets() {
    let commands = [
        Telecommand::Ping,
        Telecommand::HkOneShot {
            structure_ids: vec![1],
        },
        Telecommand::ProcessImage {
            image_id: 3,
            algorithm: Algorithm::CentreOfBrightness,
            target: Target::Dimorphos,
            sun: [0.0, 0.0, 1.0],
            reference_image_id: 0,
        },
        Telecommand::DeleteImage { image_id: 3 },
        Telecommand::LargeUplinkPart {
            kind: PartKind::Intermediate,
            transaction_id: 3,
            part_seq: 2,
            data: vec![7; 65_000],
        },
        Telecommand::SetParameters {
            values: vec![(ParamId::HkPeriodMs, ParamValue::U32(5000))],
        },
    ];
    for (seq, cmd) in commands.iter().enumerate() {
        let ours = TcBuilder::new(seq as u16, 0x42).build(cmd).unwrap();
        let mut app = Vec::new();
        cmd.write_app_data(&mut app);
        assert_eq!(
            ours,
            sp_tc(seq as u16, cmd.message_type(), &app),
            "{:?}",
            cmd.message_type()
        );
        let reader = PusTcReader::new(&ours).expect("spacepackets accepts our TC");
        assert_eq!(reader.app_data(), &app[..]);
    }
}

#[test]
fn exact_maximum_matches_spacepackets_with_manual_length() {
    let app = vec![0xA5; MAX_TC_APP_DATA_LEN];
    let ours = TcBuilder::new(1, 0x42)
        .build_raw(MessageType::LARGE_UPLINK_LAST, &app)
        .unwrap();
    // spacepackets 0.19 panics (debug) or writes a wrong length here with its automatic length;
    // with set_ccsds_len = false and the field set by hand it agrees with us.
    let sph = SpHeader::new_for_unseg_tc(u11::new(0x065), u14::new(1), 65_535);
    let sec = PusTcSecondaryHeader::new(MessageTypeId::new(13, 11), AckFlags::ALL, 0x42);
    let config = CreatorConfig {
        set_ccsds_len: false,
        ..CreatorConfig::default()
    };
    let theirs = PusTcCreator::new(sph, sec, &app, config)
        .to_vec()
        .expect("spacepackets TC");
    assert_eq!(ours.len(), 65_542);
    assert_eq!(ours, theirs);
    assert!(parse_tc(&ours).is_ok());
}

#[test]
fn spacepackets_reads_our_tm() {
    let counters = TmCounters::new();
    let reports = [
        TmReport::AliveReport,
        TmReport::LargeUplinkAbort {
            transaction_id: 4,
            reason: pus::ids::FailureCode::TransferTimedOut,
        },
        TmReport::ParameterReport(vec![(ParamId::Binning, ParamValue::U8(2))]),
    ];
    for (i, report) in reports.into_iter().enumerate() {
        let mt = report.message_type();
        let mut data = Vec::new();
        report.write_source_data(&mut data);
        let bytes = TmMessage {
            destination_id: 9,
            report,
        }
        .to_vec(&counters, CucTime::new(100, 1))
        .unwrap();
        let reader = PusTmReader::new(&bytes, 7).expect("spacepackets accepts our TM");
        assert_eq!(
            (reader.service_type_id(), reader.message_subtype_id()),
            (mt.service, mt.subtype)
        );
        assert_eq!(reader.source_data(), &data[..]);
        assert_eq!(reader.timestamp(), &CucTime::new(100, 1).with_p_field()[..]);
        assert_eq!(bytes[2..4], [0xC0, i as u8]);
    }
}

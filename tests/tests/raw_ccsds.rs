//! The raw-CCSDS ground port as a command port (`links.raw_ccsds_commanding`, docs/icd.md section
//! 1.1): an image uploaded there in large-packet parts (ST[13]), a parameter set (20,3) and a
//! CLAMB request (8,1) answered there with their verification and the 220,1, which is the one
//! the nominal link gives for the same image and on the sphere's truth. The port carries space
//! packets back to back, no SpaceWire framing.

mod common;

use common::*;
use ipu_client::ProcessRequest;
use pus::packet::RequestId;
use pus::params::{ParamId, ParamValue};
use pus::tc::{TcBuilder, Telecommand};
use pus::tm::{ParsedTm, TmReport, parse_tm};
use transport::client::RawCcsdsClient;

const SOURCE: u16 = 0x0321;

/// A ground client on the raw port: its TCs numbered from 0, every TM it has read.
struct Ground {
    port: RawCcsdsClient,
    sequence_count: u16,
}

impl Ground {
    /// Sends `tc` and reads until its completion (1,7 or 1,8); the TM to this source meanwhile.
    async fn execute(&mut self, tc: &Telecommand) -> Vec<ParsedTm> {
        let packet = TcBuilder::new(self.sequence_count, SOURCE)
            .build(tc)
            .unwrap();
        self.sequence_count += 1;
        let id = RequestId(packet[..4].try_into().unwrap());
        self.port.send_packet(packet.into()).await.unwrap();
        let mut answers = Vec::new();
        loop {
            let packet = tokio::time::timeout(WAIT, self.port.recv_packet())
                .await
                .expect("the IPU answers on the ground port")
                .unwrap()
                .expect("the port stays open");
            let tm = parse_tm(&packet).unwrap();
            if tm.header.destination_id != SOURCE {
                continue;
            }
            let end = matches!(
                tm.report,
                TmReport::CompletionSuccess { request_id } | TmReport::CompletionFailure { request_id, .. }
                    if request_id == id
            );
            let refused = matches!(tm.report, TmReport::AcceptanceFailure { request_id, .. } if request_id == id);
            answers.push(tm);
            if end || refused {
                return answers;
            }
        }
    }
}

fn completed(answers: &[ParsedTm]) -> bool {
    matches!(
        answers.last().map(|tm| &tm.report),
        Some(TmReport::CompletionSuccess { .. })
    )
}

#[tokio::test]
async fn an_image_is_uploaded_and_processed_through_the_raw_port() {
    let mut config = quiet_config();
    config.links.raw_ccsds_commanding = true;
    let ipu = start_ipu_with(config).await;
    let mut ground = Ground {
        port: RawCcsdsClient::connect(ipu.addrs.raw_ccsds.expect("the port is open"))
            .await
            .unwrap(),
        sequence_count: 0,
    };
    let (cx, cy, radius) = (250.4, 230.8, 90.0);
    let sun = sun_at(50.0, 200.0);
    let image = lambert_sphere(512, 512, cx, cy, radius, sun, 210.0);

    let parts =
        ipu_client::image_parts(4, &image, pus::time::CucTime::new(0, 0), 16 * 1024).unwrap();
    assert!(parts.len() > 2, "first, intermediate and last parts");
    for part in &parts {
        let answers = ground.execute(part).await;
        assert!(completed(&answers), "{answers:?}");
    }
    let set = Telecommand::SetParameters {
        values: vec![(ParamId::BrightPixelThreshold, ParamValue::U16(25))],
    };
    assert!(completed(&ground.execute(&set).await));
    let report = ground
        .execute(&Telecommand::ReportParameters {
            ids: vec![ParamId::BrightPixelThreshold],
        })
        .await;
    assert_eq!(
        report[1].report,
        TmReport::ParameterReport(vec![(ParamId::BrightPixelThreshold, ParamValue::U16(25))])
    );
    let request = ProcessRequest::clamb(4, sun_f32(sun));
    let answers = ground.execute(&request.telecommand()).await;
    assert!(completed(&answers), "{answers:?}");
    let types: Vec<_> = answers.iter().map(|tm| tm.header.message_type).collect();
    use pus::ids::MessageType as M;
    assert_eq!(
        types,
        [
            M::ACCEPTANCE_SUCCESS,
            M::START_SUCCESS,
            M::CLAMB_REPORT,
            M::COMPLETION_SUCCESS
        ]
    );
    let raw = clamb_report(&answers).unwrap();
    assert_eq!(raw.image_id, 4);
    // On the truth, as round_trip.rs bounds a sphere of this kind (0.5 px a side).
    assert!(
        (f64::from(raw.centre[0]) - cx).abs() < 0.5 && (f64::from(raw.centre[1]) - cy).abs() < 0.5,
        "{raw:?}"
    );

    // The same image and request over the nominal link: the same report.
    let mut obc = nominal(&ipu).await;
    obc.upload_image(5, &image).await.unwrap();
    let result = obc
        .process(ProcessRequest::clamb(5, sun_f32(sun)))
        .await
        .unwrap();
    let TmReport::Clamb(nominal) = result.report else {
        panic!("{:?}", result.report)
    };
    assert_eq!(
        (
            nominal.centre,
            nominal.radius,
            nominal.coarse_radius,
            nominal.apparent_range_m
        ),
        (
            raw.centre,
            raw.radius,
            raw.coarse_radius,
            raw.apparent_range_m
        )
    );
    assert_eq!(nominal.validity, raw.validity);
    ipu.shutdown();
    ipu.stopped().await;
}

//! A full image round trip through the IPU: upload a rendered sphere in large-packet parts over
//! the nominal link, process it with CLAMB, and check the 220,1 against the scene's truth and
//! against CLAMB run directly on the same image (the service must not change the result).

mod common;

use clamb_core::CancelToken;
use clamb_core::clamb::Clamb;
use clamb_core::config::ClambConfig;
use common::*;
use ipu_client::ProcessRequest;
use pus::ids::MessageType;
use pus::tm::TmReport;

#[tokio::test]
async fn uploaded_sphere_is_centred_and_matches_direct_processing() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;

    let (cx, cy, radius) = (431.3, 562.8, 180.0);
    let sun = sun_at(60.0, 30.0);
    let image = lambert_sphere(1020, 1020, cx, cy, radius, sun, 220.0);
    obc.upload_image(5, &image).await.expect("upload completes");
    let result = obc
        .process(ProcessRequest::clamb(5, sun_f32(sun)))
        .await
        .expect("processing completes");

    // Verification order: 1,1 then 1,3 then the 220,1 then 1,7.
    let steps: Vec<MessageType> = result
        .verification
        .steps
        .iter()
        .map(|tm| tm.header.message_type)
        .collect();
    assert_eq!(
        steps,
        [
            MessageType::ACCEPTANCE_SUCCESS,
            MessageType::START_SUCCESS,
            MessageType::COMPLETION_SUCCESS
        ]
    );
    let report_seq = result.verification.reports[0].header.sequence_count;
    let completion_seq = result.verification.steps[2].header.sequence_count;
    assert!(report_seq < completion_seq, "220,1 comes before 1,7");

    let TmReport::Clamb(report) = result.report else {
        panic!("expected a CLAMB report, got {:?}", result.report);
    };
    assert_eq!(report.image_id, 5);
    assert!(
        (f64::from(report.centre[0]) - cx).abs() < 0.5
            && (f64::from(report.centre[1]) - cy).abs() < 0.5,
        "centre {:?} vs truth ({cx}, {cy})",
        report.centre
    );
    // The default target is Didymos: the improved chain fits the limb with Didymos' outline and
    // reports the radius of its mean (volume-equivalent) size, i.e. the limb radius scaled by the
    // mean over the equatorial diameter.
    let didymos = clamb_core::config::BodyConfig::DIDYMOS;
    let expected = radius * didymos.mean_diameter_m / didymos.equatorial_diameter_m;
    assert!(
        (f64::from(report.radius) - expected).abs() < 1.0,
        "radius {} against {expected}",
        report.radius
    );

    // The same image through clamb-core directly, with the service's default configuration.
    let config = ClambConfig::default();
    let mut clamb = Clamb::new(&config, 1020, 1020).unwrap();
    let direct = clamb
        .process(
            &image,
            Some(clamb_core::Vec3::new(sun[0], sun[1], sun[2])),
            &CancelToken::new(),
        )
        .unwrap();
    assert_eq!(
        report.centre,
        [direct.centre_x as f32, direct.centre_y as f32]
    );
    assert_eq!(report.radius, direct.radius_px as f32);
    assert_eq!(report.coarse_radius, direct.coarse_radius_px as f32);
    assert_eq!(report.apparent_range_m, direct.range_m as f32);
    // Revision 1.1: the limb fit's quality, as computed. Its edge points move by parts per
    // million with the correlation seed, whose last bits depend on the FFT plan (see below).
    let q = direct
        .quality
        .expect("the improved chain's limb fit gives its quality");
    for (wire, direct) in [
        (report.centre_sigma[0], q.sigma_x_px),
        (report.centre_sigma[1], q.sigma_y_px),
        (report.range_sigma_m, q.sigma_range_m),
        (report.limb_rms_px, q.limb_rms_px),
        (report.limb_coverage, q.limb_coverage),
    ] {
        assert!(
            (f64::from(wire) - direct).abs() <= 1e-3 * direct.abs(),
            "{wire} on the wire, {direct} direct"
        );
    }
    // The score's last bits depend on FFT summation order (the service plans its own FFTs).
    assert!((f64::from(report.peak_correlation) - direct.peak_correlation).abs() < 1e-5);
    // The 220,1 carries the ICD validity bits (docs/icd.md 3.6), mapped from CLAMB's flags.
    assert_eq!(
        report.validity.contains(pus::tm::Validity::CENTRE_VALID),
        direct.valid()
    );

    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn sixteen_bit_images_and_replacement_under_the_same_id() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(45.0, 200.0);
    let eight = lambert_sphere(512, 512, 250.0, 260.0, 90.0, sun, 230.0);
    let sixteen = clamb_core::GrayImage::new(
        512,
        512,
        clamb_core::BitDepth::Sixteen,
        lambert_sphere(512, 512, 300.0, 200.0, 90.0, sun, 230.0)
            .pixels()
            .iter()
            .map(|&v| v * 257)
            .collect(),
    )
    .unwrap();
    obc.upload_image(9, &eight).await.unwrap();
    obc.upload_image(9, &sixteen).await.unwrap(); // replaces image 9
    let result = obc
        .process(ProcessRequest::clamb(9, sun_f32(sun)))
        .await
        .unwrap();
    let TmReport::Clamb(report) = result.report else {
        panic!("{:?}", result.report)
    };
    assert!(
        (report.centre[0] - 300.0).abs() < 0.5,
        "{:?}",
        report.centre
    );
    assert!(
        (report.centre[1] - 200.0).abs() < 0.5,
        "{:?}",
        report.centre
    );
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_parameter_set_mid_upload_keeps_the_transfer_and_changes_the_next_request() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(45.0, 120.0);
    let image = lambert_sphere(512, 512, 250.4, 270.7, 90.0, sun, 200.0);
    let parts =
        ipu_client::image_parts(9, &image, pus::time::CucTime::new(0, 0), 16 * 1024).unwrap();
    assert!(parts.len() >= 4, "the upload spans several parts");
    let (first, rest) = parts.split_at(parts.len() / 2);
    for part in first {
        execute_ok(&mut obc, part).await;
    }

    // Between two parts: a new transfer timeout and a new bright-pixel threshold.
    let set = pus::tc::Telecommand::SetParameters {
        values: vec![
            (
                pus::params::ParamId::TransferTimeoutMs,
                pus::params::ParamValue::U32(20_000),
            ),
            (
                pus::params::ParamId::BrightPixelThreshold,
                pus::params::ParamValue::U16(120),
            ),
        ],
    };
    execute_ok(&mut obc, &set).await;
    for part in rest {
        execute_ok(&mut obc, part).await;
    }
    let result = obc
        .process(ProcessRequest::clamb(9, sun_f32(sun)))
        .await
        .expect("the image was stored whole");
    let TmReport::Clamb(report) = result.report else {
        panic!("expected a CLAMB report, got {:?}", result.report);
    };

    let direct = |threshold: f64| {
        let config = ClambConfig {
            bright_threshold: threshold,
            ..ClambConfig::default()
        };
        Clamb::new(&config, 512, 512)
            .unwrap()
            .process(
                &image,
                Some(clamb_core::Vec3::new(sun[0], sun[1], sun[2])),
                &CancelToken::new(),
            )
            .unwrap()
    };
    let (new, old) = (
        direct(120.0),
        direct(ClambConfig::default().bright_threshold),
    );
    assert_ne!(new.coarse_radius_px, old.coarse_radius_px);
    assert_eq!(report.coarse_radius, new.coarse_radius_px as f32);
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn a_target_pole_set_by_20_3_reaches_clamb_until_it_is_zeroed() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let sun = sun_at(80.0, 30.0);
    let image = lambert_sphere(512, 512, 240.2, 260.9, 110.0, sun, 200.0);
    obc.upload_image(3, &image).await.expect("upload completes");
    let direct = |pole: Option<[f32; 3]>| {
        Clamb::new(&ClambConfig::default(), 512, 512)
            .unwrap()
            .process_with_pole(
                &image,
                Some(clamb_core::Vec3::new(sun[0], sun[1], sun[2])),
                pole.map(|p| clamb_core::Vec3::new(p[0].into(), p[1].into(), p[2].into())),
                &CancelToken::new(),
            )
            .unwrap()
    };
    let tilted = [0.0, -0.6, -0.8];
    let (with_pole, without) = (direct(Some(tilted)), direct(None));
    assert_ne!(
        with_pole.centre_x, without.centre_x,
        "the pole changes the fit"
    );
    for (pole, expected) in [(tilted, &with_pole), ([0.0; 3], &without)] {
        execute_ok(&mut obc, &ProcessRequest::target_pole(pole)).await;
        let result = obc
            .process(ProcessRequest::clamb(3, sun_f32(sun)))
            .await
            .expect("processing completes");
        let TmReport::Clamb(report) = result.report else {
            panic!("expected a CLAMB report, got {:?}", result.report);
        };
        assert_eq!(
            report.centre,
            [expected.centre_x as f32, expected.centre_y as f32],
            "pole {pole:?}"
        );
        assert_eq!(report.radius, expected.radius_px as f32, "pole {pole:?}");
    }
    ipu.shutdown();
    ipu.stopped().await;
}

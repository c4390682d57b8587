//! Parameters set by 20,3 and used by the next 8,1 (docs/icd.md section 3.9): each CLAMB
//! parameter changes the 220,1 the way the camera and body geometry says it must, on an
//! analytic Lambert sphere of known centre and limb radius (rendered in `common`, independent of
//! clamb-core):
//!
//! - field of view: the range scales by the ratio of the focal lengths, the pixels stay;
//! - Didymos' and Dimorphos' diameters: the range of a request on that body scales with its
//!   diameter, the other body's requests do not change;
//! - binning: the result says BINNED and stays on the truth at full resolution;
//! - distortion: the centre reported is the Brown-Conrady undistortion of where the body is in
//!   the image (computed here), DISTORTION_CORRECTED set;
//! - morphological opening: isolated hot pixels on the sky leave the result as on the clean sky
//!   only while the opening is on.

mod common;

use common::*;
use ipu_client::{IpuClient, ProcessRequest};
use pus::ids::Target;
use pus::params::{ParamId, ParamValue};
use pus::tc::Telecommand;
use pus::tm::{ClambReport, TmReport, Validity};

const SIDE: usize = 1020;
/// Far off the principal point (509.5, 509.5), where distortion moves the centre by pixels.
const CENTRE: (f64, f64) = (200.3, 180.6);
const LIMB_PX: f64 = 120.0;

fn sun() -> [f64; 3] {
    sun_at(60.0, 30.0)
}

async fn set(obc: &mut IpuClient, values: Vec<(ParamId, ParamValue)>) {
    execute_ok(obc, &Telecommand::SetParameters { values }).await;
}

async fn clamb(obc: &mut IpuClient, image_id: u16, target: Target) -> ClambReport {
    let request = ProcessRequest {
        target,
        ..ProcessRequest::clamb(image_id, sun_f32(sun()))
    };
    let result = obc.process(request).await.expect("processing completes");
    let TmReport::Clamb(report) = result.report else {
        panic!("expected a 220,1, got {:?}", result.report);
    };
    report
}

/// An IPU holding the sphere as image 1, and a client on its nominal link.
async fn ipu_with_sphere() -> (ipu_service::RunningIpu, IpuClient) {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let image = lambert_sphere(SIDE, SIDE, CENTRE.0, CENTRE.1, LIMB_PX, sun(), 220.0);
    obc.upload_image(1, &image).await.expect("upload completes");
    (ipu, obc)
}

fn off_truth(r: &ClambReport) -> f64 {
    (f64::from(r.centre[0]) - CENTRE.0).hypot(f64::from(r.centre[1]) - CENTRE.1)
}

/// Bound on the distance of the default 220,1's centre from the truth on this sphere, px:
/// round_trip.rs's bound on a sphere of this kind (0.5 px a side).
const CENTRE_BOUND_PX: f64 = 0.71;

#[tokio::test]
async fn field_of_view_and_diameters_scale_the_range_as_the_geometry_says() {
    let (ipu, mut obc) = ipu_with_sphere().await;
    let base = clamb(&mut obc, 1, Target::Didymos).await;
    assert!(off_truth(&base) < CENTRE_BOUND_PX, "{base:?}");
    let moon = clamb(&mut obc, 1, Target::Dimorphos).await;

    // Twice the field of view: the focal length of 510 / tan(fov / 2) px shrinks, the same
    // pixels subtend more angle, so the body is nearer by that ratio.
    set(
        &mut obc,
        vec![(ParamId::FieldOfView, ParamValue::F32(11.0))],
    )
    .await;
    let wide = clamb(&mut obc, 1, Target::Didymos).await;
    let ratio = 2.75f64.to_radians().tan() / 5.5f64.to_radians().tan();
    assert_eq!((wide.centre, wide.radius), (base.centre, base.radius));
    let got = f64::from(wide.apparent_range_m) / f64::from(base.apparent_range_m);
    assert!(
        (got - ratio).abs() < 1e-5 * ratio,
        "range ratio {got}, geometry {ratio}"
    );
    set(&mut obc, vec![(ParamId::FieldOfView, ParamValue::F32(5.5))]).await;

    // Didymos twice as large: twice as far for the same pixels; Dimorphos' requests unchanged.
    set(
        &mut obc,
        vec![(ParamId::DidymosDiameter, ParamValue::F32(1530.0))],
    )
    .await;
    let large = clamb(&mut obc, 1, Target::Didymos).await;
    assert_eq!((large.centre, large.radius), (base.centre, base.radius));
    let got = f64::from(large.apparent_range_m) / f64::from(base.apparent_range_m);
    assert!((got - 2.0).abs() < 1e-5, "range ratio {got}");
    assert_eq!(
        clamb(&mut obc, 1, Target::Dimorphos).await.apparent_range_m,
        moon.apparent_range_m
    );

    // Dimorphos a third larger: its requests' range a third longer.
    set(
        &mut obc,
        vec![(
            ParamId::DimorphosDiameter,
            ParamValue::F32(151.0 * 4.0 / 3.0),
        )],
    )
    .await;
    let large_moon = clamb(&mut obc, 1, Target::Dimorphos).await;
    let got = f64::from(large_moon.apparent_range_m) / f64::from(moon.apparent_range_m);
    assert!((got - 4.0 / 3.0).abs() < 1e-5, "range ratio {got}");
    assert_eq!(large_moon.centre, moon.centre);
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn binning_is_reported_and_keeps_the_centre_at_full_resolution() {
    let (ipu, mut obc) = ipu_with_sphere().await;
    let base = clamb(&mut obc, 1, Target::Didymos).await;
    assert!(!base.validity.contains(Validity::BINNED));
    set(&mut obc, vec![(ParamId::Binning, ParamValue::U8(2))]).await;
    let binned = clamb(&mut obc, 1, Target::Didymos).await;
    assert!(binned.validity.contains(Validity::BINNED), "{binned:?}");
    assert!(
        binned.validity.contains(Validity::CENTRE_VALID),
        "{binned:?}"
    );
    assert_ne!(binned.centre, base.centre, "measured on another image");
    // Full-resolution pixels still: on the truth to within one binned pixel.
    assert!(off_truth(&binned) < 2.0 * CENTRE_BOUND_PX, "{binned:?}");
    let mean_radius = LIMB_PX * 765.0 / 850.0;
    assert!(
        (f64::from(binned.radius) - mean_radius).abs() < 2.0,
        "{binned:?}"
    );
    ipu.shutdown();
    ipu.stopped().await;
}

/// Brown-Conrady undistortion with k1 alone, in normalised coordinates about the principal
/// point: the point `u` whose distortion `u (1 + k1 |u|^2)` is `d`, by fixed-point iteration.
fn undistort_k1(d: (f64, f64), k1: f64, focal: f64, principal: f64) -> (f64, f64) {
    let dn = ((d.0 - principal) / focal, (d.1 - principal) / focal);
    let mut u = dn;
    for _ in 0..50 {
        let scale = 1.0 + k1 * (u.0 * u.0 + u.1 * u.1);
        u = (dn.0 / scale, dn.1 / scale);
    }
    (principal + focal * u.0, principal + focal * u.1)
}

#[tokio::test]
async fn distortion_moves_the_centre_to_its_undistorted_position() {
    let (ipu, mut obc) = ipu_with_sphere().await;
    let base = clamb(&mut obc, 1, Target::Didymos).await;
    assert!(!base.validity.contains(Validity::DISTORTION_CORRECTED));
    let k1: f32 = 8.0;
    set(&mut obc, vec![(ParamId::DistortionK1, ParamValue::F32(k1))]).await;
    let corrected = clamb(&mut obc, 1, Target::Didymos).await;
    assert!(corrected.validity.contains(Validity::DISTORTION_CORRECTED));
    let focal = 510.0 / 2.75f64.to_radians().tan();
    let principal = (SIDE as f64 - 1.0) / 2.0;
    // Where the body is in the image (the measurement without distortion), undistorted.
    let measured = (f64::from(base.centre[0]), f64::from(base.centre[1]));
    let expected = undistort_k1(measured, f64::from(k1), focal, principal);
    let shift = (expected.0 - measured.0).hypot(expected.1 - measured.1);
    assert!(
        shift > 5.0,
        "the test's distortion moves the centre by {shift:.2} px"
    );
    let (ex, ey) = (
        f64::from(corrected.centre[0]) - expected.0,
        f64::from(corrected.centre[1]) - expected.1,
    );
    assert!(
        ex.hypot(ey) < 0.01,
        "({ex}, {ey}) px from the undistorted position"
    );
    // Against the truth too: the undistortion of the sphere's own centre.
    let truth = undistort_k1(CENTRE, f64::from(k1), focal, principal);
    let off =
        (f64::from(corrected.centre[0]) - truth.0).hypot(f64::from(corrected.centre[1]) - truth.1);
    assert!(off < CENTRE_BOUND_PX, "{off} px from the undistorted truth");
    ipu.shutdown();
    ipu.stopped().await;
}

#[tokio::test]
async fn the_opening_removes_isolated_hot_pixels_only_while_it_is_on() {
    let ipu = start_ipu().await;
    let mut obc = nominal(&ipu).await;
    let clean = lambert_sphere(SIDE, SIDE, CENTRE.0, CENTRE.1, LIMB_PX, sun(), 220.0);
    let mut pixels = clean.pixels().to_vec();
    // Sixty single hot pixels on the sky, at least 40 px from the limb and from each other.
    for k in 0..60 {
        let (x, y) = (560 + 40 * (k % 10), 400 + 60 * (k / 10));
        pixels[y * SIDE + x] = 250;
    }
    let speckled =
        clamb_core::GrayImage::new(SIDE, SIDE, clamb_core::BitDepth::Eight, pixels).unwrap();
    obc.upload_image(1, &clean).await.unwrap();
    obc.upload_image(2, &speckled).await.unwrap();

    let same = |a: &ClambReport, b: &ClambReport| {
        (
            a.centre,
            a.radius,
            a.coarse_radius,
            a.apparent_range_m,
            a.validity,
        ) == (
            b.centre,
            b.radius,
            b.coarse_radius,
            b.apparent_range_m,
            b.validity,
        )
    };
    let on = (
        clamb(&mut obc, 1, Target::Didymos).await,
        clamb(&mut obc, 2, Target::Didymos).await,
    );
    assert!(same(&on.0, &on.1), "opening on: {on:?}");
    set(
        &mut obc,
        vec![(ParamId::MorphologicalOpening, ParamValue::Bool(false))],
    )
    .await;
    let off = (
        clamb(&mut obc, 1, Target::Didymos).await,
        clamb(&mut obc, 2, Target::Didymos).await,
    );
    assert!(!same(&off.0, &off.1), "opening off: {off:?}");
    // The hot pixels count as lit without the opening: the lit area, and so the coarse radius,
    // grows.
    assert!(off.1.coarse_radius > off.0.coarse_radius, "{off:?}");
    ipu.shutdown();
    ipu.stopped().await;
}

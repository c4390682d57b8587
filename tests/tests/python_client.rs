//! Interop: an OBC written in Python on `spacepackets` (PyPI), not on our `pus`, drives the IPU over
//! its nominal link: ping, image upload in parts, CLAMB, and a corrupted TC.
//!
//! If Python or spacepackets is missing the test fails when the `CI` environment variable is set,
//! else it prints a loud note and passes (`pip install -r tests/python/requirements.txt`).

mod common;

use std::path::PathBuf;

use common::*;
use serde_json::Value;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_python_spacepackets_client_is_served() {
    let ipu = start_ipu().await;
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("python/service_client.py");
    let port = ipu.addrs.nominal.port().to_string();
    let run = tokio::task::spawn_blocking(move || {
        ipu_client::interop::run_python_json(&script, &[&port])
    });
    let Some(result) = run.await.expect("the script runner does not panic") else {
        return;
    };
    let pairs = |v: &Value| -> Vec<(u64, u64)> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|p| (p[0].as_u64().unwrap(), p[1].as_u64().unwrap()))
            .collect()
    };
    assert_eq!(pairs(&result["ping"]), [(1, 1), (17, 2), (1, 7)]);
    for part in result["upload"].as_array().unwrap() {
        assert_eq!(pairs(part), [(1, 1), (1, 7)]);
    }
    assert_eq!(
        pairs(&result["process"]),
        [(1, 1), (1, 3), (220, 1), (1, 7)]
    );
    let clamb = &result["clamb"];
    assert_eq!(clamb["image_id"], 21);
    let (cx, cy) = (
        clamb["centre"][0].as_f64().unwrap(),
        clamb["centre"][1].as_f64().unwrap(),
    );
    assert!(
        (cx - 83.25).abs() < 0.5 && (cy - 71.5).abs() < 0.5,
        "centre {cx}, {cy}"
    );
    // Default target Didymos: the limb radius scaled to its mean size (765 / 850, see round_trip.rs).
    let didymos = clamb_core::config::BodyConfig::DIDYMOS;
    let expected = 40.0 * didymos.mean_diameter_m / didymos.equatorial_diameter_m;
    assert!(
        (clamb["radius"].as_f64().unwrap() - expected).abs() < 1.0,
        "{clamb}"
    );
    // Revision 1.1: the quality of the measurement, decoded independently. The analytic disc's
    // edge is exact, so the fit's own residual is small and the centre lies within 3 sigma.
    let sigma = |i: usize| clamb["sigma"][i].as_f64().expect("a sigma was computed");
    assert!(sigma(0) > 0.0 && sigma(1) > 0.0, "{clamb}");
    assert!((cx - 83.25).abs() < 3.0 * sigma(0) && (cy - 71.5).abs() < 3.0 * sigma(1));
    assert!(clamb["sigma_range_m"].as_f64().unwrap() > 0.0, "{clamb}");
    assert!(clamb["limb_rms_px"].as_f64().unwrap() < 0.5, "{clamb}");
    let coverage = clamb["limb_coverage"].as_f64().unwrap();
    assert!(coverage > 0.5 && coverage <= 1.0, "{clamb}");
    let bad = result["bad_crc"].as_array().unwrap();
    assert_eq!(bad.len(), 1);
    assert_eq!(
        (bad[0][0].as_u64(), bad[0][1].as_u64(), bad[0][2].as_u64()),
        (Some(1), Some(2), Some(3))
    );
    ipu.shutdown();
    ipu.stopped().await;
}

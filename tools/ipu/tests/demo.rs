//! `ipu demo` as a user runs it: exit 0, and a readable account whose numbers hold together:
//! each frame's row gives the truth and CLAMB's centre with their distance, the mean line is the
//! rows' mean, and the housekeeping line counts the TCs the demo sent.

use std::process::Command;

/// Bound on a demo frame's centre error, px: twice the worst of the two frames measured
/// (`cargo test -p ipu-tools --test demo -- --nocapture` prints the demo's output): 10.49 px, on
/// the last frame (8.5 km, Didymos at the image border, its 220,1 not flagged CENTRE_VALID);
/// 2.15 px on the first.
const CENTRE_ERROR_BOUND_PX: f64 = 21.0;

#[test]
fn the_demo_runs_and_prints_each_result_beside_its_truth() {
    let out = Command::new(env!("CARGO_BIN_EXE_ipu"))
        .args(["demo", "--frames", "2"])
        .output()
        .expect("ipu runs");
    let stdout = String::from_utf8(out.stdout).unwrap();
    println!("{stdout}");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(
        lines[0].starts_with("IPU up: nominal link 127.0.0.1:"),
        "{stdout}"
    );
    assert!(
        lines[1].starts_with("ping: 17,1 -> 1,1 17,2 1,7 in "),
        "{stdout}"
    );

    // The table: a header, then one row per frame (the first and the last of the fly-by).
    let header = lines
        .iter()
        .position(|l| l.trim_start().starts_with("frame"))
        .expect("a table header");
    let rows: Vec<Vec<f64>> = lines[header + 1..]
        .iter()
        .take_while(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(['|', ',', '/', ' '])
                .filter(|t| !t.is_empty() && !t.starts_with("0x"))
                .map(|t| t.parse().unwrap_or_else(|_| panic!("{t:?} in {l:?}")))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 2, "{stdout}");
    let mut sum = [0.0; 2];
    for (row, frame) in rows.iter().zip([0.0, 99.0]) {
        // frame, range km, phase | truth x, y, CLAMB x, y, err, sigma x/y | radius t/e | range
        // t/e | ms ms
        assert_eq!(row.len(), 16, "{row:?}");
        assert_eq!(row[0], frame);
        assert!((8.0..21.0).contains(&row[1]), "range {} km", row[1]);
        assert!((65.0..95.0).contains(&row[2]), "phase {} deg", row[2]);
        let (dx, dy) = (row[5] - row[3], row[6] - row[4]);
        // The printed error is the distance of the printed centres (0.1 px rounding).
        assert!((dx.hypot(dy) - row[7]).abs() < 0.15, "{row:?}");
        assert!(row[7] < CENTRE_ERROR_BOUND_PX, "centre error {} px", row[7]);
        // TM 220,1 revision 1.1: the improved chain reports the centre's sigma.
        assert!(row[8] > 0.0 && row[9] > 0.0, "{row:?}");
        // The range in km and in m agree.
        assert!((row[12] / 1e3 - row[1]).abs() < 0.01, "{row:?}");
        sum[0] += dx.abs();
        sum[1] += dy.abs();
    }
    let mean = lines
        .iter()
        .find(|l| l.starts_with("mean centre error x / y: "))
        .expect("the mean line");
    let figures: Vec<f64> = mean
        .trim_start_matches("mean centre error x / y: ")
        .split([' ', '/'])
        .filter_map(|t| t.parse().ok())
        .collect();
    assert!((figures[0] - sum[0] / 2.0).abs() < 0.15, "{mean}");
    assert!((figures[1] - sum[1] / 2.0).abs() < 0.15, "{mean}");

    // TCs: the ping, 16 parts per 1020 x 1020 frame (65 280-octet parts), a 20,3 (the pole) and
    // an 8,1 per frame, and the 3,27 itself; two requests done.
    let hk = lines
        .iter()
        .find(|l| l.starts_with("housekeeping 3,25: "))
        .expect("the housekeeping line");
    let accepted = 1 + 2 * (16 + 1 + 1) + 1;
    assert!(
        hk.starts_with(&format!(
            "housekeeping 3,25: {accepted} TCs accepted, 0 rejected, "
        )),
        "{hk}"
    );
    assert!(
        hk.contains(", 2 requests done, 0 failed, 2 images stored"),
        "{hk}"
    );
    assert_eq!(lines.last(), Some(&"IPU stopped cleanly."));
}

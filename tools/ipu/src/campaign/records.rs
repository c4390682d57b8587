//! The per-frame CSV (`frames.csv`), one row per frame with the truth and the estimate, and the
//! merge of shard outputs. Written and read with the `csv` crate: RFC 4180 quoting where a cell
//! needs it (a failure message with a comma), and read by column name, so a file whose columns were
//! reordered, that gained columns, or was saved from a spreadsheet still reads. Floats are written
//! in Rust's shortest round-trip form, so a merged campaign recomputes exactly the metrics a single
//! run would. A radius or range the algorithm does not estimate is an empty cell.

use std::path::Path;

use serde::{Deserialize, Serialize, Serializer};

use super::{CampaignError, Estimate, FrameRecord, Uncertainty};
use ipu_scene::situation::Situation;

/// One row of `frames.csv`; its field names are the header.
#[derive(Debug, Serialize, Deserialize)]
struct Row {
    index: usize,
    #[serde(serialize_with = "shortest")]
    true_cx: f64,
    #[serde(serialize_with = "shortest")]
    true_cy: f64,
    #[serde(serialize_with = "shortest")]
    true_radius_px: f64,
    #[serde(serialize_with = "shortest")]
    true_range_m: f64,
    #[serde(serialize_with = "shortest")]
    phase_deg: f64,
    #[serde(serialize_with = "shortest")]
    sun_azimuth_deg: f64,
    #[serde(serialize_with = "shortest")]
    focal_px: f64,
    dimorphos_in_view: bool,
    /// Didymos' situation and its clear lit-limb fraction; empty in files from truth without
    /// them.
    #[serde(default)]
    situation: Option<Situation>,
    #[serde(default, serialize_with = "shortest_opt")]
    lit_limb_clear: Option<f64>,
    status: Status,
    #[serde(serialize_with = "shortest_opt")]
    est_cx: Option<f64>,
    #[serde(serialize_with = "shortest_opt")]
    est_cy: Option<f64>,
    #[serde(serialize_with = "shortest_opt")]
    est_radius_px: Option<f64>,
    #[serde(serialize_with = "shortest_opt")]
    est_coarse_radius_px: Option<f64>,
    #[serde(serialize_with = "shortest_opt")]
    est_range_m: Option<f64>,
    validity: Option<u16>,
    /// TM 220,1 revision 1.1's quality fields; empty where the algorithm computes none (and in
    /// files written before they existed, hence `default`).
    #[serde(default, serialize_with = "shortest_opt")]
    est_sigma_x_px: Option<f64>,
    #[serde(default, serialize_with = "shortest_opt")]
    est_sigma_y_px: Option<f64>,
    #[serde(default, serialize_with = "shortest_opt")]
    est_sigma_range_m: Option<f64>,
    #[serde(default, serialize_with = "shortest_opt")]
    limb_rms_px: Option<f64>,
    #[serde(default, serialize_with = "shortest_opt")]
    limb_coverage: Option<f64>,
    #[serde(serialize_with = "shortest")]
    elapsed_s: f64,
    #[serde(default)]
    error: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
enum Status {
    Ok,
    Failed,
}

/// A float in Rust's shortest round-trip decimal form (`Display`; the `csv` crate's own form
/// differs, `1.0` for `1`).
fn shortest<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(v)
}

fn shortest_opt<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => s.collect_str(v),
        None => s.serialize_none(),
    }
}

impl Row {
    fn of(r: &FrameRecord) -> Self {
        let e = r.estimate.as_ref();
        let u = e.and_then(|e| e.uncertainty);
        Self {
            index: r.index,
            true_cx: r.true_centre_px[0],
            true_cy: r.true_centre_px[1],
            true_radius_px: r.true_radius_px,
            true_range_m: r.true_range_m,
            phase_deg: r.phase_deg,
            sun_azimuth_deg: r.sun_image_azimuth_deg,
            focal_px: r.focal_px,
            dimorphos_in_view: r.dimorphos_in_view,
            situation: r.situation,
            lit_limb_clear: r.lit_limb_clear,
            status: if e.is_some() {
                Status::Ok
            } else {
                Status::Failed
            },
            est_cx: e.map(|e| e.centre_px[0]),
            est_cy: e.map(|e| e.centre_px[1]),
            est_radius_px: e.and_then(|e| e.radius_px),
            est_coarse_radius_px: e.and_then(|e| e.coarse_radius_px),
            est_range_m: e.and_then(|e| e.range_m),
            validity: e.map(|e| e.validity),
            est_sigma_x_px: u.map(|u| u.centre_sigma_px[0]),
            est_sigma_y_px: u.map(|u| u.centre_sigma_px[1]),
            est_sigma_range_m: u.map(|u| u.range_sigma_m),
            limb_rms_px: u.map(|u| u.limb_rms_px),
            limb_coverage: u.map(|u| u.limb_coverage),
            elapsed_s: r.elapsed_s,
            error: r.error.clone(),
        }
    }

    /// The quality columns as one [`Uncertainty`], when the centre's sigmas are there (a
    /// non-finite value, which no finite sigma has, reads as NaN from the CSV like any float).
    fn uncertainty(&self) -> Option<Uncertainty> {
        let nan = f64::NAN;
        Some(Uncertainty {
            centre_sigma_px: [self.est_sigma_x_px?, self.est_sigma_y_px?],
            range_sigma_m: self.est_sigma_range_m.unwrap_or(nan),
            limb_rms_px: self.limb_rms_px.unwrap_or(nan),
            limb_coverage: self.limb_coverage.unwrap_or(nan),
        })
    }

    fn into_record(self) -> Result<FrameRecord, String> {
        let estimate = match self.status {
            Status::Ok => {
                let missing = |column: &str| format!("status ok but no {column}");
                Some(Estimate {
                    centre_px: [
                        self.est_cx.ok_or_else(|| missing("est_cx"))?,
                        self.est_cy.ok_or_else(|| missing("est_cy"))?,
                    ],
                    radius_px: self.est_radius_px,
                    coarse_radius_px: self.est_coarse_radius_px,
                    range_m: self.est_range_m,
                    validity: self.validity.ok_or_else(|| missing("validity"))?,
                    uncertainty: self.uncertainty(),
                })
            }
            Status::Failed => None,
        };
        Ok(FrameRecord {
            index: self.index,
            true_centre_px: [self.true_cx, self.true_cy],
            true_radius_px: self.true_radius_px,
            true_range_m: self.true_range_m,
            phase_deg: self.phase_deg,
            sun_image_azimuth_deg: self.sun_azimuth_deg,
            focal_px: self.focal_px,
            dimorphos_in_view: self.dimorphos_in_view,
            situation: self.situation,
            lit_limb_clear: self.lit_limb_clear,
            estimate,
            elapsed_s: self.elapsed_s,
            error: self.error,
        })
    }
}

/// `frames.csv` of `records`: the header, then one row per record.
pub fn to_csv(records: &[FrameRecord]) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for r in records {
        writer
            .serialize(Row::of(r))
            .expect("a row of plain values serialises to memory");
    }
    let bytes = writer.into_inner().expect("writing to memory cannot fail");
    String::from_utf8(bytes).expect("the CSV writer writes the UTF-8 it is given")
}

/// Parses a `frames.csv`, finding each column by its header name; `path` names it in errors.
pub fn from_csv(text: &str, path: &str) -> Result<Vec<FrameRecord>, CampaignError> {
    let parse_err = |line: u64, reason: String| CampaignError::Parse {
        path: path.to_string(),
        line: line as usize,
        reason,
    };
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| parse_err(1, e.to_string()))?
        .clone();
    if !headers.iter().any(|h| h == "index") || !headers.iter().any(|h| h == "status") {
        return Err(parse_err(
            1,
            "not a campaign frames.csv (no index and status columns)".into(),
        ));
    }
    let mut records = Vec::new();
    let mut record = csv::StringRecord::new();
    while reader
        .read_record(&mut record)
        .map_err(|e| parse_err(e.position().map_or(0, |p| p.line()), e.to_string()))?
    {
        let line = record.position().map_or(0, |p| p.line());
        let row: Row = record
            .deserialize(Some(&headers))
            .map_err(|e| parse_err(line, e.to_string()))?;
        records.push(
            row.into_record()
                .map_err(|reason| parse_err(line, reason))?,
        );
    }
    Ok(records)
}

/// Reads the `frames.csv` of every shard directory and joins them in frame order. A frame that
/// appears in two shards is an error.
pub fn merge(dirs: &[impl AsRef<Path>]) -> Result<Vec<FrameRecord>, CampaignError> {
    let mut all = Vec::new();
    for dir in dirs {
        let path = dir.as_ref().join("frames.csv");
        let name = path.display().to_string();
        let text = std::fs::read_to_string(&path).map_err(|source| CampaignError::Io {
            path: name.clone(),
            source,
        })?;
        all.extend(from_csv(&text, &name)?);
    }
    all.sort_by_key(|r| r.index);
    if let Some(w) = all.windows(2).find(|w| w[0].index == w[1].index) {
        return Err(CampaignError::Merge(format!(
            "frame {} appears in more than one shard",
            w[0].index
        )));
    }
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(index: usize, estimate: Option<Estimate>, error: &str) -> FrameRecord {
        FrameRecord {
            index,
            true_centre_px: [509.5, 0.1 + 0.2],
            true_radius_px: 40.0,
            true_range_m: 1.0e4,
            phase_deg: 71.25,
            sun_image_azimuth_deg: -12.5,
            focal_px: 10_617.0,
            dimorphos_in_view: index.is_multiple_of(2),
            situation: (index == 0).then_some(Situation::OtherInFront),
            lit_limb_clear: (index == 0).then_some(0.625),
            estimate,
            error: error.into(),
            elapsed_s: 0.004,
        }
    }

    #[test]
    fn rows_round_trip_exactly_and_read_by_column_name() {
        let records = vec![
            record(
                0,
                Some(Estimate {
                    centre_px: [510.25, 1.0 / 3.0],
                    radius_px: Some(39.5),
                    coarse_radius_px: None,
                    range_m: Some(10_123.456),
                    validity: 5,
                    uncertainty: Some(Uncertainty {
                        centre_sigma_px: [0.25, 0.5],
                        range_sigma_m: 30.0,
                        limb_rms_px: 0.125,
                        limb_coverage: 0.75,
                    }),
                }),
                "",
            ),
            record(1, None, "blank image: no pixel above 20, \"really\""),
        ];
        let text = to_csv(&records);
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some(
                "index,true_cx,true_cy,true_radius_px,true_range_m,phase_deg,sun_azimuth_deg,\
                 focal_px,dimorphos_in_view,situation,lit_limb_clear,status,est_cx,est_cy,est_radius_px,\
                 est_coarse_radius_px,est_range_m,validity,est_sigma_x_px,est_sigma_y_px,\
                 est_sigma_range_m,limb_rms_px,limb_coverage,elapsed_s,error"
            )
        );
        // Shortest round-trip floats (0.1 + 0.2 is not 0.3), empty cells for absent values.
        assert_eq!(
            lines.next(),
            Some(
                "0,509.5,0.30000000000000004,40,10000,71.25,-12.5,10617,true,other-in-front,0.625,ok,510.25,\
                 0.3333333333333333,39.5,,10123.456,5,0.25,0.5,30,0.125,0.75,0.004,"
            )
        );
        assert_eq!(from_csv(&text, "f").unwrap(), records);

        // Columns reordered, one added, CRLF line ends, as a spreadsheet may save it.
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let headers: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
        let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
        let mut shuffled = String::from("note,");
        shuffled.push_str(&headers.iter().rev().cloned().collect::<Vec<_>>().join(","));
        shuffled.push_str("\r\n");
        for row in &rows {
            let cells: Vec<String> = row
                .iter()
                .rev()
                .map(|c| {
                    if c.contains([',', '"']) {
                        format!("\"{}\"", c.replace('"', "\"\""))
                    } else {
                        c.to_string()
                    }
                })
                .collect();
            shuffled.push_str(&format!("x,{}\r\n", cells.join(",")));
        }
        assert_eq!(from_csv(&shuffled, "f").unwrap(), records);
    }

    #[test]
    fn bad_files_name_the_line_and_the_reason() {
        let err = from_csv("a,b\n1,2\n", "x.csv").unwrap_err().to_string();
        assert!(err.contains("not a campaign frames.csv"), "{err}");
        let good = to_csv(&[record(3, None, "")]);
        let broken = good.replace(",failed,", ",maybe,");
        let err = from_csv(&broken, "x.csv").unwrap_err().to_string();
        assert!(
            err.starts_with("x.csv:2:") && err.contains("maybe"),
            "{err}"
        );
        let no_centre = good
            .replace(",failed,", ",ok,")
            .replace(",,,,,,", ",,,,,7,");
        let err = from_csv(&no_centre, "x.csv").unwrap_err().to_string();
        assert!(err.contains("no est_cx"), "{err}");
    }
}

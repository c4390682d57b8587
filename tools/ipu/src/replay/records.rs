//! One image's outcome and what a replay writes from the outcomes: the records of
//! `results.jsonl` (the resume state), `results.csv`, the error table `errors.md` against truth and
//! the overlays (`docs/replay.md`, "Outputs").

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;

use clamb_core::GrayImage;
use pus::tm::{KltFeature, TmReport};
use serde::{Deserialize, Serialize};

use super::{ReplayError, io_error};
use crate::figures::{self, FigureError, Mark};
use crate::stats::{ErrorStats, along_across_sun, image_sun_axis};

/// One image's outcome: a line of `results.jsonl` and a row of `results.csv`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ReplayRecord {
    /// The image path as given.
    pub image: String,
    /// `ok` or `failed`.
    pub status: String,
    pub algorithm: String,
    pub width: Option<usize>,
    pub height: Option<usize>,
    /// The sun vector sent (all zero: the IPU estimated it) and where it came from
    /// (`flag`, `sidecar`, `truth`, `none`).
    pub sun: Option<[f32; 3]>,
    pub sun_source: Option<String>,
    pub validity: Option<u16>,
    pub centre_x: Option<f32>,
    pub centre_y: Option<f32>,
    pub radius_px: Option<f32>,
    pub coarse_radius_px: Option<f32>,
    pub range_m: Option<f32>,
    pub peak_correlation: Option<f32>,
    /// TM 220,1 revision 1.1: the centre's and the range's 1-sigma, the limb fit's RMS residual
    /// and coverage; absent where the IPU computed none (NaN on the wire).
    pub sigma_x: Option<f32>,
    pub sigma_y: Option<f32>,
    pub sigma_range_m: Option<f32>,
    pub limb_rms_px: Option<f32>,
    pub limb_coverage: Option<f32>,
    pub lit_pixels: Option<u32>,
    pub masked_pixels: Option<u32>,
    /// KLT: the reference image (path as given) and its image ID, the features of TM 220,3 as
    /// `[x_ref, y_ref, x, y, quality]`, their count and mean displacement (current minus
    /// reference, px).
    pub reference: Option<String>,
    pub reference_image_id: Option<u16>,
    pub features_tracked: Option<u16>,
    pub mean_dx: Option<f64>,
    pub mean_dy: Option<f64>,
    pub features: Option<Vec<[f32; 5]>>,
    pub processing_time_us: Option<u32>,
    pub round_trip_ms: Option<f64>,
    /// Failures: the step (`read`, `upload`, `process`), the IPU's failure code (ICD section 3,
    /// absent for local failures), its name and the whole notice or error.
    pub failure_stage: Option<String>,
    pub failure_code: Option<u16>,
    pub failure_name: Option<String>,
    pub failure_detail: Option<String>,
    pub truth_sun: Option<[f64; 3]>,
    pub truth_centre_x: Option<f64>,
    pub truth_centre_y: Option<f64>,
    pub truth_radius_px: Option<f64>,
    pub truth_range_m: Option<f64>,
}

impl ReplayRecord {
    pub fn is_ok(&self) -> bool {
        self.status == "ok"
    }

    /// The one-line message printed for a failed image.
    pub fn failure_line(&self) -> String {
        let code = self
            .failure_code
            .map(|c| format!("IPU failure code 0x{c:04X} "))
            .unwrap_or_default();
        format!(
            "FAILED {}: {} step: {code}{}: {}",
            self.image,
            self.failure_stage.as_deref().unwrap_or("?"),
            self.failure_name.as_deref().unwrap_or("error"),
            self.failure_detail.as_deref().unwrap_or("")
        )
    }

    /// Fills the result fields from the IPU's report; an unexpected report is the error.
    pub fn fill_from(&mut self, report: &TmReport) -> Result<(), String> {
        match report {
            TmReport::Clamb(r) => {
                self.validity = Some(r.validity.bits());
                self.centre_x = Some(r.centre[0]);
                self.centre_y = Some(r.centre[1]);
                self.radius_px = Some(r.radius);
                self.coarse_radius_px = Some(r.coarse_radius);
                self.range_m = Some(r.apparent_range_m);
                self.peak_correlation = Some(r.peak_correlation);
                let measured = |v: f32| (!v.is_nan()).then_some(v);
                self.sigma_x = measured(r.centre_sigma[0]);
                self.sigma_y = measured(r.centre_sigma[1]);
                self.sigma_range_m = measured(r.range_sigma_m);
                self.limb_rms_px = measured(r.limb_rms_px);
                self.limb_coverage = measured(r.limb_coverage);
                self.processing_time_us = Some(r.processing_time_us);
            }
            TmReport::CentreOfBrightness(r) => {
                self.validity = Some(r.validity.bits());
                self.centre_x = Some(r.centre[0]);
                self.centre_y = Some(r.centre[1]);
                self.lit_pixels = Some(r.lit_pixels);
                self.masked_pixels = Some(r.masked_pixels);
                self.processing_time_us = Some(r.processing_time_us);
            }
            TmReport::Klt(r) => {
                self.validity = Some(r.validity.bits());
                self.features_tracked = u16::try_from(r.features.len()).ok();
                if !r.features.is_empty() {
                    let n = r.features.len() as f64;
                    let mean = |d: fn(&KltFeature) -> f32| {
                        r.features.iter().map(|f| f64::from(d(f))).sum::<f64>() / n
                    };
                    self.mean_dx = Some(mean(|f| f.x - f.x_ref));
                    self.mean_dy = Some(mean(|f| f.y - f.y_ref));
                }
                self.features = Some(
                    r.features
                        .iter()
                        .map(|f| [f.x_ref, f.y_ref, f.x, f.y, f.quality])
                        .collect(),
                );
                self.processing_time_us = Some(r.processing_time_us);
            }
            other => return Err(format!("unexpected report {other:?}")),
        }
        Ok(())
    }
}

/// The records of an earlier run, the last line of each image winning (a retried image).
pub fn load_results(path: &Path) -> Result<Vec<ReplayRecord>, ReplayError> {
    let file = match File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io_error(path)(e)),
    };
    let mut records: Vec<ReplayRecord> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for (i, line) in BufReader::new(file).lines().enumerate() {
        let line = line.map_err(io_error(path))?;
        if line.trim().is_empty() {
            continue;
        }
        let record: ReplayRecord =
            serde_json::from_str(&line).map_err(|e| ReplayError::BadJson {
                path: path.to_path_buf(),
                line: i + 1,
                reason: e.to_string(),
            })?;
        match index.get(&record.image) {
            Some(&at) => records[at] = record,
            None => {
                index.insert(record.image.clone(), records.len());
                records.push(record);
            }
        }
    }
    Ok(records)
}

/// One row of `results.csv`, in column order (the header is the field names).
#[derive(Serialize)]
struct CsvRow<'a> {
    image: &'a str,
    status: &'a str,
    algorithm: &'a str,
    width: Option<usize>,
    height: Option<usize>,
    sun_x: Option<f32>,
    sun_y: Option<f32>,
    sun_z: Option<f32>,
    sun_source: Option<&'a str>,
    validity: Option<u16>,
    centre_x: Option<f32>,
    centre_y: Option<f32>,
    radius_px: Option<f32>,
    coarse_radius_px: Option<f32>,
    range_m: Option<f32>,
    peak_correlation: Option<f32>,
    sigma_x: Option<f32>,
    sigma_y: Option<f32>,
    sigma_range_m: Option<f32>,
    limb_rms_px: Option<f32>,
    limb_coverage: Option<f32>,
    lit_pixels: Option<u32>,
    masked_pixels: Option<u32>,
    processing_time_us: Option<u32>,
    round_trip_ms: Option<f64>,
    failure_stage: Option<&'a str>,
    /// As the ICD writes it: `0x0020`.
    failure_code: Option<String>,
    failure_name: Option<&'a str>,
    failure_detail: Option<&'a str>,
    truth_centre_x: Option<f64>,
    truth_centre_y: Option<f64>,
    truth_radius_px: Option<f64>,
    reference: Option<&'a str>,
    features_tracked: Option<u16>,
    mean_dx: Option<f64>,
    mean_dy: Option<f64>,
}

impl<'a> CsvRow<'a> {
    fn of(r: &'a ReplayRecord) -> Self {
        let sun = |i: usize| r.sun.map(|s| s[i]);
        Self {
            image: &r.image,
            status: &r.status,
            algorithm: &r.algorithm,
            width: r.width,
            height: r.height,
            sun_x: sun(0),
            sun_y: sun(1),
            sun_z: sun(2),
            sun_source: r.sun_source.as_deref(),
            validity: r.validity,
            centre_x: r.centre_x,
            centre_y: r.centre_y,
            radius_px: r.radius_px,
            coarse_radius_px: r.coarse_radius_px,
            range_m: r.range_m,
            peak_correlation: r.peak_correlation,
            sigma_x: r.sigma_x,
            sigma_y: r.sigma_y,
            sigma_range_m: r.sigma_range_m,
            limb_rms_px: r.limb_rms_px,
            limb_coverage: r.limb_coverage,
            lit_pixels: r.lit_pixels,
            masked_pixels: r.masked_pixels,
            processing_time_us: r.processing_time_us,
            round_trip_ms: r.round_trip_ms,
            failure_stage: r.failure_stage.as_deref(),
            failure_code: r.failure_code.map(|c| format!("0x{c:04X}")),
            failure_name: r.failure_name.as_deref(),
            failure_detail: r.failure_detail.as_deref(),
            truth_centre_x: r.truth_centre_x,
            truth_centre_y: r.truth_centre_y,
            truth_radius_px: r.truth_radius_px,
            reference: r.reference.as_deref(),
            features_tracked: r.features_tracked,
            mean_dx: r.mean_dx,
            mean_dy: r.mean_dy,
        }
    }
}

/// `results.csv`: a header and one row per record (RFC 4180 quoting by the `csv` crate; empty
/// cells for absent values).
pub fn results_csv(records: &[ReplayRecord]) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for r in records {
        writer
            .serialize(CsvRow::of(r))
            .expect("a record of plain values serialises to memory");
    }
    let bytes = writer.into_inner().expect("writing to memory cannot fail");
    String::from_utf8(bytes).expect("the CSV writer writes the UTF-8 it is given")
}

/// The errors of one successful image against its truth (estimate minus truth).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImageErrors {
    pub dx: f64,
    pub dy: f64,
    /// The centre error along and across the image sun direction (the sun vector's x, y), where
    /// the sun is known (sent, or the truth's).
    pub along_sun: Option<f64>,
    pub across_sun: Option<f64>,
    pub dr: Option<f64>,
    pub drange_m: Option<f64>,
}

impl ImageErrors {
    /// `None` for a failure or a record without a true centre.
    pub fn of(record: &ReplayRecord) -> Option<Self> {
        if !record.is_ok() {
            return None;
        }
        let dx = f64::from(record.centre_x?) - record.truth_centre_x?;
        let dy = f64::from(record.centre_y?) - record.truth_centre_y?;
        let sent = record
            .sun
            .map(|s| s.map(f64::from))
            .filter(|s| s.iter().any(|&v| v != 0.0));
        let split = sent
            .or(record.truth_sun)
            .and_then(|s| image_sun_axis(s[0], s[1]))
            .map(|axis| along_across_sun(dx, dy, axis));
        let diff = |est: Option<f32>, truth: Option<f64>| Some(f64::from(est?) - truth?);
        Some(Self {
            dx,
            dy,
            along_sun: split.map(|(along, _)| along),
            across_sun: split.map(|(_, across)| across),
            dr: diff(record.radius_px, record.truth_radius_px),
            drange_m: diff(record.range_m, record.truth_range_m),
        })
    }
}

/// `errors.md`: a Markdown table of the errors of every image with truth, and their mean absolute
/// value, standard deviation and bias ([`crate::stats`], the paper's section 6 statistics).
pub fn error_table(records: &[ReplayRecord]) -> String {
    let rows: Vec<(&ReplayRecord, ImageErrors)> = records
        .iter()
        .filter_map(|r| ImageErrors::of(r).map(|e| (r, e)))
        .collect();
    let mut out = String::from("# Replay errors against truth\n\n");
    if rows.is_empty() {
        out.push_str("No successful image has a true centre: no errors to report.\n");
        return out;
    }
    let fmt = |v: Option<f64>| v.map(|v| format!("{v:.3}")).unwrap_or_else(|| "-".into());
    out.push_str("Estimate minus truth; pixels, range in metres.\n\n");
    out.push_str("| image | dx | dy | along sun | across sun | d radius | d range |\n");
    out.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (r, e) in &rows {
        out.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            r.image,
            fmt(Some(e.dx)),
            fmt(Some(e.dy)),
            fmt(e.along_sun),
            fmt(e.across_sun),
            fmt(e.dr),
            fmt(e.drange_m)
        ));
    }
    type Column = fn(&ImageErrors) -> Option<f64>;
    let columns: [(&str, Column); 6] = [
        ("centre x", |e| Some(e.dx)),
        ("centre y", |e| Some(e.dy)),
        ("along sun", |e| e.along_sun),
        ("across sun", |e| e.across_sun),
        ("radius", |e| e.dr),
        ("range", |e| e.drange_m),
    ];
    out.push_str(
        "\n| error | images | mean absolute | std of absolute | mean (bias) |\n| --- | ---: | ---: | ---: | ---: |\n",
    );
    for (name, column) in columns {
        let values: Vec<f64> = rows.iter().filter_map(|(_, e)| column(e)).collect();
        let stats = ErrorStats::of(&values);
        if stats.count > 0 {
            out.push_str(&format!(
                "| {name} | {} | {:.3} | {:.3} | {:+.3} |\n",
                stats.count, stats.mean_abs, stats.std_abs, stats.mean
            ));
        }
    }
    out
}

/// `overlays/<file stem>.png`.
pub fn overlay_name(image: &Path) -> String {
    let stem = image
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "image".into());
    format!("{stem}.png")
}

/// Writes the frame with the estimate and the truth of `record` drawn on it ([`figures`]).
pub fn write_overlay(
    path: &Path,
    image: &GrayImage,
    record: &ReplayRecord,
) -> Result<(), FigureError> {
    let mark = |x: Option<f64>, y: Option<f64>, radius: Option<f64>| {
        Some(Mark {
            centre: [x?, y?],
            radius,
        })
    };
    let estimate = mark(
        record.centre_x.map(f64::from),
        record.centre_y.map(f64::from),
        record.radius_px.map(f64::from),
    );
    let truth = mark(
        record.truth_centre_x,
        record.truth_centre_y,
        record.truth_radius_px,
    );
    figures::write_overlay(path, image, estimate, truth, Some(&record.image))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_split_along_and_across_the_sun() {
        let record = ReplayRecord {
            image: "a.png".into(),
            status: "ok".into(),
            // Sun towards +y in the image: along = dy, across = -dx.
            sun: Some([0.0, 0.6, -0.8]),
            centre_x: Some(12.0),
            centre_y: Some(23.0),
            radius_px: Some(9.5),
            truth_centre_x: Some(10.0),
            truth_centre_y: Some(20.0),
            truth_radius_px: Some(10.0),
            ..ReplayRecord::default()
        };
        let e = ImageErrors::of(&record).unwrap();
        assert_eq!((e.dx, e.dy), (2.0, 3.0));
        assert!((e.along_sun.unwrap() - 3.0).abs() < 1e-12);
        assert!((e.across_sun.unwrap() + 2.0).abs() < 1e-12);
        assert_eq!(e.dr, Some(-0.5));
        assert_eq!(e.drange_m, None);
        let failed = ReplayRecord {
            status: "failed".into(),
            ..record
        };
        assert_eq!(ImageErrors::of(&failed), None);
    }

    #[test]
    fn csv_quotes_cells_with_commas_and_quotes_and_reads_back_by_name() {
        let record = ReplayRecord {
            image: "odd, \"name\".png".into(),
            status: "failed".into(),
            failure_code: Some(0x20),
            ..ReplayRecord::default()
        };
        let text = results_csv(&[record]);
        let row = text.lines().nth(1).unwrap();
        assert!(
            row.starts_with("\"odd, \"\"name\"\".png\",failed,"),
            "{row}"
        );
        assert!(row.contains(",0x0020,"), "{row}");
        // An independent reader finds every column by its header name.
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let headers = reader.headers().unwrap().clone();
        assert_eq!(headers.len(), 36);
        let row = reader.records().next().unwrap().unwrap();
        let cell = |name: &str| &row[headers.iter().position(|h| h == name).unwrap()];
        assert_eq!(cell("image"), "odd, \"name\".png");
        assert_eq!(cell("failure_code"), "0x0020");
        assert_eq!(cell("centre_x"), "");
    }
}

//! The paper's figures (section 6): range (Figure 8), centre x and y (Figures 9, 10) and
//! radius (Figure 12), truth in blue and estimate in orange over the frames, and the first-frame
//! overlay (Figure 11, drawn by the tools' one overlay painter, [`crate::figures`]); and the centre
//! error of every frame coloured by its situation, filled where flagged valid (Figure 13). Each
//! plot is written as PNG and SVG. The KLT campaign has figures of its own ([`klt_figures`]).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::metrics::WRONG_CENTRE_PX;
use super::{CampaignError, FirstFrame, FrameRecord, klt};
use crate::figures::{self, FONT, Mark, Plot, write_plot};
use ipu_scene::situation::Situation;
use pus::tm::Validity;

const TRUTH: RGBColor = RGBColor(31, 119, 180);
const ESTIMATE: RGBColor = RGBColor(255, 127, 14);

fn plot_err(path: &Path, e: impl std::fmt::Display) -> CampaignError {
    CampaignError::Plot {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// One named line of a [`SeriesPlot`].
struct Series {
    label: String,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
    /// Dots on the points as well as the line.
    dots: bool,
}

/// Lines over the frames (or the frame pairs).
struct SeriesPlot<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    series: Vec<Series>,
    x_max: f64,
}

impl<'a> SeriesPlot<'a> {
    /// Truth in blue against the estimate in orange, over the frames.
    fn truth_and_estimate(
        title: &'a str,
        y_label: &'a str,
        records: &[FrameRecord],
        truth: impl Fn(&FrameRecord) -> f64,
        estimate: impl Fn(&FrameRecord) -> Option<f64>,
    ) -> Self {
        let finite = |points: Vec<(f64, f64)>| points.into_iter().filter(|p| p.1.is_finite());
        Self {
            title,
            x_label: "frame",
            y_label,
            series: vec![
                Series {
                    label: "truth".into(),
                    colour: TRUTH,
                    points: finite(records.iter().map(|r| (r.index as f64, truth(r))).collect())
                        .collect(),
                    dots: false,
                },
                Series {
                    label: "estimate".into(),
                    colour: ESTIMATE,
                    points: finite(
                        records
                            .iter()
                            .filter_map(|r| estimate(r).map(|v| (r.index as f64, v)))
                            .collect(),
                    )
                    .collect(),
                    dots: true,
                },
            ],
            x_max: records.iter().map(|r| r.index).max().unwrap_or(1).max(1) as f64,
        }
    }
}

impl Plot for SeriesPlot<'_> {
    fn size(&self) -> (u32, u32) {
        (900, 500)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (mut lo, mut hi) = self
            .series
            .iter()
            .flat_map(|s| &s.points)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let pad = ((hi - lo) * 0.05).max(1e-6);
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption(self.title, (FONT, 22))
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..self.x_max, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .draw()?;
        for s in &self.series {
            let colour = s.colour;
            chart
                .draw_series(LineSeries::new(s.points.clone(), colour.stroke_width(2)))?
                .label(s.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            if s.dots {
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 2, colour.filled())))?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    }
}

/// Figure 13: the centre error of each frame on a log scale, one colour per situation, a filled
/// dot where the result is flagged CENTRE_VALID and a ring where it is not; the line is the
/// 5 px bound a valid result must keep.
struct SituationPlot {
    /// One group per situation, in [`Situation::ALL`]'s order; the last holds the unlabelled
    /// frames.
    points: Vec<SituationPoints>,
    x_max: f64,
}

/// A situation's name, colour, and (frame, error px, flagged valid) per estimate.
type SituationPoints = (&'static str, RGBColor, Vec<(f64, f64, bool)>);

/// Errors below this are drawn on it, so a log axis can show a perfect result.
const ERROR_FLOOR_PX: f64 = 0.01;

impl SituationPlot {
    fn new(records: &[FrameRecord]) -> Self {
        let palette = [
            RGBColor(214, 39, 40),
            RGBColor(148, 103, 189),
            RGBColor(140, 86, 75),
            RGBColor(255, 127, 14),
            RGBColor(227, 119, 194),
            RGBColor(44, 160, 44),
            RGBColor(31, 119, 180),
        ];
        let groups = Situation::ALL
            .iter()
            .map(|s| (Some(*s), s.name()))
            .chain([(None, "unlabelled")])
            .zip(palette.into_iter().chain([RGBColor(127, 127, 127)]));
        let points = groups
            .map(|((situation, name), colour)| {
                let pts = records
                    .iter()
                    .filter(|r| r.situation == situation)
                    .filter_map(|r| {
                        let e = r.estimate?;
                        let d = (e.centre_px[0] - r.true_centre_px[0])
                            .hypot(e.centre_px[1] - r.true_centre_px[1]);
                        let valid =
                            Validity::from_bits_retain(e.validity).contains(Validity::CENTRE_VALID);
                        Some((r.index as f64, d.max(ERROR_FLOOR_PX), valid))
                    })
                    .collect();
                (name, colour, pts)
            })
            .collect();
        Self {
            points,
            x_max: records.iter().map(|r| r.index).max().unwrap_or(1).max(1) as f64,
        }
    }
}

impl Plot for SituationPlot {
    fn size(&self) -> (u32, u32) {
        (900, 500)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let hi = self
            .points
            .iter()
            .flat_map(|(_, _, p)| p.iter().map(|p| p.1))
            .fold(10.0 * WRONG_CENTRE_PX, f64::max);
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption(
                "Centre error by situation (filled: flagged valid)",
                (FONT, 22),
            )
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..self.x_max, (ERROR_FLOOR_PX..hi * 1.5).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("frame")
            .y_desc("centre error [px]")
            .draw()?;
        chart.draw_series(LineSeries::new(
            [(0.0, WRONG_CENTRE_PX), (self.x_max, WRONG_CENTRE_PX)],
            BLACK.mix(0.6).stroke_width(1),
        ))?;
        for (name, colour, points) in self.points.iter().filter(|g| !g.2.is_empty()) {
            let colour = *colour;
            chart
                .draw_series(points.iter().map(|&(x, y, valid)| {
                    let style = if valid {
                        colour.filled()
                    } else {
                        colour.stroke_width(1)
                    };
                    Circle::new((x, y), 3, style)
                }))?
                .label(*name)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    }
}

/// Writes a series plot as PNG and SVG.
fn series_plot(
    path: &Path,
    title: &str,
    y_label: &str,
    records: &[FrameRecord],
    truth: impl Fn(&FrameRecord) -> f64,
    estimate: impl Fn(&FrameRecord) -> Option<f64>,
) -> Result<(), CampaignError> {
    let plot = SeriesPlot::truth_and_estimate(title, y_label, records, truth, estimate);
    write_plot(path, &plot).map_err(|e| plot_err(path, e.reason))
}

/// Figures 8, 9, 10, 12 and 13.
pub fn figures(dir: &Path, records: &[FrameRecord]) -> Result<(), CampaignError> {
    series_plot(
        &dir.join("fig8_range.png"),
        "Real Didymos range vs estimated range",
        "range [m]",
        records,
        |r| r.true_range_m,
        |r| r.estimate.and_then(|e| e.range_m),
    )?;
    series_plot(
        &dir.join("fig9_centre_x.png"),
        "Real vs estimated centre on x axis",
        "x [px]",
        records,
        |r| r.true_centre_px[0],
        |r| r.estimate.map(|e| e.centre_px[0]),
    )?;
    series_plot(
        &dir.join("fig10_centre_y.png"),
        "Real vs estimated centre on y axis",
        "y [px]",
        records,
        |r| r.true_centre_px[1],
        |r| r.estimate.map(|e| e.centre_px[1]),
    )?;
    series_plot(
        &dir.join("fig12_radius.png"),
        "Real Didymos radius vs estimated radius",
        "radius [px]",
        records,
        |r| r.true_radius_px,
        |r| r.estimate.and_then(|e| e.radius_px),
    )?;
    let path = dir.join("fig13_error_by_situation.png");
    write_plot(&path, &SituationPlot::new(records)).map_err(|e| plot_err(&path, e.reason))
}

/// Figure 11: the frame with the estimate and the truth drawn on it ([`figures::write_overlay`]).
pub fn overlay(path: &Path, first: &FirstFrame) -> Result<(), CampaignError> {
    let r = &first.record;
    let estimate = r.estimate.map(|e| Mark {
        centre: e.centre_px,
        radius: e.radius_px,
    });
    let truth = Mark {
        centre: r.true_centre_px,
        radius: Some(r.true_radius_px),
    };
    let caption = format!("frame {}: estimate (blue), truth (green)", r.index);
    figures::write_overlay(path, &first.image, estimate, Some(truth), Some(&caption))
        .map_err(|e| plot_err(path, e.reason))
}

/// The KLT campaign's figures over the frame pairs (x: the pair's first frame):
/// `klt_error.png`, each pair's median and 95th-percentile error of the tracked features against
/// the true motion, with the goal's bounds, and `klt_tracked.png`, each pair's tracked fraction
/// of the features with truth, with the goal's.
pub fn klt_figures(dir: &Path, pairs: &[klt::PairSummary]) -> Result<(), CampaignError> {
    let x_max = pairs.iter().map(|p| p.index).max().unwrap_or(1).max(1) as f64;
    let line = |label: &str, colour, value: &dyn Fn(&klt::PairSummary) -> f64, dots| Series {
        label: label.into(),
        colour,
        points: pairs
            .iter()
            .map(|p| (p.index as f64, value(p)))
            .filter(|p| p.1.is_finite())
            .collect(),
        dots,
    };
    let goal = |label: &str, value: f64| Series {
        label: label.into(),
        colour: RGBColor(120, 120, 120),
        points: vec![(0.0, value), (x_max, value)],
        dots: false,
    };
    let errors = SeriesPlot {
        title: "KLT error against the true motion, per frame pair",
        x_label: "frame pair (first frame)",
        y_label: "error [px]",
        series: vec![
            line("median", TRUTH, &|p| p.median_px, true),
            line("95th percentile", ESTIMATE, &|p| p.p95_px, true),
            goal("goal for the median", klt::GOAL_MEDIAN_PX),
            goal("goal for the 95th percentile", klt::GOAL_P95_PX),
        ],
        x_max,
    };
    let path = dir.join("klt_error.png");
    write_plot(&path, &errors).map_err(|e| plot_err(&path, e.reason))?;
    let tracked = SeriesPlot {
        title: "KLT tracked fraction of the features with truth, per frame pair",
        x_label: "frame pair (first frame)",
        y_label: "tracked fraction",
        series: vec![
            line("tracked", TRUTH, &|p| p.tracked_fraction, true),
            goal("goal", klt::GOAL_TRACKED_FRACTION),
        ],
        x_max,
    };
    let path = dir.join("klt_tracked.png");
    write_plot(&path, &tracked).map_err(|e| plot_err(&path, e.reason))
}

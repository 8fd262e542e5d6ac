//! Curves: several named series of (x, y) points on one chart with a legend, on linear or
//! logarithmic axes (quantization and topographic error per epoch, epochs against learning
//! rate, ...).

use std::path::Path;

use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::{finite_range, log_tick, padded, padded_log, y_label_width, Corner};
use crate::error::{Result, VizError};
use crate::output::{render, Scene};
use crate::palette::{self, INK};
use crate::scalar::Scalar;
use crate::text::{draw_title, font, label_size, tick_formatter, title_size};
use crate::validate;

/// One named curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Name shown in the legend.
    pub name: String,
    /// The points, joined in this order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series of explicit points.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
        }
    }

    /// A series of `values` at x = `first_x`, `first_x + 1`, ... (for instance one value
    /// per epoch).
    pub fn from_values<T: Scalar>(name: impl Into<String>, first_x: f64, values: &[T]) -> Self {
        let points = values
            .iter()
            .enumerate()
            .map(|(i, v)| (first_x + i as f64, v.to_f64()))
            .collect();
        Series::new(name, points)
    }
}

/// Options of [`draw_curves`].
#[derive(Debug, Clone, PartialEq)]
pub struct CurveOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Caption of the x axis.
    pub x_label: String,
    /// Caption of the y axis.
    pub y_label: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Logarithmic x axis (points with x ≤ 0 are skipped).
    pub log_x: bool,
    /// Logarithmic y axis (points with y ≤ 0 are skipped).
    pub log_y: bool,
    /// Mark every point with a dot (only drawn for series of up to 100 points).
    pub markers: bool,
    /// Where the legend sits.
    pub legend: Corner,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            title: String::new(),
            x_label: "x".into(),
            y_label: "y".into(),
            size: (900, 600),
            log_x: false,
            log_y: false,
            markers: true,
            legend: Corner::UpperRight,
        }
    }
}

/// Draws `series` on one chart, each in its own colour, with a legend.
///
/// Points with a non-finite coordinate (or a non-positive one on a log axis) are skipped
/// and break the line there. Fails when there are no series, or no drawable point at all.
pub fn draw_curves(path: impl AsRef<Path>, series: &[Series], options: &CurveOptions) -> Result<()> {
    validate::non_empty("series", series.len())?;
    let ok = |&(x, y): &(f64, f64)| {
        x.is_finite() && y.is_finite() && (!options.log_x || x > 0.0) && (!options.log_y || y > 0.0)
    };
    let drawable = |s: &Series| s.points.iter().filter(|p| ok(p)).copied().collect::<Vec<_>>();
    let all: Vec<(f64, f64)> = series.iter().flat_map(drawable).collect();
    let (Some(xr), Some(yr)) = (
        finite_range(all.iter().map(|p| p.0)),
        finite_range(all.iter().map(|p| p.1)),
    ) else {
        return Err(VizError::EmptyData {
            what: "series (no drawable point)",
        });
    };
    let xr = if options.log_x { padded_log(xr) } else { padded(xr, 0.03) };
    let yr = if options.log_y { padded_log(yr) } else { padded(yr, 0.06) };
    // Split every series at skipped points.
    let pieces = series
        .iter()
        .map(|s| {
            let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
            for p in &s.points {
                if ok(p) {
                    runs.last_mut().expect("runs starts non-empty").push(*p);
                } else if !runs.last().is_some_and(Vec::is_empty) {
                    runs.push(Vec::new());
                }
            }
            runs.retain(|r| !r.is_empty());
            runs
        })
        .collect();
    let scene = CurveScene {
        series,
        pieces,
        xr,
        yr,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

struct CurveScene<'a> {
    series: &'a [Series],
    /// Runs of drawable points of every series.
    pieces: Vec<Vec<Vec<(f64, f64)>>>,
    xr: (f64, f64),
    yr: (f64, f64),
    options: &'a CurveOptions,
}

impl Scene for CurveScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let (x0, x1) = self.xr;
        let (y0, y1) = self.yr;
        match (o.log_x, o.log_y) {
            (false, false) => self.chart(&body, RangedCoordf64::from(x0..x1), RangedCoordf64::from(y0..y1)),
            (true, false) => self.chart::<_, LogCoord<f64>, RangedCoordf64>(
                &body, (x0..x1).log_scale().into(), RangedCoordf64::from(y0..y1)),
            (false, true) => self.chart::<_, RangedCoordf64, LogCoord<f64>>(
                &body, RangedCoordf64::from(x0..x1), (y0..y1).log_scale().into()),
            (true, true) => self.chart::<_, LogCoord<f64>, LogCoord<f64>>(
                &body,
                (x0..x1).log_scale().into(),
                (y0..y1).log_scale().into(),
            ),
        }
    }
}

impl CurveScene<'_> {
    fn chart<DB, X, Y>(&self, area: &DrawingArea<DB, Shift>, x: X, y: Y) -> Result<()>
    where
        DB: DrawingBackend,
        X: Ranged<ValueType = f64> + ValueFormatter<f64>,
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        let o = self.options;
        let text = label_size(o.size);
        let x_fmt = tick_formatter(self.xr.0, self.xr.1, 10);
        let y_fmt = tick_formatter(self.yr.0, self.yr.1, 10);
        let fmt_x = |v: &f64| if o.log_x { log_tick(*v) } else { x_fmt(v) };
        let fmt_y = |v: &f64| if o.log_y { log_tick(*v) } else { y_fmt(v) };
        let samples: Vec<String> = y
            .key_points(10)
            .iter()
            .map(fmt_y)
            .collect();
        let mut chart = ChartBuilder::on(area)
            .margin(((text * 0.8) as u32).max(8))
            .margin_right((text * 1.6) as u32)
            .x_label_area_size((text * 3.2) as u32)
            .y_label_area_size(y_label_width(area, &samples, text))
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(o.x_label.as_str())
            .y_desc(o.y_label.as_str())
            .x_labels(10)
            .y_labels(10)
            .x_label_formatter(&fmt_x)
            .y_label_formatter(&fmt_y)
            .label_style(font(text * 0.85).color(&INK))
            .axis_desc_style(font(text).color(&INK))
            .axis_style(INK)
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        let line_w = if o.size.0.min(o.size.1) >= 500 { 2 } else { 1 };
        for (i, (s, runs)) in self.series.iter().zip(&self.pieces).enumerate() {
            let colour = palette::series(i);
            let style = colour.stroke_width(line_w);
            let mut labelled = false;
            for run in runs {
                let ann = chart.draw_series(LineSeries::new(run.iter().copied(), style))?;
                if !labelled {
                    ann.label(s.name.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3))
                    });
                    labelled = true;
                }
                if o.markers && s.points.len() <= 100 {
                    chart.draw_series(
                        run.iter()
                            .map(|&p| Circle::new(p, (line_w + 2) as i32, colour.filled())),
                    )?;
                }
            }
            if !labelled {
                // A series with nothing to draw still appears in the legend.
                chart
                    .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3)));
            }
        }
        chart
            .configure_series_labels()
            .position(o.legend.position())
            .margin(10)
            .legend_area_size(30)
            .label_font(font(text * 0.9).color(&INK))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .draw()?;
        Ok(())
    }
}

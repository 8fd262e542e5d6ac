//! Curves: several named series of (x, y) points on one chart with a legend, on linear or
//! logarithmic axes (quantization and topographic error per epoch, epochs against learning
//! rate, ...).

use std::path::Path;

use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::{
    densify, drawable, finite_range, legend_box, padded, padded_log, resolve_corner, style_mesh,
    y_label_width, Corner, LogAxis,
};
use crate::error::{Result, VizError};
use crate::layout::ChartFrame;
use crate::output::{render, Scene};
use crate::palette::{self, INK};
use crate::scalar::Scalar;
use crate::text::{axis_formatter, draw_title, font, label_size, title_size};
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
            legend: Corner::Auto,
        }
    }
}

/// Draws `series` on one chart, each in its own colour, with a legend.
///
/// Points with a non-finite coordinate, one beyond ±[`COORD_LIMIT`](crate::COORD_LIMIT),
/// or a non-positive one on a log axis are skipped and break the line there. Fails when there are no series, or no drawable point at all.
pub fn draw_curves(
    path: impl AsRef<Path>,
    series: &[Series],
    options: &CurveOptions,
) -> Result<()> {
    validate::non_empty("series", series.len())?;
    let ok = |&(x, y): &(f64, f64)| drawable(x, options.log_x) && drawable(y, options.log_y);
    let drawable = |s: &Series| {
        s.points
            .iter()
            .filter(|p| ok(p))
            .copied()
            .collect::<Vec<_>>()
    };
    let all: Vec<(f64, f64)> = series.iter().flat_map(drawable).collect();
    let (Some(xr), Some(yr)) = (
        finite_range(all.iter().map(|p| p.0)),
        finite_range(all.iter().map(|p| p.1)),
    ) else {
        return Err(VizError::EmptyData {
            what: "series (no drawable point)",
        });
    };
    let xr = if options.log_x {
        padded_log(xr)
    } else {
        padded(xr, 0.03)
    };
    let yr = if options.log_y {
        padded_log(yr)
    } else {
        padded(yr, 0.06)
    };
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

/// Label count, light lines per label and formatter of one axis.
type AxisTicks = (usize, usize, Box<dyn Fn(&f64) -> String>);

/// The same, borrowed.
type TickSpec<'f> = (usize, usize, &'f dyn Fn(&f64) -> String);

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
        let (xt, yt) = (self.ticks(self.xr, o.log_x), self.ticks(self.yr, o.log_y));
        let lin = |(lo, hi): (f64, f64)| RangedCoordf64::from(lo..hi);
        let log = |(lo, hi): (f64, f64)| LogAxis::new(lo, hi);
        let (xt, yt) = ((xt.0, xt.1, &*xt.2), (yt.0, yt.1, &*yt.2));
        match (o.log_x, o.log_y) {
            (false, false) => self.plot(&body, lin(self.xr), lin(self.yr), xt, yt),
            (true, false) => self.plot(&body, log(self.xr), lin(self.yr), xt, yt),
            (false, true) => self.plot(&body, lin(self.xr), log(self.yr), xt, yt),
            (true, true) => self.plot(&body, log(self.xr), log(self.yr), xt, yt),
        }
    }
}

impl CurveScene<'_> {
    /// Label count, light lines and formatter of an axis over `range`.
    fn ticks(&self, (lo, hi): (f64, f64), log: bool) -> AxisTicks {
        if log {
            let axis = LogAxis::new(lo, hi);
            let (count, light) = (axis.label_count(), axis.light_lines());
            (count, light, Box::new(move |v: &f64| axis.label(*v)))
        } else {
            (10, 8, Box::new(axis_formatter(lo, hi, 10)))
        }
    }

    /// Draws the chart on the given axes; each tick spec is (label count, light lines per
    /// label, formatter).
    fn plot<DB, X, Y>(
        &self,
        area: &DrawingArea<DB, Shift>,
        x: X,
        y: Y,
        (x_count, x_light, fmt_x): TickSpec<'_>,
        (y_count, y_light, fmt_y): TickSpec<'_>,
    ) -> Result<()>
    where
        DB: DrawingBackend,
        X: Ranged<ValueType = f64> + ValueFormatter<f64>,
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        let o = self.options;
        let text = label_size(o.size);
        let samples: Vec<String> = y.key_points(y_count).iter().map(fmt_y).collect();
        let frame = ChartFrame {
            margin: ((text * 0.8) as u32).max(8),
            right: (text * 1.6) as u32,
            x_area: (text * 3.2) as u32,
            y_area: y_label_width(area, &samples, text),
        }
        .fit(area.dim_in_pixel());
        let mut chart = frame.builder(area).build_cartesian_2d(x, y)?;
        style_mesh(&mut chart.configure_mesh(), text)
            .x_desc(o.x_label.as_str())
            .y_desc(o.y_label.as_str())
            .x_labels(x_count)
            .y_labels(y_count)
            .x_label_formatter(fmt_x)
            .y_label_formatter(fmt_y)
            .x_max_light_lines(x_light)
            .y_max_light_lines(y_light)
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
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3))
                    });
            }
        }
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        let (px0, px1, py0, py1) = (xr.start, xr.end, yr.start, yr.end);
        let (pw, ph) = ((px1 - px0).max(1) as f64, (py1 - py0).max(1) as f64);
        let mut covered = Vec::new();
        for run in self.pieces.iter().flatten() {
            let frac: Vec<(f64, f64)> = run
                .iter()
                .map(|p| {
                    let (x, y) = chart.backend_coord(p);
                    (f64::from(x - px0) / pw, f64::from(py1 - y) / ph)
                })
                .collect();
            covered.extend(densify(&frac));
        }
        let names: Vec<&str> = self.series.iter().map(|s| s.name.as_str()).collect();
        let area_px = chart.plotting_area().dim_in_pixel();
        let legend_box = legend_box(area, &names, text * 0.9, 30, area_px);
        let corner = resolve_corner(o.legend, &covered, legend_box);
        chart
            .configure_series_labels()
            .position(corner.position())
            .margin(10)
            .legend_area_size(30)
            .label_font(font(text * 0.9).color(&INK))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .draw()?;
        Ok(())
    }
}

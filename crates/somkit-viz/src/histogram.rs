//! Histograms from bin edges and counts, with named vertical markers (for instance the
//! optimum, the SOM's cost and the mean of random arrangements).

use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::axes::{check_drawable, legend_box, resolve_corner, style_mesh, y_label_width, Corner};
use crate::error::{Result, VizError};
use crate::layout::ChartFrame;
use crate::output::{render, Scene};
use crate::palette::{self, INK};
use crate::text::{axis_formatter, draw_title, font, label_size, title_size};
use crate::validate;

/// A named vertical line on a histogram.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Where the line is drawn, in x units.
    pub x: f64,
    /// Name shown in the legend.
    pub name: String,
}

impl Marker {
    /// A marker named `name` at `x`.
    pub fn new(x: f64, name: impl Into<String>) -> Self {
        Marker {
            x,
            name: name.into(),
        }
    }
}

/// Options of [`draw_histogram`].
#[derive(Debug, Clone, PartialEq)]
pub struct HistogramOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Caption of the x axis.
    pub x_label: String,
    /// Caption of the y axis.
    pub y_label: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Where the legend of the markers sits.
    pub legend: Corner,
}

impl Default for HistogramOptions {
    fn default() -> Self {
        HistogramOptions {
            title: String::new(),
            x_label: "value".into(),
            y_label: "count".into(),
            size: (900, 600),
            legend: Corner::Auto,
        }
    }
}

/// Bar colour.
const BAR: RGBColor = RGBColor(0x4c, 0x78, 0xa8);

/// Marker colours, chosen to stand out from the blue bars.
const MARKER_ORDER: [usize; 8] = [3, 1, 2, 4, 5, 6, 8, 9];

/// Draws a histogram whose bin `i` spans `edges[i]..edges[i + 1]` and holds `counts[i]`,
/// with each marker as a dashed vertical line named in the legend.
///
/// Fails when there are no bins, `edges.len() != counts.len() + 1`, an edge or marker is
/// not finite (or beyond ±[`COORD_LIMIT`](crate::COORD_LIMIT)), or the edges do not
/// increase strictly. Bins that are all empty give an empty chart with a y range of 0..1.
pub fn draw_histogram(
    path: impl AsRef<Path>,
    edges: &[f64],
    counts: &[u64],
    markers: &[Marker],
    options: &HistogramOptions,
) -> Result<()> {
    validate::non_empty("counts", counts.len())?;
    validate::length("edges", counts.len() + 1, edges.len())?;
    validate::finite("edges", edges.iter().copied())?;
    validate::finite("markers", markers.iter().map(|m| m.x))?;
    check_drawable("edges", edges.iter().copied())?;
    check_drawable("markers", markers.iter().map(|m| m.x))?;
    if let Some(i) = edges.windows(2).position(|w| w[1] <= w[0]) {
        return Err(VizError::InvalidInput {
            what: "edges",
            reason: format!(
                "edges[{}] = {} is not above edges[{i}] = {}",
                i + 1,
                edges[i + 1],
                edges[i]
            ),
        });
    }
    let scene = HistogramScene {
        edges,
        counts,
        markers,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

struct HistogramScene<'a> {
    edges: &'a [f64],
    counts: &'a [u64],
    markers: &'a [Marker],
    options: &'a HistogramOptions,
}

impl Scene for HistogramScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let text = label_size(o.size);
        let mut lo = self.edges[0];
        let mut hi = self.edges[self.edges.len() - 1];
        for m in self.markers {
            lo = lo.min(m.x);
            hi = hi.max(m.x);
        }
        let pad = (hi - lo) * 0.03;
        let (x0, x1) = (lo - pad, hi + pad);
        let top = self.counts.iter().copied().max().unwrap_or(0);
        let y1 = if top == 0 { 1.0 } else { top as f64 * 1.1 };
        let x_fmt = axis_formatter(x0, x1, 10);
        let y_fmt = axis_formatter(0.0, y1, 8);
        let samples = vec![y_fmt(&y1), y_fmt(&(y1 / 2.0))];
        let frame = ChartFrame {
            margin: ((text * 0.8) as u32).max(8),
            right: (text * 1.6) as u32,
            x_area: (text * 3.2) as u32,
            y_area: y_label_width(&body, &samples, text),
        }
        .fit(body.dim_in_pixel());
        let mut chart = frame.builder(&body).build_cartesian_2d(x0..x1, 0.0..y1)?;
        style_mesh(&mut chart.configure_mesh(), text)
            .disable_x_mesh()
            .x_desc(o.x_label.as_str())
            .y_desc(o.y_label.as_str())
            .x_labels(10)
            .y_labels(8)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()?;
        // Outline the bars only when they are wide enough for the outline not to swamp them.
        let (pw, _) = chart.plotting_area().dim_in_pixel();
        let outline = f64::from(pw) / self.counts.len() as f64 >= 6.0;
        let bars = self.counts.iter().enumerate().filter(|(_, &c)| c > 0);
        chart.draw_series(bars.clone().map(|(i, &c)| {
            Rectangle::new(
                [(self.edges[i], 0.0), (self.edges[i + 1], c as f64)],
                BAR.filled(),
            )
        }))?;
        if outline {
            chart.draw_series(bars.map(|(i, &c)| {
                Rectangle::new(
                    [(self.edges[i], 0.0), (self.edges[i + 1], c as f64)],
                    RGBColor(0x2b, 0x4a, 0x6f).stroke_width(1),
                )
            }))?;
        }
        let dash = (text * 0.6).max(4.0) as i32;
        for (k, m) in self.markers.iter().enumerate() {
            let colour = palette::series(
                MARKER_ORDER[k % MARKER_ORDER.len()] + 10 * (k / MARKER_ORDER.len()),
            );
            let style = colour.stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(
                    [(m.x, 0.0), (m.x, y1)],
                    dash,
                    dash / 2 + 1,
                    style,
                ))?
                .label(m.name.as_str())
                .legend(move |(x, y)| {
                    DashedPathElement::new(vec![(x, y), (x + 24, y)], 6, 3, colour.stroke_width(2))
                });
        }
        if !self.markers.is_empty() {
            // What the legend could hide: the bars (sampled up to their tops) and the markers.
            let (xs, ys) = ((x1 - x0).max(f64::MIN_POSITIVE), y1);
            let mut covered = Vec::new();
            for (i, &c) in self.counts.iter().enumerate() {
                let mid = ((self.edges[i] + self.edges[i + 1]) / 2.0 - x0) / xs;
                let top = c as f64 / ys;
                covered.extend((0..=20).map(|k| (mid, top * f64::from(k) / 20.0)));
            }
            for m in self.markers {
                let x = (m.x - x0) / xs;
                covered.extend((0..=20).map(|k| (x, f64::from(k) / 20.0)));
            }
            let names: Vec<&str> = self.markers.iter().map(|m| m.name.as_str()).collect();
            let legend_box = legend_box(
                &body,
                &names,
                text * 0.9,
                32,
                chart.plotting_area().dim_in_pixel(),
            );
            let corner = resolve_corner(o.legend, &covered, legend_box);
            chart
                .configure_series_labels()
                .position(corner.position())
                .margin(10)
                .legend_area_size(32)
                .label_font(font(text * 0.9).color(&INK))
                .background_style(WHITE.mix(0.9))
                .border_style(RGBColor(160, 160, 160))
                .draw()?;
        }
        Ok(())
    }
}

//! A vertical colour bar with tick labels, for heat maps.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::colormap::Colormap;
use crate::error::Result;
use crate::palette::INK;
use crate::text::{font, tick_formatter};

/// Draws a colour bar for values `lo..=hi` into `area`: a gradient strip on the left, ticks
/// and labels to its right, and an optional caption along the side.
pub(crate) fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    colormap: Colormap,
    (lo, hi): (f64, f64),
    caption: &str,
    size: f64,
    ticks: usize,
) -> Result<()> {
    let (w, h) = area.dim_in_pixel();
    let bar_w = ((f64::from(w) * 0.22).round() as u32).clamp(6, 28);
    let label_w = w.saturating_sub(bar_w + 2);
    let (lo, hi) = if hi > lo { (lo, hi) } else { (lo - 0.5, lo + 0.5) };
    let mut chart = ChartBuilder::on(area)
        .margin_top((size * 0.6) as u32)
        .margin_bottom((size * 0.6) as u32)
        .set_label_area_size(LabelAreaPosition::Right, label_w)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    let steps = (h as usize).clamp(2, 256);
    let step = (hi - lo) / steps as f64;
    chart.draw_series((0..steps).map(|i| {
        let y0 = lo + step * i as f64;
        let t = (i as f64 + 0.5) / steps as f64;
        let c = colormap.rgb(t);
        // Overlap each band slightly so no seam shows between them.
        Rectangle::new(
            [(0.0, y0), (1.0, (y0 + step * 1.5).min(hi))],
            RGBColor(c[0], c[1], c[2]).filled(),
        )
    }))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_y_mesh()
        .disable_x_axis()
        .y_labels(ticks)
        .y_label_formatter(&tick_formatter(lo, hi, ticks))
        .y_label_style(font(size).color(&INK))
        .y_desc(caption)
        .axis_desc_style(font(size).color(&INK))
        .axis_style(INK)
        .draw()?;
    Ok(())
}

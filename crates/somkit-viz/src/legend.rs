//! A legend box drawn by hand, for pictures whose legend sits beside the chart.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::palette::INK;
use crate::text::{font, width};

/// The little picture in front of a legend entry.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Swatch {
    /// A filled circle.
    Dot(RGBColor),
    /// A filled square.
    Square(RGBColor),
    /// A solid line.
    Line(RGBColor),
    /// A dashed line.
    Dashed(RGBColor),
}

/// Width a legend of `labels` needs at `size` pixels.
pub(crate) fn legend_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labels: &[String],
    size: f64,
) -> u32 {
    let widest = labels
        .iter()
        .map(|l| width(area, l, size))
        .max()
        .unwrap_or(0);
    widest + (size * 3.2) as u32 + 8
}

/// Draws `entries` in a bordered box at the top-left of `area`, one per line.
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(Swatch, String)],
    size: f64,
) -> Result<()> {
    if entries.is_empty() {
        return Ok(());
    }
    let line = (size * 1.5).round() as i32;
    let labels: Vec<String> = entries.iter().map(|(_, l)| l.clone()).collect();
    let (aw, ah) = area.dim_in_pixel();
    let box_w = (legend_width(area, &labels, size) as i32).min(aw as i32 - 2);
    let box_h = (line * entries.len() as i32 + line / 2).min(ah as i32 - 2);
    area.draw(&Rectangle::new([(0, 0), (box_w, box_h)], WHITE.filled()))?;
    area.draw(&Rectangle::new(
        [(0, 0), (box_w, box_h)],
        RGBColor(160, 160, 160).stroke_width(1),
    ))?;
    let sw = (size * 1.6) as i32;
    let x0 = (size * 0.5) as i32;
    let style = font(size)
        .color(&INK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (k, (swatch, label)) in entries.iter().enumerate() {
        let y = line / 2 + line * k as i32 + line / 4;
        let mid = x0 + sw / 2;
        let r = (size * 0.3).max(3.0) as i32;
        match *swatch {
            Swatch::Dot(c) => area.draw(&Circle::new((mid, y), r, c.filled()))?,
            Swatch::Square(c) => area.draw(&Rectangle::new(
                [(mid - r, y - r), (mid + r, y + r)],
                c.filled(),
            ))?,
            Swatch::Line(c) => area.draw(&PathElement::new(
                vec![(x0, y), (x0 + sw, y)],
                c.stroke_width(3),
            ))?,
            Swatch::Dashed(c) => area.draw(&DashedPathElement::new(
                vec![(x0, y), (x0 + sw, y)],
                5,
                3,
                c.stroke_width(2),
            ))?,
        }
        area.draw(&Text::new(
            label.clone(),
            (x0 + sw + (size * 0.5) as i32, y),
            style.clone(),
        ))?;
    }
    Ok(())
}

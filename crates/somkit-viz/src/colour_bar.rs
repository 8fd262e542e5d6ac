//! A vertical colour bar with tick labels, for heat maps.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use crate::colourmap::Colourmap;
use crate::error::Result;
use crate::layout::inset;
use crate::palette::INK;
use crate::text::{font, tick_formatter, width};

/// Tick values of a colour bar over `lo..hi`: "nice" numbers, or the two ends when fewer
/// than two nice numbers fall inside.
fn ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    if !(hi - lo).is_finite() || hi <= lo {
        return vec![lo, hi];
    }
    let nice = RangedCoordf64::from(lo..hi).key_points(count.max(2));
    if nice.len() >= 2 {
        nice
    } else {
        vec![lo, hi]
    }
}

/// The part of `bar_area` level with a map drawn at `map_bounds` (its pixel box: left,
/// top, right, bottom, in the coordinates of the area both sit in), `gap` pixels from it.
pub(crate) fn level_with<DB: DrawingBackend>(
    bar_area: &DrawingArea<DB, Shift>,
    map_bounds: (i32, i32, i32, i32),
    gap: u32,
) -> DrawingArea<DB, Shift> {
    let (_, top, _, bottom) = map_bounds;
    let (_, bh) = bar_area.dim_in_pixel();
    inset(
        bar_area,
        top.max(0) as u32,
        (bh as i32 - bottom).max(0) as u32,
        gap,
        0,
    )
}

/// A colour bar's layout: tick values, their labels and the width it all needs.
pub(crate) struct BarLayout {
    ticks: Vec<(f64, String)>,
    gradient: u32,
    /// Width in pixels the bar needs.
    pub width: u32,
    size: f64,
    caption: String,
}

impl BarLayout {
    /// Plans a bar for `lo..=hi` with about `count` ticks, labels of `size` pixels and an
    /// optional caption.
    pub fn new<DB: DrawingBackend>(
        area: &DrawingArea<DB, Shift>,
        (lo, hi): (f64, f64),
        count: usize,
        size: f64,
        caption: &str,
    ) -> BarLayout {
        let (lo, hi) = if hi > lo {
            (lo, hi)
        } else {
            (lo - 0.5, lo + 0.5)
        };
        let values = ticks(lo, hi, count);
        let fmt = tick_formatter(&values);
        let ticks: Vec<(f64, String)> = values.iter().map(|v| (*v, fmt(v))).collect();
        let widest = ticks
            .iter()
            .map(|(_, t)| width(area, t, size))
            .max()
            .unwrap_or(0);
        let gradient = (size * 1.3).round() as u32;
        let caption_w = if caption.is_empty() {
            0
        } else {
            (size * 1.8) as u32 + 4
        };
        BarLayout {
            ticks,
            gradient,
            width: gradient + Self::label_offset(size) as u32 + widest + caption_w + 4,
            size,
            caption: caption.to_string(),
        }
    }

    /// Distance from the gradient's right edge to the tick labels.
    fn label_offset(size: f64) -> i32 {
        5 + (size * 0.45).round() as i32
    }

    /// Draws the bar into `area` (as wide as [`BarLayout::width`]), the gradient spanning
    /// the area's height, for values `lo..=hi`.
    pub fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        colourmap: Colourmap,
        (lo, hi): (f64, f64),
    ) -> Result<()> {
        let (lo, hi) = if hi > lo {
            (lo, hi)
        } else {
            (lo - 0.5, lo + 0.5)
        };
        let (w, h) = area.dim_in_pixel();
        let g = self.gradient as i32;
        let bottom = h as i32 - 1;
        let bar_h = f64::from(bottom.max(1));
        let steps = (h as usize).clamp(2, 256);
        for i in 0..steps {
            let y1 = bottom - (bar_h * i as f64 / steps as f64).round() as i32;
            let y0 = bottom - (bar_h * (i + 1) as f64 / steps as f64).round() as i32;
            let c = colourmap.rgb((i as f64 + 0.5) / steps as f64);
            area.draw(&Rectangle::new(
                [(0, y0), (g, y1 + 1)],
                RGBColor(c[0], c[1], c[2]).filled(),
            ))?;
        }
        area.draw(&Rectangle::new([(0, 0), (g, bottom)], INK.stroke_width(1)))?;
        let style = font(self.size)
            .color(&INK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        for (v, label) in &self.ticks {
            let y = bottom - ((v - lo) / (hi - lo) * bar_h).round() as i32;
            area.draw(&PathElement::new(
                vec![(g, y), (g + 4, y)],
                INK.stroke_width(1),
            ))?;
            area.draw(&Text::new(
                label.clone(),
                (g + Self::label_offset(self.size), y),
                style.clone(),
            ))?;
        }
        if !self.caption.is_empty() {
            let style = font(self.size)
                .transform(FontTransform::Rotate270)
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Center));
            let x = w as i32 - (self.size * 0.9) as i32 - 2;
            area.draw(&Text::new(self.caption.clone(), (x, (h / 2) as i32), style))?;
        }
        Ok(())
    }
}

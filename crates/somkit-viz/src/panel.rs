//! Drawing a grid's cells: fills, outlines and text placed on units.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::Result;
use crate::grid_cells::CellLayout;
use crate::text::{centred, contrast, fit_size, width};

/// Fills every cell with its colour. Each cell is also stroked, in `outline` or else in its
/// own colour so that anti-aliasing leaves no seams between neighbours.
pub(crate) fn draw_cells<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    layout: &CellLayout,
    fills: &[[u8; 3]],
    outline: Option<RGBColor>,
) -> Result<()> {
    for (cell, fill) in layout.cells.iter().zip(fills) {
        let colour = RGBColor(fill[0], fill[1], fill[2]);
        area.draw(&Polygon::new(cell.clone(), colour.filled()))?;
        let mut ring = cell.clone();
        ring.push(cell[0]);
        area.draw(&PathElement::new(
            ring,
            outline.unwrap_or(colour).stroke_width(1),
        ))?;
    }
    Ok(())
}

/// Writes one short text in each listed cell, black or white against the cell's fill, sized
/// to fit the cell's width.
pub(crate) fn annotate_cells<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    layout: &CellLayout,
    fills: &[[u8; 3]],
    texts: &[(usize, String)],
) -> Result<()> {
    let widest = texts
        .iter()
        .max_by_key(|(_, t)| t.chars().count())
        .map(|(_, t)| t.as_str())
        .unwrap_or("");
    let preferred = (layout.scale * 0.38).clamp(6.0, 20.0);
    let size = fit_size(area, widest, layout.scale * 0.86, preferred, 6.0);
    if size < 6.5 || layout.scale < 10.0 {
        // Too small to read: leave the cells plain rather than draw noise.
        return Ok(());
    }
    for (unit, text) in texts {
        let (x, y) = layout.centres[*unit];
        area.draw(&Text::new(
            text.clone(),
            (x, y),
            centred(size, contrast(fills[*unit])),
        ))?;
    }
    Ok(())
}

/// Writes labels on units: white text with a dark outline, readable on any cell and where
/// it spills onto neighbours. Several labels on one unit are stacked.
pub(crate) fn label_units<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    layout: &CellLayout,
    labels: &[(usize, &str)],
    size: f64,
) -> Result<()> {
    let mut by_unit: Vec<Vec<&str>> = vec![Vec::new(); layout.centres.len()];
    for &(unit, text) in labels {
        by_unit[unit].push(text);
    }
    let halo = RGBColor(0, 0, 0);
    let line = size * 1.15;
    let (aw, ah) = area.dim_in_pixel();
    for (unit, texts) in by_unit.iter().enumerate() {
        if texts.is_empty() {
            continue;
        }
        let (cx, cy) = layout.centres[unit];
        // Centre the stack on the unit, but keep all of it inside the picture.
        let stack = line * texts.len() as f64;
        let top = (cy as f64 - stack / 2.0)
            .min(f64::from(ah) - stack)
            .max(0.0);
        let first = top + line / 2.0;
        for (k, text) in texts.iter().enumerate() {
            // Keep the label inside the picture horizontally.
            let half = f64::from(width(area, text, size)) / 2.0 + 2.0;
            let x = (cx as f64).clamp(half, (f64::from(aw) - half).max(half)) as i32;
            let y = (first + line * k as f64).round() as i32;
            for (dx, dy) in [
                (-1, -1),
                (0, -1),
                (1, -1),
                (-1, 0),
                (1, 0),
                (-1, 1),
                (0, 1),
                (1, 1),
            ] {
                area.draw(&Text::new(
                    text.to_string(),
                    (x + dx, y + dy),
                    centred(size, halo),
                ))?;
            }
            area.draw(&Text::new(text.to_string(), (x, y), centred(size, WHITE)))?;
        }
    }
    Ok(())
}

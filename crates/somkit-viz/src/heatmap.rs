//! Heat maps over a grid (U-matrix, hit map, one component plane) with a colour bar.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use somkit::Grid;

use crate::colour_bar::{level_with, BarLayout};
use crate::colourmap::{Colourmap, Normaliser};
use crate::error::{Result, VizError};
use crate::grid_cells::CellLayout;
use crate::layout::{inset_all, split_h};
use crate::output::{render, Scene};
use crate::palette::{INK, MISSING};
use crate::panel::{annotate_cells, draw_cells};
use crate::scalar::Scalar;
use crate::text::{draw_title, format_value, label_size, title_size};
use crate::validate;

/// Options of [`draw_heat_map`].
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMapOptions {
    /// Title above the map; empty for none.
    pub title: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Colour map from low to high values.
    pub colourmap: Colourmap,
    /// Fixed value range of the colours; `None` uses the range of the finite values.
    pub range: Option<(f64, f64)>,
    /// Write each unit's value in its cell (for instance hit counts); skipped when the
    /// cells are too small for legible text.
    pub annotate: bool,
    /// Caption of the colour bar; empty for none.
    pub bar_label: String,
    /// Draw a thin dark outline around every cell.
    pub outline: bool,
}

impl Default for HeatMapOptions {
    fn default() -> Self {
        HeatMapOptions {
            title: String::new(),
            size: (880, 760),
            colourmap: Colourmap::Viridis,
            range: None,
            annotate: false,
            bar_label: String::new(),
            outline: false,
        }
    }
}

/// Draws one value per unit as a coloured map with a colour bar: the U-matrix, a hit map
/// (counts) or a single component plane.
///
/// Non-finite values are drawn as light grey "no data" cells and left out of the colour
/// range. A constant map is drawn in the middle colour of the map. Fails when
/// `values.len() != grid.len()`, when no value is finite, or when `range` is not a finite,
/// increasing pair.
pub fn draw_heat_map<T: Scalar>(
    path: impl AsRef<Path>,
    grid: &Grid,
    values: &[T],
    options: &HeatMapOptions,
) -> Result<()> {
    validate::length("values", grid.len(), values.len())?;
    let values = validate::to_f64(values);
    let norm = value_range("values", &values, options.range)?;
    let scene = HeatScene {
        grid,
        values,
        norm,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

/// The colour range: the fixed one if given (checked), else that of the finite values.
pub(crate) fn value_range(
    what: &'static str,
    values: &[f64],
    fixed: Option<(f64, f64)>,
) -> Result<Normaliser> {
    match fixed {
        Some((lo, hi)) if lo.is_finite() && hi.is_finite() && lo < hi => Ok(Normaliser { lo, hi }),
        Some((lo, hi)) => Err(VizError::InvalidInput {
            what: "range",
            reason: format!("({lo}, {hi}) must be finite with low < high"),
        }),
        None => Normaliser::of(values.iter().copied()).ok_or(VizError::EmptyData { what }),
    }
}

struct HeatScene<'a> {
    grid: &'a Grid,
    values: Vec<f64>,
    norm: Normaliser,
    options: &'a HeatMapOptions,
}

impl Scene for HeatScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let pad = (f64::from(o.size.0.min(o.size.1)) * 0.025) as u32;
        let body = inset_all(&body, pad);
        let (w, _) = body.dim_in_pixel();
        let text = label_size(o.size) * 0.8;
        let range = self.norm.axis_range();
        let bar = BarLayout::new(&body, range, 8, text, &o.bar_label);
        let gap = (text * 1.2) as u32;
        let (map_area, bar_area) = split_h(&body, w.saturating_sub(bar.width + gap));
        let layout = draw_heat_panel(
            &map_area,
            self.grid,
            &self.values,
            self.norm,
            o.colourmap,
            o.annotate,
            o.outline,
        )?;
        let bar_area = level_with(&bar_area, layout.bounds, gap);
        bar.draw(&bar_area, o.colourmap, range)
    }
}

/// Draws `values` over `grid` filling `area` and returns the cell layout used.
pub(crate) fn draw_heat_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    grid: &Grid,
    values: &[f64],
    norm: Normaliser,
    colourmap: Colourmap,
    annotate: bool,
    outline: bool,
) -> Result<CellLayout> {
    let layout = CellLayout::fit(grid, area.dim_in_pixel());
    let fills: Vec<[u8; 3]> = values
        .iter()
        .map(|&v| {
            if v.is_finite() {
                colourmap.rgb(norm.unit(v))
            } else {
                [MISSING.0, MISSING.1, MISSING.2]
            }
        })
        .collect();
    draw_cells(area, &layout, &fills, outline.then_some(INK))?;
    if annotate {
        let texts: Vec<(usize, String)> = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(u, &v)| (u, format_value(v)))
            .collect();
        annotate_cells(area, &layout, &fills, &texts)?;
    }
    Ok(layout)
}

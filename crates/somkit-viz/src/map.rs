//! The map of colours: every unit filled with its RGB codebook vector, with text labels on
//! chosen units (for instance each named colour on the unit it maps to).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use somkit::Grid;

use crate::error::Result;
use crate::grid_cells::CellLayout;
use crate::layout::inset_all;
use crate::output::{render, Scene};
use crate::palette::INK;
use crate::panel::{draw_cells, label_units};
use crate::scalar::Scalar;
use crate::text::{draw_title, label_size, title_size};
use crate::validate;

/// A text written on one unit of a map.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnitLabel {
    /// The unit (row-major index) the text is written on.
    pub unit: usize,
    /// The text.
    pub text: String,
}

impl UnitLabel {
    /// A label `text` on `unit`.
    pub fn new(unit: usize, text: impl Into<String>) -> Self {
        UnitLabel {
            unit,
            text: text.into(),
        }
    }
}

/// Options of [`draw_colour_map`].
#[derive(Debug, Clone, PartialEq)]
pub struct MapOptions {
    /// Title above the map; empty for none.
    pub title: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Draw a thin dark outline around every cell.
    pub outline: bool,
    /// Label text size in pixels; `None` picks one from the picture size.
    pub label_size: Option<f64>,
}

impl Default for MapOptions {
    fn default() -> Self {
        MapOptions {
            title: String::new(),
            size: (800, 800),
            outline: false,
            label_size: None,
        }
    }
}

/// Draws a map whose units are filled with the RGB colours in `colours` (one per unit,
/// components in [0, 1], clamped), squares on a rectangular grid and hexagons on a
/// hexagonal one, with `labels` written on their units (several on one unit are stacked).
///
/// The format follows the extension of `path` (`.png` or `.svg`). Fails when
/// `colours.len() != grid.len()`, a component is not finite, or a label's unit is not on
/// the grid.
pub fn draw_colour_map<T: Scalar>(
    path: impl AsRef<Path>,
    grid: &Grid,
    colours: &[[T; 3]],
    labels: &[UnitLabel],
    options: &MapOptions,
) -> Result<()> {
    validate::length("colours", grid.len(), colours.len())?;
    let fills = validate::colours("colours", colours)?;
    validate::units("labels", labels.iter().map(|l| l.unit), grid.len())?;
    let scene = MapScene {
        grid,
        fills,
        labels,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

struct MapScene<'a> {
    grid: &'a Grid,
    fills: Vec<[u8; 3]>,
    labels: &'a [UnitLabel],
    options: &'a MapOptions,
}

impl Scene for MapScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let size = self.options.size;
        let body = draw_title(root, &self.options.title, title_size(size))?;
        let pad = (f64::from(size.0.min(size.1)) * 0.025) as u32;
        let body = inset_all(&body, pad);
        let labels: Vec<(usize, &str)> = self
            .labels
            .iter()
            .map(|l| (l.unit, l.text.as_str()))
            .collect();
        let text = self
            .options
            .label_size
            .filter(|s| s.is_finite() && *s > 0.0)
            .unwrap_or_else(|| label_size(size) * 0.8);
        draw_map_panel(
            &body,
            self.grid,
            &self.fills,
            &labels,
            text,
            self.options.outline,
        )
    }
}

/// Draws a colour map filling `area`, with labels of `label_size` pixels.
pub(crate) fn draw_map_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    grid: &Grid,
    fills: &[[u8; 3]],
    labels: &[(usize, &str)],
    label_size: f64,
    outline: bool,
) -> Result<()> {
    let layout = CellLayout::fit(grid, area.dim_in_pixel());
    let outline = outline.then_some(INK);
    draw_cells(area, &layout, fills, outline)?;
    label_units(area, &layout, labels, label_size)
}

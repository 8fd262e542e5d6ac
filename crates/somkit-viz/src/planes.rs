//! Component planes: one small heat map per feature of the codebook, titled with the
//! feature's name, each with its own colour scale.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use somkit::Grid;

use crate::colour_bar::{level_with, BarLayout};
use crate::colourmap::{Colourmap, Normaliser};
use crate::error::{Result, VizError};
use crate::grid_cells::CellLayout;
use crate::heatmap::draw_heat_panel;
use crate::layout::{inset, inset_all, split_h, split_v};
use crate::output::{render, Scene};
use crate::palette::INK;
use crate::scalar::Scalar;
use crate::text::{centred, draw_title, fit_size, truncate};
use crate::validate;

/// Options of [`draw_component_planes`].
#[derive(Debug, Clone, PartialEq)]
pub struct PlanesOptions {
    /// Title above the panel; empty for none.
    pub title: String,
    /// Picture size in pixels; `None` gives each plane about 300 pixels.
    pub size: Option<(u32, u32)>,
    /// Colour map from low to high values.
    pub colourmap: Colourmap,
    /// The features to draw, in order; empty draws the first `max_planes`.
    pub features: Vec<usize>,
    /// How many planes to draw at most.
    pub max_planes: usize,
    /// Planes per row; `None` makes the panel about square.
    pub columns: Option<usize>,
}

impl Default for PlanesOptions {
    fn default() -> Self {
        PlanesOptions {
            title: String::new(),
            size: None,
            colourmap: Colourmap::Viridis,
            features: Vec::new(),
            max_planes: 16,
            columns: None,
        }
    }
}

/// Draws the component planes of a codebook: `codebook` holds `grid.len()` weight vectors
/// of `dim` values each, row-major; `names` names the `dim` features (empty: "feature i").
///
/// Each plane has its own colour range and a small colour bar. Non-finite weights are drawn
/// as light grey cells. Fails when the codebook's length is not `grid.len() × dim`, `dim`
/// is 0, `names` has neither 0 nor `dim` entries, a selected feature is not below `dim`, or
/// `max_planes` is 0.
pub fn draw_component_planes<T: Scalar, S: AsRef<str>>(
    path: impl AsRef<Path>,
    grid: &Grid,
    codebook: &[T],
    dim: usize,
    names: &[S],
    options: &PlanesOptions,
) -> Result<()> {
    validate::non_empty("dim", dim)?;
    validate::length("codebook", grid.len() * dim, codebook.len())?;
    if !names.is_empty() {
        validate::length("names", dim, names.len())?;
    }
    if options.max_planes == 0 {
        return Err(VizError::InvalidInput {
            what: "max_planes",
            reason: "must be at least 1".into(),
        });
    }
    let features: Vec<usize> = if options.features.is_empty() {
        (0..dim.min(options.max_planes)).collect()
    } else {
        if let Some(&f) = options.features.iter().find(|&&f| f >= dim) {
            return Err(VizError::InvalidInput {
                what: "features",
                reason: format!("feature {f} is not below the dimension {dim}"),
            });
        }
        options
            .features
            .iter()
            .copied()
            .take(options.max_planes)
            .collect()
    };
    let columns = options
        .columns
        .unwrap_or_else(|| (features.len() as f64).sqrt().ceil() as usize)
        .clamp(1, features.len());
    let rows = features.len().div_ceil(columns);
    let planes = features
        .iter()
        .map(|&f| {
            let values: Vec<f64> = (0..grid.len())
                .map(|u| codebook[u * dim + f].to_f64())
                .collect();
            let name = match names.get(f) {
                Some(n) => n.as_ref().to_string(),
                None => format!("feature {f}"),
            };
            Plane { name, values }
        })
        .collect();
    let size = options
        .size
        .unwrap_or_else(|| auto_size(grid, columns, rows, &options.title));
    let scene = PlanesScene {
        grid,
        planes,
        columns,
        rows,
        size,
        options,
    };
    render(path.as_ref(), size, &scene)
}

/// A picture size giving each plane about 300 pixels of width.
fn auto_size(grid: &Grid, columns: usize, rows: usize, title: &str) -> (u32, u32) {
    let probe = CellLayout::fit(grid, (1000, 1000));
    let (l, t, r, b) = probe.bounds;
    let aspect = f64::from((b - t).max(1)) / f64::from((r - l).max(1));
    let panel_w = 300.0;
    let map_w = panel_w - 80.0;
    let panel_h = map_w * aspect + 60.0;
    let title_h = if title.is_empty() { 0.0 } else { 48.0 };
    (
        (panel_w * columns as f64 + 20.0).min(8000.0) as u32,
        (panel_h * rows as f64 + title_h + 20.0).min(8000.0) as u32,
    )
}

struct Plane {
    name: String,
    values: Vec<f64>,
}

struct PlanesScene<'a> {
    grid: &'a Grid,
    planes: Vec<Plane>,
    columns: usize,
    rows: usize,
    size: (u32, u32),
    options: &'a PlanesOptions,
}

impl Scene for PlanesScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let title_px = (f64::from(self.size.0.min(self.size.1)) * 0.045).clamp(14.0, 28.0);
        let body = draw_title(root, &self.options.title, title_px)?;
        let body = inset_all(&body, 10);
        let cells = body.split_evenly((self.rows, self.columns));
        for (plane, cell) in self.planes.iter().zip(&cells) {
            self.draw_plane(cell, plane)?;
        }
        Ok(())
    }
}

impl PlanesScene<'_> {
    fn draw_plane<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        plane: &Plane,
    ) -> Result<()> {
        let (w, h) = area.dim_in_pixel();
        let small = (f64::from(w.min(h)) * 0.055).clamp(9.0, 16.0);
        let sub = (small * 1.2).min(20.0);
        let sub = fit_size(area, &plane.name, f64::from(w) * 0.9, sub, 8.0);
        let name = truncate(area, &plane.name, f64::from(w) * 0.92, sub);
        let band = (sub * 1.8) as u32;
        let (head, rest) = split_v(area, band.min(h / 3));
        head.draw(&Text::new(
            name,
            ((w / 2) as i32, (band / 2) as i32),
            centred(sub, INK),
        ))?;
        let rest = inset(&rest, 2, 4, 2, 2);
        let (rw, _) = rest.dim_in_pixel();
        let norm = Normaliser::of(plane.values.iter().copied());
        let bar_text = small.max(11.0);
        let bar = norm.map(|n| BarLayout::new(&rest, n.axis_range(), 4, bar_text, ""));
        let bar_w = bar.as_ref().map_or(0, |b| b.width + 6);
        let (map_area, bar_area) = split_h(&rest, rw.saturating_sub(bar_w));
        let shown = norm.unwrap_or(Normaliser { lo: 0.0, hi: 0.0 });
        let layout = draw_heat_panel(
            &map_area,
            self.grid,
            &plane.values,
            shown,
            self.options.colourmap,
            false,
            false,
        )?;
        if let (Some(norm), Some(bar)) = (norm, bar) {
            let bar_area = level_with(&bar_area, layout.bounds, 6);
            bar.draw(&bar_area, self.options.colourmap, norm.axis_range())?;
        }
        Ok(())
    }
}

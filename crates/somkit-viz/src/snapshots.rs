//! A strip of colour maps side by side with captions, for instance a map at epoch 0, 1 and
//! at the end of training.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use somkit::Grid;

use crate::error::Result;
use crate::grid_cells::CellLayout;
use crate::layout::{inset, inset_all, split_v};
use crate::map::draw_map_panel;
use crate::output::{render, Scene};
use crate::palette::INK;
use crate::scalar::Scalar;
use crate::text::{centred, draw_title, fit_size, truncate};
use crate::validate;

/// One map of a strip: its caption and its colours (one RGB triple in [0, 1] per unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snapshot<'a, T> {
    /// Caption under the map.
    pub caption: &'a str,
    /// One colour per unit.
    pub colours: &'a [[T; 3]],
}

/// Options of [`draw_snapshot_strip`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StripOptions {
    /// Title above the strip; empty for none.
    pub title: String,
    /// Picture size in pixels; `None` gives each map about 280 pixels.
    pub size: Option<(u32, u32)>,
    /// Draw a thin dark outline around every cell.
    pub outline: bool,
}

/// Draws the `snapshots` of a map on `grid` side by side, each with its caption.
///
/// Fails when there are no snapshots, or a snapshot's colours are not one per unit or not
/// finite.
pub fn draw_snapshot_strip<T: Scalar>(
    path: impl AsRef<Path>,
    grid: &Grid,
    snapshots: &[Snapshot<'_, T>],
    options: &StripOptions,
) -> Result<()> {
    validate::non_empty("snapshots", snapshots.len())?;
    let mut frames = Vec::with_capacity(snapshots.len());
    for s in snapshots {
        validate::length("snapshot colours", grid.len(), s.colours.len())?;
        frames.push((s.caption, validate::colours("snapshot colours", s.colours)?));
    }
    let size = options.size.unwrap_or_else(|| {
        let probe = CellLayout::fit(grid, (1000, 1000));
        let (l, t, r, b) = probe.bounds;
        let aspect = f64::from((b - t).max(1)) / f64::from((r - l).max(1));
        let panel = 280.0;
        let title = if options.title.is_empty() { 0.0 } else { 44.0 };
        (
            (panel * frames.len() as f64 + 20.0).min(12000.0) as u32,
            ((panel - 20.0) * aspect + 60.0 + title) as u32,
        )
    });
    let scene = StripScene {
        grid,
        frames,
        size,
        options,
    };
    render(path.as_ref(), size, &scene)
}

struct StripScene<'a> {
    grid: &'a Grid,
    frames: Vec<(&'a str, Vec<[u8; 3]>)>,
    size: (u32, u32),
    options: &'a StripOptions,
}

impl Scene for StripScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let title_px = (f64::from(self.size.1) * 0.07).clamp(14.0, 26.0);
        let body = draw_title(root, &self.options.title, title_px)?;
        let body = inset_all(&body, 6);
        let panels = body.split_evenly((1, self.frames.len()));
        for (panel, (caption, fills)) in panels.iter().zip(&self.frames) {
            let (w, h) = panel.dim_in_pixel();
            let size = (f64::from(w) * 0.075).clamp(10.0, 18.0);
            let size = fit_size(panel, caption, f64::from(w) * 0.92, size, 8.0);
            let caption = truncate(panel, caption, f64::from(w) * 0.95, size);
            let band = ((size * 2.0) as u32).min(h / 3);
            let (map, foot) = split_v(panel, h - band);
            let map = inset(&map, 4, 2, 4, 4);
            draw_map_panel(&map, self.grid, fills, &[], size, self.options.outline)?;
            foot.draw(&Text::new(
                caption,
                ((w / 2) as i32, (band / 2) as i32),
                centred(size, INK),
            ))?;
        }
        Ok(())
    }
}

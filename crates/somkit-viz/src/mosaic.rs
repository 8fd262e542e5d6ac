//! The codebook mosaic: each unit's weight vector shown as a small grey image (for instance
//! 28 × 28 for MNIST), laid out like the grid, with thin separators.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use somkit::{Grid, Topology};

use crate::colourmap::{Colourmap, Normaliser};
use crate::error::Result;
use crate::layout::inset_all;
use crate::output::{render, Scene};
use crate::scalar::Scalar;
use crate::text::{draw_title, title_size};
use crate::validate;

/// Options of [`draw_codebook_mosaic`].
#[derive(Debug, Clone, PartialEq)]
pub struct MosaicOptions {
    /// Title above the mosaic; empty for none.
    pub title: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Colour map from the smallest to the largest weight (black to white by default).
    pub colourmap: Colourmap,
}

impl Default for MosaicOptions {
    fn default() -> Self {
        MosaicOptions {
            title: String::new(),
            size: (900, 900),
            colourmap: Colourmap::Grey,
        }
    }
}

/// Grey of the separators between tiles.
const SEPARATOR: RGBColor = RGBColor(150, 150, 150);

/// Draws each unit's weight vector as an image of `image = (height, width)` pixels
/// (row-major), tiles placed by grid row and column (odd rows shifted by half a tile on a
/// hexagonal grid). Values are normalised to [0, 1] over the whole codebook; a constant
/// codebook is drawn in mid grey.
///
/// Fails when `height × width` is 0, the codebook's length is not
/// `grid.len() × height × width`, or a weight is not finite.
pub fn draw_codebook_mosaic<T: Scalar>(
    path: impl AsRef<Path>,
    grid: &Grid,
    codebook: &[T],
    image: (usize, usize),
    options: &MosaicOptions,
) -> Result<()> {
    let pixels = image.0.checked_mul(image.1).unwrap_or(0);
    validate::non_empty("image", pixels)?;
    validate::length(
        "codebook",
        grid.len().saturating_mul(pixels),
        codebook.len(),
    )?;
    let values = validate::to_f64(codebook);
    validate::finite("codebook", values.iter().copied())?;
    let norm = Normaliser::of(values.iter().copied()).unwrap_or(Normaliser { lo: 0.0, hi: 0.0 });
    let bytes = values
        .iter()
        .map(|&v| (norm.unit(v) * 255.0).round() as u8)
        .collect();
    let scene = MosaicScene {
        grid,
        bytes,
        image,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

struct MosaicScene<'a> {
    grid: &'a Grid,
    /// Normalised weights, 0..=255, one byte per weight.
    bytes: Vec<u8>,
    image: (usize, usize),
    options: &'a MosaicOptions,
}

impl Scene for MosaicScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let body = inset_all(&body, 8);
        let (aw, ah) = body.dim_in_pixel();
        let (rows, cols) = (self.grid.rows(), self.grid.cols());
        let (ih, iw) = self.image;
        let shift = self.grid.topology() == Topology::Hexagonal && rows > 1;
        let gap = if aw.min(ah) as usize / cols.max(rows) >= 40 {
            2.0
        } else {
            1.0
        };
        let tiles_w = cols as f64 + if shift { 0.5 } else { 0.0 };
        // Pixels per source pixel: whole pixels for crisp tiles, unless rounding down would
        // waste more than a tenth of the room.
        let fit_w = (f64::from(aw) - gap * (tiles_w + 1.0)) / (tiles_w * iw as f64);
        let fit_h = (f64::from(ah) - gap * (rows as f64 + 1.0)) / (rows * ih) as f64;
        let mut scale = fit_w.min(fit_h).max(0.05);
        if scale >= 1.0 && scale.floor() >= 0.9 * scale {
            scale = scale.floor();
        }
        let tile_w = iw as f64 * scale;
        let tile_h = ih as f64 * scale;
        let total_w = tiles_w * tile_w + gap * (tiles_w.ceil() + 1.0);
        let total_h = rows as f64 * tile_h + gap * (rows as f64 + 1.0);
        let x0 = ((f64::from(aw) - total_w) / 2.0).max(0.0);
        let y0 = ((f64::from(ah) - total_h) / 2.0).max(0.0);
        body.draw(&Rectangle::new(
            [
                (x0.round() as i32, y0.round() as i32),
                ((x0 + total_w).round() as i32, (y0 + total_h).round() as i32),
            ],
            SEPARATOR.filled(),
        ))?;
        let lut: Vec<RGBColor> = (0..=255u8)
            .map(|b| {
                let c = o.colourmap.rgb(f64::from(b) / 255.0);
                RGBColor(c[0], c[1], c[2])
            })
            .collect();
        let px = |v: f64| v.round() as i32;
        for unit in 0..self.grid.len() {
            let (r, c) = self.grid.coords(unit);
            let offset = if shift && r % 2 == 1 {
                0.5 * (tile_w + gap)
            } else {
                0.0
            };
            let tx = x0 + gap + c as f64 * (tile_w + gap) + offset;
            let ty = y0 + gap + r as f64 * (tile_h + gap);
            let weights = &self.bytes[unit * ih * iw..(unit + 1) * ih * iw];
            for (i, row) in weights.chunks(iw).enumerate() {
                let top = px(ty + i as f64 * scale);
                let bottom = px(ty + (i + 1) as f64 * scale);
                if bottom <= top {
                    continue;
                }
                // One rectangle per run of equal values keeps vector output small.
                let mut j = 0;
                while j < iw {
                    let v = row[j];
                    let mut end = j + 1;
                    while end < iw && row[end] == v {
                        end += 1;
                    }
                    let left = px(tx + j as f64 * scale);
                    let right = px(tx + end as f64 * scale);
                    if right > left {
                        body.draw(&Rectangle::new(
                            [(left, top), (right, bottom)],
                            lut[usize::from(v)].filled(),
                        ))?;
                    }
                    j = end;
                }
            }
        }
        Ok(())
    }
}

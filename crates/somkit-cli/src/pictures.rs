//! The standard pictures of a trained map, shared by the subcommands.

use anyhow::Result;
use somkit::{Samples, Som};
use somkit_viz::{
    draw_codebook_mosaic, draw_colour_map, draw_component_planes, draw_heat_map, Colourmap,
    HeatMapOptions, MapOptions, MosaicOptions, PlanesOptions, UnitLabel,
};

use crate::output::OutDir;

/// Every unit's codebook vector as an RGB colour (the map must have dimension 3).
pub fn unit_colours(som: &Som) -> Vec<[f32; 3]> {
    som.codebook()
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect()
}

/// One label per sample, written on the sample's best-matching unit.
pub fn sample_labels(som: &Som, samples: &Samples, names: &[String]) -> Result<Vec<UnitLabel>> {
    Ok(som
        .bmus(samples)?
        .iter()
        .zip(names)
        .map(|(b, n)| UnitLabel {
            unit: b.unit,
            text: n.clone(),
        })
        .collect())
}

/// One label per class, on the unit that won most samples of that class.
pub fn class_labels(som: &Som) -> Vec<UnitLabel> {
    let Some(votes) = som.labels() else {
        return Vec::new();
    };
    votes
        .classes()
        .iter()
        .enumerate()
        .filter_map(|(c, name)| {
            let (unit, n) = (0..votes.units())
                .map(|u| (u, votes.votes(u)[c]))
                .max_by_key(|&(u, n)| (n, std::cmp::Reverse(u)))?;
            (n > 0).then(|| UnitLabel {
                unit,
                text: name.clone(),
            })
        })
        .collect()
}

/// A picture size that follows the grid's aspect ratio: 800 pixels wide, room for the title.
pub fn map_size(som: &Som) -> (u32, u32) {
    (
        800,
        (760.0 * aspect(som) + 90.0).clamp(240.0, 1600.0) as u32,
    )
}

/// Height over width of the drawn grid.
fn aspect(som: &Som) -> f64 {
    let g = som.grid();
    let (rows, cols) = (g.rows() as f64, g.cols() as f64);
    let row_height = match g.topology() {
        somkit::Topology::Hexagonal => 0.75f64.sqrt(),
        somkit::Topology::Rectangular => 1.0,
    };
    (rows * row_height + 0.5) / (cols + 0.5)
}

/// A heat-map size: the map's aspect plus room for the colour bar on the right.
pub fn heat_size(som: &Som) -> (u32, u32) {
    (
        880,
        (740.0 * aspect(som) + 90.0).clamp(320.0, 1600.0) as u32,
    )
}

/// Draws a map of colours with labels.
pub fn colour_map(
    out: &OutDir,
    stem: &str,
    som: &Som,
    labels: &[UnitLabel],
    title: &str,
) -> Result<String> {
    let colours = unit_colours(som);
    let options = MapOptions {
        title: title.into(),
        size: map_size(som),
        outline: som.units() <= 400,
        ..MapOptions::default()
    };
    out.picture(stem, |p| {
        draw_colour_map(p, som.grid(), &colours, labels, &options)
    })
}

/// Draws the U-matrix.
pub fn u_matrix(out: &OutDir, stem: &str, som: &Som, title: &str) -> Result<String> {
    let u = som.u_matrix();
    let options = HeatMapOptions {
        title: title.into(),
        bar_label: "mean distance to grid neighbours".into(),
        colourmap: Colourmap::Magma,
        size: heat_size(som),
        ..HeatMapOptions::default()
    };
    out.picture(stem, |p| draw_heat_map(p, som.grid(), &u, &options))
}

/// Draws the hit map (samples won per unit).
pub fn hit_map(
    out: &OutDir,
    stem: &str,
    som: &Som,
    samples: &Samples,
    title: &str,
) -> Result<String> {
    hit_counts(out, stem, som, &som.hit_map(samples)?, title)
}

/// Draws a hit map from counts already made (samples won per unit).
pub fn hit_counts(
    out: &OutDir,
    stem: &str,
    som: &Som,
    hits: &[u64],
    title: &str,
) -> Result<String> {
    let options = HeatMapOptions {
        title: title.into(),
        bar_label: "samples won".into(),
        annotate: som.units() <= 400,
        size: heat_size(som),
        ..HeatMapOptions::default()
    };
    out.picture(stem, |p| draw_heat_map(p, som.grid(), hits, &options))
}

/// Draws the component planes (at most 16).
pub fn component_planes(
    out: &OutDir,
    stem: &str,
    som: &Som,
    names: &[String],
    title: &str,
) -> Result<String> {
    let options = PlanesOptions {
        title: title.into(),
        max_planes: 16,
        ..PlanesOptions::default()
    };
    out.picture(stem, |p| {
        draw_component_planes(p, som.grid(), som.codebook(), som.dim(), names, &options)
    })
}

/// Draws every codebook vector as a small `image` = (height, width) picture.
pub fn mosaic(
    out: &OutDir,
    stem: &str,
    som: &Som,
    image: (usize, usize),
    title: &str,
) -> Result<String> {
    let side = (som.grid().cols().max(som.grid().rows()) as u32 * 64).clamp(520, 1400);
    let options = MosaicOptions {
        title: title.into(),
        size: (side, side + 40),
        ..MosaicOptions::default()
    };
    out.picture(stem, |p| {
        draw_codebook_mosaic(p, som.grid(), som.codebook(), image, &options)
    })
}

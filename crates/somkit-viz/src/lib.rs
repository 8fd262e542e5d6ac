//! Pictures of self-organizing maps and robot task assignments, as PNG or SVG files.
//!
//! Every function draws one picture and writes it to the path it is given; the format
//! follows the path's extension (`.png` or `.svg`, anything else is an error). Files are
//! written atomically: the picture is rendered to a temporary file in the same folder and
//! then renamed, so a reader never sees half a picture. Text is drawn with a bundled copy of
//! DejaVu Sans, so no system font is needed (SVG files name the generic `sans-serif`
//! family and are drawn with the viewer's font).
//!
//! The pictures take plain slices and small structs; the only type borrowed from the SOM
//! library is [`somkit::Grid`], which says where each unit sits.
//!
//! | picture | function |
//! |---|---|
//! | map of RGB colours with labels | [`draw_colour_map`] |
//! | heat map with colour bar (U-matrix, hits, one plane) | [`draw_heat_map`] |
//! | panel of component planes | [`draw_component_planes`] |
//! | codebook vectors as small images | [`draw_codebook_mosaic`] |
//! | named curves, linear or log axes | [`draw_curves`] |
//! | robots, targets, assignment, trajectories | [`draw_assignment`] |
//! | histogram with named markers | [`draw_histogram`] |
//! | quantile-quantile plot | [`draw_qq`] |
//! | strip of colour maps with captions | [`draw_snapshot_strip`] |
//! | foraging run: grid, districts, obstacles, targets, trajectories | [`draw_forage`] |
//! | playing field: goals, ball, robots, defenders, roles, paths, aims | [`draw_field`] |
//!
//! ```no_run
//! use somkit::Grid;
//! use somkit_viz::{draw_heat_map, HeatMapOptions};
//!
//! let grid = Grid::hexagonal(10, 10).unwrap();
//! let u_matrix: Vec<f64> = (0..grid.len()).map(|u| (u % 7) as f64).collect();
//! let options = HeatMapOptions {
//!     title: "U-matrix".into(),
//!     bar_label: "mean distance to neighbours".into(),
//!     ..HeatMapOptions::default()
//! };
//! draw_heat_map("u_matrix.png", &grid, &u_matrix, &options).unwrap();
//! ```
//!
//! Bad input gives a [`VizError`], never a panic: mismatched lengths, empty data, units off
//! the grid, and non-finite values where a picture cannot skip them (each function says
//! whether it skips or refuses them).

#![deny(missing_docs)]

mod assignment;
mod axes;
mod colour_bar;
mod colourmap;
mod curves;
mod error;
mod field;
mod forage;
mod grid_cells;
mod heatmap;
mod histogram;
mod labels;
mod layout;
mod legend;
mod map;
mod mosaic;
mod output;
mod palette;
mod panel;
mod planes;
mod qq;
mod scalar;
mod snapshots;
mod text;
mod validate;

pub use assignment::{draw_assignment, AssignmentOptions};
pub use axes::{Corner, COORD_LIMIT};
pub use colourmap::Colourmap;
pub use curves::{draw_curves, CurveOptions, Series};
pub use error::{Result, VizError};
pub use field::{
    draw_field, FieldLine, FieldMark, FieldOptions, FieldScene, LineKind, MarkKind, Segment,
};
pub use forage::{draw_forage, ForageOptions, ForageScene};
pub use heatmap::{draw_heat_map, HeatMapOptions};
pub use histogram::{draw_histogram, HistogramOptions, Marker};
pub use map::{draw_colour_map, MapOptions, UnitLabel};
pub use mosaic::{draw_codebook_mosaic, MosaicOptions};
pub use output::{Format, MAX_PIXELS, MAX_SIDE};
pub use planes::{draw_component_planes, PlanesOptions};
pub use qq::{draw_qq, QqOptions, ReferenceLine};
pub use scalar::Scalar;
pub use snapshots::{draw_snapshot_strip, Snapshot, StripOptions};

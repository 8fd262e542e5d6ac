//! # somkit-explore — an interactive page for a trained map
//!
//! [`Explorer`] turns a map and the samples it is shown with into one self-contained HTML
//! file: script, style and data inline, no request to any network or other file, so it
//! works opened from disk and can be mailed around. The page shows
//!
//! * the map as its real cells (squares, or hexagons for hexagonal grids), coloured by
//!   U-matrix, hits, any component plane, cluster or majority label, with a colour bar;
//! * on hover, a unit's place, hits, label counts and the mean distance of its samples
//!   (and its codebook vector as an image when the samples are images); on click, the
//!   list of its samples (row, label, distance, image);
//! * a scatter of the samples on their first two principal components; dragging over
//!   cells highlights their samples, dragging over samples highlights their cells;
//! * the borders of the map's clusters (grid-restricted Ward, see [`somkit::cluster`]),
//!   with k adjustable in the page (it opens at the k of lowest Davies–Bouldin index);
//! * the quality measures (quantization and topographic error, topographic product,
//!   trustworthiness, neighbourhood preservation, combined error) and the run's history.
//!
//! Everything is computed here, in Rust; the page's script only draws and reacts. Arrays
//! travel as base64 of little-endian bytes, values shown only as colours or grey levels as
//! one byte each: the bundled MNIST (10,000 images) on a 50 × 50 map makes a page of
//! about 14 MB.
//!
//! The script and style are plain files of this crate (`page/`), included at build time.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Som, TrainConfig};
//! use somkit_explore::{Curve, Explorer};
//! let values: Vec<f32> = (0..300).map(|i| ((i * 37) % 100) as f32 / 100.0).collect();
//! let data = Samples::new(&values, 3)?;
//! let grid = Grid::rectangular(4, 4)?;
//! let mut som = Som::initialised(grid, &data, &Init::Pca, 0)?;
//! TrainConfig::batch(5).check(&grid)?.train(&mut som, &data, &mut ())?;
//! let history = vec![Curve { name: "quantization error".into(), points: vec![(0.0, 0.3), (5.0, 0.1)] }];
//! let page = Explorer::new(&som, &data).history(history).render()?;
//! assert!(page.html().contains("<svg id=\"map\""));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod analysis;
mod encode;
mod error;
mod explorer;
mod page;
pub mod palette;

pub use error::{ExploreError, Result};
pub use explorer::{Curve, Explorer, ImageShape, Page, PageFacts};

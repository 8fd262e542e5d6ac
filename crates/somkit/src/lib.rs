//! # somkit — self-organizing maps
//!
//! Kohonen maps on rectangular or hexagonal, planar or toroidal grids, trained online or
//! in batch with a GEMM-based best-matching-unit search.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};
//!
//! let values: Vec<f32> = (0..300).map(|i| ((i * 37) % 100) as f32 / 100.0).collect();
//! let data = Samples::new(&values, 3)?; // 100 samples of dimension 3
//! let grid = Grid::hexagonal(6, 8)?;
//! let mut som = Som::initialised(grid, &data, &Init::Pca, 0)?;
//! let trainer = TrainConfig::batch(20)
//!     .radius(Schedule::linear(4.0, 0.5))
//!     .check(&grid)?; // bad parameters fail here, before any work
//! trainer.train(&mut som, &data, &mut ())?;
//! let quality = som.quality(&data)?;
//! assert!(quality.quantization_error < 0.2);
//! assert!((0.0..=1.0).contains(&quality.topographic_error));
//! # Ok::<(), somkit::SomError>(())
//! ```
//!
//! The crate's README describes how the fast paths work; every one of them is tested
//! against a slow reference implementation.
#![deny(missing_docs)]

pub mod bmu;
pub mod cluster;
pub mod data;
pub mod distance;
pub mod error;
pub mod grid;
pub mod init;
mod kernels;
pub mod labels;
pub mod matches;
mod matmul;
pub mod metrics;
pub mod model_io;
pub mod names;
pub mod neighbourhood;
pub mod preservation;
pub mod projection;
pub mod schedule;
pub mod som;
pub mod supervised;
pub mod train;

pub use bmu::Bmu;
pub use cluster::{ClusterCount, ClusterMethod, Clustering, KMeansConfig, MapClusters, WardTree};
pub use data::{MissingPolicy, Samples};
pub use distance::VectorDistance;
pub use error::{IoError, Result, SomError};
pub use grid::{Grid, Topology};
pub use init::Init;
pub use labels::LabelVotes;
pub use matches::BestMatches;
pub use metrics::Quality;
pub use names::{InitMethod, Named, UnknownName};
pub use neighbourhood::{Kernel, Neighbourhood};
pub use preservation::{RankMeasures, TopologyQuality, TopologySettings};
pub use schedule::Schedule;
pub use som::Som;
pub use train::{
    BatchSums, EpochReport, Mode, Observer, Order, Record, TimeUnit, TrainConfig, TrainReport,
    Trainer,
};

//! # somkit — self-organizing maps
//!
//! Kohonen maps on rectangular or hexagonal, planar or toroidal grids, trained online or
//! in batch with a GEMM-based best-matching-unit search.
#![deny(missing_docs)]

pub mod bmu;
pub mod data;
pub mod distance;
pub mod error;
pub mod grid;
pub mod init;
mod kernels;
pub mod labels;
mod matmul;
pub mod metrics;
pub mod model_io;
pub mod neighbourhood;
pub mod schedule;
pub mod som;
pub mod train;

pub use bmu::Bmu;
pub use data::{MissingPolicy, Samples};
pub use distance::VectorDistance;
pub use error::{Result, SomError};
pub use grid::{Grid, Topology};
pub use init::Init;
pub use labels::LabelVotes;
pub use metrics::Quality;
pub use neighbourhood::{Kernel, Neighbourhood};
pub use schedule::Schedule;
pub use som::Som;
pub use train::{
    EpochReport, Mode, Observer, Order, Record, TimeUnit, TrainConfig, TrainReport, Trainer,
};

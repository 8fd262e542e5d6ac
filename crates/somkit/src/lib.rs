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
mod kernels;
mod matmul;
pub mod neighbourhood;
pub mod schedule;

pub use bmu::Bmu;
pub use data::{MissingPolicy, Samples};
pub use distance::VectorDistance;
pub use error::{Result, SomError};
pub use grid::{Grid, Topology};
pub use neighbourhood::{Kernel, Neighbourhood};
pub use schedule::Schedule;

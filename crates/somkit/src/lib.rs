//! # somkit — self-organizing maps
//!
//! Kohonen maps on rectangular or hexagonal, planar or toroidal grids, trained online or
//! in batch with a GEMM-based best-matching-unit search.
#![deny(missing_docs)]

pub mod error;
pub mod grid;

pub use error::{Result, SomError};
pub use grid::{Grid, Topology};

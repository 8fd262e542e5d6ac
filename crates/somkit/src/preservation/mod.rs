//! How well a map preserves the data's neighbourhoods, beyond the quantization and
//! topographic errors of [`crate::metrics`]:
//!
//! * the topographic product (Bauer & Pawelzik 1992), from the codebook alone: does the
//!   grid order of the units agree with the order of their codebook vectors? (0 when it
//!   does; negative for a map folded into data of higher dimension, positive for one
//!   stretched over data of lower dimension);
//! * trustworthiness and neighbourhood preservation for k neighbours (Venna & Kaski
//!   2001): are samples near each other on the map near each other in the data, and the
//!   other way round? (1 when the k-neighbourhoods agree);
//! * the combined error of Kaski & Lagus (1996): the quantization error plus the path from
//!   the best to the second-best unit through the map's codebook (lower is better).
//!
//! Each lives in its own module with its definition; [`Som::topology_quality`] computes all
//! four, and [`Som::topology_quality_with`] on data of any size (a seeded subset for the
//! rank measures, see [`TopologySettings`]). Every one is tested against a slow
//! implementation of its definition.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Som, TrainConfig};
//! let values: Vec<f32> = (0..400).map(|i| ((i * 37) % 100) as f32 / 100.0).collect();
//! let data = Samples::new(&values, 2)?; // 200 samples of dimension 2
//! let grid = Grid::rectangular(5, 5)?;
//! let mut som = Som::initialised(grid, &data, &Init::Pca, 0)?;
//! TrainConfig::batch(10).check(&grid)?.train(&mut som, &data, &mut ())?;
//! let q = som.topology_quality(&data, 10)?;
//! assert!(q.trustworthiness > 0.5 && q.trustworthiness <= 1.0);
//! assert!(q.combined_error >= som.quality(&data)?.quantization_error);
//! # Ok::<(), somkit::SomError>(())
//! ```

mod combined;
mod pairwise;
mod product;
mod ranks;
mod sampled;

use serde::{Deserialize, Serialize};

use crate::data::Samples;
use crate::error::Result;
use crate::som::Som;

pub use sampled::{RankMeasures, TopologySettings};

/// The neighbourhood-preservation measures of a map on a data set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TopologyQuality {
    /// Topographic product of the codebook against the grid (0 is best).
    pub topographic_product: f64,
    /// Trustworthiness for `neighbours` neighbours (1 is best).
    pub trustworthiness: f64,
    /// Neighbourhood preservation for `neighbours` neighbours (1 is best).
    pub neighbourhood_preservation: f64,
    /// The number of neighbours k of the two rank measures.
    pub neighbours: usize,
    /// The samples the two rank measures compared (all, or a seeded subset).
    pub samples: usize,
    /// Kaski–Lagus combined error (lower is better).
    pub combined_error: f64,
}

impl Som {
    /// The topographic product, trustworthiness and neighbourhood preservation for
    /// `neighbours` neighbours (`1 <= k < samples / 2`), and the combined error, on `data`.
    /// The rank measures compare all pairs of samples: O(N²·D).
    pub fn topology_quality(&self, data: &Samples, neighbours: usize) -> Result<TopologyQuality> {
        let (trustworthiness, neighbourhood_preservation) =
            self.trust_and_preservation(data, neighbours)?;
        Ok(TopologyQuality {
            topographic_product: self.topographic_product()?,
            trustworthiness,
            neighbourhood_preservation,
            neighbours,
            samples: data.len(),
            combined_error: self.combined_error(data)?,
        })
    }
}

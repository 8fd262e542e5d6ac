//! A self-organizing map: a grid, a codebook and a distance — and what a trained map does.
//!
//! ```
//! use somkit::{Grid, Samples, Som};
//! let grid = Grid::rectangular(1, 2).unwrap();
//! let som = Som::new(grid, 2, vec![0.0, 0.0, 1.0, 1.0]).unwrap();
//! let data = [0.9f32, 0.8, 0.1, 0.0];
//! let samples = Samples::new(&data, 2).unwrap();
//! let bmus = som.bmus(&samples).unwrap();
//! assert_eq!((bmus[0].unit, bmus[1].unit), (1, 0));
//! assert_eq!(som.hit_map(&samples).unwrap(), vec![1, 1]);
//! ```

use rayon::prelude::*;

use crate::bmu::{self, Bmu, CodebookRef};
use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::error::{Result, SomError};
use crate::grid::Grid;
use crate::labels::LabelVotes;

/// The largest codebook [`Som::new`] will allocate, in bytes, unless told otherwise.
pub const DEFAULT_MEMORY_LIMIT: u128 = 16 << 30;

/// Fails with [`SomError::WeightOutOfRange`] (naming `what`) for the first weight of
/// `codebook` (row-major, `dim` columns) that is not finite or beyond
/// [`crate::data::max_magnitude`]`(dim)`.
pub(crate) fn check_weights(what: &'static str, codebook: &[f32], dim: usize) -> Result<()> {
    let bound = crate::data::max_magnitude(dim);
    match codebook.iter().position(|v| v.is_nan() || v.abs() > bound) {
        None => Ok(()),
        Some(pos) => Err(SomError::WeightOutOfRange {
            what,
            unit: pos / dim,
            component: pos % dim,
            value: codebook[pos],
            bound,
            dim,
        }),
    }
}

/// A self-organizing map.
#[derive(Debug, Clone, PartialEq)]
pub struct Som {
    grid: Grid,
    dim: usize,
    distance: VectorDistance,
    codebook: Vec<f32>,
    labels: Option<LabelVotes>,
}

impl Som {
    /// A map with the given codebook (`grid.len() × dim` values, row-major, each finite and
    /// within [`crate::data::max_magnitude`]`(dim)`).
    pub fn new(grid: Grid, dim: usize, codebook: Vec<f32>) -> Result<Self> {
        if dim == 0 {
            return Err(SomError::ZeroDimension);
        }
        let expected = grid.len().checked_mul(dim);
        if expected != Some(codebook.len()) {
            return Err(SomError::DimensionMismatch {
                what: "codebook length",
                expected: expected.unwrap_or(usize::MAX),
                found: codebook.len(),
            });
        }
        check_weights("codebook", &codebook, dim)?;
        Ok(Som {
            grid,
            dim,
            distance: VectorDistance::Euclidean,
            codebook,
            labels: None,
        })
    }

    /// Allocates a zeroed codebook, refusing before allocation when it would exceed
    /// `limit` bytes (or when the allocator refuses).
    pub(crate) fn allocate(grid: Grid, dim: usize, limit: u128) -> Result<Vec<f32>> {
        let bytes = grid.len() as u128 * dim as u128 * 4;
        let too_large = || SomError::MapTooLarge {
            rows: grid.rows(),
            cols: grid.cols(),
            dim,
            bytes,
            limit,
        };
        if bytes > limit {
            return Err(too_large());
        }
        let len = grid.len() * dim;
        let mut v = Vec::new();
        v.try_reserve_exact(len).map_err(|_| too_large())?;
        v.resize(len, 0.0);
        Ok(v)
    }

    /// The same map measuring sample-to-unit distances with `distance`.
    pub fn with_distance(mut self, distance: VectorDistance) -> Self {
        self.distance = distance;
        self
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Number of units.
    pub fn units(&self) -> usize {
        self.grid.len()
    }

    /// Dimension of the codebook vectors.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The distance used to find best-matching units.
    pub fn distance(&self) -> VectorDistance {
        self.distance
    }

    /// All codebook vectors, `units × dim`, row-major.
    pub fn codebook(&self) -> &[f32] {
        &self.codebook
    }

    pub(crate) fn codebook_mut(&mut self) -> &mut [f32] {
        &mut self.codebook
    }

    pub(crate) fn codebook_ref(&self) -> CodebookRef<'_> {
        CodebookRef {
            values: &self.codebook,
            dim: self.dim,
        }
    }

    /// The codebook vector of one unit.
    pub fn weights(&self, unit: usize) -> &[f32] {
        &self.codebook[unit * self.dim..(unit + 1) * self.dim]
    }

    /// The label votes, if any were recorded.
    pub fn labels(&self) -> Option<&LabelVotes> {
        self.labels.as_ref()
    }

    /// Attaches label votes (see [`Som::vote_labels`]).
    pub fn set_labels(&mut self, labels: LabelVotes) -> Result<()> {
        if labels.units() != self.units() {
            return Err(SomError::DimensionMismatch {
                what: "label votes",
                expected: self.units(),
                found: labels.units(),
            });
        }
        self.labels = Some(labels);
        Ok(())
    }

    pub(crate) fn check_dim(&self, data: &Samples) -> Result<()> {
        if data.dim() != self.dim {
            return Err(SomError::DimensionMismatch {
                what: "data",
                expected: self.dim,
                found: data.dim(),
            });
        }
        Ok(())
    }

    /// Best-matching unit and distance of every sample.
    pub fn bmus(&self, data: &Samples) -> Result<Vec<Bmu>> {
        Ok(self.best_matches(data)?.bmus())
    }

    /// Best-matching unit of a single sample (NaN components count as missing).
    pub fn bmu(&self, x: &[f32]) -> Result<Bmu> {
        let data = Samples::with_missing(x, x.len().max(1))?;
        self.check_dim(&data)?;
        let (unit, score) =
            bmu::best_unit(x, self.codebook_ref(), self.distance, data.has_missing());
        Ok(Bmu {
            unit,
            distance: self.distance.distance_from_score(score),
        })
    }

    /// How many samples each unit wins (the activation response).
    pub fn hit_map(&self, data: &Samples) -> Result<Vec<u64>> {
        let mut hits = vec![0u64; self.units()];
        for b in self.bmus(data)? {
            hits[b.unit] += 1;
        }
        Ok(hits)
    }

    /// The U-matrix: for every unit, the mean distance between its codebook vector and
    /// those of its grid neighbours (the same neighbours as the topographic error).
    pub fn u_matrix(&self) -> Vec<f64> {
        (0..self.units())
            .into_par_iter()
            .map(|k| {
                let neighbours = self.grid.neighbours(k);
                if neighbours.is_empty() {
                    return 0.0;
                }
                let sum: f64 = neighbours
                    .iter()
                    .map(|&j| self.distance.distance(self.weights(k), self.weights(j)))
                    .sum();
                sum / neighbours.len() as f64
            })
            .collect()
    }

    /// Component plane `feature`: that component of every unit's codebook vector.
    pub fn component_plane(&self, feature: usize) -> Result<Vec<f32>> {
        if feature >= self.dim {
            return Err(SomError::param(
                "feature",
                feature,
                "must be below the codebook dimension",
            ));
        }
        Ok(self
            .codebook
            .chunks_exact(self.dim)
            .map(|w| w[feature])
            .collect())
    }

    /// Counts, for every unit, the labels of the samples it wins, and keeps the votes in
    /// the map. `labels[i]` is the class of sample `i`; classes are the distinct labels in
    /// sorted order.
    pub fn vote_labels<L: AsRef<str>>(&mut self, data: &Samples, labels: &[L]) -> Result<()> {
        if labels.len() != data.len() {
            return Err(SomError::LabelCountMismatch {
                labels: labels.len(),
                samples: data.len(),
            });
        }
        let bmus = self.bmus(data)?;
        let votes = LabelVotes::count(self.units(), &bmus, labels);
        self.labels = Some(votes);
        Ok(())
    }

    /// Class of every sample: the majority label of its best-matching unit, or, when that
    /// unit won no labelled sample, the label of the nearest labelled unit.
    pub fn classify(&self, data: &Samples) -> Result<Vec<String>> {
        self.check_dim(data)?;
        let votes = self.labels.as_ref().ok_or(SomError::NoLabels)?;
        let majority: Vec<Option<usize>> = (0..self.units()).map(|k| votes.majority(k)).collect();
        let labelled: Vec<usize> = (0..self.units())
            .filter(|&k| majority[k].is_some())
            .collect();
        if labelled.is_empty() {
            return Err(SomError::NoLabels);
        }
        let bmus = self.bmus(data)?;
        let classes = votes.classes();
        Ok((0..data.len())
            .into_par_iter()
            .map(|i| {
                let class = match majority[bmus[i].unit] {
                    Some(c) => c,
                    None => {
                        let x = data.row(i);
                        let score = |k: usize| {
                            if data.row_has_missing(i) {
                                self.distance.score_with_missing(x, self.weights(k))
                            } else {
                                self.distance.score(x, self.weights(k))
                            }
                        };
                        let mut best = (labelled[0], score(labelled[0]));
                        for &k in &labelled[1..] {
                            let s = score(k);
                            if s < best.1 {
                                best = (k, s);
                            }
                        }
                        majority[best.0].expect("labelled unit")
                    }
                };
                classes[class].clone()
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_checks_the_codebook() {
        let g = Grid::rectangular(2, 2).unwrap();
        assert!(matches!(
            Som::new(g, 3, vec![0.0; 11]),
            Err(SomError::DimensionMismatch { .. })
        ));
        assert!(Som::new(g, 1, vec![0.0, 1.0, f32::NAN, 0.0]).is_err());
        assert!(Som::new(g, 0, vec![]).is_err());
    }

    #[test]
    fn huge_maps_are_refused_before_allocating() {
        let g = Grid::rectangular(100_000, 100_000).unwrap();
        let err = Som::allocate(g, 784, DEFAULT_MEMORY_LIMIT).unwrap_err();
        match err {
            SomError::MapTooLarge { bytes, .. } => {
                assert_eq!(bytes, 100_000u128 * 100_000 * 784 * 4)
            }
            e => panic!("{e}"),
        }
    }

    #[test]
    fn u_matrix_by_hand() {
        // 1 x 3 line with weights 0, 1, 3: means 1, (1+2)/2, 2
        let som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 1.0, 3.0]).unwrap();
        assert_eq!(som.u_matrix(), vec![1.0, 1.5, 2.0]);
        assert_eq!(som.component_plane(0).unwrap(), vec![0.0, 1.0, 3.0]);
        assert!(som.component_plane(1).is_err());
    }

    #[test]
    fn classification_falls_back_to_the_nearest_labelled_unit() {
        let mut som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 5.0, 10.0]).unwrap();
        let train = [0.1f32, 9.9];
        let data = Samples::new(&train, 1).unwrap();
        som.vote_labels(&data, &["low", "high"]).unwrap();
        let test = [0.2f32, 4.0, 6.0, 11.0];
        let t = Samples::new(&test, 1).unwrap();
        assert_eq!(
            som.classify(&t).unwrap(),
            vec!["low", "low", "high", "high"]
        );
        let unlabelled = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 5.0, 10.0]).unwrap();
        assert_eq!(unlabelled.classify(&t).unwrap_err(), SomError::NoLabels);
    }
}

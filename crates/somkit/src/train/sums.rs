//! The sufficient statistics of a batch epoch: per unit, the sum of the samples it wins
//! and their count.
//!
//! A batch epoch needs nothing else from the data, so the sums of several slices of a data
//! set — on several threads, processes or machines — can be added ([`BatchSums::merge`])
//! and applied once ([`crate::Trainer::apply_batch_sums`]). Sums are kept in f64 so that
//! adding partial sums in a fixed order gives the same map as one pass over all the data
//! to f32 precision.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Som, TrainConfig};
//! let x: Vec<f32> = (0..40).map(|i| (i % 7) as f32).collect();
//! let grid = Grid::rectangular(2, 2).unwrap();
//! let all = Samples::new(&x, 2).unwrap();
//! let som = Som::initialised(grid, &all, &Init::Pca, 0).unwrap();
//! // Two halves, summed separately and merged...
//! let mut sums = som.batch_sums(&Samples::new(&x[..20], 2).unwrap()).unwrap();
//! sums.merge(&som.batch_sums(&Samples::new(&x[20..], 2).unwrap()).unwrap()).unwrap();
//! // ...equal the sums over all the data.
//! assert_eq!(sums, som.batch_sums(&all).unwrap());
//! let trainer = TrainConfig::batch(3).check(&grid).unwrap();
//! let mut a = som.clone();
//! trainer.apply_batch_sums(&mut a, &sums, 0).unwrap();
//! let mut b = som.clone();
//! trainer.train_epochs(&mut b, &all, 0..1, &mut ()).unwrap();
//! assert_eq!(a.codebook(), b.codebook());
//! ```

use rayon::prelude::*;

use crate::bmu;
use crate::data::Samples;
use crate::error::{Result, SomError};
use crate::som::Som;

/// Per-unit sums and counts of the samples each unit wins.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchSums {
    units: usize,
    dim: usize,
    count_cols: usize,
    sums: Vec<f64>,
    counts: Vec<f64>,
}

impl BatchSums {
    /// All-zero sums for `units` units of dimension `dim`; with `per_component` the counts
    /// are kept per component (needed when values are missing).
    pub fn zeros(units: usize, dim: usize, per_component: bool) -> Self {
        let count_cols = if per_component { dim } else { 1 };
        BatchSums {
            units,
            dim,
            count_cols,
            sums: vec![0.0; units * dim],
            counts: vec![0.0; units * count_cols],
        }
    }

    /// Number of units.
    pub fn units(&self) -> usize {
        self.units
    }

    /// Dimension of the sums.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Columns of the counts: 1, or `dim` when counted per component.
    pub fn count_cols(&self) -> usize {
        self.count_cols
    }

    /// Σx per unit, `units × dim`, row-major.
    pub fn sums(&self) -> &[f64] {
        &self.sums
    }

    /// Counts per unit, `units × count_cols`, row-major.
    pub fn counts(&self) -> &[f64] {
        &self.counts
    }

    /// Mutable sums and counts, for reductions done elsewhere (e.g. an MPI all-reduce).
    pub fn buffers_mut(&mut self) -> (&mut [f64], &mut [f64]) {
        (&mut self.sums, &mut self.counts)
    }

    /// Counts kept per component, expanding single counts if needed.
    pub fn into_per_component(self) -> Self {
        if self.count_cols == self.dim {
            return self;
        }
        let counts = self
            .counts
            .iter()
            .flat_map(|&c| std::iter::repeat_n(c, self.dim))
            .collect();
        BatchSums {
            count_cols: self.dim,
            counts,
            ..self
        }
    }

    /// Adds `other` (sums of other samples on the same map) to these sums.
    pub fn merge(&mut self, other: &BatchSums) -> Result<()> {
        if other.units != self.units || other.dim != self.dim {
            return Err(SomError::DimensionMismatch {
                what: "batch sums",
                expected: self.units * self.dim,
                found: other.units * other.dim,
            });
        }
        if other.count_cols != self.count_cols {
            let mine = std::mem::replace(self, BatchSums::zeros(0, 0, false));
            *self = mine.into_per_component();
            let theirs = other.clone().into_per_component();
            return self.merge(&theirs);
        }
        for (a, b) in self.sums.iter_mut().zip(&other.sums) {
            *a += b;
        }
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a += b;
        }
        Ok(())
    }
}

impl Som {
    /// The batch sums of `data` on this map: best-matching units, then per unit the sum
    /// (in sample order, f64) and count of the samples it wins.
    pub fn batch_sums(&self, data: &Samples) -> Result<BatchSums> {
        self.check_dim(data)?;
        Ok(batch_sums(self, data))
    }
}

pub(crate) fn batch_sums(som: &Som, data: &Samples) -> BatchSums {
    let best = bmu::search(data, som.codebook_ref(), som.distance());
    batch_sums_from(som, data, &best)
}

/// [`batch_sums`] from the best matches `best` of `data` on `som`.
pub(crate) fn batch_sums_from(som: &Som, data: &Samples, best: &[bmu::BestTwo]) -> BatchSums {
    let dim = som.dim();
    let units = som.units();
    // Counting sort of the samples by winner keeps the summation order fixed.
    let mut starts = vec![0usize; units + 1];
    for b in best {
        starts[b.first as usize + 1] += 1;
    }
    for k in 0..units {
        starts[k + 1] += starts[k];
    }
    let mut fill = starts.clone();
    let mut by_unit = vec![0usize; best.len()];
    for (i, b) in best.iter().enumerate() {
        let k = b.first as usize;
        by_unit[fill[k]] = i;
        fill[k] += 1;
    }
    let with_missing = data.has_missing();
    let mut out = BatchSums::zeros(units, dim, with_missing);
    let cc = out.count_cols;
    let (sums, counts) = out.buffers_mut();
    sums.par_chunks_mut(dim)
        .zip(counts.par_chunks_mut(cc))
        .enumerate()
        .with_min_len(8)
        .for_each(|(k, (sum, count))| {
            for &i in &by_unit[starts[k]..starts[k + 1]] {
                let x = data.row(i);
                if with_missing {
                    for c in 0..dim {
                        if !x[c].is_nan() {
                            sum[c] += x[c] as f64;
                            count[c] += 1.0;
                        }
                    }
                } else {
                    // s + 1·x = s + x exactly: the vector kernel changes no bit.
                    crate::kernels::add_scaled(sum, x, 1.0);
                    count[0] += 1.0;
                }
            }
        });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Grid, Init};

    #[test]
    fn merging_expands_counts_when_one_side_has_missing_values() {
        let grid = Grid::line(2).unwrap();
        let x = [0.0f32, 0.0, 10.0, 10.0];
        let plain = Samples::new(&x, 2).unwrap();
        let som = Som::initialised(grid, &plain, &Init::Pca, 0).unwrap();
        let y = [f32::NAN, 1.0];
        let gappy = Samples::with_missing(&y, 2).unwrap();
        let mut a = som.batch_sums(&plain).unwrap();
        let b = som.batch_sums(&gappy).unwrap();
        assert_eq!((a.count_cols(), b.count_cols()), (1, 2));
        a.merge(&b).unwrap();
        assert_eq!(a.count_cols(), 2);
        // Unit 0 won (0, 0) and (NaN, 1): counts 1 and 2 per component.
        assert_eq!(&a.counts()[..2], &[1.0, 2.0]);
        assert_eq!(&a.sums()[..2], &[0.0, 1.0]);
        let wrong = BatchSums::zeros(3, 2, false);
        assert!(a.merge(&wrong).is_err());
    }
}

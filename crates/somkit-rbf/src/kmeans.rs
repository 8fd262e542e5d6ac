//! k-means clustering (Lloyd's algorithm with k-means++ seeding), for RBF centres.
//!
//! Seeding picks the first centre uniformly and each next one with probability
//! proportional to the squared distance to the nearest centre chosen so far (Arthur &
//! Vassilvitskii, 2007), from a generator seeded by `seed`. Each iteration assigns every
//! sample to its nearest centre (ties to the lower index; in parallel, one sample per
//! task, so the result does not depend on the thread count), then moves each centre to
//! the mean of its samples; a centre left without samples stays where it is. It stops
//! when no centre moves more than `tolerance` or after `max_iterations`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::data::{squared_distance, Rows};
use crate::error::{RbfError, Result};

/// Parameters of k-means.
#[derive(Debug, Clone, PartialEq)]
pub struct KMeans {
    /// Number of centres k ≥ 1.
    pub k: usize,
    /// Most Lloyd iterations (default 100).
    pub max_iterations: usize,
    /// Stop when no centre moves more than this (default 1e-9).
    pub tolerance: f64,
    /// Seed of the k-means++ seeding.
    pub seed: u64,
}

impl KMeans {
    /// k centres with the defaults.
    pub fn new(k: usize) -> Self {
        KMeans {
            k,
            max_iterations: 100,
            tolerance: 1e-9,
            seed: 0,
        }
    }

    /// The same with another seed.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Checks the parameters.
    pub fn check(&self) -> Result<()> {
        if self.k == 0 {
            return Err(RbfError::InvalidParameter {
                name: "k",
                value: "0".into(),
                reason: "at least one centre is needed",
            });
        }
        if !(self.tolerance.is_finite() && self.tolerance >= 0.0) {
            return Err(RbfError::InvalidParameter {
                name: "tolerance",
                value: self.tolerance.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        Ok(())
    }

    /// The k centres of `data`, row-major (k × dim). Errors when the data has fewer than
    /// k distinct samples.
    ///
    /// ```
    /// use somkit_rbf::{KMeans, Rows};
    /// let v = [0.0, 0.1, 0.2, 10.0, 10.1, 10.2];
    /// let c = KMeans::new(2).fit(&Rows::new(&v, 1, "input")?)?;
    /// let mut c = c; c.sort_by(f64::total_cmp);
    /// assert!((c[0] - 0.1).abs() < 1e-12 && (c[1] - 10.1).abs() < 1e-12);
    /// # Ok::<(), somkit_rbf::RbfError>(())
    /// ```
    pub fn fit(&self, data: &Rows) -> Result<Vec<f64>> {
        self.check()?;
        let mut centres = self.seeding(data)?;
        for _ in 0..self.max_iterations {
            let nearest = nearest_centres(data, &centres);
            let moved = self.update(data, &nearest, &mut centres);
            if moved <= self.tolerance {
                break;
            }
        }
        Ok(centres)
    }

    fn seeding(&self, data: &Rows) -> Result<Vec<f64>> {
        let (n, d) = (data.len(), data.dim());
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut centres = Vec::with_capacity(self.k * d);
        centres.extend_from_slice(data.row(rng.random_range(0..n)));
        let mut nearest: Vec<f64> = (0..n)
            .map(|i| squared_distance(data.row(i), &centres[..d]))
            .collect();
        for c in 1..self.k {
            let total: f64 = nearest.iter().sum();
            if total <= 0.0 {
                return Err(RbfError::TooFewSamples {
                    centres: self.k,
                    distinct: c,
                });
            }
            let mut pick = rng.random::<f64>() * total;
            let mut chosen = n - 1;
            for (i, &w) in nearest.iter().enumerate() {
                if pick < w {
                    chosen = i;
                    break;
                }
                pick -= w;
            }
            // Rounding can land on a sample already chosen; take the farthest instead.
            if nearest[chosen] == 0.0 {
                chosen = (0..n)
                    .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]))
                    .expect("data is not empty");
            }
            let new = data.row(chosen).to_vec();
            for (i, v) in nearest.iter_mut().enumerate() {
                *v = v.min(squared_distance(data.row(i), &new));
            }
            centres.extend_from_slice(&new);
        }
        Ok(centres)
    }

    /// Moves each centre to the mean of its samples; returns the largest move.
    fn update(&self, data: &Rows, nearest: &[usize], centres: &mut [f64]) -> f64 {
        let d = data.dim();
        let mut sums = vec![0.0; centres.len()];
        let mut counts = vec![0usize; self.k];
        for (i, &c) in nearest.iter().enumerate() {
            counts[c] += 1;
            for (s, x) in sums[c * d..(c + 1) * d].iter_mut().zip(data.row(i)) {
                *s += x;
            }
        }
        let mut moved: f64 = 0.0;
        for c in 0..self.k {
            if counts[c] == 0 {
                continue;
            }
            let centre = &mut centres[c * d..(c + 1) * d];
            let mean: Vec<f64> = sums[c * d..(c + 1) * d]
                .iter()
                .map(|s| s / counts[c] as f64)
                .collect();
            moved = moved.max(squared_distance(centre, &mean).sqrt());
            centre.copy_from_slice(&mean);
        }
        moved
    }
}

/// The nearest centre of every sample (ties to the lower index).
pub(crate) fn nearest_centres(data: &Rows, centres: &[f64]) -> Vec<usize> {
    let d = data.dim();
    (0..data.len())
        .into_par_iter()
        .map(|i| {
            let x = data.row(i);
            let mut best = (0, f64::INFINITY);
            for (c, centre) in centres.chunks_exact(d).enumerate() {
                let dist = squared_distance(x, centre);
                if dist < best.1 {
                    best = (c, dist);
                }
            }
            best.0
        })
        .collect()
}

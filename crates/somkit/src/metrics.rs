//! How good a map is: quantization error, topographic error, distortion and the loss
//! √Σᵢ‖xᵢ − w_bmu(i)‖².
//!
//! ```
//! use somkit::{Grid, Samples, Som};
//! let som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 1.0, 2.0]).unwrap();
//! let data = [0.0f32, 0.4, 2.0];
//! let q = som.quality(&Samples::new(&data, 1).unwrap()).unwrap();
//! assert!((q.quantization_error - 0.4 / 3.0).abs() < 1e-6);
//! // 0.4's best units are 0 and 1: neighbours. 2.0's are 2 and 1: neighbours.
//! assert_eq!(q.topographic_error, 0.0);
//! ```

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::bmu;
use crate::data::Samples;
use crate::error::Result;
use crate::kernels;
use crate::matches::BestMatches;
use crate::neighbourhood::Neighbourhood;
use crate::preservation::TopologyQuality;
use crate::som::Som;

/// The map's quality on a data set, from one best-matching-unit search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quality {
    /// Mean distance between a sample and its best-matching unit.
    pub quantization_error: f64,
    /// Share of samples whose best and second-best units are not grid neighbours
    /// (8-neighbourhood on rectangular grids, 6 on hexagonal, wrapping on toroidal grids).
    pub topographic_error: f64,
    /// The loss: the euclidean norm of all residuals, √Σᵢ‖xᵢ − w_bmu(i)‖².
    pub loss: f64,
    /// The neighbourhood-preservation measures (topographic product, trustworthiness,
    /// neighbourhood preservation, combined error): filled by
    /// [`Som::quality_with_topology`], `None` from [`Som::quality`], which makes one
    /// best-matching-unit search only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub topology: Option<TopologyQuality>,
}

impl Som {
    /// Quantization error, topographic error and loss on `data`.
    pub fn quality(&self, data: &Samples) -> Result<Quality> {
        self.quality_from(data, &self.best_matches(data)?)
    }

    /// [`Som::quality`] from best matches already found on `data` (an error when they are
    /// not this map's on it, see [`BestMatches`]).
    pub fn quality_from(&self, data: &Samples, matches: &BestMatches) -> Result<Quality> {
        self.check_matches(data, matches)?;
        let best = &matches.pairs;
        let grid = self.grid();
        let n = data.len() as f64;
        // Per sample in parallel, summed in sample order: the same sums at any thread count.
        let per_sample: Vec<(f64, u64, f64)> = best
            .par_iter()
            .enumerate()
            .with_min_len(256)
            .map(|(i, b)| {
                let dist = self.distance().distance_from_score(b.first_score);
                let te = (self.units() > 1
                    && !grid.are_neighbours(b.first as usize, b.second as usize))
                    as u64;
                let res = residual_sq(data, i, self.weights(b.first as usize));
                (dist, te, res)
            })
            .collect();
        let (qe_sum, te_count, loss_sq) = per_sample
            .iter()
            .fold((0.0, 0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1, a.2 + b.2));
        Ok(Quality {
            quantization_error: qe_sum / n,
            topographic_error: te_count as f64 / n,
            loss: loss_sq.sqrt(),
            topology: None,
        })
    }

    /// Mean distance between each sample and its best-matching unit.
    pub fn quantization_error(&self, data: &Samples) -> Result<f64> {
        Ok(self.quality(data)?.quantization_error)
    }

    /// Share of samples whose best and second-best units are not grid neighbours.
    pub fn topographic_error(&self, data: &Samples) -> Result<f64> {
        Ok(self.quality(data)?.topographic_error)
    }

    /// The energy a SOM minimises, Σᵢ Σₖ h(bmu(i), k; σ)·‖xᵢ − wₖ‖² (squared euclidean),
    /// computed per best-matching unit j from the sums Qⱼ = Σ‖x‖², Sⱼ = Σx and counts nⱼ:
    /// Σⱼ Σₖ h(j, k)·(Qⱼ − 2·Sⱼ·wₖ + nⱼ‖wₖ‖²), visiting only the units k inside the
    /// neighbourhood's support.
    pub fn distortion(
        &self,
        data: &Samples,
        neighbourhood: &Neighbourhood,
        sigma: f64,
    ) -> Result<f64> {
        self.distortion_from(data, &self.best_matches(data)?, neighbourhood, sigma)
    }

    /// [`Som::distortion`] from best matches already found on `data` (an error when they
    /// are not this map's on it, see [`BestMatches`]).
    pub fn distortion_from(
        &self,
        data: &Samples,
        matches: &BestMatches,
        neighbourhood: &Neighbourhood,
        sigma: f64,
    ) -> Result<f64> {
        self.check_matches(data, matches)?;
        let dim = self.dim();
        let units = self.units();
        let best = &matches.pairs;
        if data.has_missing() {
            // Rows with missing values: sum over observed components directly.
            return Ok(self.distortion_direct(data, best, neighbourhood, sigma));
        }
        let mut sums = vec![0f64; units * dim];
        let mut sq = vec![0f64; units];
        let mut counts = vec![0f64; units];
        for (i, b) in best.iter().enumerate() {
            let j = b.first as usize;
            let x = data.row(i);
            for (s, v) in sums[j * dim..(j + 1) * dim].iter_mut().zip(x) {
                *s += *v as f64;
            }
            sq[j] += x.iter().map(|v| (*v as f64) * (*v as f64)).sum::<f64>();
            counts[j] += 1.0;
        }
        let won: Vec<usize> = (0..units).filter(|&j| counts[j] > 0.0).collect();
        // The means Sⱼ/nⱼ lie within the data's range, where f32 dot products with the
        // codebook cannot overflow (the sums themselves could); the count comes back in f64.
        let m32: Vec<f32> = won
            .iter()
            .flat_map(|&j| {
                let n = counts[j];
                sums[j * dim..(j + 1) * dim]
                    .iter()
                    .map(move |v| (*v / n) as f32)
            })
            .collect();
        let w = self.codebook();
        let w2: Vec<f64> = w
            .chunks_exact(dim)
            .map(|r| kernels::dot(r, r) as f64)
            .collect();
        let grid = self.grid();
        let radius = neighbourhood.support_radius(sigma);
        // Per unit in parallel, summed in unit order: the same at any thread count.
        let per_unit: Vec<f64> = won
            .par_iter()
            .enumerate()
            .map(|(row, &j)| {
                let m_j = &m32[row * dim..(row + 1) * dim];
                let mut acc = 0f64;
                grid.for_each_within(j, radius, |k, d2| {
                    let h = neighbourhood.weight_sq(d2, sigma);
                    if h != 0.0 {
                        let dot = counts[j] * kernels::dot(m_j, &w[k * dim..(k + 1) * dim]) as f64;
                        acc += h * (sq[j] - 2.0 * dot + counts[j] * w2[k]);
                    }
                });
                acc
            })
            .collect();
        let total: f64 = per_unit.iter().sum();
        Ok(total.max(0.0))
    }

    fn distortion_direct(
        &self,
        data: &Samples,
        best: &[bmu::BestTwo],
        neighbourhood: &Neighbourhood,
        sigma: f64,
    ) -> f64 {
        let radius = neighbourhood.support_radius(sigma);
        (0..data.len())
            .into_par_iter()
            .map(|i| {
                let mut acc = 0f64;
                self.grid()
                    .for_each_within(best[i].first as usize, radius, |k, d2| {
                        let h = neighbourhood.weight_sq(d2, sigma);
                        if h != 0.0 {
                            acc += h * residual_sq(data, i, self.weights(k));
                        }
                    });
                acc
            })
            .sum()
    }
}

/// ‖x − w‖² over the observed components of sample `i`, rescaled for missing values.
fn residual_sq(data: &Samples, i: usize, w: &[f32]) -> f64 {
    let x = data.row(i);
    if data.row_has_missing(i) {
        crate::distance::VectorDistance::Euclidean.score_with_missing(x, w) as f64
    } else {
        x.iter()
            .zip(w)
            .map(|(a, b)| (*a as f64 - *b as f64).powi(2))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use crate::neighbourhood::Kernel;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random_som(grid: Grid, dim: usize, seed: u64) -> (Som, Vec<f32>) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let w: Vec<f32> = (0..grid.len() * dim).map(|_| rng.random()).collect();
        let x: Vec<f32> = (0..97 * dim).map(|_| rng.random()).collect();
        (Som::new(grid, dim, w).unwrap(), x)
    }

    #[test]
    fn measures_are_the_same_at_any_thread_count() {
        let grid = Grid::rectangular(30, 30).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let w: Vec<f32> = (0..grid.len() * 20).map(|_| rng.random()).collect();
        let x: Vec<f32> = (0..5_000 * 20).map(|_| rng.random()).collect();
        let som = Som::new(grid, 20, w).unwrap();
        let data = Samples::new(&x, 20).unwrap();
        let h = Neighbourhood::new(Kernel::Gaussian);
        let measure = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    let q = som.quality(&data).unwrap();
                    let d = som.distortion(&data, &h, 2.5).unwrap();
                    (
                        q.quantization_error.to_bits(),
                        q.loss.to_bits(),
                        d.to_bits(),
                    )
                })
        };
        let one = measure(1);
        for threads in [2, 3, 7] {
            assert_eq!(measure(threads), one, "{threads} threads");
        }
    }

    #[test]
    fn distortion_matches_the_definition() {
        for grid in [
            Grid::rectangular(4, 5).unwrap(),
            Grid::hexagonal(4, 4).unwrap().into_toroidal().unwrap(),
        ] {
            let (som, x) = random_som(grid, 20, 3);
            let data = Samples::new(&x, 20).unwrap();
            for kernel in [Kernel::Gaussian, Kernel::Bubble, Kernel::Triangle] {
                let h = Neighbourhood::new(kernel);
                let fast = som.distortion(&data, &h, 1.3).unwrap();
                let bmus = som.bmus(&data).unwrap();
                let mut slow = 0f64;
                for (i, b) in bmus.iter().enumerate() {
                    for k in 0..som.units() {
                        let d2 = grid.squared_distance(b.unit, k);
                        slow += h.weight_sq(d2, 1.3) * residual_sq(&data, i, som.weights(k));
                    }
                }
                assert!(
                    (fast - slow).abs() <= 1e-4 * slow,
                    "{kernel:?}: {fast} vs {slow}"
                );
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn metrics_are_non_negative_and_te_is_a_share(
            rows in 1usize..5,
            cols in 1usize..5,
            hex in proptest::bool::ANY,
            toroidal in proptest::bool::ANY,
            dim in 1usize..20,
            n in 1usize..40,
            seed in 0u64..1000,
            sigma in 0.1f64..3.0,
        ) {
            let topology = if hex { crate::Topology::Hexagonal } else { crate::Topology::Rectangular };
            let rows = if hex && toroidal { rows * 2 } else { rows };
            let grid = Grid::new(rows, cols, topology, toroidal).unwrap();
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let w: Vec<f32> = (0..grid.len() * dim).map(|_| rng.random::<f32>() * 4.0 - 2.0).collect();
            let x: Vec<f32> = (0..n * dim).map(|_| rng.random::<f32>() * 4.0 - 2.0).collect();
            let som = Som::new(grid, dim, w).unwrap();
            let data = Samples::new(&x, dim).unwrap();
            let q = som.quality(&data).unwrap();
            proptest::prop_assert!(q.quantization_error >= 0.0);
            proptest::prop_assert!(q.loss >= 0.0);
            proptest::prop_assert!((0.0..=1.0).contains(&q.topographic_error));
            let d = som.distortion(&data, &Neighbourhood::new(Kernel::Gaussian), sigma).unwrap();
            proptest::prop_assert!(d >= 0.0);
            for b in som.bmus(&data).unwrap() {
                proptest::prop_assert!(b.distance >= 0.0 && b.unit < grid.len());
            }
        }
    }

    #[test]
    fn topographic_error_counts_non_neighbours() {
        // Units 0 and 2 of a line hold the same vector: samples there have BMUs 0 and 2.
        let som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 5.0, 0.0]).unwrap();
        let x = [0.0f32, 5.0];
        let q = som.quality(&Samples::new(&x, 1).unwrap()).unwrap();
        assert_eq!(q.topographic_error, 0.5);
        assert_eq!(q.quantization_error, 0.0);
    }
}

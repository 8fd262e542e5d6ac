//! k-means on the codebook vectors: Lloyd's iterations from k-means++ starts.
//!
//! Each restart draws k-means++ centres (the first uniformly, each next one with
//! probability proportional to its squared distance to the nearest centre chosen so far),
//! then alternates two steps until no unit changes cluster or the iteration limit is
//! reached: every unit joins its nearest centre (squared euclidean, ties to the lower
//! centre; the unit-to-centre products come from one GEMM), and every centre moves to the
//! mean of its units. A cluster left empty takes the unit farthest from its own centre.
//! The restart with the lowest inertia (Σ squared distance to the centre, in f64) wins,
//! ties to the earlier restart. Restart r draws from its own seeded stream, so the result
//! does not depend on how many threads run the restarts.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::cluster::{best_of, davies_bouldin, ClusterCount, Clustering, MapClusters};
use crate::error::{Result, SomError};
use crate::matmul;
use crate::som::Som;

/// Parameters of k-means on a map's codebook; [`KMeansConfig::check`] turns them into a
/// [`KMeans`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KMeansConfig {
    count: ClusterCount,
    restarts: usize,
    max_iterations: usize,
    seed: u64,
}

impl KMeansConfig {
    /// k-means making `count` clusters, with 10 restarts of at most 300 iterations, seed 0.
    pub fn new(count: ClusterCount) -> Self {
        KMeansConfig {
            count,
            restarts: 10,
            max_iterations: 300,
            seed: 0,
        }
    }

    /// Sets the seed of the k-means++ starts.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Sets how many starts to try (the best is kept).
    pub fn restarts(mut self, restarts: usize) -> Self {
        self.restarts = restarts;
        self
    }

    /// Sets the largest number of Lloyd iterations of one start.
    pub fn max_iterations(mut self, max_iterations: usize) -> Self {
        self.max_iterations = max_iterations;
        self
    }

    /// Checks the parameters.
    pub fn check(&self) -> Result<KMeans> {
        self.count.check()?;
        if self.restarts == 0 {
            return Err(SomError::param("restarts", 0, "must be at least 1"));
        }
        if self.max_iterations == 0 {
            return Err(SomError::param("max iterations", 0, "must be at least 1"));
        }
        Ok(KMeans { config: *self })
    }
}

/// Checked k-means parameters, ready to cluster maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KMeans {
    config: KMeansConfig,
}

impl KMeans {
    /// Clusters the codebook of `som`, trying every k that the count allows. Fails when k
    /// exceeds the number of units.
    pub fn fit(&self, som: &Som) -> Result<Clustering> {
        let candidates = self.config.count.candidates(som.units())?;
        let fits = candidates
            .into_iter()
            .map(|k| {
                let clusters = self.fit_k(som, k).0;
                let db = davies_bouldin(som, &clusters);
                (clusters, db)
            })
            .collect();
        best_of(fits)
    }

    /// The best of the restarts for one k (`1 <= k <= units`) and its inertia.
    pub(crate) fn fit_k(&self, som: &Som, k: usize) -> (MapClusters, f64) {
        let points = Points::new(som);
        let (labels, inertia) = (0..self.config.restarts)
            .into_par_iter()
            .map(|restart| {
                let mut rng = ChaCha8Rng::seed_from_u64(self.config.seed);
                rng.set_stream(restart as u64);
                let centres = plus_plus(&points, k, &mut rng);
                let labels = lloyd(&points, centres, self.config.max_iterations);
                let inertia = points.inertia(&labels, k);
                (labels, inertia)
            })
            .reduce_with(|a, b| if b.1 < a.1 { b } else { a })
            .expect("at least one restart");
        (MapClusters::from_labels(&labels), inertia)
    }
}

/// The codebook as the points to cluster, with their squared norms.
struct Points<'a> {
    values: &'a [f32],
    dim: usize,
    norms: Vec<f32>,
}

impl<'a> Points<'a> {
    fn new(som: &'a Som) -> Self {
        let dim = som.dim();
        let values = som.codebook();
        let norms = values
            .chunks_exact(dim)
            .map(|w| w.iter().map(|v| v * v).sum())
            .collect();
        Points { values, dim, norms }
    }

    fn len(&self) -> usize {
        self.norms.len()
    }

    fn row(&self, i: usize) -> &[f32] {
        &self.values[i * self.dim..(i + 1) * self.dim]
    }

    /// Σ‖wᵢ − c(i)‖² in f64, with c the mean of each cluster.
    fn inertia(&self, labels: &[usize], k: usize) -> f64 {
        let means = self.means(labels, k);
        labels
            .iter()
            .enumerate()
            .map(|(i, &c)| {
                self.row(i)
                    .iter()
                    .zip(&means[c * self.dim..(c + 1) * self.dim])
                    .map(|(a, b)| (*a as f64 - b).powi(2))
                    .sum::<f64>()
            })
            .sum()
    }

    /// The mean of every cluster in f64 (zero for an empty cluster).
    fn means(&self, labels: &[usize], k: usize) -> Vec<f64> {
        let mut sums = vec![0f64; k * self.dim];
        let mut counts = vec![0usize; k];
        for (i, &c) in labels.iter().enumerate() {
            counts[c] += 1;
            for (s, v) in sums[c * self.dim..(c + 1) * self.dim]
                .iter_mut()
                .zip(self.row(i))
            {
                *s += *v as f64;
            }
        }
        for (row, &n) in sums.chunks_exact_mut(self.dim).zip(&counts) {
            if n > 0 {
                row.iter_mut().for_each(|s| *s /= n as f64);
            }
        }
        sums
    }

    /// Nearest centre of every point (ties to the lower centre) and its squared distance.
    fn assign(&self, centres: &[f32]) -> Vec<(usize, f32)> {
        let k = centres.len() / self.dim;
        let centre_norms: Vec<f32> = centres
            .chunks_exact(self.dim)
            .map(|c| c.iter().map(|v| v * v).sum())
            .collect();
        let mut dots = vec![0f32; self.len() * k];
        matmul::a_bt(
            self.len(),
            k,
            self.dim,
            self.values,
            self.dim,
            centres,
            self.dim,
            &mut dots,
            k,
        );
        dots.chunks_exact(k)
            .zip(&self.norms)
            .map(|(row, &norm)| {
                let mut best = (0, f32::INFINITY);
                for (c, (&dot, &cn)) in row.iter().zip(&centre_norms).enumerate() {
                    let d2 = (norm - 2.0 * dot + cn).max(0.0);
                    if d2 < best.1 {
                        best = (c, d2);
                    }
                }
                best
            })
            .collect()
    }
}

/// k-means++ starting centres, `k × dim`.
fn plus_plus(points: &Points, k: usize, rng: &mut ChaCha8Rng) -> Vec<f32> {
    let n = points.len();
    let mut chosen = vec![rng.random_range(0..n)];
    let squared = |a: usize, b: usize| -> f64 {
        points
            .row(a)
            .iter()
            .zip(points.row(b))
            .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
            .sum()
    };
    let mut nearest: Vec<f64> = (0..n).map(|i| squared(i, chosen[0])).collect();
    while chosen.len() < k {
        let total: f64 = nearest.iter().sum();
        let next = if total > 0.0 {
            let mut target = rng.random::<f64>() * total;
            let mut pick = n - 1;
            for (i, d) in nearest.iter().enumerate() {
                if *d > 0.0 && target < *d {
                    pick = i;
                    break;
                }
                target -= d;
            }
            while nearest[pick] == 0.0 {
                pick -= 1; // rounding ran past the end: the last point with weight
            }
            pick
        } else {
            // Every point sits on a centre: any point not chosen yet.
            (0..n).find(|i| !chosen.contains(i)).expect("k <= points")
        };
        chosen.push(next);
        for (i, d) in nearest.iter_mut().enumerate() {
            *d = d.min(squared(i, next));
        }
    }
    chosen
        .iter()
        .flat_map(|&i| points.row(i).iter().copied())
        .collect()
}

/// Lloyd's iterations from `centres`; the cluster of every point.
fn lloyd(points: &Points, mut centres: Vec<f32>, max_iterations: usize) -> Vec<usize> {
    let k = centres.len() / points.dim;
    let mut labels: Vec<usize> = Vec::new();
    for _ in 0..max_iterations {
        let mut assigned = points.assign(&centres);
        fill_empty_clusters(&mut assigned, k);
        let next: Vec<usize> = assigned.iter().map(|a| a.0).collect();
        if next == labels {
            break;
        }
        labels = next;
        centres = points.means(&labels, k).iter().map(|v| *v as f32).collect();
    }
    labels
}

/// Gives every empty cluster the point farthest from its centre (ties to the lower index).
fn fill_empty_clusters(assigned: &mut [(usize, f32)], k: usize) {
    let mut counts = vec![0usize; k];
    for a in assigned.iter() {
        counts[a.0] += 1;
    }
    for c in 0..k {
        if counts[c] > 0 {
            continue;
        }
        let far = (0..assigned.len())
            .filter(|&i| counts[assigned[i].0] > 1)
            .fold(None, |best: Option<usize>, i| match best {
                Some(b) if assigned[b].1 >= assigned[i].1 => Some(b),
                _ => Some(i),
            })
            .expect("k <= points: a cluster with two points exists");
        counts[assigned[far].0] -= 1;
        counts[c] = 1;
        assigned[far] = (c, 0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use rand::Rng;

    fn random_som(units: usize, dim: usize, seed: u64) -> Som {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let w = (0..units * dim).map(|_| rng.random::<f32>()).collect();
        Som::new(Grid::line(units).unwrap(), dim, w).unwrap()
    }

    fn fixed(k: usize) -> KMeans {
        KMeansConfig::new(ClusterCount::Fixed(k))
            .seed(3)
            .check()
            .unwrap()
    }

    #[test]
    fn the_result_is_a_fixed_point_of_lloyds_steps() {
        // Every unit is (up to rounding of the GEMM) nearest to the mean of its own
        // cluster, computed here from scratch.
        for (units, dim, k) in [(40, 2, 3), (60, 20, 5), (30, 7, 30), (25, 3, 1)] {
            let som = random_som(units, dim, units as u64);
            let (clusters, inertia) = fixed(k).fit_k(&som, k);
            assert_eq!(clusters.k(), k);
            let labels: Vec<usize> = clusters.of_units().iter().map(|&c| c as usize).collect();
            let points = Points::new(&som);
            let means = points.means(&labels, k);
            let d2 = |i: usize, c: usize| -> f64 {
                som.weights(i)
                    .iter()
                    .zip(&means[c * dim..(c + 1) * dim])
                    .map(|(a, b)| (*a as f64 - b).powi(2))
                    .sum()
            };
            let mut total = 0.0;
            for (i, &own) in labels.iter().enumerate() {
                total += d2(i, own);
                for c in 0..k {
                    assert!(d2(i, own) <= d2(i, c) + 1e-5, "unit {i}: {own} vs {c}");
                }
            }
            assert!((total - inertia).abs() <= 1e-9 * total.max(1.0));
        }
    }

    #[test]
    fn separated_groups_are_found_whatever_the_seed() {
        // Three tight groups of 2-D points around (0,0), (10,0) and (0,10).
        let mut w = Vec::new();
        for i in 0..30 {
            let (cx, cy) = [(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)][i % 3];
            w.extend([cx + (i as f32) * 0.01, cy - (i as f32) * 0.01]);
        }
        let som = Som::new(Grid::line(30).unwrap(), 2, w).unwrap();
        for seed in 0..20 {
            let fit = KMeansConfig::new(ClusterCount::Fixed(3))
                .seed(seed)
                .check()
                .unwrap()
                .fit(&som)
                .unwrap();
            let expected: Vec<u32> = (0..30).map(|i| (i % 3) as u32).collect();
            assert_eq!(fit.clusters.of_units(), expected.as_slice(), "seed {seed}");
        }
    }

    #[test]
    fn restarts_reach_the_optimum_of_an_exhaustive_search() {
        // 9 points, k = 3: every labelling (3^9) gives the optimal inertia.
        let som = random_som(9, 2, 11);
        let points = Points::new(&som);
        let mut best = f64::INFINITY;
        for code in 0..3usize.pow(9) {
            let labels: Vec<usize> = (0..9).map(|i| code / 3usize.pow(i) % 3).collect();
            if (0..3).all(|c| labels.contains(&c)) {
                best = best.min(points.inertia(&labels, 3));
            }
        }
        let (_, inertia) = KMeansConfig::new(ClusterCount::Fixed(3))
            .restarts(20)
            .check()
            .unwrap()
            .fit_k(&som, 3);
        assert!((inertia - best).abs() < 1e-9, "{inertia} vs {best}");
    }

    #[test]
    fn identical_vectors_still_give_k_clusters() {
        let som = Som::new(Grid::line(5).unwrap(), 2, vec![1.0; 10]).unwrap();
        let (clusters, inertia) = fixed(3).fit_k(&som, 3);
        assert_eq!(clusters.k(), 3);
        assert_eq!(inertia, 0.0);
    }

    #[test]
    fn the_seed_fixes_the_result_and_bad_parameters_fail() {
        let som = random_som(50, 4, 9);
        let a = fixed(4).fit(&som).unwrap();
        let b = fixed(4).fit(&som).unwrap();
        assert_eq!(a, b);
        assert!(KMeansConfig::new(ClusterCount::Fixed(2))
            .restarts(0)
            .check()
            .is_err());
        assert!(KMeansConfig::new(ClusterCount::Fixed(2))
            .max_iterations(0)
            .check()
            .is_err());
        let err = fixed(51).fit(&som).unwrap_err();
        assert!(err.to_string().contains("the map has 50 units"), "{err}");
    }

    #[test]
    fn davies_bouldin_picks_the_number_of_groups() {
        let mut w = Vec::new();
        for i in 0..40 {
            let centre = (i % 4) as f32 * 10.0;
            w.extend([centre + (i / 4) as f32 * 0.05, -centre]);
        }
        let som = Som::new(Grid::line(40).unwrap(), 2, w).unwrap();
        let fit = KMeansConfig::new(ClusterCount::DaviesBouldin { min: 2, max: 8 })
            .check()
            .unwrap()
            .fit(&som)
            .unwrap();
        assert_eq!(fit.clusters.k(), 4);
        assert_eq!(fit.tried.len(), 7);
        let best = fit
            .tried
            .iter()
            .map(|t| t.1.unwrap())
            .fold(f64::MAX, f64::min);
        assert_eq!(fit.davies_bouldin, Some(best));
    }
}

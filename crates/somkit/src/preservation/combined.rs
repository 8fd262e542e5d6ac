//! The combined error of Kaski & Lagus ("Comparing self-organizing maps", ICANN 1996).
//!
//! For a sample x with best-matching unit c and second-best unit c', the error is the
//! distance from x to c plus the shortest path from c to c' through the map: a chain of
//! grid neighbours c = u₀, u₁, …, u_m = c', each step costing the distance between the two
//! codebook vectors, ‖w_{uₜ} − w_{uₜ₊₁}‖. The combined error is its mean over the samples:
//!
//! E = (1/N) Σᵢ ( ‖xᵢ − w_c‖ + min over paths Σₜ ‖w_{uₜ} − w_{uₜ₊₁}‖ ).
//!
//! It adds to the quantization error a price for folds: when the two best units are far
//! apart on the map, the path between them runs through the codebook's other regions.
//!
//! The paths come from Dijkstra's algorithm over the grid graph, one search per distinct
//! best unit, stopped as soon as every second-best unit of its samples is settled (usually
//! a few steps away). With a single unit, c' = c and the path is empty.

use std::cmp::Ordering;
use std::collections::{BTreeMap, BinaryHeap};

use rayon::prelude::*;

use crate::data::Samples;
use crate::error::Result;
use crate::matches::BestMatches;
use crate::som::Som;

impl Som {
    /// The Kaski–Lagus combined error on `data` (samples with missing values are measured
    /// on their observed components, as by the best-matching-unit search).
    ///
    /// ```
    /// use somkit::{Grid, Samples, Som};
    /// // Units 0, 10, 1 on a line; the sample 0.6 is nearest unit 2 (0.4 away), then
    /// // unit 0, two grid steps back through unit 1: a path of 9 + 10.
    /// let som = Som::new(Grid::line(3)?, 1, vec![0.0, 10.0, 1.0])?;
    /// let data = Samples::new(&[0.6], 1)?;
    /// assert!((som.combined_error(&data)? - 19.4).abs() < 1e-6);
    /// # Ok::<(), somkit::SomError>(())
    /// ```
    pub fn combined_error(&self, data: &Samples) -> Result<f64> {
        self.combined_error_from(data, &self.best_matches(data)?)
    }

    /// [`Som::combined_error`] from best matches already found on `data` (an error when
    /// they are not this map's on it, see [`BestMatches`]).
    pub fn combined_error_from(&self, data: &Samples, matches: &BestMatches) -> Result<f64> {
        self.check_matches(data, matches)?;
        let best = &matches.pairs;
        let mut targets: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
        for b in best {
            targets.entry(b.first).or_default().push(b.second);
        }
        let edges = self.codebook_edges();
        let paths: BTreeMap<(u32, u32), f64> = targets
            .into_par_iter()
            .flat_map_iter(|(source, mut to)| {
                to.sort_unstable();
                to.dedup();
                let lengths = shortest_paths(&edges, source as usize, &to);
                to.into_iter()
                    .zip(lengths)
                    .map(move |(t, length)| ((source, t), length))
            })
            .collect();
        let total: f64 = best
            .iter()
            .map(|b| {
                self.distance().distance_from_score(b.first_score) + paths[&(b.first, b.second)]
            })
            .sum();
        Ok(total / data.len() as f64)
    }

    /// For every unit, its grid neighbours and the codebook distance to each.
    fn codebook_edges(&self) -> Vec<Vec<(usize, f64)>> {
        (0..self.units())
            .into_par_iter()
            .map(|u| {
                self.grid()
                    .neighbours(u)
                    .into_iter()
                    .map(|v| {
                        (
                            v,
                            self.distance().distance(self.weights(u), self.weights(v)),
                        )
                    })
                    .collect()
            })
            .collect()
    }
}

/// A unit reached at some path length, for the heap (shortest first, then lowest unit).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Reached {
    length: f64,
    unit: usize,
}

impl Eq for Reached {}

impl PartialOrd for Reached {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Reached {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .length
            .total_cmp(&self.length)
            .then(other.unit.cmp(&self.unit))
    }
}

/// Shortest path lengths from `source` to each of `targets` (sorted, distinct) over
/// `edges`; stops once all targets are settled.
fn shortest_paths(edges: &[Vec<(usize, f64)>], source: usize, targets: &[u32]) -> Vec<f64> {
    let mut length = vec![f64::INFINITY; edges.len()];
    let mut settled = vec![false; edges.len()];
    let mut left = targets.len();
    let mut heap = BinaryHeap::new();
    length[source] = 0.0;
    heap.push(Reached {
        length: 0.0,
        unit: source,
    });
    while let Some(Reached { length: l, unit }) = heap.pop() {
        if settled[unit] {
            continue;
        }
        settled[unit] = true;
        if targets.binary_search(&(unit as u32)).is_ok() {
            left -= 1;
            if left == 0 {
                break;
            }
        }
        for &(next, w) in &edges[unit] {
            if l + w < length[next] {
                length[next] = l + w;
                heap.push(Reached {
                    length: l + w,
                    unit: next,
                });
            }
        }
    }
    targets.iter().map(|&t| length[t as usize]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Grid, Topology};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Floyd–Warshall over all units and a full scan for the two best units.
    fn slow_combined(som: &Som, data: &Samples) -> f64 {
        let u = som.units();
        let d = |a: &[f32], b: &[f32]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let mut path = vec![f64::INFINITY; u * u];
        for a in 0..u {
            path[a * u + a] = 0.0;
            for b in som.grid().neighbours(a) {
                path[a * u + b] = d(som.weights(a), som.weights(b));
            }
        }
        for m in 0..u {
            for a in 0..u {
                for b in 0..u {
                    let via = path[a * u + m] + path[m * u + b];
                    if via < path[a * u + b] {
                        path[a * u + b] = via;
                    }
                }
            }
        }
        let mut total = 0.0;
        for i in 0..data.len() {
            let mut order: Vec<(f64, usize)> = (0..u)
                .map(|k| (d(data.row(i), som.weights(k)), k))
                .collect();
            order.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let (first, second) = (order[0], order[1.min(u - 1)]);
            total += first.0 + path[first.1 * u + second.1];
        }
        total / data.len() as f64
    }

    #[test]
    fn dijkstra_matches_floyd_warshall() {
        let grids = [
            Grid::rectangular(4, 5).unwrap(),
            Grid::hexagonal(5, 3).unwrap(),
            Grid::new(4, 3, Topology::Hexagonal, true).unwrap(),
            Grid::line(9).unwrap(),
            Grid::line(1).unwrap(),
        ];
        for (s, grid) in grids.into_iter().enumerate() {
            for dim in [2, 30] {
                let mut rng = ChaCha8Rng::seed_from_u64(s as u64 + 40);
                let w = (0..grid.len() * dim).map(|_| rng.random::<f32>()).collect();
                let x: Vec<f32> = (0..200 * dim).map(|_| rng.random::<f32>()).collect();
                let som = Som::new(grid, dim, w).unwrap();
                let data = Samples::new(&x, dim).unwrap();
                let (fast, slow) = (
                    som.combined_error(&data).unwrap(),
                    slow_combined(&som, &data),
                );
                assert!(
                    (fast - slow).abs() < 1e-5 * slow,
                    "{grid:?}: {fast} vs {slow}"
                );
            }
        }
    }

    #[test]
    fn a_wrapping_line_takes_the_short_way_round() {
        // On a 3-unit ring every unit neighbours every other: 0.6 → unit 2 (0.4), then
        // unit 0 directly (distance 1).
        let ring = Grid::new(1, 3, Topology::Rectangular, true).unwrap();
        let som = Som::new(ring, 1, vec![0.0, 10.0, 1.0]).unwrap();
        let data = Samples::new(&[0.6, 9.0], 1).unwrap();
        // 9.0 → unit 1 (1.0 away), then unit 2: 9 along the edge (11 round by unit 0).
        let expected = ((0.4 + 1.0) + (1.0 + 9.0)) / 2.0;
        assert!((som.combined_error(&data).unwrap() - expected).abs() < 1e-6);
    }
}

//! Trustworthiness and neighbourhood preservation of the samples' places on the map
//! (Venna & Kaski, "Neighborhood preservation in nonlinear projection methods: an
//! experimental study", ICANN 2001).
//!
//! Each sample sits on the map at its best-matching unit. Rank the other samples by their
//! distance to sample i in the data, r(i, j), and by the grid distance between their units
//! on the map, r̂(i, j) (1 for the nearest; ties broken by the lower sample index, so
//! samples that share a unit rank in row order). With U_k(i) the samples among i's k
//! nearest on the map but not in the data, and V_k(i) those among its k nearest in the data
//! but not on the map:
//!
//! trustworthiness M₁(k) = 1 − 2/(N·k·(2N − 3k − 1)) · Σᵢ Σ_{j ∈ U_k(i)} (r(i, j) − k),
//!
//! neighbourhood preservation M₂(k) = 1 − 2/(N·k·(2N − 3k − 1)) · Σᵢ Σ_{j ∈ V_k(i)} (r̂(i, j) − k).
//!
//! Both are 1 when the k-neighbourhoods agree and fall towards 0 as they diverge; the
//! normalisation needs 1 ≤ k < N/2. The data distances are all N² pairs, one row at a
//! time (a GEMM for euclidean data, see `pairwise`), so the cost is O(N²·D) and the memory
//! O(N) per row; a caller with very many samples measures a seeded subsample.

use crate::error::{Result, SomError};
use crate::preservation::pairwise::{key_index, sort_key, PointSet};
use crate::som::Som;

impl Som {
    /// Trustworthiness of the map for `k` neighbours: whether samples near each other on
    /// the map are near each other in the data.
    pub fn trustworthiness(&self, data: &crate::Samples, k: usize) -> Result<f64> {
        Ok(self.trust_and_preservation(data, k)?.0)
    }

    /// Neighbourhood preservation for `k` neighbours: whether samples near each other in
    /// the data stay near each other on the map.
    pub fn neighbourhood_preservation(&self, data: &crate::Samples, k: usize) -> Result<f64> {
        Ok(self.trust_and_preservation(data, k)?.1)
    }

    /// (trustworthiness, neighbourhood preservation) for `k` neighbours, from one pass over
    /// the pairs of samples.
    pub fn trust_and_preservation(&self, data: &crate::Samples, k: usize) -> Result<(f64, f64)> {
        self.check_dim(data)?;
        let n = data.len();
        check_neighbours(k, n)?;
        if let Some(&row) = data.missing_rows().first() {
            return Err(SomError::InvalidParameter {
                name: "data",
                value: format!("row {row} has missing values"),
                reason: "trustworthiness and neighbourhood preservation need complete samples",
            });
        }
        let units: Vec<usize> = self.bmus(data)?.iter().map(|b| b.unit).collect();
        let grid = self.grid();
        let set = PointSet {
            values: data.values(),
            dim: data.dim(),
            metric: self.distance(),
        };
        let sums = set.map_rows(|i, in_data| {
            let to_unit: Vec<f32> = (0..self.units())
                .map(|u| grid.squared_distance(units[i], u) as f32)
                .collect();
            let on_map: Vec<f32> = units.iter().map(|&u| to_unit[u]).collect();
            row_penalties(i, in_data, &on_map, k)
        });
        let (trust, preserve) = sums
            .iter()
            .fold((0u64, 0u64), |acc, s| (acc.0 + s.0, acc.1 + s.1));
        let (nf, kf) = (n as f64, k as f64);
        let scale = 2.0 / (nf * kf * (2.0 * nf - 3.0 * kf - 1.0));
        Ok((1.0 - scale * trust as f64, 1.0 - scale * preserve as f64))
    }
}

fn check_neighbours(k: usize, n: usize) -> Result<()> {
    if k == 0 || 2 * k >= n {
        return Err(SomError::InvalidParameter {
            name: "neighbours (k)",
            value: format!("{k} with {n} samples"),
            reason: "needs 1 <= k < samples / 2",
        });
    }
    Ok(())
}

/// (Σ over U_k(i) of r − k, Σ over V_k(i) of r̂ − k) for sample `i`.
fn row_penalties(i: usize, in_data: &[f32], on_map: &[f32], k: usize) -> (u64, u64) {
    let near_in_data = nearest(i, in_data, k);
    let near_on_map = nearest(i, on_map, k);
    let only_on_map: Vec<usize> = near_on_map
        .iter()
        .copied()
        .filter(|j| near_in_data.binary_search(j).is_err())
        .collect();
    let only_in_data: Vec<usize> = near_in_data
        .iter()
        .copied()
        .filter(|j| near_on_map.binary_search(j).is_err())
        .collect();
    let penalty = |ranks: Vec<usize>| ranks.iter().map(|r| (r - k) as u64).sum::<u64>();
    (
        penalty(ranks(i, in_data, &only_on_map)),
        penalty(ranks(i, on_map, &only_in_data)),
    )
}

/// The `k` samples nearest to `i` by `distance` (ties to the lower index), sorted by index.
fn nearest(i: usize, distance: &[f32], k: usize) -> Vec<usize> {
    let mut keys: Vec<u64> = (0..distance.len())
        .filter(|&j| j != i)
        .map(|j| sort_key(distance[j], j))
        .collect();
    keys.select_nth_unstable(k - 1);
    let mut near: Vec<usize> = keys[..k].iter().map(|&key| key_index(key)).collect();
    near.sort_unstable();
    near
}

/// The rank (1 = nearest) of each of `samples` among all samples but `i`, by `distance`
/// with ties to the lower index; in the order of `samples` sorted by that key.
fn ranks(i: usize, distance: &[f32], samples: &[usize]) -> Vec<usize> {
    if samples.is_empty() {
        return Vec::new();
    }
    let mut sorted: Vec<u64> = samples.iter().map(|&j| sort_key(distance[j], j)).collect();
    sorted.sort_unstable();
    // counts[p]: samples whose key falls after exactly p of the sorted candidates.
    let mut counts = vec![0usize; sorted.len() + 1];
    for (l, d) in distance.iter().enumerate() {
        if l != i {
            let key = sort_key(*d, l);
            counts[sorted.partition_point(|c| *c <= key)] += 1;
        }
    }
    let mut closer = 0;
    (0..sorted.len())
        .map(|q| {
            closer += counts[q];
            closer + 1
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use crate::Samples;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The definition with full sorts: every rank of every pair, in f64 distances.
    fn slow_measures(som: &Som, data: &Samples, k: usize) -> (f64, f64) {
        let n = data.len();
        let units: Vec<usize> = som.bmus(data).unwrap().iter().map(|b| b.unit).collect();
        let d_data = |i: usize, j: usize| {
            data.row(i)
                .iter()
                .zip(data.row(j))
                .map(|(a, b)| (*a as f64 - *b as f64).powi(2))
                .sum::<f64>()
        };
        let d_map = |i: usize, j: usize| som.grid().squared_distance(units[i], units[j]);
        let rank_table = |d: &dyn Fn(usize, usize) -> f64, i: usize| -> Vec<usize> {
            let mut order: Vec<usize> = (0..n).filter(|&j| j != i).collect();
            order.sort_by(|&a, &b| d(i, a).total_cmp(&d(i, b)).then(a.cmp(&b)));
            let mut rank = vec![0; n];
            for (r, &j) in order.iter().enumerate() {
                rank[j] = r + 1;
            }
            rank
        };
        let (mut t, mut p) = (0usize, 0usize);
        for i in 0..n {
            let (r, r_hat) = (rank_table(&d_data, i), rank_table(&d_map, i));
            for j in (0..n).filter(|&j| j != i) {
                if r_hat[j] <= k && r[j] > k {
                    t += r[j] - k;
                }
                if r[j] <= k && r_hat[j] > k {
                    p += r_hat[j] - k;
                }
            }
        }
        let (nf, kf) = (n as f64, k as f64);
        let scale = 2.0 / (nf * kf * (2.0 * nf - 3.0 * kf - 1.0));
        (1.0 - scale * t as f64, 1.0 - scale * p as f64)
    }

    #[test]
    fn the_measures_match_full_rankings() {
        let grids = [
            Grid::rectangular(3, 4).unwrap(),
            Grid::hexagonal(4, 4).unwrap().into_toroidal().unwrap(),
        ];
        for (s, grid) in grids.into_iter().enumerate() {
            for dim in [3, 24] {
                let mut rng = ChaCha8Rng::seed_from_u64(10 + s as u64);
                let w = (0..grid.len() * dim).map(|_| rng.random::<f32>()).collect();
                let x: Vec<f32> = (0..90 * dim).map(|_| rng.random::<f32>()).collect();
                let som = Som::new(grid, dim, w).unwrap();
                let data = Samples::new(&x, dim).unwrap();
                for k in [1, 5, 20, 44] {
                    let fast = som.trust_and_preservation(&data, k).unwrap();
                    let slow = slow_measures(&som, &data, k);
                    assert!((fast.0 - slow.0).abs() < 1e-12, "{k}: {fast:?} {slow:?}");
                    assert!((fast.1 - slow.1).abs() < 1e-12, "{k}: {fast:?} {slow:?}");
                }
            }
        }
    }

    #[test]
    fn four_samples_on_a_line_by_hand() {
        // Units at 0, 1, 2, 3 on a line hold 0, 1, 2, 3: every sample sits at the grid
        // position equal to its value, so both orders (and their ties) agree: 1 and 1.
        let som = Som::new(Grid::line(4).unwrap(), 1, vec![0.0, 1.0, 2.0, 3.0]).unwrap();
        let x = [0.0f32, 3.0, 1.0, 2.0];
        let data = Samples::new(&x, 1).unwrap();
        assert_eq!(som.trust_and_preservation(&data, 1).unwrap(), (1.0, 1.0));
        // A folded map: units hold 0, 2, 1, 3, so samples 0, 1, 2, 3 (values 0..3) sit at
        // grid positions 0, 2, 1, 3. N = 4, k = 1: scale 2/(4·1·(8 − 3 − 1)) = 1/8.
        // Nearest on the map, and its rank in the data (ties to the lower index):
        // 0 → 2 (rank 2, penalty 1); 1 → 2 (tied with 3; rank 2 after 0: penalty 1);
        // 2 → 0 (tied with 1; rank 3: penalty 2); 3 → 1 (rank 2: penalty 1).
        // Trustworthiness = 1 − 5/8.
        let folded = Som::new(Grid::line(4).unwrap(), 1, vec![0.0, 2.0, 1.0, 3.0]).unwrap();
        let x = [0.0f32, 1.0, 2.0, 3.0];
        let data = Samples::new(&x, 1).unwrap();
        let (t, _) = folded.trust_and_preservation(&data, 1).unwrap();
        assert_eq!(t, 3.0 / 8.0);
        assert_eq!(slow_measures(&folded, &data, 1).0, 3.0 / 8.0);
    }

    #[test]
    fn k_and_missing_values_are_checked() {
        let som = Som::new(Grid::line(2).unwrap(), 1, vec![0.0, 1.0]).unwrap();
        let x = [0.0f32, 1.0, 0.5, 0.2];
        let data = Samples::new(&x, 1).unwrap();
        assert!(som.trustworthiness(&data, 0).is_err());
        assert!(som.trustworthiness(&data, 2).is_err());
        assert!(som.trustworthiness(&data, 1).is_ok());
        let y = [0.0f32, f32::NAN, 0.5, 0.2, 0.1, 0.3];
        let missing = Samples::with_missing(&y, 2).unwrap();
        let two = Som::new(Grid::line(2).unwrap(), 2, vec![0.0; 4]).unwrap();
        let err = two.neighbourhood_preservation(&missing, 1).unwrap_err();
        assert!(
            err.to_string().contains("row 0 has missing values"),
            "{err}"
        );
    }
}

//! The topographic product (Bauer & Pawelzik, IEEE Trans. Neural Networks 3(4), 1992).
//!
//! For unit j, let n_k^A(j) be its k-th nearest unit on the grid and n_k^V(j) its k-th
//! nearest unit by codebook distance d^V (ties broken by the lower unit index in both
//! orders), and d^A the grid distance. With
//!
//! Q₁(j, k) = d^V(j, n_k^A(j)) / d^V(j, n_k^V(j)),  Q₂(j, k) = d^A(j, n_k^A(j)) / d^A(j, n_k^V(j)),
//!
//! P₃(j, k) = (Πₗ₌₁..ₖ Q₁(j, l)·Q₂(j, l))^(1/2k), and the product is
//!
//! P = 1/(U(U − 1)) Σⱼ Σₖ₌₁..U−1 ln P₃(j, k).
//!
//! P is 0 when both orders agree, negative when the map is too small for the data (folded:
//! grid neighbours far apart in the data), positive when it is too large. It needs distinct
//! codebook vectors (a ratio would divide by zero) and at least two units. The cost is
//! O(U²·D) for the distances and O(U²·log U) for the orders.

use crate::distance::VectorDistance;
use crate::error::{Result, SomError};
use crate::preservation::pairwise::{key_index, sort_key, PointSet};
use crate::som::Som;

impl Som {
    /// The topographic product of the codebook against the grid.
    ///
    /// ```
    /// use somkit::{Grid, Som};
    /// // A line whose codebook follows the grid exactly: both orders agree.
    /// let som = Som::new(Grid::line(4)?, 1, vec![0.0, 1.0, 2.0, 3.0])?;
    /// assert!(som.topographic_product()?.abs() < 1e-12);
    /// # Ok::<(), somkit::SomError>(())
    /// ```
    pub fn topographic_product(&self) -> Result<f64> {
        let units = self.units();
        if units < 2 {
            return Err(SomError::param(
                "map size",
                "1 unit",
                "the topographic product needs at least two units",
            ));
        }
        let set = PointSet {
            values: self.codebook(),
            dim: self.dim(),
            metric: self.distance(),
        };
        let grid = self.grid();
        let per_unit = set.map_rows(|j, scores| {
            let map_sq: Vec<f32> = (0..units)
                .map(|l| grid.squared_distance(j, l) as f32)
                .collect();
            unit_sum(j, scores, &map_sq, self.distance())
        });
        let mut total = 0.0;
        for (j, sum) in per_unit.into_iter().enumerate() {
            total += sum.map_err(|twin| identical_units(j, twin))?;
        }
        Ok(total / (units as f64 * (units as f64 - 1.0)))
    }
}

/// Σₖ ln P₃(j, k) for unit `j`, from its codebook scores and squared grid distances to
/// every unit; the unit at codebook distance 0 when there is one. Each ratio's log is a
/// difference of logs, each log computed once.
fn unit_sum(
    j: usize,
    scores: &[f32],
    map_sq: &[f32],
    metric: VectorDistance,
) -> std::result::Result<f64, usize> {
    let by_data = order_by(j, scores);
    let by_map = order_by(j, map_sq);
    let ln_data: Vec<f64> = scores
        .iter()
        .map(|s| metric.distance_from_score(*s).ln())
        .collect();
    if ln_data[by_data[0]] == f64::NEG_INFINITY {
        return Err(by_data[0]);
    }
    let ln_map = |u: usize| 0.5 * (map_sq[u] as f64).ln();
    let mut logs = 0.0;
    let mut sum = 0.0;
    for (k, (&a, &v)) in by_map.iter().zip(&by_data).enumerate() {
        logs += ln_data[a] - ln_data[v] + ln_map(a) - ln_map(v);
        sum += logs / (2.0 * (k + 1) as f64);
    }
    Ok(sum)
}

/// The other units, nearest first (ties to the lower index), by `keys` that order like the
/// distance.
fn order_by(j: usize, keys: &[f32]) -> Vec<usize> {
    let mut order: Vec<u64> = (0..keys.len())
        .filter(|&l| l != j)
        .map(|l| sort_key(keys[l], l))
        .collect();
    order.sort_unstable();
    order.into_iter().map(key_index).collect()
}

fn identical_units(a: usize, b: usize) -> SomError {
    SomError::InvalidParameter {
        name: "codebook",
        value: format!("units {} and {} hold the same vector", a.min(b), a.max(b)),
        reason: "the topographic product needs distinct codebook vectors",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The definition as written: products of ratios, the k-th root, then the log.
    fn slow_product(som: &Som) -> f64 {
        let u = som.units();
        let grid = som.grid();
        let dv = |a: usize, b: usize| {
            som.weights(a)
                .iter()
                .zip(som.weights(b))
                .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let nearest = |j: usize, k: usize, d: &dyn Fn(usize, usize) -> f64| -> usize {
            // The k-th (1-based) by selection: the unit with exactly k − 1 units before it.
            (0..u)
                .filter(|&l| l != j)
                .find(|&l| {
                    (0..u)
                        .filter(|&m| m != j && (d(j, m), m) < (d(j, l), l))
                        .count()
                        == k - 1
                })
                .unwrap()
        };
        let da = |a: usize, b: usize| grid.distance(a, b);
        let mut total = 0.0;
        for j in 0..u {
            for k in 1..u {
                let mut product = 1.0;
                for l in 1..=k {
                    let (a, v) = (nearest(j, l, &da), nearest(j, l, &dv));
                    product *= dv(j, a) / dv(j, v) * (da(j, a) / da(j, v));
                }
                total += product.powf(1.0 / (2.0 * k as f64)).ln();
            }
        }
        total / (u as f64 * (u as f64 - 1.0))
    }

    #[test]
    fn the_product_matches_its_definition() {
        let grids = [
            Grid::rectangular(3, 4).unwrap(),
            Grid::hexagonal(4, 3).unwrap().into_toroidal().unwrap(),
            Grid::line(6).unwrap(),
        ];
        for (s, grid) in grids.into_iter().enumerate() {
            for dim in [2, 20] {
                let mut rng = ChaCha8Rng::seed_from_u64(s as u64);
                let w = (0..grid.len() * dim).map(|_| rng.random::<f32>()).collect();
                let som = Som::new(grid, dim, w).unwrap();
                let (fast, slow) = (som.topographic_product().unwrap(), slow_product(&som));
                // The fast path measures in f32: about 1e-7 relative per distance.
                assert!(
                    (fast - slow).abs() < 1e-6,
                    "{grid:?} {dim}: {fast} vs {slow}"
                );
            }
        }
    }

    #[test]
    fn a_three_unit_line_by_hand() {
        // Weights 0, 3, 1 on a line (grid distances 1, 2, 1; data distances 3, 1, 2).
        // Unit 0: map order (1, 2), data order (2, 1). k = 1: Q1 = 3/1, Q2 = 1/2, so
        // ln P3 = ln(3/2)/2; k = 2 covers the same two units both ways: product 1.
        // Unit 1: map order (0, 2) (a tie, lower index first), data order (2, 0).
        // k = 1: Q1 = 3/2, Q2 = 1/1, ln P3 = ln(3/2)/2; k = 2: product 1.
        // Unit 2: map order (1, 0), data order (0, 1). k = 1: Q1 = 2/1, Q2 = 1/2: 0.
        // P = (ln 1.5 / 2 + ln 1.5 / 2) / (3·2) = ln 1.5 / 6.
        let som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 3.0, 1.0]).unwrap();
        let expected = 1.5f64.ln() / 6.0;
        assert!((som.topographic_product().unwrap() - expected).abs() < 1e-15);
        assert!((slow_product(&som) - expected).abs() < 1e-15);
    }

    #[test]
    fn identical_vectors_and_one_unit_are_refused() {
        let som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 1.0, 0.0]).unwrap();
        let err = som.topographic_product().unwrap_err().to_string();
        assert!(err.contains("units 0 and 2 hold the same vector"), "{err}");
        let one = Som::new(Grid::line(1).unwrap(), 1, vec![0.0]).unwrap();
        assert!(one.topographic_product().is_err());
    }
}

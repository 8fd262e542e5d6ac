//! All pairwise distances of a point set, one row at a time.
//!
//! Row i holds a score for every point j that orders like the distance between points i
//! and j (the squared distance for euclidean, the distance itself otherwise). Euclidean
//! rows of dimension 16 or more come from a GEMM of a block of rows with every point,
//! ‖x‖² − 2·x·y + ‖y‖²; where that difference is small next to the norms (so that its
//! rounding would matter: near-duplicates) the pair is recomputed directly. Other
//! distances and small dimensions use the direct loop. Rows are never stored together:
//! each is handed to a callback, block by block, in parallel.

use rayon::prelude::*;

use crate::distance::VectorDistance;
use crate::kernels;
use crate::matmul;

/// Rows per GEMM block (a block of 256 rows of 10,000 scores is 10 MB).
const ROW_BLOCK: usize = 256;
/// Below this dimension the direct loop beats the GEMM.
const GEMM_MIN_DIM: usize = 16;
/// A GEMM score below this share of ‖x‖² + ‖y‖² is recomputed directly.
const REFINE_SHARE: f32 = 1e-3;

/// A row-major point set and the distance between its points.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PointSet<'a> {
    pub values: &'a [f32],
    pub dim: usize,
    pub metric: VectorDistance,
}

impl PointSet<'_> {
    pub fn len(&self) -> usize {
        self.values.len() / self.dim
    }

    fn row(&self, i: usize) -> &[f32] {
        &self.values[i * self.dim..(i + 1) * self.dim]
    }

    /// `per_row(i, scores)` for every point i, in order of i; `scores[i]` is 0.
    pub fn map_rows<T: Send>(&self, per_row: impl Fn(usize, &[f32]) -> T + Sync) -> Vec<T> {
        let n = self.len();
        let gemm = self.metric == VectorDistance::Euclidean && self.dim >= GEMM_MIN_DIM;
        let norms: Vec<f32> = if gemm {
            self.values
                .chunks_exact(self.dim)
                .map(|x| kernels::dot(x, x))
                .collect()
        } else {
            Vec::new()
        };
        let blocks: Vec<Vec<T>> = (0..n.div_ceil(ROW_BLOCK))
            .into_par_iter()
            .map(|b| {
                let rows = b * ROW_BLOCK..((b + 1) * ROW_BLOCK).min(n);
                let mut scores = vec![0f32; rows.len() * n];
                if gemm {
                    self.gemm_block(rows.start, &norms, &mut scores);
                } else {
                    self.direct_block(rows.start, &mut scores);
                }
                scores
                    .chunks_exact(n)
                    .enumerate()
                    .map(|(r, row)| per_row(rows.start + r, row))
                    .collect()
            })
            .collect();
        blocks.into_iter().flatten().collect()
    }

    fn gemm_block(&self, first: usize, norms: &[f32], scores: &mut [f32]) {
        let n = self.len();
        let rows = scores.len() / n;
        let block = &self.values[first * self.dim..(first + rows) * self.dim];
        matmul::a_bt(
            rows,
            n,
            self.dim,
            block,
            self.dim,
            self.values,
            self.dim,
            scores,
            n,
        );
        for (r, row) in scores.chunks_exact_mut(n).enumerate() {
            let i = first + r;
            for (j, s) in row.iter_mut().enumerate() {
                let scale = norms[i] + norms[j];
                let d2 = norms[i] - 2.0 * *s + norms[j];
                *s = if d2 < REFINE_SHARE * scale {
                    kernels::squared_distance(self.row(i), self.row(j))
                } else {
                    d2
                };
            }
            row[i] = 0.0;
        }
    }

    fn direct_block(&self, first: usize, scores: &mut [f32]) {
        let n = self.len();
        for (r, row) in scores.chunks_exact_mut(n).enumerate() {
            let x = self.row(first + r);
            for (j, s) in row.iter_mut().enumerate() {
                *s = self.metric.score(x, self.row(j));
            }
            row[first + r] = 0.0;
        }
    }
}

/// (distance, index) as one `u64` that sorts like the pair: the bits of a non-negative
/// float order as the float does (a negative rounding residue counts as 0). Indices fit in
/// 32 bits: a point set of 2³² points is far beyond any pairwise measure.
pub(crate) fn sort_key(distance: f32, index: usize) -> u64 {
    let bits = if distance > 0.0 {
        distance.to_bits()
    } else {
        0
    };
    (u64::from(bits) << 32) | index as u64
}

/// The index a [`sort_key`] holds.
pub(crate) fn key_index(key: u64) -> usize {
    (key & 0xffff_ffff) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn keys_sort_like_distance_then_index() {
        let mut pairs = [
            (2.5f32, 1usize),
            (0.0, 7),
            (-0.0, 3),
            (-1e-9, 2),
            (2.5, 0),
            (1e30, 4),
        ];
        let mut keys: Vec<u64> = pairs.iter().map(|&(d, i)| sort_key(d, i)).collect();
        keys.sort_unstable();
        pairs.sort_by(|a, b| a.0.max(0.0).total_cmp(&b.0.max(0.0)).then(a.1.cmp(&b.1)));
        let order: Vec<usize> = keys.into_iter().map(key_index).collect();
        assert_eq!(order, vec![2, 3, 7, 0, 1, 4]);
        assert_eq!(order, pairs.iter().map(|p| p.1).collect::<Vec<_>>());
    }

    #[test]
    fn rows_match_the_direct_distances() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for (n, dim) in [(150, 40), (70, 3)] {
            let mut values: Vec<f32> = (0..n * dim).map(|_| rng.random::<f32>() * 10.0).collect();
            // A near-duplicate pair, where the GEMM form loses every digit.
            let copy: Vec<f32> = values[..dim].iter().map(|v| v + 1e-3).collect();
            values[dim..2 * dim].copy_from_slice(&copy);
            for metric in [VectorDistance::Euclidean, VectorDistance::Manhattan] {
                let set = PointSet {
                    values: &values,
                    dim,
                    metric,
                };
                let rows = set.map_rows(|i, row| (i, row.to_vec()));
                for (i, row) in rows {
                    for (j, s) in row.iter().enumerate() {
                        let exact = if i == j {
                            0.0
                        } else {
                            metric.score(set.row(i), set.row(j))
                        };
                        assert!((s - exact).abs() <= 1e-4 * exact.max(1.0), "{i} {j}");
                    }
                }
            }
        }
    }
}

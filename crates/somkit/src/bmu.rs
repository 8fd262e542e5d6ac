//! Best-matching-unit (BMU) search.
//!
//! For the euclidean distance the search over a block of samples is one matrix product:
//! ‖x − w‖² = ‖x‖² − 2·x·w + ‖w‖², so the block's dot products with every codebook vector
//! come from a GEMM of (block × D)·(D × units). The product is computed tile by tile into a
//! small buffer and reduced to a row arg-min at once, so the full N × K distance matrix is
//! never stored. Cosine distances use the same product with normalised vectors. The other
//! distances, very small dimensions (where a GEMM wastes its time packing) and samples with
//! missing values use a direct loop. Ties go to the lowest unit index.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::kernels;
use crate::matmul;

/// Samples per GEMM block (one rayon task each).
const ROW_BLOCK: usize = 256;
/// Codebook vectors per GEMM tile: the block × tile product stays in the L2 cache.
const UNIT_TILE: usize = 512;
/// Below this dimension the direct loop beats the GEMM.
const GEMM_MIN_DIM: usize = 16;
/// Units × dimension above which a single-sample search is split over threads (below
/// it, waking a second thread costs more than it saves).
const PARALLEL_SINGLE_WORK: usize = 1 << 20;

/// The best-matching unit of a sample and its distance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bmu {
    /// Index of the unit.
    pub unit: usize,
    /// Distance between the sample and the unit's codebook vector.
    pub distance: f64,
}

/// The best and second-best units of a sample, with their scores (squared distance for
/// euclidean). When the map has one unit, `second == first`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BestTwo {
    pub first: u32,
    pub first_score: f32,
    pub second: u32,
    pub second_score: f32,
}

impl BestTwo {
    const EMPTY: BestTwo = BestTwo {
        first: 0,
        first_score: f32::INFINITY,
        second: 0,
        second_score: f32::INFINITY,
    };

    #[inline]
    fn offer(&mut self, unit: u32, score: f32) {
        if score < self.first_score {
            self.second = self.first;
            self.second_score = self.first_score;
            self.first = unit;
            self.first_score = score;
        } else if score < self.second_score {
            self.second = unit;
            self.second_score = score;
        }
    }

    /// Offers unit `first + t` the score `score(products[t], terms[t])` for every t, in
    /// order. A block of scores none of which is below the second-best score changes
    /// nothing (nor does a NaN), so each block is first compared as a whole and offered one
    /// by one only when one of its scores may enter: the same result as offering every
    /// score, in far fewer branches (a map's scores rarely beat the best two found).
    #[inline]
    fn offer_all(
        &mut self,
        first: usize,
        products: &[f32],
        terms: &[f32],
        score: impl Fn(f32, f32) -> f32,
    ) {
        const BLOCK: usize = 8;
        let mut at = first;
        let blocks = products.chunks_exact(BLOCK).zip(terms.chunks_exact(BLOCK));
        for (p, t) in blocks {
            let mut scores = [0f32; BLOCK];
            for (s, (&p, &t)) in scores.iter_mut().zip(p.iter().zip(t)) {
                *s = score(p, t);
            }
            let bound = self.second_score;
            if scores.iter().fold(false, |any, &s| any | (s < bound)) {
                for (j, &s) in scores.iter().enumerate() {
                    self.offer((at + j) as u32, s);
                }
            }
            at += BLOCK;
        }
        let rest = products.len() / BLOCK * BLOCK;
        for (j, (&p, &t)) in products[rest..].iter().zip(&terms[rest..]).enumerate() {
            self.offer((at + j) as u32, score(p, t));
        }
    }

    fn finish(mut self, units: usize) -> Self {
        if units == 1 {
            self.second = self.first;
            self.second_score = self.first_score;
        }
        self
    }
}

/// A codebook: `units × dim` row-major weights.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CodebookRef<'a> {
    pub values: &'a [f32],
    pub dim: usize,
}

impl<'a> CodebookRef<'a> {
    pub fn units(&self) -> usize {
        self.values.len() / self.dim
    }

    pub fn unit(&self, k: usize) -> &'a [f32] {
        &self.values[k * self.dim..(k + 1) * self.dim]
    }
}

/// Best and second-best units of every sample.
pub(crate) fn search(
    data: &Samples,
    codebook: CodebookRef,
    metric: VectorDistance,
) -> Vec<BestTwo> {
    debug_assert_eq!(data.dim(), codebook.dim);
    let gemm = matches!(metric, VectorDistance::Euclidean | VectorDistance::Cosine)
        && codebook.dim >= GEMM_MIN_DIM;
    let mut out = if gemm {
        search_gemm(data, codebook, metric)
    } else {
        search_direct(data, codebook, metric)
    };
    if data.has_missing() {
        let fixed: Vec<(usize, BestTwo)> = data
            .missing_rows()
            .par_iter()
            .map(|&i| (i, scan_missing(data.row(i), codebook, metric)))
            .collect();
        for (i, b) in fixed {
            out[i] = b;
        }
    }
    out
}

/// Reference search: every distance computed in f64 straight from the definition
/// (missing components skipped and the sum rescaled).
/// Slow; used by tests to check the fast paths.
#[cfg(test)]
pub(crate) fn search_naive(
    data: &Samples,
    codebook: CodebookRef,
    metric: VectorDistance,
) -> Vec<(usize, f64)> {
    (0..data.len())
        .map(|i| {
            let row = data.row(i);
            let observed: Vec<usize> = (0..row.len()).filter(|&c| !row[c].is_nan()).collect();
            let x: Vec<f32> = observed.iter().map(|&c| row[c]).collect();
            let scale = row.len() as f64 / x.len() as f64;
            let mut best = (0usize, f64::INFINITY);
            for k in 0..codebook.units() {
                let w: Vec<f32> = observed.iter().map(|&c| codebook.unit(k)[c]).collect();
                let w = &w;
                let d = match metric {
                    VectorDistance::Euclidean => x
                        .iter()
                        .zip(w)
                        .map(|(a, b)| (*a as f64 - *b as f64).powi(2))
                        .sum::<f64>()
                        .mul_add(scale, 0.0)
                        .sqrt(),
                    VectorDistance::Manhattan => {
                        x.iter()
                            .zip(w)
                            .map(|(a, b)| (*a as f64 - *b as f64).abs())
                            .sum::<f64>()
                            * scale
                    }
                    VectorDistance::Chebyshev => x
                        .iter()
                        .zip(w)
                        .map(|(a, b)| (*a as f64 - *b as f64).abs())
                        .fold(0.0, f64::max),
                    VectorDistance::Cosine => {
                        let ab: f64 = x.iter().zip(w).map(|(a, b)| *a as f64 * *b as f64).sum();
                        let aa: f64 = x.iter().map(|a| (*a as f64).powi(2)).sum();
                        let bb: f64 = w.iter().map(|b| (*b as f64).powi(2)).sum();
                        if aa == 0.0 || bb == 0.0 {
                            1.0
                        } else {
                            1.0 - ab / (aa.sqrt() * bb.sqrt())
                        }
                    }
                };
                if d < best.1 {
                    best = (k, d);
                }
            }
            best
        })
        .collect()
}

fn search_direct(data: &Samples, codebook: CodebookRef, metric: VectorDistance) -> Vec<BestTwo> {
    (0..data.len())
        .into_par_iter()
        .with_min_len(64)
        .map(|i| scan(data.row(i), codebook, metric))
        .collect()
}

fn scan(x: &[f32], codebook: CodebookRef, metric: VectorDistance) -> BestTwo {
    let mut best = BestTwo::EMPTY;
    for k in 0..codebook.units() {
        best.offer(k as u32, metric.score(x, codebook.unit(k)));
    }
    best.finish(codebook.units())
}

fn scan_missing(x: &[f32], codebook: CodebookRef, metric: VectorDistance) -> BestTwo {
    let mut best = BestTwo::EMPTY;
    for k in 0..codebook.units() {
        best.offer(k as u32, metric.score_with_missing(x, codebook.unit(k)));
    }
    best.finish(codebook.units())
}

fn search_gemm(data: &Samples, codebook: CodebookRef, metric: VectorDistance) -> Vec<BestTwo> {
    let dim = codebook.dim;
    let units = codebook.units();
    let cosine = metric == VectorDistance::Cosine;
    // Euclidean: ‖w‖². Cosine: 1/‖w‖ (0 for a zero vector, giving distance 1).
    let unit_terms: Vec<f32> = (0..units)
        .into_par_iter()
        .with_min_len(256)
        .map(|k| {
            let w = codebook.unit(k);
            let n2 = kernels::dot(w, w);
            if cosine {
                inverse_norm(n2)
            } else {
                n2
            }
        })
        .collect();
    let values = data.values();
    let mut out = vec![BestTwo::EMPTY; data.len()];
    out.par_chunks_mut(ROW_BLOCK)
        .enumerate()
        .for_each(|(block, out_block)| {
            let first_row = block * ROW_BLOCK;
            let rows = out_block.len();
            let x = &values[first_row * dim..(first_row + rows) * dim];
            let tile = UNIT_TILE.min(units);
            let mut products = vec![0f32; rows * tile];
            for start in (0..units).step_by(UNIT_TILE) {
                let n = UNIT_TILE.min(units - start);
                matmul::a_bt(
                    rows,
                    n,
                    dim,
                    x,
                    dim,
                    &codebook.values[start * dim..],
                    dim,
                    &mut products,
                    n,
                );
                let terms = &unit_terms[start..start + n];
                for (i, best) in out_block.iter_mut().enumerate() {
                    let row = &products[i * n..(i + 1) * n];
                    if cosine {
                        best.offer_all(start, row, terms, |p, inv| -p * inv);
                    } else {
                        best.offer_all(start, row, terms, |p, w2| w2 - 2.0 * p);
                    }
                }
            }
            for (i, best) in out_block.iter_mut().enumerate() {
                let xi = &x[i * dim..(i + 1) * dim];
                let x2 = kernels::dot(xi, xi);
                if cosine {
                    let inv = inverse_norm(x2);
                    best.first_score = 1.0 + best.first_score * inv;
                    best.second_score = 1.0 + best.second_score * inv;
                } else {
                    best.first_score = (best.first_score + x2).max(0.0);
                    best.second_score = (best.second_score + x2).max(0.0);
                }
                *best = best.finish(units);
            }
        });
    out
}

fn inverse_norm(n2: f32) -> f32 {
    if n2 > 0.0 {
        1.0 / n2.sqrt()
    } else {
        0.0
    }
}

/// The best unit of one sample `x` and its score. Splits the scan over threads when the
/// codebook is large; the result does not depend on the thread count.
pub(crate) fn best_unit(
    x: &[f32],
    codebook: CodebookRef,
    metric: VectorDistance,
    missing: bool,
) -> (usize, f32) {
    let dim = codebook.dim;
    let score = |w: &[f32]| {
        if missing {
            metric.score_with_missing(x, w)
        } else {
            metric.score(x, w)
        }
    };
    let plain_euclidean = metric == VectorDistance::Euclidean && !missing;
    let scan_range = |first: usize, chunk: &[f32]| {
        if plain_euclidean {
            return kernels::nearest_row(x, chunk, first);
        }
        let mut best = (first, f32::INFINITY);
        for (k, w) in chunk.chunks_exact(dim).enumerate() {
            let s = score(w);
            if s < best.1 {
                best = (first + k, s);
            }
        }
        best
    };
    let units = codebook.units();
    if units * dim < PARALLEL_SINGLE_WORK {
        return scan_range(0, codebook.values);
    }
    // One chunk per thread: every unit's score is computed the same way whatever the
    // chunking, and the reduction keeps the lowest score with the lowest index, so the
    // answer does not depend on the thread count.
    let threads = rayon::current_num_threads().max(1);
    let chunk_units = units.div_ceil(threads).max(64);
    codebook
        .values
        .par_chunks(chunk_units * dim)
        .enumerate()
        .map(|(c, chunk)| scan_range(c * chunk_units, chunk))
        .reduce(|| (usize::MAX, f32::INFINITY), better)
}

/// The better of two (unit, score) candidates: the lower score, then the lower index.
pub(crate) fn better(a: (usize, f32), b: (usize, f32)) -> (usize, f32) {
    if b.1 < a.1 || (b.1 == a.1 && b.0 < a.0) {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn integer_data(rows: usize, dim: usize, seed: u64) -> Vec<f32> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..rows * dim)
            .map(|_| rng.random_range(-3i32..=3) as f32)
            .collect()
    }

    /// Small integers make every product exact in f32, so ties are exact too and the
    /// lowest index must win, exactly as in the naive search.
    #[test]
    fn gemm_and_direct_paths_match_brute_force_with_ties() {
        for &(rows, dim, units) in &[
            (300usize, 20usize, 37usize),
            (600, 32, 700),
            (50, 3, 9),
            (1, 16, 1),
        ] {
            let x = integer_data(rows, dim, 1);
            let w = integer_data(units, dim, 2);
            let data = Samples::new(&x, dim).unwrap();
            let cb = CodebookRef { values: &w, dim };
            for metric in [
                VectorDistance::Euclidean,
                VectorDistance::Manhattan,
                VectorDistance::Chebyshev,
            ] {
                let fast = search(&data, cb, metric);
                let slow = search_naive(&data, cb, metric);
                for i in 0..rows {
                    assert_eq!(fast[i].first as usize, slow[i].0, "{metric:?} row {i}");
                    let d = metric.distance_from_score(fast[i].first_score);
                    assert!((d - slow[i].1).abs() < 1e-4, "{metric:?} row {i}");
                    let single = best_unit(data.row(i), cb, metric, false);
                    assert_eq!(single.0, slow[i].0);
                }
            }
        }
    }

    /// Scores with many ties, NaN and infinities, so that the blocked scan is tested where
    /// it could differ from offering every score.
    fn awkward_score() -> impl proptest::strategy::Strategy<Value = f32> {
        use proptest::prelude::*;
        prop_oneof![
            8 => (0i32..6).prop_map(|v| v as f32),
            2 => -1e3f32..1e3,
            1 => Just(f32::NAN),
            1 => Just(f32::INFINITY),
            1 => Just(f32::NEG_INFINITY),
        ]
    }

    proptest::proptest! {
        #[test]
        fn offering_in_blocks_is_offering_one_by_one(
            scores in proptest::collection::vec(awkward_score(), 0..70),
            first in 0usize..1000,
            start in 0usize..3,
        ) {
            let terms = vec![0f32; scores.len()];
            // A start that already holds two units, or one, or none.
            let mut one_by_one = BestTwo::EMPTY;
            for (k, &s) in [1.0f32, 2.0].iter().take(start).enumerate() {
                one_by_one.offer(2000 + k as u32, s);
            }
            let mut blocked = one_by_one;
            for (t, &s) in scores.iter().enumerate() {
                one_by_one.offer((first + t) as u32, s);
            }
            blocked.offer_all(first, &scores, &terms, |p, t| p + t);
            proptest::prop_assert_eq!(blocked.first, one_by_one.first);
            proptest::prop_assert_eq!(blocked.second, one_by_one.second);
            proptest::prop_assert_eq!(blocked.first_score.to_bits(), one_by_one.first_score.to_bits());
            proptest::prop_assert_eq!(blocked.second_score.to_bits(), one_by_one.second_score.to_bits());
        }
    }

    #[test]
    fn cosine_gemm_matches_brute_force() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let (rows, dim, units) = (200, 24, 50);
        let x: Vec<f32> = (0..rows * dim).map(|_| rng.random::<f32>() - 0.3).collect();
        let w: Vec<f32> = (0..units * dim)
            .map(|_| rng.random::<f32>() - 0.3)
            .collect();
        let data = Samples::new(&x, dim).unwrap();
        let cb = CodebookRef { values: &w, dim };
        let fast = search(&data, cb, VectorDistance::Cosine);
        let slow = search_naive(&data, cb, VectorDistance::Cosine);
        for i in 0..rows {
            assert_eq!(fast[i].first as usize, slow[i].0);
            assert!((fast[i].first_score as f64 - slow[i].1).abs() < 1e-5);
        }
    }

    #[test]
    fn second_best_is_the_runner_up() {
        let x = integer_data(200, 20, 3);
        let w = integer_data(40, 20, 4);
        let data = Samples::new(&x, 20).unwrap();
        let cb = CodebookRef {
            values: &w,
            dim: 20,
        };
        for b in search(&data, cb, VectorDistance::Euclidean) {
            assert_ne!(b.first, b.second);
            assert!(b.first_score <= b.second_score);
        }
        // Every other unit is at least as far as the second best.
        let all = search(&data, cb, VectorDistance::Euclidean);
        for (i, b) in all.iter().enumerate() {
            for k in 0..40 {
                if k as u32 != b.first {
                    let s = kernels::squared_distance(data.row(i), cb.unit(k));
                    assert!(s >= b.second_score);
                }
            }
        }
    }

    #[test]
    fn missing_values_use_the_rescaled_distance() {
        let x = [f32::NAN, 1.0, 5.0, 5.0];
        let w = [9.0, 1.0, 5.0, 5.0, 0.0, 0.0];
        let data = Samples::with_missing(&x, 2).unwrap();
        let cb = CodebookRef { values: &w, dim: 2 };
        let out = search(&data, cb, VectorDistance::Euclidean);
        assert_eq!(out[0].first, 0); // the NaN component is ignored
        assert_eq!(out[1].first, 1);
    }
}

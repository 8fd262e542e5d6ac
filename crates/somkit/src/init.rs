//! Initial codebooks: constant, uniform in the data's bounding box, random samples, or
//! linear (PCA) initialisation.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Som};
//! let data = [0.0f32, 0.0, 1.0, 2.0, 2.0, 4.0, 3.0, 6.0];
//! let samples = Samples::new(&data, 2).unwrap();
//! let grid = Grid::rectangular(2, 3).unwrap();
//! let grey = Som::initialised(grid, &samples, &Init::Constant(0.5), 0).unwrap();
//! assert!(grey.codebook().iter().all(|&w| w == 0.5));
//! let pca = Som::initialised(grid, &samples, &Init::Pca, 0).unwrap();
//! // The data lie on a line: every PCA unit lies on it too (y = 2x).
//! for w in pca.codebook().chunks(2) {
//!     assert!((w[1] - 2.0 * w[0]).abs() < 1e-4);
//! }
//! ```

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::data::Samples;
use crate::error::{Result, SomError};
use crate::grid::Grid;
use crate::matmul;
use crate::som::{Som, DEFAULT_MEMORY_LIMIT};

/// How to fill the codebook before training.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Init {
    /// Every component of every unit set to one value (0.5 is mid-grey for colour data).
    Constant(f32),
    /// Every unit set to the same vector.
    ConstantVector(Vec<f32>),
    /// Uniformly random inside the data's bounding box (seeded).
    Uniform,
    /// Randomly drawn samples (without replacement while there are enough; seeded).
    Samples,
    /// The plane of the two leading principal components, spanned over the grid and scaled
    /// by the square roots of their eigenvalues; a 1-D map uses the first component only.
    /// A weight beyond [`crate::data::max_magnitude`] (possible only for data within a
    /// factor 2.5 of that bound) is clamped to it.
    Pca,
}

impl Som {
    /// A map on `grid` initialised from `data` by `init`. The `seed` fixes the random
    /// initialisations. Missing values (NaN) are ignored in the bounding box and replaced
    /// by the feature mean elsewhere.
    pub fn initialised(grid: Grid, data: &Samples, init: &Init, seed: u64) -> Result<Som> {
        Self::initialised_with_limit(grid, data, init, seed, DEFAULT_MEMORY_LIMIT)
    }

    /// As [`Som::initialised`], refusing codebooks larger than `limit` bytes.
    pub fn initialised_with_limit(
        grid: Grid,
        data: &Samples,
        init: &Init,
        seed: u64,
        limit: u128,
    ) -> Result<Som> {
        let dim = data.dim();
        let mut codebook = Som::allocate(grid, dim, limit)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        match init {
            Init::Constant(v) => {
                crate::som::check_weights("constant init", &[*v], dim)?;
                codebook.fill(*v);
            }
            Init::ConstantVector(v) => {
                if v.len() != dim {
                    return Err(SomError::DimensionMismatch {
                        what: "constant init vector",
                        expected: dim,
                        found: v.len(),
                    });
                }
                crate::som::check_weights("constant init vector", v, dim)?;
                for w in codebook.chunks_exact_mut(dim) {
                    w.copy_from_slice(v);
                }
            }
            Init::Uniform => {
                let (lo, hi) = data.bounds();
                for w in codebook.chunks_exact_mut(dim) {
                    for (c, v) in w.iter_mut().enumerate() {
                        let u: f32 = rng.random();
                        *v = lo[c] + u * (hi[c] - lo[c]);
                    }
                }
            }
            Init::Samples => {
                let means = feature_means(data);
                let n = data.len();
                let mut pool: Vec<usize> = (0..n).collect();
                for (k, w) in codebook.chunks_exact_mut(dim).enumerate() {
                    // A partial Fisher–Yates shuffle: distinct samples while they last.
                    let slot = k % n;
                    if slot == 0 && k > 0 {
                        pool = (0..n).collect();
                    }
                    let pick = rng.random_range(slot..n);
                    pool.swap(slot, pick);
                    let x = data.row(pool[slot]);
                    for (c, v) in w.iter_mut().enumerate() {
                        *v = if x[c].is_nan() { means[c] } else { x[c] };
                    }
                }
            }
            Init::Pca => pca_init(grid, data, &mut codebook)?,
        }
        // Training never stores a subnormal weight; neither does initialisation.
        crate::kernels::flush_all(&mut codebook);
        Som::new(grid, dim, codebook)
    }
}

fn feature_means(data: &Samples) -> Vec<f32> {
    let dim = data.dim();
    let mut sum = vec![0f64; dim];
    let mut count = vec![0u64; dim];
    for x in data.values().chunks_exact(dim) {
        for c in 0..dim {
            if !x[c].is_nan() {
                sum[c] += x[c] as f64;
                count[c] += 1;
            }
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &n)| if n > 0 { (s / n as f64) as f32 } else { 0.0 })
        .collect()
}

/// Leading principal components of the data: (mean, [(eigenvalue, unit eigenvector)]).
pub(crate) fn principal_components(
    data: &Samples,
    count: usize,
) -> (Vec<f32>, Vec<(f64, Vec<f64>)>) {
    let dim = data.dim();
    let n = data.len();
    let means = feature_means(data);
    let mut centred: Vec<f32> = data.values().to_vec();
    for x in centred.chunks_exact_mut(dim) {
        for c in 0..dim {
            x[c] = if x[c].is_nan() { 0.0 } else { x[c] - means[c] };
        }
    }
    let mut cov32 = vec![0f32; dim * dim];
    matmul::at_b(dim, dim, n, &centred, dim, &centred, dim, &mut cov32, dim);
    let denom = (n.max(2) - 1) as f64;
    let cov: Vec<f64> = cov32.iter().map(|v| *v as f64 / denom).collect();
    (means, leading_eigenpairs(&cov, dim, count.min(dim)))
}

/// The `count` largest eigenpairs of the symmetric `dim × dim` matrix `a`, by subspace
/// iteration with a Rayleigh–Ritz step (a few extra vectors speed up convergence).
fn leading_eigenpairs(a: &[f64], dim: usize, count: usize) -> Vec<(f64, Vec<f64>)> {
    let block = (count + 4).min(dim);
    // A fixed, deterministic, full-rank start.
    let mut q: Vec<Vec<f64>> = (0..block)
        .map(|j| {
            (0..dim)
                .map(|i| (((i + 1) * (j + 3)) as f64 * 0.618_033_988_75).fract() - 0.5)
                .collect()
        })
        .collect();
    orthonormalise(&mut q);
    let mut previous = vec![f64::NAN; count];
    let mut pairs = Vec::new();
    for _ in 0..1000 {
        let z: Vec<Vec<f64>> = q.iter().map(|v| mat_vec(a, dim, v)).collect();
        let mut zq = z.clone();
        orthonormalise(&mut zq);
        // Rayleigh–Ritz on the new basis.
        let az: Vec<Vec<f64>> = zq.iter().map(|v| mat_vec(a, dim, v)).collect();
        let mut t = vec![0f64; block * block];
        for i in 0..block {
            for j in 0..block {
                t[i * block + j] = dot(&zq[i], &az[j]);
            }
        }
        let (vals, vecs) = jacobi_eigen(&mut t, block);
        let mut order: Vec<usize> = (0..block).collect();
        order.sort_by(|&x, &y| vals[y].total_cmp(&vals[x]));
        q = order
            .iter()
            .map(|&c| {
                let mut v = vec![0f64; dim];
                for (r, basis) in zq.iter().enumerate() {
                    let coef = vecs[r * block + c];
                    for i in 0..dim {
                        v[i] += coef * basis[i];
                    }
                }
                v
            })
            .collect();
        pairs = order[..count]
            .iter()
            .zip(&q)
            .map(|(&c, v)| (vals[c].max(0.0), v.clone()))
            .collect::<Vec<_>>();
        let scale = pairs.first().map(|p| p.0.abs()).unwrap_or(0.0).max(1e-300);
        let converged = pairs
            .iter()
            .zip(&previous)
            .all(|(p, old)| (p.0 - old).abs() <= 1e-12 * scale);
        previous = pairs.iter().map(|p| p.0).collect();
        if converged {
            break;
        }
    }
    for (_, v) in pairs.iter_mut() {
        // Sign convention: the largest component is positive.
        let big = v
            .iter()
            .copied()
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap_or(0.0);
        if big < 0.0 {
            v.iter_mut().for_each(|x| *x = -*x);
        }
    }
    pairs
}

fn mat_vec(a: &[f64], dim: usize, v: &[f64]) -> Vec<f64> {
    a.chunks_exact(dim).map(|row| dot(row, v)).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Modified Gram–Schmidt; a vector that collapses (the matrix is rank-deficient) is
/// replaced by the first unit basis vector that is independent of the ones before it.
fn orthonormalise(q: &mut [Vec<f64>]) {
    let dim = q.first().map_or(0, |v| v.len());
    for j in 0..q.len() {
        let (done, rest) = q.split_at_mut(j);
        let v = &mut rest[0];
        if project_out(v, done) > 1e-12 {
            continue;
        }
        for e in 0..dim {
            *v = (0..dim).map(|i| (i == e) as u8 as f64).collect();
            if project_out(v, done) > 0.5 {
                break;
            }
        }
    }
}

/// Removes from `v` its components along the orthonormal `basis` (twice, for stability)
/// and normalises it; returns the norm before normalising.
fn project_out(v: &mut [f64], basis: &[Vec<f64>]) -> f64 {
    let before = dot(v, v).sqrt();
    for _pass in 0..2 {
        for b in basis {
            let p = dot(b, v);
            for (x, y) in v.iter_mut().zip(b) {
                *x -= p * y;
            }
        }
    }
    let norm = dot(v, v).sqrt();
    if norm > 0.0 {
        v.iter_mut().for_each(|x| *x /= norm);
    }
    if before > 0.0 {
        norm / before
    } else {
        0.0
    }
}

/// Cyclic Jacobi eigen-decomposition of a small symmetric matrix (destroyed); returns
/// eigenvalues and the eigenvectors as columns of a row-major matrix.
fn jacobi_eigen(a: &mut [f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut v = vec![0f64; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j] * a[i * n + j])
            .sum();
        if off < 1e-30 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq.abs() < 1e-300 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let akp = a[k * n + p];
                    let akq = a[k * n + q];
                    a[k * n + p] = c * akp - s * akq;
                    a[k * n + q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[p * n + k];
                    let aqk = a[q * n + k];
                    a[p * n + k] = c * apk - s * aqk;
                    a[q * n + k] = s * apk + c * aqk;
                }
                for k in 0..n {
                    let vkp = v[k * n + p];
                    let vkq = v[k * n + q];
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ((0..n).map(|i| a[i * n + i]).collect(), v)
}

fn pca_init(grid: Grid, data: &Samples, codebook: &mut [f32]) -> Result<()> {
    let dim = data.dim();
    let (mean, pcs) = principal_components(data, 2);
    // Unit positions, each axis scaled to [-1, 1]; the longer axis takes the first component.
    let positions: Vec<(f64, f64)> = (0..grid.len()).map(|k| grid.position(k)).collect();
    let span = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let lo = positions.iter().map(f).fold(f64::INFINITY, f64::min);
        let hi = positions.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (x_lo, x_hi) = span(&|p| p.0);
    let (y_lo, y_hi) = span(&|p| p.1);
    let unit_scale = |v: f64, lo: f64, hi: f64| {
        if hi > lo {
            2.0 * (v - lo) / (hi - lo) - 1.0
        } else {
            0.0
        }
    };
    let x_longer = (x_hi - x_lo) >= (y_hi - y_lo);
    for (k, w) in codebook.chunks_exact_mut(dim).enumerate() {
        let (px, py) = positions[k];
        let (u, v) = (unit_scale(px, x_lo, x_hi), unit_scale(py, y_lo, y_hi));
        let (a, b) = if x_longer { (u, v) } else { (v, u) };
        for c in 0..dim {
            let mut value = mean[c] as f64;
            if let Some((l1, v1)) = pcs.first() {
                value += a * l1.sqrt() * v1[c];
            }
            if let Some((l2, v2)) = pcs.get(1) {
                value += b * l2.sqrt() * v2[c];
            }
            w[c] = value as f32;
        }
    }
    // Data within the bound give weights within 1 + √2 times it (|mean| ≤ B, √λ ≤ B);
    // squared distances stay finite there, but the codebook keeps to the bound.
    let bound = crate::data::max_magnitude(dim) as f64;
    for w in codebook.iter_mut() {
        *w = (*w as f64).clamp(-bound, bound) as f32;
    }
    crate::som::check_weights("pca init", codebook, dim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenpairs_of_a_known_matrix() {
        // diag(5, 3, 1) rotated: eigenvalues 5, 3.
        let a = [4.0, 1.0, 0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 1.0];
        let pairs = leading_eigenpairs(&a, 3, 2);
        assert!((pairs[0].0 - 5.0).abs() < 1e-10);
        assert!((pairs[1].0 - 3.0).abs() < 1e-10);
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert!((pairs[0].1[0] - s).abs() < 1e-8 && (pairs[0].1[1] - s).abs() < 1e-8);
    }

    #[test]
    fn pca_of_an_anisotropic_cloud() {
        // Points along x with variance 4, along y with variance 1/4.
        let mut x = Vec::new();
        for i in 0..200 {
            let t = (i as f32 / 199.0) * 2.0 - 1.0;
            let s = if i % 2 == 0 { 0.5 } else { -0.5 };
            x.extend_from_slice(&[t * 3.4641, s]);
        }
        let data = Samples::new(&x, 2).unwrap();
        let (_, pcs) = principal_components(&data, 2);
        assert!(pcs[0].1[0].abs() > 0.999);
        assert!(pcs[1].1[1].abs() > 0.999);
        assert!(pcs[0].0 > 3.9 && pcs[0].0 < 4.1, "{}", pcs[0].0);
    }

    #[test]
    fn samples_init_uses_distinct_samples() {
        let x: Vec<f32> = (0..10).map(|v| v as f32).collect();
        let data = Samples::new(&x, 1).unwrap();
        let som = Som::initialised(Grid::line(10).unwrap(), &data, &Init::Samples, 7).unwrap();
        let mut w = som.codebook().to_vec();
        w.sort_by(f32::total_cmp);
        assert_eq!(w, x);
        let again = Som::initialised(Grid::line(10).unwrap(), &data, &Init::Samples, 7).unwrap();
        assert_eq!(som, again);
    }

    #[test]
    fn uniform_init_stays_in_the_box() {
        let x = [0.0f32, 10.0, 1.0, 20.0, f32::NAN, 15.0];
        let data = Samples::with_missing(&x, 2).unwrap();
        let som =
            Som::initialised(Grid::rectangular(5, 5).unwrap(), &data, &Init::Uniform, 1).unwrap();
        for w in som.codebook().chunks(2) {
            assert!((0.0..=1.0).contains(&w[0]) && (10.0..=20.0).contains(&w[1]));
        }
    }
}

//! Small vector kernels compiled for several instruction sets and picked at run time.
//!
//! Each kernel keeps 16 independent partial sums and combines them in a fixed order, so
//! the result is bit-identical whichever instruction set runs it.

use multiversion::multiversion;

const LANES: usize = 16;

fn combine(acc: [f32; LANES]) -> f32 {
    let mut a = acc;
    let mut width = LANES / 2;
    while width > 0 {
        for i in 0..width {
            a[i] += a[i + width];
        }
        width /= 2;
    }
    a[0]
}

/// Σ aᵢ·bᵢ.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
pub(crate) fn dot(a: &[f32], b: &[f32]) -> f32 {
    debug_assert_eq!(a.len(), b.len());
    let mut acc = [0f32; LANES];
    let split = a.len() / LANES * LANES;
    for (ca, cb) in a[..split]
        .chunks_exact(LANES)
        .zip(b[..split].chunks_exact(LANES))
    {
        for i in 0..LANES {
            acc[i] += ca[i] * cb[i];
        }
    }
    for (i, (x, y)) in a[split..].iter().zip(&b[split..]).enumerate() {
        acc[i] += x * y;
    }
    combine(acc)
}

/// Σ (aᵢ − bᵢ)².
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
pub(crate) fn squared_distance(a: &[f32], b: &[f32]) -> f32 {
    debug_assert_eq!(a.len(), b.len());
    let mut acc = [0f32; LANES];
    let split = a.len() / LANES * LANES;
    for (ca, cb) in a[..split]
        .chunks_exact(LANES)
        .zip(b[..split].chunks_exact(LANES))
    {
        for i in 0..LANES {
            let d = ca[i] - cb[i];
            acc[i] += d * d;
        }
    }
    for (i, (x, y)) in a[split..].iter().zip(&b[split..]).enumerate() {
        let d = x - y;
        acc[i] += d * d;
    }
    combine(acc)
}

/// w ← w + s·(x − w).
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
pub(crate) fn pull_towards(w: &mut [f32], x: &[f32], s: f32) {
    debug_assert_eq!(w.len(), x.len());
    for (wi, xi) in w.iter_mut().zip(x) {
        *wi += s * (xi - *wi);
    }
}

/// acc ← acc + s·x.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
pub(crate) fn add_scaled(acc: &mut [f32], x: &[f32], s: f32) {
    debug_assert_eq!(acc.len(), x.len());
    for (a, xi) in acc.iter_mut().zip(x) {
        *a += s * xi;
    }
}

/// w ← w + s·(x − w) on the components where x is not NaN.
pub(crate) fn pull_towards_observed(w: &mut [f32], x: &[f32], s: f32) {
    for (wi, xi) in w.iter_mut().zip(x) {
        if !xi.is_nan() {
            *wi += s * (xi - *wi);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_match_plain_loops() {
        for n in [0usize, 1, 7, 16, 17, 40, 784] {
            let a: Vec<f32> = (0..n).map(|i| (i as f32 * 0.37).sin()).collect();
            let b: Vec<f32> = (0..n).map(|i| (i as f32 * 0.11).cos()).collect();
            let d: f64 = a.iter().zip(&b).map(|(x, y)| (*x as f64) * (*y as f64)).sum();
            assert!((dot(&a, &b) as f64 - d).abs() < 1e-4, "{n}");
            let s: f64 = a
                .iter()
                .zip(&b)
                .map(|(x, y)| ((*x as f64) - (*y as f64)).powi(2))
                .sum();
            assert!((squared_distance(&a, &b) as f64 - s).abs() < 1e-4, "{n}");
            let mut w = a.clone();
            pull_towards(&mut w, &b, 0.25);
            for i in 0..n {
                assert!((w[i] - (a[i] + 0.25 * (b[i] - a[i]))).abs() < 1e-6);
            }
        }
    }
}

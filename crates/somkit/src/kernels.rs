//! Small vector kernels, with AVX-512 and AVX2 versions picked at run time.
//!
//! The reductions keep 64 partial sums (lane `i` sums elements `i`, `i + 64`, …, the
//! tail included) with
//! fused multiply-adds and combine them in one fixed order, in every version: the result
//! is bit-identical whichever instruction set runs it. The element-wise kernels are left to
//! the compiler's vectoriser, compiled once per instruction set.

use multiversion::multiversion;

/// Partial sums per reduction (four AVX-512 registers: enough to hide the FMA latency).
const LANES: usize = 64;

/// Combines the partial sums in a fixed order (a halving tree).
#[inline(always)]
fn combine(mut acc: [f32; LANES]) -> f32 {
    let mut width = LANES / 2;
    while width > 0 {
        for i in 0..width {
            acc[i] += acc[i + width];
        }
        width /= 2;
    }
    acc[0]
}

/// The scalar definition every version reproduces.
fn reduce_scalar(a: &[f32], b: &[f32], f: impl Fn(f32, f32, f32) -> f32) -> f32 {
    let split = a.len() / LANES * LANES;
    let mut acc = [0f32; LANES];
    for (ca, cb) in a[..split]
        .chunks_exact(LANES)
        .zip(b[..split].chunks_exact(LANES))
    {
        for i in 0..LANES {
            acc[i] = f(ca[i], cb[i], acc[i]);
        }
    }
    for (j, (x, y)) in a[split..].iter().zip(&b[split..]).enumerate() {
        acc[j] = f(*x, *y, acc[j]);
    }
    combine(acc)
}

#[inline]
fn fma_product(x: f32, y: f32, acc: f32) -> f32 {
    x.mul_add(y, acc)
}

#[inline]
fn fma_square_diff(x: f32, y: f32, acc: f32) -> f32 {
    let d = x - y;
    d.mul_add(d, acc)
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{combine, fma_product, fma_square_diff, LANES};
    use std::arch::x86_64::*;

    macro_rules! reduction {
        ($name512:ident, $name256:ident, $scalar:ident, $body512:expr, $body256:expr) => {
            /// AVX-512 version.
            #[target_feature(enable = "avx512f")]
            pub(super) unsafe fn $name512(a: &[f32], b: &[f32]) -> f32 {
                let split = a.len() / LANES * LANES;
                let (pa, pb) = (a.as_ptr(), b.as_ptr());
                let mut acc_v = [_mm512_setzero_ps(); 4];
                let mut i = 0;
                while i < split {
                    for (q, acc) in acc_v.iter_mut().enumerate() {
                        // SAFETY: i + 16q + 16 <= split <= len of both slices.
                        unsafe {
                            let xa = _mm512_loadu_ps(pa.add(i + 16 * q));
                            let xb = _mm512_loadu_ps(pb.add(i + 16 * q));
                            *acc = $body512(xa, xb, *acc);
                        }
                    }
                    i += LANES;
                }
                let mut acc = [0f32; LANES];
                for (q, v) in acc_v.iter().enumerate() {
                    // SAFETY: acc holds 64 floats.
                    unsafe { _mm512_storeu_ps(acc.as_mut_ptr().add(16 * q), *v) };
                }
                for (j, (x, y)) in a[split..].iter().zip(&b[split..]).enumerate() {
                    acc[j] = $scalar(*x, *y, acc[j]);
                }
                combine(acc)
            }

            /// AVX2 + FMA version.
            #[target_feature(enable = "avx2,fma")]
            pub(super) unsafe fn $name256(a: &[f32], b: &[f32]) -> f32 {
                let split = a.len() / LANES * LANES;
                let (pa, pb) = (a.as_ptr(), b.as_ptr());
                let mut acc_v = [_mm256_setzero_ps(); 8];
                let mut i = 0;
                while i < split {
                    for (q, acc) in acc_v.iter_mut().enumerate() {
                        // SAFETY: i + 8q + 8 <= split <= len of both slices.
                        unsafe {
                            let xa = _mm256_loadu_ps(pa.add(i + 8 * q));
                            let xb = _mm256_loadu_ps(pb.add(i + 8 * q));
                            *acc = $body256(xa, xb, *acc);
                        }
                    }
                    i += LANES;
                }
                let mut acc = [0f32; LANES];
                for (q, v) in acc_v.iter().enumerate() {
                    // SAFETY: acc holds 64 floats.
                    unsafe { _mm256_storeu_ps(acc.as_mut_ptr().add(8 * q), *v) };
                }
                for (j, (x, y)) in a[split..].iter().zip(&b[split..]).enumerate() {
                    acc[j] = $scalar(*x, *y, acc[j]);
                }
                combine(acc)
            }
        };
    }

    reduction!(
        dot512,
        dot256,
        fma_product,
        |x, y, acc| _mm512_fmadd_ps(x, y, acc),
        |x, y, acc| _mm256_fmadd_ps(x, y, acc)
    );
    reduction!(
        sqdist512,
        sqdist256,
        fma_square_diff,
        |x, y, acc| {
            let d = _mm512_sub_ps(x, y);
            _mm512_fmadd_ps(d, d, acc)
        },
        |x, y, acc| {
            let d = _mm256_sub_ps(x, y);
            _mm256_fmadd_ps(d, d, acc)
        }
    );
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Isa {
    Avx512,
    Avx2,
    Scalar,
}

fn isa() -> Isa {
    use std::sync::OnceLock;
    static ISA: OnceLock<Isa> = OnceLock::new();
    *ISA.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Isa::Avx2;
            }
        }
        Isa::Scalar
    })
}

/// Σ aᵢ·bᵢ.
pub(crate) fn dot(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    match isa() {
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::dot512(a, b) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::dot256(a, b) },
        _ => reduce_scalar(a, b, fma_product),
    }
}

/// Σ (aᵢ − bᵢ)².
pub(crate) fn squared_distance(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    match isa() {
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::sqdist512(a, b) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::sqdist256(a, b) },
        _ => reduce_scalar(a, b, fma_square_diff),
    }
}

/// The row of `rows` (row-major, `x.len()` columns) nearest to `x` in squared euclidean
/// distance, and that distance; ties go to the lowest row. Small dimensions get one tight
/// loop instead of a call per row.
pub(crate) fn nearest_row(x: &[f32], rows: &[f32], first_index: usize) -> (usize, f32) {
    let dim = x.len();
    if dim >= LANES {
        let mut best = (first_index, f32::INFINITY);
        for (k, w) in rows.chunks_exact(dim).enumerate() {
            let s = squared_distance(x, w);
            if s < best.1 {
                best = (first_index + k, s);
            }
        }
        best
    } else {
        nearest_row_small(x, rows, first_index)
    }
}

#[multiversion(targets("x86_64+avx512f+avx512bw+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
fn nearest_row_small(x: &[f32], rows: &[f32], first_index: usize) -> (usize, f32) {
    // With fewer than 64 elements the lanes past the dimension hold zeros, and the 64-lane
    // halving tree then equals the tree over the next power of two: same bits, less work.
    match x.len().next_power_of_two() {
        1 => scan_small::<1>(x, rows, first_index),
        2 => scan_small::<2>(x, rows, first_index),
        4 => scan_small::<4>(x, rows, first_index),
        8 => scan_small::<8>(x, rows, first_index),
        16 => scan_small::<16>(x, rows, first_index),
        32 => scan_small::<32>(x, rows, first_index),
        _ => scan_small::<64>(x, rows, first_index),
    }
}

#[inline(always)]
fn scan_small<const P: usize>(x: &[f32], rows: &[f32], first_index: usize) -> (usize, f32) {
    let dim = x.len();
    debug_assert!(dim <= P);
    let mut best = (first_index, f32::INFINITY);
    for (k, w) in rows.chunks_exact(dim).enumerate() {
        let mut lanes = [0f32; P];
        for c in 0..dim {
            lanes[c] = fma_square_diff(x[c], w[c], 0.0);
        }
        let mut width = P / 2;
        while width > 0 {
            for i in 0..width {
                lanes[i] += lanes[i + width];
            }
            width /= 2;
        }
        if lanes[0] < best.1 {
            best = (first_index + k, lanes[0]);
        }
    }
    best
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
    fn every_instruction_set_gives_the_same_bits() {
        let a: Vec<f32> = (0..1000).map(|i| (i as f32 * 0.37).sin()).collect();
        let b: Vec<f32> = (0..1000).map(|i| (i as f32 * 0.11).cos()).collect();
        for n in [0usize, 5, 31, 32, 33, 100, 784, 1000] {
            let (a, b) = (&a[..n], &b[..n]);
            let want_dot = reduce_scalar(a, b, fma_product);
            let want_sq = reduce_scalar(a, b, fma_square_diff);
            #[cfg(target_arch = "x86_64")]
            {
                if std::arch::is_x86_feature_detected!("avx512f") {
                    // SAFETY: feature detected.
                    unsafe {
                        assert_eq!(x86::dot512(a, b).to_bits(), want_dot.to_bits());
                        assert_eq!(x86::sqdist512(a, b).to_bits(), want_sq.to_bits());
                    }
                }
                if std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
                {
                    // SAFETY: features detected.
                    unsafe {
                        assert_eq!(x86::dot256(a, b).to_bits(), want_dot.to_bits());
                        assert_eq!(x86::sqdist256(a, b).to_bits(), want_sq.to_bits());
                    }
                }
            }
            assert_eq!(dot(a, b).to_bits(), want_dot.to_bits());
        }
    }

    #[test]
    fn nearest_row_agrees_with_squared_distance() {
        for dim in [1usize, 2, 3, 7, 63, 64, 65, 784] {
            let x: Vec<f32> = (0..dim).map(|i| (i as f32 * 0.3).sin()).collect();
            let rows: Vec<f32> = (0..40 * dim).map(|i| (i as f32 * 0.017).cos()).collect();
            let (k, s) = nearest_row(&x, &rows, 5);
            let want: Vec<f32> = rows.chunks(dim).map(|w| squared_distance(&x, w)).collect();
            let min = want.iter().cloned().fold(f32::INFINITY, f32::min);
            assert_eq!(s.to_bits(), min.to_bits(), "dim {dim}");
            assert_eq!(k - 5, want.iter().position(|&v| v == min).unwrap());
        }
    }

    #[test]
    fn kernels_match_plain_loops() {
        for n in [0usize, 1, 7, 16, 17, 40, 784] {
            let a: Vec<f32> = (0..n).map(|i| (i as f32 * 0.37).sin()).collect();
            let b: Vec<f32> = (0..n).map(|i| (i as f32 * 0.11).cos()).collect();
            let d: f64 = a
                .iter()
                .zip(&b)
                .map(|(x, y)| (*x as f64) * (*y as f64))
                .sum();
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

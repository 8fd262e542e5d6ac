//! Safe wrappers over the `gemm` crate's f32 and f64 matrix products.
//!
//! `gemm` picks AVX-512, AVX2 or scalar kernels at run time. The callers split work into
//! blocks themselves (and run the blocks with rayon), so each product here runs on one
//! thread and results do not depend on the thread count.

use gemm::Parallelism;

/// The element types the products are used with.
pub(crate) trait Real: Copy + 'static {
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
}

/// C (`m × n`, row stride `ldc`) ← A·B, where element (i, p) of A is at
/// `a[i·a_rs + p·a_cs]` and element (p, j) of B at `b[p·b_rs + j·b_cs]`. Checks that every
/// index stays inside the slices.
#[allow(clippy::too_many_arguments)]
fn product<T: Real>(
    (m, n, k): (usize, usize, usize),
    a: &[T],
    (a_rs, a_cs): (usize, usize),
    b: &[T],
    (b_rs, b_cs): (usize, usize),
    c: &mut [T],
    ldc: usize,
) {
    if m == 0 || n == 0 {
        return;
    }
    assert!(n <= ldc && c.len() > (m - 1) * ldc + n - 1);
    if k == 0 {
        for row in c.chunks_mut(ldc).take(m) {
            row[..n].fill(T::ZERO);
        }
        return;
    }
    assert!(a.len() > (m - 1) * a_rs + (k - 1) * a_cs);
    assert!(b.len() > (k - 1) * b_rs + (n - 1) * b_cs);
    // SAFETY: the asserts above keep every index the product touches inside the slices;
    // `c` is borrowed mutably, so nothing else aliases it.
    unsafe {
        gemm::gemm(
            m,
            n,
            k,
            c.as_mut_ptr(),
            1,
            ldc as isize,
            false,
            a.as_ptr(),
            a_cs as isize,
            a_rs as isize,
            b.as_ptr(),
            b_cs as isize,
            b_rs as isize,
            T::ZERO,
            T::ONE,
            false,
            false,
            false,
            Parallelism::None,
        );
    }
}

/// C ← A·Bᵀ, with A `m × k` (row stride `lda`), B `n × k` (row stride `ldb`) and C `m × n`
/// (row stride `ldc`), all row-major.
#[allow(clippy::too_many_arguments)]
pub(crate) fn a_bt<T: Real>(
    m: usize,
    n: usize,
    k: usize,
    a: &[T],
    lda: usize,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
) {
    assert!(k <= lda && k <= ldb);
    product((m, n, k), a, (lda, 1), b, (1, ldb), c, ldc);
}

/// C ← A·B, with A `m × k` (row stride `lda`), B `k × n` (row stride `ldb`) and C `m × n`
/// (row stride `ldc`), all row-major.
#[allow(clippy::too_many_arguments)]
pub(crate) fn a_b<T: Real>(
    m: usize,
    n: usize,
    k: usize,
    a: &[T],
    lda: usize,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
) {
    assert!(k <= lda && n <= ldb);
    product((m, n, k), a, (lda, 1), b, (ldb, 1), c, ldc);
}

/// C ← Aᵀ·B, with A `k × m` (row stride `lda`), B `k × n` (row stride `ldb`) and C `m × n`
/// (row stride `ldc`), all row-major.
#[allow(clippy::too_many_arguments)]
pub(crate) fn at_b<T: Real>(
    m: usize,
    n: usize,
    k: usize,
    a: &[T],
    lda: usize,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
) {
    assert!(m <= lda && n <= ldb);
    product((m, n, k), a, (1, lda), b, (ldb, 1), c, ldc);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_match_naive_loops() {
        let (m, n, k) = (5, 7, 3);
        let a: Vec<f32> = (0..m * k).map(|i| i as f32 - 4.0).collect();
        let bt: Vec<f32> = (0..n * k).map(|i| (i % 5) as f32).collect();
        let mut c = vec![f32::NAN; m * n];
        a_bt(m, n, k, &a, k, &bt, k, &mut c, n);
        let mut b = vec![0f32; k * n];
        for j in 0..n {
            for p in 0..k {
                b[p * n + j] = bt[j * k + p];
            }
        }
        let mut c2 = vec![f32::NAN; m * n];
        a_b(m, n, k, &a, k, &b, n, &mut c2, n);
        // A is m x k; its transpose stored row-major is k x m.
        let mut at = vec![0f32; k * m];
        for i in 0..m {
            for p in 0..k {
                at[p * m + i] = a[i * k + p];
            }
        }
        let mut c3 = vec![f32::NAN; m * n];
        at_b(m, n, k, &at, m, &b, n, &mut c3, n);
        for i in 0..m {
            for j in 0..n {
                let want: f32 = (0..k).map(|p| a[i * k + p] * bt[j * k + p]).sum();
                assert_eq!(c[i * n + j], want);
                assert_eq!(c2[i * n + j], want);
                assert_eq!(c3[i * n + j], want);
            }
        }
        let a64: Vec<f64> = a.iter().map(|v| *v as f64).collect();
        let b64: Vec<f64> = b.iter().map(|v| *v as f64).collect();
        let mut c4 = vec![f64::NAN; m * n];
        a_b(m, n, k, &a64, k, &b64, n, &mut c4, n);
        for (x, y) in c2.iter().zip(&c4) {
            assert_eq!(*x as f64, *y);
        }
    }
}

//! Safe wrappers over the `gemm` crate's f32 matrix product.
//!
//! `gemm` picks AVX-512, AVX2 or scalar kernels at run time. The callers split work into
//! blocks themselves (and run the blocks with rayon), so each product here runs on one
//! thread and results do not depend on the thread count.

use gemm::Parallelism;

/// C (`m × n`, row stride `ldc`) ← A·B, where element (i, p) of A is at
/// `a[i·a_rs + p·a_cs]` and element (p, j) of B at `b[p·b_rs + j·b_cs]`. Checks that every
/// index stays inside the slices.
#[allow(clippy::too_many_arguments)]
fn product(
    (m, n, k): (usize, usize, usize),
    a: &[f32],
    (a_rs, a_cs): (usize, usize),
    b: &[f32],
    (b_rs, b_cs): (usize, usize),
    c: &mut [f32],
    ldc: usize,
) {
    if m == 0 || n == 0 {
        return;
    }
    assert!(n <= ldc && c.len() > (m - 1) * ldc + n - 1);
    if k == 0 {
        for row in c.chunks_mut(ldc).take(m) {
            row[..n].fill(0.0);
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
            0.0,
            1.0,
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
pub(crate) fn a_bt(
    m: usize,
    n: usize,
    k: usize,
    a: &[f32],
    lda: usize,
    b: &[f32],
    ldb: usize,
    c: &mut [f32],
    ldc: usize,
) {
    assert!(k <= lda && k <= ldb);
    product((m, n, k), a, (lda, 1), b, (1, ldb), c, ldc);
}

/// C ← A·B, with A `m × k` (row stride `lda`), B `k × n` (row stride `ldb`) and C `m × n`
/// (row stride `ldc`), all row-major.
#[allow(clippy::too_many_arguments)]
pub(crate) fn a_b(
    m: usize,
    n: usize,
    k: usize,
    a: &[f32],
    lda: usize,
    b: &[f32],
    ldb: usize,
    c: &mut [f32],
    ldc: usize,
) {
    assert!(k <= lda && n <= ldb);
    product((m, n, k), a, (lda, 1), b, (ldb, 1), c, ldc);
}

/// C ← Aᵀ·B, with A `k × m` (row stride `lda`), B `k × n` (row stride `ldb`) and C `m × n`
/// (row stride `ldc`), all row-major.
#[allow(clippy::too_many_arguments)]
pub(crate) fn at_b(
    m: usize,
    n: usize,
    k: usize,
    a: &[f32],
    lda: usize,
    b: &[f32],
    ldb: usize,
    c: &mut [f32],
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
    }
}

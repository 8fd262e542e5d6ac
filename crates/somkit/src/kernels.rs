//! Small vector kernels, with AVX-512, AVX2 and plain versions picked at run time.
//!
//! **Same bits on every instruction set.** The reductions keep 64 partial sums (lane `i`
//! sums elements `i`, `i + 64`, …, the tail included) with fused multiply-adds and combine
//! them in one fixed order, in every version. The element-wise kernels and the kernels for
//! dimensions up to 8 are written once in plain Rust (no fused multiply-add, no
//! reassociation) and compiled once per instruction set, so the vectoriser may only change
//! how many lanes run at a time, never the result.
//!
//! **No subnormal numbers.** A multiply or add that reads or produces a subnormal f32 costs
//! a microcode assist of about 150 cycles on current x86 cores, and a weight pulled towards
//! a component that is 0 in every sample decays geometrically through that range. The
//! kernels therefore keep every stored weight either 0 or at least [`WEIGHT_FLOOR`] = 2⁻⁶³
//! in magnitude (the smallest value whose square is a normal f32), and training skips a
//! unit whose step α·h is below [`STEP_FLOOR`] = 2⁻⁶². For data whose non-zero values are
//! at least 2⁻³⁹ in magnitude it follows that every difference x − w is 0 or at least 2⁻⁶³,
//! so every product and sum in an update or a squared distance is 0 or normal: no kernel
//! reads or writes a subnormal. This is done by comparisons in the kernels, not by the
//! processor's flush-to-zero mode, which is per-thread state that worker threads and
//! callers would not share (and that would also change the matrix products).

use std::sync::OnceLock;

/// Partial sums per reduction (four AVX-512 registers: enough to hide the FMA latency).
const LANES: usize = 64;

/// Stored weights of smaller magnitude are stored as 0: 2⁻⁶³, whose square 2⁻¹²⁶ is the
/// smallest normal f32.
pub(crate) const WEIGHT_FLOOR: f32 = f32::from_bits(0x2000_0000);

/// Online steps α·h of smaller magnitude leave the unit alone: 2⁻⁶² (so that a step times a
/// difference of at least [`WEIGHT_FLOOR`] is a normal number).
pub(crate) const STEP_FLOOR: f64 = 2.168_404_344_971_009e-19;

/// A pull leaves every weight of magnitude at least this (2⁻³⁹) outside (0, [`WEIGHT_FLOOR`]),
/// so the flush after it changes nothing: with |w| ≥ 2⁻³⁹ and p = s·(x − w) rounded, either
/// |p| < |w|/2 and |w + p| > 2⁻⁴⁰, or |p| ≥ 2⁻⁴⁰, and then w and p are both multiples of
/// 2⁻⁶³, so w + p is 0 or at least 2⁻⁶³ before rounding and after it.
pub(crate) const CLEAR_FLOOR: f32 = f32::from_bits(0x2C00_0000);

/// Dimensions up to this use the kernels that run across units.
pub(crate) const SMALL_DIM: usize = 8;

/// `v`, or 0 when its magnitude is below [`WEIGHT_FLOOR`] (NaN stays NaN).
#[inline(always)]
pub(crate) fn flush(v: f32) -> f32 {
    if v.abs() < WEIGHT_FLOOR {
        0.0
    } else {
        v
    }
}

/// Applies [`flush`] to every value.
pub(crate) fn flush_all(values: &mut [f32]) {
    for v in values {
        *v = flush(*v);
    }
}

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

/// The update of one component: w + s·(x − w), flushed.
#[inline(always)]
fn pulled(w: f32, x: f32, s: f32) -> f32 {
    flush(w + s * (x - w))
}

/// The scalar definition of [`pull_then_distance`].
fn pull_then_distance_scalar(w: &mut [f32], x: &[f32], s: f32, y: &[f32]) -> f32 {
    generic::pull_towards(w, x, s);
    reduce_scalar(y, w, fma_square_diff)
}

/// Kernels written once, compiled once per instruction set by the wrappers below.
mod generic {
    use super::{pulled, SMALL_DIM};

    #[inline(always)]
    pub(super) fn pull_towards(w: &mut [f32], x: &[f32], s: f32) {
        for (wi, xi) in w.iter_mut().zip(x) {
            *wi = pulled(*wi, *xi, s);
        }
    }

    /// [`pull_towards`] without the flush, for weights that it would not change (see
    /// [`super::CLEAR_FLOOR`]).
    #[inline(always)]
    pub(super) fn pull_unflushed(w: &mut [f32], x: &[f32], s: f32) {
        for (wi, xi) in w.iter_mut().zip(x) {
            *wi += s * (*xi - *wi);
        }
    }

    /// Pulls every unit of `w` (rows of `D`) by its own step; a step of 0 leaves it as it
    /// is (w + 0·(x − w) = w), so the loop needs no branch and runs across units.
    #[inline(always)]
    pub(super) fn pull_units<const D: usize>(w: &mut [f32], steps: &[f32], x: &[f32]) {
        let x: &[f32; D] = x.try_into().expect("dimension D");
        for (wk, &s) in w.chunks_exact_mut(D).zip(steps) {
            for j in 0..D {
                wk[j] = pulled(wk[j], x[j], s);
            }
        }
    }

    /// Squared distances from `x` to every row of `rows` (rows of `D`), each summed as the
    /// 64-lane reduction does for `D` ≤ 64: lanes past `D` hold zeros, so the halving tree
    /// over `P` = `D.next_power_of_two()` lanes gives the same bits.
    #[inline(always)]
    pub(super) fn distances<const D: usize, const P: usize>(
        x: &[f32],
        rows: &[f32],
        out: &mut [f32],
    ) {
        let x: &[f32; D] = x.try_into().expect("dimension D");
        for (w, o) in rows.chunks_exact(D).zip(out.iter_mut()) {
            let mut lanes = [0f32; P];
            for j in 0..D {
                let d = x[j] - w[j];
                lanes[j] = d * d;
            }
            let mut width = P / 2;
            while width > 0 {
                for i in 0..width {
                    lanes[i] += lanes[i + width];
                }
                width /= 2;
            }
            *o = lanes[0];
        }
    }

    /// The first row of `rows` nearest to `x` (rows of `P` ≥ dimension ≤ 64 lanes).
    #[inline(always)]
    pub(super) fn scan_small<const P: usize>(
        x: &[f32],
        rows: &[f32],
        first_index: usize,
    ) -> (usize, f32) {
        let dim = x.len();
        debug_assert!(dim <= P && dim > SMALL_DIM || P <= 64);
        let mut best = (first_index, f32::INFINITY);
        for (k, w) in rows.chunks_exact(dim).enumerate() {
            let mut lanes = [0f32; P];
            for c in 0..dim {
                let d = x[c] - w[c];
                lanes[c] = d * d;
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

    #[inline(always)]
    pub(super) fn add_scaled(acc: &mut [f64], x: &[f32], h: f64) {
        for (a, xi) in acc.iter_mut().zip(x) {
            *a += h * *xi as f64;
        }
    }

    /// The first index of the smallest of `scores` (all non-negative), and that score.
    #[inline(always)]
    pub(super) fn first_minimum(scores: &[f32]) -> (usize, f32) {
        // Non-negative floats order like their bit patterns, and an integer minimum
        // vectorises.
        let min = scores.iter().map(|s| s.to_bits()).min().unwrap_or(u32::MAX);
        // The first block of 16 that holds it (a test per block, not per score), then the
        // position inside that block.
        const SEEK: usize = 16;
        let block = scores
            .chunks(SEEK)
            .position(|c| c.iter().fold(false, |hit, s| hit | (s.to_bits() == min)))
            .unwrap_or(0);
        let at = scores[block * SEEK..]
            .iter()
            .position(|s| s.to_bits() == min)
            .map_or(0, |i| block * SEEK + i);
        (at, f32::from_bits(min))
    }
}

/// Declares the kernels of [`generic`] once more with the given target features.
macro_rules! compiled_for {
    ($module:ident, $features:literal) => {
        #[cfg(target_arch = "x86_64")]
        mod $module {
            use super::generic;

            #[target_feature(enable = $features)]
            pub(super) unsafe fn pull_towards(w: &mut [f32], x: &[f32], s: f32) {
                generic::pull_towards(w, x, s)
            }

            // Only the AVX2 version tracks clear units.
            #[allow(dead_code)]
            #[target_feature(enable = $features)]
            pub(super) unsafe fn pull_unflushed(w: &mut [f32], x: &[f32], s: f32) {
                generic::pull_unflushed(w, x, s)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn pull_units<const D: usize>(
                w: &mut [f32],
                steps: &[f32],
                x: &[f32],
            ) {
                generic::pull_units::<D>(w, steps, x)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn distances<const D: usize, const P: usize>(
                x: &[f32],
                rows: &[f32],
                out: &mut [f32],
            ) {
                generic::distances::<D, P>(x, rows, out)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn scan_small<const P: usize>(
                x: &[f32],
                rows: &[f32],
                first_index: usize,
            ) -> (usize, f32) {
                generic::scan_small::<P>(x, rows, first_index)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn add_scaled(acc: &mut [f64], x: &[f32], h: f64) {
                generic::add_scaled(acc, x, h)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn first_minimum(scores: &[f32]) -> (usize, f32) {
                generic::first_minimum(scores)
            }
        }
    };
}

compiled_for!(avx512, "avx512f,avx512bw,avx512vl,avx2,fma");
compiled_for!(avx2, "avx2,fma");

/// Calls the version of a [`generic`] kernel for the instruction set in use.
macro_rules! by_isa {
    ($f:ident $(::<$($g:tt),*>)? ($($a:expr),*)) => {
        match isa() {
            // SAFETY: the features were detected at run time.
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => unsafe { avx512::$f$(::<$($g),*>)?($($a),*) },
            // SAFETY: the features were detected at run time.
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => unsafe { avx2::$f$(::<$($g),*>)?($($a),*) },
            _ => generic::$f$(::<$($g),*>)?($($a),*),
        }
    };
}

mod lanes;
pub(crate) use lanes::UnitLanes;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{combine, fma_product, fma_square_diff, pulled, LANES, WEIGHT_FLOOR};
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
                // The tail's whole vectors go to the lanes the scalar definition gives them.
                let mut q = 0;
                while i + 16 <= a.len() {
                    // SAFETY: i + 16 <= len of both slices.
                    unsafe {
                        let xa = _mm512_loadu_ps(pa.add(i));
                        let xb = _mm512_loadu_ps(pb.add(i));
                        acc_v[q] = $body512(xa, xb, acc_v[q]);
                    }
                    i += 16;
                    q += 1;
                }
                let mut acc = [0f32; LANES];
                for (q, v) in acc_v.iter().enumerate() {
                    // SAFETY: acc holds 64 floats.
                    unsafe { _mm512_storeu_ps(acc.as_mut_ptr().add(16 * q), *v) };
                }
                for (j, (x, y)) in a[i..].iter().zip(&b[i..]).enumerate() {
                    acc[i - split + j] = $scalar(*x, *y, acc[i - split + j]);
                }
                combine(acc)
            }

            /// AVX2 + FMA version: the last partial vector is a masked load (its other
            /// lanes add 0·0), and the halving tree runs in registers.
            #[target_feature(enable = "avx2,fma")]
            #[inline]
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
                // The tail's vectors go to the lanes the scalar definition gives them (a
                // loop of constant length, so that the sums stay in registers).
                let (whole, rest) = ((a.len() - split) / 8, (a.len() - split) % 8);
                let mask = tail_mask256(rest);
                for (q, acc) in acc_v.iter_mut().enumerate() {
                    let at = split + 8 * q;
                    if q < whole {
                        // SAFETY: at + 8 <= len of both slices.
                        unsafe {
                            let xa = _mm256_loadu_ps(pa.add(at));
                            let xb = _mm256_loadu_ps(pb.add(at));
                            *acc = $body256(xa, xb, *acc);
                        }
                    } else if q == whole && rest > 0 {
                        // SAFETY: the mask loads only the elements at..len of both slices.
                        unsafe {
                            let xa = _mm256_maskload_ps(pa.add(at), mask);
                            let xb = _mm256_maskload_ps(pb.add(at), mask);
                            *acc = $body256(xa, xb, *acc);
                        }
                    }
                }
                // SAFETY: the features are enabled on this function.
                unsafe { combine256(acc_v) }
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

    /// A mask of the first `n` (< 8) lanes.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn tail_mask256(n: usize) -> __m256i {
        let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        _mm256_cmpgt_epi32(_mm256_set1_epi32(n as i32), lanes)
    }

    /// [`combine`] of the 64 lanes held by eight vectors (vector q: lanes 8q..8q + 8),
    /// with the same additions in the same order, in registers.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn combine256(v: [__m256; 8]) -> f32 {
        // Widths 32, 16, 8: whole vectors.
        let a = [
            _mm256_add_ps(v[0], v[4]),
            _mm256_add_ps(v[1], v[5]),
            _mm256_add_ps(v[2], v[6]),
            _mm256_add_ps(v[3], v[7]),
        ];
        let b = [_mm256_add_ps(a[0], a[2]), _mm256_add_ps(a[1], a[3])];
        let c = _mm256_add_ps(b[0], b[1]);
        // Width 4: the two halves; 2: lanes 2, 3 onto 0, 1; 1: lane 1 onto 0.
        let d = _mm_add_ps(_mm256_castps256_ps128(c), _mm256_extractf128_ps::<1>(c));
        let e = _mm_add_ps(d, _mm_movehl_ps(d, d));
        _mm_cvtss_f32(_mm_add_ss(e, _mm_movehdup_ps(e)))
    }

    /// [`sqdist256`] of `a` and `b`, and the least value of `b` (NaN aside), or with
    /// `ZEROS` (for non-negative `b`) its least non-zero value (+∞ when all are 0).
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn sqdist_least256<const ZEROS: bool>(a: &[f32], b: &[f32]) -> (f32, f32) {
        let split = a.len() / LANES * LANES;
        let (pa, pb) = (a.as_ptr(), b.as_ptr());
        let mut acc_v = [_mm256_setzero_ps(); 8];
        // The least value, or (ZEROS) the least bits − 1 as unsigned: +0 gives the most.
        let mut least = _mm256_set1_ps(f32::INFINITY);
        let ones = _mm256_set1_epi32(-1);
        let mut least_bits = ones;
        let mut i = 0;
        let mut track = |xb: __m256| {
            if ZEROS {
                let below = _mm256_add_epi32(_mm256_castps_si256(xb), ones);
                least_bits = _mm256_min_epu32(below, least_bits);
            } else {
                least = _mm256_min_ps(xb, least);
            }
        };
        while i < split {
            for (q, acc) in acc_v.iter_mut().enumerate() {
                // SAFETY: i + 8q + 8 <= split <= len of both slices.
                unsafe {
                    let xa = _mm256_loadu_ps(pa.add(i + 8 * q));
                    let xb = _mm256_loadu_ps(pb.add(i + 8 * q));
                    track(xb);
                    let d = _mm256_sub_ps(xa, xb);
                    *acc = _mm256_fmadd_ps(d, d, *acc);
                }
            }
            i += LANES;
        }
        let (whole, rest) = ((a.len() - split) / 8, (a.len() - split) % 8);
        let mask = tail_mask256(rest);
        for (q, acc) in acc_v.iter_mut().enumerate() {
            let at = split + 8 * q;
            if q < whole {
                // SAFETY: at + 8 <= len of both slices.
                unsafe {
                    let xa = _mm256_loadu_ps(pa.add(at));
                    let xb = _mm256_loadu_ps(pb.add(at));
                    track(xb);
                    let d = _mm256_sub_ps(xa, xb);
                    *acc = _mm256_fmadd_ps(d, d, *acc);
                }
            } else if q == whole && rest > 0 {
                // SAFETY: the mask loads only the elements at..len of both slices.
                unsafe {
                    let xa = _mm256_maskload_ps(pa.add(at), mask);
                    let xb = _mm256_maskload_ps(pb.add(at), mask);
                    // The lanes past the end hold +0: clear with ZEROS, +∞ without.
                    let inf = _mm256_set1_ps(f32::INFINITY);
                    track(_mm256_blendv_ps(inf, xb, _mm256_castsi256_ps(mask)));
                    let d = _mm256_sub_ps(xa, xb);
                    *acc = _mm256_fmadd_ps(d, d, *acc);
                }
            }
        }
        let least = if ZEROS {
            let mut lanes = [0u32; 8];
            // SAFETY: lanes holds 8 u32.
            unsafe { _mm256_storeu_si256(lanes.as_mut_ptr().cast(), least_bits) };
            match lanes.iter().min() {
                Some(&u) if u < f32::INFINITY.to_bits() => f32::from_bits(u + 1),
                _ => f32::INFINITY,
            }
        } else {
            let mut lanes = [0f32; 8];
            // SAFETY: lanes holds 8 floats.
            unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), least) };
            lanes.iter().fold(f32::INFINITY, |m, v| m.min(*v))
        };
        // SAFETY: the features are enabled on this function.
        (unsafe { combine256(acc_v) }, least)
    }

    /// For `V` = ⌈dim / 8⌉ ≤ 8 vectors (`FULL`: dim = 8V): unit `w` pulled towards `x` by
    /// `s` (with `PULL`; without it left as it is) and flushed, as [`super::pulled`] does
    /// it, then its squared distance to `y`, as [`sqdist256`] sums it — in registers, the
    /// unit loaded and stored once.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(super) unsafe fn pull_sqdist_short256<
        const V: usize,
        const FULL: bool,
        const PULL: bool,
    >(
        w: &mut [f32],
        x: &[f32],
        s: f32,
        y: &[f32],
    ) -> f32 {
        let n = w.len();
        debug_assert!(n <= 8 * V && n > 8 * (V - 1) && x.len() == n && y.len() == n);
        debug_assert!(FULL == (n == 8 * V));
        let (pw, px, py) = (w.as_mut_ptr(), x.as_ptr(), y.as_ptr());
        let mask = tail_mask256(n % 8);
        let (sv, floor) = (_mm256_set1_ps(s), _mm256_set1_ps(WEIGHT_FLOOR));
        let sign = _mm256_set1_ps(-0.0);
        let mut acc = [_mm256_setzero_ps(); 8];
        for (q, acc) in acc.iter_mut().enumerate().take(V) {
            let at = 8 * q;
            let masked = !FULL && q + 1 == V;
            // SAFETY: a whole vector q < n / 8 lies inside the slices; the last, partial
            // one is loaded and stored through the mask of its n % 8 elements.
            unsafe {
                let load = |p: *const f32| {
                    if masked {
                        _mm256_maskload_ps(p, mask)
                    } else {
                        _mm256_loadu_ps(p)
                    }
                };
                let (mut wv, yv) = (load(pw.add(at)), load(py.add(at)));
                if PULL {
                    let xv = load(px.add(at));
                    let p = _mm256_add_ps(wv, _mm256_mul_ps(sv, _mm256_sub_ps(xv, wv)));
                    let tiny = _mm256_cmp_ps::<_CMP_LT_OQ>(_mm256_andnot_ps(sign, p), floor);
                    wv = _mm256_andnot_ps(tiny, p);
                    if masked {
                        _mm256_maskstore_ps(pw.add(at), mask, wv);
                    } else {
                        _mm256_storeu_ps(pw.add(at), wv);
                    }
                }
                let d = _mm256_sub_ps(yv, wv);
                *acc = _mm256_fmadd_ps(d, d, *acc);
            }
        }
        // SAFETY: the features are enabled on this function.
        unsafe { combine256(acc) }
    }

    /// The update of the vector's last components (fewer than one vector) and their lanes
    /// of the distance, as the scalar definition does them; `acc` starts at their lane.
    #[inline(always)]
    fn tail(w: &mut [f32], x: &[f32], s: f32, y: &[f32], acc: &mut [f32]) {
        for (j, ((wi, xi), yi)) in w.iter_mut().zip(x).zip(y).enumerate() {
            *wi = pulled(*wi, *xi, s);
            acc[j] = fma_square_diff(*yi, *wi, acc[j]);
        }
    }

    /// One AVX-512 vector of the fused pass at `at`: pull, flush, store, accumulate.
    ///
    /// # Safety
    /// `at + 16` must not exceed the length of the three slices behind the pointers.
    #[target_feature(enable = "avx512f")]
    #[inline]
    unsafe fn pull_then_distance_vector512(
        (pw, px, py): (*mut f32, *const f32, *const f32),
        at: usize,
        step: __m512,
        acc: __m512,
    ) -> __m512 {
        let floor = _mm512_set1_ps(WEIGHT_FLOOR);
        let zero = _mm512_setzero_ps();
        // SAFETY: the caller keeps at + 16 within the slices.
        unsafe {
            let wv = _mm512_loadu_ps(pw.add(at));
            let xv = _mm512_loadu_ps(px.add(at));
            let yv = _mm512_loadu_ps(py.add(at));
            let r = _mm512_add_ps(wv, _mm512_mul_ps(step, _mm512_sub_ps(xv, wv)));
            let tiny = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(_mm512_abs_ps(r), floor);
            let r = _mm512_mask_mov_ps(r, tiny, zero);
            _mm512_storeu_ps(pw.add(at), r);
            let d = _mm512_sub_ps(yv, r);
            _mm512_fmadd_ps(d, d, acc)
        }
    }

    /// AVX-512 version of [`super::pull_then_distance`].
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn pull_then_distance512(w: &mut [f32], x: &[f32], s: f32, y: &[f32]) -> f32 {
        let n = w.len();
        let split = n / LANES * LANES;
        let ptrs = (w.as_mut_ptr(), x.as_ptr(), y.as_ptr());
        let step = _mm512_set1_ps(s);
        let mut acc_v = [_mm512_setzero_ps(); 4];
        let mut i = 0;
        while i < split {
            for (q, acc) in acc_v.iter_mut().enumerate() {
                // SAFETY: i + 16q + 16 <= split <= len of the three slices.
                *acc = unsafe { pull_then_distance_vector512(ptrs, i + 16 * q, step, *acc) };
            }
            i += LANES;
        }
        // The tail's whole vectors go to the lanes the scalar definition gives them.
        let mut q = 0;
        while i + 16 <= n {
            // SAFETY: i + 16 <= len of the three slices.
            acc_v[q] = unsafe { pull_then_distance_vector512(ptrs, i, step, acc_v[q]) };
            i += 16;
            q += 1;
        }
        let mut acc = [0f32; LANES];
        for (q, v) in acc_v.iter().enumerate() {
            // SAFETY: acc holds 64 floats.
            unsafe { _mm512_storeu_ps(acc.as_mut_ptr().add(16 * q), *v) };
        }
        tail(&mut w[i..], &x[i..], s, &y[i..], &mut acc[i - split..]);
        combine(acc)
    }
}

/// The instruction sets the kernels are compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    Avx512,
    Avx2,
    Scalar,
}

/// The best instruction set of this processor.
fn detected() -> Isa {
    static ISA: OnceLock<Isa> = OnceLock::new();
    *ISA.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512bw")
                && std::arch::is_x86_feature_detected!("avx512vl")
                && std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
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

#[cfg(not(test))]
#[inline(always)]
fn isa() -> Isa {
    detected()
}

#[cfg(test)]
pub(crate) use forced::{available_isas, isa, with_isa};

/// Tests can run code with a lesser instruction set, to check that every version gives
/// the same bits.
#[cfg(test)]
mod forced {
    use super::{detected, Isa};
    use std::sync::atomic::{AtomicU8, Ordering};
    use std::sync::Mutex;

    static FORCED: AtomicU8 = AtomicU8::new(0);
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

    pub(crate) fn isa() -> Isa {
        match FORCED.load(Ordering::Relaxed) {
            1 => Isa::Avx512,
            2 => Isa::Avx2,
            3 => Isa::Scalar,
            _ => detected(),
        }
    }

    /// The instruction sets this processor can run, best first.
    pub(crate) fn available_isas() -> Vec<Isa> {
        match detected() {
            Isa::Avx512 => vec![Isa::Avx512, Isa::Avx2, Isa::Scalar],
            Isa::Avx2 => vec![Isa::Avx2, Isa::Scalar],
            Isa::Scalar => vec![Isa::Scalar],
        }
    }

    /// Runs `f` with every kernel on `isa` (on every thread: other tests running meanwhile
    /// get the same results, only slower).
    pub(crate) fn with_isa<T>(isa: Isa, f: impl FnOnce() -> T) -> T {
        let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
        FORCED.store(
            match isa {
                Isa::Avx512 => 1,
                Isa::Avx2 => 2,
                Isa::Scalar => 3,
            },
            Ordering::Relaxed,
        );
        let out = f();
        FORCED.store(0, Ordering::Relaxed);
        out
    }
}

/// Σ aᵢ·bᵢ.
pub(crate) fn dot(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    match isa() {
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::dot512(a, b) },
        // SAFETY: the feature was detected at run time.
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
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::sqdist256(a, b) },
        _ => reduce_scalar(a, b, fma_square_diff),
    }
}

/// w ← w + s·(x − w), then the squared distance from `y` to the new w, in one pass:
/// the same bits as [`pull_towards`] followed by [`squared_distance`]`(y, w)`.
pub(crate) fn pull_then_distance(w: &mut [f32], x: &[f32], s: f32, y: &[f32]) -> f32 {
    assert!(w.len() == x.len() && w.len() == y.len());
    match isa() {
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::pull_then_distance512(w, x, s, y) },
        // SAFETY: the feature was detected at run time.
        #[cfg(target_arch = "x86_64")]
        // Two passes: on AVX2 they ran faster than one fused pass (dimension 300: 1.05 s
        // against 1.25 s of CPU time for an epoch of the TorchSOM bench case; 784: equal).
        Isa::Avx2 => unsafe {
            avx2::pull_towards(w, x, s);
            x86::sqdist256(y, w)
        },
        _ => pull_then_distance_scalar(w, x, s, y),
    }
}

/// [`pull_then_distance`], skipping the flush when `clear` (the caller knows that it would
/// change nothing, see `train::clearance`); also returns the least new weight (with
/// `zeros`, for non-negative weights: the least non-zero one), or 0 where not tracked.
/// The same bits as [`pull_then_distance`] either way.
pub(crate) fn pull_then_distance_tracked(
    w: &mut [f32],
    (x, s): (&[f32], f32),
    y: &[f32],
    clear: bool,
    zeros: bool,
) -> (f32, f32) {
    assert!(w.len() == x.len() && w.len() == y.len());
    match isa() {
        // SAFETY: the features were detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe {
            if clear {
                avx2::pull_unflushed(w, x, s);
            } else {
                avx2::pull_towards(w, x, s);
            }
            if zeros {
                x86::sqdist_least256::<true>(y, w)
            } else {
                x86::sqdist_least256::<false>(y, w)
            }
        },
        // The other versions always flush (and track nothing).
        _ => (pull_then_distance(w, x, s, y), 0.0),
    }
}

/// The fused online pass over consecutive units `units` (rows of `x.len()`), each as
/// [`pull_then_distance_tracked`] or [`squared_distance`] would do it: unit k with a step
/// `steps[k]` ≠ 0 is pulled towards `x`, skipping the flush when `clear(steps[k], least[k])`,
/// its least new weight stored in `least[k]` (with `zeros`: the least non-zero one), and
/// scored against `y`; a unit with step 0 is only scored. Returns the first unit with the
/// lowest score, and that score. On AVX2 the loop over units is compiled with the kernels
/// inlined into it, which matters on small maps of small dimension, where the calls
/// per unit cost as much as the arithmetic.
pub(crate) fn pull_and_search(
    units: &mut [f32],
    (x, steps): (&[f32], &[f32]),
    y: &[f32],
    least: &mut [f32],
    (zeros, clear): (bool, &dyn Fn(f32, f32) -> bool),
) -> (usize, f32) {
    let dim = x.len();
    assert!(dim > 0 && y.len() == dim && units.len() == steps.len() * dim);
    assert!(least.len() == steps.len());
    match isa() {
        // SAFETY: the features were detected at run time.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { pull_and_search256(units, (x, steps), y, least, (zeros, clear)) },
        _ => {
            let mut best = (0, f32::INFINITY);
            for (k, (w, m)) in units.chunks_exact_mut(dim).zip(least).enumerate() {
                let s = steps[k];
                let score = if s != 0.0 {
                    let (score, now) =
                        pull_then_distance_tracked(w, (x, s), y, clear(s, *m), zeros);
                    *m = now;
                    score
                } else {
                    squared_distance(y, w)
                };
                if score < best.1 {
                    best = (k, score);
                }
            }
            best
        }
    }
}

/// AVX2 version of [`pull_and_search`].
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn pull_and_search256(
    units: &mut [f32],
    (x, steps): (&[f32], &[f32]),
    y: &[f32],
    least: &mut [f32],
    (zeros, clear): (bool, &dyn Fn(f32, f32) -> bool),
) -> (usize, f32) {
    let dim = x.len();
    if dim <= LANES {
        // SAFETY: the caller checked the features.
        return unsafe {
            macro_rules! short {
                ($($v:literal)*) => {
                    match (dim.div_ceil(8), dim % 8 == 0) {
                        $(($v, true) => pull_and_search_short256::<$v, true>(units, (x, steps), y, least),
                          ($v, false) => pull_and_search_short256::<$v, false>(units, (x, steps), y, least),)*
                        _ => unreachable!("dimension {dim} is not short"),
                    }
                };
            }
            short!(1 2 3 4 5 6 7 8)
        };
    }
    let mut best = (0, f32::INFINITY);
    for (k, (w, m)) in units.chunks_exact_mut(dim).zip(least).enumerate() {
        let s = steps[k];
        // SAFETY: the caller checked the features; every slice has length `dim`.
        let score = unsafe {
            if s != 0.0 {
                if clear(s, *m) {
                    generic::pull_unflushed(w, x, s);
                } else {
                    generic::pull_towards(w, x, s);
                }
                let (score, now) = if zeros {
                    x86::sqdist_least256::<true>(y, w)
                } else {
                    x86::sqdist_least256::<false>(y, w)
                };
                *m = now;
                score
            } else {
                x86::sqdist256(y, w)
            }
        };
        if score < best.1 {
            best = (k, score);
        }
    }
    best
}

/// [`pull_and_search256`] for dimensions up to 64 (`V` = ⌈dim / 8⌉ vectors): every unit
/// in registers, always flushed, so no least weight is tracked (each is set to 0, which
/// allows no pull without the flush).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn pull_and_search_short256<const V: usize, const FULL: bool>(
    units: &mut [f32],
    (x, steps): (&[f32], &[f32]),
    y: &[f32],
    least: &mut [f32],
) -> (usize, f32) {
    least.fill(0.0);
    let mut best = (0, f32::INFINITY);
    for (k, (w, &s)) in units.chunks_exact_mut(x.len()).zip(steps).enumerate() {
        // SAFETY: the caller checked the features; every slice has length `dim` ≤ 8V.
        let score = unsafe {
            if s != 0.0 {
                x86::pull_sqdist_short256::<V, FULL, true>(w, x, s, y)
            } else {
                x86::pull_sqdist_short256::<V, FULL, false>(w, x, s, y)
            }
        };
        if score < best.1 {
            best = (k, score);
        }
    }
    best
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
    } else if dim <= SMALL_DIM {
        nearest_row_tiny(x, rows, first_index)
    } else {
        // With fewer than 64 elements the lanes past the dimension hold zeros, and the
        // 64-lane halving tree then equals the tree over the next power of two.
        match dim.next_power_of_two() {
            16 => by_isa!(scan_small::<16>(x, rows, first_index)),
            32 => by_isa!(scan_small::<32>(x, rows, first_index)),
            _ => by_isa!(scan_small::<64>(x, rows, first_index)),
        }
    }
}

/// Units scored per block by the kernels that run across units.
const BLOCK_UNITS: usize = 512;

/// [`nearest_row`] for dimensions up to [`SMALL_DIM`]: blocks of squared distances, then
/// the first minimum of each block.
fn nearest_row_tiny(x: &[f32], rows: &[f32], first_index: usize) -> (usize, f32) {
    let dim = x.len();
    let mut scores = [0f32; BLOCK_UNITS];
    let mut best = (first_index, f32::INFINITY);
    for (b, block) in rows.chunks(BLOCK_UNITS * dim).enumerate() {
        let out = &mut scores[..block.len() / dim];
        distances(x, block, out);
        let (at, score) = first_minimum(out);
        if score < best.1 {
            best = (first_index + b * BLOCK_UNITS + at, score);
        }
    }
    best
}

/// The first index of the smallest of `scores` (all non-negative), and that score.
fn first_minimum(scores: &[f32]) -> (usize, f32) {
    by_isa!(first_minimum(scores))
}

/// Squared distances from `x` (dimension ≤ [`SMALL_DIM`]) to every row.
fn distances(x: &[f32], rows: &[f32], out: &mut [f32]) {
    match x.len() {
        1 => by_isa!(distances::<1, 1>(x, rows, out)),
        2 => by_isa!(distances::<2, 2>(x, rows, out)),
        3 => by_isa!(distances::<3, 4>(x, rows, out)),
        4 => by_isa!(distances::<4, 4>(x, rows, out)),
        5 => by_isa!(distances::<5, 8>(x, rows, out)),
        6 => by_isa!(distances::<6, 8>(x, rows, out)),
        7 => by_isa!(distances::<7, 8>(x, rows, out)),
        8 => by_isa!(distances::<8, 8>(x, rows, out)),
        d => unreachable!("dimension {d} is not small"),
    }
}

/// w ← w + s·(x − w), flushed.
pub(crate) fn pull_towards(w: &mut [f32], x: &[f32], s: f32) {
    debug_assert_eq!(w.len(), x.len());
    by_isa!(pull_towards(w, x, s))
}

/// Pulls consecutive units `w` (rows of dimension `x.len()` ≤ [`SMALL_DIM`]) towards `x`,
/// unit k by `steps[k]` (0: left as it is).
pub(crate) fn pull_units(w: &mut [f32], steps: &[f32], x: &[f32]) {
    debug_assert_eq!(w.len(), steps.len() * x.len());
    match x.len() {
        1 => by_isa!(pull_units::<1>(w, steps, x)),
        2 => by_isa!(pull_units::<2>(w, steps, x)),
        3 => by_isa!(pull_units::<3>(w, steps, x)),
        4 => by_isa!(pull_units::<4>(w, steps, x)),
        5 => by_isa!(pull_units::<5>(w, steps, x)),
        6 => by_isa!(pull_units::<6>(w, steps, x)),
        7 => by_isa!(pull_units::<7>(w, steps, x)),
        8 => by_isa!(pull_units::<8>(w, steps, x)),
        d => unreachable!("dimension {d} is not small"),
    }
}

/// acc ← acc + h·x in f64 (no fused multiply-add: the same bits everywhere).
pub(crate) fn add_scaled(acc: &mut [f64], x: &[f32], h: f64) {
    debug_assert_eq!(acc.len(), x.len());
    by_isa!(add_scaled(acc, x, h))
}

/// w ← w + s·(x − w) on the components where x is not NaN, flushed.
pub(crate) fn pull_towards_observed(w: &mut [f32], x: &[f32], s: f32) {
    for (wi, xi) in w.iter_mut().zip(x) {
        if !xi.is_nan() {
            *wi = pulled(*wi, *xi, s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` values of sin(i·f): smooth, signed test data with no two runs alike.
    pub(super) fn wave(n: usize, f: f32) -> Vec<f32> {
        (0..n).map(|i| (i as f32 * f).sin()).collect()
    }

    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let a = wave(1000, 0.37);
        let b: Vec<f32> = (0..1000).map(|i| (i as f32 * 0.11).cos()).collect();
        for n in (0usize..=136).chain([300, 784, 1000]) {
            let (a, b) = (&a[..n], &b[..n]);
            let want_dot = reduce_scalar(a, b, fma_product);
            let want_sq = reduce_scalar(a, b, fma_square_diff);
            let mut want_w = a.to_vec();
            let want_fused = pull_then_distance_scalar(&mut want_w, b, 0.3, &b[..n]);
            for isa in available_isas() {
                with_isa(isa, || {
                    assert_eq!(dot(a, b).to_bits(), want_dot.to_bits(), "{isa:?} {n}");
                    assert_eq!(squared_distance(a, b).to_bits(), want_sq.to_bits());
                    let mut w = a.to_vec();
                    let got = pull_then_distance(&mut w, b, 0.3, b);
                    assert_eq!(got.to_bits(), want_fused.to_bits(), "{isa:?} {n}");
                    assert_eq!(w, want_w);
                    let mut w = a.to_vec();
                    pull_towards(&mut w, b, 0.3);
                    assert_eq!(w, want_w);
                });
            }
        }
    }

    /// The fused pass over units (every path: short dimensions in registers, the longer
    /// ones tracked) against one pull and one distance per unit, bit for bit.
    #[test]
    fn pull_and_search_equals_a_pull_then_a_distance_per_unit() {
        let mut state = 11u64;
        for dim in (1usize..=72).chain([784]) {
            let units = 23;
            let w0: Vec<f32> = (0..units * dim)
                .map(|i| match xorshift(&mut state) % 9 {
                    0 => 0.0,
                    1 => -0.0,
                    2 => WEIGHT_FLOOR * 1.5,
                    _ => (i as f32 * 0.37).sin(),
                })
                .collect();
            let x: Vec<f32> = wave(dim, 0.9).iter().map(|v| v * 1e-19).collect();
            let y = wave(dim, 1.3);
            let steps: Vec<f32> = (0..units).map(|k| [0.0, 0.5, 1e-3, 0.99][k % 4]).collect();
            let mut want = w0.clone();
            let mut want_best = (0, f32::INFINITY);
            for (k, w) in want.chunks_exact_mut(dim).enumerate() {
                let score = if steps[k] != 0.0 {
                    pull_then_distance_scalar(w, &x, steps[k], &y)
                } else {
                    reduce_scalar(&y, w, fma_square_diff)
                };
                if score < want_best.1 {
                    want_best = (k, score);
                }
            }
            let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
            for isa in available_isas() {
                let mut w = w0.clone();
                let mut least = vec![0f32; units];
                let never = |_: f32, _: f32| false;
                let got = with_isa(isa, || {
                    pull_and_search(&mut w, (&x, &steps), &y, &mut least, (false, &never))
                });
                assert_eq!(bits(&w), bits(&want), "dim {dim} {isa:?}");
                assert_eq!(
                    (got.0, got.1.to_bits()),
                    (want_best.0, want_best.1.to_bits())
                );
            }
        }
    }

    #[test]
    fn the_fused_pass_equals_the_two_passes() {
        for n in [3usize, 64, 65, 784] {
            let (w0, x, y) = (wave(n, 0.2), wave(n, 0.7), wave(n, 1.3));
            let mut a = w0.clone();
            let fused = pull_then_distance(&mut a, &x, 0.125, &y);
            let mut b = w0.clone();
            pull_towards(&mut b, &x, 0.125);
            assert_eq!(a, b);
            assert_eq!(fused.to_bits(), squared_distance(&y, &b).to_bits());
        }
    }

    #[test]
    fn nearest_row_agrees_with_squared_distance_on_every_instruction_set() {
        for dim in [1usize, 2, 3, 5, 7, 8, 9, 17, 63, 64, 65, 784] {
            let x: Vec<f32> = (0..dim).map(|i| (i as f32 * 0.3).sin()).collect();
            let rows: Vec<f32> = (0..1100 * dim).map(|i| (i as f32 * 0.017).cos()).collect();
            let want: Vec<f32> = rows.chunks(dim).map(|w| squared_distance(&x, w)).collect();
            let min = want.iter().cloned().fold(f32::INFINITY, f32::min);
            for isa in available_isas() {
                let (k, s) = with_isa(isa, || nearest_row(&x, &rows, 5));
                assert_eq!(s.to_bits(), min.to_bits(), "dim {dim} {isa:?}");
                assert_eq!(k - 5, want.iter().position(|&v| v == min).unwrap());
            }
        }
    }

    #[test]
    fn ties_go_to_the_first_row_in_the_small_kernels() {
        for dim in 1..=SMALL_DIM {
            let mut rows = vec![1f32; 2000 * dim];
            for r in [700usize, 1300, 1999] {
                rows[r * dim..(r + 1) * dim].fill(0.5);
            }
            let x = vec![0.5f32; dim];
            for isa in available_isas() {
                assert_eq!(with_isa(isa, || nearest_row(&x, &rows, 0)), (700, 0.0));
            }
        }
    }

    #[test]
    fn pull_units_equals_one_pull_per_unit() {
        for dim in 1..=SMALL_DIM {
            let w0 = wave(37 * dim, 0.41);
            let x = wave(dim, 1.7);
            let steps: Vec<f32> = (0..37).map(|k| [0.0, 0.25, 1e-3][k % 3]).collect();
            let mut want = w0.clone();
            for (k, &s) in steps.iter().enumerate() {
                if s != 0.0 {
                    pull_towards(&mut want[k * dim..(k + 1) * dim], &x, s);
                }
            }
            for isa in available_isas() {
                let mut w = w0.clone();
                with_isa(isa, || pull_units(&mut w, &steps, &x));
                assert_eq!(w, want, "dim {dim} {isa:?}");
            }
        }
    }

    #[test]
    fn a_decaying_weight_reaches_zero_without_a_subnormal() {
        // Pulled towards 0 again and again, a weight halves until it is flushed.
        let mut w = vec![1.0f32; 70];
        let x = vec![0.0f32; 70];
        for isa in available_isas() {
            with_isa(isa, || {
                for _ in 0..200 {
                    let d = pull_then_distance(&mut w, &x, 0.5, &x);
                    assert!(d == 0.0 || d.is_normal());
                    assert!(w.iter().all(|v| *v == 0.0 || v.is_normal()));
                }
            });
            assert!(w.iter().all(|v| *v == 0.0));
            w.fill(1.0);
        }
        let mut v = [1.0f32; 3];
        for _ in 0..200 {
            pull_units(&mut v, &[0.5], &[0.0, 0.0, 0.0]);
            assert!(v.iter().all(|w| *w == 0.0 || w.is_normal()));
        }
        assert_eq!(v, [0.0; 3]);
    }

    #[test]
    fn kernels_match_plain_loops() {
        for n in [0usize, 1, 7, 16, 17, 40, 784] {
            let a = wave(n, 0.37);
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

    /// A small deterministic generator for the tests below.
    fn xorshift(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    /// The claim behind [`CLEAR_FLOOR`]: from |w| ≥ 2⁻³⁹ a pull lands on 0 or at least
    /// [`WEIGHT_FLOOR`], whatever x and s, so the flush changes nothing.
    #[test]
    fn a_pull_from_the_clear_floor_needs_no_flush() {
        assert_eq!(CLEAR_FLOOR, 2f32.powi(-39));
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..2_000_000 {
            let r = xorshift(&mut state);
            // |w| from 2⁻³⁹ up, its mantissa random, either sign; near the floor often.
            let exponent = -39 + (r % 48) as i32 * i32::from(!r.is_multiple_of(5));
            let mantissa = 1.0 + (r >> 40) as f32 / (1u64 << 24) as f32;
            let sign = if r & 1 == 0 { 1.0 } else { -1.0 };
            let w = sign * mantissa * 2f32.powi(exponent);
            let r2 = xorshift(&mut state);
            let x = match r2 % 6 {
                0 => 0.0,
                1 => -w,
                2 => w * (1.0 + ((r2 >> 8) % 64) as f32 * f32::EPSILON),
                3 => w * ((r2 >> 8) % 1000) as f32 / 1000.0,
                4 => f32::from_bits((r2 >> 16) as u32 & 0x7fff_ffff) * sign,
                _ => ((r2 >> 8) % 2001) as f32 / 1000.0 - 1.0,
            };
            let r3 = xorshift(&mut state);
            let s = match r3 % 5 {
                0 => STEP_FLOOR as f32,
                1 => 1.0 - ((r3 >> 8) % 64) as f32 * f32::EPSILON,
                2 => 1.0,
                3 => ((r3 >> 8) % 100_000) as f32 / 100_000.0,
                _ => ((r3 >> 8) % 100_000) as f32 / 1e3 - 50.0,
            };
            if !x.is_finite() || s == 0.0 {
                continue;
            }
            let v = w + s * (x - w);
            assert_eq!(
                pulled(w, x, s).to_bits(),
                v.to_bits(),
                "w {w:e} x {x:e} s {s:e}"
            );
        }
    }

    #[test]
    fn the_tracked_pass_gives_the_same_bits_and_the_least_weight() {
        let mut state = 7u64;
        for n in (0usize..=136).chain([300, 784]) {
            for case in 0..4 {
                // Weights around the clear floor in case 0, exact zeros in case 3.
                let w0: Vec<f32> = (0..n)
                    .map(|i| {
                        let r = xorshift(&mut state);
                        let u = (r >> 40) as f32 / (1u64 << 24) as f32;
                        match (case, i % 7) {
                            (0, 3) => CLEAR_FLOOR * (0.5 + 2.0 * u),
                            (3, 2 | 5) => 0.0,
                            _ => 0.01 + u,
                        }
                    })
                    .collect();
                let x = if case == 1 {
                    vec![0.0; n]
                } else {
                    wave(n, 0.3 + case as f32)
                };
                let x: Vec<f32> = x.iter().map(|v| v.abs()).collect();
                let y = wave(n, 1.1);
                let s = [0.5f32, 0.99, 1e-3, 0.25][case];
                let clear = w0.iter().all(|v| *v >= CLEAR_FLOOR);
                let mut want = w0.clone();
                let want_d = pull_then_distance(&mut want, &x, s, &y);
                let least = want.iter().fold(f32::INFINITY, |m, v| m.min(*v));
                let least_non_zero = want
                    .iter()
                    .filter(|v| **v != 0.0)
                    .fold(f32::INFINITY, |m, v| m.min(*v));
                for isa in available_isas() {
                    for zeros in [false, true] {
                        let mut w = w0.clone();
                        let (d, got) = with_isa(isa, || {
                            pull_then_distance_tracked(&mut w, (&x, s), &y, clear, zeros)
                        });
                        assert_eq!(w, want, "{isa:?} {n} {case}");
                        assert_eq!(d.to_bits(), want_d.to_bits(), "{isa:?} {n} {case}");
                        let tracked = if zeros { least_non_zero } else { least };
                        if isa == Isa::Avx2 {
                            assert_eq!(got, tracked, "{n} {case} {zeros}");
                        } else {
                            assert_eq!(got, 0.0);
                        }
                    }
                }
            }
        }
    }

    /// The claim behind the non-negative rule of `train::clearance`: for w, x ≥ 0 and
    /// 0 < s ≤ 1/2, a pull keeps at least (1 − s)(1 − 2⁻²¹) of w, and from 0 gives s·x.
    #[test]
    fn a_non_negative_pull_keeps_half_its_weight() {
        let mut state = 0x1234_5678_9abc_def1u64;
        for _ in 0..2_000_000 {
            let r = xorshift(&mut state);
            let w = f32::from_bits(0x1f00_0000 + (r % 0x0500_0000) as u32);
            let r2 = xorshift(&mut state);
            let x = match r2 % 4 {
                0 => 0.0,
                1 => w * ((r2 >> 8) % 1000) as f32 / 1000.0,
                2 => f32::from_bits(0x1f00_0000 + ((r2 >> 8) % 0x0500_0000) as u32),
                _ => ((r2 >> 8) % 1000) as f32 / 1000.0,
            };
            let r3 = xorshift(&mut state);
            let s = match r3 % 3 {
                0 => 0.5,
                1 => ((r3 >> 8) % 100_000 + 1) as f32 / 200_000.0,
                _ => f32::from_bits(0x2000_0000 + ((r3 >> 8) % 0x1e00_0000) as u32),
            };
            let v = w + s * (x - w);
            let kept = w as f64 * (1.0 - s as f64) * (1.0 - 2f64.powi(-21));
            assert!(v as f64 >= kept, "w {w:e} x {x:e} s {s:e}: {v:e}");
            assert_eq!((0.0 + s * (x - 0.0)).to_bits(), (s * x).to_bits());
        }
    }

    #[test]
    fn the_floors_are_the_powers_of_two_they_claim() {
        assert_eq!(WEIGHT_FLOOR, 2f32.powi(-63));
        assert_eq!(WEIGHT_FLOOR * WEIGHT_FLOOR, f32::MIN_POSITIVE);
        assert_eq!(STEP_FLOOR, 2f64.powi(-62));
        assert_eq!(flush(WEIGHT_FLOOR * 0.75), 0.0);
        assert!(flush(f32::NAN).is_nan());
        assert_eq!(flush(-WEIGHT_FLOOR), -WEIGHT_FLOOR);
    }
}

//! Kernels over a codebook of small dimension stored units-as-lanes: component `j` of all
//! units in one run, so that a loop across units reads every component contiguously.
//!
//! Each unit is pulled and scored with exactly the operations of [`super::pull_units`] and
//! [`super::nearest_row`] (the same sums in the same order, no fused multiply-add), only
//! laid out differently, so the results have the same bits on every instruction set.

use super::{isa, pulled, Isa, BLOCK_UNITS, SMALL_DIM};

/// Kernels written once, compiled once per instruction set below.
mod generic {
    use super::pulled;

    /// `w[u]` ← `w[u]` + `steps[u]`·(x − `w[u]`), flushed; a step of 0 leaves it as it is.
    #[inline(always)]
    pub(super) fn pull_lane(w: &mut [f32], steps: &[f32], x: f32) {
        for (wu, &s) in w.iter_mut().zip(steps) {
            *wu = pulled(*wu, x, s);
        }
    }

    /// Squared distances from `x` to units `start..start + out.len()` of `lanes` (component
    /// `j` of unit `u` at `j·units + u`), each summed as the halving tree over `P` lanes of
    /// [`super::super::nearest_row`] sums it.
    #[inline(always)]
    pub(super) fn distances<const D: usize, const P: usize>(
        x: &[f32],
        lanes: &[f32],
        units: usize,
        start: usize,
        out: &mut [f32],
    ) {
        let n = out.len();
        let x: &[f32; D] = x.try_into().expect("dimension D");
        let c: [&[f32]; D] = std::array::from_fn(|j| &lanes[j * units + start..][..n]);
        for (u, o) in out.iter_mut().enumerate() {
            let mut l = [0f32; P];
            for j in 0..D {
                let d = x[j] - c[j][u];
                l[j] = d * d;
            }
            let mut width = P / 2;
            while width > 0 {
                for i in 0..width {
                    l[i] += l[i + width];
                }
                width /= 2;
            }
            *o = l[0];
        }
    }
}

/// Declares the kernels of [`generic`] once more with the given target features.
macro_rules! lanes_for {
    ($module:ident, $features:literal) => {
        #[cfg(target_arch = "x86_64")]
        mod $module {
            use super::generic;

            #[target_feature(enable = $features)]
            pub(super) unsafe fn pull_lane(w: &mut [f32], steps: &[f32], x: f32) {
                generic::pull_lane(w, steps, x)
            }

            #[target_feature(enable = $features)]
            pub(super) unsafe fn distances<const D: usize, const P: usize>(
                x: &[f32],
                lanes: &[f32],
                units: usize,
                start: usize,
                out: &mut [f32],
            ) {
                generic::distances::<D, P>(x, lanes, units, start, out)
            }
        }
    };
}

lanes_for!(avx512, "avx512f,avx512bw,avx512vl,avx2,fma");
lanes_for!(avx2, "avx2,fma");

/// A codebook of dimension ≤ [`SMALL_DIM`], units as lanes.
#[derive(Debug, Clone)]
pub(crate) struct UnitLanes {
    dim: usize,
    units: usize,
    /// Component `j` of unit `u` at `j·units + u`.
    lanes: Vec<f32>,
}

impl UnitLanes {
    /// The units of `codebook` (rows of `dim` ≤ [`SMALL_DIM`]), as lanes.
    pub(crate) fn new(codebook: &[f32], dim: usize) -> Self {
        assert!(
            (1..=SMALL_DIM).contains(&dim),
            "dimension {dim} is not small"
        );
        let units = codebook.len() / dim;
        let mut lanes = vec![0f32; units * dim];
        for (u, w) in codebook.chunks_exact(dim).enumerate() {
            for (j, v) in w.iter().enumerate() {
                lanes[j * units + u] = *v;
            }
        }
        UnitLanes { dim, units, lanes }
    }

    /// Writes the units back into `codebook` (rows of the dimension).
    pub(crate) fn write_to(&self, codebook: &mut [f32]) {
        for (u, w) in codebook.chunks_exact_mut(self.dim).enumerate() {
            for (j, v) in w.iter_mut().enumerate() {
                *v = self.lanes[j * self.units + u];
            }
        }
    }

    /// Pulls units `a..b` towards `x`, unit `a + i` by `steps[i]`.
    pub(crate) fn pull(&mut self, (a, b): (usize, usize), steps: &[f32], x: &[f32]) {
        debug_assert_eq!(steps.len(), b - a);
        for (j, &xj) in x.iter().enumerate() {
            let w = &mut self.lanes[j * self.units + a..j * self.units + b];
            match isa() {
                // SAFETY: the features were detected at run time.
                #[cfg(target_arch = "x86_64")]
                Isa::Avx512 => unsafe { avx512::pull_lane(w, steps, xj) },
                // SAFETY: the features were detected at run time.
                #[cfg(target_arch = "x86_64")]
                Isa::Avx2 => unsafe { avx2::pull_lane(w, steps, xj) },
                _ => generic::pull_lane(w, steps, xj),
            }
        }
    }

    /// The first unit nearest to `x` in squared euclidean distance, and that distance.
    pub(crate) fn nearest(&self, x: &[f32]) -> (usize, f32) {
        assert_eq!(x.len(), self.dim);
        let mut scores = [0f32; BLOCK_UNITS];
        let mut best = (0, f32::INFINITY);
        for start in (0..self.units).step_by(BLOCK_UNITS) {
            let out = &mut scores[..BLOCK_UNITS.min(self.units - start)];
            self.distances(x, start, out);
            let (at, score) = super::first_minimum(out);
            if score < best.1 {
                best = (start + at, score);
            }
        }
        best
    }

    fn distances(&self, x: &[f32], start: usize, out: &mut [f32]) {
        macro_rules! on_isa {
            ($d:literal, $p:literal) => {
                match isa() {
                    // SAFETY: the features were detected at run time.
                    #[cfg(target_arch = "x86_64")]
                    Isa::Avx512 => unsafe {
                        avx512::distances::<$d, $p>(x, &self.lanes, self.units, start, out)
                    },
                    // SAFETY: the features were detected at run time.
                    #[cfg(target_arch = "x86_64")]
                    Isa::Avx2 => unsafe {
                        avx2::distances::<$d, $p>(x, &self.lanes, self.units, start, out)
                    },
                    _ => generic::distances::<$d, $p>(x, &self.lanes, self.units, start, out),
                }
            };
        }
        match self.dim {
            1 => on_isa!(1, 1),
            2 => on_isa!(2, 2),
            3 => on_isa!(3, 4),
            4 => on_isa!(4, 4),
            5 => on_isa!(5, 8),
            6 => on_isa!(6, 8),
            7 => on_isa!(7, 8),
            8 => on_isa!(8, 8),
            d => unreachable!("dimension {d} is not small"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::wave;
    use super::super::{available_isas, nearest_row, pull_units, with_isa};
    use super::*;

    /// Pulls and searches on lanes against the row-major kernels, bit for bit, on every
    /// instruction set, with ties, zeros and weights near the floor.
    #[test]
    fn lanes_give_the_bits_of_the_row_kernels() {
        for dim in 1..=SMALL_DIM {
            for units in [1usize, 7, 513, 1100] {
                let mut w0 = wave(units * dim, 0.37);
                w0[0] = -0.0;
                if units > 600 {
                    // A tie between two units past the first block.
                    let (a, b) = (530 * dim, 1040 * dim);
                    let copy: Vec<f32> = w0[a..a + dim].to_vec();
                    w0[b..b + dim].copy_from_slice(&copy);
                }
                let x = wave(dim, 1.7);
                let steps: Vec<f32> = (0..units)
                    .map(|k| [0.0, 0.25, 1e-3, 1e-18][k % 4])
                    .collect();
                let (a, b) = (units / 3, units);
                let mut want = w0.clone();
                pull_units(&mut want[a * dim..b * dim], &steps[a..b], &x);
                let y = want[(units - 1).min(530) * dim..][..dim].to_vec();
                let want_near = nearest_row(&y, &want, 0);
                for isa in available_isas() {
                    with_isa(isa, || {
                        let mut lanes = UnitLanes::new(&w0, dim);
                        lanes.pull((a, b), &steps[a..b], &x);
                        let mut got = vec![1f32; units * dim];
                        lanes.write_to(&mut got);
                        let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
                        assert_eq!(bits(&got), bits(&want), "dim {dim} units {units} {isa:?}");
                        let (k, s) = lanes.nearest(&y);
                        assert_eq!((k, s.to_bits()), (want_near.0, want_near.1.to_bits()));
                        let (k, s) = lanes.nearest(&x);
                        let (wk, ws) = nearest_row(&x, &want, 0);
                        assert_eq!((k, s.to_bits()), (wk, ws.to_bits()), "dim {dim} {isa:?}");
                    });
                }
            }
        }
    }
}

//! One epoch of Kohonen's batch map.
//!
//! The best-matching units of all samples give, per unit j, the sum Sⱼ of the samples it
//! won and their count nⱼ. Every unit then becomes wₖ = Σⱼ h(k, j)·Sⱼ / Σⱼ h(k, j)·nⱼ.
//! Only units that won a sample contribute, and two ways compute the sums:
//!
//! * **gather** — for each unit, visit the winning units inside the neighbourhood's
//!   support on the grid; best when the support is small;
//! * **dense** — one matrix product of the weights H (units × winners) with [S | n]; best
//!   when the support covers a good part of the map;
//! * **separable** — on rectangular grids the gaussian factorises, h = g(Δrow)·g(Δcol), so
//!   H = G_rows ⊗ G_cols and H·[S | n] is two small products, one along each grid axis:
//!   rows·cols·(rows + cols) multiply-adds per column instead of (rows·cols)².
//!
//! The choice follows an estimate of the work of each, and both give the same map up to
//! rounding. With missing values the counts are kept per component, so that a missing
//! component neither adds to the sum nor to the count. A unit whose denominator is not
//! positive (no data within reach, or a mexican hat's negative lobe) keeps its weights.
//!
//! The neighbourhood sums are computed in f64 from the f32 copy of the sums: a product of
//! a neighbourhood weight (0 or at least 2⁻³⁰⁰, see
//! [`crate::neighbourhood::MAX_EXPONENT`]), another such factor and an f32 value is a
//! normal f64 number, so no product is subnormal whatever the data. The buffers are those
//! the f32 version had: the f32 copy of the sums, and one f64 product beside it.

use rayon::prelude::*;

use super::sums::{batch_sums, batch_sums_from, BatchSums};
use crate::data::Samples;
use crate::grid::{Grid, Topology};
use crate::kernels;
use crate::matches::BestMatches;
use crate::matmul;
use crate::neighbourhood::{gaussian, Kernel, Neighbourhood, WeightTable};
use crate::som::Som;

/// Rows of H per dense product (one rayon task each).
const DENSE_ROW_BLOCK: usize = 64;
/// A GEMM does this many times more flops per second than the gather loop.
const GEMM_ADVANTAGE: f64 = 8.0;

/// Sums and counts of the samples each unit won, compacted to the winning units, in f32
/// for the products.
pub(crate) struct UnitSums {
    /// Units that won at least one sample, increasing.
    pub won: Vec<usize>,
    /// Per won unit: Σx (dim values), row-major.
    pub sums: Vec<f32>,
    /// Per won unit: the count (1 column) or per-component counts (dim columns).
    pub counts: Vec<f32>,
    /// Columns of `counts`: 1, or dim with missing values.
    pub count_cols: usize,
}

impl BatchSums {
    /// The winning units' rows, converted to f32.
    pub(crate) fn compact(&self) -> UnitSums {
        let (dim, cc) = (self.dim(), self.count_cols());
        let (sums, counts) = (self.sums(), self.counts());
        let won: Vec<usize> = (0..self.units())
            .filter(|&k| counts[k * cc..(k + 1) * cc].iter().any(|&c| c > 0.0))
            .collect();
        let mut s = Vec::with_capacity(won.len() * dim);
        let mut c = Vec::with_capacity(won.len() * cc);
        for &k in &won {
            s.extend(sums[k * dim..(k + 1) * dim].iter().map(|v| normal_f32(*v)));
            c.extend(counts[k * cc..(k + 1) * cc].iter().map(|v| normal_f32(*v)));
        }
        UnitSums {
            won,
            sums: s,
            counts: c,
            count_cols: cc,
        }
    }
}

/// `v` as f32, or 0 where that would be subnormal.
fn normal_f32(v: f64) -> f32 {
    let v = v as f32;
    if v.abs() < f32::MIN_POSITIVE {
        0.0
    } else {
        v
    }
}

/// Runs one batch epoch at radius `sigma`, from the best matches of `data` on `som` when
/// they are already known (checked by the caller), else searching for them.
pub(super) fn epoch(
    som: &mut Som,
    data: &Samples,
    neighbourhood: &Neighbourhood,
    sigma: f64,
    known: Option<&BestMatches>,
) {
    let sums = match known {
        Some(matches) => batch_sums_from(som, data, &matches.pairs),
        None => batch_sums(som, data),
    };
    apply(som, &sums.compact(), neighbourhood, sigma);
}

/// Replaces the codebook by the neighbourhood-weighted means of `sums` at radius `sigma`.
pub(super) fn apply(som: &mut Som, sums: &UnitSums, neighbourhood: &Neighbourhood, sigma: f64) {
    // Units out of reach keep their weights: flush those a caller may have given.
    kernels::flush_all(som.codebook_mut());
    let way = choose(som.grid(), neighbourhood, sigma, sums.won.len());
    smooth(som, sums, neighbourhood, sigma, way);
}

/// How the neighbourhood sums are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Smoothing {
    Gather,
    Dense,
    Separable,
}

fn choose(grid: &Grid, neighbourhood: &Neighbourhood, sigma: f64, won: usize) -> Smoothing {
    let radius = neighbourhood.support_radius(sigma).min(grid.diameter());
    if dense_is_cheaper(grid, radius, won) {
        if separable(grid, neighbourhood, sigma) {
            Smoothing::Separable
        } else {
            Smoothing::Dense
        }
    } else {
        Smoothing::Gather
    }
}

/// Whether h(k, j) = g(Δrow)·g(Δcol) exactly: a gaussian without an active cut-off on a
/// rectangular grid (toroidal wrapping acts on each axis alone, so it factorises too).
fn separable(grid: &Grid, neighbourhood: &Neighbourhood, sigma: f64) -> bool {
    grid.topology() == Topology::Rectangular
        && neighbourhood.kernel() == Kernel::Gaussian
        && neighbourhood
            .cutoff()
            .is_none_or(|c| c * sigma >= grid.diameter())
}

pub(crate) fn smooth(
    som: &mut Som,
    sums: &UnitSums,
    neighbourhood: &Neighbourhood,
    sigma: f64,
    way: Smoothing,
) {
    let grid = *som.grid();
    let diameter = grid.diameter();
    let radius = neighbourhood.support_radius(sigma).min(diameter);
    let table = || WeightTable::new(*neighbourhood, sigma, diameter * diameter);
    match way {
        Smoothing::Gather => smooth_gather(som, sums, &table(), radius),
        Smoothing::Dense => smooth_dense(som, sums, &table()),
        Smoothing::Separable => smooth_separable(som, sums, sigma),
    }
}

fn dense_is_cheaper(grid: &Grid, radius: f64, won: usize) -> bool {
    let cell_area = match grid.topology() {
        Topology::Rectangular => 1.0,
        Topology::Hexagonal => 0.75f64.sqrt(),
    };
    let units = grid.len() as f64;
    let support = (std::f64::consts::PI * radius * radius / cell_area).min(units);
    // gather: units × (support ∩ winners); dense: units × winners / GEMM_ADVANTAGE
    let winner_share = won as f64 / units;
    units * support * winner_share > units * won as f64 / GEMM_ADVANTAGE
}

/// New weights of unit `k` from numerator and denominator(s); keeps `w` where the
/// denominator is not positive.
fn set_mean(w: &mut [f32], num: &[f64], den: &[f64]) {
    if den.len() == 1 {
        if den[0] > 0.0 {
            let inv = 1.0 / den[0];
            for (wi, ni) in w.iter_mut().zip(num) {
                *wi = kernels::flush((ni * inv) as f32);
            }
        }
    } else {
        for ((wi, ni), di) in w.iter_mut().zip(num).zip(den) {
            if *di > 0.0 {
                *wi = kernels::flush((ni / di) as f32);
            }
        }
    }
}

fn smooth_gather(som: &mut Som, sums: &UnitSums, table: &WeightTable, radius: f64) {
    let dim = som.dim();
    let grid = *som.grid();
    let cc = sums.count_cols;
    let mut slot = vec![usize::MAX; grid.len()];
    for (r, &j) in sums.won.iter().enumerate() {
        slot[j] = r;
    }
    som.codebook_mut()
        .par_chunks_mut(dim)
        .enumerate()
        .with_min_len(16)
        .for_each(|(k, w)| {
            let mut num = vec![0f64; dim];
            let mut den = vec![0f64; cc];
            grid.for_each_within(k, radius, |j, d2| {
                let r = slot[j];
                if r == usize::MAX {
                    return;
                }
                let h = table.weight_sq(d2);
                if h == 0.0 {
                    return;
                }
                kernels::add_scaled(&mut num, &sums.sums[r * dim..(r + 1) * dim], h);
                kernels::add_scaled(&mut den, &sums.counts[r * cc..(r + 1) * cc], h);
            });
            set_mean(w, &num, &den);
        });
}

fn smooth_dense(som: &mut Som, sums: &UnitSums, table: &WeightTable) {
    let dim = som.dim();
    let grid = *som.grid();
    let cc = sums.count_cols;
    let won = sums.won.len();
    // B = [S | n]: winners × (dim + count columns).
    let cols = dim + cc;
    let mut b = vec![0f64; won * cols];
    for r in 0..won {
        let row = &mut b[r * cols..(r + 1) * cols];
        let values = sums.sums[r * dim..(r + 1) * dim].iter();
        let counts = sums.counts[r * cc..(r + 1) * cc].iter();
        for (v, x) in row.iter_mut().zip(values.chain(counts)) {
            *v = *x as f64;
        }
    }
    som.codebook_mut()
        .par_chunks_mut(dim * DENSE_ROW_BLOCK)
        .enumerate()
        .for_each(|(block, out)| {
            let first = block * DENSE_ROW_BLOCK;
            let rows = out.len() / dim;
            let mut h = vec![0f64; rows * won];
            for i in 0..rows {
                for (r, &j) in sums.won.iter().enumerate() {
                    h[i * won + r] = table.weight_sq(grid.squared_distance(first + i, j));
                }
            }
            let mut c = vec![0f64; rows * cols];
            matmul::a_b(rows, cols, won, &h, won, &b, cols, &mut c, cols);
            for i in 0..rows {
                let row = &c[i * cols..(i + 1) * cols];
                set_mean(&mut out[i * dim..(i + 1) * dim], &row[..dim], &row[dim..]);
            }
        });
}

/// The separable gaussian: H·B = (G_rows ⊗ G_cols)·B. B = [S | n] for every unit is laid
/// out by grid column, so that the product along rows is one product per column strip,
/// done in place; the product along columns then reads one grid row at a time (a strided
/// view) and writes that row's means straight into the codebook. Each operand is packed
/// once, and the memory is the f32 sums plus one f64 copy.
fn smooth_separable(som: &mut Som, sums: &UnitSums, sigma: f64) {
    let dim = som.dim();
    let grid = *som.grid();
    let (rows, cols) = (grid.rows(), grid.cols());
    let cc = sums.count_cols;
    let width = dim + cc;
    let axis = |n: usize| -> Vec<f64> {
        let mut g = vec![0f64; n * n];
        for a in 0..n {
            for b in 0..n {
                let mut d = a.abs_diff(b) as f64;
                if grid.is_toroidal() {
                    d = d.min(n as f64 - d);
                }
                g[a * n + b] = gaussian(d * d / (2.0 * sigma * sigma));
            }
        }
        g
    };
    let (g_rows, g_cols) = (axis(rows), axis(cols));
    // B by grid column: unit (r, c) at (c·rows + r)·width; zero for units that won nothing.
    let strip = rows * width;
    let mut b = vec![0f64; grid.len() * width];
    for (at, &j) in sums.won.iter().enumerate() {
        let (r, c) = grid.coords(j);
        let row = &mut b[(c * rows + r) * width..(c * rows + r + 1) * width];
        let values = sums.sums[at * dim..(at + 1) * dim].iter();
        let counts = sums.counts[at * cc..(at + 1) * cc].iter();
        for (v, x) in row.iter_mut().zip(values.chain(counts)) {
            *v = *x as f64;
        }
    }
    // Along rows, in place: B[·, c] ← G_rows · B[·, c].
    b.par_chunks_mut(strip)
        .for_each_init(Vec::new, |product, column| {
            // The product writes every element: no need to clear old values.
            product.resize(strip, 0.0);
            matmul::a_b(
                rows, width, rows, &g_rows, rows, column, width, product, width,
            );
            column.copy_from_slice(product);
        });
    // Along columns: row r of the result is G_cols · B[r, ·], whose row c is at
    // (c·rows + r)·width.
    let b = &b;
    som.codebook_mut()
        .par_chunks_mut(cols * dim)
        .enumerate()
        .for_each_init(Vec::new, |product, (r, codebook_row)| {
            product.resize(cols * width, 0.0);
            let b_r = &b[r * width..];
            matmul::a_b(
                cols,
                width,
                cols,
                &g_cols,
                cols,
                b_r,
                rows * width,
                product,
                width,
            );
            for (w, unit) in codebook_row
                .chunks_exact_mut(dim)
                .zip(product.chunks_exact(width))
            {
                set_mean(w, &unit[..dim], &unit[dim..]);
            }
        });
}

#[cfg(test)]
pub(crate) fn smooth_with(
    som: &mut Som,
    data: &Samples,
    neighbourhood: &Neighbourhood,
    sigma: f64,
    way: Smoothing,
) {
    let sums = batch_sums(som, data).compact();
    smooth(som, &sums, neighbourhood, sigma, way);
}

//! One epoch of online training.
//!
//! For every sample: find the best-matching unit, then pull every unit inside the
//! neighbourhood's support towards the sample. Small supports are visited directly on the
//! grid; large ones update the codebook in parallel, one unit per task, so the result does
//! not depend on the number of threads.

use rand::seq::SliceRandom;
use rayon::prelude::*;

use super::{Order, TimeUnit, Trainer, MIN_SIGMA};
use crate::bmu::{best_unit, better};
use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::grid::{Grid, Topology};
use crate::kernels;
use crate::neighbourhood::Kernel;
use crate::neighbourhood::WeightTable;
use crate::som::Som;

/// Units × dimension per update above which the update runs in parallel (below it,
/// waking a second thread costs more than it saves).
const PARALLEL_UPDATE_WORK: usize = 1 << 20;
/// From this dimension up, the update and the next search share one pass.
const FUSED_MIN_DIM: usize = 32;
/// Progress is reported every this many samples.
const PROGRESS_EVERY: usize = 1024;

/// Runs one epoch; returns the learning rate and σ of its last step.
pub(super) fn epoch(
    trainer: &Trainer,
    som: &mut Som,
    data: &Samples,
    epoch: usize,
    progress: &mut dyn FnMut(u64),
) -> (f64, f64) {
    let n = data.len();
    let mut order: Vec<usize> = (0..n).collect();
    if trainer.config.order == Order::Shuffled {
        order.shuffle(&mut trainer.epoch_rng(epoch));
    }
    present(
        trainer,
        som,
        data,
        &order,
        &|step| trainer.time(epoch, step, n),
        progress,
    )
}

/// Presents `order[0]`, `order[1]`, … in turn; `time(step)` gives the schedules' (t, T).
/// Returns the learning rate and σ of the last step.
pub(super) fn present(
    trainer: &Trainer,
    som: &mut Som,
    data: &Samples,
    order: &[usize],
    time: &dyn Fn(usize) -> (usize, usize),
    progress: &mut dyn FnMut(u64),
) -> (f64, f64) {
    let config = &trainer.config;
    let n = data.len();
    let dim = som.dim();
    let grid = *som.grid();
    let metric = som.distance();
    let mut missing = vec![false; n];
    for &i in data.missing_rows() {
        missing[i] = true;
    }
    let diameter = grid.diameter();
    let max_d2 = diameter * diameter;
    let mut weights = vec![0f32; grid.len()];
    let mut touched: Vec<usize> = Vec::new();
    let (mut lr, mut sigma) = (0.0, 0.0);
    // With σ fixed for the epoch a lookup table pays; with σ changing every step, a table
    // would cost more than the few weights each step needs.
    let sigma_per_epoch = config.time_unit == TimeUnit::Epoch;
    let mut table_sigma = f64::NAN;
    let mut table = WeightTable::new(config.neighbourhood, 1.0, 0.0);
    let separable = grid.topology() == Topology::Rectangular
        && config.neighbourhood.kernel() == Kernel::Gaussian;
    let (mut axis_rows, mut axis_cols) = (vec![0f32; grid.rows()], vec![0f32; grid.cols()]);
    let Some(&first) = order.first() else {
        return (lr, sigma);
    };
    // Large vectors: each step's update and the next step's search share one pass over the
    // codebook (the next winner is searched among the weights just updated, exactly as two
    // passes would), halving the memory traffic.
    let fuse = dim >= FUSED_MIN_DIM;
    let mut winner = best_unit(data.row(first), som.codebook_ref(), metric, missing[first]).0;
    for (step, &i) in order.iter().enumerate() {
        let (t, total) = time(step);
        lr = config.learning_rate.value(t, total);
        sigma = trainer.radius().value(t, total).max(MIN_SIGMA);
        if sigma_per_epoch && sigma != table_sigma {
            table = WeightTable::new(config.neighbourhood, sigma, max_d2);
            table_sigma = sigma;
        }
        let x = data.row(i);
        let radius = config.neighbourhood.support_radius(sigma).min(diameter);
        // Collect the support's weights first; visiting the grid costs no D.
        touched.clear();
        let neighbourhood = &config.neighbourhood;
        if separable && radius >= diameter && !sigma_per_epoch {
            // h = g(Δrow)·g(Δcol): rows + cols exponentials instead of one per unit.
            separable_weights(&grid, winner, sigma, &mut axis_rows, &mut axis_cols);
            let cols = grid.cols();
            for (k, w) in weights.iter_mut().enumerate() {
                let h = axis_rows[k / cols] * axis_cols[k % cols];
                if h != 0.0 {
                    *w = h;
                    touched.push(k);
                }
            }
        } else {
            grid.for_each_within(winner, radius, |k, d2| {
                let h = if sigma_per_epoch {
                    table.weight_sq(d2)
                } else {
                    neighbourhood.weight_sq(d2, sigma) as f32
                };
                if h != 0.0 {
                    weights[k] = h;
                    touched.push(k);
                }
            });
        }
        let step_update = Update {
            x,
            alpha: lr as f32,
            weights: &weights,
            missing: missing[i],
        };
        let next = order.get(step + 1).map(|&j| (data.row(j), missing[j]));
        match next {
            Some((y, y_missing)) if fuse => {
                winner = update_and_search(som, &step_update, y, y_missing, metric);
            }
            _ => {
                update(som, &step_update, &touched);
                if let Some((y, y_missing)) = next {
                    winner = best_unit(y, som.codebook_ref(), metric, y_missing).0;
                }
            }
        }
        for &k in &touched {
            weights[k] = 0.0;
        }
        if (step + 1) % PROGRESS_EVERY == 0 || step + 1 == order.len() {
            progress((step + 1) as u64);
        }
    }
    (lr, sigma)
}

/// One step's pull: every unit k moves by `alpha · weights[k]` towards `x`.
struct Update<'a> {
    x: &'a [f32],
    alpha: f32,
    weights: &'a [f32],
    missing: bool,
}

/// Applies the pull to the `touched` units (in parallel when the work is large).
fn update(som: &mut Som, u: &Update, touched: &[usize]) {
    let dim = som.dim();
    let codebook = som.codebook_mut();
    if touched.len() * dim >= PARALLEL_UPDATE_WORK {
        codebook
            .par_chunks_mut(dim)
            .enumerate()
            .with_min_len((PARALLEL_UPDATE_WORK / 4 / dim).max(1))
            .for_each(|(k, w)| {
                let h = u.weights[k];
                if h != 0.0 {
                    pull(w, u.x, u.alpha * h, u.missing);
                }
            });
    } else {
        for &k in touched {
            pull(
                &mut codebook[k * dim..(k + 1) * dim],
                u.x,
                u.alpha * u.weights[k],
                u.missing,
            );
        }
    }
}

/// Applies the pull and, in the same pass, finds the unit nearest to the next sample `y`
/// among the updated weights. Ties go to the lowest index; chunks are one per thread and
/// every score is computed as in [`best_unit`], so the answer does not depend on the
/// thread count.
fn update_and_search(
    som: &mut Som,
    u: &Update,
    y: &[f32],
    y_missing: bool,
    metric: VectorDistance,
) -> usize {
    let dim = som.dim();
    let units = som.units();
    let scan = |first: usize, chunk: &mut [f32]| {
        let mut best = (first, f32::INFINITY);
        for (k, w) in chunk.chunks_exact_mut(dim).enumerate() {
            let h = u.weights[first + k];
            if h != 0.0 {
                pull(w, u.x, u.alpha * h, u.missing);
            }
            let s = if y_missing {
                metric.score_with_missing(y, w)
            } else {
                metric.score(y, w)
            };
            if s < best.1 {
                best = (first + k, s);
            }
        }
        best
    };
    let codebook = som.codebook_mut();
    if units * dim < PARALLEL_UPDATE_WORK {
        return scan(0, codebook).0;
    }
    let threads = rayon::current_num_threads().max(1);
    let chunk_units = units.div_ceil(threads).max(64);
    codebook
        .par_chunks_mut(chunk_units * dim)
        .enumerate()
        .map(|(c, chunk)| scan(c * chunk_units, chunk))
        .reduce(|| (usize::MAX, f32::INFINITY), better)
        .0
}

/// The gaussian's factors along each axis for a winner: g(Δ) = exp(−Δ²/(2σ²)), with
/// wrapped Δ on toroidal grids.
fn separable_weights(grid: &Grid, winner: usize, sigma: f64, rows: &mut [f32], cols: &mut [f32]) {
    let (wr, wc) = grid.coords(winner);
    let fill = |axis: &mut [f32], centre: usize| {
        let n = axis.len();
        for (i, g) in axis.iter_mut().enumerate() {
            let mut d = i.abs_diff(centre) as f64;
            if grid.is_toroidal() {
                d = d.min(n as f64 - d);
            }
            *g = (-(d * d) / (2.0 * sigma * sigma)).exp() as f32;
        }
    };
    fill(rows, wr);
    fill(cols, wc);
}

#[inline]
fn pull(w: &mut [f32], x: &[f32], s: f32, missing: bool) {
    if missing {
        kernels::pull_towards_observed(w, x, s);
    } else {
        kernels::pull_towards(w, x, s);
    }
}

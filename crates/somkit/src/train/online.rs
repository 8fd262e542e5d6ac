//! One epoch of online training.
//!
//! For every sample: find the best-matching unit, then pull every unit inside the
//! neighbourhood's support towards the sample, unit k by its step sₖ = α·h (see
//! [`super::steps`]). The update and the next sample's search share one pass over the
//! codebook: the next winner is searched among the weights just updated, exactly as two
//! passes would. Large maps do that pass in parallel, one chunk of units per thread, and
//! every unit's score is computed the same way whatever the chunking, so the result does
//! not depend on the number of threads.
//!
//! Three shapes of that pass, by dimension (euclidean distance, no missing values):
//!
//! * up to [`kernels::SMALL_DIM`] — the units of each span are pulled in one loop that
//!   runs across units, then the search scores blocks of units the same way;
//! * from [`FUSED_MIN_DIM`] — each unit is pulled and scored in one pass over its weights;
//!   a unit whose weights were all at least [`kernels::CLEAR_FLOOR`] after its last pull is
//!   pulled without the flush, which could not change any of them;
//! * in between — each pulled unit, then the search.
//!
//! Other distances and missing values take the general path: pull, then search.
//!
//! Up to [`kernels::SMALL_DIM`] on maps below [`LANES_MAX_WORK`], when no sample has a
//! missing value and the distance is euclidean, the whole run works on a units-as-lanes
//! copy of the codebook ([`kernels::UnitLanes`]), written back at the end: the same
//! operations on every unit, so the same bits, with every loop across units contiguous.

use rand::seq::SliceRandom;
use rayon::prelude::*;

use super::clearance::{Clearance, Rule};
use super::steps::StepWeights;
use super::{Order, Trainer, MIN_SIGMA};
use crate::bmu::{best_unit, better};
use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::kernels;
use crate::som::Som;

/// Units × dimension per update above which the pass runs in parallel (below it, waking a
/// second thread costs more than it saves).
const PARALLEL_UPDATE_WORK: usize = 1 << 18;
/// From this dimension up, each unit's update and score share one pass.
const FUSED_MIN_DIM: usize = 32;
/// Units × dimension below which small dimensions train on a units-as-lanes copy (above it
/// the search runs in parallel on the codebook).
const LANES_MAX_WORK: usize = 1 << 20;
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
    let grid = *som.grid();
    let metric = som.distance();
    let mut missing = vec![false; data.len()];
    for &i in data.missing_rows() {
        missing[i] = true;
    }
    // A codebook given by the caller may hold subnormal weights: flush them once.
    kernels::flush_all(som.codebook_mut());
    let mut steps = StepWeights::new(&grid);
    let (mut lr, mut sigma) = (0.0, 0.0);
    let Some(&first) = order.first() else {
        return (lr, sigma);
    };
    let mut winner = best_unit(data.row(first), som.codebook_ref(), metric, missing[first]).0;
    let mut clear = Clearance::new(data, som, config.neighbourhood.kernel());
    let dim = som.dim();
    let mut lanes = (metric == VectorDistance::Euclidean
        && data.missing_rows().is_empty()
        && dim <= kernels::SMALL_DIM
        && som.units() * dim < LANES_MAX_WORK)
        .then(|| kernels::UnitLanes::new(som.codebook_mut(), dim));
    for (step, &i) in order.iter().enumerate() {
        let (t, total) = time(step);
        lr = config.learning_rate.value(t, total);
        clear.step(lr);
        sigma = trainer.radius().value(t, total).max(MIN_SIGMA);
        steps.fill(&grid, &config.neighbourhood, winner, lr, sigma);
        let update = Update {
            x: data.row(i),
            missing: missing[i],
            steps: &steps,
        };
        let next = order.get(step + 1).map(|&j| (data.row(j), missing[j]));
        let found = match lanes.as_mut() {
            Some(lanes) => pull_and_search_lanes(lanes, &update, next.map(|(y, _)| y)),
            None => update_and_search(som, &update, next, metric, &mut clear),
        };
        if let Some(found) = found {
            winner = found;
        }
        steps.clear();
        if (step + 1) % PROGRESS_EVERY == 0 || step + 1 == order.len() {
            progress((step + 1) as u64);
        }
    }
    if let Some(lanes) = lanes {
        lanes.write_to(som.codebook_mut());
    }
    (lr, sigma)
}

/// The pull and the next winner on a units-as-lanes codebook.
fn pull_and_search_lanes(
    lanes: &mut kernels::UnitLanes,
    u: &Update,
    next: Option<&[f32]>,
) -> Option<usize> {
    for &(a, b) in &u.steps.spans {
        lanes.pull((a, b), &u.steps.steps[a..b], u.x);
    }
    next.map(|y| lanes.nearest(y).0)
}

/// One step's pull: every unit k moves by `steps.steps[k]` towards `x`.
struct Update<'a> {
    x: &'a [f32],
    missing: bool,
    steps: &'a StepWeights,
}

/// Applies the pull and finds the winner of the next sample `(y, y_missing)`, if any.
/// `clear` says which units are clear (see [`Clearance`]); the fused euclidean pass keeps
/// it up to date, the other paths reset it.
fn update_and_search(
    som: &mut Som,
    u: &Update,
    next: Option<(&[f32], bool)>,
    metric: VectorDistance,
    clear: &mut Clearance,
) -> Option<usize> {
    let dim = som.dim();
    let plain = metric == VectorDistance::Euclidean && !u.missing;
    match next {
        Some((y, false)) if plain && dim <= kernels::SMALL_DIM => {
            pull_spans_across_units(som, u);
            Some(best_unit(y, som.codebook_ref(), metric, false).0)
        }
        Some((y, false)) if plain && dim >= FUSED_MIN_DIM => {
            Some(fused_pass(som, u, y, clear.rule, &mut clear.units))
        }
        Some((y, y_missing)) if dim >= FUSED_MIN_DIM => {
            clear.reset();
            Some(fused_pass_general(
                som,
                u,
                y,
                y_missing,
                metric,
                &mut clear.units,
            ))
        }
        _ => {
            clear.reset();
            if plain && dim <= kernels::SMALL_DIM {
                pull_spans_across_units(som, u);
            } else {
                pull_spans(som, u);
            }
            next.map(|(y, y_missing)| best_unit(y, som.codebook_ref(), metric, y_missing).0)
        }
    }
}

/// Small dimensions: each span in one loop across its units.
fn pull_spans_across_units(som: &mut Som, u: &Update) {
    let dim = som.dim();
    let codebook = som.codebook_mut();
    for &(a, b) in &u.steps.spans {
        kernels::pull_units(&mut codebook[a * dim..b * dim], &u.steps.steps[a..b], u.x);
    }
}

/// Pulls every unit of the spans that has a step (in parallel when the work is large).
fn pull_spans(som: &mut Som, u: &Update) {
    let dim = som.dim();
    let touched: usize = u.steps.spans.iter().map(|(a, b)| b - a).sum();
    let codebook = som.codebook_mut();
    if touched * dim >= PARALLEL_UPDATE_WORK {
        codebook
            .par_chunks_mut(dim)
            .enumerate()
            .with_min_len((PARALLEL_UPDATE_WORK / 4 / dim).max(1))
            .for_each(|(k, w)| pull(w, u, u.steps.steps[k]));
    } else {
        for &(a, b) in &u.steps.spans {
            for k in a..b {
                pull(&mut codebook[k * dim..(k + 1) * dim], u, u.steps.steps[k]);
            }
        }
    }
}

#[inline]
fn pull(w: &mut [f32], u: &Update, s: f32) {
    if s == 0.0 {
        return;
    }
    if u.missing {
        kernels::pull_towards_observed(w, u.x, s);
    } else {
        kernels::pull_towards(w, u.x, s);
    }
}

/// Euclidean, no missing values: each unit pulled and scored against `y` in one pass.
fn fused_pass(som: &mut Som, u: &Update, y: &[f32], rule: Rule, least: &mut [f32]) -> usize {
    let steps = &u.steps.steps;
    let clear = |s: f32, m: f32| rule.allows(s, m);
    in_chunks(som, least, &|first, chunk, least, dim| {
        let steps = &steps[first..first + chunk.len() / dim];
        let (k, score) =
            kernels::pull_and_search(chunk, (u.x, steps), y, least, (rule.zeros, &clear));
        (first + k, score)
    })
}

/// Any distance, missing values allowed: the pull, then the score, unit by unit.
fn fused_pass_general(
    som: &mut Som,
    u: &Update,
    y: &[f32],
    y_missing: bool,
    metric: VectorDistance,
    least: &mut [f32],
) -> usize {
    // The least weights were reset and stay so.
    in_chunks(som, least, &|first, chunk, _, dim| {
        let mut best = (first, f32::INFINITY);
        for (k, w) in chunk.chunks_exact_mut(dim).enumerate() {
            pull(w, u, u.steps.steps[first + k]);
            let score = if y_missing {
                metric.score_with_missing(y, w)
            } else {
                metric.score(y, w)
            };
            if score < best.1 {
                best = (first + k, score);
            }
        }
        best
    })
}

/// Scores a chunk of units: (first unit, their weights, their tracked least weights, dim) → the
/// best (unit, score).
type ChunkScan<'a> = dyn Fn(usize, &mut [f32], &mut [f32], usize) -> (usize, f32) + Sync + 'a;

/// Runs `scan(first unit, units, least weights, dim)` over the codebook, in one chunk per thread
/// when the work is large, and returns the best unit found (the lowest score, then the
/// lowest index: the same answer whatever the chunking).
fn in_chunks(som: &mut Som, least: &mut [f32], scan: &ChunkScan) -> usize {
    let dim = som.dim();
    let units = som.units();
    let codebook = som.codebook_mut();
    if units * dim < PARALLEL_UPDATE_WORK {
        return scan(0, codebook, least, dim).0;
    }
    let threads = rayon::current_num_threads().max(1);
    let chunk_units = units.div_ceil(threads).max(64);
    codebook
        .par_chunks_mut(chunk_units * dim)
        .zip(least.par_chunks_mut(chunk_units))
        .enumerate()
        .map(|(c, (chunk, least))| scan(c * chunk_units, chunk, least, dim))
        .reduce(|| (usize::MAX, f32::INFINITY), better)
        .0
}

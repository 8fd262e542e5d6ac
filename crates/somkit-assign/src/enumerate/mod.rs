//! Every arrangement, enumerated: exact count, min, max, mean, standard deviation, a
//! histogram and the rank of given assignments, in one streaming parallel pass.
//!
//! An arrangement gives each robot one target and every target at least one robot (at least
//! n_j robots when the instance has demands); there are M!·S(K, M) of them
//! ([`arrangement_count`], [`arrangement_count_with_demands`]). Without demands they are
//! visited as set partitions of the robots into M blocks times permutations of the targets
//! over the blocks; the permutations are walked in Heap's order with an O(1) cost update
//! per step, so nothing is materialised. With demands, a depth-first walk visits them one
//! by one (`demands.rs`). The work is split over rayon threads by fixed ranges and merged in
//! order, so the result does not depend on the number of threads.
//!
//! **Exact arithmetic.** Distances are rounded once to integers of a fixed resolution
//! (reported as [`Enumeration::resolution`], about 10⁻¹³ of the largest possible cost);
//! costs, sums and sums of squares (relative to the mean over all pairs) are then exact
//! integer sums, so ties are exact, the histogram, ranks and moments do not drift, and the
//! mean and variance suffer no cancellation. The histogram range comes from the exact
//! minimum and maximum (two assignment problems) unless one is given.

mod count;
mod demands;
mod kernel;

pub use count::{arrangement_count, arrangement_count_with_demands, factorial, stirling2};

use rayon::prelude::*;

use crate::assignment::Assignment;
use crate::error::{AssignError, Result};
use crate::exact;
use crate::instance::Instance;
use count::{next_partition, PartitionTable};
use demands::{DemandWalk, Tally};
use kernel::{
    run_block, Accumulator, Binning, BlockContext, HeapTable, Position, MAX_BLOCK, STRIDE,
};

/// Default limit on the number of arrangements (about five seconds on two cores).
pub const DEFAULT_LIMIT: u128 = 1_000_000_000;

/// What to enumerate and report.
///
/// ```
/// use somkit_assign::enumerate::EnumerationOptions;
/// let opts = EnumerationOptions::default().bins(50).limit(10_000_000_000);
/// assert_eq!(opts.bins, 50);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationOptions {
    /// Refuse, before starting, when there are more arrangements than this
    /// (default [`DEFAULT_LIMIT`]).
    pub limit: u128,
    /// Number of equal-width histogram bins (default 100).
    pub bins: usize,
    /// Histogram range (lo, hi); `None` (default) spans the exact minimum to maximum.
    /// Costs outside a given range are counted as underflow or overflow.
    pub range: Option<(f64, f64)>,
    /// Assignments whose rank (number of strictly cheaper arrangements) is wanted.
    pub queries: Vec<Assignment>,
    /// Use rayon's current thread pool (default true); the result is the same either way.
    pub parallel: bool,
}

impl Default for EnumerationOptions {
    fn default() -> Self {
        EnumerationOptions {
            limit: DEFAULT_LIMIT,
            bins: 100,
            range: None,
            queries: Vec::new(),
            parallel: true,
        }
    }
}

impl EnumerationOptions {
    /// Sets the arrangement limit.
    pub fn limit(mut self, limit: u128) -> Self {
        self.limit = limit;
        self
    }

    /// Sets the number of histogram bins.
    pub fn bins(mut self, bins: usize) -> Self {
        self.bins = bins;
        self
    }

    /// Sets the histogram range.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }

    /// Adds an assignment to rank.
    pub fn query(mut self, a: Assignment) -> Self {
        self.queries.push(a);
        self
    }

    /// Sequential or parallel.
    pub fn parallel(mut self, parallel: bool) -> Self {
        self.parallel = parallel;
        self
    }

    /// Checks the options (bins and range).
    pub fn check(&self) -> Result<()> {
        if self.bins == 0 || self.bins > 1 << 24 {
            return Err(AssignError::InvalidParameter {
                name: "bins",
                value: self.bins.to_string(),
                reason: "must be between 1 and 2^24",
            });
        }
        if let Some((lo, hi)) = self.range {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(AssignError::InvalidParameter {
                    name: "range",
                    value: format!("({lo}, {hi})"),
                    reason: "must be finite with lo < hi",
                });
            }
        }
        Ok(())
    }
}

/// Equal-width histogram of the arrangements' costs.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Lower edge of the first bin.
    pub lo: f64,
    /// Upper edge of the last bin.
    pub hi: f64,
    /// Count per bin.
    pub counts: Vec<u64>,
    /// Arrangements cheaper than `lo`.
    pub underflow: u64,
    /// Arrangements dearer than `hi`.
    pub overflow: u64,
}

impl Histogram {
    /// Width of a bin.
    pub fn bin_width(&self) -> f64 {
        (self.hi - self.lo) / self.counts.len() as f64
    }

    /// The bins + 1 edges.
    pub fn edges(&self) -> Vec<f64> {
        let w = self.bin_width();
        (0..=self.counts.len())
            .map(|k| self.lo + w * k as f64)
            .collect()
    }

    /// Total count including underflow and overflow.
    pub fn total(&self) -> u128 {
        self.counts.iter().map(|&c| c as u128).sum::<u128>()
            + self.underflow as u128
            + self.overflow as u128
    }
}

/// Where an assignment stands among all arrangements.
#[derive(Debug, Clone, PartialEq)]
pub struct Rank {
    /// The assignment.
    pub assignment: Assignment,
    /// Its straight-line cost.
    pub cost: f64,
    /// Arrangements strictly cheaper (by more than K times [`Enumeration::resolution`]).
    pub cheaper: u64,
    /// Arrangements of the same cost (itself included), up to K times
    /// [`Enumeration::resolution`].
    pub equal: u64,
    /// All arrangements.
    pub count: u128,
}

impl Rank {
    /// Exact percentile: 100 · (strictly cheaper arrangements) / (all arrangements).
    pub fn percentile(&self) -> f64 {
        100.0 * self.cheaper as f64 / self.count as f64
    }
}

/// The result of an enumeration.
#[derive(Debug, Clone, PartialEq)]
pub struct Enumeration {
    /// Number of arrangements, M!·S(K, M) without demands.
    pub count: u128,
    /// Smallest cost.
    pub min: f64,
    /// Largest cost.
    pub max: f64,
    /// Mean cost.
    pub mean: f64,
    /// Variance of the cost over all arrangements (population variance).
    pub variance: f64,
    /// Standard deviation (square root of [`Enumeration::variance`]).
    pub std_dev: f64,
    /// The first cheapest arrangement in enumeration order.
    pub argmin: Assignment,
    /// The first dearest arrangement in enumeration order.
    pub argmax: Assignment,
    /// Histogram of the costs.
    pub histogram: Histogram,
    /// One rank per query, in order.
    pub ranks: Vec<Rank>,
    /// Cost resolution: distances are rounded to multiples of this before summing.
    pub resolution: f64,
}

/// Integer costs and the enumeration geometry shared by all threads.
struct Plan {
    k: usize,
    n: usize,
    /// q[i * n + j]: robot i to target j, in units of `resolution`.
    q: Vec<i64>,
    block: usize,
    prefixes: u64,
    /// multipliers of the mixed-radix prefix index.
    radix_mult: Vec<u64>,
    partitions: PartitionTable,
    items: u64,
}

/// Enumerates every arrangement of an instance (K ≥ M; with demands, K ≥ Σ n_j and target
/// j gets at least n_j robots).
///
/// Without demands the arrangements are walked in blocks with an O(1) update each; with
/// demands they are visited one by one (several times slower per arrangement), with the
/// same exact totals.
///
/// Refuses, before starting, when there are more than `opts.limit` arrangements.
///
/// ```
/// use somkit_assign::enumerate::{enumerate, EnumerationOptions};
/// use somkit_assign::generate::Generator;
/// let inst = Generator::new(5, 3).generate(1)?;
/// let e = enumerate(&inst, &EnumerationOptions::default().bins(10))?;
/// assert_eq!(e.count, 150); // 3! · S(5, 3) = 6 · 25
/// assert_eq!(e.histogram.total(), 150);
/// assert!(e.min <= e.mean && e.mean <= e.max);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn enumerate(inst: &Instance, opts: &EnumerationOptions) -> Result<Enumeration> {
    inst.check_cover()?;
    opts.check()?;
    let k = inst.num_robots();
    let n = inst.num_targets();
    let count = match inst.demands() {
        Some(d) => arrangement_count_with_demands(k, d),
        None => arrangement_count(k, n),
    };
    let limit = opts.limit.min(u64::MAX as u128);
    match count {
        Some(c) if c <= limit => {}
        _ => {
            return Err(AssignError::TooManyArrangements {
                count: count.map_or_else(|| "more than 2^128".to_string(), |c| c.to_string()),
                limit: opts.limit,
            })
        }
    }
    let count = count.unwrap_or(0);
    for a in &opts.queries {
        a.check(inst)?;
    }

    // Integer costs: the largest possible total fits in 2^(bits-1), and the sum of squares
    // of (cost - shift) over all arrangements fits in an i128.
    let count_bits = 128 - count.leading_zeros() as i32;
    let bits = ((125 - count_bits) / 2).min(44);
    let d = inst.distance_matrix();
    let worst: f64 = (0..k)
        .map(|i| d[i * n..(i + 1) * n].iter().cloned().fold(0.0, f64::max))
        .sum();
    let scale = if worst > 0.0 {
        2f64.powi(bits - 1) / worst
    } else {
        1.0
    };
    let q: Vec<i64> = d.iter().map(|&x| (x * scale).round() as i64).collect();
    let shift = (q.iter().map(|&x| x as i128).sum::<i128>() / n as i128) as i64;
    let quantized_cost = |a: &Assignment| -> i64 {
        a.targets()
            .iter()
            .enumerate()
            .map(|(i, &j)| q[i * n + j])
            .sum()
    };

    // Rounding moves a cost by at most K/2 units: costs within K units of a query's are
    // counted as equal to it.
    let queries: Vec<(i64, i64)> = opts
        .queries
        .iter()
        .map(|a| {
            let c = quantized_cost(a);
            (c - k as i64, c + k as i64)
        })
        .collect();
    let (qlo, qhi) = match opts.range {
        Some((lo, hi)) => ((lo * scale).floor() as i64, (hi * scale).ceil() as i64),
        None => {
            let lo = quantized_cost(&exact::solve(inst)?.assignment);
            let hi = quantized_cost(&exact::solve_max(inst)?.assignment);
            (lo - k as i64, hi + k as i64)
        }
    };
    let binning = Binning::new(qlo, qhi - qlo, opts.bins);
    let tally = match inst.demands() {
        Some(demands) => DemandWalk {
            k,
            n,
            q: &q,
            demands,
            binning,
            shift,
            queries: &queries,
        }
        .run(opts.parallel),
        None => block_walk(k, n, q, binning, shift, &queries, opts),
    };
    debug_assert_eq!(tally.count as u128, count);
    Ok(summarise(
        inst,
        opts,
        tally,
        1.0 / scale,
        shift,
        (qlo, qhi),
        count,
    ))
}

/// Visits the arrangements of an instance without demands as set partitions times
/// permutations of the targets, a block of up to [`MAX_BLOCK`] positions at a time.
fn block_walk(
    k: usize,
    n: usize,
    q: Vec<i64>,
    binning: Binning,
    shift: i64,
    queries: &[(i64, i64)],
    opts: &EnumerationOptions,
) -> Tally {
    let block = n.min(MAX_BLOCK);
    let table = HeapTable::new(block);
    let mut radix_mult = vec![1u64; n - block];
    for pos in (0..n - block).rev() {
        // choices at later prefix positions: n - pos - 1 down to block + 1
        radix_mult[pos] = if pos + 1 < n - block {
            radix_mult[pos + 1] * (n - pos - 1) as u64
        } else {
            1
        };
    }
    let prefixes = if n > block {
        radix_mult[0] * n as u64
    } else {
        1
    };
    let s = stirling2(k, n).unwrap_or(0) as u64;
    let plan = Plan {
        k,
        n,
        q,
        block,
        prefixes,
        radix_mult,
        partitions: PartitionTable::new(k, n),
        items: s * prefixes,
    };
    let ctx = BlockContext {
        table: &table,
        binning,
        shift,
        queries,
    };

    let per_block = (table.deltas.len() + 1) as u64;
    let chunk_items = ((1u64 << 18) / per_block).max(1);
    let chunks = plan.items.div_ceil(chunk_items);
    let new_acc = || Accumulator::new(opts.bins, queries.len());
    let run_chunk = |acc: Accumulator, c: u64| {
        let start = c * chunk_items;
        let end = (start + chunk_items).min(plan.items);
        run_items(&plan, &ctx, start, end, acc)
    };
    let acc = if opts.parallel && chunks > 1 {
        (0..chunks)
            .into_par_iter()
            .fold(new_acc, run_chunk)
            .reduce(new_acc, Accumulator::merge)
    } else {
        (0..chunks).fold(new_acc(), run_chunk)
    };
    acc.map_places(|at| reconstruct(&plan, &table, at).targets().to_vec())
}

/// The enumeration's figures from its exact totals; `res` is the cost of one integer unit.
fn summarise(
    inst: &Instance,
    opts: &EnumerationOptions,
    tally: Tally,
    res: f64,
    shift: i64,
    (qlo, qhi): (i64, i64),
    count: u128,
) -> Enumeration {
    let cnt = tally.count as f64;
    let mean_y = tally.sum as f64 / cnt;
    let variance = ((tally.sum_sq as f64 / cnt - mean_y * mean_y).max(0.0)) * res * res;
    let slots = tally.slot_totals();
    let histogram = Histogram {
        lo: qlo as f64 * res,
        hi: (qhi + 1) as f64 * res,
        counts: slots[1..=opts.bins].to_vec(),
        underflow: slots[0],
        overflow: slots[opts.bins + 1],
    };
    let ranks = opts
        .queries
        .iter()
        .enumerate()
        .map(|(i, a)| Rank {
            assignment: a.clone(),
            cost: a.cost(inst),
            cheaper: tally.cheaper[i],
            equal: tally.equal[i] - tally.cheaper[i],
            count,
        })
        .collect();
    Enumeration {
        count,
        min: tally.min as f64 * res,
        max: tally.max as f64 * res,
        mean: (shift as f64 + mean_y) * res,
        variance,
        std_dev: variance.sqrt(),
        argmin: Assignment::new(tally.argmin),
        argmax: Assignment::new(tally.argmax),
        histogram,
        ranks,
        resolution: res,
    }
}

/// Block-level cost matrix: entry (b, t) is the cost of giving target t to every robot of
/// block b.
fn block_costs(plan: &Plan, partition: &[usize], c: &mut [i64]) {
    let n = plan.n;
    c.fill(0);
    for (i, &b) in partition.iter().enumerate() {
        let row = &plan.q[i * n..(i + 1) * n];
        for (x, &y) in c[b * n..(b + 1) * n].iter_mut().zip(row) {
            *x += y;
        }
    }
}

/// Splits a prefix index into the targets of the prefix positions (`sel`) and the
/// remaining targets in increasing order (`rest`).
fn decode_prefix(plan: &Plan, mut f: u64, sel: &mut Vec<usize>, rest: &mut Vec<usize>) {
    rest.clear();
    rest.extend(0..plan.n);
    sel.clear();
    for &mult in &plan.radix_mult {
        let digit = (f / mult) as usize;
        f %= mult;
        sel.push(rest.remove(digit));
    }
}

fn run_items(
    plan: &Plan,
    ctx: &BlockContext<'_>,
    start: u64,
    end: u64,
    mut acc: Accumulator,
) -> Accumulator {
    let n = plan.n;
    let l = plan.block;
    let head = n - l;
    let mut partition = vec![0usize; plan.k];
    let mut scratch = Vec::with_capacity(plan.k + 1);
    let mut current = u64::MAX;
    let mut c = vec![0i64; n * n];
    let mut sel = Vec::with_capacity(n);
    let mut rest = Vec::with_capacity(n);
    let mut block = [0i64; STRIDE * STRIDE];
    for t in start..end {
        let p = t / plan.prefixes;
        if p != current {
            if current != u64::MAX && p == current + 1 {
                next_partition(&mut partition, n, &mut scratch);
            } else {
                plan.partitions.unrank(p as u128, &mut partition);
            }
            current = p;
            block_costs(plan, &partition, &mut c);
        }
        decode_prefix(plan, t % plan.prefixes, &mut sel, &mut rest);
        let base: i64 = sel.iter().enumerate().map(|(pos, &j)| c[pos * n + j]).sum();
        for r in 0..l {
            let row = &c[(head + r) * n..(head + r + 1) * n];
            for (col, &j) in rest.iter().enumerate() {
                block[r * STRIDE + col] = row[j];
            }
        }
        run_block(ctx, &block, base, t, &mut acc);
    }
    acc
}

fn reconstruct(plan: &Plan, table: &HeapTable, at: Position) -> Assignment {
    let n = plan.n;
    let head = n - plan.block;
    let mut partition = vec![0usize; plan.k];
    plan.partitions
        .unrank((at.item / plan.prefixes) as u128, &mut partition);
    let mut sel = Vec::new();
    let mut rest = Vec::new();
    decode_prefix(plan, at.item % plan.prefixes, &mut sel, &mut rest);
    let perm = table.permutation_after(at.step as usize);
    let mut of_block = sel;
    of_block.extend((0..plan.block).map(|r| rest[perm[r]]));
    debug_assert_eq!(of_block.len(), head + plan.block);
    Assignment::new(partition.iter().map(|&b| of_block[b]).collect())
}

/// Every arrangement's cost, in a vector — for spaces small enough to keep (a normality
/// test or QQ plot over the whole space of a 7 × 7 instance). The
/// [`enumerate`] pass itself never materialises anything; this refuses, before starting,
/// when there are more than `limit` arrangements.
///
/// ```
/// use somkit_assign::enumerate::all_costs;
/// use somkit_assign::generate::Generator;
/// let inst = Generator::new(4, 3).generate(2)?;
/// assert_eq!(all_costs(&inst, 1_000_000)?.len(), 36);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn all_costs(inst: &Instance, limit: u128) -> Result<Vec<f64>> {
    inst.check_cover()?;
    let (k, m) = (inst.num_robots(), inst.num_targets());
    let demands: Vec<usize> = (0..m).map(|j| inst.demand(j)).collect();
    let count = arrangement_count_with_demands(k, &demands);
    match count {
        Some(c) if c <= limit => {}
        _ => {
            return Err(AssignError::TooManyArrangements {
                count: count.map_or_else(|| "more than 2^128".to_string(), |c| c.to_string()),
                limit,
            })
        }
    }
    struct Walk<'a> {
        d: &'a [f64],
        k: usize,
        m: usize,
        demands: &'a [usize],
        counts: Vec<usize>,
        out: Vec<f64>,
    }
    // Depth-first over robots, in the order `enumerate` visits them; a branch is cut when
    // the robots left cannot meet the demands still open.
    fn step(w: &mut Walk<'_>, i: usize, cost: f64, open: usize) {
        if i == w.k {
            w.out.push(cost);
            return;
        }
        for j in 0..w.m {
            let open_after = open - usize::from(w.counts[j] < w.demands[j]);
            if w.k - i - 1 < open_after {
                continue;
            }
            w.counts[j] += 1;
            step(w, i + 1, cost + w.d[i * w.m + j], open_after);
            w.counts[j] -= 1;
        }
    }
    let d = inst.distance_matrix();
    let mut w = Walk {
        d: &d,
        k,
        m,
        demands: &demands,
        counts: vec![0; m],
        out: Vec::with_capacity(count.unwrap_or(0) as usize),
    };
    step(&mut w, 0, 0.0, demands.iter().sum());
    Ok(w.out)
}

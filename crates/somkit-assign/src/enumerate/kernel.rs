//! The inner loop: every permutation of a block of at most [`MAX_BLOCK`] positions, in
//! Heap's order, with an O(1) cost update per step.
//!
//! Heap's algorithm reaches every permutation of L items by one swap per step. The swaps
//! depend on positions only, so the whole sequence — and, starting from the identity, the
//! four matrix entries each step adds and removes — is computed once into a table. A step
//! is then four loads and three additions on a small L × L block of integer costs, and the
//! accumulator update.

/// Largest block enumerated by the table (7! = 5040 steps, 20 KiB of table).
pub(crate) const MAX_BLOCK: usize = 7;
/// Row stride of a block cost matrix.
pub(crate) const STRIDE: usize = 8;

/// The precomputed Heap sequence for one block size.
pub(crate) struct HeapTable {
    /// Block size L.
    pub(crate) len: usize,
    /// The swapped positions of each step.
    pub(crate) swaps: Vec<[u8; 2]>,
    /// Per step: the two entries added and the two removed, as indices into a block
    /// matrix with row stride [`STRIDE`].
    pub(crate) deltas: Vec<[u8; 4]>,
}

impl HeapTable {
    pub(crate) fn new(len: usize) -> Self {
        assert!(len <= MAX_BLOCK);
        let mut swaps = Vec::new();
        let mut c = vec![0usize; len];
        let mut i = 1;
        while i < len {
            if c[i] < i {
                let j = if i % 2 == 0 { 0 } else { c[i] };
                swaps.push([j as u8, i as u8]);
                c[i] += 1;
                i = 1;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
        let mut p: Vec<usize> = (0..len).collect();
        let idx = |row: usize, col: usize| (row * STRIDE + col) as u8;
        let deltas = swaps
            .iter()
            .map(|&[a, b]| {
                let (a, b) = (a as usize, b as usize);
                let (pa, pb) = (p[a], p[b]);
                p.swap(a, b);
                [idx(a, pb), idx(b, pa), idx(a, pa), idx(b, pb)]
            })
            .collect();
        HeapTable { len, swaps, deltas }
    }

    /// The block permutation after `steps` steps from the identity.
    pub(crate) fn permutation_after(&self, steps: usize) -> Vec<usize> {
        let mut p: Vec<usize> = (0..self.len).collect();
        for &[a, b] in &self.swaps[..steps] {
            p.swap(a as usize, b as usize);
        }
        p
    }
}

/// Where an extreme arrangement was seen: work item and step inside its block.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub(crate) struct Position {
    pub(crate) item: u64,
    pub(crate) step: u32,
}

/// Histogram geometry in quantized units: `bins` bins of width (range + 1)/bins covering
/// `lo ..= lo + range`, an underflow slot first and an overflow slot last.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Binning {
    pub(crate) lo: i64,
    pub(crate) range: i64,
    pub(crate) bins: usize,
    /// floor(bins · 2^64 / (range + 1)), capped at u64::MAX.
    pub(crate) mult: u64,
}

impl Binning {
    pub(crate) fn new(lo: i64, range: i64, bins: usize) -> Self {
        let m = ((bins as u128) << 64) / (range as u128 + 1);
        Binning {
            lo,
            range,
            bins,
            mult: m.min(u64::MAX as u128) as u64,
        }
    }

    /// Slot of a cost: 0 below the range, 1..=bins inside, bins + 1 above.
    #[inline(always)]
    pub(crate) fn slot(&self, q: i64) -> usize {
        let d = q.wrapping_sub(self.lo);
        let inside =
            ((d.clamp(0, self.range) as u64 as u128 * self.mult as u128) >> 64) as usize + 1;
        let s = if d > self.range {
            self.bins + 1
        } else {
            inside
        };
        if d < 0 {
            0
        } else {
            s
        }
    }
}

/// Number of histogram copies filled in turn, so that consecutive equal bins do not wait
/// on each other's stores.
pub(crate) const LANES: usize = 4;

/// Per-thread running totals, exact in integers; `P` says where the extremes were seen (a
/// [`Position`] in the block walk, the targets themselves in the walk with demands).
#[derive(Clone, Debug)]
pub(crate) struct Accumulator<P = Position> {
    pub(crate) count: u64,
    /// Σ (cost − shift).
    pub(crate) sum: i128,
    /// Σ (cost − shift)².
    pub(crate) sum_sq: i128,
    pub(crate) min: i64,
    pub(crate) max: i64,
    pub(crate) argmin: P,
    pub(crate) argmax: P,
    pub(crate) slots: Vec<u64>,
    pub(crate) cheaper: Vec<u64>,
    /// Per query: arrangements not dearer (cheaper or equal).
    pub(crate) equal: Vec<u64>,
}

impl<P: Default> Accumulator<P> {
    pub(crate) fn new(bins: usize, queries: usize) -> Self {
        Accumulator {
            count: 0,
            sum: 0,
            sum_sq: 0,
            min: i64::MAX,
            max: i64::MIN,
            argmin: P::default(),
            argmax: P::default(),
            slots: vec![0; LANES * (bins + 2)],
            cheaper: vec![0; queries],
            equal: vec![0; queries],
        }
    }

    /// Merges `right`, whose arrangements all come after this one's.
    pub(crate) fn merge(mut self, right: Self) -> Self {
        self.count += right.count;
        self.sum = self.sum.wrapping_add(right.sum);
        self.sum_sq = self.sum_sq.wrapping_add(right.sum_sq);
        if right.count > 0 && right.min < self.min {
            self.min = right.min;
            self.argmin = right.argmin;
        }
        if right.count > 0 && right.max > self.max {
            self.max = right.max;
            self.argmax = right.argmax;
        }
        for (a, b) in self.slots.iter_mut().zip(&right.slots) {
            *a += b;
        }
        for (a, b) in self.cheaper.iter_mut().zip(&right.cheaper) {
            *a += b;
        }
        for (a, b) in self.equal.iter_mut().zip(&right.equal) {
            *a += b;
        }
        self
    }

    /// The same totals with each extreme's place turned into another kind of place.
    pub(crate) fn map_places<Q>(self, f: impl Fn(P) -> Q) -> Accumulator<Q> {
        Accumulator {
            count: self.count,
            sum: self.sum,
            sum_sq: self.sum_sq,
            min: self.min,
            max: self.max,
            argmin: f(self.argmin),
            argmax: f(self.argmax),
            slots: self.slots,
            cheaper: self.cheaper,
            equal: self.equal,
        }
    }

    /// Count per slot (underflow, the bins, overflow), the lanes added up.
    pub(crate) fn slot_totals(&self) -> Vec<u64> {
        let width = self.slots.len() / LANES;
        (0..width)
            .map(|s| (0..LANES).map(|l| self.slots[l * width + s]).sum())
            .collect()
    }
}

/// Everything a block run needs besides its costs.
pub(crate) struct BlockContext<'a> {
    pub(crate) table: &'a HeapTable,
    pub(crate) binning: Binning,
    pub(crate) shift: i64,
    /// Per query: costs below the first bound are cheaper, costs up to the second are not
    /// dearer.
    pub(crate) queries: &'a [(i64, i64)],
}

/// Adds the exact sum and sum of squares of (cost − shift) over all permutations of the
/// block, in closed form: with X = Σ_r s[r][π(r)], T = Σ s, Q = Σ s², row sums R and column
/// sums C, Σ_π X = (L−1)!·T and Σ_π X² = (L−1)!·Q + (L−2)!·(T² − ΣR² − ΣC² + Q).
/// Intermediate terms may exceed i128; the arithmetic is modular and the totals fit, so
/// they are exact.
fn block_moments(
    ctx: &BlockContext<'_>,
    block: &[i64; STRIDE * STRIDE],
    base: i64,
    acc: &mut Accumulator,
) {
    let len = ctx.table.len;
    let mut t: i128 = 0;
    let mut q: i128 = 0;
    let mut rr: i128 = 0;
    let mut col = [0i128; STRIDE];
    for r in 0..len {
        let mut row: i128 = 0;
        for (c, cs) in col.iter_mut().enumerate().take(len) {
            let v = block[r * STRIDE + c] as i128;
            row += v;
            *cs += v;
            q += v * v;
        }
        t += row;
        rr += row * row;
    }
    let cc: i128 = col[..len].iter().map(|c| c * c).sum();
    let fact = |n: usize| (1..=n as i128).product::<i128>();
    let f = fact(len);
    let (sx, sxx) = if len == 1 {
        (t, q)
    } else {
        let pairs = t
            .wrapping_mul(t)
            .wrapping_sub(rr)
            .wrapping_sub(cc)
            .wrapping_add(q);
        (
            fact(len - 1) * t,
            (fact(len - 1) * q).wrapping_add(fact(len - 2).wrapping_mul(pairs)),
        )
    };
    let b = (base - ctx.shift) as i128;
    acc.sum = acc.sum.wrapping_add(f * b + sx);
    acc.sum_sq = acc
        .sum_sq
        .wrapping_add(f.wrapping_mul(b * b))
        .wrapping_add(2i128.wrapping_mul(b).wrapping_mul(sx))
        .wrapping_add(sxx);
}

/// Visits every permutation of the block: `block[r * STRIDE + c]` is the cost of giving
/// block column `c` to block row `r`, `base` the cost outside the block.
pub(crate) fn run_block(
    ctx: &BlockContext<'_>,
    block: &[i64; STRIDE * STRIDE],
    base: i64,
    item: u64,
    acc: &mut Accumulator,
) {
    let len = ctx.table.len;
    let mut cost = base;
    for r in 0..len {
        cost += block[r * STRIDE + r];
    }
    block_moments(ctx, block, base, acc);
    let block_min = match ctx.queries.len() {
        0 => run::<0>(ctx, block, cost, acc),
        1 => run::<1>(ctx, block, cost, acc),
        2 => run::<2>(ctx, block, cost, acc),
        _ => run::<{ usize::MAX }>(ctx, block, cost, acc),
    };
    acc.count += ctx.table.deltas.len() as u64 + 1;
    // The extremes' positions are looked up again only when they improve (rarely).
    if block_min.0 < acc.min {
        acc.min = block_min.0;
        acc.argmin = Position {
            item,
            step: find_step(ctx, block, cost, block_min.0),
        };
    }
    if block_min.1 > acc.max {
        acc.max = block_min.1;
        acc.argmax = Position {
            item,
            step: find_step(ctx, block, cost, block_min.1),
        };
    }
}

/// First step of the block whose cost is `target`.
fn find_step(
    ctx: &BlockContext<'_>,
    block: &[i64; STRIDE * STRIDE],
    mut cost: i64,
    target: i64,
) -> u32 {
    if cost == target {
        return 0;
    }
    for (k, e) in ctx.table.deltas.iter().enumerate() {
        cost += block[(e[0] & 63) as usize] + block[(e[1] & 63) as usize]
            - block[(e[2] & 63) as usize]
            - block[(e[3] & 63) as usize];
        if cost == target {
            return k as u32 + 1;
        }
    }
    0
}

/// Histograms every permutation of the block, counts the queries' ranks, and returns the
/// block's smallest and largest cost.
#[inline(always)]
fn run<const Q: usize>(
    ctx: &BlockContext<'_>,
    block: &[i64; STRIDE * STRIDE],
    mut cost: i64,
    acc: &mut Accumulator,
) -> (i64, i64) {
    let binning = ctx.binning;
    let queries = ctx.queries;
    let width = binning.bins + 2;
    let (h0, rest) = acc.slots.split_at_mut(width);
    let (h1, rest) = rest.split_at_mut(width);
    let (h2, h3) = rest.split_at_mut(width);
    let h3 = &mut h3[..width];
    let mut min = cost;
    let mut max = cost;
    let mut cheaper = [0u64; 2];
    let mut equal = [0u64; 2];
    let acc_cheaper = &mut acc.cheaper;
    let acc_equal = &mut acc.equal;

    let mut count_queries = |cost: i64| {
        if Q <= 2 {
            for q in 0..Q {
                cheaper[q] += u64::from(cost < queries[q].0);
                equal[q] += u64::from(cost <= queries[q].1);
            }
        } else {
            for (q, &(lo, hi)) in queries.iter().enumerate() {
                acc_cheaper[q] += u64::from(cost < lo);
                acc_equal[q] += u64::from(cost <= hi);
            }
        }
    };
    let step = |cost: &mut i64, e: &[u8; 4]| {
        let add = block[(e[0] & 63) as usize] + block[(e[1] & 63) as usize];
        let sub = block[(e[2] & 63) as usize] + block[(e[3] & 63) as usize];
        *cost += add - sub;
    };

    h0[binning.slot(cost)] += 1;
    count_queries(cost);
    let deltas = &ctx.table.deltas;
    let mut chunks = deltas.chunks_exact(4);
    for c in &mut chunks {
        step(&mut cost, &c[0]);
        let c0 = cost;
        step(&mut cost, &c[1]);
        let c1 = cost;
        step(&mut cost, &c[2]);
        let c2 = cost;
        step(&mut cost, &c[3]);
        let c3 = cost;
        h1[binning.slot(c0)] += 1;
        h2[binning.slot(c1)] += 1;
        h3[binning.slot(c2)] += 1;
        h0[binning.slot(c3)] += 1;
        min = min.min(c0).min(c1).min(c2).min(c3);
        max = max.max(c0).max(c1).max(c2).max(c3);
        count_queries(c0);
        count_queries(c1);
        count_queries(c2);
        count_queries(c3);
    }
    for e in chunks.remainder() {
        step(&mut cost, e);
        h1[binning.slot(cost)] += 1;
        min = min.min(cost);
        max = max.max(cost);
        count_queries(cost);
    }
    if Q <= 2 {
        for q in 0..Q {
            acc.cheaper[q] += cheaper[q];
            acc.equal[q] += equal[q];
        }
    }
    (min, max)
}

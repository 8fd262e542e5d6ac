//! The walk for instances with target demands: each robot one target and target j at
//! least n_j robots.
//!
//! Demands break the symmetry the block kernel relies on (every permutation of the targets
//! over a set partition is an arrangement), so these arrangements are visited one by one,
//! depth first over the robots in order: robot 0's target varies slowest, so the order is
//! lexicographic in the targets. A branch is cut as soon as the robots left cannot meet the
//! demands still open, so every leaf is an arrangement. The first two robots' choices are
//! split over rayon threads and merged in order, so the result does not depend on the
//! number of threads. Costs are the same integers as the block kernel's, so the totals are
//! exact.

use rayon::prelude::*;

use super::kernel::{Accumulator, Binning};

/// What the walk needs: integer costs, demands and where to count.
pub(super) struct DemandWalk<'a> {
    pub(super) k: usize,
    pub(super) n: usize,
    /// q[i * n + j]: robot i to target j, in units of the resolution.
    pub(super) q: &'a [i64],
    pub(super) demands: &'a [usize],
    pub(super) binning: Binning,
    pub(super) shift: i64,
    /// Per query: costs below the first bound are cheaper, costs up to the second are not
    /// dearer.
    pub(super) queries: &'a [(i64, i64)],
}

/// The totals of the walk: the extremes' places are their targets.
pub(super) type Tally = Accumulator<Vec<usize>>;

impl DemandWalk<'_> {
    /// Visits every arrangement.
    pub(super) fn run(&self, parallel: bool) -> Tally {
        let depth = self.k.min(2);
        let prefixes = self.n.pow(depth as u32);
        let new = || Tally::new(self.binning.bins, self.queries.len());
        let run_prefix = |mut tally: Tally, p: usize| {
            self.walk_prefix(p, depth, &mut tally);
            tally
        };
        if parallel && prefixes > 1 {
            (0..prefixes)
                .into_par_iter()
                .fold(new, run_prefix)
                .reduce(new, Tally::merge)
        } else {
            (0..prefixes).fold(new(), run_prefix)
        }
    }

    /// The arrangements whose first `depth` robots take the targets of prefix `p` (its
    /// base-n digits, robot 0's the most significant).
    fn walk_prefix(&self, p: usize, depth: usize, tally: &mut Tally) {
        let mut targets = vec![0usize; self.k];
        let mut counts = vec![0usize; self.n];
        let mut open: usize = self.demands.iter().sum();
        let mut cost = 0i64;
        let mut rest = p;
        for i in (0..depth).rev() {
            targets[i] = rest % self.n;
            rest /= self.n;
        }
        for (i, &j) in targets[..depth].iter().enumerate() {
            open -= usize::from(counts[j] < self.demands[j]);
            counts[j] += 1;
            cost += self.q[i * self.n + j];
        }
        if self.k - depth >= open {
            self.descend(depth, &mut targets, &mut counts, open, cost, tally);
        }
    }

    /// Gives robots `i..` their targets; `open` robots are still owed to the demands.
    fn descend(
        &self,
        i: usize,
        targets: &mut [usize],
        counts: &mut [usize],
        open: usize,
        cost: i64,
        tally: &mut Tally,
    ) {
        if i == self.k {
            self.count(targets, cost, tally);
            return;
        }
        let left_after = self.k - i - 1;
        for j in 0..self.n {
            let open_after = open - usize::from(counts[j] < self.demands[j]);
            if left_after < open_after {
                continue;
            }
            targets[i] = j;
            counts[j] += 1;
            let step = self.q[i * self.n + j];
            self.descend(i + 1, targets, counts, open_after, cost + step, tally);
            counts[j] -= 1;
        }
    }

    fn count(&self, targets: &[usize], cost: i64, tally: &mut Tally) {
        tally.count += 1;
        let y = (cost - self.shift) as i128;
        tally.sum = tally.sum.wrapping_add(y);
        tally.sum_sq = tally.sum_sq.wrapping_add(y.wrapping_mul(y));
        if cost < tally.min {
            tally.min = cost;
            tally.argmin = targets.to_vec();
        }
        if cost > tally.max {
            tally.max = cost;
            tally.argmax = targets.to_vec();
        }
        // One histogram lane is enough here: the lanes only matter in the block kernel.
        tally.slots[self.binning.slot(cost)] += 1;
        for (q, &(lo, hi)) in self.queries.iter().enumerate() {
            tally.cheaper[q] += u64::from(cost < lo);
            tally.equal[q] += u64::from(cost <= hi);
        }
    }
}

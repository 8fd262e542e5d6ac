//! Route first, cluster second: cutting a visiting order into m routes from and back to
//! the depot. [`split`] cuts a path order exactly (dynamic programming); [`split_cycle`]
//! cuts a cyclic order, where the first route may start anywhere on the cycle.

use super::instance::MtspInstance;
use super::tours::Cost;
use crate::routing::Objective;

/// Steps of the dynamic programme that [`split_cycle`] spends on trying rotations (each
/// costs m·n·w) when no faster rule picks the rotation.
const ROTATION_WORK: usize = 200_000_000;

/// Bisection steps on the longest route when [`split_cycle`] picks a min-max rotation.
const BISECTIONS: usize = 60;

/// The best cut of `order` into m consecutive routes within the size bounds, by dynamic
/// programming over (routes used, cities covered): O(m·n·w) with w the number of allowed
/// route sizes. Min-max keeps (longest, total) lexicographically, min-sum (total,
/// longest).
pub(crate) fn split(inst: &MtspInstance, objective: Objective, order: &[usize]) -> Vec<Vec<usize>> {
    let (n, m) = (order.len(), inst.salesmen());
    let (lo, hi) = (inst.min_size(), inst.max_size().min(n));
    // path[i]: length along order[0..=i].
    let mut path = vec![0.0; n];
    for i in 1..n {
        path[i] = path[i - 1] + inst.dist(order[i - 1], order[i]);
    }
    // Route over order[i..j]: depot → order[i] → … → order[j-1] → depot.
    let seg = |i: usize, j: usize| {
        inst.dist(0, order[i]) + path[j - 1] - path[i] + inst.dist(order[j - 1], 0)
    };
    let combine = |acc: (f64, f64), len: f64| match objective {
        Objective::MinMax => (acc.0.max(len), acc.1 + len),
        Objective::TotalLength => (acc.0 + len, acc.1.max(len)),
    };
    const NONE: (f64, f64) = (f64::INFINITY, f64::INFINITY);
    // best[k][j]: best value of k routes covering order[0..j]; from[k][j]: where the last starts.
    let mut best = vec![vec![NONE; n + 1]; m + 1];
    let mut from = vec![vec![0usize; n + 1]; m + 1];
    best[0][0] = (0.0, 0.0);
    for k in 1..=m {
        for j in k * lo..=n {
            let mut b = NONE;
            let mut f = 0;
            for size in lo..=hi.min(j) {
                let i = j - size;
                if best[k - 1][i].0.is_infinite() {
                    continue;
                }
                let v = combine(best[k - 1][i], seg(i, j));
                if v < b {
                    b = v;
                    f = i;
                }
            }
            best[k][j] = b;
            from[k][j] = f;
        }
    }
    let mut routes = vec![Vec::new(); m];
    let mut j = n;
    for k in (1..=m).rev() {
        let i = from[k][j];
        routes[k - 1] = order[i..j].to_vec();
        j = i;
    }
    routes
}

/// The best cut of the cyclic order `cycle` (every city once, depot left out) into m
/// routes, each an arc of the cycle.
///
/// Min-max without route-size bounds: the smallest longest route over every rotation is
/// found by bisection on the longest route (for a bound T, the greedy cut that packs each
/// route as far as it stays within T is optimal for a fixed start when the distances obey
/// the triangle inequality, and every start is checked in O(n + n·m)); the rotation that
/// reaches it is then cut exactly by [`split`]. Otherwise [`split`] runs on evenly spaced
/// rotations, every one when the work allows ([`ROTATION_WORK`]). The best cut is kept,
/// lexicographically as in [`split`] (ties: the first rotation tried).
pub(crate) fn split_cycle(
    inst: &MtspInstance,
    objective: Objective,
    cycle: &[usize],
) -> Vec<Vec<usize>> {
    let n = cycle.len();
    let starts: Vec<usize> = if objective == Objective::MinMax && !inst.has_size_bounds() {
        vec![minmax_start(inst, cycle)]
    } else {
        let widths = inst.max_size().min(n) + 1 - inst.min_size().min(n);
        let per = inst.salesmen().saturating_mul(n).saturating_mul(widths);
        let count = (ROTATION_WORK / per.max(1)).clamp(1, n);
        (0..count).map(|k| k * n / count).collect()
    };
    let mut best: Option<(Cost, Vec<Vec<usize>>)> = None;
    let mut rotated = Vec::with_capacity(n);
    for s in starts {
        rotated.clear();
        rotated.extend_from_slice(&cycle[s..]);
        rotated.extend_from_slice(&cycle[..s]);
        let routes = split(inst, objective, &rotated);
        let lens: Vec<f64> = routes.iter().map(|r| inst.route_length(r)).collect();
        let cost = Cost {
            max: lens.iter().copied().fold(0.0, f64::max),
            total: lens.iter().sum(),
        };
        if best
            .as_ref()
            .is_none_or(|(b, _)| cost.key(objective) < b.key(objective))
        {
            best = Some((cost, routes));
        }
    }
    best.expect("at least one rotation").1
}

/// The start on `cycle` whose best min-max cut into m routes is shortest (bisection on
/// the longest route; ties: the smallest start).
fn minmax_start(inst: &MtspInstance, cycle: &[usize]) -> usize {
    let (n, m) = (cycle.len(), inst.salesmen());
    let at = |i: usize| cycle[i % n];
    // path[i]: length along at(0) → … → at(i), over the cycle walked twice.
    let mut path = vec![0.0; 2 * n];
    for i in 1..2 * n {
        path[i] = path[i - 1] + inst.dist(at(i - 1), at(i));
    }
    // The route over at(i..j).
    let seg =
        |i: usize, j: usize| inst.dist(0, at(i)) + path[j - 1] - path[i] + inst.dist(at(j - 1), 0);
    let mut reach = vec![0usize; 2 * n];
    // The first start from which m routes of length ≤ t cover the cycle.
    let mut feasible = |t: f64| -> Option<usize> {
        // reach[i]: the end of the longest route from i within t (at least one city).
        let mut j = 1;
        for (i, end) in reach.iter_mut().enumerate() {
            j = j.max(i + 1);
            while j < 2 * n && seg(i, j + 1) <= t {
                j += 1;
            }
            *end = j;
        }
        (0..n).find(|&s| {
            let mut pos = s;
            for _ in 0..m {
                pos = reach[pos].min(s + n);
                if pos == s + n {
                    return true;
                }
            }
            false
        })
    };
    let mut lo = inst.minmax_lower_bound();
    let mut hi = seg(0, n);
    if let Some(s) = feasible(lo) {
        return s;
    }
    let mut start = feasible(hi).unwrap_or(0);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) {
            break;
        }
        match feasible(mid) {
            Some(s) => {
                hi = mid;
                start = s;
            }
            None => lo = mid,
        }
    }
    start
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::Point;
    use crate::routing::mtsp::instance::Metric;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn value(inst: &MtspInstance, routes: &[Vec<usize>], objective: Objective) -> f64 {
        inst.check(routes).expect("valid routes").value(objective)
    }

    /// The cyclic split equals the exact split's best over every rotation (the min-max
    /// bisection included), and respects the bounds.
    #[test]
    fn cyclic_split_is_the_best_rotation() {
        let mut r = ChaCha8Rng::seed_from_u64(5);
        for case in 0..60 {
            let n = r.random_range(1..30);
            let m = r.random_range(1..=n.min(5));
            let pts: Vec<Point> = (0..=n)
                .map(|_| Point::new(r.random_range(0.0..100.0), r.random_range(0.0..100.0)))
                .collect();
            let mut inst = MtspInstance::new("t", pts, Metric::Euclidean, m).unwrap();
            if case % 3 == 0 {
                let lo = r.random_range(1..=n / m);
                inst = inst.with_route_sizes(lo, n).unwrap();
            }
            let mut cycle: Vec<usize> = (1..=n).collect();
            for i in (1..n).rev() {
                cycle.swap(i, r.random_range(0..=i));
            }
            for objective in [Objective::MinMax, Objective::TotalLength] {
                let got = value(&inst, &split_cycle(&inst, objective, &cycle), objective);
                let best = (0..n)
                    .map(|s| {
                        let rotated: Vec<usize> =
                            cycle[s..].iter().chain(&cycle[..s]).copied().collect();
                        value(&inst, &split(&inst, objective, &rotated), objective)
                    })
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    (got - best).abs() <= 1e-9 * (1.0 + best),
                    "case {case} {objective}: {got} vs {best}"
                );
            }
        }
    }
}

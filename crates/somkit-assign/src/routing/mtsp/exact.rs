//! The exact optimum of tiny depot instances, by enumeration over subsets.
//!
//! First the shortest closed tour depot → S → depot for every set S of cities (the
//! Held–Karp recursion, O(2^n·n²)); then the best way to cut the cities into m non-empty
//! sets within the size bounds, by a recursion over subsets in which the set holding the
//! lowest remaining city is chosen first (salesmen are alike, so this visits every
//! partition once; O(m·3^n)). Min-max keeps (longest, total) lexicographically, min-sum
//! (total, longest). Ties keep the first optimum found, so the result is deterministic.

use super::error::{MtspError, Result};
use super::instance::{Evaluation, MtspInstance};
use crate::routing::Objective;

/// Most cities the enumeration accepts.
pub const MAX_CITIES: usize = 12;

/// An optimal solution: its routes (cities, depot left out) and their evaluation.
///
/// ```
/// use somkit_assign::routing::mtsp::{exact, Metric, MtspInstance};
/// use somkit_assign::{routing::Objective, Point};
/// let pts = vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(-1.0, 0.0), Point::new(2.0, 0.0)];
/// let inst = MtspInstance::new("line", pts, Metric::Euclidean, 2)?;
/// let (routes, eval) = exact::solve(&inst, Objective::MinMax)?;
/// assert_eq!(eval.max, 4.0);
/// assert_eq!(inst.check(&routes)?, eval);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn solve(inst: &MtspInstance, objective: Objective) -> Result<(Vec<Vec<usize>>, Evaluation)> {
    let n = inst.num_cities();
    if n > MAX_CITIES {
        return Err(MtspError::InvalidParameter {
            name: "cities",
            value: n.to_string(),
            reason: "the exact enumeration takes at most 12 cities",
        });
    }
    let tours = SubsetTours::new(inst);
    let parts = partition(inst, objective, &tours.best);
    let routes: Vec<Vec<usize>> = parts.iter().map(|&s| tours.route(inst, s)).collect();
    let eval = inst.check(&routes)?;
    Ok((routes, eval))
}

/// Shortest closed tours through every subset of the cities (bit i: city i + 1).
struct SubsetTours {
    n: usize,
    best: Vec<f64>,
    /// end[S·n + l]: shortest path depot → S ending at city l + 1.
    end: Vec<f64>,
    parent: Vec<u8>,
}

impl SubsetTours {
    fn new(inst: &MtspInstance) -> Self {
        let n = inst.num_cities();
        let size = 1usize << n;
        let mut end = vec![f64::INFINITY; size * n];
        let mut parent = vec![u8::MAX; size * n];
        let mut best = vec![f64::INFINITY; size];
        best[0] = 0.0;
        for l in 0..n {
            end[(1 << l) * n + l] = inst.dist(0, l + 1);
        }
        for s in 1..size {
            for l in (0..n).filter(|&l| s & (1 << l) != 0) {
                let rest = s & !(1 << l);
                for q in (0..n).filter(|&q| rest & (1 << q) != 0) {
                    let v = end[rest * n + q] + inst.dist(q + 1, l + 1);
                    if v < end[s * n + l] {
                        end[s * n + l] = v;
                        parent[s * n + l] = q as u8;
                    }
                }
                best[s] = best[s].min(end[s * n + l] + inst.dist(l + 1, 0));
            }
        }
        SubsetTours {
            n,
            best,
            end,
            parent,
        }
    }

    /// The cities of an optimal tour through set `s`, in order (the first best last
    /// city, then the parents).
    fn route(&self, inst: &MtspInstance, s: usize) -> Vec<usize> {
        let n = self.n;
        let closed = |l: usize| self.end[s * n + l] + inst.dist(l + 1, 0);
        let last = (0..n)
            .filter(|&l| s & (1 << l) != 0)
            .min_by(|&a, &b| closed(a).total_cmp(&closed(b)))
            .expect("a set of the partition is not empty");
        let mut order = Vec::new();
        let (mut set, mut l) = (s, last);
        while l != u8::MAX as usize {
            order.push(l + 1);
            let p = self.parent[set * n + l];
            set &= !(1 << l);
            l = p as usize;
        }
        order.reverse();
        order
    }
}

/// The best partition of all cities into m sets, as the list of sets.
fn partition(inst: &MtspInstance, objective: Objective, tour: &[f64]) -> Vec<usize> {
    let (n, m) = (inst.num_cities(), inst.salesmen());
    let (lo, hi) = (inst.min_size(), inst.max_size());
    let size = 1usize << n;
    let fits = |s: usize| (lo..=hi).contains(&(s.count_ones() as usize));
    let combine = |a: (f64, f64), len: f64| match objective {
        Objective::MinMax => (a.0.max(len), a.1 + len),
        Objective::TotalLength => (a.0 + len, a.1.max(len)),
    };
    const NONE: (f64, f64) = (f64::INFINITY, f64::INFINITY);
    // f[k][S]: best k sets covering S exactly; pick[k][S]: the set holding S's lowest city.
    let mut f = vec![vec![NONE; size]; m + 1];
    let mut pick = vec![vec![0usize; size]; m + 1];
    f[0][0] = (0.0, 0.0);
    for k in 1..=m {
        for s in 1..size {
            let low = s & s.wrapping_neg();
            let rest = s & !low;
            // Every t ⊆ rest: the set is low | t.
            let mut t = rest;
            loop {
                let set = low | t;
                if fits(set) && f[k - 1][s & !set].0.is_finite() {
                    let v = combine(f[k - 1][s & !set], tour[set]);
                    if v < f[k][s] {
                        f[k][s] = v;
                        pick[k][s] = set;
                    }
                }
                if t == 0 {
                    break;
                }
                t = (t - 1) & rest;
            }
        }
    }
    let mut sets = Vec::with_capacity(m);
    let mut s = size - 1;
    for k in (1..=m).rev() {
        let set = pick[k][s];
        sets.push(set);
        s &= !set;
    }
    sets
}

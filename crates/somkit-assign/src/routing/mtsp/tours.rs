//! The working state of the search: routes with their cumulative lengths, where each
//! city sits, and the two objectives, kept up to date as routes change.

use super::instance::MtspInstance;
use crate::routing::Objective;

/// Relative tolerance under which a change of an objective counts as none.
const EPS: f64 = 1e-10;

/// The two objectives of a solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Cost {
    pub max: f64,
    pub total: f64,
}

impl Cost {
    /// The lexicographic key of `objective`: (longest, total) or (total, longest).
    pub fn key(self, objective: Objective) -> (f64, f64) {
        match objective {
            Objective::MinMax => (self.max, self.total),
            Objective::TotalLength => (self.total, self.max),
        }
    }

    /// Whether `self` is strictly better than `old` in `objective`, beyond rounding: for
    /// min-max a shorter longest route, or the same longest route (not longer) and a
    /// shorter total; for min-sum a shorter total.
    pub fn better_than(self, old: Cost, objective: Objective) -> bool {
        let tol = |x: f64| EPS * (1.0 + x.abs());
        match objective {
            Objective::MinMax => {
                self.max < old.max - tol(old.max)
                    || (self.max <= old.max && self.total < old.total - tol(old.total))
            }
            Objective::TotalLength => self.total < old.total - tol(old.total),
        }
    }
}

/// Routes of cities (depot left out) with what the moves need in O(1).
#[derive(Debug, Clone)]
pub(crate) struct Tours<'a> {
    pub inst: &'a MtspInstance,
    pub objective: Objective,
    pub min_size: usize,
    pub max_size: usize,
    pub routes: Vec<Vec<usize>>,
    /// cum[r][i]: length of depot → routes[r][0] → … → routes[r][i].
    pub cum: Vec<Vec<f64>>,
    /// Closed length of each route.
    pub len: Vec<f64>,
    /// Route and position of each node (the depot's entries are unused).
    pub route_of: Vec<usize>,
    pub pos_of: Vec<usize>,
    total: f64,
    /// The (up to) three longest routes, longest first.
    top: [usize; 3],
}

impl<'a> Tours<'a> {
    /// The state of `routes`, with the instance's route-size bounds.
    pub fn new(inst: &'a MtspInstance, objective: Objective, routes: Vec<Vec<usize>>) -> Self {
        Self::with_bounds(inst, objective, routes, inst.min_size(), inst.max_size())
    }

    /// The state of `routes` with explicit route-size bounds.
    pub fn with_bounds(
        inst: &'a MtspInstance,
        objective: Objective,
        routes: Vec<Vec<usize>>,
        min_size: usize,
        max_size: usize,
    ) -> Self {
        let k = routes.len();
        let mut t = Tours {
            inst,
            objective,
            min_size,
            max_size,
            cum: vec![Vec::new(); k],
            len: vec![0.0; k],
            routes,
            route_of: vec![usize::MAX; inst.num_nodes()],
            pos_of: vec![usize::MAX; inst.num_nodes()],
            total: 0.0,
            top: [usize::MAX; 3],
        };
        for r in 0..k {
            t.rebuild_route(r);
        }
        t.rebuild_summary();
        t
    }

    /// Recomputes route `r`'s lengths and positions, then the objectives.
    pub fn refresh(&mut self, r: usize) {
        self.rebuild_route(r);
        self.rebuild_summary();
    }

    /// Recomputes routes `a` and `b`, then the objectives.
    pub fn refresh2(&mut self, a: usize, b: usize) {
        self.rebuild_route(a);
        if b != a {
            self.rebuild_route(b);
        }
        self.rebuild_summary();
    }

    fn rebuild_route(&mut self, r: usize) {
        let inst = self.inst;
        let route = &self.routes[r];
        let cum = &mut self.cum[r];
        cum.clear();
        let mut prev = 0;
        let mut acc = 0.0;
        for (i, &c) in route.iter().enumerate() {
            acc += inst.dist(prev, c);
            cum.push(acc);
            self.route_of[c] = r;
            self.pos_of[c] = i;
            prev = c;
        }
        self.len[r] = if route.is_empty() {
            0.0
        } else {
            acc + inst.dist(prev, 0)
        };
    }

    fn rebuild_summary(&mut self) {
        self.total = self.len.iter().sum();
        let mut top = [usize::MAX; 3];
        for r in 0..self.len.len() {
            let mut cand = r;
            for slot in top.iter_mut() {
                if *slot == usize::MAX {
                    *slot = cand;
                    break;
                }
                if self.len[cand] > self.len[*slot] {
                    std::mem::swap(slot, &mut cand);
                }
            }
        }
        self.top = top;
    }

    /// The current objectives.
    pub fn cost(&self) -> Cost {
        Cost {
            max: self.len[self.top[0]],
            total: self.total,
        }
    }

    /// The index of a longest route.
    pub fn longest(&self) -> usize {
        self.top[0]
    }

    /// The objectives after routes `a` and `b` get lengths `la` and `lb` (`a == b`: one
    /// route changes, `lb` is ignored).
    #[inline]
    pub fn cost_with(&self, a: usize, la: f64, b: usize, lb: f64) -> Cost {
        let (total, mut max) = if a == b {
            (self.total - self.len[a] + la, la)
        } else {
            (self.total - self.len[a] - self.len[b] + la + lb, la.max(lb))
        };
        if let Some(&o) = self
            .top
            .iter()
            .find(|&&o| o != a && o != b && o != usize::MAX)
        {
            max = max.max(self.len[o]);
        }
        Cost { max, total }
    }

    /// Node at position `i` of route `r`: the depot before the start and after the end.
    #[inline]
    pub fn at(&self, r: usize, i: isize) -> usize {
        if i < 0 {
            0
        } else {
            *self.routes[r].get(i as usize).unwrap_or(&0)
        }
    }

    /// Length of depot → routes[r][0..=i] (0 for i < 0).
    #[inline]
    pub fn head(&self, r: usize, i: isize) -> f64 {
        if i < 0 {
            0.0
        } else {
            self.cum[r][i as usize]
        }
    }

    /// Length of routes[r][i+1..] → depot (0 when that part is empty).
    #[inline]
    pub fn tail(&self, r: usize, i: isize) -> f64 {
        let next = (i + 1) as usize;
        if next >= self.routes[r].len() {
            0.0
        } else {
            self.len[r] - self.cum[r][next]
        }
    }

    /// Distance between two nodes.
    #[inline]
    pub fn d(&self, a: usize, b: usize) -> f64 {
        self.inst.dist(a, b)
    }

    /// Whether a route of `size` cities is within the bounds.
    #[inline]
    pub fn size_ok(&self, size: usize) -> bool {
        size >= self.min_size && size <= self.max_size
    }
}

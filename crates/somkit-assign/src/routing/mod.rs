//! Routing when a robot may serve several targets: a multiple travelling salesmen problem
//! with open paths (each robot starts where it stands and does not return).
//!
//! The heuristic is the classic two-stage one:
//! 1. [`insertion`]: cheapest insertion. Starting from empty routes, repeatedly insert the
//!    (target, route, position) with the best insertion key until every target j is in
//!    `need(j)` distinct routes. For [`Objective::TotalLength`] the key is the added length;
//!    for [`Objective::MinMax`] it is the longest route after the insertion, then the added
//!    length. Ties go to the lower target, route and position.
//! 2. [`improve`]: local search with 2-opt moves (reverse a stretch of one route) and
//!    relocate moves (take a target out of one route and put it at its best place in the
//!    same or another route), first improvement, until no move improves. For total length a
//!    move is taken when it shortens the total; for min-max when it does not lengthen the
//!    longest route and shortens either the longest route or the total. So the improved
//!    plan is never worse than the inserted one in its objective.
//!
//! [`solve`] runs both; [`exact::solve`] finds the optimum of tiny problems by enumeration.
//! Both honour the problem's regime (one target per route in the assignment regime) and
//! its barred pairs.
//!
//! ```
//! use somkit_assign::{generate::Generator, plan::Problem, routing::{self, Objective}};
//! let p = Problem::from_instance(&Generator::new(3, 30).generate(4)?)?;
//! let s = routing::solve(&p, Objective::TotalLength)?;
//! s.plan.check(&p)?;
//! assert!(s.total <= s.unimproved_total + 1e-9);
//! # Ok::<(), somkit_assign::AssignError>(())
//! ```

pub mod exact;
pub mod mtsp;

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result};
use crate::plan::{Plan, Problem};
use crate::point::Point;

/// What a routing heuristic minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The sum of all route lengths.
    TotalLength,
    /// The longest route (the makespan at unit speed), then the total as a tie-break.
    MinMax,
}

impl std::fmt::Display for Objective {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Objective::TotalLength => "total length",
            Objective::MinMax => "min-max",
        })
    }
}

/// A heuristic routing plan with its figures before and after the local search.
#[derive(Debug, Clone, PartialEq)]
pub struct RoutingSolution {
    /// The improved plan.
    pub plan: Plan,
    /// Length of each route.
    pub lengths: Vec<f64>,
    /// Sum of the route lengths.
    pub total: f64,
    /// Longest route.
    pub max: f64,
    /// Total of the cheapest-insertion plan before the local search.
    pub unimproved_total: f64,
    /// Longest route of the cheapest-insertion plan.
    pub unimproved_max: f64,
    /// Improving moves taken by the local search.
    pub moves: usize,
}

/// Cheapest insertion followed by the local search, for `objective`.
pub fn solve(p: &Problem, objective: Objective) -> Result<RoutingSolution> {
    let start = insertion(p, objective)?;
    let unimproved = start.lengths(p);
    let (plan, moves) = improve(p, start, objective)?;
    let lengths = plan.lengths(p);
    Ok(RoutingSolution {
        total: lengths.iter().sum(),
        max: lengths.iter().copied().fold(0.0, f64::max),
        unimproved_total: unimproved.iter().sum(),
        unimproved_max: unimproved.iter().copied().fold(0.0, f64::max),
        plan,
        lengths,
        moves,
    })
}

/// Best place to insert `t` into an open path from `start` through `points[route[..]]`:
/// (added length, position). Ties go to the earlier position.
pub(crate) fn best_insertion(
    points: &[Point],
    start: Point,
    route: &[usize],
    t: Point,
) -> (f64, usize) {
    let mut best = (f64::INFINITY, 0);
    let mut prev = start;
    for (pos, &j) in route.iter().enumerate() {
        let next = points[j];
        let delta = prev.distance(t) + t.distance(next) - prev.distance(next);
        if delta < best.0 {
            best = (delta, pos);
        }
        prev = next;
    }
    let delta = prev.distance(t);
    if delta < best.0 {
        best = (delta, route.len());
    }
    best
}

/// The cheapest-insertion plan (stage 1 of the heuristic; see the module documentation).
///
/// Fails only when some target cannot be placed, which the problem's own checks rule out
/// for problems built by [`Problem::new`].
pub fn insertion(p: &Problem, objective: Objective) -> Result<Plan> {
    let (k, m) = (p.num_robots(), p.num_targets());
    let cap = p.regime().route_capacity();
    let mut routes: Vec<Vec<usize>> = vec![Vec::new(); k];
    let mut lens = vec![0.0f64; k];
    let mut rem: Vec<usize> = p.needs().to_vec();
    let mut contains = vec![false; k * m];
    // best[j * k + i]: cheapest insertion of target j into route i (INFINITY: not allowed).
    let mut best = vec![(f64::INFINITY, 0usize); m * k];
    let allowed = |i: usize, j: usize, routes: &[Vec<usize>], contains: &[bool]| {
        p.may_serve(i, j) && !contains[i * m + j] && routes[i].len() < cap
    };
    for j in 0..m {
        for i in 0..k {
            if allowed(i, j, &routes, &contains) {
                best[j * k + i] =
                    best_insertion(p.targets(), p.robots()[i], &routes[i], p.targets()[j]);
            }
        }
    }
    let mut left: usize = rem.iter().sum();
    let mut cur_max = 0.0f64;
    while left > 0 {
        let mut pick: Option<(usize, usize)> = None;
        let mut pick_key = (f64::INFINITY, f64::INFINITY);
        for j in (0..m).filter(|&j| rem[j] > 0) {
            for i in 0..k {
                let delta = best[j * k + i].0;
                if !delta.is_finite() {
                    continue;
                }
                let key = match objective {
                    Objective::TotalLength => (delta, 0.0),
                    Objective::MinMax => (cur_max.max(lens[i] + delta), delta),
                };
                if key < pick_key {
                    pick_key = key;
                    pick = Some((j, i));
                }
            }
        }
        let Some((j, i)) = pick else {
            let j = (0..m).find(|&j| rem[j] > 0).unwrap_or(0);
            return Err(AssignError::InvalidPlan {
                reason: format!("no route can take target {j}"),
            });
        };
        let (delta, pos) = best[j * k + i];
        routes[i].insert(pos, j);
        lens[i] += delta;
        cur_max = cur_max.max(lens[i]);
        contains[i * m + j] = true;
        rem[j] -= 1;
        left -= 1;
        for jj in 0..m {
            best[jj * k + i] = if rem[jj] > 0 && allowed(i, jj, &routes, &contains) {
                best_insertion(p.targets(), p.robots()[i], &routes[i], p.targets()[jj])
            } else {
                (f64::INFINITY, 0)
            };
        }
    }
    Ok(Plan::new(routes))
}

/// Safety bound on local-search passes (each pass tries every move once).
const MAX_PASSES: usize = 10_000;

/// The local search of stage 2 (2-opt and relocate moves, see the module documentation).
/// Returns the improved plan and the number of moves taken.
///
/// The plan must be valid for the problem.
pub fn improve(p: &Problem, plan: Plan, objective: Objective) -> Result<(Plan, usize)> {
    plan.check(p)?;
    Ok(LocalSearch::new(p, plan, objective, true).run())
}

/// The local search restricted to moves inside each route (2-opt, and relocating a target
/// within its own route): the order of visits improves, who serves what does not change.
/// Returns the improved plan and the number of moves taken.
pub fn improve_order(p: &Problem, plan: Plan) -> Result<(Plan, usize)> {
    plan.check(p)?;
    Ok(LocalSearch::new(p, plan, Objective::TotalLength, false).run())
}

struct LocalSearch<'a> {
    p: &'a Problem,
    routes: Vec<Vec<usize>>,
    lens: Vec<f64>,
    objective: Objective,
    between_routes: bool,
    scratch: Vec<usize>,
}

impl<'a> LocalSearch<'a> {
    fn new(p: &'a Problem, plan: Plan, objective: Objective, between_routes: bool) -> Self {
        let lens = plan.lengths(p);
        LocalSearch {
            p,
            routes: plan.into_routes(),
            lens,
            objective,
            between_routes,
            scratch: Vec::new(),
        }
    }

    fn run(mut self) -> (Plan, usize) {
        let mut moves = 0;
        for _ in 0..MAX_PASSES {
            let before = moves;
            moves += self.two_opt_pass();
            moves += self.relocate_pass();
            if moves == before {
                break;
            }
        }
        (Plan::new(self.routes), moves)
    }

    fn point_before(&self, i: usize, pos: usize) -> Point {
        if pos == 0 {
            self.p.robots()[i]
        } else {
            self.p.targets()[self.routes[i][pos - 1]]
        }
    }

    /// Whether changing the lengths of routes `a` (to `la`) and `b` (to `lb`) improves.
    fn accepts(&self, a: usize, la: f64, b: usize, lb: f64) -> bool {
        let old_total: f64 = self.lens.iter().sum();
        let eps = 1e-12 * (1.0 + old_total);
        let new_total = if a == b {
            old_total - self.lens[a] + la
        } else {
            old_total - self.lens[a] - self.lens[b] + la + lb
        };
        match self.objective {
            Objective::TotalLength => new_total < old_total - eps,
            Objective::MinMax => {
                let old_max = self.lens.iter().copied().fold(0.0, f64::max);
                let mut new_max = if a == b { la } else { la.max(lb) };
                for (i, &l) in self.lens.iter().enumerate() {
                    if i != a && i != b {
                        new_max = new_max.max(l);
                    }
                }
                new_max <= old_max && (new_max < old_max - eps || new_total < old_total - eps)
            }
        }
    }

    fn two_opt_pass(&mut self) -> usize {
        let mut moves = 0;
        let t = self.p.targets();
        for i in 0..self.routes.len() {
            let n = self.routes[i].len();
            for a in 0..n.saturating_sub(1) {
                for b in a + 1..n {
                    let prev = self.point_before(i, a);
                    let (ra, rb) = (t[self.routes[i][a]], t[self.routes[i][b]]);
                    let mut delta = prev.distance(rb) - prev.distance(ra);
                    if b + 1 < n {
                        let next = t[self.routes[i][b + 1]];
                        delta += ra.distance(next) - rb.distance(next);
                    }
                    if delta < 0.0 && self.accepts(i, self.lens[i] + delta, i, 0.0) {
                        self.routes[i][a..=b].reverse();
                        self.lens[i] = self.p.route_length(i, &self.routes[i]);
                        moves += 1;
                    }
                }
            }
        }
        moves
    }

    fn relocate_pass(&mut self) -> usize {
        let mut moves = 0;
        let k = self.routes.len();
        let cap = self.p.regime().route_capacity();
        let t = self.p.targets();
        for a in 0..k {
            let mut x = 0;
            while x < self.routes[a].len() {
                let j = self.routes[a][x];
                let prev = self.point_before(a, x);
                let here = t[j];
                let removal = match self.routes[a].get(x + 1) {
                    Some(&nx) => {
                        let next = t[nx];
                        prev.distance(next) - prev.distance(here) - here.distance(next)
                    }
                    None => -prev.distance(here),
                };
                let la = self.lens[a] + removal;
                let mut taken = false;
                for b in 0..k {
                    if b != a
                        && (!self.between_routes
                            || !self.p.may_serve(b, j)
                            || self.routes[b].len() >= cap
                            || self.routes[b].contains(&j))
                    {
                        continue;
                    }
                    let (delta, pos, lb) = if b == a {
                        self.scratch.clear();
                        self.scratch.extend(
                            self.routes[a]
                                .iter()
                                .enumerate()
                                .filter(|&(q, _)| q != x)
                                .map(|(_, &r)| r),
                        );
                        let (d, pos) = best_insertion(
                            self.p.targets(),
                            self.p.robots()[a],
                            &self.scratch,
                            here,
                        );
                        (d, pos, la + d)
                    } else {
                        let (d, pos) = best_insertion(
                            self.p.targets(),
                            self.p.robots()[b],
                            &self.routes[b],
                            here,
                        );
                        (d, pos, self.lens[b] + d)
                    };
                    let ok = if b == a {
                        removal + delta < 0.0 && self.accepts(a, lb, a, 0.0)
                    } else {
                        self.accepts(a, la, b, lb)
                    };
                    if ok {
                        if b == a {
                            self.routes[a].remove(x);
                            self.routes[a].insert(pos, j);
                        } else {
                            self.routes[a].remove(x);
                            self.routes[b].insert(pos, j);
                            self.lens[b] = self.p.route_length(b, &self.routes[b]);
                        }
                        self.lens[a] = self.p.route_length(a, &self.routes[a]);
                        moves += 1;
                        taken = true;
                        break;
                    }
                }
                if !taken {
                    x += 1;
                }
            }
        }
        moves
    }
}

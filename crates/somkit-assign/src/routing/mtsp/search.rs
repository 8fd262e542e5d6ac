//! The baseline: construction, local search, then an iterated ruin-and-recreate search
//! (a large neighbourhood search) with late-acceptance hill climbing.
//!
//! Each iteration copies the current solution, **ruins** it by removing strings of
//! consecutive cities from the routes nearest a random seed city (the string removal of
//! Christiaens & Vanden Berghe's SISR, 2020; for min-max the seed is drawn from the longest
//! route half of the time; a route may be left below its minimum size, never empty),
//! **recreates** it by inserting the removed cities one by one (in random order, or
//! farthest from the depot first, or nearest first; once no more are left than the routes
//! below their minimum size need, into those only) at the place that is best for the
//! objective, skipping each place with probability 1 % ("blinks"), and
//! runs the [local search](super::local_search) from the cities that moved. The candidate
//! replaces the current solution under **late acceptance** (Burke & Bykov 2017): when its
//! value is no worse than the current one's or than the current value of L iterations ago.
//! The value is the objective, plus for min-max 0.001·total/m, so that among equally long
//! longest routes a shorter total is preferred. The best solution seen is kept.
//!
//! **Determinism.** Every random choice comes from one ChaCha8 stream seeded by
//! [`SearchParams::seed`], and nothing depends on the clock but the decision to stop, so
//! the k-th iteration is the same in every run with that seed. With an iteration budget the
//! whole result is reproducible; with a time budget (wall clock, or the process's CPU
//! time, [`Clock`]) only the sequence is, and the result is that of the iteration count
//! reached ([`SearchOutcome::iterations`]): rerunning with [`Budget::iterations`] set to it
//! gives the same solution.

use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::construct::route_first_split;
use super::error::{MtspError, Result};
use super::instance::{Evaluation, MtspInstance};
use super::local_search::descend;
use super::neighbours::Neighbours;
use super::tours::{Cost, Tours};
use crate::routing::Objective;

/// When the search stops: after so many iterations, after so much time, whichever comes
/// first (at least one must be set).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Most ruin-and-recreate iterations.
    pub iterations: Option<u64>,
    /// Most time for the whole solve (construction included), read on `clock`.
    pub time: Option<Duration>,
    /// The clock `time` is read on.
    pub clock: Clock,
}

/// The clock of a time budget.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Clock {
    /// Wall-clock time.
    Wall,
    /// CPU time of the whole process (every thread of it; Unix only): on a loaded machine
    /// it gives the search the computing time a quiet machine's wall clock would.
    Process,
}

impl Budget {
    /// A budget of `n` iterations: fully reproducible.
    pub fn iterations(n: u64) -> Self {
        Budget {
            iterations: Some(n),
            time: None,
            clock: Clock::Wall,
        }
    }

    /// A wall-clock budget (see the module documentation on determinism).
    pub fn time(d: Duration) -> Self {
        Budget {
            iterations: None,
            time: Some(d),
            clock: Clock::Wall,
        }
    }

    /// A budget of process CPU time (see [`Clock::Process`]).
    pub fn cpu_time(d: Duration) -> Self {
        Budget {
            clock: Clock::Process,
            ..Budget::time(d)
        }
    }
}

/// The CPU time this process has used, or `None` where the clock cannot be read.
fn process_time() -> Option<Duration> {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `ts` is a valid, writable timespec that outlives the call, and
        // clock_gettime only writes into it.
        let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
        (rc == 0).then(|| Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32))
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// Reads the budget's clock: time since the start of the solve.
struct Stopwatch {
    clock: Clock,
    wall: Instant,
    cpu: Duration,
}

impl Stopwatch {
    fn start(clock: Clock) -> Result<Self> {
        let cpu = match clock {
            Clock::Wall => Duration::ZERO,
            Clock::Process => process_time().ok_or(MtspError::InvalidParameter {
                name: "budget clock",
                value: "process".into(),
                reason: "the process CPU clock cannot be read here",
            })?,
        };
        Ok(Stopwatch {
            clock,
            wall: Instant::now(),
            cpu,
        })
    }

    fn elapsed(&self) -> Duration {
        match self.clock {
            Clock::Wall => self.wall.elapsed(),
            Clock::Process => process_time().map_or(Duration::MAX, |t| t.saturating_sub(self.cpu)),
        }
    }
}

/// Parameters of the baseline search.
///
/// ```
/// use somkit_assign::routing::mtsp::{search::{self, Budget, SearchParams}, Metric, MtspInstance};
/// use somkit_assign::{routing::Objective, Point};
/// let pts: Vec<Point> = (0..30).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 3)?;
/// let params = SearchParams::new(Objective::MinMax, Budget::iterations(200)).with_seed(1);
/// let out = search::solve(&inst, &params)?;
/// assert_eq!(inst.check(&out.routes)?.max, out.evaluation.max);
/// assert!(out.evaluation.max <= out.constructed.max);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SearchParams {
    /// What is minimised.
    pub objective: Objective,
    /// When to stop.
    pub budget: Budget,
    /// Seed of every random choice.
    pub seed: u64,
    /// Nearest neighbours per city that bound the local search's moves (default 10).
    pub neighbours: usize,
    /// Late-acceptance history length L (default 500: on Set I and Necula's instances with
    /// 8,000–100,000 iterations it beat 50 everywhere tried, and 2,000 on the larger ones).
    pub history: usize,
    /// Mean number of cities a ruin removes (default 10).
    pub mean_removed: usize,
    /// Longest string a ruin removes from one route (default 10).
    pub max_string: usize,
}

impl SearchParams {
    /// Defaults for `objective` and `budget`, seed 0.
    pub fn new(objective: Objective, budget: Budget) -> Self {
        SearchParams {
            objective,
            budget,
            seed: 0,
            neighbours: 10,
            history: 500,
            mean_removed: 10,
            max_string: 10,
        }
    }

    /// The same parameters with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        let bad = |name, value: String, reason| {
            Err(MtspError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if self.budget.iterations.is_none() && self.budget.time.is_none() {
            return bad(
                "budget",
                "none".into(),
                "an iteration count or a time limit is needed",
            );
        }
        if self.neighbours == 0 {
            return bad("neighbours", "0".into(), "at least one neighbour is needed");
        }
        if self.history == 0 {
            return bad(
                "history",
                "0".into(),
                "the history needs at least one entry",
            );
        }
        if self.mean_removed == 0 || self.max_string == 0 {
            return bad(
                "mean_removed/max_string",
                format!("{}/{}", self.mean_removed, self.max_string),
                "a ruin removes at least one city",
            );
        }
        Ok(())
    }
}

/// The result of the baseline search.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome {
    /// The best routes found (cities, depot left out).
    pub routes: Vec<Vec<usize>>,
    /// Their evaluation.
    pub evaluation: Evaluation,
    /// The constructed routes' evaluation (before any search).
    pub constructed: Evaluation,
    /// The evaluation after the first local search (construction + local search only).
    pub descended: Evaluation,
    /// Ruin-and-recreate iterations run.
    pub iterations: u64,
    /// Wall-clock time of the whole solve.
    pub elapsed: Duration,
    /// Time of the whole solve on the budget's clock.
    pub clock_time: Duration,
}

/// Construction, local search and the iterated search within the budget.
pub fn solve(inst: &MtspInstance, params: &SearchParams) -> Result<SearchOutcome> {
    params.check()?;
    let started = Instant::now();
    let watch = Stopwatch::start(params.budget.clock)?;
    let nb = Neighbours::new(inst, params.neighbours);
    let routes = route_first_split(inst, params.objective, &nb);
    let constructed = evaluation(inst, &routes);
    let mut t = Tours::new(inst, params.objective, routes);
    descend(&mut t, &nb, None);
    let descended = evaluation(inst, &t.routes);
    let mut ils = Iterated::new(inst, params, t);
    let mut iterations = 0;
    while params.budget.iterations.is_none_or(|n| iterations < n)
        && params.budget.time.is_none_or(|d| watch.elapsed() < d)
    {
        ils.step(&nb);
        iterations += 1;
    }
    let routes = ils.best;
    Ok(SearchOutcome {
        evaluation: evaluation(inst, &routes),
        routes,
        constructed,
        descended,
        iterations,
        elapsed: started.elapsed(),
        clock_time: watch.elapsed(),
    })
}

/// The local search alone from given routes (which must be valid for the instance): the
/// result is never worse than the start in `objective`.
///
/// ```
/// use somkit_assign::routing::mtsp::{search, Metric, MtspInstance};
/// use somkit_assign::{routing::Objective, Point};
/// let pts: Vec<Point> = (0..12).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 2)?;
/// let start = vec![(1..6).collect::<Vec<_>>(), (6..12).collect()];
/// let before = inst.check(&start)?;
/// let (routes, after) = search::improve(&inst, Objective::TotalLength, start)?;
/// assert!(after.total <= before.total);
/// assert_eq!(inst.check(&routes)?, after);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn improve(
    inst: &MtspInstance,
    objective: Objective,
    routes: Vec<Vec<usize>>,
) -> Result<(Vec<Vec<usize>>, Evaluation)> {
    inst.check(&routes)?;
    let nb = Neighbours::new(inst, 10);
    let mut t = Tours::new(inst, objective, routes);
    descend(&mut t, &nb, None);
    let eval = evaluation(inst, &t.routes);
    Ok((t.routes, eval))
}

fn evaluation(inst: &MtspInstance, routes: &[Vec<usize>]) -> Evaluation {
    Evaluation::new(routes.iter().map(|r| inst.route_length(r)).collect())
}

/// Cities a ruin may look at around its seed, nearest first.
const RUIN_REACH: usize = 100;

/// The iterated search's state.
struct Iterated<'a> {
    params: &'a SearchParams,
    rng: ChaCha8Rng,
    near: Neighbours,
    current: Tours<'a>,
    current_value: f64,
    best: Vec<Vec<usize>>,
    best_cost: Cost,
    history: Vec<f64>,
    step: usize,
    removed: Vec<usize>,
    ruined: Vec<bool>,
}

impl<'a> Iterated<'a> {
    fn new(inst: &'a MtspInstance, params: &'a SearchParams, start: Tours<'a>) -> Self {
        let value = scalar(start.cost(), params.objective, inst.salesmen());
        Iterated {
            params,
            rng: ChaCha8Rng::seed_from_u64(params.seed),
            near: Neighbours::new(inst, RUIN_REACH),
            best: start.routes.clone(),
            best_cost: start.cost(),
            current_value: value,
            current: start,
            history: vec![value; params.history],
            step: 0,
            removed: Vec::new(),
            ruined: vec![false; inst.salesmen()],
        }
    }

    /// One ruin-and-recreate iteration with its acceptance decision.
    fn step(&mut self, nb: &Neighbours) {
        let mut cand = self.current.clone();
        self.ruin(&mut cand);
        let moved = self.recreate(&mut cand);
        descend(&mut cand, nb, Some(&moved));
        let cost = cand.cost();
        let value = scalar(cost, self.params.objective, cand.inst.salesmen());
        let slot = self.step % self.history.len();
        if value <= self.current_value || value <= self.history[slot] {
            self.current = cand;
            self.current_value = value;
            if cost.better_than(self.best_cost, self.params.objective) {
                self.best_cost = cost;
                self.best.clone_from(&self.current.routes);
            }
        }
        self.history[slot] = self.current_value;
        self.step += 1;
    }

    /// Removes strings of cities from the routes nearest a seed city.
    fn ruin(&mut self, t: &mut Tours) {
        let p = self.params;
        let inst = t.inst;
        let n = inst.num_cities();
        let mean_route = (n as f64 / inst.salesmen() as f64).max(1.0);
        let l_max = (p.max_string as f64).min(mean_route);
        let k_max = (4.0 * p.mean_removed as f64 / (1.0 + l_max) - 1.0).max(1.0);
        let strings = self.rng.random_range(1.0..k_max + 1.0).floor() as usize;
        let seed = if p.objective == Objective::MinMax && self.rng.random_bool(0.5) {
            let r = &t.routes[t.longest()];
            r[self.rng.random_range(0..r.len())]
        } else {
            self.rng.random_range(1..=n)
        };
        self.removed.clear();
        self.ruined.fill(false);
        let mut done = 0;
        for &c in std::iter::once(&seed).chain(self.near.of(seed)) {
            if done == strings {
                break;
            }
            let r = t.route_of[c];
            if r == usize::MAX || self.ruined[r] {
                continue;
            }
            // A ruin may take a route below its minimum size (never to empty): the
            // recreate fills the short routes first.
            let len = t.routes[r].len();
            let spare = len.saturating_sub(1);
            if spare == 0 {
                continue;
            }
            let cap = (l_max.min(spare as f64)).max(1.0);
            let l = (self.rng.random_range(1.0..cap + 1.0).floor() as usize).min(spare);
            let pc = t.pos_of[c];
            let lo = pc.saturating_sub(l - 1);
            let hi = pc.min(len - l);
            let start = self.rng.random_range(lo..=hi);
            for &x in &t.routes[r][start..start + l] {
                t.route_of[x] = usize::MAX;
            }
            self.removed.extend(t.routes[r].drain(start..start + l));
            t.refresh(r);
            self.ruined[r] = true;
            done += 1;
        }
    }

    /// Inserts the removed cities back, each at its best place; returns the cities to
    /// start the local search from.
    fn recreate(&mut self, t: &mut Tours) -> Vec<usize> {
        let inst = t.inst;
        match self.rng.random_range(0..7) {
            0..4 => {
                for i in (1..self.removed.len()).rev() {
                    let j = self.rng.random_range(0..=i);
                    self.removed.swap(i, j);
                }
            }
            4..6 => self
                .removed
                .sort_by(|&a, &b| inst.dist(0, b).total_cmp(&inst.dist(0, a)).then(a.cmp(&b))),
            _ => self
                .removed
                .sort_by(|&a, &b| inst.dist(0, a).total_cmp(&inst.dist(0, b)).then(a.cmp(&b))),
        }
        let removed = std::mem::take(&mut self.removed);
        let mut moved = Vec::with_capacity(3 * removed.len());
        // Cities the routes below the minimum size still need: once as many are left to
        // insert, they go only there.
        let mut deficit: usize = t
            .routes
            .iter()
            .map(|r| t.min_size.saturating_sub(r.len()))
            .sum();
        for (i, &c) in removed.iter().enumerate() {
            let (r, at) = self.best_place(t, c, removed.len() - i == deficit);
            if t.routes[r].len() < t.min_size {
                deficit -= 1;
            }
            t.routes[r].insert(at, c);
            t.refresh(r);
            moved.push(c);
            for x in [at.wrapping_sub(1), at + 1] {
                if let Some(&y) = t.routes[r].get(x) {
                    moved.push(y);
                }
            }
        }
        self.removed = removed;
        moved
    }

    /// The route and index where inserting `c` gives the best objective (with blinks);
    /// with `short_only`, among the routes below the minimum size.
    fn best_place(&mut self, t: &Tours, c: usize, short_only: bool) -> (usize, usize) {
        let obj = self.params.objective;
        let mut best: Option<((f64, f64), usize, usize)> = None;
        for r in 0..t.routes.len() {
            let len = t.routes[r].len();
            if len >= t.max_size || (short_only && len >= t.min_size) {
                continue;
            }
            let mut low = self.cheapest(t, r, c, true);
            if low.0.is_infinite() {
                low = self.cheapest(t, r, c, false);
            }
            let l = t.len[r] + low.0;
            let key = t.cost_with(r, l, r, l).key(obj);
            if best.is_none_or(|(k, _, _)| key < k) {
                best = Some((key, r, low.1));
            }
        }
        let (_, r, at) = best.expect("some route has room: the size bounds are feasible");
        (r, at)
    }
}

impl Iterated<'_> {
    /// The cheapest place for `c` in route `r`: (added length, index); with `blinks`, each
    /// place is skipped with probability 1 %.
    fn cheapest(&mut self, t: &Tours, r: usize, c: usize, blinks: bool) -> (f64, usize) {
        let mut prev = 0;
        let mut low = (f64::INFINITY, 0);
        for (i, &x) in t.routes[r].iter().chain(std::iter::once(&0)).enumerate() {
            if !(blinks && self.rng.random_bool(0.01)) {
                let add = t.d(prev, c) + t.d(c, x) - t.d(prev, x);
                if add < low.0 {
                    low = (add, i);
                }
            }
            prev = x;
        }
        low
    }
}

/// The value late acceptance compares.
fn scalar(c: Cost, objective: Objective, m: usize) -> f64 {
    match objective {
        Objective::MinMax => c.max + 1e-3 * c.total / m as f64,
        Objective::TotalLength => c.total,
    }
}

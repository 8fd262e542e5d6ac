//! The exact routing optimum of tiny problems, by enumeration.
//!
//! For every robot i and every set S of targets, the shortest open path from robot i
//! through S is found by the Held–Karp recursion over subsets (O(2^M·M²) per robot). Then
//! every way of giving each target j to `need(j)` distinct robots (barred pairs and the
//! assignment regime's one target per robot respected) is visited depth first; a branch
//! stops as soon as its partial objective cannot beat the best found (the shortest path
//! through a set never exceeds that through a larger set, by the triangle inequality).
//! Ties keep the first plan found, so the result is deterministic.

use crate::error::{AssignError, Result};
use crate::plan::{Plan, Problem, Regime};

use super::Objective;

/// Most targets the enumeration accepts (the subset tables grow as 2^M).
pub const MAX_TARGETS: usize = 12;

/// Most entries of the subset tables over all robots (K·2^M·M).
const TABLE_LIMIT: u128 = 1 << 24;

/// Default limit on the number of ways to give the targets to robots.
pub const DEFAULT_LIMIT: u128 = 10_000_000;

/// The optimum with its figures.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactRouting {
    /// An optimal plan.
    pub plan: Plan,
    /// Length of each route.
    pub lengths: Vec<f64>,
    /// Sum of the route lengths.
    pub total: f64,
    /// Longest route.
    pub max: f64,
}

/// Shortest open paths from one robot through every subset of the targets.
struct SubsetPaths {
    /// f[S]: shortest open path through S.
    best: Vec<f64>,
    /// g[S * m + l]: shortest path through S ending at l.
    end: Vec<f64>,
    /// The target before l on that path (`u8::MAX`: the robot).
    parent: Vec<u8>,
}

impl SubsetPaths {
    fn new(p: &Problem, i: usize) -> Self {
        let m = p.num_targets();
        let size = 1usize << m;
        let mut end = vec![f64::INFINITY; size * m];
        let mut parent = vec![u8::MAX; size * m];
        let mut best = vec![f64::INFINITY; size];
        best[0] = 0.0;
        for l in 0..m {
            end[(1 << l) * m + l] = p.robot_distance(i, l);
        }
        for s in 1..size {
            for l in (0..m).filter(|&l| s & (1 << l) != 0) {
                let rest = s & !(1 << l);
                if rest != 0 {
                    let mut b = f64::INFINITY;
                    let mut bq = u8::MAX;
                    for q in (0..m).filter(|&q| rest & (1 << q) != 0) {
                        let v = end[rest * m + q] + p.target_distance(q, l);
                        if v < b {
                            b = v;
                            bq = q as u8;
                        }
                    }
                    end[s * m + l] = b;
                    parent[s * m + l] = bq;
                }
                best[s] = best[s].min(end[s * m + l]);
            }
        }
        SubsetPaths { best, end, parent }
    }

    fn route(&self, s: usize, m: usize) -> Vec<usize> {
        if s == 0 {
            return Vec::new();
        }
        let mut l = (0..m)
            .filter(|&l| s & (1 << l) != 0)
            .find(|&l| self.end[s * m + l] == self.best[s])
            .expect("a non-empty set has an end");
        let mut set = s;
        let mut out = Vec::new();
        loop {
            out.push(l);
            let q = self.parent[set * m + l];
            set &= !(1 << l);
            if q == u8::MAX {
                break;
            }
            l = q as usize;
        }
        out.reverse();
        out
    }
}

/// The exact optimum for `objective`, or an error when the problem is too large: more than
/// [`MAX_TARGETS`] targets, subset tables over 2^24 entries (K·2^M·M), or more than `limit` ways to give the targets to robots
/// (counted before the search as Π_j C(robots allowed for j, need(j))).
///
/// ```
/// use somkit_assign::{generate::Generator, plan::Problem, routing::{self, exact, Objective}};
/// let p = Problem::from_instance(&Generator::new(2, 6).generate(3)?)?;
/// let best = exact::solve(&p, Objective::TotalLength, exact::DEFAULT_LIMIT)?;
/// let heur = routing::solve(&p, Objective::TotalLength)?;
/// assert!(best.total <= heur.total + 1e-9);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn solve(p: &Problem, objective: Objective, limit: u128) -> Result<ExactRouting> {
    let (k, m) = (p.num_robots(), p.num_targets());
    if m > MAX_TARGETS {
        return Err(AssignError::TooLargeForEnumeration {
            what: "the problem",
            size: format!("{m} targets"),
            limit: MAX_TARGETS as u128,
        });
    }
    let table = (k as u128) << m;
    if table * (m.max(1) as u128) > TABLE_LIMIT {
        return Err(AssignError::TooLargeForEnumeration {
            what: "the subset tables",
            size: format!(
                "{} entries ({k} robots, {m} targets)",
                table * m.max(1) as u128
            ),
            limit: TABLE_LIMIT,
        });
    }
    let allowed: Vec<Vec<usize>> = (0..m)
        .map(|j| (0..k).filter(|&i| p.may_serve(i, j)).collect())
        .collect();
    let mut count: u128 = 1;
    for (j, a) in allowed.iter().enumerate() {
        count = count.saturating_mul(binomial(a.len(), p.need(j)));
    }
    if count > limit {
        return Err(AssignError::TooLargeForEnumeration {
            what: "giving the targets to robots",
            size: format!("{count} ways"),
            limit,
        });
    }
    let paths: Vec<SubsetPaths> = (0..k).map(|i| SubsetPaths::new(p, i)).collect();
    let mut search = Search {
        p,
        objective,
        allowed: &allowed,
        paths: &paths,
        sets: vec![0usize; k],
        best_key: (f64::INFINITY, f64::INFINITY),
        best_sets: None,
        cap_one: p.regime() == Regime::Assignment,
    };
    search.target(0);
    let sets = search.best_sets.ok_or_else(|| AssignError::InvalidPlan {
        reason: "no way to give every target its robots".into(),
    })?;
    let plan = Plan::new(
        sets.iter()
            .enumerate()
            .map(|(i, &s)| paths[i].route(s, m))
            .collect(),
    );
    let lengths = plan.lengths(p);
    Ok(ExactRouting {
        total: lengths.iter().sum(),
        max: lengths.iter().copied().fold(0.0, f64::max),
        plan,
        lengths,
    })
}

fn binomial(n: usize, r: usize) -> u128 {
    if r > n {
        return 0;
    }
    let r = r.min(n - r);
    let mut c: u128 = 1;
    for t in 0..r {
        c = c.saturating_mul((n - t) as u128) / (t as u128 + 1);
    }
    c
}

struct Search<'a> {
    p: &'a Problem,
    objective: Objective,
    allowed: &'a [Vec<usize>],
    paths: &'a [SubsetPaths],
    sets: Vec<usize>,
    best_key: (f64, f64),
    best_sets: Option<Vec<usize>>,
    cap_one: bool,
}

impl Search<'_> {
    fn key(&self) -> (f64, f64) {
        let mut total = 0.0;
        let mut max = 0.0f64;
        for (i, &s) in self.sets.iter().enumerate() {
            let f = self.paths[i].best[s];
            total += f;
            max = max.max(f);
        }
        match self.objective {
            Objective::TotalLength => (total, 0.0),
            Objective::MinMax => (max, total),
        }
    }

    fn target(&mut self, j: usize) {
        let key = self.key();
        if key >= self.best_key {
            return;
        }
        if j == self.p.num_targets() {
            self.best_key = key;
            self.best_sets = Some(self.sets.clone());
            return;
        }
        self.choose(j, 0, self.p.need(j));
    }

    /// Gives target j to `left` more robots among `allowed[j][from..]`.
    fn choose(&mut self, j: usize, from: usize, left: usize) {
        if left == 0 {
            self.target(j + 1);
            return;
        }
        let cands = self.allowed[j].len();
        for c in from..cands {
            if cands - c < left {
                break;
            }
            let i = self.allowed[j][c];
            if self.cap_one && self.sets[i] != 0 {
                continue;
            }
            self.sets[i] |= 1 << j;
            self.choose(j, c + 1, left - 1);
            self.sets[i] &= !(1 << j);
        }
    }
}

//! The elastic tour: route first with a SOM, cluster second with an exact split.
//!
//! **Route.** One ring of M = ⌈ρ·N⌉ neurons (N nodes: the depot and the cities) in the
//! unit-box workspace, the SOM for the TSP of Angéniol, de La Croix Vaubois & Le Texier
//! (Neural Networks 1(4), 1988) and Somhom, Modares & Enkawa (J. Oper. Res. Soc. 48(9),
//! 1997) with a fixed number of neurons. The ring starts as a small circle around the
//! nodes' centroid, or, with [`TourParams::petals`] (what the methods use for min-max), is
//! held at the depot by m evenly spaced neurons, each petal between two of them starting
//! as a small circle through the depot. Every epoch presents every node (the depot too) in a new seeded order;
//! the nearest neuron wins, and it and its ring neighbours move,
//! y_j ← y_j + μ(t)·exp(−d_j²/G(t)²)·(x − y_j), d_j the lateral distance along the ring
//! (cut at 3G, each neuron once). G(t) falls geometrically from G0·M to G1 neurons and μ(t)
//! from μ0 to μ1 over the epochs. At the end every node goes to its nearest neuron, and the
//! nodes are read in the order of their neurons around the ring (nodes sharing a neuron in
//! the order of their projections on the ring's direction there).
//!
//! **Cluster.** The cyclic order of the cities is cut into m arcs, one route each, from
//! and back to the depot: exactly for the objective and the route-size bounds over the
//! rotations of the cycle (for min-max without bounds, over every rotation).
//!
//! With [`TourParams::spin`] each run turns the petals' start by a seeded angle, and
//! [`TourParams::runs`] keeps the best split of several seeded runs.
//!
//! The defaults were chosen on generated instances (uniform and clustered, 100–1,000
//! cities), none of the benchmarks'.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{bounding_box, SomRoutes};
use crate::point::Point;
use crate::routing::mtsp::error::{MtspError, Result};
use crate::routing::mtsp::instance::{Evaluation, MtspInstance};
use crate::routing::mtsp::split::split_cycle;
use crate::routing::Objective;

/// Parameters of the elastic tour.
#[derive(Debug, Clone, PartialEq)]
pub struct TourParams {
    /// Neurons per node ρ ≥ 1 (default 2.5).
    pub neurons_per_node: f64,
    /// Epochs (default 300).
    pub epochs: usize,
    /// Learning rate at the first epoch, μ0 ∈ (0, 1] (default 0.8).
    pub mu0: f64,
    /// Learning rate at the last epoch, μ1 ∈ (0, μ0] (default 0.2).
    pub mu1: f64,
    /// Neighbourhood width at the first epoch as a fraction of the neurons, G0 ∈ (0, 1]
    /// (default 0.1).
    pub g0: f64,
    /// Neighbourhood width at the last epoch in neurons, G1 > 0 (default 0.5).
    pub g1: f64,
    /// Whether the ring is pinned to the depot at m evenly spaced neurons, a flower of m
    /// petals that each start as a small circle through the depot (default false: one free
    /// ring that starts round the nodes' centroid).
    pub petals: bool,
    /// Weight β of the petals' balance (with [`TourParams::petals`]; default 0: none).
    /// Each epoch, every petal's length L_p along its neurons is compared with their mean
    /// L̄, and a city's distance to a neuron of petal p counts (1 + β·(L_p − L̄)/L̄) times
    /// (at least 0.1 times) in the choice of the winner, as in the rings' competition of
    /// Somhom, Modares & Enkawa (1999): long petals give cities away, short ones take them.
    pub balance: f64,
    /// Whether each run turns the petals' start (with [`TourParams::petals`]) by a
    /// seeded random angle, so that runs differ in more than their presentation order
    /// (default false: the first petal's centre at half a petal's angle).
    pub spin: bool,
    /// Independent runs, with seeds `seed`, `seed + 1`, …; the best split is kept
    /// (default 1).
    pub runs: usize,
    /// Seed of the presentation order.
    pub seed: u64,
}

impl Default for TourParams {
    fn default() -> Self {
        TourParams {
            neurons_per_node: 2.5,
            epochs: 300,
            mu0: 0.8,
            mu1: 0.2,
            g0: 0.1,
            g1: 0.5,
            petals: false,
            balance: 0.0,
            spin: false,
            runs: 1,
            seed: 0,
        }
    }
}

impl TourParams {
    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        let bad = |name, value: f64, reason| {
            Err(MtspError::InvalidParameter {
                name,
                value: value.to_string(),
                reason,
            })
        };
        if !(self.neurons_per_node.is_finite() && self.neurons_per_node >= 1.0) {
            return bad(
                "neurons_per_node",
                self.neurons_per_node,
                "must be at least 1",
            );
        }
        if self.epochs == 0 {
            return bad("epochs", 0.0, "at least one epoch is needed");
        }
        if !(self.mu0 > 0.0 && self.mu0 <= 1.0) {
            return bad("mu0", self.mu0, "must lie in (0, 1]");
        }
        if !(self.mu1 > 0.0 && self.mu1 <= self.mu0) {
            return bad("mu1", self.mu1, "must lie in (0, mu0]");
        }
        if !(self.g0 > 0.0 && self.g0 <= 1.0) {
            return bad("g0", self.g0, "must lie in (0, 1]");
        }
        if !(self.g1 > 0.0 && self.g1.is_finite()) {
            return bad("g1", self.g1, "must be positive");
        }
        if !(self.balance >= 0.0 && self.balance.is_finite()) {
            return bad("balance", self.balance, "must be finite and not negative");
        }
        if self.runs == 0 {
            return bad("runs", 0.0, "at least one run is needed");
        }
        Ok(())
    }
}

/// The elastic tour with `params`: the SOM's cyclic order cut into m routes for
/// `objective`.
///
/// ```
/// use somkit_assign::routing::mtsp::{som, Metric, MtspInstance, Objective};
/// use somkit_assign::Point;
/// let pts: Vec<Point> = (0..25).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 3)?;
/// let out = som::tour(&inst, Objective::MinMax, &som::TourParams::default())?;
/// assert_eq!(inst.check(&out.routes)?, out.evaluation);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn tour(inst: &MtspInstance, objective: Objective, params: &TourParams) -> Result<SomRoutes> {
    params.check()?;
    let mut best: Option<(Vec<Vec<usize>>, Evaluation)> = None;
    for run in 0..params.runs as u64 {
        let one = TourParams {
            seed: params.seed.wrapping_add(run),
            ..params.clone()
        };
        let order = tour_order(inst, &one)?;
        let routes = split_cycle(inst, objective, &order);
        let evaluation = Evaluation::new(routes.iter().map(|r| inst.route_length(r)).collect());
        let key = |e: &Evaluation| match objective {
            Objective::MinMax => (e.max, e.total),
            Objective::TotalLength => (e.total, e.max),
        };
        if best.as_ref().is_none_or(|(_, b)| key(&evaluation) < key(b)) {
            best = Some((routes, evaluation));
        }
    }
    let (routes, evaluation) = best.expect("at least one run");
    Ok(SomRoutes {
        routes,
        evaluation,
        repaired: 0,
        epochs: params.epochs * params.runs,
    })
}

/// The SOM's cyclic order of the cities (each once, depot left out), starting after the
/// depot: read as one route, a TSP tour through the depot and every city.
///
/// ```
/// use somkit_assign::routing::mtsp::{som, Metric, MtspInstance};
/// use somkit_assign::Point;
/// let square: Vec<Point> = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
///     .into_iter().map(Point::from).collect();
/// let inst = MtspInstance::new("square", square, Metric::Euclidean, 1)?;
/// let order = som::tour_order(&inst, &som::TourParams::default())?;
/// assert_eq!(inst.route_length(&order), 4.0);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn tour_order(inst: &MtspInstance, params: &TourParams) -> Result<Vec<usize>> {
    params.check()?;
    let pins = if params.petals { inst.salesmen() } else { 0 };
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let turn = if params.spin {
        rng.random_range(0.0..1.0)
    } else {
        0.5
    };
    let mut net = Ring::new(inst.points(), params.neurons_per_node, pins, turn);
    let mut order: Vec<usize> = (0..net.nodes.len()).collect();
    let size = net.w.len() as f64;
    let g_start = (params.g0 * size).max(params.g1);
    let last = (params.epochs - 1).max(1) as f64;
    for t in 0..params.epochs {
        let f = t as f64 / last;
        let g = g_start * (params.g1 / g_start).powf(f);
        let mu = params.mu0 * (params.mu1 / params.mu0).powf(f);
        order.shuffle(&mut rng);
        net.balance(params.balance);
        let kernel = Kernel::new(mu, g, net.w.len());
        for &c in &order {
            let x = net.nodes[c];
            let j = net.biased_winner(x);
            net.pull(j, x, &kernel);
        }
    }
    let cycle = net.order();
    let at = cycle
        .iter()
        .position(|&c| c == 0)
        .expect("the depot is a node");
    Ok(cycle[at + 1..]
        .iter()
        .chain(&cycle[..at])
        .copied()
        .collect())
}

/// One ring of neurons and the nodes, in the unit-box workspace.
struct Ring {
    nodes: Vec<Point>,
    w: Vec<Point>,
    /// Neurons held at the depot.
    pinned: Vec<bool>,
    /// The petal of every neuron (all 0 in a free ring).
    petal_of: Vec<usize>,
    /// Every petal's factor on the squared distance in the choice of the winner.
    bias: Vec<f64>,
    /// Every neuron's factor: its petal's.
    neuron_bias: Vec<f64>,
}

impl Ring {
    /// The ring of ⌈ρ·N⌉ neurons (N nodes, node 0 the depot), with `pins` neurons held at
    /// the depot (0: a free ring), the petals turned by `turn` of a petal's angle.
    fn new(points: &[Point], neurons_per_node: f64, pins: usize, turn: f64) -> Self {
        let (lo, hi) = bounding_box(points);
        let side = (hi.x - lo.x).max(hi.y - lo.y);
        let unit = if side > 0.0 { side } else { 1.0 };
        let nodes: Vec<Point> = points
            .iter()
            .map(|p| Point::new((p.x - lo.x) / unit, (p.y - lo.y) / unit))
            .collect();
        let k = nodes.len() as f64;
        let centre = Point::new(
            nodes.iter().map(|p| p.x).sum::<f64>() / k,
            nodes.iter().map(|p| p.y).sum::<f64>() / k,
        );
        let size = ((neurons_per_node * k).ceil() as usize)
            .max(3)
            .max(2 * pins);
        let mut pinned = vec![false; size];
        let w = if pins == 0 {
            let radius = 0.1;
            (0..size)
                .map(|j| {
                    let phi = std::f64::consts::TAU * j as f64 / size as f64;
                    Point::new(centre.x + radius * phi.cos(), centre.y + radius * phi.sin())
                })
                .collect()
        } else {
            petal_start(nodes[0], size, pins, turn, &mut pinned)
        };
        let petals = pins.max(1);
        let mut petal_of = vec![0; size];
        let mut p = 0;
        for (j, slot) in petal_of.iter_mut().enumerate() {
            if pins > 0 && j > 0 && pinned[j] {
                p += 1;
            }
            *slot = p;
        }
        Ring {
            nodes,
            w,
            pinned,
            petal_of,
            bias: vec![1.0; petals],
            neuron_bias: vec![1.0; size],
        }
    }

    /// Sets every petal's bias from the petals' lengths with weight `beta` (0: none).
    fn balance(&mut self, beta: f64) {
        if beta == 0.0 || self.bias.len() < 2 {
            return;
        }
        let n = self.w.len();
        let mut len = vec![0.0; self.bias.len()];
        for j in 0..n {
            len[self.petal_of[j]] += self.w[j].distance(self.w[(j + 1) % n]);
        }
        let mean = len.iter().sum::<f64>() / len.len() as f64;
        if mean <= 0.0 {
            return;
        }
        for (b, l) in self.bias.iter_mut().zip(&len) {
            let f = (1.0 + beta * (l - mean) / mean).max(0.1);
            *b = f * f;
        }
        for (nb, &p) in self.neuron_bias.iter_mut().zip(&self.petal_of) {
            *nb = self.bias[p];
        }
    }

    /// The neuron nearest x with every petal's bias on the squared distance (ties: the
    /// lowest index).
    fn biased_winner(&self, x: Point) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (j, (y, b)) in self.w.iter().zip(&self.neuron_bias).enumerate() {
            let d = y.distance_squared(x) * b;
            if d < best.0 {
                best = (d, j);
            }
        }
        best.1
    }

    /// The nearest neuron to x (ties: the lowest index).
    fn winner(&self, x: Point) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (j, y) in self.w.iter().enumerate() {
            let d = y.distance_squared(x);
            if d < best.0 {
                best = (d, j);
            }
        }
        best.1
    }

    /// Moves neuron j and its ring neighbours towards x by the kernel's factors.
    fn pull(&mut self, j: usize, x: Point, kernel: &Kernel) {
        let n = self.w.len();
        let reach = kernel.factors.len() - 1;
        let mut q = (j + n - reach) % n;
        for off in 0..=2 * reach {
            if !self.pinned[q] {
                let f = kernel.factors[off.abs_diff(reach)];
                let y = &mut self.w[q];
                y.x += f * (x.x - y.x);
                y.y += f * (x.y - y.y);
            }
            q += 1;
            if q == n {
                q = 0;
            }
        }
    }

    /// Every node in the order of its nearest neuron around the ring.
    fn order(&self) -> Vec<usize> {
        let n = self.w.len();
        let mut keyed: Vec<(usize, f64, usize)> = self
            .nodes
            .iter()
            .enumerate()
            .map(|(c, &x)| {
                let j = self.winner(x);
                let (prev, next) = (self.w[(j + n - 1) % n], self.w[(j + 1) % n]);
                let along = (x.x - self.w[j].x) * (next.x - prev.x)
                    + (x.y - self.w[j].y) * (next.y - prev.y);
                (j, along, c)
            })
            .collect();
        keyed.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)).then(a.2.cmp(&b.2)));
        keyed.into_iter().map(|(_, _, c)| c).collect()
    }
}

/// One epoch's neighbourhood: μ·exp(−d²/G²) for the lateral distances d = 0, 1, …, cut
/// at 3G (and at half the ring, so that each neuron moves once).
struct Kernel {
    factors: Vec<f64>,
}

impl Kernel {
    fn new(mu: f64, g: f64, neurons: usize) -> Self {
        let reach = ((3.0 * g).ceil() as usize).min((neurons - 1) / 2);
        let inv_g2 = 1.0 / (g * g);
        let factors = (0..=reach)
            .map(|d| mu * (-((d * d) as f64) * inv_g2).exp())
            .collect();
        Kernel { factors }
    }
}

/// The flower's start: `pins` neurons at the depot, evenly spaced round a ring of `size`,
/// each petal between two of them a small circle through the depot, the petals' centres
/// spread evenly round it, the first at `turn` of a petal's angle.
fn petal_start(
    depot: Point,
    size: usize,
    pins: usize,
    turn: f64,
    pinned: &mut [bool],
) -> Vec<Point> {
    let radius = 0.05;
    let pin = |p: usize| p * size / pins;
    let mut w = Vec::with_capacity(size);
    for p in 0..pins {
        let (from, to) = (pin(p), pin(p + 1));
        let theta = std::f64::consts::TAU * (p as f64 + turn) / pins as f64;
        let centre = Point::new(
            depot.x + radius * theta.cos(),
            depot.y + radius * theta.sin(),
        );
        pinned[from] = true;
        for j in from..to {
            let u = (j - from) as f64 / (to - from) as f64;
            let phi = theta + std::f64::consts::PI + std::f64::consts::TAU * u;
            w.push(if j == from {
                depot
            } else {
                Point::new(centre.x + radius * phi.cos(), centre.y + radius * phi.sin())
            });
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    /// The pull with the epoch's kernel moves exactly the neurons, by exactly the factors,
    /// of the direct formula μ·exp(−d²/G²) over the lateral offsets −R..=R.
    #[test]
    fn pull_matches_the_formula() {
        let mut r = ChaCha8Rng::seed_from_u64(21);
        for case in 0..30 {
            let n = r.random_range(2..40);
            let pts: Vec<Point> = (0..n)
                .map(|_| Point::new(r.random_range(0.0..10.0), r.random_range(0.0..10.0)))
                .collect();
            let pins = [0, 1, 3][case % 3].min(n);
            let mut net = Ring::new(&pts, r.random_range(1.0..3.0), pins, 0.5);
            let (mu, g) = (r.random_range(0.05..1.0), r.random_range(0.3..30.0));
            let size = net.w.len() as isize;
            let kernel = Kernel::new(mu, g, net.w.len());
            for _ in 0..5 {
                let j = r.random_range(0..net.w.len());
                let x = Point::new(r.random_range(0.0..1.0), r.random_range(0.0..1.0));
                let mut expected = net.w.clone();
                let reach = ((3.0 * g).ceil() as isize).min((size - 1) / 2);
                for off in -reach..=reach {
                    let q = (j as isize + off).rem_euclid(size) as usize;
                    if net.pinned[q] {
                        continue;
                    }
                    let f = mu * (-((off * off) as f64) / (g * g)).exp();
                    let y = &mut expected[q];
                    y.x += f * (x.x - y.x);
                    y.y += f * (x.y - y.y);
                }
                net.pull(j, x, &kernel);
                for (a, b) in net.w.iter().zip(&expected) {
                    assert!(a.distance(*b) <= 1e-12, "case {case}: {a:?} vs {b:?}");
                }
            }
        }
    }
}

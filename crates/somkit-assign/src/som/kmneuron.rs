//! The K·M-neuron SOM of Zhu & Yang (IEEE Trans. Neural Networks 17(5), 2006), with
//! workload balance.
//!
//! The output layer has K groups of M neurons, one group per robot; every neuron of group
//! k starts at robot k's position. Every epoch t presents the targets in a new random
//! order. For target T the winner minimises
//!
//! |T − R_km|·(1 + γ·P_k),  P_k = (L_k − V)/(1 + V),
//!
//! over the neurons that may win (see *inhibition* below), where L_k is the length of the
//! path group k has been given so far in this epoch and V the mean of the L_k. Equal costs
//! (neurons snapped onto the same target cost 0 each) go to the group whose robot is
//! nearest the target, then to the lower index. γ is
//! [`KmNeuronParams::workload`] (1 in the paper; 0 switches the balance off). Note that
//! 1 + P_k = (1 + L_k)/(1 + V): with γ = 1 the winner is the neuron minimising
//! |T − R_km|·(1 + L_k), V only scales every candidate alike. The winner and its
//! neighbours — the neurons within radius r of the winner's weights that have not won yet
//! in this epoch — move exactly as in the K-neuron model ([`super::kneuron`]):
//! R ← T if |T − R| < η·D_min, else R ← R + β·f(d)·(T − R), f(d) = exp(−d²/G(t)²),
//! G(t) = (1 − α)^t·G0. The run stops when no weight moved more than ε in an epoch, or
//! after `max_epochs`.
//!
//! **Paths.** When group k wins target j, j is put into group k's path at its cheapest
//! place (the path starts at the robot and is open: no return); L_k is that path's length.
//! The plan is the set of paths of the last epoch, so it is always feasible; with
//! [`KmNeuronParams::refine_order`] each path's order is then improved by 2-opt and moves
//! within the path ([`crate::routing::improve_order`]), which leaves who serves what
//! unchanged.
//!
//! **Demands and inhibition.** A target j with need n_j (its demand, or what is left of it)
//! is presented n_j times per epoch. A neuron that has won in this epoch cannot win again
//! in it; a group that has won j in this epoch cannot win j again in it, so j's n_j winners
//! lie in n_j distinct groups: n_j distinct robots. In the assignment regime
//! ([`Regime::Assignment`](crate::plan::Regime::Assignment)) a group that has won once is inhibited for the rest of the
//! epoch (each robot one target, the others idle); in the routing regime a group may win
//! several targets, which is how K < M is handled. Robots barred from a target (they have
//! served it already) have their group inhibited for it. With these rules a neuron that may
//! win always exists while the problem is feasible, so no winner is ever made up.
//!
//! **Dynamic use.** A [`Network`] keeps the weights between calls: the groups of robots
//! no longer in the problem leave the network (a robot that broke down loses its neurons),
//! a new robot gets a fresh group at its position, and every group is given or relieved of
//! neurons to have M (the neurons farthest from every target leave first). Targets are fed
//! at their current positions, so a moving target pulls the neurons that sit on it along.
//! The workspace unit is fixed on the network's first call, and the neighbourhood keeps
//! shrinking across calls: t in G(t) counts every epoch the network has trained, so a
//! settled network is not stirred up again by a wide neighbourhood at the next call.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::kneuron::{positive_min_separation, Scaling};
use crate::error::{AssignError, Result};
use crate::instance::Instance;
use crate::plan::{Plan, Problem};
use crate::point::Point;
use crate::routing::{best_insertion, improve_order};

/// Parameters of the K·M-neuron SOM.
///
/// The shared parameters default as in the K-neuron model ([`super::KNeuronParams`]), from
/// the ranges of Zhu & Yang (2006): β = 0.05, α = 0.05, G0 = 10, r = 0.1, η = 0.1, in a
/// 1 × 1 workspace; the workload weight γ is the paper's 1.
///
/// ```
/// use somkit_assign::som::{KmNeuronParams, KmNeuronSom};
/// use somkit_assign::{generate::Generator, plan::Problem};
/// let inst = Generator::new(3, 12).generate(5)?;
/// let out = KmNeuronSom::new(KmNeuronParams::default())?.solve(&inst)?;
/// out.plan.check(&Problem::from_instance(&inst)?)?;
/// assert_eq!(out.plan.routes().iter().map(Vec::len).sum::<usize>(), 12);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct KmNeuronParams {
    /// Learning rate β (default 0.05; the papers use β ∈ [0.05, 0.1]).
    pub beta: f64,
    /// Decay α of the neighbourhood width G(t) = (1 − α)^t·G0 (default 0.05).
    pub alpha: f64,
    /// Initial neighbourhood width G0 (default 10).
    pub g0: f64,
    /// Neighbourhood cut-off radius r between weights (default 0.1; the papers: r ≤ 0.4).
    pub radius: f64,
    /// Snapping factor η (default 0.1; the papers require η < 0.5).
    pub eta: f64,
    /// Weight γ ∈ [0, 1] of the workload term P in the winner's cost (default 1, the
    /// paper's; 0 ignores the workload).
    pub workload: f64,
    /// Stop when no weight moved more than ε in an epoch (default `Some(1e-6)`, workspace
    /// units); `None` runs exactly `max_epochs` epochs.
    pub epsilon: Option<f64>,
    /// Maximum number of epochs (default 1000).
    pub max_epochs: usize,
    /// Coordinate scaling (default [`Scaling::UnitBox`]).
    pub scaling: Scaling,
    /// Seed of the presentation order.
    pub seed: u64,
    /// Improve the order of visits within each path after the run (default true).
    pub refine_order: bool,
}

impl Default for KmNeuronParams {
    fn default() -> Self {
        KmNeuronParams {
            beta: 0.05,
            alpha: 0.05,
            g0: 10.0,
            radius: 0.1,
            eta: 0.1,
            workload: 1.0,
            epsilon: Some(1e-6),
            max_epochs: 1000,
            scaling: Scaling::UnitBox,
            seed: 0,
            refine_order: true,
        }
    }
}

impl KmNeuronParams {
    /// The same parameters with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        check_shared_dynamics!(self)?;
        if !(self.workload >= 0.0 && self.workload <= 1.0) {
            return Err(AssignError::InvalidParameter {
                name: "workload",
                value: self.workload.to_string(),
                reason: "must lie in [0, 1]",
            });
        }
        Ok(())
    }
}

/// The neurons of a K·M-neuron SOM, kept between calls for dynamic use.
///
/// ```
/// use somkit_assign::som::{KmNeuronParams, KmNeuronSom, Network};
/// use somkit_assign::{plan::{Problem, Regime}, Point};
/// let som = KmNeuronSom::new(KmNeuronParams::default())?;
/// let mut net = Network::new();
/// let robots = vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
/// let p = Problem::new(robots, vec![Point::new(0.5, 1.0)], vec![1], Regime::Assignment)?;
/// som.plan(&p, &mut net)?;
/// assert_eq!(net.num_groups(), 2);
/// net.remove_robot(1); // robot 1 broke down: its neurons leave
/// assert_eq!(net.num_groups(), 1);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Network {
    unit: Option<f64>,
    /// Epochs trained so far, over all calls: t of G(t).
    age: usize,
    groups: Vec<Group>,
}

#[derive(Debug, Clone, PartialEq)]
struct Group {
    robot: usize,
    /// Weights in the caller's coordinates.
    weights: Vec<Point>,
}

impl Network {
    /// An empty network; groups are made on the first call.
    pub fn new() -> Self {
        Network::default()
    }

    /// Number of groups (robots) in the network.
    pub fn num_groups(&self) -> usize {
        self.groups.len()
    }

    /// The weights of robot `id`'s group, if it has one.
    pub fn weights(&self, id: usize) -> Option<&[Point]> {
        self.groups
            .iter()
            .find(|g| g.robot == id)
            .map(|g| g.weights.as_slice())
    }

    /// Removes robot `id`'s group: its neurons leave the network.
    pub fn remove_robot(&mut self, id: usize) {
        self.groups.retain(|g| g.robot != id);
    }

    /// The workspace unit fixed on the first call (`None` before it).
    pub fn unit(&self) -> Option<f64> {
        self.unit
    }

    /// Epochs trained so far over all calls: the t of the neighbourhood width G(t).
    pub fn age(&self) -> usize {
        self.age
    }

    /// Makes the groups match the problem's robots, each with M neurons.
    fn sync(&mut self, p: &Problem) {
        let m = p.num_targets();
        let mut old = std::mem::take(&mut self.groups);
        for (i, &id) in p.robot_ids().iter().enumerate() {
            let at = p.robots()[i];
            let mut g = match old.iter().position(|g| g.robot == id) {
                Some(q) => old.swap_remove(q),
                None => Group {
                    robot: id,
                    weights: Vec::new(),
                },
            };
            if g.weights.len() > m {
                let far = |w: &Point| {
                    p.targets()
                        .iter()
                        .map(|t| t.distance_squared(*w))
                        .fold(f64::INFINITY, f64::min)
                };
                g.weights.sort_by(|a, b| far(a).total_cmp(&far(b)));
                g.weights.truncate(m);
            }
            g.weights.resize(m, at);
            self.groups.push(g);
        }
    }
}

/// The result of a K·M-neuron SOM run: always a feasible plan.
#[derive(Debug, Clone, PartialEq)]
pub struct KmOutcome {
    /// The paths of the last epoch (order refined when asked).
    pub plan: Plan,
    /// Length of each robot's path, in the problem's coordinates.
    pub lengths: Vec<f64>,
    /// Sum of the path lengths.
    pub total: f64,
    /// Longest path.
    pub max: f64,
    /// Epochs run.
    pub epochs: usize,
    /// Whether no weight moved more than ε in the last epoch.
    pub converged: bool,
    /// Whether every winner of the last epoch sat on its target at its end.
    pub on_targets: bool,
}

/// Work-unit tolerance under which a neuron counts as on a target.
const ON_TARGET: f64 = 1e-9;

/// A checked K·M-neuron SOM solver.
#[derive(Debug, Clone, PartialEq)]
pub struct KmNeuronSom {
    params: KmNeuronParams,
}

impl KmNeuronSom {
    /// A solver with checked parameters.
    pub fn new(params: KmNeuronParams) -> Result<Self> {
        params.check()?;
        Ok(KmNeuronSom { params })
    }

    /// The parameters.
    pub fn params(&self) -> &KmNeuronParams {
        &self.params
    }

    /// Plans a static instance with a fresh network, in the regime
    /// [`Problem::from_instance`] picks (routing when K < Σ n_j).
    pub fn solve(&self, inst: &Instance) -> Result<KmOutcome> {
        self.plan(&Problem::from_instance(inst)?, &mut Network::new())
    }

    /// Plans a problem, starting from (and updating) the network's weights.
    pub fn plan(&self, p: &Problem, net: &mut Network) -> Result<KmOutcome> {
        let prm = &self.params;
        let (k, m) = (p.num_robots(), p.num_targets());
        net.sync(p);
        let unit = *net
            .unit
            .get_or_insert_with(|| workspace_unit(p, prm.scaling));
        if m == 0 {
            return Ok(KmOutcome {
                plan: Plan::empty(k),
                lengths: vec![0.0; k],
                total: 0.0,
                max: 0.0,
                epochs: 0,
                converged: true,
                on_targets: true,
            });
        }
        let to_work = |q: Point| Point::new(q.x / unit, q.y / unit);
        let targets: Vec<Point> = p.targets().iter().map(|&q| to_work(q)).collect();
        let starts: Vec<Point> = p.robots().iter().map(|&q| to_work(q)).collect();
        let mut w: Vec<Point> = net
            .groups
            .iter()
            .flat_map(|g| g.weights.iter().map(|&q| to_work(q)))
            .collect();
        let d_min = positive_min_separation(&targets).unwrap_or(1.0);
        let snap2 = (prm.eta * d_min).powi(2);
        let r2 = prm.radius * prm.radius;
        let cap = p.regime().route_capacity();

        let mut order: Vec<usize> = (0..m)
            .flat_map(|j| std::iter::repeat_n(j, p.need(j)))
            .collect();
        let mut rng = ChaCha8Rng::seed_from_u64(prm.seed);
        let mut won = vec![false; k * m];
        let mut wins = vec![0usize; k];
        let mut has = vec![false; k * m];
        let mut routes: Vec<Vec<usize>> = vec![Vec::new(); k];
        let mut lens = vec![0.0f64; k];
        let mut winners: Vec<(usize, usize)> = Vec::with_capacity(order.len());
        let mut start = w.clone();
        let mut g = prm.g0 * (1.0 - prm.alpha).powi(net.age.min(i32::MAX as usize) as i32);
        let mut epochs = 0;
        let mut converged = false;
        for _ in 0..prm.max_epochs {
            order.shuffle(&mut rng);
            won.fill(false);
            wins.fill(0);
            for gi in 0..k {
                for j in 0..m {
                    has[gi * m + j] = !p.may_serve(gi, j);
                }
            }
            routes.iter_mut().for_each(Vec::clear);
            lens.fill(0.0);
            let mut sum_l = 0.0;
            winners.clear();
            start.copy_from_slice(&w);
            let inv_g2 = 1.0 / (g * g).max(f64::MIN_POSITIVE);
            for &j in &order {
                let t = targets[j];
                let v = sum_l / k as f64;
                let mut winner = usize::MAX;
                let mut best = (f64::INFINITY, f64::INFINITY);
                for gi in 0..k {
                    if has[gi * m + j] || wins[gi] >= cap {
                        continue;
                    }
                    let factor = 1.0 + prm.workload * (lens[gi] - v) / (1.0 + v);
                    let robot = starts[gi].distance_squared(t);
                    for n in gi * m..(gi + 1) * m {
                        if won[n] {
                            continue;
                        }
                        let c = (w[n].distance(t) * factor, robot);
                        if c < best {
                            best = c;
                            winner = n;
                        }
                    }
                }
                if winner == usize::MAX {
                    return Err(AssignError::InvalidPlan {
                        reason: format!("no neuron may win target {j}"),
                    });
                }
                let gw = winner / m;
                let (delta, pos) = best_insertion(&targets, starts[gw], &routes[gw], t);
                routes[gw].insert(pos, j);
                lens[gw] += delta;
                sum_l += delta;
                let rw = w[winner];
                for (wn, &done) in w.iter_mut().zip(&won) {
                    let d2 = wn.distance_squared(rw);
                    if !done && (d2 < r2 || d2 == 0.0) {
                        if wn.distance_squared(t) < snap2 {
                            *wn = t;
                        } else {
                            let f = if d2 == 0.0 { 1.0 } else { (-d2 * inv_g2).exp() };
                            let step = prm.beta * f;
                            wn.x += step * (t.x - wn.x);
                            wn.y += step * (t.y - wn.y);
                        }
                    }
                }
                won[winner] = true;
                wins[gw] += 1;
                has[gw * m + j] = true;
                winners.push((winner, j));
            }
            epochs += 1;
            net.age += 1;
            g *= 1.0 - prm.alpha;
            let moved = w
                .iter()
                .zip(&start)
                .map(|(a, b)| a.distance_squared(*b))
                .fold(0.0, f64::max)
                .sqrt();
            if let Some(eps) = prm.epsilon {
                if moved <= eps {
                    converged = true;
                    break;
                }
            }
        }
        let on_targets = winners
            .iter()
            .all(|&(n, j)| w[n].distance(targets[j]) <= ON_TARGET);
        for (gi, grp) in net.groups.iter_mut().enumerate() {
            for (q, wq) in grp.weights.iter_mut().zip(&w[gi * m..(gi + 1) * m]) {
                *q = Point::new(wq.x * unit, wq.y * unit);
            }
        }
        let mut plan = Plan::new(routes);
        if prm.refine_order {
            plan = improve_order(p, plan)?.0;
        }
        let lengths = plan.lengths(p);
        Ok(KmOutcome {
            total: lengths.iter().sum(),
            max: lengths.iter().copied().fold(0.0, f64::max),
            plan,
            lengths,
            epochs,
            converged,
            on_targets,
        })
    }
}

/// The larger side of the problem's bounding box (1 when it is a point, or with raw
/// coordinates).
fn workspace_unit(p: &Problem, scaling: Scaling) -> f64 {
    match scaling {
        Scaling::Raw => 1.0,
        Scaling::UnitBox => {
            let (lo, hi) = p.bounding_box();
            let side = (hi.x - lo.x).max(hi.y - lo.y);
            if side > 0.0 && side.is_finite() {
                side
            } else {
                1.0
            }
        }
    }
}

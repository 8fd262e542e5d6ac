//! The K-neuron SOM of Zhu & Yang (Int. J. Robotics and Automation 21(2), 2006).
//!
//! Two inputs (a target's x, y) and K output neurons whose weights start at the robots'
//! positions. Every epoch t presents the targets in a new random order (target j n_j times
//! with demands). For target T the winner is the nearest neuron that has not won yet in
//! this epoch (inhibition). The winner and its neighbours — the neurons whose weights lie
//! within the cut-off radius r of the winner's weights, at distance d, and that have not won
//! yet in this epoch (the inhibition applies to learning too, so that two neurons on one
//! spot can separate) — move:
//! R ← T if |T − R| < η·D_min, else R ← R + β·f(d)·(T − R), with f(d) = exp(−d²/G(t)²)
//! and G(t) = (1 − α)^t·G0; D_min is the smallest distance between two targets. The run
//! stops when no weight moved more than ε in an epoch, or after the maximum number of
//! epochs. The weights after each epoch are the robots' trajectories.
//!
//! The papers work in a 1 × 1 workspace; with [`Scaling::UnitBox`] (the default) all
//! distances are divided by the larger side of the instance's bounding box, so r, ε and the
//! width G are in those units. After the dynamics, the completion shared by the SOM
//! solvers (see [`super`]) makes the result feasible and reports whether it had to.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{finish, SomOutcome};
use crate::error::Result;
use crate::instance::Instance;
use crate::point::Point;

/// How instance coordinates map to the papers' 1 × 1 workspace.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scaling {
    /// Divide every distance by the larger side of the bounding box of robots and targets
    /// (default).
    UnitBox,
    /// Use the coordinates as they are (right for instances already in the unit square).
    Raw,
}

impl Scaling {
    /// The length of one work unit for points in the box `(lo, hi)`.
    pub(crate) fn unit(self, (lo, hi): (Point, Point)) -> f64 {
        let side = (hi.x - lo.x).max(hi.y - lo.y);
        match self {
            Scaling::UnitBox if side > 0.0 => side,
            _ => 1.0,
        }
    }
}

/// Parameters of the K-neuron SOM.
///
/// Defaults follow the ranges given by Zhu & Yang (2006): G0 = 10, α ∈ [0.01, 0.05],
/// r ≤ 0.4, η < 0.5, β ∈ [0.05, 0.1], in a 1 × 1 workspace. Inside those ranges the
/// values were picked by the grid search of `examples/tune_kneuron.rs` on 200 seeded 7 × 7
/// instances (seeds from 1,000,000, disjoint from the README table's): a wide
/// neighbourhood (r = 0.4) pulls the robots together and costs about 13 % more than
/// r = 0.1.
///
/// ```
/// use somkit_assign::som::{KNeuronParams, KNeuronSom};
/// use somkit_assign::generate::Generator;
/// let inst = Generator::new(7, 7).generate(3)?;
/// let out = KNeuronSom::new(KNeuronParams::default())?.solve(&inst)?;
/// assert!(out.assignment.is_feasible(&inst));
/// assert!(out.travelled + 1e-12 >= out.cost);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct KNeuronParams {
    /// Learning rate β (default 0.05; the papers use β ∈ [0.05, 0.1]).
    pub beta: f64,
    /// Decay α of the neighbourhood width G(t) = (1 − α)^t·G0 (default 0.05; the papers use
    /// α ∈ [0.01, 0.05]).
    pub alpha: f64,
    /// Initial neighbourhood width G0 (default 10, as in the papers).
    pub g0: f64,
    /// Neighbourhood cut-off radius r between weights (default 0.1; the papers ask for
    /// r ≤ 0.4).
    pub radius: f64,
    /// Snapping factor η: a neuron closer than η·D_min to the presented target jumps onto
    /// it (default 0.1; the papers require η < 0.5 so that snapping zones do not overlap).
    pub eta: f64,
    /// Stop when no weight moved more than ε in an epoch (default `Some(1e-6)`, workspace
    /// units); `None` runs exactly `max_epochs` epochs.
    pub epsilon: Option<f64>,
    /// Maximum number of epochs (default 1000).
    pub max_epochs: usize,
    /// Coordinate scaling (default [`Scaling::UnitBox`]).
    pub scaling: Scaling,
    /// Seed of the presentation order.
    pub seed: u64,
    /// Keep the position after every epoch (default true); off keeps start and end only.
    pub record_trajectories: bool,
}

impl Default for KNeuronParams {
    fn default() -> Self {
        KNeuronParams {
            beta: 0.05,
            alpha: 0.05,
            g0: 10.0,
            radius: 0.1,
            eta: 0.1,
            epsilon: Some(1e-6),
            max_epochs: 1000,
            scaling: Scaling::UnitBox,
            seed: 0,
            record_trajectories: true,
        }
    }
}

impl KNeuronParams {
    /// The setting of the code of the course report (see the workspace README), so that its
    /// results can be compared: β = 0.5, α = 0.05, G0 = 10, r = 0.4, a fixed 8 epochs, no
    /// snapping (η = 0), raw coordinates. Its neighbourhood uses the papers' G(t)² (the
    /// report's formula drops the square), and the outcome is completed to a feasible one
    /// like every other run.
    pub fn report_preset() -> Self {
        KNeuronParams {
            beta: 0.5,
            alpha: 0.05,
            g0: 10.0,
            radius: 0.4,
            eta: 0.0,
            epsilon: None,
            max_epochs: 8,
            scaling: Scaling::Raw,
            seed: 0,
            record_trajectories: true,
        }
    }

    /// The same parameters with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        check_shared_dynamics!(self)
    }
}

/// A checked K-neuron SOM solver.
#[derive(Debug, Clone, PartialEq)]
pub struct KNeuronSom {
    params: KNeuronParams,
}

impl KNeuronSom {
    /// A solver with checked parameters.
    pub fn new(params: KNeuronParams) -> Result<Self> {
        params.check()?;
        Ok(KNeuronSom { params })
    }

    /// The parameters.
    pub fn params(&self) -> &KNeuronParams {
        &self.params
    }

    /// Runs the SOM on an instance (K ≥ M, demands allowed) and returns a feasible outcome.
    pub fn solve(&self, inst: &Instance) -> Result<SomOutcome> {
        inst.check_cover()?;
        let p = &self.params;
        let unit = p.scaling.unit(inst.bounding_box());
        let order: Vec<usize> = (0..inst.num_targets())
            .flat_map(|j| std::iter::repeat_n(j, inst.demand(j)))
            .collect();
        let run = dynamics(p, inst.robots(), inst.targets(), order, unit, &|_, _| true);
        finish(inst, run.trajectories, unit, run.epochs, run.converged)
    }
}

/// Where the SOM's dynamics stopped.
pub(crate) struct Dynamics {
    /// Per robot, its start and its position after every epoch (original units; start and
    /// end only when recording is off).
    pub trajectories: Vec<Vec<Point>>,
    /// Epochs run.
    pub epochs: usize,
    /// Whether no weight moved more than ε in the last epoch.
    pub converged: bool,
}

/// Runs the epochs of the K-neuron SOM: `order` lists the presentations of one epoch
/// (target indices, shuffled anew every epoch) and `eligible(robot, target)` says which
/// neurons may win or learn a target (every one for the plain SOM; the qualified robots
/// for the role SOM). A presentation without a free eligible neuron is skipped.
pub(crate) fn dynamics(
    p: &KNeuronParams,
    robots: &[Point],
    targets: &[Point],
    mut order: Vec<usize>,
    unit: f64,
    eligible: &dyn Fn(usize, usize) -> bool,
) -> Dynamics {
    let to_work = |q: Point| Point::new(q.x / unit, q.y / unit);
    let targets: Vec<Point> = targets.iter().map(|&q| to_work(q)).collect();
    let mut weights: Vec<Point> = robots.iter().map(|&q| to_work(q)).collect();
    let k = weights.len();
    // Smallest positive target separation; the workspace size when there is none.
    let d_min = positive_min_separation(&targets).unwrap_or(1.0);
    let snap2 = (p.eta * d_min).powi(2);
    let r2 = p.radius * p.radius;

    let mut rng = ChaCha8Rng::seed_from_u64(p.seed);
    let mut trajectories: Vec<Vec<Point>> = robots.iter().map(|&q| vec![q]).collect();
    let mut won = vec![false; k];
    let mut start = weights.clone();
    let mut g = p.g0;
    let mut epochs = 0;
    let mut converged = false;
    for _ in 0..p.max_epochs {
        order.shuffle(&mut rng);
        won.fill(false);
        start.copy_from_slice(&weights);
        let inv_g2 = 1.0 / (g * g);
        for &j in &order {
            let t = targets[j];
            let mut winner = usize::MAX;
            let mut best = f64::INFINITY;
            for (i, w) in weights.iter().enumerate() {
                let d = w.distance_squared(t);
                if d < best && !won[i] && eligible(i, j) {
                    best = d;
                    winner = i;
                }
            }
            if winner == usize::MAX {
                continue;
            }
            let rw = weights[winner];
            for (i, (w, &done)) in weights.iter_mut().zip(&won).enumerate() {
                let d2 = w.distance_squared(rw);
                if !done && (d2 < r2 || d2 == 0.0) && eligible(i, j) {
                    if w.distance_squared(t) < snap2 {
                        *w = t;
                    } else {
                        let step = p.beta * (-d2 * inv_g2).exp();
                        w.x += step * (t.x - w.x);
                        w.y += step * (t.y - w.y);
                    }
                }
            }
            won[winner] = true;
        }
        epochs += 1;
        g *= 1.0 - p.alpha;
        let moved = weights
            .iter()
            .zip(&start)
            .map(|(a, b)| a.distance_squared(*b))
            .fold(0.0, f64::max)
            .sqrt();
        if p.record_trajectories {
            for (traj, w) in trajectories.iter_mut().zip(&weights) {
                traj.push(Point::new(w.x * unit, w.y * unit));
            }
        }
        if let Some(eps) = p.epsilon {
            if moved <= eps {
                converged = true;
                break;
            }
        }
    }
    if !p.record_trajectories {
        for (traj, w) in trajectories.iter_mut().zip(&weights) {
            traj.push(Point::new(w.x * unit, w.y * unit));
        }
    }
    Dynamics {
        trajectories,
        epochs,
        converged,
    }
}

pub(crate) fn positive_min_separation(t: &[Point]) -> Option<f64> {
    let mut best = f64::INFINITY;
    for a in 0..t.len() {
        for b in a + 1..t.len() {
            let d = t[a].distance_squared(t[b]);
            if d > 0.0 && d < best {
                best = d;
            }
        }
    }
    best.is_finite().then(|| best.sqrt())
}

//! Self-organizing-map solvers and what they share: the outcome with trajectories, and the
//! deterministic completion that makes every outcome feasible.
//!
//! - [`kneuron`]: K output neurons, one per robot (Zhu & Yang, Int. J. Robotics and
//!   Automation 21(2), 2006).
//! - [`kmneuron`]: K groups of M neurons with workload balance (Zhu & Yang, IEEE Trans.
//!   Neural Networks 17(5), 2006): several targets per robot, demands, robots that break
//!   down and targets that move. Its plans are feasible by construction (they are read
//!   from the winners), so it needs no completion.

/// `check_dynamics` on the shared fields of a parameter set (KNeuronParams,
/// KmNeuronParams).
macro_rules! check_shared_dynamics {
    ($p:expr) => {
        super::check_dynamics(
            $p.beta,
            $p.alpha,
            $p.g0,
            $p.radius,
            $p.eta,
            $p.epsilon,
            $p.max_epochs,
        )
    };
}

pub mod kmneuron;
pub mod kneuron;

pub use kmneuron::{KmNeuronParams, KmNeuronSom, KmOutcome, Network};
pub use kneuron::{KNeuronParams, KNeuronSom, Scaling};

use crate::assignment::Assignment;
use crate::error::{AssignError, Result};
use crate::exact;
use crate::instance::Instance;
use crate::point::{polyline_length, Point};

/// How a SOM run was made feasible after its dynamics stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct Completion {
    /// Robots that were not on a target, or not on one that needed them, and were sent to
    /// one by the completion.
    pub robots_moved: usize,
    /// Length added to the trajectories by the completion.
    pub extra_length: f64,
}

/// The result of a SOM run: always a feasible assignment.
#[derive(Debug, Clone, PartialEq)]
pub struct SomOutcome {
    /// The target of each robot: every robot on a target, every target j reached by at least
    /// n_j robots.
    pub assignment: Assignment,
    /// Per robot, its position at the start and after every epoch, ending on its target
    /// (with the completion's final segment when there was one). With trajectory recording
    /// off, only the start and the end.
    pub trajectories: Vec<Vec<Point>>,
    /// Epochs run.
    pub epochs: usize,
    /// Whether the run stopped because no weight moved more than ε in an epoch (false when
    /// it ran to the maximum epoch count).
    pub converged: bool,
    /// `None` when the dynamics alone ended feasible; otherwise what the deterministic
    /// completion did.
    pub completion: Option<Completion>,
    /// Whether sending every robot from where the dynamics stopped to its nearest target
    /// would have been feasible (what a run without completion ends with).
    pub nearest_feasible: bool,
    /// Total length of the trajectories (polylines).
    pub travelled: f64,
    /// Straight-line cost of the final assignment (distance from each robot's start to its
    /// target).
    pub cost: f64,
}

impl SomOutcome {
    /// Whether the dynamics alone reached a feasible state (no completion needed).
    pub fn feasible_by_dynamics(&self) -> bool {
        self.completion.is_none()
    }
}

/// Work-unit tolerance under which a robot counts as on a target.
const ON_TARGET: f64 = 1e-9;

/// Turns final robot positions into a feasible outcome.
///
/// A robot within [`ON_TARGET`] (work units, `unit` original units each) of a target sits on
/// it. If every robot sits on a target and every target has its demand, that is the
/// assignment. Otherwise the assignment is the exact optimum of the instance whose robots
/// start at their final positions: the least extra travel that makes the state feasible
/// (robots already in place cost nothing to keep). Ties break towards lower indices.
pub(crate) fn finish(
    inst: &Instance,
    mut trajectories: Vec<Vec<Point>>,
    unit: f64,
    epochs: usize,
    converged: bool,
) -> Result<SomOutcome> {
    let m = inst.num_targets();
    let tol = ON_TARGET * unit;
    let finals: Vec<Point> = trajectories
        .iter()
        .map(|t| *t.last().expect("a trajectory has its start"))
        .collect();
    let near: Vec<(usize, f64)> = finals.iter().map(|p| nearest(inst.targets(), *p)).collect();
    let mut near_counts = vec![0usize; m];
    for &(j, _) in &near {
        near_counts[j] += 1;
    }
    let nearest_feasible = (0..m).all(|j| near_counts[j] >= inst.demand(j));
    let on: Vec<Option<usize>> = near.iter().map(|&(j, d)| (d <= tol).then_some(j)).collect();
    let mut counts = vec![0usize; m];
    for j in on.iter().flatten() {
        counts[*j] += 1;
    }
    let feasible = on.iter().all(Option::is_some) && (0..m).all(|j| counts[j] >= inst.demand(j));
    let (targets, completion) = if feasible {
        (on.into_iter().flatten().collect::<Vec<_>>(), None)
    } else {
        let mut here = Instance::new(finals.clone(), inst.targets().to_vec())?;
        if let Some(d) = inst.demands() {
            here = here.with_demands(d.to_vec())?;
        }
        let sol = exact::solve(&here)?;
        (sol.assignment.into_vec(), Some(()))
    };
    let mut moved = 0;
    let mut extra = 0.0;
    for (i, traj) in trajectories.iter_mut().enumerate() {
        let t = inst.targets()[targets[i]];
        let last = traj.last_mut().expect("a trajectory has its start");
        let gap = last.distance(t);
        if gap <= tol {
            *last = t;
        } else {
            moved += 1;
            extra += gap;
            traj.push(t);
        }
    }
    let assignment = Assignment::new(targets);
    let cost = assignment.cost(inst);
    let travelled = trajectories.iter().map(|t| polyline_length(t)).sum();
    Ok(SomOutcome {
        assignment,
        trajectories,
        epochs,
        converged,
        completion: completion.map(|_| Completion {
            robots_moved: moved,
            extra_length: extra,
        }),
        nearest_feasible,
        travelled,
        cost,
    })
}

/// Index of the nearest point and its distance (first one on ties).
fn nearest(points: &[Point], p: Point) -> (usize, f64) {
    let mut best = (0, f64::INFINITY);
    for (j, q) in points.iter().enumerate() {
        let d = q.distance_squared(p);
        if d < best.1 {
            best = (j, d);
        }
    }
    (best.0, best.1.sqrt())
}

/// Checks the parameters of the neuron dynamics that both models share (see [`kneuron`]):
/// the first one out of its range is refused, by name.
pub(crate) fn check_dynamics(
    beta: f64,
    alpha: f64,
    g0: f64,
    radius: f64,
    eta: f64,
    epsilon: Option<f64>,
    max_epochs: usize,
) -> Result<()> {
    let bad = |name, value: f64, reason| {
        Err(AssignError::InvalidParameter {
            name,
            value: value.to_string(),
            reason,
        })
    };
    if !(beta > 0.0 && beta <= 1.0) {
        return bad("beta", beta, "must lie in (0, 1]");
    }
    if !(0.0..1.0).contains(&alpha) {
        return bad("alpha", alpha, "must lie in [0, 1)");
    }
    if !(g0.is_finite() && g0 > 0.0) {
        return bad("g0", g0, "must be finite and positive");
    }
    if !(radius.is_finite() && radius >= 0.0) {
        return bad("radius", radius, "must be finite and non-negative");
    }
    if !(0.0..0.5).contains(&eta) {
        return bad("eta", eta, "must lie in [0, 0.5)");
    }
    if let Some(e) = epsilon {
        if !(e.is_finite() && e >= 0.0) {
            return bad("epsilon", e, "must be finite and non-negative");
        }
    }
    if max_epochs == 0 {
        return bad("max_epochs", 0.0, "at least one epoch is needed");
    }
    Ok(())
}

//! Solving one assignment instance by each method, and drawing a solution: used by
//! `somkit assign` and by `somkit reproduce`'s cases.

use std::time::Instant;

use anyhow::{Context, Result};
use clap::ValueEnum;
use serde::Serialize;
use somkit_assign::som::KNeuronSom;
use somkit_assign::{exact, random, Instance};
use somkit_viz::{draw_assignment, AssignmentOptions};

use crate::memory;
use crate::output::OutDir;

/// A solver.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The K-neuron SOM of Zhu & Yang (2006).
    Som,
    /// The exact optimum (linear assignment).
    Exact,
    /// A uniformly random arrangement.
    Random,
    /// All three (without the random arrangement when the instance has demands, which it
    /// does not support).
    All,
}

impl Method {
    /// The methods to run.
    pub fn expand(self) -> Vec<Method> {
        match self {
            Method::All => vec![Method::Exact, Method::Som, Method::Random],
            m => vec![m],
        }
    }

    /// Its name in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Som => "som",
            Method::Exact => "exact",
            Method::Random => "random",
            Method::All => "all",
        }
    }
}

/// The outcome of one solver.
#[derive(Debug, Clone, Serialize)]
pub struct Solved {
    pub method: String,
    /// Total straight-line distance from each robot to its target.
    pub cost: f64,
    /// One target index per robot.
    pub assignment: Vec<usize>,
    /// SOM: total length of the trajectories.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub travelled: Option<f64>,
    /// SOM: epochs run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epochs: Option<usize>,
    /// SOM: whether it stopped because the weights stopped moving.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub converged: Option<bool>,
    /// SOM: whether its dynamics alone ended feasible (else a completion step fixed it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feasible_by_dynamics: Option<bool>,
    /// Random: the expected cost of a uniformly random arrangement.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub expected_cost: Option<f64>,
    /// Seconds the solver took.
    pub seconds: f64,
    /// SOM: the robots' trajectories, start first.
    #[serde(skip)]
    pub trajectories: Vec<Vec<(f64, f64)>>,
}

/// Runs one solver.
pub fn solve(method: Method, inst: &Instance, som: &KNeuronSom, seed: u64) -> Result<Solved> {
    let start = Instant::now();
    let mut s = Solved {
        method: method.name().into(),
        cost: 0.0,
        assignment: Vec::new(),
        travelled: None,
        epochs: None,
        converged: None,
        feasible_by_dynamics: None,
        expected_cost: None,
        seconds: 0.0,
        trajectories: Vec::new(),
    };
    match method {
        Method::Exact => {
            let sol = exact::solve(inst).context("the exact solver failed")?;
            s.cost = sol.cost;
            s.assignment = sol.assignment.into_vec();
        }
        Method::Som => {
            let o = som.solve(inst).context("the SOM failed")?;
            s.cost = o.cost;
            s.travelled = Some(o.travelled);
            s.epochs = Some(o.epochs);
            s.converged = Some(o.converged);
            s.feasible_by_dynamics = Some(o.feasible_by_dynamics());
            s.trajectories = o
                .trajectories
                .iter()
                .map(|t| t.iter().map(|p| (p.x, p.y)).collect())
                .collect();
            s.assignment = o.assignment.into_vec();
        }
        Method::Random => {
            let a = random::random_assignment(inst, seed)
                .context("cannot draw a random arrangement")?;
            s.cost = a.cost(inst);
            s.assignment = a.into_vec();
            s.expected_cost = Some(random::expected_random_cost(inst)?);
        }
        Method::All => unreachable!("expanded before solving"),
    }
    s.seconds = start.elapsed().as_secs_f64();
    Ok(s)
}

/// Draws one solution.
pub fn draw(out: &OutDir, stem: &str, inst: &Instance, s: &Solved, title: &str) -> Result<String> {
    let robots: Vec<(f64, f64)> = inst.robots().iter().map(|p| (p.x, p.y)).collect();
    let targets: Vec<(f64, f64)> = inst.targets().iter().map(|p| (p.x, p.y)).collect();
    let options = AssignmentOptions {
        title: title.into(),
        cost: Some(s.cost),
        labels: inst.num_robots() <= 30,
        ..AssignmentOptions::default()
    };
    out.picture(stem, |p| {
        draw_assignment(
            p,
            &robots,
            &targets,
            &s.assignment,
            &s.trajectories,
            &options,
        )
    })
}

/// Refuses an exact solve for `robots` robots whose K x K cost matrix (f64) would not fit
/// in memory, before it is built.
pub fn check_exact_memory(robots: usize, flag: Option<u128>) -> Result<()> {
    let k = robots as u128;
    let bytes = memory::BASE_BYTES + 8 * k * k + 64 * k;
    let limit = memory::limit(flag);
    if bytes > limit {
        let source = match flag {
            Some(_) => "the limit is --memory-limit",
            None => "the limit is 90 % of the available memory; see --memory-limit",
        };
        anyhow::bail!(
            "not enough memory for the exact solver ({source}): a {k} x {k} cost matrix needs {bytes} bytes ({}), more than the limit of {limit} bytes ({})",
            somkit::error::human_bytes(bytes),
            somkit::error::human_bytes(limit)
        );
    }
    Ok(())
}

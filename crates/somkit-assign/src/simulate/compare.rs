//! The SOM against the baselines on one scenario: figures per planner and the SOM's gaps.

use serde::Serialize;

use crate::error::Result;
use crate::routing::Objective;
use crate::som::KmNeuronParams;

use super::{
    run, BaselinePlanner, Planner, RegimeCounts, RunOptions, Scenario, SimulationResult,
    SomPlanner, Status,
};

/// The figures of one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// The planner's name.
    pub planner: String,
    /// How the run ended.
    pub status: Status,
    /// The completion step, when completed.
    pub completion_step: Option<usize>,
    /// Total distance travelled.
    pub total_distance: f64,
    /// Longest distance one robot travelled.
    pub max_path: f64,
    /// Max over mean distance of the robots that moved.
    pub balance: Option<f64>,
    /// Robots that never moved and never broke down.
    pub idle_robots: usize,
    /// Times the planner was asked.
    pub plans: usize,
    /// Plans made in each regime.
    pub regimes: RegimeCounts,
}

impl From<&SimulationResult> for RunSummary {
    fn from(r: &SimulationResult) -> Self {
        RunSummary {
            planner: r.planner.clone(),
            status: r.status.clone(),
            completion_step: r.completion_step(),
            total_distance: r.total_distance,
            max_path: r.max_path,
            balance: r.balance,
            idle_robots: r.idle_robots.len(),
            plans: r.plans,
            regimes: r.regimes,
        }
    }
}

/// The SOM's relative gaps (SOM − baseline)/baseline to one baseline; `None` where a
/// figure is missing (a run did not complete) or the baseline's is 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gap {
    /// The baseline's name.
    pub baseline: String,
    /// Gap in total distance.
    pub total_distance: Option<f64>,
    /// Gap in the longest path.
    pub max_path: Option<f64>,
    /// Gap in completion time.
    pub completion: Option<f64>,
}

/// One scenario run by the SOM and by each baseline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioComparison {
    /// The scenario's name.
    pub scenario: String,
    /// The seed used (random walks and the SOM).
    pub seed: u64,
    /// The SOM first, then the baselines.
    pub runs: Vec<RunSummary>,
    /// The SOM's gaps to each baseline.
    pub gaps: Vec<Gap>,
}

/// (a − b)/b, or `None` when b is 0 or either is missing.
///
/// ```
/// use somkit_assign::simulate::relative_gap;
/// assert_eq!(relative_gap(Some(3.0), Some(2.0)), Some(0.5));
/// assert_eq!(relative_gap(Some(3.0), None), None);
/// ```
pub fn relative_gap(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b != 0.0 => Some((a - b) / b),
        _ => None,
    }
}

/// The SOM (default parameters, seeded with `seed`) and the two baselines (total length
/// and min-max).
pub fn standard_planners(seed: u64) -> Result<Vec<Box<dyn Planner>>> {
    Ok(vec![
        Box::new(SomPlanner::new(KmNeuronParams::default().with_seed(seed))?),
        Box::new(BaselinePlanner::new(Objective::TotalLength)),
        Box::new(BaselinePlanner::new(Objective::MinMax)),
    ])
}

/// Runs the scenario with its seed set to `seed` under the [`standard_planners`] and
/// returns the full results and the comparison.
///
/// ```
/// use somkit_assign::simulate::{compare, Scenario};
/// let s = Scenario::from_json(r#"{"robots": [[0, 0], [1, 0], [2, 0]], "targets": [[0, 1], [2, 1]], "speed": 0.1}"#)?;
/// let (results, c) = compare(&s, 1)?;
/// assert_eq!(results.len(), 3);
/// assert_eq!(c.gaps.len(), 2);
/// assert!(c.gaps[0].total_distance.unwrap() >= -1e-9); // the exact re-solve is optimal here
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn compare(
    scenario: &Scenario,
    seed: u64,
) -> Result<(Vec<SimulationResult>, ScenarioComparison)> {
    compare_with(scenario, seed, &RunOptions::default())
}

/// [`compare`] with the given run options: `RunOptions { frame_every: 0 }` keeps no
/// [`Frame`](super::Frame), so a long run holds only its trajectories.
pub fn compare_with(
    scenario: &Scenario,
    seed: u64,
    options: &RunOptions,
) -> Result<(Vec<SimulationResult>, ScenarioComparison)> {
    let scenario = scenario.clone().with_seed(seed);
    let mut results = Vec::new();
    for mut p in standard_planners(seed)? {
        results.push(run(&scenario, p.as_mut(), options)?);
    }
    let runs: Vec<RunSummary> = results.iter().map(RunSummary::from).collect();
    let som = &runs[0];
    let done = |r: &RunSummary, v: f64| r.status.is_completed().then_some(v);
    let gaps = runs[1..]
        .iter()
        .map(|b| Gap {
            baseline: b.planner.clone(),
            total_distance: relative_gap(done(som, som.total_distance), done(b, b.total_distance)),
            max_path: relative_gap(done(som, som.max_path), done(b, b.max_path)),
            completion: relative_gap(
                som.completion_step.map(|s| s as f64),
                b.completion_step.map(|s| s as f64),
            ),
        })
        .collect();
    Ok((
        results,
        ScenarioComparison {
            scenario: scenario.name.clone(),
            seed,
            runs,
            gaps,
        },
    ))
}

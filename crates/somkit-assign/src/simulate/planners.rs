//! The planners a simulation compares: the K·M-neuron SOM and the classic baselines.

use crate::error::Result;
use crate::exact::{self, lap};
use crate::instance::Instance;
use crate::plan::{Plan, Problem, Regime};
use crate::routing::{self, Objective};
use crate::som::{KmNeuronParams, KmNeuronSom, Network};

use super::Planner;

/// The K·M-neuron SOM as a planner, with its network kept warm between plans.
///
/// Plan number c (from 0) runs with seed `params.seed + c`, so a run is deterministic for
/// its seed. A robot that breaks down takes its neurons out of the network.
///
/// ```
/// use somkit_assign::simulate::{run, RunOptions, Scenario, SomPlanner};
/// use somkit_assign::som::KmNeuronParams;
/// let s = Scenario::from_json(r#"{"robots": [[0, 0], [1, 0]], "targets": [[0, 1], [1, 1], [0.5, 2]], "speed": 0.05}"#)?;
/// let r = run(&s, &mut SomPlanner::new(KmNeuronParams::default())?, &RunOptions::default())?;
/// assert!(r.status.is_completed());
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone)]
pub struct SomPlanner {
    params: KmNeuronParams,
    network: Network,
    calls: u64,
}

impl SomPlanner {
    /// A planner with checked parameters and an empty network.
    pub fn new(params: KmNeuronParams) -> Result<Self> {
        params.check()?;
        Ok(SomPlanner {
            params,
            network: Network::new(),
            calls: 0,
        })
    }

    /// The network as it stands.
    pub fn network(&self) -> &Network {
        &self.network
    }
}

impl Planner for SomPlanner {
    fn name(&self) -> String {
        "K·M-neuron SOM".into()
    }

    fn plan(&mut self, problem: &Problem) -> Result<Plan> {
        let seed = self.params.seed.wrapping_add(self.calls);
        self.calls += 1;
        let som = KmNeuronSom::new(self.params.clone().with_seed(seed))?;
        Ok(som.plan(problem, &mut self.network)?.plan)
    }

    fn robot_removed(&mut self, robot: usize) {
        self.network.remove_robot(robot);
    }
}

/// The baseline: in the assignment regime the exact optimum, re-solved at every change
/// (receding horizon); in the routing regime the routing heuristic
/// ([`routing::solve`]: cheapest insertion, then 2-opt and relocate moves).
///
/// For [`Objective::TotalLength`] the exact assignment minimises the total distance
/// ([`exact::solve_exact_demands`]: exactly the needed robots move, the others stay). For
/// [`Objective::MinMax`] it is the bottleneck assignment: the least possible longest
/// distance, and among those assignments the least total (found by bisection over the
/// distances, one assignment problem per probe).
#[derive(Debug, Clone, PartialEq)]
pub struct BaselinePlanner {
    objective: Objective,
}

impl BaselinePlanner {
    /// A baseline for the objective.
    pub fn new(objective: Objective) -> Self {
        BaselinePlanner { objective }
    }

    /// The objective.
    pub fn objective(&self) -> Objective {
        self.objective
    }
}

impl Planner for BaselinePlanner {
    fn name(&self) -> String {
        format!("baseline ({})", self.objective)
    }

    fn plan(&mut self, problem: &Problem) -> Result<Plan> {
        match problem.regime() {
            Regime::Routing => Ok(routing::solve(problem, self.objective)?.plan),
            Regime::Assignment => match self.objective {
                Objective::TotalLength => exact_total(problem),
                Objective::MinMax => Ok(bottleneck(problem)),
            },
        }
    }
}

fn exact_total(p: &Problem) -> Result<Plan> {
    let inst = Instance::new(p.robots().to_vec(), p.targets().to_vec())?
        .with_demands(p.needs().to_vec())?;
    let a = exact::solve_exact_demands(&inst)?;
    Ok(Plan::new(
        a.targets
            .into_iter()
            .map(|t| t.into_iter().collect())
            .collect(),
    ))
}

/// The bottleneck assignment with the least total among bottleneck-optimal ones.
fn bottleneck(p: &Problem) -> Plan {
    let k = p.num_robots();
    let slots: Vec<usize> = (0..p.num_targets())
        .flat_map(|j| std::iter::repeat_n(j, p.need(j)))
        .collect();
    let d: Vec<f64> = (0..k)
        .flat_map(|i| slots.iter().map(move |&j| (i, j)))
        .map(|(i, j)| p.robot_distance(i, j))
        .collect();
    let matrix = |cost: &dyn Fn(f64) -> f64| -> Vec<f64> {
        let mut data = Vec::with_capacity(k * k);
        for i in 0..k {
            data.extend(
                d[i * slots.len()..(i + 1) * slots.len()]
                    .iter()
                    .map(|&v| cost(v)),
            );
            data.extend(std::iter::repeat_n(0.0, k - slots.len()));
        }
        data
    };
    let within = |tau: f64| -> bool {
        let data = matrix(&|v| if v <= tau { 0.0 } else { 1.0 });
        let rows = lap::solve_square(k, &data);
        rows.iter()
            .enumerate()
            .all(|(i, &c)| data[i * k + c] == 0.0)
    };
    let mut values = d.clone();
    values.sort_by(f64::total_cmp);
    values.dedup();
    let (mut lo, mut hi) = (0usize, values.len() - 1);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if within(values[mid]) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let tau = values[lo];
    let big = 2.0 * (k as f64) * (values[values.len() - 1] + 1.0);
    let data = matrix(&|v| if v <= tau { v } else { big });
    let rows = lap::solve_square(k, &data);
    Plan::new(
        rows.iter()
            .map(|&c| {
                if c < slots.len() {
                    vec![slots[c]]
                } else {
                    Vec::new()
                }
            })
            .collect(),
    )
}

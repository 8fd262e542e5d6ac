//! The role-assignment methods compared on the same instances.
//!
//! For each instance every method assigns roles; the table gives, per method, the total
//! benefit against the exact optimum, the unqualified robots it put on roles, the roles it
//! left without a qualified robot (and how often more than the optimum had to), the total
//! distance and makespan (longest travel time) of the robots that took a role, the time
//! per solve, and the benefit kept when robots break down and the method re-assigns the
//! roles among the others (against the optimum before the breakdown).
//!
//! The plain SOM and the minimum-distance assignment ignore abilities: they may put
//! unqualified robots on roles whatever [`Unqualified`] says, and the table counts them.

use std::time::Instant;

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::error::Result;
use crate::som::KNeuronParams;

use super::ability::RoleInstance;
use super::benefit::{Benefit, BenefitMatrix};
use super::solve::{self, most_allowed_then_cheapest, RoleAssignment, Unqualified};
use super::som::{RoleSom, SomMask};

/// A role-assignment method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RoleMethod {
    /// Maximum total benefit ([`solve::exact`]).
    Exact,
    /// Largest benefit first ([`solve::greedy`]).
    Greedy,
    /// The K-neuron SOM with qualification masks.
    SomMasked,
    /// The plain K-neuron SOM, blind to abilities.
    Som,
    /// The least total distance, blind to abilities and benefits.
    MinDistance,
}

impl RoleMethod {
    /// Every method, in table order.
    pub const ALL: [RoleMethod; 5] = [
        RoleMethod::Exact,
        RoleMethod::Greedy,
        RoleMethod::SomMasked,
        RoleMethod::Som,
        RoleMethod::MinDistance,
    ];

    /// A name for tables.
    pub fn name(self) -> &'static str {
        match self {
            RoleMethod::Exact => "exact (max benefit)",
            RoleMethod::Greedy => "greedy",
            RoleMethod::SomMasked => "SOM, qualification masks",
            RoleMethod::Som => "SOM, no masks",
            RoleMethod::MinDistance => "min distance",
        }
    }

    /// Assigns roles on `inst` with its benefit matrix `b`; `seed` drives the SOM.
    pub fn assign(
        self,
        inst: &RoleInstance,
        b: &BenefitMatrix,
        unqualified: Unqualified,
        som: &KNeuronParams,
        seed: u64,
    ) -> Result<RoleAssignment> {
        let som_with = |mask, unq| -> Result<RoleAssignment> {
            let params = som.clone().with_seed(seed);
            Ok(RoleSom::new(params, mask)?.solve(inst, b, unq)?.assignment)
        };
        Ok(match self {
            RoleMethod::Exact => solve::exact(b, unqualified),
            RoleMethod::Greedy => solve::greedy(b, unqualified),
            RoleMethod::SomMasked => som_with(SomMask::Qualified, unqualified)?,
            RoleMethod::Som => som_with(SomMask::None, Unqualified::Zero)?,
            RoleMethod::MinDistance => RoleAssignment {
                task_of: most_allowed_then_cheapest(
                    inst.num_robots(),
                    inst.num_tasks(),
                    &|i, j| distance(inst, i, j),
                    &|_, _| true,
                ),
            },
        })
    }
}

/// Settings of a comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareSettings {
    /// What unqualified pairs may do (default [`Unqualified::Zero`]).
    pub unqualified: Unqualified,
    /// Parameters of both SOMs; each instance runs with its own seed.
    pub som: KNeuronParams,
    /// Robots that break down in the re-assignment column (default 1; 0 skips it).
    pub breakdowns: usize,
    /// The methods (default all).
    pub methods: Vec<RoleMethod>,
}

impl Default for CompareSettings {
    fn default() -> Self {
        CompareSettings {
            unqualified: Unqualified::Zero,
            som: KNeuronParams {
                record_trajectories: false,
                ..KNeuronParams::default()
            },
            breakdowns: 1,
            methods: RoleMethod::ALL.to_vec(),
        }
    }
}

/// One method's row of the table (means over the instances).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MethodRow {
    /// The method.
    pub method: RoleMethod,
    /// Its name.
    pub name: &'static str,
    /// Mean of total benefit / optimum (instances whose optimum is 0 count 1).
    pub benefit_ratio: f64,
    /// The smallest such ratio.
    pub worst_ratio: f64,
    /// Mean total benefit.
    pub benefit: f64,
    /// Mean number of unqualified robots on roles.
    pub unqualified: f64,
    /// Mean number of roles without a qualified robot.
    pub unserved: f64,
    /// Share of instances where it left more roles without a qualified robot than the
    /// optimum.
    pub excess_unserved_share: f64,
    /// Mean total distance of the robots that took roles.
    pub distance: f64,
    /// Mean makespan: the longest travel time of a robot to its role.
    pub makespan: f64,
    /// Mean time per solve, microseconds (benefit matrix excluded).
    pub micros: f64,
    /// Mean benefit after the breakdowns and re-assignment, over the optimum before them
    /// (`None` when no breakdown was simulated).
    pub kept_after_breakdown: Option<f64>,
}

/// A comparison table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoleComparison {
    /// What the instances were.
    pub label: String,
    /// Robots per instance.
    pub robots: usize,
    /// Tasks per instance.
    pub tasks: usize,
    /// Instances compared.
    pub instances: usize,
    /// The unqualified-pair rule.
    pub unqualified: Unqualified,
    /// Robots that broke down in the re-assignment column.
    pub breakdowns: usize,
    /// One row per method.
    pub rows: Vec<MethodRow>,
}

#[derive(Default, Clone)]
struct Sums {
    ratio: f64,
    worst: f64,
    benefit: f64,
    unqualified: f64,
    unserved: f64,
    excess: f64,
    distance: f64,
    makespan: f64,
    seconds: f64,
    kept: f64,
}

/// Compares the methods on `(seed, instance)` pairs under `benefit`.
pub fn compare(
    label: &str,
    instances: impl IntoIterator<Item = Result<(u64, RoleInstance)>>,
    benefit: &Benefit,
    settings: &CompareSettings,
) -> Result<RoleComparison> {
    let methods = &settings.methods;
    let mut sums = vec![
        Sums {
            worst: f64::INFINITY,
            ..Sums::default()
        };
        methods.len()
    ];
    let (mut count, mut shape) = (0usize, (0, 0));
    let mut breakdowns = 0;
    for item in instances {
        let (seed, inst) = item?;
        shape = (inst.num_robots(), inst.num_tasks());
        let b = benefit.matrix(&inst)?;
        let best = solve::exact(&b, settings.unqualified);
        let (opt, opt_unserved) = (best.total_benefit(&b), best.tasks_without_qualified(&b));
        let broken = broken_robots(&inst, settings.breakdowns, seed);
        breakdowns = broken.len();
        let after = match broken.is_empty() {
            true => None,
            false => {
                let reduced = inst.without_robots(&broken)?;
                let rb = benefit.matrix(&reduced)?;
                Some((reduced, rb))
            }
        };
        for (s, &method) in sums.iter_mut().zip(methods) {
            let start = Instant::now();
            let a = method.assign(&inst, &b, settings.unqualified, &settings.som, seed)?;
            s.seconds += start.elapsed().as_secs_f64();
            let total = a.total_benefit(&b);
            let ratio = if opt > 0.0 { total / opt } else { 1.0 };
            s.ratio += ratio;
            s.worst = s.worst.min(ratio);
            s.benefit += total;
            s.unqualified += a.unqualified(&b) as f64;
            let unserved = a.tasks_without_qualified(&b);
            s.unserved += unserved as f64;
            s.excess += f64::from(u8::from(unserved > opt_unserved));
            s.distance += a.pairs().map(|(i, j)| distance(&inst, i, j)).sum::<f64>();
            s.makespan += a
                .pairs()
                .map(|(i, j)| distance(&inst, i, j) / inst.robots()[i].speed)
                .fold(0.0, f64::max);
            if let Some((reduced, rb)) = &after {
                let a = method.assign(reduced, rb, settings.unqualified, &settings.som, seed)?;
                s.kept += if opt > 0.0 {
                    a.total_benefit(rb) / opt
                } else {
                    1.0
                };
            }
        }
        count += 1;
    }
    let n = count.max(1) as f64;
    let rows = methods
        .iter()
        .zip(sums)
        .map(|(&method, s)| MethodRow {
            method,
            name: method.name(),
            benefit_ratio: s.ratio / n,
            worst_ratio: if count == 0 { 1.0 } else { s.worst },
            benefit: s.benefit / n,
            unqualified: s.unqualified / n,
            unserved: s.unserved / n,
            excess_unserved_share: s.excess / n,
            distance: s.distance / n,
            makespan: s.makespan / n,
            micros: s.seconds / n * 1e6,
            kept_after_breakdown: (breakdowns > 0).then(|| s.kept / n),
        })
        .collect();
    Ok(RoleComparison {
        label: label.into(),
        robots: shape.0,
        tasks: shape.1,
        instances: count,
        unqualified: settings.unqualified,
        breakdowns,
        rows,
    })
}

/// `count` distinct robots drawn from the seed (none when that would leave no robot).
fn broken_robots(inst: &RoleInstance, count: usize, seed: u64) -> Vec<usize> {
    let k = inst.num_robots();
    if count == 0 || count >= k {
        return Vec::new();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xB4EA_CD0F);
    let mut v = sample(&mut rng, k, count).into_vec();
    v.sort_unstable();
    v
}

fn distance(inst: &RoleInstance, i: usize, j: usize) -> f64 {
    inst.robots()[i].position.distance(inst.tasks()[j].position)
}

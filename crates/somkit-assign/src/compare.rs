//! The comparison runner: SOM solvers against the exact optimum and the random baseline
//! over a seeded set of instances.
//!
//! Instance `i` is generated with seed `seed + i`; a SOM's presentation order uses its
//! parameters' seed plus `i`, the random baseline seed `seed + i` on its own stream. The
//! figures (apart from times) do not depend on the number of threads.

use std::fmt;
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use crate::error::Result;
use crate::exact;
use crate::generate::{Generator, Layout};
use crate::random::RandomAssigner;
use crate::som::{KNeuronParams, KNeuronSom};

/// What to compare.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonConfig {
    /// Robots per instance K.
    pub robots: usize,
    /// Targets per instance M.
    pub targets: usize,
    /// Number of instances.
    pub instances: usize,
    /// Seed of the first instance.
    pub seed: u64,
    /// Layout of the generated instances.
    pub layout: Layout,
    /// Side of the square the instances are drawn in (default 1, the papers' workspace;
    /// the course report's 3 × 3 case, see the workspace README, used an 8 × 8 plane).
    pub side: f64,
    /// The SOM settings to compare, each with a name for the table.
    pub soms: Vec<(String, KNeuronParams)>,
    /// Run instances in parallel on rayon's pool (default true).
    pub parallel: bool,
}

impl ComparisonConfig {
    /// `instances` uniform K × M instances from `seed`, comparing the default SOM and
    /// [`KNeuronParams::report_preset`].
    pub fn new(robots: usize, targets: usize, instances: usize, seed: u64) -> Self {
        ComparisonConfig {
            robots,
            targets,
            instances,
            seed,
            layout: Layout::Uniform,
            side: 1.0,
            soms: vec![
                ("SOM (paper defaults)".into(), KNeuronParams::default()),
                ("SOM (report preset)".into(), KNeuronParams::report_preset()),
            ],
            parallel: true,
        }
    }
}

/// Figures of one method over all instances.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MethodSummary {
    /// Method name.
    pub name: String,
    /// Mean straight-line cost.
    pub mean_cost: f64,
    /// Mean relative gap (cost − optimum)/optimum of the straight-line cost.
    pub mean_gap: f64,
    /// Worst relative gap.
    pub worst_gap: f64,
    /// Mean relative gap of the travelled length (trajectories) to the optimum.
    pub mean_travel_gap: f64,
    /// Share of instances whose cost equals the optimum (relative tolerance 1e-9).
    pub share_optimal: f64,
    /// Share of instances with a feasible final assignment (checked independently).
    pub feasible: f64,
    /// Share of instances feasible by the dynamics alone, before any completion.
    pub feasible_by_dynamics: f64,
    /// Share of instances where every robot's nearest target at the end of the dynamics
    /// gives a feasible assignment (without the completion).
    pub nearest_feasible: f64,
    /// Mean number of epochs (0 for non-SOM methods).
    pub mean_epochs: f64,
    /// Mean wall time per instance in seconds.
    pub mean_seconds: f64,
}

/// The comparison table.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The configuration it ran.
    pub config: ComparisonConfig,
    /// One row per method: the optimum, each SOM, the random baseline.
    pub methods: Vec<MethodSummary>,
}

struct Row {
    cost: f64,
    travel: f64,
    feasible: bool,
    by_dynamics: bool,
    nearest: bool,
    epochs: usize,
    seconds: f64,
}

/// Runs the comparison.
///
/// ```
/// use somkit_assign::compare::{run_comparison, ComparisonConfig};
/// let table = run_comparison(&ComparisonConfig::new(5, 5, 20, 1))?;
/// assert_eq!(table.methods[0].mean_gap, 0.0); // the optimum itself
/// assert!(table.methods.iter().all(|m| m.feasible == 1.0));
/// println!("{table}");
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn run_comparison(cfg: &ComparisonConfig) -> Result<Comparison> {
    let gen = Generator::new(cfg.robots, cfg.targets)
        .layout(cfg.layout)
        .side(cfg.side);
    gen.check()?;
    let solvers: Vec<KNeuronSom> = cfg
        .soms
        .iter()
        .map(|(_, p)| KNeuronSom::new(p.clone()))
        .collect::<Result<_>>()?;
    let one = |i: usize| -> Result<Vec<Row>> {
        let seed = cfg.seed.wrapping_add(i as u64);
        let inst = gen.generate(seed)?;
        let mut rows = Vec::with_capacity(solvers.len() + 2);
        let t = Instant::now();
        let opt = exact::solve(&inst)?;
        rows.push(Row {
            cost: opt.cost,
            travel: opt.cost,
            feasible: opt.assignment.is_feasible(&inst),
            by_dynamics: true,
            nearest: true,
            epochs: 0,
            seconds: t.elapsed().as_secs_f64(),
        });
        for s in &solvers {
            let solver = KNeuronSom::new(
                s.params()
                    .clone()
                    .with_seed(s.params().seed.wrapping_add(i as u64)),
            )?;
            let t = Instant::now();
            let out = solver.solve(&inst)?;
            rows.push(Row {
                cost: out.cost,
                travel: out.travelled,
                feasible: out.assignment.is_feasible(&inst),
                by_dynamics: out.feasible_by_dynamics(),
                nearest: out.nearest_feasible,
                epochs: out.epochs,
                seconds: t.elapsed().as_secs_f64(),
            });
        }
        let t = Instant::now();
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
        let a = RandomAssigner::new(&inst)?.sample(&mut rng);
        let cost = a.cost(&inst);
        rows.push(Row {
            cost,
            travel: cost,
            feasible: a.is_feasible(&inst),
            by_dynamics: true,
            nearest: true,
            epochs: 0,
            seconds: t.elapsed().as_secs_f64(),
        });
        Ok(rows)
    };
    let per_instance: Vec<Vec<Row>> = if cfg.parallel {
        (0..cfg.instances)
            .into_par_iter()
            .map(one)
            .collect::<Result<_>>()?
    } else {
        (0..cfg.instances).map(one).collect::<Result<_>>()?
    };
    let mut names = vec!["Exact optimum".to_string()];
    names.extend(cfg.soms.iter().map(|(n, _)| n.clone()));
    names.push("Random arrangement".into());
    let n = cfg.instances.max(1) as f64;
    let methods = names
        .into_iter()
        .enumerate()
        .map(|(m, name)| {
            let mut s = MethodSummary {
                name,
                mean_cost: 0.0,
                mean_gap: 0.0,
                worst_gap: 0.0,
                mean_travel_gap: 0.0,
                share_optimal: 0.0,
                feasible: 0.0,
                feasible_by_dynamics: 0.0,
                nearest_feasible: 0.0,
                mean_epochs: 0.0,
                mean_seconds: 0.0,
            };
            for rows in &per_instance {
                let opt = rows[0].cost;
                let r = &rows[m];
                let gap = relative_gap(r.cost, opt);
                s.mean_cost += r.cost;
                s.mean_gap += gap;
                s.worst_gap = s.worst_gap.max(gap);
                s.mean_travel_gap += relative_gap(r.travel, opt);
                s.share_optimal += f64::from(u8::from(gap <= 1e-9));
                s.feasible += f64::from(u8::from(r.feasible));
                s.feasible_by_dynamics += f64::from(u8::from(r.by_dynamics));
                s.nearest_feasible += f64::from(u8::from(r.nearest));
                s.mean_epochs += r.epochs as f64;
                s.mean_seconds += r.seconds;
            }
            s.mean_cost /= n;
            s.mean_gap /= n;
            s.mean_travel_gap /= n;
            s.share_optimal /= n;
            s.feasible /= n;
            s.feasible_by_dynamics /= n;
            s.nearest_feasible /= n;
            s.mean_epochs /= n;
            s.mean_seconds /= n;
            s
        })
        .collect();
    Ok(Comparison {
        config: cfg.clone(),
        methods,
    })
}

fn relative_gap(cost: f64, opt: f64) -> f64 {
    if opt > 0.0 {
        ((cost - opt) / opt).max(0.0)
    } else if cost > 0.0 {
        f64::INFINITY
    } else {
        0.0
    }
}

impl fmt::Display for Comparison {
    /// A Markdown table.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let c = &self.config;
        writeln!(
            f,
            "{} instances, K = {} robots, M = {} targets, {:?} in a square of side {}, seeds {}..{}",
            c.instances,
            c.robots,
            c.targets,
            c.layout,
            c.side,
            c.seed,
            c.seed + c.instances as u64
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "| method | mean cost | mean gap | worst gap | mean travel gap | optimal | feasible | on targets by dynamics | nearest-target feasible | mean epochs | mean time |"
        )?;
        writeln!(f, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
        for m in &self.methods {
            writeln!(
                f,
                "| {} | {:.4} | {:.2} % | {:.2} % | {:.2} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} | {:.1} µs |",
                m.name,
                m.mean_cost,
                100.0 * m.mean_gap,
                100.0 * m.worst_gap,
                100.0 * m.mean_travel_gap,
                100.0 * m.share_optimal,
                100.0 * m.feasible,
                100.0 * m.feasible_by_dynamics,
                100.0 * m.nearest_feasible,
                m.mean_epochs,
                1e6 * m.mean_seconds
            )?;
        }
        Ok(())
    }
}

//! `somkit assign`: assigns K robots to M targets with the K-neuron SOM, exactly, or at
//! random, prints a table (or one JSON object) and draws robots, targets, the assignment
//! and the SOM's trajectories.

use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use serde::Serialize;
use serde_json::{json, Map, Value};
use somkit_assign::som::KNeuronSom;
use somkit_assign::{exact, random, Instance};
use somkit_viz::{draw_assignment, AssignmentOptions};

use crate::args::{Common, InstanceArgs, SomArgs};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit assign`.
#[derive(Args, Debug, Clone)]
pub struct AssignArgs {
    /// The instance.
    #[command(flatten)]
    pub source: InstanceArgs,
    /// Which solver to run.
    #[arg(long, value_enum, default_value_t = Method::All)]
    pub method: Method,
    /// SOM settings.
    #[command(flatten)]
    pub som: SomArgs,
    /// Refuse an exact solve whose cost matrix needs more memory than this, such as 8G
    /// (default: 90 % of the memory the system reports available).
    #[arg(long, value_name = "SIZE", value_parser = crate::memory::parse_size_arg)]
    pub memory_limit: Option<u128>,
    /// Common flags.
    #[command(flatten)]
    pub common: Common,
}

/// A solver.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The K-neuron SOM of Zhu & Yang (2006).
    Som,
    /// The exact optimum (linear assignment).
    Exact,
    /// A uniformly random arrangement.
    Random,
    /// All three.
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
    /// The solver.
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
    let bytes = crate::memory::BASE_BYTES + 8 * k * k + 64 * k;
    let limit = crate::memory::limit(flag);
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

/// Runs `somkit assign`.
pub fn run(args: AssignArgs) -> Result<()> {
    let params = args.som.params(args.common.seed)?;
    let inst = args.source.instance(args.common.seed)?;
    inst.check_cover()
        .context("the instance cannot be solved with one target per robot")?;
    let som = KNeuronSom::new(params)?;
    let progress = Progress::new(args.common.quiet);
    if args.method.expand().contains(&Method::Exact) {
        check_exact_memory(inst.num_robots(), args.memory_limit)?;
    }
    let solved: Vec<Solved> = args
        .method
        .expand()
        .into_iter()
        .map(|m| solve(m, &inst, &som, args.common.seed))
        .collect::<Result<_>>()?;
    let optimum = solved.iter().find(|s| s.method == "exact").map(|s| s.cost);

    let out = OutDir::new(args.common.out_dir("out/assign"), args.common.svg);
    out.write("instance.json", inst.to_json().as_bytes())?;
    let mut pictures = Vec::new();
    for s in &solved {
        let title = format!(
            "{} robots, {} targets: {}",
            inst.num_robots(),
            inst.num_targets(),
            s.method
        );
        pictures.push(draw(
            &out,
            &format!("assignment_{}", s.method),
            &inst,
            s,
            &title,
        )?);
    }
    let mut obj = Map::new();
    obj.insert("robots".into(), json!(inst.num_robots()));
    obj.insert("targets".into(), json!(inst.num_targets()));
    if let [one] = solved.as_slice() {
        for (k, v) in serde_json::to_value(one)?.as_object().expect("an object") {
            obj.insert(k.clone(), v.clone());
        }
    }
    obj.insert("optimum".into(), json!(optimum));
    obj.insert(
        "methods".into(),
        Value::Object(
            solved
                .iter()
                .map(|s| Ok((s.method.clone(), serde_json::to_value(s)?)))
                .collect::<Result<Map<_, _>>>()?,
        ),
    );
    obj.insert("files".into(), json!(pictures));
    let obj = Value::Object(obj);
    out.write_json("result.json", &obj)?;
    if args.common.json {
        print_json(&obj);
    } else {
        let mut t = Table::new([
            "method",
            "cost",
            "gap to optimum",
            "travelled",
            "epochs",
            "assignment",
        ]);
        for s in &solved {
            t.row([
                s.method.clone(),
                num(s.cost, 4),
                optimum.map_or("—".into(), |o| {
                    format!("{:.2} %", 100.0 * (s.cost - o) / o.max(f64::MIN_POSITIVE))
                }),
                s.travelled.map_or("—".into(), |v| num(v, 4)),
                s.epochs.map_or("—".into(), |e| e.to_string()),
                format!("{:?}", s.assignment),
            ]);
        }
        print!("{t}");
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

//! `somkit route`: solves a depot multiple-TSP instance (a MILS text file or TSPLIB with
//! LKH-3's mTSP keywords) for the longest route or the total, with the baseline search or
//! a SOM; prints a table (or one JSON object), writes each solution as a certificate that
//! the MILS loader reads back, and draws the routes.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::{json, Map, Value};
use somkit_assign::routing::mtsp::methods::{self, RunOutcome, RunParams};
use somkit_assign::routing::mtsp::search::Budget;
use somkit_assign::routing::mtsp::{mils, tsplib, Method, MtspInstance, Objective};
use somkit_viz::{draw_assignment, AssignmentOptions};

use crate::args::Common;
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit route`.
#[derive(Args, Debug, Clone)]
pub struct RouteArgs {
    /// Instance file: TSPLIB when it ends in `.tsp`, else the MILS text format.
    #[arg(long, value_name = "FILE")]
    pub instance: PathBuf,
    /// Number of salesmen (default: the file's).
    #[arg(long, value_name = "M")]
    pub salesmen: Option<usize>,
    /// Fewest cities per route (default: the file's, else 1).
    #[arg(long, value_name = "N")]
    pub min_size: Option<usize>,
    /// Most cities per route (default: the file's, else all).
    #[arg(long, value_name = "N")]
    pub max_size: Option<usize>,
    /// What to minimise (default: the file's MTSP_OBJECTIVE, else minmax).
    #[arg(long, value_enum)]
    pub objective: Option<ObjectiveArg>,
    /// Which method to run.
    #[arg(long, value_enum, default_value_t = MethodArg::Baseline)]
    pub method: MethodArg,
    /// The baseline's wall-clock budget in seconds (default 10 without --iterations).
    #[arg(allow_negative_numbers = true, long, value_name = "S")]
    pub time: Option<f64>,
    /// The baseline's iteration budget (reproducible whatever the machine's speed).
    #[arg(long, value_name = "N")]
    pub iterations: Option<u64>,
    #[command(flatten)]
    pub common: Common,
}

/// The objective.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectiveArg {
    /// The longest route.
    Minmax,
    /// The total length.
    Minsum,
}

/// A method, or all of them.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Construction, local search, then ruin and recreate within the budget.
    Baseline,
    /// Construction and local search only.
    Descent,
    /// The K·M-neuron SOM, every robot at the depot.
    #[value(name = "som-km")]
    SomKm,
    /// The K·M-neuron SOM, then the local search.
    #[value(name = "som-km+ls")]
    SomKmLs,
    /// The elastic-ring SOM.
    #[value(name = "som-ring")]
    SomRing,
    /// The elastic-ring SOM, then the local search.
    #[value(name = "som-ring+ls")]
    SomRingLs,
    /// The elastic tour: one SOM ring through every city, cut into routes by the exact
    /// split.
    #[value(name = "som-tour")]
    SomTour,
    /// The elastic tour, then the local search.
    #[value(name = "som-tour+ls")]
    SomTourLs,
    /// Every method.
    All,
}

impl MethodArg {
    fn methods(self) -> Vec<Method> {
        match self {
            MethodArg::Baseline => vec![Method::Baseline],
            MethodArg::Descent => vec![Method::Descent],
            MethodArg::SomKm => vec![Method::KmSom],
            MethodArg::SomKmLs => vec![Method::KmSomLs],
            MethodArg::SomRing => vec![Method::RingSom],
            MethodArg::SomRingLs => vec![Method::RingSomLs],
            MethodArg::SomTour => vec![Method::TourSom],
            MethodArg::SomTourLs => vec![Method::TourSomLs],
            MethodArg::All => Method::ALL.to_vec(),
        }
    }
}

/// Everything `run` needs, checked.
struct RoutePlan {
    inst: MtspInstance,
    methods: Vec<Method>,
    params: RunParams,
    out: OutDir,
    json: bool,
    quiet: bool,
}

impl RoutePlan {
    fn from_args(args: RouteArgs) -> Result<Self> {
        let (inst, file_objective) = load(&args)?;
        let objective = match args.objective {
            Some(ObjectiveArg::Minmax) => Objective::MinMax,
            Some(ObjectiveArg::Minsum) => Objective::TotalLength,
            None => file_objective.unwrap_or(Objective::MinMax),
        };
        Ok(RoutePlan {
            inst,
            methods: args.method.methods(),
            params: RunParams {
                objective,
                budget: budget(args.time, args.iterations)?,
                seed: args.common.seed,
            },
            out: OutDir::new(args.common.out_dir("out/route"), args.common.output.svg),
            json: args.common.output.json,
            quiet: args.common.output.quiet,
        })
    }
}

/// Reads the instance and applies the salesmen and size flags; also the file's objective.
fn load(args: &RouteArgs) -> Result<(MtspInstance, Option<Objective>)> {
    let path = &args.instance;
    let what = || format!("cannot load the instance {}", path.display());
    let tsp = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("tsp"));
    let (mut inst, objective) = if tsp {
        let p = tsplib::read_problem(path).with_context(what)?;
        let objective = p.objective;
        (
            p.into_instance(args.salesmen).with_context(what)?,
            objective,
        )
    } else {
        let inst = mils::read_instance(path).with_context(what)?;
        match args.salesmen {
            Some(m) => (inst.with_salesmen(m).with_context(what)?, None),
            None => (inst, None),
        }
    };
    if args.min_size.is_some() || args.max_size.is_some() {
        let lo = args.min_size.unwrap_or(inst.min_size());
        let hi = args.max_size.unwrap_or(inst.max_size());
        inst = inst
            .with_route_sizes(lo, hi)
            .context("the route-size bounds do not fit the instance")?;
    }
    Ok((inst, objective))
}

/// `--time` and `--iterations` as a budget (10 s when neither is given).
fn budget(time: Option<f64>, iterations: Option<u64>) -> Result<Budget> {
    let time = match time {
        Some(t) if !(t.is_finite() && t > 0.0) => {
            bail!("--time {t}: the budget must be a positive number of seconds")
        }
        Some(t) => Some(Duration::from_secs_f64(t)),
        None if iterations.is_none() => Some(Duration::from_secs(10)),
        None => None,
    };
    Ok(Budget {
        iterations,
        time,
        ..Budget::iterations(0)
    })
}

/// Runs `somkit route`.
pub fn run(args: RouteArgs) -> Result<()> {
    let plan = RoutePlan::from_args(args)?;
    plan.out.begin("route")?;
    let progress = Progress::new(plan.quiet);
    let mut outcomes = Vec::new();
    for &m in &plan.methods {
        progress.note(format!("running {m} on {}", plan.inst.name()));
        outcomes.push(methods::run(&plan.inst, m, &plan.params)?);
    }
    let files = write_solutions(&plan, &outcomes)?;
    let value = result_json(&plan, &outcomes, &files);
    plan.out.write_json("result.json", &value)?;
    plan.out.commit()?;
    if plan.json {
        print_json(&value);
    } else {
        print!("{}", table(&plan, &outcomes));
        progress.note(format!("wrote {}", plan.out.root().display()));
    }
    Ok(())
}

/// The file stem of a method's outputs (`som-km+ls` → `som-km-ls`).
fn stem(m: Method) -> String {
    m.name().replace('+', "-")
}

/// Each method's certificate (`routes_<method>.txt`) and picture (`routes_<method>.png`).
fn write_solutions(plan: &RoutePlan, outcomes: &[RunOutcome]) -> Result<Vec<(String, String)>> {
    outcomes
        .iter()
        .map(|o| {
            let name = format!("routes_{}.txt", stem(o.method));
            plan.out.write(&name, certificate(plan, o).as_bytes())?;
            let picture = plan
                .out
                .picture(&format!("routes_{}", stem(o.method)), |p| draw(p, plan, o))?;
            Ok((name, picture))
        })
        .collect()
}

/// A solution in the MILS certificate format (zero-based node ids, depot 0).
fn certificate(plan: &RoutePlan, o: &RunOutcome) -> String {
    let inst = &plan.inst;
    let mut s = format!(
        "The instance is: {}\nThe number of customer: {}  and the number of salesmen is: {}\n\
         The objective is: \n{}\nThe running time is: \n{:.3}\n",
        inst.name(),
        inst.num_nodes(),
        inst.salesmen(),
        o.evaluation.value(plan.params.objective),
        o.elapsed.as_secs_f64()
    );
    for (k, r) in o.routes.iter().enumerate() {
        let nodes: Vec<String> = std::iter::once(0)
            .chain(r.iter().copied())
            .chain(std::iter::once(0))
            .map(|c| c.to_string())
            .collect();
        s.push_str(&format!("Route {k}: {}\n", nodes.join("-")));
    }
    s
}

/// The depot, the cities and one closed polyline per route.
fn draw(path: &Path, plan: &RoutePlan, o: &RunOutcome) -> somkit_viz::Result<()> {
    let inst = &plan.inst;
    let xy = |c: usize| (inst.points()[c].x, inst.points()[c].y);
    let routes: Vec<Vec<(f64, f64)>> = o
        .routes
        .iter()
        .map(|r| {
            std::iter::once(0)
                .chain(r.iter().copied())
                .chain(std::iter::once(0))
                .map(xy)
                .collect()
        })
        .collect();
    let cities: Vec<(f64, f64)> = (1..inst.num_nodes()).map(xy).collect();
    let objective = match plan.params.objective {
        Objective::MinMax => "longest route",
        Objective::TotalLength => "total",
    };
    let options = AssignmentOptions {
        title: format!(
            "{} (m = {}): {}, {objective} {:.2}",
            inst.name(),
            inst.salesmen(),
            o.method,
            o.evaluation.value(plan.params.objective)
        ),
        labels: inst.num_cities() <= 30,
        ..AssignmentOptions::default()
    };
    draw_assignment(
        path,
        &vec![xy(0); inst.salesmen()],
        &cities,
        &[],
        &routes,
        &options,
    )
}

/// `result.json`: the instance, then every method's figures, routes and files.
fn result_json(plan: &RoutePlan, outcomes: &[RunOutcome], files: &[(String, String)]) -> Value {
    let inst = &plan.inst;
    let methods: Map<String, Value> = outcomes
        .iter()
        .zip(files)
        .map(|(o, (cert, picture))| {
            let routes: Vec<Vec<usize>> = o
                .routes
                .iter()
                .map(|r| {
                    std::iter::once(0)
                        .chain(r.iter().copied())
                        .chain([0])
                        .collect()
                })
                .collect();
            let v = json!({
                "value": o.evaluation.value(plan.params.objective),
                "max": o.evaluation.max,
                "total": o.evaluation.total,
                "lengths": o.evaluation.lengths,
                "routes": routes,
                "iterations": o.iterations,
                "repaired": o.repaired,
                "seconds": o.elapsed.as_secs_f64(),
                "certificate": cert,
                "picture": picture,
            });
            (o.method.name().to_string(), v)
        })
        .collect();
    let all_files: Vec<&String> = files.iter().flat_map(|(c, p)| [c, p]).collect();
    json!({
        "instance": inst.name(),
        "cities": inst.num_cities(),
        "salesmen": inst.salesmen(),
        "metric": inst.metric().to_string(),
        "objective": match plan.params.objective {
            Objective::MinMax => "minmax",
            Objective::TotalLength => "minsum",
        },
        "min_size": inst.min_size(),
        "max_size": inst.max_size(),
        "lower_bound": inst.minmax_lower_bound(),
        "seed": plan.params.seed,
        "methods": methods,
        "files": all_files,
    })
}

/// One row per method.
fn table(plan: &RoutePlan, outcomes: &[RunOutcome]) -> Table {
    let mut t = Table::new([
        "method",
        "value",
        "longest",
        "total",
        "iterations",
        "repaired",
        "seconds",
    ]);
    for o in outcomes {
        t.row([
            o.method.name().to_string(),
            num(o.evaluation.value(plan.params.objective), 3),
            num(o.evaluation.max, 3),
            num(o.evaluation.total, 3),
            o.iterations.to_string(),
            o.repaired.to_string(),
            num(o.elapsed.as_secs_f64(), 2),
        ]);
    }
    t
}

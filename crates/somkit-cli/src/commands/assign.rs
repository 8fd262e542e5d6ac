//! `somkit assign`: assigns K robots to M targets with the K-neuron SOM, exactly, or at
//! random, prints a table (or one JSON object) and draws robots, targets, the assignment
//! and the SOM's trajectories; with `--costs FILE`, solves a given cost matrix instead
//! ([`super::assign_costs`]).

use anyhow::{bail, Context, Result};
use clap::Args;
use serde_json::{json, Map, Value};
use somkit_assign::som::KNeuronSom;
use somkit_assign::Instance;

use super::assign_costs::{self, CostsArgs};
use crate::args::{Common, InstanceArgs, SomArgs};
use crate::experiments::assignment::{check_exact_memory, draw, solve, Method, Solved};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit assign`.
#[derive(Args, Debug, Clone)]
#[command(mut_arg("instance", |a| a.required_unless_present("costs")))]
pub struct AssignArgs {
    #[command(flatten)]
    pub source: InstanceArgs,
    /// Which solver to run.
    #[arg(long, value_enum, default_value_t = Method::All)]
    pub method: Method,
    #[command(flatten)]
    pub som: SomArgs,
    /// Refuse an exact solve whose cost matrix needs more memory than this, such as 8G
    /// (default: 90 % of the memory the system reports available).
    #[arg(long, value_name = "SIZE", value_parser = crate::memory::parse_size_arg)]
    pub memory_limit: Option<u128>,
    #[command(flatten)]
    pub costs: CostsArgs,
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit assign`.
pub fn run(args: AssignArgs) -> Result<()> {
    match &args.costs.costs {
        Some(path) => return assign_costs::run(path, &args.costs, &args.common),
        None if args.costs.maximize => {
            bail!("--maximize applies to a cost matrix: give --costs FILE")
        }
        None => {}
    }
    let params = args.som.params(args.common.seed)?;
    let inst = args.source.instance(args.common.seed)?;
    inst.check_cover()
        .context("the instance cannot be solved with one target per robot")?;
    let som = KNeuronSom::new(params)?;
    let progress = Progress::new(args.common.output.quiet);
    let methods = args.method.expand();
    let out = OutDir::new(args.common.out_dir("out/assign"), args.common.output.svg);
    out.begin("assign")?;
    if methods.contains(&Method::Exact) {
        check_exact_memory(inst.num_robots(), args.memory_limit)?;
    }
    let solved: Vec<Solved> = methods
        .iter()
        .map(|&m| solve(m, &inst, &som, args.common.seed))
        .collect::<Result<_>>()?;
    let optimum = solved.iter().find(|s| s.method == "exact").map(|s| s.cost);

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
    let obj = result_json(&inst, &solved, optimum, pictures)?;
    out.write_json("result.json", &obj)?;
    out.commit()?;
    if args.common.output.json {
        print_json(&obj);
    } else {
        print!("{}", solved_table(&solved, optimum));
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

/// `result.json`: the sizes, the one method's fields at the top (when one was run), the
/// optimum, every method by name, and the pictures.
fn result_json(
    inst: &Instance,
    solved: &[Solved],
    optimum: Option<f64>,
    pictures: Vec<String>,
) -> Result<Value> {
    let mut obj = Map::new();
    obj.insert("robots".into(), json!(inst.num_robots()));
    obj.insert("targets".into(), json!(inst.num_targets()));
    if let [one] = solved {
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
    Ok(Value::Object(obj))
}

/// One row per method, with its gap to the optimum.
fn solved_table(solved: &[Solved], optimum: Option<f64>) -> Table {
    let mut t = Table::new([
        "method",
        "cost",
        "gap to optimum",
        "travelled",
        "epochs",
        "assignment",
    ]);
    for s in solved {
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
    t
}

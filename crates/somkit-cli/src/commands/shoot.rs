//! `somkit shoot`: the shooting experiment of Yang et al. (2007). Collects random shots
//! past two defenders (or reads a training set written by an earlier run), trains the RBF
//! decision and the supervised SOM on the goals, evaluates them and the baselines on the
//! same seeded trial sets with 95 % intervals, sweeps the number of RBF units, and draws
//! example shots (the field, the defenders, the chosen angle, the paths) and the sweep.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use somkit_soccer::{Collection, ShotFrame};

use crate::args::Common;
use crate::experiments::shooting::{
    collection_table, experiment, results_table, sweep_table, ShootMemo, ShootPlan, ShootResult,
};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;

/// Flags of `somkit shoot`.
#[derive(Args, Debug, Clone)]
pub struct ShootArgs {
    /// Random shots of the data collection (the paper: 1,000).
    #[arg(long, default_value_t = 1000, value_name = "N")]
    pub collect: usize,
    /// Train on this training set (the `collection.json` of an earlier run) instead of
    /// collecting one.
    #[arg(long, value_name = "FILE")]
    pub collection: Option<PathBuf>,
    /// Trials of each evaluation set (the paper: 300).
    #[arg(
        long,
        num_args = 1..,
        value_delimiter = ',',
        default_values_t = [300, 10_000],
        value_name = "N"
    )]
    pub trials: Vec<usize>,
    /// The frame the shot angle θs is learned in.
    #[arg(long, value_enum, default_value_t = FrameArg::Field)]
    pub frame: FrameArg,
    /// Gaussian units of the RBF network.
    #[arg(long, default_value_t = 30, value_name = "N")]
    pub units: usize,
    /// Size of the supervised SOM, ROWSxCOLS.
    #[arg(long, default_value = "6x6", value_name = "RxC")]
    pub som_size: String,
    /// RBF unit counts of the sweep, played on the last evaluation set (`none` for no
    /// sweep).
    #[arg(
        long,
        num_args = 1..,
        value_delimiter = ',',
        default_values = ["5", "10", "20", "30", "50", "100"],
        value_name = "N"
    )]
    pub sweep: Vec<String>,
    /// Example trials drawn for every shooter.
    #[arg(long, default_value_t = 2, value_name = "N")]
    pub pictures: usize,
    #[command(flatten)]
    pub common: Common,
}

/// The frame of θs on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameArg {
    /// The field frame (the specification's default).
    Field,
    /// Relative to the line from the ball to the goal centre.
    Relative,
}

impl FrameArg {
    fn frame(self) -> ShotFrame {
        match self {
            FrameArg::Field => ShotFrame::Field,
            FrameArg::Relative => ShotFrame::RelativeToGoal,
        }
    }
}

/// `RxC` as (rows, columns).
fn size(text: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (r, c) = text.split_once(['x', 'X'])?;
        Some((r.trim().parse().ok()?, c.trim().parse().ok()?))
    };
    match parse() {
        Some((r, c)) if r > 0 && c > 0 => Ok((r, c)),
        _ => bail!("--som-size must be ROWSxCOLS with both positive, like 6x6, not {text:?}"),
    }
}

fn sweep(values: &[String]) -> Result<Vec<usize>> {
    if values.len() == 1 && values[0] == "none" {
        return Ok(Vec::new());
    }
    values
        .iter()
        .map(|v| {
            v.parse::<usize>()
                .ok()
                .filter(|&n| n > 0)
                .with_context(|| format!("--sweep takes positive unit counts or none, not {v:?}"))
        })
        .collect()
}

fn read_collection(path: &Path) -> Result<Collection> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read training set {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("bad training set {}", path.display()))
}

/// Runs `somkit shoot`.
pub fn run(args: ShootArgs) -> Result<()> {
    let plan = ShootPlan {
        collect: args.collect,
        trials: args.trials.clone(),
        frame: args.frame.frame(),
        units: args.units,
        som: size(&args.som_size)?,
        sweep: sweep(&args.sweep)?,
        pictures: args.pictures,
        seed: args.common.seed,
    };
    plan.check()?;
    let collection = args
        .collection
        .as_deref()
        .map(read_collection)
        .transpose()?;
    let progress = Progress::new(args.common.output.quiet || args.common.output.json);
    let out = OutDir::new(args.common.out_dir("out/shoot"), args.common.output.svg);
    out.begin("shoot")?;
    let result = experiment(&plan, collection, &out, &progress, &ShootMemo::default())?;
    let path = out.write_json("shoot.json", &result)?;
    out.commit()?;
    if args.common.output.json {
        print_json(&json!({
            "collection": result.collection,
            "shooters": result.shooters,
            "sweep": result.sweep,
            "files": files(&result),
            "result": path,
        }));
        return Ok(());
    }
    print_result(&result);
    progress.note(format!(
        "wrote {} and {} pictures to {}",
        path.display(),
        files(&result).len(),
        out.root().display()
    ));
    Ok(())
}

fn files(r: &ShootResult) -> Vec<String> {
    r.sweep_picture
        .iter()
        .chain(&r.shot_pictures)
        .cloned()
        .collect()
}

fn print_result(r: &ShootResult) {
    println!("data collection (the training set is the goals):");
    print!("{}", collection_table(r));
    let frame = match r.plan.frame {
        ShotFrame::Field => "the field frame",
        ShotFrame::RelativeToGoal => "the frame of the line ball → goal centre",
    };
    println!("\nshooters on the same trials (θs learned in {frame}):");
    print!("{}", results_table(r));
    if !r.sweep.is_empty() {
        println!("\ngoals against the number of RBF units:");
        print!("{}", sweep_table(r));
    }
}

//! `somkit reproduce`: runs every experiment of the course report into one folder and
//! writes `REPORT.md`, which sets the report's numbers beside ours, table by table and
//! figure by figure, with the pictures embedded by relative links.
//!
//! The report's instances were not published, so its 3 × 3 and 7 × 7 cases are redrawn as
//! seeded random instances of the same size on the same 8 × 8 plane; its arithmetic (the
//! arrangement count, the z-score) is checked on its own numbers.
//!
//! - [`runner`]: every part, at the same time on the available cores, timed;
//! - [`experiments`]: the parts only this command runs (the colour and MNIST experiments
//!   are [`crate::experiments`]' own);
//! - [`published`]: the report's numbers;
//! - [`markdown`]: `REPORT.md`, one function per section.

mod experiments;
mod markdown;
mod published;
mod runner;

use std::time::Instant;

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use somkit_assign::compare::MethodSummary;
use somkit_soccer::ShotFrame;

use crate::args::{Common, DataArgs};
use crate::datasets::DataDir;
use crate::experiments::colours::{ColoursPlan, ColoursResult};
use crate::experiments::digits::{DigitsPlan, DigitsResult};
use crate::experiments::forage::ForageReproduction;
use crate::experiments::shooting::{ShootPlan, ShootResult};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use experiments::{Case, CountRow};

/// Flags of `somkit reproduce`.
#[derive(Args, Debug, Clone)]
pub struct ReproduceArgs {
    /// A reduced setting (fewer epochs, digits, seeds and instances) that finishes in well
    /// under a minute.
    #[arg(long)]
    pub quick: bool,
    #[command(flatten)]
    pub data: DataArgs,
    /// Common flags (the folder defaults to `out/report`).
    #[command(flatten)]
    pub common: Common,
}

/// The sizes of the whole run.
#[derive(Debug, Clone, Serialize)]
pub struct ReproducePlan {
    /// The reduced setting.
    pub quick: bool,
    pub seed: u64,
    // `colors` in `reproduce.json`, as the command is called.
    #[serde(rename = "colors")]
    pub colours: ColoursPlan,
    pub digits: DigitsPlan,
    /// Extra K = M rows of the arrangement table.
    pub square_sizes: Vec<usize>,
    /// Random instances per size in the comparison.
    pub instances: usize,
    /// Seeded layouts per foraging experiment (Ni & Yang's Tables 2–4 and §5).
    pub forage_runs: usize,
    /// Side of the plane of the 3 × 3 and 7 × 7 cases (the report: 8).
    pub side: f64,
    /// Yang et al.'s shooting experiment, one run per frame of θs.
    pub shooting: Vec<ShootPlan>,
}

impl ReproducePlan {
    /// The full or quick setting.
    pub fn new(quick: bool, seed: u64) -> Result<Self> {
        Ok(ReproducePlan {
            quick,
            seed,
            colours: ColoursPlan::new(quick, None, seed)?,
            digits: DigitsPlan::new(quick, None, 10, seed)?,
            square_sizes: if quick {
                vec![8, 9]
            } else {
                vec![8, 9, 10, 11, 12]
            },
            instances: if quick { 20 } else { 200 },
            forage_runs: if quick { 10 } else { 200 },
            side: 8.0,
            shooting: shooting_plans(quick, seed),
        })
    }
}

/// The shooting runs: the paper's 1,000 collected shots and 300 trials in both frames of
/// θs; the full setting adds 10,000 trials and the sweep of RBF units.
fn shooting_plans(quick: bool, seed: u64) -> Vec<ShootPlan> {
    [ShotFrame::Field, ShotFrame::RelativeToGoal]
        .into_iter()
        .map(|frame| ShootPlan {
            collect: somkit_soccer::paper::COLLECTION_TRIALS,
            trials: if quick {
                vec![somkit_soccer::paper::RBF_TRIALS]
            } else {
                vec![somkit_soccer::paper::RBF_TRIALS, 10_000]
            },
            frame,
            units: 30,
            som: (6, 6),
            sweep: match (quick, frame) {
                (false, ShotFrame::RelativeToGoal) => vec![10, 30, 100],
                _ => Vec::new(),
            },
            pictures: 1,
            seed,
        })
        .collect()
}

/// Everything `somkit reproduce` measured.
#[derive(Debug, Clone, Serialize)]
pub struct ReproduceResult {
    pub plan: ReproducePlan,
    /// Table 1.1 and beyond.
    pub table_1_1: Vec<CountRow>,
    #[serde(rename = "colors")]
    pub colours: ColoursResult,
    pub digits: DigitsResult,
    pub case3: Case,
    pub case7: Case,
    /// SOM against the optimum over random 3 × 3 instances.
    pub comparison3: Vec<MethodSummary>,
    /// SOM against the optimum over random 7 × 7 instances.
    pub comparison7: Vec<MethodSummary>,
    /// Ni & Yang's foraging experiments.
    pub forage: ForageReproduction,
    /// Yang et al.'s shooting experiment, one run per frame.
    pub shooting: Vec<ShootResult>,
    /// Seconds per part (the parts run at the same time, so these add up to more than
    /// the whole run).
    pub seconds: Vec<(String, f64)>,
    /// Rayon threads used.
    pub threads: usize,
}

/// Runs `somkit reproduce`.
pub fn run(args: ReproduceArgs) -> Result<()> {
    let plan = ReproducePlan::new(args.quick, args.common.seed)?;
    let data = DataDir::locate(args.data.data_dir.as_deref())?;
    let progress = Progress::new(args.common.output.quiet);
    let out = OutDir::new(args.common.out_dir("out/report"), args.common.output.svg);
    out.begin("reproduce")?;
    let total = Instant::now();
    let result = runner::reproduce(&plan, &data, &out, &progress)?;
    let md = markdown::document(&result, total.elapsed().as_secs_f64());
    out.write_json("reproduce.json", &result)?;
    out.write("REPORT.md", md.as_bytes())?;
    out.commit()?;
    if args.common.output.json {
        print_json(&serde_json::json!({
            "report": out.path("REPORT.md"),
            "seconds": total.elapsed().as_secs_f64(),
            "parts": result.seconds,
            "quick": plan.quick,
        }));
    } else {
        print!(
            "{}",
            runner::seconds_table(&result.seconds, total.elapsed().as_secs_f64())
        );
        progress.note(format!("wrote {}", out.path("REPORT.md").display()));
    }
    Ok(())
}

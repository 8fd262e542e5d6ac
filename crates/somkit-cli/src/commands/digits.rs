//! `somkit digits`: the course report's MNIST experiment on the bundled 10,000 digits
//! ([`crate::experiments::digits`]).

use anyhow::Result;
use clap::Args;

use crate::args::{Common, DataArgs};
use crate::datasets::DataDir;
use crate::experiments::digits::{experiment, DigitsPlan, DigitsResult};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit digits`.
#[derive(Args, Debug, Clone)]
pub struct DigitsArgs {
    /// A reduced setting (fewer digits and epochs) that runs in a few seconds.
    #[arg(long)]
    pub quick: bool,
    /// Epochs of each learning-rate run (default 100, as the report's "100 iterations";
    /// 3 with --quick).
    #[arg(long, value_name = "E")]
    pub epochs: Option<usize>,
    /// Side of the map of the learning-rate runs.
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub side: usize,
    #[command(flatten)]
    pub data: DataArgs,
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit digits`.
pub fn run(args: DigitsArgs) -> Result<()> {
    let plan = DigitsPlan::new(args.quick, args.epochs, args.side, args.common.seed)?;
    let data = DataDir::locate(args.data.data_dir.as_deref())?;
    let progress = Progress::new(args.common.output.quiet);
    let out = OutDir::new(args.common.out_dir("out/digits"), args.common.output.svg);
    out.begin("digits")?;
    let result = experiment(&plan, &data, &out, &progress)?;
    out.write_json("digits.json", &result)?;
    out.commit()?;
    if args.common.output.json {
        print_json(&result);
    } else {
        print!("{}", run_table(&result));
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

/// One row per run.
pub fn run_table(r: &DigitsResult) -> Table {
    let mut t = Table::new([
        "run",
        "learning rate",
        "loss start",
        "loss end",
        "QE",
        "test accuracy",
        "train s",
    ]);
    for x in &r.runs {
        t.row([
            x.name.clone(),
            x.schedule.clone(),
            num(x.loss[0], 2),
            num(*x.loss.last().expect("loss"), 2),
            num(x.quantization_error, 4),
            format!("{:.1} %", 100.0 * x.test_accuracy),
            num(x.train_seconds, 2),
        ]);
    }
    t
}

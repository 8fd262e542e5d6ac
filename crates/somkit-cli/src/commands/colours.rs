//! `somkit colors`: the course report's colour experiments ([`crate::experiments::colours`]).

use anyhow::Result;
use clap::Args;

use crate::args::{Common, DataArgs};
use crate::datasets::DataDir;
use crate::experiments::colours::{experiment, ColoursPlan, ColoursResult};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit colors`.
#[derive(Args, Debug, Clone)]
pub struct ColoursArgs {
    /// A reduced setting (fewer epochs and seeds) that runs in a few seconds.
    #[arg(long)]
    pub quick: bool,
    /// Seeds per learning rate in the convergence experiment (default 20, 3 with --quick).
    #[arg(long, value_name = "N")]
    pub seeds: Option<usize>,
    #[command(flatten)]
    pub data: DataArgs,
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit colors`.
pub fn run(args: ColoursArgs) -> Result<()> {
    let plan = ColoursPlan::new(args.quick, args.seeds, args.common.seed)?;
    let data = DataDir::locate(args.data.data_dir.as_deref())?;
    let progress = Progress::new(args.common.output.quiet);
    let out = OutDir::new(args.common.out_dir("out/colors"), args.common.output.svg);
    out.begin("colors")?;
    let result = experiment(&plan, &data, &out, &progress)?;
    out.write_json("colors.json", &result)?;
    out.commit()?;
    if args.common.output.json {
        print_json(&result);
    } else {
        print!("{}", rate_table(&result));
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

/// Epochs-to-zero table.
pub fn rate_table(r: &ColoursResult) -> Table {
    let mut t = Table::new(["learning rate", "mean epochs to TE = 0", "seeds reaching 0"]);
    for x in &r.rates {
        t.row([
            num(x.rate, 1),
            x.mean_epochs_to_zero.map_or("—".into(), |m| num(m, 2)),
            format!("{:.0} %", 100.0 * x.reached),
        ]);
    }
    t
}

//! `somkit enumerate`: the distribution of every arrangement of an instance — count, min,
//! max, mean, standard deviation, histogram with the optimum, the SOM and a random
//! arrangement marked, the Anderson–Darling normality test and a normal QQ plot.

use anyhow::Result;
use clap::Args;
use somkit_assign::enumerate::DEFAULT_LIMIT;

use crate::args::{Common, InstanceArgs, SomArgs};
use crate::experiments::enumeration::{analyse, draw};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit enumerate`.
#[derive(Args, Debug, Clone)]
pub struct EnumerateArgs {
    #[command(flatten)]
    pub source: InstanceArgs,
    /// Histogram bins.
    #[arg(long, default_value_t = 50, value_name = "N")]
    pub bins: usize,
    /// Refuse instances with more arrangements than this.
    #[arg(long, default_value_t = DEFAULT_LIMIT as u64, value_name = "N")]
    pub limit: u64,
    /// SOM settings (for the SOM marker).
    #[command(flatten)]
    pub som: SomArgs,
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit enumerate`.
pub fn run(args: EnumerateArgs) -> Result<()> {
    let params = args.som.params(args.common.seed)?;
    let inst = args.source.instance(args.common.seed)?;
    let progress = Progress::new(args.common.output.quiet);
    let out = OutDir::new(args.common.out_dir("out/enumerate"), args.common.output.svg);
    out.begin("enumerate")?;
    let r = analyse(
        &inst,
        args.bins,
        args.limit as u128,
        &params,
        args.common.seed,
    )?;
    let (hist, qq) = draw(&out, "", &r)?;
    let mut value = serde_json::to_value(&r)?;
    value["files"] = serde_json::json!([hist, qq]);
    out.write("instance.json", inst.to_json().as_bytes())?;
    out.write_json("enumeration.json", &value)?;
    out.commit()?;
    if args.common.output.json {
        print_json(&value);
    } else {
        let mut t = Table::new(["measure", "value"]);
        t.row(["arrangements".to_string(), r.count.to_string()])
            .row([
                "min / max".to_string(),
                format!("{} / {}", num(r.min, 4), num(r.max, 4)),
            ])
            .row([
                "mean / std".to_string(),
                format!("{} / {}", num(r.mean, 4), num(r.std, 4)),
            ])
            .row([
                "SOM cost (z, percentile)".to_string(),
                format!(
                    "{} (z = {}, {:.2} %)",
                    num(r.som.cost, 4),
                    num(r.som.z_score.unwrap_or(f64::NAN), 2),
                    r.som.percentile
                ),
            ])
            .row([
                "Anderson-Darling".to_string(),
                r.anderson_darling.reading.clone(),
            ]);
        print!("{t}");
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

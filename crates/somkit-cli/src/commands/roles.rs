//! `somkit roles`: role assignment with heterogeneous robots (Yang et al. 2007). Compares
//! the exact maximum-benefit assignment, greedy largest-benefit-first, the K-neuron SOM
//! with and without qualification masks and the least-distance assignment on seeded random
//! instances and on the robot-soccer scenario (attacker, supporter, defender, goalkeeper):
//! total benefit against the optimum, unqualified robots, roles left without a qualified
//! robot, time per solve, and the benefit kept when a robot breaks down. The first instance
//! of every set is solved by each method and drawn.

use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use somkit_assign::roles::Unqualified;

use crate::args::Common;
use crate::experiments::roles::{
    comparison_table, comparison_title, experiment, RolesPlan, RolesResult,
};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;

/// Flags of `somkit roles`.
#[derive(Args, Debug, Clone)]
pub struct RolesArgs {
    /// Sizes of the random sets, ROBOTSxROLES.
    #[arg(
        long,
        num_args = 1..,
        value_delimiter = ',',
        default_values = ["3x3", "5x5", "7x7", "7x14"],
        value_name = "KxM"
    )]
    pub sizes: Vec<String>,
    /// Seeded instances per set.
    #[arg(long, default_value_t = 200, value_name = "N")]
    pub instances: usize,
    /// What unqualified robot-role pairs may do.
    #[arg(long, value_enum, default_value_t = RuleArg::Both)]
    pub unqualified: RuleArg,
    /// Robots that break down before the re-assignment (0: none).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub breakdowns: usize,
    /// Leave out the robot-soccer scenario.
    #[arg(long)]
    pub no_soccer: bool,
    #[command(flatten)]
    pub common: Common,
}

/// The unqualified-pair rule on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleArg {
    /// Benefit 0, and they may fill a role (eq. 5 as written).
    Zero,
    /// Never chosen.
    Forbidden,
    /// One table under each rule.
    Both,
}

/// The most instances per set.
const MAX_INSTANCES: usize = 100_000;

/// The most robots or roles of a random set.
const MAX_SIDE: usize = 200;

fn size(text: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (k, m) = text.split_once(['x', 'X'])?;
        Some((k.trim().parse().ok()?, m.trim().parse().ok()?))
    };
    match parse() {
        Some((k, m)) if (1..=MAX_SIDE).contains(&k) && (1..=MAX_SIDE).contains(&m) => Ok((k, m)),
        _ => {
            bail!("--sizes takes ROBOTSxROLES with both in 1..={MAX_SIDE}, like 5x5, not {text:?}")
        }
    }
}

impl RolesArgs {
    fn plan(&self) -> Result<RolesPlan> {
        if self.instances == 0 || self.instances > MAX_INSTANCES {
            bail!(
                "--instances must lie in 1..={MAX_INSTANCES}, not {}",
                self.instances
            );
        }
        let sizes = self
            .sizes
            .iter()
            .map(|s| size(s))
            .collect::<Result<Vec<_>>>()?;
        if sizes.is_empty() && self.no_soccer {
            bail!("nothing to compare: no --sizes and --no-soccer");
        }
        Ok(RolesPlan {
            sizes,
            instances: self.instances,
            rules: match self.unqualified {
                RuleArg::Zero => vec![Unqualified::Zero],
                RuleArg::Forbidden => vec![Unqualified::Forbidden],
                RuleArg::Both => vec![Unqualified::Zero, Unqualified::Forbidden],
            },
            breakdowns: self.breakdowns,
            soccer: !self.no_soccer,
            seed: self.common.seed,
        })
    }
}

/// Runs `somkit roles`.
pub fn run(args: RolesArgs) -> Result<()> {
    let plan = args.plan()?;
    let progress = Progress::new(args.common.output.quiet || args.common.output.json);
    let out = OutDir::new(args.common.out_dir("out/roles"), args.common.output.svg);
    out.begin("roles")?;
    let result = experiment(&plan, &out, &progress)?;
    let path = out.write_json("roles.json", &result)?;
    out.commit()?;
    let files = pictures(&result);
    if args.common.output.json {
        print_json(&json!({
            "comparisons": result.comparisons,
            "examples": result.examples,
            "files": files,
            "result": path,
        }));
        return Ok(());
    }
    for c in &result.comparisons {
        println!("{}", comparison_title(c));
        print!("{}", comparison_table(c));
        println!();
    }
    progress.note(format!(
        "wrote {} and {} pictures to {}",
        path.display(),
        files.len(),
        out.root().display()
    ));
    Ok(())
}

fn pictures(r: &RolesResult) -> Vec<String> {
    r.examples
        .iter()
        .flat_map(|e| e.solutions.iter().map(|s| s.picture.clone()))
        .collect()
}

//! Every part of the reproduction in turn, each timed.

use std::time::Instant;

use anyhow::Result;

use super::experiments::{case, comparison, count_table};
use super::published::{CASE3, CASE7};
use super::{ReproducePlan, ReproduceResult};
use crate::datasets::DataDir;
use crate::experiments::{colours, digits, forage};
use crate::output::OutDir;
use crate::progress::Progress;
use crate::table::{num, Table};

/// Seconds per part, in the order the parts ran.
#[derive(Default)]
struct Timed(Vec<(String, f64)>);

impl Timed {
    /// Runs `part`, noting its time under `name`.
    fn part<T>(&mut self, name: &str, part: impl FnOnce() -> Result<T>) -> Result<T> {
        let start = Instant::now();
        let value = part()?;
        self.0
            .push((name.to_string(), start.elapsed().as_secs_f64()));
        Ok(value)
    }
}

/// Runs every part into `out`.
pub fn reproduce(
    plan: &ReproducePlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<ReproduceResult> {
    let mut timed = Timed::default();
    let table_1_1 = timed.part("Table 1.1 (arrangements)", || {
        progress.note("Table 1.1: counting and enumerating arrangements");
        count_table(plan, progress)
    })?;
    let colors = timed.part("colours (Figures 3.2, 4.1-4.4)", || {
        progress.note("Colour experiments (Section 3.1, Figures 4.1 to 4.4)");
        colours::experiment(&plan.colors, data, &out.sub("colors"), progress)
    })?;
    let digits = timed.part("MNIST (Figures 4.5, 4.6)", || {
        progress.note("MNIST experiment (Figures 4.5 and 4.6)");
        digits::experiment(&plan.digits, data, &out.sub("digits"), progress)
    })?;
    let (case3, case7) = timed.part("assignment cases (Figures 4.7-4.11)", || {
        progress.note("Assignment cases (Figures 4.7 to 4.11)");
        let assign = out.sub("assign");
        Ok((
            case(plan, 3, 12, CASE3.figures, &assign)?,
            case(plan, 7, 50, CASE7.figures, &assign)?,
        ))
    })?;
    let (comparison3, comparison7) = timed.part("comparison over random instances", || {
        progress.note(format!(
            "SOM against the optimum on {} random instances per size",
            plan.instances
        ));
        Ok((comparison(plan, 3)?, comparison(plan, 7)?))
    })?;
    let forage = timed.part("foraging (Ni & Yang, Tables 2-4)", || {
        progress.note("Foraging (Ni & Yang 2012, Tables 2 to 4 and section 5)");
        forage::reproduction(plan.forage_runs, plan.seed, progress)
    })?;
    Ok(ReproduceResult {
        plan: plan.clone(),
        table_1_1,
        colors,
        digits,
        case3,
        case7,
        comparison3,
        comparison7,
        forage,
        seconds: timed.0,
        threads: rayon::current_num_threads(),
    })
}

/// The run-time table: seconds per part and the total.
pub fn seconds_table(parts: &[(String, f64)], total_seconds: f64) -> Table {
    let mut t = Table::new(["part", "seconds"]);
    for (name, s) in parts {
        t.row([name.clone(), num(*s, 2)]);
    }
    t.row(["total".to_string(), num(total_seconds, 2)]);
    t
}

//! Every part of the reproduction, each timed. The parts are independent (each draws from
//! its own seeds and writes its own folder), so they run at the same time on rayon's pool;
//! their results are gathered in a fixed order and are the same as one after the other
//! (a pool of one thread runs them so).

use std::time::Instant;

use anyhow::Result;
use somkit_assign::compare::MethodSummary;

use super::experiments::{case, comparison, count_table, Case, CountRow};
use super::markdown::folder;
use super::published::{CASE3, CASE7};
use super::{ReproducePlan, ReproduceResult};
use crate::datasets::DataDir;
use crate::experiments::colours::ColoursResult;
use crate::experiments::digits::DigitsResult;
use crate::experiments::forage::{self, ForageReproduction};
use crate::experiments::shooting::{self, ShootMemo, ShootResult};
use crate::experiments::{colours, digits};
use crate::output::OutDir;
use crate::progress::Progress;
use crate::table::{num, Table};

/// A part's value and its wall-clock seconds.
type Timed<T> = Result<(T, f64)>;

/// Runs `part`, timing it.
fn timed<T>(part: impl FnOnce() -> Result<T>) -> Timed<T> {
    let start = Instant::now();
    let value = part()?;
    Ok((value, start.elapsed().as_secs_f64()))
}

/// Runs every part into `out`.
pub fn reproduce(
    plan: &ReproducePlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<ReproduceResult> {
    let (((table, colours), digits), ((cases, comparisons), (forage, shooting))) = rayon::join(
        || {
            rayon::join(
                || {
                    rayon::join(
                        || timed(|| arrangements(plan, progress)),
                        || timed(|| colour_part(plan, data, out, progress)),
                    )
                },
                || timed(|| digit_part(plan, data, out, progress)),
            )
        },
        || {
            rayon::join(
                || {
                    rayon::join(
                        || timed(|| case_part(plan, out, progress)),
                        || timed(|| comparison_part(plan, progress)),
                    )
                },
                || {
                    rayon::join(
                        || timed(|| forage_part(plan, progress)),
                        || timed(|| shooting_part(plan, out, progress)),
                    )
                },
            )
        },
    );
    let (table_1_1, t1) = table?;
    let (colours, t2) = colours?;
    let (digits, t3) = digits?;
    let ((case3, case7), t4) = cases?;
    let ((comparison3, comparison7), t5) = comparisons?;
    let (forage, t6) = forage?;
    let (shooting, t7) = shooting?;
    let seconds = [
        ("Table 1.1 (arrangements)", t1),
        ("colours (Figures 3.2, 4.1-4.4)", t2),
        ("MNIST (Figures 4.5, 4.6)", t3),
        ("assignment cases (Figures 4.7-4.11)", t4),
        ("comparison over random instances", t5),
        ("foraging (Ni & Yang, Tables 2-4)", t6),
        ("shooting (Yang et al., section 4)", t7),
    ];
    Ok(ReproduceResult {
        plan: plan.clone(),
        table_1_1,
        colours,
        digits,
        case3,
        case7,
        comparison3,
        comparison7,
        forage,
        shooting,
        seconds: seconds.iter().map(|(n, s)| (n.to_string(), *s)).collect(),
        threads: rayon::current_num_threads(),
    })
}

fn arrangements(plan: &ReproducePlan, progress: &Progress) -> Result<Vec<CountRow>> {
    progress.note("Table 1.1: counting and enumerating arrangements");
    count_table(plan, progress)
}

fn colour_part(
    plan: &ReproducePlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<ColoursResult> {
    progress.note("Colour experiments (Section 3.1, Figures 4.1 to 4.4)");
    colours::experiment(&plan.colours, data, &out.sub("colors"), progress)
}

fn digit_part(
    plan: &ReproducePlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<DigitsResult> {
    progress.note("MNIST experiment (Figures 4.5 and 4.6)");
    digits::experiment(&plan.digits, data, &out.sub("digits"), progress)
}

fn case_part(plan: &ReproducePlan, out: &OutDir, progress: &Progress) -> Result<(Case, Case)> {
    progress.note("Assignment cases (Figures 4.7 to 4.11)");
    let assign = out.sub("assign");
    let (case3, case7) = rayon::join(
        || case(plan, 3, 12, CASE3.figures, &assign),
        || case(plan, 7, 50, CASE7.figures, &assign),
    );
    Ok((case3?, case7?))
}

fn comparison_part(
    plan: &ReproducePlan,
    progress: &Progress,
) -> Result<(Vec<MethodSummary>, Vec<MethodSummary>)> {
    progress.note(format!(
        "SOM against the optimum on {} random instances per size",
        plan.instances
    ));
    Ok((comparison(plan, 3)?, comparison(plan, 7)?))
}

fn forage_part(plan: &ReproducePlan, progress: &Progress) -> Result<ForageReproduction> {
    progress.note("Foraging (Ni & Yang 2012, Tables 2 to 4 and section 5)");
    forage::reproduction(plan.forage_runs, plan.seed, progress)
}

fn shooting_part(
    plan: &ReproducePlan,
    out: &OutDir,
    progress: &Progress,
) -> Result<Vec<ShootResult>> {
    progress.note("Shooting past two defenders (Yang et al. 2007, section 4)");
    // The frames share the collection's shots and the baselines' rates.
    let memo = ShootMemo::default();
    plan.shooting
        .iter()
        .map(|p| {
            let dir = out.sub(folder(p.frame));
            shooting::experiment(p, None, &dir, progress, &memo)
        })
        .collect()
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

//! The experiments of `somkit reproduce` that no other command runs: the arrangement
//! counts of Table 1.1, the report's two assignment cases redrawn as seeded random
//! instances, and the SOM against the optimum over many random instances.

use std::time::Instant;

use anyhow::{Context, Result};
use serde::{Serialize, Serializer};
use somkit_assign::compare::{run_comparison, ComparisonConfig, MethodSummary};
use somkit_assign::enumerate::{all_costs, arrangement_count, enumerate, EnumerationOptions};
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::{exact, Assignment, Instance};

use super::published::{self, CaseFigureNumbers};
use super::ReproducePlan;
use crate::experiments::assignment::{draw, solve, Method, Solved};
use crate::experiments::enumeration::{self, analyse, EnumerationSummary};
use crate::output::OutDir;
use crate::progress::Progress;

/// One row of Table 1.1.
#[derive(Debug, Clone, Serialize)]
pub struct CountRow {
    /// Number of targets M.
    pub m: usize,
    /// Number of robots K.
    pub k: usize,
    /// The report's count (`None` for rows it does not have).
    pub report_count: Option<u128>,
    /// The report's formula K!/(K − M)!·M^(K − M).
    pub report_formula: u128,
    /// M!·S(K, M).
    pub count: u128,
    pub report_entropy: Option<f64>,
    /// log2 of the count.
    pub entropy: f64,
    /// The report's time in seconds.
    pub report_seconds: Option<f64>,
    /// Our enumeration time in seconds.
    pub seconds: f64,
    /// Our exact solver's time in seconds.
    pub exact_seconds: f64,
    /// Whether the enumerated minimum equals the exact solver's optimum.
    pub optimum_agrees: bool,
}

/// Table 1.1 (M = 2) and the plan's K = M rows beyond it: the exact count, and the time
/// to enumerate and to solve a seeded random instance of each size.
pub fn count_table(plan: &ReproducePlan, progress: &Progress) -> Result<Vec<CountRow>> {
    let mut rows = Vec::new();
    let mut bar = progress.bar(
        (published::TABLE_1_1.len() + plan.square_sizes.len()) as u64,
        "arrangements",
    );
    let sizes = published::TABLE_1_1
        .iter()
        .map(|r| (r.robots, 2, Some(*r)))
        .chain(plan.square_sizes.iter().map(|&n| (n, n, None)));
    for (k, m, report) in sizes {
        rows.push(count_row(plan, k, m, report)?);
        bar.inc(1);
    }
    bar.finish();
    Ok(rows)
}

fn count_row(
    plan: &ReproducePlan,
    k: usize,
    m: usize,
    report: Option<published::CountRow>,
) -> Result<CountRow> {
    let inst = Generator::new(k, m).side(5.0).generate(plan.seed)?;
    let t = Instant::now();
    let opt = exact::solve(&inst)?;
    let exact_seconds = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let e = enumerate(
        &inst,
        &EnumerationOptions::default().bins(50).limit(u128::MAX),
    )?;
    let seconds = t.elapsed().as_secs_f64();
    let count = arrangement_count(k, m).context("count overflow")?;
    Ok(CountRow {
        m,
        k,
        report_count: report.map(|r| r.count),
        report_formula: published::formula_1_4(k, m),
        count,
        report_entropy: report.map(|r| r.entropy),
        entropy: (count as f64).log2(),
        report_seconds: report.map(|r| r.seconds),
        seconds,
        exact_seconds,
        optimum_agrees: (e.min - opt.cost).abs() <= 1e-9 * opt.cost.max(1.0),
    })
}

/// One of the report's assignment cases redrawn.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    /// Robots = targets.
    pub size: usize,
    /// The instance as JSON.
    pub instance: serde_json::Value,
    pub solutions: CaseSolutions,
    /// The enumeration (SOM marker: paper defaults).
    pub enumeration: EnumerationSummary,
    /// The report preset's exact percentile among all arrangements.
    pub preset_percentile: f64,
    /// All arrangements with their costs (3 × 3 only).
    pub arrangements: Vec<(Vec<usize>, f64)>,
    pub files: CaseFigures,
}

/// The three solutions of a case; written to JSON as a list in this order.
#[derive(Debug, Clone)]
pub struct CaseSolutions {
    pub exact: Solved,
    /// The SOM with the defaults of Zhu & Yang (2006).
    pub som: Solved,
    /// The SOM with the report's own parameters.
    pub preset: Solved,
}

impl Serialize for CaseSolutions {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq([&self.exact, &self.som, &self.preset])
    }
}

/// The pictures of a case, by figure; written to JSON as (figure, file) pairs.
#[derive(Debug, Clone)]
pub struct CaseFigures {
    pub numbers: CaseFigureNumbers,
    pub exact: String,
    pub som: String,
    pub preset: String,
    /// The histogram of all arrangements.
    pub histogram: String,
    /// The normal QQ plot.
    pub qq: String,
}

impl Serialize for CaseFigures {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let n = &self.numbers;
        s.collect_seq([
            (
                format!("Figure {} (exact optimum)", n.assignment),
                &self.exact,
            ),
            (
                format!("Figure {} (SOM, paper defaults)", n.assignment),
                &self.som,
            ),
            (
                format!("Figure {} (SOM, report preset)", n.assignment),
                &self.preset,
            ),
            (format!("Figure {}", n.histogram), &self.histogram),
            (format!("Figure {} (QQ)", n.qq), &self.qq),
        ])
    }
}

/// A case of `n` robots and `n` targets on the plan's plane: the optimum and both SOMs,
/// drawn, and every arrangement enumerated into a histogram of `bins` bins.
pub fn case(
    plan: &ReproducePlan,
    n: usize,
    bins: usize,
    numbers: CaseFigureNumbers,
    out: &OutDir,
) -> Result<Case> {
    let inst: Instance = Generator::new(n, n).side(plan.side).generate(plan.seed)?;
    let paper = KNeuronParams::default().with_seed(plan.seed);
    let solutions = case_solutions(plan, &inst, &paper)?;
    let enumeration = analyse(&inst, bins, u128::MAX, &paper, plan.seed)?;
    let files = draw_case(out, n, numbers, &inst, &solutions, &enumeration)?;
    let costs = all_costs(&inst, u128::MAX).context("enumerating the case")?;
    let preset_cost = solutions.preset.cost;
    let tol = 1e-9 * preset_cost.max(1.0);
    let preset_percentile = 100.0 * costs.iter().filter(|&&c| c < preset_cost - tol).count() as f64
        / costs.len() as f64;
    let arrangements = if n == 3 {
        permutations(3)
            .into_iter()
            .map(|p| {
                let c = Assignment::new(p.clone()).cost(&inst);
                (p, c)
            })
            .collect()
    } else {
        Vec::new()
    };
    Ok(Case {
        size: n,
        instance: serde_json::from_str(&inst.to_json())?,
        solutions,
        enumeration,
        preset_percentile,
        arrangements,
        files,
    })
}

fn case_solutions(
    plan: &ReproducePlan,
    inst: &Instance,
    paper: &KNeuronParams,
) -> Result<CaseSolutions> {
    let preset = KNeuronParams::report_preset().with_seed(plan.seed);
    let named = |method, params: &KNeuronParams, name: &str| -> Result<Solved> {
        let som = KNeuronSom::new(params.clone())?;
        let solved = solve(method, inst, &som, plan.seed)?;
        Ok(Solved {
            method: name.into(),
            ..solved
        })
    };
    Ok(CaseSolutions {
        exact: named(Method::Exact, paper, "exact")?,
        som: named(Method::Som, paper, "som (paper defaults)")?,
        preset: named(Method::Som, &preset, "som (report preset)")?,
    })
}

fn draw_case(
    out: &OutDir,
    n: usize,
    numbers: CaseFigureNumbers,
    inst: &Instance,
    solutions: &CaseSolutions,
    enumeration: &EnumerationSummary,
) -> Result<CaseFigures> {
    let picture = |s: &Solved, stem: &str, what: &str| {
        let title = format!("{n} robots, {n} targets: {what}");
        draw(out, &format!("case{n}_{stem}"), inst, s, &title)
    };
    let exact = picture(&solutions.exact, "exact", "exact optimum")?;
    let som = picture(&solutions.som, "som", "SOM, paper defaults")?;
    let preset = picture(&solutions.preset, "som_report_preset", "SOM, report preset")?;
    let (histogram, qq) = enumeration::draw(out, &format!("case{n}_"), enumeration)?;
    Ok(CaseFigures {
        numbers,
        exact,
        som,
        preset,
        histogram,
        qq,
    })
}

/// Permutations of 0..n in lexicographic order.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    fn go(prefix: &mut Vec<usize>, n: usize, out: &mut Vec<Vec<usize>>) {
        if prefix.len() == n {
            out.push(prefix.clone());
            return;
        }
        for j in 0..n {
            if !prefix.contains(&j) {
                prefix.push(j);
                go(prefix, n, out);
                prefix.pop();
            }
        }
    }
    let mut out = Vec::new();
    go(&mut Vec::new(), n, &mut out);
    out
}

/// Both SOM presets against the optimum and a random arrangement over the plan's random
/// `n` × `n` instances.
pub fn comparison(plan: &ReproducePlan, n: usize) -> Result<Vec<MethodSummary>> {
    let mut cfg = ComparisonConfig::new(n, n, plan.instances, plan.seed.wrapping_mul(1000));
    cfg.side = plan.side;
    cfg.soms = vec![
        (
            "SOM (paper defaults)".into(),
            KNeuronParams::default().with_seed(plan.seed),
        ),
        (
            "SOM (report preset)".into(),
            KNeuronParams::report_preset().with_seed(plan.seed),
        ),
    ];
    Ok(run_comparison(&cfg)?.methods)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutations_in_the_report_order() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], [0, 1, 2]);
        assert_eq!(p[5], [2, 1, 0]);
    }
}

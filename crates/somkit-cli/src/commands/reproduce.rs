//! `somkit reproduce`: runs every experiment of the report into one folder and writes
//! `REPORT.md`, which sets the report's numbers beside ours, table by table and figure by
//! figure, with the pictures embedded by relative links.
//!
//! The report's instances were not published, so its 3 × 3 and 7 × 7 cases are redrawn as
//! seeded random instances of the same size on the same 8 × 8 plane; its arithmetic (the
//! arrangement count, the z-score) is checked on its own numbers.

use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use somkit_assign::compare::{run_comparison, ComparisonConfig, MethodSummary};
use somkit_assign::enumerate::{arrangement_count, enumerate, EnumerationOptions};
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::{exact, stats, Assignment, Instance};

use crate::args::{Common, DataArgs};
use crate::commands::assign::{draw, solve, Method, Solved};
use crate::commands::colors::{self, ColorsPlan, ColorsResult};
use crate::commands::digits::{self, DigitsPlan, DigitsResult};
use crate::commands::enumerate::{all_costs, analyse, EnumerationReport};
use crate::datasets::DataDir;
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::report::Markdown;
use crate::table::{num, small, Table};

/// Flags of `somkit reproduce`.
#[derive(Args, Debug, Clone)]
pub struct ReproduceArgs {
    /// A reduced setting (fewer epochs, digits, seeds and instances) that finishes in well
    /// under a minute.
    #[arg(long)]
    pub quick: bool,
    /// Data folder.
    #[command(flatten)]
    pub data: DataArgs,
    /// Common flags (the folder defaults to `out/report`).
    #[command(flatten)]
    pub common: Common,
}

/// The report's Table 1.1: (K, time in seconds) for M = 2, and its counts.
const REPORT_TABLE_1_1: [(usize, f64, u128, f64); 5] = [
    (2, 0.0005, 2, 1.000),
    (4, 0.0005, 14, 3.807),
    (8, 0.001488, 254, 7.988),
    (16, 0.65571, 65534, 15.999),
    (20, 13.02, 1048574, 20.000),
];

/// The sizes of the whole run.
#[derive(Debug, Clone, Serialize)]
pub struct ReproducePlan {
    /// Reduced setting.
    pub quick: bool,
    /// Seed of everything.
    pub seed: u64,
    /// Colour experiments.
    pub colors: ColorsPlan,
    /// MNIST experiment.
    pub digits: DigitsPlan,
    /// Extra K = M rows of the arrangement table.
    pub square_sizes: Vec<usize>,
    /// Random instances per size in the comparison.
    pub instances: usize,
    /// Side of the plane of the 3 × 3 and 7 × 7 cases (the report: 8).
    pub side: f64,
}

impl ReproducePlan {
    /// The full or quick setting.
    pub fn new(quick: bool, seed: u64) -> Result<Self> {
        Ok(ReproducePlan {
            quick,
            seed,
            colors: ColorsPlan::new(quick, None, seed)?,
            digits: DigitsPlan::new(quick, None, 10, seed)?,
            square_sizes: if quick {
                vec![8, 9]
            } else {
                vec![8, 9, 10, 11, 12]
            },
            instances: if quick { 20 } else { 200 },
            side: 8.0,
        })
    }
}

/// One row of Table 1.1.
#[derive(Debug, Clone, Serialize)]
pub struct CountRow {
    /// Targets.
    pub m: usize,
    /// Robots.
    pub k: usize,
    /// The report's count (`None` for rows it does not have).
    pub report_count: Option<u128>,
    /// The report's formula K!/(K − M)!·M^(K − M).
    pub report_formula: u128,
    /// M!·S(K, M).
    pub count: u128,
    /// The report's entropy.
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

/// One of the report's assignment cases redrawn.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    /// Robots = targets.
    pub size: usize,
    /// The instance as JSON.
    pub instance: serde_json::Value,
    /// Exact, SOM (paper defaults), SOM (report preset).
    pub solutions: Vec<Solved>,
    /// The enumeration (SOM marker: paper defaults).
    pub enumeration: EnumerationReport,
    /// The report preset's exact percentile among all arrangements.
    pub preset_percentile: f64,
    /// All arrangements with their costs (3 × 3 only).
    pub arrangements: Vec<(Vec<usize>, f64)>,
    /// Pictures.
    pub files: Vec<(String, String)>,
}

/// One method's figures over many instances (see [`MethodSummary`]).
#[derive(Debug, Clone, Serialize)]
pub struct MethodRow {
    /// Method name.
    pub name: String,
    /// Mean straight-line cost.
    pub mean_cost: f64,
    /// Mean relative gap to the optimum.
    pub mean_gap: f64,
    /// Worst relative gap.
    pub worst_gap: f64,
    /// Share of instances solved optimally.
    pub share_optimal: f64,
    /// Share of instances whose final assignment is feasible.
    pub feasible: f64,
    /// Share feasible by the dynamics alone.
    pub feasible_by_dynamics: f64,
    /// Share where sending every robot to its nearest target is feasible.
    pub nearest_feasible: f64,
    /// Mean epochs.
    pub mean_epochs: f64,
    /// Mean seconds per instance.
    pub mean_seconds: f64,
}

impl From<&MethodSummary> for MethodRow {
    fn from(m: &MethodSummary) -> Self {
        MethodRow {
            name: m.name.clone(),
            mean_cost: m.mean_cost,
            mean_gap: m.mean_gap,
            worst_gap: m.worst_gap,
            share_optimal: m.share_optimal,
            feasible: m.feasible,
            feasible_by_dynamics: m.feasible_by_dynamics,
            nearest_feasible: m.nearest_feasible,
            mean_epochs: m.mean_epochs,
            mean_seconds: m.mean_seconds,
        }
    }
}

/// Everything `somkit reproduce` measured.
#[derive(Debug, Clone, Serialize)]
pub struct ReproduceResult {
    /// The sizes used.
    pub plan: ReproducePlan,
    /// Table 1.1 and beyond.
    pub table_1_1: Vec<CountRow>,
    /// Colour experiments.
    pub colors: ColorsResult,
    /// MNIST experiment.
    pub digits: DigitsResult,
    /// The 3 × 3 case.
    pub case3: Case,
    /// The 7 × 7 case.
    pub case7: Case,
    /// SOM against the optimum over random 3 × 3 instances.
    pub comparison3: Vec<MethodRow>,
    /// SOM against the optimum over random 7 × 7 instances.
    pub comparison7: Vec<MethodRow>,
    /// Seconds per part.
    pub seconds: Vec<(String, f64)>,
    /// Rayon threads used.
    pub threads: usize,
}

/// Runs `somkit reproduce`.
pub fn run(args: ReproduceArgs) -> Result<()> {
    let plan = ReproducePlan::new(args.quick, args.common.seed)?;
    let data = DataDir::locate(args.data.data_dir.as_deref())?;
    let progress = Progress::new(args.common.quiet);
    let out = OutDir::new(args.common.out_dir("out/report"), args.common.svg);
    let total = Instant::now();
    let result = reproduce(&plan, &data, &out, &progress)?;
    let md = write_report(&result, total.elapsed().as_secs_f64());
    out.write_json("reproduce.json", &result)?;
    out.write("REPORT.md", md.as_bytes())?;
    if args.common.json {
        print_json(&serde_json::json!({
            "report": out.path("REPORT.md"),
            "seconds": total.elapsed().as_secs_f64(),
            "parts": result.seconds,
            "quick": plan.quick,
        }));
    } else {
        let mut t = Table::new(["part", "seconds"]);
        for (name, s) in &result.seconds {
            t.row([name.clone(), num(*s, 2)]);
        }
        t.row(["total".to_string(), num(total.elapsed().as_secs_f64(), 2)]);
        print!("{t}");
        progress.note(format!("wrote {}", out.path("REPORT.md").display()));
    }
    Ok(())
}

/// Runs every part into `out`.
pub fn reproduce(
    plan: &ReproducePlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<ReproduceResult> {
    let mut seconds = Vec::new();
    let mut timed =
        |name: &str, t: Instant| seconds.push((name.to_string(), t.elapsed().as_secs_f64()));

    let t = Instant::now();
    progress.note("Table 1.1: counting and enumerating arrangements");
    let table_1_1 = count_table(plan, progress)?;
    timed("Table 1.1 (arrangements)", t);

    let t = Instant::now();
    progress.note("Colour experiments (Section 3.1, Figures 4.1 to 4.4)");
    let colors = colors::experiment(&plan.colors, data, &out.sub("colors"), progress)?;
    timed("colours (Figures 3.2, 4.1-4.4)", t);

    let t = Instant::now();
    progress.note("MNIST experiment (Figures 4.5 and 4.6)");
    let digits = digits::experiment(&plan.digits, data, &out.sub("digits"), progress)?;
    timed("MNIST (Figures 4.5, 4.6)", t);

    let t = Instant::now();
    progress.note("Assignment cases (Figures 4.7 to 4.11)");
    let case3 = case(plan, 3, 12, &out.sub("assign"))?;
    let case7 = case(plan, 7, 50, &out.sub("assign"))?;
    timed("assignment cases (Figures 4.7-4.11)", t);

    let t = Instant::now();
    progress.note(format!(
        "SOM against the optimum on {} random instances per size",
        plan.instances
    ));
    let comparison3 = comparison(plan, 3)?;
    let comparison7 = comparison(plan, 7)?;
    timed("comparison over random instances", t);

    Ok(ReproduceResult {
        plan: plan.clone(),
        table_1_1,
        colors,
        digits,
        case3,
        case7,
        comparison3,
        comparison7,
        seconds,
        threads: rayon::current_num_threads(),
    })
}

/// K!/(K − M)!·M^(K − M), the report's formula (saturating).
pub fn report_formula(k: usize, m: usize) -> u128 {
    let mut v: u128 = 1;
    for i in (k - m + 1)..=k {
        v = v.saturating_mul(i as u128);
    }
    for _ in 0..(k - m) {
        v = v.saturating_mul(m as u128);
    }
    v
}

fn count_table(plan: &ReproducePlan, progress: &Progress) -> Result<Vec<CountRow>> {
    let mut rows = Vec::new();
    let mut bar = progress.bar(
        (REPORT_TABLE_1_1.len() + plan.square_sizes.len()) as u64,
        "arrangements",
    );
    let sizes = REPORT_TABLE_1_1
        .iter()
        .map(|&(k, s, c, h)| (k, 2, Some(s), Some(c), Some(h)))
        .chain(plan.square_sizes.iter().map(|&n| (n, n, None, None, None)));
    for (k, m, report_seconds, report_count, report_entropy) in sizes {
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
        rows.push(CountRow {
            m,
            k,
            report_count,
            report_formula: report_formula(k, m),
            count,
            report_entropy,
            entropy: (count as f64).log2(),
            report_seconds,
            seconds,
            exact_seconds,
            optimum_agrees: (e.min - opt.cost).abs() <= 1e-9 * opt.cost.max(1.0),
        });
        bar.inc(1);
    }
    bar.finish();
    Ok(rows)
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

fn case(plan: &ReproducePlan, n: usize, bins: usize, out: &OutDir) -> Result<Case> {
    let inst: Instance = Generator::new(n, n).side(plan.side).generate(plan.seed)?;
    let paper = KNeuronParams::default().with_seed(plan.seed);
    let preset = KNeuronParams::report_preset().with_seed(plan.seed);
    let mut solutions = Vec::new();
    let mut files = Vec::new();
    let exact = solve(
        Method::Exact,
        &inst,
        &KNeuronSom::new(paper.clone())?,
        plan.seed,
    )?;
    let mut som = solve(
        Method::Som,
        &inst,
        &KNeuronSom::new(paper.clone())?,
        plan.seed,
    )?;
    som.method = "som (paper defaults)".into();
    let mut som_r = solve(Method::Som, &inst, &KNeuronSom::new(preset)?, plan.seed)?;
    som_r.method = "som (report preset)".into();
    let fig = if n == 3 {
        ("4.7", "4.8")
    } else {
        ("4.9", "4.10")
    };
    for (s, stem, what) in [
        (&exact, "exact", "exact optimum"),
        (&som, "som", "SOM, paper defaults"),
        (&som_r, "som_report_preset", "SOM, report preset"),
    ] {
        let title = format!("{n} robots, {n} targets: {what}");
        files.push((
            format!("Figure {} ({what})", fig.0),
            draw(out, &format!("case{n}_{stem}"), &inst, s, &title)?,
        ));
    }
    solutions.extend([exact, som, som_r]);
    let enumeration = analyse(&inst, bins, u128::MAX, &paper, plan.seed)?;
    let (hist, qq) = crate::commands::enumerate::draw(out, &format!("case{n}_"), &enumeration)?;
    files.push((format!("Figure {}", fig.1), hist));
    files.push((
        format!("Figure {} (QQ)", if n == 3 { "4.8" } else { "4.11" }),
        qq,
    ));
    let costs = all_costs(&inst, u128::MAX).context("enumerating the case")?;
    let preset_cost = solutions[2].cost;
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

fn comparison(plan: &ReproducePlan, n: usize) -> Result<Vec<MethodRow>> {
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
    Ok(run_comparison(&cfg)?
        .methods
        .iter()
        .map(MethodRow::from)
        .collect())
}

fn file<'a>(files: &'a [(String, String)], figure: &str) -> &'a str {
    files
        .iter()
        .find(|(f, _)| f == figure)
        .map(|(_, p)| p.as_str())
        .unwrap_or("")
}

fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// Writes `REPORT.md`.
pub fn write_report(r: &ReproduceResult, total_seconds: f64) -> String {
    let mut md = Markdown::new();
    let setting = if r.plan.quick {
        "quick (reduced) setting"
    } else {
        "full setting"
    };
    md.heading(1, "somkit reproduction of the course report");
    md.para(&format!(
        "Every experiment of the report *Self-organizing maps and robot task assignment* \
         (sections 1.2, 3.1 and 4.1–4.3), rerun by `somkit reproduce` in the {setting} with seed {} \
         on {} threads in {:.1} s. Each table sets the report's number beside ours; every \
         picture is embedded below and lies beside this file. All numbers are also in \
         `reproduce.json`.",
        r.plan.seed, r.threads, total_seconds
    ));
    if r.plan.quick {
        md.para(
            "**Quick setting:** fewer epochs, digits, seeds and instances than the report; \
                 run `somkit reproduce` without `--quick` for the full experiments.",
        );
    }
    table_1_1(&mut md, r);
    greys(&mut md, &r.colors);
    sixteen(&mut md, &r.colors);
    rates(&mut md, &r.colors);
    mnist(&mut md, &r.digits);
    case3(&mut md, &r.case3);
    case7(&mut md, &r.case7);
    comparisons(&mut md, r);
    errata(&mut md);
    md.heading(2, "Run time");
    let mut t = Table::new(["part", "seconds"]);
    for (name, s) in &r.seconds {
        t.row([name.clone(), num(*s, 2)]);
    }
    t.row(["total".to_string(), num(total_seconds, 2)]);
    md.table(&t);
    md.finish().to_string()
}

fn table_1_1(md: &mut Markdown, r: &ReproduceResult) {
    md.heading(
        2,
        "Table 1.1 — how many arrangements, and how long enumerating them takes",
    );
    md.para(
        "An arrangement gives every robot one target and every target at least one robot: a \
         surjection, of which there are M!·S(K, M) (S: Stirling numbers of the second kind). \
         The report's counts are right, but its formula (1.4), K!/(K−M)!·M^(K−M), overcounts \
         (it counts an arrangement once for every way of choosing which robots 'cover' the \
         targets). Our times are for streaming every arrangement of a seeded random instance \
         (with exact minimum, maximum, mean, variance and a histogram); the report's are its \
         Python brute force on an i7-9700K. The exact optimum itself needs no enumeration: it \
         is a linear assignment problem solved in O(K³) (last column), so the problem is \
         polynomial, not NP-complete as the report says.",
    );
    let mut t = Table::new([
        "M",
        "K",
        "report χ",
        "report formula K!/(K−M)!·M^(K−M)",
        "ours M!·S(K,M)",
        "report H",
        "ours log₂χ",
        "report time (s)",
        "our enumeration (s)",
        "our exact solver (s)",
    ]);
    for row in &r.table_1_1 {
        t.row([
            row.m.to_string(),
            row.k.to_string(),
            row.report_count.map_or("—".into(), |c| c.to_string()),
            row.report_formula.to_string(),
            row.count.to_string(),
            row.report_entropy.map_or("—".into(), |h| num(h, 3)),
            num(row.entropy, 3),
            row.report_seconds.map_or("—".into(), |s| s.to_string()),
            small(row.seconds),
            small(row.exact_seconds),
        ]);
    }
    md.table(&t);
    let agree = r.table_1_1.iter().all(|x| x.optimum_agrees);
    md.para(&format!(
        "The enumerated minimum equals the exact solver's optimum on every row: {}. The rows \
         with K = M are beyond the report's table (it names 8 robots and 8 tasks as its limit).",
        if agree { "yes" } else { "**no**" }
    ));
}

fn greys(md: &mut Markdown, c: &ColorsResult) {
    let w = &c.worked_example;
    md.heading(2, "Section 3.1 and Figure 3.2 — five greys on a 4 × 5 map");
    md.para(&format!(
        "Every unit starts at mid-grey 0.5; online training presents black, dark grey, medium \
         grey, light grey and white in that order for {} epochs with α = 0.3·(1 − t/T), \
         σ = 2·(1 − t/T) and the report's neighbourhood exp(−d²/σ²).",
        c.plan.grey_epochs
    ));
    let mut t = Table::new(["quantity", "report", "ours", "note"]);
    t.row([
        "distance of black to every unit".to_string(),
        "0.866".into(),
        num(w.first_distance, 3),
        "√(3·0.5²)".into(),
    ])
    .row([
        "winner after the first update".to_string(),
        "0.35".into(),
        num(w.winner, 3),
        "0.5 + 0.3·(0 − 0.5)".into(),
    ])
    .row([
        "direct neighbour after the first update".to_string(),
        "0.35".into(),
        num(w.neighbour, 3),
        "the report evaluates h at d = 0; a direct neighbour is at d = 1: 0.5 − 0.15·e^(−1/4)"
            .into(),
    ])
    .row([
        "quantization error at the end".to_string(),
        "—".into(),
        num(c.greys_final_qe, 4),
        String::new(),
    ])
    .row([
        "topographic error at the end".to_string(),
        "—".into(),
        num(c.greys_final_te, 4),
        String::new(),
    ]);
    md.table(&t);
    md.image(
        "Figure 3.2: the greys at epochs 0, 1 and the end",
        &format!("colors/{}", file(&c.files, "Figure 3.2")),
    );
    md.image(
        "Figure 3.2: the trained map with the greys' names",
        &format!("colors/{}", file(&c.files, "Figure 3.2 (labelled)")),
    );
}

fn sixteen(md: &mut Markdown, c: &ColorsResult) {
    let s = c.plan.big_side;
    md.heading(
        2,
        &format!("Figures 4.1 and 4.2 — 16 colours on a {s} × {s} map"),
    );
    md.para(&format!(
        "A random start (uniform in the colours' bounding box), then {} epochs of online \
         training with α = 0.3·(1 − t/T) and σ = {}·(1 − t/T); each colour's name is written on \
         its best-matching unit. Figure 4.2 is a separate run of {} epochs, shown at epochs {:?}.",
        c.plan.big_epochs,
        s / 2,
        c.plan.strip_epochs,
        c.plan.strip_at
    ));
    let mut t = Table::new(["quantity", "report", "ours"]);
    t.row([
        "colours on distinct units".to_string(),
        "16 (by eye)".into(),
        format!("{} of 16", c.big_distinct_units),
    ])
    .row([
        "quantization error".to_string(),
        "—".into(),
        num(c.big_final_qe, 4),
    ])
    .row([
        "topographic error".to_string(),
        "—".into(),
        num(c.big_final_te, 4),
    ]);
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.1, random start",
                format!("colors/{}", file(&c.files, "Figure 4.1 (initial)")),
            ),
            (
                "Figure 4.1, trained",
                format!("colors/{}", file(&c.files, "Figure 4.1 (trained)")),
            ),
        ],
        420,
    );
    md.image(
        "Figure 4.2: snapshots",
        &format!("colors/{}", file(&c.files, "Figure 4.2")),
    );
}

fn rates(md: &mut Markdown, c: &ColorsResult) {
    let s = c.plan.rate_side;
    md.heading(2, "Figures 4.3 and 4.4 — learning rate against convergence");
    md.para(&format!(
        "{s} × {s} map, 16 colours, σ0 = {}, {} epochs, α = α0·(1 − t/T); the topographic \
         error is the share of colours whose best and second-best units are *not* grid \
         neighbours (the report's definition in the text is inverted). 'Epochs to TE = 0' is \
         the first epoch at which it is zero, averaged over {} seeds (the report ran one).",
        c.plan.rate_sigma, c.plan.rate_epochs, c.plan.seeds
    ));
    let report = |a: f64| -> &'static str {
        if (a - 0.1).abs() < 1e-9 {
            "16"
        } else if (a - 0.3).abs() < 1e-9 {
            "7 (Figure 4.4)"
        } else if (a - 0.9).abs() < 1e-9 {
            "1"
        } else {
            "—"
        }
    };
    let mut t = Table::new([
        "α0",
        "report: epoch of TE = 0",
        "ours: mean epoch of TE = 0",
        "ours: seeds reaching 0",
    ]);
    for x in &c.rates {
        t.row([
            num(x.rate, 1),
            report(x.rate).to_string(),
            x.mean_epochs_to_zero.map_or("—".into(), |m| num(m, 2)),
            pct(x.reached),
        ]);
    }
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.3: topographic error per epoch",
                format!("colors/{}", file(&c.files, "Figure 4.3 (curves)")),
            ),
            (
                "Figure 4.3: epochs to zero against the learning rate",
                format!("colors/{}", file(&c.files, "Figure 4.3 (rate)")),
            ),
        ],
        460,
    );
    md.para(&format!(
        "Figure 4.4: the map after {} epochs at α0 = {} (the report's text; its caption says \
         0.5) and its topographic error per epoch. Report: zero at epoch 7; ours (seed {}): {}.",
        c.plan.rate_epochs,
        c.plan.fig44_rate,
        c.plan.seed,
        c.fig44_epochs_to_zero
            .map_or("not within the run".into(), |e| format!("epoch {e}"))
    ));
    md.images(
        &[
            (
                "Figure 4.4: map",
                format!("colors/{}", file(&c.files, "Figure 4.4 (map)")),
            ),
            (
                "Figure 4.4: topographic error",
                format!("colors/{}", file(&c.files, "Figure 4.4 (error)")),
            ),
        ],
        460,
    );
}

fn mnist(md: &mut Markdown, d: &DigitsResult) {
    md.heading(
        2,
        "Figures 4.5 and 4.6 — MNIST feature map and loss per learning-rate schedule",
    );
    md.para(&format!(
        "The report trains on MNIST (60,000 digits; map size not stated) for 100 iterations, \
         which we read as 100 epochs. \
         We train on the first {} of the bundled 10,000 digits (pixels scaled to [0, 1]) and \
         classify the {} held-out ones by the majority label of their best-matching unit. Each \
         online run: {} × {} map, random-sample start, {} epochs, σ from {} to 0.5. The loss is \
         the report's √Σ‖x − w_bmu‖² over the training digits. The report's only number — the \
         exponential schedule's loss 'decreases 8551.37 after 100 iterations' — is in units we \
         cannot recover (data size and pixel scale differ), so we give our own decrease beside it.",
        d.plan.train,
        d.plan.test,
        d.plan.side,
        d.plan.side,
        d.plan.epochs,
        d.plan.side as f64 / 2.0
    ));
    let mut t = Table::new([
        "run",
        "learning rate",
        "loss at start",
        "loss at end",
        "decrease",
        "report's decrease",
        "test accuracy",
        "training s",
    ]);
    for x in &d.runs {
        t.row([
            x.name.clone(),
            x.schedule.clone(),
            num(x.loss[0], 2),
            num(*x.loss.last().unwrap_or(&f64::NAN), 2),
            num(x.loss_decrease, 2),
            if x.name.ends_with("exponential") {
                "8551.37".into()
            } else {
                "—".into()
            },
            pct(x.test_accuracy),
            num(x.train_seconds, 2),
        ]);
    }
    md.table(&t);
    md.para("The last row goes beyond the report: a larger batch-trained map (Kohonen's batch map, PCA start).");
    md.image(
        "Figure 4.5: feature map",
        &format!("digits/{}", file(&d.files, "Figure 4.5")),
    );
    md.image(
        "Figure 4.6: loss per epoch",
        &format!("digits/{}", file(&d.files, "Figure 4.6")),
    );
    md.images(
        &[
            (
                "U-matrix of the feature map",
                format!("digits/{}", file(&d.files, "Figure 4.5 (U-matrix)")),
            ),
            (
                "Batch map",
                format!("digits/{}", file(&d.files, "Batch map")),
            ),
            (
                "Batch map hits",
                format!("digits/{}", file(&d.files, "Batch map (hits)")),
            ),
        ],
        300,
    );
}

fn solution<'a>(c: &'a Case, prefix: &str) -> &'a Solved {
    c.solutions
        .iter()
        .find(|s| s.method.starts_with(prefix))
        .expect("every case has its solutions")
}

fn case3(md: &mut Markdown, c: &Case) {
    let e = &c.enumeration;
    let opt = solution(c, "exact");
    let som = solution(c, "som (paper");
    let pre = solution(c, "som (report");
    md.heading(2, "Figures 4.7 and 4.8, Table 4.2 — 3 robots and 3 targets");
    md.para(
        "The report's instance was not published; ours is a seeded random instance on the same \
         8 × 8 plane, so the costs differ while the comparison (optimum against SOM against a \
         random arrangement) is the same.",
    );
    let mut t = Table::new(["arrangement", "R0", "R1", "R2", "cost"]);
    for (i, (a, cost)) in c.arrangements.iter().enumerate() {
        let mark = if a == &opt.assignment {
            " (optimum)"
        } else {
            ""
        };
        t.row([
            format!("Arrangement{}{mark}", i + 1),
            format!("T{}", a[0]),
            format!("T{}", a[1]),
            format!("T{}", a[2]),
            num(*cost, 3),
        ]);
    }
    md.table(&t);
    let mut t = Table::new(["quantity", "report", "ours"]);
    t.row([
        "optimum (brute force / exact)".to_string(),
        "6.52".into(),
        num(opt.cost, 3),
    ])
    .row([
        "SOM cost".to_string(),
        "6.53".into(),
        format!(
            "{} (paper defaults), {} (report preset)",
            num(som.cost, 3),
            num(pre.cost, 3)
        ),
    ])
    .row([
        "SOM travelled (trajectories)".to_string(),
        "—".into(),
        som.travelled.map_or("—".into(), |v| num(v, 3)),
    ])
    .row([
        "mean over all arrangements".to_string(),
        "10.27 (Eq. 4.1; its rounded terms average 10.23)".into(),
        num(e.mean, 3),
    ])
    .row([
        "mean / SOM".to_string(),
        "1.53 (10.27/6.53 is in fact 1.57)".into(),
        num(e.mean / som.cost, 2),
    ]);
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.7: exact optimum",
                format!("assign/{}", file(&c.files, "Figure 4.7 (exact optimum)")),
            ),
            (
                "Figure 4.7: SOM",
                format!(
                    "assign/{}",
                    file(&c.files, "Figure 4.7 (SOM, paper defaults)")
                ),
            ),
        ],
        460,
    );
    md.image(
        "Figure 4.8: all arrangements",
        &format!("assign/{}", file(&c.files, "Figure 4.8")),
    );
}

fn case7(md: &mut Markdown, c: &Case) {
    let e = &c.enumeration;
    let opt = solution(c, "exact");
    let som = solution(c, "som (paper");
    let pre = solution(c, "som (report");
    let ad = &e.anderson_darling;
    let corrected = stats::z_score(14.58, 26.84, 5.172);
    md.heading(2, "Figures 4.9 to 4.11 — 7 robots and 7 targets");
    md.para(
        "Again a seeded random instance of the report's size on an 8 × 8 plane. The report's \
         z-score divides the SOM's cost by −σ without subtracting the mean; with its own numbers \
         the z-score is (14.58 − 26.84)/5.172 = −2.37, which puts the SOM at about the best 0.9 % \
         (better than about 99.1 % of arrangements), not 99.76 %. The Anderson–Darling test's null \
         hypothesis is normality, so rejecting it is evidence *against* a normal distribution — \
         the report reads it the other way round. And −2.576 is the two-sided 99 % point of the \
         normal distribution, not 'six sigma'.",
    );
    let mut t = Table::new(["quantity", "report", "report, corrected", "ours"]);
    t.row([
        "arrangements".to_string(),
        "5040".into(),
        "5040 = 7!".into(),
        e.count.to_string(),
    ])
    .row([
        "optimum".to_string(),
        "11.66".into(),
        "—".into(),
        num(opt.cost, 3),
    ])
    .row([
        "SOM cost".to_string(),
        "14.58".into(),
        "—".into(),
        format!(
            "{} (paper defaults), {} (report preset)",
            num(som.cost, 3),
            num(pre.cost, 3)
        ),
    ])
    .row([
        "mean μ".to_string(),
        "26.84".into(),
        "—".into(),
        format!(
            "{} (Hoeffding's closed form: {})",
            num(e.mean, 3),
            e.hoeffding.map_or("—".into(), |h| num(h.0, 3))
        ),
    ])
    .row([
        "standard deviation σ".to_string(),
        "5.172".into(),
        "—".into(),
        format!(
            "{} (closed form: {})",
            num(e.std, 3),
            e.hoeffding.map_or("—".into(), |h| num(h.1, 3))
        ),
    ])
    .row([
        "z-score of the SOM".to_string(),
        "−2.82 = 14.58/(−5.17)".into(),
        format!("{corrected:.2} = (14.58 − 26.84)/5.172"),
        num(e.som.z_score, 2),
    ])
    .row([
        "share of arrangements cheaper than the SOM".to_string(),
        "0.24 % (from z = −2.82)".into(),
        format!(
            "{:.2} % (normal approximation)",
            100.0 * stats::normal_cdf(corrected)
        ),
        format!(
            "{:.2} % exact ({:.2} % normal approximation)",
            e.som.percentile, e.som.normal_percentile
        ),
    ])
    .row([
        "report preset: share cheaper".to_string(),
        "—".into(),
        "—".into(),
        format!("{:.2} %", c.preset_percentile),
    ])
    .row([
        "Anderson–Darling".to_string(),
        "'reject H0 at 0.005, so normal'".into(),
        "rejecting H0 means not normal".into(),
        format!(
            "A² = {:.3} over {}: {}",
            ad.statistic, ad.sample, ad.reading
        ),
    ]);
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.9: exact optimum",
                format!("assign/{}", file(&c.files, "Figure 4.9 (exact optimum)")),
            ),
            (
                "Figure 4.9: SOM",
                format!(
                    "assign/{}",
                    file(&c.files, "Figure 4.9 (SOM, paper defaults)")
                ),
            ),
            (
                "Figure 4.9: SOM, report preset",
                format!(
                    "assign/{}",
                    file(&c.files, "Figure 4.9 (SOM, report preset)")
                ),
            ),
        ],
        320,
    );
    md.images(
        &[
            (
                "Figure 4.10: all arrangements",
                format!("assign/{}", file(&c.files, "Figure 4.10")),
            ),
            (
                "Figure 4.11: normal QQ plot",
                format!("assign/{}", file(&c.files, "Figure 4.11 (QQ)")),
            ),
        ],
        460,
    );
}

fn comparison_table(methods: &[MethodRow]) -> Table {
    let mut t = Table::new([
        "method",
        "mean cost",
        "mean gap",
        "worst gap",
        "optimal",
        "feasible by dynamics",
        "nearest target feasible",
        "mean epochs",
        "mean ms",
    ]);
    for m in methods {
        t.row([
            m.name.clone(),
            num(m.mean_cost, 3),
            pct(m.mean_gap),
            pct(m.worst_gap),
            pct(m.share_optimal),
            pct(m.feasible_by_dynamics),
            pct(m.nearest_feasible),
            num(m.mean_epochs, 1),
            num(1000.0 * m.mean_seconds, 3),
        ]);
    }
    t
}

fn comparisons(md: &mut Markdown, r: &ReproduceResult) {
    md.heading(2, "Beyond the report — the SOM on many random instances");
    md.para(&format!(
        "One instance says little, so here are {} seeded random instances per size on the \
         8 × 8 plane. 'Gap' is (cost − optimum)/optimum; 'feasible by dynamics' is the share of \
         runs whose SOM dynamics alone left every robot on a distinct target (the others are \
         completed to a feasible assignment and the extra travel counted); 'nearest target \
         feasible' is what the report's code would have ended with by sending every robot to \
         its nearest target. The report preset has no snapping (η = 0), so its robots end \
         near, never exactly on, a target, and every one of its runs is completed.",
        r.plan.instances
    ));
    md.heading(3, "3 robots, 3 targets");
    md.table(&comparison_table(&r.comparison3));
    md.heading(3, "7 robots, 7 targets");
    md.table(&comparison_table(&r.comparison7));
}

fn errata(md: &mut Markdown) {
    md.heading(2, "What the report got wrong, and what somkit does instead");
    md.bullets([
        "Formula (1.4), K!/(K−M)!·M^(K−M), overcounts the arrangements; its table's numbers are \
         M!·S(K, M), which is what we count.",
        "The problem is not NP-complete: with K ≥ M it is a linear assignment problem, solved \
         exactly in O(K³).",
        "The z-score must subtract the mean: (x − μ)/σ, giving −2.37, not −2.82, for the 7 × 7 case.",
        "The Anderson–Darling test's null hypothesis is normality: a small p-value is evidence \
         against it. And 2.576 is the two-sided 99 % normal quantile, not 'six sigma'.",
        "The topographic error counts the samples whose best and second-best units are *not* \
         neighbours.",
        "The SOM's neighbourhood is exp(−d²/G(t)²) (the report drops the square), and its \
         workload term (Zhu & Yang's K·M-neuron SOM) is (L_k − V)/(1 + V), not (L + V)/(1 + V).",
        "The report's code stops after 8 epochs and can leave a robot off target or two robots \
         on one target; every somkit SOM run ends feasible and says when a completion was needed \
         (see the comparison above).",
        "Section 3.1's neighbour update evaluates the neighbourhood at distance 0; a direct \
         neighbour is at distance 1.",
    ]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_formula_overcounts_its_own_table() {
        let formula: Vec<u128> = [2, 4, 8, 16, 20]
            .iter()
            .map(|&k| report_formula(k, 2))
            .collect();
        assert_eq!(formula, [2, 48, 3584, 3_932_160, 99_614_720]);
        for (k, _, count, _) in REPORT_TABLE_1_1 {
            assert_eq!(arrangement_count(k, 2), Some(count));
        }
    }

    #[test]
    fn permutations_in_the_report_order() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], [0, 1, 2]);
        assert_eq!(p[5], [2, 1, 0]);
    }
}

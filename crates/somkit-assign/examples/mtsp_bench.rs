//! The routing bench: every method on the public mTSP benchmarks, against best-known values.
//!
//! ```text
//! cargo run --release -p somkit-assign --example mtsp_bench -- [--suite set1|set2|necula]...
//!     [--time S] [--cpu] [--seed S] [--methods a,b,..] [--only NAME] [--max-nodes N]
//!     [--out FILE.md]
//! ```
//! `--time` is the baseline's budget per instance, wall-clock, or with `--cpu` the
//! process's CPU time (on a loaded machine, the computing time a quiet one would give).
//! Suites: `set1` (the 41 min-max instances of Set I), `set2` (Set II instances up to
//! `--max-nodes`, default 2,392, min-max), `necula` (min-sum with route-size bounds: eil51, berlin52, eil76,
//! rat99 with 2, 3, 5, 7 salesmen). The data is read from `$SOMKIT_MTSP_DATA` or
//! `../shared/data/mtsp` beside the repository. Tables go to stdout (and `--out`).

#[path = "../tests/mtsp_data.rs"]
mod mtsp_data;

use std::fmt::Write as _;
use std::time::Duration;

use somkit_assign::routing::mtsp::{
    methods::{self, RunParams},
    search::{self, Budget},
    Method, MtspInstance, Objective,
};

struct Row {
    instance: String,
    m: usize,
    n: usize,
    best: f64,
    proven: bool,
    inst: MtspInstance,
}

struct Options {
    suites: Vec<String>,
    time: f64,
    seed: u64,
    methods: Vec<Method>,
    only: Option<String>,
    max_nodes: usize,
    cpu: bool,
    out: Option<String>,
}

fn options() -> Options {
    let mut o = Options {
        suites: Vec::new(),
        time: 10.0,
        seed: 0,
        methods: Method::ALL.to_vec(),
        only: None,
        max_nodes: 2392,
        cpu: false,
        out: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--suite" => o.suites.push(value()),
            "--time" => o.time = value().parse().expect("--time S"),
            "--seed" => o.seed = value().parse().expect("--seed S"),
            "--methods" => {
                o.methods = value()
                    .split(',')
                    .map(|m| m.parse().expect("a method name"))
                    .collect()
            }
            "--only" => o.only = Some(value()),
            "--cpu" => o.cpu = true,
            "--max-nodes" => o.max_nodes = value().parse().expect("--max-nodes N"),
            "--out" => o.out = Some(value()),
            other => panic!("unknown argument {other}"),
        }
    }
    if o.suites.is_empty() {
        o.suites.push("set1".into());
    }
    o
}

fn main() {
    let o = options();
    let Some(dir) = mtsp_data::data_dir() else {
        return;
    };
    let mut report = String::new();
    for suite in &o.suites {
        let (objective, rows) = suite_rows(&dir, suite, o.max_nodes);
        let rows: Vec<Row> = rows
            .into_iter()
            .filter(|r| {
                o.only
                    .as_ref()
                    .is_none_or(|n| r.instance.split(' ').next() == Some(n))
            })
            .collect();
        let table = run_suite(suite, objective, &rows, &o);
        print!("{table}");
        report.push_str(&table);
    }
    if let Some(path) = &o.out {
        std::fs::write(path, report).expect("write the report");
    }
}

fn suite_rows(dir: &std::path::Path, suite: &str, max_nodes: usize) -> (Objective, Vec<Row>) {
    match suite {
        "set1" | "set2" => {
            let files = mtsp_data::mils_instances(dir);
            let set = if suite == "set1" { "I" } else { "II" };
            let rows = mtsp_data::minmax_rows(dir)
                .into_iter()
                .filter(|r| r.set == set && (set == "I" || r.nodes <= max_nodes))
                .map(|r| Row {
                    inst: mtsp_data::mils_instance(&files, &r.instance, r.m),
                    instance: r.instance,
                    m: r.m,
                    n: r.nodes,
                    best: r.best,
                    proven: r.proven_optimal,
                })
                .collect();
            (Objective::MinMax, rows)
        }
        "necula" => {
            let rows = mtsp_data::necula_rows(dir)
                .into_iter()
                .map(|r| {
                    let inst = mtsp_data::lkh3_instance(dir, &r.instance, r.m)
                        .with_route_sizes(r.min_size, r.max_size)
                        .expect("feasible bounds");
                    Row {
                        n: inst.num_nodes(),
                        inst,
                        instance: format!("{} [{}..{}]", r.instance, r.min_size, r.max_size),
                        m: r.m,
                        best: r.best,
                        proven: false,
                    }
                })
                .collect();
            (Objective::TotalLength, rows)
        }
        other => panic!("unknown suite {other} (set1, set2, necula)"),
    }
}

/// Runs `method`; a SOM followed by the local search reuses the SOM's run just before
/// (its time then counts the SOM and the local search).
fn run_method(
    inst: &MtspInstance,
    method: Method,
    params: &RunParams,
    last_som: &mut Option<methods::RunOutcome>,
) -> methods::RunOutcome {
    let plain = match method {
        Method::KmSomLs => Some(Method::KmSom),
        Method::RingSomLs => Some(Method::RingSom),
        Method::TourSomLs => Some(Method::TourSom),
        _ => None,
    };
    if let (Some(p), Some(som)) = (plain, last_som.as_ref()) {
        if som.method == p {
            let started = std::time::Instant::now();
            let (routes, evaluation) =
                search::improve(inst, params.objective, som.routes.clone()).expect("improve");
            return methods::RunOutcome {
                method,
                routes,
                evaluation,
                elapsed: som.elapsed + started.elapsed(),
                ..som.clone()
            };
        }
    }
    let out = methods::run(inst, method, params).expect("a method run");
    *last_som = Some(out.clone());
    out
}

fn gap(value: f64, best: f64) -> f64 {
    100.0 * (value - best) / best
}

/// Runs every method on every row; returns the Markdown table and its summary.
fn run_suite(suite: &str, objective: Objective, rows: &[Row], o: &Options) -> String {
    let params = RunParams {
        objective,
        budget: if o.cpu {
            Budget::cpu_time(Duration::from_secs_f64(o.time))
        } else {
            Budget::time(Duration::from_secs_f64(o.time))
        },
        seed: o.seed,
    };
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\n### {suite}: {} ({} rows, baseline {} s of {} time per instance, seed {})\n",
        match objective {
            Objective::MinMax => "min-max",
            Objective::TotalLength => "min-sum",
        },
        rows.len(),
        o.time,
        if o.cpu { "CPU" } else { "wall-clock" },
        o.seed
    );
    let mut head = String::from("| instance | m | n | best known |");
    let mut rule = String::from("|---|---:|---:|---:|");
    for m in &o.methods {
        let _ = write!(head, " {m} | gap % | s |");
        rule.push_str("---:|---:|---:|");
    }
    let base = o.methods.iter().position(|&m| m == Method::Baseline);
    let soms: Vec<usize> = (0..o.methods.len())
        .filter(|&i| {
            matches!(
                o.methods[i],
                Method::KmSom | Method::RingSom | Method::TourSom
            )
        })
        .collect();
    if base.is_some() {
        for &s in &soms {
            let _ = write!(head, " {} vs baseline % |", o.methods[s]);
            rule.push_str("---:|");
        }
    }
    let _ = writeln!(out, "{head}\n{rule}");
    let mut gaps = vec![Vec::new(); o.methods.len()];
    let mut proven_hits = vec![(0, 0); o.methods.len()];
    for r in rows {
        let mut line = format!(
            "| {}{} | {} | {} | {:.2} |",
            r.instance,
            if r.proven { " *" } else { "" },
            r.m,
            r.n,
            r.best
        );
        let mut values = Vec::new();
        let mut before_ls: Option<methods::RunOutcome> = None;
        for (i, &m) in o.methods.iter().enumerate() {
            let res = run_method(&r.inst, m, &params, &mut before_ls);
            let v = res.evaluation.value(objective);
            let g = gap(v, r.best);
            gaps[i].push(g);
            if r.proven {
                // Optimal when it reaches the instance's own lower bound (the table rounds).
                proven_hits[i].1 += 1;
                let lb = r.inst.minmax_lower_bound();
                if v <= lb * (1.0 + 1e-9) {
                    proven_hits[i].0 += 1;
                }
            }
            values.push(v);
            let _ = write!(
                line,
                " {v:.2} | {g:.2} | {:.1} |",
                res.elapsed.as_secs_f64()
            );
            eprintln!(
                "{} m={} {}: {v:.3} ({g:+.2} %) in {:.1} s{}",
                r.instance,
                r.m,
                m,
                res.elapsed.as_secs_f64(),
                if res.iterations > 0 {
                    format!(", {} iterations", res.iterations)
                } else {
                    String::new()
                }
            );
        }
        if let Some(b) = base {
            for &s in &soms {
                let _ = write!(line, " {:.2} |", gap(values[s], values[b]));
            }
        }
        let _ = writeln!(out, "{line}");
    }
    let _ = writeln!(
        out,
        "\n| method | mean gap % | worst gap % | proven-optimal rows (*) at the lower bound |\n|---|---:|---:|---:|"
    );
    for (i, m) in o.methods.iter().enumerate() {
        let g = &gaps[i];
        if g.is_empty() {
            continue;
        }
        let mean = g.iter().sum::<f64>() / g.len() as f64;
        let worst = g.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let _ = writeln!(
            out,
            "| {m} | {mean:.2} | {worst:.2} | {} of {} |",
            proven_hits[i].0, proven_hits[i].1
        );
    }
    out
}

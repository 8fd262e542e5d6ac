//! Tables 2–4 and the other experiments, ours beside the paper's.
//!
//! `cargo run --release -p somkit-forage --example tables -- [RUNS] [SEED] [EXPERIMENT...] [--methods a,b] [--repaired | --calibrated | --tuned] [--random-k K]`
use std::time::Instant;

use somkit_forage::experiment::{run_experiment, Experiment};
use somkit_forage::{Method, MethodConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: usize = args.first().map_or(Ok(200), |a| a.parse())?;
    let seed: u64 = args.get(1).map_or(Ok(1), |a| a.parse())?;
    let mut methods = Method::PAPER.to_vec();
    let mut names = Vec::new();
    let mut config = MethodConfig::default();
    let mut markdown = false;
    let mut it = args.iter().skip(2);
    while let Some(a) = it.next() {
        if a == "--markdown" {
            markdown = true;
        } else if a == "--repaired" || a == "--calibrated" || a == "--tuned" {
            let k = config.random.rule;
            config = match a.as_str() {
                "--repaired" => MethodConfig::repaired(),
                "--calibrated" => MethodConfig::calibrated(),
                _ => MethodConfig::tuned(),
            };
            config.random.rule = k;
        } else if a == "--random-k" {
            let k = it.next().ok_or("--random-k needs a number")?.parse()?;
            config.random.rule = somkit_forage::policy::RandomRule::BestOfK { k };
        } else if a == "--methods" {
            let list = it.next().ok_or("--methods needs a list")?;
            methods = list.split(',').map(str::parse).collect::<Result<_, _>>()?;
        } else {
            names.push(a.clone());
        }
    }
    let experiments: Vec<Experiment> = if names.is_empty() {
        Experiment::TABLED.to_vec()
    } else {
        names
            .iter()
            .map(|n| Experiment::parse(n))
            .collect::<Result<_, _>>()?
    };
    for e in experiments {
        let t = Instant::now();
        let r = run_experiment(&e, &methods, runs, seed, &config)?;
        if markdown {
            print_markdown(&r);
            continue;
        }
        println!(
            "{} ({} runs, seed {}, cap {}): {:.2} s",
            r.title,
            runs,
            seed,
            r.cap,
            t.elapsed().as_secs_f64()
        );
        println!(
            "  {:<14} {:>6} {:>6} {:>7} {:>7} {:>6} {:>7} {:>8} {:>8}",
            "method", "max", "min", "mean", "sd", "failed", "median", "capped", "dist"
        );
        for row in &r.rows {
            let s = &row.summary;
            let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
            println!(
                "  {:<14} {:>6} {:>6} {:>7} {:>7} {:>6} {:>7} {:>8} {:>8}",
                row.method.label(),
                f(s.max),
                f(s.min),
                f(s.mean),
                f(s.sd),
                s.failed,
                f(s.median),
                f(s.mean_capped),
                f(row.mean_travelled)
            );
        }
    }
    Ok(())
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("–".to_string(), |v| format!("{v:.1}"))
}

/// The paper's table (when there is one) beside ours, then every other method.
fn print_markdown(r: &somkit_forage::experiment::ExperimentResult) {
    println!("**{}**, {} runs, seed {}:\n", r.title, r.runs, r.seed);
    if let Some(table) = somkit_forage::paper::TABLES
        .iter()
        .find(|t| t.experiment == r.experiment)
    {
        println!(
            "| | FCGA paper | FCGA ours | PCGA paper | PCGA ours | Random paper | Random ours |"
        );
        println!("|---|---|---|---|---|---|---|");
        let ours: Vec<_> = Method::PAPER
            .iter()
            .map(|&m| r.row(m).map(|row| &row.summary))
            .collect();
        let line = |name: &str,
                    paper: &dyn Fn(usize) -> String,
                    us: &dyn Fn(&somkit_forage::stats::Summary) -> String| {
            let cells: Vec<String> = (0..3)
                .map(|k| format!("{} | {}", paper(k), ours[k].map_or("–".into(), us)))
                .collect();
            println!("| {name} | {} |", cells.join(" | "));
        };
        line("max", &|k| format!("{:.0}", table.rows[k].max), &|s| {
            fmt(s.max)
        });
        line("min", &|k| format!("{:.0}", table.rows[k].min), &|s| {
            fmt(s.min)
        });
        line("mean", &|k| format!("{:.1}", table.rows[k].mean), &|s| {
            fmt(s.mean)
        });
        line(
            "SD",
            &|k| format!("{:.2}", table.rows[k].sd),
            &|s| fmt(s.sd),
        );
        line(
            "failed",
            &|k| format!("{} / 10", table.rows[k].failed),
            &|s| format!("{} / {}", s.failed, s.runs),
        );
        println!();
    }
    println!("| method | mean steps (successes) | failed | median (censored) | mean, failures at {} | team path (successes) |", r.cap);
    println!("|---|---|---|---|---|---|");
    for row in &r.rows {
        let s = &row.summary;
        println!(
            "| {} | {} | {} / {} | {} | {} | {} |",
            row.method.label(),
            fmt(s.mean),
            s.failed,
            s.runs,
            fmt(s.median),
            fmt(s.mean_capped),
            fmt(row.mean_travelled)
        );
    }
    println!();
}

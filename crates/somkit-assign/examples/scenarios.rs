//! Prints the scenario table of the README: the K·M-neuron SOM against the baselines on
//! every scenario of `data/scenarios/`, each run with seeds 1..=N (the seed drives the
//! random walks and the SOM's presentation order).
//!
//! `cargo run --release -p somkit-assign --example scenarios -- [N] [DIR]` (defaults 20 and
//! the workspace's `data/scenarios`).
use std::path::PathBuf;

use somkit_assign::simulate::{compare, Scenario, ScenarioComparison, Status};

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn fmt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.digits$}"))
}

fn pct(v: Option<f64>) -> String {
    v.map_or("–".into(), |x| format!("{:+.1} %", 100.0 * x))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seeds: u64 = args.first().and_then(|s| s.parse().ok()).unwrap_or(20);
    let dir = args
        .get(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/scenarios"));
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    println!(
        "| scenario | planner | completed | mean completion step | mean total distance | mean max path | mean balance | SOM gap: total | SOM gap: max path | SOM gap: completion |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for file in files {
        let scenario = Scenario::from_json(&std::fs::read_to_string(&file)?)?;
        let runs: Vec<ScenarioComparison> = (1..=seeds)
            .map(|seed| compare(&scenario, seed).map(|(_, c)| c))
            .collect::<Result<_, _>>()?;
        for p in 0..runs[0].runs.len() {
            let rows: Vec<_> = runs.iter().map(|c| &c.runs[p]).collect();
            let completed: Vec<_> = rows.iter().filter(|r| r.status.is_completed()).collect();
            let infeasible = rows
                .iter()
                .filter(|r| matches!(r.status, Status::Infeasible { .. }))
                .count();
            let status = if infeasible > 0 {
                format!(
                    "{}/{} ({} infeasible)",
                    completed.len(),
                    rows.len(),
                    infeasible
                )
            } else {
                format!("{}/{}", completed.len(), rows.len())
            };
            let steps: Vec<f64> = completed
                .iter()
                .filter_map(|r| r.completion_step.map(|s| s as f64))
                .collect();
            let total: Vec<f64> = rows.iter().map(|r| r.total_distance).collect();
            let max: Vec<f64> = rows.iter().map(|r| r.max_path).collect();
            let bal: Vec<f64> = rows.iter().filter_map(|r| r.balance).collect();
            let (g_total, g_max, g_done) = if p == 0 {
                ("".to_string(), "".to_string(), "".to_string())
            } else {
                let g: Vec<_> = runs.iter().map(|c| &c.gaps[p - 1]).collect();
                let m = |f: &dyn Fn(&somkit_assign::simulate::Gap) -> Option<f64>| {
                    mean(&g.iter().filter_map(|x| f(x)).collect::<Vec<_>>())
                };
                (
                    pct(m(&|x| x.total_distance)),
                    pct(m(&|x| x.max_path)),
                    pct(m(&|x| x.completion)),
                )
            };
            let regimes = rows.iter().fold((0, 0), |a, r| {
                (a.0 + r.regimes.assignment, a.1 + r.regimes.routing)
            });
            let kind = match (p, regimes) {
                (0, _) => String::new(),
                (_, (_, 0)) => " — exact".into(),
                (_, (0, _)) => " — heuristic".into(),
                _ => " — exact + heuristic".into(),
            };
            println!(
                "| {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} |",
                scenario.name,
                rows[0].planner,
                kind,
                status,
                fmt(mean(&steps), 1),
                fmt(mean(&total), 3),
                fmt(mean(&max), 3),
                fmt(mean(&bal), 2),
                g_total,
                g_max,
                g_done
            );
        }
    }
    Ok(())
}

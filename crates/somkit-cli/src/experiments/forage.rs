//! Foraging (Ni & Yang 2012, `somkit-forage`): the paper's experiments as tables beside its
//! published numbers, one scenario's runs, and their pictures. Shared by `somkit forage`
//! and `somkit reproduce`.

use anyhow::{Context, Result};
use serde::Serialize;
use somkit_forage::batch::Batch;
use somkit_forage::experiment::{method_seed, run_one, Experiment, ExperimentResult};
use somkit_forage::paper::{PaperRow, PaperTable, TABLES};
use somkit_forage::stats::Summary;
use somkit_forage::{Method, MethodConfig, RunResult, Scenario};
use somkit_viz::{draw_forage, ForageOptions, ForageScene};

use crate::animation::GifWriter;
use crate::output::OutDir;
use crate::progress::Progress;
use crate::table::{num, Table};

/// Size of a picture (and of an animation frame) in pixels: the grid is 2 : 3.
pub const PICTURE_SIZE: (u32, u32) = (640, 800);

/// The steps of the paper's snapshots (Figs. 5, 8, 10: after 10 and 20 steps).
pub const SNAPSHOTS: [usize; 2] = [10, 20];

/// Runs experiments for `methods`, `runs` repetitions each, through `batch` (which runs a
/// row it already holds only once).
pub fn tables(
    batch: &mut Batch,
    experiments: &[Experiment],
    methods: &[Method],
    runs: usize,
    seed: u64,
    config: &MethodConfig,
    progress: &Progress,
) -> Result<Vec<ExperimentResult>> {
    experiments
        .iter()
        .map(|e| {
            progress.note(format!("foraging experiment {}: {runs} runs", e.name()));
            batch
                .run(e, methods, runs, seed, config)
                .with_context(|| format!("experiment {}", e.name()))
        })
        .collect()
}

/// The paper's table of an experiment, if it has one.
pub fn paper_table(result: &ExperimentResult) -> Option<&'static PaperTable> {
    TABLES.iter().find(|t| t.experiment == result.experiment)
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |v| num(v, digits))
}

/// One row per method: the paper-style statistics over successes, the failures, the
/// censored figures and the team's path.
pub fn summary_table(result: &ExperimentResult) -> Table {
    let mut t = Table::new([
        "method",
        "max",
        "min",
        "mean",
        "SD",
        "failed",
        "median (censored)",
        "mean, failures at cap",
        "team path",
    ]);
    for row in &result.rows {
        let s = &row.summary;
        t.row([
            row.method.label().to_string(),
            opt(s.max, 0),
            opt(s.min, 0),
            opt(s.mean, 1),
            opt(s.sd, 2),
            format!("{} / {}", s.failed, s.runs),
            opt(s.median, 1),
            opt(s.mean_capped, 1),
            opt(row.mean_travelled, 1),
        ]);
    }
    t
}

/// The paper's table beside ours: one row per statistic, a paper and an ours column per
/// method of the paper.
pub fn beside_paper(result: &ExperimentResult, paper: &PaperTable) -> Table {
    let mut headers = vec!["".to_string()];
    for m in Method::PAPER {
        headers.push(format!("{} paper", m.label()));
        headers.push(format!("{} ours", m.label()));
    }
    let mut t = Table::new(headers);
    let ours: Vec<Option<&Summary>> = Method::PAPER
        .iter()
        .map(|&m| result.row(m).map(|r| &r.summary))
        .collect();
    type OurCell = fn(&Summary) -> String;
    type PaperCell = fn(&PaperRow) -> String;
    let rows: [(&str, PaperCell, OurCell); 5] = [
        ("max", |p| num(p.max, 0), |s| opt(s.max, 0)),
        ("min", |p| num(p.min, 0), |s| opt(s.min, 0)),
        ("mean", |p| num(p.mean, 1), |s| opt(s.mean, 1)),
        ("SD", |p| num(p.sd, 2), |s| opt(s.sd, 2)),
        (
            "failed",
            |p| format!("{} / 10", p.failed),
            |s| format!("{} / {}", s.failed, s.runs),
        ),
    ];
    for (name, paper_cell, our_cell) in rows {
        let mut cells = vec![name.to_string()];
        for (k, s) in ours.iter().enumerate() {
            cells.push(paper_cell(&paper.rows[k]));
            cells.push(s.map_or("–".into(), our_cell));
        }
        t.row(cells);
    }
    t
}

/// One method's run of a scenario.
#[derive(Debug, Clone, Serialize)]
pub struct ScenarioRun {
    pub method: Method,
    pub result: RunResult,
}

/// Runs each method once on a scenario (method streams from `seed`, repetition 0).
pub fn scenario_runs(
    scenario: &Scenario,
    methods: &[Method],
    seed: u64,
    config: &MethodConfig,
) -> Result<Vec<ScenarioRun>> {
    methods
        .iter()
        .map(|&method| {
            let result = run_one(scenario, method, config, method_seed(seed, 0, method))
                .with_context(|| format!("method {method}"))?;
            Ok(ScenarioRun { method, result })
        })
        .collect()
}

/// The scenario and the run as they stand after `step` (clamped to the run's end).
fn scene_at<'a>(
    scenario: &Scenario,
    r: &RunResult,
    step: usize,
    buffers: &'a mut SceneBuffers,
) -> ForageScene<'a> {
    let step = step.min(r.outcome.steps());
    let ws = scenario.workspace();
    let d = scenario.districts();
    buffers.cuts_x = d.cuts_x(&ws);
    buffers.cuts_y = d.cuts_y(&ws);
    buffers.obstacles = scenario.obstacles().iter().map(|c| (c.x, c.y)).collect();
    buffers.targets = scenario.targets().iter().map(|c| (c.x, c.y)).collect();
    buffers.found = r
        .found_at
        .iter()
        .map(|f| f.is_some_and(|s| s <= step))
        .collect();
    buffers.paths = r
        .trajectories
        .iter()
        .map(|t| t[..=step].iter().map(|c| (c.x, c.y)).collect())
        .collect();
    buffers.broken = r
        .broken_after
        .iter()
        .map(|b| b.is_some_and(|s| s <= step))
        .collect();
    ForageScene {
        width: ws.width(),
        height: ws.height(),
        cuts_x: &buffers.cuts_x,
        cuts_y: &buffers.cuts_y,
        obstacles: &buffers.obstacles,
        targets: &buffers.targets,
        found: &buffers.found,
        trajectories: &buffers.paths,
        broken: &buffers.broken,
    }
}

#[derive(Default)]
struct SceneBuffers {
    cuts_x: Vec<f64>,
    cuts_y: Vec<f64>,
    obstacles: Vec<(i32, i32)>,
    targets: Vec<(i32, i32)>,
    found: Vec<bool>,
    paths: Vec<Vec<(i32, i32)>>,
    broken: Vec<bool>,
}

fn title(scenario: &Scenario, run: &ScenarioRun, step: usize) -> String {
    let r = &run.result;
    let step = step.min(r.outcome.steps());
    let found = r
        .found_at
        .iter()
        .filter(|f| f.is_some_and(|s| s <= step))
        .count();
    format!(
        "{} · {} · step {step}: {found}/{} targets",
        scenario.name().unwrap_or("scenario"),
        run.method.label(),
        r.found_at.len()
    )
}

/// Draws a run after `step` as `<stem>.png`; returns the file name.
pub fn draw_at(
    out: &OutDir,
    stem: &str,
    scenario: &Scenario,
    run: &ScenarioRun,
    step: usize,
) -> Result<String> {
    let mut buffers = SceneBuffers::default();
    let scene = scene_at(scenario, &run.result, step, &mut buffers);
    let options = ForageOptions {
        title: title(scenario, run, step),
        size: PICTURE_SIZE,
        labels: true,
    };
    out.picture(stem, |p| draw_forage(p, &scene, &options))
}

/// The pictures of a run: the whole run, and the snapshots after 10 and 20 steps when the
/// run lasted longer; returns the file names.
pub fn draw_run(out: &OutDir, scenario: &Scenario, run: &ScenarioRun) -> Result<Vec<String>> {
    let name = run.method.name();
    let mut files = vec![draw_at(
        out,
        &format!("forage_{name}"),
        scenario,
        run,
        usize::MAX,
    )?];
    for s in SNAPSHOTS {
        if run.result.outcome.steps() > s {
            files.push(draw_at(
                out,
                &format!("forage_{name}_step{s}"),
                scenario,
                run,
                s,
            )?);
        }
    }
    Ok(files)
}

/// Draws every step of a run (at most `frames`, spread evenly) into `frames_<method>/` and
/// assembles `forage_<method>.gif`; returns the files written.
pub fn animate(
    out: &OutDir,
    scenario: &Scenario,
    run: &ScenarioRun,
    frames: usize,
    progress: &Progress,
) -> Result<Vec<String>> {
    let last = run.result.outcome.steps();
    let n = frames.min(last + 1).max(1);
    let steps: Vec<usize> = if n == 1 {
        vec![last]
    } else {
        (0..n)
            .map(|i| ((i * last) as f64 / (n - 1) as f64).round() as usize)
            .collect()
    };
    let name = run.method.name();
    let dir = out.sub(&format!("frames_{name}"));
    let mut gif = GifWriter::new(PICTURE_SIZE)?;
    let mut written = Vec::with_capacity(steps.len() + 1);
    let mut bar = progress.bar(steps.len() as u64, "frames");
    for (i, &s) in steps.iter().enumerate() {
        let png = draw_at(&dir, &format!("frame_{i:04}"), scenario, run, s)?;
        let delay = if i + 1 == steps.len() { 150 } else { 10 };
        gif.add_png(&dir.staged(&png)?, delay)?;
        written.push(format!("frames_{name}/{png}"));
        bar.inc(1);
    }
    bar.finish();
    let gif_name = format!("forage_{name}.gif");
    out.write(&gif_name, &gif.finish()?)?;
    written.push(gif_name);
    Ok(written)
}

/// The foraging part of `somkit reproduce`: Tables 2–4 with the faithful defaults, and
/// Tables 2–4 and the sensitivity runs with the tuned reading. (The repaired reading and the
/// faithful and repaired sensitivity runs, which fail most runs, are in the crate README;
/// they would double the section's cost.)
#[derive(Debug, Clone, Serialize)]
pub struct ForageReproduction {
    /// Repetitions per experiment.
    pub runs: usize,
    /// Tables 2–4 (4.1–4.3), every method, defaults.
    pub tables: Vec<ExperimentResult>,
    /// The same with [`MethodConfig::tuned`].
    pub tables_tuned: Vec<ExperimentResult>,
    /// FCGA on the R_t and w1/w2 runs, tuned.
    pub sensitivity_tuned: Vec<ExperimentResult>,
}

/// Runs the foraging part with `runs` repetitions per experiment.
pub fn reproduction(runs: usize, seed: u64, progress: &Progress) -> Result<ForageReproduction> {
    let sensitivity: Vec<Experiment> = Experiment::field_radii()
        .into_iter()
        .chain(Experiment::weights())
        .collect();
    let methods = [
        Method::Fcga,
        Method::Pcga,
        Method::Random,
        Method::SomOracle,
        Method::SomSensed,
    ];
    // One batch: the R_t = 10 and (300, 100) rows are FCGA's row of Table 2, run once.
    let mut batch = Batch::new();
    let (faithful, tuned) = (MethodConfig::default(), MethodConfig::tuned());
    let tables_faithful = tables(
        &mut batch,
        &Experiment::TABLED,
        &methods,
        runs,
        seed,
        &faithful,
        progress,
    )?;
    let tables_tuned = tables(
        &mut batch,
        &Experiment::TABLED,
        &methods,
        runs,
        seed,
        &tuned,
        progress,
    )?;
    let sensitivity_tuned = tables(
        &mut batch,
        &sensitivity,
        &[Method::Fcga],
        runs,
        seed,
        &tuned,
        progress,
    )?;
    Ok(ForageReproduction {
        runs,
        tables: tables_faithful,
        tables_tuned,
        sensitivity_tuned,
    })
}

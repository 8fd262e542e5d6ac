//! `somkit simulate`: runs a task-assignment scenario (targets that move, robots that break
//! down, targets that appear) with the K·M-neuron SOM and the baselines, prints the
//! comparison (or one JSON object), and draws each planner's trajectories and an animation
//! of one run (a PNG frame sequence and a GIF).

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use somkit_assign::simulate::{
    compare_with, Event, RunOptions, Scenario, ScenarioComparison, SimulationResult, Status,
};
use somkit_assign::Point;
use somkit_viz::{draw_assignment, AssignmentOptions};

use crate::animation::GifWriter;
use crate::args::OutputArgs;
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit simulate`.
#[derive(Args, Debug, Clone)]
pub struct SimulateArgs {
    /// Scenario file (JSON: robots, targets, demands, speed, events; see
    /// data/scenarios/README.md).
    #[arg(long, value_name = "FILE")]
    pub scenario: PathBuf,
    /// Seed of the random walks and of the SOM (default: the scenario's own seed).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// The planner whose run is animated.
    #[arg(long, value_enum, default_value_t = Animated::Som)]
    pub animate: Animated,
    /// Frames of the animation at most, spread evenly over the run (0: no animation).
    #[arg(long, default_value_t = 60, value_name = "N")]
    pub frames: usize,
    #[command(flatten)]
    pub output: OutputArgs,
    /// Memory the run may use, such as `8G` (default: 90 % of the available memory).
    #[arg(long, value_name = "SIZE", value_parser = crate::memory::parse_size_arg)]
    pub memory_limit: Option<u128>,
}

/// A planner of the comparison.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Animated {
    /// The K·M-neuron SOM.
    Som,
    /// The baseline for total length (exact re-solve, or the routing heuristic).
    BaselineTotal,
    /// The baseline for the longest path (bottleneck assignment, or min-max routing).
    BaselineMinmax,
}

/// Bytes of JSON text per point of a trajectory, at most (pretty-printed, full precision).
const JSON_POINT_BYTES: u128 = 96;

/// Refuses a scenario whose trajectories would not fit in memory: every planner keeps each
/// robot's position (16 bytes) and each target's (24) at every step, and the JSON text of
/// one planner's run is built whole before it is written.
fn check_memory(scenario: &Scenario, flag: Option<u128>) -> Result<()> {
    let steps = scenario.max_steps as u128 + 1;
    let (k, m) = (
        scenario.robots.len() as u128,
        scenario.total_targets() as u128,
    );
    let planners = STEMS.len() as u128;
    let bytes = crate::memory::BASE_BYTES
        + crate::memory::PICTURE_BYTES
        + planners * steps * (16 * k + 24 * m)
        + steps * (k + m) * JSON_POINT_BYTES;
    let limit = crate::memory::limit(flag);
    if bytes > limit {
        let source = match flag {
            Some(_) => "the limit is --memory-limit",
            None => "the limit is 90 % of the available memory; see --memory-limit",
        };
        bail!(
            "not enough memory for this simulation ({source}): {planners} planners x {steps} steps of {k} robot(s) and {m} target(s) need {bytes} bytes ({}), more than the limit of {limit} bytes ({}); lower max_steps in the scenario",
            somkit::error::human_bytes(bytes),
            somkit::error::human_bytes(limit)
        );
    }
    Ok(())
}

/// File-name stems of the planners, in the order of `simulate::standard_planners`.
const STEMS: [&str; 3] = ["som", "baseline_total", "baseline_minmax"];

/// Most frames an animation may have.
const MAX_FRAMES: usize = 1000;

/// Size of an animation frame in pixels.
const FRAME_SIZE: (u32, u32) = (640, 512);

/// Runs `somkit simulate`.
pub fn run(args: SimulateArgs) -> Result<()> {
    if args.frames > MAX_FRAMES {
        bail!("--frames must be at most {MAX_FRAMES}, not {}", args.frames);
    }
    let text = std::fs::read_to_string(&args.scenario)
        .with_context(|| format!("cannot read scenario file {}", args.scenario.display()))?;
    let scenario = Scenario::from_json(&text)
        .with_context(|| format!("bad scenario file {}", args.scenario.display()))?;
    let seed = args.seed.unwrap_or(scenario.seed);
    let scenario = scenario.with_seed(seed);
    check_memory(&scenario, args.memory_limit)?;
    let progress = Progress::new(args.output.quiet || args.output.json);
    let out = OutDir::new(args.output.out_dir("out/simulate"), args.output.svg);
    out.begin("simulate")?;
    // The animation is drawn from the trajectories: the runs keep no frames.
    let options = RunOptions { frame_every: 0 };
    let (results, comparison) =
        compare_with(&scenario, seed, &options).context("the simulation failed")?;
    let files = write_runs(&out, &args, &scenario, &results, &progress)?;
    let obj = json!({
        "scenario": scenario.name,
        "file": args.scenario.display().to_string(),
        "seed": seed,
        "robots": scenario.robots.len(),
        "targets": scenario.total_targets(),
        "runs": comparison.runs,
        "gaps": comparison.gaps,
        "files": files,
    });
    out.write_json("result.json", &obj)?;
    out.commit()?;
    if args.output.json {
        print_json(&obj);
        return Ok(());
    }
    print!("{}", runs_table(&comparison));
    print!("\n{}", gaps_table(&comparison));
    progress.note(format!("wrote {}", out.root().display()));
    Ok(())
}

/// Writes the scenario, each planner's run and trajectories, and the animation; returns
/// the files written.
fn write_runs(
    out: &OutDir,
    args: &SimulateArgs,
    scenario: &Scenario,
    results: &[SimulationResult],
    progress: &Progress,
) -> Result<Vec<String>> {
    out.write("scenario.json", scenario.to_json().as_bytes())?;
    let mut files = vec!["scenario.json".to_string()];
    for (r, stem) in results.iter().zip(STEMS) {
        let name = format!("simulation_{stem}.json");
        out.write_json(&name, r)?;
        files.push(name);
        files.push(draw_trajectories(out, stem, scenario, r)?);
    }
    let which = args.animate as usize;
    if args.frames > 0 {
        files.extend(animate(
            out,
            STEMS[which],
            scenario,
            &results[which],
            args.frames,
            progress,
        )?);
    }
    Ok(files)
}

/// One row per planner.
fn runs_table(comparison: &ScenarioComparison) -> Table {
    let mut t = Table::new([
        "planner",
        "status",
        "completion step",
        "total distance",
        "max path",
        "balance",
        "idle",
        "plans",
    ]);
    for r in &comparison.runs {
        t.row([
            r.planner.clone(),
            status_text(&r.status),
            r.completion_step.map_or("—".into(), |s| s.to_string()),
            num(r.total_distance, 4),
            num(r.max_path, 4),
            r.balance.map_or("—".into(), |b| num(b, 3)),
            r.idle_robots.to_string(),
            r.plans.to_string(),
        ]);
    }
    t
}

/// The SOM's gaps to each baseline.
fn gaps_table(comparison: &ScenarioComparison) -> Table {
    let mut g = Table::new([
        "SOM against",
        "gap: total distance",
        "gap: max path",
        "gap: completion",
    ]);
    let pct = |v: Option<f64>| v.map_or("—".into(), |x| format!("{:+.2} %", 100.0 * x));
    for gap in &comparison.gaps {
        g.row([
            gap.baseline.clone(),
            pct(gap.total_distance),
            pct(gap.max_path),
            pct(gap.completion),
        ]);
    }
    g
}

/// A run's end in words.
fn status_text(s: &Status) -> String {
    match s {
        Status::Completed { .. } => "completed".into(),
        Status::TimedOut { step } => format!("timed out at step {step}"),
        Status::Infeasible { step, shortfalls } => {
            let what: Vec<String> = shortfalls
                .iter()
                .map(|f| match f.target {
                    Some(j) => format!("target {j} needs {}, {} left", f.needs, f.available),
                    None => format!("{} needed, {} left", f.needs, f.available),
                })
                .collect();
            format!("infeasible at step {step} ({})", what.join("; "))
        }
    }
}

fn xy(p: &Point) -> (f64, f64) {
    (p.x, p.y)
}

/// A polyline without repeated consecutive points.
fn polyline(points: &[Point]) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for p in points {
        if v.last() != Some(&xy(p)) {
            v.push(xy(p));
        }
    }
    v
}

/// Where each target is at `step`, or where it will appear.
fn target_at(r: &SimulationResult, j: usize, step: usize) -> Point {
    r.target_tracks[j][..=step.min(r.target_tracks[j].len() - 1)]
        .iter()
        .rev()
        .flatten()
        .next()
        .copied()
        .or_else(|| r.target_tracks[j].iter().flatten().next().copied())
        .unwrap_or_default()
}

fn draw_trajectories(
    out: &OutDir,
    stem: &str,
    scenario: &Scenario,
    r: &SimulationResult,
) -> Result<String> {
    let last = r.status.step();
    let robots: Vec<(f64, f64)> = scenario.robots.iter().map(xy).collect();
    let targets: Vec<(f64, f64)> = (0..r.target_tracks.len())
        .map(|j| xy(&target_at(r, j, last)))
        .collect();
    let paths: Vec<Vec<(f64, f64)>> = r.trajectories.iter().map(|t| polyline(t)).collect();
    let options = AssignmentOptions {
        title: format!(
            "{}: {}, {}",
            scenario.name,
            r.planner,
            status_text(&r.status)
        ),
        cost: Some(r.total_distance),
        labels: robots.len() <= 30 && targets.len() <= 40,
        ..AssignmentOptions::default()
    };
    out.picture(&format!("trajectories_{stem}"), |p| {
        draw_assignment(p, &robots, &targets, &[], &paths, &options)
    })
}

/// Draws the frames of one run into `frames_<stem>/` and assembles `run_<stem>.gif`;
/// returns the files written.
fn animate(
    out: &OutDir,
    stem: &str,
    scenario: &Scenario,
    r: &SimulationResult,
    frames: usize,
    progress: &Progress,
) -> Result<Vec<String>> {
    let last = r.status.step();
    let n = frames.min(last + 1);
    let steps: Vec<usize> = if n <= 1 {
        vec![last]
    } else {
        (0..n)
            .map(|i| ((i * last) as f64 / (n - 1) as f64).round() as usize)
            .collect()
    };
    let dir = out.sub(&format!("frames_{stem}"));
    let mut bar = progress.bar(steps.len() as u64, "frames");
    let mut written = Vec::with_capacity(steps.len() + 1);
    let mut gif = GifWriter::new(FRAME_SIZE)?;
    for (i, &s) in steps.iter().enumerate() {
        let f = frame(scenario, r, s);
        let options = AssignmentOptions {
            title: f.title,
            size: FRAME_SIZE,
            labels: false,
            max_legend_paths: 0,
            ..AssignmentOptions::default()
        };
        let name = format!("frame_{i:04}");
        let png = dir.picture(&name, |p| {
            draw_assignment(p, &f.robots, &f.targets, &[], &f.paths, &options)
        })?;
        let delay = if i + 1 == steps.len() { 150 } else { 8 };
        gif.add_png(&dir.staged(&png)?, delay)?;
        written.push(format!("frames_{stem}/{png}"));
        bar.inc(1);
    }
    bar.finish();
    let name = format!("run_{stem}.gif");
    out.write(&name, &gif.finish()?)?;
    written.push(name);
    Ok(written)
}

/// What one animation frame shows.
struct Frame {
    robots: Vec<(f64, f64)>,
    targets: Vec<(f64, f64)>,
    paths: Vec<Vec<(f64, f64)>>,
    title: String,
}

/// The run at `step`: the robots, the open targets (else those that exist, else all),
/// the paths so far, and a title counting the targets done and the robots broken.
fn frame(scenario: &Scenario, r: &SimulationResult, s: usize) -> Frame {
    let m = r.target_tracks.len();
    let robots: Vec<(f64, f64)> = r.trajectories.iter().map(|t| xy(&t[s])).collect();
    let exists = |j: usize| r.target_tracks[j][s].is_some();
    let open: Vec<usize> = (0..m)
        .filter(|&j| exists(j) && r.done_at[j].is_none_or(|d| d > s))
        .collect();
    let shown: Vec<usize> = if !open.is_empty() {
        open
    } else if (0..m).any(exists) {
        (0..m).filter(|&j| exists(j)).collect()
    } else {
        (0..m).collect()
    };
    let targets: Vec<(f64, f64)> = shown.iter().map(|&j| xy(&target_at(r, j, s))).collect();
    let paths: Vec<Vec<(f64, f64)>> = r.trajectories.iter().map(|t| polyline(&t[..=s])).collect();
    let done = r
        .done_at
        .iter()
        .filter(|d| d.is_some_and(|d| d <= s))
        .count();
    let broken = (0..scenario.robots.len())
        .filter(|&k| {
            scenario.events.iter().any(
                |e| matches!(e, Event::Breakdown { at, robots } if *at <= s && robots.contains(&k)),
            )
        })
        .count();
    let title = format!(
        "{} · {} · step {s}: {done}/{m} targets done{}",
        scenario.name,
        r.planner,
        if broken > 0 {
            format!(", {broken} broken")
        } else {
            String::new()
        }
    );
    Frame {
        robots,
        targets,
        paths,
        title,
    }
}

//! `somkit forage`: foraging in unknown grid worlds (Ni & Yang's FCGA, its baselines and
//! the SOM planners, `somkit-forage`). With `--scenario FILE` every method runs once on
//! the scenario, with pictures like the paper's figures (the run, snapshots after 10 and 20
//! steps) and an animated GIF; with `--experiment NAME` every method runs on `--runs`
//! seeded layouts and the table is set beside the paper's.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde_json::json;
use somkit_forage::experiment::{Experiment, ExperimentResult};
use somkit_forage::policy::RandomRule;
use somkit_forage::{Method, MethodConfig, Scenario};

use crate::args::Common;
use crate::experiments::forage::{
    animate, beside_paper, draw_run, paper_table, scenario_runs, summary_table, tables, ScenarioRun,
};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;

/// Flags of `somkit forage`.
#[derive(Args, Debug, Clone)]
pub struct ForageArgs {
    /// Scenario file (JSON: width, height, robots, targets, obstacles, breakdowns; see
    /// data/forage/README.md).
    #[arg(
        long,
        value_name = "FILE",
        conflicts_with = "experiment",
        required_unless_present = "experiment"
    )]
    pub scenario: Option<PathBuf>,
    /// Experiments to run: 4.1 … 4.5, 40x40, team=NxM, rt=R, w=W1,W2, or the groups
    /// `tables` (4.1–4.3), `sensitivity` (the R_t and w1/w2 runs) and `teams`.
    #[arg(long, value_name = "NAME", num_args = 1..)]
    pub experiment: Vec<String>,
    /// Methods, or `all` (default: fcga, pcga and random, the paper's).
    #[arg(long, value_enum, num_args = 1.., value_delimiter = ',')]
    pub method: Vec<MethodArg>,
    /// Repetitions per experiment (the paper: 10).
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub runs: usize,
    /// The three repairs of the crate README (reach radius 1, F1, F3) instead of the
    /// specification's faithful defaults.
    #[arg(long, conflicts_with_all = ["calibrated", "tuned"])]
    pub repaired: bool,
    /// The repairs and F4 read on the team (the centre pull only while the robots stand in
    /// one district): the reading that reaches every target in an open world.
    #[arg(long, conflicts_with = "tuned")]
    pub calibrated: bool,
    /// The repairs, a field floor of 2 in FCGA's fuzzy product (so that its dispersal terms
    /// rank moves where nothing is sensed), u3 on six districts of 10 × 10 cells and, for
    /// both GAs, the magnitude premature test and the best chromosome of the step: the
    /// reading closest to the paper's tables, chosen on seeds apart from the reported ones
    /// (crate README).
    #[arg(long)]
    pub tuned: bool,
    /// A target counts as found within this distance of a robot (R1; default 0, or 1 with
    /// --repaired, --calibrated or --tuned).
    #[arg(allow_negative_numbers = true, long, value_name = "D")]
    pub reach_radius: Option<f64>,
    /// Random search: the best of K joint moves per step (R13; default 3).
    #[arg(long, value_name = "K")]
    pub random_k: Option<usize>,
    /// The method whose run of a scenario is animated.
    #[arg(long, value_enum, default_value_t = MethodArg::Fcga)]
    pub animate: MethodArg,
    /// Frames of the animation at most (0: none).
    #[arg(long, default_value_t = 60, value_name = "N")]
    pub frames: usize,
    #[command(flatten)]
    pub common: Common,
}

/// A method on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Every method.
    All,
    /// The fuzzy-logic chaos GA.
    Fcga,
    /// The pure chaos GA.
    Pcga,
    /// Random search (the best of K joint moves).
    Random,
    /// The lawn-mower sweep.
    Sweep,
    /// The SOM given the true targets.
    SomOracle,
    /// Sweep, then the SOM assigns the sensed targets.
    SomSensed,
    /// The exact reference given the true targets.
    ExactOracle,
    /// Sweep, then the exact reference assigns the sensed targets.
    ExactSensed,
}

impl MethodArg {
    fn methods(self) -> Vec<Method> {
        match self {
            MethodArg::All => Method::ALL.to_vec(),
            MethodArg::Fcga => vec![Method::Fcga],
            MethodArg::Pcga => vec![Method::Pcga],
            MethodArg::Random => vec![Method::Random],
            MethodArg::Sweep => vec![Method::Sweep],
            MethodArg::SomOracle => vec![Method::SomOracle],
            MethodArg::SomSensed => vec![Method::SomSensed],
            MethodArg::ExactOracle => vec![Method::ExactOracle],
            MethodArg::ExactSensed => vec![Method::ExactSensed],
        }
    }
}

/// The most repetitions one experiment may ask for.
const MAX_RUNS: usize = 100_000;

/// Most frames an animation may have.
const MAX_FRAMES: usize = 1000;

/// What to run.
enum Source {
    Scenario(Scenario),
    Experiments(Vec<Experiment>),
}

/// Everything `somkit forage` will do, checked before any run.
struct ForagePlan {
    source: Source,
    methods: Vec<Method>,
    runs: usize,
    config: MethodConfig,
    animate: Option<Method>,
    frames: usize,
    common: Common,
}

impl ForagePlan {
    fn from_args(args: ForageArgs) -> Result<Self> {
        if args.runs == 0 || args.runs > MAX_RUNS {
            bail!("--runs must lie in 1..={MAX_RUNS}, not {}", args.runs);
        }
        if args.frames > MAX_FRAMES {
            bail!("--frames must be at most {MAX_FRAMES}, not {}", args.frames);
        }
        let source = match &args.scenario {
            Some(path) => {
                let text = std::fs::read_to_string(path)
                    .with_context(|| format!("cannot read scenario file {}", path.display()))?;
                Source::Scenario(
                    Scenario::from_json(&text)
                        .with_context(|| format!("bad scenario file {}", path.display()))?,
                )
            }
            None => Source::Experiments(experiments(&args.experiment)?),
        };
        let mut methods: Vec<Method> = args.method.iter().flat_map(|m| m.methods()).collect();
        if methods.is_empty() {
            methods = Method::PAPER.to_vec();
        }
        methods.sort();
        methods.dedup();
        let config = config(&args)?;
        let animate = args.animate.methods();
        let animate = (args.frames > 0)
            .then(|| animate.into_iter().find(|m| methods.contains(m)))
            .flatten();
        Ok(ForagePlan {
            source,
            methods,
            runs: args.runs,
            config,
            animate,
            frames: args.frames,
            common: args.common,
        })
    }
}

/// The experiments named, with the groups expanded.
fn experiments(names: &[String]) -> Result<Vec<Experiment>> {
    let mut out = Vec::new();
    for name in names {
        match name.as_str() {
            "tables" => out.extend(Experiment::TABLED),
            "sensitivity" => {
                out.extend(Experiment::field_radii());
                out.extend(Experiment::weights());
            }
            "teams" => out.extend(Experiment::team_sizes()),
            _ => out.push(Experiment::parse(name)?),
        }
    }
    Ok(out)
}

fn config(args: &ForageArgs) -> Result<MethodConfig> {
    let mut c = if args.tuned {
        MethodConfig::tuned()
    } else if args.calibrated {
        MethodConfig::calibrated()
    } else if args.repaired {
        MethodConfig::repaired()
    } else {
        MethodConfig::default()
    };
    if let Some(r) = args.reach_radius {
        c.run.reach_radius = r;
    }
    if let Some(k) = args.random_k {
        c.random.rule = RandomRule::BestOfK { k };
    }
    c.check().context("bad foraging option")?;
    Ok(c)
}

/// Runs `somkit forage`.
pub fn run(args: ForageArgs) -> Result<()> {
    let plan = ForagePlan::from_args(args)?;
    let progress = Progress::new(plan.common.output.quiet || plan.common.output.json);
    let out = OutDir::new(plan.common.out_dir("out/forage"), plan.common.output.svg);
    out.begin("forage")?;
    match &plan.source {
        Source::Scenario(s) => run_scenario(&plan, s, &out, &progress),
        Source::Experiments(e) => run_experiments(&plan, e, &out, &progress),
    }
}

fn run_scenario(plan: &ForagePlan, s: &Scenario, out: &OutDir, progress: &Progress) -> Result<()> {
    let runs = scenario_runs(s, &plan.methods, plan.common.seed, &plan.config)?;
    let mut files = Vec::new();
    for run in &runs {
        files.extend(draw_run(out, s, run)?);
    }
    if let Some(run) = plan
        .animate
        .and_then(|m| runs.iter().find(|r| r.method == m))
    {
        files.extend(animate(out, s, run, plan.frames, progress)?);
    }
    files.push(out.write_json("forage.json", &runs)?.display().to_string());
    out.commit()?;
    if plan.common.output.json {
        print_json(&json!({
            "scenario": s.name(),
            "runs": runs.iter().map(run_json).collect::<Vec<_>>(),
            "files": files,
        }));
    } else {
        print!("{}", scenario_table(&runs));
        progress.note(format!(
            "wrote {} files to {}",
            files.len(),
            out.root().display()
        ));
    }
    Ok(())
}

fn run_json(r: &ScenarioRun) -> serde_json::Value {
    json!({
        "method": r.method,
        "outcome": r.result.outcome,
        "found_at": r.result.found_at,
        "travelled": r.result.total_travelled(),
        "collisions": r.result.total_collisions(),
        "chaos_events": r.result.diagnostics.chaos_events,
    })
}

fn scenario_table(runs: &[ScenarioRun]) -> crate::table::Table {
    let mut t = crate::table::Table::new([
        "method",
        "outcome",
        "steps",
        "found",
        "team path",
        "collisions",
    ]);
    for r in runs {
        let o = &r.result.outcome;
        t.row([
            r.method.label().to_string(),
            if o.is_completed() {
                "completed".into()
            } else {
                "failed".to_string()
            },
            o.steps().to_string(),
            format!(
                "{}/{}",
                r.result.found_at.iter().flatten().count(),
                r.result.found_at.len()
            ),
            crate::table::num(r.result.total_travelled(), 1),
            r.result.total_collisions().to_string(),
        ]);
    }
    t
}

fn run_experiments(
    plan: &ForagePlan,
    experiments: &[Experiment],
    out: &OutDir,
    progress: &Progress,
) -> Result<()> {
    let results = tables(
        &mut somkit_forage::batch::Batch::new(),
        experiments,
        &plan.methods,
        plan.runs,
        plan.common.seed,
        &plan.config,
        progress,
    )?;
    let path = out.write_json("forage_experiments.json", &results)?;
    out.commit()?;
    if plan.common.output.json {
        print_json(&json!({ "experiments": results, "file": path }));
        return Ok(());
    }
    for r in &results {
        print_experiment(r);
    }
    progress.note(format!("wrote {}", path.display()));
    Ok(())
}

fn print_experiment(r: &ExperimentResult) {
    println!(
        "{} ({} runs, seed {}, cap {} steps)",
        r.title, r.runs, r.seed, r.cap
    );
    print!("{}", summary_table(r));
    if let Some(paper) = paper_table(r) {
        println!("beside the paper's {}:", paper.name);
        print!("{}", beside_paper(r, paper));
    }
    println!();
}

//! The paper's experiments as seeded scenario recipes, and a parallel runner that turns
//! them into table rows.
//!
//! | name | experiment | robots | targets | obstacles | cap |
//! |---|---|---|---|---|---|
//! | `4.1` | targets at random locations | 3 random | 6 random | 6 random | 217 |
//! | `4.2` | targets difficult to find | 3 random | the 6 fixed ones of Fig. 8 | 6 random | 217 |
//! | `4.3` | robots start together | 3 at (0, 0) | 6 random | 6 random | 217 |
//! | `4.4` | breakdowns after 10 and 20 steps | 6 random | 6 random | 6 random | 217 (R15) |
//! | `4.5` | linked L and U obstacles | 3 random | the 5 of Fig. 13 | the L and U | 217 |
//! | `40x40` | the 40 × 40 workspace | 5 random | 6 random | 6 random | ⌈1681/5⌉ = 337 |
//! | `team=6x8` … | team sizes of Fig. 17 | n random | m random | 6 random | ⌈651/n⌉ |
//! | `rt=5` … | R_t sensitivity (4.1 layouts) | | | | 217 |
//! | `w=300,50` … | w1/w2 sensitivity (4.1 layouts, FCGA's weights) | | | | 217 |
//!
//! [`run_experiment`] runs repetition r = 0..runs of every method on the layout of r, in
//! parallel over repetitions with rayon. Each repetition's layout and each method's streams
//! come from seeds derived from (seed, r, purpose) ([`crate::layout`]), and results are
//! collected in repetition order, so the rows are the same whatever the thread count.

use rayon::prelude::*;
use serde::Serialize;

use crate::error::{ForageError, Result};
use crate::field::FieldParams;
use crate::grid::{Cell, Districts, Workspace};
use crate::layout::{stream_seed, CapRule, Layout, Placement, Stream};
use crate::method::{Method, MethodConfig};
use crate::scenario::Scenario;
use crate::stats::Summary;
use crate::world::{run, Outcome, RunResult};

/// One of the paper's experiments or sensitivity runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Experiment {
    /// 4.1: targets at random locations.
    RandomLocations,
    /// 4.2: targets at locations difficult to find.
    DifficultTargets,
    /// 4.3: robots start from the same location.
    SameStart,
    /// 4.4: two of six robots break down.
    Breakdowns,
    /// 4.5: obstacles linked together.
    LinkedObstacles,
    /// §5: the 40 × 40 workspace.
    Workspace40,
    /// §5: a team size (robots, targets).
    TeamSize(usize, usize),
    /// §5: the field radius R_t on 4.1's layouts.
    FieldRadius(f64),
    /// §5: FCGA's weights (w1, w2) on 4.1's layouts.
    Weights(f64, f64),
}

/// The six fixed targets of experiment 4.2 (the five of the text and (4, 4) of Fig. 8).
pub const DIFFICULT_TARGETS: [Cell; 6] = [
    Cell::new(10, 25),
    Cell::new(10, 15),
    Cell::new(5, 15),
    Cell::new(20, 10),
    Cell::new(20, 30),
    Cell::new(4, 4),
];

/// The five targets of experiment 4.5 (Fig. 13): inside the U, under the L, and three free.
pub const LINKED_TARGETS: [Cell; 5] = [
    Cell::new(7, 8),
    Cell::new(14, 21),
    Cell::new(6, 14),
    Cell::new(12, 10),
    Cell::new(17, 25),
];

/// The U (open at the top) and L obstacles of experiment 4.5 (Fig. 13).
pub fn linked_obstacles() -> Vec<Cell> {
    let mut cells: Vec<Cell> = (5..=10).map(|x| Cell::new(x, 7)).collect();
    cells.extend([
        Cell::new(5, 8),
        Cell::new(5, 9),
        Cell::new(10, 8),
        Cell::new(10, 9),
    ]);
    cells.extend((12..=16).map(|x| Cell::new(x, 22)));
    cells.extend([Cell::new(16, 20), Cell::new(16, 21)]);
    cells
}

impl Experiment {
    /// The paper's three tabled experiments.
    pub const TABLED: [Experiment; 3] = [
        Experiment::RandomLocations,
        Experiment::DifficultTargets,
        Experiment::SameStart,
    ];

    /// The R_t sensitivity runs (5, 7, 10, 13).
    pub fn field_radii() -> Vec<Experiment> {
        [5.0, 7.0, 10.0, 13.0].map(Experiment::FieldRadius).to_vec()
    }

    /// The w1/w2 sensitivity runs.
    pub fn weights() -> Vec<Experiment> {
        crate::paper::WEIGHT_MEANS
            .map(|(w1, w2, _)| Experiment::Weights(w1, w2))
            .to_vec()
    }

    /// The team-size runs of Fig. 17.
    pub fn team_sizes() -> Vec<Experiment> {
        crate::paper::TEAM_SIZES
            .map(|(n, m)| Experiment::TeamSize(n, m))
            .to_vec()
    }

    /// Parses a name: `4.1`..`4.5`, `40x40`, `team=NxM`, `rt=R`, `w=W1,W2`.
    ///
    /// ```
    /// use somkit_forage::experiment::Experiment;
    /// assert_eq!(Experiment::parse("4.3")?, Experiment::SameStart);
    /// assert_eq!(Experiment::parse("team=6x8")?, Experiment::TeamSize(6, 8));
    /// assert_eq!(Experiment::parse("w=500,100")?.name(), "w=500,100");
    /// assert!(Experiment::parse("4.9").is_err());
    /// # Ok::<(), somkit_forage::ForageError>(())
    /// ```
    pub fn parse(name: &str) -> Result<Experiment> {
        let unknown = || ForageError::UnknownName {
            what: "experiment",
            name: name.to_string(),
            expected: "4.1, 4.2, 4.3, 4.4, 4.5, 40x40, team=NxM, rt=R, w=W1,W2".into(),
        };
        let num = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        Ok(match name {
            "4.1" => Experiment::RandomLocations,
            "4.2" => Experiment::DifficultTargets,
            "4.3" => Experiment::SameStart,
            "4.4" => Experiment::Breakdowns,
            "4.5" => Experiment::LinkedObstacles,
            "40x40" => Experiment::Workspace40,
            _ => {
                if let Some(rest) = name.strip_prefix("team=") {
                    let (n, m) = rest.split_once('x').ok_or_else(unknown)?;
                    let n = n.parse().map_err(|_| unknown())?;
                    let m = m.parse().map_err(|_| unknown())?;
                    Experiment::TeamSize(n, m)
                } else if let Some(rest) = name.strip_prefix("rt=") {
                    Experiment::FieldRadius(num(rest).ok_or_else(unknown)?)
                } else if let Some(rest) = name.strip_prefix("w=") {
                    let (a, b) = rest.split_once(',').ok_or_else(unknown)?;
                    Experiment::Weights(num(a).ok_or_else(unknown)?, num(b).ok_or_else(unknown)?)
                } else {
                    return Err(unknown());
                }
            }
        })
    }

    /// The name [`Experiment::parse`] reads.
    pub fn name(&self) -> String {
        match self {
            Experiment::RandomLocations => "4.1".into(),
            Experiment::DifficultTargets => "4.2".into(),
            Experiment::SameStart => "4.3".into(),
            Experiment::Breakdowns => "4.4".into(),
            Experiment::LinkedObstacles => "4.5".into(),
            Experiment::Workspace40 => "40x40".into(),
            Experiment::TeamSize(n, m) => format!("team={n}x{m}"),
            Experiment::FieldRadius(r) => format!("rt={r}"),
            Experiment::Weights(a, b) => format!("w={a},{b}"),
        }
    }

    /// A sentence for tables.
    pub fn title(&self) -> String {
        match self {
            Experiment::RandomLocations => "4.1 targets at random locations".into(),
            Experiment::DifficultTargets => "4.2 targets at locations difficult to find".into(),
            Experiment::SameStart => "4.3 robots start from the same location".into(),
            Experiment::Breakdowns => "4.4 two of six robots break down".into(),
            Experiment::LinkedObstacles => "4.5 obstacles linked together".into(),
            Experiment::Workspace40 => "40 x 40 workspace, 5 robots".into(),
            Experiment::TeamSize(n, m) => format!("{n} robots, {m} targets"),
            Experiment::FieldRadius(r) => format!("4.1 layouts, R_t = {r}"),
            Experiment::Weights(a, b) => format!("4.1 layouts, w1 = {a}, w2 = {b}"),
        }
    }

    /// The recipe of its scenarios.
    pub fn layout(&self) -> Result<Layout> {
        let paper = Workspace::paper();
        let base = Layout {
            name: self.name(),
            workspace: paper,
            robots: Placement::Random(3),
            targets: Placement::Random(6),
            obstacles: Placement::Random(6),
            breakdowns_after: Vec::new(),
            cap: CapRule::Sweep,
            districts: Districts::default(),
            field: FieldParams::default(),
        };
        Ok(match *self {
            Experiment::RandomLocations | Experiment::Weights(..) => base,
            Experiment::DifficultTargets => Layout {
                targets: Placement::Fixed(DIFFICULT_TARGETS.to_vec()),
                ..base
            },
            Experiment::SameStart => Layout {
                robots: Placement::AllAt(Cell::new(0, 0), 3),
                ..base
            },
            Experiment::Breakdowns => Layout {
                robots: Placement::Random(6),
                breakdowns_after: vec![10, 20],
                cap: CapRule::Fixed(217),
                ..base
            },
            Experiment::LinkedObstacles => Layout {
                targets: Placement::Fixed(LINKED_TARGETS.to_vec()),
                obstacles: Placement::Fixed(linked_obstacles()),
                ..base
            },
            Experiment::Workspace40 => Layout {
                workspace: Workspace::new(40, 40)?,
                robots: Placement::Random(5),
                ..base
            },
            Experiment::TeamSize(n, m) => Layout {
                robots: Placement::Random(n),
                targets: Placement::Random(m),
                ..base
            },
            Experiment::FieldRadius(r) => {
                let field = FieldParams {
                    radius: r,
                    ..FieldParams::default()
                };
                field.check()?;
                Layout { field, ..base }
            }
        })
    }

    /// The method options this experiment sets on top of `config` (FCGA's weights).
    pub fn configure(&self, config: &MethodConfig) -> MethodConfig {
        let mut c = config.clone();
        if let Experiment::Weights(w1, w2) = *self {
            c.fcga.w1 = w1;
            if let Some(f) = c.fcga.fuzzy.as_mut() {
                f.w2 = w2;
            }
        }
        c
    }
}

/// One run in a table row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunRecord {
    /// The repetition.
    pub rep: usize,
    /// How it ended.
    pub outcome: Outcome,
    /// Path length of the team.
    pub travelled: f64,
    /// Moves into obstacles or out of the workspace.
    pub collisions: usize,
    /// Chaos applications.
    pub chaos_events: usize,
}

/// One method over every repetition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MethodRow {
    /// The method.
    pub method: Method,
    /// The search times.
    pub summary: Summary,
    /// Mean path length of the team over completed runs.
    pub mean_travelled: Option<f64>,
    /// Mean collisions per run.
    pub mean_collisions: f64,
    /// Every run.
    pub records: Vec<RunRecord>,
}

/// The rows of one experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExperimentResult {
    /// The experiment's name.
    pub experiment: String,
    /// What it is.
    pub title: String,
    /// Repetitions.
    pub runs: usize,
    /// The seed.
    pub seed: u64,
    /// The step cap of its scenarios.
    pub cap: usize,
    /// One row per method, in the order asked.
    pub rows: Vec<MethodRow>,
}

impl ExperimentResult {
    /// The row of a method.
    pub fn row(&self, method: Method) -> Option<&MethodRow> {
        self.rows.iter().find(|r| r.method == method)
    }
}

/// The seed a method's streams get in repetition `rep`.
pub fn method_seed(seed: u64, rep: u64, method: Method) -> u64 {
    stream_seed(seed, rep, Stream::Method(method.index()))
}

/// One method on one scenario of an experiment, with everything the run produced.
pub fn run_one(
    scenario: &Scenario,
    method: Method,
    config: &MethodConfig,
    seed: u64,
) -> Result<RunResult> {
    let mut policy = config.policy(method, scenario, seed)?;
    run(scenario, policy.as_mut(), &config.run)
}

/// Runs `methods` on repetitions 0..runs of `experiment`.
pub fn run_experiment(
    experiment: &Experiment,
    methods: &[Method],
    runs: usize,
    seed: u64,
    config: &MethodConfig,
) -> Result<ExperimentResult> {
    let Prepared {
        config,
        layout,
        cap,
    } = Prepared::new(experiment, config, seed)?;
    let rows = run_rows(&layout, methods, runs, seed, &config, cap)?;
    Ok(ExperimentResult {
        experiment: experiment.name(),
        title: experiment.title(),
        runs,
        seed,
        cap,
        rows,
    })
}

/// What every run of an experiment shares: its configuration (set up for the experiment
/// and checked), its layout and its step cap.
pub(crate) struct Prepared {
    pub config: MethodConfig,
    pub layout: Layout,
    pub cap: usize,
}

impl Prepared {
    /// Sets `config` up for `experiment`, checks it, and reads the layout and the cap of
    /// the first repetition drawn from `seed`.
    pub(crate) fn new(experiment: &Experiment, config: &MethodConfig, seed: u64) -> Result<Self> {
        let config = experiment.configure(config);
        config.check()?;
        let layout = experiment.layout()?;
        let cap = layout.generate(seed, 0)?.max_steps();
        Ok(Prepared {
            config,
            layout,
            cap,
        })
    }
}

/// The rows of `methods` on repetitions 0..runs of `layout`, in parallel over repetitions,
/// with `config` already set up for the experiment and checked.
pub(crate) fn run_rows(
    layout: &Layout,
    methods: &[Method],
    runs: usize,
    seed: u64,
    config: &MethodConfig,
    cap: usize,
) -> Result<Vec<MethodRow>> {
    if methods.is_empty() {
        return Ok(Vec::new());
    }
    let per_rep: Vec<Vec<RunRecord>> = (0..runs)
        .into_par_iter()
        .map(|rep| {
            let scenario = layout.generate(seed, rep as u64)?;
            methods
                .iter()
                .map(|&m| {
                    let r = run_one(&scenario, m, config, method_seed(seed, rep as u64, m))?;
                    Ok(RunRecord {
                        rep,
                        outcome: r.outcome,
                        travelled: r.total_travelled(),
                        collisions: r.total_collisions(),
                        chaos_events: r.diagnostics.chaos_events,
                    })
                })
                .collect()
        })
        .collect::<Result<_>>()?;
    Ok(methods
        .iter()
        .enumerate()
        .map(|(k, &method)| row(method, per_rep.iter().map(|r| r[k].clone()).collect(), cap))
        .collect())
}

fn row(method: Method, records: Vec<RunRecord>, cap: usize) -> MethodRow {
    let times: Vec<Option<usize>> = records.iter().map(|r| r.outcome.search_time()).collect();
    let done: Vec<f64> = records
        .iter()
        .filter(|r| r.outcome.is_completed())
        .map(|r| r.travelled)
        .collect();
    MethodRow {
        method,
        summary: Summary::of(&times, cap),
        mean_travelled: (!done.is_empty()).then(|| done.iter().sum::<f64>() / done.len() as f64),
        mean_collisions: if records.is_empty() {
            0.0
        } else {
            records.iter().map(|r| r.collisions as f64).sum::<f64>() / records.len() as f64
        },
        records,
    }
}

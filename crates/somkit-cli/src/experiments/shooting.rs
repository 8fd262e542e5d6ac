//! The shooting experiment of Yang et al. (2007, `somkit-soccer`): data collection with
//! random shots, the RBF and supervised-SOM decisions trained on the goals, the baselines,
//! every shooter on the same seeded trial sets with Wilson intervals, success against the
//! number of RBF units, and pictures of example shots. Shared by `somkit shoot` and
//! `somkit reproduce`.
//!
//! Seeds: the collection plays trials of `seed`, evaluation set k those of `seed + 1 + k`
//! (so the default seed 1 gives the crate README's sets 1, 2 and 3); the unit sweep plays
//! the last set.
//!
//! Runs on the same seeds share what does not depend on their frame through a
//! [`ShootMemo`]: the collection's shots and the baselines' rates are computed once.

use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;
use somkit_soccer::sim::trial_rng;
use somkit_soccer::{
    evaluate, paper, shoot, Collection, Encoding, GoalCentre, Outcome, RandomShot, Rate,
    RbfSettings, RbfShooter, Shooter, ShotFrame, SimParams, SomSettings, SomShooter, Trial,
    WidestGap,
};
use somkit_viz::{
    draw_curves, draw_field, CurveOptions, FieldLine, FieldMark, FieldOptions, FieldScene,
    LineKind, MarkKind, Series,
};

use crate::output::OutDir;
use crate::progress::Progress;
use crate::table::Table;

mod memo;

pub use memo::ShootMemo;

/// Everything one shooting run does.
#[derive(Debug, Clone, Serialize)]
pub struct ShootPlan {
    /// Random shots of the collection (the paper: 1,000).
    pub collect: usize,
    /// Trials of each evaluation set (the paper: 300).
    pub trials: Vec<usize>,
    /// The frame θs is learned in.
    pub frame: ShotFrame,
    /// Gaussian units of the RBF decision.
    pub units: usize,
    /// Rows and columns of the supervised SOM.
    pub som: (usize, usize),
    /// RBF unit counts of the sweep (played on the last evaluation set).
    pub sweep: Vec<usize>,
    /// Example trials drawn for every shooter (from the first evaluation set).
    pub pictures: usize,
    /// Seed of the collection; the sets follow it.
    pub seed: u64,
}

/// The most trials one set may ask for.
pub const MAX_TRIALS: usize = 1_000_000;

/// The most example trials drawn.
pub const MAX_PICTURES: usize = 20;

/// The shooters first in the list, which learn from the collection.
const LEARNED: usize = 2;

impl ShootPlan {
    /// Checks the sizes.
    pub fn check(&self) -> Result<()> {
        if self.collect == 0 || self.collect > MAX_TRIALS {
            bail!(
                "the collection needs 1..={MAX_TRIALS} trials, not {}",
                self.collect
            );
        }
        if self.trials.is_empty() {
            bail!("at least one evaluation set is needed");
        }
        if let Some(t) = self.trials.iter().find(|&&t| t == 0 || t > MAX_TRIALS) {
            bail!("an evaluation set needs 1..={MAX_TRIALS} trials, not {t}");
        }
        if self.units == 0 || self.sweep.contains(&0) {
            bail!("an RBF network needs at least one unit");
        }
        if self.som.0 == 0 || self.som.1 == 0 {
            bail!("the supervised SOM needs at least one row and one column");
        }
        if self.pictures > MAX_PICTURES.min(self.trials[0]) {
            bail!(
                "at most {} example trials can be drawn, not {}",
                MAX_PICTURES.min(self.trials[0]),
                self.pictures
            );
        }
        Ok(())
    }

    /// The encoding of the plan's frame.
    pub fn encoding(&self) -> Encoding {
        Encoding {
            frame: self.frame,
            ..Encoding::default()
        }
    }

    fn set_seed(&self, k: usize) -> u64 {
        self.seed.wrapping_add(1 + k as u64)
    }
}

/// One shooter's rate on every evaluation set.
#[derive(Debug, Clone, Serialize)]
pub struct ShooterRates {
    /// Its name.
    pub shooter: String,
    /// A short name for file names.
    pub stem: &'static str,
    /// One rate per set, in the plan's order.
    pub rates: Vec<Rate>,
}

/// One point of the unit sweep.
#[derive(Debug, Clone, Serialize)]
pub struct SweepPoint {
    /// Gaussian units.
    pub units: usize,
    /// Its rate on the last evaluation set.
    pub rate: Rate,
}

/// Everything a shooting run measured.
#[derive(Debug, Clone, Serialize)]
pub struct ShootResult {
    /// What was run.
    pub plan: ShootPlan,
    /// The simulator's parameters.
    pub params: SimParams,
    /// Goals of the collection (whether collected now or read from a file).
    pub collection: Rate,
    /// The paper's collection: 597 of 1,000.
    pub paper_collection: Rate,
    /// The paper's RBF network: 224 of 300.
    pub paper_rbf: Rate,
    /// Every shooter: the RBF network, the supervised SOM, then the baselines.
    pub shooters: Vec<ShooterRates>,
    /// Success against the number of RBF units.
    pub sweep: Vec<SweepPoint>,
    /// The sweep's picture, if there is a sweep.
    pub sweep_picture: Option<String>,
    /// Example shots: one picture per trial and shooter.
    pub shot_pictures: Vec<String>,
    /// Wall-clock seconds of collection, training and evaluation.
    pub phase_seconds: [f64; 3],
}

/// Runs the experiment; `collection` is a training set read from a file, else one is
/// collected (and written to `collection.json`); `memo` holds what other runs already
/// computed.
pub fn experiment(
    plan: &ShootPlan,
    collection: Option<Collection>,
    out: &OutDir,
    progress: &Progress,
    memo: &ShootMemo,
) -> Result<ShootResult> {
    plan.check()?;
    let p = SimParams::default();
    let start = Instant::now();
    let data = match collection {
        Some(c) => {
            if c.encoding != plan.encoding() {
                bail!(
                    "the training set was collected with {:?}, but the run asks for {:?}",
                    c.encoding,
                    plan.encoding()
                );
            }
            c
        }
        None => {
            progress.note(format!("collecting {} random shots", plan.collect));
            let goals = memo.goals(&p, plan.collect, plan.seed)?;
            let c = Collection::from_goals(&p, &goals, plan.collect, &plan.encoding());
            out.write_json("collection.json", &c)?;
            c
        }
    };
    let collect_s = start.elapsed().as_secs_f64();
    let start = Instant::now();
    progress.note(format!("training on {} goals", data.goals()));
    let rbf = train_rbf(&data, plan.units)?;
    let som = SomShooter::train(
        &data,
        &SomSettings {
            rows: plan.som.0,
            cols: plan.som.1,
            ..SomSettings::default()
        },
    )
    .context("training the supervised SOM")?;
    let train_s = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let shooters: [(&dyn Shooter, &'static str); 5] = [
        (&rbf, "rbf"),
        (&som, "som"),
        (&RandomShot, "random"),
        (&GoalCentre, "centre"),
        (&WidestGap, "gap"),
    ];
    let rates = evaluate_all(plan, &p, &shooters, progress, memo)?;
    let rbf_rates = rates.iter().find(|r| r.stem == "rbf");
    let sweep = sweep(plan, &data, &p, rbf_rates, progress)?;
    let evaluate_s = start.elapsed().as_secs_f64();
    let sweep_picture = draw_sweep(out, &sweep, &rates)?;
    let mut shot_pictures = Vec::new();
    for i in 0..plan.pictures {
        for (s, stem) in shooters {
            shot_pictures.push(draw_shot(out, &p, plan.set_seed(0), i, s, stem)?);
        }
    }
    Ok(ShootResult {
        plan: plan.clone(),
        params: p,
        collection: Rate::new("random (collection)", data.goals(), data.trials),
        paper_collection: Rate::new(
            "random (paper's collection)",
            paper::COLLECTION_GOALS,
            paper::COLLECTION_TRIALS,
        ),
        paper_rbf: Rate::new("paper's RBF network", paper::RBF_GOALS, paper::RBF_TRIALS),
        shooters: rates,
        sweep,
        sweep_picture,
        shot_pictures,
        phase_seconds: [collect_s, train_s, evaluate_s],
    })
}

/// Every shooter on every evaluation set; the first two learned from the collection, the
/// others (the baselines) are the same in every frame and come from `memo` when another run
/// played them.
fn evaluate_all(
    plan: &ShootPlan,
    p: &SimParams,
    shooters: &[(&dyn Shooter, &'static str)],
    progress: &Progress,
    memo: &ShootMemo,
) -> Result<Vec<ShooterRates>> {
    let mut out = Vec::new();
    for (i, &(s, stem)) in shooters.iter().enumerate() {
        progress.note(format!("evaluating {}", s.name()));
        let rates = plan
            .trials
            .iter()
            .enumerate()
            .map(|(k, &n)| {
                if i < LEARNED {
                    Ok(evaluate(s, p, n, plan.set_seed(k))?)
                } else {
                    memo.baseline((s, stem), p, n, plan.set_seed(k))
                }
            })
            .collect::<Result<Vec<_>>>()?;
        out.push(ShooterRates {
            shooter: s.name(),
            stem,
            rates,
        });
    }
    Ok(out)
}

fn train_rbf(data: &Collection, units: usize) -> Result<RbfShooter> {
    RbfShooter::train(
        data,
        &RbfSettings {
            units,
            ..RbfSettings::default()
        },
    )
    .with_context(|| format!("training the RBF network with {units} units"))
}

/// The RBF network with each unit count of the sweep on the last set; the plan's own count
/// is the network `rbf` was evaluated with, trained the same way, so its rate is reused.
fn sweep(
    plan: &ShootPlan,
    data: &Collection,
    p: &SimParams,
    rbf: Option<&ShooterRates>,
    progress: &Progress,
) -> Result<Vec<SweepPoint>> {
    let last = plan.trials.len() - 1;
    let (trials, seed) = (plan.trials[last], plan.set_seed(last));
    if !plan.sweep.is_empty() {
        progress.note(format!(
            "RBF units {:?} on {trials} trials each",
            plan.sweep
        ));
    }
    plan.sweep
        .iter()
        .map(|&units| {
            let rate = match rbf.and_then(|r| r.rates.last()) {
                Some(r) if units == plan.units => r.clone(),
                _ => evaluate(&train_rbf(data, units)?, p, trials, seed)?,
            };
            Ok(SweepPoint { units, rate })
        })
        .collect()
}

/// Success against the number of units, with the random shooter and the paper's RBF as
/// level lines.
fn draw_sweep(
    out: &OutDir,
    sweep: &[SweepPoint],
    rates: &[ShooterRates],
) -> Result<Option<String>> {
    let (Some(first), Some(last)) = (sweep.first(), sweep.last()) else {
        return Ok(None);
    };
    let span = [first.units as f64, last.units as f64];
    let level = |name: String, y: f64| Series::new(name, span.iter().map(|&x| (x, y)).collect());
    let mut series = vec![Series::new(
        "RBF network",
        sweep
            .iter()
            .map(|s| (s.units as f64, 100.0 * s.rate.rate))
            .collect(),
    )];
    if let Some(random) = rates.iter().find(|r| r.stem == "random") {
        let r = random.rates.last().expect("one rate per set");
        series.push(level("random within the posts".into(), 100.0 * r.rate));
    }
    series.push(level(
        "paper's RBF (224 of 300)".into(),
        100.0 * paper::RBF_GOALS as f64 / paper::RBF_TRIALS as f64,
    ));
    let options = CurveOptions {
        title: format!(
            "Goals against the number of RBF units ({} trials each)",
            first.rate.trials
        ),
        x_label: "Gaussian units N".into(),
        y_label: "goals (%)".into(),
        log_x: last.units >= 4 * first.units,
        ..CurveOptions::default()
    };
    let file = out.picture("rbf_units", |path| draw_curves(path, &series, &options))?;
    Ok(Some(file))
}

/// Where the aim line from `from` along `heading` ends: on the goal line, or 0.5 m on
/// when the shot points away from it.
fn aim_end(from: (f64, f64), heading: f64) -> (f64, f64) {
    let (c, s) = (heading.cos(), heading.sin());
    let t = if c < -1e-9 {
        (-from.0 / c).min(3.0)
    } else {
        0.5
    };
    (from.0 + t * c, from.1 + t * s)
}

fn outcome_text(o: Outcome) -> String {
    match o {
        Outcome::Goal => "goal".into(),
        Outcome::Blocked { defender } => format!("blocked by D{}", defender + 1),
        Outcome::Missed => "missed".into(),
        Outcome::Stopped => "stopped short".into(),
    }
}

/// Trial `index` of the set seeded `seed`, shot by `shooter`, drawn.
fn draw_shot(
    out: &OutDir,
    p: &SimParams,
    seed: u64,
    index: usize,
    shooter: &dyn Shooter,
    stem: &str,
) -> Result<String> {
    let trial = Trial::nth(p, seed, index as u64);
    let s = &trial.situation;
    let heading = shooter.aim(p, s, &mut trial_rng(seed, index as u64, 1));
    let shot = shoot(p, &trial, heading, 10);
    let xy = |q: &somkit_soccer::P2| (q.x, q.y);
    let ball = xy(&s.ball);
    let mut lines = vec![FieldLine {
        points: shot.ball_path.iter().map(xy).collect(),
        kind: LineKind::BallPath,
    }];
    for path in &shot.defender_paths {
        lines.push(FieldLine {
            points: path.iter().map(xy).collect(),
            kind: LineKind::DefenderPath,
        });
    }
    lines.push(FieldLine {
        points: vec![ball, aim_end(ball, heading)],
        kind: LineKind::Aim,
    });
    lines.retain(|l| l.points.len() >= 2);
    let mut marks = vec![FieldMark {
        at: ball,
        kind: MarkKind::Ball,
        label: String::new(),
    }];
    for (d, at) in s.defenders.iter().enumerate() {
        marks.push(FieldMark {
            at: xy(at),
            kind: MarkKind::Defender,
            label: format!("D{}", d + 1),
        });
    }
    let half = p.goal_half_width();
    let goals = [((0.0, -half), (0.0, half))];
    let scene = FieldScene {
        x: (0.0, p.field_length),
        y: (-p.field_width / 2.0, p.field_width / 2.0),
        goals: &goals,
        lines: &lines,
        marks: &marks,
    };
    let options = FieldOptions {
        title: format!(
            "Trial {}: {}, {} ({:.1}° in the field frame)",
            index + 1,
            shooter.name(),
            outcome_text(shot.outcome),
            ShotFrame::Field.angle(s, heading).to_degrees()
        ),
        ..FieldOptions::default()
    };
    out.picture(&format!("shot{}_{stem}", index + 1), |path| {
        draw_field(path, &scene, &options)
    })
}

fn percent(r: &Rate) -> String {
    format!("{}/{} = {:.1} %", r.goals, r.trials, 100.0 * r.rate)
}

fn interval(r: &Rate) -> String {
    format!("{:.1}–{:.1} %", 100.0 * r.low, 100.0 * r.high)
}

/// One row per shooter, the paper's RBF first: each set's rate and 95 % interval.
pub fn results_table(r: &ShootResult) -> Table {
    let mut headers = vec!["shooter".to_string()];
    for n in &r.plan.trials {
        headers.push(format!("{n} trials"));
        headers.push("95 %".into());
    }
    let mut t = Table::new(headers);
    let mut paper = vec![r.paper_rbf.shooter.clone()];
    // The paper's 300 trials go in the column of a 300-trial set, else in the first.
    let column = r
        .plan
        .trials
        .iter()
        .position(|&n| n == paper::RBF_TRIALS)
        .unwrap_or(0);
    for k in 0..r.plan.trials.len() {
        if k == column {
            paper.extend([percent(&r.paper_rbf), interval(&r.paper_rbf)]);
        } else {
            paper.extend(["–".to_string(), "–".to_string()]);
        }
    }
    t.row(paper);
    for s in &r.shooters {
        let mut row = vec![s.shooter.clone()];
        for rate in &s.rates {
            row.extend([percent(rate), interval(rate)]);
        }
        t.row(row);
    }
    t
}

/// The collection beside the paper's.
pub fn collection_table(r: &ShootResult) -> Table {
    let mut t = Table::new(["random shots", "goals", "95 %"]);
    for c in [&r.paper_collection, &r.collection] {
        t.row([c.shooter.clone(), percent(c), interval(c)]);
    }
    t
}

/// The sweep's table.
pub fn sweep_table(r: &ShootResult) -> Table {
    let mut t = Table::new(["RBF units", "goals", "95 %"]);
    for s in &r.sweep {
        t.row([s.units.to_string(), percent(&s.rate), interval(&s.rate)]);
    }
    t
}

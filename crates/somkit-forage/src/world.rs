//! The grid world and one run of a policy in it.
//!
//! The robots know the workspace, its districts and the number of targets m, nothing else.
//! Every step s = 1, 2, … runs in this order:
//! 1. **sense** (reconstruction R2): every working robot measures, without noise, the
//!    superposed field of the targets not yet found at its eight neighbour cells, and sees
//!    which of them are obstacles or outside the workspace. Obstacles found are shared by
//!    the team ([`Observation::blocked`]).
//! 2. **decide**: the [`Policy`] returns one move (or none: stay) per robot.
//! 3. **move**: a move into an obstacle or out of the workspace is not made; the robot stays
//!    and the attempt counts as a collision (R12). Several robots may share a cell.
//! 4. **find**: a target is found when a working robot stands on it, or within
//!    [`RunOptions::reach_radius`] of it (R1); it is removed at the end of the step and the
//!    field is recomputed without it.
//! 5. **break down**: robots whose breakdown comes after s moves stop (R15).
//!
//! The run is [`Outcome::Completed`] at the step the last target is found. It has
//! [`Outcome::Failed`] when the step cap passes first, or when no working robot is left:
//! a failed run is reported as failed, with the targets it found, and is never given a
//! search time.
//!
//! ```
//! use somkit_forage::{run, RunOptions, Scenario, policy::Sweep};
//! let s = Scenario::from_json(r#"{"width": 6, "height": 6, "robots": [[0, 0]], "targets": [[6, 6], [3, 0]]}"#)?;
//! let r = run(&s, &mut Sweep::new(&s), &RunOptions::default())?;
//! assert!(r.outcome.is_completed());
//! assert_eq!(r.trajectories[0].len(), r.outcome.steps() + 1);
//! # Ok::<(), somkit_forage::ForageError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::field::{FieldMap, FieldParams};
use crate::grid::{Cell, Dir8, Districts, Workspace};
use crate::scenario::Scenario;

/// Rules of a run that are not part of the scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunOptions {
    /// A target is found when a working robot is within this Euclidean distance of it
    /// (reconstruction R1: 0, the robot must stand on it, is the default; 1 also counts the
    /// four orthogonal neighbours).
    pub reach_radius: f64,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions { reach_radius: 0.0 }
    }
}

impl RunOptions {
    /// Checks the reach radius.
    pub fn check(&self) -> Result<()> {
        if !(self.reach_radius.is_finite() && self.reach_radius >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "reach_radius",
                value: self.reach_radius.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        Ok(())
    }
}

/// Something that steers the team.
pub trait Policy {
    /// A name for tables and pictures.
    fn name(&self) -> String;

    /// One entry per robot of the scenario (broken robots' entries are ignored): the move
    /// to make, or `None` to stay.
    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>>;

    /// What the policy counted during the run (empty by default).
    fn diagnostics(&self) -> Diagnostics {
        Diagnostics::default()
    }
}

/// The four fuzzy terms of the executed chromosome at one step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FuzzyTerms {
    /// Dispersion degree u1.
    pub u1: f64,
    /// Homodromous degree u2.
    pub u2: f64,
    /// District-difference degree u3.
    pub u3: f64,
    /// Centre pull u4.
    pub u4: f64,
}

/// Counters a policy keeps.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Diagnostics {
    /// Chaos operator applications (genetic planners).
    pub chaos_events: usize,
    /// Genetic-algorithm runs (one per step).
    pub ga_runs: usize,
    /// u1..u4 of the executed chromosome, per step (FCGA with term recording on).
    pub fuzzy: Vec<FuzzyTerms>,
    /// Chaos applications per step (genetic planners with term recording on).
    pub chaos_per_step: Vec<usize>,
    /// Plans asked of an assignment solver (SOM planners).
    pub plans: usize,
    /// Plans of the exact reference that fell back to the routing heuristic.
    pub heuristic_plans: usize,
}

/// Why a run failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailReason {
    /// The step cap passed with targets left.
    StepCap,
    /// Every robot had broken down with targets left.
    NoWorkingRobot,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    /// Every target found; `steps` is the search time.
    Completed {
        /// The step the last target was found.
        steps: usize,
    },
    /// Not every target found.
    Failed {
        /// The last step run.
        steps: usize,
        /// Targets found by then.
        found: usize,
        /// Why it stopped.
        reason: FailReason,
    },
}

impl Outcome {
    /// Whether every target was found.
    pub fn is_completed(&self) -> bool {
        matches!(self, Outcome::Completed { .. })
    }

    /// The search time of a completed run.
    pub fn search_time(&self) -> Option<usize> {
        match *self {
            Outcome::Completed { steps } => Some(steps),
            Outcome::Failed { .. } => None,
        }
    }

    /// The last step run.
    pub fn steps(&self) -> usize {
        match *self {
            Outcome::Completed { steps } | Outcome::Failed { steps, .. } => steps,
        }
    }
}

/// Everything one run produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// The policy's name.
    pub method: String,
    /// How it ended.
    pub outcome: Outcome,
    /// The step each target was found at.
    pub found_at: Vec<Option<usize>>,
    /// The robot that found each target.
    pub found_by: Vec<Option<usize>>,
    /// Path length of each robot (1 per straight move, √2 per diagonal one).
    pub travelled: Vec<f64>,
    /// Moves into obstacles or out of the workspace, per robot.
    pub collisions: Vec<usize>,
    /// Each robot's cell at step 0, 1, …, the last step (a broken robot repeats its cell).
    pub trajectories: Vec<Vec<Cell>>,
    /// The step after which each robot stopped, if it broke down.
    pub broken_after: Vec<Option<usize>>,
    /// The policy's counters.
    pub diagnostics: Diagnostics,
}

impl RunResult {
    /// Total path length of the team.
    pub fn total_travelled(&self) -> f64 {
        self.travelled.iter().sum()
    }

    /// Collisions of the team.
    pub fn total_collisions(&self) -> usize {
        self.collisions.iter().sum()
    }
}

/// What the robots know at the start of a step: the only view a [`Policy`] gets.
pub struct Observation<'a> {
    world: &'a World,
}

impl Observation<'_> {
    /// The step about to be made (1 for the first move).
    pub fn step(&self) -> usize {
        self.world.step + 1
    }

    /// The workspace.
    pub fn workspace(&self) -> Workspace {
        self.world.ws
    }

    /// The districts.
    pub fn districts(&self) -> Districts {
        self.world.districts
    }

    /// The field's parameters (A_t and R_t are known to the team).
    pub fn field_params(&self) -> &FieldParams {
        self.world.field.params()
    }

    /// m, the number of targets (known to the team from the start).
    pub fn num_targets(&self) -> usize {
        self.world.found_at.len()
    }

    /// Targets found so far.
    pub fn found(&self) -> usize {
        self.world.found_at.iter().flatten().count()
    }

    /// The robots' cells.
    pub fn robots(&self) -> &[Cell] {
        &self.world.robots
    }

    /// Number of robots in the scenario (working or not).
    pub fn num_robots(&self) -> usize {
        self.world.robots.len()
    }

    /// Whether robot `i` works.
    pub fn is_working(&self, i: usize) -> bool {
        self.world.working[i]
    }

    /// The working robots, in index order.
    pub fn working(&self) -> Vec<usize> {
        (0..self.world.robots.len())
            .filter(|&i| self.world.working[i])
            .collect()
    }

    /// The field robot `i` senses at its neighbour in direction `d` (0 outside the
    /// workspace).
    pub fn sense(&self, i: usize, d: Dir8) -> f64 {
        self.world.field.at(self.world.robots[i].step(d))
    }

    /// Whether a cell is known to be blocked: outside the workspace or a found obstacle.
    pub fn blocked(&self, c: Cell) -> bool {
        !self.world.ws.contains(c) || self.world.known[self.world.ws.index(c)]
    }

    /// The obstacles found so far.
    pub fn known_obstacles(&self) -> Vec<Cell> {
        (0..self.world.known.len())
            .filter(|&i| self.world.known[i])
            .map(|i| self.world.ws.cell(i))
            .collect()
    }

    /// Whether target `j` has been found (the robot that found it knows).
    pub fn is_found(&self, j: usize) -> bool {
        self.world.found_at[j].is_some()
    }

    /// A detector, used only by the explore-then-assign planners (the paper's robots sense
    /// the field alone): the targets not yet found that lie closer than `radius` to a
    /// working robot, with their cells, by target index.
    pub fn detect(&self, radius: f64) -> Vec<(usize, Cell)> {
        let w = self.world;
        w.scenario_targets
            .iter()
            .enumerate()
            .filter(|&(j, t)| {
                w.found_at[j].is_none()
                    && (0..w.robots.len())
                        .any(|i| w.working[i] && w.robots[i].distance(*t) < radius)
            })
            .map(|(j, &t)| (j, t))
            .collect()
    }
}

struct World {
    ws: Workspace,
    districts: Districts,
    obstacle: Vec<bool>,
    known: Vec<bool>,
    field: FieldMap,
    scenario_targets: Vec<Cell>,
    robots: Vec<Cell>,
    working: Vec<bool>,
    found_at: Vec<Option<usize>>,
    found_by: Vec<Option<usize>>,
    step: usize,
    travelled: Vec<f64>,
    collisions: Vec<usize>,
    trajectories: Vec<Vec<Cell>>,
    broken_after: Vec<Option<usize>>,
}

/// Runs a policy on a scenario until every target is found, the cap passes, or no robot
/// works.
pub fn run(
    scenario: &Scenario,
    policy: &mut dyn Policy,
    options: &RunOptions,
) -> Result<RunResult> {
    options.check()?;
    let mut world = World::new(scenario);
    world.break_down(scenario, 0);
    let outcome = loop {
        if world.working.iter().all(|w| !w) {
            break world.failed(FailReason::NoWorkingRobot);
        }
        if world.step == scenario.max_steps() {
            break world.failed(FailReason::StepCap);
        }
        world.sense();
        let moves = policy.moves(&Observation { world: &world })?;
        if moves.len() != world.robots.len() {
            return Err(ForageError::InvalidParameter {
                name: "moves",
                value: moves.len().to_string(),
                reason: "a policy must return one entry per robot",
            });
        }
        world.step += 1;
        world.apply(&moves);
        world.find(options.reach_radius);
        if world.found_at.iter().all(Option::is_some) {
            break Outcome::Completed { steps: world.step };
        }
        world.break_down(scenario, world.step);
    };
    Ok(RunResult {
        method: policy.name(),
        outcome,
        found_at: world.found_at,
        found_by: world.found_by,
        travelled: world.travelled,
        collisions: world.collisions,
        trajectories: world.trajectories,
        broken_after: world.broken_after,
        diagnostics: policy.diagnostics(),
    })
}

impl World {
    fn new(s: &Scenario) -> Self {
        let ws = s.workspace();
        let mut obstacle = vec![false; ws.cells()];
        for &o in s.obstacles() {
            obstacle[ws.index(o)] = true;
        }
        let k = s.robots().len();
        World {
            ws,
            districts: s.districts(),
            obstacle,
            known: vec![false; ws.cells()],
            field: FieldMap::new(ws, s.field(), s.targets()),
            scenario_targets: s.targets().to_vec(),
            robots: s.robots().to_vec(),
            working: vec![true; k],
            found_at: vec![None; s.targets().len()],
            found_by: vec![None; s.targets().len()],
            step: 0,
            travelled: vec![0.0; k],
            collisions: vec![0; k],
            trajectories: s.robots().iter().map(|&c| vec![c]).collect(),
            broken_after: vec![None; k],
        }
    }

    fn sense(&mut self) {
        for i in 0..self.robots.len() {
            if !self.working[i] {
                continue;
            }
            for d in Dir8::ALL {
                let c = self.robots[i].step(d);
                if self.ws.contains(c) {
                    let k = self.ws.index(c);
                    self.known[k] |= self.obstacle[k];
                }
            }
        }
    }

    fn apply(&mut self, moves: &[Option<Dir8>]) {
        for (i, m) in moves.iter().enumerate() {
            if let (true, Some(d)) = (self.working[i], m) {
                let to = self.robots[i].step(*d);
                if self.ws.contains(to) && !self.obstacle[self.ws.index(to)] {
                    self.robots[i] = to;
                    self.travelled[i] += d.length();
                } else {
                    self.collisions[i] += 1;
                    if self.ws.contains(to) {
                        self.known[self.ws.index(to)] = true;
                    }
                }
            }
            self.trajectories[i].push(self.robots[i]);
        }
    }

    fn find(&mut self, reach: f64) {
        let mut changed = false;
        for (j, &t) in self.scenario_targets.iter().enumerate() {
            if self.found_at[j].is_some() {
                continue;
            }
            let finder = (0..self.robots.len())
                .find(|&i| self.working[i] && self.robots[i].distance(t) <= reach);
            if let Some(i) = finder {
                self.found_at[j] = Some(self.step);
                self.found_by[j] = Some(i);
                changed = true;
            }
        }
        if changed {
            let open: Vec<Cell> = self
                .scenario_targets
                .iter()
                .zip(&self.found_at)
                .filter(|(_, f)| f.is_none())
                .map(|(&t, _)| t)
                .collect();
            self.field.recompute(&open);
        }
    }

    fn break_down(&mut self, s: &Scenario, after: usize) {
        for b in s.breakdowns().iter().filter(|b| b.after == after) {
            self.working[b.robot] = false;
            self.broken_after[b.robot] = Some(after);
        }
    }

    fn failed(&self, reason: FailReason) -> Outcome {
        Outcome::Failed {
            steps: self.step,
            found: self.found_at.iter().flatten().count(),
            reason,
        }
    }
}

//! Time-stepped simulation of robots carrying out a plan while the world changes.
//!
//! A [`Scenario`] gives the starting robots and targets, the robots' speed (distance per
//! step) and events: targets that move (a seeded random walk or a scripted path), robots
//! that break down, targets that appear. A [`Planner`] is asked for a [`Plan`] at step 0
//! and again at every step where something changed (an open target moved, a robot broke
//! down, a target appeared, an open target entered a new stage): receding-horizon planning.
//!
//! Every step s = 1, 2, … runs in this order:
//! 1. moving targets take their step; breakdowns, stage changes and new targets of step s
//!    happen (those of step 0 happen before the first plan);
//! 2. if anything changed, the planner is asked again, from the robots' current positions,
//!    for the open targets and what they still need;
//! 3. every working robot moves up to `speed` along its route, towards each target's
//!    current position; a robot that reaches its next target visits it and goes on with
//!    what is left of its step.
//!
//! A target j is done once n_j distinct robots have visited it; a visit, once made,
//! counts (also when the robot breaks down later). Who may be planned for depends on the
//! regime (see [`RegimeChoice`]): in the assignment regime only robots that have not visited any
//! target yet, one target each; in the routing regime every working robot, each barred from
//! the targets it already visited. When the working robots cannot meet what is left, the
//! run stops with [`Status::Infeasible`] and says which target falls short, and by how
//! much. The run ends [`Status::Completed`] at the step its last target is done (and no
//! target is still to appear), or [`Status::TimedOut`] after `max_steps`.
//!
//! ```
//! use somkit_assign::simulate::{run, BaselinePlanner, RunOptions, Scenario, Status};
//! use somkit_assign::routing::Objective;
//! let s = Scenario::from_json(r#"{
//!     "robots": [[0, 0], [1, 0]], "targets": [[0, 1], [1, 1]], "speed": 0.1,
//!     "events": [{"type": "breakdown", "at": 5, "robots": [1]}]
//! }"#)?;
//! let r = run(&s, &mut BaselinePlanner::new(Objective::TotalLength), &RunOptions::default())?;
//! assert!(matches!(r.status, Status::Completed { .. }));
//! assert_eq!(r.broken_robots, vec![1]);
//! # Ok::<(), somkit_assign::AssignError>(())
//! ```

mod compare;
mod planners;
mod scenario;

pub use compare::{
    compare, compare_with, relative_gap, standard_planners, Gap, RunSummary, ScenarioComparison,
};
pub use planners::{BaselinePlanner, SomPlanner};
pub use scenario::{Bounds, Event, RegimeChoice, Scenario};

use std::f64::consts::TAU;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::error::Result;
use crate::plan::{balance, Plan, Problem, Regime};
use crate::point::Point;

/// Something that plans: asked at step 0 and at every change.
pub trait Planner {
    /// A name for tables and pictures.
    fn name(&self) -> String;

    /// A plan for the problem; it must pass [`Plan::check`] (the simulation checks it).
    fn plan(&mut self, problem: &Problem) -> Result<Plan>;

    /// Told when a robot (by its scenario index) breaks down; does nothing by default.
    fn robot_removed(&mut self, _robot: usize) {}

    /// Told when a task (by its target index) enters stage `stage`; does nothing by default.
    fn task_stage(&mut self, _target: usize, _stage: usize) {}
}

/// Options of a run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunOptions {
    /// Keep a [`Frame`] every this many steps (and the last); 0 keeps none. Default 1.
    pub frame_every: usize,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions { frame_every: 1 }
    }
}

/// A target that cannot get the robots it needs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Shortfall {
    /// The target's number, or `None` for the total demand (assignment mode).
    pub target: Option<usize>,
    /// Distinct robots it still needs.
    pub needs: usize,
    /// Robots that could still serve it.
    pub available: usize,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Status {
    /// Every target done at this step.
    Completed {
        /// The completion step (time, in steps).
        step: usize,
    },
    /// At this step the working robots could no longer meet the demand.
    Infeasible {
        /// The step.
        step: usize,
        /// Who falls short.
        shortfalls: Vec<Shortfall>,
    },
    /// `max_steps` ran out first.
    TimedOut {
        /// The last step.
        step: usize,
    },
}

impl Status {
    /// The step the run ended at.
    pub fn step(&self) -> usize {
        match self {
            Status::Completed { step }
            | Status::Infeasible { step, .. }
            | Status::TimedOut { step } => *step,
        }
    }

    /// Whether every target was done.
    pub fn is_completed(&self) -> bool {
        matches!(self, Status::Completed { .. })
    }
}

/// What a robot is doing in a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotState {
    /// It has targets to go to.
    Busy,
    /// Working, with nothing to do.
    Idle,
    /// Broken down.
    Broken,
}

/// Where a target stands in a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetState {
    /// Not there yet.
    Pending,
    /// Waiting for robots.
    Open,
    /// Visited by as many robots as it needs.
    Done,
}

/// The state at one step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Frame {
    /// The step.
    pub step: usize,
    /// Robot positions.
    pub robots: Vec<Point>,
    /// Robot states.
    pub robot_states: Vec<RobotState>,
    /// Target positions (where a pending target will appear).
    pub targets: Vec<Point>,
    /// Target states.
    pub target_states: Vec<TargetState>,
    /// The target each robot is heading for, if any.
    pub heading: Vec<Option<usize>>,
}

/// A robot's visit to a target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Visit {
    /// The robot.
    pub robot: usize,
    /// The step it arrived.
    pub step: usize,
}

/// Plans made in each regime.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct RegimeCounts {
    /// Plans with one target per robot.
    pub assignment: usize,
    /// Plans where robots may serve several targets.
    pub routing: usize,
}

/// Everything a run produced.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationResult {
    /// The planner's name.
    pub planner: String,
    /// How it ended.
    pub status: Status,
    /// Distance each robot travelled.
    pub travelled: Vec<f64>,
    /// Sum of `travelled`.
    pub total_distance: f64,
    /// The longest distance one robot travelled.
    pub max_path: f64,
    /// Workload balance: max over mean of the distances of the robots that moved
    /// ([`balance`]).
    pub balance: Option<f64>,
    /// Robots that never moved and never broke down.
    pub idle_robots: Vec<usize>,
    /// Robots that broke down.
    pub broken_robots: Vec<usize>,
    /// Per target: the visits, in order.
    pub visits: Vec<Vec<Visit>>,
    /// Per target: the step it was done, if it was.
    pub done_at: Vec<Option<usize>>,
    /// Times the planner was asked.
    pub plans: usize,
    /// Plans made in each regime.
    pub regimes: RegimeCounts,
    /// Per robot: its position at every step from 0 to the last.
    pub trajectories: Vec<Vec<Point>>,
    /// Per target: its position at every step from 0 to the last (`None` before it appears).
    pub target_tracks: Vec<Vec<Option<Point>>>,
    /// Frames every [`RunOptions::frame_every`] steps, and the last.
    pub frames: Vec<Frame>,
}

impl SimulationResult {
    /// The completion step, when every target was done.
    pub fn completion_step(&self) -> Option<usize> {
        match self.status {
            Status::Completed { step } => Some(step),
            _ => None,
        }
    }
}

/// Runs a scenario with a planner.
///
/// Errors when the scenario does not pass [`Scenario::check`], or the planner fails or
/// returns a plan that does not fit its problem. An impossible demand is not an error: the
/// result says [`Status::Infeasible`].
pub fn run(
    scenario: &Scenario,
    planner: &mut dyn Planner,
    options: &RunOptions,
) -> Result<SimulationResult> {
    scenario.check()?;
    let mut w = World::new(scenario);
    let mut plans = 0;
    let mut regimes = RegimeCounts::default();
    let mut frames = Vec::new();
    let mut status = None;
    for s in 0..=scenario.max_steps {
        let mut changed = s == 0;
        if s > 0 {
            changed |= w.move_targets(scenario, s);
        }
        changed |= w.discrete_events(scenario, s, planner);
        if changed {
            match w.replan(scenario.mode, planner)? {
                Replan::Planned(r) => {
                    plans += 1;
                    match r {
                        Regime::Assignment => regimes.assignment += 1,
                        Regime::Routing => regimes.routing += 1,
                    }
                }
                Replan::Nothing => {}
                Replan::Infeasible(shortfalls) => {
                    status = Some(Status::Infeasible {
                        step: s,
                        shortfalls,
                    });
                }
            }
        }
        if status.is_none() && s > 0 {
            w.move_robots(scenario.speed, s);
        }
        w.record();
        let finished = status.is_none() && w.all_done(scenario, s);
        if finished {
            status = Some(Status::Completed { step: s });
        }
        let last = status.is_some() || s == scenario.max_steps;
        if options.frame_every > 0 && (s % options.frame_every == 0 || last) {
            frames.push(w.frame(s));
        }
        if status.is_some() {
            break;
        }
    }
    let status = status.unwrap_or(Status::TimedOut {
        step: scenario.max_steps,
    });
    let total_distance = w.travelled.iter().sum();
    let max_path = w.travelled.iter().copied().fold(0.0, f64::max);
    Ok(SimulationResult {
        planner: planner.name(),
        status,
        balance: balance(&w.travelled),
        idle_robots: (0..w.pos.len())
            .filter(|&k| !w.broken[k] && w.travelled[k] == 0.0)
            .collect(),
        broken_robots: (0..w.pos.len()).filter(|&k| w.broken[k]).collect(),
        total_distance,
        max_path,
        travelled: w.travelled,
        visits: w.visits,
        done_at: w.done_at,
        plans,
        regimes,
        trajectories: w.trajectories,
        target_tracks: w.tracks,
        frames,
    })
}

enum Replan {
    Planned(Regime),
    Nothing,
    Infeasible(Vec<Shortfall>),
}

/// The state of a run.
struct World {
    pos: Vec<Point>,
    broken: Vec<bool>,
    served_any: Vec<bool>,
    routes: Vec<Vec<usize>>,
    travelled: Vec<f64>,
    tpos: Vec<Point>,
    demand: Vec<usize>,
    appears: Vec<usize>,
    exists: Vec<bool>,
    visits: Vec<Vec<Visit>>,
    done_at: Vec<Option<usize>>,
    /// Next waypoint of each path event (by event index).
    waypoint: Vec<usize>,
    walk: ChaCha8Rng,
    trajectories: Vec<Vec<Point>>,
    tracks: Vec<Vec<Option<Point>>>,
}

impl World {
    fn new(s: &Scenario) -> Self {
        let mut tpos = s.targets.clone();
        let mut demand: Vec<usize> = (0..s.targets.len()).map(|j| s.demand(j)).collect();
        let mut appears = vec![0; s.targets.len()];
        for e in &s.events {
            if let Event::NewTarget {
                at,
                position,
                demand: d,
            } = e
            {
                tpos.push(*position);
                demand.push(*d);
                appears.push(*at);
            }
        }
        let (k, m) = (s.robots.len(), tpos.len());
        World {
            pos: s.robots.clone(),
            broken: vec![false; k],
            served_any: vec![false; k],
            routes: vec![Vec::new(); k],
            travelled: vec![0.0; k],
            exists: (0..m).map(|j| j < s.targets.len()).collect(),
            tpos,
            demand,
            appears,
            visits: vec![Vec::new(); m],
            done_at: vec![None; m],
            waypoint: vec![0; s.events.len()],
            walk: ChaCha8Rng::seed_from_u64(s.seed),
            trajectories: vec![Vec::new(); k],
            tracks: vec![Vec::new(); m],
        }
    }

    fn is_open(&self, j: usize) -> bool {
        self.exists[j] && self.done_at[j].is_none()
    }

    /// Moves the targets of random walks and paths; true when an open target moved.
    fn move_targets(&mut self, s: &Scenario, step: usize) -> bool {
        let mut changed = false;
        for (ei, e) in s.events.iter().enumerate() {
            match e {
                Event::RandomWalk {
                    at,
                    targets,
                    step: len,
                    until,
                } => {
                    if step <= *at || until.is_some_and(|u| step > u) {
                        continue;
                    }
                    for &j in targets {
                        // Drawn for every listed target at every active step, so that the
                        // motion does not depend on what the robots do.
                        let a = self.walk.random::<f64>() * TAU;
                        if !self.exists[j] {
                            continue;
                        }
                        let mut p = Point::new(
                            self.tpos[j].x + len * a.cos(),
                            self.tpos[j].y + len * a.sin(),
                        );
                        if let Some(b) = &s.bounds {
                            p = b.reflect(p);
                        }
                        changed |= self.is_open(j) && p != self.tpos[j];
                        self.tpos[j] = p;
                    }
                }
                Event::Path {
                    at,
                    target,
                    waypoints,
                    speed,
                } => {
                    let j = *target;
                    if step <= *at || !self.exists[j] {
                        continue;
                    }
                    let mut budget = *speed;
                    let before = self.tpos[j];
                    while budget > 0.0 && self.waypoint[ei] < waypoints.len() {
                        let goal = waypoints[self.waypoint[ei]];
                        let d = self.tpos[j].distance(goal);
                        if d <= budget {
                            self.tpos[j] = goal;
                            budget -= d;
                            self.waypoint[ei] += 1;
                        } else {
                            self.tpos[j] = toward(self.tpos[j], goal, budget);
                            budget = 0.0;
                        }
                    }
                    changed |= self.is_open(j) && before != self.tpos[j];
                }
                _ => {}
            }
        }
        changed
    }

    /// Breakdowns and new targets of this step; true when anything happened.
    fn discrete_events(&mut self, s: &Scenario, step: usize, planner: &mut dyn Planner) -> bool {
        let mut changed = false;
        for e in s.events.iter().filter(|e| e.at() == step) {
            match e {
                Event::Breakdown { robots, .. } => {
                    for &k in robots {
                        if !self.broken[k] {
                            self.broken[k] = true;
                            self.routes[k].clear();
                            planner.robot_removed(k);
                            changed = true;
                        }
                    }
                }
                Event::Stage { target, stage, .. } => {
                    planner.task_stage(*target, *stage);
                    changed |= self.is_open(*target);
                }
                _ => {}
            }
        }
        for j in 0..self.tpos.len() {
            if !self.exists[j] && self.appears[j] == step {
                self.exists[j] = true;
                changed = true;
            }
        }
        changed
    }

    fn replan(&mut self, mode: RegimeChoice, planner: &mut dyn Planner) -> Result<Replan> {
        let open: Vec<usize> = (0..self.tpos.len()).filter(|&j| self.is_open(j)).collect();
        for (k, r) in self.routes.iter_mut().enumerate() {
            if !self.broken[k] {
                r.clear();
            }
        }
        if open.is_empty() {
            return Ok(Replan::Nothing);
        }
        let need: Vec<usize> = open
            .iter()
            .map(|&j| self.demand[j] - self.visits[j].len())
            .collect();
        let total: usize = need.iter().sum();
        let working: Vec<usize> = (0..self.pos.len()).filter(|&k| !self.broken[k]).collect();
        let free: Vec<usize> = working
            .iter()
            .copied()
            .filter(|&k| !self.served_any[k])
            .collect();
        let regime = match mode {
            RegimeChoice::Assignment => Regime::Assignment,
            RegimeChoice::Routing => Regime::Routing,
            RegimeChoice::Auto => Regime::for_counts(free.len(), total as u128),
        };
        let robots = match regime {
            Regime::Assignment => {
                if free.len() < total {
                    return Ok(Replan::Infeasible(vec![Shortfall {
                        target: None,
                        needs: total,
                        available: free.len(),
                    }]));
                }
                free
            }
            Regime::Routing => {
                let shortfalls: Vec<Shortfall> = open
                    .iter()
                    .zip(&need)
                    .filter_map(|(&j, &n)| {
                        let available = working
                            .iter()
                            .filter(|&&k| !self.visits[j].iter().any(|v| v.robot == k))
                            .count();
                        (n > available).then_some(Shortfall {
                            target: Some(j),
                            needs: n,
                            available,
                        })
                    })
                    .collect();
                if !shortfalls.is_empty() {
                    return Ok(Replan::Infeasible(shortfalls));
                }
                working
            }
        };
        let mut barred = Vec::new();
        if regime == Regime::Routing {
            for (i, &k) in robots.iter().enumerate() {
                for (q, &j) in open.iter().enumerate() {
                    if self.visits[j].iter().any(|v| v.robot == k) {
                        barred.push((i, q));
                    }
                }
            }
        }
        let problem = Problem::new(
            robots.iter().map(|&k| self.pos[k]).collect(),
            open.iter().map(|&j| self.tpos[j]).collect(),
            need,
            regime,
        )?
        .with_barred(&barred)?
        .with_ids(robots.clone(), open.clone())?;
        let plan = planner.plan(&problem)?;
        plan.check(&problem)?;
        for (i, route) in plan.routes().iter().enumerate() {
            self.routes[robots[i]] = route.iter().map(|&q| open[q]).collect();
        }
        Ok(Replan::Planned(regime))
    }

    fn move_robots(&mut self, speed: f64, step: usize) {
        for k in 0..self.pos.len() {
            if self.broken[k] {
                continue;
            }
            let mut budget = speed;
            while budget > 0.0 && !self.routes[k].is_empty() {
                let j = self.routes[k][0];
                if !self.is_open(j) {
                    self.routes[k].remove(0);
                    continue;
                }
                let goal = self.tpos[j];
                let d = self.pos[k].distance(goal);
                if d <= budget {
                    self.pos[k] = goal;
                    self.travelled[k] += d;
                    budget -= d;
                    self.routes[k].remove(0);
                    self.visits[j].push(Visit { robot: k, step });
                    self.served_any[k] = true;
                    if self.visits[j].len() >= self.demand[j] {
                        self.done_at[j] = Some(step);
                    }
                } else {
                    self.pos[k] = toward(self.pos[k], goal, budget);
                    self.travelled[k] += budget;
                    budget = 0.0;
                }
            }
        }
    }

    fn all_done(&self, s: &Scenario, step: usize) -> bool {
        let pending = s
            .events
            .iter()
            .any(|e| matches!(e, Event::NewTarget { at, .. } if *at > step));
        !pending && self.done_at.iter().all(Option::is_some)
    }

    fn record(&mut self) {
        for (t, p) in self.trajectories.iter_mut().zip(&self.pos) {
            t.push(*p);
        }
        for (j, t) in self.tracks.iter_mut().enumerate() {
            t.push(self.exists[j].then_some(self.tpos[j]));
        }
    }

    fn frame(&self, step: usize) -> Frame {
        Frame {
            step,
            robots: self.pos.clone(),
            robot_states: (0..self.pos.len())
                .map(|k| {
                    if self.broken[k] {
                        RobotState::Broken
                    } else if self.routes[k].is_empty() {
                        RobotState::Idle
                    } else {
                        RobotState::Busy
                    }
                })
                .collect(),
            targets: self.tpos.clone(),
            target_states: (0..self.tpos.len())
                .map(|j| {
                    if !self.exists[j] {
                        TargetState::Pending
                    } else if self.done_at[j].is_some() {
                        TargetState::Done
                    } else {
                        TargetState::Open
                    }
                })
                .collect(),
            heading: self.routes.iter().map(|r| r.first().copied()).collect(),
        }
    }
}

/// The point `len` from `from` towards `to`.
fn toward(from: Point, to: Point, len: f64) -> Point {
    let d = from.distance(to);
    if d <= len || d == 0.0 {
        return to;
    }
    let f = len / d;
    Point::new(from.x + f * (to.x - from.x), from.y + f * (to.y - from.y))
}

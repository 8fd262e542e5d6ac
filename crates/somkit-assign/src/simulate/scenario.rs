//! The scenario file: robots, targets, speed, and the events of a run (JSON).
//!
//! ```json
//! {
//!   "name": "breakdown",
//!   "description": "10 robots, 4 targets with demands 2, 1, 2, 3; robots 1 and 6 break down",
//!   "robots": [[0.1, 0.1], [0.9, 0.2]],
//!   "targets": [[0.5, 0.5]],
//!   "demands": [2],
//!   "speed": 0.01,
//!   "max_steps": 2000,
//!   "seed": 1,
//!   "mode": "auto",
//!   "bounds": {"min": [0, 0], "max": [1, 1]},
//!   "events": [
//!     {"type": "breakdown", "at": 30, "robots": [1]},
//!     {"type": "new_target", "at": 50, "position": [0.2, 0.8], "demand": 1},
//!     {"type": "random_walk", "at": 0, "targets": [0], "step": 0.003, "until": 400},
//!     {"type": "path", "at": 10, "target": 1, "waypoints": [[0.8, 0.8], [0.2, 0.8]], "speed": 0.004}
//!   ]
//! }
//! ```
//!
//! Only `robots` and `speed` are required. `demands` (one per initial target, each ≥ 1)
//! defaults to 1 each; `max_steps` to 10,000; `seed` (of the random walks) to 0; `mode` to
//! `auto`; `bounds` (the box random walks are reflected into) to none. Targets are numbered
//! in order: the initial ones first, then one per `new_target` event in the order the
//! events are written; events name targets by these numbers and robots by their index.
//!
//! Events (step `at` counts from 0; robots move for the first time in step 1):
//! - `breakdown`: the robots stop for good at step `at`; the targets they were going to are
//!   taken by others (their visits made before still count).
//! - `new_target`: a target appears at step `at` with its demand (default 1).
//! - `random_walk`: each listed target takes one step of length `step` in a uniformly
//!   random direction at every step after `at`, up to and including `until` (default: for
//!   ever), reflected into `bounds` when given. The directions come from the scenario's
//!   seed alone, so every planner sees the same motion.
//! - `path`: the target moves at `speed` along the waypoints in order at every step after
//!   `at`, and stays at the last one.
//!
//! A motion of a target that has not appeared yet takes effect once it has (a path then
//! starts from where the target appeared).

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result, Role};
use crate::instance::check_demands;
use crate::point::{check_points, Point};

/// Whether robots take one target each, may serve several, or whichever fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RegimeChoice {
    /// At every plan: the assignment regime when the robots that have not served yet cover
    /// the remaining demand one target each, the routing regime otherwise (default).
    #[default]
    Auto,
    /// Each robot serves at most one target; the run is infeasible when the robots that
    /// have not served yet are fewer than the remaining demand.
    Assignment,
    /// Robots may serve several targets; infeasible only when a target needs more distinct
    /// robots than can still serve it.
    Routing,
}

/// The box random walks are reflected into.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
}

impl Bounds {
    /// Reflects a point into the box (then clamps, for steps longer than the box).
    pub fn reflect(&self, p: Point) -> Point {
        let fold = |v: f64, lo: f64, hi: f64| {
            let v = if v < lo { 2.0 * lo - v } else { v };
            let v = if v > hi { 2.0 * hi - v } else { v };
            v.clamp(lo, hi)
        };
        Point::new(
            fold(p.x, self.min.x, self.max.x),
            fold(p.y, self.min.y, self.max.y),
        )
    }
}

/// Something that happens during a run (see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Event {
    /// Robots break down at step `at`.
    Breakdown {
        /// The step.
        at: usize,
        /// Indices of the robots.
        robots: Vec<usize>,
    },
    /// A target appears at step `at`.
    NewTarget {
        /// The step.
        at: usize,
        /// Where.
        position: Point,
        /// How many distinct robots it needs (default 1).
        #[serde(default = "one")]
        demand: usize,
    },
    /// A target (a task) enters a new stage at step `at`: what it requires changes, and the
    /// planner is told ([`super::Planner::task_stage`]) and asked again if it is open.
    Stage {
        /// The step.
        at: usize,
        /// The target's number.
        target: usize,
        /// The stage it enters.
        stage: usize,
    },
    /// Targets walk at random after step `at`.
    RandomWalk {
        /// The step after which they start.
        at: usize,
        /// The targets' numbers.
        targets: Vec<usize>,
        /// Length of one step.
        step: f64,
        /// Last step that moves them (default: none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        until: Option<usize>,
    },
    /// A target follows waypoints after step `at`.
    Path {
        /// The step after which it starts.
        at: usize,
        /// The target's number.
        target: usize,
        /// Points visited in order.
        waypoints: Vec<Point>,
        /// Distance per step.
        speed: f64,
    },
}

fn one() -> usize {
    1
}

fn default_max_steps() -> usize {
    10_000
}

impl Event {
    /// The step the event happens at (or after which a motion starts).
    pub fn at(&self) -> usize {
        match self {
            Event::Breakdown { at, .. }
            | Event::Stage { at, .. }
            | Event::NewTarget { at, .. }
            | Event::RandomWalk { at, .. }
            | Event::Path { at, .. } => *at,
        }
    }

    fn describe(&self) -> String {
        let kind = match self {
            Event::Breakdown { .. } => "breakdown",
            Event::Stage { .. } => "stage",
            Event::NewTarget { .. } => "new_target",
            Event::RandomWalk { .. } => "random_walk",
            Event::Path { .. } => "path",
        };
        format!("the {kind} event at step {}", self.at())
    }
}

/// A scenario: the starting state, the robots' speed and the events of a run.
///
/// ```
/// use somkit_assign::simulate::Scenario;
/// let s = Scenario::from_json(r#"{
///     "robots": [[0, 0], [1, 0]], "targets": [[0.5, 1]], "speed": 0.1,
///     "events": [{"type": "breakdown", "at": 3, "robots": [0]}]
/// }"#)?;
/// assert_eq!(s.total_targets(), 1);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name.
    #[serde(default)]
    pub name: String,
    /// What it shows.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Robot start positions.
    pub robots: Vec<Point>,
    /// Initial target positions.
    #[serde(default)]
    pub targets: Vec<Point>,
    /// Demands of the initial targets (default 1 each).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub demands: Option<Vec<usize>>,
    /// Distance a robot covers per step.
    pub speed: f64,
    /// Steps after which the run stops unfinished (default 10,000).
    #[serde(default = "default_max_steps")]
    pub max_steps: usize,
    /// Seed of the random walks (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Assignment, routing, or automatic (default).
    #[serde(default)]
    pub mode: RegimeChoice,
    /// Box random walks are reflected into.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Bounds>,
    /// The events.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<Event>,
}

impl Scenario {
    /// Reads and checks a scenario from JSON.
    pub fn from_json(text: &str) -> Result<Self> {
        // A byte-order mark, as some editors write, is not part of the JSON.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let s: Scenario = serde_json::from_str(text).map_err(|e| AssignError::Parse {
            format: "JSON",
            line: e.line(),
            message: e.to_string(),
        })?;
        s.check()?;
        Ok(s)
    }

    /// Writes the scenario as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The same scenario with another seed for its random walks.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Initial targets plus those that appear later.
    pub fn total_targets(&self) -> usize {
        self.targets.len()
            + self
                .events
                .iter()
                .filter(|e| matches!(e, Event::NewTarget { .. }))
                .count()
    }

    /// Demand of initial target `j`.
    pub fn demand(&self, j: usize) -> usize {
        self.demands.as_ref().map_or(1, |d| d[j])
    }

    /// Checks everything a run relies on: robots and at least one target, finite
    /// coordinates, positive demands (one per initial target), a positive finite speed, at
    /// least one step, a proper bounds box, and events that name existing robots and
    /// targets with sound parameters.
    pub fn check(&self) -> Result<()> {
        if self.robots.is_empty() {
            return Err(AssignError::NoRobots);
        }
        if self.total_targets() == 0 {
            return Err(AssignError::NoTargets);
        }
        check_points(Role::Robot, &self.robots)?;
        check_points(Role::Target, &self.targets)?;
        if let Some(d) = &self.demands {
            check_demands(d, &self.targets)?;
        }
        positive("speed", self.speed)?;
        if self.max_steps == 0 {
            return Err(AssignError::InvalidParameter {
                name: "max_steps",
                value: "0".into(),
                reason: "at least one step is needed",
            });
        }
        if let Some(b) = &self.bounds {
            if !(b.min.is_finite() && b.max.is_finite() && b.min.x < b.max.x && b.min.y < b.max.y) {
                return Err(AssignError::InvalidScenario {
                    reason: format!(
                        "bounds min ({}, {}) must lie below and left of max ({}, {})",
                        b.min.x, b.min.y, b.max.x, b.max.y
                    ),
                });
            }
        }
        let (k, m) = (self.robots.len(), self.total_targets());
        let mut next_target = self.targets.len();
        for e in &self.events {
            let known = |role: Role, index: usize, count: usize| {
                if index < count {
                    Ok(())
                } else {
                    Err(AssignError::UnknownIndex {
                        role,
                        index,
                        count,
                        context: e.describe(),
                    })
                }
            };
            match e {
                Event::Breakdown { robots, .. } => {
                    for &r in robots {
                        known(Role::Robot, r, k)?;
                    }
                }
                Event::Stage { target, .. } => known(Role::Target, *target, m)?,
                Event::NewTarget {
                    position, demand, ..
                } => {
                    position.check(Role::Target, next_target)?;
                    if *demand == 0 {
                        return Err(AssignError::ZeroDemand {
                            target: next_target,
                        });
                    }
                    next_target += 1;
                }
                Event::RandomWalk {
                    at,
                    targets,
                    step,
                    until,
                } => {
                    for &t in targets {
                        known(Role::Target, t, m)?;
                    }
                    if !(step.is_finite() && *step >= 0.0) {
                        return Err(AssignError::InvalidParameter {
                            name: "step",
                            value: step.to_string(),
                            reason: "a random walk's step must be finite and non-negative",
                        });
                    }
                    if until.is_some_and(|u| u < *at) {
                        return Err(AssignError::InvalidScenario {
                            reason: format!("{} ends before it starts", e.describe()),
                        });
                    }
                }
                Event::Path {
                    target,
                    waypoints,
                    speed,
                    ..
                } => {
                    known(Role::Target, *target, m)?;
                    if waypoints.is_empty() {
                        return Err(AssignError::InvalidScenario {
                            reason: format!("{} has no waypoints", e.describe()),
                        });
                    }
                    if let Some(p) = waypoints.iter().find(|p| !p.is_finite()) {
                        return Err(AssignError::InvalidScenario {
                            reason: format!(
                                "{} has a non-finite waypoint ({}, {})",
                                e.describe(),
                                p.x,
                                p.y
                            ),
                        });
                    }
                    positive("speed", *speed)?;
                }
            }
        }
        self.check_reach()
    }

    /// Where every target (initial, then new) first appears.
    fn start_positions(&self) -> Vec<Point> {
        let mut starts = self.targets.clone();
        starts.extend(self.events.iter().filter_map(|e| match e {
            Event::NewTarget { position, .. } => Some(*position),
            _ => None,
        }));
        starts
    }

    /// Checks that no point of the run can leave ±[`MAX_COORDINATE`]: robots, targets,
    /// bounds and waypoints, and the farthest a random walk can take its targets (its step
    /// times its steps, unless `bounds` reflect it, in which case its targets must start
    /// inside them).
    fn check_reach(&self) -> Result<()> {
        let far = |p: &Point| p.x.abs().max(p.y.abs());
        let beyond = |what: String, p: &Point| {
            AssignError::InvalidScenario {
            reason: format!(
                "{what} at ({}, {}) lies beyond ±{MAX_COORDINATE:e}, the largest coordinate a scenario may use",
                short(p.x),
                short(p.y)
            ),
        }
        };
        for (role, points) in [("robot", &self.robots), ("target", &self.start_positions())] {
            if let Some((i, p)) = points
                .iter()
                .enumerate()
                .find(|(_, p)| far(p) > MAX_COORDINATE)
            {
                return Err(beyond(format!("{role} {i}"), p));
            }
        }
        if let Some(b) = self
            .bounds
            .as_ref()
            .filter(|b| far(&b.min).max(far(&b.max)) > MAX_COORDINATE)
        {
            let p = if far(&b.min) > MAX_COORDINATE {
                b.min
            } else {
                b.max
            };
            return Err(beyond("a corner of the bounds".into(), &p));
        }
        let starts = self.start_positions();
        for e in &self.events {
            match e {
                Event::Path { waypoints, .. } => {
                    if let Some(p) = waypoints.iter().find(|p| far(p) > MAX_COORDINATE) {
                        return Err(beyond(format!("a waypoint of {}", e.describe()), p));
                    }
                }
                Event::RandomWalk {
                    at,
                    targets,
                    step,
                    until,
                } => {
                    let walked = until
                        .unwrap_or(self.max_steps)
                        .min(self.max_steps)
                        .saturating_sub(*at);
                    for &t in targets {
                        self.check_walk(e, starts[t], t, *step, walked)?;
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Checks one target's random walk of `walked` steps of `step` from `start`.
    fn check_walk(
        &self,
        e: &Event,
        start: Point,
        t: usize,
        step: f64,
        walked: usize,
    ) -> Result<()> {
        let inside = |b: &Bounds| {
            (b.min.x..=b.max.x).contains(&start.x) && (b.min.y..=b.max.y).contains(&start.y)
        };
        let reason = match &self.bounds {
            Some(b) if !inside(b) => format!(
                "target {t} starts at ({}, {}), outside the bounds [{}, {}] x [{}, {}] that {} reflects it into; move the target or the bounds",
                start.x, start.y, b.min.x, b.max.x, b.min.y, b.max.y, e.describe()
            ),
            Some(_) if step > MAX_COORDINATE => format!(
                "{} has a step of {step:e}, beyond ±{MAX_COORDINATE:e}, the largest coordinate a scenario may use",
                e.describe()
            ),
            Some(_) => return Ok(()),
            None if start.x.abs().max(start.y.abs()) + step * walked as f64 > MAX_COORDINATE => format!(
                "{} can take target {t} beyond ±{MAX_COORDINATE:e}, the largest coordinate a scenario may use ({walked} steps of {step:e} from ({}, {})); shorten the step or give bounds",
                e.describe(), start.x, start.y
            ),
            None => return Ok(()),
        };
        Err(AssignError::InvalidScenario { reason })
    }
}

/// A coordinate for a message: as written when moderate, else in scientific notation.
fn short(v: f64) -> String {
    if v == 0.0 || (1e-4..1e6).contains(&v.abs()) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

/// The largest coordinate magnitude a scenario may use or reach: squared distances stay
/// finite, and the pictures can draw every point.
pub const MAX_COORDINATE: f64 = 1e150;

fn positive(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(AssignError::InvalidParameter {
            name,
            value: v.to_string(),
            reason: "must be finite and positive",
        })
    }
}

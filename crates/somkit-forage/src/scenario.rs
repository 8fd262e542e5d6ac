//! Scenarios: the workspace, robot starts, targets, obstacles, breakdowns and the step cap,
//! as JSON.
//!
//! ```json
//! {
//!   "name": "Fig. 5",
//!   "width": 20, "height": 30,
//!   "robots": [[8, 26], [14, 25], [8, 11]],
//!   "targets": [[0, 23], [11, 21], [15, 19], [18, 28], [11, 3], [17, 6]],
//!   "obstacles": [[3, 17], [15, 15], [19, 13], [2, 10], [3, 9], [18, 3]],
//!   "breakdowns": [{"robot": 1, "after": 10}],
//!   "max_steps": 217,
//!   "districts": {"rows": 2, "cols": 2},
//!   "field": {"peak": 50, "radius": 10}
//! }
//! ```
//!
//! Only `robots` and `targets` are required. `width` and `height` default to the paper's
//! 20 × 30; `max_steps` defaults to ⌈cells / robots⌉, the steps an exhaustive sweep by the
//! team needs (217 for 651 cells and 3 robots, the paper's time limit); `districts` to
//! 2 × 2; `field` to A_t = 50, R_t = 10. A breakdown `{"robot": i, "after": s}` stops robot
//! i after its s-th move: it stays where it is from step s + 1 on (`after: 0` means it never
//! moves).
//!
//! [`Scenario::from_json`] checks everything before any step runs: every item inside the
//! grid, no target or robot on an obstacle, no robot on a target, no two targets or two
//! obstacles in one cell, at least one robot and one target, and breakdowns that name
//! existing robots once each. Robots may share a cell (experiment 4.3 starts all three at
//! (0, 0)).

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Item, Result};
use crate::field::FieldParams;
use crate::grid::{Cell, Districts, Workspace};

/// A robot that stops working after a number of moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Breakdown {
    /// The robot's index.
    pub robot: usize,
    /// Moves it makes before it stops.
    pub after: usize,
}

/// The unchecked form of a scenario, exactly as its JSON reads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// A label for tables and pictures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// W (default 20).
    #[serde(default = "default_width")]
    pub width: i64,
    /// H (default 30).
    #[serde(default = "default_height")]
    pub height: i64,
    /// Robot start cells.
    pub robots: Vec<[i64; 2]>,
    /// Target cells.
    pub targets: Vec<[i64; 2]>,
    /// Obstacle cells.
    #[serde(default)]
    pub obstacles: Vec<[i64; 2]>,
    /// Robots that break down.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub breakdowns: Vec<Breakdown>,
    /// The step cap (default ⌈cells / robots⌉).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<usize>,
    /// The district split (default 2 × 2).
    #[serde(default)]
    pub districts: Districts,
    /// The targets' field (default A_t = 50, R_t = 10).
    #[serde(default)]
    pub field: FieldParams,
}

fn default_width() -> i64 {
    20
}

fn default_height() -> i64 {
    30
}

/// A checked scenario.
///
/// ```
/// use somkit_forage::{Cell, Scenario};
/// let s = Scenario::from_json(r#"{"robots": [[0, 0], [0, 0], [0, 0]], "targets": [[5, 5]]}"#)?;
/// assert_eq!(s.max_steps(), 217);
/// assert_eq!(s.robots()[2], Cell::new(0, 0));
/// let again = Scenario::from_json(&s.to_json())?;
/// assert_eq!(again, s);
/// # Ok::<(), somkit_forage::ForageError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    name: Option<String>,
    ws: Workspace,
    robots: Vec<Cell>,
    targets: Vec<Cell>,
    obstacles: Vec<Cell>,
    breakdowns: Vec<Breakdown>,
    max_steps: usize,
    districts: Districts,
    field: FieldParams,
}

impl Scenario {
    /// Parses and checks a scenario.
    pub fn from_json(text: &str) -> Result<Self> {
        let spec: ScenarioSpec =
            serde_json::from_str(text).map_err(|e| ForageError::Json(e.to_string()))?;
        Scenario::new(spec)
    }

    /// Checks a scenario spec.
    pub fn new(spec: ScenarioSpec) -> Result<Self> {
        let ws = Workspace::new(spec.width, spec.height)?;
        spec.districts.check()?;
        spec.field.check()?;
        if spec.robots.is_empty() {
            return Err(ForageError::NoRobots);
        }
        if spec.targets.is_empty() {
            return Err(ForageError::NoTargets);
        }
        let robots = cells_in(&ws, Item::Robot, &spec.robots)?;
        let targets = cells_in(&ws, Item::Target, &spec.targets)?;
        let obstacles = cells_in(&ws, Item::Obstacle, &spec.obstacles)?;
        check_distinct(&ws, Item::Target, &targets)?;
        check_distinct(&ws, Item::Obstacle, &obstacles)?;
        let mut blocked = vec![false; ws.cells()];
        for &o in &obstacles {
            blocked[ws.index(o)] = true;
        }
        for (item, list) in [(Item::Target, &targets), (Item::Robot, &robots)] {
            if let Some((index, c)) = list
                .iter()
                .enumerate()
                .find(|(_, c)| blocked[ws.index(**c)])
            {
                return Err(ForageError::OnObstacle {
                    item,
                    index,
                    x: c.x,
                    y: c.y,
                });
            }
        }
        for (robot, r) in robots.iter().enumerate() {
            if let Some(target) = targets.iter().position(|t| t == r) {
                return Err(ForageError::RobotOnTarget {
                    robot,
                    target,
                    x: r.x,
                    y: r.y,
                });
            }
        }
        check_breakdowns(&spec.breakdowns, robots.len())?;
        let max_steps = match spec.max_steps {
            Some(0) => {
                return Err(ForageError::InvalidParameter {
                    name: "max_steps",
                    value: "0".into(),
                    reason: "at least one step is needed",
                })
            }
            Some(s) => s,
            None => sweep_cap(&ws, robots.len()),
        };
        Ok(Scenario {
            name: spec.name,
            ws,
            robots,
            targets,
            obstacles,
            breakdowns: spec.breakdowns,
            max_steps,
            districts: spec.districts,
            field: spec.field,
        })
    }

    /// The unchecked form (what [`Scenario::to_json`] writes).
    pub fn spec(&self) -> ScenarioSpec {
        let raw = |v: &[Cell]| v.iter().map(|c| [i64::from(c.x), i64::from(c.y)]).collect();
        ScenarioSpec {
            name: self.name.clone(),
            width: i64::from(self.ws.width()),
            height: i64::from(self.ws.height()),
            robots: raw(&self.robots),
            targets: raw(&self.targets),
            obstacles: raw(&self.obstacles),
            breakdowns: self.breakdowns.clone(),
            max_steps: Some(self.max_steps),
            districts: self.districts,
            field: self.field,
        }
    }

    /// The scenario as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.spec()).expect("a scenario always serialises")
    }

    /// The same scenario with another step cap.
    pub fn with_max_steps(mut self, max_steps: usize) -> Result<Self> {
        if max_steps == 0 {
            return Err(ForageError::InvalidParameter {
                name: "max_steps",
                value: "0".into(),
                reason: "at least one step is needed",
            });
        }
        self.max_steps = max_steps;
        Ok(self)
    }

    /// The same scenario with another field.
    pub fn with_field(mut self, field: FieldParams) -> Result<Self> {
        field.check()?;
        self.field = field;
        Ok(self)
    }

    /// The same scenario with a name.
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = Some(name.into());
        self
    }

    /// The label, if any.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// The workspace.
    pub fn workspace(&self) -> Workspace {
        self.ws
    }

    /// Robot starts.
    pub fn robots(&self) -> &[Cell] {
        &self.robots
    }

    /// Targets.
    pub fn targets(&self) -> &[Cell] {
        &self.targets
    }

    /// Obstacles.
    pub fn obstacles(&self) -> &[Cell] {
        &self.obstacles
    }

    /// Breakdowns.
    pub fn breakdowns(&self) -> &[Breakdown] {
        &self.breakdowns
    }

    /// The step cap: a run that has not found every target by then has failed.
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The districts.
    pub fn districts(&self) -> Districts {
        self.districts
    }

    /// The targets' field.
    pub fn field(&self) -> FieldParams {
        self.field
    }
}

/// ⌈cells / robots⌉: the steps an exhaustive sweep by the team needs.
///
/// ```
/// use somkit_forage::{scenario::sweep_cap, Workspace};
/// assert_eq!(sweep_cap(&Workspace::paper(), 3), 217);
/// ```
pub fn sweep_cap(ws: &Workspace, robots: usize) -> usize {
    ws.cells().div_ceil(robots.max(1))
}

fn cells_in(ws: &Workspace, item: Item, raw: &[[i64; 2]]) -> Result<Vec<Cell>> {
    raw.iter()
        .enumerate()
        .map(|(index, &[x, y])| {
            let inside = (0..=i64::from(ws.width())).contains(&x)
                && (0..=i64::from(ws.height())).contains(&y);
            if inside {
                Ok(Cell::new(x as i32, y as i32))
            } else {
                Err(ForageError::OutsideGrid {
                    item,
                    index,
                    x,
                    y,
                    width: ws.width(),
                    height: ws.height(),
                })
            }
        })
        .collect()
}

fn check_distinct(ws: &Workspace, item: Item, cells: &[Cell]) -> Result<()> {
    let mut first = vec![usize::MAX; ws.cells()];
    for (i, &c) in cells.iter().enumerate() {
        let slot = &mut first[ws.index(c)];
        if *slot != usize::MAX {
            return Err(ForageError::SharedCell {
                item,
                first: *slot,
                second: i,
                x: c.x,
                y: c.y,
            });
        }
        *slot = i;
    }
    Ok(())
}

fn check_breakdowns(breakdowns: &[Breakdown], robots: usize) -> Result<()> {
    let mut seen = vec![false; robots];
    for (index, b) in breakdowns.iter().enumerate() {
        if b.robot >= robots {
            return Err(ForageError::BadBreakdown {
                index,
                robot: b.robot,
                reason: format!("the scenario has {robots} robots"),
            });
        }
        if std::mem::replace(&mut seen[b.robot], true) {
            return Err(ForageError::BadBreakdown {
                index,
                robot: b.robot,
                reason: "that robot already breaks down earlier in the list".into(),
            });
        }
    }
    Ok(())
}

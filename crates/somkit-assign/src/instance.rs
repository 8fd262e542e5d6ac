//! Robots and targets: the assignment instance, its checks and its file formats.
//!
//! JSON: `{"robots": [[x, y], ...], "targets": [[x, y], ...], "demands": [n_0, ...]}` with
//! `demands` optional (one positive integer per target).
//!
//! CSV: one point per line, `kind,x,y[,demand]` where `kind` is `robot` or `target`; a
//! demand may follow a target only, and then every target must have one. Blank lines,
//! lines starting with `#` and a header line starting with `kind` are skipped.

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result, Role};
use crate::point::{check_points, Point};

/// K robots and M targets in the plane, with optional target demands n_j.
///
/// Coordinates are checked when the instance is built: there is at least one robot and one
/// target and every coordinate is finite and within ±[`crate::point::COORDINATE_BOUND`]
/// (10¹⁰⁰), so that every distance, and every sum of them, is finite. Whether the instance can be solved with one
/// target per robot is checked by [`Instance::check_cover`], which every solver calls.
///
/// ```
/// use somkit_assign::{Instance, Point};
/// let inst = Instance::new(
///     vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)],
///     vec![Point::new(0.0, 1.0)],
/// )?;
/// assert_eq!((inst.robots().len(), inst.targets().len()), (2, 1));
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Instance {
    robots: Vec<Point>,
    targets: Vec<Point>,
    demands: Option<Vec<usize>>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct InstanceFile {
    robots: Vec<Point>,
    targets: Vec<Point>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    demands: Option<Vec<usize>>,
}

impl Instance {
    /// An instance without demands (every target needs at least one robot).
    pub fn new(robots: Vec<Point>, targets: Vec<Point>) -> Result<Self> {
        if robots.is_empty() {
            return Err(AssignError::NoRobots);
        }
        if targets.is_empty() {
            return Err(AssignError::NoTargets);
        }
        check_points(Role::Robot, &robots)?;
        check_points(Role::Target, &targets)?;
        Ok(Instance {
            robots,
            targets,
            demands: None,
        })
    }

    /// The same instance with target demands: target j needs n_j ≥ 1 robots.
    pub fn with_demands(mut self, demands: Vec<usize>) -> Result<Self> {
        check_demands(&demands, &self.targets)?;
        self.demands = Some(demands);
        Ok(self)
    }

    /// The same instance without demands.
    pub fn without_demands(mut self) -> Self {
        self.demands = None;
        self
    }

    /// Robot start positions.
    pub fn robots(&self) -> &[Point] {
        &self.robots
    }

    /// Target positions.
    pub fn targets(&self) -> &[Point] {
        &self.targets
    }

    /// Number of robots K.
    pub fn num_robots(&self) -> usize {
        self.robots.len()
    }

    /// Number of targets M.
    pub fn num_targets(&self) -> usize {
        self.targets.len()
    }

    /// The demands, if any were given.
    pub fn demands(&self) -> Option<&[usize]> {
        self.demands.as_deref()
    }

    /// Demand of target `j`: n_j, or 1 without demands.
    pub fn demand(&self, j: usize) -> usize {
        self.demands.as_ref().map_or(1, |d| d[j])
    }

    /// Sum of the demands (M without demands), exact.
    pub fn total_demand(&self) -> u128 {
        match &self.demands {
            Some(d) => d.iter().map(|&n| n as u128).sum(),
            None => self.targets.len() as u128,
        }
    }

    /// Checks that every robot can take one target while every target j gets at least n_j
    /// robots: K ≥ M, and the demands add up to at most K.
    pub fn check_cover(&self) -> Result<()> {
        let k = self.robots.len();
        let m = self.targets.len();
        if k < m {
            return Err(AssignError::TooFewRobots {
                robots: k,
                targets: m,
            });
        }
        let total = self.total_demand();
        if total > k as u128 {
            return Err(AssignError::DemandsExceedRobots { total, robots: k });
        }
        Ok(())
    }

    /// Distance from robot `i` to target `j`.
    #[inline]
    pub fn distance(&self, i: usize, j: usize) -> f64 {
        self.robots[i].distance(self.targets[j])
    }

    /// The K × M robot-to-target distance matrix, row-major (row = robot).
    pub fn distance_matrix(&self) -> Vec<f64> {
        let mut d = Vec::with_capacity(self.robots.len() * self.targets.len());
        for r in &self.robots {
            d.extend(self.targets.iter().map(|t| r.distance(*t)));
        }
        d
    }

    /// Smallest distance between two distinct targets (`None` with fewer than two targets,
    /// 0 when two targets coincide).
    pub fn min_target_separation(&self) -> Option<f64> {
        let t = &self.targets;
        if t.len() < 2 {
            return None;
        }
        let mut best = f64::INFINITY;
        for a in 0..t.len() {
            for b in a + 1..t.len() {
                best = best.min(t[a].distance_squared(t[b]));
            }
        }
        Some(best.sqrt())
    }

    /// Bounding box of all robots and targets: (lower-left, upper-right).
    pub fn bounding_box(&self) -> (Point, Point) {
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in self.robots.iter().chain(&self.targets) {
            lo.x = lo.x.min(p.x);
            lo.y = lo.y.min(p.y);
            hi.x = hi.x.max(p.x);
            hi.y = hi.y.max(p.y);
        }
        (lo, hi)
    }

    /// Reads an instance from JSON (see the module documentation for the format).
    ///
    /// ```
    /// use somkit_assign::Instance;
    /// let inst = Instance::from_json(r#"{"robots": [[0, 0], [1, 1]], "targets": [[2, 2]], "demands": [2]}"#)?;
    /// assert_eq!(inst.demands(), Some(&[2][..]));
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn from_json(text: &str) -> Result<Self> {
        // A byte-order mark, as some editors write, is not part of the JSON.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let file: InstanceFile = serde_json::from_str(text).map_err(|e| AssignError::Parse {
            format: "JSON",
            line: e.line(),
            message: e.to_string(),
        })?;
        let inst = Instance::new(file.robots, file.targets)?;
        match file.demands {
            Some(d) => inst.with_demands(d),
            None => Ok(inst),
        }
    }

    /// Writes the instance as JSON (the format [`Instance::from_json`] reads).
    pub fn to_json(&self) -> String {
        let file = InstanceFile {
            robots: self.robots.clone(),
            targets: self.targets.clone(),
            demands: self.demands.clone(),
        };
        serde_json::to_string(&file).unwrap_or_default()
    }

    /// Reads an instance from CSV (see the module documentation for the format).
    ///
    /// ```
    /// use somkit_assign::Instance;
    /// let inst = Instance::from_csv("kind,x,y,demand\nrobot,0,0\nrobot,1,0\ntarget,0.5,1\n")?;
    /// assert_eq!(inst.num_robots(), 2);
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn from_csv(text: &str) -> Result<Self> {
        let mut robots = Vec::new();
        let mut targets = Vec::new();
        let mut demands: Vec<Option<usize>> = Vec::new();
        for (n, raw) in text.lines().enumerate() {
            let line = raw.trim();
            let lineno = n + 1;
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields[0].eq_ignore_ascii_case("kind") {
                continue;
            }
            let err = |message: String| AssignError::Parse {
                format: "CSV",
                line: lineno,
                message,
            };
            let is_robot = match fields[0].to_ascii_lowercase().as_str() {
                "robot" | "r" => true,
                "target" | "t" => false,
                other => {
                    return Err(err(format!(
                        "unknown kind {other:?}: expected \"robot\" or \"target\""
                    )))
                }
            };
            let max_fields = if is_robot { 3 } else { 4 };
            if fields.len() < 3 || fields.len() > max_fields {
                return Err(err(format!(
                    "expected {} fields, found {}",
                    if is_robot {
                        "3 (robot,x,y)"
                    } else {
                        "3 or 4 (target,x,y[,demand])"
                    },
                    fields.len()
                )));
            }
            let coord = |s: &str, name: &str| {
                s.parse::<f64>()
                    .map_err(|_| err(format!("{name} coordinate {s:?} is not a number")))
            };
            let p = Point::new(coord(fields[1], "x")?, coord(fields[2], "y")?);
            if is_robot {
                robots.push(p);
            } else {
                targets.push(p);
                let d =
                    match fields.get(3) {
                        Some(s) if !s.is_empty() => Some(s.parse::<usize>().map_err(|_| {
                            err(format!("demand {s:?} is not a non-negative integer"))
                        })?),
                        _ => None,
                    };
                demands.push(d);
            }
        }
        let inst = Instance::new(robots, targets)?;
        let given = demands.iter().filter(|d| d.is_some()).count();
        if given == 0 {
            Ok(inst)
        } else if given == demands.len() {
            inst.with_demands(demands.into_iter().flatten().collect())
        } else {
            Err(AssignError::Parse {
                format: "CSV",
                line: 0,
                message: format!(
                    "{given} of {} targets have a demand: give one for every target or none",
                    demands.len()
                ),
            })
        }
    }

    /// Writes the instance as CSV (the format [`Instance::from_csv`] reads).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("kind,x,y,demand\n");
        for p in &self.robots {
            s.push_str(&format!("robot,{},{}\n", p.x, p.y));
        }
        for (j, p) in self.targets.iter().enumerate() {
            match &self.demands {
                Some(d) => s.push_str(&format!("target,{},{},{}\n", p.x, p.y, d[j])),
                None => s.push_str(&format!("target,{},{}\n", p.x, p.y)),
            }
        }
        s
    }
}

/// Refuses demands that are not one per target, or that hold a zero.
pub(crate) fn check_demands(demands: &[usize], targets: &[Point]) -> Result<()> {
    if demands.len() != targets.len() {
        return Err(AssignError::DemandCountMismatch {
            demands: demands.len(),
            targets: targets.len(),
        });
    }
    if let Some(target) = demands.iter().position(|&n| n == 0) {
        return Err(AssignError::ZeroDemand { target });
    }
    Ok(())
}

//! Seeded random heterogeneous instances.
//!
//! Three unitary abilities (speed, manipulation, sensing), each robot's levels uniform in
//! [0, 1]; a robot's top speed is 0.5 + its speed level. Robots, tasks and headings are
//! uniform in the square [0, side]² and in (−π, π]; task values uniform in
//! [5, 15]. Every task has a hidden robot (a seeded permutation; task j gets the
//! (j mod K)-th) whose levels it is built under: each ability of each stage is needed
//! with probability `need_probability` (at least one per stage) at the hidden robot's
//! level times a factor uniform in [0.5, 1]. So every task has a qualified robot under
//! every [`super::Qualification`], and with M ≤ K the hidden robots fill every role with
//! qualified robots.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::{AssignError, Result};
use crate::point::Point;

use super::ability::{AbilitySet, RoleInstance, RoleRobot, RoleTask};

/// A seeded generator of K robots and M tasks with heterogeneous abilities.
///
/// ```
/// use somkit_assign::roles::generate::RoleGenerator;
/// let g = RoleGenerator::new(5, 10);
/// let a = g.generate(3)?;
/// assert_eq!(a, g.generate(3)?);
/// assert_eq!((a.num_robots(), a.num_tasks()), (5, 10));
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RoleGenerator {
    robots: usize,
    tasks: usize,
    stages: usize,
    side: f64,
    need_probability: f64,
}

impl RoleGenerator {
    /// K robots and M one-stage tasks in the unit square, each ability needed with
    /// probability 0.6.
    pub fn new(robots: usize, tasks: usize) -> Self {
        RoleGenerator {
            robots,
            tasks,
            stages: 1,
            side: 1.0,
            need_probability: 0.6,
        }
    }

    /// Stages per task (default 1).
    pub fn stages(mut self, stages: usize) -> Self {
        self.stages = stages;
        self
    }

    /// Side of the square (default 1).
    pub fn side(mut self, side: f64) -> Self {
        self.side = side;
        self
    }

    /// Probability that a stage needs a given ability (default 0.6).
    pub fn need_probability(mut self, p: f64) -> Self {
        self.need_probability = p;
        self
    }

    /// Checks the parameters.
    pub fn check(&self) -> Result<()> {
        let bad = |name, value: String, reason| {
            Err(AssignError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if self.robots == 0 {
            return Err(AssignError::NoRobots);
        }
        if self.tasks == 0 {
            return Err(AssignError::NoTargets);
        }
        if self.stages == 0 {
            return bad("stages", "0".into(), "every task needs at least one stage");
        }
        if !(self.side.is_finite() && self.side > 0.0) {
            return bad("side", self.side.to_string(), "must be finite and positive");
        }
        if !(0.0..=1.0).contains(&self.need_probability) {
            return bad(
                "need_probability",
                self.need_probability.to_string(),
                "must lie in [0, 1]",
            );
        }
        Ok(())
    }

    /// The instance of a seed.
    pub fn generate(&self, seed: u64) -> Result<RoleInstance> {
        self.check()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let abilities = AbilitySet::new(["speed", "manipulation", "sensing"])?;
        let n = abilities.len();
        let robots: Vec<RoleRobot> = (0..self.robots)
            .map(|_| {
                let levels: Vec<f64> = (0..n).map(|_| rng.random::<f64>()).collect();
                RoleRobot {
                    position: self.point(&mut rng),
                    heading: heading(&mut rng),
                    speed: 0.5 + levels[0],
                    abilities: levels,
                }
            })
            .collect();
        let mut hidden: Vec<usize> = (0..self.robots).collect();
        hidden.shuffle(&mut rng);
        let tasks = (0..self.tasks)
            .map(|j| {
                let under = &robots[hidden[j % self.robots]].abilities;
                let stages = (0..self.stages)
                    .map(|_| self.stage(&mut rng, under))
                    .collect();
                RoleTask {
                    name: format!("task {j}"),
                    position: self.point(&mut rng),
                    value: rng.random_range(5.0..=15.0),
                    stages,
                }
            })
            .collect();
        RoleInstance::new(abilities, robots, tasks)
    }

    fn point(&self, rng: &mut ChaCha8Rng) -> Point {
        Point::new(
            rng.random::<f64>() * self.side,
            rng.random::<f64>() * self.side,
        )
    }

    fn stage(&self, rng: &mut ChaCha8Rng, under: &[f64]) -> Vec<f64> {
        let n = under.len();
        let mut needed: Vec<bool> = (0..n)
            .map(|_| rng.random::<f64>() < self.need_probability)
            .collect();
        if !needed.iter().any(|&x| x) {
            needed[rng.random_range(0..n)] = true;
        }
        (0..n)
            .map(|i| {
                let factor = rng.random_range(0.5..=1.0);
                if needed[i] {
                    under[i] * factor
                } else {
                    0.0
                }
            })
            .collect()
    }
}

fn heading(rng: &mut ChaCha8Rng) -> f64 {
    (rng.random::<f64>() * 2.0 - 1.0) * std::f64::consts::PI
}

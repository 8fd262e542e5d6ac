//! Heterogeneous robots and roles: ability vectors, qualification, benefit and role
//! assignment (Yang, Ma, Hou, Peng & Tan, "A multi-agent architecture based cooperation and
//! intelligent decision making method for multirobot systems", ICONIP 2007, LNCS 4985).
//!
//! - [`ability`]: the ability set C, robots with ability levels, tasks with one requirement
//!   row per stage, and the qualification test of eqs. 1–4 with each reconstructed choice
//!   ([`Compare`], [`RobotRows`], [`StageScope`]) as an option.
//! - [`benefit`]: eq. 5, b = f(rewd) − f(cost) where qualified and worth it, 0 otherwise,
//!   with pluggable [`Reward`] and [`Cost`].
//! - [`solve`]: maximum total benefit (exact, by the linear assignment solver) and greedy
//!   largest-benefit-first; unqualified pairs at zero benefit or forbidden ([`Unqualified`]).
//! - [`som`]: the K-neuron SOM with qualification masks.
//! - [`generate`], [`soccer`]: seeded random heterogeneous instances and a robot-soccer
//!   scenario (attacker, supporter, defender, goalkeeper; attack and defence phases).
//! - [`compare`]: the methods on the same instances, with re-assignment after breakdowns.
//! - [`planner`]: re-assignment in the simulator when robots break down or tasks change
//!   stage.
//!
//! ```
//! use somkit_assign::roles::{generate::RoleGenerator, solve, Benefit, Unqualified};
//! let inst = RoleGenerator::new(5, 5).generate(1)?;
//! let b = Benefit::default().matrix(&inst)?;
//! let best = solve::exact(&b, Unqualified::Forbidden);
//! let quick = solve::greedy(&b, Unqualified::Forbidden);
//! assert!(best.total_benefit(&b) + 1e-9 >= quick.total_benefit(&b));
//! assert_eq!(best.unqualified(&b), 0);
//! # Ok::<(), somkit_assign::AssignError>(())
//! ```

pub mod ability;
pub mod benefit;
pub mod compare;
pub mod generate;
pub mod planner;
pub mod soccer;
pub mod solve;
pub mod som;

pub use ability::{
    AbilitySet, Compare, Qualification, RobotRows, RoleInstance, RoleRobot, RoleTask, StageScope,
};
pub use benefit::{Benefit, BenefitMatrix, Cost, CostFn, Reward, TaskValue, TravelCost};
pub use compare::{compare, CompareSettings, MethodRow, RoleComparison, RoleMethod};
pub use planner::{RolePlan, RolePlanner};
pub use solve::{RoleAssignment, Unqualified};
pub use som::{RoleSom, RoleSomOutcome, SomMask};

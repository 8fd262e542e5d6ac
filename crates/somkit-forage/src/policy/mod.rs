//! The planners that steer the team.
//!
//! - [`Genetic`]: FCGA (the paper's method) and PCGA (its pure chaos GA baseline).
//! - [`RandomSearch`]: the random-search baseline, as reconstructed (R13).
//! - [`Sweep`]: the lawn-mower sweep, the exhaustive reference.
//! - [`Oracle`] and [`Sensed`]: the toolkit's assignment solvers (the SOM, or the exact
//!   optimum as a reference) given the true targets, or the targets sensed so far.

mod assign;
mod genetic;
mod random;
mod sweep;

pub use assign::{Assigner, AssignerKind, AssignerParams, Explorer, Oracle, Sensed, SomModel};
pub use genetic::{reference_fitness, Genetic, GeneticParams};
pub use random::{RandomParams, RandomRule, RandomSearch};
pub use sweep::Sweep;

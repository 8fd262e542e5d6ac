//! # somkit-forage — cooperative foraging in unknown grid worlds
//!
//! n robots search a W × H grid with obstacles for m targets, knowing only m. Each target
//! emits a field the robots sense at their neighbour cells; a target reached is removed.
//! This crate implements Ni & Yang's fuzzy-logic chaos GA (FCGA, IJRA 27(1), 2012), its
//! baselines, and the toolkit's SOM planners on the same worlds.
//!
//! - [`grid`]: cells, the eight moves with the paper's 3-bit codes, districts.
//! - [`field`]: the targets' field (eqs. 1–2) and its superposition.
//! - [`scenario`]: JSON scenarios, checked before any step.
//! - [`world`]: one run: sense, decide, move, find, break down; the step cap.
//! - [`ga`]: the chaos GA (eqs. 7–9); [`fuzzy`]: u1–u4 (eqs. 10–18).
//! - [`policy`]: FCGA, PCGA, random search, the sweep, the SOM oracle and
//!   explore-then-assign.
//! - [`path`]: A* around known obstacles.
//! - [`layout`]: seeded random scenarios; [`experiment`]: the paper's experiments and a
//!   parallel, deterministic runner; [`stats`]: the paper's statistics and censored ones;
//!   [`paper`]: the published numbers.
//!
//! ```
//! use somkit_forage::{run, RunOptions, Scenario, policy::{Genetic, GeneticParams}};
//! let s = Scenario::from_json(r#"{
//!     "robots": [[8, 26], [14, 25], [8, 11]],
//!     "targets": [[0, 23], [11, 21], [15, 19], [18, 28], [11, 3], [17, 6]],
//!     "obstacles": [[3, 17], [15, 15], [19, 13], [2, 10], [3, 9], [18, 3]]
//! }"#)?;
//! let r = run(&s, &mut Genetic::new(GeneticParams::fcga(), 1)?, &RunOptions::default())?;
//! assert_eq!(r.found_at.len(), 6);
//! # Ok::<(), somkit_forage::ForageError>(())
//! ```
#![deny(missing_docs)]

pub mod batch;
pub mod error;
pub mod experiment;
pub mod field;
pub mod fuzzy;
pub mod ga;
pub mod grid;
pub mod layout;
pub mod method;
pub mod paper;
pub mod path;
pub mod policy;
pub mod scenario;
pub mod stats;
pub mod world;

pub use error::{ForageError, Item, Result};
pub use field::{FieldEdge, FieldMap, FieldParams};
pub use grid::{Cell, Dir8, Districts, Workspace};
pub use method::{Method, MethodConfig};
pub use scenario::{Breakdown, Scenario, ScenarioSpec};
pub use world::{
    run, Diagnostics, FailReason, Observation, Outcome, Policy, RunOptions, RunResult,
};

//! # somkit-assign — multi-robot task assignment
//!
//! K robots and M targets in the plane; each robot takes one target and every target needs
//! at least one robot (or n_j robots with demands). The cost is the total distance.
//!
//! - [`Instance`]: robots, targets, demands, JSON and CSV formats; [`generate`] makes
//!   seeded random instances (uniform or clustered).
//! - [`exact`]: the optimum by reduction to a linear assignment problem, solved with a
//!   Jonker–Volgenant shortest-augmenting-path method in O(K³).
//! - [`som`]: the K-neuron SOM of Zhu & Yang (2006) with recorded trajectories; every
//!   outcome is feasible, and it says when a deterministic completion was needed.
//! - [`random`]: a uniformly random arrangement and its expected cost.
//! - [`enumerate`]: every arrangement, streamed in parallel with O(1) cost updates: exact
//!   count M!·S(K, M), min, max, mean, standard deviation, histogram, ranks.
//! - [`stats`]: Hoeffding's closed forms, z-scores, Anderson–Darling, QQ data.
//! - [`compare`]: SOM against optimum and random over seeded instances.
//! - [`plan`]: planning problems (robots, open targets, what each still needs) and plans
//!   (one ordered route per robot); the assignment and routing regimes.
//! - [`routing`]: when a robot serves several targets (K < M): cheapest insertion, then
//!   2-opt and relocate moves, for total length or min-max; the exact optimum of tiny
//!   problems by enumeration.
//! - [`routing::mtsp`]: the depot mTSP of the public benchmarks (min-max and min-sum, route
//!   sizes), their file formats and a checker, a strong baseline, and the SOMs on it.
//! - [`som::kmneuron`]: the K·M-neuron SOM with workload balance, demands, and a network
//!   kept warm between plans.
//! - [`roles`]: heterogeneous robots and roles (Yang et al., 2007): ability vectors,
//!   qualification, the benefit of a robot in a role, role assignment by maximum benefit
//!   (exact), greedy and the K-neuron SOM with qualification masks, a robot-soccer scenario.
//! - [`simulate`]: time-stepped runs of a JSON [`simulate::Scenario`] (moving targets,
//!   robots breaking down, targets appearing) under a planner; the SOM against the
//!   receding-horizon exact re-solve and the routing heuristic.
//!
//! ```
//! use somkit_assign::{exact, generate::Generator, som::{KNeuronParams, KNeuronSom}};
//! let inst = Generator::new(7, 7).generate(11)?;
//! let opt = exact::solve(&inst)?;
//! let som = KNeuronSom::new(KNeuronParams::default())?.solve(&inst)?;
//! assert!(som.assignment.is_feasible(&inst));
//! assert!(som.cost >= opt.cost - 1e-12);
//! # Ok::<(), somkit_assign::AssignError>(())
//! ```
#![deny(missing_docs)]

pub mod assignment;
pub mod compare;
pub mod enumerate;
pub mod error;
pub mod exact;
pub mod generate;
pub mod instance;
pub mod plan;
pub mod point;
pub mod random;
pub mod roles;
pub mod routing;
pub mod simulate;
pub mod som;
pub mod stats;

pub use assignment::Assignment;
pub use error::{AssignError, Result, Role};
pub use instance::Instance;
pub use point::Point;

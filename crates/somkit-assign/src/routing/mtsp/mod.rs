//! The multiple travelling salesmen problem with one depot, on the field's public
//! benchmarks.
//!
//! m salesmen (robots) start at the depot (node 0), each visits at least one city (or
//! between a minimum and a maximum number, Necula's variant) and returns; every city is
//! visited exactly once. Two objectives ([`Objective`]): **min-max**, the longest route
//! (the makespan: the robots work in parallel), and **min-sum**, the total length.
//! Distances are computed from the coordinates exactly as the benchmark files define them
//! ([`Metric`]): real-valued Euclidean for `EUC_2D`, TSPLIB's integer `ATT`.
//!
//! - [`MtspInstance`]: the instance and its [checker](MtspInstance::check), which
//!   recomputes a solution's objectives and names what is wrong with an invalid one;
//!   [`mils`] and [`tsplib`] read the two benchmark formats (instances, certificates and
//!   tours), with errors that name the line.
//! - [`search`]: the baseline — route-first-cluster-second construction, a local search
//!   over 2-opt, Or-opt, relocate, swap, cross-exchange and 2-opt* moves, then an iterated
//!   ruin-and-recreate search with late acceptance, within an iteration or time budget,
//!   deterministic for a seed.
//! - [`som`]: the K·M-neuron SOM in its routing regime and the elastic-ring SOM of
//!   Somhom et al. (1999), each optionally followed by the same local search.
//! - [`methods`]: every method by name, run the same way.
//! - [`exact`]: the optimum of tiny instances by enumeration.
//!
//! ```
//! use somkit_assign::routing::mtsp::{exact, search, Metric, MtspInstance};
//! use somkit_assign::{routing::Objective, Point};
//! let pts: Vec<Point> = (0..9).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
//! let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 3)?;
//! let params = search::SearchParams::new(Objective::MinMax, search::Budget::iterations(300));
//! let heuristic = search::solve(&inst, &params)?;
//! let (_, optimum) = exact::solve(&inst, Objective::MinMax)?;
//! assert!((heuristic.evaluation.max - optimum.max).abs() < 1e-9);
//! # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
//! ```

mod construct;
pub mod error;
pub mod exact;
mod instance;
mod local_search;
pub mod methods;
pub mod mils;
mod neighbours;
pub mod search;
pub mod som;
mod split;
mod tours;
pub mod tsplib;

pub use error::{Defect, MtspError, Result};
pub use instance::{Evaluation, Metric, MtspInstance};
pub use methods::Method;

pub use crate::routing::Objective;

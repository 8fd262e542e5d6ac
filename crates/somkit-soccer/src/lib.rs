//! # somkit-soccer — the shooting experiment of Yang et al. (2007)
//!
//! One attacker shoots at the goal past two defenders (T. Yang, J. Ma, Z.-G. Hou, G. Peng,
//! M. Tan, ICONIP 2007, LNCS 4985, §4). The paper collects 1,000 shots at random angles,
//! keeps the 597 goals (59.7 %) as the training set of an RBF network from the defenders'
//! distances and angles to the shot angle, and scores 224 goals in 300 trials (74.7 %) with
//! it. It gives no field, robot, ball or network parameters; every one of them is a named
//! parameter here with the proposed value ([`SimParams`], [`Encoding`], [`RbfSettings`]).
//!
//! - [`sim`]: the trial layout, the ball, and defenders that face the ball, turn by a
//!   random angle at the trigger, and intercept as differential-drive robots.
//! - [`decision`]: the network's inputs and the shooters: random within the posts, the goal
//!   centre, the widest gap.
//! - [`learn`]: data collection and the learned shooters, an RBF network and a supervised
//!   SOM.
//! - [`paper`]: the paper's published counts.
//! - [`evaluate`](mod@evaluate): success rates with Wilson intervals on seeded trials, the
//!   same trials for every shooter, and the calibration of the defenders' speed to the
//!   paper's 59.7 %.
//!
//! ```
//! use somkit_soccer::{collect, evaluate, Encoding, RbfSettings, RbfShooter, SimParams};
//! let p = SimParams::default();
//! let data = collect(&p, &Encoding::default(), 1000, 1)?;
//! let rbf = RbfShooter::train(&data, &RbfSettings::default())?;
//! let rate = evaluate(&rbf, &p, 300, 2)?;
//! assert!(rate.low <= rate.rate && rate.rate <= rate.high);
//! # Ok::<(), somkit_soccer::SoccerError>(())
//! ```
//!
//! Trials are independent and seeded by (seed, index), so every result is the same for a
//! seed whatever the number of threads.
#![deny(missing_docs)]

pub mod decision;
mod error;
pub mod evaluate;
pub mod learn;
pub mod paper;
pub mod params;
pub mod sim;

pub use decision::{
    DefenderOrder, Encoding, GoalCentre, RandomShot, Shooter, ShotFrame, WidestGap,
};
pub use error::{Result, SoccerError};
pub use evaluate::{calibrate, evaluate, wilson, Rate};
pub use learn::{
    collect, collect_goals, Collection, Goal, RbfSettings, RbfShooter, SomSettings, SomShooter,
};
pub use params::{RecordAt, RotationDraw, SimParams, CALIBRATED_DEFENDER_SPEED};
pub use sim::{shoot, Outcome, Shot, Situation, Trial, P2};

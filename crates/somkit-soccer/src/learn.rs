//! Data collection (the paper's steps 1–5) and the learned shooters.
//!
//! Collection plays `trials` random trials, each with a uniformly random heading within the
//! posts, and keeps the successful ones: the inputs (recorded before the kick, or at the
//! trigger, see [`crate::RecordAt`]) and the shot angle θs/π. The paper kept 597 of 1,000.
//!
//! - [`RbfShooter`]: an RBF network from the inputs to θs (R-B4: k-means centres, N = 30,
//!   common width d_max/√(2N), λ = 1e-6).
//! - [`SomShooter`]: a supervised SOM (X = inputs, Y = θs) predicting θs from the best-
//!   matching unit of the inputs.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use somkit::supervised::{SupervisedSom, XyfConfig};
use somkit::{Grid, Init, Samples, Schedule, TrainConfig};
use somkit_rbf::{Centres, KMeans, RbfNetwork, RbfParams, Rows, Width};

use crate::decision::{Encoding, RandomShot, Shooter};
use crate::error::{Result, SoccerError};
use crate::params::{RecordAt, SimParams};
use crate::sim::{shoot, trial_rng, Situation, Trial, P2};

/// The successful shots of a collection run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Collection {
    /// Trials played.
    pub trials: usize,
    /// Inputs of the goals, 4 per row (see [`Encoding::inputs`]).
    pub inputs: Vec<f64>,
    /// θs/π of the goals.
    pub angles: Vec<f64>,
    /// The encoding used.
    pub encoding: Encoding,
}

impl Collection {
    /// Number of goals (training samples).
    pub fn goals(&self) -> usize {
        self.angles.len()
    }

    /// Goals per trial.
    pub fn rate(&self) -> f64 {
        self.goals() as f64 / self.trials.max(1) as f64
    }
}

/// A goal of a collection run, before it is encoded: what [`Collection::from_goals`] needs
/// for any [`Encoding`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goal {
    /// The trial.
    pub trial: Trial,
    /// The random heading that scored, rad.
    pub heading: f64,
    /// The defenders' positions when the ball reached the trigger distance.
    pub defenders_at_trigger: [P2; 2],
}

/// Plays `trials` random shots (trial i from [`Trial::nth`] with `seed`) and keeps the
/// goals.
///
/// ```
/// use somkit_soccer::{collect, Encoding, SimParams};
/// let c = collect(&SimParams::default(), &Encoding::default(), 200, 1)?;
/// assert_eq!(c.trials, 200);
/// assert_eq!(c.inputs.len(), 4 * c.goals());
/// # Ok::<(), somkit_soccer::SoccerError>(())
/// ```
pub fn collect(p: &SimParams, encoding: &Encoding, trials: usize, seed: u64) -> Result<Collection> {
    let goals = collect_goals(p, trials, seed)?;
    Ok(Collection::from_goals(p, &goals, trials, encoding))
}

/// The goals of [`collect`]'s random shots, in trial order, before encoding: runs that
/// learn in different frames from the same shots play them once.
pub fn collect_goals(p: &SimParams, trials: usize, seed: u64) -> Result<Vec<Goal>> {
    p.check()?;
    let goals: Vec<Option<Goal>> = (0..trials as u64)
        .into_par_iter()
        .map(|i| {
            let trial = Trial::nth(p, seed, i);
            let heading = RandomShot.aim(p, &trial.situation, &mut trial_rng(seed, i, 1));
            let shot = shoot(p, &trial, heading, 0);
            shot.outcome.is_goal().then_some(Goal {
                trial,
                heading,
                defenders_at_trigger: shot.defenders_at_trigger,
            })
        })
        .collect();
    Ok(goals.into_iter().flatten().collect())
}

impl Collection {
    /// The training set of `goals`, collected in `trials` random shots, in `encoding`.
    pub fn from_goals(p: &SimParams, goals: &[Goal], trials: usize, encoding: &Encoding) -> Self {
        let mut inputs = Vec::with_capacity(4 * goals.len());
        let mut angles = Vec::with_capacity(goals.len());
        for g in goals {
            let s = &g.trial.situation;
            let defenders = match p.record_at {
                RecordAt::Decision => s.defenders,
                RecordAt::Trigger => g.defenders_at_trigger,
            };
            inputs.extend(encoding.inputs(p, s.ball, defenders));
            angles.push(encoding.frame.angle(s, g.heading) / std::f64::consts::PI);
        }
        Collection {
            trials,
            inputs,
            angles,
            encoding: *encoding,
        }
    }
}

fn non_empty(c: &Collection) -> Result<()> {
    if c.goals() == 0 {
        return Err(SoccerError::EmptyTrainingSet { trials: c.trials });
    }
    Ok(())
}

/// Settings of the RBF decision (R-B4).
#[derive(Debug, Clone, PartialEq)]
pub struct RbfSettings {
    /// Gaussian units N (default 30).
    pub units: usize,
    /// Widths (default common).
    pub width: Width,
    /// Ridge λ (default 1e-6).
    pub lambda: f64,
    /// A bias unit (default no).
    pub bias: bool,
    /// Seed of k-means (default 0).
    pub seed: u64,
    /// Use every training sample as a centre (exact interpolation) instead of k-means.
    pub all_samples: bool,
}

impl Default for RbfSettings {
    fn default() -> Self {
        RbfSettings {
            units: 30,
            width: Width::Common,
            lambda: 1e-6,
            bias: false,
            seed: 0,
            all_samples: false,
        }
    }
}

/// Shoots where an RBF network trained on the collection says.
#[derive(Debug, Clone, PartialEq)]
pub struct RbfShooter {
    network: RbfNetwork,
    encoding: Encoding,
}

impl RbfShooter {
    /// Trains on the collected goals.
    pub fn train(c: &Collection, settings: &RbfSettings) -> Result<Self> {
        non_empty(c)?;
        let centres = if settings.all_samples {
            Centres::Samples
        } else {
            Centres::KMeans(KMeans::new(settings.units).seed(settings.seed))
        };
        let network = RbfParams::new(centres)
            .width(settings.width)
            .lambda(settings.lambda)
            .bias(settings.bias)
            .fit(
                &Rows::new(&c.inputs, 4, "input")?,
                &Rows::new(&c.angles, 1, "target")?,
            )?;
        Ok(RbfShooter {
            network,
            encoding: c.encoding,
        })
    }

    /// The network.
    pub fn network(&self) -> &RbfNetwork {
        &self.network
    }
}

impl Shooter for RbfShooter {
    fn name(&self) -> String {
        format!("RBF network ({} units)", self.network.units())
    }

    fn aim(&self, p: &SimParams, s: &Situation, _: &mut rand_chacha::ChaCha8Rng) -> f64 {
        let x = self.encoding.inputs(p, s.ball, s.defenders);
        let y = self
            .network
            .predict(&Rows::new(&x, 4, "input").expect("inputs are finite"))
            .expect("the input has the network's dimension");
        self.encoding.frame.heading(s, y[0] * std::f64::consts::PI)
    }
}

/// Settings of the supervised-SOM decision.
#[derive(Debug, Clone, PartialEq)]
pub struct SomSettings {
    /// Grid rows (default 6).
    pub rows: usize,
    /// Grid columns (default 6).
    pub cols: usize,
    /// Batch epochs (default 30).
    pub epochs: usize,
    /// Weight of the input layer (default 0.5).
    pub x_weight: f64,
    /// Seed (default 0).
    pub seed: u64,
}

impl Default for SomSettings {
    fn default() -> Self {
        SomSettings {
            rows: 6,
            cols: 6,
            epochs: 30,
            x_weight: 0.5,
            seed: 0,
        }
    }
}

/// Shoots at θs of the supervised SOM's best-matching unit.
#[derive(Debug, Clone)]
pub struct SomShooter {
    map: SupervisedSom,
    encoding: Encoding,
}

impl SomShooter {
    /// Trains on the collected goals.
    pub fn train(c: &Collection, settings: &SomSettings) -> Result<Self> {
        non_empty(c)?;
        let x: Vec<f32> = c.inputs.iter().map(|&v| v as f32).collect();
        let y: Vec<f32> = c.angles.iter().map(|&v| v as f32).collect();
        let grid = Grid::rectangular(settings.rows, settings.cols)?;
        let radius = (settings.rows.max(settings.cols) as f64 / 2.0).max(1.0);
        let trainer = TrainConfig::batch(settings.epochs)
            .radius(Schedule::linear(radius, 0.5))
            .seed(settings.seed)
            .check(&grid)?;
        let config = XyfConfig {
            x_weight: settings.x_weight,
            ..XyfConfig::default()
        };
        let map = SupervisedSom::train(
            grid,
            &Samples::new(&x, 4)?,
            &Samples::new(&y, 1)?,
            &Init::Pca,
            &trainer,
            &config,
            settings.seed,
        )?;
        Ok(SomShooter {
            map,
            encoding: c.encoding,
        })
    }

    /// The map.
    pub fn map(&self) -> &SupervisedSom {
        &self.map
    }
}

impl Shooter for SomShooter {
    fn name(&self) -> String {
        let g = self.map.joint().grid();
        format!("supervised SOM ({} x {})", g.rows(), g.cols())
    }

    fn aim(&self, p: &SimParams, s: &Situation, _: &mut rand_chacha::ChaCha8Rng) -> f64 {
        let x = self
            .encoding
            .inputs(p, s.ball, s.defenders)
            .map(|v| v as f32);
        let y = self
            .map
            .predict(&Samples::new(&x, 4).expect("inputs are finite"))
            .expect("the input has the map's dimension");
        self.encoding
            .frame
            .heading(s, f64::from(y[0]) * std::f64::consts::PI)
    }
}

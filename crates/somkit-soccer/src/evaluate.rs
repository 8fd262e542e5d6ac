//! Success rates with confidence intervals, and the calibration of the defenders' speed.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::decision::{RandomShot, Shooter};
use crate::error::{Result, SoccerError};
use crate::params::SimParams;
use crate::sim::{shoot, trial_rng, Trial};

/// Goals out of trials, with the Wilson score interval at 95 %.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rate {
    /// Who shot.
    pub shooter: String,
    /// Goals.
    pub goals: usize,
    /// Trials.
    pub trials: usize,
    /// Goals / trials.
    pub rate: f64,
    /// Lower end of the 95 % interval.
    pub low: f64,
    /// Upper end of the 95 % interval.
    pub high: f64,
}

impl Rate {
    /// The rate of `goals` in `trials` with its Wilson interval.
    ///
    /// ```
    /// let r = somkit_soccer::Rate::new("x", 224, 300);
    /// assert!((r.rate - 0.7467).abs() < 1e-4);
    /// assert!(r.low < 0.70 && r.high > 0.79);
    /// ```
    pub fn new(shooter: &str, goals: usize, trials: usize) -> Self {
        let (low, high) = wilson(goals, trials);
        Rate {
            shooter: shooter.into(),
            goals,
            trials,
            rate: goals as f64 / trials.max(1) as f64,
            low,
            high,
        }
    }
}

/// The Wilson score interval for a binomial proportion at 95 %.
pub fn wilson(goals: usize, trials: usize) -> (f64, f64) {
    if trials == 0 {
        return (0.0, 1.0);
    }
    let z = 1.959_963_984_540_054_f64;
    let n = trials as f64;
    let p = goals as f64 / n;
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Plays trials `0..trials` of `seed` with the shooter; the same seed gives every shooter
/// the same trials (the shooter's own randomness comes from a separate stream).
///
/// ```
/// use somkit_soccer::{evaluate, GoalCentre, SimParams};
/// let r = evaluate(&GoalCentre, &SimParams::default(), 100, 7)?;
/// assert_eq!(r.trials, 100);
/// assert_eq!(r, evaluate(&GoalCentre, &SimParams::default(), 100, 7)?);
/// # Ok::<(), somkit_soccer::SoccerError>(())
/// ```
pub fn evaluate(shooter: &dyn Shooter, p: &SimParams, trials: usize, seed: u64) -> Result<Rate> {
    p.check()?;
    let goals = (0..trials as u64)
        .into_par_iter()
        .filter(|&i| {
            let trial = Trial::nth(p, seed, i);
            let heading = shooter.aim(p, &trial.situation, &mut trial_rng(seed, i, 1));
            shoot(p, &trial, heading, 0).outcome.is_goal()
        })
        .count();
    Ok(Rate::new(&shooter.name(), goals, trials))
}

/// The defenders' speed in `[low, high]` m/s at which random shots score `target`, by
/// bisection (the rate falls as the defenders get faster) on `trials` trials of `seed`.
pub fn calibrate(
    p: &SimParams,
    target: f64,
    (low, high): (f64, f64),
    trials: usize,
    seed: u64,
) -> Result<f64> {
    let rate = |v: f64| -> Result<f64> {
        let q = SimParams {
            defender_speed: v,
            ..p.clone()
        };
        Ok(evaluate(&RandomShot, &q, trials, seed)?.rate)
    };
    let (rate_low, rate_high) = (rate(low)?, rate(high)?);
    if !(rate_low >= target && target >= rate_high) {
        return Err(SoccerError::CalibrationOutOfRange {
            low,
            high,
            target,
            rate_low,
            rate_high,
        });
    }
    let (mut a, mut b) = (low, high);
    for _ in 0..14 {
        let mid = (a + b) / 2.0;
        if rate(mid)? >= target {
            a = mid;
        } else {
            b = mid;
        }
    }
    Ok((a + b) / 2.0)
}

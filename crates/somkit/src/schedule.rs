//! Schedules for the learning rate α(t) and the neighbourhood radius σ(t).
//!
//! Time runs from 0 to `total` (exclusive), counted in iterations (sample presentations)
//! or epochs, as the training configuration says.
//!
//! ```
//! use somkit::Schedule;
//! // A learning rate falling linearly to zero: 0.3 · (1 − t/T).
//! let lr = Schedule::linear(0.3, 0.0);
//! assert_eq!(lr.value(0, 100), 0.3);
//! assert!((lr.value(50, 100) - 0.15).abs() < 1e-12);
//! // MiniSom's default "asymptotic decay": a / (1 + t / (T/2)).
//! let asym = Schedule::inverse(0.5, 50.0);
//! assert!((asym.value(50, 100) - 0.25).abs() < 1e-12);
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{Result, SomError};

/// A value that changes with training time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Schedule {
    /// The same value throughout.
    Constant(f64),
    /// From `start` at t = 0 linearly towards `end` at t = T.
    Linear {
        /// Value at t = 0.
        start: f64,
        /// Value approached at t = T.
        end: f64,
    },
    /// start · exp(−t/τ).
    Exponential {
        /// Value at t = 0.
        start: f64,
        /// Time constant τ (in the schedule's time unit).
        tau: f64,
    },
    /// start / (1 + t/τ), MiniSom's "asymptotic decay" with τ = T/2.
    Inverse {
        /// Value at t = 0.
        start: f64,
        /// Time constant τ (in the schedule's time unit).
        tau: f64,
    },
}

impl Schedule {
    /// A constant value.
    pub fn constant(value: f64) -> Self {
        Schedule::Constant(value)
    }

    /// Linear from `start` to `end`.
    pub fn linear(start: f64, end: f64) -> Self {
        Schedule::Linear { start, end }
    }

    /// Exponential decay start · exp(−t/τ).
    pub fn exponential(start: f64, tau: f64) -> Self {
        Schedule::Exponential { start, tau }
    }

    /// Inverse decay start / (1 + t/τ).
    pub fn inverse(start: f64, tau: f64) -> Self {
        Schedule::Inverse { start, tau }
    }

    /// The value at the start of training.
    pub fn start(&self) -> f64 {
        match *self {
            Schedule::Constant(v) => v,
            Schedule::Linear { start, .. }
            | Schedule::Exponential { start, .. }
            | Schedule::Inverse { start, .. } => start,
        }
    }

    /// The value at time `t` of `total`.
    pub fn value(&self, t: usize, total: usize) -> f64 {
        let t = t as f64;
        match *self {
            Schedule::Constant(v) => v,
            Schedule::Linear { start, end } => {
                let frac = if total == 0 { 0.0 } else { t / total as f64 };
                start + (end - start) * frac
            }
            Schedule::Exponential { start, tau } => start * (-t / tau).exp(),
            Schedule::Inverse { start, tau } => start / (1.0 + t / tau),
        }
    }

    /// Checks that every value over `[0, total)` is finite and positive.
    pub(crate) fn check(&self, name: &'static str) -> Result<()> {
        let finite_pos = |v: f64| v.is_finite() && v > 0.0;
        let ok = match *self {
            Schedule::Constant(v) => finite_pos(v),
            Schedule::Linear { start, end } => finite_pos(start) && end.is_finite() && end >= 0.0,
            Schedule::Exponential { start, tau } | Schedule::Inverse { start, tau } => {
                finite_pos(start) && finite_pos(tau)
            }
        };
        if ok {
            Ok(())
        } else {
            Err(SomError::param(
                name,
                self,
                "start values and time constants must be finite and > 0 (a linear end >= 0)",
            ))
        }
    }
}

/// The schedule in words, as error messages show it: `0.5`, `linear from 0.5 to 0.01`,
/// `exponential from 2 with tau 10`, `inverse from 1 with tau 5`.
impl std::fmt::Display for Schedule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Schedule::Constant(v) => write!(f, "{v}"),
            Schedule::Linear { start, end } => write!(f, "linear from {start} to {end}"),
            Schedule::Exponential { start, tau } => {
                write!(f, "exponential from {start} with tau {tau}")
            }
            Schedule::Inverse { start, tau } => write!(f, "inverse from {start} with tau {tau}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_by_hand() {
        assert_eq!(Schedule::constant(0.4).value(7, 10), 0.4);
        assert_eq!(Schedule::linear(1.0, 0.0).value(3, 4), 0.25);
        let e = Schedule::exponential(2.0, 10.0);
        assert!((e.value(10, 100) - 2.0 / std::f64::consts::E).abs() < 1e-12);
        assert_eq!(Schedule::inverse(1.0, 5.0).value(5, 10), 0.5);
    }

    #[test]
    fn messages_show_the_schedule_in_words() {
        let e = Schedule::inverse(0.0, 5.0)
            .check("radius (sigma)")
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid parameter radius (sigma) = inverse from 0 with tau 5: start values and \
             time constants must be finite and > 0 (a linear end >= 0)"
        );
        assert_eq!(
            Schedule::linear(0.5, 0.01).to_string(),
            "linear from 0.5 to 0.01"
        );
    }

    #[test]
    fn bad_schedules_are_refused() {
        assert!(Schedule::constant(0.0).check("lr").is_err());
        assert!(Schedule::constant(-1.0).check("lr").is_err());
        assert!(Schedule::linear(0.5, -0.1).check("lr").is_err());
        assert!(Schedule::exponential(0.5, 0.0).check("lr").is_err());
        assert!(Schedule::inverse(f64::NAN, 1.0).check("lr").is_err());
        assert!(Schedule::linear(0.3, 0.0).check("lr").is_ok());
    }
}

//! The chaos operator (the paper's eqs. 8–9).
//!
//! A chaos variable follows the logistic map α ← β·α·(1 − α) (β = 4 by default,
//! reconstruction R3). When the premature-convergence test fires, every chromosome C_j of
//! the population (read as an integer) becomes
//!
//! ```text
//! C_j ← round(ζ_j·C_j + ρ·α_j·(1 − ζ_j)),   ζ_j uniform in [0, 1],  ρ = 2^(3n) − 1,
//! ```
//!
//! a random convex mix of the old code and the chaotic point ρ·α_j, clamped to [0, ρ].
//! By default each population slot j keeps its own logistic state, iterated once per chaos
//! event ([`ChaosSequence::PerSlot`]); [`ChaosSequence::Single`] draws α_1..α_S by iterating
//! one state S times. A state that comes within 1e-9 of 0, 0.25, 0.5, 0.75 or 1 (fixed or
//! pre-fixed points of the map at β = 4, onto which f64 iterations can collapse) is reseeded
//! uniformly, and so is the initial α_0.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};

/// How the chaos variables of one event are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChaosSequence {
    /// One logistic state per population slot, iterated once per event (default).
    #[default]
    PerSlot,
    /// One logistic state, iterated once per chromosome.
    Single,
}

/// Parameters of the chaos operator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChaosParams {
    /// Apply the operator when the premature test fires (default true; false ablates it).
    pub enabled: bool,
    /// The attractor β of the logistic map, in (0, 4] (default 4, R3: the paper gives none).
    pub beta: f64,
    /// How α_j are drawn (default [`ChaosSequence::PerSlot`]).
    pub sequence: ChaosSequence,
    /// Leave the fittest chromosome unchanged (default false: the paper applies the
    /// operator to every chromosome).
    pub keep_elite: bool,
}

impl Default for ChaosParams {
    fn default() -> Self {
        ChaosParams {
            enabled: true,
            beta: 4.0,
            sequence: ChaosSequence::PerSlot,
            keep_elite: false,
        }
    }
}

impl ChaosParams {
    /// Checks β.
    pub fn check(&self) -> Result<()> {
        if !(self.beta > 0.0 && self.beta <= 4.0) {
            return Err(ForageError::InvalidParameter {
                name: "chaos.beta",
                value: self.beta.to_string(),
                reason: "the logistic map stays in [0, 1] only for beta in (0, 4]",
            });
        }
        Ok(())
    }
}

/// Distance to a fixed or pre-fixed point under which a state is reseeded.
const DEGENERATE: f64 = 1e-9;

/// Whether α sits on (or next to) a point the logistic map at β = 4 does not leave.
fn degenerate(a: f64) -> bool {
    [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .any(|p| (a - p).abs() < DEGENERATE)
}

/// A uniform state in (0, 1) away from the degenerate points.
fn fresh(rng: &mut ChaCha8Rng) -> f64 {
    loop {
        let a: f64 = rng.random();
        if !degenerate(a) {
            return a;
        }
    }
}

/// The logistic states, kept across chaos events and steps.
#[derive(Debug, Clone, PartialEq)]
pub struct ChaosState {
    beta: f64,
    sequence: ChaosSequence,
    states: Vec<f64>,
}

impl ChaosState {
    /// Fresh states for a population of `size`.
    pub fn new(params: &ChaosParams, size: usize, rng: &mut ChaCha8Rng) -> Self {
        let slots = match params.sequence {
            ChaosSequence::PerSlot => size,
            ChaosSequence::Single => 1,
        };
        ChaosState {
            beta: params.beta,
            sequence: params.sequence,
            states: (0..slots).map(|_| fresh(rng)).collect(),
        }
    }

    fn iterate(&self, a: f64, rng: &mut ChaCha8Rng) -> f64 {
        let next = self.beta * a * (1.0 - a);
        if degenerate(next) || !(0.0..=1.0).contains(&next) {
            fresh(rng)
        } else {
            next
        }
    }

    /// The chaos variables α_1..α_size of one event, each in [0, 1].
    pub fn next(&mut self, size: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        match self.sequence {
            ChaosSequence::PerSlot => {
                if self.states.len() < size {
                    let extra = size - self.states.len();
                    self.states.extend((0..extra).map(|_| fresh(rng)));
                }
                for j in 0..size {
                    self.states[j] = self.iterate(self.states[j], rng);
                }
                self.states[..size].to_vec()
            }
            ChaosSequence::Single => (0..size)
                .map(|_| {
                    self.states[0] = self.iterate(self.states[0], rng);
                    self.states[0]
                })
                .collect(),
        }
    }
}

/// Eq. (9) for one chromosome: round(ζ·c + ρ·α·(1 − ζ)), clamped to [0, ρ].
///
/// ```
/// use somkit_forage::ga::chaos_mix;
/// assert_eq!(chaos_mix(100, 511, 0.5, 1.0), 100);
/// assert_eq!(chaos_mix(100, 511, 1.0, 0.0), 511);
/// assert!(chaos_mix(511, 511, 1.0, 0.3) <= 511);
/// ```
pub fn chaos_mix(code: u64, rho: u64, alpha: f64, zeta: f64) -> u64 {
    let mixed = zeta * code as f64 + rho as f64 * alpha * (1.0 - zeta);
    let rounded = mixed.round();
    if rounded <= 0.0 {
        0
    } else if rounded >= rho as f64 {
        rho
    } else {
        rounded as u64
    }
}

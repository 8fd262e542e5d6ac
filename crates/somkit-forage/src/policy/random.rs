//! The random-search baseline (reconstruction R13: the paper names it but never defines it).
//!
//! [`RandomRule::BestOfK`] (the default) is a random-sampling optimiser over the GA's
//! chromosome space and PCGA's fitness: every step it draws K joint moves uniformly and
//! executes the fittest (the first on ties). K = 1 is a pure random walk (it never finds
//! six targets in 217 steps); K = 20 = S_p, one generation's worth, is much better than the
//! paper's Random (mean 56 steps on experiment 4.1 against its 88.5). R13 asks for K to be
//! calibrated against Table 2: over 100 runs of 4.1 (seed 1), K = 2, 3, 5, 10 give means of
//! 129, 95, 72, 58 steps with 22, 9, 7, 7 failures, so the default is K = 3 (the crate
//! README has the table, and `examples/tables.rs --random-k K` reruns it). [`RandomRule::GreedyWhenStrict`] is a random walk that
//! moves greedily only when one free neighbour's field is strictly higher than every other
//! neighbour's; otherwise it picks uniformly among the neighbours not known to be blocked.

use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::ga::MAX_GENES;
use crate::grid::Dir8;
use crate::world::{Observation, Policy};

/// Which random search.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RandomRule {
    /// Draw K joint moves, execute the fittest under PCGA's fitness.
    BestOfK {
        /// K ≥ 1 samples per step.
        k: usize,
    },
    /// A random walk that climbs only a strict maximum of the sensed field.
    GreedyWhenStrict,
}

/// Parameters of the random search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RandomParams {
    /// The rule (default best of K = 3, calibrated against Table 2 as R13 proposes).
    pub rule: RandomRule,
    /// w1 of PCGA's fitness (default 300).
    pub w1: f64,
}

impl Default for RandomParams {
    fn default() -> Self {
        RandomParams {
            rule: RandomRule::BestOfK { k: 3 },
            w1: 300.0,
        }
    }
}

impl RandomParams {
    /// Checks K and w1.
    pub fn check(&self) -> Result<()> {
        if self.rule == (RandomRule::BestOfK { k: 0 }) {
            return Err(ForageError::InvalidParameter {
                name: "random.k",
                value: "0".into(),
                reason: "at least one sample per step is needed",
            });
        }
        if !(self.w1.is_finite() && self.w1 >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "random.w1",
                value: self.w1.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        Ok(())
    }
}

/// The random search as a [`Policy`].
#[derive(Debug, Clone)]
pub struct RandomSearch {
    params: RandomParams,
    rng: ChaCha8Rng,
}

impl RandomSearch {
    /// A random search with checked parameters and its own stream.
    pub fn new(params: RandomParams, seed: u64) -> Result<Self> {
        params.check()?;
        Ok(RandomSearch {
            params,
            rng: ChaCha8Rng::seed_from_u64(seed),
        })
    }

    fn best_of_k(&mut self, obs: &Observation<'_>, working: &[usize], k: usize) -> u64 {
        let values: Vec<[f64; 8]> = working
            .iter()
            .map(|&i| {
                Dir8::ALL.map(|d| {
                    let blocked = obs.blocked(obs.robots()[i].step(d));
                    obs.sense(i, d) - if blocked { self.params.w1 } else { 0.0 }
                })
            })
            .collect();
        let rho = (1u64 << (3 * working.len())) - 1;
        let mut best = (0, f64::NEG_INFINITY);
        for _ in 0..k {
            let code = self.rng.random_range(0..=rho);
            let f: f64 = values
                .iter()
                .enumerate()
                .map(|(g, v)| v[((code >> (3 * g)) & 7) as usize])
                .sum();
            if f > best.1 {
                best = (code, f);
            }
        }
        best.0
    }

    fn greedy_when_strict(&mut self, obs: &Observation<'_>, i: usize) -> Dir8 {
        let free: Vec<Dir8> = Dir8::ALL
            .into_iter()
            .filter(|&d| !obs.blocked(obs.robots()[i].step(d)))
            .collect();
        let mut ranked: Vec<(f64, Dir8)> = free.iter().map(|&d| (obs.sense(i, d), d)).collect();
        ranked.sort_by(|a, b| b.0.total_cmp(&a.0));
        match ranked.as_slice() {
            [(top, d), rest @ ..] if rest.iter().all(|(v, _)| v < top) && *top > 0.0 => *d,
            _ => *free
                .choose(&mut self.rng)
                .unwrap_or(&Dir8::ALL[self.rng.random_range(0..8)]),
        }
    }
}

impl Policy for RandomSearch {
    fn name(&self) -> String {
        match self.params.rule {
            RandomRule::BestOfK { k } => format!("Random (best of {k})"),
            RandomRule::GreedyWhenStrict => "Random (greedy when strict)".into(),
        }
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        let working = obs.working();
        let mut moves = vec![None; obs.num_robots()];
        match self.params.rule {
            RandomRule::BestOfK { k } => {
                if working.len() > MAX_GENES {
                    return Err(ForageError::InvalidParameter {
                        name: "robots",
                        value: working.len().to_string(),
                        reason: "a joint move holds at most 21 robots (63 bits)",
                    });
                }
                if !working.is_empty() {
                    let code = self.best_of_k(obs, &working, k);
                    for (g, &i) in working.iter().enumerate() {
                        moves[i] = Some(Dir8::from_code(code >> (3 * g)));
                    }
                }
            }
            RandomRule::GreedyWhenStrict => {
                for &i in &working {
                    moves[i] = Some(self.greedy_when_strict(obs, i));
                }
            }
        }
        Ok(moves)
    }
}

//! The random baseline: a uniformly random arrangement, and its expected cost.
//!
//! "Uniform" is over all M!·S(K, M) arrangements (each robot one target, every target at
//! least one robot). A draw picks a set partition of the robots into M blocks with the
//! exact probabilities of the partition counts (kept as logarithms, so any K works), then
//! a uniformly random bijection from blocks to targets.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::assignment::Assignment;
use crate::error::{AssignError, Result};
use crate::instance::Instance;

/// Draws uniformly random arrangements for one instance size.
///
/// ```
/// use somkit_assign::random::RandomAssigner;
/// use somkit_assign::generate::Generator;
/// use rand::SeedableRng;
/// let inst = Generator::new(6, 3).generate(7)?;
/// let sampler = RandomAssigner::new(&inst)?;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let a = sampler.sample(&mut rng);
/// assert!(a.is_feasible(&inst));
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RandomAssigner {
    k: usize,
    m: usize,
    /// ln W(rem, b): completions of a restricted growth string (see `enumerate`).
    log_w: Vec<f64>,
}

impl RandomAssigner {
    /// A sampler for an instance without demands with K ≥ M.
    pub fn new(inst: &Instance) -> Result<Self> {
        if inst.demands().is_some() {
            return Err(AssignError::DemandsNotSupported {
                operation: "the random baseline",
            });
        }
        inst.check_cover()?;
        let (k, m) = (inst.num_robots(), inst.num_targets());
        let log_w = if k == m {
            Vec::new()
        } else {
            let mut w = vec![f64::NEG_INFINITY; (k + 1) * (m + 1)];
            w[m] = 0.0;
            for rem in 1..=k {
                for b in 0..=m {
                    let stay = if b > 0 {
                        (b as f64).ln() + w[(rem - 1) * (m + 1) + b]
                    } else {
                        f64::NEG_INFINITY
                    };
                    let open = if b < m {
                        w[(rem - 1) * (m + 1) + b + 1]
                    } else {
                        f64::NEG_INFINITY
                    };
                    w[rem * (m + 1) + b] = log_add(stay, open);
                }
            }
            w
        };
        Ok(RandomAssigner { k, m, log_w })
    }

    /// One uniformly random arrangement.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Assignment {
        let mut perm: Vec<usize> = (0..self.m).collect();
        perm.shuffle(rng);
        if self.k == self.m {
            return Assignment::new(perm);
        }
        let m1 = self.m + 1;
        let mut blocks = Vec::with_capacity(self.k);
        let mut b = 0usize;
        for pos in 0..self.k {
            let rem = self.k - pos - 1;
            let open = if b < self.m {
                self.log_w[rem * m1 + b + 1]
            } else {
                f64::NEG_INFINITY
            };
            let stay = if b > 0 {
                (b as f64).ln() + self.log_w[rem * m1 + b]
            } else {
                f64::NEG_INFINITY
            };
            // P(open a new block) = open / (stay + open).
            let p_open = if stay == f64::NEG_INFINITY {
                1.0
            } else if open == f64::NEG_INFINITY {
                0.0
            } else {
                1.0 / (1.0 + (stay - open).exp())
            };
            if rng.random::<f64>() < p_open {
                blocks.push(b);
                b += 1;
            } else {
                blocks.push(rng.random_range(0..b));
            }
        }
        Assignment::new(blocks.into_iter().map(|x| perm[x]).collect())
    }
}

fn log_add(a: f64, b: f64) -> f64 {
    if a == f64::NEG_INFINITY {
        return b;
    }
    if b == f64::NEG_INFINITY {
        return a;
    }
    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
    hi + (lo - hi).exp().ln_1p()
}

/// A uniformly random arrangement drawn with a seeded ChaCha8 generator.
///
/// ```
/// use somkit_assign::random::random_assignment;
/// use somkit_assign::generate::Generator;
/// let inst = Generator::new(7, 7).generate(1)?;
/// assert_eq!(random_assignment(&inst, 5)?, random_assignment(&inst, 5)?);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn random_assignment(inst: &Instance, seed: u64) -> Result<Assignment> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    Ok(RandomAssigner::new(inst)?.sample(&mut rng))
}

/// Expected cost of a uniformly random arrangement: (1/M)·Σ_i Σ_j d(i, j).
///
/// Relabelling the targets maps arrangements onto arrangements, so every robot is equally
/// likely to go to each target; for K = M this is Hoeffding's mean.
pub fn expected_random_cost(inst: &Instance) -> Result<f64> {
    if inst.demands().is_some() {
        return Err(AssignError::DemandsNotSupported {
            operation: "the expected random cost",
        });
    }
    inst.check_cover()?;
    let total: f64 = inst.distance_matrix().iter().sum();
    Ok(total / inst.num_targets() as f64)
}

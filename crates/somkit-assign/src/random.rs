//! The random baseline: a uniformly random arrangement, and its expected cost.
//!
//! "Uniform" is over all M!·S(K, M) arrangements (each robot one target, every target at
//! least one robot). A draw picks a set partition of the robots into M blocks with the
//! exact probabilities of the partition counts (kept as logarithms, so any K works), then
//! a uniformly random bijection from blocks to targets.
//!
//! With target demands (target j at least n_j robots), "uniform" is over every such map
//! of robots to targets: a draw picks how many robots each target gets, in turn, with the
//! exact probabilities of the numbers of completions (again as logarithms), then which
//! robots, by cutting a uniformly random order of the robots into pieces of those sizes.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::assignment::Assignment;
use crate::error::Result;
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
    /// The counts behind draws with demands.
    demands: Option<DemandCounts>,
}

impl RandomAssigner {
    /// A sampler for an instance with K ≥ M (K ≥ Σ n_j with demands).
    pub fn new(inst: &Instance) -> Result<Self> {
        inst.check_cover()?;
        let (k, m) = (inst.num_robots(), inst.num_targets());
        if let Some(d) = inst.demands() {
            return Ok(RandomAssigner {
                k,
                m,
                log_w: Vec::new(),
                demands: Some(DemandCounts::new(k, d)),
            });
        }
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
        Ok(RandomAssigner {
            k,
            m,
            log_w,
            demands: None,
        })
    }

    /// One uniformly random arrangement.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Assignment {
        if let Some(counts) = &self.demands {
            return counts.sample(rng);
        }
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

/// ln of the numbers of maps with demands: `suffix[j][r]` counts the maps of r robots onto
/// targets j.. that meet their demands, `prefix[j][r]` those onto targets ..j.
#[derive(Debug, Clone)]
struct DemandCounts {
    k: usize,
    demands: Vec<usize>,
    /// ln r! for r in 0..=k.
    log_fact: Vec<f64>,
    prefix: Vec<Vec<f64>>,
    suffix: Vec<Vec<f64>>,
}

impl DemandCounts {
    fn new(k: usize, demands: &[usize]) -> Self {
        let mut log_fact = vec![0.0; k + 1];
        for r in 1..=k {
            log_fact[r] = log_fact[r - 1] + (r as f64).ln();
        }
        let m = demands.len();
        let empty = |_| {
            let mut v = vec![f64::NEG_INFINITY; k + 1];
            v[0] = 0.0;
            v
        };
        let mut counts = DemandCounts {
            k,
            demands: demands.to_vec(),
            log_fact,
            prefix: (0..=m).map(empty).collect(),
            suffix: (0..=m).map(empty).collect(),
        };
        for (j, &need) in demands.iter().enumerate() {
            counts.prefix[j + 1] = counts.extend(&counts.prefix[j], need);
        }
        for j in (0..m).rev() {
            counts.suffix[j] = counts.extend(&counts.suffix[j + 1], demands[j]);
        }
        counts
    }

    /// ln C(r, s).
    fn log_choose(&self, r: usize, s: usize) -> f64 {
        self.log_fact[r] - self.log_fact[s] - self.log_fact[r - s]
    }

    /// The counts `ways` extended by one more target that needs `need` robots.
    fn extend(&self, ways: &[f64], need: usize) -> Vec<f64> {
        (0..=self.k)
            .map(|r| {
                (need..=r).fold(f64::NEG_INFINITY, |acc, s| {
                    log_add(acc, self.log_choose(r, s) + ways[r - s])
                })
            })
            .collect()
    }

    /// ln P(target j gets exactly s robots) under the uniform draw.
    fn log_p_size(&self, j: usize, s: usize) -> f64 {
        let (k, m) = (self.k, self.demands.len());
        // Maps of the other k − s robots onto every target but j: a split between the
        // targets before j and those after.
        let others = (0..=k - s).fold(f64::NEG_INFINITY, |acc, t| {
            log_add(
                acc,
                self.log_choose(k - s, t) + self.prefix[j][t] + self.suffix[j + 1][k - s - t],
            )
        });
        self.log_choose(k, s) + others - self.prefix[m][k]
    }

    /// The mean number of robots target j gets.
    fn mean_size(&self, j: usize) -> f64 {
        (self.demands[j]..=self.k)
            .map(|s| s as f64 * self.log_p_size(j, s).exp())
            .sum()
    }

    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Assignment {
        let mut order: Vec<usize> = (0..self.k).collect();
        order.shuffle(rng);
        let mut targets = vec![0usize; self.k];
        let (mut left, mut next) = (self.k, 0usize);
        let mut later: usize = self.demands.iter().sum();
        for (j, &need) in self.demands.iter().enumerate() {
            later -= need;
            // P(s) = C(left, s) · suffix[j + 1][left − s] / suffix[j][left] for
            // need ≤ s ≤ left − later; rounding leftovers fall on the largest size.
            let largest = left - later;
            let mut size = largest;
            let mut u: f64 = rng.random();
            for s in need..largest {
                let p = (self.log_choose(left, s) + self.suffix[j + 1][left - s]
                    - self.suffix[j][left])
                    .exp();
                if u < p {
                    size = s;
                    break;
                }
                u -= p;
            }
            for &robot in &order[next..next + size] {
                targets[robot] = j;
            }
            next += size;
            left -= size;
        }
        Assignment::new(targets)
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
///
/// With demands, robots are still alike, so robot i goes to target j with probability
/// E[robots of j] / K, and the mean robots of j comes from the same counts as the draw.
pub fn expected_random_cost(inst: &Instance) -> Result<f64> {
    inst.check_cover()?;
    let (k, m) = (inst.num_robots(), inst.num_targets());
    let d = inst.distance_matrix();
    let column = |j: usize| (0..k).map(|i| d[i * m + j]).sum::<f64>();
    match inst.demands() {
        None => Ok(d.iter().sum::<f64>() / m as f64),
        Some(demands) => {
            let counts = DemandCounts::new(k, demands);
            Ok((0..m)
                .map(|j| counts.mean_size(j) / k as f64 * column(j))
                .sum())
        }
    }
}

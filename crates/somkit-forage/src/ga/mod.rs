//! The chaos genetic algorithm that picks one joint move of the team per step (the paper's
//! §3 and Fig. 4).
//!
//! A chromosome is one 3-bit direction gene per working robot, packed in a `u64` (gene i
//! is `(c >> 3i) & 7`), so a code lies in 0..=ρ with ρ = 2^(3n) − 1. One run of
//! [`evolve`] is the pseudo-code of the paper's Fig. 4, with the operators the paper leaves
//! to "the general method" reconstructed as R4–R8:
//!
//! 1. a fresh random population of S_p codes (R8);
//! 2. for t = 1..=T: evaluate the fitness; append the population's mean fitness; if the
//!    premature-convergence test (eq. 7) fires, apply the chaos operator ([`chaos`]) and
//!    evaluate again; then roulette-wheel selection on f − min f + 1e-9 (R5), single-point
//!    crossover of random pairs with probability P_c (R6) and mutation (R7);
//! 3. evaluate the final population and output its fittest chromosome (the first on ties;
//!    the population order is random), or the fittest ever seen with [`GaOutput::BestEver`].
//!
//! **Premature test** (eq. 7, R4): with ā_t the mean fitness of generation t,
//! `ā_t − ā_{t−1} < ε` and `ā_{t−1} − ā_{t−2} < ε`. As written the differences are signed,
//! so a falling mean also fires it ([`PrematureTest::Signed`], the default);
//! [`PrematureTest::Magnitude`] compares |differences|. ε is absolute (1e-2 by default) or
//! relative, ε·max(1, |ā_t|). The test needs three means, so it can first fire at t = 3.

pub mod chaos;

pub use chaos::{chaos_mix, ChaosParams, ChaosSequence, ChaosState};

use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};

/// How the premature test compares the means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrematureTest {
    /// Signed differences, as eq. (7) is written (default).
    #[default]
    Signed,
    /// Absolute differences.
    Magnitude,
}

/// Whether ε is absolute or relative to the mean fitness.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EpsilonScale {
    /// ε as it is (default).
    #[default]
    Absolute,
    /// ε·max(1, |ā_t|).
    Relative,
}

/// Where single-point crossover may cut.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossoverCut {
    /// After any bit, 1..3n−1 (default).
    #[default]
    AnyBit,
    /// Between genes only.
    GeneBoundary,
}

/// How mutation applies P_m.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MutationRule {
    /// Each chromosome, with probability P_m, gets one uniformly chosen bit flipped
    /// (default).
    #[default]
    OneBit,
    /// Every bit flips with probability P_m.
    PerBit,
}

/// Which chromosome a run outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaOutput {
    /// The fittest of the final population, as the paper's pseudo-code writes (default).
    #[default]
    FinalPopulation,
    /// The fittest chromosome evaluated during the run.
    BestEver,
}

/// Parameters of the genetic algorithm (the paper's Table 1 and R4–R8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaParams {
    /// Population size S_p (default 20).
    pub population: usize,
    /// Generations per step T (default 40).
    pub generations: usize,
    /// Crossover probability P_c (default 0.8).
    pub crossover: f64,
    /// Mutation probability P_m (default 0.2).
    pub mutation: f64,
    /// ε of the premature test (default 1e-2, R4: the paper says "a very little positive
    /// number").
    pub epsilon: f64,
    /// Absolute or relative ε (default absolute).
    pub epsilon_scale: EpsilonScale,
    /// Signed or absolute differences in the premature test (default signed).
    pub premature_test: PrematureTest,
    /// Where crossover cuts (default any bit).
    pub cut: CrossoverCut,
    /// How mutation applies P_m (default one bit per chromosome).
    pub mutation_rule: MutationRule,
    /// Which chromosome is output (default the fittest of the final population).
    pub output: GaOutput,
    /// The chaos operator.
    pub chaos: ChaosParams,
}

impl Default for GaParams {
    fn default() -> Self {
        GaParams {
            population: 20,
            generations: 40,
            crossover: 0.8,
            mutation: 0.2,
            epsilon: 1e-2,
            epsilon_scale: EpsilonScale::Absolute,
            premature_test: PrematureTest::Signed,
            cut: CrossoverCut::AnyBit,
            mutation_rule: MutationRule::OneBit,
            output: GaOutput::FinalPopulation,
            chaos: ChaosParams::default(),
        }
    }
}

impl GaParams {
    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        let bad = |name, value: String, reason| {
            Err(ForageError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if self.population < 2 {
            return bad(
                "ga.population",
                self.population.to_string(),
                "at least two chromosomes are needed for crossover",
            );
        }
        if self.generations == 0 {
            return bad(
                "ga.generations",
                "0".into(),
                "at least one generation is needed",
            );
        }
        for (name, p) in [
            ("ga.crossover", self.crossover),
            ("ga.mutation", self.mutation),
        ] {
            if !(0.0..=1.0).contains(&p) {
                return bad(name, p.to_string(), "a probability must lie in [0, 1]");
            }
        }
        if !(self.epsilon.is_finite() && self.epsilon >= 0.0) {
            return bad(
                "ga.epsilon",
                self.epsilon.to_string(),
                "must be finite and non-negative",
            );
        }
        self.chaos.check()
    }
}

/// The largest team one chromosome can hold: 21 robots × 3 bits = 63 bits.
pub const MAX_GENES: usize = 21;

/// What one GA run chose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaOutcome {
    /// The chosen code.
    pub code: u64,
    /// Its fitness.
    pub fitness: f64,
    /// Chaos applications in this run.
    pub chaos_events: usize,
}

/// The random streams and the logistic states one GA keeps across steps.
#[derive(Debug, Clone)]
pub struct GaStreams {
    /// Selection, crossover, mutation and initial populations.
    pub ga: ChaCha8Rng,
    /// ζ_j and reseeded chaos states, apart so that the chaos operator does not shift the GA
    /// stream's draws of an unrelated decision.
    pub chaos_rng: ChaCha8Rng,
    /// The logistic states.
    pub chaos: ChaosState,
}

/// One GA run over codes of `genes` 3-bit genes, maximising `fitness`.
///
/// ```
/// use rand::SeedableRng;
/// use rand_chacha::ChaCha8Rng;
/// use somkit_forage::ga::{evolve, ChaosState, GaOutput, GaParams, GaStreams};
/// let params = GaParams { output: GaOutput::BestEver, ..GaParams::default() };
/// let mut chaos_rng = ChaCha8Rng::seed_from_u64(2);
/// let chaos = ChaosState::new(&params.chaos, params.population, &mut chaos_rng);
/// let mut s = GaStreams { ga: ChaCha8Rng::seed_from_u64(1), chaos_rng, chaos };
/// // Three genes; the fitness counts genes equal to 5.
/// let out = evolve(&params, 3, &mut |c| (0..3).filter(|i| (c >> (3 * i)) & 7 == 5).count() as f64, &mut s);
/// assert_eq!(out.code, 0o555);
/// ```
pub fn evolve<F>(
    params: &GaParams,
    genes: usize,
    fitness: &mut F,
    streams: &mut GaStreams,
) -> GaOutcome
where
    F: FnMut(u64) -> f64 + ?Sized,
{
    let bits = (3 * genes) as u32;
    let rho = if bits == 0 { 0 } else { (1u64 << bits) - 1 };
    let size = params.population;
    let mut pop: Vec<u64> = (0..size)
        .map(|_| streams.ga.random_range(0..=rho))
        .collect();
    let mut scratch = Scratch::new(size);
    let mut fit = vec![0.0; size];
    let mut means = Vec::with_capacity(params.generations);
    let mut best = (pop[0], f64::NEG_INFINITY);
    let mut chaos_events = 0;
    for _ in 0..params.generations {
        evaluate(&pop, &mut fit, fitness, &mut best);
        means.push(fit.iter().sum::<f64>() / size as f64);
        if params.chaos.enabled && premature(params, &means) {
            apply_chaos(params, &mut pop, &fit, rho, streams);
            chaos_events += 1;
            evaluate(&pop, &mut fit, fitness, &mut best);
        }
        select(&pop, &fit, &mut streams.ga, &mut scratch);
        std::mem::swap(&mut pop, &mut scratch.next);
        crossover(
            params,
            &mut pop,
            bits,
            genes,
            &mut streams.ga,
            &mut scratch.order,
        );
        mutate(params, &mut pop, bits, &mut streams.ga);
    }
    evaluate(&pop, &mut fit, fitness, &mut best);
    let (code, value) = match params.output {
        GaOutput::BestEver => best,
        GaOutput::FinalPopulation => first_max(&pop, &fit),
    };
    GaOutcome {
        code,
        fitness: value,
        chaos_events,
    }
}

/// Buffers one GA run reuses from generation to generation.
struct Scratch {
    /// The selected population.
    next: Vec<u64>,
    /// The roulette wheel's cumulative weights.
    cumulative: Vec<f64>,
    /// The pairing order of crossover.
    order: Vec<usize>,
}

impl Scratch {
    fn new(size: usize) -> Self {
        Scratch {
            next: Vec::with_capacity(size),
            cumulative: Vec::with_capacity(size),
            order: Vec::with_capacity(size),
        }
    }
}

fn evaluate<F>(pop: &[u64], fit: &mut [f64], fitness: &mut F, best: &mut (u64, f64))
where
    F: FnMut(u64) -> f64 + ?Sized,
{
    for (f, &c) in fit.iter_mut().zip(pop) {
        *f = fitness(c);
        if *f > best.1 {
            *best = (c, *f);
        }
    }
}

fn first_max(pop: &[u64], fit: &[f64]) -> (u64, f64) {
    let mut best = (pop[0], fit[0]);
    for (&c, &f) in pop.iter().zip(fit).skip(1) {
        if f > best.1 {
            best = (c, f);
        }
    }
    best
}

/// Eq. (7) on the means so far.
pub fn premature(params: &GaParams, means: &[f64]) -> bool {
    let [.., a2, a1, a0] = means else {
        return false;
    };
    let eps = match params.epsilon_scale {
        EpsilonScale::Absolute => params.epsilon,
        EpsilonScale::Relative => params.epsilon * a0.abs().max(1.0),
    };
    let (d0, d1) = (a0 - a1, a1 - a2);
    match params.premature_test {
        PrematureTest::Signed => d0 < eps && d1 < eps,
        PrematureTest::Magnitude => d0.abs() < eps && d1.abs() < eps,
    }
}

fn apply_chaos(params: &GaParams, pop: &mut [u64], fit: &[f64], rho: u64, s: &mut GaStreams) {
    let elite = params
        .chaos
        .keep_elite
        .then(|| (0..pop.len()).fold(0, |b, j| if fit[j] > fit[b] { j } else { b }));
    let alphas = s.chaos.next(pop.len(), &mut s.chaos_rng);
    for (j, c) in pop.iter_mut().enumerate() {
        let zeta: f64 = s.chaos_rng.random();
        if Some(j) != elite {
            *c = chaos_mix(*c, rho, alphas[j], zeta);
        }
    }
}

/// Roulette wheel on f − min f + 1e-9 (generational replacement), into `scratch.next`.
///
/// The chosen slot for a draw u is the number of cumulative weights ≤ u: the weights do
/// not decrease, so that count is the first slot whose cumulative weight exceeds u (a
/// straight count over S_p slots, without the branches of a binary search).
fn select(pop: &[u64], fit: &[f64], rng: &mut ChaCha8Rng, scratch: &mut Scratch) {
    let min = fit.iter().copied().fold(f64::INFINITY, f64::min);
    let cumulative = &mut scratch.cumulative;
    cumulative.clear();
    let mut total = 0.0;
    for &f in fit {
        total += f - min + 1e-9;
        cumulative.push(total);
    }
    scratch.next.clear();
    for _ in 0..pop.len() {
        let u = rng.random::<f64>() * total;
        let k = cumulative.iter().filter(|&&c| c <= u).count();
        scratch.next.push(pop[k.min(pop.len() - 1)]);
    }
}

fn crossover(
    params: &GaParams,
    pop: &mut [u64],
    bits: u32,
    genes: usize,
    rng: &mut ChaCha8Rng,
    order: &mut Vec<usize>,
) {
    order.clear();
    order.extend(0..pop.len());
    order.shuffle(rng);
    for pair in order.chunks_exact(2) {
        if rng.random::<f64>() >= params.crossover {
            continue;
        }
        let cut = match params.cut {
            CrossoverCut::AnyBit if bits >= 2 => rng.random_range(1..bits),
            CrossoverCut::GeneBoundary if genes >= 2 => 3 * rng.random_range(1..genes as u32),
            _ => continue,
        };
        let low = (1u64 << cut) - 1;
        let (a, b) = (pop[pair[0]], pop[pair[1]]);
        pop[pair[0]] = (a & low) | (b & !low);
        pop[pair[1]] = (b & low) | (a & !low);
    }
}

fn mutate(params: &GaParams, pop: &mut [u64], bits: u32, rng: &mut ChaCha8Rng) {
    if bits == 0 {
        return;
    }
    for c in pop.iter_mut() {
        match params.mutation_rule {
            MutationRule::OneBit => {
                if rng.random::<f64>() < params.mutation {
                    *c ^= 1 << rng.random_range(0..bits);
                }
            }
            MutationRule::PerBit => {
                for b in 0..bits {
                    if rng.random::<f64>() < params.mutation {
                        *c ^= 1 << b;
                    }
                }
            }
        }
    }
}

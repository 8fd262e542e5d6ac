//! FCGA and PCGA: one run of the chaos GA per step over the joint moves of the working
//! robots.
//!
//! PCGA's fitness of a chromosome (eqs. 4–6) is Σ_i [I(p_i) − w1·O(p_i)], with p_i the cell
//! robot i reaches by its gene, I the sensed field there and O = 1 on a known obstacle or
//! outside the workspace. It is separable: each robot climbs its own field, and ties (a
//! flat field) are broken at random. FCGA multiplies each robot's term by u1·u2·u3 and adds
//! w2·u4 ([`crate::fuzzy`], eq. 18), which couples the robots and spreads them out. A robot
//! that broke down drops out of the chromosome (R15).
//!
//! The per-step work is small: each robot's eight candidate cells, their field, penalty,
//! district and distance to the centre are read once; the GA then evaluates S_p·(T + 1)
//! chromosomes (820 by default) from these tables.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::fuzzy::{self, DispersionMemory, FuzzyParams, PullRule};
use crate::ga::{evolve, ChaosState, GaParams, GaStreams, MAX_GENES};
use crate::grid::{Cell, Dir8, Districts};
use crate::world::{Diagnostics, FuzzyTerms, Observation, Policy};

/// Parameters of FCGA (with `fuzzy`) or PCGA (without).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GeneticParams {
    /// The GA.
    pub ga: GaParams,
    /// w1, the weight of the obstacle penalty (default 300 = m·A_t for m = 6; the paper
    /// requires w1 ≥ m·A_t).
    pub w1: f64,
    /// The fuzzy module: `Some` is FCGA, `None` is PCGA.
    pub fuzzy: Option<FuzzyParams>,
    /// Keep the chaos count and (FCGA) u1..u4 of the executed chromosome at every step
    /// (default false).
    pub record_terms: bool,
}

impl Default for GeneticParams {
    fn default() -> Self {
        GeneticParams::fcga()
    }
}

impl GeneticParams {
    /// FCGA with the paper's parameters.
    pub fn fcga() -> Self {
        GeneticParams {
            ga: GaParams::default(),
            w1: 300.0,
            fuzzy: Some(FuzzyParams::default()),
            record_terms: false,
        }
    }

    /// PCGA: the same GA without the fuzzy module.
    pub fn pcga() -> Self {
        GeneticParams {
            fuzzy: None,
            ..GeneticParams::fcga()
        }
    }

    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        self.ga.check()?;
        if !(self.w1.is_finite() && self.w1 >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "w1",
                value: self.w1.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        if let Some(f) = &self.fuzzy {
            f.check()?;
        }
        Ok(())
    }
}

/// FCGA or PCGA as a [`Policy`].
///
/// ```
/// use somkit_forage::{run, RunOptions, Scenario, policy::{Genetic, GeneticParams}};
/// let s = Scenario::from_json(r#"{"robots": [[2, 2], [18, 28], [10, 15]], "targets": [[5, 5], [15, 20]]}"#)?;
/// let mut fcga = Genetic::new(GeneticParams::fcga(), 7)?;
/// let r = run(&s, &mut fcga, &RunOptions::default())?;
/// assert!(r.outcome.steps() <= s.max_steps());
/// assert_eq!(r.diagnostics.ga_runs, r.outcome.steps());
/// # Ok::<(), somkit_forage::ForageError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Genetic {
    params: GeneticParams,
    streams: GaStreams,
    memory: DispersionMemory,
    /// Fitness of every code of the current step (teams of up to [`MEMO_GENES`] robots).
    memo: Vec<f64>,
    diagnostics: Diagnostics,
}

/// Teams up to this size keep every evaluated code's fitness for the step (8^4 = 4096
/// entries): a GA run evaluates 820 chromosomes, of at most 512 distinct ones for 3 robots.
const MEMO_GENES: usize = 4;

/// One robot's eight candidate moves, read once per step.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    field: f64,
    penalty: f64,
    cell: Cell,
    district: usize,
    to_centre: f64,
}

/// The tables one step's fitness evaluations read.
struct StepTables {
    candidates: Vec<[Candidate; 8]>,
    /// For each pair a < b of working robots (in order), the distance between their
    /// candidate cells for every pair of genes, at `8·d_a + d_b`.
    pair_distances: Vec<[f64; 64]>,
    centre: f64,
    width: f64,
    diagonal: f64,
    /// Whether the working robots' actual cells lie in one district.
    team_together: bool,
}

impl Genetic {
    /// A planner with checked parameters; `seed` fixes its GA and chaos streams.
    pub fn new(params: GeneticParams, seed: u64) -> Result<Self> {
        params.check()?;
        let ga = ChaCha8Rng::seed_from_u64(seed);
        let mut chaos_rng = ga.clone();
        chaos_rng.set_stream(1);
        let chaos = ChaosState::new(&params.ga.chaos, params.ga.population, &mut chaos_rng);
        let memory = DispersionMemory::new(params.fuzzy.as_ref().map_or(1, |f| f.memory));
        Ok(Genetic {
            params,
            streams: GaStreams {
                ga,
                chaos_rng,
                chaos,
            },
            memory,
            memo: Vec::new(),
            diagnostics: Diagnostics::default(),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &GeneticParams {
        &self.params
    }

    /// The centre c and width σ of u1's Gaussian, from the memory as it stands.
    pub fn memory_centre_width(&self) -> (f64, f64) {
        self.memory.centre_width()
    }

    /// The fitness of `code` for the working robots of `obs`, from the step tables (the
    /// fast path [`Genetic::moves`](Policy::moves) uses), with the memory as it stands.
    pub fn fitness(&self, obs: &Observation<'_>, code: u64) -> f64 {
        let tables = self.tables(obs, &obs.working());
        match &self.params.fuzzy {
            Some(f) => fuzzy_fitness(&tables, f, code).0,
            None => plain_fitness(&tables, code),
        }
    }

    fn tables(&self, obs: &Observation<'_>, working: &[usize]) -> StepTables {
        let ws = obs.workspace();
        let districts = self.districts(obs);
        let p0 = ws.centre();
        let candidates: Vec<[Candidate; 8]> = working
            .iter()
            .map(|&i| {
                Dir8::ALL.map(|d| {
                    let cell = obs.robots()[i].step(d);
                    Candidate {
                        field: obs.sense(i, d),
                        penalty: if obs.blocked(cell) {
                            self.params.w1
                        } else {
                            0.0
                        },
                        cell,
                        district: districts.of(&ws, cell),
                        to_centre: cell.distance_to(p0),
                    }
                })
            })
            .collect();
        let (centre, width) = self.memory.centre_width();
        let pair_distances = pair_distances(&candidates);
        StepTables {
            candidates,
            pair_distances,
            centre,
            width,
            diagonal: ws.diagonal(),
            team_together: team_together(obs, districts, working),
        }
    }

    /// The districts u3 counts: FCGA's own split if it sets one, else the scenario's.
    fn districts(&self, obs: &Observation<'_>) -> Districts {
        fuzzy_districts(&self.params, obs)
    }
}

fn fuzzy_districts(params: &GeneticParams, obs: &Observation<'_>) -> Districts {
    params
        .fuzzy
        .as_ref()
        .and_then(|f| f.districts)
        .unwrap_or_else(|| obs.districts())
}

/// Whether the actual cells of the `working` robots lie in one district.
fn team_together(obs: &Observation<'_>, districts: Districts, working: &[usize]) -> bool {
    let ws = obs.workspace();
    let mut of = working.iter().map(|&i| districts.of(&ws, obs.robots()[i]));
    let first = of.next();
    of.all(|d| Some(d) == first)
}

/// Whether the w2·u4 term applies, under `rule`, given the candidate's u3.
fn pull_applies(rule: PullRule, candidate_u3: f64, team_together: bool) -> bool {
    match rule {
        PullRule::Always => true,
        PullRule::CandidateTogether => candidate_u3 == 1.0,
        PullRule::TeamTogether => team_together,
    }
}

fn pair_distances(candidates: &[[Candidate; 8]]) -> Vec<[f64; 64]> {
    let n = candidates.len();
    let mut out = Vec::with_capacity(n * n.saturating_sub(1) / 2);
    for a in 0..n {
        for b in a + 1..n {
            let mut table = [0.0; 64];
            for (k, d) in table.iter_mut().enumerate() {
                *d = candidates[a][k / 8]
                    .cell
                    .distance(candidates[b][k % 8].cell);
            }
            out.push(table);
        }
    }
    out
}

/// PCGA's fitness, eqs. (4)–(6).
fn plain_fitness(t: &StepTables, code: u64) -> f64 {
    t.candidates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let k = &c[((code >> (3 * i)) & 7) as usize];
            k.field - k.penalty
        })
        .sum()
}

/// FCGA's fitness, eq. (18), and its fuzzy terms.
fn fuzzy_fitness(t: &StepTables, f: &FuzzyParams, code: u64) -> (f64, FuzzyTerms) {
    let n = t.candidates.len();
    let mut codes = [0u8; MAX_GENES];
    for (i, c) in codes.iter_mut().enumerate().take(n) {
        *c = ((code >> (3 * i)) & 7) as u8;
    }
    let pick = |i: usize| &t.candidates[i][codes[i] as usize];
    let mut pair_sum = 0.0;
    let mut pair = 0;
    for a in 0..n {
        for b in a + 1..n {
            pair_sum += t.pair_distances[pair][8 * codes[a] as usize + codes[b] as usize];
            pair += 1;
        }
    }
    let delta = if n < 2 {
        0.0
    } else {
        pair_sum / ((n * (n - 1) / 2) as f64) / t.diagonal
    };
    let mut per_district = [0u8; 64];
    let mut most = 0;
    let (mut field, mut penalty, mut to_centre) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let p = pick(i);
        let slot = &mut per_district[p.district.min(63)];
        *slot += 1;
        most = most.max(*slot);
        field += p.field.max(f.field_floor);
        penalty += p.penalty;
        to_centre += p.to_centre;
    }
    let terms = FuzzyTerms {
        u1: fuzzy::u1(delta, t.centre, f.width(t.width), n, f.one_sided_u1),
        u2: fuzzy::u2(&codes[..n], f.circular_u2),
        u3: n as f64 / f64::from(most),
        u4: fuzzy::u4([to_centre]),
    };
    let scale = terms.u1 * terms.u2 * terms.u3;
    let pull = if pull_applies(f.pull, terms.u3, t.team_together) {
        f.w2 * terms.u4
    } else {
        0.0
    };
    let value = if f.penalty_outside {
        scale * field - penalty + n as f64 * pull
    } else {
        scale * (field - penalty) + n as f64 * pull
    };
    (value, terms)
}

impl Policy for Genetic {
    fn name(&self) -> String {
        if self.params.fuzzy.is_some() {
            "FCGA".into()
        } else {
            "PCGA".into()
        }
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        let working = obs.working();
        if working.len() > MAX_GENES {
            return Err(ForageError::InvalidParameter {
                name: "robots",
                value: working.len().to_string(),
                reason: "a chromosome holds at most 21 robots (63 bits)",
            });
        }
        let mut moves = vec![None; obs.num_robots()];
        if working.is_empty() {
            return Ok(moves);
        }
        let here: Vec<Cell> = working.iter().map(|&i| obs.robots()[i]).collect();
        self.memory.push(fuzzy::dispersion(&here, &obs.workspace()));
        let tables = self.tables(obs, &working);
        let fuzzy = self.params.fuzzy.clone();
        let memo = &mut self.memo;
        memo.clear();
        if working.len() <= MEMO_GENES {
            memo.resize(1 << (3 * working.len()), f64::NAN);
        }
        let mut fitness = |code: u64| {
            if let Some(&known) = memo.get(code as usize).filter(|v| !v.is_nan()) {
                return known;
            }
            let value = match &fuzzy {
                Some(f) => fuzzy_fitness(&tables, f, code).0,
                None => plain_fitness(&tables, code),
            };
            if let Some(slot) = memo.get_mut(code as usize) {
                *slot = value;
            }
            value
        };
        let out = evolve(
            &self.params.ga,
            working.len(),
            &mut fitness,
            &mut self.streams,
        );
        self.diagnostics.ga_runs += 1;
        self.diagnostics.chaos_events += out.chaos_events;
        if self.params.record_terms {
            self.diagnostics.chaos_per_step.push(out.chaos_events);
            if let Some(f) = &fuzzy {
                self.diagnostics
                    .fuzzy
                    .push(fuzzy_fitness(&tables, f, out.code).1);
            }
        }
        for (g, &i) in working.iter().enumerate() {
            moves[i] = Some(Dir8::from_code(out.code >> (3 * g)));
        }
        Ok(moves)
    }

    fn diagnostics(&self) -> Diagnostics {
        self.diagnostics.clone()
    }
}

/// The fitness of one chromosome, straight from the equations: the field recomputed from
/// the targets, the fuzzy terms from their formulas (the slow reference the tests compare
/// [`Genetic`]'s tables against).
pub fn reference_fitness(
    params: &GeneticParams,
    obs: &Observation<'_>,
    open_targets: &[Cell],
    memory: (f64, f64),
    code: u64,
) -> f64 {
    let ws = obs.workspace();
    let working = obs.working();
    let field = obs.field_params();
    let cells: Vec<Cell> = working
        .iter()
        .enumerate()
        .map(|(g, &i)| obs.robots()[i].step(Dir8::from_code(code >> (3 * g))))
        .collect();
    let term = |c: Cell| {
        let sensed = if ws.contains(c) {
            field.superposed(open_targets.iter().copied(), c)
        } else {
            0.0
        };
        let sensed = params
            .fuzzy
            .as_ref()
            .map_or(sensed, |f| sensed.max(f.field_floor));
        let o = if obs.blocked(c) { 1.0 } else { 0.0 };
        (sensed, o * params.w1)
    };
    let Some(f) = &params.fuzzy else {
        return cells.iter().map(|&c| term(c).0 - term(c).1).sum();
    };
    let n = cells.len();
    let codes: Vec<u8> = (0..n).map(|g| ((code >> (3 * g)) & 7) as u8).collect();
    let split = fuzzy_districts(params, obs);
    let districts: Vec<usize> = cells.iter().map(|&c| split.of(&ws, c)).collect();
    let delta = fuzzy::dispersion(&cells, &ws);
    let scale = fuzzy::u1(delta, memory.0, f.width(memory.1), n, f.one_sided_u1)
        * fuzzy::u2(&codes, f.circular_u2)
        * fuzzy::u3(&districts, split.count());
    let candidate_u3 = fuzzy::u3(&districts, split.count());
    let here: Vec<usize> = working
        .iter()
        .map(|&i| split.of(&ws, obs.robots()[i]))
        .collect();
    let together = here.iter().all(|&d| d == here[0]);
    let pull = if pull_applies(f.pull, candidate_u3, together) {
        f.w2 * fuzzy::u4(cells.iter().map(|c| c.distance_to(ws.centre())))
    } else {
        0.0
    };
    cells
        .iter()
        .map(|&c| {
            let (sensed, penalty) = term(c);
            if f.penalty_outside {
                scale * sensed - penalty + pull
            } else {
                scale * (sensed - penalty) + pull
            }
        })
        .sum()
}

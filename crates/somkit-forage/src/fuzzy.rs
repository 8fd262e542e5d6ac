//! The four "fuzzy parameters" of FCGA (the paper's eqs. 10–18).
//!
//! They are closed-form scalars, not a rule base. Each is computed per chromosome from the
//! configuration it would produce: the candidate cells p_i and directions d_i of the n
//! working robots.
//!
//! - **u1, dispersion degree** (eqs. 10–14): δ = mean pairwise distance / √(W² + H²);
//!   u1 = exp(−½((δ − c)/σ)²), with the self-adapting centre c = mean and width
//!   σ = ½(max − min) of δ over the last l actual configurations (R9, l = 10).
//!   u1 = 1 while σ < 1e-6 and for one robot (R10). Flag F3 makes it one-sided
//!   (1 when δ ≥ c).
//! - **u2, homodromous degree** (eq. 15): the mean |d_i − d_j| over pairs, on the codes
//!   0..7, divided by h − 1 = 7; 0 when all robots move the same way; 1 for one robot
//!   (R10). Flag F1 uses the circular difference min(|Δ|, 8 − |Δ|)/4 instead.
//! - **u3, district difference** (eq. 16): n / (the most robots in one district), from 1
//!   (all in one district) to min(n, N_d).
//! - **u4, centre pull** (eq. 17): 1 / Σ_i |p_i − p0|, with 1 in place of a sum below 1
//!   (R10).
//!
//! The modified fitness (eq. 18) is f = Σ_i [u1·u2·u3·(I(p_i) − w1·O(p_i)) + w2·u4].
//! Flag F2 moves the obstacle penalty outside the product. Flag F4 adds the w2·u4 term
//! only when the robots are in one district, in one of two readings ([`PullRule`]): the
//! candidate configuration's u3 = 1, or the team's actual configuration (before the move)
//! in one district, as the paper's prose has it ("if the robots *already* stay in the same
//! area, another fuzzy logic needs to be used to make some of them go out this area").

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::grid::{Cell, Districts, Workspace};

/// Parameters of the fuzzy module, with the non-faithful ablation flags F1–F4 (all off by
/// default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FuzzyParams {
    /// w2, the weight of the centre pull (default 100; the paper requires
    /// w1 ≥ m·A_t > w2).
    pub w2: f64,
    /// l, the length of the dispersion memory (default 10, R9: the paper gives no value).
    pub memory: usize,
    /// F1: circular direction difference in u2.
    pub circular_u2: bool,
    /// F2: the obstacle penalty outside the u1·u2·u3 product.
    pub penalty_outside: bool,
    /// F3: one-sided u1 (1 when δ ≥ c).
    pub one_sided_u1: bool,
    /// F4: when the centre pull applies (default always, as eq. 18 is written).
    pub pull: PullRule,
    /// The least sensed density the u1·u2·u3 product scales (default 0, eq. 18 as written):
    /// a candidate cell that senses less counts as sensing this much. Eq. (18) leaves every
    /// chromosome of a team that senses nothing with fitness 0 (or only the centre pull), so
    /// the fuzzy terms, which are meant to spread the team out, decide nothing where no
    /// target is sensed; a positive floor lets them rank such moves.
    pub field_floor: f64,
    /// The least width σ of u1's Gaussian once the memory holds information (default 0,
    /// eq. 13 as written). σ is half the range of the last l dispersions, which a team that
    /// holds its shape shrinks towards 0, and u1 then cancels any move that changes δ at
    /// all: a floor keeps the Gaussian smooth. (While σ < 1e-6, u1 is 1 either way, R10.)
    pub min_width: f64,
    /// The split u3 counts robots in (default `None`: the scenario's districts, 2 × 2 in
    /// every experiment, as the paper's figures label P1–P4). The paper's text requires
    /// N_d ≤ n ("set as from 2 to 9 always"), which its 3-robot experiments with N_d = 4
    /// break; `Some` reads the text instead, e.g. 2 × 1 (N_d = 2) for three robots.
    pub districts: Option<Districts>,
    /// σ below which u1 is 1, the memory holding no information about the dispersion
    /// (default [`SIGMA_GUARD`] = 1e-6, R10). A larger guard also frees a team whose
    /// dispersion has hardly changed over the last l steps.
    pub sigma_guard: f64,
}

/// When the w2·u4 term of eq. (18) is added.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PullRule {
    /// To every chromosome, as eq. (18) is written (default).
    #[default]
    Always,
    /// F4 on the candidate: only to a chromosome whose next configuration has every robot
    /// in one district (u3 = 1). This rewards keeping the team together.
    CandidateTogether,
    /// F4 on the team: to every chromosome while the working robots' actual cells (before
    /// the move) lie in one district, and to none otherwise. The pull then moves a gathered
    /// team towards the centre, where it splits, and cannot hold a split team there.
    TeamTogether,
}

impl Default for FuzzyParams {
    fn default() -> Self {
        FuzzyParams {
            w2: 100.0,
            memory: 10,
            circular_u2: false,
            penalty_outside: false,
            one_sided_u1: false,
            pull: PullRule::Always,
            field_floor: 0.0,
            min_width: 0.0,
            districts: None,
            sigma_guard: SIGMA_GUARD,
        }
    }
}

impl FuzzyParams {
    /// Checks w2 and l.
    pub fn check(&self) -> Result<()> {
        if !(self.w2.is_finite() && self.w2 >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "fuzzy.w2",
                value: self.w2.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        if !(self.field_floor.is_finite() && self.field_floor >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "fuzzy.field_floor",
                value: self.field_floor.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        if !(self.min_width.is_finite() && self.min_width >= 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "fuzzy.min_width",
                value: self.min_width.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        if !(self.sigma_guard.is_finite() && self.sigma_guard >= SIGMA_GUARD) {
            return Err(ForageError::InvalidParameter {
                name: "fuzzy.sigma_guard",
                value: self.sigma_guard.to_string(),
                reason: "must be finite and at least 1e-6",
            });
        }
        if let Some(d) = &self.districts {
            d.check()?;
        }
        if self.memory == 0 {
            return Err(ForageError::InvalidParameter {
                name: "fuzzy.memory",
                value: "0".into(),
                reason: "the dispersion memory must hold at least one step",
            });
        }
        Ok(())
    }

    /// The width u1 uses for the memory's σ: 0 below [`FuzzyParams::sigma_guard`] (u1 is
    /// then 1), and at least [`FuzzyParams::min_width`] otherwise.
    pub fn width(&self, sigma: f64) -> f64 {
        if sigma < self.sigma_guard {
            0.0
        } else {
            sigma.max(self.min_width)
        }
    }
}

/// δ: the mean pairwise distance of the cells over the workspace diagonal (0 for fewer
/// than two cells).
pub fn dispersion(cells: &[Cell], ws: &Workspace) -> f64 {
    let n = cells.len();
    if n < 2 {
        return 0.0;
    }
    let mut sum = 0.0;
    for a in 0..n {
        for b in a + 1..n {
            sum += cells[a].distance(cells[b]);
        }
    }
    sum / ((n * (n - 1) / 2) as f64) / ws.diagonal()
}

/// The self-adapting Gaussian of u1: its centre and width from the last l dispersions.
#[derive(Debug, Clone, PartialEq)]
pub struct DispersionMemory {
    length: usize,
    history: VecDeque<f64>,
}

impl DispersionMemory {
    /// An empty memory of length l.
    pub fn new(length: usize) -> Self {
        DispersionMemory {
            length,
            history: VecDeque::with_capacity(length),
        }
    }

    /// Records the dispersion of the actual configuration at a step.
    pub fn push(&mut self, delta: f64) {
        if self.history.len() == self.length {
            self.history.pop_front();
        }
        self.history.push_back(delta);
    }

    /// (c, σ): the mean and half the range of the recorded dispersions ((0, 0) if empty).
    pub fn centre_width(&self) -> (f64, f64) {
        if self.history.is_empty() {
            return (0.0, 0.0);
        }
        let n = self.history.len() as f64;
        let mean = self.history.iter().sum::<f64>() / n;
        let (lo, hi) = self
            .history
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &d| {
                (lo.min(d), hi.max(d))
            });
        (mean, 0.5 * (hi - lo))
    }
}

/// σ under which u1 is taken as 1 (R10).
pub const SIGMA_GUARD: f64 = 1e-6;

/// u1 for a candidate dispersion δ (eq. 12).
pub fn u1(delta: f64, centre: f64, width: f64, robots: usize, one_sided: bool) -> f64 {
    if robots < 2 || width < SIGMA_GUARD || (one_sided && delta >= centre) {
        return 1.0;
    }
    let z = (delta - centre) / width;
    (-0.5 * z * z).exp()
}

/// u2 for candidate direction codes (eq. 15, or F1's circular form).
pub fn u2(codes: &[u8], circular: bool) -> f64 {
    let n = codes.len();
    if n < 2 {
        return 1.0;
    }
    let mut sum = 0.0;
    for a in 0..n {
        for b in a + 1..n {
            let diff = (i32::from(codes[a]) - i32::from(codes[b])).abs();
            sum += if circular {
                f64::from(diff.min(8 - diff)) / 4.0
            } else {
                f64::from(diff) / 7.0
            };
        }
    }
    sum / ((n * (n - 1) / 2) as f64)
}

/// u3 from the districts of the candidate cells (eq. 16).
pub fn u3(districts: &[usize], count: usize) -> f64 {
    let mut per = [0usize; 64];
    let mut most = 0;
    for &d in districts {
        let slot = &mut per[d.min(count.saturating_sub(1)).min(63)];
        *slot += 1;
        most = most.max(*slot);
    }
    if most == 0 {
        1.0
    } else {
        districts.len() as f64 / most as f64
    }
}

/// u4 from the candidates' distances to the centre (eq. 17).
pub fn u4(distances_to_centre: impl IntoIterator<Item = f64>) -> f64 {
    let sum: f64 = distances_to_centre.into_iter().sum();
    1.0 / sum.max(1.0)
}

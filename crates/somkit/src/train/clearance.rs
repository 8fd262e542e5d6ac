//! Which online pulls may skip the flush (see [`kernels::CLEAR_FLOOR`]).
//!
//! A unit is *clear* when every weight is at least [`kernels::CLEAR_FLOOR`]: its pull then
//! lands on 0 or at least [`kernels::WEIGHT_FLOOR`] whatever the sample, and the flush would
//! change nothing. Data with exact zeros (images, counts) leave weights that decay towards
//! 0 and exact zeros, so for them the notion changes, when it is safe: with non-negative
//! data, a non-negative codebook and steps in [0, 1] every weight stays non-negative and no
//! difference cancels, so a step s ≤ 1/2 keeps at least 0.49 of a weight (from
//! a least non-zero weight m with m·(1 − s)(1 − 2⁻²¹) ≥ floor it stays above the floor),
//! and a weight of +0 becomes s·x, which is 0 or at least the floor once s·x_min is (x_min
//! the least positive value of the data). In that case the pass tracks each unit's least
//! non-zero weight m, and a pull by s ≤ 1/2 skips the flush when both hold.

use crate::data::Samples;
use crate::kernels;
use crate::neighbourhood::Kernel;
use crate::som::Som;

/// Per unit its least weight as tracked, and what that allows.
pub(super) struct Clearance {
    /// Per unit: its least weight after its last pull (with zeros: least non-zero one), or
    /// 0 until the tracked pass has seen it.
    pub units: Vec<f32>,
    /// What clear means and which steps a clear unit may skip the flush for.
    pub rule: Rule,
}

/// What clear means.
#[derive(Debug, Clone, Copy)]
pub(super) struct Rule {
    /// Clear units may hold +0 (non-negative data, weights and steps).
    pub zeros: bool,
    /// The least positive data value, as f64 (with `zeros`).
    least_value: f64,
}

impl Rule {
    /// Whether a pull by `s` of a unit whose least weight is `least` may skip the flush.
    #[inline]
    pub(super) fn allows(&self, s: f32, least: f32) -> bool {
        let floor = kernels::WEIGHT_FLOOR as f64;
        if !self.zeros {
            return least >= kernels::CLEAR_FLOOR;
        }
        // The product of two f32 values is exact in f64; the margin 2⁻²¹ covers rounding.
        let (s, least) = (s as f64, least as f64);
        s <= 0.5
            && s * self.least_value >= floor
            && least * (1.0 - s) * (1.0 - 2f64.powi(-21)) >= floor
    }
}

impl Clearance {
    /// No unit clear yet; `zeros` when the data hold an exact 0 and everything that keeps
    /// the weights non-negative holds.
    pub(super) fn new(data: &Samples, som: &Som, kernel: Kernel) -> Self {
        let codebook = som.codebook();
        let non_negative = |v: &f32| *v >= 0.0 && v.is_sign_positive();
        let steps_non_negative =
            matches!(kernel, Kernel::Gaussian | Kernel::Bubble | Kernel::Triangle);
        let signs = data.signs();
        let zeros = steps_non_negative
            && data.missing_rows().is_empty()
            && codebook.iter().all(non_negative)
            && signs.non_negative
            && signs.any_zero;
        let least = signs.least_positive;
        Clearance {
            units: vec![0.0; som.units()],
            rule: Rule {
                zeros,
                least_value: least as f64,
            },
        }
    }

    /// Before a step at learning rate `alpha`: outside [0, 1] a weight could turn negative,
    /// so a clear unit may no longer hold zeros (for the rest of the run).
    pub(super) fn step(&mut self, alpha: f64) {
        if self.rule.zeros && !(0.0..=1.0).contains(&alpha) {
            self.rule.zeros = false;
            self.reset();
        }
    }

    /// No unit is known clear (after a pull that did not track it).
    pub(super) fn reset(&mut self) {
        self.units.fill(0.0);
    }
}

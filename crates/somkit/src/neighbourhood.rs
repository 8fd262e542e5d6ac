//! Neighbourhood functions h(d, σ): how strongly a unit at grid distance d from the
//! winner is pulled towards a sample.
//!
//! ```
//! use somkit::{Kernel, Neighbourhood};
//! let h = Neighbourhood::new(Kernel::Gaussian);
//! assert_eq!(h.weight(0.0, 2.0), 1.0);
//! assert!((h.weight(2.0, 2.0) - (-0.5f64).exp()).abs() < 1e-12);
//! // A cut-off at 3σ gives the gaussian a finite support.
//! let cut = h.with_cutoff(3.0).unwrap();
//! assert_eq!(cut.weight(6.5, 2.0), 0.0);
//! assert_eq!(cut.support_radius(2.0), 6.0);
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{Result, SomError};

/// The shape of a neighbourhood function.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Kernel {
    /// exp(−d² / (2σ²)).
    Gaussian,
    /// 1 when d ≤ σ, else 0.
    Bubble,
    /// (1 − d²/σ²) · exp(−d² / (2σ²)); negative beyond σ (units are pushed away).
    MexicanHat,
    /// max(0, 1 − d/σ).
    Triangle,
}

/// A kernel with an optional cut-off radius, expressed in multiples of σ.
///
/// Beyond the cut-off the weight is exactly 0, so an update touches only the units inside
/// [`Neighbourhood::support_radius`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Neighbourhood {
    kernel: Kernel,
    cutoff_sigmas: Option<f64>,
}

impl Neighbourhood {
    /// A neighbourhood with no cut-off beyond the kernel's own support.
    pub fn new(kernel: Kernel) -> Self {
        Neighbourhood {
            kernel,
            cutoff_sigmas: None,
        }
    }

    /// The same kernel, zero beyond `sigmas · σ`. `sigmas` must be finite and positive.
    pub fn with_cutoff(self, sigmas: f64) -> Result<Self> {
        if !(sigmas.is_finite() && sigmas > 0.0) {
            return Err(SomError::param(
                "neighbourhood cut-off",
                sigmas,
                "must be a finite number of sigmas > 0",
            ));
        }
        Ok(Neighbourhood {
            cutoff_sigmas: Some(sigmas),
            ..self
        })
    }

    /// The kernel shape.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// The cut-off in multiples of σ, if any.
    pub fn cutoff(&self) -> Option<f64> {
        self.cutoff_sigmas
    }

    /// The grid distance beyond which the weight is zero (may be infinite).
    pub fn support_radius(&self, sigma: f64) -> f64 {
        let natural = match self.kernel {
            Kernel::Bubble | Kernel::Triangle => sigma,
            Kernel::Gaussian | Kernel::MexicanHat => f64::INFINITY,
        };
        match self.cutoff_sigmas {
            Some(c) => natural.min(c * sigma),
            None => natural,
        }
    }

    /// h(d, σ) for a grid distance `d`.
    pub fn weight(&self, d: f64, sigma: f64) -> f64 {
        self.weight_sq(d * d, sigma)
    }

    /// h for a squared grid distance `d2` (saves a square root in hot loops).
    pub fn weight_sq(&self, d2: f64, sigma: f64) -> f64 {
        if let Some(c) = self.cutoff_sigmas {
            let r = c * sigma;
            if d2 > r * r {
                return 0.0;
            }
        }
        let s2 = sigma * sigma;
        match self.kernel {
            Kernel::Gaussian => gaussian(d2 / (2.0 * s2)),
            Kernel::Bubble => {
                if d2 <= s2 {
                    1.0
                } else {
                    0.0
                }
            }
            Kernel::MexicanHat => (1.0 - d2 / s2) * gaussian(d2 / (2.0 * s2)),
            Kernel::Triangle => (1.0 - d2.sqrt() / sigma).max(0.0),
        }
    }
}

/// Gaussian exponents beyond this (weights below 2⁻³⁰⁰, about 5·10⁻⁹¹) give exactly 0.
///
/// Products of two such weights and of any f32 value are then normal f64 numbers, so no
/// caller computes with subnormal numbers; e⁻ˣ itself would be subnormal from x ≈ 708.
pub(crate) const MAX_EXPONENT: f64 = 207.944_154_167_983_6; // 300 · ln 2

/// e⁻ˣ for x ≥ 0, and 0 beyond [`MAX_EXPONENT`].
#[inline]
pub(crate) fn gaussian(x: f64) -> f64 {
    if x > MAX_EXPONENT {
        0.0
    } else {
        (-x).exp()
    }
}

/// Neighbourhood weights for one σ, looked up by squared grid distance.
///
/// On every grid of the library 4·d² is an integer (rectangular: dr² + dc²; hexagonal:
/// ¾·dr² + dc² with dc a multiple of ½), so a table indexed by 4·d² replaces an `exp` per
/// unit with a load. Very large maps, whose table would be too big, evaluate directly.
#[derive(Debug, Clone)]
pub(crate) struct WeightTable {
    neighbourhood: Neighbourhood,
    sigma: f64,
    table: Vec<f64>,
}

/// Largest table kept (entries).
const MAX_TABLE: usize = 1 << 20;

impl WeightTable {
    /// Weights for every squared distance up to `max_d2`.
    pub(crate) fn new(neighbourhood: Neighbourhood, sigma: f64, max_d2: f64) -> Self {
        let len = (4.0 * max_d2).round() + 1.0;
        let table = if len <= MAX_TABLE as f64 {
            (0..len as usize)
                .map(|q| neighbourhood.weight_sq(q as f64 / 4.0, sigma))
                .collect()
        } else {
            Vec::new()
        };
        WeightTable {
            neighbourhood,
            sigma,
            table,
        }
    }

    /// h for squared grid distance `d2`.
    #[inline]
    pub(crate) fn weight_sq(&self, d2: f64) -> f64 {
        match self.table.get((4.0 * d2).round() as usize) {
            Some(&h) => h,
            None => self.neighbourhood.weight_sq(d2, self.sigma),
        }
    }
}

impl Default for Neighbourhood {
    /// A gaussian without cut-off.
    fn default() -> Self {
        Neighbourhood::new(Kernel::Gaussian)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_by_hand() {
        let s = 2.0;
        let g = Neighbourhood::new(Kernel::Gaussian);
        assert!((g.weight(1.0, s) - (-1.0f64 / 8.0).exp()).abs() < 1e-15);
        let b = Neighbourhood::new(Kernel::Bubble);
        assert_eq!(b.weight(2.0, s), 1.0);
        assert_eq!(b.weight(2.01, s), 0.0);
        let m = Neighbourhood::new(Kernel::MexicanHat);
        assert_eq!(m.weight(2.0, s), 0.0);
        assert!(m.weight(3.0, s) < 0.0);
        let t = Neighbourhood::new(Kernel::Triangle);
        assert_eq!(t.weight(1.0, s), 0.5);
        assert_eq!(t.weight(3.0, s), 0.0);
    }

    #[test]
    fn weight_is_zero_outside_support() {
        for k in [
            Kernel::Gaussian,
            Kernel::Bubble,
            Kernel::MexicanHat,
            Kernel::Triangle,
        ] {
            let h = Neighbourhood::new(k).with_cutoff(2.5).unwrap();
            let r = h.support_radius(1.5);
            assert_eq!(h.weight(r + 1e-9, 1.5), 0.0, "{k:?}");
            assert!(r <= 2.5 * 1.5);
        }
    }

    #[test]
    fn table_matches_direct_evaluation() {
        let h = Neighbourhood::new(Kernel::MexicanHat);
        let t = WeightTable::new(h, 1.7, 50.0);
        for q in 0..200 {
            let d2 = q as f64 / 4.0;
            assert_eq!(t.weight_sq(d2), h.weight_sq(d2, 1.7));
        }
    }

    #[test]
    fn far_gaussian_weights_are_exactly_zero_not_subnormal() {
        let g = Neighbourhood::new(Kernel::Gaussian);
        let m = Neighbourhood::new(Kernel::MexicanHat);
        for d in [19.0, 20.0, 20.4, 20.5, 30.0, 40.0, 1e3] {
            for h in [g.weight(d, 1.0), m.weight(d, 1.0)] {
                assert!(h == 0.0 || h.is_normal(), "{d}: {h}");
            }
        }
        assert!(g.weight(20.3, 1.0) > 0.0);
        assert_eq!(g.weight(20.4, 1.0), 0.0);
    }

    #[test]
    fn bad_cutoff_is_refused() {
        let h = Neighbourhood::new(Kernel::Gaussian);
        assert!(h.with_cutoff(0.0).is_err());
        assert!(h.with_cutoff(f64::NAN).is_err());
    }
}

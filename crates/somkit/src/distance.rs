//! Distances between a sample and a codebook vector.
//!
//! ```
//! use somkit::VectorDistance;
//! let (a, b) = ([0.0, 0.0], [3.0, -4.0]);
//! assert_eq!(VectorDistance::Euclidean.distance(&a, &b), 5.0);
//! assert_eq!(VectorDistance::Manhattan.distance(&a, &b), 7.0);
//! assert_eq!(VectorDistance::Chebyshev.distance(&a, &b), 4.0);
//! ```

use serde::{Deserialize, Serialize};

use crate::kernels;

/// How far a sample is from a codebook vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum VectorDistance {
    /// √Σ(aᵢ − bᵢ)² (the default).
    #[default]
    Euclidean,
    /// Σ|aᵢ − bᵢ|.
    Manhattan,
    /// max |aᵢ − bᵢ|.
    Chebyshev,
    /// 1 − a·b / (‖a‖‖b‖); 1 when either vector is zero.
    Cosine,
}

impl VectorDistance {
    /// The distance between `a` and `b` (same length).
    pub fn distance(&self, a: &[f32], b: &[f32]) -> f64 {
        self.distance_from_score(self.score(a, b))
    }

    /// A value that orders like the distance and is cheaper to compute: the squared
    /// distance for euclidean, the distance itself otherwise.
    pub(crate) fn score(&self, a: &[f32], b: &[f32]) -> f32 {
        match self {
            VectorDistance::Euclidean => kernels::squared_distance(a, b),
            VectorDistance::Manhattan => a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum(),
            VectorDistance::Chebyshev => a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f32::max),
            VectorDistance::Cosine => {
                let ab = kernels::dot(a, b);
                let aa = kernels::dot(a, a);
                let bb = kernels::dot(b, b);
                cosine_from_parts(ab, aa, bb)
            }
        }
    }

    /// The score of a sample `x` whose NaN components are missing: they are skipped and the
    /// sum is rescaled by D/(D − missing) (euclidean on the squared sum, manhattan on the
    /// sum); chebyshev takes the maximum over the observed components and cosine uses only
    /// the observed components, so neither needs rescaling.
    pub(crate) fn score_with_missing(&self, x: &[f32], w: &[f32]) -> f32 {
        let observed = x.iter().filter(|v| !v.is_nan()).count();
        let scale = x.len() as f32 / observed.max(1) as f32;
        let pairs = || x.iter().zip(w).filter(|(a, _)| !a.is_nan());
        match self {
            VectorDistance::Euclidean => {
                pairs().map(|(a, b)| (a - b) * (a - b)).sum::<f32>() * scale
            }
            VectorDistance::Manhattan => pairs().map(|(a, b)| (a - b).abs()).sum::<f32>() * scale,
            VectorDistance::Chebyshev => pairs().map(|(a, b)| (a - b).abs()).fold(0.0, f32::max),
            VectorDistance::Cosine => {
                let (mut ab, mut aa, mut bb) = (0f32, 0f32, 0f32);
                for (a, b) in pairs() {
                    ab += a * b;
                    aa += a * a;
                    bb += b * b;
                }
                cosine_from_parts(ab, aa, bb)
            }
        }
    }

    /// Turns a score back into a distance.
    pub(crate) fn distance_from_score(&self, score: f32) -> f64 {
        match self {
            VectorDistance::Euclidean => (score.max(0.0) as f64).sqrt(),
            _ => score as f64,
        }
    }
}

fn cosine_from_parts(ab: f32, aa: f32, bb: f32) -> f32 {
    if aa <= 0.0 || bb <= 0.0 {
        1.0
    } else {
        1.0 - ab / (aa.sqrt() * bb.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_by_hand() {
        let a = [1.0, 2.0, 3.0];
        let b = [2.0, 0.0, 3.0];
        assert!((VectorDistance::Euclidean.distance(&a, &b) - 5f64.sqrt()).abs() < 1e-6);
        assert_eq!(VectorDistance::Manhattan.distance(&a, &b), 3.0);
        assert_eq!(
            VectorDistance::Chebyshev.distance(&[0.0, 0.0], &[-3.0, 1.0]),
            3.0
        );
        assert!(VectorDistance::Cosine.distance(&[1.0, 0.0], &[0.0, 1.0]) - 1.0 < 1e-6);
        assert!(
            VectorDistance::Cosine
                .distance(&[1.0, 1.0], &[2.0, 2.0])
                .abs()
                < 1e-6
        );
        assert_eq!(
            VectorDistance::Cosine.distance(&[0.0, 0.0], &[2.0, 2.0]),
            1.0
        );
    }

    #[test]
    fn missing_components_are_skipped_and_rescaled() {
        let x = [1.0, f32::NAN, 3.0, f32::NAN];
        let w = [0.0, 100.0, 1.0, -7.0];
        // observed squared sum 1 + 4 = 5, rescaled by 4/2
        assert_eq!(VectorDistance::Euclidean.score_with_missing(&x, &w), 10.0);
        assert_eq!(VectorDistance::Manhattan.score_with_missing(&x, &w), 6.0);
        assert_eq!(VectorDistance::Chebyshev.score_with_missing(&x, &w), 2.0);
    }
}

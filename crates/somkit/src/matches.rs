//! The best and second-best units of every sample, found once and shared by the measures
//! that need them.

use crate::bmu::{search, BestTwo, Bmu};
use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::error::{Result, SomError};
use crate::som::Som;

/// The best and second-best units of every sample of a data set on one map, from one
/// search ([`Som::best_matches`]). Measures that need them take them as an argument
/// ([`Som::quality_from`], [`Som::combined_error_from`], [`Som::distortion_from`],
/// [`BestMatches::bmus`]), and so does a batch epoch
/// ([`crate::Trainer::train_epochs_matched`]), so that several uses of the same map on
/// the same data share one search, the costly part of each. They remember fingerprints
/// of the data and the codebook: given with other data or after the codebook changed,
/// they are refused with [`SomError::MatchesMismatch`].
///
/// ```
/// use somkit::{Grid, Samples, Som};
/// let som = Som::new(Grid::line(3)?, 1, vec![0.0, 1.0, 2.0])?;
/// let data = Samples::new(&[0.1, 1.9], 1)?;
/// let matches = som.best_matches(&data)?;
/// assert_eq!(matches.bmus().iter().map(|b| b.unit).collect::<Vec<_>>(), [0, 2]);
/// assert_eq!(som.quality_from(&data, &matches)?, som.quality(&data)?);
/// # Ok::<(), somkit::SomError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BestMatches {
    pub(crate) pairs: Vec<BestTwo>,
    units: usize,
    metric: VectorDistance,
    /// [`fingerprint`] of the data's values.
    data: u64,
    /// [`fingerprint`] of the codebook searched.
    codebook: u64,
}

impl BestMatches {
    /// Samples matched.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether no sample was matched.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Sample `i`'s best unit and second-best unit (the same unit on a one-unit map).
    pub fn units_of(&self, i: usize) -> (usize, usize) {
        let b = &self.pairs[i];
        (b.first as usize, b.second as usize)
    }

    /// The best-matching unit and its distance for every sample.
    pub fn bmus(&self) -> Vec<Bmu> {
        self.pairs
            .iter()
            .map(|b| Bmu {
                unit: b.first as usize,
                distance: self.metric.distance_from_score(b.first_score),
            })
            .collect()
    }
}

impl Som {
    /// The best and second-best units of every sample, for the measures that take
    /// [`BestMatches`].
    pub fn best_matches(&self, data: &Samples) -> Result<BestMatches> {
        self.check_dim(data)?;
        Ok(BestMatches {
            pairs: search(data, self.codebook_ref(), self.distance()),
            units: self.units(),
            metric: self.distance(),
            data: data.fingerprint(),
            codebook: fingerprint(self.codebook()),
        })
    }

    /// An error unless `matches` are this map's on `data` as they are now: as many samples
    /// and units, the same distance, the same values and weights.
    pub(crate) fn check_matches(&self, data: &Samples, matches: &BestMatches) -> Result<()> {
        self.check_dim(data)?;
        let reason = if matches.len() != data.len() {
            format!("found for {} samples, given {}", matches.len(), data.len())
        } else if matches.units != self.units() {
            format!(
                "found on {} units, the map has {}",
                matches.units,
                self.units()
            )
        } else if matches.metric != self.distance() {
            "found with another distance".to_string()
        } else if matches.data != data.fingerprint() {
            "found for other values".to_string()
        } else if matches.codebook != fingerprint(self.codebook()) {
            "the codebook changed since they were found".to_string()
        } else {
            return Ok(());
        };
        Err(SomError::MatchesMismatch { reason })
    }
}

/// A 64-bit fingerprint of `values`' bits (four independent multiply–rotate lanes, then
/// mixed): equal values give equal fingerprints; a change is missed with odds of about
/// 2⁻⁶⁴. It reads the values once, far less work than the search it guards (and a data
/// set's is kept with its [`Samples`]).
pub(crate) fn fingerprint(values: &[f32]) -> u64 {
    const K: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut lanes = [1u64, 2, 3, 4];
    let mut chunks = values.chunks_exact(8);
    for c in &mut chunks {
        for (j, lane) in lanes.iter_mut().enumerate() {
            let v = (c[2 * j].to_bits() as u64) | ((c[2 * j + 1].to_bits() as u64) << 32);
            *lane = (*lane ^ v).wrapping_mul(K).rotate_left(29);
        }
    }
    let mut h = values.len() as u64;
    for v in chunks.remainder() {
        h = (h ^ v.to_bits() as u64).wrapping_mul(K).rotate_left(29);
    }
    for lane in lanes {
        h = (h ^ lane).wrapping_mul(K).rotate_left(31);
    }
    h ^ (h >> 32)
}

#[cfg(test)]
mod tests {
    use crate::{Grid, Samples, Som, SomError};

    fn map_and_data() -> (Som, Vec<f32>) {
        let grid = Grid::rectangular(3, 4).unwrap();
        let codebook: Vec<f32> = (0..24).map(|i| ((i * 7) % 11) as f32 / 3.0).collect();
        let values: Vec<f32> = (0..60).map(|i| ((i * 5) % 13) as f32 / 4.0).collect();
        (Som::new(grid, 2, codebook).unwrap(), values)
    }

    #[test]
    fn shared_matches_give_the_same_measures() {
        let (som, values) = map_and_data();
        let data = Samples::new(&values, 2).unwrap();
        let matches = som.best_matches(&data).unwrap();
        assert_eq!(matches.len(), 30);
        assert_eq!(matches.bmus(), som.bmus(&data).unwrap());
        assert_eq!(
            som.quality_from(&data, &matches).unwrap(),
            som.quality(&data).unwrap()
        );
        assert_eq!(
            som.combined_error_from(&data, &matches).unwrap(),
            som.combined_error(&data).unwrap()
        );
        for i in 0..data.len() {
            let (first, second) = matches.units_of(i);
            let x = data.row(i);
            let d = |k: usize| {
                let w = som.weights(k);
                (x[0] - w[0]).powi(2) + (x[1] - w[1]).powi(2)
            };
            assert!(first != second);
            assert!((0..som.units()).all(|k| d(first) <= d(k)));
            assert!((0..som.units())
                .filter(|&k| k != first)
                .all(|k| d(second) <= d(k)));
        }
    }

    #[test]
    fn matches_of_other_data_or_another_map_are_refused() {
        let (som, values) = map_and_data();
        let data = Samples::new(&values, 2).unwrap();
        let reason = |e: SomError| match e {
            SomError::MatchesMismatch { reason } => reason,
            other => panic!("{other:?}"),
        };
        let fewer = Samples::new(&values[..40], 2).unwrap();
        let matches = som.best_matches(&fewer).unwrap();
        let e = som.quality_from(&data, &matches).unwrap_err();
        assert_eq!(reason(e), "found for 20 samples, given 30");
        let e = som.combined_error_from(&data, &matches).unwrap_err();
        assert_eq!(reason(e), "found for 20 samples, given 30");
        let small = Som::new(Grid::line(2).unwrap(), 2, vec![0.0; 4]).unwrap();
        let theirs = small.best_matches(&data).unwrap();
        let e = som.quality_from(&data, &theirs).unwrap_err();
        assert_eq!(reason(e), "found on 2 units, the map has 12");
        // Same shape, one value changed.
        let mut changed = values.clone();
        changed[17] += 0.5;
        let other = Samples::new(&changed, 2).unwrap();
        let e = som.quality_from(&other, &som.best_matches(&data).unwrap());
        assert_eq!(reason(e.unwrap_err()), "found for other values");
        // Same shape, one weight changed.
        let mut moved = som.codebook().to_vec();
        moved[5] = -moved[5] - 1.0;
        let moved = Som::new(*som.grid(), 2, moved).unwrap();
        let e = moved.quality_from(&data, &som.best_matches(&data).unwrap());
        assert_eq!(
            reason(e.unwrap_err()),
            "the codebook changed since they were found"
        );
    }

    #[test]
    fn fingerprints_tell_values_apart() {
        use super::fingerprint;
        let a: Vec<f32> = (0..103).map(|i| i as f32).collect();
        assert_eq!(fingerprint(&a), fingerprint(&a.clone()));
        for i in [0, 7, 8, 99, 102] {
            let mut b = a.clone();
            b[i] = -b[i] - 0.5;
            assert_ne!(fingerprint(&a), fingerprint(&b), "changed at {i}");
        }
        assert_ne!(fingerprint(&a[..102]), fingerprint(&a));
        assert_ne!(fingerprint(&[0.0]), fingerprint(&[-0.0]));
    }
}

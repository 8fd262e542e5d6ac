//! The best and second-best units of every sample, found once and shared by the measures
//! that need them.

use crate::bmu::{search, BestTwo, Bmu};
use crate::data::Samples;
use crate::distance::VectorDistance;
use crate::error::{Result, SomError};
use crate::som::Som;

/// The best and second-best units of every sample of a data set on one map, from one
/// search ([`Som::best_matches`]). Measures that need them take them as an argument
/// ([`Som::quality_from`], [`Som::combined_error_from`], [`BestMatches::bmus`]), so that
/// several measures of the same map on the same data share one search, the costly part
/// of each.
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
        })
    }

    /// An error unless `matches` could be this map's on `data`: as many samples, as many
    /// units, the same distance.
    pub(crate) fn check_matches(&self, data: &Samples, matches: &BestMatches) -> Result<()> {
        self.check_dim(data)?;
        if matches.len() != data.len()
            || matches.units != self.units()
            || matches.metric != self.distance()
        {
            return Err(SomError::MatchesMismatch {
                matched_samples: matches.len(),
                matched_units: matches.units,
                samples: data.len(),
                units: self.units(),
            });
        }
        Ok(())
    }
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
        let fewer = Samples::new(&values[..40], 2).unwrap();
        let matches = som.best_matches(&fewer).unwrap();
        let expected = SomError::MatchesMismatch {
            matched_samples: 20,
            matched_units: 12,
            samples: 30,
            units: 12,
        };
        assert_eq!(som.quality_from(&data, &matches).unwrap_err(), expected);
        assert_eq!(
            som.combined_error_from(&data, &matches).unwrap_err(),
            expected
        );
        let small = Som::new(Grid::line(2).unwrap(), 2, vec![0.0; 4]).unwrap();
        let theirs = small.best_matches(&data).unwrap();
        assert!(matches!(
            som.quality_from(&data, &theirs).unwrap_err(),
            SomError::MatchesMismatch {
                matched_units: 2,
                units: 12,
                ..
            }
        ));
    }
}

//! The neighbourhood measures on a data set of any size: the two rank measures compare all
//! pairs of samples (O(N²·D)), so above a size they are taken on a seeded random subset,
//! and k is lowered to what a small data set allows. What was used is part of the result.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::data::{MissingPolicy, Samples};
use crate::error::{Result, SomError};
use crate::matches::BestMatches;
use crate::metrics::Quality;
use crate::preservation::TopologyQuality;
use crate::som::Som;

/// How the neighbourhood measures are taken: k, and the largest number of samples the
/// rank measures compare pairwise.
///
/// ```
/// use somkit::TopologySettings;
/// let s = TopologySettings::default();
/// assert_eq!((s.neighbours, s.max_samples, s.seed), (10, 2000, 0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TopologySettings {
    /// Neighbours k of trustworthiness and neighbourhood preservation; lowered to
    /// `(samples − 1) / 2` when the data (or its subset) is smaller than `2k + 1`.
    pub neighbours: usize,
    /// Above this many samples the rank measures use a seeded random subset of this size.
    pub max_samples: usize,
    /// Seed of that subset.
    pub seed: u64,
}

impl Default for TopologySettings {
    fn default() -> Self {
        TopologySettings {
            neighbours: 10,
            max_samples: 2000,
            seed: 0,
        }
    }
}

/// Trustworthiness and neighbourhood preservation, and what they were measured on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RankMeasures {
    /// Trustworthiness (1 is best).
    pub trustworthiness: f64,
    /// Neighbourhood preservation (1 is best).
    pub neighbourhood_preservation: f64,
    /// The k used.
    pub neighbours: usize,
    /// The samples compared: all of them, or the subset's size.
    pub samples: usize,
}

impl TopologySettings {
    fn check(&self) -> Result<()> {
        if self.neighbours == 0 {
            return Err(SomError::param("neighbours (k)", 0, "must be at least 1"));
        }
        if self.max_samples < 3 {
            return Err(SomError::param(
                "max samples",
                self.max_samples,
                "the rank measures need at least 3 samples",
            ));
        }
        Ok(())
    }
}

impl Som {
    /// Trustworthiness and neighbourhood preservation under `settings`: on every sample up
    /// to `max_samples`, above it on a seeded random subset of that size (the same seed
    /// gives the same subset), with k lowered to what the sample count allows.
    ///
    /// ```
    /// use somkit::{Grid, Samples, Som, TopologySettings};
    /// let som = Som::new(Grid::line(4)?, 1, vec![0.0, 1.0, 2.0, 3.0])?;
    /// let values: Vec<f32> = (0..40).map(|i| i as f32 / 13.0).collect();
    /// let data = Samples::new(&values, 1)?;
    /// let settings = TopologySettings { neighbours: 5, max_samples: 20, seed: 3 };
    /// let r = som.rank_measures(&data, &settings)?;
    /// assert_eq!((r.neighbours, r.samples), (5, 20));
    /// // An ordered map of ordered data; ties among the samples that share a unit keep
    /// // the ranks from agreeing exactly (0.87 here).
    /// assert!(r.trustworthiness > 0.8 && r.trustworthiness <= 1.0);
    /// # Ok::<(), somkit::SomError>(())
    /// ```
    pub fn rank_measures(
        &self,
        data: &Samples,
        settings: &TopologySettings,
    ) -> Result<RankMeasures> {
        settings.check()?;
        self.check_dim(data)?;
        let n = data.len().min(settings.max_samples);
        let k = settings.neighbours.min(n.saturating_sub(1) / 2).max(1);
        let (trustworthiness, neighbourhood_preservation) = if n == data.len() {
            self.trust_and_preservation(data, k)?
        } else {
            let values = subset(data, n, settings.seed);
            let policy = if data.has_missing() {
                MissingPolicy::Skip
            } else {
                MissingPolicy::Reject
            };
            let picked = Samples::checked(&values, data.dim(), policy)?;
            self.trust_and_preservation(&picked, k)?
        };
        Ok(RankMeasures {
            trustworthiness,
            neighbourhood_preservation,
            neighbours: k,
            samples: n,
        })
    }

    /// The topographic product, the rank measures under `settings` and the combined error
    /// (on all of `data`).
    pub fn topology_quality_with(
        &self,
        data: &Samples,
        settings: &TopologySettings,
    ) -> Result<TopologyQuality> {
        self.topology_quality_from(data, settings, &self.best_matches(data)?)
    }

    /// [`Som::topology_quality_with`], the combined error from best matches already found
    /// on `data`.
    pub fn topology_quality_from(
        &self,
        data: &Samples,
        settings: &TopologySettings,
        matches: &BestMatches,
    ) -> Result<TopologyQuality> {
        let ranks = self.rank_measures(data, settings)?;
        Ok(TopologyQuality {
            topographic_product: self.topographic_product()?,
            trustworthiness: ranks.trustworthiness,
            neighbourhood_preservation: ranks.neighbourhood_preservation,
            neighbours: ranks.neighbours,
            samples: ranks.samples,
            combined_error: self.combined_error_from(data, matches)?,
        })
    }

    /// [`Som::quality`] with [`Quality::topology`] filled in under `settings`; an error
    /// when a measure is undefined (one unit, two units with the same codebook vector,
    /// samples with missing values, fewer than 3 samples).
    ///
    /// ```
    /// use somkit::{Grid, Samples, Som, TopologySettings};
    /// let som = Som::new(Grid::line(3)?, 1, vec![0.0, 1.0, 2.0])?;
    /// let values: Vec<f32> = (0..30).map(|i| i as f32 / 15.0).collect();
    /// let q = som.quality_with_topology(&Samples::new(&values, 1)?, &TopologySettings::default())?;
    /// let t = q.topology.unwrap();
    /// assert_eq!((t.neighbours, t.samples), (10, 30));
    /// assert!(t.combined_error >= q.quantization_error);
    /// # Ok::<(), somkit::SomError>(())
    /// ```
    pub fn quality_with_topology(
        &self,
        data: &Samples,
        settings: &TopologySettings,
    ) -> Result<Quality> {
        let matches = self.best_matches(data)?;
        let topology = self.topology_quality_from(data, settings, &matches)?;
        Ok(Quality {
            topology: Some(topology),
            ..self.quality_from(data, &matches)?
        })
    }
}

/// The values of `m` of the samples, drawn without replacement by `seed`, in row order.
fn subset(data: &Samples, m: usize, seed: u64) -> Vec<f32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut rows = rand::seq::index::sample(&mut rng, data.len(), m).into_vec();
    rows.sort_unstable();
    rows.iter()
        .flat_map(|&i| data.row(i).iter().copied())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;

    fn line_map() -> Som {
        Som::new(Grid::line(5).unwrap(), 1, vec![0.0, 1.0, 2.0, 3.0, 4.0]).unwrap()
    }

    fn values(n: usize) -> Vec<f32> {
        (0..n).map(|i| ((i * 37) % 101) as f32 / 25.0).collect()
    }

    #[test]
    fn small_data_is_measured_whole_with_k_lowered() {
        let som = line_map();
        let v = values(9);
        let data = Samples::new(&v, 1).unwrap();
        let r = som
            .rank_measures(&data, &TopologySettings::default())
            .unwrap();
        assert_eq!((r.neighbours, r.samples), (4, 9));
        let (t, p) = som.trust_and_preservation(&data, 4).unwrap();
        assert_eq!((r.trustworthiness, r.neighbourhood_preservation), (t, p));
    }

    #[test]
    fn large_data_is_measured_on_the_seeded_subset() {
        let som = line_map();
        let v = values(300);
        let data = Samples::new(&v, 1).unwrap();
        let settings = TopologySettings {
            neighbours: 5,
            max_samples: 50,
            seed: 7,
        };
        let r = som.rank_measures(&data, &settings).unwrap();
        assert_eq!((r.neighbours, r.samples), (5, 50));
        // The same rows by hand: the subset is the seeded sample, in row order.
        let picked = subset(&data, 50, 7);
        assert_eq!(picked.len(), 50);
        let again = som.rank_measures(&data, &settings).unwrap();
        assert_eq!(r, again);
        let (t, p) = som
            .trust_and_preservation(&Samples::new(&picked, 1).unwrap(), 5)
            .unwrap();
        assert_eq!((r.trustworthiness, r.neighbourhood_preservation), (t, p));
    }

    #[test]
    fn quality_with_topology_keeps_the_plain_measures() {
        let som = line_map();
        let v = values(60);
        let data = Samples::new(&v, 1).unwrap();
        let settings = TopologySettings::default();
        let q = som.quality_with_topology(&data, &settings).unwrap();
        let plain = som.quality(&data).unwrap();
        assert_eq!(q.quantization_error, plain.quantization_error);
        assert_eq!(plain.topology, None);
        let t = q.topology.unwrap();
        assert_eq!(t.topographic_product, som.topographic_product().unwrap());
        assert_eq!(t.combined_error, som.combined_error(&data).unwrap());
        assert_eq!(t.trustworthiness, som.trustworthiness(&data, 10).unwrap());
    }

    #[test]
    fn bad_settings_and_undefined_measures_are_errors() {
        let som = line_map();
        let v = values(60);
        let data = Samples::new(&v, 1).unwrap();
        let zero = TopologySettings {
            neighbours: 0,
            ..TopologySettings::default()
        };
        assert!(som.rank_measures(&data, &zero).is_err());
        let tiny = TopologySettings {
            max_samples: 2,
            ..TopologySettings::default()
        };
        assert!(som.rank_measures(&data, &tiny).is_err());
        let twins = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 0.0, 1.0]).unwrap();
        let e = twins
            .quality_with_topology(&data, &TopologySettings::default())
            .unwrap_err();
        assert!(e.to_string().contains("same vector"), "{e}");
    }
}

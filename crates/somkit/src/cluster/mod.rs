//! Clustering a trained map: grouping its units into regions, and every sample with its
//! best-matching unit.
//!
//! A trained map is a small, ordered summary of the data, so clustering its codebook
//! rather than the samples is cheap and gives regions that can be drawn on the grid
//! (Vesanto & Alhoniemi, "Clustering of the self-organizing map", 2000). Two methods:
//!
//! * [`KMeans`]: Lloyd's k-means on the codebook vectors (squared euclidean), seeded
//!   k-means++ starts, the best of several restarts. Its clusters need not be contiguous on
//!   the grid.
//! * [`WardTree`]: agglomerative clustering with Ward's criterion, where only clusters that
//!   touch on the grid (two of their units are grid neighbours) may merge. Every cluster is
//!   therefore a contiguous region of the map. One tree holds every number of clusters: a
//!   cut at k replays its first `units − k` merges.
//!
//! Either can pick k itself by the Davies–Bouldin index ([`ClusterCount::DaviesBouldin`]):
//! the k with the lowest index in a range wins, ties to the smaller k.
//!
//! Clusters are numbered in order of their lowest unit: the cluster of unit 0 is 0, the next
//! cluster met in row-major order is 1, and so on, so that equal partitions have equal ids.
//!
//! ```
//! use somkit::cluster::{ClusterCount, KMeansConfig, WardTree};
//! use somkit::{Grid, Som};
//! // A 1 x 6 line whose codebook holds two groups: 0, 0.1, 0.2 and 5, 5.1, 5.2.
//! let som = Som::new(Grid::line(6)?, 1, vec![0.0, 0.1, 0.2, 5.0, 5.1, 5.2])?;
//! let kmeans = KMeansConfig::new(ClusterCount::Fixed(2)).seed(1).check()?;
//! assert_eq!(kmeans.fit(&som)?.clusters.of_units(), &[0, 0, 0, 1, 1, 1]);
//! let tree = WardTree::new(&som);
//! assert_eq!(tree.cut(2)?.of_units(), &[0, 0, 0, 1, 1, 1]);
//! let chosen = tree.choose(&som, ClusterCount::DaviesBouldin { min: 2, max: 5 })?;
//! assert_eq!(chosen.clusters.k(), 2);
//! # Ok::<(), somkit::SomError>(())
//! ```

mod davies_bouldin;
mod kmeans;
mod ward;

use serde::{Deserialize, Serialize};

pub use davies_bouldin::davies_bouldin;
pub use kmeans::{KMeans, KMeansConfig};
pub use ward::{Merge, WardTree};

use crate::bmu::Bmu;
use crate::error::{Result, SomError};
use crate::som::Som;

/// How a map's units are grouped into clusters.
///
/// ```
/// use somkit::{ClusterCount, ClusterMethod, Grid, Som};
/// let som = Som::new(Grid::line(4)?, 1, vec![0.0, 0.1, 5.0, 5.1])?;
/// let method: ClusterMethod = "kmeans".parse()?;
/// let c = method.fit(&som, ClusterCount::Fixed(2), 1)?;
/// assert_eq!(c.clusters.of_units(), &[0, 0, 1, 1]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum ClusterMethod {
    /// Agglomerative Ward, merging only grid neighbours: every cluster is a contiguous
    /// region of the map ([`WardTree`]).
    #[default]
    Ward,
    /// k-means on the codebook vectors, seeded: clusters need not be contiguous
    /// ([`KMeansConfig`]).
    KMeans,
}

impl ClusterMethod {
    /// Clusters the units of `som` into `count` clusters; `seed` seeds k-means.
    pub fn fit(self, som: &Som, count: ClusterCount, seed: u64) -> Result<Clustering> {
        match self {
            ClusterMethod::Ward => WardTree::new(som).choose(som, count),
            ClusterMethod::KMeans => KMeansConfig::new(count).seed(seed).check()?.fit(som),
        }
    }
}

/// How many clusters to make.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ClusterCount {
    /// Exactly this many (at least 1, at most the number of units).
    Fixed(usize),
    /// The k in `min..=max` with the lowest Davies–Bouldin index (ties to the smaller k);
    /// `max` is lowered to the number of units. Needs `2 <= min <= max`.
    DaviesBouldin {
        /// Smallest k tried.
        min: usize,
        /// Largest k tried.
        max: usize,
    },
}

impl ClusterCount {
    /// Checks the count itself (not yet against a map).
    pub(crate) fn check(self) -> Result<Self> {
        match self {
            ClusterCount::Fixed(0) => Err(SomError::param(
                "number of clusters",
                0,
                "must be at least 1",
            )),
            ClusterCount::DaviesBouldin { min, max } if min < 2 || max < min => {
                Err(SomError::param(
                    "Davies-Bouldin range",
                    format!("{min}..={max}"),
                    "needs 2 <= min <= max (the index compares at least two clusters)",
                ))
            }
            count => Ok(count),
        }
    }

    /// The values of k to try on a map of `units` units.
    pub(crate) fn candidates(self, units: usize) -> Result<Vec<usize>> {
        match self.check()? {
            ClusterCount::Fixed(k) if k > units => Err(too_many_clusters(k, units)),
            ClusterCount::Fixed(k) => Ok(vec![k]),
            ClusterCount::DaviesBouldin { min, .. } if min > units => {
                Err(too_many_clusters(min, units))
            }
            ClusterCount::DaviesBouldin { min, max } => Ok((min..=max.min(units)).collect()),
        }
    }
}

pub(crate) fn too_many_clusters(k: usize, units: usize) -> SomError {
    SomError::InvalidParameter {
        name: "number of clusters",
        value: format!("{k} (the map has {units} units)"),
        reason: "cannot exceed the number of units",
    }
}

/// A partition of the map's units into `k` clusters, numbered by their lowest unit.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct MapClusters {
    k: usize,
    units: Vec<u32>,
}

impl MapClusters {
    /// Renumbers any labelling of the units (one label per unit) by first appearance.
    pub fn from_labels(labels: &[usize]) -> Self {
        let mut ids = std::collections::HashMap::new();
        let units = labels
            .iter()
            .map(|l| {
                let next = ids.len() as u32;
                *ids.entry(*l).or_insert(next)
            })
            .collect();
        MapClusters {
            k: ids.len(),
            units,
        }
    }

    /// Number of clusters.
    pub fn k(&self) -> usize {
        self.k
    }

    /// The cluster of every unit.
    pub fn of_units(&self) -> &[u32] {
        &self.units
    }

    /// The cluster of one unit.
    pub fn of_unit(&self, unit: usize) -> u32 {
        self.units[unit]
    }

    /// The cluster of every sample: the cluster of its best-matching unit.
    pub fn of_samples(&self, bmus: &[Bmu]) -> Vec<u32> {
        bmus.iter().map(|b| self.units[b.unit]).collect()
    }

    /// How many units each cluster holds.
    pub fn sizes(&self) -> Vec<usize> {
        let mut sizes = vec![0; self.k];
        for &c in &self.units {
            sizes[c as usize] += 1;
        }
        sizes
    }
}

/// A clustering and how it was chosen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Clustering {
    /// The clusters.
    pub clusters: MapClusters,
    /// Davies–Bouldin index of `clusters` (`None` for a single cluster).
    pub davies_bouldin: Option<f64>,
    /// Every k tried and its Davies–Bouldin index (one entry when k was given).
    pub tried: Vec<(usize, Option<f64>)>,
}

/// Picks the candidate with the lowest Davies–Bouldin index (ties and undefined indices to
/// the smaller k).
pub(crate) fn best_of(candidates: Vec<(MapClusters, Option<f64>)>) -> Result<Clustering> {
    let tried: Vec<(usize, Option<f64>)> = candidates.iter().map(|(c, d)| (c.k(), *d)).collect();
    let score = |d: Option<f64>| d.unwrap_or(f64::INFINITY);
    let best = candidates
        .into_iter()
        .reduce(|best, next| {
            if score(next.1) < score(best.1) {
                next
            } else {
                best
            }
        })
        .ok_or_else(|| {
            SomError::param("number of clusters", "none", "at least one k must be tried")
        })?;
    Ok(Clustering {
        clusters: best.0,
        davies_bouldin: best.1,
        tried,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_renumbered_by_first_appearance() {
        let c = MapClusters::from_labels(&[7, 7, 3, 9, 3]);
        assert_eq!(c.of_units(), &[0, 0, 1, 2, 1]);
        assert_eq!(c.k(), 3);
        assert_eq!(c.sizes(), vec![2, 2, 1]);
        let bmus = [4usize, 0].map(|unit| Bmu {
            unit,
            distance: 0.0,
        });
        assert_eq!(c.of_samples(&bmus), vec![1, 0]);
    }

    #[test]
    fn counts_are_checked() {
        assert!(ClusterCount::Fixed(0).check().is_err());
        assert!(ClusterCount::DaviesBouldin { min: 1, max: 4 }
            .check()
            .is_err());
        assert!(ClusterCount::DaviesBouldin { min: 5, max: 4 }
            .check()
            .is_err());
        assert_eq!(
            ClusterCount::DaviesBouldin { min: 2, max: 9 }
                .candidates(4)
                .unwrap(),
            vec![2, 3, 4]
        );
        assert!(ClusterCount::Fixed(5).candidates(4).is_err());
        assert!(ClusterCount::DaviesBouldin { min: 5, max: 9 }
            .candidates(4)
            .is_err());
    }
}

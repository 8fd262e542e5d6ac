//! The Davies–Bouldin index of a clustering of the codebook (Davies & Bouldin, 1979).
//!
//! With cᵢ the centroid of cluster i, sᵢ the mean euclidean distance of its codebook
//! vectors to cᵢ, and Mᵢⱼ = ‖cᵢ − cⱼ‖:
//!
//! DB = (1/k) Σᵢ maxⱼ≠ᵢ (sᵢ + sⱼ) / Mᵢⱼ.
//!
//! Lower is better: compact clusters far apart. Two clusters with the same centroid cannot
//! be told apart, and their ratio is infinite.

use crate::cluster::MapClusters;
use crate::som::Som;

/// The Davies–Bouldin index of `clusters` on the codebook of `som` (`None` for fewer than
/// two clusters; infinite when two clusters share a centroid).
///
/// ```
/// use somkit::cluster::{davies_bouldin, MapClusters};
/// use somkit::{Grid, Som};
/// // Clusters {0, 2} and {10, 12}: spreads 1 and 1, centroids 10 apart.
/// let som = Som::new(Grid::line(4)?, 1, vec![0.0, 2.0, 10.0, 12.0])?;
/// let clusters = MapClusters::from_labels(&[0, 0, 1, 1]);
/// assert!((davies_bouldin(&som, &clusters).unwrap() - 0.2).abs() < 1e-12);
/// # Ok::<(), somkit::SomError>(())
/// ```
pub fn davies_bouldin(som: &Som, clusters: &MapClusters) -> Option<f64> {
    let k = clusters.k();
    if k < 2 {
        return None;
    }
    let dim = som.dim();
    let centroids = centroids(som, clusters);
    let centroid = |c: usize| &centroids[c * dim..(c + 1) * dim];
    let mut spread = vec![0f64; k];
    for (unit, &c) in clusters.of_units().iter().enumerate() {
        spread[c as usize] += euclidean(som.weights(unit), centroid(c as usize));
    }
    for (s, n) in spread.iter_mut().zip(clusters.sizes()) {
        *s /= n as f64;
    }
    let worst_ratio = |i: usize| {
        (0..k)
            .filter(|&j| j != i)
            .map(|j| {
                let separation = distance64(centroid(i), centroid(j));
                if separation == 0.0 {
                    f64::INFINITY
                } else {
                    (spread[i] + spread[j]) / separation
                }
            })
            .fold(0.0, f64::max)
    };
    Some((0..k).map(worst_ratio).sum::<f64>() / k as f64)
}

/// The mean codebook vector of every cluster, `k × dim` in f64.
pub(crate) fn centroids(som: &Som, clusters: &MapClusters) -> Vec<f64> {
    let dim = som.dim();
    let mut sums = vec![0f64; clusters.k() * dim];
    for (unit, &c) in clusters.of_units().iter().enumerate() {
        let row = &mut sums[c as usize * dim..(c as usize + 1) * dim];
        for (s, w) in row.iter_mut().zip(som.weights(unit)) {
            *s += *w as f64;
        }
    }
    for (row, n) in sums.chunks_exact_mut(dim).zip(clusters.sizes()) {
        row.iter_mut().for_each(|s| *s /= n as f64);
    }
    sums
}

fn euclidean(w: &[f32], c: &[f64]) -> f64 {
    w.iter()
        .zip(c)
        .map(|(a, b)| (*a as f64 - b).powi(2))
        .sum::<f64>()
        .sqrt()
}

fn distance64(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;

    #[test]
    fn three_clusters_by_hand() {
        // 2-D: {(0,0), (2,0)}, {(10,0)}, {(10,4), (10,6)}.
        // Centroids (1,0), (10,0), (10,5); spreads 1, 0, 1.
        // R01 = 1/9, R02 = 2/√106, R12 = 1/5.
        let w = vec![0.0, 0.0, 2.0, 0.0, 10.0, 0.0, 10.0, 4.0, 10.0, 6.0];
        let som = Som::new(Grid::line(5).unwrap(), 2, w).unwrap();
        let c = MapClusters::from_labels(&[0, 0, 1, 2, 2]);
        let r02 = 2.0 / 106f64.sqrt();
        let expected = (r02.max(1.0 / 9.0) + 0.2f64.max(1.0 / 9.0) + r02.max(0.2)) / 3.0;
        let db = davies_bouldin(&som, &c).unwrap();
        assert!((db - expected).abs() < 1e-12, "{db} vs {expected}");
    }

    #[test]
    fn a_single_cluster_has_no_index_and_shared_centroids_are_infinite() {
        let som = Som::new(Grid::line(4).unwrap(), 1, vec![0.0, 1.0, 1.0, 0.0]).unwrap();
        assert_eq!(
            davies_bouldin(&som, &MapClusters::from_labels(&[0; 4])),
            None
        );
        let db = davies_bouldin(&som, &MapClusters::from_labels(&[0, 0, 1, 1])).unwrap();
        assert!(db.is_infinite());
    }
}

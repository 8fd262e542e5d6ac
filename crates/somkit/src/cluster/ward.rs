//! Agglomerative clustering with Ward's criterion, restricted to grid neighbours.
//!
//! Every unit starts as a cluster of its own. Two clusters A and B touch when a unit of A
//! and a unit of B are grid neighbours (wrapping on toroidal grids). At each step the two
//! touching clusters whose merge raises the within-cluster sum of squares least merge; that
//! rise is Ward's cost
//!
//! Δ(A, B) = |A|·|B| / (|A| + |B|) · ‖μ_A − μ_B‖²
//!
//! with μ the mean codebook vector and |A| the number of units. Since only touching
//! clusters merge, every cluster stays a connected region of the grid, and since the grid
//! is connected the merges end in one cluster after `units − 1` steps.
//!
//! The candidate merges sit in a binary heap ordered by (cost, lower id, higher id); a
//! cluster's id is its lowest unit, and an entry whose cluster has changed since it was
//! pushed is skipped when popped. A merge recomputes the costs to the merged cluster's
//! neighbours only, so the whole tree costs O(E·log E) heap operations and O(E·D)
//! arithmetic for E touching pairs met along the way.

use std::cmp::Ordering;
use std::collections::{BTreeSet, BinaryHeap};

use serde::{Deserialize, Serialize};

use crate::cluster::{
    best_of, davies_bouldin, too_many_clusters, ClusterCount, Clustering, MapClusters,
};
use crate::error::Result;
use crate::som::Som;

/// One merge of the tree: cluster `absorbed` joins cluster `kept`. A cluster is named by its
/// lowest unit, so `kept < absorbed` and both are unit indices.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Merge {
    /// The lowest unit of the merged cluster (and of the first of the two).
    pub kept: u32,
    /// The lowest unit of the second cluster.
    pub absorbed: u32,
    /// Ward's cost of the merge (the rise of the within-cluster sum of squares).
    pub cost: f64,
}

/// The full merge sequence of grid-restricted Ward clustering on a map's codebook.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WardTree {
    units: usize,
    merges: Vec<Merge>,
}

impl WardTree {
    /// Builds the tree of `som`'s codebook, from `units` clusters down to one.
    pub fn new(som: &Som) -> Self {
        let mut state = State::new(som);
        let mut merges = Vec::with_capacity(som.units().saturating_sub(1));
        while let Some(candidate) = state.heap.pop() {
            if state.is_current(&candidate) {
                merges.push(state.merge(candidate));
            }
        }
        debug_assert_eq!(merges.len(), som.units() - 1, "the grid is connected");
        WardTree {
            units: som.units(),
            merges,
        }
    }

    /// The merges, cheapest first (each one's cost is that of its step, not cumulative).
    pub fn merges(&self) -> &[Merge] {
        &self.merges
    }

    /// The partition into `k` clusters (`1 <= k <= units`): the first `units − k` merges.
    pub fn cut(&self, k: usize) -> Result<MapClusters> {
        if k == 0 || k > self.units {
            return Err(too_many_clusters(k, self.units));
        }
        let mut parent: Vec<usize> = (0..self.units).collect();
        for m in &self.merges[..self.units - k] {
            parent[m.absorbed as usize] = m.kept as usize;
        }
        // `kept < absorbed` and each cluster is absorbed once, so a pass in increasing
        // unit order resolves every unit to its root.
        for u in 0..self.units {
            parent[u] = parent[parent[u]];
        }
        Ok(MapClusters::from_labels(&parent))
    }

    /// The cut that `count` asks for, with its Davies–Bouldin index on `som` (the map
    /// the tree was built from).
    pub fn choose(&self, som: &Som, count: ClusterCount) -> Result<Clustering> {
        let cuts = count
            .candidates(self.units)?
            .into_iter()
            .map(|k| {
                let clusters = self.cut(k)?;
                let db = davies_bouldin(som, &clusters);
                Ok((clusters, db))
            })
            .collect::<Result<Vec<_>>>()?;
        best_of(cuts)
    }
}

/// A possible merge, valid while both clusters are at the versions it saw.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    cost: f64,
    a: usize,
    b: usize,
    versions: (u32, u32),
}

impl PartialEq for Candidate {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Candidate {}

impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Candidate {
    /// Reversed, so that the max-heap pops the cheapest merge (then the lowest ids).
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .cost
            .total_cmp(&self.cost)
            .then(other.a.cmp(&self.a))
            .then(other.b.cmp(&self.b))
    }
}

/// The clusters during the merges, indexed by id (a cluster's lowest unit).
struct State {
    dim: usize,
    sizes: Vec<usize>,
    sums: Vec<f64>,
    neighbours: Vec<BTreeSet<usize>>,
    versions: Vec<u32>,
    alive: Vec<bool>,
    heap: BinaryHeap<Candidate>,
}

impl State {
    fn new(som: &Som) -> Self {
        let units = som.units();
        let grid = som.grid();
        let mut state = State {
            dim: som.dim(),
            sizes: vec![1; units],
            sums: som.codebook().iter().map(|v| *v as f64).collect(),
            neighbours: (0..units)
                .map(|u| grid.neighbours(u).into_iter().collect())
                .collect(),
            versions: vec![0; units],
            alive: vec![true; units],
            heap: BinaryHeap::new(),
        };
        for a in 0..units {
            for &b in &state.neighbours[a] {
                if a < b {
                    let candidate = state.candidate(a, b);
                    state.heap.push(candidate);
                }
            }
        }
        state
    }

    fn candidate(&self, a: usize, b: usize) -> Candidate {
        let (a, b) = (a.min(b), a.max(b));
        Candidate {
            cost: self.ward_cost(a, b),
            a,
            b,
            versions: (self.versions[a], self.versions[b]),
        }
    }

    fn ward_cost(&self, a: usize, b: usize) -> f64 {
        let (na, nb) = (self.sizes[a] as f64, self.sizes[b] as f64);
        let mean_gap: f64 = self
            .sum(a)
            .iter()
            .zip(self.sum(b))
            .map(|(x, y)| (x / na - y / nb).powi(2))
            .sum();
        na * nb / (na + nb) * mean_gap
    }

    fn sum(&self, c: usize) -> &[f64] {
        &self.sums[c * self.dim..(c + 1) * self.dim]
    }

    fn is_current(&self, c: &Candidate) -> bool {
        self.alive[c.a]
            && self.alive[c.b]
            && self.versions[c.a] == c.versions.0
            && self.versions[c.b] == c.versions.1
    }

    /// Merges `c.b` into `c.a` and queues the merged cluster's new candidates.
    fn merge(&mut self, c: Candidate) -> Merge {
        let (a, b, dim) = (c.a, c.b, self.dim);
        let (low, high) = self.sums.split_at_mut(b * dim);
        for (x, y) in low[a * dim..(a + 1) * dim].iter_mut().zip(&high[..dim]) {
            *x += y;
        }
        self.sizes[a] += self.sizes[b];
        self.alive[b] = false;
        self.versions[a] += 1;
        let absorbed = std::mem::take(&mut self.neighbours[b]);
        for &n in &absorbed {
            self.neighbours[n].remove(&b);
            if n != a {
                self.neighbours[n].insert(a);
                self.neighbours[a].insert(n);
            }
        }
        self.neighbours[a].remove(&b);
        let touching: Vec<usize> = self.neighbours[a].iter().copied().collect();
        for n in touching {
            let candidate = self.candidate(a, n);
            self.heap.push(candidate);
        }
        Merge {
            kept: a as u32,
            absorbed: b as u32,
            cost: c.cost,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Grid, Topology};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Ward from scratch: at every step, every pair of clusters that touch on the grid,
    /// with the cost recomputed from the members' vectors. Returns the merges and the
    /// partition after each of them.
    fn slow_ward(som: &Som) -> (Vec<Merge>, Vec<MapClusters>) {
        let grid = som.grid();
        let mut clusters: Vec<Vec<usize>> = (0..som.units()).map(|u| vec![u]).collect();
        let mean = |c: &[usize]| -> Vec<f64> {
            (0..som.dim())
                .map(|d| c.iter().map(|&u| som.weights(u)[d] as f64).sum::<f64>() / c.len() as f64)
                .collect()
        };
        let touch = |a: &[usize], b: &[usize]| {
            a.iter()
                .any(|&u| b.iter().any(|&v| grid.are_neighbours(u, v)))
        };
        let (mut merges, mut partitions) = (Vec::new(), Vec::new());
        while clusters.len() > 1 {
            let mut best: Option<(f64, usize, usize)> = None;
            for i in 0..clusters.len() {
                for j in i + 1..clusters.len() {
                    if !touch(&clusters[i], &clusters[j]) {
                        continue;
                    }
                    let (mi, mj) = (mean(&clusters[i]), mean(&clusters[j]));
                    let (ni, nj) = (clusters[i].len() as f64, clusters[j].len() as f64);
                    let gap: f64 = mi.iter().zip(&mj).map(|(x, y)| (x - y).powi(2)).sum();
                    let cost = ni * nj / (ni + nj) * gap;
                    // Clusters are kept in order of their lowest unit, so i < j orders ids.
                    if best.is_none_or(|b| cost < b.0) {
                        best = Some((cost, i, j));
                    }
                }
            }
            let (cost, i, j) = best.expect("the grid is connected");
            let absorbed = clusters.remove(j);
            merges.push(Merge {
                kept: clusters[i][0] as u32,
                absorbed: absorbed[0] as u32,
                cost,
            });
            clusters[i].extend(absorbed);
            clusters[i].sort_unstable();
            let mut labels = vec![0; som.units()];
            for (c, members) in clusters.iter().enumerate() {
                for &u in members {
                    labels[u] = c;
                }
            }
            partitions.push(MapClusters::from_labels(&labels));
        }
        (merges, partitions)
    }

    fn random_som(grid: Grid, dim: usize, seed: u64) -> Som {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let w = (0..grid.len() * dim).map(|_| rng.random::<f32>()).collect();
        Som::new(grid, dim, w).unwrap()
    }

    fn grids() -> Vec<Grid> {
        vec![
            Grid::rectangular(4, 5).unwrap(),
            Grid::hexagonal(5, 4).unwrap(),
            Grid::new(4, 4, Topology::Hexagonal, true).unwrap(),
            Grid::new(3, 5, Topology::Rectangular, true).unwrap(),
            Grid::line(7).unwrap(),
        ]
    }

    #[test]
    fn the_heap_gives_the_merges_of_the_slow_search() {
        for (s, grid) in grids().into_iter().enumerate() {
            let som = random_som(grid, 3, s as u64);
            let fast = WardTree::new(&som);
            let (slow, partitions) = slow_ward(&som);
            assert_eq!(fast.merges().len(), slow.len());
            for (f, s) in fast.merges().iter().zip(&slow) {
                assert_eq!((f.kept, f.absorbed), (s.kept, s.absorbed), "{grid:?}");
                assert!(
                    (f.cost - s.cost).abs() <= 1e-9 * s.cost.max(1e-12),
                    "{f:?} {s:?}"
                );
            }
            for (step, partition) in partitions.iter().enumerate() {
                let k = som.units() - 1 - step;
                assert_eq!(&fast.cut(k).unwrap(), partition, "{grid:?}, k = {k}");
            }
            assert_eq!(fast.cut(som.units()).unwrap().k(), som.units());
        }
    }

    /// Whether every cluster's units are connected through grid neighbours of the cluster.
    fn contiguous(grid: &Grid, clusters: &MapClusters) -> bool {
        let labels = clusters.of_units();
        let mut seen = vec![false; grid.len()];
        let mut components = 0;
        for start in 0..grid.len() {
            if seen[start] {
                continue;
            }
            components += 1;
            let mut stack = vec![start];
            seen[start] = true;
            while let Some(u) = stack.pop() {
                for v in grid.neighbours(u) {
                    if !seen[v] && labels[v] == labels[u] {
                        seen[v] = true;
                        stack.push(v);
                    }
                }
            }
        }
        components == clusters.k()
    }

    proptest::proptest! {
        #[test]
        fn every_cut_is_contiguous(
            rows in 1usize..7,
            cols in 1usize..7,
            hex in proptest::bool::ANY,
            toroidal in proptest::bool::ANY,
            seed in 0u64..1000,
        ) {
            let topology = if hex { Topology::Hexagonal } else { Topology::Rectangular };
            let rows = if hex && toroidal { rows * 2 } else { rows };
            let grid = Grid::new(rows, cols, topology, toroidal).unwrap();
            let som = random_som(grid, 4, seed);
            let tree = WardTree::new(&som);
            proptest::prop_assert_eq!(tree.merges().len(), grid.len() - 1);
            for k in 1..=grid.len() {
                let cut = tree.cut(k).unwrap();
                proptest::prop_assert_eq!(cut.k(), k);
                proptest::prop_assert!(contiguous(&grid, &cut));
            }
        }
    }

    #[test]
    fn two_bands_split_along_their_border() {
        // A 4 x 6 map whose left three columns hold 0 and right three hold 1.
        let grid = Grid::rectangular(4, 6).unwrap();
        let w: Vec<f32> = (0..24).map(|u| if u % 6 < 3 { 0.0 } else { 1.0 }).collect();
        let som = Som::new(grid, 1, w).unwrap();
        let tree = WardTree::new(&som);
        let expected: Vec<u32> = (0..24).map(|u| u32::from(u % 6 >= 3)).collect();
        assert_eq!(tree.cut(2).unwrap().of_units(), expected.as_slice());
        // All merges inside a band cost nothing; the last one costs 12·12/24·1 = 6.
        assert_eq!(tree.merges().last().unwrap().cost, 6.0);
        let chosen = tree
            .choose(&som, ClusterCount::DaviesBouldin { min: 2, max: 6 })
            .unwrap();
        assert_eq!(chosen.clusters.k(), 2);
        assert!(tree.cut(0).is_err() && tree.cut(25).is_err());
    }
}

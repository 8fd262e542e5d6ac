//! Slow, obviously correct reference implementations.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_assign::{Instance, Point};

/// Every function robots -> targets (and idle when `idle`), with its cost, filtered by
/// `keep(counts)`; calls `visit(cost, assignment)`.
pub fn brute_force(
    inst: &Instance,
    idle: bool,
    keep: &dyn Fn(&[usize]) -> bool,
    visit: &mut dyn FnMut(f64, &[Option<usize>]),
) {
    let k = inst.num_robots();
    let m = inst.num_targets();
    let mut a = vec![None; k];
    let mut counts = vec![0usize; m];
    #[allow(clippy::too_many_arguments)]
    fn rec(
        i: usize,
        inst: &Instance,
        idle: bool,
        a: &mut Vec<Option<usize>>,
        counts: &mut Vec<usize>,
        cost: f64,
        keep: &dyn Fn(&[usize]) -> bool,
        visit: &mut dyn FnMut(f64, &[Option<usize>]),
    ) {
        if i == a.len() {
            if keep(counts) {
                visit(cost, a);
            }
            return;
        }
        for j in 0..inst.num_targets() {
            a[i] = Some(j);
            counts[j] += 1;
            rec(
                i + 1,
                inst,
                idle,
                a,
                counts,
                cost + inst.distance(i, j),
                keep,
                visit,
            );
            counts[j] -= 1;
        }
        if idle {
            a[i] = None;
            rec(i + 1, inst, idle, a, counts, cost, keep, visit);
        }
    }
    rec(0, inst, idle, &mut a, &mut counts, 0.0, keep, visit);
}

/// Every arrangement (target j at least n_j robots, 1 without demands) in lexicographic
/// order (robot 0's target slowest), with its cost.
pub fn every_map(inst: &Instance) -> Vec<(Vec<usize>, f64)> {
    let need: Vec<usize> = (0..inst.num_targets()).map(|j| inst.demand(j)).collect();
    let mut out = Vec::new();
    brute_force(
        inst,
        false,
        &|c| c.iter().zip(&need).all(|(a, b)| a >= b),
        &mut |cost, a| out.push((a.iter().map(|t| t.unwrap()).collect(), cost)),
    );
    out
}

/// Every arrangement's cost (target j at least n_j robots).
pub fn all_costs(inst: &Instance) -> Vec<f64> {
    every_map(inst).into_iter().map(|(_, cost)| cost).collect()
}

/// A random instance with `k` robots and `m` targets; coordinates are sometimes small
/// integers so that ties and coincident points occur.
pub fn random_instance(rng: &mut ChaCha8Rng, k: usize, m: usize) -> Instance {
    let grid = rng.random_bool(0.3);
    let mut p = || {
        if grid {
            Point::new(rng.random_range(0..4) as f64, rng.random_range(0..4) as f64)
        } else {
            Point::new(rng.random::<f64>(), rng.random::<f64>())
        }
    };
    let robots = (0..k).map(|_| p()).collect();
    let targets = (0..m).map(|_| p()).collect();
    Instance::new(robots, targets).unwrap()
}

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

pub fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

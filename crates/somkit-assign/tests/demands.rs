//! Instances with target demands (target j at least n_j robots): the enumeration, every
//! cost, the count and the random baseline against brute force over every map.

use rand::Rng;
use somkit_assign::enumerate::{
    all_costs as every_cost, arrangement_count, arrangement_count_with_demands, enumerate,
    EnumerationOptions,
};
use somkit_assign::random::{expected_random_cost, random_assignment, RandomAssigner};
use somkit_assign::{AssignError, Assignment, Instance};

use crate::common::{all_costs, close, every_map, random_instance, rng};

/// A random instance with `k` robots and random demands (each 1..=3) that `k` can meet.
fn with_random_demands(seed: u64, k: usize, m: usize) -> Instance {
    let mut r = rng(seed);
    let inst = random_instance(&mut r, k, m);
    let mut demands = vec![1usize; m];
    for _ in 0..k - m {
        let j = r.random_range(0..m);
        if demands[j] < 3 && r.random_bool(0.5) {
            demands[j] += 1;
        }
    }
    inst.with_demands(demands).unwrap()
}

#[test]
fn counts_with_demands_are_the_feasible_maps() {
    for (k, demands) in [
        (3, vec![2, 1]),
        (5, vec![2, 2]),
        (6, vec![1, 3, 1]),
        (7, vec![2, 1, 1, 2]),
        (4, vec![4]),
        (4, vec![3, 2]),
    ] {
        let inst = random_instance(&mut rng(1), k, demands.len());
        let want = match inst.clone().with_demands(demands.clone()) {
            Ok(inst) => every_map(&inst).len() as u128,
            Err(_) => 0,
        };
        assert_eq!(
            arrangement_count_with_demands(k, &demands),
            Some(want),
            "{k} {demands:?}"
        );
    }
    for (k, m) in [(1, 1), (5, 3), (9, 4), (12, 12)] {
        assert_eq!(
            arrangement_count_with_demands(k, &vec![1; m]),
            arrangement_count(k, m)
        );
    }
    assert_eq!(arrangement_count_with_demands(300, &[1; 3]), None);
}

#[test]
fn enumeration_with_demands_equals_brute_force() {
    for seed in 0..12 {
        let k = 3 + seed as usize % 5;
        let m = 2 + seed as usize % 3;
        if m > k {
            continue;
        }
        let inst = with_random_demands(seed, k, m);
        let maps = every_map(&inst);
        let query = Assignment::new(maps[maps.len() / 2].0.clone());
        let e = enumerate(
            &inst,
            &EnumerationOptions::default().bins(7).query(query.clone()),
        )
        .unwrap();
        let costs: Vec<f64> = maps.iter().map(|m| m.1).collect();
        let n = costs.len() as f64;
        let mean = costs.iter().sum::<f64>() / n;
        let var = costs.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / n;
        let (min, max) = costs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &c| {
                (a.min(c), b.max(c))
            });
        let tol = 1e-9 * (1.0 + max);
        assert_eq!(e.count, maps.len() as u128, "seed {seed}");
        assert_eq!(e.histogram.total(), e.count);
        assert!((e.min - min).abs() < tol && (e.max - max).abs() < tol);
        assert!((e.mean - mean).abs() < tol, "{} {mean}", e.mean);
        assert!(
            (e.variance - var).abs() < 1e-6 * (1.0 + var),
            "{} {var}",
            e.variance
        );
        // The first cheapest arrangement in lexicographic order, feasible.
        let first_min = maps.iter().find(|m| (m.1 - e.min).abs() < tol).unwrap();
        assert_eq!(e.argmin.targets(), &first_min.0[..]);
        assert!(e.argmin.is_feasible(&inst) && e.argmax.is_feasible(&inst));
        let cheaper = costs
            .iter()
            .filter(|&&c| c < query.cost(&inst) - tol)
            .count();
        assert_eq!(e.ranks[0].cheaper, cheaper as u64);
        let sequential = enumerate(
            &inst,
            &EnumerationOptions::default()
                .bins(7)
                .query(query)
                .parallel(false),
        )
        .unwrap();
        assert_eq!(sequential, e);
    }
}

#[test]
fn demands_of_one_enumerate_as_no_demands() {
    for seed in 0..6 {
        let (k, m) = (4 + seed as usize % 3, 2 + seed as usize % 2);
        let inst = random_instance(&mut rng(seed), k, m);
        let ones = inst.clone().with_demands(vec![1; m]).unwrap();
        let opts = EnumerationOptions::default().bins(9);
        let (a, b) = (
            enumerate(&inst, &opts).unwrap(),
            enumerate(&ones, &opts).unwrap(),
        );
        assert_eq!((a.count, &a.histogram), (b.count, &b.histogram));
        assert_eq!((a.min, a.max), (b.min, b.max));
        assert!(close(a.mean, b.mean) && close(a.variance, b.variance));
        // The two walks visit the arrangements in different orders, so on ties their
        // first cheapest may differ; its cost may not.
        assert!(close(a.argmin.cost(&inst), b.argmin.cost(&ones)));
    }
}

#[test]
fn every_cost_with_demands_is_every_feasible_map() {
    for seed in 0..8 {
        let inst = with_random_demands(seed, 5, 2 + seed as usize % 3);
        let mut got = every_cost(&inst, u128::MAX).unwrap();
        let mut want = all_costs(&inst);
        got.sort_by(f64::total_cmp);
        want.sort_by(f64::total_cmp);
        assert_eq!(got.len(), want.len());
        assert!(got.iter().zip(&want).all(|(a, b)| close(*a, *b)));
    }
    let inst = with_random_demands(1, 12, 3);
    assert!(matches!(
        every_cost(&inst, 1000),
        Err(AssignError::TooManyArrangements { .. })
    ));
}

#[test]
fn random_arrangements_with_demands_are_uniform_and_feasible() {
    // 5 robots, demands [2, 1, 1]: the feasible maps are few enough to count each one.
    let inst = random_instance(&mut rng(3), 5, 3)
        .with_demands(vec![2, 1, 1])
        .unwrap();
    let maps = every_map(&inst);
    let sampler = RandomAssigner::new(&inst).unwrap();
    let mut r = rng(11);
    let draws = 200 * maps.len();
    let mut seen = std::collections::HashMap::new();
    for _ in 0..draws {
        let a = sampler.sample(&mut r);
        assert!(a.is_feasible(&inst), "{a:?}");
        *seen.entry(a.targets().to_vec()).or_insert(0usize) += 1;
    }
    assert_eq!(seen.len(), maps.len());
    // Each map 200 times on average: a count beyond 5 standard deviations fails.
    for (map, _) in &maps {
        let c = seen[map] as f64;
        assert!((c - 200.0).abs() < 5.0 * 200f64.sqrt(), "{map:?}: {c}");
    }
    assert_eq!(
        random_assignment(&inst, 4).unwrap(),
        random_assignment(&inst, 4).unwrap()
    );
}

#[test]
fn the_expected_random_cost_with_demands_is_the_mean_over_every_arrangement() {
    for seed in 0..10 {
        let inst = with_random_demands(seed, 4 + seed as usize % 4, 2 + seed as usize % 2);
        let costs = all_costs(&inst);
        let mean = costs.iter().sum::<f64>() / costs.len() as f64;
        let expected = expected_random_cost(&inst).unwrap();
        assert!(
            (expected - mean).abs() < 1e-9 * (1.0 + mean),
            "{expected} {mean}"
        );
    }
}

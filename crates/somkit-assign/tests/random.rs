use rand::Rng;
use somkit_assign::enumerate::{enumerate, EnumerationOptions};
use somkit_assign::generate::Generator;
use somkit_assign::random::{expected_random_cost, RandomAssigner};

use crate::common::{random_instance, rng};

#[test]
fn samples_are_feasible_and_seeded() {
    let mut r = rng(20);
    for _ in 0..300 {
        let k = r.random_range(1..=12);
        let m = r.random_range(1..=k);
        let inst = random_instance(&mut r, k, m);
        let s = RandomAssigner::new(&inst).unwrap();
        let a = s.sample(&mut r);
        a.check(&inst).unwrap();
    }
}

#[test]
fn samples_are_uniform_over_arrangements() {
    // K = 4, M = 2: 14 arrangements.
    let inst = Generator::new(4, 2).generate(1).unwrap();
    let s = RandomAssigner::new(&inst).unwrap();
    let mut r = rng(21);
    let mut seen = std::collections::HashMap::new();
    let n = 70_000;
    for _ in 0..n {
        *seen.entry(s.sample(&mut r)).or_insert(0usize) += 1;
    }
    assert_eq!(seen.len(), 14);
    for &c in seen.values() {
        assert!((c as f64 - 5000.0).abs() < 400.0, "count {c}");
    }
}

#[test]
fn expected_cost_equals_enumerated_mean() {
    for (k, m) in [(6, 3), (7, 2), (5, 5), (8, 4)] {
        let inst = Generator::new(k, m)
            .generate(k as u64 * 31 + m as u64)
            .unwrap();
        let e = enumerate(&inst, &EnumerationOptions::default()).unwrap();
        let x = expected_random_cost(&inst).unwrap();
        assert!((e.mean - x).abs() < 1e-9 * x, "{k}x{m}");
    }
}

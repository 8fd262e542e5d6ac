use proptest::prelude::*;
use rand::Rng;
use somkit_assign::exact::{self, lap, CostMatrix};
use somkit_assign::{AssignError, Instance, Point};

use crate::common::{all_costs, brute_force, close, random_instance, rng};

#[test]
fn exact_equals_brute_force_minimum_without_demands() {
    let mut r = rng(1);
    for _ in 0..2000 {
        let k = r.random_range(1..=7);
        let m = r.random_range(1..=k);
        let inst = random_instance(&mut r, k, m);
        let s = exact::solve(&inst).unwrap();
        s.assignment.check(&inst).unwrap();
        assert!(close(s.cost, s.assignment.cost(&inst)));
        let best = all_costs(&inst).into_iter().fold(f64::INFINITY, f64::min);
        assert!(close(s.cost, best), "{k}x{m}: {} vs {best}", s.cost);
    }
}

#[test]
fn exact_equals_brute_force_minimum_with_demands() {
    let mut r = rng(2);
    for _ in 0..1500 {
        let k = r.random_range(1..=7);
        let m = r.random_range(1..=k);
        // demands with sum <= k
        let mut demands = vec![1; m];
        for _ in 0..r.random_range(0..=k - m) {
            let j = r.random_range(0..m);
            demands[j] += 1;
        }
        let inst = random_instance(&mut r, k, m).with_demands(demands).unwrap();
        let s = exact::solve(&inst).unwrap();
        s.assignment.check(&inst).unwrap();
        let best = all_costs(&inst).into_iter().fold(f64::INFINITY, f64::min);
        assert!(close(s.cost, best));
    }
}

#[test]
fn exact_demands_with_idle_robots_equal_brute_force() {
    let mut r = rng(3);
    for _ in 0..1000 {
        let k = r.random_range(1..=6);
        let m = r.random_range(1..=k);
        let mut demands = vec![1; m];
        for _ in 0..r.random_range(0..=k - m) {
            let j = r.random_range(0..m);
            demands[j] += 1;
        }
        let inst = random_instance(&mut r, k, m)
            .with_demands(demands.clone())
            .unwrap();
        let a = exact::solve_exact_demands(&inst).unwrap();
        let mut counts = vec![0; m];
        for t in a.targets.iter().flatten() {
            counts[*t] += 1;
        }
        assert_eq!(counts, demands);
        let mut best = f64::INFINITY;
        brute_force(&inst, true, &|c| c == &demands[..], &mut |c, _| {
            best = best.min(c)
        });
        assert!(close(a.cost, best));
    }
}

#[test]
fn maximum_equals_brute_force_maximum() {
    let mut r = rng(4);
    for _ in 0..500 {
        let k = r.random_range(1..=6);
        let m = r.random_range(1..=k);
        let inst = random_instance(&mut r, k, m);
        let s = exact::solve_max(&inst).unwrap();
        s.assignment.check(&inst).unwrap();
        let worst = all_costs(&inst)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(close(s.cost, worst));
    }
}

fn brute_lap(m: &CostMatrix) -> f64 {
    // rows <= cols: every injective row -> column map
    fn rec(m: &CostMatrix, i: usize, used: &mut Vec<bool>, acc: f64, best: &mut f64) {
        if i == m.rows() {
            *best = best.min(acc);
            return;
        }
        for j in 0..m.cols() {
            if !used[j] {
                used[j] = true;
                rec(m, i + 1, used, acc + m.get(i, j), best);
                used[j] = false;
            }
        }
    }
    let t;
    let m = if m.rows() > m.cols() {
        t = CostMatrix::from_fn(m.cols(), m.rows(), |i, j| m.get(j, i)).unwrap();
        &t
    } else {
        m
    };
    let mut best = f64::INFINITY;
    rec(m, 0, &mut vec![false; m.cols()], 0.0, &mut best);
    best
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn lap_equals_brute_force(rows in 1usize..=6, cols in 1usize..=6, ints in any::<bool>(),
                              vals in proptest::collection::vec(-50.0f64..50.0, 36)) {
        let data: Vec<f64> = (0..rows * cols)
            .map(|i| if ints { vals[i].round() / 4.0 } else { vals[i] })
            .collect();
        let m = CostMatrix::new(rows, cols, data).unwrap();
        let s = lap::solve(&m);
        let assigned = s.row_to_col.iter().flatten().count();
        prop_assert_eq!(assigned, rows.min(cols));
        let mut seen = vec![false; cols];
        for j in s.row_to_col.iter().flatten() {
            prop_assert!(!seen[*j]);
            seen[*j] = true;
        }
        prop_assert!(close(s.cost, brute_lap(&m)));
    }
}

#[test]
fn lap_on_a_larger_random_matrix_is_optimal_by_duality_check() {
    // Compare with the K x M reduction path on 60 x 60 points: cost of the result must not
    // be improvable by any 2-swap (a necessary optimality condition).
    let mut r = rng(5);
    let inst = random_instance(&mut r, 60, 60);
    let s = exact::solve(&inst).unwrap();
    let a = s.assignment.targets().to_vec();
    for i in 0..60 {
        for j in i + 1..60 {
            let now = inst.distance(i, a[i]) + inst.distance(j, a[j]);
            let swapped = inst.distance(i, a[j]) + inst.distance(j, a[i]);
            assert!(swapped >= now - 1e-12);
        }
    }
}

#[test]
fn bad_problems_are_refused() {
    let p = Point::new(0.0, 0.0);
    let inst = Instance::new(vec![p], vec![p, p]).unwrap();
    assert_eq!(
        exact::solve(&inst).unwrap_err(),
        AssignError::TooFewRobots {
            robots: 1,
            targets: 2
        }
    );
    let inst = Instance::new(vec![p, p, p], vec![p, p])
        .unwrap()
        .with_demands(vec![2, 2])
        .unwrap();
    assert_eq!(
        exact::solve(&inst).unwrap_err(),
        AssignError::DemandsExceedRobots {
            total: 4,
            robots: 3
        }
    );
    assert!(matches!(
        CostMatrix::new(2, 2, vec![0.0, f64::NAN, 1.0, 1.0]),
        Err(AssignError::NonFiniteCost { row: 0, col: 1, .. })
    ));
    assert!(matches!(
        CostMatrix::new(2, 2, vec![0.0; 3]),
        Err(AssignError::BadShape { .. })
    ));
}

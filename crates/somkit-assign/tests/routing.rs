use proptest::prelude::*;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use somkit_assign::plan::{Plan, Problem, Regime};
use somkit_assign::routing::{self, exact, Objective};
use somkit_assign::{AssignError, Point};

use crate::common::rng;

/// A random problem: sometimes grid points (ties, coincident points), sometimes demands
/// above 1, sometimes barred pairs (routing only).
pub fn random_problem(r: &mut ChaCha8Rng, k: usize, m: usize, regime: Regime) -> Problem {
    let grid = r.random_bool(0.3);
    let mut p = || {
        if grid {
            Point::new(r.random_range(0..4) as f64, r.random_range(0..4) as f64)
        } else {
            Point::new(r.random::<f64>(), r.random::<f64>())
        }
    };
    let robots: Vec<Point> = (0..k).map(|_| p()).collect();
    let targets: Vec<Point> = (0..m).map(|_| p()).collect();
    let mut need = vec![1; m];
    match regime {
        Regime::Assignment => {
            for _ in 0..r.random_range(0..=k - m) {
                need[r.random_range(0..m)] += 1;
            }
        }
        Regime::Routing => {
            if r.random_bool(0.4) {
                for n in need.iter_mut() {
                    *n = r.random_range(1..=k);
                }
            }
        }
    }
    let mut prob = Problem::new(robots, targets, need.clone(), regime).unwrap();
    if regime == Regime::Routing && r.random_bool(0.3) {
        // Bar pairs while every target keeps enough robots.
        let mut barred = Vec::new();
        for (j, &n) in need.iter().enumerate() {
            let spare = k - n;
            for i in 0..k {
                if barred.iter().filter(|&&(_, t)| t == j).count() < spare && r.random_bool(0.3) {
                    barred.push((i, j));
                }
            }
        }
        prob = prob.with_barred(&barred).unwrap();
    }
    prob
}

fn some_problem(r: &mut ChaCha8Rng, max_k: usize, max_m: usize) -> Problem {
    let k = r.random_range(1..=max_k);
    let m = r.random_range(1..=max_m);
    let regime = if m <= k && r.random_bool(0.3) {
        Regime::Assignment
    } else {
        Regime::Routing
    };
    random_problem(r, k, m, regime)
}

fn lengths_ok(p: &Problem, s: &routing::RoutingSolution) {
    let l = s.plan.lengths(p);
    assert_eq!(l, s.lengths);
    assert!((l.iter().sum::<f64>() - s.total).abs() < 1e-9);
}

#[test]
fn heuristic_plans_are_valid_and_never_worse_than_insertion() {
    let mut r = rng(50);
    for case in 0..600 {
        let p = some_problem(&mut r, 5, 14);
        for obj in [Objective::TotalLength, Objective::MinMax] {
            let s = routing::solve(&p, obj).unwrap();
            s.plan
                .check(&p)
                .unwrap_or_else(|e| panic!("case {case} {obj}: {e}"));
            lengths_ok(&p, &s);
            let ins = routing::insertion(&p, obj).unwrap();
            ins.check(&p).unwrap();
            assert!((ins.total_length(&p) - s.unimproved_total).abs() < 1e-9);
            match obj {
                Objective::TotalLength => assert!(s.total <= s.unimproved_total + 1e-9),
                Objective::MinMax => assert!(s.max <= s.unimproved_max + 1e-9),
            }
            // Every route is never longer than the same route visited in insertion order
            // after the order-only search (it only reorders).
            let (ordered, _) = routing::improve_order(&p, ins.clone()).unwrap();
            ordered.check(&p).unwrap();
            for (a, b) in ordered.lengths(&p).iter().zip(ins.lengths(&p)) {
                assert!(*a <= b + 1e-9);
            }
        }
    }
}

/// Every plan, the slow way: each target to each set of distinct robots, each route in
/// every order.
fn brute_force(p: &Problem, obj: Objective) -> (f64, f64) {
    let mut sets = vec![Vec::<usize>::new(); p.num_robots()];
    let mut best = (f64::INFINITY, f64::INFINITY);
    fn best_order(p: &Problem, i: usize, set: &[usize]) -> f64 {
        fn perms(rest: &mut Vec<usize>, cur: &mut Vec<usize>, f: &mut dyn FnMut(&[usize])) {
            if rest.is_empty() {
                f(cur);
                return;
            }
            for q in 0..rest.len() {
                let x = rest.remove(q);
                cur.push(x);
                perms(rest, cur, f);
                cur.pop();
                rest.insert(q, x);
            }
        }
        let mut b = f64::INFINITY;
        perms(&mut set.to_vec(), &mut Vec::new(), &mut |r| {
            b = b.min(p.route_length(i, r))
        });
        b
    }
    #[allow(clippy::too_many_arguments)]
    fn rec(
        p: &Problem,
        j: usize,
        from: usize,
        left: usize,
        sets: &mut Vec<Vec<usize>>,
        obj: Objective,
        best: &mut (f64, f64),
    ) {
        let (k, m) = (p.num_robots(), p.num_targets());
        if j == m {
            let l: Vec<f64> = (0..k).map(|i| best_order(p, i, &sets[i])).collect();
            let total: f64 = l.iter().sum();
            let max = l.iter().copied().fold(0.0, f64::max);
            let key = match obj {
                Objective::TotalLength => (total, 0.0),
                Objective::MinMax => (max, total),
            };
            if key < *best {
                *best = key;
            }
            return;
        }
        if left == 0 {
            let next = if j + 1 < m { p.need(j + 1) } else { 0 };
            rec(p, j + 1, 0, next, sets, obj, best);
            return;
        }
        for i in from..k {
            if !p.may_serve(i, j) || (p.regime() == Regime::Assignment && !sets[i].is_empty()) {
                continue;
            }
            sets[i].push(j);
            rec(p, j, i + 1, left - 1, sets, obj, best);
            sets[i].pop();
        }
    }
    rec(p, 0, 0, p.need(0), &mut sets, obj, &mut best);
    best
}

#[test]
fn exact_routing_equals_brute_force_on_tiny_problems() {
    let mut r = rng(51);
    for _ in 0..300 {
        let p = some_problem(&mut r, 3, 5);
        for obj in [Objective::TotalLength, Objective::MinMax] {
            let e = exact::solve(&p, obj, exact::DEFAULT_LIMIT).unwrap();
            e.plan.check(&p).unwrap();
            let (a, b) = brute_force(&p, obj);
            let got = match obj {
                Objective::TotalLength => (e.total, 0.0),
                Objective::MinMax => (e.max, e.total),
            };
            assert!((got.0 - a).abs() < 1e-9, "{obj}: {got:?} vs {a} {b}");
            assert!((got.1 - b).abs() < 1e-9, "{obj}: {got:?} vs {a} {b}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn exact_routing_is_never_above_the_heuristic(seed in any::<u64>(), k in 1usize..=3, m in 1usize..=7) {
        let mut r = rng(seed);
        let regime = if m <= k && r.random_bool(0.3) { Regime::Assignment } else { Regime::Routing };
        let p = random_problem(&mut r, k, m, regime);
        for obj in [Objective::TotalLength, Objective::MinMax] {
            let e = exact::solve(&p, obj, exact::DEFAULT_LIMIT).unwrap();
            let h = routing::solve(&p, obj).unwrap();
            prop_assert!(e.plan.is_valid(&p));
            match obj {
                Objective::TotalLength => prop_assert!(e.total <= h.total + 1e-9),
                Objective::MinMax => prop_assert!(e.max <= h.max + 1e-9),
            }
        }
    }

    #[test]
    fn routing_is_deterministic(seed in any::<u64>()) {
        let mut r = rng(seed);
        let p = some_problem(&mut r, 4, 12);
        for obj in [Objective::TotalLength, Objective::MinMax] {
            prop_assert_eq!(routing::solve(&p, obj).unwrap(), routing::solve(&p, obj).unwrap());
        }
    }
}

#[test]
fn one_robot_on_a_line_visits_in_order() {
    let p = Problem::new(
        vec![Point::new(0.0, 0.0)],
        vec![
            Point::new(3.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(2.0, 0.0),
        ],
        vec![1, 1, 1],
        Regime::Routing,
    )
    .unwrap();
    for obj in [Objective::TotalLength, Objective::MinMax] {
        let s = routing::solve(&p, obj).unwrap();
        assert_eq!(s.plan, Plan::new(vec![vec![1, 2, 0]]));
        assert_eq!(s.total, 3.0);
    }
}

#[test]
fn min_max_spreads_the_work_and_total_length_does_not() {
    // Two robots one above the other, a target to the right of each: one robot taking both
    // is shortest in total (1.5), one target each has the shorter longest route (1).
    let p = Problem::new(
        vec![Point::new(0.0, 0.0), Point::new(0.0, 0.5)],
        vec![Point::new(1.0, 0.0), Point::new(1.0, 0.5)],
        vec![1; 2],
        Regime::Routing,
    )
    .unwrap();
    let total = routing::solve(&p, Objective::TotalLength).unwrap();
    let minmax = routing::solve(&p, Objective::MinMax).unwrap();
    assert!((total.total - 1.5).abs() < 1e-9);
    assert!((total.max - 1.5).abs() < 1e-9);
    assert!((minmax.max - 1.0).abs() < 1e-9);
    for obj in [Objective::TotalLength, Objective::MinMax] {
        let e = exact::solve(&p, obj, exact::DEFAULT_LIMIT).unwrap();
        assert_eq!(
            (e.total, e.max),
            [(total.total, total.max), (minmax.total, minmax.max)][obj as usize]
        );
    }
}

#[test]
fn demands_go_to_distinct_robots_and_the_assignment_regime_gives_one_target_each() {
    let mut r = rng(52);
    for _ in 0..200 {
        let k = r.random_range(2..=6);
        let m = r.random_range(1..=k);
        let p = random_problem(&mut r, k, m, Regime::Assignment);
        let s = routing::solve(&p, Objective::TotalLength).unwrap();
        assert!(s.plan.routes().iter().all(|r| r.len() <= 1));
        s.plan.check(&p).unwrap();
    }
}

#[test]
fn impossible_and_too_large_problems_are_refused() {
    let pts = |n: usize| {
        (0..n)
            .map(|i| Point::new(i as f64, 0.0))
            .collect::<Vec<_>>()
    };
    assert!(matches!(
        Problem::new(pts(2), pts(1), vec![3], Regime::Routing),
        Err(AssignError::TargetNeedsTooMany {
            target: 0,
            need: 3,
            available: 2
        })
    ));
    assert!(matches!(
        Problem::new(pts(2), pts(2), vec![2, 1], Regime::Assignment),
        Err(AssignError::DemandsExceedRobots { .. })
    ));
    let p = Problem::new(pts(2), pts(1), vec![2], Regime::Routing).unwrap();
    assert!(matches!(
        p.clone().with_barred(&[(0, 0)]),
        Err(AssignError::TargetNeedsTooMany { .. })
    ));
    assert!(matches!(
        p.with_barred(&[(5, 0)]),
        Err(AssignError::UnknownIndex { .. })
    ));
    let a = Problem::new(pts(2), pts(1), vec![1], Regime::Assignment).unwrap();
    assert_eq!(
        a.with_barred(&[(0, 0)]),
        Err(AssignError::BarredInAssignment)
    );
    let big = Problem::new(pts(3), pts(13), vec![1; 13], Regime::Routing).unwrap();
    assert!(matches!(
        exact::solve(&big, Objective::TotalLength, exact::DEFAULT_LIMIT),
        Err(AssignError::TooLargeForEnumeration { .. })
    ));
    let many = Problem::new(pts(3), pts(10), vec![1; 10], Regime::Routing).unwrap();
    assert!(matches!(
        exact::solve(&many, Objective::TotalLength, 1000),
        Err(AssignError::TooLargeForEnumeration { .. })
    ));
}

#[test]
fn bad_plans_are_named() {
    let p = Problem::new(
        vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)],
        vec![Point::new(0.0, 1.0)],
        vec![2],
        Regime::Routing,
    )
    .unwrap();
    for (plan, what) in [
        (Plan::new(vec![vec![0]]), "routes for"),
        (Plan::new(vec![vec![0], vec![]]), "needs 2"),
        (Plan::new(vec![vec![0, 0], vec![0]]), "twice"),
        (Plan::new(vec![vec![1], vec![0]]), "of 1"),
    ] {
        match plan.check(&p) {
            Err(AssignError::InvalidPlan { reason }) => assert!(reason.contains(what), "{reason}"),
            other => panic!("{what}: {other:?}"),
        }
    }
    Plan::new(vec![vec![0], vec![0]]).check(&p).unwrap();
}

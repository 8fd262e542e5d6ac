//! The cost-matrix solver (`exact::linear_sum_assignment`) against brute force: rectangular
//! matrices, forbidden pairs, both goals, huge entries, and scipy's pinned cases.

use proptest::prelude::*;
use rand::Rng;
use somkit_assign::exact::{lap, linear_sum_assignment, CostMatrix, Costs, Goal, LapSolution};
use somkit_assign::AssignError;

use crate::common::{close, rng};

const INF: f64 = f64::INFINITY;

/// The best total over every assignment of min(rows, cols) pairs that avoids the forbidden
/// marker, by enumeration; `None` when every assignment uses one.
fn brute(rows: usize, cols: usize, v: &[f64], goal: Goal) -> Option<f64> {
    // Injective maps from the shorter side into the longer one.
    let tall = rows > cols;
    let (r, c) = if tall { (cols, rows) } else { (rows, cols) };
    let entry = |a: usize, b: usize| {
        if tall {
            v[b * cols + a]
        } else {
            v[a * cols + b]
        }
    };
    let sign = match goal {
        Goal::Minimise => 1.0,
        Goal::Maximise => -1.0,
    };
    let mut best: Option<f64> = None;
    let mut stack: Vec<usize> = Vec::new(); // column of each assigned row so far
    let mut next = 0usize; // the next column to try for row stack.len()
    loop {
        if stack.len() == r {
            let total: f64 = stack.iter().enumerate().map(|(a, &b)| entry(a, b)).sum();
            if total.is_finite() && best.is_none_or(|b| sign * total < sign * b) {
                best = Some(total);
            }
        }
        // Advance to the next untried, unused column, backtracking when none is left.
        let mut b = if stack.len() == r { c } else { next };
        while b < c && stack.contains(&b) {
            b += 1;
        }
        if b < c {
            stack.push(b);
            next = 0;
        } else {
            match stack.pop() {
                Some(last) => next = last + 1,
                None => break,
            }
        }
    }
    best
}

/// Checks that `s` is a valid assignment of min(rows, cols) distinct pairs whose cost is
/// the sum of its entries.
fn check_valid(rows: usize, cols: usize, v: &[f64], s: &LapSolution) {
    assert_eq!(s.row_to_col.len(), rows);
    assert_eq!(s.col_to_row.len(), cols);
    let pairs: Vec<(usize, usize)> = s
        .row_to_col
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.map(|j| (i, j)))
        .collect();
    assert_eq!(pairs.len(), rows.min(cols));
    for &(i, j) in &pairs {
        assert_eq!(s.col_to_row[j], Some(i));
    }
    assert_eq!(s.col_to_row.iter().flatten().count(), pairs.len());
    let sum: f64 = pairs.iter().map(|&(i, j)| v[i * cols + j]).sum();
    assert_eq!(s.cost, sum);
}

/// Solves and compares with brute force.
fn agrees_with_brute_force(rows: usize, cols: usize, v: &[f64], goal: Goal) {
    let got = linear_sum_assignment(Costs::new(rows, cols, v).unwrap(), goal);
    match (brute(rows, cols, v, goal), got) {
        (None, Err(AssignError::InfeasibleCosts { pairs })) => {
            assert_eq!(pairs, rows.min(cols))
        }
        (Some(best), Ok(s)) => {
            check_valid(rows, cols, v, &s);
            assert!(
                close(s.cost, best),
                "{rows}x{cols} {goal:?}: {} vs {best}",
                s.cost
            );
        }
        (want, got) => panic!("{rows}x{cols} {goal:?} {v:?}: want {want:?}, got {got:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]
    #[test]
    fn linear_sum_assignment_equals_brute_force(
        rows in 0usize..=6, cols in 0usize..=6, ints in any::<bool>(),
        maximise in any::<bool>(), forbid in 0u32..4,
        vals in proptest::collection::vec(-50.0f64..50.0, 36),
        holes in proptest::collection::vec(0u32..10, 36),
    ) {
        let goal = if maximise { Goal::Maximise } else { Goal::Minimise };
        let marker = if maximise { -INF } else { INF };
        let v: Vec<f64> = (0..rows * cols)
            .map(|k| {
                if holes[k] < forbid * 2 {
                    marker
                } else if ints {
                    (vals[k] / 10.0).round()
                } else {
                    vals[k]
                }
            })
            .collect();
        agrees_with_brute_force(rows, cols, &v, goal);
    }
}

#[test]
fn huge_and_tiny_entries_are_solved_exactly() {
    // Entries near the top of the f64 range are scaled by a power of two; sums of 5
    // entries of at most 3e307 stay finite, so brute force can compare.
    let mut r = rng(21);
    for _ in 0..300 {
        let rows = r.random_range(1..=5);
        let cols = r.random_range(1..=5);
        let v: Vec<f64> = (0..rows * cols)
            .map(|_| match r.random_range(0..4) {
                0 => r.random_range(-3.0..3.0) * 1e307,
                1 => r.random_range(-1.0..1.0) * 1e-300,
                2 => INF,
                _ => r.random_range(-1.0..1.0),
            })
            .collect();
        agrees_with_brute_force(rows, cols, &v, Goal::Minimise);
    }
}

#[test]
fn wide_matrices_equal_their_zero_padded_square() {
    let mut r = rng(22);
    for &(rows, cols) in &[(5, 40), (30, 200), (99, 100), (1, 50)] {
        let v: Vec<f64> = (0..rows * cols).map(|_| r.random::<f64>()).collect();
        let wide =
            linear_sum_assignment(Costs::new(rows, cols, &v).unwrap(), Goal::Minimise).unwrap();
        check_valid(rows, cols, &v, &wide);
        let mut padded = v.clone();
        padded.resize(cols * cols, 0.0);
        let square = lap::solve(&CostMatrix::new(cols, cols, padded).unwrap());
        assert!(close(wide.cost, square.cost), "{rows}x{cols}");
        // The transpose has the same optimum.
        let t: Vec<f64> = (0..cols)
            .flat_map(|j| (0..rows).map(move |i| (i, j)))
            .map(|(i, j)| v[i * cols + j])
            .collect();
        let tall =
            linear_sum_assignment(Costs::new(cols, rows, &t).unwrap(), Goal::Minimise).unwrap();
        check_valid(cols, rows, &t, &tall);
        assert!(close(tall.cost, wide.cost));
    }
}

#[test]
fn a_constant_matrix_is_assigned_on_the_diagonal() {
    for n in [2, 3, 8, 50] {
        let v = vec![1.0; n * n];
        let s = linear_sum_assignment(Costs::new(n, n, &v).unwrap(), Goal::Minimise).unwrap();
        let diagonal: Vec<Option<usize>> = (0..n).map(Some).collect();
        assert_eq!(s.row_to_col, diagonal);
    }
}

#[test]
fn invalid_entries_are_named() {
    let c = |v: &'static [f64]| Costs::new(2, 2, v).unwrap();
    for (values, goal, at) in [
        (&[0.0, 1.0, f64::NAN, 1.0][..], Goal::Minimise, (1, 0)),
        (&[0.0, -INF, 1.0, 1.0][..], Goal::Minimise, (0, 1)),
        (&[0.0, 1.0, 1.0, INF][..], Goal::Maximise, (1, 1)),
    ] {
        match linear_sum_assignment(c(values), goal) {
            Err(e @ AssignError::InvalidCost { row, col, .. }) => {
                assert_eq!((row, col), at);
                assert!(
                    e.to_string().contains("contains invalid numeric entries"),
                    "{e}"
                );
            }
            other => panic!("{values:?}: {other:?}"),
        }
    }
    let e = linear_sum_assignment(c(&[INF, 1.0, INF, 2.0]), Goal::Minimise).unwrap_err();
    assert_eq!(e, AssignError::InfeasibleCosts { pairs: 2 });
    assert!(e.to_string().contains("cost matrix is infeasible"), "{e}");
    assert!(matches!(
        Costs::new(2, 3, &[0.0; 5]),
        Err(AssignError::BadShape { .. })
    ));
}

#[test]
fn scipys_small_cases() {
    // scipy.sparse.csgraph's test cases for linear_sum_assignment: matrix, the chosen
    // entry of each row (minimising; the same matrices negated when maximising).
    let cases: [(usize, usize, Vec<f64>, Vec<f64>); 5] = [
        (
            3,
            3,
            vec![400., 150., 400., 400., 450., 600., 300., 225., 300.],
            vec![150., 400., 300.],
        ),
        (
            3,
            4,
            vec![
                400., 150., 400., 1., 400., 450., 600., 2., 300., 225., 300., 3.,
            ],
            vec![150., 2., 300.],
        ),
        (
            3,
            3,
            vec![10., 10., 8., 9., 8., 1., 9., 7., 4.],
            vec![10., 1., 7.],
        ),
        (
            3,
            4,
            vec![10., 10., 8., 11., 9., 8., 1., 1., 9., 7., 4., 10.],
            vec![10., 1., 4.],
        ),
        (
            3,
            3,
            vec![10., INF, INF, INF, INF, 1., INF, 7., INF],
            vec![10., 1., 7.],
        ),
    ];
    for (rows, cols, v, chosen) in cases {
        for (goal, sign) in [(Goal::Minimise, 1.0), (Goal::Maximise, -1.0)] {
            let v: Vec<f64> = v.iter().map(|x| sign * x).collect();
            let s = linear_sum_assignment(Costs::new(rows, cols, &v).unwrap(), goal).unwrap();
            let got: Vec<f64> = (0..rows)
                .map(|i| sign * v[i * cols + s.row_to_col[i].unwrap()])
                .collect();
            assert_eq!(got, chosen, "{goal:?}");
        }
    }
}

#[test]
fn lap_solve_agrees_with_linear_sum_assignment() {
    let mut r = rng(23);
    for _ in 0..200 {
        let rows = r.random_range(1..=12);
        let cols = r.random_range(1..=12);
        let m = CostMatrix::from_fn(rows, cols, |_, _| r.random_range(0..20) as f64).unwrap();
        let a = lap::solve(&m);
        let b = linear_sum_assignment(m.costs(), Goal::Minimise).unwrap();
        assert_eq!(a, b);
        let max = linear_sum_assignment(m.costs(), Goal::Maximise).unwrap();
        let neg = lap::solve(&m.negated());
        assert_eq!(max.cost, -neg.cost);
    }
}

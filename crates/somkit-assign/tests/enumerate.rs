use rand::Rng;
use somkit_assign::enumerate::{
    arrangement_count, enumerate, factorial, stirling2, EnumerationOptions,
};
use somkit_assign::generate::Generator;
use somkit_assign::{exact, random, stats, AssignError, Assignment};

use crate::common::{all_costs, close, random_instance, rng};

#[test]
fn report_table_1_1_counts() {
    let counts: Vec<u128> = [2, 4, 8, 16, 20]
        .iter()
        .map(|&k| arrangement_count(k, 2).unwrap())
        .collect();
    assert_eq!(counts, vec![2, 14, 254, 65534, 1048574]);
    for (k, want) in [(2, 2u128), (4, 14), (8, 254), (16, 65534), (20, 1048574)] {
        let inst = Generator::new(k, 2).generate(k as u64).unwrap();
        let e = enumerate(&inst, &EnumerationOptions::default().bins(17)).unwrap();
        assert_eq!(e.count, want);
        assert_eq!(e.histogram.total(), want);
    }
}

#[test]
fn stirling_numbers_and_counts() {
    assert_eq!(stirling2(10, 3), Some(9330));
    assert_eq!(stirling2(3, 5), Some(0));
    assert_eq!(factorial(20), Some(2_432_902_008_176_640_000));
    assert_eq!(factorial(35), None);
    // M^K = sum over j of C(M, j) j! S(K, j): for M = 3, K = 5: 243
    let total: u128 = (1..=3u128)
        .map(|j| {
            let c = [0, 3, 3, 1][j as usize];
            c * arrangement_count(5, j as usize).unwrap()
        })
        .sum();
    assert_eq!(total, 243);
    assert_eq!(arrangement_count(200, 100), None);
}

#[test]
fn enumeration_matches_brute_force() {
    let mut r = rng(10);
    for case in 0..300 {
        let k = r.random_range(1..=7);
        let m = r.random_range(1..=k);
        let inst = random_instance(&mut r, k, m);
        let costs = all_costs(&inst);
        let query = exact::solve(&inst).unwrap().assignment;
        let other = random::random_assignment(&inst, case).unwrap();
        let bins = r.random_range(1..40);
        let opts = EnumerationOptions::default()
            .bins(bins)
            .query(query.clone())
            .query(other.clone())
            .parallel(case % 2 == 0);
        let e = enumerate(&inst, &opts).unwrap();
        assert_eq!(e.count, arrangement_count(k, m).unwrap());
        assert_eq!(e.count as usize, costs.len());
        assert_eq!(e.histogram.total(), e.count);
        assert_eq!(e.histogram.underflow + e.histogram.overflow, 0);
        let n = costs.len() as f64;
        let mean = costs.iter().sum::<f64>() / n;
        let var = costs.iter().map(|c| (c - mean) * (c - mean)).sum::<f64>() / n;
        let min = costs.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = costs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let tol = 1e-9 * (1.0 + max);
        assert!((e.min - min).abs() < tol && (e.max - max).abs() < tol);
        assert!((e.mean - mean).abs() < tol, "{} vs {mean}", e.mean);
        assert!((e.variance - var).abs() < 1e-8 * (1.0 + var));
        assert!((e.argmin.cost(&inst) - min).abs() < tol);
        assert!((e.argmax.cost(&inst) - max).abs() < tol);
        e.argmin.check(&inst).unwrap();
        for (rank, a) in e.ranks.iter().zip([&query, &other]) {
            let c = a.cost(&inst);
            let cheaper = costs.iter().filter(|&&x| x < c - 1e-9).count() as u64;
            let not_dearer = costs.iter().filter(|&&x| x <= c + 1e-9).count() as u64;
            assert_eq!(rank.cheaper, cheaper);
            assert_eq!(rank.cheaper + rank.equal, not_dearer);
        }
        assert_eq!(e.ranks[0].cheaper, 0);
    }
}

#[test]
fn histogram_with_a_given_range_counts_outside_values() {
    let inst = Generator::new(6, 6).generate(3).unwrap();
    let full = enumerate(&inst, &EnumerationOptions::default()).unwrap();
    let mid = 0.5 * (full.min + full.max);
    let e = enumerate(
        &inst,
        &EnumerationOptions::default()
            .bins(7)
            .range(mid, full.max + 1.0),
    )
    .unwrap();
    assert_eq!(e.histogram.total(), 720);
    assert!(e.histogram.underflow > 0);
    assert_eq!(e.histogram.overflow, 0);
    let e = enumerate(
        &inst,
        &EnumerationOptions::default()
            .bins(3)
            .range(full.min - 1.0, mid),
    )
    .unwrap();
    assert!(e.histogram.overflow > 0 && e.histogram.underflow == 0);
    assert_eq!(e.histogram.total(), 720);
}

#[test]
fn mean_and_variance_equal_hoeffding_for_square_instances() {
    for n in 1..=9 {
        let inst = Generator::new(n, n).generate(100 + n as u64).unwrap();
        let e = enumerate(&inst, &EnumerationOptions::default()).unwrap();
        let (mean, var) = stats::hoeffding(&inst).unwrap();
        assert!(close(e.mean, mean), "n = {n}");
        assert!(
            (e.variance - var).abs() <= 1e-9 * (1.0 + var),
            "n = {n}: {} vs {var}",
            e.variance
        );
        assert!(close(e.mean, random::expected_random_cost(&inst).unwrap()));
    }
}

#[test]
fn results_do_not_depend_on_threads() {
    let inst = Generator::new(9, 9).generate(8).unwrap();
    let q = Assignment::new((0..9).rev().collect());
    let opts = EnumerationOptions::default().bins(33).query(q);
    let par = enumerate(&inst, &opts).unwrap();
    let seq = enumerate(&inst, &opts.clone().parallel(false)).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| enumerate(&inst, &opts).unwrap());
    assert_eq!(par, seq);
    assert_eq!(par, one);
}

#[test]
fn refuses_before_starting_when_over_the_limit() {
    let inst = Generator::new(13, 13).generate(1).unwrap();
    let err = enumerate(&inst, &EnumerationOptions::default()).unwrap_err();
    assert_eq!(
        err,
        AssignError::TooManyArrangements {
            count: "6227020800".into(),
            limit: 1_000_000_000
        }
    );
    let inst = Generator::new(40, 30).generate(1).unwrap();
    assert!(matches!(
        enumerate(&inst, &EnumerationOptions::default().limit(u128::MAX)),
        Err(AssignError::TooManyArrangements { .. })
    ));
    let inst = Generator::new(2, 2)
        .generate(1)
        .unwrap()
        .with_demands(vec![1, 2])
        .unwrap();
    assert!(enumerate(&inst, &EnumerationOptions::default()).is_err());
    let inst = Generator::new(4, 2).generate(1).unwrap();
    assert!(matches!(
        enumerate(&inst, &EnumerationOptions::default().bins(0)),
        Err(AssignError::InvalidParameter { name: "bins", .. })
    ));
    assert!(matches!(
        enumerate(
            &inst,
            &EnumerationOptions::default().query(Assignment::new(vec![0, 0, 0, 0]))
        ),
        Err(AssignError::InvalidAssignment { .. })
    ));
}

#[test]
fn larger_spaces_agree_with_the_exact_solver() {
    // More than 7 targets: permutation prefixes outside the swap table, and K > M: set
    // partitions times permutations.
    for (k, m, seed) in [(9, 9, 1u64), (9, 8, 2), (10, 8, 3)] {
        let inst = Generator::new(k, m).generate(seed).unwrap();
        let opt = exact::solve(&inst).unwrap();
        let worst = exact::solve_max(&inst).unwrap();
        let e = enumerate(
            &inst,
            &EnumerationOptions::default()
                .bins(50)
                .query(opt.assignment.clone())
                .query(worst.assignment.clone()),
        )
        .unwrap();
        assert_eq!(e.count, arrangement_count(k, m).unwrap());
        assert_eq!(e.histogram.total(), e.count);
        assert!(
            close(e.min, opt.cost) && close(e.max, worst.cost),
            "{k}x{m}"
        );
        assert!(close(e.argmin.cost(&inst), opt.cost));
        assert!(close(e.argmax.cost(&inst), worst.cost));
        e.argmin.check(&inst).unwrap();
        e.argmax.check(&inst).unwrap();
        assert_eq!(e.ranks[0].cheaper, 0);
        assert_eq!(e.ranks[1].cheaper + e.ranks[1].equal, e.count as u64);
        assert!(close(e.mean, random::expected_random_cost(&inst).unwrap()));
    }
}

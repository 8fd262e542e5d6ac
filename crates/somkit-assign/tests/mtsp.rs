//! The depot routing module on generated instances: the checker, the loaders' errors, the
//! validity of every method, the local search, the exact optimum and determinism.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_assign::routing::mtsp::{
    exact, methods, mils, search, som, tsplib, Defect, Method, Metric, MtspError, MtspInstance,
    Objective,
};
use somkit_assign::Point;

/// A random instance: n cities, m salesmen, sometimes on a small grid (ties, coincident
/// points), sometimes with route-size bounds.
fn random_instance(r: &mut ChaCha8Rng, n: usize, m: usize, bounds: bool) -> MtspInstance {
    let grid = r.random_bool(0.3);
    let pts: Vec<Point> = (0..=n)
        .map(|_| {
            if grid {
                Point::new(r.random_range(0..5) as f64, r.random_range(0..5) as f64)
            } else {
                Point::new(r.random_range(0.0..100.0), r.random_range(0.0..100.0))
            }
        })
        .collect();
    let metric = if r.random_bool(0.2) {
        Metric::Att
    } else {
        Metric::Euclidean
    };
    let inst = MtspInstance::new("random", pts, metric, m).unwrap();
    if bounds {
        let lo = r.random_range(1..=n / m);
        let hi = r.random_range(n.div_ceil(m).max(lo)..=n);
        inst.with_route_sizes(lo, hi).unwrap()
    } else {
        inst
    }
}

/// A random valid solution: the cities shuffled, cut into route sizes within the bounds.
fn random_solution(r: &mut ChaCha8Rng, inst: &MtspInstance) -> Vec<Vec<usize>> {
    let (n, m) = (inst.num_cities(), inst.salesmen());
    let mut sizes = vec![inst.min_size(); m];
    for _ in 0..n - m * inst.min_size() {
        let open: Vec<usize> = (0..m).filter(|&k| sizes[k] < inst.max_size()).collect();
        sizes[open[r.random_range(0..open.len())]] += 1;
    }
    let mut cities: Vec<usize> = (1..=n).collect();
    for i in (1..n).rev() {
        cities.swap(i, r.random_range(0..=i));
    }
    let mut it = cities.into_iter();
    sizes
        .iter()
        .map(|&s| it.by_ref().take(s).collect())
        .collect()
}

fn key(inst: &MtspInstance, routes: &[Vec<usize>], objective: Objective) -> (f64, f64) {
    let e = inst.check(routes).unwrap();
    match objective {
        Objective::MinMax => (e.max, e.total),
        Objective::TotalLength => (e.total, e.max),
    }
}

/// The optimum by brute force: every map of cities to routes, every order of each route.
fn brute_force(inst: &MtspInstance, objective: Objective) -> f64 {
    let (n, m) = (inst.num_cities(), inst.salesmen());
    fn best_tour(inst: &MtspInstance, cities: &mut Vec<usize>, k: usize) -> f64 {
        if k == cities.len() {
            return inst.route_length(cities);
        }
        let mut best = f64::INFINITY;
        for i in k..cities.len() {
            cities.swap(k, i);
            best = best.min(best_tour(inst, cities, k + 1));
            cities.swap(k, i);
        }
        best
    }
    let mut best = f64::INFINITY;
    for code in 0..m.pow(n as u32) {
        let mut routes = vec![Vec::new(); m];
        let mut c = code;
        for city in 1..=n {
            routes[c % m].push(city);
            c /= m;
        }
        if routes
            .iter()
            .any(|r| r.len() < inst.min_size() || r.len() > inst.max_size())
        {
            continue;
        }
        let lens: Vec<f64> = routes.iter_mut().map(|r| best_tour(inst, r, 0)).collect();
        let v = match objective {
            Objective::MinMax => lens.iter().copied().fold(0.0, f64::max),
            Objective::TotalLength => lens.iter().sum(),
        };
        best = best.min(v);
    }
    best
}

#[test]
fn att_and_rounded_distances_follow_tsplib() {
    let (a, b) = (Point::new(0.0, 0.0), Point::new(30.0, 40.0));
    // r = sqrt(2500 / 10) = 15.81..., nint 16 >= r: 16.
    assert_eq!(Metric::Att.distance(a, b), 16.0);
    // r = sqrt(1000 / 10) = 10 exactly: 10.
    assert_eq!(Metric::Att.distance(a, Point::new(30.0, 10.0)), 10.0);
    // r = sqrt(1210 / 10) = 11, sqrt(1220 / 10) = 11.04..: nint 11 < r: 12.
    assert_eq!(
        Metric::Att.distance(a, Point::new(0.0, 1220f64.sqrt())),
        12.0
    );
    assert_eq!(
        Metric::EuclideanRounded.distance(a, Point::new(1.0, 1.0)),
        1.0
    );
    assert_eq!(
        Metric::EuclideanRounded.distance(a, Point::new(1.5, 1.5)),
        2.0
    );
    assert_eq!(Metric::Euclidean.distance(a, b), 50.0);
}

#[test]
fn checker_names_each_defect() {
    let pts = (0..5).map(|i| Point::new(i as f64, 0.0)).collect();
    let inst = MtspInstance::new("line", pts, Metric::Euclidean, 2)
        .unwrap()
        .with_route_sizes(1, 3)
        .unwrap();
    let defect = |routes: &[Vec<usize>]| match inst.check(routes) {
        Err(MtspError::InvalidSolution(d)) => d,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        defect(&[vec![1, 2, 3, 4]]),
        Defect::RouteCount {
            expected: 2,
            found: 1
        }
    );
    assert_eq!(
        defect(&[vec![1, 0, 2], vec![3, 4]]),
        Defect::DepotInside {
            route: 0,
            position: 1
        }
    );
    assert_eq!(
        defect(&[vec![1, 2], vec![3, 9]]),
        Defect::UnknownNode { route: 1, node: 9 }
    );
    assert_eq!(
        defect(&[vec![1, 2], vec![3]]),
        Defect::Unvisited {
            cities: vec![4],
            count: 1
        }
    );
    assert_eq!(
        defect(&[vec![1, 2, 2], vec![3, 4]]),
        Defect::Duplicate {
            cities: vec![2],
            count: 1
        }
    );
    assert_eq!(
        defect(&[vec![1, 2, 3, 4], vec![]]),
        Defect::RouteSize {
            route: 0,
            size: 4,
            min: 1,
            max: 3
        }
    );
    let e = inst.check(&[vec![1, 2], vec![3, 4]]).unwrap();
    assert_eq!(
        (e.lengths.clone(), e.max, e.total),
        (vec![4.0, 8.0], 8.0, 12.0)
    );
    assert_eq!(
        MtspError::InvalidSolution(Defect::Unvisited {
            cities: vec![1866],
            count: 1
        })
        .to_string(),
        "invalid solution: 1 cities unvisited [1866]"
    );
}

#[test]
fn impossible_instances_are_refused() {
    let pts: Vec<Point> = (0..4).map(|i| Point::new(i as f64, 1.0)).collect();
    let bad = |r: Result<MtspInstance, MtspError>| {
        assert!(matches!(r, Err(MtspError::InvalidInstance { .. })), "{r:?}")
    };
    bad(MtspInstance::new("x", pts.clone(), Metric::Euclidean, 4));
    bad(MtspInstance::new("x", pts.clone(), Metric::Euclidean, 0));
    bad(MtspInstance::new(
        "x",
        pts[..1].to_vec(),
        Metric::Euclidean,
        1,
    ));
    bad(MtspInstance::new(
        "x",
        vec![Point::new(f64::NAN, 0.0), Point::new(1.0, 0.0)],
        Metric::Att,
        1,
    ));
    let ok = MtspInstance::new("x", pts, Metric::Euclidean, 2).unwrap();
    bad(ok.clone().with_route_sizes(2, 3));
    bad(ok.clone().with_route_sizes(0, 3));
    bad(ok.clone().with_route_sizes(1, 1));
    bad(ok.with_route_sizes(3, 2));
}

/// Malformed files: the error names the format and the line.
#[test]
fn malformed_files_name_the_line() {
    let line_of = |e: MtspError| match e {
        MtspError::Parse {
            format,
            line,
            message,
        } => (format, line, message),
        other => panic!("{other}"),
    };
    let mils_cases: [(&str, usize); 7] = [
        ("", 0),
        ("x EUC_2D\n1 0 0\n", 1),
        ("x GEO 2 1\n1 0 0\n2 1 1\n", 1),
        ("x EUC_2D 2 1\n1 0 0\n\n3 1 1\n", 4),
        ("x EUC_2D 2 1\n1 0 0\n2 1\n", 3),
        ("x EUC_2D 2 1\n1 0 0\n2 1 NaN\n", 3),
        ("x EUC_2D 5 1\n1 0 0\n2 1 1\n", 1),
    ];
    for (text, line) in mils_cases {
        let (format, l, msg) = line_of(mils::parse_instance(text).unwrap_err());
        assert_eq!((format, l), ("MILS instance", line), "{text:?}: {msg}");
    }
    let head = "NAME : t\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n";
    let tsp_cases = [
        (
            format!("{head}FOO : 1\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n3 2 2\nEOF\n"),
            5,
        ),
        ("TYPE : ATSP\n".to_string(), 1),
        ("NAME : t\nNODE_COORD_SECTION\n1 0 0\n".to_string(), 2),
        (format!("{head}NODE_COORD_SECTION\n1 0 0\n2 1 1\n"), 7),
        (format!("{head}NODE_COORD_SECTION\n1 0 0\n3 1 1\n"), 7),
        (format!("{head}SALESMEN : two\n"), 5),
        (
            format!("{head}NODE_COORD_SECTION\n1 0 0\n2 1 1\n3 2 2\nDEPOT_SECTION\n2\n-1\n"),
            10,
        ),
        (format!("{head}EDGE_WEIGHT_TYPE : GEO\n"), 5),
    ];
    for (text, line) in &tsp_cases {
        let (format, l, msg) = line_of(tsplib::parse_problem(text).unwrap_err());
        assert_eq!((format, l), ("TSPLIB problem", *line), "{text:?}: {msg}");
    }
    let (format, l, _) = line_of(tsplib::parse_tour("TOUR_SECTION\n1\n2\nx\n-1\n", 3).unwrap_err());
    assert_eq!((format, l), ("TSPLIB tour", 4));
    let (_, l, _) = line_of(tsplib::parse_tour("TOUR\n1\n", 3).unwrap_err());
    assert_eq!(l, 0);
    let cert = "The objective is:\n12.5\nRoute 0: 0-1-2-0\nRoute 1: 3-4-0\n";
    let (format, l, _) = line_of(mils::parse_certificate(cert).unwrap_err());
    assert_eq!((format, l), ("MILS certificate", 4));
    let (_, l, _) = line_of(mils::parse_certificate("The objective is:\nabc\n").unwrap_err());
    assert_eq!(l, 2);
    assert_eq!(
        mils::parse_instance("x EUC_2D 2 1\n1 0 0\n2 1 z\n")
            .unwrap_err()
            .to_string(),
        "cannot parse the MILS instance file at line 3: bad y coordinate \"z\""
    );
}

#[test]
fn tsplib_reads_the_mtsp_keywords() {
    let text = "NAME: t\nTYPE: TSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: ATT\nSALESMEN: 2\n\
                MTSP_MIN_SIZE: 2\nMTSP_MAX_SIZE: 2\nMTSP_OBJECTIVE: MINSUM\nNODE_COORD_SECTION\n\
                1 0 0\n2 10 0\n3 20 0\n4 0 10\n5 0 20\nDEPOT_SECTION\n1\n-1\nEOF\n";
    let p = tsplib::parse_problem(text).unwrap();
    assert_eq!(p.objective, Some(Objective::TotalLength));
    let inst = p.into_instance(None).unwrap();
    assert_eq!(
        (inst.salesmen(), inst.min_size(), inst.max_size()),
        (2, 2, 2)
    );
    assert_eq!(inst.metric(), Metric::Att);
    let tour = "TOUR_SECTION\n2\n3\n1\n4\n5\n6\n-1\n";
    assert_eq!(
        tsplib::parse_tour(tour, 5).unwrap(),
        vec![vec![3, 4], vec![1, 2]]
    );
}

/// Every method gives valid routes (every city once, depot at both ends, the size bounds)
/// on random instances, for both objectives.
#[test]
fn every_method_gives_valid_routes() {
    let mut r = ChaCha8Rng::seed_from_u64(11);
    for case in 0..24 {
        let n = r.random_range(3..40);
        let m = r.random_range(1..=n.min(6));
        let inst = random_instance(&mut r, n, m, case % 3 == 0);
        let objective = if case % 2 == 0 {
            Objective::MinMax
        } else {
            Objective::TotalLength
        };
        let params = methods::RunParams {
            objective,
            budget: search::Budget::iterations(30),
            seed: case,
        };
        for method in Method::ALL {
            let out = methods::run(&inst, method, &params)
                .unwrap_or_else(|e| panic!("case {case} {method}: {e}"));
            assert_eq!(
                inst.check(&out.routes).unwrap(),
                out.evaluation,
                "case {case} {method}"
            );
        }
    }
}

/// The local search never worsens a solution, whatever the start.
#[test]
fn local_search_never_worsens() {
    let mut r = ChaCha8Rng::seed_from_u64(12);
    for case in 0..60 {
        let n = r.random_range(2..60);
        let m = r.random_range(1..=n.min(8));
        let inst = random_instance(&mut r, n, m, case % 2 == 0);
        let start = random_solution(&mut r, &inst);
        for objective in [Objective::MinMax, Objective::TotalLength] {
            let before = key(&inst, &start, objective);
            let (routes, eval) = search::improve(&inst, objective, start.clone()).unwrap();
            let after = key(&inst, &routes, objective);
            assert_eq!(inst.check(&routes).unwrap(), eval);
            assert!(
                after.0 <= before.0 && (after.0 < before.0 || after.1 <= before.1),
                "case {case} {objective}: {before:?} -> {after:?}"
            );
        }
    }
}

/// The exact enumeration equals a brute force over every map and order.
#[test]
fn exact_matches_brute_force() {
    let mut r = ChaCha8Rng::seed_from_u64(13);
    for case in 0..40 {
        let n = r.random_range(1..=6);
        let m = r.random_range(1..=n.min(3));
        let inst = random_instance(&mut r, n, m, case % 2 == 0);
        for objective in [Objective::MinMax, Objective::TotalLength] {
            let (routes, eval) = exact::solve(&inst, objective).unwrap();
            assert_eq!(inst.check(&routes).unwrap(), eval);
            let brute = brute_force(&inst, objective);
            let v = eval.value(objective);
            assert!(
                (v - brute).abs() <= 1e-9 * (1.0 + brute),
                "case {case}: {v} vs {brute}"
            );
        }
    }
}

/// On tiny instances the baseline finds the exact optimum.
#[test]
fn baseline_finds_the_optimum_of_tiny_instances() {
    let mut r = ChaCha8Rng::seed_from_u64(14);
    for case in 0..40 {
        let n = r.random_range(2..=9);
        let m = r.random_range(1..=n.min(4));
        let inst = random_instance(&mut r, n, m, case % 3 == 0);
        for objective in [Objective::MinMax, Objective::TotalLength] {
            let (_, opt) = exact::solve(&inst, objective).unwrap();
            let params = search::SearchParams::new(objective, search::Budget::iterations(400))
                .with_seed(case);
            let out = search::solve(&inst, &params).unwrap();
            let (h, o) = (out.evaluation.value(objective), opt.value(objective));
            assert!(h >= o - 1e-9 * (1.0 + o), "case {case}: below the optimum");
            assert!(
                h <= o + 1e-9 * (1.0 + o),
                "case {case} {objective}: {h} vs optimum {o}"
            );
        }
    }
}

/// A seed fixes every method's result; a time budget's result is that of the iteration
/// count it reached.
#[test]
fn results_are_deterministic_for_a_seed() {
    let mut r = ChaCha8Rng::seed_from_u64(15);
    let inst = random_instance(&mut r, 60, 4, false);
    for objective in [Objective::MinMax, Objective::TotalLength] {
        let params = methods::RunParams {
            objective,
            budget: search::Budget::iterations(200),
            seed: 9,
        };
        for method in Method::ALL {
            let a = methods::run(&inst, method, &params).unwrap();
            let b = methods::run(&inst, method, &params).unwrap();
            assert_eq!(a.routes, b.routes, "{method}");
        }
        let timed = search::SearchParams::new(
            objective,
            search::Budget::time(std::time::Duration::from_millis(150)),
        )
        .with_seed(4);
        for budget in [
            timed.budget,
            search::Budget::cpu_time(timed.budget.time.unwrap()),
        ] {
            let p = search::SearchParams {
                budget,
                ..timed.clone()
            };
            let t = search::solve(&inst, &p).unwrap();
            let counted = search::SearchParams {
                budget: search::Budget::iterations(t.iterations),
                ..timed.clone()
            };
            assert_eq!(search::solve(&inst, &counted).unwrap().routes, t.routes);
        }
    }
}

#[test]
fn bad_search_parameters_are_refused() {
    let inst = MtspInstance::new(
        "x",
        vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)],
        Metric::Euclidean,
        1,
    )
    .unwrap();
    let none = search::Budget {
        iterations: None,
        time: None,
        clock: search::Clock::Wall,
    };
    let p = search::SearchParams::new(Objective::MinMax, none);
    assert!(matches!(
        search::solve(&inst, &p),
        Err(MtspError::InvalidParameter { name: "budget", .. })
    ));
    let p = search::SearchParams {
        history: 0,
        ..search::SearchParams::new(Objective::MinMax, search::Budget::iterations(1))
    };
    assert!(matches!(
        search::solve(&inst, &p),
        Err(MtspError::InvalidParameter { .. })
    ));
    let many: Vec<Point> = (0..14).map(|i| Point::new(i as f64, 0.0)).collect();
    let big = MtspInstance::new("x", many, Metric::Euclidean, 2).unwrap();
    assert!(matches!(
        exact::solve(&big, Objective::MinMax),
        Err(MtspError::InvalidParameter { .. })
    ));
}

/// The elastic tour visits every city once, and on cities round a circle (given in a
/// shuffled order) it finds the circle: the shortest tour.
#[test]
fn elastic_tour_follows_a_circle() {
    let mut r = ChaCha8Rng::seed_from_u64(16);
    let n = 60;
    let mut angles: Vec<f64> = (0..n)
        .map(|k| std::f64::consts::TAU * k as f64 / n as f64)
        .collect();
    for i in (1..n).rev() {
        angles.swap(i, r.random_range(0..=i));
    }
    let pts: Vec<Point> = angles
        .iter()
        .map(|a| Point::new(50.0 + 40.0 * a.cos(), 50.0 + 40.0 * a.sin()))
        .collect();
    let inst = MtspInstance::new("circle", pts, Metric::Euclidean, 1).unwrap();
    let order = som::tour_order(&inst, &som::TourParams::default()).unwrap();
    let mut sorted = order.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, (1..n).collect::<Vec<_>>());
    let polygon = n as f64 * 2.0 * 40.0 * (std::f64::consts::PI / n as f64).sin();
    let len = inst.route_length(&order);
    assert!((len - polygon).abs() < 1e-9 * polygon, "{len} vs {polygon}");
}

#[test]
fn bad_tour_parameters_are_refused() {
    let pts: Vec<Point> = (0..5).map(|i| Point::new(i as f64, 0.0)).collect();
    let inst = MtspInstance::new("x", pts, Metric::Euclidean, 2).unwrap();
    let base = som::TourParams::default();
    for bad in [
        som::TourParams {
            neurons_per_node: 0.5,
            ..base.clone()
        },
        som::TourParams {
            epochs: 0,
            ..base.clone()
        },
        som::TourParams {
            mu1: 0.9,
            ..base.clone()
        },
        som::TourParams {
            g0: 0.0,
            ..base.clone()
        },
        som::TourParams {
            g1: f64::NAN,
            ..base.clone()
        },
        som::TourParams {
            balance: -1.0,
            ..base.clone()
        },
        som::TourParams {
            runs: 0,
            ..base.clone()
        },
    ] {
        assert!(matches!(
            som::tour(&inst, Objective::MinMax, &bad),
            Err(MtspError::InvalidParameter { .. })
        ));
    }
}

/// Several runs keep the best split of their seeds: never worse than the first run alone,
/// and the petals' balance keeps the routes valid.
#[test]
fn elastic_tour_runs_keep_the_best() {
    let mut r = ChaCha8Rng::seed_from_u64(17);
    for case in 0..6 {
        let n = r.random_range(10..50);
        let m = r.random_range(2..=5);
        let inst = random_instance(&mut r, n, m, case % 2 == 0);
        let one = som::TourParams {
            petals: true,
            balance: 1.0,
            seed: case,
            ..som::TourParams::default()
        };
        let many = som::TourParams {
            runs: 3,
            ..one.clone()
        };
        let a = som::tour(&inst, Objective::MinMax, &one).unwrap();
        let b = som::tour(&inst, Objective::MinMax, &many).unwrap();
        assert_eq!(inst.check(&a.routes).unwrap(), a.evaluation);
        assert_eq!(inst.check(&b.routes).unwrap(), b.evaluation);
        assert!(b.evaluation.max <= a.evaluation.max, "case {case}");
    }
}

/// Turning the petals' start by a seeded angle keeps the routes valid and is fixed by the
/// seed, and every seed's order visits every city once.
#[test]
fn elastic_tour_spin_is_seeded() {
    let mut r = ChaCha8Rng::seed_from_u64(18);
    for case in 0..6 {
        let n = r.random_range(10..40);
        let m = r.random_range(2..=4);
        let inst = random_instance(&mut r, n, m, case % 2 == 0);
        let spun = som::TourParams {
            petals: true,
            balance: 1.0,
            spin: true,
            epochs: 40,
            seed: case,
            ..som::TourParams::default()
        };
        let a = som::tour(&inst, Objective::MinMax, &spun).unwrap();
        let b = som::tour(&inst, Objective::MinMax, &spun).unwrap();
        assert_eq!(inst.check(&a.routes).unwrap(), a.evaluation, "case {case}");
        assert_eq!(a.routes, b.routes, "case {case}");
        let orders: Vec<Vec<usize>> = (0..4)
            .map(|seed| {
                som::tour_order(
                    &inst,
                    &som::TourParams {
                        seed,
                        ..spun.clone()
                    },
                )
                .unwrap()
            })
            .collect();
        for order in &orders {
            let mut sorted = order.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (1..=n).collect::<Vec<_>>(), "case {case}");
        }
    }
}

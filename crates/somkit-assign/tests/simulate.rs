use std::path::PathBuf;

use proptest::prelude::*;
use rand::Rng;
use somkit_assign::plan::{Problem, Regime};
use somkit_assign::routing::{self, Objective};
use somkit_assign::simulate::{
    compare, run, standard_planners, BaselinePlanner, Event, RegimeChoice, RunOptions, Scenario,
    SimulationResult, SomPlanner, Status,
};
use somkit_assign::som::KmNeuronParams;
use somkit_assign::{AssignError, Point, Role};

use crate::common::rng;

fn scenario_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/scenarios")
}

fn shipped() -> Vec<(String, Scenario)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(scenario_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(&f).unwrap();
            let s = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{f:?}: {e}"));
            (f.file_stem().unwrap().to_string_lossy().into_owned(), s)
        })
        .collect()
}

fn load(name: &str) -> Scenario {
    shipped()
        .into_iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no scenario {name}"))
        .1
}

/// The step robot `k` broke down, if it did.
fn breakdown_step(s: &Scenario, k: usize) -> Option<usize> {
    s.events
        .iter()
        .filter_map(|e| match e {
            Event::Breakdown { at, robots } if robots.contains(&k) => Some(*at),
            _ => None,
        })
        .min()
}

/// Everything a finished run must satisfy, checked from its outputs alone.
fn check_run(s: &Scenario, r: &SimulationResult) {
    let k = s.robots.len();
    let m = s.total_targets();
    let last = r.status.step();
    assert_eq!(r.trajectories.len(), k);
    assert_eq!(r.target_tracks.len(), m);
    for (i, t) in r.trajectories.iter().enumerate() {
        assert_eq!(t.len(), last + 1);
        assert_eq!(t[0], s.robots[i]);
        // No robot is faster than its speed, and none moves after it broke down.
        let mut poly = 0.0;
        for (step, w) in t.windows(2).enumerate() {
            let d = w[0].distance(w[1]);
            poly += d;
            assert!(
                d <= s.speed + 1e-12,
                "robot {i} jumps {d} in step {}",
                step + 1
            );
            if let Some(b) = breakdown_step(s, i) {
                if step + 1 >= b {
                    assert_eq!(d, 0.0, "broken robot {i} moved in step {}", step + 1);
                }
            }
        }
        assert!(poly <= r.travelled[i] + 1e-9);
    }
    assert!((r.total_distance - r.travelled.iter().sum::<f64>()).abs() < 1e-9);
    assert_eq!(
        r.broken_robots,
        (0..k)
            .filter(|&i| breakdown_step(s, i).is_some_and(|b| b <= last))
            .collect::<Vec<_>>()
    );
    let demand = |j: usize| -> usize {
        if j < s.targets.len() {
            s.demand(j)
        } else {
            let mut n = s.targets.len();
            for e in &s.events {
                if let Event::NewTarget { demand, .. } = e {
                    if n == j {
                        return *demand;
                    }
                    n += 1;
                }
            }
            unreachable!()
        }
    };
    for j in 0..m {
        let v = &r.visits[j];
        let mut robots: Vec<usize> = v.iter().map(|x| x.robot).collect();
        robots.sort();
        robots.dedup();
        assert_eq!(
            robots.len(),
            v.len(),
            "target {j} visited twice by one robot"
        );
        assert!(v.len() <= demand(j));
        for x in v {
            // The robot was there, working, at that step (it may have gone on since).
            let at = r.target_tracks[j][x.step].expect("visited before it appeared");
            assert!(r.trajectories[x.robot][x.step].distance(at) <= s.speed + 1e-9);
            assert!(breakdown_step(s, x.robot).is_none_or(|b| x.step < b));
        }
    }
    match &r.status {
        Status::Completed { step } => {
            for j in 0..m {
                assert_eq!(r.visits[j].len(), demand(j), "target {j} short");
                assert!(r.done_at[j].is_some_and(|d| d <= *step));
            }
            assert_eq!(r.done_at.iter().flatten().max(), Some(step));
        }
        Status::Infeasible { step, shortfalls } => {
            assert!(!shortfalls.is_empty());
            for f in shortfalls {
                assert!(f.needs > f.available);
                if let Some(j) = f.target {
                    // Checked independently: robots working at that step that have not
                    // visited target j.
                    let working = (0..k)
                        .filter(|&i| breakdown_step(s, i).is_none_or(|b| b > *step))
                        .filter(|&i| !r.visits[j].iter().any(|x| x.robot == i))
                        .count();
                    assert_eq!(f.available, working);
                    assert_eq!(f.needs, demand(j) - r.visits[j].len());
                }
            }
        }
        Status::TimedOut { step } => assert_eq!(*step, s.max_steps),
    }
}

#[test]
fn every_shipped_scenario_is_served_or_said_impossible_by_every_planner() {
    let all = shipped();
    assert!(all.len() >= 6);
    for (name, s) in &all {
        for mut p in standard_planners(1).unwrap() {
            let r = run(s, p.as_mut(), &RunOptions::default()).unwrap();
            check_run(s, &r);
            if name == "infeasible" {
                assert!(matches!(r.status, Status::Infeasible { .. }), "{name}");
            } else {
                assert!(
                    r.status.is_completed(),
                    "{name} / {}: {:?}",
                    r.planner,
                    r.status
                );
            }
        }
    }
}

#[test]
fn the_impossible_scenario_names_the_target_that_falls_short() {
    let s = load("infeasible");
    let r = run(
        &s,
        &mut BaselinePlanner::new(Objective::TotalLength),
        &RunOptions::default(),
    )
    .unwrap();
    match &r.status {
        Status::Infeasible { step, shortfalls } => {
            assert_eq!(*step, 10);
            assert_eq!(shortfalls.len(), 1);
            assert_eq!(shortfalls[0].target, Some(0));
            assert_eq!((shortfalls[0].needs, shortfalls[0].available), (3, 2));
        }
        other => panic!("{other:?}"),
    }
    // In assignment mode the total demand falls short.
    let mut a = s.clone();
    a.mode = RegimeChoice::Assignment;
    let r = run(
        &a,
        &mut BaselinePlanner::new(Objective::TotalLength),
        &RunOptions::default(),
    )
    .unwrap();
    match &r.status {
        Status::Infeasible { shortfalls, .. } => {
            assert_eq!(shortfalls[0].target, None);
            assert_eq!((shortfalls[0].needs, shortfalls[0].available), (4, 2));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn after_two_breakdowns_the_idle_robots_take_over() {
    let s = load("breakdown");
    for mut p in standard_planners(3).unwrap() {
        let r = run(&s, p.as_mut(), &RunOptions::default()).unwrap();
        check_run(&s, &r);
        assert!(r.status.is_completed());
        assert_eq!(r.broken_robots, vec![0, 6]);
        // 8 robots left for a demand of 8: nobody idle, no broken robot's visit counted.
        assert!(
            r.idle_robots.is_empty(),
            "{}: {:?}",
            r.planner,
            r.idle_robots
        );
        assert!(r.plans >= 2);
    }
}

#[test]
fn demands_are_met_and_two_robots_stay_idle() {
    let s = load("demands");
    for mut p in standard_planners(2).unwrap() {
        let r = run(&s, p.as_mut(), &RunOptions::default()).unwrap();
        check_run(&s, &r);
        assert_eq!(r.idle_robots.len(), 2, "{}", r.planner);
        assert_eq!(r.regimes.routing, 0);
    }
}

#[test]
fn a_static_run_travels_exactly_its_plan() {
    let s = load("routing_3x30");
    let p = Problem::new(
        s.robots.clone(),
        s.targets.clone(),
        vec![1; s.targets.len()],
        Regime::Routing,
    )
    .unwrap();
    for obj in [Objective::TotalLength, Objective::MinMax] {
        let plan = routing::solve(&p, obj).unwrap();
        let r = run(&s, &mut BaselinePlanner::new(obj), &RunOptions::default()).unwrap();
        assert_eq!(r.plans, 1);
        assert!((r.total_distance - plan.total).abs() < 1e-9);
        assert!((r.max_path - plan.max).abs() < 1e-9);
        assert_eq!(
            r.completion_step(),
            Some((plan.max / s.speed - 1e-9).ceil() as usize)
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_run_and_another_seed_another_walk() {
    let s = load("moving");
    let go = |seed: u64| {
        let mut p = SomPlanner::new(KmNeuronParams::default().with_seed(seed)).unwrap();
        run(&s.clone().with_seed(seed), &mut p, &RunOptions::default()).unwrap()
    };
    let (a, b) = (go(5), go(5));
    assert_eq!(a, b);
    let c = go(6);
    assert_ne!(a.target_tracks[0][20], c.target_tracks[0][20]);
    // The walk does not depend on the planner.
    let e = run(
        &s.clone().with_seed(5),
        &mut BaselinePlanner::new(Objective::MinMax),
        &RunOptions::default(),
    )
    .unwrap();
    let n = e.target_tracks[0].len().min(a.target_tracks[0].len());
    assert_eq!(e.target_tracks[0][..n], a.target_tracks[0][..n]);
    let (_, c1) = compare(&s, 9).unwrap();
    let (_, c2) = compare(&s, 9).unwrap();
    assert_eq!(c1, c2);
}

#[test]
fn moving_targets_stay_in_bounds_and_paths_end_at_their_last_waypoint() {
    let mut s = load("moving");
    s.max_steps = 400;
    // Nobody catches anything: one robot far away and slow.
    s.robots = vec![Point::new(-50.0, -50.0)];
    s.demands = None;
    s.speed = 1e-3;
    s.mode = RegimeChoice::Routing;
    let r = run(
        &s,
        &mut BaselinePlanner::new(Objective::TotalLength),
        &RunOptions::default(),
    )
    .unwrap();
    assert_eq!(r.status, Status::TimedOut { step: 400 });
    let b = s.bounds.unwrap();
    for track in &r.target_tracks {
        for p in track.iter().flatten() {
            assert!(p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y);
        }
    }
    for e in &s.events {
        if let Event::Path {
            target, waypoints, ..
        } = e
        {
            assert_eq!(
                r.target_tracks[*target].last().unwrap().unwrap(),
                *waypoints.last().unwrap()
            );
        }
    }
}

#[test]
fn new_targets_are_served_after_they_appear() {
    let s = load("appearing");
    for mut p in standard_planners(4).unwrap() {
        let r = run(&s, p.as_mut(), &RunOptions { frame_every: 10 }).unwrap();
        check_run(&s, &r);
        assert!(r.visits[3].iter().all(|v| v.step >= 15));
        assert!(r.visits[4].iter().all(|v| v.step >= 40));
        assert_eq!(r.visits[4].len(), 2);
        assert!(r.target_tracks[3][14].is_none() && r.target_tracks[3][15].is_some());
        assert_eq!(r.frames[0].step, 0);
        assert_eq!(r.frames.last().unwrap().step, r.status.step());
        assert!(r
            .frames
            .iter()
            .all(|f| f.step % 10 == 0 || f.step == r.status.step()));
    }
}

#[test]
fn forced_routing_lets_one_robot_serve_several_targets() {
    let mut s = load("demands");
    s.mode = RegimeChoice::Routing;
    s.robots.truncate(3);
    let r = run(
        &s,
        &mut SomPlanner::new(KmNeuronParams::default()).unwrap(),
        &RunOptions::default(),
    )
    .unwrap();
    check_run(&s, &r);
    assert!(r.status.is_completed());
    assert_eq!(r.regimes.assignment, 0);
}

fn random_scenario(seed: u64) -> Scenario {
    let mut r = rng(seed);
    let k = r.random_range(1..=6);
    let m = r.random_range(1..=6);
    let mut p = || Point::new(r.random::<f64>(), r.random::<f64>());
    let robots: Vec<Point> = (0..k).map(|_| p()).collect();
    let targets: Vec<Point> = (0..m).map(|_| p()).collect();
    let mut r = rng(seed ^ 0x5eed);
    let demands: Vec<usize> = (0..m).map(|_| r.random_range(1..=k.min(3))).collect();
    let mut events = Vec::new();
    if r.random_bool(0.6) {
        let robots = (0..k).filter(|_| r.random_bool(0.4)).collect();
        events.push(Event::Breakdown {
            at: r.random_range(0..30),
            robots,
        });
    }
    if r.random_bool(0.4) {
        events.push(Event::RandomWalk {
            at: 0,
            targets: (0..m).filter(|_| r.random_bool(0.5)).collect(),
            step: 0.01,
            until: Some(r.random_range(0..60)),
        });
    }
    if r.random_bool(0.3) {
        events.push(Event::NewTarget {
            at: r.random_range(0..40),
            position: Point::new(r.random::<f64>(), r.random::<f64>()),
            demand: 1,
        });
    }
    let mode = [
        RegimeChoice::Auto,
        RegimeChoice::Auto,
        RegimeChoice::Assignment,
        RegimeChoice::Routing,
    ][r.random_range(0..4)];
    Scenario {
        name: format!("random {seed}"),
        description: String::new(),
        robots,
        targets,
        demands: Some(demands),
        speed: 0.05,
        max_steps: 3000,
        seed,
        mode,
        bounds: None,
        events,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn random_scenarios_are_served_or_said_impossible(seed in any::<u64>()) {
        let s = random_scenario(seed);
        s.check().unwrap();
        let text = s.to_json();
        prop_assert_eq!(Scenario::from_json(&text).unwrap(), s.clone());
        let mut planners = standard_planners(seed).unwrap();
        for p in planners.iter_mut() {
            let r = run(&s, p.as_mut(), &RunOptions { frame_every: 0 }).unwrap();
            check_run(&s, &r);
            prop_assert!(r.frames.is_empty());
            prop_assert!(!matches!(r.status, Status::TimedOut { .. }), "{:?}", r.status);
            // With no breakdown and total demand the robots can carry, it completes.
            let broken = s.events.iter().any(|e| matches!(e, Event::Breakdown { robots, .. } if !robots.is_empty()));
            let fits = match s.mode {
                RegimeChoice::Assignment => s.total_targets() == s.targets.len()
                    && s.demands.as_ref().unwrap().iter().sum::<usize>() <= s.robots.len(),
                _ => true,
            };
            if !broken && fits {
                prop_assert!(r.status.is_completed(), "{:?}", r.status);
            }
        }
    }
}

#[test]
fn bad_scenarios_get_named_errors() {
    let base = r#""robots": [[0, 0], [1, 0]], "targets": [[0, 1]], "speed": 0.1"#;
    let parse = |extra: &str| Scenario::from_json(&format!("{{{base}{extra}}}"));
    assert!(parse("").is_ok());
    match parse(r#", "events": [{"type": "breakdown", "at": 4, "robots": [2]}]"#) {
        Err(AssignError::UnknownIndex {
            role: Role::Robot,
            index: 2,
            count: 2,
            context,
        }) => assert!(context.contains("breakdown event at step 4")),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        parse(
            r#", "events": [{"type": "path", "at": 0, "target": 1, "waypoints": [[0, 0]], "speed": 0.1}]"#
        ),
        Err(AssignError::UnknownIndex {
            role: Role::Target,
            ..
        })
    ));
    // A new target's number can be named.
    assert!(parse(r#", "events": [{"type": "new_target", "at": 3, "position": [1, 1]}, {"type": "path", "at": 0, "target": 1, "waypoints": [[0, 0]], "speed": 0.1}]"#).is_ok());
    assert!(matches!(
        Scenario::from_json(r#"{"robots": [[0, 0]], "targets": [[0, 1]], "speed": 0}"#),
        Err(AssignError::InvalidParameter { name: "speed", .. })
    ));
    assert!(matches!(
        parse(r#", "demands": [1, 2]"#),
        Err(AssignError::DemandCountMismatch { .. })
    ));
    assert!(matches!(
        parse(r#", "demands": [0]"#),
        Err(AssignError::ZeroDemand { target: 0 })
    ));
    assert!(matches!(
        parse(r#", "colour": "red""#),
        Err(AssignError::Parse { format: "JSON", .. })
    ));
    assert!(matches!(
        parse(r#", "events": [{"type": "explode", "at": 1}]"#),
        Err(AssignError::Parse { .. })
    ));
    assert!(matches!(
        parse(r#", "bounds": {"min": [1, 1], "max": [0, 0]}"#),
        Err(AssignError::InvalidScenario { .. })
    ));
    assert!(matches!(
        parse(
            r#", "events": [{"type": "random_walk", "at": 5, "targets": [0], "step": 0.1, "until": 2}]"#
        ),
        Err(AssignError::InvalidScenario { .. })
    ));
    assert!(matches!(
        Scenario::from_json(r#"{"robots": [], "targets": [[0, 1]], "speed": 1}"#),
        Err(AssignError::NoRobots)
    ));
    assert!(matches!(
        Scenario::from_json(r#"{"robots": [[0, 0]], "speed": 1}"#),
        Err(AssignError::NoTargets)
    ));
}

#[test]
fn the_min_max_baseline_is_the_exact_bottleneck_assignment() {
    use somkit_assign::simulate::Planner;
    let mut r = rng(70);
    for _ in 0..300 {
        let k = r.random_range(1..=6);
        let m = r.random_range(1..=k);
        let p = crate::routing::random_problem(&mut r, k, m, Regime::Assignment);
        let plan = BaselinePlanner::new(Objective::MinMax).plan(&p).unwrap();
        plan.check(&p).unwrap();
        let (max, total) = (plan.max_length(&p), plan.total_length(&p));
        let inst = somkit_assign::Instance::new(p.robots().to_vec(), p.targets().to_vec())
            .unwrap()
            .with_demands(p.needs().to_vec())
            .unwrap();
        let need = p.needs().to_vec();
        let mut best = (f64::INFINITY, f64::INFINITY);
        crate::common::brute_force(&inst, true, &|c| c == need.as_slice(), &mut |cost, a| {
            let mx = a
                .iter()
                .enumerate()
                .filter_map(|(i, t)| t.map(|j| inst.distance(i, j)))
                .fold(0.0, f64::max);
            if (mx, cost) < best {
                best = (mx, cost);
            }
        });
        assert!((max - best.0).abs() < 1e-9, "{max} vs {best:?}");
        assert!((total - best.1).abs() < 1e-9, "{total} vs {best:?}");
        let exact = BaselinePlanner::new(Objective::TotalLength)
            .plan(&p)
            .unwrap();
        assert!(exact.total_length(&p) <= total + 1e-9);
    }
}

use somkit_forage::experiment::{method_seed, run_one};
use somkit_forage::path::{nearest, shortest_path};
use somkit_forage::policy::{AssignerParams, SomModel};
use somkit_forage::{Cell, Method, MethodConfig, Workspace};

use crate::common::{open_layout, scenario};

#[test]
fn every_planner_but_random_reaches_every_target_in_an_open_world() {
    let layout = open_layout(12, 3, 4);
    let configs = [
        ("defaults", MethodConfig::default()),
        ("repaired", MethodConfig::repaired()),
        ("calibrated", MethodConfig::calibrated()),
        ("tuned", MethodConfig::tuned()),
    ];
    for (label, config) in configs {
        for method in Method::ALL {
            // Random search is not complete by design. FCGA is complete only as calibrated:
            // with reach radius 0 it can circle a target, with the centre pull on every
            // chromosome it can park the team at the centre (both pinned below), and tuned
            // its sharp u1 and u3 can hold a robot out of a district where a target lies
            // (crate README).
            if method == Method::Random || (method == Method::Fcga && label != "calibrated") {
                continue;
            }
            for rep in 0..10 {
                let s = layout.generate(2, rep).unwrap();
                let cells = s.workspace().cells();
                let s = s.with_max_steps(cells).unwrap();
                let r = run_one(&s, method, &config, method_seed(2, rep, method)).unwrap();
                assert!(
                    r.outcome.is_completed(),
                    "{method} ({label}) rep {rep}: {:?}",
                    r.outcome
                );
            }
        }
    }
}

#[test]
fn faithful_fcga_can_circle_a_target_without_stepping_on_it() {
    // Pins the plateau of eq. (1) that MethodConfig::repaired() works around: with
    // reach radius 0 some open-world runs end at the cap beside a target.
    let layout = open_layout(12, 3, 4);
    let config = MethodConfig::default();
    let failed = (0..10)
        .filter(|&rep| {
            let s = layout.generate(2, rep).unwrap();
            let r = run_one(&s, Method::Fcga, &config, method_seed(2, rep, Method::Fcga)).unwrap();
            !r.outcome.is_completed()
        })
        .count();
    assert!(
        failed > 0,
        "the faithful FCGA completed every open-world run"
    );
}

#[test]
fn fcgas_centre_pull_can_park_the_team_at_the_centre() {
    // Eq. (17)'s u4 = 1/Σ|p_i − p0| grows without bound near the centre, so once the team
    // gathers there, n·w2·u4 outweighs the field of a target 8.5 cells away.
    let layout = open_layout(12, 3, 4);
    let s = layout.generate(2, 6).unwrap().with_max_steps(169).unwrap();
    let config = MethodConfig::repaired();
    let r = run_one(&s, Method::Fcga, &config, method_seed(2, 6, Method::Fcga)).unwrap();
    assert!(!r.outcome.is_completed());
    let centre = s.workspace().centre();
    for t in &r.trajectories {
        assert!(t.last().unwrap().distance_to(centre) < 2.0);
    }
}

#[test]
fn the_sweep_visits_every_cell_of_an_open_world() {
    let s = scenario(
        r#"{"width": 8, "height": 5, "robots": [[0, 0], [8, 5]], "targets": [[7, 0]], "max_steps": 100}"#,
    );
    let mut sweep = somkit_forage::policy::Sweep::new(&s);
    let covered: usize = (0..2).map(|i| sweep.order(i).len()).sum();
    assert_eq!(covered, s.workspace().cells());
    let r = somkit_forage::run(&s, &mut sweep, &Default::default()).unwrap();
    assert!(r.outcome.is_completed());
}

#[test]
fn a_star_takes_the_fewest_moves_around_known_obstacles() {
    let ws = Workspace::new(10, 10).unwrap();
    let open = |_: Cell| false;
    for (a, b) in [((0, 0), (10, 10)), ((3, 7), (9, 1)), ((5, 5), (5, 0))] {
        let (a, b) = (Cell::new(a.0, a.1), Cell::new(b.0, b.1));
        let p = shortest_path(&ws, &open, a, b).unwrap();
        assert_eq!(p.len() as i32 - 1, a.chebyshev(b));
    }
    let wall = |c: Cell| c.x == 5 && c.y < 10;
    let p = shortest_path(&ws, &wall, Cell::new(0, 0), Cell::new(10, 0)).unwrap();
    assert!(p.iter().all(|&c| !wall(c)));
    assert_eq!(p.len() - 1, 20);
    let closed = |c: Cell| c.x == 5;
    assert!(shortest_path(&ws, &closed, Cell::new(0, 0), Cell::new(10, 0)).is_none());
    let to_edge = nearest(&ws, &open, Cell::new(3, 3), &|c| c.x == 10).unwrap();
    assert_eq!(to_edge.len() - 1, 7);
}

#[test]
fn the_k_neuron_som_refuses_fewer_robots_than_targets_and_auto_switches() {
    let s = scenario(include_str!(
        "../../../data/forage/fig5_random_locations.json"
    ));
    let config = MethodConfig {
        assigner: AssignerParams {
            model: SomModel::KNeuron,
            ..AssignerParams::default()
        },
        ..MethodConfig::default()
    };
    let err = run_one(&s, Method::SomOracle, &config, 1).unwrap_err();
    assert!(err
        .to_string()
        .contains("K-neuron SOM gives each robot one target"));
    let r = run_one(&s, Method::SomOracle, &MethodConfig::default(), 1).unwrap();
    assert!(r.outcome.is_completed());
}

#[test]
fn the_oracles_replan_when_robots_break_down() {
    let s = scenario(include_str!("../../../data/forage/fig12_breakdowns.json"));
    for method in [
        Method::SomOracle,
        Method::ExactOracle,
        Method::SomSensed,
        Method::ExactSensed,
    ] {
        let r = run_one(&s, method, &MethodConfig::default(), 4).unwrap();
        assert!(r.outcome.is_completed(), "{method}: {:?}", r.outcome);
        assert!(
            r.diagnostics.plans >= 2,
            "{method} planned {} times",
            r.diagnostics.plans
        );
        if r.outcome.steps() > 10 {
            assert_eq!(r.broken_after[3], Some(10), "{method}");
            let after: std::collections::HashSet<_> = r.trajectories[3][10..].iter().collect();
            assert_eq!(after.len(), 1, "{method}: the broken robot stays");
        }
    }
}

#[test]
fn targets_inside_the_linked_obstacles_are_reached_around_them() {
    let s = scenario(include_str!(
        "../../../data/forage/fig13_linked_obstacles.json"
    ));
    for method in [Method::SomOracle, Method::ExactOracle, Method::Sweep] {
        let r = run_one(&s, method, &MethodConfig::default(), 5).unwrap();
        assert!(r.outcome.is_completed(), "{method}: {:?}", r.outcome);
        for t in &r.trajectories {
            assert!(t.iter().all(|c| !s.obstacles().contains(c)));
        }
    }
}

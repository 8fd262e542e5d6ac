use somkit_forage::policy::Sweep;
use somkit_forage::{
    run, Cell, Dir8, FailReason, Observation, Outcome, Policy, Result, RunOptions,
};

use crate::common::scenario;

/// Plays a fixed list of moves (one per robot per step), then stays.
struct Script(Vec<Vec<Option<Dir8>>>);

impl Policy for Script {
    fn name(&self) -> String {
        "script".into()
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        Ok(self
            .0
            .get(obs.step() - 1)
            .cloned()
            .unwrap_or_else(|| vec![None; obs.num_robots()]))
    }
}

#[test]
fn moves_follow_the_papers_codes() {
    let offsets: Vec<(i32, i32)> = (0..8).map(|c| Dir8::from_code(c).offset()).collect();
    assert_eq!(
        offsets,
        [
            (1, 0),
            (1, 1),
            (0, 1),
            (-1, 1),
            (-1, 0),
            (-1, -1),
            (0, -1),
            (1, -1)
        ]
    );
    for d in Dir8::ALL {
        assert_eq!(Dir8::from_code(u64::from(d.code())), d);
        assert_eq!(
            Dir8::between(Cell::new(3, 3), Cell::new(3, 3).step(d)),
            Some(d)
        );
    }
}

#[test]
fn borders_and_obstacles_stop_a_move_and_count_a_collision() {
    let s = scenario(
        r#"{"width": 4, "height": 4, "robots": [[0, 0]], "targets": [[4, 4]], "obstacles": [[1, 1]], "max_steps": 3}"#,
    );
    let moves = vec![
        vec![Some(Dir8::West)],      // out of the grid: stays
        vec![Some(Dir8::NorthEast)], // onto the obstacle: stays
        vec![Some(Dir8::North)],     // free: moves
    ];
    let r = run(&s, &mut Script(moves), &RunOptions::default()).unwrap();
    assert_eq!(
        r.trajectories[0],
        vec![
            Cell::new(0, 0),
            Cell::new(0, 0),
            Cell::new(0, 0),
            Cell::new(0, 1)
        ]
    );
    assert_eq!(r.collisions, vec![2]);
    assert_eq!(r.travelled, vec![1.0]);
}

#[test]
fn diagonal_moves_have_length_root_two_and_robots_may_share_cells() {
    let s = scenario(
        r#"{"width": 4, "height": 4, "robots": [[0, 0], [0, 0]], "targets": [[4, 4]], "max_steps": 2}"#,
    );
    let moves = vec![vec![Some(Dir8::NorthEast), Some(Dir8::NorthEast)]; 2];
    let r = run(&s, &mut Script(moves), &RunOptions::default()).unwrap();
    assert_eq!(r.trajectories[0], r.trajectories[1]);
    assert!((r.travelled[0] - 2.0 * 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn a_target_reached_is_removed_and_the_run_ends_with_the_last() {
    let s =
        scenario(r#"{"width": 4, "height": 4, "robots": [[0, 0]], "targets": [[1, 0], [2, 0]]}"#);
    let moves = vec![vec![Some(Dir8::East)]; 2];
    let r = run(&s, &mut Script(moves), &RunOptions::default()).unwrap();
    assert_eq!(r.outcome, Outcome::Completed { steps: 2 });
    assert_eq!(r.found_at, vec![Some(1), Some(2)]);
    assert_eq!(r.found_by, vec![Some(0), Some(0)]);
}

#[test]
fn the_reach_radius_counts_the_orthogonal_neighbours() {
    let s = scenario(
        r#"{"width": 4, "height": 4, "robots": [[0, 0]], "targets": [[2, 0]], "max_steps": 3}"#,
    );
    let moves = vec![vec![Some(Dir8::East)], vec![Some(Dir8::North)]];
    let r = run(
        &s,
        &mut Script(moves.clone()),
        &RunOptions { reach_radius: 1.0 },
    )
    .unwrap();
    assert_eq!(
        r.outcome,
        Outcome::Completed { steps: 1 },
        "(1, 0) is next to (2, 0)"
    );
    let r = run(&s, &mut Script(moves), &RunOptions::default()).unwrap();
    assert!(!r.outcome.is_completed());
}

#[test]
fn the_step_cap_is_reported_as_failure() {
    let s = scenario(
        r#"{"width": 10, "height": 10, "robots": [[0, 0]], "targets": [[9, 9]], "max_steps": 5}"#,
    );
    let r = run(&s, &mut Script(Vec::new()), &RunOptions::default()).unwrap();
    assert_eq!(
        r.outcome,
        Outcome::Failed {
            steps: 5,
            found: 0,
            reason: FailReason::StepCap
        }
    );
    assert_eq!(r.outcome.search_time(), None);
    assert_eq!(r.trajectories[0].len(), 6);
}

#[test]
fn a_broken_robot_stops_after_its_moves() {
    let s = scenario(
        r#"{"width": 9, "height": 9, "robots": [[0, 0], [0, 9]], "targets": [[9, 0]],
        "breakdowns": [{"robot": 0, "after": 2}], "max_steps": 4}"#,
    );
    let moves = vec![vec![Some(Dir8::East), Some(Dir8::East)]; 4];
    let r = run(&s, &mut Script(moves), &RunOptions::default()).unwrap();
    assert_eq!(r.trajectories[0].last(), Some(&Cell::new(2, 0)));
    assert_eq!(r.trajectories[1].last(), Some(&Cell::new(4, 9)));
    assert_eq!(r.broken_after, vec![Some(2), None]);
}

#[test]
fn a_team_that_all_broke_down_fails_at_once() {
    let s = scenario(
        r#"{"width": 9, "height": 9, "robots": [[0, 0]], "targets": [[9, 0]],
        "breakdowns": [{"robot": 0, "after": 1}]}"#,
    );
    let r = run(&s, &mut Sweep::new(&s), &RunOptions::default()).unwrap();
    assert_eq!(
        r.outcome,
        Outcome::Failed {
            steps: 1,
            found: 0,
            reason: FailReason::NoWorkingRobot
        }
    );
}

#[test]
fn a_policy_returning_the_wrong_number_of_moves_is_an_error() {
    let s = scenario(r#"{"robots": [[0, 0], [1, 1]], "targets": [[9, 9]]}"#);
    let err = run(&s, &mut Script(vec![vec![None]]), &RunOptions::default()).unwrap_err();
    assert!(err.to_string().contains("one entry per robot"));
}

#[test]
fn robots_learn_the_obstacles_next_to_them() {
    struct Probe(Vec<usize>);
    impl Policy for Probe {
        fn name(&self) -> String {
            "probe".into()
        }
        fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
            self.0.push(obs.known_obstacles().len());
            Ok(vec![Some(Dir8::East)])
        }
    }
    let s = scenario(
        r#"{"width": 9, "height": 2, "robots": [[0, 0]], "targets": [[9, 2]], "obstacles": [[3, 1], [8, 2]], "max_steps": 4}"#,
    );
    let mut p = Probe(Vec::new());
    run(&s, &mut p, &RunOptions::default()).unwrap();
    assert_eq!(p.0, vec![0, 0, 1, 1], "(3, 1) becomes known from (2, 0)");
}

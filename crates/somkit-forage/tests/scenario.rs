use proptest::prelude::*;
use somkit_forage::experiment::Experiment;
use somkit_forage::{Scenario, ScenarioSpec};

const FILES: [&str; 5] = [
    include_str!("../../../data/forage/fig5_random_locations.json"),
    include_str!("../../../data/forage/fig8_difficult_targets.json"),
    include_str!("../../../data/forage/fig10_same_start.json"),
    include_str!("../../../data/forage/fig12_breakdowns.json"),
    include_str!("../../../data/forage/fig13_linked_obstacles.json"),
];

#[test]
fn the_papers_layouts_load_and_round_trip() {
    for text in FILES {
        let s = Scenario::from_json(text).unwrap();
        assert_eq!(s.max_steps(), 217);
        assert_eq!(s.workspace().cells(), 651);
        assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
    }
}

fn error_of(json: &str) -> String {
    Scenario::from_json(json).unwrap_err().to_string()
}

#[test]
fn bad_scenarios_get_an_error_that_names_the_problem() {
    let cases = [
        (
            r#"{"robots": [[0, 0]], "targets": [[2, 2]], "obstacles": [[2, 2]]}"#,
            "target 0 at (2, 2) lies on an obstacle",
        ),
        (
            r#"{"robots": [[21, 0]], "targets": [[2, 2]]}"#,
            "robot 0 at (21, 0) lies outside the grid 0..=20 x 0..=30",
        ),
        (
            r#"{"robots": [[0, 0]], "targets": []}"#,
            "the scenario has no targets: at least one is needed",
        ),
        (
            r#"{"robots": [], "targets": [[1, 1]]}"#,
            "the scenario has no robots: at least one is needed",
        ),
        (
            r#"{"robots": [[1, 1]], "targets": [[1, 1]]}"#,
            "robot 0 starts on target 0 at (1, 1)",
        ),
        (
            r#"{"robots": [[0, 0]], "targets": [[1, 1], [1, 1]]}"#,
            "targets 0 and 1 share the cell (1, 1)",
        ),
        (
            r#"{"robots": [[3, 3]], "targets": [[1, 1]], "obstacles": [[3, 3]]}"#,
            "robot 0 at (3, 3) lies on an obstacle",
        ),
        (
            r#"{"robots": [[0, 0]], "targets": [[1, 1]], "breakdowns": [{"robot": 4, "after": 3}]}"#,
            "breakdown 0 names robot 4: the scenario has 1 robots",
        ),
        (
            r#"{"width": 0, "robots": [[0, 0]], "targets": [[0, 1]]}"#,
            "the workspace 0 x 30 is not usable: both sides must lie in 1..=4095",
        ),
        (
            r#"{"robots": [[0, 0]], "targets": [[1, 1]], "max_steps": 0}"#,
            "parameter max_steps = 0 is invalid: at least one step is needed",
        ),
    ];
    for (json, message) in cases {
        assert_eq!(error_of(json), message, "{json}");
    }
    assert!(
        error_of(r#"{"robots": [[0, 0]], "targets": [[1, 1]], "speed": 2}"#)
            .contains("unknown field `speed`")
    );
    assert!(error_of("{").starts_with("the scenario is not valid JSON"));
    assert!(
        error_of(r#"{"robots": [[0, -5000000000]], "targets": [[1, 1]]}"#)
            .contains("outside the grid")
    );
}

#[test]
fn the_cap_defaults_to_the_teams_sweep_time() {
    let s = Scenario::from_json(r#"{"robots": [[0, 0], [1, 0], [2, 0]], "targets": [[9, 9]]}"#)
        .unwrap();
    assert_eq!(s.max_steps(), 217);
    let s = Scenario::from_json(
        r#"{"robots": [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0]], "targets": [[9, 9]]}"#,
    )
    .unwrap();
    assert_eq!(s.max_steps(), 109);
}

proptest! {
    #[test]
    fn generated_scenarios_round_trip_through_json(seed in any::<u64>(), rep in 0u64..50, which in 0usize..6) {
        let e = [
            Experiment::RandomLocations,
            Experiment::DifficultTargets,
            Experiment::SameStart,
            Experiment::Breakdowns,
            Experiment::LinkedObstacles,
            Experiment::Workspace40,
        ][which];
        let s = e.layout().unwrap().generate(seed, rep).unwrap();
        let back = Scenario::from_json(&s.to_json()).unwrap();
        prop_assert_eq!(&back, &s);
        let spec: ScenarioSpec = serde_json::from_str(&s.to_json()).unwrap();
        prop_assert_eq!(spec, s.spec());
    }
}

use somkit_assign::error::Role;
use somkit_assign::generate::{Generator, Layout};
use somkit_assign::{AssignError, Instance, Point};

#[test]
fn json_and_csv_round_trip() {
    let inst = Generator::new(5, 3)
        .layout(Layout::Clustered {
            clusters: 2,
            spread: 0.05,
        })
        .generate(4)
        .unwrap()
        .with_demands(vec![1, 2, 1])
        .unwrap();
    assert_eq!(Instance::from_json(&inst.to_json()).unwrap(), inst);
    assert_eq!(Instance::from_csv(&inst.to_csv()).unwrap(), inst);
    let plain = inst.clone().without_demands();
    assert_eq!(Instance::from_json(&plain.to_json()).unwrap(), plain);
}

#[test]
fn bad_instances_get_clear_errors() {
    assert_eq!(
        Instance::from_json(r#"{"robots": [], "targets": [[0, 0]]}"#).unwrap_err(),
        AssignError::NoRobots
    );
    assert_eq!(
        Instance::from_json(r#"{"robots": [[0, 0]], "targets": []}"#).unwrap_err(),
        AssignError::NoTargets
    );
    assert!(matches!(
        Instance::from_csv("robot,0,0\ntarget,NaN,1\n").unwrap_err(),
        AssignError::NonFiniteCoordinate {
            role: Role::Target,
            index: 0,
            ..
        }
    ));
    assert!(matches!(
        Instance::new(
            vec![Point::new(f64::INFINITY, 0.0)],
            vec![Point::new(0.0, 0.0)]
        ),
        Err(AssignError::NonFiniteCoordinate {
            role: Role::Robot,
            index: 0,
            ..
        })
    ));
    assert!(matches!(
        Instance::from_json(r#"{"robots": [[0, 0]], "targets": [[1, 1]], "demands": [1, 2]}"#),
        Err(AssignError::DemandCountMismatch {
            demands: 2,
            targets: 1
        })
    ));
    assert!(matches!(
        Instance::from_json(r#"{"robots": [[0, 0]], "targets": [[1, 1]], "demands": [0]}"#),
        Err(AssignError::ZeroDemand { target: 0 })
    ));
    assert!(matches!(
        Instance::from_json(r#"{"robots": [[0, 0]], "targets": [[1, "x"]]}"#),
        Err(AssignError::Parse { format: "JSON", .. })
    ));
    assert!(matches!(
        Instance::from_csv("robot,0,0\nrobot,1\n"),
        Err(AssignError::Parse {
            format: "CSV",
            line: 2,
            ..
        })
    ));
    assert!(matches!(
        Instance::from_csv("drone,0,0\n"),
        Err(AssignError::Parse {
            format: "CSV",
            line: 1,
            ..
        })
    ));
    assert!(matches!(
        Instance::from_csv("robot,0,0\nrobot,1,1\ntarget,0,0,1\ntarget,1,1\n"),
        Err(AssignError::Parse { format: "CSV", .. })
    ));
    let inst =
        Instance::from_json(r#"{"robots": [[0, 0], [1, 0]], "targets": [[0, 1]], "demands": [3]}"#)
            .unwrap();
    assert_eq!(
        inst.check_cover().unwrap_err(),
        AssignError::DemandsExceedRobots {
            total: 3,
            robots: 2
        }
    );
    let inst = Instance::from_json(r#"{"robots": [[0, 0]], "targets": [[0, 1], [1, 1]]}"#).unwrap();
    assert_eq!(
        inst.check_cover().unwrap_err(),
        AssignError::TooFewRobots {
            robots: 1,
            targets: 2
        }
    );
}

#[test]
fn generator_is_seeded_and_checked() {
    let g = Generator::new(10, 4).side(5.0);
    assert_eq!(g.generate(1).unwrap(), g.generate(1).unwrap());
    assert_ne!(g.generate(1).unwrap(), g.generate(2).unwrap());
    let inst = g.generate(3).unwrap();
    assert!(inst
        .robots()
        .iter()
        .chain(inst.targets())
        .all(|p| (0.0..=5.0).contains(&p.x) && (0.0..=5.0).contains(&p.y)));
    assert!(Generator::new(1, 1).side(0.0).generate(1).is_err());
    assert!(Generator::new(1, 1)
        .layout(Layout::Clustered {
            clusters: 0,
            spread: 0.1
        })
        .generate(1)
        .is_err());
    assert_eq!(
        Generator::new(0, 1).generate(1).unwrap_err(),
        AssignError::NoRobots
    );
}

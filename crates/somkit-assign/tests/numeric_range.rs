//! The coordinate range (`point::COORDINATE_BOUND`): coordinates beyond it are refused when
//! an instance is built, naming the point, the value and the bound; coordinates up to it
//! give finite costs in every solver.

use somkit_assign::enumerate::{enumerate, EnumerationOptions};
use somkit_assign::point::COORDINATE_BOUND;
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::{exact, generate::Generator, AssignError, Instance, Point, Role};

fn points(p: &[[f64; 2]]) -> Vec<Point> {
    p.iter().map(|&q| q.into()).collect()
}

#[test]
fn d1_exact_huge_coordinates() {
    // The defect's instance: squared distances overflowed f64 and the solver panicked.
    let json = r#"{"robots": [[0,1e155],[1,1]], "targets": [[0.5,0.5],[0.1,0.9]]}"#;
    let err = Instance::from_json(json).unwrap_err();
    assert_eq!(
        err,
        AssignError::CoordinateOutOfRange {
            role: Role::Robot,
            index: 0,
            axis: 'y',
            value: 1e155,
            bound: 1e100,
        }
    );
    assert_eq!(
        err.to_string(),
        "robot 0 has the coordinate y = 1e155, beyond ±1e100, the largest coordinate \
         magnitude (squared distances must stay finite in f64): rescale the coordinates"
    );
    let far = Instance::new(points(&[[0.0, 0.0]]), points(&[[-1e300, 0.0], [0.0, 0.0]]));
    assert!(matches!(
        far,
        Err(AssignError::CoordinateOutOfRange {
            role: Role::Target,
            index: 0,
            axis: 'x',
            ..
        })
    ));
    assert!(Instance::from_csv("robot,0,0\ntarget,1.7e308,0\n").is_err());
    // A random instance in a square beyond the bound is refused before any point is drawn.
    let e = Generator::new(3, 3).side(1e300).generate(0).unwrap_err();
    assert!(e.to_string().contains("side = 1e300"), "{e}");
}

#[test]
fn d1_coordinates_at_the_bound_give_finite_costs_in_every_solver() {
    let b = COORDINATE_BOUND;
    let robots = points(&[[-b, -b], [b, b], [-b, b], [b, -b], [0.0, 0.0]]);
    let targets = points(&[[b, b], [-b, -b], [0.0, b]]);
    let inst = Instance::new(robots, targets).unwrap();
    let min = exact::solve(&inst).unwrap();
    let max = exact::solve_max(&inst).unwrap();
    assert!(min.cost.is_finite() && max.cost.is_finite() && min.cost <= max.cost);
    min.assignment.check(&inst).unwrap();
    let alloc = exact::solve_exact_demands(&inst).unwrap();
    assert!(alloc.cost.is_finite());
    let som = KNeuronSom::new(KNeuronParams::default())
        .unwrap()
        .solve(&inst)
        .unwrap();
    som.assignment.check(&inst).unwrap();
    assert!(som.assignment.cost(&inst).is_finite());
    let all = enumerate(&inst, &EnumerationOptions::default()).unwrap();
    assert!([all.min, all.max, all.mean, all.variance, all.std_dev]
        .iter()
        .all(|v| v.is_finite()));
    assert!((all.min - min.cost).abs() <= 1e-9 * min.cost);
}

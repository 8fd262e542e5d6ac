use proptest::prelude::*;
use somkit_forage::{Cell, FieldEdge, FieldMap, FieldParams, Workspace};

#[test]
fn the_field_has_the_three_zones_of_eq_1() {
    let f = FieldParams::default();
    for d in [0.0, 0.5, 1.0] {
        assert_eq!(f.density(d), 50.0, "plateau at D = {d}");
    }
    for d in [1.5_f64, 2.0, 5.0, 9.99] {
        assert!((f.density(d) - 50.0 / d).abs() < 1e-12, "A_t/D at D = {d}");
    }
    for d in [10.0, 10.5, 100.0] {
        assert_eq!(f.density(d), 0.0, "nothing at D = {d}");
    }
}

#[test]
fn the_closed_edge_keeps_a_t_over_r_t_on_the_ring() {
    let f = FieldParams {
        edge: FieldEdge::Closed,
        ..FieldParams::default()
    };
    assert_eq!(f.density(10.0), 5.0);
    assert_eq!(f.density(10.01), 0.0);
}

#[test]
fn bad_field_parameters_are_named() {
    let f = FieldParams {
        radius: 0.5,
        ..FieldParams::default()
    };
    assert!(f.check().unwrap_err().to_string().contains("field.radius"));
    let f = FieldParams {
        peak: f64::NAN,
        ..FieldParams::default()
    };
    assert!(f.check().unwrap_err().to_string().contains("field.peak"));
}

#[test]
fn removing_a_target_changes_the_field() {
    let ws = Workspace::paper();
    let targets = [Cell::new(3, 3), Cell::new(15, 20)];
    let mut map = FieldMap::new(ws, FieldParams::default(), &targets);
    let before = map.at(Cell::new(4, 4));
    map.recompute(&targets[1..]);
    assert!(map.at(Cell::new(4, 4)) < before);
    assert_eq!(
        map.at(Cell::new(3, 3)),
        0.0,
        "(3, 3) is 20 away from the last target"
    );
}

proptest! {
    #[test]
    fn the_field_map_is_the_superposition_of_eq_1(
        targets in prop::collection::vec((0i32..=12, 0i32..=9), 1..6),
        radius in 1.0f64..14.0,
    ) {
        let ws = Workspace::new(12, 9).unwrap();
        let params = FieldParams { radius, ..FieldParams::default() };
        let cells: Vec<Cell> = targets.iter().map(|&(x, y)| Cell::new(x, y)).collect();
        let map = FieldMap::new(ws, params, &cells);
        for c in ws.all_cells() {
            let sum: f64 = cells.iter().map(|t| params.density(t.distance(c))).sum();
            prop_assert!((map.at(c) - sum).abs() < 1e-9);
            prop_assert!((map.at(c) - params.superposed(cells.iter().copied(), c)).abs() < 1e-9);
        }
        prop_assert_eq!(map.at(Cell::new(-1, 0)), 0.0);
    }
}

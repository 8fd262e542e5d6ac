//! Helpers shared by the test modules.
use somkit_forage::layout::{CapRule, Layout, Placement};
use somkit_forage::{Districts, FieldParams, Scenario, Workspace};

/// A scenario from JSON that must be valid.
pub fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).expect("a valid test scenario")
}

/// Random open (obstacle-free) worlds of side `side` with `robots` robots and `targets`
/// targets.
pub fn open_layout(side: i64, robots: usize, targets: usize) -> Layout {
    Layout {
        name: "open".into(),
        workspace: Workspace::new(side, side).unwrap(),
        robots: Placement::Random(robots),
        targets: Placement::Random(targets),
        obstacles: Placement::Random(0),
        breakdowns_after: Vec::new(),
        cap: CapRule::Sweep,
        districts: Districts::default(),
        field: FieldParams::default(),
    }
}

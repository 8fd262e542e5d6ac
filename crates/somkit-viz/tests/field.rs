use somkit_viz::{
    draw_field, FieldLine, FieldMark, FieldOptions, FieldScene, LineKind, MarkKind, VizError,
};

use crate::common::{check_png, Scratch};

fn mark(at: (f64, f64), kind: MarkKind, label: &str) -> FieldMark {
    FieldMark {
        at,
        kind,
        label: label.into(),
    }
}

fn line(points: &[(f64, f64)], kind: LineKind) -> FieldLine {
    FieldLine {
        points: points.to_vec(),
        kind,
    }
}

const GOAL: [((f64, f64), (f64, f64)); 1] = [((0.0, -0.2), (0.0, 0.2))];

#[test]
fn a_shot_past_two_defenders() {
    let dir = Scratch::new();
    let lines = [
        line(&[(1.2, 0.3), (0.6, 0.15), (0.0, 0.02)], LineKind::BallPath),
        line(&[(0.5, -0.1), (0.45, 0.0)], LineKind::DefenderPath),
        line(&[(1.2, 0.3), (0.0, 0.0)], LineKind::Aim),
    ];
    let marks = [
        mark((1.2, 0.3), MarkKind::Ball, ""),
        mark((0.5, -0.1), MarkKind::Defender, "D1"),
        mark((0.8, 0.4), MarkKind::Defender, "D2"),
    ];
    let scene = FieldScene {
        x: (0.0, 2.2),
        y: (-0.9, 0.9),
        goals: &GOAL,
        lines: &lines,
        marks: &marks,
    };
    let options = FieldOptions {
        title: "goal".into(),
        ..FieldOptions::default()
    };
    let path = dir.path("shot.png");
    draw_field(&path, &scene, &options).unwrap();
    check_png(&path, options.size, 8);
    draw_field(dir.path("shot.svg"), &scene, &options).unwrap();
    assert_eq!(dir.files(), ["shot.png", "shot.svg"]);
}

#[test]
fn roles_with_an_unqualified_robot_and_an_idle_one() {
    let dir = Scratch::new();
    let lines = [
        line(&[(0.2, 0.3), (0.5, 0.5)], LineKind::Qualified),
        line(&[(0.9, 0.1), (0.7, 0.8)], LineKind::Unqualified),
    ];
    let marks = [
        mark((0.2, 0.3), MarkKind::Robot, "R0"),
        mark((0.9, 0.1), MarkKind::Robot, "R1"),
        mark((0.4, 0.9), MarkKind::Idle, "R2"),
        mark((0.5, 0.5), MarkKind::Role, "attacker"),
        mark((0.7, 0.8), MarkKind::Role, "defender"),
    ];
    let scene = FieldScene {
        x: (0.0, 1.0),
        y: (0.0, 1.0),
        goals: &[],
        lines: &lines,
        marks: &marks,
    };
    let path = dir.path("roles.png");
    draw_field(&path, &scene, &FieldOptions::default()).unwrap();
    check_png(&path, FieldOptions::default().size, 8);
}

#[test]
fn bad_fields_are_refused() {
    let dir = Scratch::new();
    let p = dir.path("x.png");
    let o = FieldOptions::default();
    let short = [line(&[(0.0, 0.0)], LineKind::Aim)];
    let nan = [mark((f64::NAN, 0.0), MarkKind::Ball, "")];
    let empty = FieldScene {
        x: (1.0, 1.0),
        y: (0.0, 1.0),
        goals: &[],
        lines: &[],
        marks: &[],
    };
    let cases = [
        (empty, "x range"),
        (
            FieldScene {
                x: (0.0, 1.0),
                lines: &short,
                ..empty
            },
            "two points",
        ),
        (
            FieldScene {
                x: (0.0, 1.0),
                marks: &nan,
                ..empty
            },
            "not finite",
        ),
    ];
    for (scene, needle) in cases {
        let e = draw_field(&p, &scene, &o).unwrap_err();
        assert!(matches!(e, VizError::InvalidInput { .. }), "{e:?}");
        assert!(e.to_string().contains(needle), "{needle}: {e}");
    }
    assert!(dir.files().is_empty());
}

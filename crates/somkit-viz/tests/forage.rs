use somkit_viz::{draw_forage, ForageOptions, ForageScene, VizError};

use crate::common::{check_png, Scratch};

fn scene<'a>(
    obstacles: &'a [(i32, i32)],
    targets: &'a [(i32, i32)],
    found: &'a [bool],
    paths: &'a [Vec<(i32, i32)>],
    broken: &'a [bool],
) -> ForageScene<'a> {
    ForageScene {
        width: 20,
        height: 30,
        cuts_x: &[10.0],
        cuts_y: &[15.0],
        obstacles,
        targets,
        found,
        trajectories: paths,
        broken,
    }
}

#[test]
fn a_foraging_run_with_found_targets_and_a_broken_robot() {
    let dir = Scratch::new();
    let paths = vec![
        vec![(8, 26), (9, 25), (10, 24)],
        vec![(14, 25)],
        vec![(0, 0), (1, 1)],
    ];
    let s = scene(
        &[(3, 17), (15, 15)],
        &[(0, 23), (10, 24)],
        &[false, true],
        &paths,
        &[false, true, false],
    );
    let options = ForageOptions {
        title: "Fig. 5".into(),
        ..ForageOptions::default()
    };
    let path = dir.path("run.png");
    draw_forage(&path, &s, &options).unwrap();
    check_png(&path, options.size, 8);
    draw_forage(dir.path("run.svg"), &s, &options).unwrap();
    assert_eq!(dir.files(), ["run.png", "run.svg"]);
}

#[test]
fn bad_foraging_scenes_are_refused() {
    let dir = Scratch::new();
    let p = dir.path("x.png");
    let o = ForageOptions::default();
    let one = vec![vec![(0, 0)]];
    let outside = vec![vec![(0, 0), (21, 0)]];
    let cases: [(ForageScene<'_>, &str); 4] = [
        (scene(&[], &[], &[], &[], &[]), "trajectories"),
        (scene(&[], &[(1, 1)], &[true, false], &one, &[]), "found"),
        (scene(&[], &[], &[], &outside, &[]), "trajectories"),
        (scene(&[(0, 31)], &[], &[], &one, &[]), "obstacles"),
    ];
    for (s, what) in cases {
        let err = draw_forage(&p, &s, &o).unwrap_err();
        let named = match &err {
            VizError::InvalidInput { what, .. } | VizError::LengthMismatch { what, .. } => *what,
            VizError::EmptyData { what } => *what,
            _ => "",
        };
        assert_eq!(named, what, "{err}");
    }
    assert!(dir.files().is_empty(), "nothing written");
}

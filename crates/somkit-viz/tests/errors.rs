//! Bad input gives a typed error, never a panic, and writes nothing.

use somkit::Grid;
use somkit_viz::*;

use crate::common::{field, Scratch};

fn small_map() -> MapOptions {
    MapOptions {
        size: (64, 64),
        ..MapOptions::default()
    }
}

#[test]
fn the_extension_must_be_png_or_svg() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    for name in ["map.jpg", "map", "map.png.bak"] {
        let err =
            draw_colour_map(s.path(name), &grid, &field(&grid), &[], &small_map()).unwrap_err();
        assert!(
            matches!(err, VizError::UnsupportedFormat { .. }),
            "{name}: {err}"
        );
    }
    assert!(draw_colour_map(s.path("MAP.PNG"), &grid, &field(&grid), &[], &small_map()).is_ok());
    assert_eq!(s.files(), vec!["MAP.PNG".to_string()]);
    assert_eq!(Format::from_path("a.svg".as_ref()).unwrap(), Format::Svg);
}

#[test]
fn io_errors_name_the_path() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    let path = s.path("no/such/folder/map.png");
    match draw_colour_map(&path, &grid, &field(&grid), &[], &small_map()) {
        Err(VizError::Io { path: p, .. }) => assert_eq!(p, path),
        other => panic!("{other:?}"),
    }
    let message = draw_colour_map(&path, &grid, &field(&grid), &[], &small_map())
        .unwrap_err()
        .to_string();
    assert!(message.contains("map.png"), "{message}");
}

#[test]
fn sizes_out_of_bounds_are_refused() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    for size in [(0, 100), (15, 100), (100_000, 100), (16_000, 16_000)] {
        let options = MapOptions {
            size,
            ..MapOptions::default()
        };
        let err =
            draw_colour_map(s.path("m.png"), &grid, &field(&grid), &[], &options).unwrap_err();
        assert!(
            matches!(err, VizError::InvalidInput { what: "size", .. }),
            "{size:?}: {err}"
        );
    }
    assert!(s.files().is_empty());
}

#[test]
fn colour_maps_check_lengths_values_and_units() {
    let s = Scratch::new();
    let grid = Grid::hexagonal(3, 3).unwrap();
    let p = s.path("m.png");
    let short = vec![[0.5f32; 3]; 8];
    assert!(matches!(
        draw_colour_map(&p, &grid, &short, &[], &small_map()),
        Err(VizError::LengthMismatch {
            expected: 9,
            found: 8,
            ..
        })
    ));
    let mut nan = field(&grid);
    nan[4][1] = f32::NAN;
    assert!(matches!(
        draw_colour_map(&p, &grid, &nan, &[], &small_map()),
        Err(VizError::NonFinite { index: 4, .. })
    ));
    let off = [UnitLabel::new(9, "off the grid")];
    assert!(matches!(
        draw_colour_map(&p, &grid, &field(&grid), &off, &small_map()),
        Err(VizError::UnitOutOfRange {
            unit: 9,
            units: 9,
            ..
        })
    ));
    let strip = StripOptions::default();
    let none: [Snapshot<'_, f32>; 0] = [];
    assert!(matches!(
        draw_snapshot_strip(&p, &grid, &none, &strip),
        Err(VizError::EmptyData { .. })
    ));
    let frames = [Snapshot {
        caption: "x",
        colours: &short[..],
    }];
    assert!(matches!(
        draw_snapshot_strip(&p, &grid, &frames, &strip),
        Err(VizError::LengthMismatch { .. })
    ));
    assert!(s.files().is_empty());
}

#[test]
fn heat_maps_check_lengths_and_ranges() {
    let s = Scratch::new();
    let grid = Grid::rectangular(3, 3).unwrap();
    let p = s.path("h.svg");
    let options = HeatMapOptions::default();
    assert!(matches!(
        draw_heat_map(&p, &grid, &[1.0; 4], &options),
        Err(VizError::LengthMismatch { .. })
    ));
    assert!(matches!(
        draw_heat_map(&p, &grid, &[f64::NAN; 9], &options),
        Err(VizError::EmptyData { .. })
    ));
    for range in [(1.0, 1.0), (2.0, 1.0), (0.0, f64::INFINITY)] {
        let bad = HeatMapOptions {
            range: Some(range),
            ..HeatMapOptions::default()
        };
        assert!(matches!(
            draw_heat_map(&p, &grid, &[1.0; 9], &bad),
            Err(VizError::InvalidInput { what: "range", .. })
        ));
    }
    assert!(s.files().is_empty());
}

#[test]
fn component_planes_check_their_inputs() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    let p = s.path("p.png");
    let codebook = vec![0.5f64; 4 * 3];
    let names = ["a", "b", "c"];
    let o = PlanesOptions::default();
    assert!(matches!(
        draw_component_planes(&p, &grid, &codebook, 0, &names, &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_component_planes(&p, &grid, &codebook, 4, &names, &o),
        Err(VizError::LengthMismatch {
            what: "codebook",
            ..
        })
    ));
    assert!(matches!(
        draw_component_planes(&p, &grid, &codebook, 3, &["a", "b"], &o),
        Err(VizError::LengthMismatch { what: "names", .. })
    ));
    let bad_feature = PlanesOptions {
        features: vec![3],
        ..PlanesOptions::default()
    };
    assert!(matches!(
        draw_component_planes(&p, &grid, &codebook, 3, &names, &bad_feature),
        Err(VizError::InvalidInput {
            what: "features",
            ..
        })
    ));
    let zero = PlanesOptions {
        max_planes: 0,
        ..PlanesOptions::default()
    };
    assert!(matches!(
        draw_component_planes(&p, &grid, &codebook, 3, &names, &zero),
        Err(VizError::InvalidInput {
            what: "max_planes",
            ..
        })
    ));
    assert!(s.files().is_empty());
}

#[test]
fn mosaics_check_their_inputs() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    let p = s.path("m.png");
    let o = MosaicOptions::default();
    let codebook = vec![0.5f32; 4 * 6];
    assert!(matches!(
        draw_codebook_mosaic(&p, &grid, &codebook, (0, 6), &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_codebook_mosaic(&p, &grid, &codebook, (2, 2), &o),
        Err(VizError::LengthMismatch { .. })
    ));
    assert!(matches!(
        draw_codebook_mosaic(&p, &grid, &codebook, (usize::MAX, 2), &o),
        Err(VizError::EmptyData { .. }) | Err(VizError::LengthMismatch { .. })
    ));
    let mut nan = codebook.clone();
    nan[7] = f32::INFINITY;
    assert!(matches!(
        draw_codebook_mosaic(&p, &grid, &nan, (2, 3), &o),
        Err(VizError::NonFinite { index: 7, .. })
    ));
    assert!(s.files().is_empty());
}

#[test]
fn curves_need_something_to_draw() {
    let s = Scratch::new();
    let p = s.path("c.png");
    let o = CurveOptions::default();
    assert!(matches!(
        draw_curves(&p, &[], &o),
        Err(VizError::EmptyData { .. })
    ));
    let empty = [Series::new("empty", vec![])];
    assert!(matches!(
        draw_curves(&p, &empty, &o),
        Err(VizError::EmptyData { .. })
    ));
    let nan = [Series::new(
        "nan",
        vec![(f64::NAN, 1.0), (1.0, f64::INFINITY), (1e200, 1.0)],
    )];
    assert!(matches!(
        draw_curves(&p, &nan, &o),
        Err(VizError::EmptyData { .. })
    ));
    let non_positive = [Series::new("zero", vec![(1.0, 0.0), (2.0, -1.0)])];
    let log = CurveOptions {
        log_y: true,
        ..CurveOptions::default()
    };
    assert!(matches!(
        draw_curves(&p, &non_positive, &log),
        Err(VizError::EmptyData { .. })
    ));
    assert!(s.files().is_empty());
}

#[test]
fn assignments_check_their_inputs() {
    let s = Scratch::new();
    let p = s.path("a.png");
    let o = AssignmentOptions::default();
    let robots = [(0.0, 0.0), (1.0, 0.0)];
    let targets = [(0.5, 1.0)];
    assert!(matches!(
        draw_assignment(&p, &[], &targets, &[], &[], &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_assignment(&p, &robots, &[], &[], &[], &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_assignment(&p, &robots, &targets, &[0], &[], &o),
        Err(VizError::LengthMismatch {
            what: "assigned",
            ..
        })
    ));
    assert!(matches!(
        draw_assignment(&p, &robots, &targets, &[0, 1], &[], &o),
        Err(VizError::InvalidInput {
            what: "assigned",
            ..
        })
    ));
    assert!(matches!(
        draw_assignment(&p, &robots, &targets, &[], &[vec![]], &o),
        Err(VizError::LengthMismatch {
            what: "trajectories",
            ..
        })
    ));
    assert!(matches!(
        draw_assignment(&p, &[(f64::NAN, 0.0)], &targets, &[], &[], &o),
        Err(VizError::NonFinite { what: "robots", .. })
    ));
    assert!(matches!(
        draw_assignment(&p, &[(1e300, 0.0)], &targets, &[], &[], &o),
        Err(VizError::InvalidInput { what: "robots", .. })
    ));
    let paths = vec![vec![(0.0, 0.0)], vec![(0.0, f64::NAN)]];
    assert!(matches!(
        draw_assignment(&p, &robots, &targets, &[], &paths, &o),
        Err(VizError::NonFinite {
            what: "trajectories",
            ..
        })
    ));
    let nan_cost = AssignmentOptions {
        cost: Some(f64::NAN),
        ..AssignmentOptions::default()
    };
    assert!(draw_assignment(&p, &robots, &targets, &[], &[], &nan_cost).is_err());
    assert!(s.files().is_empty());
}

#[test]
fn histograms_check_their_inputs() {
    let s = Scratch::new();
    let p = s.path("h.png");
    let o = HistogramOptions::default();
    assert!(matches!(
        draw_histogram(&p, &[0.0], &[], &[], &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[0.0, 1.0], &[1, 2], &[], &o),
        Err(VizError::LengthMismatch { what: "edges", .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[0.0, 2.0, 1.0], &[1, 2], &[], &o),
        Err(VizError::InvalidInput { what: "edges", .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[0.0, 1.0, 1.0], &[1, 2], &[], &o),
        Err(VizError::InvalidInput { what: "edges", .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[0.0, f64::NAN], &[1], &[], &o),
        Err(VizError::NonFinite { .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[-1e300, 1e300], &[1], &[], &o),
        Err(VizError::InvalidInput { .. })
    ));
    assert!(matches!(
        draw_histogram(&p, &[0.0, 1.0], &[1], &[Marker::new(f64::NAN, "m")], &o),
        Err(VizError::NonFinite {
            what: "markers",
            ..
        })
    ));
    assert!(s.files().is_empty());
}

#[test]
fn qq_plots_check_their_inputs() {
    let s = Scratch::new();
    let p = s.path("q.png");
    let o = QqOptions::default();
    assert!(matches!(
        draw_qq(&p, &[1.0, 2.0], &[1.0], &o),
        Err(VizError::LengthMismatch { .. })
    ));
    assert!(matches!(
        draw_qq(&p, &[], &[], &o),
        Err(VizError::EmptyData { .. })
    ));
    assert!(matches!(
        draw_qq(&p, &[f64::NAN], &[1.0], &o),
        Err(VizError::EmptyData { .. })
    ));
    let bad_line = QqOptions {
        reference: ReferenceLine::Line {
            intercept: f64::NAN,
            slope: 1.0,
        },
        ..QqOptions::default()
    };
    assert!(matches!(
        draw_qq(&p, &[1.0], &[1.0], &bad_line),
        Err(VizError::InvalidInput {
            what: "reference",
            ..
        })
    ));
    assert!(s.files().is_empty());
}

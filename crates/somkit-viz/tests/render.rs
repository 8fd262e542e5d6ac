//! Every picture renders to PNG and SVG with the right size and visible content.

use somkit::Grid;
use somkit_viz::*;

use crate::common::{check_both, check_png, field, pixel, Scratch};

#[test]
fn colour_map_fills_cells_with_their_colours_row_zero_on_top() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 2).unwrap();
    let colours = [
        [1.0f32, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [2.0, -1.0, 2.0],
    ];
    let options = MapOptions {
        size: (200, 200),
        ..MapOptions::default()
    };
    let (rgb, _) = check_both(&s, "map", (200, 200), |p| {
        draw_colour_map(p, &grid, &colours, &[], &options)
    });
    // 5 px margin, 95 px cells: centres at 52 and 147.
    assert_eq!(pixel(&rgb, 200, (52, 52)), [255, 0, 0]);
    assert_eq!(pixel(&rgb, 200, (147, 52)), [0, 255, 0]);
    assert_eq!(pixel(&rgb, 200, (52, 147)), [0, 0, 255]);
    // Out-of-range components are clamped.
    assert_eq!(pixel(&rgb, 200, (147, 147)), [255, 0, 255]);
}

#[test]
fn colour_maps_with_labels_on_both_topologies() {
    let s = Scratch::new();
    for grid in [
        Grid::rectangular(6, 8).unwrap(),
        Grid::hexagonal(6, 8).unwrap(),
    ] {
        let labels = [
            UnitLabel::new(0, "black"),
            UnitLabel::new(0, "navy"),
            UnitLabel::new(grid.len() - 1, "white"),
            UnitLabel::new(20, "a rather long label"),
        ];
        let options = MapOptions {
            title: "colours".into(),
            size: (240, 200),
            outline: true,
            ..MapOptions::default()
        };
        let name = format!("labels-{:?}", grid.topology());
        let (_, svg) = check_both(&s, &name, (240, 200), |p| {
            draw_colour_map(p, &grid, &field(&grid), &labels, &options)
        });
        assert!(svg.contains(">\nnavy\n<") || svg.contains(">navy<"));
        assert!(svg.contains("colours"));
    }
}

#[test]
fn hexagons_sit_at_the_grid_positions() {
    let s = Scratch::new();
    let grid = Grid::hexagonal(2, 2).unwrap();
    let colours = [
        [1.0f64, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
    ];
    let path = s.path("hex.png");
    let options = MapOptions {
        size: (300, 300),
        ..MapOptions::default()
    };
    draw_colour_map(&path, &grid, &colours, &[], &options).unwrap();
    let rgb = check_png(&path, (300, 300), 3);
    // The grid spans 2.5 cells across and 1 + √3/2 + ... down; probe each unit's centre by
    // its colour's position order: red left of green on top, blue left of yellow below.
    let find = |c: [u8; 3]| {
        let (mut sx, mut sy, mut n) = (0u64, 0u64, 0u64);
        for y in 0..300 {
            for x in 0..300 {
                if pixel(&rgb, 300, (x, y)) == c {
                    sx += u64::from(x);
                    sy += u64::from(y);
                    n += 1;
                }
            }
        }
        assert!(n > 100, "colour {c:?} barely drawn");
        (sx as f64 / n as f64, sy as f64 / n as f64)
    };
    let (red, green, blue, yellow) = (
        find([255, 0, 0]),
        find([0, 255, 0]),
        find([0, 0, 255]),
        find([255, 255, 0]),
    );
    let cell = green.0 - red.0;
    assert!((red.1 - green.1).abs() < 1.0 && cell > 50.0);
    // Odd rows are shifted right by half a cell, rows are √3/2 cells apart.
    assert!((blue.0 - red.0 - cell / 2.0).abs() < 2.0);
    assert!((blue.1 - red.1 - cell * 3f64.sqrt() / 2.0).abs() < 2.0);
    assert!((yellow.0 - blue.0 - cell).abs() < 2.0);
}

#[test]
fn heat_maps_including_constant_and_missing_values() {
    let s = Scratch::new();
    let grid = Grid::hexagonal(5, 6).unwrap();
    let mut values: Vec<f64> = (0..grid.len()).map(|u| (u as f64).sin()).collect();
    values[3] = f64::NAN;
    let options = HeatMapOptions {
        title: "U-matrix".into(),
        bar_label: "distance".into(),
        size: (260, 220),
        ..HeatMapOptions::default()
    };
    check_both(&s, "umatrix", (260, 220), |p| {
        draw_heat_map(p, &grid, &values, &options)
    });

    let constant = vec![7u64; grid.len()];
    let hits = HeatMapOptions {
        annotate: true,
        colourmap: Colourmap::Magma,
        size: (300, 260),
        ..HeatMapOptions::default()
    };
    check_both(&s, "constant", (300, 260), |p| {
        draw_heat_map(p, &grid, &constant, &hits)
    });

    let fixed = HeatMapOptions {
        range: Some((0.0, 10.0)),
        size: (200, 200),
        outline: true,
        ..HeatMapOptions::default()
    };
    let counts: Vec<u32> = (0..grid.len() as u32).collect();
    check_both(&s, "fixed", (200, 200), |p| {
        draw_heat_map(p, &grid, &counts, &fixed)
    });
}

#[test]
fn component_planes_pick_features_and_size_themselves() {
    let s = Scratch::new();
    let grid = Grid::rectangular(4, 5).unwrap();
    let dim = 5;
    let codebook: Vec<f32> = (0..grid.len() * dim).map(|i| (i % 7) as f32).collect();
    let names = ["a", "b", "c", "d", "e"];
    let options = PlanesOptions {
        title: "planes".into(),
        size: Some((360, 260)),
        ..PlanesOptions::default()
    };
    check_both(&s, "planes", (360, 260), |p| {
        draw_component_planes(p, &grid, &codebook, dim, &names, &options)
    });
    // Automatic size, a selection, no names.
    let chosen = PlanesOptions {
        features: vec![4, 1],
        ..PlanesOptions::default()
    };
    let path = s.path("chosen.png");
    let no_names: [&str; 0] = [];
    draw_component_planes(&path, &grid, &codebook, dim, &no_names, &chosen).unwrap();
    let decoder = png::Decoder::new(std::fs::File::open(&path).unwrap());
    let info = decoder.read_info().unwrap();
    let (w, h) = (info.info().width, info.info().height);
    assert!(w > h && w >= 500, "two planes side by side: {w} x {h}");
    // At most `max_planes`.
    let capped = PlanesOptions {
        max_planes: 2,
        size: Some((200, 120)),
        ..PlanesOptions::default()
    };
    draw_component_planes(s.path("capped.svg"), &grid, &codebook, dim, &names, &capped).unwrap();
    let svg = std::fs::read_to_string(s.path("capped.svg")).unwrap();
    assert!(svg.contains("\nb\n") && !svg.contains("\nc\n"));
}

#[test]
fn mosaic_normalises_globally() {
    let s = Scratch::new();
    let grid = Grid::rectangular(1, 2).unwrap();
    // Unit 0 all low, unit 1 all high.
    let mut codebook = vec![-3.0f64; 4];
    codebook.extend([5.0; 4]);
    let options = MosaicOptions {
        size: (120, 80),
        ..MosaicOptions::default()
    };
    let (rgb, _) = check_both(&s, "mosaic", (120, 80), |p| {
        draw_codebook_mosaic(p, &grid, &codebook, (2, 2), &options)
    });
    let colours: std::collections::HashSet<[u8; 3]> =
        rgb.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
    assert!(colours.contains(&[0, 0, 0]) && colours.contains(&[255, 255, 255]));

    let hex = Grid::hexagonal(3, 3).unwrap();
    let blobs: Vec<u8> = (0..hex.len() * 16).map(|i| (i % 256) as u8).collect();
    let titled = MosaicOptions {
        title: "codebook".into(),
        size: (160, 160),
        colourmap: Colourmap::GreyReversed,
    };
    check_both(&s, "hex-mosaic", (160, 160), |p| {
        draw_codebook_mosaic(p, &hex, &blobs, (4, 4), &titled)
    });
    // A constant codebook is mid grey, not a division by zero.
    let flat = vec![1.5f32; 2 * 4];
    draw_codebook_mosaic(s.path("flat.png"), &grid, &flat, (2, 2), &options).unwrap();
}

#[test]
fn curves_on_linear_and_log_axes() {
    let s = Scratch::new();
    let qe = Series::from_values("QE", 0.0, &[0.9, 0.5, 0.3, 0.2, 0.15]);
    let te = Series::new(
        "TE",
        vec![
            (0.0, 0.4),
            (1.0, 0.1),
            (2.0, 0.0),
            (3.0, f64::NAN),
            (4.0, 0.01),
        ],
    );
    for (name, log_x, log_y) in [
        ("lin", false, false),
        ("logy", false, true),
        ("logx", true, false),
        ("loglog", true, true),
    ] {
        let options = CurveOptions {
            title: name.into(),
            x_label: "epoch".into(),
            y_label: "error".into(),
            size: (320, 220),
            log_x,
            log_y,
            ..CurveOptions::default()
        };
        let (_, svg) = check_both(&s, name, (320, 220), |p| {
            draw_curves(p, &[qe.clone(), te.clone()], &options)
        });
        assert!(svg.contains("QE") && svg.contains("TE") && svg.contains("epoch"));
    }
    // One point only.
    let single = [Series::new("one", vec![(3.0, 3.0)])];
    let options = CurveOptions {
        size: (200, 150),
        ..CurveOptions::default()
    };
    check_both(&s, "single", (200, 150), |p| {
        draw_curves(p, &single, &options)
    });
}

#[test]
fn assignment_with_and_without_trajectories() {
    let s = Scratch::new();
    let robots = [(0.1, 0.1), (0.9, 0.2), (0.5, 0.9)];
    let targets = [(0.2, 0.8), (0.8, 0.8), (0.5, 0.1)];
    let assigned = [0, 2, 1];
    let paths: Vec<Vec<(f64, f64)>> = robots
        .iter()
        .zip(assigned)
        .map(|(&r, t)| vec![r, ((r.0 + targets[t].0) / 2.0, r.1), targets[t]])
        .collect();
    let options = AssignmentOptions {
        title: "SOM".into(),
        cost: Some(2.5),
        size: (320, 260),
        ..AssignmentOptions::default()
    };
    let (_, svg) = check_both(&s, "assignment", (320, 260), |p| {
        draw_assignment(p, &robots, &targets, &assigned, &paths, &options)
    });
    for label in ["R0", "R2", "T1", "SOM (cost 2.50)", "path R1"] {
        assert!(svg.contains(label), "{label} missing");
    }
    let bare = AssignmentOptions {
        labels: false,
        size: (200, 200),
        ..AssignmentOptions::default()
    };
    // More robots than targets, all on one point: still a sensible picture.
    let same = [(1.0, 1.0); 4];
    check_both(&s, "bare", (200, 200), |p| {
        draw_assignment(p, &same, &[(1.0, 1.0)], &[], &[], &bare)
    });
}

#[test]
fn assignment_axes_have_equal_scale() {
    let s = Scratch::new();
    // A wide problem: 10 units across, 1 unit high.
    let robots = [(0.0, 0.0), (10.0, 1.0)];
    let targets = [(5.0, 0.5)];
    let path = s.path("wide.svg");
    let options = AssignmentOptions {
        labels: false,
        size: (400, 400),
        ..AssignmentOptions::default()
    };
    draw_assignment(&path, &robots, &targets, &[0, 0], &[], &options).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    // The two robots are circles; their pixel distance in x vs y must match 10 : 1.
    let circles: Vec<(f64, f64)> = svg
        .lines()
        .filter(|l| l.starts_with("<circle"))
        .map(|l| {
            let attr = |name: &str| -> f64 {
                let start = l.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                l[start..].split('"').next().unwrap().parse().unwrap()
            };
            (attr("cx"), attr("cy"))
        })
        .collect();
    let robots_px: Vec<&(f64, f64)> = circles.iter().take(2).collect();
    let (dx, dy) = (
        (robots_px[1].0 - robots_px[0].0).abs(),
        (robots_px[1].1 - robots_px[0].1).abs(),
    );
    assert!((dx / dy - 10.0).abs() < 0.6, "dx {dx} dy {dy}");
}

#[test]
fn histogram_with_markers_and_empty_bins() {
    let s = Scratch::new();
    let edges: Vec<f64> = (0..=20).map(|i| 10.0 + i as f64).collect();
    let counts: Vec<u64> = (0..20)
        .map(|i: u64| (10 - (i as i64 - 10).abs()) as u64 * 100)
        .collect();
    let markers = [
        Marker::new(11.66, "optimum 11.66"),
        Marker::new(35.0, "far right"),
    ];
    let options = HistogramOptions {
        title: "costs".into(),
        size: (320, 220),
        ..HistogramOptions::default()
    };
    let (_, svg) = check_both(&s, "hist", (320, 220), |p| {
        draw_histogram(p, &edges, &counts, &markers, &options)
    });
    assert!(svg.contains("optimum 11.66") && svg.contains("far right"));
    // All bins empty, no markers.
    let zeros = vec![0u64; 20];
    check_both(&s, "zeros", (320, 220), |p| {
        draw_histogram(p, &edges, &zeros, &[], &options)
    });
    // One bin with a huge count.
    let options = HistogramOptions {
        size: (200, 160),
        ..HistogramOptions::default()
    };
    check_both(&s, "huge", (200, 160), |p| {
        draw_histogram(p, &[0.0, 1.0], &[u64::MAX], &[], &options)
    });
}

#[test]
fn qq_plot_with_each_reference_line() {
    let s = Scratch::new();
    let theory: Vec<f64> = (0..50).map(|i| (i as f64 - 24.5) / 10.0).collect();
    let mut sample: Vec<f64> = theory
        .iter()
        .map(|t| 20.0 + 5.0 * t + (t * 7.0).sin())
        .collect();
    sample[3] = f64::NAN;
    for (name, reference) in [
        ("quartiles", ReferenceLine::Quartiles),
        ("identity", ReferenceLine::Identity),
        (
            "line",
            ReferenceLine::Line {
                intercept: 20.0,
                slope: 5.0,
            },
        ),
        ("none", ReferenceLine::None),
    ] {
        let options = QqOptions {
            title: name.into(),
            size: (240, 240),
            reference,
            ..QqOptions::default()
        };
        check_both(&s, name, (240, 240), |p| {
            draw_qq(p, &theory, &sample, &options)
        });
    }
}

#[test]
fn snapshot_strip_side_by_side() {
    let s = Scratch::new();
    let grid = Grid::hexagonal(5, 5).unwrap();
    let a = field(&grid);
    let b: Vec<[f32; 3]> = a.iter().map(|c| [c[2], c[1], c[0]]).collect();
    let frames = [
        Snapshot {
            caption: "epoch 0",
            colours: &a[..],
        },
        Snapshot {
            caption: "end",
            colours: &b[..],
        },
    ];
    let options = StripOptions {
        title: "training".into(),
        size: Some((360, 200)),
        ..StripOptions::default()
    };
    let (_, svg) = check_both(&s, "strip", (360, 200), |p| {
        draw_snapshot_strip(p, &grid, &frames, &options)
    });
    assert!(svg.contains("epoch 0") && svg.contains("end"));
    // Automatic size grows with the number of snapshots.
    draw_snapshot_strip(s.path("auto.png"), &grid, &frames, &StripOptions::default()).unwrap();
    let info = png::Decoder::new(std::fs::File::open(s.path("auto.png")).unwrap())
        .read_info()
        .unwrap();
    assert!(info.info().width > 2 * info.info().height);
}

#[test]
fn tiny_pictures_and_odd_grids_do_not_panic() {
    let s = Scratch::new();
    let grids = [
        Grid::rectangular(1, 1).unwrap(),
        Grid::line(12).unwrap(),
        Grid::hexagonal(1, 5).unwrap(),
        Grid::hexagonal(9, 2).unwrap(),
    ];
    for (k, grid) in grids.iter().enumerate() {
        let colours = field(grid);
        let values: Vec<f64> = (0..grid.len()).map(|u| u as f64).collect();
        let labels = [UnitLabel::new(0, "a label much wider than the picture")];
        for size in [(16, 16), (40, 300), (300, 40)] {
            let p = |n: &str| s.path(&format!("{n}-{k}-{}x{}.png", size.0, size.1));
            let title = "a title much wider than the picture".to_string();
            draw_colour_map(
                p("map"),
                grid,
                &colours,
                &labels,
                &MapOptions {
                    title: title.clone(),
                    size,
                    ..MapOptions::default()
                },
            )
            .unwrap();
            draw_heat_map(
                p("heat"),
                grid,
                &values,
                &HeatMapOptions {
                    title: title.clone(),
                    size,
                    annotate: true,
                    bar_label: "x".into(),
                    ..HeatMapOptions::default()
                },
            )
            .unwrap();
            draw_component_planes(
                p("planes"),
                grid,
                &values,
                1,
                &["f"],
                &PlanesOptions {
                    size: Some(size),
                    ..PlanesOptions::default()
                },
            )
            .unwrap();
            draw_codebook_mosaic(
                p("mosaic"),
                grid,
                &values,
                (1, 1),
                &MosaicOptions {
                    size,
                    ..MosaicOptions::default()
                },
            )
            .unwrap();
            let frames = [Snapshot {
                caption: "c",
                colours: &colours[..],
            }];
            draw_snapshot_strip(
                p("strip"),
                grid,
                &frames,
                &StripOptions {
                    size: Some(size),
                    ..StripOptions::default()
                },
            )
            .unwrap();
            draw_curves(
                p("curves"),
                &[Series::new("s", vec![(0.0, 1.0), (1.0, 2.0)])],
                &CurveOptions {
                    title: title.clone(),
                    size,
                    ..CurveOptions::default()
                },
            )
            .unwrap();
            draw_histogram(
                p("hist"),
                &[0.0, 1.0, 2.0],
                &[3, 4],
                &[Marker::new(1.5, "m")],
                &HistogramOptions {
                    size,
                    ..HistogramOptions::default()
                },
            )
            .unwrap();
            draw_qq(
                p("qq"),
                &[0.0, 1.0],
                &[0.0, 1.0],
                &QqOptions {
                    size,
                    ..QqOptions::default()
                },
            )
            .unwrap();
            draw_assignment(
                p("assign"),
                &[(0.0, 0.0)],
                &[(1.0, 1.0)],
                &[0],
                &[],
                &AssignmentOptions {
                    size,
                    cost: Some(1.41),
                    ..AssignmentOptions::default()
                },
            )
            .unwrap();
        }
    }
}

#[test]
fn writing_leaves_no_temporary_files_and_replaces_old_pictures() {
    let s = Scratch::new();
    let grid = Grid::rectangular(3, 3).unwrap();
    let path = s.path("map.png");
    std::fs::write(&path, b"old").unwrap();
    let options = MapOptions {
        size: (64, 64),
        ..MapOptions::default()
    };
    draw_colour_map(&path, &grid, &field(&grid), &[], &options).unwrap();
    check_png(&path, (64, 64), 3);
    // A failed call leaves the old picture alone and adds nothing.
    let bad = vec![[0.5f32; 3]; 2];
    assert!(draw_colour_map(&path, &grid, &bad, &[], &options).is_err());
    check_png(&path, (64, 64), 3);
    assert_eq!(s.files(), vec!["map.png".to_string()]);
}

#[test]
fn extreme_values_are_drawn_without_overflow() {
    let s = Scratch::new();
    let grid = Grid::rectangular(2, 3).unwrap();
    let values = [f64::MAX, -f64::MAX, 0.0, 1e-300, f64::MIN_POSITIVE, 1.0];
    let options = HeatMapOptions {
        annotate: true,
        size: (200, 160),
        ..HeatMapOptions::default()
    };
    check_both(&s, "heat", (200, 160), |p| {
        draw_heat_map(p, &grid, &values, &options)
    });
    let mosaic = MosaicOptions {
        size: (100, 100),
        ..MosaicOptions::default()
    };
    check_both(&s, "mosaic", (100, 100), |p| {
        draw_codebook_mosaic(p, &grid, &values, (1, 1), &mosaic)
    });
    let planes = PlanesOptions {
        size: Some((200, 100)),
        ..PlanesOptions::default()
    };
    check_both(&s, "planes", (200, 100), |p| {
        draw_component_planes(p, &grid, &values, 1, &["x"], &planes)
    });
    let curves = CurveOptions {
        size: (200, 160),
        log_y: true,
        ..CurveOptions::default()
    };
    let series = [Series::new(
        "wide",
        vec![(0.0, 1e-140), (1.0, 1e140), (2.0, 1e300)],
    )];
    check_both(&s, "curves", (200, 160), |p| {
        draw_curves(p, &series, &curves)
    });
    let hist = HistogramOptions {
        size: (200, 160),
        ..HistogramOptions::default()
    };
    check_both(&s, "hist", (200, 160), |p| {
        draw_histogram(p, &[1e149, 1e149 * 1.5, 1e150], &[1, 2], &[], &hist)
    });
    check_both(&s, "narrow", (200, 160), |p| {
        draw_histogram(p, &[1.0, 1.0 + 1e-12], &[5], &[], &hist)
    });
}

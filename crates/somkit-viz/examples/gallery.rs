//! Renders every picture type with made-up but realistic data, as PNG and SVG.
//!
//! ```text
//! cargo run -p somkit-viz --example gallery -- OUT_DIR
//! ```
//!
//! Without `OUT_DIR` the pictures go to `somkit-viz-gallery` in the system's temporary
//! folder.

use std::f64::consts::PI;
use std::path::PathBuf;

use somkit::Grid;
use somkit_viz::*;

/// The 16 basic named colours of HTML 4, as in the classic colour-SOM demonstration.
const NAMED: [(&str, [f64; 3]); 16] = [
    ("black", [0.0, 0.0, 0.0]),
    ("silver", [0.75, 0.75, 0.75]),
    ("gray", [0.5, 0.5, 0.5]),
    ("white", [1.0, 1.0, 1.0]),
    ("maroon", [0.5, 0.0, 0.0]),
    ("red", [1.0, 0.0, 0.0]),
    ("purple", [0.5, 0.0, 0.5]),
    ("fuchsia", [1.0, 0.0, 1.0]),
    ("green", [0.0, 0.5, 0.0]),
    ("lime", [0.0, 1.0, 0.0]),
    ("olive", [0.5, 0.5, 0.0]),
    ("yellow", [1.0, 1.0, 0.0]),
    ("navy", [0.0, 0.0, 0.5]),
    ("blue", [0.0, 0.0, 1.0]),
    ("teal", [0.0, 0.5, 0.5]),
    ("aqua", [0.0, 1.0, 1.0]),
];

/// A small deterministic random generator (xorshift), so the gallery needs no crates.
struct Rand(u64);

impl Rand {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let u = self.next().max(1e-12);
        let v = self.next();
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
    }
}

/// A colour map trained the classic way: a small online SOM on random colours and the 16
/// named ones, starting from mid-grey. Returns the codebook after each of `epochs` epochs
/// (index 0 is the start).
fn train_colours(grid: &Grid, epochs: usize, rng: &mut Rand) -> Vec<Vec<[f64; 3]>> {
    let mut w: Vec<[f64; 3]> = (0..grid.len())
        .map(|_| {
            let mut c = [0.5; 3];
            c.iter_mut().for_each(|v| *v += 0.1 * (rng.next() - 0.5));
            c
        })
        .collect();
    let mut history = vec![w.clone()];
    let per_epoch = 300;
    let total = (epochs * per_epoch) as f64;
    let sigma0 = grid.rows().max(grid.cols()) as f64 / 2.0;
    for e in 0..epochs {
        for i in 0..per_epoch {
            let t = (e * per_epoch + i) as f64 / total;
            let x = if rng.next() < 0.3 {
                NAMED[(rng.next() * 16.0) as usize % 16].1
            } else {
                [rng.next(), rng.next(), rng.next()]
            };
            let bmu = (0..w.len())
                .min_by(|&a, &b| dist(&w[a], &x).total_cmp(&dist(&w[b], &x)))
                .unwrap();
            let alpha = 0.5 * (1.0 - t) + 0.01;
            let sigma = sigma0 * (1.0 - t) + 0.6;
            for (u, wu) in w.iter_mut().enumerate() {
                let d = grid.distance(bmu, u);
                let h = alpha * (-d * d / (2.0 * sigma * sigma)).exp();
                for k in 0..3 {
                    wu[k] += h * (x[k] - wu[k]);
                }
            }
        }
        history.push(w.clone());
    }
    history
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Each named colour on the unit nearest to it.
fn named_labels(field: &[[f64; 3]]) -> Vec<UnitLabel> {
    NAMED
        .iter()
        .map(|(name, rgb)| {
            let unit = (0..field.len())
                .min_by(|&a, &b| dist(&field[a], rgb).total_cmp(&dist(&field[b], rgb)))
                .unwrap();
            UnitLabel::new(unit, *name)
        })
        .collect()
}

fn u_matrix(grid: &Grid, field: &[[f64; 3]]) -> Vec<f64> {
    (0..grid.len())
        .map(|u| {
            let n = grid.neighbours(u);
            n.iter().map(|&v| dist(&field[u], &field[v])).sum::<f64>() / n.len() as f64
        })
        .collect()
}

/// The cheapest one-to-one assignment, by trying every permutation (7! = 5040 here).
fn best_assignment(robots: &[(f64, f64)], targets: &[(f64, f64)]) -> Vec<usize> {
    fn visit(
        k: usize,
        perm: &mut Vec<usize>,
        cost: &dyn Fn(&[usize]) -> f64,
        best: &mut (f64, Vec<usize>),
    ) {
        if k == perm.len() {
            let c = cost(perm);
            if c < best.0 {
                *best = (c, perm.clone());
            }
            return;
        }
        for i in k..perm.len() {
            perm.swap(k, i);
            visit(k + 1, perm, cost, best);
            perm.swap(k, i);
        }
    }
    let cost = |p: &[usize]| {
        p.iter()
            .enumerate()
            .map(|(r, &t)| {
                ((robots[r].0 - targets[t].0).powi(2) + (robots[r].1 - targets[t].1).powi(2)).sqrt()
            })
            .sum::<f64>()
    };
    let mut perm: Vec<usize> = (0..robots.len()).collect();
    let mut best = (f64::INFINITY, perm.clone());
    visit(0, &mut perm, &cost, &mut best);
    best.1
}

/// Acklam's approximation of the standard normal quantile function.
fn normal_quantile(p: f64) -> f64 {
    let a = [
        -39.696_830_286_653_76,
        220.946_098_424_520_5,
        -275.928_510_446_969,
        138.357_751_867_269,
        -30.664_798_066_147_16,
        2.506_628_277_459_239,
    ];
    let b = [
        -54.476_098_798_224_06,
        161.585_836_858_040_9,
        -155.698_979_859_886_6,
        66.801_311_887_719_72,
        -13.280_681_552_885_72,
    ];
    let c = [
        -0.007_784_894_002_430_293,
        -0.322_396_458_041_136_5,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    let d = [
        0.007_784_695_709_041_462,
        0.322_467_129_070_039_8,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let tail = |q: f64| {
        (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5])
            / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q
            / (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0)
    }
}

fn main() -> Result<()> {
    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("somkit-viz-gallery"));
    std::fs::create_dir_all(&out).map_err(|error| VizError::Io {
        path: out.clone(),
        error,
    })?;
    let mut rng = Rand(0x9E37_79B9_7F4A_7C15);

    for ext in ["png", "svg"] {
        let file = |name: &str| out.join(format!("{name}.{ext}"));

        // 1. Colour maps on rectangular and hexagonal 15 x 15 grids.
        for (name, grid) in [
            ("rectangular", Grid::rectangular(15, 15).unwrap()),
            ("hexagonal", Grid::hexagonal(15, 15).unwrap()),
        ] {
            let field = train_colours(&grid, 10, &mut rng).pop().unwrap();
            let labels = named_labels(&field);
            let options = MapOptions {
                title: format!("16 named colours on a {name} 15 x 15 map"),
                ..MapOptions::default()
            };
            draw_colour_map(
                file(&format!("colours_{name}")),
                &grid,
                &field,
                &labels,
                &options,
            )?;
        }

        // 2. U-matrix and hit map.
        let hex = Grid::hexagonal(15, 15).unwrap();
        let field = train_colours(&hex, 10, &mut rng).pop().unwrap();
        let um = u_matrix(&hex, &field);
        draw_heat_map(
            file("u_matrix"),
            &hex,
            &um,
            &HeatMapOptions {
                title: "U-matrix".into(),
                bar_label: "mean distance to neighbours".into(),
                ..HeatMapOptions::default()
            },
        )?;
        let small = Grid::rectangular(8, 10).unwrap();
        let hits: Vec<u64> = (0..small.len())
            .map(|u| {
                let (r, c) = small.coords(u);
                let d = ((r as f64 - 3.0).powi(2) + (c as f64 - 6.0).powi(2)).sqrt();
                (120.0 * (-d * d / 12.0).exp() + 3.0 * rng.next()).floor() as u64
            })
            .collect();
        draw_heat_map(
            file("hits"),
            &small,
            &hits,
            &HeatMapOptions {
                title: "Hit map (samples per unit)".into(),
                bar_label: "hits".into(),
                annotate: true,
                colourmap: Colourmap::Magma,
                outline: true,
                ..HeatMapOptions::default()
            },
        )?;

        // 3. Component planes of a 6-feature codebook.
        let names = [
            "red",
            "green",
            "blue",
            "brightness",
            "saturation",
            "x position",
        ];
        let codebook: Vec<f64> = field
            .iter()
            .enumerate()
            .flat_map(|(u, c)| {
                let max = c.iter().cloned().fold(f64::MIN, f64::max);
                let min = c.iter().cloned().fold(f64::MAX, f64::min);
                [
                    c[0],
                    c[1],
                    c[2],
                    (c[0] + c[1] + c[2]) / 3.0,
                    max - min,
                    hex.position(u).0,
                ]
            })
            .collect();
        draw_component_planes(
            file("planes"),
            &hex,
            &codebook,
            6,
            &names,
            &PlanesOptions {
                title: "Component planes".into(),
                ..PlanesOptions::default()
            },
        )?;

        // 4. Mosaic of 10 x 10 units with 28 x 28 blobs.
        let grid = Grid::rectangular(10, 10).unwrap();
        let mut mosaic = Vec::with_capacity(grid.len() * 784);
        for u in 0..grid.len() {
            let (r, c) = grid.coords(u);
            // A ring whose centre, radius and thickness drift across the map, plus a stroke.
            let (cy, cx) = (9.0 + r as f64, 9.0 + c as f64);
            let radius = 3.0 + 0.5 * r as f64;
            let angle = PI * c as f64 / 10.0;
            for i in 0..28 {
                for j in 0..28 {
                    let (dy, dx) = (i as f64 - cy, j as f64 - cx);
                    let ring = (-(((dy * dy + dx * dx).sqrt() - radius).powi(2)) / 2.0).exp();
                    let along = dx * angle.cos() + dy * angle.sin();
                    let across = -dx * angle.sin() + dy * angle.cos();
                    let stroke =
                        (-across * across / 1.5).exp() * if along.abs() < 9.0 { 1.0 } else { 0.0 };
                    mosaic.push((ring.max(0.8 * stroke)) as f32);
                }
            }
        }
        draw_codebook_mosaic(
            file("mosaic"),
            &grid,
            &mosaic,
            (28, 28),
            &MosaicOptions {
                title: "Codebook (10 x 10 units of 28 x 28)".into(),
                ..MosaicOptions::default()
            },
        )?;

        // 5. Curves: quality per epoch (log y) and epochs to zero TE vs learning rate.
        let qe: Vec<f64> = (0..30)
            .map(|e| 0.05 + 0.6 * (-(e as f64) / 6.0).exp())
            .collect();
        let te: Vec<f64> = (0..30)
            .map(|e| (0.4 * (-(e as f64) / 4.0).exp() - 0.002).max(0.0))
            .collect();
        let loss: Vec<f64> = (0..30)
            .map(|e| 2.0 + 20.0 * (-(e as f64) / 8.0).exp())
            .collect();
        draw_curves(
            file("curves"),
            &[
                Series::from_values("quantization error", 0.0, &qe),
                Series::from_values("topographic error", 0.0, &te),
                Series::from_values("loss", 0.0, &loss),
            ],
            &CurveOptions {
                title: "Training (log scale; zero TE not drawn)".into(),
                x_label: "epoch".into(),
                y_label: "error".into(),
                log_y: true,
                ..CurveOptions::default()
            },
        )?;
        let rates: [f64; 8] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8];
        let epochs = |k: f64| -> Vec<(f64, f64)> {
            rates
                .iter()
                .map(|&a| (a, (k / a.sqrt() + 2.0).round()))
                .collect()
        };
        draw_curves(
            file("epochs_vs_rate"),
            &[
                Series::new("5 x 5 map", epochs(3.0)),
                Series::new("10 x 10 map", epochs(6.0)),
            ],
            &CurveOptions {
                title: "Epochs to zero topographic error".into(),
                x_label: "learning rate".into(),
                y_label: "epochs".into(),
                log_x: true,
                ..CurveOptions::default()
            },
        )?;

        // 6. Assignment of 7 robots to 7 targets with trajectories.
        let robots: Vec<(f64, f64)> = (0..7).map(|_| (rng.next(), rng.next())).collect();
        let targets: Vec<(f64, f64)> = (0..7).map(|_| (rng.next(), rng.next())).collect();
        let assigned = best_assignment(&robots, &targets);
        let trajectories: Vec<Vec<(f64, f64)>> = robots
            .iter()
            .zip(&assigned)
            .map(|(&(rx, ry), &t)| {
                let (tx, ty) = targets[t];
                (0..=20)
                    .map(|s| {
                        let f = s as f64 / 20.0;
                        let g = 1.0 - (1.0 - f).powi(3);
                        let wobble = 0.06 * (PI * f).sin();
                        (
                            rx + (tx - rx) * g + wobble * (ty - ry),
                            ry + (ty - ry) * g - wobble * (tx - rx),
                        )
                    })
                    .collect()
            })
            .collect();
        let cost: f64 = robots
            .iter()
            .zip(&assigned)
            .map(|(&(rx, ry), &t)| {
                ((rx - targets[t].0).powi(2) + (ry - targets[t].1).powi(2)).sqrt()
            })
            .sum();
        draw_assignment(
            file("assignment"),
            &robots,
            &targets,
            &assigned,
            &trajectories,
            &AssignmentOptions {
                title: "Optimal assignment, 7 robots and 7 targets".into(),
                cost: Some(cost),
                ..AssignmentOptions::default()
            },
        )?;

        // 7. Histogram of the costs of all arrangements with three markers.
        let edges: Vec<f64> = (0..=60).map(|i| 10.0 + 0.6 * i as f64).collect();
        let counts: Vec<u64> = (0..60)
            .map(|i| {
                let x = 10.3 + 0.6 * i as f64;
                (5040.0 * 0.6 / (5.172 * (2.0 * PI).sqrt())
                    * (-(x - 26.84f64).powi(2) / (2.0 * 5.172 * 5.172)).exp())
                .round() as u64
            })
            .collect();
        draw_histogram(
            file("histogram"),
            &edges,
            &counts,
            &[
                Marker::new(11.66, "optimum 11.66"),
                Marker::new(14.58, "SOM 14.58"),
                Marker::new(26.84, "random mean 26.84"),
            ],
            &HistogramOptions {
                title: "Cost of all 5040 arrangements (7 x 7)".into(),
                x_label: "total distance".into(),
                y_label: "arrangements".into(),
                ..HistogramOptions::default()
            },
        )?;

        // 8. QQ plot of a normal sample.
        let n = 300;
        let mut sample: Vec<f64> = (0..n).map(|_| 26.84 + 5.172 * rng.normal()).collect();
        sample.sort_by(f64::total_cmp);
        let theory: Vec<f64> = (0..n)
            .map(|i| normal_quantile((i as f64 + 0.5) / n as f64))
            .collect();
        draw_qq(
            file("qq"),
            &theory,
            &sample,
            &QqOptions {
                title: "Normal QQ plot of arrangement costs".into(),
                ..QqOptions::default()
            },
        )?;

        // 9. Snapshot strip: random start, after one epoch, end.
        let grid = Grid::rectangular(15, 15).unwrap();
        let history = train_colours(&grid, 10, &mut rng);
        let (start, mid, end) = (&history[0], &history[1], &history[10]);
        draw_snapshot_strip(
            file("snapshots"),
            &grid,
            &[
                Snapshot {
                    caption: "start",
                    colours: start,
                },
                Snapshot {
                    caption: "after epoch 1",
                    colours: mid,
                },
                Snapshot {
                    caption: "after epoch 10",
                    colours: end,
                },
            ],
            &StripOptions {
                title: "Training the colour map".into(),
                ..StripOptions::default()
            },
        )?;
    }
    println!("{}", out.display());
    Ok(())
}

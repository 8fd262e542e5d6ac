use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_rbf::{Centres, KMeans, RbfClassifier, RbfError, RbfParams, Rows, Width};

fn rows<'a>(v: &'a [f64], d: usize) -> Rows<'a> {
    Rows::new(v, d, "input").unwrap()
}

/// Solves A·x = b by Gaussian elimination with partial pivoting (the naive reference).
fn naive_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        let pivot = a[c].clone();
        for r in c + 1..n {
            let f = a[r][c] / pivot[c];
            for (ark, pk) in a[r][c..].iter_mut().zip(&pivot[c..]) {
                *ark -= f * pk;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

#[test]
fn least_squares_matches_a_naive_solve() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for (n, d, k, bias, lambda) in [
        (40, 2, 6, false, 1e-3),
        (80, 3, 10, true, 1e-2),
        (30, 20, 5, true, 0.1),
    ] {
        let x: Vec<f64> = (0..n * d).map(|_| rng.random::<f64>()).collect();
        let y: Vec<f64> = (0..n * 2).map(|_| rng.random::<f64>()).collect();
        let params = RbfParams::new(Centres::KMeans(KMeans::new(k).seed(5)))
            .width(Width::Common)
            .lambda(lambda)
            .bias(bias);
        let net = params
            .fit(&rows(&x, d), &Rows::new(&y, 2, "target").unwrap())
            .unwrap();
        // Φ by hand.
        let p = k + usize::from(bias);
        let phi: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let mut row: Vec<f64> = (0..k)
                    .map(|c| {
                        let d2: f64 = (0..d)
                            .map(|j| (x[i * d + j] - net.centres()[c * d + j]).powi(2))
                            .sum();
                        (-d2 / (2.0 * net.widths()[c].powi(2))).exp()
                    })
                    .collect();
                if bias {
                    row.push(1.0);
                }
                row
            })
            .collect();
        for o in 0..2 {
            let a: Vec<Vec<f64>> = (0..p)
                .map(|r| {
                    (0..p)
                        .map(|c| {
                            (0..n).map(|i| phi[i][r] * phi[i][c]).sum::<f64>()
                                + if r == c { lambda } else { 0.0 }
                        })
                        .collect()
                })
                .collect();
            let b: Vec<f64> = (0..p)
                .map(|r| (0..n).map(|i| phi[i][r] * y[i * 2 + o]).sum())
                .collect();
            let w = naive_solve(a, b);
            for (r, wr) in w.iter().enumerate() {
                let got = net.weights()[r * 2 + o];
                assert!(
                    (got - wr).abs() <= 1e-8 * (1.0 + wr.abs()),
                    "n {n} d {d}: {got} vs {wr}"
                );
            }
        }
        // Predictions are Φ·W.
        let pred = net.predict(&rows(&x, d)).unwrap();
        for i in 0..n {
            for o in 0..2 {
                let by_hand: f64 = (0..p).map(|r| phi[i][r] * net.weights()[r * 2 + o]).sum();
                assert!((pred[i * 2 + o] - by_hand).abs() < 1e-10);
            }
        }
    }
}

#[test]
fn known_functions_are_interpolated() {
    // sin on [0, 2π] with 20 k-means centres.
    let x: Vec<f64> = (0..200)
        .map(|i| i as f64 / 199.0 * std::f64::consts::TAU)
        .collect();
    let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
    let net = RbfParams::new(Centres::KMeans(KMeans::new(20)))
        .lambda(1e-10)
        .fit(&rows(&x, 1), &rows(&y, 1))
        .unwrap();
    let test: Vec<f64> = (0..57).map(|i| 0.1 + i as f64 * 0.1).collect();
    let p = net.predict(&rows(&test, 1)).unwrap();
    let worst = test
        .iter()
        .zip(&p)
        .map(|(t, q)| (t.sin() - q).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "sin: {worst}");

    // A 2-D Gaussian bump with two outputs, per-unit widths and a bias.
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let x: Vec<f64> = (0..800).map(|_| rng.random::<f64>() * 2.0 - 1.0).collect();
    let f = |a: f64, b: f64| [(-(a * a + b * b) * 2.0).exp(), a * b];
    let y: Vec<f64> = x.chunks(2).flat_map(|p| f(p[0], p[1])).collect();
    let net = RbfParams::new(Centres::KMeans(KMeans::new(60).seed(2)))
        .width(Width::PerUnit { neighbours: 3 })
        .bias(true)
        .lambda(1e-8)
        .fit(&rows(&x, 2), &rows(&y, 2))
        .unwrap();
    let test: Vec<f64> = (0..200).map(|_| rng.random::<f64>() * 1.6 - 0.8).collect();
    let p = net.predict(&rows(&test, 2)).unwrap();
    let mut worst: f64 = 0.0;
    for (q, out) in test.chunks(2).zip(p.chunks(2)) {
        let want = f(q[0], q[1]);
        worst = worst
            .max((want[0] - out[0]).abs())
            .max((want[1] - out[1]).abs());
    }
    assert!(worst < 0.05, "bump: {worst}");

    // Exact interpolation: one centre per sample passes through every sample.
    let x = [0.0, 0.3, 0.5, 0.9, 1.4];
    let y = [1.0, -2.0, 0.5, 3.0, 0.0];
    let net = RbfParams::new(Centres::Samples)
        .width(Width::Fixed(0.2))
        .lambda(1e-12)
        .fit(&rows(&x, 1), &rows(&y, 1))
        .unwrap();
    let p = net.predict(&rows(&x, 1)).unwrap();
    for (a, b) in p.iter().zip(&y) {
        assert!((a - b).abs() < 1e-6);
    }
}

#[test]
fn the_product_path_matches_the_direct_path() {
    // Dimension 20 uses the matrix product; the same data with per-coordinate loops must
    // give the same responses, so the same fitted outputs up to rounding.
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let (n, d) = (300, 20);
    let x: Vec<f64> = (0..n * d).map(|_| rng.random::<f64>()).collect();
    let y: Vec<f64> = x.chunks(d).map(|r| r.iter().sum::<f64>()).collect();
    let net = RbfParams::new(Centres::KMeans(KMeans::new(15)))
        .lambda(1e-4)
        .fit(&rows(&x, d), &rows(&y, 1))
        .unwrap();
    let p = net.predict(&rows(&x, d)).unwrap();
    for (i, row) in x.chunks(d).enumerate() {
        let by_hand: f64 = (0..15)
            .map(|c| {
                let d2: f64 = row
                    .iter()
                    .zip(&net.centres()[c * d..(c + 1) * d])
                    .map(|(a, b)| (a - b).powi(2))
                    .sum();
                net.weights()[c] * (-d2 / (2.0 * net.widths()[c].powi(2))).exp()
            })
            .sum();
        assert!((p[i] - by_hand).abs() < 1e-9);
    }
}

#[test]
fn kmeans_finds_separated_clusters_and_is_deterministic() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let centres = [(0.0, 0.0), (5.0, 5.0), (-5.0, 5.0)];
    let x: Vec<f64> = (0..300)
        .flat_map(|i| {
            let (a, b) = centres[i % 3];
            [a + rng.random::<f64>() * 0.2, b + rng.random::<f64>() * 0.2]
        })
        .collect();
    let km = KMeans::new(3).seed(8);
    let c = km.fit(&rows(&x, 2)).unwrap();
    assert_eq!(c, km.fit(&rows(&x, 2)).unwrap());
    for (a, b) in centres {
        assert!(c
            .chunks(2)
            .any(|p| (p[0] - a - 0.1).abs() < 0.05 && (p[1] - b - 0.1).abs() < 0.05));
    }
    // One thread or two: the same centres.
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(one.install(|| km.fit(&rows(&x, 2)).unwrap()), c);
}

#[test]
fn classification_of_two_moons_like_clusters() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let mut x = Vec::new();
    let mut labels = Vec::new();
    for i in 0..400 {
        let t = rng.random::<f64>() * std::f64::consts::PI;
        let (px, py, l) = if i % 2 == 0 {
            (t.cos(), t.sin(), "upper")
        } else {
            (1.0 - t.cos(), 0.5 - t.sin(), "lower")
        };
        x.extend([
            px + rng.random::<f64>() * 0.1,
            py + rng.random::<f64>() * 0.1,
        ]);
        labels.push(l);
    }
    let params = RbfParams::new(Centres::KMeans(KMeans::new(30))).lambda(1e-6);
    let clf = RbfClassifier::fit(&params, &rows(&x[..600], 2), &labels[..300]).unwrap();
    let got = clf.classify(&rows(&x[600..], 2)).unwrap();
    let right = got
        .iter()
        .zip(&labels[300..])
        .filter(|(a, b)| a == b)
        .count();
    assert!(right >= 98, "{right} of 100");
    assert_eq!(clf.classes(), ["lower", "upper"]);
}

#[test]
fn bad_input_gets_clear_errors() {
    assert_eq!(Rows::new(&[], 2, "input").unwrap_err(), RbfError::EmptyData);
    assert_eq!(
        Rows::new(&[1.0, f64::INFINITY], 1, "target")
            .unwrap_err()
            .to_string(),
        "target row 1, column 0 is not finite: inf"
    );
    assert!(matches!(
        Rows::new(&[1.0; 3], 2, "input").unwrap_err(),
        RbfError::Ragged { .. }
    ));
    let x = [0.0, 1.0, 2.0];
    let y = [0.0, 1.0];
    let p = RbfParams::new(Centres::Samples);
    assert_eq!(
        p.fit(&rows(&x, 1), &rows(&y, 1)).unwrap_err(),
        RbfError::RowMismatch {
            inputs: 3,
            targets: 2
        }
    );
    let y = [0.0, 1.0, 2.0];
    let err = RbfParams::new(Centres::KMeans(KMeans::new(5)))
        .fit(&rows(&[1.0, 1.0, 2.0], 1), &rows(&y, 1))
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "5 centres were asked for, but the data has only 2 distinct samples"
    );
    assert!(RbfParams::new(Centres::Samples)
        .lambda(-1.0)
        .fit(&rows(&x, 1), &rows(&y, 1))
        .is_err());
    assert!(RbfParams::new(Centres::Samples)
        .width(Width::Fixed(0.0))
        .fit(&rows(&x, 1), &rows(&y, 1))
        .is_err());
    let err = RbfParams::new(Centres::Given {
        values: vec![0.0, 0.0],
        dim: 2,
    })
    .fit(&rows(&x, 1), &rows(&y, 1))
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the codebook has dimension 2, the network expects 1"
    );
    // One centre: no common width exists.
    let err = RbfParams::new(Centres::KMeans(KMeans::new(1)))
        .fit(&rows(&x, 1), &rows(&y, 1))
        .unwrap_err();
    assert!(err.to_string().contains("two distinct centres"));
    // Duplicate centres with λ = 0: not positive definite.
    let err = RbfParams::new(Centres::Given {
        values: vec![0.0, 0.0, 1.0],
        dim: 1,
    })
    .width(Width::Fixed(0.5))
    .lambda(0.0)
    .fit(&rows(&x, 1), &rows(&y, 1))
    .unwrap_err();
    assert_eq!(err, RbfError::IllConditioned { lambda: 0.0 });
    let net = RbfParams::new(Centres::Samples)
        .fit(&rows(&x, 1), &rows(&y, 1))
        .unwrap();
    assert!(matches!(
        net.predict(&rows(&[0.0, 0.0], 2)).unwrap_err(),
        RbfError::DimensionMismatch { .. }
    ));
    let err =
        RbfClassifier::fit(&RbfParams::new(Centres::Samples), &rows(&x, 1), &["a"]).unwrap_err();
    assert_eq!(
        err,
        RbfError::LabelMismatch {
            labels: 1,
            samples: 3
        }
    );
}

#[test]
fn som_codebook_centres() {
    use somkit::{Grid, Init, Samples, Som, TrainConfig};
    let v: Vec<f32> = (0..400)
        .flat_map(|i| [(i % 20) as f32 / 19.0, (i / 20) as f32 / 19.0])
        .collect();
    let data = Samples::new(&v, 2).unwrap();
    let grid = Grid::rectangular(4, 4).unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Pca, 0).unwrap();
    TrainConfig::batch(10)
        .check(&grid)
        .unwrap()
        .train(&mut som, &data, &mut ())
        .unwrap();
    let x: Vec<f64> = v.iter().map(|&a| f64::from(a)).collect();
    let y: Vec<f64> = x.chunks(2).map(|p| p[0] + p[1]).collect();
    let net = RbfParams::new(Centres::from_som(&som))
        .bias(true)
        .fit(&rows(&x, 2), &rows(&y, 1))
        .unwrap();
    assert_eq!(net.units(), 16);
    let p = net.predict(&rows(&[0.5, 0.5], 2)).unwrap();
    assert!((p[0] - 1.0).abs() < 0.05, "{}", p[0]);
}

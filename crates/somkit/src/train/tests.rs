//! Training against slow, obviously correct reference implementations.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::bmu::{search_naive, CodebookRef};
use crate::distance::VectorDistance;
use crate::init::Init;
use crate::neighbourhood::Kernel;

fn random_values(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| rng.random::<f32>()).collect()
}

/// Kohonen's batch map straight from the definition, in f64.
fn naive_batch_epoch(som: &Som, data: &Samples, h: &Neighbourhood, sigma: f64) -> Vec<f32> {
    let dim = som.dim();
    let grid = som.grid();
    let cb = CodebookRef {
        values: som.codebook(),
        dim,
    };
    let bmus = search_naive(data, cb, som.distance());
    let mut out = som.codebook().to_vec();
    for k in 0..som.units() {
        let mut num = vec![0f64; dim];
        let mut den = vec![0f64; dim];
        for (i, (b, _)) in bmus.iter().enumerate() {
            let w = h.weight_sq(grid.squared_distance(k, *b), sigma);
            for c in 0..dim {
                let x = data.row(i)[c];
                if !x.is_nan() {
                    num[c] += w * x as f64;
                    den[c] += w;
                }
            }
        }
        for c in 0..dim {
            if den[c] > 0.0 {
                out[k * dim + c] = (num[c] / den[c]) as f32;
            }
        }
    }
    out
}

/// Online training straight from the definition, in f64, same presentation order.
fn naive_online(trainer: &Trainer, som: &Som, data: &Samples) -> Vec<f32> {
    let dim = som.dim();
    let grid = som.grid();
    let c = trainer.config();
    let mut w: Vec<f64> = som.codebook().iter().map(|v| *v as f64).collect();
    let n = data.len();
    for epoch in 0..c.epochs {
        let mut order: Vec<usize> = (0..n).collect();
        if c.order == Order::Shuffled {
            order.shuffle(&mut trainer.epoch_rng(epoch));
        }
        for (step, &i) in order.iter().enumerate() {
            let (t, total) = trainer.time(epoch, step, n);
            let alpha = c.learning_rate.value(t, total);
            let sigma = trainer.radius().value(t, total).max(MIN_SIGMA);
            let x = data.row(i);
            let mut best = (0, f64::INFINITY);
            for k in 0..som.units() {
                let d: f64 = (0..dim)
                    .map(|q| (x[q] as f64 - w[k * dim + q]).powi(2))
                    .sum();
                if d < best.1 {
                    best = (k, d);
                }
            }
            for k in 0..som.units() {
                let h = c
                    .neighbourhood
                    .weight_sq(grid.squared_distance(best.0, k), sigma);
                for q in 0..dim {
                    w[k * dim + q] += alpha * h * (x[q] as f64 - w[k * dim + q]);
                }
            }
        }
    }
    w.into_iter().map(|v| v as f32).collect()
}

fn assert_close(a: &[f32], b: &[f32], tol: f32, what: &str) {
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol, "{what}: index {i}: {x} vs {y}");
    }
}

fn grids() -> Vec<Grid> {
    vec![
        Grid::rectangular(4, 5).unwrap(),
        Grid::rectangular(4, 6).unwrap().into_toroidal().unwrap(),
        Grid::hexagonal(5, 4).unwrap(),
        Grid::hexagonal(4, 5).unwrap().into_toroidal().unwrap(),
        Grid::line(7).unwrap(),
    ]
}

#[test]
fn batch_epoch_matches_the_naive_batch_map() {
    let dim = 20; // large enough for the GEMM search
    let x = random_values(60 * dim, 1);
    let data = Samples::new(&x, dim).unwrap();
    for grid in grids() {
        for kernel in [Kernel::Gaussian, Kernel::Bubble, Kernel::Triangle] {
            for sigma in [0.7, 1.5, 4.0] {
                let h = Neighbourhood::new(kernel);
                let som = Som::initialised(grid, &data, &Init::Samples, 3).unwrap();
                let want = naive_batch_epoch(&som, &data, &h, sigma);
                let mut ways = vec![batch::Smoothing::Gather, batch::Smoothing::Dense];
                if kernel == Kernel::Gaussian && grid.topology() == crate::Topology::Rectangular {
                    ways.push(batch::Smoothing::Separable);
                }
                for way in ways {
                    let mut fast = som.clone();
                    batch::smooth_with(&mut fast, &data, &h, sigma, way);
                    assert_close(
                        fast.codebook(),
                        &want,
                        1e-5,
                        &format!("{grid:?} {kernel:?} sigma {sigma} {way:?}"),
                    );
                }
            }
        }
    }
}

#[test]
fn batch_training_matches_naive_over_epochs_with_missing_values() {
    let dim = 3;
    let mut x = random_values(40 * dim, 2);
    x[4] = f32::NAN;
    x[17] = f32::NAN;
    let data = Samples::with_missing(&x, dim).unwrap();
    for grid in [
        Grid::hexagonal(4, 4).unwrap(),
        Grid::rectangular(4, 5).unwrap().into_toroidal().unwrap(),
    ] {
        let h = Neighbourhood::new(Kernel::Gaussian);
        let trainer = TrainConfig::batch(5)
            .radius(Schedule::linear(3.0, 0.5))
            .check(&grid)
            .unwrap();
        let mut som = Som::initialised(grid, &data, &Init::Pca, 0).unwrap();
        let mut reference = som.clone();
        trainer.train(&mut som, &data, &mut ()).unwrap();
        for epoch in 0..5 {
            let sigma = trainer.sigma(epoch, data.len());
            let w = naive_batch_epoch(&reference, &data, &h, sigma);
            reference = Som::new(grid, dim, w).unwrap();
        }
        assert_close(
            som.codebook(),
            reference.codebook(),
            1e-5,
            &format!("batch with NaN on {grid:?}"),
        );
    }
}

#[test]
fn online_training_matches_the_naive_loop() {
    // Dimensions for each shape of the update pass: across units, unit by unit, fused.
    for dim in [3, 12, 70] {
        let x = random_values(30 * dim, 4);
        let data = Samples::new(&x, dim).unwrap();
        for grid in grids() {
            for (kernel, order, cutoff) in [
                (Kernel::Gaussian, Order::Shuffled, None),
                (Kernel::Gaussian, Order::Sequential, Some(1.5)),
                (Kernel::Bubble, Order::Sequential, None),
                (Kernel::MexicanHat, Order::Shuffled, None),
                (Kernel::Triangle, Order::Sequential, Some(0.8)),
            ] {
                let mut h = Neighbourhood::new(kernel);
                if let Some(c) = cutoff {
                    h = h.with_cutoff(c).unwrap();
                }
                let trainer = TrainConfig::online(3)
                    .neighbourhood(h)
                    .order(order)
                    .learning_rate(Schedule::inverse(0.5, 45.0))
                    .radius(Schedule::linear(2.5, 0.5))
                    .seed(9)
                    .check(&grid)
                    .unwrap();
                let mut som = Som::initialised(grid, &data, &Init::Uniform, 1).unwrap();
                let want = naive_online(&trainer, &som, &data);
                trainer.train(&mut som, &data, &mut ()).unwrap();
                let what = format!("dim {dim} {grid:?} {kernel:?} {cutoff:?}");
                assert_close(som.codebook(), &want, 2e-4, &what);
            }
        }
    }
}

/// Data in which some components are 0 in every sample and the others often: the units'
/// weights for them decay geometrically towards 0, through the subnormal range unless
/// flushed.
fn data_with_exact_zeros(n: usize, dim: usize, seed: u64) -> Vec<f32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n * dim)
        .map(|i| {
            let c = i % dim;
            if c.is_multiple_of(3) || rng.random::<f32>() < 0.6 {
                0.0
            } else {
                rng.random::<f32>()
            }
        })
        .collect()
}

fn assert_no_subnormal(codebook: &[f32], what: &str) {
    let bad = codebook
        .iter()
        .filter(|w| **w != 0.0 && !w.is_normal())
        .count();
    assert_eq!(bad, 0, "{what}: {bad} subnormal weights");
    // The decay did reach the floor: the test saw the range it guards.
    assert!(codebook.contains(&0.0), "{what}: no weight decayed to 0");
}

/// Regression: weights for components that are 0 in every sample decayed into subnormal
/// numbers, which made online training on MNIST about ten times slower.
#[test]
fn training_on_exact_zeros_leaves_no_subnormal_weight_with_any_kernel() {
    let grids = [
        Grid::rectangular(9, 11).unwrap(),
        Grid::hexagonal(8, 7).unwrap().into_toroidal().unwrap(),
    ];
    // One dimension for each kernel shape: across units, unit by unit, fused.
    for dim in [3, 12, 100] {
        let x = data_with_exact_zeros(200, dim, dim as u64);
        let data = Samples::new(&x, dim).unwrap();
        for grid in grids {
            let start = Som::initialised(grid, &data, &Init::Samples, 4).unwrap();
            for config in [
                TrainConfig::online(8)
                    .learning_rate(Schedule::inverse(0.5, 400.0))
                    .radius(Schedule::linear(3.0, 0.5)),
                TrainConfig::batch(8).radius(Schedule::linear(3.0, 0.3)),
            ] {
                let trainer = config.seed(2).check(&grid).unwrap();
                let mut maps = Vec::new();
                for isa in crate::kernels::available_isas() {
                    let mut som = start.clone();
                    crate::kernels::with_isa(isa, || trainer.train(&mut som, &data, &mut ()))
                        .unwrap();
                    let what = format!("dim {dim} {grid:?} {:?} {isa:?}", trainer.config().mode);
                    assert_no_subnormal(som.codebook(), &what);
                    maps.push(som);
                }
                // The AVX-512, AVX2 and plain kernels give the same bits.
                for m in &maps[1..] {
                    assert_eq!(m.codebook(), maps[0].codebook(), "dim {dim} {grid:?}");
                }
            }
        }
    }
}

/// Positive data whose first component is tiny in every sample: the units' weights for it
/// decay through [`crate::kernels::CLEAR_FLOOR`], so units switch between the pull without
/// the flush and the one with it; every kernel gives the same bits.
#[test]
fn units_crossing_the_clear_floor_train_alike_with_every_kernel() {
    let dim = 70;
    let mut x = random_values(120 * dim, 6);
    for (i, v) in x.iter_mut().enumerate() {
        *v = if i % dim == 0 { 1e-13 } else { 0.05 + *v };
    }
    let data = Samples::new(&x, dim).unwrap();
    let grid = Grid::rectangular(5, 6).unwrap();
    let weights: Vec<f32> = random_values(grid.len() * dim, 7)
        .iter()
        .map(|v| 0.05 + v)
        .collect();
    let start = Som::new(grid, dim, weights).unwrap();
    let trainer = TrainConfig::online(30)
        .learning_rate(Schedule::inverse(0.9, 600.0))
        .radius(Schedule::linear(2.0, 0.5))
        .seed(5)
        .check(&grid)
        .unwrap();
    let mut maps = Vec::new();
    for isa in crate::kernels::available_isas() {
        let mut som = start.clone();
        crate::kernels::with_isa(isa, || trainer.train(&mut som, &data, &mut ())).unwrap();
        maps.push(som);
    }
    let first: Vec<f32> = maps[0].codebook().iter().step_by(dim).copied().collect();
    // The first component went below the clear floor and, for some units, to 0.
    assert!(
        first.iter().any(|w| *w < crate::kernels::CLEAR_FLOOR),
        "{first:?}"
    );
    for m in &maps[1..] {
        assert_eq!(m.codebook(), maps[0].codebook());
    }
}

#[test]
fn a_given_subnormal_codebook_is_flushed_by_training() {
    let grid = Grid::rectangular(3, 3).unwrap();
    let x = [0.0f32, 1.0, 0.5, 0.25];
    let data = Samples::new(&x, 2).unwrap();
    for config in [TrainConfig::online(1), TrainConfig::batch(1)] {
        let mut som = Som::new(grid, 2, vec![1e-40; 18]).unwrap();
        config
            .check(&grid)
            .unwrap()
            .train(&mut som, &data, &mut ())
            .unwrap();
        assert!(som.codebook().iter().all(|w| *w == 0.0 || w.is_normal()));
    }
}

#[test]
fn online_with_a_cutoff_leaves_far_units_alone() {
    let grid = Grid::rectangular(10, 10).unwrap();
    let x = [1.0f32, 1.0];
    let data = Samples::new(&x, 2).unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Constant(0.0), 0).unwrap();
    // Make unit 0 the winner.
    som.codebook_mut()[0] = 0.5;
    let trainer = TrainConfig::online(1)
        .neighbourhood(
            Neighbourhood::new(Kernel::Gaussian)
                .with_cutoff(2.0)
                .unwrap(),
        )
        .radius(Schedule::constant(1.0))
        .learning_rate(Schedule::constant(0.5))
        .check(&grid)
        .unwrap();
    trainer.train(&mut som, &data, &mut ()).unwrap();
    for k in 0..grid.len() {
        let moved = som.weights(k)[1] != 0.0;
        assert_eq!(moved, grid.distance(0, k) <= 2.0, "unit {k}");
    }
}

/// The report's first worked example: five greys on a 4 × 5 grid, every unit at 0.5;
/// the first sample (black) is won by unit 0 (all tie, lowest index) and moves it to
/// 0.5 + 0.3·(0 − 0.5) = 0.35.
#[test]
fn report_first_update_gives_the_winner_0_35() {
    let greys = [
        0.0f32, 0.0, 0.0, 0.25, 0.25, 0.25, 0.5, 0.5, 0.5, 0.75, 0.75, 0.75, 1.0, 1.0, 1.0,
    ];
    let grid = Grid::rectangular(4, 5).unwrap();
    let first = Samples::new(&greys[..3], 3).unwrap();
    let mut som = Som::initialised(grid, &first, &Init::Constant(0.5), 0).unwrap();
    let trainer = TrainConfig::online(1)
        .order(Order::Sequential)
        .learning_rate(Schedule::linear(0.3, 0.0))
        .radius(Schedule::linear(2.0, 0.0))
        .check(&grid)
        .unwrap();
    trainer.train(&mut som, &first, &mut ()).unwrap();
    assert_eq!(som.weights(0), &[0.35, 0.35, 0.35]);
    let h = (-1.0f64 / 8.0).exp();
    let neighbour = (0.5 - 0.3 * h * 0.5) as f32;
    assert!((som.weights(1)[0] - neighbour).abs() < 1e-6);

    // The full experiment separates black from white.
    let data = Samples::new(&greys, 3).unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Constant(0.5), 0).unwrap();
    TrainConfig::online(200)
        .learning_rate(Schedule::linear(0.3, 0.0))
        .radius(Schedule::linear(2.0, 0.0))
        .time_unit(TimeUnit::Epoch)
        .check(&grid)
        .unwrap()
        .train(&mut som, &data, &mut ())
        .unwrap();
    let q = som.quality(&data).unwrap();
    assert!(q.quantization_error < 0.05, "{q:?}");
    let bmus = som.bmus(&data).unwrap();
    assert!(grid.distance(bmus[0].unit, bmus[4].unit) >= 3.0);
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let dim = 48;
    let x = random_values(700 * dim, 5);
    let data = Samples::new(&x, dim).unwrap();
    let grid = Grid::rectangular(30, 40).unwrap(); // big enough for the parallel paths
                                                   // The small-dimension pass too, on a map large enough to split its search.
    let small = random_values(300 * 3, 15);
    let small = Samples::new(&small, 3).unwrap();
    let big_grid = Grid::rectangular(600, 600).unwrap();
    let trainer = TrainConfig::online(1).seed(3).check(&big_grid).unwrap();
    let run = |threads| {
        in_pool(threads, || {
            let mut som = Som::initialised(big_grid, &small, &Init::Uniform, 0).unwrap();
            trainer.train(&mut som, &small, &mut ()).unwrap();
            som
        })
    };
    assert_eq!(run(1).codebook(), run(2).codebook(), "small dimension");
    for config in [
        TrainConfig::online(1).learning_rate(Schedule::linear(0.5, 0.05)),
        TrainConfig::batch(3),
    ] {
        let trainer = config.seed(3).check(&grid).unwrap();
        let run = |threads| {
            in_pool(threads, || {
                let mut som = Som::initialised(grid, &data, &Init::Pca, 0).unwrap();
                trainer.train(&mut som, &data, &mut ()).unwrap();
                som
            })
        };
        let one = run(1);
        let two = run(2);
        assert_eq!(
            one.codebook(),
            two.codebook(),
            "{:?}",
            trainer.config().mode
        );
    }
}

#[test]
fn resuming_gives_the_same_map() {
    let dim = 5;
    let x = random_values(50 * dim, 6);
    let data = Samples::new(&x, dim).unwrap();
    let grid = Grid::hexagonal(6, 6).unwrap();
    for config in [TrainConfig::online(6), TrainConfig::batch(6)] {
        let trainer = config.seed(11).check(&grid).unwrap();
        let start = Som::initialised(grid, &data, &Init::Uniform, 2).unwrap();
        let mut whole = start.clone();
        trainer.train(&mut whole, &data, &mut ()).unwrap();
        let mut split = start.clone();
        trainer
            .train_epochs(&mut split, &data, 0..2, &mut ())
            .unwrap();
        trainer
            .train_epochs(&mut split, &data, 2..6, &mut ())
            .unwrap();
        assert_eq!(whole.codebook(), split.codebook());
    }
}

#[test]
fn history_and_observer() {
    struct StopAfter(usize, Vec<usize>);
    impl Observer for StopAfter {
        fn on_epoch(&mut self, r: &EpochReport) -> ControlFlow<()> {
            self.1.push(r.epoch);
            if r.epoch == self.0 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
    }
    let x = random_values(40 * 3, 7);
    let data = Samples::new(&x, 3).unwrap();
    let grid = Grid::rectangular(5, 5).unwrap();
    let trainer = TrainConfig::online(10)
        .record(Record {
            quality: true,
            distortion: true,
        })
        .check(&grid)
        .unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Uniform, 0).unwrap();
    let mut obs = StopAfter(4, Vec::new());
    let report = trainer.train(&mut som, &data, &mut obs).unwrap();
    assert!(report.stopped);
    assert_eq!(report.epochs_run, 4);
    assert_eq!(obs.1, vec![1, 2, 3, 4]);
    let qe: Vec<f64> = report
        .history
        .iter()
        .map(|r| r.quality.unwrap().quantization_error)
        .collect();
    assert!(qe.iter().all(|&v| v >= 0.0));
    assert!(report.history.iter().all(|r| r.distortion.unwrap() >= 0.0));
}

#[test]
fn bad_parameters_are_refused_at_check() {
    let grid = Grid::rectangular(3, 3).unwrap();
    assert!(TrainConfig::online(0).check(&grid).is_err());
    assert!(TrainConfig::online(3)
        .learning_rate(Schedule::constant(0.0))
        .check(&grid)
        .is_err());
    assert!(TrainConfig::online(3)
        .learning_rate(Schedule::constant(-0.1))
        .check(&grid)
        .is_err());
    assert!(TrainConfig::batch(3)
        .radius(Schedule::exponential(1.0, 0.0))
        .check(&grid)
        .is_err());
    assert!(TrainConfig::batch(3)
        .time_unit(TimeUnit::Iteration)
        .check(&grid)
        .is_err());
    // A map and data of different dimensions.
    let trainer = TrainConfig::batch(1).check(&grid).unwrap();
    let x = [0.0f32; 4];
    let mut som = Som::new(grid, 3, vec![0.0; 27]).unwrap();
    let err = trainer
        .train(&mut som, &Samples::new(&x, 2).unwrap(), &mut ())
        .unwrap_err();
    assert!(matches!(err, SomError::DimensionMismatch { .. }));
}

#[test]
fn maps_train_with_every_vector_distance() {
    let x = random_values(80 * 4, 8);
    let data = Samples::new(&x, 4).unwrap();
    let grid = Grid::rectangular(4, 4).unwrap();
    for d in [
        VectorDistance::Manhattan,
        VectorDistance::Chebyshev,
        VectorDistance::Cosine,
    ] {
        for config in [TrainConfig::batch(5), TrainConfig::online(5)] {
            let mut som = Som::initialised(grid, &data, &Init::Pca, 0)
                .unwrap()
                .with_distance(d);
            config
                .check(&grid)
                .unwrap()
                .train(&mut som, &data, &mut ())
                .unwrap();
            // The trained map finds its winners with its own distance.
            let cb = CodebookRef {
                values: som.codebook(),
                dim: 4,
            };
            let want = search_naive(&data, cb, d);
            let got = som.bmus(&data).unwrap();
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(g.unit, w.0, "{d:?}");
                assert!((g.distance - w.1).abs() < 1e-5);
            }
            assert!(som.quality(&data).unwrap().quantization_error.is_finite());
        }
    }
}

#[test]
fn presentations_equal_an_epoch_in_the_same_order() {
    let x = random_values(25 * 4, 10);
    let data = Samples::new(&x, 4).unwrap();
    let grid = Grid::rectangular(4, 4).unwrap();
    let trainer = TrainConfig::online(1)
        .order(Order::Sequential)
        .check(&grid)
        .unwrap();
    let start = Som::initialised(grid, &data, &Init::Uniform, 1).unwrap();
    let mut a = start.clone();
    trainer.train(&mut a, &data, &mut ()).unwrap();
    let mut b = start.clone();
    let order: Vec<usize> = (0..25).collect();
    trainer
        .train_presentations(&mut b, &data, &order, &mut ())
        .unwrap();
    assert_eq!(a.codebook(), b.codebook());
    assert!(trainer
        .train_presentations(&mut b, &data, &[25], &mut ())
        .is_err());
}

#[test]
fn divergence_is_an_error_not_a_silent_nan() {
    let x = random_values(200 * 3, 12);
    let data = Samples::new(&x, 3).unwrap();
    let grid = Grid::rectangular(6, 6).unwrap();
    let trainer = TrainConfig::online(50)
        .neighbourhood(Neighbourhood::new(Kernel::MexicanHat))
        .learning_rate(Schedule::constant(3.0))
        .radius(Schedule::constant(3.0))
        .check(&grid)
        .unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Uniform, 0).unwrap();
    let err = trainer.train(&mut som, &data, &mut ()).unwrap_err();
    assert!(matches!(err, SomError::Diverged { .. }), "{err}");
}

#[test]
fn batch_epochs_from_known_matches_give_the_same_map() {
    let x = random_values(300 * 20, 41);
    let data = Samples::new(&x, 20).unwrap();
    let grid = Grid::rectangular(5, 6).unwrap();
    let config = TrainConfig::batch(4).radius(Schedule::linear(2.5, 0.5));
    let plain = config.clone().check(&grid).unwrap();
    let recorded = config
        .record(Record {
            quality: true,
            distortion: true,
        })
        .check(&grid)
        .unwrap();
    let start = Som::initialised(grid, &data, &Init::Samples, 3).unwrap();
    let mut a = start.clone();
    plain.train(&mut a, &data, &mut ()).unwrap();
    // Recorded quality feeds the next epoch's search: same map, same measures as searching
    // again.
    let mut b = start.clone();
    let report = recorded.train(&mut b, &data, &mut ()).unwrap();
    assert_eq!(a.codebook(), b.codebook());
    let mut c = start.clone();
    for (epoch, entry) in report.history.iter().enumerate() {
        plain
            .train_epochs(&mut c, &data, epoch..epoch + 1, &mut ())
            .unwrap();
        assert_eq!(entry.quality, Some(c.quality(&data).unwrap()));
        let d = c
            .distortion(&data, &Neighbourhood::default(), entry.sigma)
            .unwrap();
        assert_eq!(entry.distortion, Some(d));
    }
    // Matches passed in, epoch by epoch.
    let mut d = start.clone();
    for epoch in 0..4 {
        let m = d.best_matches(&data).unwrap();
        plain
            .train_epochs_matched(&mut d, &data, epoch..epoch + 1, &mut (), m)
            .unwrap();
    }
    assert_eq!(a.codebook(), d.codebook());
    // Stale matches (of the map before its last epoch) are refused.
    let mut e = start.clone();
    let stale = e.best_matches(&data).unwrap();
    plain.train_epochs(&mut e, &data, 0..1, &mut ()).unwrap();
    let err = plain
        .train_epochs_matched(&mut e, &data, 1..2, &mut (), stale)
        .unwrap_err();
    assert!(matches!(err, SomError::MatchesMismatch { .. }), "{err:?}");
}

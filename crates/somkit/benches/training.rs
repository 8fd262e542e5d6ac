//! Benchmarks of the hot paths on the MNIST-sized case: 10,000 × 784 uniform random
//! samples (seed 0) on a 50 × 50 rectangular map with a gaussian neighbourhood.
//!
//! ```sh
//! cargo bench -p somkit --bench training
//! ```
//! `bare_gemm` times the f32 product of the BMU shape, (10,000 × 784)·(784 × 2,500), in the
//! same run, so the other figures can be read as ratios against it.

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};

const N: usize = 10_000;
const DIM: usize = 784;
const SIDE: usize = 50;

fn setup() -> (Vec<f32>, Som) {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let x: Vec<f32> = (0..N * DIM).map(|_| rng.random()).collect();
    let som = {
        let data = Samples::new(&x, DIM).unwrap();
        Som::initialised(
            Grid::rectangular(SIDE, SIDE).unwrap(),
            &data,
            &Init::Samples,
            0,
        )
        .unwrap()
    };
    (x, som)
}

fn benches(c: &mut Criterion) {
    let (x, som) = setup();
    let data = Samples::new(&x, DIM).unwrap();
    let grid = *som.grid();
    let units = grid.len();
    let mut group = c.benchmark_group("mnist_shape");
    group.sample_size(10);

    let mut product = vec![0f32; N * units];
    group.bench_function("bare_gemm", |b| {
        b.iter(|| unsafe {
            gemm::gemm(
                N,
                units,
                DIM,
                product.as_mut_ptr(),
                1,
                units as isize,
                false,
                x.as_ptr(),
                1,
                DIM as isize,
                som.codebook().as_ptr(),
                DIM as isize,
                1,
                0.0,
                1.0,
                false,
                false,
                false,
                gemm::Parallelism::Rayon(rayon::current_num_threads()),
            )
        })
    });
    drop(product);

    group.bench_function("bmu_search", |b| b.iter(|| som.bmus(&data).unwrap()));

    let batch = TrainConfig::batch(1)
        .radius(Schedule::linear(SIDE as f64 / 2.0, 1.0))
        .check(&grid)
        .unwrap();
    group.bench_function("batch_epoch", |b| {
        b.iter_batched(
            || som.clone(),
            |mut s| batch.train(&mut s, &data, &mut ()).unwrap(),
            criterion::BatchSize::LargeInput,
        )
    });

    let half = N as f64 / 2.0;
    let online = TrainConfig::online(1)
        .learning_rate(Schedule::inverse(0.5, half))
        .radius(Schedule::inverse(5.0, half))
        .check(&grid)
        .unwrap();
    group.bench_function("online_epoch", |b| {
        b.iter_batched(
            || som.clone(),
            |mut s| online.train(&mut s, &data, &mut ()).unwrap(),
            criterion::BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(training, benches);
criterion_main!(training);

//! Times one batch epoch, one online epoch and one BMU search against a bare f32 GEMM of
//! the BMU shape, all in one run, and prints the ratios.
//!
//! ```sh
//! cargo run --release -p somkit --example epoch_ratio -- [samples] [dim] [rows] [cols]
//! ```
//! Defaults: 10,000 × 784 uniform random samples (seed 0) on a 50 × 50 map.

use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("numeric arguments"))
        .collect();
    let n = *args.first().unwrap_or(&10_000);
    let dim = *args.get(1).unwrap_or(&784);
    let rows = *args.get(2).unwrap_or(&50);
    let cols = *args.get(3).unwrap_or(&50);
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let x: Vec<f32> = (0..n * dim).map(|_| rng.random()).collect();
    let data = Samples::new(&x, dim).unwrap();
    let grid = Grid::rectangular(rows, cols).unwrap();
    let som0 = Som::initialised(grid, &data, &Init::Samples, 0).unwrap();
    let k = grid.len();

    let best_of = |reps: usize, f: &mut dyn FnMut()| {
        (0..reps)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut c = vec![0f32; n * k];
    let threads = rayon::current_num_threads();
    let gemm_s = best_of(3, &mut || unsafe {
        gemm::gemm(
            n,
            k,
            dim,
            c.as_mut_ptr(),
            1,
            k as isize,
            false,
            x.as_ptr(),
            1,
            dim as isize,
            som0.codebook().as_ptr(),
            dim as isize,
            1,
            0.0,
            1.0,
            false,
            false,
            false,
            gemm::Parallelism::Rayon(threads),
        )
    });
    drop(c);
    let bmu_s = best_of(3, &mut || {
        std::hint::black_box(som0.bmus(&data).unwrap());
    });
    let half = rows.max(cols) as f64 / 2.0;
    let batch = TrainConfig::batch(1)
        .radius(Schedule::linear(half, 1.0))
        .check(&grid)
        .unwrap();
    let batch_s = best_of(3, &mut || {
        let mut som = som0.clone();
        batch.train(&mut som, &data, &mut ()).unwrap();
    });
    let sigma0: f64 = std::env::var("SIGMA")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(half);
    let online = TrainConfig::online(1)
        .learning_rate(Schedule::inverse(0.5, n as f64 / 2.0))
        .radius(Schedule::inverse(sigma0, n as f64 / 2.0))
        .check(&grid)
        .unwrap();
    let online_s = best_of(1, &mut || {
        let mut som = som0.clone();
        online.train(&mut som, &data, &mut ()).unwrap();
    });
    let gflops = 2.0 * n as f64 * k as f64 * dim as f64 / gemm_s / 1e9;
    println!("data {n} x {dim}, map {rows} x {cols}, {threads} threads");
    println!("bare GEMM ({n} x {dim})·({dim} x {k}): {gemm_s:.3} s ({gflops:.0} GFLOP/s)");
    println!("BMU search:   {bmu_s:.3} s  = {:.2} x GEMM", bmu_s / gemm_s);
    println!(
        "batch epoch:  {batch_s:.3} s  = {:.2} x GEMM",
        batch_s / gemm_s
    );
    println!(
        "online epoch: {online_s:.3} s  = {:.2} x GEMM",
        online_s / gemm_s
    );
}

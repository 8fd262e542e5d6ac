//! Trains a map on raw little-endian f32 files and reports timing, used by
//! `bench/compare.py` to run somkit on the same data and initial codebook as the other
//! implementations.
//!
//! ```sh
//! compare_runner DATA N DIM INIT ROWS COLS MODE EPOCHS SIGMA0 LR0 OUT [CUTOFF]
//! ```
//! CUTOFF, when given, truncates the gaussian at CUTOFF·σ. With `SOMKIT_ORDER=FILE`
//! (little-endian u32 sample indices) online training presents exactly that sequence, one
//! schedule step each — the way MiniSom's `train` does.
//! MODE is `online` (MiniSom's `train` schedule: α and σ decay as a/(1 + t/(T/2)) over
//! T = epochs × N iterations, gaussian neighbourhood) or `batch` (Kohonen batch map, σ
//! linear from SIGMA0 to 1 over the epochs). The trained codebook is written to OUT; one
//! JSON line with the training time and peak memory goes to stdout.

use std::time::Instant;

use somkit::{Grid, Kernel, Neighbourhood, Samples, Schedule, Som, TrainConfig};

fn read_f32(path: &str) -> Vec<f32> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

fn peak_rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse().ok()))
        })
        .unwrap_or(0)
}

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        a.len() == 11 || a.len() == 12,
        "usage: DATA N DIM INIT ROWS COLS MODE EPOCHS SIGMA0 LR0 OUT [CUTOFF]"
    );
    let n: usize = a[1].parse().unwrap();
    let dim: usize = a[2].parse().unwrap();
    let rows: usize = a[4].parse().unwrap();
    let cols: usize = a[5].parse().unwrap();
    let epochs: usize = a[7].parse().unwrap();
    let sigma0: f64 = a[8].parse().unwrap();
    let lr0: f64 = a[9].parse().unwrap();
    let x = read_f32(&a[0]);
    assert_eq!(x.len(), n * dim);
    let data = Samples::new(&x, dim).unwrap();
    let grid = Grid::rectangular(rows, cols).unwrap();
    let mut som = Som::new(grid, dim, read_f32(&a[3])).unwrap();
    let config = match a[6].as_str() {
        "online" => {
            let presentations = match std::env::var("SOMKIT_ORDER") {
                Ok(path) => std::fs::metadata(&path)
                    .map(|m| m.len() as usize / 4)
                    .unwrap(),
                Err(_) => epochs * n,
            };
            let half = presentations as f64 / 2.0;
            TrainConfig::online(epochs)
                .learning_rate(Schedule::inverse(lr0, half))
                .radius(Schedule::inverse(sigma0, half))
        }
        "batch" => TrainConfig::batch(epochs).radius(Schedule::linear(sigma0, 1.0)),
        m => panic!("unknown mode {m}"),
    };
    let mut neighbourhood = Neighbourhood::new(Kernel::Gaussian);
    if let Some(c) = a.get(11) {
        neighbourhood = neighbourhood.with_cutoff(c.parse().unwrap()).unwrap();
    }
    let trainer = config.neighbourhood(neighbourhood).check(&grid).unwrap();
    let order: Option<Vec<usize>> = std::env::var("SOMKIT_ORDER").ok().map(|path| {
        std::fs::read(&path)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .chunks_exact(4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
            .collect()
    });
    let start = Instant::now();
    match &order {
        Some(order) => trainer
            .train_presentations(&mut som, &data, order, &mut ())
            .unwrap(),
        None => trainer.train(&mut som, &data, &mut ()).unwrap(),
    };
    let seconds = start.elapsed().as_secs_f64();
    let bytes: Vec<u8> = som
        .codebook()
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    std::fs::write(&a[10], bytes).unwrap();
    println!(
        "{{\"seconds\": {seconds}, \"peak_rss_kib\": {}, \"threads\": {}}}",
        peak_rss_kib(),
        rayon::current_num_threads()
    );
}

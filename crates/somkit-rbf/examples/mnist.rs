//! The bundled MNIST digits (10,000): a SOM trained on the first 8,000, then two
//! classifiers on the same split, tested on the last 2,000:
//! - the SOM's own: each unit takes the majority label of its training samples, a test
//!   digit gets its best-matching unit's label;
//! - an RBF network whose centres are the SOM's codebook vectors, one output per digit,
//!   weights by regularised least squares (common and per-unit widths).
//!
//! `cargo run --release -p somkit-rbf --example mnist [rows cols epochs]`
use std::time::Instant;

use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};
use somkit_io::idx::{self, IdxOptions};
use somkit_rbf::{Centres, RbfClassifier, RbfParams, Rows, Width};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (rows, cols, epochs) = match args[..] {
        [r, c, e] => (r, c, e),
        _ => (20, 20, 10),
    };
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/mnist-10k");
    let data = idx::load_labelled(
        format!("{root}/images-idx3-ubyte.gz"),
        format!("{root}/labels-idx1-ubyte.gz"),
        &IdxOptions::new().scale_u8(true),
    )?;
    let dim = data.dim();
    let labels = data.labels().expect("labelled").to_vec();
    let values = data.values();
    let split = 8000;
    let train = Samples::new(&values[..split * dim], dim)?;
    let test = Samples::new(&values[split * dim..], dim)?;
    let (train_labels, test_labels) = labels.split_at(split);
    let accuracy = |got: &[String]| {
        got.iter().zip(test_labels).filter(|(a, b)| a == b).count() as f64 / got.len() as f64
    };

    let start = Instant::now();
    let grid = Grid::rectangular(rows, cols)?;
    let mut som = Som::initialised(grid, &train, &Init::Pca, 0)?;
    let radius = rows.max(cols) as f64 / 2.0;
    TrainConfig::batch(epochs)
        .radius(Schedule::linear(radius, 1.0))
        .check(&grid)?
        .train(&mut som, &train, &mut ())?;
    let som_seconds = start.elapsed().as_secs_f64();
    println!("SOM {rows} x {cols}, {epochs} batch epochs on {split} digits: {som_seconds:.2} s");

    let start = Instant::now();
    som.vote_labels(&train, train_labels)?;
    let vote_fit = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let got = som.classify(&test)?;
    let vote_test = start.elapsed().as_secs_f64();
    println!("| classifier | accuracy | fit (s) | classify 2,000 (s) |");
    println!("|---|---|---|---|");
    println!(
        "| SOM majority vote | {:.2} % | {vote_fit:.3} | {vote_test:.3} |",
        100.0 * accuracy(&got)
    );

    let x: Vec<f64> = values[..split * dim]
        .iter()
        .map(|&v| f64::from(v))
        .collect();
    let xt: Vec<f64> = values[split * dim..]
        .iter()
        .map(|&v| f64::from(v))
        .collect();
    for (name, width) in [
        ("common width", Width::Common),
        ("per-unit widths (p = 3)", Width::PerUnit { neighbours: 3 }),
        ("data-spread width", Width::DataSpread { factor: 1.0 }),
    ] {
        let params = RbfParams::new(Centres::from_som(&som))
            .width(width)
            .lambda(1e-3)
            .bias(true);
        let start = Instant::now();
        let clf = match RbfClassifier::fit(&params, &Rows::new(&x, dim, "input")?, train_labels) {
            Ok(clf) => clf,
            Err(e) => {
                println!(
                    "| RBF on the SOM's {} centres, {name} | refused: {e} | | |",
                    som.units()
                );
                continue;
            }
        };
        let fit = start.elapsed().as_secs_f64();
        let start = Instant::now();
        let got = clf.classify(&Rows::new(&xt, dim, "input")?)?;
        let test_time = start.elapsed().as_secs_f64();
        println!(
            "| RBF on the SOM's {} centres, {name} | {:.2} % | {fit:.3} | {test_time:.3} |",
            som.units(),
            100.0 * accuracy(&got)
        );
    }
    Ok(())
}

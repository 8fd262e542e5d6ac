//! Trains maps with the somkit library directly and writes them, for the Python tests to
//! check that the bindings give the same results on the same seeds.
//!
//! ```sh
//! cargo run --release --example reference -- OUT_DIR
//! ```
//!
//! Writes `online.som`, `batch.som` and `presentations.som` (bit-exact codebooks and label
//! votes) and `reference.json` (quality, best-matching units, classes). The data are
//! `reference_data(n, dim)` below; `tests/test_rust_reference.py` builds the same values.

use std::fmt::Write as _;
use std::path::PathBuf;

use somkit::{
    Grid, Init, Kernel, Neighbourhood, Order, Samples, Schedule, Som, TimeUnit, Topology,
    TrainConfig,
};

/// `n × dim` values in [0, 1): ((i·7919 + 13) mod 1009) / 1009, computed in f32.
fn reference_data(n: usize, dim: usize) -> Vec<f32> {
    (0..n * dim)
        .map(|i| ((i * 7919 + 13) % 1009) as f32 / 1009.0)
        .collect()
}

/// Appends `"name": [qe, te, loss]` for `som` on `data`.
fn quality_json(out: &mut String, name: &str, som: &Som, data: &Samples) {
    let q = som.quality(data).expect("quality");
    write!(
        out,
        "\"{name}\": [{:?}, {:?}, {:?}], ",
        q.quantization_error, q.topographic_error, q.loss
    )
    .unwrap();
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).ok_or("usage: reference OUT_DIR")?);
    std::fs::create_dir_all(&dir)?;
    let values = reference_data(300, 5);
    let data = Samples::new(&values, 5)?;
    let mut json = String::from("{");

    // Online, rectangular 10 x 12, PCA start, seeded shuffles, labels voted.
    let grid = Grid::rectangular(10, 12)?;
    let mut online = Som::initialised(grid, &data, &Init::Pca, 0)?;
    TrainConfig::online(3)
        .learning_rate(Schedule::linear(0.5, 0.01))
        .radius(Schedule::linear(4.0, 1.0))
        .seed(7)
        .check(&grid)?
        .train(&mut online, &data, &mut ())?;
    let labels: Vec<String> = (0..300).map(|i| format!("c{}", i % 3)).collect();
    online.vote_labels(&data, &labels)?;
    online.save(dir.join("online.som"))?;
    quality_json(&mut json, "online", &online, &data);
    let bmus: Vec<String> = online
        .bmus(&data)?
        .iter()
        .map(|b| b.unit.to_string())
        .collect();
    write!(json, "\"online_bmus\": [{}], ", bmus.join(", "))?;
    let classes: Vec<String> = online
        .classify(&data)?
        .iter()
        .map(|c| format!("\"{c}\""))
        .collect();
    write!(json, "\"online_classes\": [{}], ", classes.join(", "))?;

    // Batch, toroidal hexagonal 8 x 6, uniform start, gaussian cut at 2 sigma.
    let grid = Grid::new(8, 6, Topology::Hexagonal, true)?;
    let mut batch = Som::initialised(grid, &data, &Init::Uniform, 3)?;
    TrainConfig::batch(5)
        .radius(Schedule::linear(3.0, 0.5))
        .neighbourhood(Neighbourhood::new(Kernel::Gaussian).with_cutoff(2.0)?)
        .check(&grid)?
        .train(&mut batch, &data, &mut ())?;
    batch.save(dir.join("batch.som"))?;
    quality_json(&mut json, "batch", &batch, &data);

    // Explicit presentations on a 1-D map of 15 units, mexican hat, time in epochs,
    // manhattan BMUs, sequential sample start.
    let grid = Grid::line(15)?;
    let mut pres = Som::initialised(grid, &data, &Init::Samples, 5)?
        .with_distance(somkit::VectorDistance::Manhattan);
    let order: Vec<usize> = (0..700).map(|s| (s * 113 + 5) % 300).collect();
    TrainConfig::online(1)
        .learning_rate(Schedule::inverse(0.05, 1.5))
        .radius(Schedule::exponential(3.0, 2.0))
        .neighbourhood(Neighbourhood::new(Kernel::MexicanHat))
        .time_unit(TimeUnit::Epoch)
        .order(Order::Sequential)
        .check(&grid)?
        .train_presentations(&mut pres, &data, &order, &mut ())?;
    pres.save(dir.join("presentations.som"))?;
    quality_json(&mut json, "presentations", &pres, &data);

    json.truncate(json.len() - 2);
    json.push('}');
    std::fs::write(dir.join("reference.json"), json)?;
    Ok(())
}

use somkit::{Grid, Som};
use std::time::Instant;
fn main() {
    for units in [100usize, 2500] {
        let dim = 784;
        let w: Vec<f32> = (0..units * dim).map(|i| (i % 97) as f32 / 97.0).collect();
        let som = Som::new(Grid::line(units).unwrap(), dim, w).unwrap();
        let x: Vec<f32> = (0..dim).map(|i| (i % 13) as f32 / 13.0).collect();
        let reps = 2_000_000 / units;
        let t = Instant::now();
        let mut acc = 0usize;
        for _ in 0..reps {
            acc += som.bmu(&x).unwrap().unit;
        }
        let s = t.elapsed().as_secs_f64();
        println!(
            "units {units}: {:.1} ns per unit-distance ({acc})",
            s / (reps * units) as f64 * 1e9
        );
    }
}

//! Writes or times the exact-solver benchmark instances shared with `bench/assign_lap.py`.
//!
//! - `lap_time write DIR N...`: writes `DIR/assign_lap_nN.json` (N robots and N targets
//!   uniform in the unit square, seed N).
//! - `lap_time time FILE [repeats]`: solves the instance's N × N distance matrix with this
//!   crate's solver and with the `lapjv` crate, and prints the best time of each in
//!   seconds as JSON.
//! - `lap_time solve FILE`: solves with this crate's solver only and prints the cost.
use std::time::Instant;

use somkit_assign::exact::{lap, CostMatrix};
use somkit_assign::generate::Generator;
use somkit_assign::Instance;

fn best<T>(repeats: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..repeats {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(r);
    }
    (best, out.expect("at least one repeat"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("write") => {
            let dir = &args[1];
            std::fs::create_dir_all(dir)?;
            for n in &args[2..] {
                let n: usize = n.parse()?;
                let inst = Generator::new(n, n).generate(n as u64)?;
                std::fs::write(format!("{dir}/assign_lap_n{n}.json"), inst.to_json())?;
            }
        }
        Some("time") => {
            let inst = Instance::from_json(&std::fs::read_to_string(&args[1])?)?;
            let repeats: usize = args.get(2).map_or(Ok(3), |s| s.parse())?;
            let n = inst.num_robots();
            let m = CostMatrix::new(n, inst.num_targets(), inst.distance_matrix())?;
            let (ours, sol) = best(repeats, || lap::solve(&m));
            let arr = ndarray::Array2::from_shape_vec((n, n), m.as_slice().to_vec())?;
            let (theirs, (rows, _)) = best(repeats, || lapjv::lapjv(&arr).expect("lapjv solves"));
            let their_cost: f64 = rows.iter().enumerate().map(|(i, &j)| m.get(i, j)).sum();
            println!(
                "{{\"n\": {n}, \"somkit_s\": {ours}, \"somkit_cost\": {}, \"lapjv_crate_s\": {theirs}, \"lapjv_crate_cost\": {their_cost}}}",
                sol.cost
            );
        }
        Some("solve") => {
            // This crate's solver only, for CPU-time measurements.
            let inst = Instance::from_json(&std::fs::read_to_string(&args[1])?)?;
            let n = inst.num_robots();
            let m = CostMatrix::new(n, inst.num_targets(), inst.distance_matrix())?;
            println!("{}", lap::solve(&m).cost);
        }
        _ => eprintln!(
            "usage: lap_time write DIR N... | lap_time time FILE [repeats] | lap_time solve FILE"
        ),
    }
    Ok(())
}

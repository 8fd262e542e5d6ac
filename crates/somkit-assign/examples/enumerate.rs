//! Enumerates every arrangement of a seeded K × M instance and prints the statistics and
//! the rate: `cargo run --release -p somkit-assign --example enumerate -- 12 12 [seed] [bins]`.
use std::time::Instant;

use somkit_assign::enumerate::{enumerate, EnumerationOptions};
use somkit_assign::exact;
use somkit_assign::generate::Generator;
use somkit_assign::stats;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, d: u64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (k, m, seed, bins) = (
        arg(0, 12) as usize,
        arg(1, 12) as usize,
        arg(2, 1),
        arg(3, 100),
    );
    let inst = Generator::new(k, m).generate(seed)?;
    let opt = exact::solve(&inst)?;
    let opts = EnumerationOptions::default()
        .bins(bins as usize)
        .limit(u128::MAX)
        .query(opt.assignment.clone());
    let t = Instant::now();
    let e = enumerate(&inst, &opts)?;
    let secs = t.elapsed().as_secs_f64();
    println!(
        "K = {k}, M = {m}, seed = {seed}, threads = {}",
        rayon::current_num_threads()
    );
    println!("arrangements: {}", e.count);
    println!("histogram total: {}", e.histogram.total());
    println!(
        "min {:.6} (exact solver {:.6}), max {:.6}",
        e.min, opt.cost, e.max
    );
    println!("mean {:.6}, std dev {:.6}", e.mean, e.std_dev);
    if k == m {
        let (hm, hv) = stats::hoeffding(&inst)?;
        println!("Hoeffding mean {:.6}, std dev {:.6}", hm, hv.sqrt());
    }
    println!(
        "optimum rank {} (ties {})",
        e.ranks[0].cheaper, e.ranks[0].equal
    );
    println!(
        "time {:.3} s, {:.3e} arrangements/s",
        secs,
        e.count as f64 / secs
    );
    Ok(())
}

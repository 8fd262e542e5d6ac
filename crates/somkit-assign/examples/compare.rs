//! Prints the comparison table of the README: SOM vs optimum vs random over seeded
//! instances.
//!
//! `cargo run --release -p somkit-assign --example compare -- [K] [M] [instances] [seed] [side]`
//! (defaults 7 7 1000 1 1).
use somkit_assign::compare::{run_comparison, ComparisonConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, d: u64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let mut cfg = ComparisonConfig::new(
        arg(0, 7) as usize,
        arg(1, 7) as usize,
        arg(2, 1000) as usize,
        arg(3, 1),
    );
    cfg.side = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    print!("{}", run_comparison(&cfg)?);
    Ok(())
}

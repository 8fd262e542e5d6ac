//! The cost of one FCGA (or PCGA) step for the 3 robots of the paper's Fig. 5 layout.
//!
//! `cargo run --release -p somkit-forage --example step_cost -- [STEPS] [REPEATS] [pcga] [tuned]`
//!
//! Runs REPEATS seeded runs capped at 1 step and REPEATS capped at STEPS (default 41 and
//! 1000), and prints the time per step as the difference divided by the extra steps (so the
//! world's set-up is not counted). For instruction counts, run it under
//! `perf stat -e instructions:u` or callgrind with two caps and take the difference.
use std::time::Instant;

use somkit_forage::experiment::run_one;
use somkit_forage::{Method, MethodConfig, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let steps: usize = args.first().map_or(Ok(41), |a| a.parse())?;
    let repeats: u64 = args.get(1).map_or(Ok(1000), |a| a.parse())?;
    let method = if args.iter().any(|a| a == "pcga") {
        Method::Pcga
    } else {
        Method::Fcga
    };
    let config = if args.iter().any(|a| a == "tuned") {
        MethodConfig::tuned()
    } else {
        MethodConfig::default()
    };
    let layout = Scenario::from_json(include_str!(
        "../../../data/forage/fig5_random_locations.json"
    ))?;
    let timed = |cap: usize| -> Result<(usize, f64), Box<dyn std::error::Error>> {
        let s = layout.clone().with_max_steps(cap)?;
        let t = Instant::now();
        let mut total = 0;
        for seed in 0..repeats {
            total += run_one(&s, method, &config, seed)?.outcome.steps();
        }
        Ok((total, t.elapsed().as_secs_f64()))
    };
    let (short_steps, short_time) = timed(1)?;
    let (long_steps, long_time) = timed(steps)?;
    if long_steps <= short_steps {
        println!("{method}: {long_steps} steps at both caps (STEPS must exceed 1)");
        return Ok(());
    }
    let extra = long_steps - short_steps;
    println!(
        "{method}: {long_steps} steps in {long_time:.3} s, {short_steps} in {short_time:.3} s: {:.1} µs per step",
        1e6 * (long_time - short_time) / extra as f64
    );
    Ok(())
}

//! Repeats FCGA runs capped at a number of steps, for instruction counts:
//! `perf stat -e instructions:u target/release/examples/step_cost STEPS REPEATS [pcga]`.
//! The difference between two caps, divided by the extra steps, is the cost of one step.
use somkit_forage::experiment::run_one;
use somkit_forage::{Method, MethodConfig, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let steps: usize = args.get(1).map_or(Ok(1), |a| a.parse())?;
    let repeats: u64 = args.get(2).map_or(Ok(1000), |a| a.parse())?;
    let method = if args.get(3).is_some_and(|a| a == "pcga") {
        Method::Pcga
    } else {
        Method::Fcga
    };
    let s = Scenario::from_json(include_str!(
        "../../../data/forage/fig5_random_locations.json"
    ))?
    .with_max_steps(steps)?;
    let config = MethodConfig::default();
    let mut total = 0;
    for seed in 0..repeats {
        total += run_one(&s, method, &config, seed)?.outcome.steps();
    }
    println!("{total} steps");
    Ok(())
}

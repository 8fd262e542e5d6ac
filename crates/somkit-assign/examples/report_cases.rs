//! The report's kind of analysis, done the right way round, on a seeded 7 × 7 instance in
//! an 8 × 8 plane: the whole arrangement space (5040 arrangements) with its histogram, the
//! SOM's exact rank and percentile next to the normal approximation, the z-score
//! (x − μ)/σ, and an Anderson–Darling test of the 5040 costs.
//!
//! `cargo run --release -p somkit-assign --example report_cases -- [seed]`
use somkit_assign::enumerate::{all_costs, enumerate, EnumerationOptions};
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::{exact, random, stats};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seed: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let inst = Generator::new(7, 7).side(8.0).generate(seed)?;
    let opt = exact::solve(&inst)?;
    let som = KNeuronSom::new(KNeuronParams::default())?.solve(&inst)?;
    let preset = KNeuronSom::new(KNeuronParams::report_preset())?.solve(&inst)?;
    let e = enumerate(
        &inst,
        &EnumerationOptions::default()
            .bins(30)
            .query(som.assignment.clone())
            .query(preset.assignment.clone()),
    )?;
    let (hm, hv) = stats::hoeffding(&inst)?;
    println!(
        "7 x 7 instance, seed {seed}, 8 x 8 plane: {} arrangements",
        e.count
    );
    println!(
        "optimum {:.4} (enumerated min {:.4}), max {:.4}",
        opt.cost, e.min, e.max
    );
    println!(
        "mean {:.4} (Hoeffding {:.4}, expected random {:.4}), std dev {:.4} (Hoeffding {:.4})",
        e.mean,
        hm,
        random::expected_random_cost(&inst)?,
        e.std_dev,
        hv.sqrt()
    );
    for (name, rank) in ["SOM (paper defaults)", "SOM (report preset)"]
        .iter()
        .zip(&e.ranks)
    {
        let z = stats::z_score(rank.cost, e.mean, e.std_dev);
        println!(
            "{name}: cost {:.4}, {} arrangements strictly cheaper: exact percentile {:.3} %, \
             z = {:.3}, normal approximation {:.3} %",
            rank.cost,
            rank.cheaper,
            rank.percentile(),
            z,
            stats::normal_percentile(rank.cost, e.mean, e.std_dev)
        );
    }
    let ad = stats::anderson_darling(&all_costs(&inst, 10_000)?)?;
    println!(
        "Anderson-Darling over all {} costs: A² = {:.4}, A*² = {:.4}, p = {:.4} ({})",
        ad.n,
        ad.statistic,
        ad.adjusted,
        ad.p_value,
        if ad.rejects_normality(0.05) {
            "normality rejected at 5 %"
        } else {
            "no evidence against normality at 5 %"
        }
    );
    println!("histogram (bin lower edge: count):");
    for (edge, c) in e.histogram.edges().iter().zip(&e.histogram.counts) {
        println!("  {edge:7.3}: {c}");
    }
    Ok(())
}

//! The grid search behind the K-neuron SOM's defaults: mean gap to the optimum over
//! seeded 7 × 7 instances (seeds 1,000,000 and up, disjoint from the README table's)
//! for parameters inside the papers' ranges.
//!
//! `cargo run --release -p somkit-assign --example tune_kneuron -- [instances]`
use rayon::prelude::*;
use somkit_assign::exact;
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let gen = Generator::new(7, 7);
    let insts: Vec<_> = (0..n)
        .map(|i| gen.generate(1_000_000 + i as u64))
        .collect::<Result<_, _>>()?;
    let opts: Vec<f64> = insts
        .iter()
        .map(|x| exact::solve(x).map(|s| s.cost))
        .collect::<Result<_, _>>()?;
    println!("| beta | alpha | r | eta | mean gap | optimal | by dynamics | mean epochs |");
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|");
    for beta in [0.05, 0.1] {
        for alpha in [0.01, 0.03, 0.05] {
            for radius in [0.0, 0.05, 0.1, 0.2, 0.4] {
                for eta in [0.1, 0.25, 0.45] {
                    let p = KNeuronParams {
                        beta,
                        alpha,
                        radius,
                        eta,
                        ..KNeuronParams::default()
                    };
                    let rows: Vec<(f64, bool, bool, usize)> = (0..n)
                        .into_par_iter()
                        .map(|i| {
                            let s = KNeuronSom::new(p.clone().with_seed(i as u64)).unwrap();
                            let out = s.solve(&insts[i]).unwrap();
                            let gap = (out.cost - opts[i]) / opts[i];
                            (gap, gap <= 1e-9, out.feasible_by_dynamics(), out.epochs)
                        })
                        .collect();
                    let nf = n as f64;
                    println!(
                        "| {beta} | {alpha} | {radius} | {eta} | {:.2} % | {:.1} % | {:.1} % | {:.1} |",
                        100.0 * rows.iter().map(|r| r.0).sum::<f64>() / nf,
                        100.0 * rows.iter().filter(|r| r.1).count() as f64 / nf,
                        100.0 * rows.iter().filter(|r| r.2).count() as f64 / nf,
                        rows.iter().map(|r| r.3 as f64).sum::<f64>() / nf
                    );
                }
            }
        }
    }
    Ok(())
}

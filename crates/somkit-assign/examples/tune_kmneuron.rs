//! The small grid behind the K·M-neuron SOM's README remarks: neighbourhood radius r and
//! workload weight γ on seeded 3 × 30 instances (seeds from 1,000,000, disjoint from the
//! tables'), mean total path length, longest path and balance (max/mean).
//!
//! `cargo run --release -p somkit-assign --example tune_kmneuron -- [instances]` (default 20).
use somkit_assign::generate::Generator;
use somkit_assign::plan::balance;
use somkit_assign::som::{KmNeuronParams, KmNeuronSom};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    println!("| r | γ | mean total | mean max path | mean balance | mean epochs |");
    println!("|---:|---:|---:|---:|---:|---:|");
    for r in [0.0, 0.05, 0.1, 0.2, 0.4] {
        for gamma in [0.0, 0.5, 1.0] {
            let (mut total, mut max, mut bal, mut epochs) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..n {
                let inst = Generator::new(3, 30).generate(1_000_000 + i)?;
                let prm = KmNeuronParams {
                    radius: r,
                    workload: gamma,
                    ..KmNeuronParams::default().with_seed(i)
                };
                let out = KmNeuronSom::new(prm)?.solve(&inst)?;
                total += out.total;
                max += out.max;
                bal += balance(&out.lengths).unwrap_or(1.0);
                epochs += out.epochs as f64;
            }
            let n = n as f64;
            println!(
                "| {r} | {gamma} | {:.3} | {:.3} | {:.2} | {:.0} |",
                total / n,
                max / n,
                bal / n,
                epochs / n
            );
        }
    }
    Ok(())
}

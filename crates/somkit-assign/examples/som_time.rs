//! Times the K-neuron SOM on a seeded K × M instance and prints its figures:
//! `cargo run --release -p somkit-assign --example som_time -- [K] [M] [seed]`
//! (defaults 1000 1000 1).
use std::time::Instant;

use somkit_assign::exact;
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, d: u64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (k, m, seed) = (arg(0, 1000) as usize, arg(1, 1000) as usize, arg(2, 1));
    let inst = Generator::new(k, m).generate(seed)?;
    let s = KNeuronSom::new(KNeuronParams::default())?;
    let t = Instant::now();
    let out = s.solve(&inst)?;
    let secs = t.elapsed().as_secs_f64();
    let opt = exact::solve(&inst)?;
    println!(
        "K = {k}, M = {m}: {secs:.3} s, {} epochs (converged: {}), completion: {:?}",
        out.epochs, out.converged, out.completion
    );
    println!(
        "cost {:.4} (optimum {:.4}, gap {:.2} %), travelled {:.4}",
        out.cost,
        opt.cost,
        100.0 * (out.cost - opt.cost) / opt.cost,
        out.travelled
    );
    Ok(())
}

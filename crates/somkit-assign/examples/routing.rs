//! Prints the routing table of the README: on seeded instances with K < M (uniform in the
//! unit square), the K·M-neuron SOM and the routing heuristic (both objectives) against the
//! exact optimum found by enumeration.
//!
//! `cargo run --release -p somkit-assign --example routing -- [instances] [seed]` (defaults
//! 100 and 1).
use somkit_assign::generate::Generator;
use somkit_assign::plan::{balance, Problem};
use somkit_assign::routing::{self, exact, Objective};
use somkit_assign::som::{KmNeuronParams, KmNeuronSom};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: u64 = args.first().and_then(|s| s.parse().ok()).unwrap_or(100);
    let seed: u64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    println!("| K × M | method | mean total | gap to least total | mean max path | gap to least max path | mean balance |");
    println!("|---|---|---:|---:|---:|---:|---:|");
    for (k, m) in [(2usize, 8usize), (3, 9)] {
        // Per method: sums of total, max, total gap, max gap, balance.
        let mut acc = [[0.0f64; 5]; 5];
        let names = [
            "exact, least total",
            "exact, least max path",
            "heuristic, total length",
            "heuristic, min-max",
            "K·M-neuron SOM",
        ];
        for i in 0..n {
            let inst = Generator::new(k, m).generate(seed + i)?;
            let p = Problem::from_instance(&inst)?;
            let et = exact::solve(&p, Objective::TotalLength, exact::DEFAULT_LIMIT)?;
            let em = exact::solve(&p, Objective::MinMax, exact::DEFAULT_LIMIT)?;
            let ht = routing::solve(&p, Objective::TotalLength)?;
            let hm = routing::solve(&p, Objective::MinMax)?;
            let som =
                KmNeuronSom::new(KmNeuronParams::default().with_seed(seed + i))?.solve(&inst)?;
            let rows = [
                (et.total, et.max, &et.lengths),
                (em.total, em.max, &em.lengths),
                (ht.total, ht.max, &ht.lengths),
                (hm.total, hm.max, &hm.lengths),
                (som.total, som.max, &som.lengths),
            ];
            for (a, (total, max, lengths)) in acc.iter_mut().zip(rows) {
                a[0] += total;
                a[1] += max;
                a[2] += (total - et.total) / et.total;
                a[3] += (max - em.max) / em.max;
                a[4] += balance(lengths).unwrap_or(1.0);
            }
        }
        let n = n as f64;
        for (name, a) in names.iter().zip(acc) {
            println!(
                "| {k} × {m} | {name} | {:.4} | {:+.2} % | {:.4} | {:+.2} % | {:.2} |",
                a[0] / n,
                100.0 * a[2] / n,
                a[1] / n,
                100.0 * a[3] / n,
                a[4] / n
            );
        }
    }
    Ok(())
}

//! Chooses the elastic tour's parameters on generated instances (none of the benchmarks'):
//! uniform and clustered cities, the depot at a random city's place.
//!
//! ```text
//! cargo run --release -p somkit-assign --example tune_tour -- [--rho R] [--epochs E]
//!     [--mu0 A] [--mu1 B] [--g0 G] [--g1 H] [--petals true|false] [--balance B] [--spin true|false] [--runs R]
//!     [--sizes 100,200,500]
//!     [--seeds 3]
//! ```
//! For each instance: the SOM's tour as one route against the baseline's construction and
//! local search on one route (ratio of lengths), and the SOM's min-max routes for m = 3, 5
//! and 10 against the baseline's construction and local search (ratio of longest routes).
//! Prints the means.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_assign::routing::mtsp::{
    search::{self, Budget, SearchParams},
    som::{self, TourParams},
    Metric, MtspInstance, Objective,
};
use somkit_assign::Point;

fn instance(n: usize, clustered: bool, seed: u64) -> MtspInstance {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    let centres: Vec<Point> = (0..8)
        .map(|_| Point::new(r.random_range(0.0..1000.0), r.random_range(0.0..1000.0)))
        .collect();
    let pts: Vec<Point> = (0..=n)
        .map(|_| {
            if clustered {
                let c = centres[r.random_range(0..centres.len())];
                let (a, d) = (
                    r.random_range(0.0..std::f64::consts::TAU),
                    r.random_range(0.0..120.0f64),
                );
                Point::new(c.x + d * a.cos(), c.y + d * a.sin())
            } else {
                Point::new(r.random_range(0.0..1000.0), r.random_range(0.0..1000.0))
            }
        })
        .collect();
    MtspInstance::new("generated", pts, Metric::Euclidean, 1).expect("an instance")
}

fn main() {
    let mut p = TourParams::default();
    let mut sizes = vec![100, 200, 500];
    let mut seeds = 3u64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let v = args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--rho" => p.neurons_per_node = v.parse().expect("--rho R"),
            "--epochs" => p.epochs = v.parse().expect("--epochs E"),
            "--mu0" => p.mu0 = v.parse().expect("--mu0 A"),
            "--mu1" => p.mu1 = v.parse().expect("--mu1 B"),
            "--g0" => p.g0 = v.parse().expect("--g0 G"),
            "--g1" => p.g1 = v.parse().expect("--g1 H"),
            "--petals" => p.petals = v.parse().expect("--petals true|false"),
            "--balance" => p.balance = v.parse().expect("--balance B"),
            "--runs" => p.runs = v.parse().expect("--runs R"),
            "--spin" => p.spin = v.parse().expect("--spin true|false"),
            "--sizes" => sizes = v.split(',').map(|s| s.parse().expect("a size")).collect(),
            "--seeds" => seeds = v.parse().expect("--seeds S"),
            other => panic!("unknown argument {other}"),
        }
    }
    let (mut tsp, mut minmax) = (Vec::new(), Vec::new());
    let started = std::time::Instant::now();
    for &n in &sizes {
        for seed in 0..seeds {
            for clustered in [false, true] {
                let one = instance(n, clustered, 1000 + seed);
                let descent = |inst: &MtspInstance, obj| {
                    let sp = SearchParams::new(obj, Budget::iterations(0));
                    search::solve(inst, &sp).expect("a solve").evaluation
                };
                let order = som::tour_order(&one, &p).expect("a tour");
                let r = one.route_length(&order) / descent(&one, Objective::TotalLength).total;
                tsp.push(r);
                let mut line = format!("n={n} seed={seed} clustered={clustered}: tsp {r:.3}");
                for m in [3, 5, 10] {
                    let inst = one.clone().with_salesmen(m).expect("m salesmen");
                    let s = som::tour(&inst, Objective::MinMax, &p).expect("routes");
                    let q = s.evaluation.max / descent(&inst, Objective::MinMax).max;
                    minmax.push(q);
                    line.push_str(&format!(" m{m} {q:.3}"));
                }
                eprintln!("{line}");
            }
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!(
        "{p:?}: tsp {:.4}, min-max {:.4} ({:.1} s)",
        mean(&tsp),
        mean(&minmax),
        started.elapsed().as_secs_f64()
    );
}

//! Calibrates the defenders' top speed so that uniformly random shots within the posts
//! score the paper's 59.7 %, and prints the rate at a few speeds around it.
//!
//! `cargo run --release -p somkit-soccer --example calibrate [trials] [defender_lateral]`
use somkit_soccer::{calibrate, evaluate, RandomShot, SimParams};

fn main() -> Result<(), somkit_soccer::SoccerError> {
    let trials: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let mut p = SimParams::default();
    if let Some(l) = std::env::args().nth(2).and_then(|s| s.parse().ok()) {
        p.defender_lateral = l;
    }
    for v in [0.01, 0.1, 0.2, 0.3, 0.5, 1.0] {
        let q = SimParams {
            defender_speed: v,
            ..p.clone()
        };
        let r = evaluate(&RandomShot, &q, trials, 0)?;
        println!(
            "defender speed {v:.2} m/s: {:.1} % of {trials}",
            100.0 * r.rate
        );
    }
    let v = calibrate(&p, 0.597, (0.01, 2.0), trials, 0)?;
    let q = SimParams {
        defender_speed: v,
        ..p
    };
    let r = evaluate(&RandomShot, &q, trials, 0)?;
    println!(
        "calibrated: {v:.4} m/s gives {:.2} % ({}–{} %)",
        100.0 * r.rate,
        100.0 * r.low,
        100.0 * r.high
    );
    Ok(())
}

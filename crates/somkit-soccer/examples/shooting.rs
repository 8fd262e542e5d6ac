//! The shooting experiment end to end: data collection, the RBF network, the supervised
//! SOM and the baselines on the paper's 300 trials and on 10,000, beside the paper's rates.
//!
//! `cargo run --release -p somkit-soccer --example shooting [frame]` where frame is `field`
//! (default) or `relative`.
use somkit_soccer::{
    collect, evaluate, Encoding, GoalCentre, RandomShot, RbfSettings, RbfShooter, Shooter,
    ShotFrame, SimParams, SomSettings, SomShooter, WidestGap,
};

fn main() -> Result<(), somkit_soccer::SoccerError> {
    let frame = match std::env::args().nth(1).as_deref() {
        Some("relative") => ShotFrame::RelativeToGoal,
        _ => ShotFrame::Field,
    };
    let p = SimParams::default();
    let encoding = Encoding {
        frame,
        ..Encoding::default()
    };
    let data = collect(&p, &encoding, 1000, 1)?;
    println!(
        "collection: {} goals in {} random shots ({:.1} %; paper 597 in 1000, 59.7 %)",
        data.goals(),
        data.trials,
        100.0 * data.rate()
    );
    let rbf = RbfShooter::train(&data, &RbfSettings::default())?;
    let som = SomShooter::train(&data, &SomSettings::default())?;
    let shooters: [&dyn Shooter; 5] = [&rbf, &som, &RandomShot, &GoalCentre, &WidestGap];
    println!("| shooter | 300 trials | 95 % interval | 10,000 trials | 95 % interval |");
    println!("|---|---|---|---|---|");
    for s in shooters {
        let a = evaluate(s, &p, 300, 2)?;
        let b = evaluate(s, &p, 10_000, 3)?;
        println!(
            "| {} | {}/300 = {:.1} % | {:.1}–{:.1} % | {:.1} % | {:.1}–{:.1} % |",
            a.shooter,
            a.goals,
            100.0 * a.rate,
            100.0 * a.low,
            100.0 * a.high,
            100.0 * b.rate,
            100.0 * b.low,
            100.0 * b.high
        );
    }
    println!("paper: RBF 224/300 = 74.7 %");
    println!("\n| RBF units | 10,000 trials | 95 % interval |\n|---|---|---|");
    for units in [5, 10, 20, 30, 50, 100, 200] {
        let net = RbfShooter::train(
            &data,
            &RbfSettings {
                units,
                ..RbfSettings::default()
            },
        )?;
        let r = evaluate(&net, &p, 10_000, 3)?;
        println!(
            "| {units} | {:.1} % | {:.1}–{:.1} % |",
            100.0 * r.rate,
            100.0 * r.low,
            100.0 * r.high
        );
    }
    Ok(())
}

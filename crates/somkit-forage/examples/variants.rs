//! FCGA under each reconstruction choice, on experiments 4.1–4.3.
//!
//! `cargo run --release -p somkit-forage --example variants -- [RUNS] [SEED]`
use somkit_forage::experiment::{run_experiment, Experiment};
use somkit_forage::ga::{GaOutput, PrematureTest};
use somkit_forage::{Method, MethodConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: usize = args.first().map_or(Ok(40), |a| a.parse())?;
    let seed: u64 = args.get(1).map_or(Ok(1), |a| a.parse())?;
    let only: Option<&String> = args.get(2);
    type Edit = fn(&mut MethodConfig);
    let variants: Vec<(&str, Edit)> = vec![
        ("faithful", |_| {}),
        ("best-ever", |c| c.fcga.ga.output = GaOutput::BestEver),
        ("magnitude", |c| {
            c.fcga.ga.premature_test = PrematureTest::Magnitude
        }),
        ("no-chaos", |c| c.fcga.ga.chaos.enabled = false),
        ("reach1", |c| c.run.reach_radius = 1.0),
        ("F1", |c| c.fcga.fuzzy.as_mut().unwrap().circular_u2 = true),
        ("F2", |c| {
            c.fcga.fuzzy.as_mut().unwrap().penalty_outside = true
        }),
        ("F3", |c| c.fcga.fuzzy.as_mut().unwrap().one_sided_u1 = true),
        ("F4", |c| {
            c.fcga.fuzzy.as_mut().unwrap().pull_only_together = true
        }),
        ("l=3", |c| c.fcga.fuzzy.as_mut().unwrap().memory = 3),
        ("l=20", |c| c.fcga.fuzzy.as_mut().unwrap().memory = 20),
        ("F1+F3", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
        }),
        ("F1+F3+best", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            c.fcga.ga.output = GaOutput::BestEver;
        }),
        ("F1+F3+F4", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
        }),
        ("F3+F4", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.one_sided_u1 = true;
            f.pull_only_together = true;
        }),
        ("F1+F2+F3+F4", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            f.penalty_outside = true;
        }),
        ("F1+F3+F4+r1", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            c.run.reach_radius = 1.0;
        }),
        ("F1+F3+F4+best", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            c.fcga.ga.output = GaOutput::BestEver;
        }),
        ("F1+F3+F4+l3", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            f.memory = 3;
        }),
        ("r1+F1", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            c.run.reach_radius = 1.0;
        }),
        ("r1+F1+F3", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            c.run.reach_radius = 1.0;
        }),
        ("r1+F1+F3+F2", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.penalty_outside = true;
            c.run.reach_radius = 1.0;
        }),
        ("r1+F3", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.one_sided_u1 = true;
            c.run.reach_radius = 1.0;
        }),
        ("r1+F1+l20", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.memory = 20;
            c.run.reach_radius = 1.0;
        }),
        ("r1+F1+F3+best", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            c.run.reach_radius = 1.0;
            c.fcga.ga.output = GaOutput::BestEver;
        }),
        ("r1+F1+F3+mag", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            c.run.reach_radius = 1.0;
            c.fcga.ga.premature_test = PrematureTest::Magnitude;
        }),
        ("x:r1+F1+F3+F4+mag", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            c.run.reach_radius = 1.0;
            c.fcga.ga.premature_test = PrematureTest::Magnitude;
        }),
        ("x:r1+F1+F3+F4+best", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            c.run.reach_radius = 1.0;
            c.fcga.ga.output = GaOutput::BestEver;
        }),
        ("x:r1+F1+F2+F3+F4+mag", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.pull_only_together = true;
            f.penalty_outside = true;
            c.run.reach_radius = 1.0;
            c.fcga.ga.premature_test = PrematureTest::Magnitude;
        }),
        ("x:r1+F1+F3+mag+w2=0", |c| {
            let f = c.fcga.fuzzy.as_mut().unwrap();
            f.circular_u2 = true;
            f.one_sided_u1 = true;
            f.w2 = 0.0;
            c.run.reach_radius = 1.0;
            c.fcga.ga.premature_test = PrematureTest::Magnitude;
        }),
    ];
    for (name, edit) in variants {
        if only.is_some_and(|o| !name.starts_with(o.as_str())) {
            continue;
        }
        let mut c = MethodConfig::default();
        edit(&mut c);
        let method = if std::env::var("METHOD").as_deref() == Ok("pcga") {
            c.pcga.ga = c.fcga.ga.clone();
            Method::Pcga
        } else {
            Method::Fcga
        };
        let mut line = format!("{name:<12}");
        for e in Experiment::TABLED {
            let r = run_experiment(&e, &[method], runs, seed, &c)?;
            let s = &r.rows[0].summary;
            line += &format!(
                "  {}: mean {:>6} sd {:>6} failed {:>3} capped {:>6.1}",
                e.name(),
                s.mean.map_or("-".into(), |v| format!("{v:.1}")),
                s.sd.map_or("-".into(), |v| format!("{v:.1}")),
                s.failed,
                s.mean_capped.unwrap_or(0.0)
            );
        }
        println!("{line}");
    }
    Ok(())
}

//! FCGA (or PCGA) under combinations of the reconstruction choices, on experiments 4.1–4.3.
//!
//! `cargo run --release -p somkit-forage --example variants -- RUNS SEED [VARIANT ...]`
//!
//! A variant is a `+`-joined list of options applied to the defaults (`faithful` is none):
//! `r1` reach radius 1 (R1), `F1` circular u2, `F2` penalty outside the product, `F3`
//! one-sided u1 (`F3off` two-sided), `F4c` / `F4t` the centre pull only while the candidate / the actual team is
//! in one district, `mag` the magnitude premature test, `rel` a relative ε, `best` the
//! best-ever output, `final` the final population's best, `nochaos`, `elite` chaos keeps the elite, `gene` crossover at gene
//! boundaries, `perbit` per-bit mutation, `l=N` the memory, `w2=X`, `floor=X` the field
//! floor of the fuzzy product, `sw=X` the least width of u1's Gaussian, `sg=X` the σ under
//! which u1 is 1, `repaired`,
//! `calibrated` and `tuned` the presets, `pcga` to run PCGA with the same GA options as
//! FCGA, and `pcga0` to run PCGA with the preset's own. Without variants a standard list
//! runs.
use somkit_forage::experiment::{run_experiment, Experiment};
use somkit_forage::fuzzy::PullRule;
use somkit_forage::ga::{CrossoverCut, EpsilonScale, GaOutput, MutationRule, PrematureTest};
use somkit_forage::{Method, MethodConfig};

const STANDARD: [&str; 14] = [
    "faithful",
    "r1",
    "F1",
    "F3",
    "F4t",
    "repaired",
    "repaired+mag",
    "repaired+best",
    "repaired+F4c",
    "repaired+F4t",
    "calibrated",
    "calibrated+pcga",
    "tuned",
    "tuned+pcga0",
];

/// The configuration and method a variant names.
fn variant(spec: &str) -> Result<(MethodConfig, Method), String> {
    let mut c = MethodConfig::default();
    let mut method = Method::Fcga;
    let mut keep_pcga_ga = false;
    for token in spec.split('+') {
        let f = c.fcga.fuzzy.as_mut().expect("FCGA has a fuzzy module");
        match token {
            "faithful" => {}
            "repaired" => c = MethodConfig::repaired(),
            "calibrated" => c = MethodConfig::calibrated(),
            "tuned" => c = MethodConfig::tuned(),
            "r1" => c.run.reach_radius = 1.0,
            "F1" => f.circular_u2 = true,
            "F2" => f.penalty_outside = true,
            "F3" => f.one_sided_u1 = true,
            "F3off" => f.one_sided_u1 = false,
            "F4c" => f.pull = PullRule::CandidateTogether,
            "F4t" => f.pull = PullRule::TeamTogether,
            "mag" => c.fcga.ga.premature_test = PrematureTest::Magnitude,
            "rel" => c.fcga.ga.epsilon_scale = EpsilonScale::Relative,
            "best" => c.fcga.ga.output = GaOutput::BestEver,
            "final" => c.fcga.ga.output = GaOutput::FinalPopulation,
            "nochaos" => c.fcga.ga.chaos.enabled = false,
            "elite" => c.fcga.ga.chaos.keep_elite = true,
            "gene" => c.fcga.ga.cut = CrossoverCut::GeneBoundary,
            "perbit" => c.fcga.ga.mutation_rule = MutationRule::PerBit,
            "pcga" => method = Method::Pcga,
            "pcga0" => {
                // PCGA with its own GA options (those of the preset), not FCGA's.
                method = Method::Pcga;
                keep_pcga_ga = true;
            }
            t if t.starts_with("l=") => f.memory = t[2..].parse().map_err(|e| format!("{e}"))?,
            t if t.starts_with("floor=") => {
                f.field_floor = t[6..].parse().map_err(|e| format!("{e}"))?
            }
            t if t.starts_with("sg=") => {
                f.sigma_guard = t[3..].parse().map_err(|e| format!("{e}"))?
            }
            t if t.starts_with("sw=") => {
                f.min_width = t[3..].parse().map_err(|e| format!("{e}"))?
            }
            t if t.starts_with("nd=") => {
                let (r, k) = t[3..].split_once('x').ok_or("nd=RxC")?;
                let d = somkit_forage::Districts::new(
                    r.parse().map_err(|e| format!("{e}"))?,
                    k.parse().map_err(|e| format!("{e}"))?,
                )
                .map_err(|e| e.to_string())?;
                f.districts = Some(d);
            }
            t if t.starts_with("w2=") => f.w2 = t[3..].parse().map_err(|e| format!("{e}"))?,
            t => return Err(format!("unknown option {t:?} in variant {spec:?}")),
        }
    }
    if method == Method::Pcga && !keep_pcga_ga {
        c.pcga.ga = c.fcga.ga.clone();
    }
    Ok((c, method))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: usize = args.first().map_or(Ok(40), |a| a.parse())?;
    let seed: u64 = args.get(1).map_or(Ok(1), |a| a.parse())?;
    let specs: Vec<&str> = if args.len() > 2 {
        args[2..].iter().map(String::as_str).collect()
    } else {
        STANDARD.to_vec()
    };
    for spec in specs {
        let (c, method) = variant(spec)?;
        let mut line = format!("{spec:<22}");
        for e in Experiment::TABLED {
            let r = run_experiment(&e, &[method], runs, seed, &c)?;
            let s = &r.rows[0].summary;
            line += &format!(
                "  {}: mean {:>6} sd {:>5} failed {:>3} capped {:>6.1}",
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

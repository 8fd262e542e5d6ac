use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use somkit_forage::ga::{
    chaos_mix, evolve, premature, ChaosParams, ChaosSequence, ChaosState, CrossoverCut, GaOutput,
    GaParams, GaStreams, MutationRule, PrematureTest,
};

fn streams(params: &GaParams, seed: u64) -> GaStreams {
    let mut chaos_rng = ChaCha8Rng::seed_from_u64(seed ^ 0xC4A05);
    let chaos = ChaosState::new(&params.chaos, params.population, &mut chaos_rng);
    GaStreams {
        ga: ChaCha8Rng::seed_from_u64(seed),
        chaos_rng,
        chaos,
    }
}

proptest! {
    #[test]
    fn the_chaos_mix_never_leaves_0_to_rho(code in 0u64..=511, alpha in 0.0f64..=1.0, zeta in 0.0f64..=1.0) {
        let c = chaos_mix(code, 511, alpha, zeta);
        prop_assert!(c <= 511);
        // A convex mix of code and ρ·α, rounded.
        let lo = (code as f64).min(511.0 * alpha).floor();
        let hi = (code as f64).max(511.0 * alpha).ceil();
        prop_assert!((lo..=hi).contains(&(c as f64)));
    }

    #[test]
    fn chaos_variables_stay_in_the_unit_interval(seed in any::<u64>(), beta in 0.5f64..=4.0, single in any::<bool>()) {
        let params = ChaosParams {
            beta,
            sequence: if single { ChaosSequence::Single } else { ChaosSequence::PerSlot },
            ..ChaosParams::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut state = ChaosState::new(&params, 20, &mut rng);
        for _ in 0..200 {
            for a in state.next(20, &mut rng) {
                prop_assert!((0.0..=1.0).contains(&a));
                prop_assert!(a.is_finite());
            }
        }
    }

    #[test]
    fn every_code_the_ga_outputs_is_a_valid_chromosome(
        seed in any::<u64>(),
        genes in 1usize..=6,
        per_bit in any::<bool>(),
        gene_cut in any::<bool>(),
        best in any::<bool>(),
    ) {
        let params = GaParams {
            generations: 10,
            mutation_rule: if per_bit { MutationRule::PerBit } else { MutationRule::OneBit },
            cut: if gene_cut { CrossoverCut::GeneBoundary } else { CrossoverCut::AnyBit },
            output: if best { GaOutput::BestEver } else { GaOutput::FinalPopulation },
            ..GaParams::default()
        };
        let rho = (1u64 << (3 * genes)) - 1;
        let mut seen_over = false;
        let mut fitness = |c: u64| {
            seen_over |= c > rho;
            (c % 97) as f64 - 40.0
        };
        let out = evolve(&params, genes, &mut fitness, &mut streams(&params, seed));
        prop_assert!(out.code <= rho);
        prop_assert!(!seen_over, "a chromosome above rho was evaluated");
    }
}

#[test]
fn the_premature_test_needs_three_generations() {
    let p = GaParams::default();
    assert!(!premature(&p, &[1.0]));
    assert!(!premature(&p, &[1.0, 1.0]));
    assert!(premature(&p, &[1.0, 1.0, 1.0]));
    assert!(
        !premature(&p, &[1.0, 2.0, 3.0]),
        "a rising mean is not premature"
    );
}

#[test]
fn the_signed_premature_test_fires_on_a_falling_mean() {
    let signed = GaParams::default();
    let magnitude = GaParams {
        premature_test: PrematureTest::Magnitude,
        ..GaParams::default()
    };
    let falling = [3.0, 2.0, 1.0];
    assert!(premature(&signed, &falling));
    assert!(!premature(&magnitude, &falling));
}

#[test]
fn the_ga_finds_a_separable_optimum() {
    let params = GaParams {
        output: GaOutput::BestEver,
        ..GaParams::default()
    };
    for seed in 0..20 {
        let out = evolve(
            &params,
            3,
            &mut |c| (0..3).map(|i| ((c >> (3 * i)) & 7) as f64).sum(),
            &mut streams(&params, seed),
        );
        assert_eq!(out.code, 0o777, "seed {seed}");
        assert_eq!(out.fitness, 21.0);
    }
}

#[test]
fn bad_ga_parameters_are_named() {
    let cases: [(GaParams, &str); 4] = [
        (
            GaParams {
                population: 1,
                ..GaParams::default()
            },
            "ga.population",
        ),
        (
            GaParams {
                crossover: 1.5,
                ..GaParams::default()
            },
            "ga.crossover",
        ),
        (
            GaParams {
                epsilon: f64::NAN,
                ..GaParams::default()
            },
            "ga.epsilon",
        ),
        (
            GaParams {
                chaos: ChaosParams {
                    beta: 4.5,
                    ..ChaosParams::default()
                },
                ..GaParams::default()
            },
            "chaos.beta",
        ),
    ];
    for (p, name) in cases {
        assert!(p.check().unwrap_err().to_string().contains(name), "{name}");
    }
}

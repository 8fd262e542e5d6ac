//! One FCGA step for 3 robots (the paper's S_p = 20, T = 40), and whole runs of
//! experiment 4.1.
use criterion::{criterion_group, criterion_main, Criterion};
use somkit_forage::experiment::{method_seed, run_experiment, run_one, Experiment};
use somkit_forage::{Method, MethodConfig, Scenario};

fn fig5() -> Scenario {
    Scenario::from_json(include_str!(
        "../../../data/forage/fig5_random_locations.json"
    ))
    .unwrap()
}

fn fcga_step(c: &mut Criterion) {
    // A run capped at one step is one sense-decide-move cycle: the GA dominates it.
    let s = fig5().with_max_steps(1).unwrap();
    let config = MethodConfig::default();
    for method in [Method::Fcga, Method::Pcga] {
        c.bench_function(&format!("{method} one step, 3 robots"), |b| {
            b.iter(|| run_one(&s, method, &config, 1).unwrap())
        });
    }
}

fn experiment_4_1(c: &mut Criterion) {
    let config = MethodConfig::default();
    let mut group = c.benchmark_group("experiment 4.1");
    group.sample_size(10);
    group.bench_function("10 runs, FCGA PCGA Random", |b| {
        b.iter(|| {
            run_experiment(&Experiment::RandomLocations, &Method::PAPER, 10, 1, &config).unwrap()
        })
    });
    group.bench_function("one FCGA run of 217 steps at most", |b| {
        let s = fig5();
        b.iter(|| run_one(&s, Method::Fcga, &config, method_seed(1, 0, Method::Fcga)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, fcga_step, experiment_4_1);
criterion_main!(benches);

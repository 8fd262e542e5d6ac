use somkit_forage::batch::Batch;
use somkit_forage::experiment::{run_experiment, Experiment, DIFFICULT_TARGETS};
use somkit_forage::{Cell, Method, MethodConfig};

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn results_are_the_same_for_a_seed_whatever_the_thread_count() {
    let config = MethodConfig::default();
    let methods = [Method::Fcga, Method::Random, Method::SomSensed];
    let run = || run_experiment(&Experiment::RandomLocations, &methods, 6, 42, &config).unwrap();
    let one = in_pool(1, run);
    let two = in_pool(2, run);
    let three = in_pool(3, run);
    assert_eq!(one, two);
    assert_eq!(one, three);
    let other = run_experiment(&Experiment::RandomLocations, &methods, 6, 43, &config).unwrap();
    assert_ne!(one.rows[0].records, other.rows[0].records);
}

#[test]
fn a_batch_runs_shared_rows_once_and_gives_the_rows_of_run_experiment() {
    let methods = [
        Method::Fcga,
        Method::Pcga,
        Method::Random,
        Method::SomOracle,
    ];
    let (repaired, tuned) = (MethodConfig::repaired(), MethodConfig::tuned());
    let mut batch = Batch::new();
    let mut all = Vec::new();
    for (e, m, c) in [
        (Experiment::RandomLocations, &methods[..], &repaired),
        (Experiment::RandomLocations, &methods[..], &tuned),
        (Experiment::FieldRadius(10.0), &methods[..1], &tuned),
        (Experiment::Weights(300.0, 100.0), &methods[..1], &tuned),
        (Experiment::Weights(500.0, 100.0), &methods[..1], &tuned),
        (Experiment::SameStart, &methods[..], &tuned),
    ] {
        let shared = batch.run(&e, m, 3, 5, c).unwrap();
        assert_eq!(
            shared,
            run_experiment(&e, m, 3, 5, c).unwrap(),
            "{}",
            e.name()
        );
        all.push(shared);
    }
    // Tuned shares Random and the SOM oracle with repaired (neither reads the GA options),
    // and R_t = 10 and (300, 100) are FCGA's row of 4.1.
    assert_eq!((batch.computed(), batch.reused()), (11, 4));
    assert_eq!(all[2].rows[0], all[1].rows[0]);
}

#[test]
fn a_methods_runs_do_not_depend_on_which_other_methods_run() {
    let config = MethodConfig::default();
    let e = Experiment::SameStart;
    let alone = run_experiment(&e, &[Method::Pcga], 4, 7, &config).unwrap();
    let together = run_experiment(&e, &[Method::Fcga, Method::Pcga], 4, 7, &config).unwrap();
    assert_eq!(alone.rows[0], together.rows[1]);
}

#[test]
fn the_experiments_layouts_follow_the_paper() {
    let s = Experiment::DifficultTargets
        .layout()
        .unwrap()
        .generate(1, 3)
        .unwrap();
    assert_eq!(s.targets(), DIFFICULT_TARGETS);
    let s = Experiment::SameStart
        .layout()
        .unwrap()
        .generate(1, 3)
        .unwrap();
    assert!(s.robots().iter().all(|&r| r == Cell::new(0, 0)));
    let s = Experiment::Breakdowns
        .layout()
        .unwrap()
        .generate(1, 3)
        .unwrap();
    assert_eq!(
        (s.robots().len(), s.breakdowns().len(), s.max_steps()),
        (6, 2, 217)
    );
    let s = Experiment::Workspace40
        .layout()
        .unwrap()
        .generate(1, 3)
        .unwrap();
    assert_eq!((s.workspace().cells(), s.max_steps()), (1681, 337));
    let s = Experiment::TeamSize(7, 10)
        .layout()
        .unwrap()
        .generate(1, 3)
        .unwrap();
    assert_eq!(
        (s.robots().len(), s.targets().len(), s.max_steps()),
        (7, 10, 93)
    );
    let a = Experiment::FieldRadius(5.0)
        .layout()
        .unwrap()
        .generate(9, 2)
        .unwrap();
    let b = Experiment::RandomLocations
        .layout()
        .unwrap()
        .generate(9, 2)
        .unwrap();
    assert_eq!(
        (a.robots(), a.targets()),
        (b.robots(), b.targets()),
        "R_t runs reuse 4.1's layouts"
    );
    assert_eq!(a.field().radius, 5.0);
}

#[test]
fn the_weights_experiment_sets_fcgas_weights() {
    let c = Experiment::Weights(500.0, 50.0).configure(&MethodConfig::default());
    assert_eq!((c.fcga.w1, c.fcga.fuzzy.unwrap().w2), (500.0, 50.0));
}

#[test]
fn names_round_trip_and_unknown_ones_are_listed() {
    for e in [
        Experiment::Breakdowns,
        Experiment::Workspace40,
        Experiment::FieldRadius(7.0),
        Experiment::TeamSize(8, 5),
    ] {
        assert_eq!(Experiment::parse(&e.name()).unwrap(), e);
    }
    let err = "fcgaa".parse::<Method>().unwrap_err().to_string();
    assert!(err.contains("expected one of fcga, pcga, random"), "{err}");
}

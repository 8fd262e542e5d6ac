use rand::Rng;
use somkit_assign::generate::Generator;
use somkit_assign::som::{KNeuronParams, KNeuronSom, Scaling};
use somkit_assign::{exact, AssignError, Instance};

use crate::common::{random_instance, rng};

fn check_outcome(inst: &Instance, p: &KNeuronParams) {
    let out = KNeuronSom::new(p.clone()).unwrap().solve(inst).unwrap();
    out.assignment.check(inst).unwrap();
    if inst.num_robots() == inst.num_targets() && inst.demands().is_none() {
        let mut seen = out.assignment.targets().to_vec();
        seen.sort();
        assert_eq!(seen, (0..inst.num_targets()).collect::<Vec<_>>());
    }
    assert_eq!(out.trajectories.len(), inst.num_robots());
    for (i, t) in out.trajectories.iter().enumerate() {
        assert_eq!(t[0], inst.robots()[i]);
        assert_eq!(
            *t.last().unwrap(),
            inst.targets()[out.assignment.target_of(i)]
        );
    }
    assert!(out.travelled >= out.cost - 1e-9);
    assert!(out.epochs >= 1 && out.epochs <= p.max_epochs);
    let opt = exact::solve(inst).unwrap();
    assert!(out.cost >= opt.cost - 1e-9);
    if out.completion.is_none() {
        assert!(out.nearest_feasible);
    }
}

#[test]
fn always_feasible_with_as_many_robots_as_targets() {
    let mut r = rng(30);
    for i in 0..1500 {
        let n = r.random_range(1..=9);
        let inst = random_instance(&mut r, n, n);
        let p = if i % 3 == 0 {
            KNeuronParams::report_preset()
        } else {
            KNeuronParams::default()
        };
        check_outcome(&inst, &p.with_seed(i));
    }
}

#[test]
fn always_feasible_with_more_robots_than_targets() {
    let mut r = rng(31);
    for i in 0..1500 {
        let m = r.random_range(1..=6);
        let k = r.random_range(m + 1..=12);
        let mut inst = random_instance(&mut r, k, m);
        if i % 4 == 0 {
            let mut d = vec![1; m];
            for _ in 0..r.random_range(0..=k - m) {
                let j = r.random_range(0..m);
                d[j] += 1;
            }
            inst = inst.with_demands(d).unwrap();
        }
        let mut p = if i % 3 == 0 {
            KNeuronParams::report_preset()
        } else {
            KNeuronParams::default()
        };
        p.max_epochs = p.max_epochs.min(300);
        check_outcome(&inst, &p.with_seed(i));
    }
}

#[test]
fn the_same_seed_gives_the_same_run() {
    let inst = Generator::new(8, 8).generate(5).unwrap();
    let s = KNeuronSom::new(KNeuronParams::default().with_seed(3)).unwrap();
    assert_eq!(s.solve(&inst).unwrap(), s.solve(&inst).unwrap());
}

#[test]
fn report_preset_runs_eight_epochs() {
    let inst = Generator::new(7, 7).side(8.0).generate(5).unwrap();
    let p = KNeuronParams::report_preset();
    assert_eq!(
        (p.beta, p.alpha, p.g0, p.radius, p.max_epochs),
        (0.5, 0.05, 10.0, 0.4, 8)
    );
    assert_eq!(p.scaling, Scaling::Raw);
    let out = KNeuronSom::new(p).unwrap().solve(&inst).unwrap();
    assert_eq!(out.epochs, 8);
    assert!(!out.converged);
    assert!(out.trajectories[0].len() >= 9);
}

#[test]
fn scaling_makes_the_default_run_independent_of_units() {
    let a = Generator::new(7, 7).generate(9).unwrap();
    let b = Generator::new(7, 7).side(100.0).generate(9).unwrap();
    let s = KNeuronSom::new(KNeuronParams::default()).unwrap();
    let (x, y) = (s.solve(&a).unwrap(), s.solve(&b).unwrap());
    assert_eq!(x.assignment, y.assignment);
    assert!((y.cost - 100.0 * x.cost).abs() < 1e-9 * y.cost);
}

#[test]
fn trajectories_can_be_left_out() {
    let inst = Generator::new(20, 20).generate(2).unwrap();
    let p = KNeuronParams {
        record_trajectories: false,
        ..KNeuronParams::default()
    };
    let out = KNeuronSom::new(p).unwrap().solve(&inst).unwrap();
    assert!(out.trajectories.iter().all(|t| t.len() <= 3));
    out.assignment.check(&inst).unwrap();
}

#[test]
fn bad_parameters_are_refused() {
    for (p, name) in [
        (
            KNeuronParams {
                beta: 0.0,
                ..KNeuronParams::default()
            },
            "beta",
        ),
        (
            KNeuronParams {
                alpha: 1.0,
                ..KNeuronParams::default()
            },
            "alpha",
        ),
        (
            KNeuronParams {
                g0: f64::NAN,
                ..KNeuronParams::default()
            },
            "g0",
        ),
        (
            KNeuronParams {
                radius: -1.0,
                ..KNeuronParams::default()
            },
            "radius",
        ),
        (
            KNeuronParams {
                eta: 0.5,
                ..KNeuronParams::default()
            },
            "eta",
        ),
        (
            KNeuronParams {
                epsilon: Some(-1.0),
                ..KNeuronParams::default()
            },
            "epsilon",
        ),
        (
            KNeuronParams {
                max_epochs: 0,
                ..KNeuronParams::default()
            },
            "max_epochs",
        ),
    ] {
        match KNeuronSom::new(p) {
            Err(AssignError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    let inst = Generator::new(2, 3).generate(1).unwrap();
    assert!(matches!(
        KNeuronSom::new(KNeuronParams::default())
            .unwrap()
            .solve(&inst),
        Err(AssignError::TooFewRobots { .. })
    ));
}

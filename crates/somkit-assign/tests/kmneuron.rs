use rand::Rng;
use somkit_assign::generate::Generator;
use somkit_assign::plan::{Problem, Regime};
use somkit_assign::som::{KmNeuronParams, KmNeuronSom, Network};
use somkit_assign::{AssignError, Point};

use crate::common::rng;
use crate::routing::random_problem;

fn quick() -> KmNeuronParams {
    KmNeuronParams {
        max_epochs: 300,
        ..KmNeuronParams::default()
    }
}

#[test]
fn plans_are_always_feasible() {
    let mut r = rng(60);
    for i in 0..400 {
        let k = r.random_range(1..=6);
        let m = r.random_range(1..=10);
        let regime = if m <= k && r.random_bool(0.5) {
            Regime::Assignment
        } else {
            Regime::Routing
        };
        let p = random_problem(&mut r, k, m, regime);
        let mut prm = quick().with_seed(i);
        prm.refine_order = i % 2 == 0;
        prm.workload = [0.0, 0.5, 1.0][i as usize % 3];
        let out = KmNeuronSom::new(prm)
            .unwrap()
            .plan(&p, &mut Network::new())
            .unwrap();
        out.plan.check(&p).unwrap();
        assert_eq!(out.lengths, out.plan.lengths(&p));
        assert!(out.epochs >= 1 && out.epochs <= 300);
        if regime == Regime::Assignment {
            assert!(out.plan.routes().iter().all(|r| r.len() <= 1));
        }
    }
}

#[test]
fn demands_are_met_by_distinct_robots() {
    // 10 robots, demands 2, 1, 2, 3: exactly that many distinct robots per target, the
    // other two idle.
    let inst = Generator::new(10, 4)
        .generate(8)
        .unwrap()
        .with_demands(vec![2, 1, 2, 3])
        .unwrap();
    let out = KmNeuronSom::new(KmNeuronParams::default())
        .unwrap()
        .solve(&inst)
        .unwrap();
    let mut count = [0; 4];
    for r in out.plan.routes() {
        assert!(r.len() <= 1);
        for &j in r {
            count[j] += 1;
        }
    }
    assert_eq!(count, [2, 1, 2, 3]);
    assert_eq!(out.plan.routes().iter().filter(|r| r.is_empty()).count(), 2);
    assert!(out.converged && out.on_targets);
}

#[test]
fn routing_with_demands_above_the_robot_count_split_over_robots() {
    // 3 robots, demands add up to 7: the routing regime, every target's visitors distinct.
    let inst = Generator::new(3, 4)
        .generate(2)
        .unwrap()
        .with_demands(vec![3, 1, 2, 1])
        .unwrap();
    let p = Problem::from_instance(&inst).unwrap();
    assert_eq!(p.regime(), Regime::Routing);
    let out = KmNeuronSom::new(KmNeuronParams::default())
        .unwrap()
        .solve(&inst)
        .unwrap();
    out.plan.check(&p).unwrap();
    assert!(out.plan.routes().iter().all(|r| r.contains(&0)));
}

#[test]
fn the_same_seed_gives_the_same_plan_also_warm() {
    let inst = Generator::new(3, 20).generate(3).unwrap();
    let p = Problem::from_instance(&inst).unwrap();
    let som = KmNeuronSom::new(KmNeuronParams::default().with_seed(4)).unwrap();
    let (mut a, mut b) = (Network::new(), Network::new());
    for _ in 0..3 {
        assert_eq!(som.plan(&p, &mut a).unwrap(), som.plan(&p, &mut b).unwrap());
        assert_eq!(a, b);
    }
}

#[test]
fn a_warm_network_keeps_its_plan_and_converges_at_once() {
    let inst = Generator::new(4, 12).generate(5).unwrap();
    let p = Problem::from_instance(&inst).unwrap();
    let som = KmNeuronSom::new(KmNeuronParams::default()).unwrap();
    let mut net = Network::new();
    let first = som.plan(&p, &mut net).unwrap();
    assert!(first.on_targets);
    let again = som.plan(&p, &mut net).unwrap();
    assert_eq!(again.epochs, 1);
    assert_eq!(first.plan, again.plan);
}

#[test]
fn a_broken_robot_leaves_the_network_and_the_others_take_its_targets() {
    let inst = Generator::new(4, 12).generate(6).unwrap();
    let p = Problem::from_instance(&inst).unwrap();
    let som = KmNeuronSom::new(KmNeuronParams::default()).unwrap();
    let mut net = Network::new();
    som.plan(&p, &mut net).unwrap();
    assert_eq!(net.num_groups(), 4);
    assert_eq!(net.weights(2).unwrap().len(), 12);
    net.remove_robot(2);
    assert!(net.weights(2).is_none());
    let keep = [0usize, 1, 3];
    let q = Problem::new(
        keep.iter().map(|&i| inst.robots()[i]).collect(),
        inst.targets().to_vec(),
        vec![1; 12],
        Regime::Routing,
    )
    .unwrap()
    .with_ids(keep.to_vec(), (0..12).collect())
    .unwrap();
    let out = som.plan(&q, &mut net).unwrap();
    out.plan.check(&q).unwrap();
    assert_eq!(net.num_groups(), 3);
    // Fewer targets: groups shrink to M neurons.
    let few = Problem::new(
        keep.iter().map(|&i| inst.robots()[i]).collect(),
        inst.targets()[..5].to_vec(),
        vec![1; 5],
        Regime::Routing,
    )
    .unwrap()
    .with_ids(keep.to_vec(), (0..5).collect())
    .unwrap();
    som.plan(&few, &mut net).unwrap().plan.check(&few).unwrap();
    assert_eq!(net.weights(0).unwrap().len(), 5);
}

#[test]
fn the_workload_term_shortens_the_longest_path() {
    let (mut with, mut without) = (0.0, 0.0);
    for s in 0..10 {
        let inst = Generator::new(3, 24).generate(200 + s).unwrap();
        for (gamma, acc) in [(1.0, &mut with), (0.0, &mut without)] {
            let prm = KmNeuronParams {
                workload: gamma,
                ..KmNeuronParams::default().with_seed(s)
            };
            *acc += KmNeuronSom::new(prm).unwrap().solve(&inst).unwrap().max;
        }
    }
    assert!(with < without, "balanced {with} vs unbalanced {without}");
}

#[test]
fn no_targets_is_an_empty_plan() {
    let p = Problem::new(vec![Point::new(0.0, 0.0)], vec![], vec![], Regime::Routing).unwrap();
    let out = KmNeuronSom::new(KmNeuronParams::default())
        .unwrap()
        .plan(&p, &mut Network::new())
        .unwrap();
    assert_eq!(out.plan.routes(), &[Vec::<usize>::new()]);
    assert_eq!(out.epochs, 0);
}

#[test]
fn bad_parameters_are_refused() {
    for (p, name) in [
        (
            KmNeuronParams {
                workload: 1.5,
                ..KmNeuronParams::default()
            },
            "workload",
        ),
        (
            KmNeuronParams {
                beta: 0.0,
                ..KmNeuronParams::default()
            },
            "beta",
        ),
        (
            KmNeuronParams {
                eta: 0.5,
                ..KmNeuronParams::default()
            },
            "eta",
        ),
        (
            KmNeuronParams {
                max_epochs: 0,
                ..KmNeuronParams::default()
            },
            "max_epochs",
        ),
    ] {
        match KmNeuronSom::new(p) {
            Err(AssignError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}

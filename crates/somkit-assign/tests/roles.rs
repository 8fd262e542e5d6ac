//! Roles and abilities: qualification, benefit, the exact solver against brute force,
//! greedy and the SOM under forbidden pairs, bad input, the simulator's re-assignment.
use rand::Rng;
use somkit_assign::roles::generate::RoleGenerator;
use somkit_assign::roles::soccer::{self, Phase};
use somkit_assign::roles::{
    compare, solve, AbilitySet, Benefit, BenefitMatrix, Compare, CompareSettings, CostFn,
    Qualification, RobotRows, RoleInstance, RoleMethod, RolePlanner, RoleRobot, RoleSom, RoleTask,
    SomMask, StageScope, TaskValue, TravelCost, Unqualified,
};
use somkit_assign::simulate::{run, Event, RegimeChoice, RunOptions, Scenario};
use somkit_assign::som::KNeuronParams;
use somkit_assign::{AssignError, Point};

use crate::common::{close, rng};

fn robot(x: f64, levels: &[f64]) -> RoleRobot {
    RoleRobot {
        position: Point::new(x, 0.0),
        heading: 0.0,
        speed: 1.0,
        abilities: levels.to_vec(),
    }
}

fn task(name: &str, x: f64, value: f64, stages: &[&[f64]]) -> RoleTask {
    RoleTask {
        name: name.into(),
        position: Point::new(x, 0.0),
        value,
        stages: stages.iter().map(|r| r.to_vec()).collect(),
    }
}

fn two_abilities() -> AbilitySet {
    AbilitySet::new(["kick", "speed"]).unwrap()
}

#[test]
fn qualification_by_hand() {
    let c = two_abilities();
    let t = task("t", 1.0, 1.0, &[&[0.5, 0.0], &[0.3, 0.3]]);
    // Stage 0 needs kick 0.5; stage 1 kick 0.3 and speed 0.3.
    let weak_kick = robot(0.0, &[0.4, 1.0]);
    let rule = Qualification::default();
    // Relevant rows: stage 0 counts only the kick (0.4 < 0.5).
    assert!(!rule.qualified(&c, &weak_kick, &t, 0));
    // With all levels in every row the speed makes up for it (1.4 ≥ 0.5).
    let all = Qualification {
        robot_rows: RobotRows::All,
        ..rule
    };
    assert!(all.qualified(&c, &weak_kick, &t, 0));
    // From stage 1 on only stage 1 counts: 0.4 + 1.0 ≥ 0.6.
    assert!(rule.qualified(&c, &weak_kick, &t, 1));
    // Ability by ability: kick 0.4 ≥ 0.3 and speed 1.0 ≥ 0.3 at stage 1, not at stage 0.
    let every = Qualification {
        compare: Compare::EveryAbility,
        ..rule
    };
    assert!(every.qualified(&c, &weak_kick, &t, 1));
    assert!(!every.qualified(&c, &weak_kick, &t, 0));
    // Sums can be met where single abilities are not.
    let t2 = task("t2", 1.0, 1.0, &[&[0.5, 0.5]]);
    let lopsided = robot(0.0, &[0.2, 0.9]);
    assert!(rule.qualified(&c, &lopsided, &t2, 0));
    assert!(!every.qualified(&c, &lopsided, &t2, 0));
    // Remaining stages: a robot qualified for stage 1 only fails at stage 0, passes at 1.
    let t3 = task("t3", 1.0, 1.0, &[&[0.9, 0.0], &[0.1, 0.0]]);
    let small = robot(0.0, &[0.5, 0.0]);
    assert!(!rule.qualified(&c, &small, &t3, 0));
    let current = Qualification {
        scope: StageScope::Current,
        ..rule
    };
    assert!(!current.qualified(&c, &small, &t3, 0));
    assert!(current.qualified(&c, &small, &t3, 1));
    // Magnitudes weight the abilities: kick counts double.
    let weighted =
        AbilitySet::with_magnitudes(vec!["kick".into(), "speed".into()], vec![2.0, 1.0]).unwrap();
    assert_eq!(weighted.value(&[0.5, 0.25]), 1.25);
}

#[test]
fn benefit_is_reward_minus_cost_where_qualified_and_worth_it() {
    let c = two_abilities();
    let inst = RoleInstance::new(
        c,
        vec![robot(0.0, &[1.0, 1.0]), robot(0.0, &[0.0, 1.0])],
        vec![
            task("near", 2.0, 10.0, &[&[0.5, 0.0]]),
            task("far", 20.0, 10.0, &[&[0.5, 0.0]]),
        ],
    )
    .unwrap();
    let b = Benefit::default().matrix(&inst).unwrap();
    // Facing the task (heading 0, task on +x): cost = distance / speed.
    assert!(close(b.benefit(0, 0), 8.0));
    // The reward does not cover 20 time units.
    assert_eq!(b.benefit(0, 1), 0.0);
    assert!(b.qualified(0, 1));
    // Not qualified: 0 even though it would be worth it.
    assert_eq!(b.benefit(1, 0), 0.0);
    assert!(!b.qualified(1, 0));
    // Pluggable parts: a flat reward of 3 and a cost of 1 per robot index.
    let reward = |_: &RoleInstance, _: usize, _: usize| 3.0;
    let cost = CostFn(|_: &RoleInstance, i: usize, _: usize| i as f64 + 1.0);
    let custom = Benefit {
        qualification: Qualification::default(),
        reward: &reward,
        cost: &cost,
    };
    let b = custom.matrix(&inst).unwrap();
    assert_eq!((b.benefit(0, 0), b.benefit(0, 1)), (2.0, 2.0));
    // The heading error: a robot facing away turns π before it goes.
    let mut turned = inst.robots().to_vec();
    turned[0].heading = std::f64::consts::PI;
    let inst2 = RoleInstance::new(inst.abilities().clone(), turned, inst.tasks().to_vec()).unwrap();
    let b = Benefit::default().matrix(&inst2).unwrap();
    assert!(close(b.benefit(0, 0), 8.0 - 0.5 * std::f64::consts::PI));
}

/// Every partial injective map robots → tasks over allowed pairs; the best by (roles
/// filled, total benefit).
fn brute_force(b: &BenefitMatrix, unq: Unqualified) -> (usize, f64) {
    fn rec(
        i: usize,
        b: &BenefitMatrix,
        unq: Unqualified,
        taken: &mut Vec<bool>,
        filled: usize,
        total: f64,
        best: &mut (usize, f64),
    ) {
        if i == b.robots() {
            if filled > best.0 || (filled == best.0 && total > best.1) {
                *best = (filled, total);
            }
            return;
        }
        rec(i + 1, b, unq, taken, filled, total, best);
        for j in 0..b.tasks() {
            if !taken[j] && unq.allows(b, i, j) {
                taken[j] = true;
                rec(
                    i + 1,
                    b,
                    unq,
                    taken,
                    filled + 1,
                    total + b.benefit(i, j),
                    best,
                );
                taken[j] = false;
            }
        }
    }
    let mut best = (0, f64::NEG_INFINITY);
    rec(0, b, unq, &mut vec![false; b.tasks()], 0, 0.0, &mut best);
    best
}

fn random_matrix(r: &mut rand_chacha::ChaCha8Rng, k: usize, m: usize) -> BenefitMatrix {
    let integer = r.random_bool(0.3);
    let mut benefit = Vec::new();
    let mut qualified = Vec::new();
    for _ in 0..k * m {
        let q = r.random_bool(0.5);
        let v = if integer {
            r.random_range(0..4) as f64
        } else {
            r.random::<f64>() * 10.0
        };
        qualified.push(q);
        benefit.push(if q { v } else { 0.0 });
    }
    BenefitMatrix::new(k, m, benefit, qualified).unwrap()
}

#[test]
fn exact_matches_brute_force_on_small_instances() {
    let mut r = rng(17);
    for _ in 0..600 {
        let (k, m) = (r.random_range(1..=5), r.random_range(1..=5));
        let b = random_matrix(&mut r, k, m);
        for unq in [Unqualified::Zero, Unqualified::Forbidden] {
            let a = solve::exact(&b, unq);
            a.check(&b).unwrap();
            let (filled, total) = brute_force(&b, unq);
            assert_eq!(a.filled(), filled, "{k} x {m} {unq:?}");
            assert!(
                close(a.total_benefit(&b), total),
                "{k} x {m} {unq:?}: {} vs {total}",
                a.total_benefit(&b)
            );
            if unq == Unqualified::Forbidden {
                assert_eq!(a.unqualified(&b), 0);
            } else {
                assert_eq!(a.filled(), k.min(m));
            }
            let g = solve::greedy(&b, unq);
            g.check(&b).unwrap();
            // Greedy never beats the optimum: fewer roles, or no more benefit.
            assert!(g.filled() < filled || g.total_benefit(&b) <= total + 1e-9);
        }
    }
}

#[test]
fn exact_matches_brute_force_on_generated_instances() {
    for seed in 0..40 {
        let (k, m) = (1 + seed as usize % 5, 1 + (seed as usize / 5) % 5);
        let inst = RoleGenerator::new(k, m).stages(2).generate(seed).unwrap();
        let b = Benefit::default().matrix(&inst).unwrap();
        for unq in [Unqualified::Zero, Unqualified::Forbidden] {
            let (filled, total) = brute_force(&b, unq);
            let a = solve::exact(&b, unq);
            assert_eq!(a.filled(), filled);
            assert!(close(a.total_benefit(&b), total));
        }
    }
}

#[test]
fn greedy_and_som_never_take_an_unqualified_robot_when_forbidden() {
    let som = RoleSom::new(KNeuronParams::default(), SomMask::Qualified).unwrap();
    let mut r = rng(5);
    for seed in 0..150u64 {
        let (k, m) = (r.random_range(1..=7), r.random_range(1..=10));
        let inst = RoleGenerator::new(k, m)
            .need_probability(0.8)
            .generate(seed)
            .unwrap();
        let b = Benefit::default().matrix(&inst).unwrap();
        let g = solve::greedy(&b, Unqualified::Forbidden);
        assert_eq!(g.unqualified(&b), 0);
        let params = KNeuronParams::default().with_seed(seed);
        let s = RoleSom::new(params, SomMask::Qualified)
            .unwrap()
            .solve(&inst, &b, Unqualified::Forbidden)
            .unwrap();
        s.assignment.check(&b).unwrap();
        assert_eq!(s.assignment.unqualified(&b), 0, "seed {seed}");
        // The masked SOM with zero-benefit pairs allowed still fills every role it can.
        let z = som.solve(&inst, &b, Unqualified::Zero).unwrap();
        assert_eq!(z.assignment.filled(), k.min(m));
        for (i, t) in s.trajectories.iter().enumerate() {
            assert_eq!(t[0], inst.robots()[i].position);
            if let Some(j) = s.assignment.task_of[i] {
                assert_eq!(*t.last().unwrap(), inst.tasks()[j].position);
            }
        }
    }
}

#[test]
fn generated_tasks_always_have_a_qualified_robot() {
    for seed in 0..50 {
        let inst = RoleGenerator::new(4, 8).stages(3).generate(seed).unwrap();
        for rule in [
            Qualification::default(),
            Qualification {
                compare: Compare::EveryAbility,
                ..Qualification::default()
            },
        ] {
            let b = Benefit {
                qualification: rule,
                reward: &TaskValue,
                cost: &TravelCost::default(),
            }
            .matrix(&inst)
            .unwrap();
            assert!(b.unqualifiable_tasks().is_empty());
        }
    }
}

#[test]
fn bad_input_gets_clear_errors() {
    let c = two_abilities();
    let err = RoleInstance::new(
        c.clone(),
        vec![robot(0.0, &[1.0, f64::NAN])],
        vec![task("a", 1.0, 1.0, &[&[0.1, 0.1]])],
    )
    .unwrap_err();
    assert!(matches!(
        err,
        AssignError::BadAbility { owner: "robot", index: 0, ability: 1, value } if value.is_nan()
    ));
    assert!(err
        .to_string()
        .contains("robot 0 has an invalid value NaN for ability 1"));
    let err = RoleInstance::new(
        c.clone(),
        vec![robot(0.0, &[1.0])],
        vec![task("a", 1.0, 1.0, &[&[0.1, 0.1]])],
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "robot 0 lists 1 ability values, but the ability set has 2"
    );
    let err = RoleInstance::new(
        c.clone(),
        vec![robot(0.0, &[1.0, 1.0])],
        vec![task("a", 1.0, 1.0, &[&[-0.1, 0.1]])],
    )
    .unwrap_err();
    assert!(matches!(err, AssignError::BadAbility { owner: "task", .. }));
    let err = RoleInstance::new(
        c.clone(),
        vec![robot(0.0, &[1.0, 1.0])],
        vec![task("a", 1.0, 1.0, &[])],
    )
    .unwrap_err();
    assert!(err.to_string().contains("at least one requirement row"));
    assert_eq!(
        RoleInstance::new(c.clone(), vec![], vec![task("a", 1.0, 1.0, &[&[0.0, 0.0]])])
            .unwrap_err(),
        AssignError::NoRobots
    );
    // No robot can ever take the goalkeeper: an error with forbidden pairs, none with zero.
    let inst = RoleInstance::new(
        c,
        vec![robot(0.0, &[0.5, 0.5])],
        vec![task("goalkeeper", 1.0, 9.0, &[&[0.9, 0.9]])],
    )
    .unwrap();
    let b = Benefit::default().matrix(&inst).unwrap();
    let names = |j: usize| inst.tasks()[j].name.clone();
    let err = Unqualified::Forbidden.check(&b, &names).unwrap_err();
    assert_eq!(
        err.to_string(),
        "no robot is qualified for task 0 (goalkeeper) and unqualified pairs are forbidden"
    );
    Unqualified::Zero.check(&b, &names).unwrap();
    // A reward that comes out NaN is named.
    let nan = |_: &RoleInstance, _: usize, _: usize| f64::NAN;
    let err = Benefit {
        qualification: Qualification::default(),
        reward: &nan,
        cost: &TravelCost::default(),
    }
    .matrix(&inst)
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the reward of robot 0 for task 0 is not finite: NaN"
    );
    assert!(BenefitMatrix::new(1, 1, vec![-1.0], vec![true]).is_err());
    assert!(BenefitMatrix::new(2, 1, vec![1.0], vec![true]).is_err());
}

#[test]
fn comparison_is_deterministic_and_exact_is_best() {
    let settings = CompareSettings::default();
    let instances = || (0..12u64).map(|s| RoleGenerator::new(5, 5).generate(s).map(|i| (s, i)));
    let a = compare("5 x 5", instances(), &Benefit::default(), &settings).unwrap();
    let b = compare("5 x 5", instances(), &Benefit::default(), &settings).unwrap();
    let strip = |c: &somkit_assign::roles::RoleComparison| -> Vec<(f64, f64, f64, Option<f64>)> {
        c.rows
            .iter()
            .map(|r| {
                (
                    r.benefit_ratio,
                    r.unqualified,
                    r.distance,
                    r.kept_after_breakdown,
                )
            })
            .collect()
    };
    assert_eq!(strip(&a), strip(&b));
    assert_eq!(a.instances, 12);
    let exact = &a.rows[0];
    assert_eq!(exact.method, RoleMethod::Exact);
    assert!(close(exact.benefit_ratio, 1.0));
    for row in &a.rows {
        assert!(row.benefit_ratio <= 1.0 + 1e-9, "{}", row.name);
        assert!(row.kept_after_breakdown.unwrap() <= 1.0 + 1e-9);
    }
    // The minimum-distance assignment has the least distance of all.
    let min_distance = a
        .rows
        .iter()
        .find(|r| r.method == RoleMethod::MinDistance)
        .unwrap();
    assert!(a
        .rows
        .iter()
        .all(|r| r.distance + 1e-9 >= min_distance.distance));
}

#[test]
fn soccer_roles_follow_the_phase() {
    let robots = [(0.3, 0.5), (0.6, 1.2), (1.0, 0.9), (0.2, 0.9), (1.4, 0.4)]
        .map(|(x, y)| (Point::new(x, y), 0.0));
    let benefit = Benefit {
        qualification: soccer::qualification(),
        reward: &TaskValue,
        cost: &TravelCost::default(),
    };
    for phase in [Phase::Attack, Phase::Defence] {
        let inst = soccer::instance(Point::new(1.5, 0.8), &robots, phase).unwrap();
        let b = benefit.matrix(&inst).unwrap();
        let a = solve::exact(&b, Unqualified::Forbidden);
        assert_eq!(a.filled(), 4);
        assert_eq!(a.unqualified(&b), 0);
        // In attack only the striker (0) and the winger (1) can attack; in defence the
        // all-rounder (4) can too.
        let attacker = a.robot_of(4)[0].unwrap();
        let allowed: &[usize] = match phase {
            Phase::Attack => &[0, 1],
            Phase::Defence => &[0, 1, 4],
        };
        assert!(allowed.contains(&attacker), "{phase:?}: {attacker}");
        assert!((0..5)
            .filter(|&i| b.qualified(i, 0))
            .eq(allowed.iter().copied()));
    }
    let (inst, _, _) = soccer::random_situation(3).unwrap();
    assert_eq!(inst.num_robots(), 5);
    assert_eq!(soccer::random_situation(3).unwrap().0, inst);
}

fn soccer_scenario(events: Vec<Event>) -> (Scenario, RoleInstance) {
    let robots = [(0.3, 0.5), (0.6, 1.2), (1.0, 0.9), (0.2, 0.9), (1.4, 0.4)]
        .map(|(x, y)| (Point::new(x, y), 0.0));
    let inst = soccer::instance(Point::new(1.5, 0.8), &robots, Phase::Attack).unwrap();
    let scenario = Scenario {
        name: "soccer roles".into(),
        description: String::new(),
        robots: robots.iter().map(|r| r.0).collect(),
        targets: inst.tasks().iter().map(|t| t.position).collect(),
        demands: None,
        speed: 0.02,
        max_steps: 1000,
        seed: 0,
        mode: RegimeChoice::Assignment,
        bounds: None,
        events,
    };
    (scenario, inst)
}

#[test]
fn roles_are_reassigned_when_a_robot_breaks_down_or_the_phase_changes() {
    let (s, inst) = soccer_scenario(vec![]);
    let mut p = RolePlanner::new(inst.clone(), RoleMethod::Exact)
        .qualification(soccer::qualification())
        .unqualified(Unqualified::Forbidden);
    let r = run(&s, &mut p, &RunOptions::default()).unwrap();
    assert!(r.status.is_completed());
    assert_eq!(p.history().len(), 1);
    let attacker = p.history()[0]
        .pairs
        .iter()
        .find(|&&(_, t)| t == 0)
        .unwrap()
        .0;

    // The attacker breaks down at step 2: the role goes to the other robot that can attack.
    let (s, _) = soccer_scenario(vec![Event::Breakdown {
        at: 2,
        robots: vec![attacker],
    }]);
    let mut p = RolePlanner::new(inst.clone(), RoleMethod::Exact)
        .qualification(soccer::qualification())
        .unqualified(Unqualified::Forbidden);
    let r = run(&s, &mut p, &RunOptions::default()).unwrap();
    assert!(r.status.is_completed(), "{:?}", r.status);
    assert_eq!(p.history().len(), 2);
    let second = p.history()[1]
        .pairs
        .iter()
        .find(|&&(_, t)| t == 0)
        .unwrap()
        .0;
    assert!(second != attacker && second <= 1);
    assert_eq!(p.history()[1].unqualified, 0);

    // Possession changes at step 3: every role enters the defence stage and is re-planned.
    let events = (0..4)
        .map(|t| Event::Stage {
            at: 3,
            target: t,
            stage: Phase::Defence.stage(),
        })
        .collect();
    let (s, _) = soccer_scenario(events);
    let mut p =
        RolePlanner::new(inst.clone(), RoleMethod::Greedy).qualification(soccer::qualification());
    let r = run(&s, &mut p, &RunOptions::default()).unwrap();
    assert!(r.status.is_completed());
    assert_eq!(p.history().len(), 2);
    assert_eq!(p.history()[1].stages, vec![1, 1, 1, 1]);
    assert_eq!(p.instance().stage(0), 1);

    // The only robot that can kick breaks down: with forbidden pairs its role cannot be
    // taken, and the run says so.
    let c = two_abilities();
    let inst = RoleInstance::new(
        c,
        vec![
            robot(0.0, &[1.0, 0.5]),
            robot(0.5, &[0.0, 0.5]),
            robot(1.0, &[0.0, 0.5]),
        ],
        vec![
            task("attacker", 3.0, 10.0, &[&[0.5, 0.0]]),
            task("runner", 2.0, 5.0, &[&[0.0, 0.1]]),
        ],
    )
    .unwrap();
    let s = Scenario {
        robots: inst.robots().iter().map(|r| r.position).collect(),
        targets: inst.tasks().iter().map(|t| t.position).collect(),
        events: vec![Event::Breakdown {
            at: 1,
            robots: vec![0],
        }],
        ..soccer_scenario(vec![]).0
    };
    let mut p =
        RolePlanner::new(inst.clone(), RoleMethod::Exact).unqualified(Unqualified::Forbidden);
    let err = run(&s, &mut p, &RunOptions::default()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "no robot is qualified for task 0 (attacker) and unqualified pairs are forbidden"
    );
    // With zero-benefit pairs allowed an unqualified robot takes the role.
    let mut p = RolePlanner::new(inst, RoleMethod::Exact);
    let r = run(&s, &mut p, &RunOptions::default()).unwrap();
    assert!(r.status.is_completed());
    assert_eq!(p.history()[1].unqualified, 1);
}

#[test]
fn a_stage_event_must_name_a_target() {
    let (mut s, _) = soccer_scenario(vec![Event::Stage {
        at: 1,
        target: 9,
        stage: 1,
    }]);
    assert!(matches!(
        s.check().unwrap_err(),
        AssignError::UnknownIndex { .. }
    ));
    s.events.clear();
    let json = r#"{"robots": [[0, 0]], "targets": [[1, 0]], "speed": 0.1,
                   "events": [{"type": "stage", "at": 2, "target": 0, "stage": 1}]}"#;
    let s = Scenario::from_json(json).unwrap();
    assert_eq!(
        s.events[0],
        Event::Stage {
            at: 2,
            target: 0,
            stage: 1
        }
    );
}

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_forage::fuzzy::{u1, u2, u3, u4, FuzzyParams, PullRule};
use somkit_forage::ga::GaOutput;
use somkit_forage::policy::{reference_fitness, Genetic, GeneticParams};
use somkit_forage::{
    run, Cell, Dir8, Districts, Observation, Policy, Result, RunOptions, Scenario,
};

use crate::common::scenario;

proptest! {
    #[test]
    fn u2_lies_in_the_unit_interval(codes in prop::collection::vec(0u8..8, 2..8), circular in any::<bool>()) {
        let v = u2(&codes, circular);
        prop_assert!((0.0..=1.0).contains(&v));
        let same = vec![codes[0]; codes.len()];
        prop_assert_eq!(u2(&same, circular), 0.0);
    }

    #[test]
    fn u3_lies_between_1_and_the_smaller_of_n_and_n_d(districts in prop::collection::vec(0usize..4, 1..10)) {
        let v = u3(&districts, 4);
        let n = districts.len() as f64;
        prop_assert!(v >= 1.0 && v <= n.min(4.0) + 1e-12);
    }

    #[test]
    fn u1_is_a_membership_grade(delta in 0.0f64..1.0, c in 0.0f64..1.0, s in 0.0f64..0.5) {
        let v = u1(delta, c, s, 3, false);
        prop_assert!(v > 0.0 || s > 0.0);
        prop_assert!(v <= 1.0);
    }
}

#[test]
fn the_fuzzy_guards_of_r10_hold() {
    assert_eq!(u1(0.3, 0.1, 0.0, 3, false), 1.0, "sigma 0");
    assert_eq!(u1(0.3, 0.1, 0.05, 1, false), 1.0, "one robot");
    assert_eq!(u1(0.3, 0.1, 0.05, 3, true), 1.0, "F3 above the centre");
    assert_eq!(u2(&[5], false), 1.0, "one robot");
    assert_eq!(u2(&[0, 7], false), 1.0);
    assert_eq!(u2(&[0, 7], true), 0.25, "F1: 0 and 7 are neighbours");
    assert_eq!(u3(&[0, 0, 0], 4), 1.0);
    assert_eq!(u3(&[0, 0, 1], 4), 1.5);
    assert_eq!(u3(&[0, 1, 2], 4), 3.0);
    assert_eq!(u4([0.2, 0.3]), 1.0, "a sum below 1 counts as 1");
    assert_eq!(u4([2.0, 3.0]), 0.2);
}

/// Runs a genetic planner and, at every step, checks its fitness tables against the
/// equations for random chromosomes and, for PCGA, its choice against brute force.
struct Checked {
    inner: Genetic,
    targets: Vec<Cell>,
    rng: ChaCha8Rng,
    steps: usize,
    brute_force_matches: usize,
}

impl Policy for Checked {
    fn name(&self) -> String {
        self.inner.name()
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        let moves = self.inner.moves(obs)?;
        let open: Vec<Cell> = (0..self.targets.len())
            .filter(|&j| !obs.is_found(j))
            .map(|j| self.targets[j])
            .collect();
        let params = self.inner.params().clone();
        let memory = self.inner.memory_centre_width();
        let working = obs.working();
        let rho = (1u64 << (3 * working.len())) - 1;
        for _ in 0..20 {
            let code = self.rng.random_range(0..=rho);
            let fast = self.inner.fitness(obs, code);
            let slow = reference_fitness(&params, obs, &open, memory, code);
            assert!(
                (fast - slow).abs() < 1e-9 * slow.abs().max(1.0),
                "{fast} vs {slow}"
            );
        }
        if params.fuzzy.is_none() && working.len() <= 3 {
            let chosen: u64 = working
                .iter()
                .enumerate()
                .map(|(g, &i)| u64::from(moves[i].unwrap().code()) << (3 * g))
                .sum();
            let best = (0..=rho)
                .map(|c| reference_fitness(&params, obs, &open, memory, c))
                .fold(f64::NEG_INFINITY, f64::max);
            let got = reference_fitness(&params, obs, &open, memory, chosen);
            if (got - best).abs() < 1e-9 {
                self.brute_force_matches += 1;
            }
        }
        self.steps += 1;
        Ok(moves)
    }
}

fn fig5() -> Scenario {
    scenario(include_str!(
        "../../../data/forage/fig5_random_locations.json"
    ))
}

fn checked(params: GeneticParams, s: &Scenario) -> Checked {
    Checked {
        inner: Genetic::new(params, 3).unwrap(),
        targets: s.targets().to_vec(),
        rng: ChaCha8Rng::seed_from_u64(9),
        steps: 0,
        brute_force_matches: 0,
    }
}

#[test]
fn fcga_fitness_tables_match_the_equations_with_every_flag() {
    let s = fig5();
    for flags in 0..48u32 {
        let mut p = GeneticParams::fcga();
        let f = p.fuzzy.as_mut().unwrap();
        if flags >= 24 {
            f.field_floor = 2.0;
            f.min_width = 0.02;
            f.districts = Some(Districts::new(3, 2).unwrap());
        }
        f.circular_u2 = flags & 1 != 0;
        f.penalty_outside = flags & 2 != 0;
        f.one_sided_u1 = flags & 4 != 0;
        f.pull = [
            PullRule::Always,
            PullRule::CandidateTogether,
            PullRule::TeamTogether,
        ][(flags % 24 / 8) as usize];
        p.ga.generations = 5;
        let mut policy = checked(p, &s);
        let s = s.clone().with_max_steps(30).unwrap();
        run(&s, &mut policy, &RunOptions::default()).unwrap();
        assert!(policy.steps > 0);
    }
}

#[test]
fn pcga_with_best_ever_output_picks_the_brute_force_optimum() {
    let s = fig5();
    let mut p = GeneticParams::pcga();
    p.ga.output = GaOutput::BestEver;
    let mut policy = checked(p, &s);
    run(
        &s.with_max_steps(60).unwrap(),
        &mut policy,
        &RunOptions::default(),
    )
    .unwrap();
    assert!(policy.steps >= 10);
    assert!(
        policy.brute_force_matches * 100 >= policy.steps * 95,
        "{} of {} steps at the optimum",
        policy.brute_force_matches,
        policy.steps
    );
}

#[test]
fn fcga_records_its_terms_and_counts_chaos() {
    let s = fig5().with_max_steps(20).unwrap();
    let p = GeneticParams {
        record_terms: true,
        ..GeneticParams::fcga()
    };
    let r = run(&s, &mut Genetic::new(p, 1).unwrap(), &RunOptions::default()).unwrap();
    assert_eq!(r.diagnostics.fuzzy.len(), r.outcome.steps());
    assert_eq!(
        r.diagnostics.chaos_per_step.iter().sum::<usize>(),
        r.diagnostics.chaos_events
    );
    assert_eq!(r.diagnostics.ga_runs, r.outcome.steps());
    for t in &r.diagnostics.fuzzy {
        assert!((0.0..=1.0).contains(&t.u2) && (1.0..=3.0).contains(&t.u3));
    }
    assert!(r.diagnostics.chaos_events > 0);
}

/// Compares, at every step, FCGA's fitness with the centre pull on every chromosome and
/// with F4 read on the team.
struct PullProbe {
    always: Genetic,
    team: Genetic,
    together_steps: usize,
    split_steps: usize,
}

impl Policy for PullProbe {
    fn name(&self) -> String {
        "probe".into()
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        let (ws, districts) = (obs.workspace(), obs.districts());
        let robots = obs.robots();
        let together = robots
            .iter()
            .all(|&c| districts.of(&ws, c) == districts.of(&ws, robots[0]));
        for code in [0u64, 7, 100, 311, 511] {
            let cells: Vec<Cell> = (0..robots.len())
                .map(|g| robots[g].step(Dir8::from_code(code >> (3 * g))))
                .collect();
            let pull =
                robots.len() as f64 * 100.0 * u4(cells.iter().map(|c| c.distance_to(ws.centre())));
            let (a, t) = (self.always.fitness(obs, code), self.team.fitness(obs, code));
            let expected = if together { a } else { a - pull };
            assert!(
                (t - expected).abs() < 1e-9,
                "step {}: {t} vs {expected}",
                obs.step()
            );
        }
        if together {
            self.together_steps += 1;
        } else {
            self.split_steps += 1;
        }
        let moves = self.always.moves(obs)?;
        self.team.moves(obs)?;
        Ok(moves)
    }
}

#[test]
fn f4_on_the_team_adds_the_centre_pull_only_while_the_robots_share_a_district() {
    let s = scenario(
        r#"{"robots": [[0, 0], [0, 0], [1, 0]], "targets": [[18, 28], [3, 25]], "max_steps": 40}"#,
    );
    let mut team = GeneticParams::fcga();
    team.fuzzy.as_mut().unwrap().pull = PullRule::TeamTogether;
    let mut probe = PullProbe {
        always: Genetic::new(GeneticParams::fcga(), 5).unwrap(),
        team: Genetic::new(team, 5).unwrap(),
        together_steps: 0,
        split_steps: 0,
    };
    run(&s, &mut probe, &RunOptions::default()).unwrap();
    assert!(probe.together_steps > 0 && probe.split_steps > 0);
}

/// Records, at the first step, the fitness of every chromosome under two planners.
struct FloorProbe {
    plain: Genetic,
    floored: Genetic,
    seen: Option<(Vec<f64>, Vec<f64>)>,
}

impl Policy for FloorProbe {
    fn name(&self) -> String {
        "floor probe".into()
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        if self.seen.is_none() {
            let all = |g: &Genetic| (0..512u64).map(|c| g.fitness(obs, c)).collect();
            self.seen = Some((all(&self.plain), all(&self.floored)));
        }
        self.plain.moves(obs)
    }
}

#[test]
fn a_field_floor_lets_the_fuzzy_terms_rank_moves_where_nothing_is_sensed() {
    // A split team (three districts) far from the only target: nothing is sensed.
    let s = scenario(
        r#"{"robots": [[2, 2], [18, 28], [2, 28]], "targets": [[18, 2]], "max_steps": 1}"#,
    );
    let mut plain = GeneticParams::fcga();
    plain.fuzzy.as_mut().unwrap().pull = PullRule::TeamTogether;
    let mut floored = plain.clone();
    floored.fuzzy.as_mut().unwrap().field_floor = 2.0;
    let mut probe = FloorProbe {
        plain: Genetic::new(plain, 1).unwrap(),
        floored: Genetic::new(floored, 1).unwrap(),
        seen: None,
    };
    run(&s, &mut probe, &RunOptions::default()).unwrap();
    let (plain, floored) = probe.seen.unwrap();
    // Eq. (18) as written: every move of a split team that senses nothing scores 0 ...
    assert!(plain.iter().all(|&v| v == 0.0), "{plain:?}");
    // ... with the floor, u1·u2·u3 rank them: all robots one way (u2 = 0) scores nothing,
    // spread directions score more.
    let (lo, hi) = floored
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    assert!(hi > 0.0 && lo < hi, "{lo} {hi}");
    let same_way = 0o222; // every robot north: u2 = 0
    assert_eq!(floored[same_way], 0.0);
}

#[test]
fn the_least_width_of_u1_applies_only_once_the_memory_holds_information() {
    let mut f = FuzzyParams::default();
    assert_eq!(f.width(1e-3), 1e-3, "eq. 13 as written");
    f.min_width = 0.02;
    assert_eq!(f.width(0.0), 0.0, "R10: no information yet, u1 = 1");
    assert_eq!(f.width(1e-3), 0.02);
    assert_eq!(f.width(0.05), 0.05);
    f.sigma_guard = 0.01;
    assert_eq!(f.width(5e-3), 0.0, "below the guard, u1 = 1");
    assert_eq!(u1(0.1, 0.3, f.width(5e-3), 3, false), 1.0);
    assert_eq!(f.width(0.05), 0.05);
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let mut g = FuzzyParams {
            min_width: bad,
            ..FuzzyParams::default()
        };
        assert!(g.check().is_err(), "min_width {bad}");
        g.min_width = 0.0;
        g.field_floor = bad;
        assert!(g.check().is_err(), "field_floor {bad}");
        g.field_floor = 0.0;
        g.sigma_guard = bad;
        assert!(g.check().is_err(), "sigma_guard {bad}");
    }
}

#[test]
fn fcgas_own_districts_decide_u3_and_are_checked() {
    // Robots at (2, 2), (8, 8) and (2, 12) share one 2 x 2 quarter (u3 = 1 if they stay)
    // but stand in two of the six 10 x 10 squares of a 3 x 2 split (u3 = 1.5).
    let s =
        scenario(r#"{"robots": [[2, 2], [8, 8], [2, 12]], "targets": [[18, 28]], "max_steps": 1}"#);
    let mut quarters = GeneticParams::fcga();
    quarters.fuzzy.as_mut().unwrap().field_floor = 2.0;
    let mut squares = quarters.clone();
    squares.fuzzy.as_mut().unwrap().districts = Some(Districts::new(3, 2).unwrap());
    let mut probe = FloorProbe {
        plain: Genetic::new(quarters, 1).unwrap(),
        floored: Genetic::new(squares, 1).unwrap(),
        seen: None,
    };
    run(&s, &mut probe, &RunOptions::default()).unwrap();
    let (quarters, squares) = probe.seen.unwrap();
    // East, north-east, north: the cells stay in their districts under both splits.
    let code = 0o210;
    assert!(
        squares[code] > quarters[code],
        "{} {}",
        squares[code],
        quarters[code]
    );
    let bad = FuzzyParams {
        districts: Some(Districts { rows: 0, cols: 2 }),
        ..FuzzyParams::default()
    };
    assert!(bad.check().is_err());
}

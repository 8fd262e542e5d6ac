//! The simulator against its slow reference (tests/reference.rs): the same outcome, the
//! same state at the trigger and the same ball and defender positions at every step, bit
//! for bit.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use somkit_soccer::sim::{shoot, trial_rng, wrap, Shot, Trial, P2};
use somkit_soccer::{RandomShot, RotationDraw, Shooter, SimParams, WidestGap};

use crate::reference;

fn bits(points: &[P2]) -> Vec<(u64, u64)> {
    points
        .iter()
        .map(|q| (q.x.to_bits(), q.y.to_bits()))
        .collect()
}

fn same(a: &Shot, b: &Shot) -> bool {
    a.outcome == b.outcome
        && bits(&a.defenders_at_trigger) == bits(&b.defenders_at_trigger)
        && bits(&a.ball_path) == bits(&b.ball_path)
        && (0..2).all(|d| bits(&a.defender_paths[d]) == bits(&b.defender_paths[d]))
}

/// Plays `n` trials of `seed` at `heading(trial, rng)` both ways, recording every step.
fn check(p: &SimParams, n: u64, seed: u64, heading: impl Fn(&Trial, &mut ChaCha8Rng) -> f64) {
    for i in 0..n {
        let trial = Trial::nth(p, seed, i);
        let h = heading(&trial, &mut trial_rng(seed, i, 1));
        let fast = shoot(p, &trial, h, 1);
        let slow = reference::shoot_reference(p, &trial, h, 1);
        assert!(
            same(&fast, &slow),
            "trial {i} of seed {seed}: {fast:?} vs {slow:?}"
        );
        assert_eq!(shoot(p, &trial, h, 0).outcome, slow.outcome, "trial {i}");
    }
}

#[test]
fn wrap_is_rem_euclid_bit_for_bit() {
    use std::f64::consts::{PI, TAU};
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut values = vec![
        0.0,
        -0.0,
        PI,
        -PI,
        TAU,
        -TAU,
        3.0 * PI,
        -3.0 * PI,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        1e300,
        -1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    for v in [PI, TAU] {
        values.extend([v.next_up(), v.next_down(), -v.next_up(), -v.next_down()]);
    }
    values.extend((0..20_000).map(|_| rng.random_range(-20.0..20.0)));
    for v in values {
        assert_eq!(wrap(v).to_bits(), reference::wrap(v).to_bits(), "{v:e}");
    }
}

#[test]
fn shots_match_the_reference_at_every_step() {
    let p = SimParams::default();
    check(&p, 400, 1, |t, rng| RandomShot.aim(&p, &t.situation, rng));
    check(&p, 100, 2, |t, rng| WidestGap.aim(&p, &t.situation, rng));
    // Any heading: shots that miss, leave the field or roll away from the goal.
    check(&p, 100, 3, |_, rng| rng.random_range(-4.0..4.0));
}

#[test]
fn shots_match_the_reference_with_other_parameters() {
    let base = SimParams::default();
    let variants = [
        SimParams {
            defender_speed: 2.0,
            ..base.clone()
        },
        SimParams {
            defender_speed: 1e-9,
            ..base.clone()
        },
        SimParams {
            ball_deceleration: 0.0,
            rotation_draw: RotationDraw::Shared,
            ..base.clone()
        },
        SimParams {
            ball_speed: 0.5,
            ball_deceleration: 1.0,
            defender_turn_rate: 0.5,
            ..base.clone()
        },
        SimParams {
            robot_size: 0.3,
            trigger_distance: 2.0,
            dt: 0.01,
            ..base.clone()
        },
    ];
    for (k, p) in variants.iter().enumerate() {
        check(p, 60, 10 + k as u64, |t, rng| {
            RandomShot.aim(p, &t.situation, rng)
        });
    }
}

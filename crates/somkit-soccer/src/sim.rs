//! One shot: the trial layout, the ball, and defenders that face the ball and intercept.
//!
//! A [`Situation`] is the ball (where the attacker kicks from) and two defenders placed
//! between it and the goal, each facing the ball. A [`Trial`] adds the random rotation A
//! of each defender. [`shoot`] then plays the paper's steps 2–4 for a shot heading:
//! 1. the ball rolls in a straight line at the kick speed, slowing down linearly;
//! 2. while it is farther than the trigger distance from the goal centre the defenders
//!    only turn to face it (at their turn rate);
//! 3. once it is within, each defender's heading jumps by its A and it starts to
//!    intercept: it aims at the first point of the ball's (known) path that it can reach
//!    no later than the ball (turning at its turn rate, then running at its top speed),
//!    and drives there as a differential-drive robot: it turns towards the aim point at
//!    most at its turn rate and moves forward at top speed times the cosine of its
//!    heading error (not at all when that is negative);
//! 4. the shot scores when the ball's centre crosses the goal line inside the mouth; it
//!    fails when a defender's centre comes within half a robot side plus the ball radius
//!    of the ball's, or the ball leaves the field, or stops.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::params::{RotationDraw, SimParams};

mod motion;

use motion::{drive, intercept_point, turn_towards, within, Ball};

/// A point or vector of the field, metres.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct P2 {
    /// x (into the field).
    pub x: f64,
    /// y (along the goal line).
    pub y: f64,
}

impl P2 {
    /// A point.
    pub const fn new(x: f64, y: f64) -> Self {
        P2 { x, y }
    }

    /// Distance to `o`.
    pub fn distance(self, o: P2) -> f64 {
        (self.x - o.x).hypot(self.y - o.y)
    }

    /// The direction of `o` seen from here, rad.
    pub fn bearing(self, o: P2) -> f64 {
        (o.y - self.y).atan2(o.x - self.x)
    }

    /// The point `len` along `heading`.
    pub fn step(self, heading: f64, len: f64) -> P2 {
        P2::new(self.x + len * heading.cos(), self.y + len * heading.sin())
    }
}

/// The angle wrapped to (−π, π]: `a.rem_euclid(2π)`, then minus 2π above π.
///
/// Within ±2π the remainder is `a` itself (it is exact), so the division is skipped there;
/// the value is the same, bit for bit.
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = if a.abs() < TAU { a } else { a % TAU };
    let mut x = if r < 0.0 { r + TAU } else { r };
    if x > PI {
        x -= TAU;
    }
    x
}

/// The goal centre, the origin.
pub const GOAL_CENTRE: P2 = P2::new(0.0, 0.0);

/// The ball before the kick and the two defenders, facing it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Situation {
    /// The ball (the attacker's kick point).
    pub ball: P2,
    /// The defenders' positions.
    pub defenders: [P2; 2],
}

impl Situation {
    /// A random situation (see [`SimParams`] for the ranges).
    pub fn random(p: &SimParams, rng: &mut ChaCha8Rng) -> Self {
        let r = rng.random_range(p.attacker_distance.0..=p.attacker_distance.1);
        let bearing = rng.random_range(-p.attacker_bearing..=p.attacker_bearing);
        let ball = P2::new(r * bearing.cos(), r * bearing.sin());
        let across = ball.bearing(GOAL_CENTRE) + std::f64::consts::FRAC_PI_2;
        let edge = p.field_width / 2.0;
        let defenders = std::array::from_fn(|_| {
            let f = rng.random_range(p.defender_fraction.0..=p.defender_fraction.1);
            let off = rng.random_range(-p.defender_lateral..=p.defender_lateral);
            let on_line = P2::new(ball.x * (1.0 - f), ball.y * (1.0 - f));
            let d = on_line.step(across, off);
            P2::new(d.x.max(0.0), d.y.clamp(-edge, edge))
        });
        Situation { ball, defenders }
    }

    /// The headings from the ball to the two posts, ordered so that the mouth is swept
    /// counter-clockwise from the first to the second (by less than π).
    pub fn post_headings(&self, p: &SimParams) -> (f64, f64) {
        let half = p.goal_half_width();
        let a = self.ball.bearing(P2::new(0.0, half));
        let b = self.ball.bearing(P2::new(0.0, -half));
        if wrap(b - a) >= 0.0 {
            (a, b)
        } else {
            (b, a)
        }
    }
}

/// A situation and the defenders' random rotations A.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Trial {
    /// The layout.
    pub situation: Situation,
    /// A of each defender, rad.
    pub rotation: [f64; 2],
}

impl Trial {
    /// A random trial.
    pub fn random(p: &SimParams, rng: &mut ChaCha8Rng) -> Self {
        let situation = Situation::random(p, rng);
        let mut draw = || rng.random_range(-p.rotation_max..=p.rotation_max);
        let rotation = match p.rotation_draw {
            RotationDraw::Each => [draw(), draw()],
            RotationDraw::Shared => {
                let a = draw();
                [a, a]
            }
        };
        Trial {
            situation,
            rotation,
        }
    }

    /// Trial `index` of the run seeded by `seed` (independent of every other trial, so
    /// runs split over threads give the same trials).
    pub fn nth(p: &SimParams, seed: u64, index: u64) -> Self {
        Trial::random(p, &mut trial_rng(seed, index, 0))
    }
}

/// The generator of stream `stream` of trial `index` of a run.
pub fn trial_rng(seed: u64, index: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index.wrapping_mul(4).wrapping_add(stream));
    rng
}

/// How a shot ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The ball entered the goal.
    Goal,
    /// A defender stopped it.
    Blocked {
        /// Which.
        defender: usize,
    },
    /// It crossed the goal line outside the mouth or left the field.
    Missed,
    /// It stopped on the field.
    Stopped,
}

impl Outcome {
    /// Whether it scored.
    pub fn is_goal(self) -> bool {
        self == Outcome::Goal
    }
}

/// What happened during a shot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Shot {
    /// The end.
    pub outcome: Outcome,
    /// The defenders' positions when the ball reached the trigger distance (their start if
    /// it never did).
    pub defenders_at_trigger: [P2; 2],
    /// Ball positions every `record_every` steps (and the last), when asked for.
    pub ball_path: Vec<P2>,
    /// Defender positions at the same steps.
    pub defender_paths: [Vec<P2>; 2],
}

/// Time between two updates of a defender's aim point, in steps.
const AIM_EVERY: usize = 5;

/// Plays a shot at `heading` (rad, field frame: the direction the ball rolls in).
///
/// With `record_every` > 0 the paths are kept every that many steps.
pub fn shoot(p: &SimParams, trial: &Trial, heading: f64, record_every: usize) -> Shot {
    let s = &trial.situation;
    let mut ball = Ball::kick(s.ball, heading, p);
    let mut pos = s.defenders;
    let mut head = [
        s.defenders[0].bearing(s.ball),
        s.defenders[1].bearing(s.ball),
    ];
    let mut aim = pos;
    let mut triggered = false;
    let mut at_trigger = pos;
    let mut ball_path = Vec::new();
    let mut defender_paths = [Vec::new(), Vec::new()];
    let contact = p.contact_distance();
    let turn_step = p.defender_turn_rate * p.dt;
    let mut step = 0usize;
    let outcome = loop {
        if record_every > 0 && step.is_multiple_of(record_every) {
            ball_path.push(ball.position);
            defender_paths[0].push(pos[0]);
            defender_paths[1].push(pos[1]);
        }
        if let Some(d) = (0..2).find(|&d| within(pos[d], ball.position, contact)) {
            break Outcome::Blocked { defender: d };
        }
        if let Some(end) = ball.end(p) {
            break end;
        }
        if !triggered && within(ball.position, GOAL_CENTRE, p.trigger_distance) {
            triggered = true;
            at_trigger = pos;
            for (h, a) in head.iter_mut().zip(trial.rotation) {
                *h = wrap(*h + a);
            }
        }
        for d in 0..2 {
            if triggered {
                if step.is_multiple_of(AIM_EVERY) {
                    aim[d] = intercept_point(p, &ball, pos[d], head[d]);
                }
                drive(p, &mut pos[d], &mut head[d], aim[d], turn_step);
            } else {
                turn_towards(&mut head[d], pos[d].bearing(ball.position), turn_step);
            }
        }
        ball.advance(p.dt, p);
        step += 1;
    };
    if record_every > 0 {
        ball_path.push(ball.position);
        defender_paths[0].push(pos[0]);
        defender_paths[1].push(pos[1]);
    }
    Shot {
        outcome,
        defenders_at_trigger: at_trigger,
        ball_path,
        defender_paths,
    }
}

//! The rolling ball and the defenders' motion.
//!
//! The costly functions are called only where their result matters: the ball's direction
//! (`cos`, `sin`) once per shot, and `hypot` and `atan2` only where a cheap bound on the
//! squared distance cannot settle the comparison they feed. Every value and every decision
//! is the same, bit for bit, as computing each one directly (the crate's tests play shots
//! against that direct reference).

use super::{wrap, Outcome, P2};
use crate::params::SimParams;

/// Spacing of the candidate aim points along the ball's path, s.
const AIM_SPACING: f64 = 0.01;

/// Relative margin of the cheap distance bounds, far above the rounding of `hypot` and of
/// a sum of squares (a few units in 1e-16).
const MARGIN: f64 = 1e-9;

/// Squares between these are normal numbers, far from underflow and overflow, so the
/// bounds hold.
const SQUARE_RANGE: (f64, f64) = (1e-200, 1e200);

/// The rolling ball.
#[derive(Debug, Clone, Copy)]
pub(super) struct Ball {
    /// Where it is.
    pub(super) position: P2,
    /// (cos, sin) of its heading: it rolls in a straight line.
    direction: (f64, f64),
    /// Its speed, m/s.
    speed: f64,
}

impl Ball {
    /// The ball kicked from `from` along `heading` at the kick speed.
    pub(super) fn kick(from: P2, heading: f64, p: &SimParams) -> Self {
        Ball {
            position: from,
            direction: (heading.cos(), heading.sin()),
            speed: p.ball_speed,
        }
    }

    /// `len` further along its path (what `position.step(heading, len)` gives).
    fn along(&self, len: f64) -> P2 {
        P2::new(
            self.position.x + len * self.direction.0,
            self.position.y + len * self.direction.1,
        )
    }

    /// Rolls for `dt` seconds, slowing down linearly.
    pub(super) fn advance(&mut self, dt: f64, p: &SimParams) {
        let slower = (self.speed - p.ball_deceleration * dt).max(0.0);
        let len = (self.speed + slower) / 2.0 * dt;
        self.position = self.along(len);
        self.speed = slower;
    }

    /// Where the ball will be after `t` seconds.
    fn after(&self, t: f64, p: &SimParams) -> P2 {
        let t = if p.ball_deceleration > 0.0 {
            t.min(self.speed / p.ball_deceleration)
        } else {
            t
        };
        let len = self.speed * t - p.ball_deceleration * t * t / 2.0;
        self.along(len)
    }

    /// How the shot ends now, if it does.
    pub(super) fn end(&self, p: &SimParams) -> Option<Outcome> {
        let b = self.position;
        if b.x <= 0.0 {
            return Some(if b.y.abs() < p.goal_half_width() {
                Outcome::Goal
            } else {
                Outcome::Missed
            });
        }
        if b.y.abs() > p.field_width / 2.0 || b.x > p.field_length {
            return Some(Outcome::Missed);
        }
        (self.speed <= 0.0).then_some(Outcome::Stopped)
    }
}

/// A distance known by its components and their squared sum, with `hypot` computed only
/// when a comparison needs it.
#[derive(Debug, Clone, Copy)]
struct Gap {
    dx: f64,
    dy: f64,
    squared: f64,
}

impl Gap {
    /// From `b` to `a`, as `a.distance(b)` takes it.
    fn new(a: P2, b: P2) -> Self {
        let (dx, dy) = (a.x - b.x, a.y - b.y);
        Gap {
            dx,
            dy,
            squared: dx * dx + dy * dy,
        }
    }

    /// `a.distance(b)`.
    fn exact(self) -> f64 {
        self.dx.hypot(self.dy)
    }

    /// Whether the distance surely exceeds `r` (its square is beyond a relative
    /// [`MARGIN`] of r²), whatever the rounding of `hypot`.
    fn surely_beyond(self, r: f64) -> bool {
        let r2 = r * r;
        r2 > SQUARE_RANGE.0 && r2 < SQUARE_RANGE.1 && self.squared > r2 * (1.0 + MARGIN)
    }

    /// Whether the distance is surely below `r`.
    fn surely_below(self, r: f64) -> bool {
        let r2 = r * r;
        r2 > SQUARE_RANGE.0 && r2 < SQUARE_RANGE.1 && self.squared < r2 * (1.0 - MARGIN)
    }
}

/// `a.distance(b) <= r`, with `hypot` only when the squared distance lies within a
/// relative [`MARGIN`] of r².
pub(super) fn within(a: P2, b: P2, r: f64) -> bool {
    let gap = Gap::new(a, b);
    if gap.surely_beyond(r) {
        return false;
    }
    gap.surely_below(r) || gap.exact() <= r
}

/// False only when a defender at `at` surely cannot cover the distance to `b`, less
/// `contact`, within `t` seconds at `speed` (its running time alone then exceeds `t`,
/// whatever the rounding), so that the exact test can be skipped.
fn may_reach(at: P2, b: P2, t: f64, contact: f64, speed: f64) -> bool {
    let r = (contact + t * speed) * (1.0 + MARGIN);
    let r2 = r * r;
    if !(r2 > SQUARE_RANGE.0 && r2 < SQUARE_RANGE.1) {
        return true;
    }
    let (dx, dy) = (b.x - at.x, b.y - at.y);
    let d2 = dx * dx + dy * dy;
    d2 <= r2 || d2.is_nan()
}

/// The first point of the ball's path the defender reaches no later than the ball; the
/// last point before the goal line when there is none.
pub(super) fn intercept_point(p: &SimParams, ball: &Ball, at: P2, heading: f64) -> P2 {
    let contact = p.contact_distance();
    let edge = p.field_width / 2.0;
    let mut last = ball.position;
    let mut t = AIM_SPACING;
    while t < 5.0 {
        let b = ball.after(t, p);
        if b.x <= 0.0 || b.y.abs() > edge {
            break;
        }
        if may_reach(at, b, t, contact, p.defender_speed) {
            let turn = wrap(at.bearing(b) - heading).abs() / p.defender_turn_rate;
            let run = (at.distance(b) - contact).max(0.0) / p.defender_speed;
            if turn + run <= t {
                return b;
            }
        }
        if b == last {
            break;
        }
        last = b;
        t += AIM_SPACING;
    }
    last
}

/// Turns `heading` towards `want` by at most `max`.
pub(super) fn turn_towards(heading: &mut f64, want: f64, max: f64) {
    let e = wrap(want - *heading);
    *heading = wrap(*heading + e.clamp(-max, max));
}

/// One step of a differential-drive defender towards `aim`: it turns by at most
/// `turn_step` and moves forward at top speed times the cosine of its heading error.
///
/// The distance to the aim takes a `hypot` only when it is close to 1e-9 (the defender is
/// there) or to the step's length (the step ends on the aim).
pub(super) fn drive(p: &SimParams, pos: &mut P2, heading: &mut f64, aim: P2, turn_step: f64) {
    let gap = Gap::new(*pos, aim);
    if !gap.surely_beyond(1e-9) && gap.exact() < 1e-9 {
        return;
    }
    let want = pos.bearing(aim);
    turn_towards(heading, want, turn_step);
    let speed = p.defender_speed * wrap(want - *heading).cos().max(0.0);
    let step = speed * p.dt;
    let len = if gap.surely_beyond(step) {
        step
    } else {
        step.min(gap.exact())
    };
    *pos = pos.step(*heading, len);
}

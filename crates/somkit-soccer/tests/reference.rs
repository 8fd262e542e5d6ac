//! The simulator as it was first written (one `hypot`/`atan2` per candidate aim point,
//! the ball's `cos`/`sin` at every step): the slow reference the fast [`shoot`] must match
//! bit for bit.

use somkit_soccer::sim::{Outcome, Shot, Trial, GOAL_CENTRE, P2};
use somkit_soccer::SimParams;

/// The angle wrapped to (−π, π] by `rem_euclid`.
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    let mut x = a.rem_euclid(2.0 * PI);
    if x > PI {
        x -= 2.0 * PI;
    }
    x
}

/// Time between two updates of a defender's aim point, in steps.
const AIM_EVERY: usize = 5;
/// Spacing of the candidate aim points along the ball's path, s.
const AIM_SPACING: f64 = 0.01;

/// Plays a shot at `heading` (rad, field frame: the direction the ball rolls in).
///
/// With `record_every` > 0 the paths are kept every that many steps.
pub fn shoot_reference(p: &SimParams, trial: &Trial, heading: f64, record_every: usize) -> Shot {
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
    let mut step = 0usize;
    let outcome = loop {
        if record_every > 0 && step.is_multiple_of(record_every) {
            ball_path.push(ball.position);
            defender_paths[0].push(pos[0]);
            defender_paths[1].push(pos[1]);
        }
        if let Some(d) = (0..2).find(|&d| pos[d].distance(ball.position) <= contact) {
            break Outcome::Blocked { defender: d };
        }
        if let Some(end) = ball.end(p) {
            break end;
        }
        if !triggered && ball.position.distance(GOAL_CENTRE) <= p.trigger_distance {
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
                drive(p, &mut pos[d], &mut head[d], aim[d]);
            } else {
                turn_towards(
                    &mut head[d],
                    pos[d].bearing(ball.position),
                    p.defender_turn_rate * p.dt,
                );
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

/// The rolling ball.
#[derive(Debug, Clone, Copy)]
struct Ball {
    position: P2,
    heading: f64,
    speed: f64,
}

impl Ball {
    fn kick(from: P2, heading: f64, p: &SimParams) -> Self {
        Ball {
            position: from,
            heading,
            speed: p.ball_speed,
        }
    }

    fn advance(&mut self, dt: f64, p: &SimParams) {
        let slower = (self.speed - p.ball_deceleration * dt).max(0.0);
        let len = (self.speed + slower) / 2.0 * dt;
        self.position = self.position.step(self.heading, len);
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
        self.position.step(self.heading, len)
    }

    fn end(&self, p: &SimParams) -> Option<Outcome> {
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

/// The first point of the ball's path the defender reaches no later than the ball; the
/// last point before the goal line when there is none.
fn intercept_point(p: &SimParams, ball: &Ball, at: P2, heading: f64) -> P2 {
    let contact = p.contact_distance();
    let mut last = ball.position;
    let mut t = AIM_SPACING;
    while t < 5.0 {
        let b = ball.after(t, p);
        if b.x <= 0.0 || b.y.abs() > p.field_width / 2.0 {
            break;
        }
        let turn = wrap(at.bearing(b) - heading).abs() / p.defender_turn_rate;
        let run = (at.distance(b) - contact).max(0.0) / p.defender_speed;
        if turn + run <= t {
            return b;
        }
        if b == last {
            break;
        }
        last = b;
        t += AIM_SPACING;
    }
    last
}

fn turn_towards(heading: &mut f64, want: f64, max: f64) {
    let e = wrap(want - *heading);
    *heading = wrap(*heading + e.clamp(-max, max));
}

fn drive(p: &SimParams, pos: &mut P2, heading: &mut f64, aim: P2) {
    if pos.distance(aim) < 1e-9 {
        return;
    }
    turn_towards(heading, pos.bearing(aim), p.defender_turn_rate * p.dt);
    let speed = p.defender_speed * wrap(pos.bearing(aim) - *heading).cos().max(0.0);
    let len = (speed * p.dt).min(pos.distance(aim));
    *pos = pos.step(*heading, len);
}

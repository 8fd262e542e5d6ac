//! The decision: what the network sees, and the shooters that pick a heading.
//!
//! Inputs (R-B2): for each defender the distance d_i between ball and defender and the
//! signed angle θd_i at the ball between ball→defender and ball→goal centre, normalised as
//! d/field diagonal and θ/π, the defenders sorted by that angle ([`DefenderOrder`]).
//! The output θs is the shot angle in a [`ShotFrame`], normalised by π.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::params::SimParams;
use crate::sim::{wrap, Situation, GOAL_CENTRE, P2};

/// How the shot angle θs is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShotFrame {
    /// In the field frame: the angle between the x axis (the goal's outward normal) and
    /// the shot's line as seen from the goal, i.e. the reversed heading (default, R-B2).
    /// The four inputs do not say where the ball is, so in this frame the network must
    /// guess the ball's bearing.
    #[default]
    Field,
    /// Relative to the line from the ball to the goal centre (0: straight at the centre).
    RelativeToGoal,
}

impl ShotFrame {
    /// θs of a shot heading from situation `s`.
    pub fn angle(self, s: &Situation, heading: f64) -> f64 {
        match self {
            ShotFrame::Field => wrap(heading + std::f64::consts::PI),
            ShotFrame::RelativeToGoal => wrap(heading - s.ball.bearing(GOAL_CENTRE)),
        }
    }

    /// The shot heading of θs from situation `s`.
    pub fn heading(self, s: &Situation, angle: f64) -> f64 {
        match self {
            ShotFrame::Field => wrap(angle - std::f64::consts::PI),
            ShotFrame::RelativeToGoal => wrap(angle + s.ball.bearing(GOAL_CENTRE)),
        }
    }
}

/// The order of the two defenders in the input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DefenderOrder {
    /// By their angle θd, smaller first (default: the input does not depend on how the
    /// defenders were numbered).
    #[default]
    ByAngle,
    /// As placed.
    AsPlaced,
}

/// How situations become inputs and angles become outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Encoding {
    /// The frame of θs.
    pub frame: ShotFrame,
    /// The order of the defenders.
    pub order: DefenderOrder,
}

impl Encoding {
    /// ⟨d1, θd1, d2, θd2⟩ (normalised) for the ball at `ball` and defenders at `defenders`.
    pub fn inputs(&self, p: &SimParams, ball: P2, defenders: [P2; 2]) -> [f64; 4] {
        let to_goal = ball.bearing(GOAL_CENTRE);
        let mut each = defenders.map(|d| {
            (
                ball.distance(d) / p.diagonal(),
                wrap(ball.bearing(d) - to_goal) / std::f64::consts::PI,
            )
        });
        if self.order == DefenderOrder::ByAngle && each[1].1 < each[0].1 {
            each.swap(0, 1);
        }
        [each[0].0, each[0].1, each[1].0, each[1].1]
    }
}

/// Something that picks a shot heading for a situation.
pub trait Shooter: Sync {
    /// A name for tables.
    fn name(&self) -> String;

    /// The heading (rad, field frame) to shoot at; `rng` is this trial's own stream.
    fn aim(&self, p: &SimParams, s: &Situation, rng: &mut ChaCha8Rng) -> f64;
}

/// Uniformly random within the posts (R-B3; the data-collection rule).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RandomShot;

impl Shooter for RandomShot {
    fn name(&self) -> String {
        "random within the posts".into()
    }

    fn aim(&self, p: &SimParams, s: &Situation, rng: &mut ChaCha8Rng) -> f64 {
        let (low, high) = s.post_headings(p);
        // The posts seen from the field: high is counter-clockwise of low by less than π.
        let span = wrap(high - low);
        wrap(low + rng.random::<f64>() * span)
    }
}

/// Straight at the goal centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GoalCentre;

impl Shooter for GoalCentre {
    fn name(&self) -> String {
        "goal centre".into()
    }

    fn aim(&self, _: &SimParams, s: &Situation, _: &mut ChaCha8Rng) -> f64 {
        s.ball.bearing(GOAL_CENTRE)
    }
}

/// The middle of the widest free angular gap between the posts and the defenders' shadows
/// (each defender hides the headings within asin(contact / distance) of its bearing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WidestGap;

impl Shooter for WidestGap {
    fn name(&self) -> String {
        "widest gap".into()
    }

    fn aim(&self, p: &SimParams, s: &Situation, _: &mut ChaCha8Rng) -> f64 {
        widest_gap(p, s)
    }
}

/// See [`WidestGap`]; falls back to the goal centre when the defenders hide the whole
/// mouth.
pub fn widest_gap(p: &SimParams, s: &Situation) -> f64 {
    let (low, high) = s.post_headings(p);
    let span = wrap(high - low);
    // Work in offsets from the low post: [0, span].
    let mut blocked: Vec<(f64, f64)> = s
        .defenders
        .iter()
        .map(|&d| {
            let dist = s.ball.distance(d);
            let half = (p.contact_distance() / dist).min(1.0).asin();
            let mid = wrap(s.ball.bearing(d) - low);
            (mid - half, mid + half)
        })
        .collect();
    blocked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = (f64::NEG_INFINITY, span / 2.0);
    let mut from = 0.0f64;
    for (a, b) in blocked.iter().copied().chain([(span, span)]) {
        let to = a.min(span);
        if to - from > best.0 {
            best = (to - from, (from + to) / 2.0);
        }
        from = from.max(b);
    }
    if best.0 <= 0.0 {
        return s.ball.bearing(GOAL_CENTRE);
    }
    wrap(low + best.1)
}

//! The simulator's parameters: every quantity the paper leaves open, with its proposed
//! value.
//!
//! The frame has its origin at the centre of the goal mouth, the x axis pointing into the
//! field; the field is x ∈ [0, 2.2] m, y ∈ [−0.9, 0.9] m (MiroSot-like), the goal mouth
//! y ∈ [−0.2, 0.2] on x = 0.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Result, SoccerError};

/// The defenders' top speed that makes uniformly random shots score 59.7 % with every
/// other parameter at its default, found by [`crate::calibrate`] on 20,000 trials (seed 0).
pub const CALIBRATED_DEFENDER_SPEED: f64 = 0.4155;

/// When the defenders' state is recorded as the network's input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RecordAt {
    /// Just before the kick, the only state a decision can use (default).
    #[default]
    Decision,
    /// When the ball comes within the trigger distance of the goal (the paper's step 3; not
    /// available before the kick).
    Trigger,
}

/// How the random rotation A of step 3 is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationDraw {
    /// Each defender its own A (default).
    #[default]
    Each,
    /// One A for both.
    Shared,
}

/// Parameters of the field, the robots, the ball and the trial layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimParams {
    /// Field length (x), m (default 2.2).
    pub field_length: f64,
    /// Field width (y), m (default 1.8).
    pub field_width: f64,
    /// Goal mouth, m (default 0.4).
    pub goal_width: f64,
    /// Side of a robot (a cube), m (default 0.075); it blocks the ball within half a side
    /// plus the ball's radius of its centre.
    pub robot_size: f64,
    /// Ball radius, m (default 0.021).
    pub ball_radius: f64,
    /// Speed of the kicked ball, m/s (default 1.5).
    pub ball_speed: f64,
    /// Its linear deceleration, m/s² (default 0.3).
    pub ball_deceleration: f64,
    /// The defenders' top speed, m/s (default [`CALIBRATED_DEFENDER_SPEED`]).
    pub defender_speed: f64,
    /// The defenders' turn rate, rad/s (default 2π).
    pub defender_turn_rate: f64,
    /// The attacker (and ball) is placed this far from the goal centre, m (default 1–1.5).
    pub attacker_distance: (f64, f64),
    /// … at a bearing from the x axis uniform within ± this, rad (default 35°, which keeps
    /// it on the field).
    pub attacker_bearing: f64,
    /// Each defender stands at a fraction of the way from the ball to the goal centre
    /// uniform in this range (default 0.15–0.85)…
    pub defender_fraction: (f64, f64),
    /// … offset across that line by a distance uniform in ± this, m (default 0.5), clamped
    /// to the field.
    pub defender_lateral: f64,
    /// The ball's distance to the goal centre at which the defenders turn by A and start to
    /// intercept, m (default 1).
    pub trigger_distance: f64,
    /// A is uniform in ± this, rad (default 45°).
    pub rotation_max: f64,
    /// How A is drawn (default [`RotationDraw::Each`]).
    pub rotation_draw: RotationDraw,
    /// When the input state is recorded (default [`RecordAt::Decision`]).
    pub record_at: RecordAt,
    /// Time step, s (default 0.002).
    pub dt: f64,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            field_length: 2.2,
            field_width: 1.8,
            goal_width: 0.4,
            robot_size: 0.075,
            ball_radius: 0.021,
            ball_speed: 1.5,
            ball_deceleration: 0.3,
            defender_speed: CALIBRATED_DEFENDER_SPEED,
            defender_turn_rate: 2.0 * PI,
            attacker_distance: (1.0, 1.5),
            attacker_bearing: 35f64.to_radians(),
            defender_fraction: (0.15, 0.85),
            defender_lateral: 0.5,
            trigger_distance: 1.0,
            rotation_max: 45f64.to_radians(),
            rotation_draw: RotationDraw::Each,
            record_at: RecordAt::Decision,
            dt: 0.002,
        }
    }
}

impl SimParams {
    /// Half the goal mouth.
    pub fn goal_half_width(&self) -> f64 {
        self.goal_width / 2.0
    }

    /// Distance between a robot's and the ball's centres at which the robot blocks it.
    pub fn contact_distance(&self) -> f64 {
        self.robot_size / 2.0 + self.ball_radius
    }

    /// The field's diagonal (distances are normalised by it).
    pub fn diagonal(&self) -> f64 {
        self.field_length.hypot(self.field_width)
    }

    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        let positive = [
            ("field_length", self.field_length),
            ("field_width", self.field_width),
            ("goal_width", self.goal_width),
            ("robot_size", self.robot_size),
            ("ball_radius", self.ball_radius),
            ("ball_speed", self.ball_speed),
            ("defender_speed", self.defender_speed),
            ("defender_turn_rate", self.defender_turn_rate),
            ("trigger_distance", self.trigger_distance),
            ("dt", self.dt),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(name, v, "must be finite and positive"));
            }
        }
        let non_negative = [
            ("ball_deceleration", self.ball_deceleration),
            ("attacker_bearing", self.attacker_bearing),
            ("defender_lateral", self.defender_lateral),
            ("rotation_max", self.rotation_max),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(name, v, "must be finite and non-negative"));
            }
        }
        let (lo, hi) = self.attacker_distance;
        if !(lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi && hi < self.field_length) {
            return Err(bad(
                "attacker_distance",
                lo,
                "needs 0 < low ≤ high < field length",
            ));
        }
        let (a, b) = self.defender_fraction;
        if !(0.0 < a && a <= b && b < 1.0) {
            return Err(bad("defender_fraction", a, "needs 0 < low ≤ high < 1"));
        }
        if self.goal_width >= self.field_width {
            return Err(bad(
                "goal_width",
                self.goal_width,
                "must be narrower than the field",
            ));
        }
        Ok(())
    }
}

fn bad(name: &'static str, v: f64, reason: &'static str) -> SoccerError {
    SoccerError::InvalidParameter {
        name,
        value: v.to_string(),
        reason,
    }
}

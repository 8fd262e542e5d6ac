//! A robot-soccer role scenario: attacker, supporter, defender and goalkeeper.
//!
//! A MiroSot-like field, 2.2 × 1.8 m, our goal on the left (x = 0, mouth from y = 0.7 to
//! 1.1), the opponents' on the right. The role poses follow the ball:
//! - attacker: 0.1 m behind the ball on the line from the opponents' goal centre through it;
//! - supporter: 0.4 m behind the ball (towards our goal) and 0.3 m towards the middle line;
//! - defender: halfway between the ball and our goal centre;
//! - goalkeeper: 0.1 m in front of our goal line, at the ball's height clamped to the mouth.
//!
//! Four abilities: kick, speed, ball sensing, blocking. Each role has two stages, the
//! phases of play: 0 when we hold the ball (attack), 1 when the opponents do (defence);
//! a change of possession moves every role to the other stage, so qualification uses the
//! current stage only ([`StageScope::Current`]). Values (role priorities): attacker 10,
//! goalkeeper 9, defender 8, supporter 6. The team is five robots of different builds.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::Result;
use crate::point::Point;

use super::ability::{AbilitySet, Qualification, RoleInstance, RoleRobot, RoleTask, StageScope};

/// Field length (x), metres.
pub const FIELD_LENGTH: f64 = 2.2;
/// Field width (y), metres.
pub const FIELD_WIDTH: f64 = 1.8;
/// Half the goal mouth, metres.
pub const GOAL_HALF_WIDTH: f64 = 0.2;

/// The phase of play, the roles' stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// We hold the ball (stage 0).
    Attack,
    /// The opponents do (stage 1).
    Defence,
}

impl Phase {
    /// The stage index.
    pub fn stage(self) -> usize {
        match self {
            Phase::Attack => 0,
            Phase::Defence => 1,
        }
    }
}

/// The role names, in task order.
pub const ROLES: [&str; 4] = ["attacker", "supporter", "defender", "goalkeeper"];

/// The qualification rule of the scenario: the paper's sums, the current phase only.
pub fn qualification() -> Qualification {
    Qualification {
        scope: StageScope::Current,
        ..Qualification::default()
    }
}

/// The five robots' ability levels (kick, speed, sensing, blocking) and top speeds (m/s).
fn team() -> Vec<(Vec<f64>, f64)> {
    vec![
        (vec![0.9, 0.7, 0.8, 0.2], 1.0), // striker
        (vec![0.6, 0.9, 0.6, 0.3], 1.4), // fast winger
        (vec![0.3, 0.6, 0.5, 0.8], 0.9), // stopper
        (vec![0.1, 0.4, 0.7, 0.9], 0.7), // keeper build
        (vec![0.5, 0.6, 0.6, 0.5], 1.0), // all-rounder
    ]
}

/// Requirement rows (attack, defence) and value of each role, in [`ROLES`] order.
fn roles() -> Vec<([[f64; 4]; 2], f64)> {
    vec![
        ([[0.7, 0.5, 0.6, 0.0], [0.4, 0.6, 0.5, 0.0]], 10.0),
        ([[0.3, 0.5, 0.4, 0.0], [0.0, 0.5, 0.4, 0.3]], 6.0),
        ([[0.0, 0.4, 0.3, 0.5], [0.2, 0.6, 0.4, 0.6]], 8.0),
        ([[0.0, 0.3, 0.5, 0.8], [0.0, 0.3, 0.5, 0.8]], 9.0),
    ]
}

/// The role poses for a ball position.
pub fn poses(ball: Point) -> [Point; 4] {
    let opp = Point::new(FIELD_LENGTH, FIELD_WIDTH / 2.0);
    let own = Point::new(0.0, FIELD_WIDTH / 2.0);
    let away = unit(ball, opp);
    let attacker = Point::new(ball.x - 0.1 * away.x, ball.y - 0.1 * away.y);
    let toward_middle = if ball.y < FIELD_WIDTH / 2.0 {
        0.3
    } else {
        -0.3
    };
    let supporter = clamp(Point::new(ball.x - 0.4, ball.y + toward_middle));
    let defender = Point::new((ball.x + own.x) / 2.0, (ball.y + own.y) / 2.0);
    let keeper_y = ball
        .y
        .clamp(own.y - GOAL_HALF_WIDTH, own.y + GOAL_HALF_WIDTH);
    let goalkeeper = Point::new(0.1, keeper_y);
    [clamp(attacker), supporter, defender, goalkeeper]
}

/// The scenario's instance: the team at `robots` (with headings), the ball at `ball`, in
/// `phase`.
///
/// ```
/// use somkit_assign::roles::soccer::{self, Phase};
/// use somkit_assign::roles::{solve, Benefit, TaskValue, TravelCost, Unqualified};
/// use somkit_assign::Point;
/// let robots = [(0.3, 0.5), (0.6, 1.2), (1.0, 0.9), (0.2, 0.9), (1.4, 0.4)]
///     .map(|(x, y)| (Point::new(x, y), 0.0));
/// let inst = soccer::instance(Point::new(1.5, 0.8), &robots, Phase::Attack)?;
/// let benefit = Benefit { qualification: soccer::qualification(), reward: &TaskValue,
///                         cost: &TravelCost::default() };
/// let b = benefit.matrix(&inst)?;
/// let a = solve::exact(&b, Unqualified::Forbidden);
/// assert_eq!(a.filled(), 4);
/// assert_eq!(a.unqualified(&b), 0);
/// // Only the striker and the fast winger can attack.
/// assert!(matches!(a.robot_of(4)[0], Some(0 | 1)));
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn instance(ball: Point, robots: &[(Point, f64); 5], phase: Phase) -> Result<RoleInstance> {
    let abilities = AbilitySet::new(["kick", "speed", "ball sensing", "blocking"])?;
    let robots = team()
        .into_iter()
        .zip(robots)
        .map(|((abilities, speed), &(position, heading))| RoleRobot {
            position,
            heading,
            speed,
            abilities,
        })
        .collect();
    let tasks = roles()
        .into_iter()
        .zip(poses(ball))
        .zip(ROLES)
        .map(|(((stages, value), position), name)| RoleTask {
            name: name.into(),
            position,
            value,
            stages: stages.iter().map(|r| r.to_vec()).collect(),
        })
        .collect();
    let mut inst = RoleInstance::new(abilities, robots, tasks)?;
    for j in 0..ROLES.len() {
        inst.set_stage(j, phase.stage());
    }
    Ok(inst)
}

/// A seeded random situation: the ball and the five robots uniform on the field (headings
/// uniform), the phase a fair coin.
pub fn random_situation(seed: u64) -> Result<(RoleInstance, Point, Phase)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let point = |rng: &mut ChaCha8Rng| {
        Point::new(
            rng.random::<f64>() * FIELD_LENGTH,
            rng.random::<f64>() * FIELD_WIDTH,
        )
    };
    let ball = point(&mut rng);
    let robots: [(Point, f64); 5] = std::array::from_fn(|_| {
        let p = point(&mut rng);
        (p, (rng.random::<f64>() * 2.0 - 1.0) * std::f64::consts::PI)
    });
    let phase = if rng.random::<bool>() {
        Phase::Attack
    } else {
        Phase::Defence
    };
    Ok((instance(ball, &robots, phase)?, ball, phase))
}

fn unit(from: Point, to: Point) -> Point {
    let d = from.distance(to);
    if d == 0.0 {
        Point::new(1.0, 0.0)
    } else {
        Point::new((to.x - from.x) / d, (to.y - from.y) / d)
    }
}

fn clamp(p: Point) -> Point {
    Point::new(p.x.clamp(0.0, FIELD_LENGTH), p.y.clamp(0.0, FIELD_WIDTH))
}

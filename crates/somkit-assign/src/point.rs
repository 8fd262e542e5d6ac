//! A point of the plane.

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result, Role};

/// The largest coordinate magnitude of a robot, target or waypoint: 10¹⁰⁰.
///
/// Costs are f64 distances, √(dx² + dy²). Within ±10¹⁰⁰ a distance is at most 2.9·10¹⁰⁰
/// and its square at most 8·10²⁰⁰, so any sum of up to 10¹⁰⁰ of either stays far below
/// `f64::MAX` (1.8·10³⁰⁸): no cost, total, price of the exact solver, mean, variance or
/// square of a total can overflow. Instances, scenarios and problems refuse a coordinate
/// beyond the bound when they are built, with [`AssignError::CoordinateOutOfRange`].
pub const COORDINATE_BOUND: f64 = 1e100;

/// A point (or vector) of the 2-D plane.
///
/// In JSON a point is written as a pair `[x, y]`.
///
/// ```
/// use somkit_assign::Point;
/// let d = Point::new(0.0, 0.0).distance(Point::new(3.0, 4.0));
/// assert_eq!(d, 5.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "Vec<f64>", into = "[f64; 2]")]
pub struct Point {
    /// Horizontal coordinate.
    pub x: f64,
    /// Vertical coordinate.
    pub y: f64,
}

impl Point {
    /// A point from its coordinates.
    pub const fn new(x: f64, y: f64) -> Self {
        Point { x, y }
    }

    /// Euclidean distance to another point.
    #[inline]
    pub fn distance(self, other: Point) -> f64 {
        self.distance_squared(other).sqrt()
    }

    /// Squared Euclidean distance to another point.
    #[inline]
    pub fn distance_squared(self, other: Point) -> f64 {
        let dx = self.x - other.x;
        let dy = self.y - other.y;
        dx * dx + dy * dy
    }

    /// Whether both coordinates are finite (neither NaN nor infinite).
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// Checks that both coordinates are finite and within ±[`COORDINATE_BOUND`]; the error
    /// names `role`, `index`, the coordinate and the bound.
    ///
    /// ```
    /// use somkit_assign::{Point, Role};
    /// assert!(Point::new(0.0, -1e100).check(Role::Robot, 0).is_ok());
    /// let e = Point::new(0.0, 1e155).check(Role::Robot, 3).unwrap_err();
    /// assert!(e.to_string().starts_with("robot 3 has the coordinate y = 1e155, beyond ±1e100"));
    /// ```
    pub fn check(self, role: Role, index: usize) -> Result<()> {
        if !self.is_finite() {
            return Err(AssignError::NonFiniteCoordinate {
                role,
                index,
                x: self.x,
                y: self.y,
            });
        }
        for (axis, value) in [('x', self.x), ('y', self.y)] {
            if value.abs() > COORDINATE_BOUND {
                return Err(AssignError::CoordinateOutOfRange {
                    role,
                    index,
                    axis,
                    value,
                    bound: COORDINATE_BOUND,
                });
            }
        }
        Ok(())
    }
}

/// Checks every point of `points` with [`Point::check`].
pub fn check_points(role: Role, points: &[Point]) -> Result<()> {
    points
        .iter()
        .enumerate()
        .try_for_each(|(index, p)| p.check(role, index))
}

impl From<[f64; 2]> for Point {
    fn from(p: [f64; 2]) -> Self {
        Point::new(p[0], p[1])
    }
}

/// A JSON point: exactly two numbers, else an error that says how many there are.
impl TryFrom<Vec<f64>> for Point {
    type Error = String;

    fn try_from(v: Vec<f64>) -> Result<Self, String> {
        match v[..] {
            [x, y] => Ok(Point::new(x, y)),
            _ => Err(format!(
                "a point is [x, y], two numbers, but this one has {}",
                v.len()
            )),
        }
    }
}

impl From<Point> for [f64; 2] {
    fn from(p: Point) -> Self {
        [p.x, p.y]
    }
}

impl From<(f64, f64)> for Point {
    fn from(p: (f64, f64)) -> Self {
        Point::new(p.0, p.1)
    }
}

/// Length of the polyline through `points` (0 for fewer than two points).
///
/// ```
/// use somkit_assign::{point::polyline_length, Point};
/// let l = polyline_length(&[Point::new(0.0, 0.0), Point::new(3.0, 4.0), Point::new(3.0, 5.0)]);
/// assert_eq!(l, 6.0);
/// ```
pub fn polyline_length(points: &[Point]) -> f64 {
    points.windows(2).map(|w| w[0].distance(w[1])).sum()
}

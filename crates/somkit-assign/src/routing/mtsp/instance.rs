//! Depot instances, their distances, and the solution checker.

use std::path::Path;

use super::error::{Defect, MtspError, Result};
use crate::point::Point;
use crate::routing::Objective;

/// How the distance between two nodes is computed from their coordinates.
///
/// ```
/// use somkit_assign::routing::mtsp::Metric;
/// use somkit_assign::Point;
/// let (a, b) = (Point::new(0.0, 0.0), Point::new(1.0, 1.0));
/// assert_eq!(Metric::Euclidean.distance(a, b), 2f64.sqrt());
/// assert_eq!(Metric::EuclideanRounded.distance(a, b), 1.0);
/// assert_eq!(Metric::Att.distance(a, b), 1.0); // ceil-like rounding of sqrt(2 / 10)
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Metric {
    /// Real-valued Euclidean distance, unrounded: what the min-max mTSP literature (and the
    /// MILS instance files) mean by `EUC_2D`.
    Euclidean,
    /// TSPLIB's `EUC_2D`: the Euclidean distance rounded to the nearest integer,
    /// nint(√(dx² + dy²)).
    EuclideanRounded,
    /// TSPLIB's pseudo-Euclidean `ATT`: r = √((dx² + dy²)/10), t = nint(r), then t + 1 if
    /// t < r, else t (an integer).
    Att,
}

impl Metric {
    /// The distance between two points.
    #[inline]
    pub fn distance(self, a: Point, b: Point) -> f64 {
        match self {
            Metric::Euclidean => a.distance(b),
            Metric::EuclideanRounded => nint(a.distance(b)),
            Metric::Att => {
                let r = (a.distance_squared(b) / 10.0).sqrt();
                let t = nint(r);
                if t < r {
                    t + 1.0
                } else {
                    t
                }
            }
        }
    }

    /// The name used in the files (`EUC_2D` for both Euclidean conventions).
    pub fn file_name(self) -> &'static str {
        match self {
            Metric::Euclidean | Metric::EuclideanRounded => "EUC_2D",
            Metric::Att => "ATT",
        }
    }
}

impl std::fmt::Display for Metric {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Metric::Euclidean => "real-valued Euclidean",
            Metric::EuclideanRounded => "TSPLIB rounded Euclidean",
            Metric::Att => "TSPLIB ATT",
        })
    }
}

/// TSPLIB's nint for non-negative values: (int)(x + 0.5).
fn nint(x: f64) -> f64 {
    (x + 0.5).floor()
}

/// A multiple travelling salesmen instance with one depot: node 0 is the depot, nodes
/// 1..n are the cities; each of the m salesmen leaves the depot, visits between
/// `min_size` and `max_size` cities (at least one) and returns.
///
/// ```
/// use somkit_assign::routing::mtsp::{Metric, MtspInstance};
/// use somkit_assign::Point;
/// let pts = vec![Point::new(0.0, 0.0), Point::new(3.0, 4.0), Point::new(-3.0, 4.0)];
/// let inst = MtspInstance::new("tiny", pts, Metric::Euclidean, 2)?;
/// let eval = inst.check(&[vec![1], vec![2]])?;
/// assert_eq!((eval.max, eval.total), (10.0, 20.0));
/// assert_eq!(inst.minmax_lower_bound(), 10.0);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MtspInstance {
    name: String,
    points: Vec<Point>,
    metric: Metric,
    salesmen: usize,
    min_size: usize,
    max_size: usize,
}

impl MtspInstance {
    /// An instance with route sizes 1..=n (every salesman visits at least one city).
    ///
    /// Fails when a coordinate is not finite, there is no city, no salesman, or fewer
    /// cities than salesmen.
    pub fn new(
        name: impl Into<String>,
        points: Vec<Point>,
        metric: Metric,
        salesmen: usize,
    ) -> Result<Self> {
        if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| !p.is_finite()) {
            return Err(invalid(format!(
                "node {i} has a non-finite coordinate ({}, {})",
                p.x, p.y
            )));
        }
        if points.len() < 2 {
            return Err(invalid(format!(
                "{} nodes: a depot and at least one city are needed",
                points.len()
            )));
        }
        let cities = points.len() - 1;
        let inst = MtspInstance {
            name: name.into(),
            points,
            metric,
            salesmen,
            min_size: 1,
            max_size: cities,
        };
        inst.check_sizes()?;
        Ok(inst)
    }

    /// The same instance with route sizes bounded to `min..=max` cities (Necula's variant;
    /// `min` ≥ 1). Fails when no split of the cities fits the bounds.
    pub fn with_route_sizes(mut self, min: usize, max: usize) -> Result<Self> {
        self.min_size = min;
        self.max_size = max;
        self.check_sizes()?;
        Ok(self)
    }

    /// The same instance with another number of salesmen.
    pub fn with_salesmen(mut self, salesmen: usize) -> Result<Self> {
        self.salesmen = salesmen;
        self.check_sizes()?;
        Ok(self)
    }

    /// The same instance under another distance convention.
    pub fn with_metric(mut self, metric: Metric) -> Self {
        self.metric = metric;
        self
    }

    fn check_sizes(&self) -> Result<()> {
        let (n, m) = (self.num_cities(), self.salesmen);
        if m == 0 {
            return Err(invalid("no salesmen: at least one is needed".into()));
        }
        if self.min_size == 0 {
            return Err(invalid(
                "a minimum route size of 0: every salesman visits at least one city".into(),
            ));
        }
        if self.min_size > self.max_size {
            return Err(invalid(format!(
                "route sizes {}..={} are empty",
                self.min_size, self.max_size
            )));
        }
        if (m as u128) * (self.min_size as u128) > n as u128 {
            return Err(invalid(format!(
                "{m} salesmen visiting at least {} cities each need {} cities, but there are {n}",
                self.min_size,
                m as u128 * self.min_size as u128
            )));
        }
        if (m as u128) * (self.max_size as u128) < n as u128 {
            return Err(invalid(format!(
                "{m} salesmen visiting at most {} cities each cannot visit all {n} cities",
                self.max_size
            )));
        }
        Ok(())
    }

    /// The instance's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every node's position: the depot first, then the cities.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The distance convention.
    pub fn metric(&self) -> Metric {
        self.metric
    }

    /// Number of salesmen m.
    pub fn salesmen(&self) -> usize {
        self.salesmen
    }

    /// Number of cities (nodes without the depot).
    pub fn num_cities(&self) -> usize {
        self.points.len() - 1
    }

    /// Number of nodes (the depot and the cities).
    pub fn num_nodes(&self) -> usize {
        self.points.len()
    }

    /// Fewest cities a route may visit (at least 1).
    pub fn min_size(&self) -> usize {
        self.min_size
    }

    /// Most cities a route may visit.
    pub fn max_size(&self) -> usize {
        self.max_size
    }

    /// Whether the route sizes are bounded beyond 1..=n.
    pub fn has_size_bounds(&self) -> bool {
        self.min_size > 1 || self.max_size < self.num_cities()
    }

    /// The distance between nodes `a` and `b` (0 = the depot).
    #[inline]
    pub fn dist(&self, a: usize, b: usize) -> f64 {
        self.metric.distance(self.points[a], self.points[b])
    }

    /// Length of the closed route depot → `cities` → depot (0 for no city).
    pub fn route_length(&self, cities: &[usize]) -> f64 {
        let mut prev = 0;
        let mut len = 0.0;
        for &c in cities {
            len += self.dist(prev, c);
            prev = c;
        }
        len + self.dist(prev, 0)
    }

    /// The trivial lower bound of the min-max objective, 2·max_i d(depot, i): some route
    /// visits the farthest city and comes back. An instance whose best value equals it is
    /// solved to optimality.
    pub fn minmax_lower_bound(&self) -> f64 {
        (1..self.num_nodes())
            .map(|i| self.dist(0, i) + self.dist(i, 0))
            .fold(0.0, f64::max)
    }

    /// Checks a solution (one list of cities per salesman, depot left out) and recomputes
    /// its objective: m routes, each city exactly once, no depot inside a route, every route
    /// size within the bounds.
    pub fn check(&self, routes: &[Vec<usize>]) -> Result<Evaluation> {
        let defect = |d| Err(MtspError::InvalidSolution(d));
        if routes.len() != self.salesmen {
            return defect(Defect::RouteCount {
                expected: self.salesmen,
                found: routes.len(),
            });
        }
        let mut seen = vec![0u32; self.num_nodes()];
        for (r, route) in routes.iter().enumerate() {
            for (position, &c) in route.iter().enumerate() {
                if c == 0 {
                    return defect(Defect::DepotInside { route: r, position });
                }
                if c >= self.num_nodes() {
                    return defect(Defect::UnknownNode { route: r, node: c });
                }
                seen[c] += 1;
            }
        }
        let listed = |pred: &dyn Fn(u32) -> bool| -> (Vec<usize>, usize) {
            let all: Vec<usize> = (1..self.num_nodes()).filter(|&c| pred(seen[c])).collect();
            let count = all.len();
            (all.into_iter().take(10).collect(), count)
        };
        let (cities, count) = listed(&|s| s == 0);
        if count > 0 {
            return defect(Defect::Unvisited { cities, count });
        }
        let (cities, count) = listed(&|s| s > 1);
        if count > 0 {
            return defect(Defect::Duplicate { cities, count });
        }
        for (r, route) in routes.iter().enumerate() {
            if route.len() < self.min_size || route.len() > self.max_size {
                return defect(Defect::RouteSize {
                    route: r,
                    size: route.len(),
                    min: self.min_size,
                    max: self.max_size,
                });
            }
        }
        Ok(Evaluation::new(
            routes.iter().map(|r| self.route_length(r)).collect(),
        ))
    }
}

fn invalid(reason: String) -> MtspError {
    MtspError::InvalidInstance { reason }
}

/// The lengths of a solution's routes and its two objectives.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Length of each route.
    pub lengths: Vec<f64>,
    /// Sum of the route lengths (the min-sum objective).
    pub total: f64,
    /// Longest route (the min-max objective).
    pub max: f64,
}

impl Evaluation {
    /// The evaluation of routes of these lengths.
    pub fn new(lengths: Vec<f64>) -> Self {
        Evaluation {
            total: lengths.iter().sum(),
            max: lengths.iter().copied().fold(0.0, f64::max),
            lengths,
        }
    }

    /// The value of `objective`: the longest route, or the total.
    pub fn value(&self, objective: Objective) -> f64 {
        match objective {
            Objective::MinMax => self.max,
            Objective::TotalLength => self.total,
        }
    }
}

/// Reads a whole text file, naming it in the error.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|error| MtspError::Io {
        path: path.to_path_buf(),
        error,
    })
}

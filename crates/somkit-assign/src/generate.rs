//! Seeded random instances: uniform in a box, or clustered.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::{AssignError, Result};
use crate::instance::Instance;
use crate::point::Point;

/// How the points of a generated instance are laid out in the square [0, side]².
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Layout {
    /// Robots and targets independently uniform in the square.
    Uniform,
    /// Robots and targets each around `clusters` centres drawn uniformly in the square,
    /// with a normal spread of standard deviation `spread · side`, clamped to the square.
    Clustered {
        /// Number of cluster centres for each of robots and targets.
        clusters: usize,
        /// Standard deviation of a point around its centre, relative to the side.
        spread: f64,
    },
}

/// A seeded generator of K robots and M targets in the square [0, side]².
///
/// The same seed gives the same instance on every machine.
///
/// ```
/// use somkit_assign::generate::{Generator, Layout};
/// let g = Generator::new(7, 7).layout(Layout::Uniform).side(1.0);
/// let a = g.generate(42)?;
/// assert_eq!(a, g.generate(42)?);
/// assert_eq!(a.num_robots(), 7);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Generator {
    robots: usize,
    targets: usize,
    side: f64,
    layout: Layout,
}

impl Generator {
    /// K robots and M targets uniform in the unit square.
    pub fn new(robots: usize, targets: usize) -> Self {
        Generator {
            robots,
            targets,
            side: 1.0,
            layout: Layout::Uniform,
        }
    }

    /// Side of the square (default 1, the papers' workspace).
    pub fn side(mut self, side: f64) -> Self {
        self.side = side;
        self
    }

    /// Point layout (default uniform).
    pub fn layout(mut self, layout: Layout) -> Self {
        self.layout = layout;
        self
    }

    /// Checks the parameters.
    pub fn check(&self) -> Result<()> {
        if !(self.side > 0.0 && self.side <= crate::point::COORDINATE_BOUND) {
            return Err(AssignError::InvalidParameter {
                name: "side",
                value: format!("{:e}", self.side),
                reason: "must be positive and at most 1e100, the largest coordinate magnitude",
            });
        }
        if let Layout::Clustered { clusters, spread } = self.layout {
            if clusters == 0 {
                return Err(AssignError::InvalidParameter {
                    name: "clusters",
                    value: "0".into(),
                    reason: "at least one cluster is needed",
                });
            }
            if !(spread.is_finite() && spread >= 0.0) {
                return Err(AssignError::InvalidParameter {
                    name: "spread",
                    value: spread.to_string(),
                    reason: "must be finite and non-negative",
                });
            }
        }
        Ok(())
    }

    /// The instance for `seed` (robots drawn first, then targets).
    pub fn generate(&self, seed: u64) -> Result<Instance> {
        self.check()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let robots = self.points(self.robots, &mut rng);
        let targets = self.points(self.targets, &mut rng);
        Instance::new(robots, targets)
    }

    fn points(&self, n: usize, rng: &mut ChaCha8Rng) -> Vec<Point> {
        let s = self.side;
        match self.layout {
            Layout::Uniform => (0..n)
                .map(|_| Point::new(rng.random::<f64>() * s, rng.random::<f64>() * s))
                .collect(),
            Layout::Clustered { clusters, spread } => {
                let centres: Vec<Point> = (0..clusters)
                    .map(|_| Point::new(rng.random::<f64>() * s, rng.random::<f64>() * s))
                    .collect();
                (0..n)
                    .map(|_| {
                        let c = centres[rng.random_range(0..clusters)];
                        let (gx, gy) = gaussian_pair(rng);
                        Point::new(
                            (c.x + gx * spread * s).clamp(0.0, s),
                            (c.y + gy * spread * s).clamp(0.0, s),
                        )
                    })
                    .collect()
            }
        }
    }
}

/// Two independent standard normal draws (Box–Muller).
fn gaussian_pair(rng: &mut ChaCha8Rng) -> (f64, f64) {
    let u1: f64 = 1.0 - rng.random::<f64>(); // in (0, 1]
    let u2: f64 = rng.random::<f64>();
    let r = (-2.0 * u1.ln()).sqrt();
    let a = std::f64::consts::TAU * u2;
    (r * a.cos(), r * a.sin())
}

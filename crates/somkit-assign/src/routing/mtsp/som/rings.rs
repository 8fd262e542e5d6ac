//! The elastic-ring SOM after Somhom, Modares & Enkawa (Computers & OR 26(4), 1999).
//!
//! One ring of N neurons per salesman in the unit-box workspace, neuron 0 of every ring
//! pinned to the depot. Ring k starts as a small circle through the depot, the m circles
//! spread evenly around it. Every epoch presents the cities in a new seeded order. For
//! city x, each ring offers its nearest free neuron; the winning ring minimises
//! |x − y_k|·(1 + γ·(L_k − L̄)/L̄), with L_k the ring's closed length and L̄ the mean (the
//! competition that balances the rings; γ = 0 switches it off). The winner and its ring
//! neighbours move, y_j ← y_j + μ(t)·exp(−d_j²/G(t)²)·(x − y_j), d_j the winner's lateral
//! distance along the ring (cut at 3G); G(t) = G0·(1 − α)^t shrinks from G0 = N/10 to 0.5
//! over the epochs, μ(t) falls linearly from μ0 to μ0/10. At the end every city goes to the
//! ring and neuron that win it under the same rule (without moving), and each ring's
//! cities are visited in the order of their neurons along it, from the depot.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{bounding_box, finish, SomRoutes};
use crate::point::Point;
use crate::routing::mtsp::error::{MtspError, Result};
use crate::routing::mtsp::instance::MtspInstance;

/// Parameters of the elastic-ring SOM.
#[derive(Debug, Clone, PartialEq)]
pub struct RingParams {
    /// Neurons per ring, as a multiple of the cities per salesman n/m (default 3).
    pub neurons_per_city: f64,
    /// Epochs (default 200).
    pub epochs: usize,
    /// Initial learning rate μ0 ∈ (0, 1] (default 0.8).
    pub mu0: f64,
    /// Weight γ ∈ [0, 1] of the ring-length competition (default 1; 0: none).
    pub balance: f64,
    /// Seed of the presentation order.
    pub seed: u64,
}

impl Default for RingParams {
    fn default() -> Self {
        RingParams {
            neurons_per_city: 3.0,
            epochs: 200,
            mu0: 0.8,
            balance: 1.0,
            seed: 0,
        }
    }
}

impl RingParams {
    /// Checks every parameter.
    pub fn check(&self) -> Result<()> {
        let bad = |name, value: f64, reason| {
            Err(MtspError::InvalidParameter {
                name,
                value: value.to_string(),
                reason,
            })
        };
        if !(self.neurons_per_city.is_finite() && self.neurons_per_city >= 1.0) {
            return bad(
                "neurons_per_city",
                self.neurons_per_city,
                "must be at least 1",
            );
        }
        if self.epochs == 0 {
            return bad("epochs", 0.0, "at least one epoch is needed");
        }
        if !(self.mu0 > 0.0 && self.mu0 <= 1.0) {
            return bad("mu0", self.mu0, "must lie in (0, 1]");
        }
        if !(0.0..=1.0).contains(&self.balance) {
            return bad("balance", self.balance, "must lie in [0, 1]");
        }
        Ok(())
    }
}

/// The elastic-ring SOM with `params`.
///
/// ```
/// use somkit_assign::routing::mtsp::{som, Metric, MtspInstance};
/// use somkit_assign::Point;
/// let pts: Vec<Point> = (0..25).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 3)?;
/// let out = som::ring(&inst, &som::RingParams::default())?;
/// assert_eq!(inst.check(&out.routes)?, out.evaluation);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn ring(inst: &MtspInstance, params: &RingParams) -> Result<SomRoutes> {
    params.check()?;
    let mut net = Rings::new(inst, params);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut order: Vec<usize> = (0..net.cities.len()).collect();
    let g0 = (net.size as f64 / 10.0).max(1.0);
    let g_end = 0.5f64.min(g0);
    let t_max = params.epochs as f64;
    for t in 0..params.epochs {
        let g = g0 * (g_end / g0).powf(t as f64 / t_max);
        let mu = params.mu0 * (1.0 - 0.9 * t as f64 / t_max);
        order.shuffle(&mut rng);
        for &c in &order {
            let (k, j) = net.winner(net.cities[c]);
            net.pull(k, j, net.cities[c], mu, g);
        }
    }
    Ok(finish(inst, net.routes(), params.epochs))
}

/// m rings of neurons in the unit-box workspace.
struct Rings {
    cities: Vec<Point>,
    /// Neurons per ring (neuron 0: the depot).
    size: usize,
    /// w[k·size + j]: neuron j of ring k.
    w: Vec<Point>,
    /// Closed length of each ring.
    len: Vec<f64>,
    balance: f64,
}

impl Rings {
    fn new(inst: &MtspInstance, params: &RingParams) -> Self {
        let (lo, hi) = bounding_box(inst.points());
        let side = (hi.x - lo.x).max(hi.y - lo.y);
        let unit = if side > 0.0 { side } else { 1.0 };
        let to_work = |p: &Point| Point::new((p.x - lo.x) / unit, (p.y - lo.y) / unit);
        let depot = to_work(&inst.points()[0]);
        let cities: Vec<Point> = inst.points()[1..].iter().map(to_work).collect();
        let m = inst.salesmen();
        let per = inst.num_cities() as f64 / m as f64;
        let size = ((params.neurons_per_city * per).ceil() as usize).max(4) + 1;
        let radius = 0.05;
        let mut w = Vec::with_capacity(m * size);
        for k in 0..m {
            let theta = std::f64::consts::TAU * (k as f64 + 0.5) / m as f64;
            let centre = Point::new(
                depot.x + radius * theta.cos(),
                depot.y + radius * theta.sin(),
            );
            for j in 0..size {
                let phi =
                    theta + std::f64::consts::PI + std::f64::consts::TAU * j as f64 / size as f64;
                w.push(if j == 0 {
                    depot
                } else {
                    Point::new(centre.x + radius * phi.cos(), centre.y + radius * phi.sin())
                });
            }
        }
        let mut rings = Rings {
            cities,
            size,
            w,
            len: vec![0.0; m],
            balance: params.balance,
        };
        for k in 0..m {
            rings.len[k] = rings.ring_length(k);
        }
        rings
    }

    fn ring_length(&self, k: usize) -> f64 {
        let r = &self.w[k * self.size..(k + 1) * self.size];
        let open: f64 = r.windows(2).map(|p| p[0].distance(p[1])).sum();
        open + r[r.len() - 1].distance(r[0])
    }

    /// The winning (ring, neuron) for x: nearest non-depot neuron per ring, the ring by
    /// the balanced distance (ties: lower ring).
    fn winner(&self, x: Point) -> (usize, usize) {
        let m = self.len.len();
        let mean = self.len.iter().sum::<f64>() / m as f64;
        let mut best = (f64::INFINITY, 0, 1);
        for k in 0..m {
            let mut near = (f64::INFINITY, 1);
            for j in 1..self.size {
                let d = self.w[k * self.size + j].distance_squared(x);
                if d < near.0 {
                    near = (d, j);
                }
            }
            let factor = if mean > 0.0 {
                1.0 + self.balance * (self.len[k] - mean) / mean
            } else {
                1.0
            };
            let c = near.0.sqrt() * factor;
            if c < best.0 {
                best = (c, k, near.1);
            }
        }
        (best.1, best.2)
    }

    /// Moves ring k's neurons around neuron j towards x.
    fn pull(&mut self, k: usize, j: usize, x: Point, mu: f64, g: f64) {
        let n = self.size as isize;
        // Each neuron once: at most (n − 1)/2 steps either way round the ring.
        let reach = ((3.0 * g).ceil() as isize).min((n - 1) / 2);
        let inv_g2 = 1.0 / (g * g);
        for off in -reach..=reach {
            let q = (j as isize + off).rem_euclid(n) as usize;
            if q == 0 {
                continue;
            }
            let f = mu * (-((off * off) as f64) * inv_g2).exp();
            let y = &mut self.w[k * self.size + q];
            y.x += f * (x.x - y.x);
            y.y += f * (x.y - y.y);
        }
        self.len[k] = self.ring_length(k);
    }

    /// Each city to the ring and neuron that win it; each ring's cities in neuron order.
    fn routes(&self) -> Vec<Vec<usize>> {
        let m = self.len.len();
        let mut keyed: Vec<Vec<(usize, f64, usize)>> = vec![Vec::new(); m];
        for (c, &x) in self.cities.iter().enumerate() {
            let (k, j) = self.winner(x);
            let before = self.w[k * self.size + j - 1];
            keyed[k].push((j, before.distance_squared(x), c + 1));
        }
        keyed
            .into_iter()
            .map(|mut r| {
                r.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)).then(a.2.cmp(&b.2)));
                r.into_iter().map(|(_, _, c)| c).collect()
            })
            .collect()
    }
}

//! The SOM methods on depot instances, each giving m valid routes (optionally improved
//! afterwards by the baseline's [local search](super::search::improve)).
//!
//! **K·M-neuron SOM** ([`km_neuron`]): the crate's [`KmNeuronSom`] in its routing regime,
//! as it is: m groups of n neurons, every group starting at the depot (all robots stand
//! there), the workload term balancing the open paths' lengths, the order of each path
//! refined by its own 2-opt. Each path is then closed at the depot.
//!
//! **Elastic rings** ([`ring`], [`rings`]), after Somhom, Modares & Enkawa (Computers & OR
//! 26(4), 1999): one ring of neurons per salesman, neuron 0 of every ring pinned to the
//! depot, the rings competing for each city with a term that balances their lengths; each
//! ring's cities are visited in the order of their neurons.
//!
//! **Elastic tour** ([`tour()`], [`mod@tour`]): route first, cluster second with a SOM as the
//! router. One elastic ring through the depot and every city (the SOM for the TSP of
//! Angéniol et al. 1988 and Somhom et al. 1997) gives a cyclic visiting order; that cycle
//! is then cut into m arcs, one route each, by the exact split for the objective and the
//! route-size bounds, over the cycle's rotations. The split only decides where the routes
//! change; who follows whom is the SOM's.
//!
//! A ring or path that ends with no city, or outside the route-size bounds, is repaired by
//! moving single cities where they cost least; [`SomRoutes::repaired`] counts them (the
//! elastic tour's split respects the bounds and needs none).

pub mod rings;
pub mod tour;

pub use rings::{ring, RingParams};
pub use tour::{tour, tour_order, TourParams};

use super::construct::repair_sizes;
use super::error::Result;
use super::instance::{Evaluation, MtspInstance};
use crate::plan::{Problem, Regime};
use crate::point::Point;
use crate::som::{KmNeuronParams, KmNeuronSom, Network};

/// The routes a SOM method gives, with what it took to make them valid.
#[derive(Debug, Clone, PartialEq)]
pub struct SomRoutes {
    /// One list of cities per salesman (depot left out).
    pub routes: Vec<Vec<usize>>,
    /// Their evaluation.
    pub evaluation: Evaluation,
    /// Cities moved by the repair (0 when the SOM's own routes were valid).
    pub repaired: usize,
    /// Epochs run.
    pub epochs: usize,
}

/// The K·M-neuron SOM with `params` (routing regime, every robot at the depot).
///
/// ```
/// use somkit_assign::routing::mtsp::{som, Metric, MtspInstance};
/// use somkit_assign::{som::KmNeuronParams, Point};
/// let pts: Vec<Point> = (0..25).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 3)?;
/// let out = som::km_neuron(&inst, &KmNeuronParams::default())?;
/// assert_eq!(inst.check(&out.routes)?, out.evaluation);
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn km_neuron(inst: &MtspInstance, params: &KmNeuronParams) -> Result<SomRoutes> {
    let som = KmNeuronSom::new(params.clone())?;
    let depot = inst.points()[0];
    let problem = Problem::new(
        vec![depot; inst.salesmen()],
        inst.points()[1..].to_vec(),
        vec![1; inst.num_cities()],
        Regime::Routing,
    )?;
    let out = som.plan(&problem, &mut Network::new())?;
    let routes = out
        .plan
        .routes()
        .iter()
        .map(|r| r.iter().map(|&j| j + 1).collect())
        .collect();
    Ok(finish(inst, routes, out.epochs))
}

fn bounding_box(points: &[Point]) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in points {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    (lo, hi)
}

/// Repairs the route sizes and evaluates.
fn finish(inst: &MtspInstance, mut routes: Vec<Vec<usize>>, epochs: usize) -> SomRoutes {
    let repaired = repair_sizes(inst, &mut routes);
    let evaluation = Evaluation::new(routes.iter().map(|r| inst.route_length(r)).collect());
    SomRoutes {
        routes,
        evaluation,
        repaired,
        epochs,
    }
}

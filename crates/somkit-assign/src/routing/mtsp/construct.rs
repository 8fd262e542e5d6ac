//! Construction: route first, cluster second (Beasley 1983). One giant tour through every
//! city (nearest neighbour from the depot, then the local search as a single-route TSP) is
//! cut into m consecutive stretches by an exact split over that order, for the objective
//! and the route-size bounds. Also the repair that makes any m routes respect the bounds.

use super::instance::MtspInstance;
use super::local_search::descend;
use super::neighbours::Neighbours;
use super::split::split;
use super::tours::{Cost, Tours};
use crate::routing::Objective;

/// The constructed routes for `objective`.
pub(crate) fn route_first_split(
    inst: &MtspInstance,
    objective: Objective,
    nb: &Neighbours,
) -> Vec<Vec<usize>> {
    let giant = giant_tour(inst, nb);
    let forward = split(inst, objective, &giant);
    let reversed: Vec<usize> = giant.iter().rev().copied().collect();
    let backward = split(inst, objective, &reversed);
    let cost = |routes: &[Vec<usize>]| {
        let lens: Vec<f64> = routes.iter().map(|r| inst.route_length(r)).collect();
        Cost {
            max: lens.iter().copied().fold(0.0, f64::max),
            total: lens.iter().sum(),
        }
    };
    if cost(&backward).better_than(cost(&forward), objective) {
        backward
    } else {
        forward
    }
}

/// A TSP tour through the depot and every city, depot left out: nearest neighbour, then
/// the local search on one route.
fn giant_tour(inst: &MtspInstance, nb: &Neighbours) -> Vec<usize> {
    let n = inst.num_nodes();
    let mut left = vec![true; n];
    left[0] = false;
    let mut tour = Vec::with_capacity(n - 1);
    let mut at = 0;
    for _ in 1..n {
        let next = (1..n)
            .filter(|&c| left[c])
            .min_by(|&a, &b| inst.dist(at, a).total_cmp(&inst.dist(at, b)))
            .expect("a city is left");
        left[next] = false;
        tour.push(next);
        at = next;
    }
    let mut t = Tours::with_bounds(inst, Objective::TotalLength, vec![tour], 1, n - 1);
    descend(&mut t, nb, None);
    t.routes.pop().expect("one route")
}

/// Makes `routes` (m lists covering every city once) respect the route-size bounds by
/// moving single cities, each time the one whose move costs least, from a route that may
/// give one to a route that needs or may take one. Returns the number of cities moved.
pub(crate) fn repair_sizes(inst: &MtspInstance, routes: &mut [Vec<usize>]) -> usize {
    let (lo, hi) = (inst.min_size(), inst.max_size());
    let mut moved = 0;
    loop {
        let short = routes.iter().position(|r| r.len() < lo);
        let long = routes.iter().position(|r| r.len() > hi);
        let (takers, givers): (Vec<usize>, Vec<usize>) = match (short, long) {
            (Some(s), _) => (
                vec![s],
                (0..routes.len())
                    .filter(|&r| routes[r].len() > lo)
                    .collect(),
            ),
            (None, Some(l)) => (
                (0..routes.len())
                    .filter(|&r| routes[r].len() < hi)
                    .collect(),
                vec![l],
            ),
            (None, None) => return moved,
        };
        let mut pick = (f64::INFINITY, 0, 0, 0, 0);
        for &g in &givers {
            for x in 0..routes[g].len() {
                let c = routes[g][x];
                let p = if x == 0 { 0 } else { routes[g][x - 1] };
                let q = routes[g].get(x + 1).copied().unwrap_or(0);
                let gain = inst.dist(p, c) + inst.dist(c, q) - inst.dist(p, q);
                for &tk in takers.iter().filter(|&&tk| tk != g) {
                    let (add, pos) = cheapest_insertion(inst, &routes[tk], c);
                    if add - gain < pick.0 {
                        pick = (add - gain, g, x, tk, pos);
                    }
                }
            }
        }
        let (_, g, x, tk, pos) = pick;
        let c = routes[g].remove(x);
        routes[tk].insert(pos, c);
        moved += 1;
    }
}

/// The cheapest place to insert city `c` into a closed route: (added length, index).
pub(crate) fn cheapest_insertion(inst: &MtspInstance, route: &[usize], c: usize) -> (f64, usize) {
    let mut best = (f64::INFINITY, 0);
    let mut prev = 0;
    for (i, &x) in route.iter().chain(std::iter::once(&0)).enumerate() {
        let add = inst.dist(prev, c) + inst.dist(c, x) - inst.dist(prev, x);
        if add < best.0 {
            best = (add, i);
        }
        prev = x;
    }
    best
}

//! Shortest paths on the grid around the obstacles the team knows of (A* and breadth-first
//! search from the `pathfinding` crate).
//!
//! Cells not known to be blocked are taken as free, so a path is an optimistic plan: a
//! planner asks again every step, and an obstacle found on the way reroutes it. Paths
//! minimise the number of moves (the search time), and among the shortest ones the length
//! (straight moves before diagonal detours): the cost of a move is 2^32 plus its length in
//! thousandths, and the heuristic is the Chebyshev distance in moves plus the octile
//! distance in length, which never overestimates.

use pathfinding::prelude::{astar, bfs};

use crate::grid::{Cell, Dir8, Workspace};

const MOVE: u64 = 1 << 32;
const STRAIGHT: u64 = 1000;
const DIAGONAL: u64 = 1414;

fn move_cost(d: Dir8) -> u64 {
    MOVE + if d.is_diagonal() { DIAGONAL } else { STRAIGHT }
}

fn heuristic(a: Cell, b: Cell) -> u64 {
    let dx = u64::from((a.x - b.x).unsigned_abs());
    let dy = u64::from((a.y - b.y).unsigned_abs());
    let (lo, hi) = (dx.min(dy), dx.max(dy));
    hi * MOVE + (hi - lo) * STRAIGHT + lo * DIAGONAL
}

fn neighbours<'a>(
    ws: &'a Workspace,
    blocked: &'a dyn Fn(Cell) -> bool,
    c: Cell,
) -> impl Iterator<Item = (Cell, Dir8)> + 'a {
    Dir8::ALL
        .into_iter()
        .map(move |d| (c.step(d), d))
        .filter(move |&(n, _)| ws.contains(n) && !blocked(n))
}

/// The shortest path from `from` to `to` (both ends included) avoiding `blocked` cells, or
/// `None` when the known obstacles wall `to` off.
///
/// ```
/// use somkit_forage::{path::shortest_path, Cell, Workspace};
/// let ws = Workspace::new(4, 4)?;
/// let wall = |c: Cell| c.x == 2 && c.y <= 3;
/// let p = shortest_path(&ws, &wall, Cell::new(0, 0), Cell::new(4, 0)).unwrap();
/// assert_eq!(p.len(), 9); // up to the gap at (2, 4) and back down
/// # Ok::<(), somkit_forage::ForageError>(())
/// ```
pub fn shortest_path(
    ws: &Workspace,
    blocked: &dyn Fn(Cell) -> bool,
    from: Cell,
    to: Cell,
) -> Option<Vec<Cell>> {
    if from == to {
        return Some(vec![from]);
    }
    astar(
        &from,
        |&c| neighbours(ws, blocked, c).map(|(n, d)| (n, move_cost(d))),
        |&c| heuristic(c, to),
        |&c| c == to,
    )
    .map(|(path, _)| path)
}

/// The first move of a shortest path, or `None` when already there or walled off.
pub fn first_move(
    ws: &Workspace,
    blocked: &dyn Fn(Cell) -> bool,
    from: Cell,
    to: Cell,
) -> Option<Dir8> {
    let path = shortest_path(ws, blocked, from, to)?;
    path.get(1).and_then(|&next| Dir8::between(from, next))
}

/// The path to the nearest cell (in moves) that satisfies `wanted`, by breadth-first search.
pub fn nearest(
    ws: &Workspace,
    blocked: &dyn Fn(Cell) -> bool,
    from: Cell,
    wanted: &dyn Fn(Cell) -> bool,
) -> Option<Vec<Cell>> {
    bfs(
        &from,
        |&c| {
            neighbours(ws, blocked, c)
                .map(|(n, _)| n)
                .collect::<Vec<_>>()
        },
        |&c| wanted(c),
    )
}

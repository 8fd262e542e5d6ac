//! The lawn-mower sweep: the exhaustive-search reference behind the paper's 217-step cap.
//!
//! The columns 0..=W are cut into n contiguous strips of near-equal width, one per robot
//! (robots taken by their start column, so neighbours get neighbouring strips). Each strip
//! is swept boustrophedon, column by column, from whichever end is nearer the robot's start.
//! A robot goes to the next cell of its strip that no robot has stood on and that is not
//! known to be an obstacle, along a shortest path around known obstacles
//! ([`crate::path`]). A robot whose strip is done (or whose next cell is walled off) goes
//! on to the nearest cell no robot has visited, which also covers the strips of robots
//! that broke down. The sweep ignores the field.

use crate::error::Result;
use crate::grid::{Cell, Dir8, Workspace};
use crate::path::{first_move, nearest};
use crate::scenario::Scenario;
use crate::world::{Observation, Policy};

/// The sweep as a [`Policy`].
#[derive(Debug, Clone)]
pub struct Sweep {
    ws: Workspace,
    orders: Vec<Vec<Cell>>,
    next: Vec<usize>,
    visited: Vec<bool>,
}

impl Sweep {
    /// Strips for the scenario's robots.
    pub fn new(scenario: &Scenario) -> Self {
        let ws = scenario.workspace();
        let n = scenario.robots().len();
        let mut by_column: Vec<usize> = (0..n).collect();
        by_column.sort_by_key(|&i| (scenario.robots()[i].x, i));
        let columns = ws.width() as usize + 1;
        let mut orders = vec![Vec::new(); n];
        for (rank, &i) in by_column.iter().enumerate() {
            let (lo, hi) = (rank * columns / n, (rank + 1) * columns / n);
            orders[i] = strip(&ws, lo as i32, hi as i32, scenario.robots()[i]);
        }
        Sweep {
            ws,
            orders,
            next: vec![0; n],
            visited: vec![false; ws.cells()],
        }
    }

    /// Robot i's sweep order (its strip).
    pub fn order(&self, i: usize) -> &[Cell] {
        &self.orders[i]
    }

    /// Marks the cells the robots stand on as visited.
    pub fn observe(&mut self, obs: &Observation<'_>) {
        for &c in obs.robots() {
            self.visited[self.ws.index(c)] = true;
        }
    }

    /// Robot i's sweep move (after [`Sweep::observe`] at this step).
    pub fn move_of(&mut self, obs: &Observation<'_>, i: usize) -> Option<Dir8> {
        let here = obs.robots()[i];
        let blocked = |c: Cell| obs.blocked(c);
        while let Some(&goal) = self.orders[i].get(self.next[i]) {
            if self.visited[self.ws.index(goal)] || obs.blocked(goal) {
                self.next[i] += 1;
                continue;
            }
            match first_move(&self.ws, &blocked, here, goal) {
                Some(d) => return Some(d),
                None => self.next[i] += 1,
            }
        }
        let unvisited = |c: Cell| !self.visited[self.ws.index(c)];
        let path = nearest(&self.ws, &blocked, here, &unvisited)?;
        path.get(1).and_then(|&c| Dir8::between(here, c))
    }
}

/// Columns lo..hi swept boustrophedon, from the end nearer `start`.
fn strip(ws: &Workspace, lo: i32, hi: i32, start: Cell) -> Vec<Cell> {
    let mut order = Vec::new();
    for (k, x) in (lo..hi).enumerate() {
        if k % 2 == 0 {
            order.extend((0..=ws.height()).map(|y| Cell::new(x, y)));
        } else {
            order.extend((0..=ws.height()).rev().map(|y| Cell::new(x, y)));
        }
    }
    let nearer_end = match (order.first(), order.last()) {
        (Some(a), Some(b)) => b.chebyshev(start) < a.chebyshev(start),
        _ => false,
    };
    if nearer_end {
        order.reverse();
    }
    order
}

impl Policy for Sweep {
    fn name(&self) -> String {
        "Sweep".into()
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        self.observe(obs);
        let mut moves = vec![None; obs.num_robots()];
        for i in obs.working() {
            moves[i] = self.move_of(obs, i);
        }
        Ok(moves)
    }
}

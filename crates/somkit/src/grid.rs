//! The map's grid: where units sit, how far apart they are, and who neighbours whom.
//!
//! Every grid distance, neighbour set and neighbourhood support in the library comes from
//! this module, so that training, topographic error and the U-matrix agree.
//!
//! Units are numbered row-major: unit `r * cols + c` sits at row `r`, column `c`.
//!
//! * Rectangular grids place unit (r, c) at (x, y) = (c, r); the neighbours of a unit are
//!   the 8 units around it (fewer on the border of a planar grid).
//! * Hexagonal grids use offset rows: odd rows are shifted right by one half, and rows are
//!   √3/2 apart, so that each of the 6 neighbours is at distance exactly 1.
//! * Toroidal grids wrap around both axes: distances are measured to the nearest periodic
//!   image. A toroidal hexagonal grid needs an even number of rows.
//!
//! ```
//! use somkit::Grid;
//! let hex = Grid::hexagonal(4, 4).unwrap();
//! for n in hex.neighbours(hex.index(1, 1)) {
//!     assert!((hex.distance(hex.index(1, 1), n) - 1.0).abs() < 1e-12);
//! }
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{Result, SomError};

/// Squared vertical distance between two adjacent hexagonal rows: (√3/2)² = 3/4, exact.
const HEX_ROW_HEIGHT_SQ: f64 = 0.75;

/// How units are arranged on the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Topology {
    /// Square lattice: 8 neighbours per unit.
    Rectangular,
    /// Offset-row hexagonal lattice: 6 neighbours per unit, all at distance 1.
    Hexagonal,
}

/// A rectangular or hexagonal, planar or toroidal arrangement of `rows × cols` units.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Grid {
    rows: usize,
    cols: usize,
    topology: Topology,
    toroidal: bool,
}

impl Grid {
    /// A grid of `rows × cols` units. Fails on a zero size, or on a toroidal hexagonal grid
    /// with an odd number of rows (its wrap-around would break the hexagonal pattern).
    pub fn new(rows: usize, cols: usize, topology: Topology, toroidal: bool) -> Result<Self> {
        if rows == 0 || cols == 0 {
            return Err(SomError::ZeroSizedMap { rows, cols });
        }
        if rows.checked_mul(cols).is_none() {
            return Err(SomError::param(
                "rows x cols",
                format!("{rows} x {cols}"),
                "the number of units overflows",
            ));
        }
        if toroidal && topology == Topology::Hexagonal && rows % 2 == 1 && rows > 1 {
            return Err(SomError::OddHexTorus { rows });
        }
        Ok(Grid {
            rows,
            cols,
            topology,
            toroidal,
        })
    }

    /// A planar rectangular grid.
    pub fn rectangular(rows: usize, cols: usize) -> Result<Self> {
        Self::new(rows, cols, Topology::Rectangular, false)
    }

    /// A planar hexagonal grid.
    pub fn hexagonal(rows: usize, cols: usize) -> Result<Self> {
        Self::new(rows, cols, Topology::Hexagonal, false)
    }

    /// A one-dimensional map (a chain) of `units` units.
    pub fn line(units: usize) -> Result<Self> {
        Self::new(1, units, Topology::Rectangular, false)
    }

    /// The same grid with wrap-around (toroidal) distances.
    pub fn into_toroidal(self) -> Result<Self> {
        Self::new(self.rows, self.cols, self.topology, true)
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of units, `rows × cols`.
    pub fn len(&self) -> usize {
        self.rows * self.cols
    }

    /// Always false: a grid has at least one unit.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The lattice type.
    pub fn topology(&self) -> Topology {
        self.topology
    }

    /// Whether distances wrap around.
    pub fn is_toroidal(&self) -> bool {
        self.toroidal
    }

    /// The unit at `row`, `col`.
    pub fn index(&self, row: usize, col: usize) -> usize {
        debug_assert!(row < self.rows && col < self.cols);
        row * self.cols + col
    }

    /// The (row, column) of a unit.
    pub fn coords(&self, unit: usize) -> (usize, usize) {
        (unit / self.cols, unit % self.cols)
    }

    /// The unit's position in the plane: (column, row) on rectangular grids; on hexagonal
    /// grids odd rows are shifted by ½ and rows are √3/2 apart.
    pub fn position(&self, unit: usize) -> (f64, f64) {
        let (r, c) = self.coords(unit);
        match self.topology {
            Topology::Rectangular => (c as f64, r as f64),
            Topology::Hexagonal => (
                c as f64 + 0.5 * (r % 2) as f64,
                r as f64 * HEX_ROW_HEIGHT_SQ.sqrt(),
            ),
        }
    }

    /// Squared distance between two units (exact for neighbours: 1 or 2).
    pub fn squared_distance(&self, a: usize, b: usize) -> f64 {
        let (ra, ca) = self.coords(a);
        let (rb, cb) = self.coords(b);
        self.squared_offset_distance(ra, ca, rb, cb)
    }

    /// Distance between two units.
    pub fn distance(&self, a: usize, b: usize) -> f64 {
        self.squared_distance(a, b).sqrt()
    }

    fn squared_offset_distance(&self, ra: usize, ca: usize, rb: usize, cb: usize) -> f64 {
        self.offset_squared_distance(
            self.row_offset(ra, rb),
            self.column_offset_twice(ra, ca, rb, cb),
        )
    }

    /// The number of rows between rows `a` and `b` (the shorter way round on a torus).
    pub(crate) fn row_offset(&self, a: usize, b: usize) -> usize {
        let dr = a.abs_diff(b);
        if self.toroidal {
            dr.min(self.rows - dr)
        } else {
            dr
        }
    }

    /// Twice the horizontal distance between column `ca` of row `ra` and column `cb` of
    /// row `rb` (an integer: hexagonal rows are offset by halves), the shorter way round on
    /// a torus.
    pub(crate) fn column_offset_twice(&self, ra: usize, ca: usize, rb: usize, cb: usize) -> usize {
        let twice = 2 * cb as isize - 2 * ca as isize + self.column_shift_twice(ra, rb);
        let twice = twice.unsigned_abs();
        if self.toroidal {
            twice.min(2 * self.cols - twice)
        } else {
            twice
        }
    }

    /// Twice the horizontal shift of row `rb` relative to row `ra`: 0 on rectangular grids,
    /// −1, 0 or 1 on hexagonal grids (odd rows sit half a unit to the right).
    pub(crate) fn column_shift_twice(&self, ra: usize, rb: usize) -> isize {
        match self.topology {
            Topology::Rectangular => 0,
            Topology::Hexagonal => (rb % 2) as isize - (ra % 2) as isize,
        }
    }

    /// The squared distance of a row offset `dr` and a doubled column offset `dc2`.
    pub(crate) fn offset_squared_distance(&self, dr: usize, dc2: usize) -> f64 {
        let (dr, dc) = (dr as f64, dc2 as f64 / 2.0);
        dr * dr * self.row_height_sq() + dc * dc
    }

    /// The squared vertical distance between adjacent rows: 1, or ¾ on hexagonal grids.
    pub(crate) fn row_height_sq(&self) -> f64 {
        match self.topology {
            Topology::Rectangular => 1.0,
            Topology::Hexagonal => HEX_ROW_HEIGHT_SQ,
        }
    }

    /// Whether two distinct units are grid neighbours: the 8 around a unit on rectangular
    /// grids, the 6 at distance 1 on hexagonal grids, wrapping on toroidal grids.
    pub fn are_neighbours(&self, a: usize, b: usize) -> bool {
        if a == b {
            return false;
        }
        let d2 = self.squared_distance(a, b);
        match self.topology {
            Topology::Rectangular => d2 <= 2.0 + 1e-9,
            Topology::Hexagonal => d2 <= 1.0 + 1e-9,
        }
    }

    /// The neighbours of a unit, in increasing index order, without duplicates or the unit
    /// itself (small toroidal grids can wrap a neighbour onto itself).
    pub fn neighbours(&self, unit: usize) -> Vec<usize> {
        let mut out = Vec::with_capacity(8);
        self.for_each_within(unit, 1.5, |j, _| {
            if self.are_neighbours(unit, j) {
                out.push(j);
            }
        });
        out.sort_unstable();
        out
    }

    /// Calls `f(unit, squared_distance)` for every unit within `radius` of `centre`
    /// (the centre included), each unit once. Only a bounding box around the centre is
    /// scanned, so the cost is proportional to the radius squared, not to the map size.
    pub fn for_each_within(&self, centre: usize, radius: f64, mut f: impl FnMut(usize, f64)) {
        if radius.is_nan() || radius < 0.0 {
            return;
        }
        let (rc, cc) = self.coords(centre);
        // A hair of slack so that a radius computed as a square root (the diameter, say)
        // still reaches the unit it came from; callers' weights decide the exact edge.
        let r2 = radius * radius * (1.0 + 1e-12) + 1e-12;
        let row_step = match self.topology {
            Topology::Rectangular => 1.0,
            Topology::Hexagonal => HEX_ROW_HEIGHT_SQ.sqrt(),
        };
        let row_reach = (radius / row_step).floor().min(self.rows as f64) as usize;
        // Hexagonal rows are offset by up to one half: widen the column window by one.
        let col_reach = (radius.ceil().min(self.cols as f64)) as usize + 1;
        let rows = Window::new(rc, row_reach, self.rows, self.toroidal);
        let cols = Window::new(cc, col_reach, self.cols, self.toroidal);
        for r in rows.iter() {
            for c in cols.iter() {
                let d2 = self.squared_offset_distance(rc, cc, r, c);
                if d2 <= r2 {
                    f(r * self.cols + c, d2);
                }
            }
        }
    }

    /// The largest distance between two units of the grid.
    ///
    /// On planar grids the farthest pair is two corners; on toroidal grids every unit is
    /// equivalent to one in the first two rows, so scanning from those suffices.
    pub fn diameter(&self) -> f64 {
        let last_row = self.rows - 1;
        let last_col = self.cols - 1;
        let mut best = 0f64;
        if self.toroidal {
            let starts = [0, self.index(last_row.min(1), 0)];
            for a in starts {
                for b in 0..self.len() {
                    best = best.max(self.squared_distance(a, b));
                }
            }
        } else {
            let corners = [
                self.index(0, 0),
                self.index(0, last_col),
                self.index(last_row, 0),
                self.index(last_row, last_col),
            ];
            for a in corners {
                for b in corners {
                    best = best.max(self.squared_distance(a, b));
                }
            }
        }
        best.sqrt()
    }
}

/// A range of row or column indices around a centre, clipped on planar grids and wrapped
/// (each index once) on toroidal grids.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Window {
    start: isize,
    len: usize,
    size: usize,
    wrap: bool,
}

impl Window {
    pub(crate) fn new(centre: usize, reach: usize, size: usize, wrap: bool) -> Self {
        let centre = centre as isize;
        let reach = reach as isize;
        if wrap {
            let full = 2 * reach + 1;
            if full as usize >= size {
                Window {
                    start: 0,
                    len: size,
                    size,
                    wrap,
                }
            } else {
                Window {
                    start: centre - reach,
                    len: full as usize,
                    size,
                    wrap,
                }
            }
        } else {
            let lo = (centre - reach).max(0);
            let hi = (centre + reach).min(size as isize - 1);
            Window {
                start: lo,
                len: (hi - lo + 1) as usize,
                size,
                wrap,
            }
        }
    }

    pub(crate) fn iter(self) -> impl Iterator<Item = usize> {
        (0..self.len).map(move |i| {
            let v = self.start + i as isize;
            if self.wrap {
                v.rem_euclid(self.size as isize) as usize
            } else {
                v as usize
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangular_planar_neighbours_by_hand() {
        let g = Grid::rectangular(3, 4).unwrap();
        // corner (0,0): (0,1), (1,0), (1,1)
        assert_eq!(g.neighbours(0), vec![1, 4, 5]);
        // centre (1,1): all 8 around it
        assert_eq!(g.neighbours(5), vec![0, 1, 2, 4, 6, 8, 9, 10]);
        assert_eq!(g.distance(0, 11), (4.0f64 + 9.0).sqrt());
    }

    #[test]
    fn rectangular_toroidal_wraps() {
        let g = Grid::rectangular(3, 4).unwrap().into_toroidal().unwrap();
        // corner (0,0) wraps to (2,*) and (*,3)
        assert_eq!(g.neighbours(0), vec![1, 3, 4, 5, 7, 8, 9, 11]);
        assert_eq!(g.distance(0, 3), 1.0);
        assert_eq!(g.distance(0, 11), 2f64.sqrt());
        assert_eq!(g.squared_distance(0, 2), 4.0);
    }

    #[test]
    fn hexagonal_neighbours_are_at_distance_one() {
        let g = Grid::hexagonal(4, 5).unwrap();
        // even row 2, col 2 (unit 12): same row 11, 13; rows 1 and 3 are shifted right,
        // so their columns 1 and 2 touch it.
        assert_eq!(g.neighbours(12), vec![6, 7, 11, 13, 16, 17]);
        // odd row 1, col 2 (unit 7): rows 0 and 2 at columns 2 and 3.
        assert_eq!(g.neighbours(7), vec![2, 3, 6, 8, 12, 13]);
        for u in 0..g.len() {
            for n in g.neighbours(u) {
                assert_eq!(g.squared_distance(u, n), 1.0, "{u} -> {n}");
            }
        }
        // two rows down, same column: distance sqrt(3)
        assert!((g.distance(2, 12) - 3f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn hexagonal_toroidal_by_hand() {
        let g = Grid::hexagonal(4, 4).unwrap().into_toroidal().unwrap();
        // unit 0 (row 0, col 0): row 3 (odd, shifted) wraps above it: columns 3 and 0.
        assert_eq!(g.neighbours(0), vec![1, 3, 4, 7, 12, 15]);
        for u in 0..g.len() {
            assert_eq!(g.neighbours(u).len(), 6);
            for n in g.neighbours(u) {
                assert_eq!(g.squared_distance(u, n), 1.0);
            }
        }
        assert!(matches!(
            Grid::hexagonal(3, 4).unwrap().into_toroidal(),
            Err(SomError::OddHexTorus { rows: 3 })
        ));
    }

    #[test]
    fn line_has_two_neighbours() {
        let g = Grid::line(5).unwrap();
        assert_eq!(g.neighbours(0), vec![1]);
        assert_eq!(g.neighbours(2), vec![1, 3]);
    }

    #[test]
    fn zero_sized_grid_is_an_error() {
        assert_eq!(
            Grid::rectangular(0, 3),
            Err(SomError::ZeroSizedMap { rows: 0, cols: 3 })
        );
    }

    #[test]
    fn tiny_torus_has_no_duplicate_neighbours() {
        let g = Grid::rectangular(2, 2).unwrap().into_toroidal().unwrap();
        assert_eq!(g.neighbours(0), vec![1, 2, 3]);
        let g = Grid::rectangular(1, 1).unwrap().into_toroidal().unwrap();
        assert!(g.neighbours(0).is_empty());
    }

    #[test]
    fn within_matches_brute_force() {
        for grid in [
            Grid::rectangular(7, 9).unwrap(),
            Grid::rectangular(6, 5).unwrap().into_toroidal().unwrap(),
            Grid::hexagonal(7, 6).unwrap(),
            Grid::hexagonal(6, 7).unwrap().into_toroidal().unwrap(),
        ] {
            for centre in 0..grid.len() {
                for radius in [0.0, 0.5, 1.0, 1.5, 2.3, 3.7, 100.0] {
                    let mut got = Vec::new();
                    grid.for_each_within(centre, radius, |j, d2| {
                        assert_eq!(d2, grid.squared_distance(centre, j));
                        got.push(j)
                    });
                    got.sort_unstable();
                    let want: Vec<usize> = (0..grid.len())
                        .filter(|&j| grid.squared_distance(centre, j) <= radius * radius + 1e-9)
                        .collect();
                    assert_eq!(got, want, "{grid:?} centre {centre} radius {radius}");
                }
            }
        }
    }

    #[test]
    fn the_diameter_reaches_every_unit() {
        let g = Grid::rectangular(4, 6).unwrap().into_toroidal().unwrap();
        let mut count = 0;
        g.for_each_within(0, g.diameter(), |_, _| count += 1);
        assert_eq!(count, g.len());
    }

    #[test]
    fn diameter_is_the_largest_distance() {
        for grid in [
            Grid::rectangular(7, 9).unwrap(),
            Grid::rectangular(6, 5).unwrap().into_toroidal().unwrap(),
            Grid::hexagonal(7, 6).unwrap(),
            Grid::hexagonal(6, 7).unwrap().into_toroidal().unwrap(),
            Grid::line(4).unwrap(),
        ] {
            let mut max = 0f64;
            for a in 0..grid.len() {
                for b in 0..grid.len() {
                    max = max.max(grid.distance(a, b));
                }
            }
            assert!((grid.diameter() - max).abs() < 1e-12, "{grid:?}");
        }
    }
}

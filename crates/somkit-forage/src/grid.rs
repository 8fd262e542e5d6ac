//! The discrete workspace: cells, the eight unit moves and the districts.
//!
//! A workspace of width W and height H has the integer locations x ∈ 0..=W, y ∈ 0..=H:
//! (W + 1)·(H + 1) cells (651 for the paper's 20 × 30). A robot moves one cell per step in
//! one of eight directions, coded as in the paper's Fig. 3: 0 = east, then counter-clockwise
//! in steps of 45° (2 = north, 4 = west, 6 = south). Diagonal moves have length √2.
//!
//! The workspace is divided into `rows × cols` districts (the paper's N_d = 4 is 2 × 2, cut
//! at x = W/2 and y = H/2). Cells on a cut line belong to the right or upper district
//! (half-open intervals, reconstruction R11): with W = 20 and H = 30, x < 10 is left and
//! y ≥ 15 is upper. Districts are numbered like the paper's P1..P4: row by row from the top,
//! left to right.

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};

/// A grid location.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(from = "[i32; 2]", into = "[i32; 2]")]
pub struct Cell {
    /// Column, 0..=W.
    pub x: i32,
    /// Row, 0..=H (0 at the bottom).
    pub y: i32,
}

impl From<[i32; 2]> for Cell {
    fn from([x, y]: [i32; 2]) -> Self {
        Cell { x, y }
    }
}

impl From<Cell> for [i32; 2] {
    fn from(c: Cell) -> Self {
        [c.x, c.y]
    }
}

impl Cell {
    /// The cell (x, y).
    pub const fn new(x: i32, y: i32) -> Self {
        Cell { x, y }
    }

    /// The neighbour one move away in direction `d` (it may lie outside the workspace).
    pub fn step(self, d: Dir8) -> Cell {
        let (dx, dy) = d.offset();
        Cell::new(self.x + dx, self.y + dy)
    }

    /// Euclidean distance.
    pub fn distance(self, o: Cell) -> f64 {
        let dx = f64::from(self.x - o.x);
        let dy = f64::from(self.y - o.y);
        (dx * dx + dy * dy).sqrt()
    }

    /// Euclidean distance to a point.
    pub fn distance_to(self, (px, py): (f64, f64)) -> f64 {
        (f64::from(self.x) - px).hypot(f64::from(self.y) - py)
    }

    /// Chebyshev distance: the fewest unit moves between two cells on an open grid.
    pub fn chebyshev(self, o: Cell) -> i32 {
        (self.x - o.x).abs().max((self.y - o.y).abs())
    }
}

impl std::fmt::Display for Cell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({}, {})", self.x, self.y)
    }
}

/// One of the eight unit moves, with the paper's 3-bit codes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dir8 {
    /// Code 0 (A), 0°.
    East,
    /// Code 1 (B), 45°.
    NorthEast,
    /// Code 2 (C), 90°.
    North,
    /// Code 3 (D), 135°.
    NorthWest,
    /// Code 4 (E), 180°.
    West,
    /// Code 5 (F), 225°.
    SouthWest,
    /// Code 6 (G), 270°.
    South,
    /// Code 7 (H), 315°.
    SouthEast,
}

impl Dir8 {
    /// All eight, in code order.
    pub const ALL: [Dir8; 8] = [
        Dir8::East,
        Dir8::NorthEast,
        Dir8::North,
        Dir8::NorthWest,
        Dir8::West,
        Dir8::SouthWest,
        Dir8::South,
        Dir8::SouthEast,
    ];

    /// The direction of a 3-bit code (only the low three bits are read).
    ///
    /// ```
    /// use somkit_forage::Dir8;
    /// assert_eq!(Dir8::from_code(2), Dir8::North);
    /// assert_eq!(Dir8::from_code(5).offset(), (-1, -1));
    /// ```
    pub fn from_code(code: u64) -> Dir8 {
        Dir8::ALL[(code & 7) as usize]
    }

    /// The 3-bit code 0..=7.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// (dx, dy) of one move.
    pub fn offset(self) -> (i32, i32) {
        match self {
            Dir8::East => (1, 0),
            Dir8::NorthEast => (1, 1),
            Dir8::North => (0, 1),
            Dir8::NorthWest => (-1, 1),
            Dir8::West => (-1, 0),
            Dir8::SouthWest => (-1, -1),
            Dir8::South => (0, -1),
            Dir8::SouthEast => (1, -1),
        }
    }

    /// The move from `from` to an adjacent `to`, if they are adjacent.
    pub fn between(from: Cell, to: Cell) -> Option<Dir8> {
        Dir8::ALL.into_iter().find(|&d| from.step(d) == to)
    }

    /// Whether the move is diagonal.
    pub fn is_diagonal(self) -> bool {
        self.code() % 2 == 1
    }

    /// Length of the move: 1 or √2.
    pub fn length(self) -> f64 {
        if self.is_diagonal() {
            std::f64::consts::SQRT_2
        } else {
            1.0
        }
    }
}

/// The largest side accepted: 4095 cells, so every count fits comfortably.
pub const MAX_SIDE: i32 = 4095;

/// The W × H workspace (cells 0..=W × 0..=H).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Workspace {
    width: i32,
    height: i32,
}

impl Workspace {
    /// A workspace; W and H must lie in 1..=[`MAX_SIDE`].
    pub fn new(width: i64, height: i64) -> Result<Self> {
        let ok = |v: i64| (1..=i64::from(MAX_SIDE)).contains(&v);
        if !ok(width) || !ok(height) {
            return Err(ForageError::InvalidWorkspace {
                width,
                height,
                reason: "both sides must lie in 1..=4095",
            });
        }
        Ok(Workspace {
            width: width as i32,
            height: height as i32,
        })
    }

    /// The paper's 20 × 30 workspace.
    pub fn paper() -> Self {
        Workspace {
            width: 20,
            height: 30,
        }
    }

    /// W.
    pub fn width(&self) -> i32 {
        self.width
    }

    /// H.
    pub fn height(&self) -> i32 {
        self.height
    }

    /// Number of cells, (W + 1)·(H + 1).
    pub fn cells(&self) -> usize {
        (self.width as usize + 1) * (self.height as usize + 1)
    }

    /// Whether the cell lies in the workspace.
    pub fn contains(&self, c: Cell) -> bool {
        (0..=self.width).contains(&c.x) && (0..=self.height).contains(&c.y)
    }

    /// Row-major index of a cell inside the workspace.
    pub fn index(&self, c: Cell) -> usize {
        debug_assert!(self.contains(c));
        c.y as usize * (self.width as usize + 1) + c.x as usize
    }

    /// The cell of an index.
    pub fn cell(&self, index: usize) -> Cell {
        let w = self.width as usize + 1;
        Cell::new((index % w) as i32, (index / w) as i32)
    }

    /// Every cell, row by row from the bottom.
    pub fn all_cells(&self) -> impl Iterator<Item = Cell> + '_ {
        (0..self.cells()).map(|i| self.cell(i))
    }

    /// The centre p0 = (W/2, H/2).
    pub fn centre(&self) -> (f64, f64) {
        (f64::from(self.width) / 2.0, f64::from(self.height) / 2.0)
    }

    /// The diagonal √(W² + H²), which normalises the dispersion.
    pub fn diagonal(&self) -> f64 {
        f64::from(self.width).hypot(f64::from(self.height))
    }
}

/// The district split: `rows × cols` equal blocks (the paper's N_d = 4 is 2 × 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Districts {
    /// Rows of districts.
    pub rows: u32,
    /// Columns of districts.
    pub cols: u32,
}

impl Default for Districts {
    fn default() -> Self {
        Districts { rows: 2, cols: 2 }
    }
}

impl Districts {
    /// A split; both counts must be at least 1 and N_d = rows·cols at most 64.
    pub fn new(rows: u32, cols: u32) -> Result<Self> {
        let d = Districts { rows, cols };
        d.check()?;
        Ok(d)
    }

    /// Checks the counts.
    pub fn check(&self) -> Result<()> {
        if self.rows == 0 || self.cols == 0 || self.rows * self.cols > 64 {
            return Err(ForageError::InvalidParameter {
                name: "districts",
                value: format!("{} x {}", self.rows, self.cols),
                reason: "needs at least one row and one column, and at most 64 districts",
            });
        }
        Ok(())
    }

    /// N_d.
    pub fn count(&self) -> usize {
        (self.rows * self.cols) as usize
    }

    /// The district of a cell, 0-based (0 is the paper's P1, upper left). Cells outside the
    /// workspace count in the district of the nearest cell inside.
    ///
    /// ```
    /// use somkit_forage::{Cell, Districts, Workspace};
    /// let (ws, d) = (Workspace::paper(), Districts::default());
    /// assert_eq!(d.of(&ws, Cell::new(9, 15)), 0); // P1: x < 10, y ≥ 15
    /// assert_eq!(d.of(&ws, Cell::new(10, 15)), 1); // P2
    /// assert_eq!(d.of(&ws, Cell::new(9, 14)), 2); // P3
    /// assert_eq!(d.of(&ws, Cell::new(20, 0)), 3); // P4
    /// ```
    pub fn of(&self, ws: &Workspace, c: Cell) -> usize {
        let x = i64::from(c.x.clamp(0, ws.width()));
        let y = i64::from(c.y.clamp(0, ws.height()));
        let col =
            ((x * i64::from(self.cols)) / i64::from(ws.width())).min(i64::from(self.cols) - 1);
        let row =
            ((y * i64::from(self.rows)) / i64::from(ws.height())).min(i64::from(self.rows) - 1);
        ((i64::from(self.rows) - 1 - row) * i64::from(self.cols) + col) as usize
    }

    /// The x positions of the vertical cut lines.
    pub fn cuts_x(&self, ws: &Workspace) -> Vec<f64> {
        (1..self.cols)
            .map(|c| f64::from(ws.width()) * f64::from(c) / f64::from(self.cols))
            .collect()
    }

    /// The y positions of the horizontal cut lines.
    pub fn cuts_y(&self, ws: &Workspace) -> Vec<f64> {
        (1..self.rows)
            .map(|r| f64::from(ws.height()) * f64::from(r) / f64::from(self.rows))
            .collect()
    }
}

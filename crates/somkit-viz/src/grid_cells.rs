//! Cell geometry: where each unit of a grid is drawn, in pixels.
//!
//! Rectangular grids draw unit squares centred on (column, row); hexagonal grids draw
//! pointy-top hexagons centred on `Grid::position`, whose width (1) and row pitch (√3/2)
//! make them tile exactly. Row 0 is at the top, like an image. The whole grid is scaled
//! uniformly (equal aspect) and centred in the area it is given.

use somkit::{Grid, Topology};

/// Circumradius of a hexagon of width 1: 1/√3.
const HEX_R: f64 = 0.577_350_269_189_625_8;

/// Pixel polygons and centres of every unit of a grid.
#[derive(Debug, Clone)]
pub(crate) struct CellLayout {
    /// Corner points of each unit's cell, in pixels relative to the area's top-left.
    pub cells: Vec<Vec<(i32, i32)>>,
    /// Centre of each unit's cell, in pixels.
    pub centres: Vec<(i32, i32)>,
    /// Pixels per unit of grid distance (the width of a cell).
    pub scale: f64,
    /// Pixel bounding box of the drawn cells: (left, top, right, bottom).
    pub bounds: (i32, i32, i32, i32),
}

impl CellLayout {
    /// Fits `grid` into an area of `(w, h)` pixels.
    pub fn fit(grid: &Grid, (w, h): (u32, u32)) -> CellLayout {
        let hex = grid.topology() == Topology::Hexagonal;
        // Corner offsets of a cell around its centre, in grid units (y points down).
        let corners: &[(f64, f64)] = if hex {
            &[
                (0.0, -HEX_R),
                (0.5, -HEX_R / 2.0),
                (0.5, HEX_R / 2.0),
                (0.0, HEX_R),
                (-0.5, HEX_R / 2.0),
                (-0.5, -HEX_R / 2.0),
            ]
        } else {
            &[(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
        };
        let positions: Vec<(f64, f64)> = (0..grid.len()).map(|u| grid.position(u)).collect();
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for &(px, py) in &positions {
            for &(dx, dy) in corners {
                x0 = x0.min(px + dx);
                x1 = x1.max(px + dx);
                y0 = y0.min(py + dy);
                y1 = y1.max(py + dy);
            }
        }
        let (bw, bh) = (x1 - x0, y1 - y0);
        let scale = (f64::from(w) / bw).min(f64::from(h) / bh);
        let ox = (f64::from(w) - bw * scale) / 2.0;
        let oy = (f64::from(h) - bh * scale) / 2.0;
        let to_px = |x: f64, y: f64| {
            (
                (ox + (x - x0) * scale).round() as i32,
                (oy + (y - y0) * scale).round() as i32,
            )
        };
        let cells = positions
            .iter()
            .map(|&(px, py)| {
                corners
                    .iter()
                    .map(|&(dx, dy)| to_px(px + dx, py + dy))
                    .collect()
            })
            .collect();
        let centres = positions.iter().map(|&(px, py)| to_px(px, py)).collect();
        let (l, t) = to_px(x0, y0);
        let (r, b) = to_px(x1, y1);
        CellLayout {
            cells,
            centres,
            scale,
            bounds: (l, t, r, b),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangular_cells_share_edges() {
        let g = Grid::rectangular(3, 4).unwrap();
        let l = CellLayout::fit(&g, (400, 300));
        assert_eq!(l.scale, 100.0);
        assert_eq!(l.cells[0], vec![(0, 0), (100, 0), (100, 100), (0, 100)]);
        assert_eq!(l.cells[1][0], l.cells[0][1]);
        assert_eq!(l.bounds, (0, 0, 400, 300));
    }

    #[test]
    fn hexagons_tile_without_gaps() {
        let g = Grid::hexagonal(4, 5).unwrap();
        let l = CellLayout::fit(&g, (600, 600));
        // Right-hand neighbour shares the two right corners.
        assert_eq!(l.cells[1][5], l.cells[0][1]);
        assert_eq!(l.cells[1][4], l.cells[0][2]);
        // Unit (1, 0) is shifted right by half a cell and sits below units 0 and 1.
        let below = g.index(1, 0);
        assert_eq!(l.cells[below][0], l.cells[0][2]);
        assert_eq!(l.cells[below][5], l.cells[0][3]);
        let (left, _, right, _) = l.bounds;
        assert!(left >= 0 && right <= 600);
    }

    #[test]
    fn a_single_unit_fits() {
        let g = Grid::rectangular(1, 1).unwrap();
        let l = CellLayout::fit(&g, (50, 80));
        assert_eq!(l.centres[0], (25, 40));
    }
}

//! Safe area arithmetic: margins and splits that never turn an area inside out, however
//! small the picture (plotters itself would produce inverted rectangles and overflow).

use plotters::coord::Shift;
use plotters::prelude::*;

/// Shrinks a pair of margins so that together they leave at least one pixel of `room`.
fn fit_pair(a: u32, b: u32, room: u32) -> (u32, u32) {
    let total = u64::from(a) + u64::from(b);
    let max = u64::from(room.saturating_sub(1));
    if total <= max {
        (a, b)
    } else {
        let a2 = (u64::from(a) * max / total.max(1)) as u32;
        let b2 = (max as u32).saturating_sub(a2).min(b);
        (a2, b2)
    }
}

/// `area` less the given margins, the margins shrunk if the area is too small for them.
pub(crate) fn inset<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    top: u32,
    bottom: u32,
    left: u32,
    right: u32,
) -> DrawingArea<DB, Shift> {
    let (w, h) = area.dim_in_pixel();
    let (left, right) = fit_pair(left, right, w);
    let (top, bottom) = fit_pair(top, bottom, h);
    area.margin(top, bottom, left, right)
}

/// The same margin on every side (see [`inset`]).
pub(crate) fn inset_all<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: u32,
) -> DrawingArea<DB, Shift> {
    inset(area, m, m, m, m)
}

/// Splits `area` into the top `y` pixels (clamped to its height) and the rest.
pub(crate) fn split_v<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    y: u32,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    let (_, h) = area.dim_in_pixel();
    area.split_vertically(y.min(h) as i32)
}

/// Splits `area` into the left `x` pixels (clamped to its width) and the rest.
pub(crate) fn split_h<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x: u32,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    let (w, _) = area.dim_in_pixel();
    area.split_horizontally(x.min(w) as i32)
}

/// Sizes around a chart's plotting area, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ChartFrame {
    /// Margin on every side but the right.
    pub margin: u32,
    /// Extra margin on the right (room for the last x tick label).
    pub right: u32,
    /// Height of the x label area (ticks and caption).
    pub x_area: u32,
    /// Width of the y label area (ticks and caption).
    pub y_area: u32,
}

impl ChartFrame {
    /// The frame, scaled down so that it takes at most 60 % of each side of `(w, h)`.
    pub fn fit(self, (w, h): (u32, u32)) -> ChartFrame {
        let horizontal = f64::from(2 * self.margin + self.right + self.y_area);
        let vertical = f64::from(2 * self.margin + self.x_area);
        let fx = (0.6 * f64::from(w) / horizontal.max(1.0)).min(1.0);
        let fy = (0.6 * f64::from(h) / vertical.max(1.0)).min(1.0);
        let f = fx.min(fy);
        let s = |v: u32| (f64::from(v) * f).floor() as u32;
        ChartFrame {
            margin: s(self.margin),
            right: s(self.right),
            x_area: s(self.x_area),
            y_area: s(self.y_area),
        }
    }

    /// A chart builder on `area` with this frame.
    pub fn builder<'a, 'b, DB: DrawingBackend>(
        &self,
        area: &'a DrawingArea<DB, Shift>,
    ) -> ChartBuilder<'a, 'b, DB> {
        let mut b = ChartBuilder::on(area);
        b.margin(self.margin)
            .margin_right(self.margin + self.right)
            .x_label_area_size(self.x_area)
            .y_label_area_size(self.y_area);
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margins_shrink_to_fit() {
        assert_eq!(fit_pair(10, 10, 100), (10, 10));
        let (a, b) = fit_pair(10, 30, 16);
        assert!(a + b <= 15);
        assert_eq!(fit_pair(5, 5, 0), (0, 0));
    }

    #[test]
    fn frames_shrink_to_fit() {
        let f = ChartFrame {
            margin: 10,
            right: 20,
            x_area: 40,
            y_area: 60,
        };
        assert_eq!(f.fit((1000, 1000)), f);
        let small = f.fit((50, 50));
        assert!(2 * small.margin + small.right + small.y_area <= 30);
    }
}

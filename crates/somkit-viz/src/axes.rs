//! Shared pieces of the x-y charts: legend corners, padded axis ranges, tick labels and the
//! room the axis labels need.

use std::ops::Range;

use plotters::chart::{MeshStyle, SeriesLabelPosition};
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::palette::{INK, MESH_BOLD, MESH_LIGHT};
use crate::text::{font, width};

/// Largest magnitude a chart coordinate may have: beyond it, padding and tick arithmetic
/// could overflow. Log axes also need values of at least `1 / COORD_LIMIT`.
pub const COORD_LIMIT: f64 = 1e150;

/// Whether `v` can be drawn on a chart axis (linear, or log when `log`).
pub(crate) fn drawable(v: f64, log: bool) -> bool {
    if log {
        v.is_finite() && (1.0 / COORD_LIMIT..=COORD_LIMIT).contains(&v)
    } else {
        v.is_finite() && v.abs() <= COORD_LIMIT
    }
}

/// Fails unless every value can be drawn on a linear axis: finite and within
/// ±[`COORD_LIMIT`]. The error names the first value that is not, by its position in
/// `values` and its value.
pub(crate) fn check_drawable(
    what: &'static str,
    values: impl IntoIterator<Item = f64>,
) -> crate::error::Result<()> {
    match values
        .into_iter()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && v.abs() <= COORD_LIMIT))
    {
        Some((index, value)) => Err(crate::error::VizError::InvalidInput {
            what,
            reason: format!(
                "value {index} ({value:e}) is not finite or beyond ±{COORD_LIMIT:e}, the largest magnitude a picture can draw"
            ),
        }),
        None => Ok(()),
    }
}

/// Fails unless every point can be drawn: both coordinates finite and within
/// ±[`COORD_LIMIT`]. The error names the first point that is not, by its index and value.
pub(crate) fn check_drawable_points(
    what: &'static str,
    points: &[(f64, f64)],
) -> crate::error::Result<()> {
    let drawable = |v: f64| v.is_finite() && v.abs() <= COORD_LIMIT;
    match points
        .iter()
        .enumerate()
        .find(|(_, p)| !(drawable(p.0) && drawable(p.1)))
    {
        Some((index, &(x, y))) => {
            let short = |v: f64| {
                if v == 0.0 || (1e-4..1e6).contains(&v.abs()) {
                    v.to_string()
                } else {
                    format!("{v:e}")
                }
            };
            Err(crate::error::VizError::InvalidInput {
                what,
                reason: format!(
                    "point {index} at ({}, {}) is not finite or beyond ±{COORD_LIMIT:e}, the largest magnitude a picture can draw",
                    short(x),
                    short(y)
                ),
            })
        }
        None => Ok(()),
    }
}

/// Where a chart's legend sits, inside the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Corner {
    /// The corner that hides the least data (the default; top right on a tie).
    #[default]
    Auto,
    /// Top right.
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

impl Corner {
    /// The plotters position of a fixed corner (`Auto` must be resolved first; it falls back
    /// to the top right).
    pub(crate) fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::Auto | Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
}

/// Resolves `Auto` to the corner whose legend box (`box_w` × `box_h`, as fractions of the
/// plotting area) covers the fewest of `points` (in plotting-area fractions, y up).
pub(crate) fn resolve_corner(
    corner: Corner,
    points: &[(f64, f64)],
    (box_w, box_h): (f64, f64),
) -> Corner {
    if corner != Corner::Auto {
        return corner;
    }
    let candidates = [
        (Corner::UpperRight, 1.0 - box_w, 1.0 - box_h),
        (Corner::UpperLeft, 0.0, 1.0 - box_h),
        (Corner::LowerRight, 1.0 - box_w, 0.0),
        (Corner::LowerLeft, 0.0, 0.0),
    ];
    let covered = |&(_, x0, y0): &(Corner, f64, f64)| {
        points
            .iter()
            .filter(|&&(x, y)| x >= x0 && x <= x0 + box_w && y >= y0 && y <= y0 + box_h)
            .count()
    };
    // `min_by_key` keeps the first of equal counts, so ties go to the top right.
    candidates
        .iter()
        .min_by_key(|c| covered(c))
        .map_or(Corner::UpperRight, |c| c.0)
}

/// The legend's box as fractions of a plotting area of `(pw, ph)` pixels, for `labels` at
/// `size` pixels with a swatch of `swatch` pixels (plotters' legend layout), margin included.
pub(crate) fn legend_box<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labels: &[&str],
    size: f64,
    swatch: u32,
    (pw, ph): (u32, u32),
) -> (f64, f64) {
    let widest = labels
        .iter()
        .map(|l| width(area, l, size))
        .max()
        .unwrap_or(0);
    let w = f64::from(widest + swatch) + 30.0;
    let h = labels.len() as f64 * (size + 8.0) + 22.0;
    (
        (w / f64::from(pw.max(1))).min(1.0),
        (h / f64::from(ph.max(1))).min(1.0),
    )
}

/// Points along the polyline `points` (already in plotting-area fractions), about every
/// 1/100 of the area, so that a line crossing a box counts even between its vertices.
pub(crate) fn densify(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(points.len() * 4);
    for w in points.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let steps = (((x1 - x0).abs().max((y1 - y0).abs())) * 100.0)
            .ceil()
            .clamp(1.0, 200.0) as usize;
        for i in 0..steps {
            let t = i as f64 / steps as f64;
            out.push((x0 + t * (x1 - x0), y0 + t * (y1 - y0)));
        }
    }
    out.extend(points.last());
    out
}

/// The range `lo..=hi` padded by `frac` of its span on both sides (a point is widened).
pub(crate) fn padded((lo, hi): (f64, f64), frac: f64) -> (f64, f64) {
    if hi > lo {
        let pad = (hi - lo) * frac;
        (lo - pad, hi + pad)
    } else {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - pad, hi + pad)
    }
}

/// The positive range `lo..=hi` padded by a factor on a log axis (a point is widened).
pub(crate) fn padded_log((lo, hi): (f64, f64)) -> (f64, f64) {
    if hi > lo {
        let f = (hi / lo).powf(0.04);
        (lo / f, hi * f)
    } else {
        (lo / 2.0, hi * 2.0)
    }
}

/// A tick label on a log axis: plain numbers between 0.001 and 100 000, else scientific.
pub(crate) fn log_tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if (1e-3..1e5).contains(&a) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{v:.0e}")
    }
}

/// A logarithmic axis over a positive range whose key points never repeat (plotters'
/// own log axis lists each power of ten twice when it fills in the values between).
pub(crate) struct LogAxis {
    inner: LogCoord<f64>,
    /// At most three decades: every 1..9 × 10^k is a key point, 1, 2 and 5 are labelled.
    dense: bool,
}

impl LogAxis {
    /// A log axis over `lo..hi` (both positive).
    pub fn new(lo: f64, hi: f64) -> LogAxis {
        LogAxis {
            inner: (lo..hi).log_scale().into(),
            dense: (hi / lo).log10() <= 3.0,
        }
    }

    /// The number of key points to ask for (pass it to `x_labels` / `y_labels`).
    pub fn label_count(&self) -> usize {
        let Range { start, end } = self.inner.range();
        if self.dense {
            ((end / start).log10().max(0.0).floor() as usize + 1) * 10
        } else {
            10
        }
    }

    /// Whether the axis wants light grid lines between its key points.
    pub fn light_lines(&self) -> usize {
        if self.dense {
            0
        } else {
            8
        }
    }

    /// The label of a key point: empty for the in-between values of a dense axis.
    pub fn label(&self, v: f64) -> String {
        let mantissa = v / 10f64.powf(v.log10().floor());
        let m = mantissa.round();
        let nice = (mantissa - m).abs() < 1e-6 && (m == 1.0 || m == 2.0 || m == 5.0 || m == 10.0);
        if !self.dense || nice {
            log_tick(v)
        } else {
            String::new()
        }
    }
}

impl Ranged for LogAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let mut points = self.inner.key_points(hint);
        points.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs());
        points
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

impl ValueFormatter<f64> for LogAxis {
    fn format(value: &f64) -> String {
        log_tick(*value)
    }
}

/// Width of the left label area: the widest of `ticks` plus room for the rotated axis
/// caption.
pub(crate) fn y_label_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ticks: &[String],
    size: f64,
) -> u32 {
    let widest = ticks
        .iter()
        .map(|t| width(area, t, size))
        .max()
        .unwrap_or(0);
    widest + (size * 1.9) as u32 + 8
}

/// The minimum and maximum of the finite values (`None` if there are none).
pub(crate) fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// The look every x-y chart's mesh shares: ink-coloured axes, tick labels at 0.85 × `text`
/// pixels and axis names at `text`, and light grey grid lines. Each chart adds its own
/// labels, counts and formatters.
pub(crate) fn style_mesh<'m, 'a, 'b, X, Y, XT, YT, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    text: f64,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged<ValueType = XT> + ValueFormatter<XT>,
    Y: Ranged<ValueType = YT> + ValueFormatter<YT>,
    DB: DrawingBackend,
{
    mesh.label_style(font(text * 0.85).color(&INK))
        .axis_desc_style(font(text).color(&INK))
        .axis_style(INK)
        .light_line_style(MESH_LIGHT)
        .bold_line_style(MESH_BOLD)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_never_empty() {
        assert_eq!(padded((0.0, 10.0), 0.1), (-1.0, 11.0));
        let (lo, hi) = padded((5.0, 5.0), 0.1);
        assert!(lo < 5.0 && hi > 5.0);
        let (lo, hi) = padded_log((3.0, 3.0));
        assert!(lo < 3.0 && hi > 3.0 && lo > 0.0);
        assert_eq!(finite_range([f64::NAN, 2.0, -1.0]), Some((-1.0, 2.0)));
        assert_eq!(finite_range([f64::INFINITY]), None);
    }

    #[test]
    fn auto_legend_avoids_the_data() {
        let falling = densify(&[(0.0, 1.0), (1.0, 0.0)]);
        let c = resolve_corner(Corner::Auto, &falling, (0.3, 0.2));
        assert!(c == Corner::UpperRight || c == Corner::LowerLeft);
        let rising = densify(&[(0.0, 0.0), (1.0, 1.0)]);
        assert_eq!(
            resolve_corner(Corner::Auto, &rising, (0.3, 0.2)),
            Corner::UpperLeft
        );
        assert_eq!(
            resolve_corner(Corner::LowerLeft, &rising, (0.3, 0.2)),
            Corner::LowerLeft
        );
    }

    #[test]
    fn log_axis_key_points_do_not_repeat_powers_of_ten() {
        let axis = LogAxis::new(0.01, 0.8);
        let points = axis.key_points(axis.label_count());
        assert!(
            points.windows(2).all(|w| w[1] > w[0] * (1.0 + 1e-9)),
            "{points:?}"
        );
        assert!(points.iter().any(|&p| (p - 0.1).abs() < 1e-12));
        assert_eq!(axis.label(0.02), "0.02");
        assert_eq!(axis.label(0.03), "");
        assert_eq!(axis.light_lines(), 0);
        let wide = LogAxis::new(1e-6, 1e3);
        assert_eq!(wide.label(3e-5), "3e-5");
    }

    #[test]
    fn log_ticks_are_short() {
        assert_eq!(log_tick(0.01), "0.01");
        assert_eq!(log_tick(100.0), "100");
        assert_eq!(log_tick(1e-6), "1e-6");
    }
}

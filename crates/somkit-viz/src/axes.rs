//! Shared pieces of the x-y charts: legend corners, padded axis ranges, tick labels and the
//! room the axis labels need.

use plotters::chart::SeriesLabelPosition;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::text::width;

/// Where a chart's legend sits, inside the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Corner {
    /// Top right (the default).
    #[default]
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

impl Corner {
    pub(crate) fn position(self) -> SeriesLabelPosition {
        match self {
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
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

/// Width of the left label area: the widest of `ticks` plus room for the rotated axis
/// caption.
pub(crate) fn y_label_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ticks: &[String],
    size: f64,
) -> u32 {
    let widest = ticks.iter().map(|t| width(area, t, size)).max().unwrap_or(0);
    widest + (size * 2.6) as u32 + 8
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
    fn log_ticks_are_short() {
        assert_eq!(log_tick(0.01), "0.01");
        assert_eq!(log_tick(100.0), "100");
        assert_eq!(log_tick(1e-6), "1e-6");
    }
}

//! Quantile-quantile plots: theoretical against sample quantiles, with a reference line.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::{drawable, finite_range, padded, style_mesh, y_label_width};
use crate::error::{Result, VizError};
use crate::layout::ChartFrame;
use crate::output::{render, Scene};
use crate::palette;
use crate::text::{axis_formatter, draw_title, label_size, title_size};
use crate::validate;

/// The straight line drawn for comparison on a QQ plot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ReferenceLine {
    /// Through the first and third quartiles of both sets (R's `qqline`; the default).
    /// Falls back to the identity when the theoretical quartiles coincide.
    #[default]
    Quartiles,
    /// The line y = x.
    Identity,
    /// The line y = intercept + slope · x.
    Line {
        /// Value at x = 0.
        intercept: f64,
        /// Rise per unit of x.
        slope: f64,
    },
    /// No line.
    None,
}

/// Options of [`draw_qq`].
#[derive(Debug, Clone, PartialEq)]
pub struct QqOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Caption of the x axis.
    pub x_label: String,
    /// Caption of the y axis.
    pub y_label: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// The comparison line.
    pub reference: ReferenceLine,
}

impl Default for QqOptions {
    fn default() -> Self {
        QqOptions {
            title: String::new(),
            x_label: "theoretical quantiles".into(),
            y_label: "sample quantiles".into(),
            size: (700, 700),
            reference: ReferenceLine::Quartiles,
        }
    }
}

/// Draws the points (`theoretical[i]`, `sample[i]`) and the reference line.
///
/// Pairs with a non-finite value (or one beyond ±[`COORD_LIMIT`](crate::COORD_LIMIT)) are
/// skipped. Fails when the lengths differ, when no pair
/// is finite, or when a given reference line is not finite.
pub fn draw_qq(
    path: impl AsRef<Path>,
    theoretical: &[f64],
    sample: &[f64],
    options: &QqOptions,
) -> Result<()> {
    validate::length("sample", theoretical.len(), sample.len())?;
    let points: Vec<(f64, f64)> = theoretical
        .iter()
        .zip(sample)
        .map(|(&t, &s)| (t, s))
        .filter(|&(t, s)| drawable(t, false) && drawable(s, false))
        .collect();
    validate::non_empty("quantile pairs (finite)", points.len())?;
    let line = match options.reference {
        ReferenceLine::None => None,
        ReferenceLine::Identity => Some((0.0, 1.0)),
        ReferenceLine::Line { intercept, slope } => {
            if !(intercept.is_finite() && slope.is_finite()) {
                return Err(VizError::InvalidInput {
                    what: "reference",
                    reason: format!("intercept {intercept} and slope {slope} must be finite"),
                });
            }
            Some((intercept, slope))
        }
        ReferenceLine::Quartiles => Some(quartile_line(&points)),
    };
    let scene = QqScene {
        points,
        line,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

/// The `q` quantile of sorted values, by linear interpolation.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let i = pos.floor() as usize;
    let j = (i + 1).min(sorted.len() - 1);
    sorted[i] + (pos - i as f64) * (sorted[j] - sorted[i])
}

/// (intercept, slope) of the line through the quartile pairs.
fn quartile_line(points: &[(f64, f64)]) -> (f64, f64) {
    let mut t: Vec<f64> = points.iter().map(|p| p.0).collect();
    let mut s: Vec<f64> = points.iter().map(|p| p.1).collect();
    t.sort_by(f64::total_cmp);
    s.sort_by(f64::total_cmp);
    let (t1, t3) = (quantile(&t, 0.25), quantile(&t, 0.75));
    let (s1, s3) = (quantile(&s, 0.25), quantile(&s, 0.75));
    if t3 > t1 {
        let slope = (s3 - s1) / (t3 - t1);
        (s1 - slope * t1, slope)
    } else {
        (0.0, 1.0)
    }
}

/// The part of the line y = a + b·x inside the box, as its two end points.
fn clip_line(
    a: f64,
    b: f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Option<[(f64, f64); 2]> {
    let (lo, hi) = if b == 0.0 {
        if a < y0 || a > y1 {
            return None;
        }
        (x0, x1)
    } else {
        let (xa, xb) = ((y0 - a) / b, (y1 - a) / b);
        (x0.max(xa.min(xb)), x1.min(xa.max(xb)))
    };
    (lo < hi).then_some([(lo, a + b * lo), (hi, a + b * hi)])
}

struct QqScene<'a> {
    points: Vec<(f64, f64)>,
    line: Option<(f64, f64)>,
    options: &'a QqOptions,
}

impl Scene for QqScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let text = label_size(o.size);
        let xr = finite_range(self.points.iter().map(|p| p.0)).unwrap_or((0.0, 1.0));
        let yr = finite_range(self.points.iter().map(|p| p.1)).unwrap_or((0.0, 1.0));
        let (x0, x1) = padded(xr, 0.05);
        let (y0, y1) = padded(yr, 0.05);
        let x_fmt = axis_formatter(x0, x1, 8);
        let y_fmt = axis_formatter(y0, y1, 8);
        let samples = vec![y_fmt(&y0), y_fmt(&y1)];
        let frame = ChartFrame {
            margin: ((text * 0.8) as u32).max(8),
            right: (text * 1.6) as u32,
            x_area: (text * 3.2) as u32,
            y_area: y_label_width(&body, &samples, text),
        }
        .fit(body.dim_in_pixel());
        let mut chart = frame.builder(&body).build_cartesian_2d(x0..x1, y0..y1)?;
        style_mesh(&mut chart.configure_mesh(), text)
            .x_desc(o.x_label.as_str())
            .y_desc(o.y_label.as_str())
            .x_labels(8)
            .y_labels(8)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()?;
        if let Some(segment) = self
            .line
            .and_then(|(a, b)| clip_line(a, b, (x0, x1), (y0, y1)))
        {
            chart.draw_series(LineSeries::new(segment, palette::ROBOT.stroke_width(2)))?;
        }
        let r = if self.points.len() > 2000 { 2 } else { 3 };
        chart.draw_series(
            self.points
                .iter()
                .map(|&p| Circle::new(p, r, palette::series(0).mix(0.7).filled())),
        )?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quartile_line_of_a_scaled_sample() {
        let points: Vec<(f64, f64)> = (0..11).map(|i| (i as f64, 3.0 + 2.0 * i as f64)).collect();
        let (a, b) = quartile_line(&points);
        assert!((a - 3.0).abs() < 1e-12 && (b - 2.0).abs() < 1e-12);
        assert_eq!(quartile_line(&[(1.0, 5.0)]), (0.0, 1.0));
    }

    #[test]
    fn the_reference_line_is_clipped_to_the_box() {
        let [p, q] = clip_line(0.0, 2.0, (-1.0, 1.0), (-1.0, 1.0)).unwrap();
        assert_eq!((p, q), ((-0.5, -1.0), (0.5, 1.0)));
        assert!(clip_line(5.0, 0.0, (0.0, 1.0), (0.0, 1.0)).is_none());
        assert_eq!(
            clip_line(0.5, 0.0, (0.0, 1.0), (0.0, 1.0)).unwrap()[1],
            (1.0, 0.5)
        );
    }
}

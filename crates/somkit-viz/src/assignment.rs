//! Assignment plots: robots, targets, who goes where, and the robots' trajectories, on
//! axes of equal scale.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::{check_drawable, check_drawable_points, finite_range, style_mesh, y_label_width};
use crate::error::{Result, VizError};
use crate::labels::{place_labels, Box2, LabelItem};
use crate::layout::{inset, split_h, ChartFrame};
use crate::legend::{draw_legend, legend_width, Swatch};
use crate::output::{render, Scene};
use crate::palette;
use crate::text::{axis_formatter, draw_title, font, label_size, title_size, width};
use crate::validate;

/// Options of [`draw_assignment`].
#[derive(Debug, Clone, PartialEq)]
pub struct AssignmentOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Total cost, shown in the title when given.
    pub cost: Option<f64>,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Write R0..R(K-1) next to the robots and T0..T(M-1) next to the targets.
    pub labels: bool,
    /// How many trajectories the legend names at most (the rest are summarised).
    pub max_legend_paths: usize,
}

impl Default for AssignmentOptions {
    fn default() -> Self {
        AssignmentOptions {
            title: String::new(),
            cost: None,
            size: (900, 720),
            labels: true,
            max_legend_paths: 12,
        }
    }
}

/// Dark red of the robots' labels.
const ROBOT_TEXT: RGBColor = RGBColor(0x8b, 0x10, 0x10);
/// Dark green of the targets' labels.
const TARGET_TEXT: RGBColor = RGBColor(0x14, 0x5a, 0x14);
/// Grey of the robot-to-target lines.
const LINK: RGBColor = RGBColor(90, 90, 90);

/// Draws robots (red dots) and targets (green squares), a dashed line from each robot to
/// its target `assigned[robot]`, and each robot's trajectory in its own colour, with a
/// legend. Both axes have the same scale.
///
/// `assigned` holds one target index per robot, or is empty for no lines; `trajectories`
/// holds one polyline per robot, or is empty. Fails when there are no robots or no
/// targets, a coordinate is not finite (or beyond ±[`COORD_LIMIT`](crate::COORD_LIMIT)),
/// `assigned` or `trajectories` has neither 0 nor K entries, or an assigned target is not
/// below M.
pub fn draw_assignment(
    path: impl AsRef<Path>,
    robots: &[(f64, f64)],
    targets: &[(f64, f64)],
    assigned: &[usize],
    trajectories: &[Vec<(f64, f64)>],
    options: &AssignmentOptions,
) -> Result<()> {
    validate::non_empty("robots", robots.len())?;
    validate::non_empty("targets", targets.len())?;
    validate::finite("robots", robots.iter().flat_map(|p| [p.0, p.1]))?;
    validate::finite("targets", targets.iter().flat_map(|p| [p.0, p.1]))?;
    if !assigned.is_empty() {
        validate::length("assigned", robots.len(), assigned.len())?;
        if let Some((robot, &t)) = assigned
            .iter()
            .enumerate()
            .find(|(_, &t)| t >= targets.len())
        {
            return Err(VizError::InvalidInput {
                what: "assigned",
                reason: format!(
                    "robot {robot} is assigned target {t}, but there are {} targets",
                    targets.len()
                ),
            });
        }
    }
    check_drawable_points("robots", robots)?;
    check_drawable_points("targets", targets)?;
    if !trajectories.is_empty() {
        validate::length("trajectories", robots.len(), trajectories.len())?;
        for path in trajectories {
            validate::finite("trajectories", path.iter().flat_map(|p| [p.0, p.1]))?;
            check_drawable("trajectories", path.iter().flat_map(|p| [p.0, p.1]))?;
        }
    }
    if let Some(c) = options.cost {
        validate::finite("cost", [c])?;
    }
    let scene = AssignmentScene {
        robots,
        targets,
        assigned,
        trajectories,
        options,
    };
    render(path.as_ref(), options.size, &scene)
}

struct AssignmentScene<'a> {
    robots: &'a [(f64, f64)],
    targets: &'a [(f64, f64)],
    assigned: &'a [usize],
    trajectories: &'a [Vec<(f64, f64)>],
    options: &'a AssignmentOptions,
}

/// The title with the cost appended.
fn title_with_cost(title: &str, cost: Option<f64>) -> String {
    match cost {
        None => title.to_string(),
        Some(c) => {
            let c = if c.abs() < 1e6 {
                format!("{c:.2}")
            } else {
                format!("{c:.3e}")
            };
            if title.is_empty() {
                format!("cost {c}")
            } else {
                format!("{title} (cost {c})")
            }
        }
    }
}

impl AssignmentScene<'_> {
    fn legend_entries(&self) -> Vec<(Swatch, String)> {
        let mut entries = vec![
            (Swatch::Dot(palette::ROBOT), "robot".to_string()),
            (Swatch::Square(palette::TARGET), "target".to_string()),
        ];
        if !self.assigned.is_empty() {
            entries.push((Swatch::Dashed(LINK), "assignment".to_string()));
        }
        let k = self.trajectories.len();
        let shown = if k > self.options.max_legend_paths {
            self.options.max_legend_paths.saturating_sub(1)
        } else {
            k
        };
        for i in 0..shown {
            entries.push((Swatch::Line(palette::path(i)), format!("path R{i}")));
        }
        if shown < k {
            entries.push((
                Swatch::Line(RGBColor(200, 200, 200)),
                format!("+{} more paths", k - shown),
            ));
        }
        entries
    }

    /// Data range of everything drawn, padded, as ((x0, x1), (y0, y1)).
    fn data_range(&self) -> ((f64, f64), (f64, f64)) {
        let all = || {
            self.robots
                .iter()
                .chain(self.targets)
                .chain(self.trajectories.iter().flatten())
        };
        let (x0, x1) = finite_range(all().map(|p| p.0)).unwrap_or((0.0, 1.0));
        let (y0, y1) = finite_range(all().map(|p| p.1)).unwrap_or((0.0, 1.0));
        let span = (x1 - x0).max(y1 - y0);
        let pad = if span > 0.0 {
            span * 0.07
        } else {
            0.5_f64.max(x0.abs().max(y0.abs()) * 0.1)
        };
        ((x0 - pad, x1 + pad), (y0 - pad, y1 + pad))
    }
}

impl Scene for AssignmentScene<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let o = self.options;
        let title = title_with_cost(&o.title, o.cost);
        let body = draw_title(root, &title, title_size(o.size))?;
        let text = label_size(o.size);
        let entries = self.legend_entries();
        let labels: Vec<String> = entries.iter().map(|(_, l)| l.clone()).collect();
        let legend_text = text * 0.85;
        let (bw, _) = body.dim_in_pixel();
        let lw = (legend_width(&body, &labels, legend_text) + 16).min(bw / 3);
        let (chart_area, legend_area) = split_h(&body, bw.saturating_sub(lw));

        let ((x0, x1), (y0, y1)) = self.data_range();
        let fmt = axis_formatter(y0, y1, 8);
        let samples: Vec<String> = [y0, y1, (y0 + y1) / 2.0].iter().map(&fmt).collect();
        let ylw = y_label_width(&chart_area, &samples, text);
        let frame = ChartFrame {
            margin: ((text * 0.8) as u32).max(8),
            right: 0,
            x_area: (text * 3.2) as u32,
            y_area: ylw,
        }
        .fit(chart_area.dim_in_pixel());
        let builder = || frame.builder(&chart_area);
        // Measure the plotting area, then widen the shorter data span to equal scale.
        let (pw, ph) = builder()
            .build_cartesian_2d(x0..x1, y0..y1)?
            .plotting_area()
            .dim_in_pixel();
        let (dx, dy) = (x1 - x0, y1 - y0);
        let per_px = (dx / f64::from(pw.max(1))).max(dy / f64::from(ph.max(1)));
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let (hx, hy) = (per_px * f64::from(pw) / 2.0, per_px * f64::from(ph) / 2.0);
        let (x0, x1, y0, y1) = (cx - hx, cx + hx, cy - hy, cy + hy);
        let x_fmt = axis_formatter(x0, x1, 8);
        let y_fmt = axis_formatter(y0, y1, 8);
        let mut chart = builder().build_cartesian_2d(x0..x1, y0..y1)?;
        style_mesh(&mut chart.configure_mesh(), text)
            .x_desc("x")
            .y_desc("y")
            .x_labels(8)
            .y_labels(8)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()?;

        for (i, path) in self.trajectories.iter().enumerate() {
            chart.draw_series(LineSeries::new(
                path.iter().copied(),
                palette::path(i).mix(0.9).stroke_width(2),
            ))?;
        }
        for (r, &t) in self.assigned.iter().enumerate() {
            chart.draw_series(DashedLineSeries::new(
                [self.robots[r], self.targets[t]],
                6,
                4,
                LINK.stroke_width(1),
            ))?;
        }
        let mark = (f64::from(o.size.0.min(o.size.1)) * 0.009).clamp(3.0, 10.0) as i32;
        chart.draw_series(self.targets.iter().map(|&p| {
            EmptyElement::at(p)
                + Rectangle::new([(-mark, -mark), (mark, mark)], palette::TARGET.filled())
        }))?;
        chart.draw_series(
            self.robots
                .iter()
                .map(|&p| Circle::new(p, mark, palette::ROBOT.filled())),
        )?;
        if o.labels {
            let small = text * 0.8;
            let gap = mark + 2;
            let height = (small * 0.85).round() as i32;
            let names: Vec<(String, (f64, f64), bool)> = self
                .robots
                .iter()
                .enumerate()
                .map(|(i, &p)| (format!("R{i}"), p, true))
                .chain(
                    self.targets
                        .iter()
                        .enumerate()
                        .map(|(j, &p)| (format!("T{j}"), p, false)),
                )
                .collect();
            let items: Vec<LabelItem> = names
                .iter()
                .map(|(name, p, robot)| LabelItem {
                    at: chart.backend_coord(p),
                    size: (width(&chart_area, name, small) as i32, height),
                    gap,
                    upper_left_first: *robot,
                })
                .collect();
            let mut obstacles: Vec<Box2> = items
                .iter()
                .map(|i| (i.at.0 - mark, i.at.1 - mark, i.at.0 + mark, i.at.1 + mark))
                .collect();
            // Lines too, sampled every few pixels (fewer samples for very long paths).
            let links = self
                .assigned
                .iter()
                .enumerate()
                .map(|(r, &t)| vec![self.robots[r], self.targets[t]]);
            let lines: Vec<Vec<(i32, i32)>> = self
                .trajectories
                .iter()
                .cloned()
                .chain(links)
                .map(|l| l.iter().map(|p| chart.backend_coord(p)).collect())
                .collect();
            let length: f64 = lines
                .iter()
                .flat_map(|l| l.windows(2))
                .map(|w| pixel_distance(w[0], w[1]))
                .sum();
            let step = (length / 20_000.0).max(4.0);
            for line in &lines {
                for w in line.windows(2) {
                    let n = (pixel_distance(w[0], w[1]) / step).ceil().max(1.0) as i32;
                    for k in 0..=n {
                        let x = w[0].0 + (w[1].0 - w[0].0) * k / n;
                        let y = w[0].1 + (w[1].1 - w[0].1) * k / n;
                        obstacles.push((x - 1, y - 1, x + 2, y + 2));
                    }
                }
            }
            let (xr, yr) = chart.plotting_area().get_pixel_range();
            let placed = place_labels(&items, &obstacles, (xr.start, yr.start, xr.end, yr.end));
            chart.draw_series(names.iter().zip(&placed).map(|((name, p, robot), place)| {
                let colour = if *robot { ROBOT_TEXT } else { TARGET_TEXT };
                let style = font(small).color(&colour).pos(place.pos);
                EmptyElement::at(*p) + Text::new(name.clone(), place.offset, style)
            }))?;
        }
        let legend_area = inset(&legend_area, (text * 0.8) as u32 + 4, 0, 8, 8);
        draw_legend(&legend_area, &entries, legend_text)
    }
}

/// Euclidean distance between two pixels.
fn pixel_distance(a: (i32, i32), b: (i32, i32)) -> f64 {
    f64::from(a.0 - b.0).hypot(f64::from(a.1 - b.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cost_goes_into_the_title() {
        assert_eq!(title_with_cost("SOM", Some(14.583)), "SOM (cost 14.58)");
        assert_eq!(title_with_cost("", Some(2.0)), "cost 2.00");
        assert_eq!(title_with_cost("x", None), "x");
    }
}

//! Foraging pictures after Ni & Yang's Figs. 5, 8, 10, 12 and 13: the grid, its districts,
//! obstacles, targets (found ones hollow) and the robots' trajectories, on axes of equal
//! scale.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::style_mesh;
use crate::error::{Result, VizError};
use crate::layout::{inset, split_h, ChartFrame};
use crate::legend::{draw_legend, legend_width, Swatch};
use crate::output::{render, Scene};
use crate::palette::{self, INK};
use crate::text::{draw_title, font, label_size, title_size};
use crate::validate;

/// What a foraging picture shows: everything in grid cells (x ∈ 0..=W, y ∈ 0..=H).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForageScene<'a> {
    /// W.
    pub width: i32,
    /// H.
    pub height: i32,
    /// x of the vertical district cuts.
    pub cuts_x: &'a [f64],
    /// y of the horizontal district cuts.
    pub cuts_y: &'a [f64],
    /// Obstacle cells.
    pub obstacles: &'a [(i32, i32)],
    /// Target cells.
    pub targets: &'a [(i32, i32)],
    /// Per target, whether it has been found (drawn hollow); empty for none.
    pub found: &'a [bool],
    /// Per robot, its cells from the start to now (at least the start).
    pub trajectories: &'a [Vec<(i32, i32)>],
    /// Per robot, whether it has broken down (drawn as a cross); empty for none.
    pub broken: &'a [bool],
}

/// Options of [`draw_forage`].
#[derive(Debug, Clone, PartialEq)]
pub struct ForageOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Write R1.. next to the robots and t1.. next to the targets (the paper's names).
    pub labels: bool,
}

impl Default for ForageOptions {
    fn default() -> Self {
        ForageOptions {
            title: String::new(),
            size: (720, 900),
            labels: true,
        }
    }
}

/// Grey of the obstacles.
const OBSTACLE: RGBColor = RGBColor(0x40, 0x40, 0x40);
/// Grey of the district cuts.
const CUT: RGBColor = RGBColor(0x90, 0x90, 0x90);
/// Grey of the cell grid.
const GRID: RGBColor = RGBColor(236, 236, 236);

/// Draws a foraging run: the W × H grid, dashed district cuts, obstacles as dark squares,
/// targets as green squares (hollow once found), each robot's trajectory in its own colour
/// from a small start ring to a dot at its current cell (a cross when it broke down).
///
/// Fails when W or H is not positive, there are no robots, a trajectory is empty, a cell
/// lies outside the grid, or `found` or `broken` has neither 0 nor one entry per target or
/// robot.
pub fn draw_forage(
    path: impl AsRef<Path>,
    scene: &ForageScene<'_>,
    options: &ForageOptions,
) -> Result<()> {
    check(scene)?;
    render(
        path.as_ref(),
        options.size,
        &ForagePicture { scene, options },
    )
}

fn check(s: &ForageScene<'_>) -> Result<()> {
    if s.width <= 0 || s.height <= 0 {
        return Err(VizError::InvalidInput {
            what: "grid",
            reason: format!("{} x {}: both sides must be positive", s.width, s.height),
        });
    }
    validate::non_empty("trajectories", s.trajectories.len())?;
    if !s.found.is_empty() {
        validate::length("found", s.targets.len(), s.found.len())?;
    }
    if !s.broken.is_empty() {
        validate::length("broken", s.trajectories.len(), s.broken.len())?;
    }
    if let Some(i) = s.trajectories.iter().position(Vec::is_empty) {
        return Err(VizError::InvalidInput {
            what: "trajectories",
            reason: format!("robot {i} has no cell"),
        });
    }
    let inside = |&(x, y): &(i32, i32)| (0..=s.width).contains(&x) && (0..=s.height).contains(&y);
    let lists: [(&'static str, Vec<(i32, i32)>); 3] = [
        ("obstacles", s.obstacles.to_vec()),
        ("targets", s.targets.to_vec()),
        (
            "trajectories",
            s.trajectories.iter().flatten().copied().collect(),
        ),
    ];
    for (what, cells) in lists {
        if let Some(c) = cells.iter().find(|c| !inside(c)) {
            return Err(VizError::InvalidInput {
                what,
                reason: format!(
                    "cell {c:?} lies outside the grid 0..={} x 0..={}",
                    s.width, s.height
                ),
            });
        }
    }
    validate::finite("cuts", s.cuts_x.iter().chain(s.cuts_y).copied())
}

struct ForagePicture<'a> {
    scene: &'a ForageScene<'a>,
    options: &'a ForageOptions,
}

impl ForagePicture<'_> {
    fn legend_entries(&self) -> Vec<(Swatch, String)> {
        let mut entries = vec![
            (Swatch::Square(palette::TARGET), "target".to_string()),
            (Swatch::Square(OBSTACLE), "obstacle".to_string()),
            (Swatch::Dashed(CUT), "district".to_string()),
        ];
        for i in 0..self.scene.trajectories.len().min(12) {
            entries.push((Swatch::Line(palette::path(i)), format!("R{}", i + 1)));
        }
        entries
    }
}

fn f(c: (i32, i32)) -> (f64, f64) {
    (f64::from(c.0), f64::from(c.1))
}

impl Scene for ForagePicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let (s, o) = (self.scene, self.options);
        let body = draw_title(root, &o.title, title_size(o.size))?;
        let text = label_size(o.size);
        let entries = self.legend_entries();
        let labels: Vec<String> = entries.iter().map(|(_, l)| l.clone()).collect();
        let (bw, _) = body.dim_in_pixel();
        let lw = (legend_width(&body, &labels, text * 0.85) + 16).min(bw / 3);
        let (chart_area, legend_area) = split_h(&body, bw.saturating_sub(lw));
        let frame = ChartFrame {
            margin: ((text * 0.8) as u32).max(8),
            right: 0,
            x_area: (text * 2.6) as u32,
            y_area: (text * 3.0) as u32,
        }
        .fit(chart_area.dim_in_pixel());
        let (w, h) = (f64::from(s.width), f64::from(s.height));
        let builder = || frame.builder(&chart_area);
        let (pw, ph) = builder()
            .build_cartesian_2d(-0.5..w + 0.5, -0.5..h + 0.5)?
            .plotting_area()
            .dim_in_pixel();
        let per_px = ((w + 1.0) / f64::from(pw.max(1))).max((h + 1.0) / f64::from(ph.max(1)));
        let (hx, hy) = (per_px * f64::from(pw) / 2.0, per_px * f64::from(ph) / 2.0);
        let (x0, x1, y0, y1) = (w / 2.0 - hx, w / 2.0 + hx, h / 2.0 - hy, h / 2.0 + hy);
        let mut chart = builder().build_cartesian_2d(x0..x1, y0..y1)?;
        style_mesh(&mut chart.configure_mesh(), text)
            .disable_mesh()
            .x_desc("x")
            .y_desc("y")
            .draw()?;
        let grid_lines = (0..=s.width)
            .map(|x| vec![(f64::from(x), 0.0), (f64::from(x), h)])
            .chain((0..=s.height).map(|y| vec![(0.0, f64::from(y)), (w, f64::from(y))]));
        for line in grid_lines {
            chart.draw_series(LineSeries::new(line, GRID.stroke_width(1)))?;
        }
        for &x in s.cuts_x {
            chart.draw_series(DashedLineSeries::new(
                [(x, -0.5), (x, h + 0.5)],
                8,
                5,
                CUT.stroke_width(2),
            ))?;
        }
        for &y in s.cuts_y {
            chart.draw_series(DashedLineSeries::new(
                [(-0.5, y), (w + 0.5, y)],
                8,
                5,
                CUT.stroke_width(2),
            ))?;
        }
        let half = 0.42;
        let cell = |c: (i32, i32)| {
            let (x, y) = f(c);
            [(x - half, y - half), (x + half, y + half)]
        };
        chart.draw_series(
            s.obstacles
                .iter()
                .map(|&c| Rectangle::new(cell(c), OBSTACLE.filled())),
        )?;
        for (j, &t) in s.targets.iter().enumerate() {
            let found = s.found.get(j).copied().unwrap_or(false);
            let style = if found {
                palette::TARGET.stroke_width(2)
            } else {
                palette::TARGET.filled()
            };
            chart.draw_series([Rectangle::new(cell(t), style)])?;
        }
        let mark = (f64::from(o.size.0.min(o.size.1)) * 0.008).clamp(3.0, 9.0) as i32;
        for (i, path) in s.trajectories.iter().enumerate() {
            let colour = palette::path(i);
            chart.draw_series(LineSeries::new(
                path.iter().map(|&c| f(c)),
                colour.stroke_width(2),
            ))?;
            chart.draw_series([Circle::new(f(path[0]), mark, colour.stroke_width(2))])?;
            let now = f(*path.last().expect("checked non-empty"));
            if s.broken.get(i).copied().unwrap_or(false) {
                chart.draw_series([Cross::new(now, mark + 2, colour.stroke_width(3))])?;
            } else {
                chart.draw_series([Circle::new(now, mark, colour.filled())])?;
            }
        }
        if o.labels {
            let small = font(text * 0.75).color(&INK);
            let names = s
                .targets
                .iter()
                .enumerate()
                .map(|(j, &t)| (format!("t{}", j + 1), t))
                .chain(
                    s.trajectories
                        .iter()
                        .enumerate()
                        .map(|(i, p)| (format!("R{}", i + 1), p[0])),
                );
            chart.draw_series(names.map(|(name, c)| {
                EmptyElement::at(f(c)) + Text::new(name, (mark + 2, -mark - 10), small.clone())
            }))?;
        }
        let legend_area = inset(&legend_area, (text * 0.8) as u32 + 4, 0, 8, 8);
        draw_legend(&legend_area, &entries, text * 0.85)
    }
}

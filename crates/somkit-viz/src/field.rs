//! Pictures of a playing field seen from above: its outline and goal mouths, the ball,
//! robots, defenders and role poses, paths, aims and robot-to-role links, on axes of equal
//! scale. Drawn for the shooting experiment (the ball's and the defenders' paths and the
//! chosen angle) and for role assignment (who takes which role, qualified or not).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::axes::{check_drawable, finite_range, COORD_LIMIT};
use crate::error::{Result, VizError};
use crate::layout::{inset, split_h, ChartFrame};
use crate::legend::{draw_legend, legend_width, Swatch};
use crate::output::{render, Scene};
use crate::palette::{self, INK};
use crate::text::{draw_title, font, label_size, title_size};

/// What a mark on the field is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum MarkKind {
    /// The ball (a small black disc).
    Ball,
    /// One of our robots (a red dot).
    Robot,
    /// A robot without a role (a grey dot).
    Idle,
    /// An opponent or defender (a blue square).
    Defender,
    /// A role's pose or a target (a green square).
    Role,
}

impl MarkKind {
    fn colour(self) -> RGBColor {
        match self {
            MarkKind::Ball => INK,
            MarkKind::Robot => palette::ROBOT,
            MarkKind::Idle => IDLE,
            MarkKind::Defender => DEFENDER,
            MarkKind::Role => palette::TARGET,
        }
    }

    fn swatch(self) -> Swatch {
        match self {
            MarkKind::Defender | MarkKind::Role => Swatch::Square(self.colour()),
            _ => Swatch::Dot(self.colour()),
        }
    }

    fn legend(self) -> &'static str {
        match self {
            MarkKind::Ball => "ball",
            MarkKind::Robot => "robot",
            MarkKind::Idle => "robot without a role",
            MarkKind::Defender => "defender",
            MarkKind::Role => "role",
        }
    }
}

/// A labelled mark.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMark {
    /// Where it is.
    pub at: (f64, f64),
    /// What it is.
    pub kind: MarkKind,
    /// Text written beside it; empty for none.
    pub label: String,
}

/// What a line on the field is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LineKind {
    /// The ball's path (dark grey).
    BallPath,
    /// A defender's path (blue).
    DefenderPath,
    /// The chosen shot direction (dashed orange).
    Aim,
    /// A qualified robot on its role (solid grey).
    Qualified,
    /// An unqualified robot on its role (dashed red).
    Unqualified,
}

impl LineKind {
    fn colour(self) -> RGBColor {
        match self {
            LineKind::BallPath => RGBColor(0x50, 0x50, 0x50),
            LineKind::DefenderPath => DEFENDER,
            LineKind::Aim => AIM,
            LineKind::Qualified => RGBColor(0x70, 0x70, 0x70),
            LineKind::Unqualified => palette::ROBOT,
        }
    }

    fn dashed(self) -> bool {
        matches!(self, LineKind::Aim | LineKind::Unqualified)
    }

    fn legend(self) -> &'static str {
        match self {
            LineKind::BallPath => "ball's path",
            LineKind::DefenderPath => "defender's path",
            LineKind::Aim => "chosen angle",
            LineKind::Qualified => "qualified for its role",
            LineKind::Unqualified => "not qualified",
        }
    }
}

/// A polyline.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldLine {
    /// Its points, at least two.
    pub points: Vec<(f64, f64)>,
    /// What it is.
    pub kind: LineKind,
}

/// A segment from one point to another.
pub type Segment = ((f64, f64), (f64, f64));

/// What a field picture shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldScene<'a> {
    /// The field's x range.
    pub x: (f64, f64),
    /// The field's y range.
    pub y: (f64, f64),
    /// Goal mouths, as segments (drawn thick).
    pub goals: &'a [Segment],
    /// Lines, drawn below the marks.
    pub lines: &'a [FieldLine],
    /// Marks.
    pub marks: &'a [FieldMark],
}

/// Options of [`draw_field`].
#[derive(Debug, Clone, PartialEq)]
pub struct FieldOptions {
    /// Title above the chart; empty for none.
    pub title: String,
    /// Picture size in pixels (width, height).
    pub size: (u32, u32),
    /// Write the marks' labels.
    pub labels: bool,
}

impl Default for FieldOptions {
    fn default() -> Self {
        FieldOptions {
            title: String::new(),
            size: (960, 720),
            labels: true,
        }
    }
}

/// Blue of the defenders.
const DEFENDER: RGBColor = RGBColor(0x1f, 0x77, 0xb4);
/// Orange of the aim.
const AIM: RGBColor = RGBColor(0xff, 0x7f, 0x0e);
/// Grey of a robot without a role.
const IDLE: RGBColor = RGBColor(0xa0, 0xa0, 0xa0);
/// Light green of the turf.
const TURF: RGBColor = RGBColor(0xf1, 0xf7, 0xee);

/// Draws the field x × y (a light rectangle), its goal mouths, the lines and the marks,
/// with a legend of the kinds shown. Both axes have the same scale; the view covers the
/// field and everything drawn.
///
/// Fails when a range is empty or not finite, a coordinate is not finite (or beyond
/// ±[`COORD_LIMIT`](crate::COORD_LIMIT)), or a line has fewer than two points.
pub fn draw_field(
    path: impl AsRef<Path>,
    scene: &FieldScene<'_>,
    options: &FieldOptions,
) -> Result<()> {
    check(scene)?;
    render(
        path.as_ref(),
        options.size,
        &FieldPicture { scene, options },
    )
}

fn check(s: &FieldScene<'_>) -> Result<()> {
    for (what, (lo, hi)) in [("x range", s.x), ("y range", s.y)] {
        if !(lo.abs() <= COORD_LIMIT && hi.abs() <= COORD_LIMIT && lo < hi) {
            return Err(VizError::InvalidInput {
                what: "field",
                reason: format!("the {what} {lo}..{hi} must be finite and non-empty"),
            });
        }
    }
    if let Some(k) = s.lines.iter().position(|l| l.points.len() < 2) {
        return Err(VizError::InvalidInput {
            what: "lines",
            reason: format!("line {k} has fewer than two points"),
        });
    }
    let goals = s.goals.iter().flat_map(|(a, b)| [a.0, a.1, b.0, b.1]);
    let lines = s.lines.iter().flat_map(|l| l.points.iter());
    let marks = s.marks.iter().map(|m| &m.at);
    let coords: Vec<f64> = lines.chain(marks).flat_map(|p| [p.0, p.1]).collect();
    check_drawable("goals", goals)?;
    check_drawable("field coordinates", coords)
}

struct FieldPicture<'a> {
    scene: &'a FieldScene<'a>,
    options: &'a FieldOptions,
}

impl FieldPicture<'_> {
    fn legend_entries(&self) -> Vec<(Swatch, String)> {
        let mut marks: Vec<MarkKind> = self.scene.marks.iter().map(|m| m.kind).collect();
        marks.sort();
        marks.dedup();
        let mut lines: Vec<LineKind> = self.scene.lines.iter().map(|l| l.kind).collect();
        lines.sort();
        lines.dedup();
        let marks = marks.into_iter().map(|k| (k.swatch(), k.legend().into()));
        let lines = lines.into_iter().map(|k| {
            let swatch = if k.dashed() {
                Swatch::Dashed(k.colour())
            } else {
                Swatch::Line(k.colour())
            };
            (swatch, k.legend().to_string())
        });
        marks.chain(lines).collect()
    }

    /// The view: the field and everything on it, padded.
    fn view(&self) -> ((f64, f64), (f64, f64)) {
        let s = self.scene;
        let points = || {
            s.lines
                .iter()
                .flat_map(|l| l.points.iter().copied())
                .chain(s.marks.iter().map(|m| m.at))
                .chain(s.goals.iter().flat_map(|&(a, b)| [a, b]))
                .chain([(s.x.0, s.y.0), (s.x.1, s.y.1)])
        };
        let (x0, x1) = finite_range(points().map(|p| p.0)).unwrap_or(s.x);
        let (y0, y1) = finite_range(points().map(|p| p.1)).unwrap_or(s.y);
        let pad = 0.04 * (x1 - x0).max(y1 - y0);
        ((x0 - pad, x1 + pad), (y0 - pad, y1 + pad))
    }
}

impl Scene for FieldPicture<'_> {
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
            y_area: (text * 3.4) as u32,
        }
        .fit(chart_area.dim_in_pixel());
        let ((x0, x1), (y0, y1)) = self.view();
        let builder = || frame.builder(&chart_area);
        let (pw, ph) = builder()
            .build_cartesian_2d(x0..x1, y0..y1)?
            .plotting_area()
            .dim_in_pixel();
        let per_px = ((x1 - x0) / f64::from(pw.max(1))).max((y1 - y0) / f64::from(ph.max(1)));
        let (hx, hy) = (per_px * f64::from(pw) / 2.0, per_px * f64::from(ph) / 2.0);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let mut chart = builder().build_cartesian_2d(cx - hx..cx + hx, cy - hy..cy + hy)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .label_style(font(text * 0.85).color(&INK))
            .axis_desc_style(font(text).color(&INK))
            .axis_style(INK)
            .draw()?;
        let corners = [(s.x.0, s.y.0), (s.x.1, s.y.1)];
        chart.draw_series([Rectangle::new(corners, TURF.filled())])?;
        chart.draw_series([Rectangle::new(corners, INK.stroke_width(1))])?;
        for &(a, b) in s.goals {
            chart.draw_series(LineSeries::new([a, b], INK.stroke_width(6)))?;
        }
        for l in s.lines {
            let style = l.kind.colour().stroke_width(2);
            if l.kind.dashed() {
                chart.draw_series(DashedLineSeries::new(l.points.clone(), 8, 5, style))?;
            } else {
                chart.draw_series(LineSeries::new(l.points.clone(), style))?;
            }
        }
        let mark = (f64::from(o.size.0.min(o.size.1)) * 0.009).clamp(3.0, 10.0) as i32;
        for m in s.marks {
            let c = m.kind.colour();
            match m.kind {
                MarkKind::Defender | MarkKind::Role => {
                    chart.draw_series([EmptyElement::at(m.at)
                        + Rectangle::new([(-mark, -mark), (mark, mark)], c.filled())])?;
                }
                MarkKind::Ball => {
                    chart.draw_series([Circle::new(m.at, (mark * 2 / 3).max(2), c.filled())])?;
                }
                MarkKind::Robot | MarkKind::Idle => {
                    chart.draw_series([Circle::new(m.at, mark, c.filled())])?;
                }
            }
        }
        if o.labels {
            let small = font(text * 0.75).color(&INK);
            chart.draw_series(s.marks.iter().filter(|m| !m.label.is_empty()).map(|m| {
                EmptyElement::at(m.at)
                    + Text::new(m.label.clone(), (mark + 2, -mark - 10), small.clone())
            }))?;
        }
        let legend_area = inset(&legend_area, (text * 0.8) as u32 + 4, 0, 8, 8);
        draw_legend(&legend_area, &entries, text * 0.85)
    }
}

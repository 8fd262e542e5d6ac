//! Categorical colours for series, markers and paths.

use plotters::style::Color;
use plotters::style::{HSLColor, RGBColor};

/// The ten "tableau" colours (matplotlib's default cycle).
const TAB10: [RGBColor; 10] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x7f, 0x7f, 0x7f),
    RGBColor(0xbc, 0xbd, 0x22),
    RGBColor(0x17, 0xbe, 0xcf),
];

/// Tableau colours without red and green, for paths drawn next to red robots and green
/// targets.
const PATHS: [RGBColor; 8] = [
    TAB10[0], TAB10[1], TAB10[4], TAB10[5], TAB10[6], TAB10[7], TAB10[8], TAB10[9],
];

/// A colour from an evenly spread sequence of hues, for indices past a fixed table.
fn spread(i: usize) -> RGBColor {
    let hue = (i as f64 * 0.618_033_988_75).fract();
    let (r, g, b) = HSLColor(hue, 0.65, 0.45).to_backend_color().rgb;
    RGBColor(r, g, b)
}

/// The colour of series `i`.
pub(crate) fn series(i: usize) -> RGBColor {
    TAB10.get(i).copied().unwrap_or_else(|| spread(i))
}

/// The colour of path `i` (never red or green).
pub(crate) fn path(i: usize) -> RGBColor {
    PATHS.get(i).copied().unwrap_or_else(|| spread(i))
}

/// The robots' colour.
pub(crate) const ROBOT: RGBColor = RGBColor(0xd6, 0x27, 0x28);

/// The targets' colour.
pub(crate) const TARGET: RGBColor = RGBColor(0x2c, 0xa0, 0x2c);

/// Colour of cells without a finite value.
pub(crate) const MISSING: RGBColor = RGBColor(0xd0, 0xd0, 0xd0);

/// Dark grey for axes, outlines and text.
pub(crate) const INK: RGBColor = RGBColor(0x20, 0x20, 0x20);

/// The light grid lines of an x-y chart, between the labelled ones.
pub(crate) const MESH_LIGHT: RGBColor = RGBColor(240, 240, 240);

/// The grid lines of an x-y chart at its labelled ticks.
pub(crate) const MESH_BOLD: RGBColor = RGBColor(220, 220, 220);

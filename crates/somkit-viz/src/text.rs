//! Text helpers: the bundled font at a size, text fitted to a width, titles, value labels.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::output::FONT_FAMILY;
use crate::palette::INK;

/// The bundled font at `size` pixels.
pub(crate) fn font(size: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::Name(FONT_FAMILY), size, FontStyle::Normal)
}

/// The bundled font at `size` pixels in `colour`, anchored at its centre.
pub(crate) fn centred(size: f64, colour: RGBColor) -> TextStyle<'static> {
    font(size)
        .color(&colour)
        .pos(Pos::new(HPos::Center, VPos::Center))
}

/// Width of `text` at `size` pixels (0 when it cannot be measured).
pub(crate) fn width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: f64,
) -> u32 {
    area.estimate_text_size(text, &font(size).into())
        .map(|(w, _)| w)
        .unwrap_or(0)
}

/// The largest size up to `preferred` at which `text` fits in `max_width` pixels, not below
/// `min`.
pub(crate) fn fit_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    max_width: f64,
    preferred: f64,
    min: f64,
) -> f64 {
    let w = width(area, text, preferred) as f64;
    if w <= max_width || w <= 0.0 {
        return preferred;
    }
    (preferred * max_width / w).floor().max(min)
}

/// `text`, shortened with an ellipsis until it fits in `max_width` pixels at `size`.
pub(crate) fn truncate<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    max_width: f64,
    size: f64,
) -> String {
    if (width(area, text, size) as f64) <= max_width {
        return text.to_string();
    }
    let mut chars: Vec<char> = text.chars().collect();
    while !chars.is_empty() {
        chars.pop();
        let s: String = chars.iter().collect::<String>() + "…";
        if (width(area, &s, size) as f64) <= max_width {
            return s;
        }
    }
    String::new()
}

/// A title size that suits a picture of `(w, h)` pixels.
pub(crate) fn title_size((w, h): (u32, u32)) -> f64 {
    (f64::from(w.min(h)) * 0.045).clamp(12.0, 30.0)
}

/// A label size that suits a picture of `(w, h)` pixels.
pub(crate) fn label_size((w, h): (u32, u32)) -> f64 {
    (f64::from(w.min(h)) * 0.032).clamp(10.0, 22.0)
}

/// Draws `title` centred at the top of `area` (shrunk to fit its width) and returns the rest
/// of the area. An empty title takes no room.
pub(crate) fn draw_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    size: f64,
) -> Result<DrawingArea<DB, Shift>> {
    if title.is_empty() {
        return Ok(area.clone());
    }
    let (w, h) = area.dim_in_pixel();
    let max_w = f64::from(w) * 0.96;
    let size = fit_size(area, title, max_w, size, 9.0);
    let text = truncate(area, title, max_w, size);
    let band = ((size * 1.7).round() as u32).min(h / 2);
    let (top, rest) = crate::layout::split_v(area, band);
    top.draw(&Text::new(
        text,
        ((w / 2) as i32, (band / 2) as i32),
        centred(size, INK),
    ))?;
    Ok(rest)
}

/// Black or white, whichever reads better on `bg` (by relative luminance).
pub(crate) fn contrast(bg: [u8; 3]) -> RGBColor {
    let lin = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let l = 0.2126 * lin(bg[0]) + 0.7152 * lin(bg[1]) + 0.0722 * lin(bg[2]);
    // Contrast against white (1.05 / (l + 0.05)) versus black ((l + 0.05) / 0.05).
    if 1.05 / (l + 0.05) >= (l + 0.05) / 0.05 {
        WHITE
    } else {
        RGBColor(0, 0, 0)
    }
}

/// A short label for a value: integers as integers, other values with 3 significant digits.
pub(crate) fn format_value(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    if v.fract() == 0.0 && v.abs() < 1e9 {
        return format!("{}", v as i64);
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        return format!("{v:.2e}");
    }
    let digits = (2 - a.log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

/// A formatter for the tick values `ticks` of a linear axis: the fewest decimals that
/// show every tick exactly, scientific notation for very large or very small values.
pub(crate) fn tick_formatter(ticks: &[f64]) -> impl Fn(&f64) -> String {
    let biggest = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let scientific = biggest >= 1e6 || (biggest > 0.0 && biggest < 1e-3);
    let step = ticks
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(f64::INFINITY, f64::min);
    let tolerance = if step.is_finite() && step > 0.0 {
        step * 1e-6
    } else {
        1e-9
    };
    let decimals = (0..=10)
        .find(|&d| {
            let f = 10f64.powi(d);
            ticks
                .iter()
                .all(|v| ((v * f).round() / f - v).abs() <= tolerance)
        })
        .unwrap_or(10) as usize;
    move |v: &f64| {
        let v = *v;
        if v == 0.0 {
            "0".to_string()
        } else if scientific {
            format!("{v:.1e}")
        } else {
            format!("{v:.decimals$}")
        }
    }
}

/// A formatter for a linear axis over `lo..hi` labelled at about `count` ticks.
pub(crate) fn axis_formatter(lo: f64, hi: f64, count: usize) -> impl Fn(&f64) -> String {
    use plotters::coord::types::RangedCoordf64;
    let ticks = RangedCoordf64::from(lo..hi).key_points(count);
    tick_formatter(&ticks)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_read_well() {
        assert_eq!(format_value(12.0), "12");
        assert_eq!(format_value(0.12345), "0.123");
        assert_eq!(format_value(12.345), "12.3");
        assert_eq!(format_value(1234.5), "1234");
        assert_eq!(format_value(f64::NAN), "");
        assert_eq!(format_value(1.5e-7), "1.50e-7");
    }

    #[test]
    fn ticks_have_the_decimals_they_need() {
        let f = tick_formatter(&[0.0, 0.2, 0.4]);
        assert_eq!(f(&0.2), "0.2");
        let f = tick_formatter(&[0.0, 50.0, 100.0]);
        assert_eq!(f(&50.0), "50");
        let f = tick_formatter(&[-3.0, -2.0, 0.5]);
        assert_eq!(f(&-3.0), "-3.0");
        let f = axis_formatter(-3.2, 3.2, 8);
        assert_eq!(f(&-3.0), "-3");
        let f = tick_formatter(&[0.0, 5e6, 1e7]);
        assert_eq!(f(&5e6), "5.0e6");
        assert_eq!(f(&0.0), "0");
    }

    #[test]
    fn text_contrasts_with_its_background() {
        assert_eq!(contrast([0, 0, 0]), WHITE);
        assert_eq!(contrast([255, 255, 0]), RGBColor(0, 0, 0));
        assert_eq!(contrast([0x44, 0x01, 0x54]), WHITE);
    }
}

//! Arrays inside the page's JSON: little-endian bytes in base64, so that a million floats
//! cost 5.3 MB of text instead of about twice that as decimals, and the script reads them
//! straight into typed arrays. Values shown only as colours or grey levels are quantised to
//! one byte each.

use base64::engine::general_purpose::STANDARD;
use base64::Engine;
use serde::Serialize;

/// A typed array for the page: its element type and base64 bytes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Packed {
    #[serde(rename = "type")]
    kind: &'static str,
    len: usize,
    data: String,
}

pub(crate) fn f32s(values: impl IntoIterator<Item = f32>) -> Packed {
    pack("f32", values.into_iter().flat_map(f32::to_le_bytes))
}

pub(crate) fn u32s(values: impl IntoIterator<Item = u32>) -> Packed {
    pack("u32", values.into_iter().flat_map(u32::to_le_bytes))
}

pub(crate) fn u8s(values: impl IntoIterator<Item = u8>) -> Packed {
    pack("u8", values)
}

fn pack(kind: &'static str, bytes: impl IntoIterator<Item = u8>) -> Packed {
    let bytes: Vec<u8> = bytes.into_iter().collect();
    let width = match kind {
        "u8" => 1,
        _ => 4,
    };
    Packed {
        kind,
        len: bytes.len() / width,
        data: STANDARD.encode(&bytes),
    }
}

/// The byte of `value` on the range `lo..=hi`: ⌊(value − lo)/(hi − lo)·255 + ½⌋ (0 for an
/// empty range or a missing value).
pub(crate) fn quantise(value: f32, lo: f32, hi: f32) -> u8 {
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) || value.is_nan() {
        return 0;
    }
    let t = ((value - lo) / (hi - lo)).clamp(0.0, 1.0);
    (t * 255.0 + 0.5).floor() as u8
}

/// The smallest and largest value, skipping NaN; (0, 0) when there is none.
pub(crate) fn range(values: impl IntoIterator<Item = f32>) -> (f32, f32) {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| !v.is_nan())
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        (0.0, 0.0)
    } else {
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_are_little_endian_base64() {
        let p = f32s([1.0f32]);
        assert_eq!(p.data, STANDARD.encode(1.0f32.to_le_bytes()));
        assert_eq!((p.kind, p.len), ("f32", 1));
        assert_eq!(u32s([1, 2]).len, 2);
        assert_eq!(u8s([0, 1, 255]).data, "AAH/");
    }

    #[test]
    fn quantisation_rounds_and_clamps() {
        assert_eq!(quantise(0.0, 0.0, 1.0), 0);
        assert_eq!(quantise(0.5, 0.0, 1.0), 128);
        assert_eq!(quantise(1.0, 0.0, 1.0), 255);
        assert_eq!(quantise(3.0, 0.0, 1.0), 255);
        assert_eq!(quantise(f32::NAN, 0.0, 1.0), 0);
        assert_eq!(quantise(2.0, 2.0, 2.0), 0);
        assert_eq!(range([3.0, f32::NAN, -1.0]), (-1.0, 3.0));
        assert_eq!(range([f32::NAN]), (0.0, 0.0));
    }
}

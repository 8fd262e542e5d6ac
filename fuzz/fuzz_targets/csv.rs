//! CSV loader: `somkit_io::csv::read_from` and `count_rows_from`.
//!
//! Input: three option bytes, then the CSV text.
//! - byte 0, bits 0-1: header auto / present / absent (3 = absent);
//!   bits 2-3: delimiter `,` `;` tab or byte 1; bits 4-5: no label, label by index
//!   (byte 1 mod 5), label named `name`, label named `x`; bits 6-7: the row range (below).
//! - bytes 1 and 2: the range bounds.
#![no_main]

use std::ops::Range;

use libfuzzer_sys::fuzz_target;
use somkit_io::csv::{self, CsvOptions, Header};
use somkit_io::Dataset;

/// None, a small ordered range, any (possibly reversed) range, or an open-ended one.
fn row_range(mode: u8, a: u8, b: u8) -> Option<Range<usize>> {
    let (a, b) = (usize::from(a), usize::from(b));
    match mode & 3 {
        0 => None,
        1 => Some(a % 8..a % 8 + b % 8),
        2 => Some(a..b),
        _ => Some(a % 8..usize::MAX),
    }
}

fn check(data: &Dataset) {
    assert!(data.dim() > 0);
    assert_eq!(data.values().len(), data.rows() * data.dim());
    assert_eq!(data.iter_rows().count(), data.rows());
    if let Some(labels) = data.labels() {
        assert_eq!(labels.len(), data.rows());
    }
    if let Some(names) = data.feature_names() {
        assert_eq!(names.len(), data.dim());
    }
}

fuzz_target!(|input: &[u8]| {
    let [c, a, b, text @ ..] = input else {
        return;
    };
    let (c, a, b) = (*c, *a, *b);
    let header = match c & 3 {
        0 => Header::Auto,
        1 => Header::Present,
        _ => Header::Absent,
    };
    let delimiter = match (c >> 2) & 3 {
        0 => b',',
        1 => b';',
        2 => b'\t',
        _ => a,
    };
    let mut options = CsvOptions::new().header(header).delimiter(delimiter);
    options = match (c >> 4) & 3 {
        0 => options,
        1 => options.label_index(usize::from(a) % 5),
        2 => options.label_name("name"),
        _ => options.label_name("x"),
    };
    if let Some(range) = row_range(c >> 6, a, b) {
        options = options.rows(range);
    }
    let loaded = csv::read_from(text, &options);
    let counted = csv::count_rows_from(text, &options);
    if let Ok(data) = &loaded {
        check(data);
        if options.row_range().is_none() {
            // Without a range every row is loaded, so counting must agree.
            assert_eq!(counted.as_ref().ok(), Some(&data.rows()));
        }
    }
    if let Err(e) = &loaded {
        let _ = e.to_string();
    }
});

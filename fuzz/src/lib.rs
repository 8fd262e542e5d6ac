//! What the loader targets share: the three option bytes in front of the file, the row
//! range they pick, and what every loaded dataset promises.

use std::ops::Range;

use somkit_io::Dataset;

/// The three option bytes and the file after them; `None` for a shorter input.
pub fn options(input: &[u8]) -> Option<([u8; 3], &[u8])> {
    match input {
        [c, a, b, file @ ..] => Some(([*c, *a, *b], file)),
        _ => None,
    }
}

/// The row range picked by bits 0-1 of `mode`, with the bounds `a` and `b`: none, a small
/// ordered range, any (possibly reversed) range, or an open-ended one.
pub fn row_range(mode: u8, a: u8, b: u8) -> Option<Range<usize>> {
    let (a, b) = (usize::from(a), usize::from(b));
    match mode & 3 {
        0 => None,
        1 => Some(a % 8..a % 8 + b % 8),
        2 => Some(a..b),
        _ => Some(a % 8..usize::MAX),
    }
}

/// What a loaded dataset promises: at least one feature, and values, rows, labels and
/// feature names that agree with its shape.
pub fn check_dataset(data: &Dataset) {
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

//! Row ranges: which rows `[start, end)` of a file a loader reads.

use std::ops::Range;

use crate::error::{LoadErrorKind, Result};

/// Checks that `range` is ordered (start ≤ end).
pub(crate) fn check_order(range: &Range<usize>) -> Result<(), LoadErrorKind> {
    if range.start > range.end {
        return Err(LoadErrorKind::InvalidRowRange {
            start: range.start,
            end: range.end,
        });
    }
    Ok(())
}

/// The rows to read out of `rows`: all of them, or `range` if it is ordered and in bounds.
pub(crate) fn resolve(
    range: Option<&Range<usize>>,
    rows: usize,
) -> Result<Range<usize>, LoadErrorKind> {
    let Some(range) = range else {
        return Ok(0..rows);
    };
    check_order(range)?;
    if range.end > rows {
        return Err(LoadErrorKind::RowRangeOutOfBounds {
            start: range.start,
            end: range.end,
            rows,
        });
    }
    Ok(range.clone())
}

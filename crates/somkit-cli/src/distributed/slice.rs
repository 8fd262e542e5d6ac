//! Which rows each rank reads, and reading them: the row count comes from the file's
//! header (NPY, IDX) or from a scan that parses no values (CSV), so no rank loads more
//! than its own slice.

use std::ops::Range;

use anyhow::{Context, Result};
use somkit_io::{csv, idx, npy, Dataset, Format};

use crate::args::{InputSpec, Source};

/// The rows of the data file, without loading them.
pub fn count_rows(input: &InputSpec) -> Result<usize> {
    let path = &input.path;
    if input.source == Source::Stream {
        anyhow::bail!(
            "--distributed reads the data by name on every process, and {} is standard input or a pipe: give --input a file",
            path.display()
        );
    }
    let rows = match input.format {
        Format::Npy => npy::read_header(path).map(|h| h.rows()),
        Format::Idx => idx::read_header(path).map(|h| h.rows()),
        Format::Csv => csv::count_rows(path, input.options.csv_options()),
    };
    rows.with_context(|| format!("cannot read the size of {}", path.display()))
}

/// Rank `rank`'s rows of `rows` rows shared by `ranks` ranks: consecutive, in rank order,
/// their lengths differing by at most one.
pub fn slice(rows: usize, ranks: usize, rank: usize) -> Range<usize> {
    let at = |r: usize| (rows as u128 * r as u128 / ranks as u128) as usize;
    at(rank)..at(rank + 1)
}

/// Loads the rows `range` of the data (and their labels); [`InputSpec::samples`] checks
/// the values.
pub fn load(input: &InputSpec, range: Range<usize>) -> Result<Dataset> {
    let mut spec = input.clone();
    spec.options = spec.options.rows(range.clone());
    spec.load().with_context(|| rows_context(&range))
}

/// What an error in the rows `range` is prefixed with.
pub fn rows_context(range: &Range<usize>) -> String {
    format!("cannot load rows {}..{}", range.start, range.end)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_cover_the_rows_in_order() {
        for rows in [1usize, 2, 7, 100, 101] {
            for ranks in 1..=rows.min(9) {
                let parts: Vec<_> = (0..ranks).map(|r| slice(rows, ranks, r)).collect();
                assert_eq!(parts[0].start, 0);
                assert_eq!(parts[ranks - 1].end, rows);
                for w in parts.windows(2) {
                    assert_eq!(w[0].end, w[1].start);
                }
                let lens: Vec<usize> = parts.iter().map(|p| p.len()).collect();
                let (lo, hi) = (lens.iter().min().unwrap(), lens.iter().max().unwrap());
                assert!(
                    *lo >= 1 && hi - lo <= 1,
                    "{rows} rows, {ranks} ranks: {lens:?}"
                );
            }
        }
    }
}

//! NPY loader: `somkit_io::npy::read_from` (over a `Cursor`) and `read_header_from`.
//!
//! Input: three option bytes, then the NPY file.
//! - byte 0, bits 0-1: the row range: none, a small ordered one, any (possibly reversed)
//!   one, or an open-ended one; bit 2: start the file at offset 3 of a cursor that holds
//!   the option bytes too (a stream not at position 0).
//! - bytes 1 and 2: the range bounds.
#![no_main]

use std::io::{Cursor, Seek, SeekFrom};
use std::ops::Range;

use libfuzzer_sys::fuzz_target;
use somkit_io::npy::{self, NpyOptions};

fn row_range(mode: u8, a: u8, b: u8) -> Option<Range<usize>> {
    let (a, b) = (usize::from(a), usize::from(b));
    match mode & 3 {
        0 => None,
        1 => Some(a % 8..a % 8 + b % 8),
        2 => Some(a..b),
        _ => Some(a % 8..usize::MAX),
    }
}

fuzz_target!(|input: &[u8]| {
    let [c, a, b, file @ ..] = input else {
        return;
    };
    let range = row_range(*c, *a, *b);
    let mut options = NpyOptions::new();
    if let Some(range) = range.clone() {
        options = options.rows(range);
    }
    let loaded = if c & 4 != 0 {
        let mut cursor = Cursor::new(input);
        cursor.seek(SeekFrom::Start(3)).unwrap();
        npy::read_from(cursor, &options)
    } else {
        npy::read_from(Cursor::new(file), &options)
    };
    let header = npy::read_header_from(file);
    match &loaded {
        Ok(data) => {
            let header = header.expect("a file that loads has a readable header");
            assert!(data.dim() > 0);
            assert_eq!(data.dim(), header.dim());
            assert_eq!(data.values().len(), data.rows() * data.dim());
            let expected = range.map_or(header.rows(), |r| r.len());
            assert_eq!(data.rows(), expected);
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});

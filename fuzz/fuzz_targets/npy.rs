//! NPY loader: `somkit_io::npy::read_from` (over a `Cursor`) and `read_header_from`.
//!
//! Input: three option bytes, then the NPY file.
//! - byte 0, bits 0-1: the row range: none, a small ordered one, any (possibly reversed)
//!   one, or an open-ended one; bit 2: start the file at offset 3 of a cursor that holds
//!   the option bytes too (a stream not at position 0).
//! - bytes 1 and 2: the range bounds.
#![no_main]

use std::io::{Cursor, Seek, SeekFrom};

use libfuzzer_sys::fuzz_target;
use somkit_fuzz::{check_dataset, options, row_range};
use somkit_io::npy::{self, NpyOptions};

fuzz_target!(|input: &[u8]| {
    let Some(([c, a, b], file)) = options(input) else {
        return;
    };
    let range = row_range(c, a, b);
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
            check_dataset(&data);
            assert_eq!(data.dim(), header.dim());
            let expected = range.map_or(header.rows(), |r| r.len());
            assert_eq!(data.rows(), expected);
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});

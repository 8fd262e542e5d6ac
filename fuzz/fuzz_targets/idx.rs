//! IDX loader: `somkit_io::idx::read_from`, `read_labels_from` and `read_header_from`,
//! plain and gzip-compressed.
//!
//! Input: three option bytes, then the IDX file.
//! - byte 0, bits 0-1: the row range: none, a small ordered one, any (possibly reversed)
//!   one, or an open-ended one; bit 2: scale u8 values; bit 3: compress the file with gzip
//!   first (so that mutations of the IDX content reach the compressed code path, which a
//!   mutated gzip stream, failing its checksum, seldom does). Gzip files in the input are
//!   read as they are either way.
//! - bytes 1 and 2: the range bounds.
#![no_main]

use std::io::{Cursor, Write};

use flate2::write::GzEncoder;
use flate2::Compression;
use libfuzzer_sys::fuzz_target;
use somkit_fuzz::{check_dataset, options, row_range};
use somkit_io::idx::{self, IdxOptions};

fuzz_target!(|input: &[u8]| {
    let Some(([c, a, b], file)) = options(input) else {
        return;
    };
    let range = row_range(c, a, b);
    let compressed;
    let file = if c & 8 != 0 {
        let mut encoder = GzEncoder::new(Vec::new(), Compression::fast());
        encoder.write_all(file).unwrap();
        compressed = encoder.finish().unwrap();
        &compressed[..]
    } else {
        file
    };
    let mut options = IdxOptions::new().scale_u8(c & 4 != 0);
    if let Some(range) = range.clone() {
        options = options.rows(range);
    }
    let header = idx::read_header_from(Cursor::new(file));
    match idx::read_from(Cursor::new(file), &options) {
        Ok(data) => {
            let header = header
                .as_ref()
                .expect("a file that loads has a readable header");
            check_dataset(&data);
            assert_eq!(data.dim(), header.dim());
            assert_eq!(
                data.rows(),
                range.clone().map_or(header.rows(), |r| r.len())
            );
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
    match idx::read_labels_from(Cursor::new(file), range.clone()) {
        Ok(labels) => {
            let header = header
                .as_ref()
                .expect("a file that loads has a readable header");
            assert_eq!(labels.len(), range.map_or(header.rows(), |r| r.len()));
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});

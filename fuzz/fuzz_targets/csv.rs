//! CSV loader: `somkit_io::csv::read_from` and `count_rows_from`.
//!
//! Input: three option bytes, then the CSV text.
//! - byte 0, bits 0-1: header auto / present / absent (3 = absent);
//!   bits 2-3: delimiter `,` `;` tab or byte 1; bits 4-5: no label, label by index
//!   (byte 1 mod 5), label named `name`, label named `x`; bits 6-7: the row range (below).
//! - bytes 1 and 2: the range bounds.
#![no_main]

use libfuzzer_sys::fuzz_target;
use somkit_fuzz::{check_dataset, options, row_range};
use somkit_io::csv::{self, CsvOptions, Header};

fuzz_target!(|input: &[u8]| {
    let Some(([c, a, b], text)) = options(input) else {
        return;
    };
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
        check_dataset(data);
        if options.row_range().is_none() {
            // Without a range every row is loaded, so counting must agree.
            assert_eq!(counted.as_ref().ok(), Some(&data.rows()));
        }
    }
    if let Err(e) = &loaded {
        let _ = e.to_string();
    }
});

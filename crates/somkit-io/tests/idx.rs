//! IDX loading: every element type, gzip, labels, row ranges, malformed files.

use std::io::Cursor;

use somkit_io::idx::{self, IdxOptions, IdxType};
use somkit_io::{Dataset, LoadErrorKind};

use crate::common::{fixture, gzip, idx_bytes, message, same_bits, temp_file};

fn read(bytes: &[u8], options: &IdxOptions) -> somkit_io::Result<Dataset> {
    idx::read_from(Cursor::new(bytes), options)
}

/// The plain bytes and the gzip bytes of the same file.
fn both(bytes: &[u8]) -> [Vec<u8>; 2] {
    [bytes.to_vec(), gzip(bytes)]
}

#[test]
fn reads_u8_images_flattened_and_scaled() {
    for name in ["tiny-images-idx3-ubyte", "tiny-images-idx3-ubyte.gz"] {
        let raw = idx::load(fixture(name), &IdxOptions::new()).unwrap();
        assert_eq!((raw.rows(), raw.dim()), (3, 4));
        assert_eq!(raw.row(0), &[0.0, 51.0, 102.0, 255.0]);
        let scaled = idx::load(fixture(name), &IdxOptions::new().scale_u8(true)).unwrap();
        assert_eq!(scaled.row(0), &[0.0, 0.2, 0.4, 1.0]);
        assert!(scaled.values().iter().all(|v| (0.0..=1.0).contains(v)));
    }
}

#[test]
fn reads_every_element_type_big_endian() {
    let cases: Vec<(u8, Vec<u8>, Vec<f32>)> = vec![
        (0x08, vec![0, 255], vec![0.0, 255.0]),
        (0x09, vec![0x80, 0x7f], vec![-128.0, 127.0]),
        (
            0x0B,
            [-2i16, 300].iter().flat_map(|v| v.to_be_bytes()).collect(),
            vec![-2.0, 300.0],
        ),
        (
            0x0C,
            [-70000i32, 5]
                .iter()
                .flat_map(|v| v.to_be_bytes())
                .collect(),
            vec![-70000.0, 5.0],
        ),
        (
            0x0D,
            [0.25f32, f32::NAN]
                .iter()
                .flat_map(|v| v.to_be_bytes())
                .collect(),
            vec![0.25, f32::NAN],
        ),
        (
            0x0E,
            [-1.5f64, 1e-3]
                .iter()
                .flat_map(|v| v.to_be_bytes())
                .collect(),
            vec![-1.5, 1e-3],
        ),
    ];
    for (code, data, expected) in cases {
        for bytes in both(&idx_bytes(code, &[1, 2], &data)) {
            let loaded = read(&bytes, &IdxOptions::new()).unwrap();
            assert_eq!((loaded.rows(), loaded.dim()), (1, 2));
            assert!(same_bits(loaded.values(), &expected), "type 0x{code:02X}");
        }
    }
}

#[test]
fn reads_headers_of_plain_and_gzip_files() {
    let plain = idx::read_header(fixture("tiny-images-idx3-ubyte")).unwrap();
    let zipped = idx::read_header(fixture("tiny-images-idx3-ubyte.gz")).unwrap();
    assert_eq!(plain.dtype, IdxType::U8);
    assert_eq!(plain.dims, [3, 2, 2]);
    assert_eq!((plain.rows(), plain.dim(), plain.byte_len()), (3, 4, 16));
    assert!(!plain.compressed && zipped.compressed);
    assert_eq!(zipped.dims, plain.dims);
}

#[test]
fn loads_images_with_labels() {
    for suffix in ["", ".gz"] {
        let data = idx::load_labelled(
            fixture(&format!("tiny-images-idx3-ubyte{suffix}")),
            fixture(&format!("tiny-labels-idx1-ubyte{suffix}")),
            &IdxOptions::new().scale_u8(true),
        )
        .unwrap();
        assert_eq!(data.labels().unwrap(), ["7", "0", "9"]);
        assert_eq!(data.row(0), &[0.0, 0.2, 0.4, 1.0]);
        let part = idx::load_labelled(
            fixture(&format!("tiny-images-idx3-ubyte{suffix}")),
            fixture(&format!("tiny-labels-idx1-ubyte{suffix}")),
            &IdxOptions::new().rows(1..3),
        )
        .unwrap();
        assert_eq!(part.labels().unwrap(), ["0", "9"]);
        assert_eq!(part.row(1), &[1.0, 2.0, 3.0, 4.0]);
    }
}

#[test]
fn labels_of_signed_and_wide_types_are_exact() {
    let data: Vec<u8> = [-5i32, 16_777_217]
        .iter()
        .flat_map(|v| v.to_be_bytes())
        .collect();
    for bytes in both(&idx_bytes(0x0C, &[2], &data)) {
        let labels = idx::read_labels_from(Cursor::new(&bytes), None).unwrap();
        assert_eq!(labels, ["-5", "16777217"]);
    }
}

#[test]
fn refuses_mismatched_counts_and_bad_labels() {
    let images = fixture("tiny-images-idx3-ubyte");
    let two = temp_file("two-labels-idx1-ubyte", &idx_bytes(0x08, &[2], &[1, 2]));
    let err = idx::load_labelled(&images, &two, &IdxOptions::new()).unwrap_err();
    assert_eq!(err.file(), Some(two.as_path()));
    assert_eq!(
        err.to_string(),
        format!(
            "{}: holds 2 labels, but the images file {} holds 3 images",
            two.display(),
            images.display()
        )
    );
    let floats = temp_file("float-labels.idx", &idx_bytes(0x0D, &[3], &[0; 12]));
    let err = idx::load_labelled(&images, &floats, &IdxOptions::new());
    assert_eq!(
        message(err),
        "a labels file must be a 1-D array of integers, found f32 data of dimensions (3,)"
    );
    let square = idx_bytes(0x08, &[3, 1], &[1, 2, 3]);
    assert_eq!(
        message(idx::read_labels_from(Cursor::new(&square), None)),
        "a labels file must be a 1-D array of integers, found u8 data of dimensions (3, 1)"
    );
}

#[test]
fn row_ranges_match_the_full_load_plain_and_gzip() {
    let data: Vec<u8> = (0..5 * 6).map(|i| i as u8).collect();
    for bytes in both(&idx_bytes(0x08, &[5, 2, 3], &data)) {
        let full = read(&bytes, &IdxOptions::new()).unwrap();
        for start in 0..=5 {
            for end in start..=5 {
                let part = read(&bytes, &IdxOptions::new().rows(start..end)).unwrap();
                assert_eq!((part.rows(), part.dim()), (end - start, 6));
                assert_eq!(part.values(), &full.values()[start * 6..end * 6]);
            }
        }
        let err = read(&bytes, &IdxOptions::new().rows(3..6));
        assert_eq!(
            message(err),
            "row range 3..6 reaches past the end: the file has 5 rows"
        );
    }
}

#[test]
fn refuses_bad_magic_numbers_and_types() {
    for bytes in both(b"PK\x03\x04 a zip file") {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "not an IDX file: the magic number must be 0x0000TTDD (type, dimensions), found 0x504B0304"
        );
    }
    for bytes in both(&idx_bytes(0x0A, &[1], &[0])) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "unknown IDX data type code 0x0A (expected 0x08, 0x09, 0x0B, 0x0C, 0x0D or 0x0E)"
        );
    }
    assert_eq!(
        message(read(&[0, 0, 8, 0], &IdxOptions::new())),
        "the IDX header declares 0 dimensions: at least 1 is needed"
    );
    assert_eq!(message(read(&[], &IdxOptions::new())), "the file is empty");
}

#[test]
fn refuses_truncated_headers_and_data() {
    for bytes in both(&[0, 0, 8, 3, 0, 0, 0, 2]) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "the file is truncated: it ends inside the header (8 bytes, at least 16 needed)"
        );
    }
    assert_eq!(
        message(read(&[0, 0], &IdxOptions::new())),
        "the file is truncated: it ends inside the header (2 bytes, at least 4 needed)"
    );
    for bytes in both(&idx_bytes(0x08, &[2, 2, 2], &[1; 7])) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "the file is truncated: the header describes 8 bytes of data but only 7 follow it"
        );
    }
    for bytes in both(&idx_bytes(0x08, &[2, 2, 2], &[1; 9])) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "found 1 unexpected byte after the data the header describes"
        );
    }
}

#[test]
fn refuses_huge_claims_before_allocating() {
    // A header claiming a million images over ten bytes of data.
    for bytes in both(&idx_bytes(0x08, &[1_000_000, 28, 28], &[0; 10])) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "the file is truncated: the header describes 784000000 bytes of data but only 10 follow it"
        );
    }
    // Skipping to a row range far into a short compressed stream.
    let bytes = gzip(&idx_bytes(0x08, &[1_000_000, 28, 28], &[0; 10]));
    let err = read(&bytes, &IdxOptions::new().rows(999_999..1_000_000));
    assert_eq!(
        message(err),
        "the file is truncated: the header describes 784000000 bytes of data but only 10 follow it"
    );
    for bytes in both(&idx_bytes(0x0E, &[65536, 65536, 65536, 65536], &[])) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "the header's dimensions (65536, 65536, 65536, 65536) are too large: the data size overflows"
        );
    }
    for bytes in both(&idx_bytes(
        0x08,
        &[0, 4294967295, 4294967295, 4294967295],
        &[],
    )) {
        assert!(matches!(
            read(&bytes, &IdxOptions::new()).unwrap_err().kind(),
            LoadErrorKind::SizeOverflow { .. }
        ));
    }
}

#[test]
fn refuses_scaling_other_types_and_infinite_values() {
    let bytes = idx_bytes(0x0B, &[1, 1], &[0, 1]);
    assert_eq!(
        message(read(&bytes, &IdxOptions::new().scale_u8(true))),
        "scaling to [0, 1] applies to u8 data only, but the file holds i16"
    );
    let data: Vec<u8> = [1.0f32, f32::INFINITY]
        .iter()
        .flat_map(|v| v.to_be_bytes())
        .collect();
    for bytes in both(&idx_bytes(0x0D, &[1, 2], &data)) {
        assert_eq!(
            message(read(&bytes, &IdxOptions::new())),
            "row 0, column 1: the value inf is not a finite f32 (infinite or out of range)"
        );
    }
    let bytes = idx_bytes(0x08, &[3, 0], &[]);
    assert_eq!(
        message(read(&bytes, &IdxOptions::new())),
        "the data has no feature columns"
    );
}

#[test]
fn refuses_corrupt_gzip_data() {
    let mut bytes = vec![0x1f, 0x8b];
    bytes.extend_from_slice(b"this is not deflate data at all");
    let err = read(&bytes, &IdxOptions::new()).unwrap_err();
    assert!(matches!(err.kind(), LoadErrorKind::Decompress(_)), "{err}");
    assert!(
        err.to_string()
            .starts_with("cannot decompress the gzip data: "),
        "{err}"
    );

    // A compressed stream cut short.
    let data: Vec<u8> = (0..4000u32).map(|i| (i * 7 % 251) as u8).collect();
    let full = gzip(&idx_bytes(0x08, &[1000, 4], &data));
    let cut = &full[..full.len() / 2];
    let err = read(cut, &IdxOptions::new()).unwrap_err();
    assert!(
        matches!(err.kind(), LoadErrorKind::TruncatedGzip { decompressed } if *decompressed < 4000),
        "{err}"
    );
    // Cut inside the trailer, after all the data.
    let err = read(&full[..full.len() - 4], &IdxOptions::new());
    assert_eq!(
        message(err),
        "the gzip data is truncated or corrupt: it ends unexpectedly after 4000 bytes of decompressed data"
    );
}

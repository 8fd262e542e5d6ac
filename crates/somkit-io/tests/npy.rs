//! NPY loading: numpy's own files, every supported layout, malformed files, row ranges.

use std::io::Cursor;

use somkit_io::npy::{self, NpyDtype, NpyOptions};
use somkit_io::{Dataset, LoadErrorKind};

use crate::common::{fixture, message, same_bits, temp_path};

/// The values numpy wrote into the 3 × 2 fixtures.
fn a_values() -> Vec<f32> {
    vec![0.5, -1.25, 3.0, 4.0, 1e-3, f32::NAN]
}

/// The values numpy wrote into the 4 × 3 Fortran-order fixtures.
fn b_values() -> Vec<f32> {
    (0..12).map(|i| i as f32 * 0.25).collect()
}

/// NPY version 1.0 bytes with this header dictionary and data.
fn npy_bytes(dict: &str, data: &[u8]) -> Vec<u8> {
    let mut header = dict.to_owned();
    while !(10 + header.len() + 1).is_multiple_of(64) {
        header.push(' ');
    }
    header.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(data);
    out
}

fn read(bytes: &[u8]) -> somkit_io::Result<Dataset> {
    npy::read_from(Cursor::new(bytes), &NpyOptions::new())
}

fn fixture_bytes(name: &str) -> Vec<u8> {
    std::fs::read(fixture(name)).unwrap()
}

#[test]
fn reads_numpy_float32_and_big_endian_float64() {
    for name in ["f32_le_3x2.npy", "f64_be_3x2.npy", "f32_v2_3x2.npy"] {
        let data = npy::load(fixture(name), &NpyOptions::new()).unwrap();
        assert_eq!((data.rows(), data.dim()), (3, 2), "{name}");
        assert!(same_bits(data.values(), &a_values()), "{name}");
        assert_eq!(data.missing_count(), 1);
    }
}

#[test]
fn reads_fortran_order_as_row_major() {
    for name in ["f32_fortran_4x3.npy", "f64_be_fortran_4x3.npy"] {
        let header = npy::read_header(fixture(name)).unwrap();
        assert!(header.fortran_order);
        let data = npy::load(fixture(name), &NpyOptions::new()).unwrap();
        assert_eq!((data.rows(), data.dim()), (4, 3));
        assert_eq!(data.values(), b_values().as_slice(), "{name}");
    }
}

#[test]
fn reads_a_1d_array_as_one_column() {
    let data = npy::load(fixture("f64_1d.npy"), &NpyOptions::new()).unwrap();
    assert_eq!((data.rows(), data.dim()), (4, 1));
    assert_eq!(data.values(), &[1.0, 2.5, -3.0, 0.0]);
}

#[test]
fn reads_the_header_alone() {
    let header = npy::read_header(fixture("f64_be_3x2.npy")).unwrap();
    assert_eq!(header.dtype, NpyDtype::F64);
    assert!(header.big_endian && !header.fortran_order);
    assert_eq!(header.shape, [3, 2]);
    assert_eq!(header.data_offset, 128);
}

#[test]
fn row_ranges_match_the_full_load_in_both_orders() {
    for name in [
        "f32_fortran_4x3.npy",
        "f64_be_fortran_4x3.npy",
        "f32_le_3x2.npy",
        "f64_1d.npy",
    ] {
        let full = npy::load(fixture(name), &NpyOptions::new()).unwrap();
        let (rows, dim) = (full.rows(), full.dim());
        for start in 0..=rows {
            for end in start..=rows {
                let part = npy::load(fixture(name), &NpyOptions::new().rows(start..end)).unwrap();
                assert_eq!(part.rows(), end - start);
                assert!(
                    same_bits(part.values(), &full.values()[start * dim..end * dim]),
                    "{name} {start}..{end}"
                );
            }
        }
    }
    let err = npy::load(
        fixture("f32_fortran_4x3.npy"),
        &NpyOptions::new().rows(0..5),
    );
    assert_eq!(
        message(err),
        "row range 0..5 reaches past the end: the file has 4 rows"
    );
}

#[test]
fn refuses_other_dtypes_naming_them() {
    let expected = |found: &str| {
        format!("unsupported dtype: found {found}, expected float32 or float64 ('<f4', '>f4', '<f8' or '>f8')")
    };
    let err = npy::load(fixture("i64.npy"), &NpyOptions::new());
    assert_eq!(message(err), expected("'<i8'"));
    let err = npy::load(fixture("c64.npy"), &NpyOptions::new());
    assert_eq!(message(err), expected("'<c8'"));
    let err = npy::load(fixture("structured.npy"), &NpyOptions::new());
    assert_eq!(message(err), expected("a structured dtype"));
}

#[test]
fn refuses_other_dimensionalities() {
    let err = npy::load(fixture("f32_3d.npy"), &NpyOptions::new());
    assert_eq!(
        message(err),
        "expected a 1-D or 2-D array, found a 3-D array of shape (2, 2, 2)"
    );
    let err = npy::load(fixture("f32_0d.npy"), &NpyOptions::new());
    assert_eq!(
        message(err),
        "expected a 1-D or 2-D array, found a 0-D array of shape ()"
    );
}

#[test]
fn refuses_infinite_values_naming_row_and_column() {
    let err = npy::load(fixture("f32_inf_2x2.npy"), &NpyOptions::new());
    assert_eq!(
        message(err),
        "row 1, column 0: the value inf is not a finite f32 (infinite or out of range)"
    );
    let mut data = Vec::new();
    for v in [1.0f64, 2.0, 3.0, 1e300] {
        data.extend_from_slice(&v.to_le_bytes());
    }
    let bytes = npy_bytes(
        "{'descr': '<f8', 'fortran_order': True, 'shape': (2, 2), }",
        &data,
    );
    // Fortran order: the fourth value is row 1, column 1.
    assert_eq!(
        message(read(&bytes)),
        "row 1, column 1: the value 1e300 is not a finite f32 (infinite or out of range)"
    );
    // In a row range, rows are still counted in the whole file.
    let err = npy::read_from(Cursor::new(&bytes), &NpyOptions::new().rows(1..2));
    assert!(matches!(
        err.unwrap_err().kind(),
        LoadErrorKind::NotFinite {
            row: 1,
            column: 1,
            ..
        }
    ));
}

#[test]
fn refuses_truncated_and_overlong_files() {
    let bytes = fixture_bytes("f32_le_3x2.npy");
    assert_eq!(
        message(read(&bytes[..bytes.len() - 4])),
        "the file is truncated: the header describes 24 bytes of data but only 20 follow it"
    );
    let mut longer = bytes.clone();
    longer.extend_from_slice(&[0, 0, 0]);
    assert_eq!(
        message(read(&longer)),
        "found 3 unexpected bytes after the data the header describes"
    );
    assert_eq!(
        message(read(&bytes[..9])),
        "the file is truncated: it ends inside the header (9 bytes, at least 10 needed)"
    );
    assert_eq!(
        message(read(&bytes[..50])),
        "the file is truncated: it ends inside the header (50 bytes, at least 128 needed)"
    );
    assert_eq!(
        message(read(&bytes[..4])),
        "the file is truncated: it ends inside the header (4 bytes, at least 10 needed)"
    );
}

#[test]
fn refuses_a_huge_claim_before_allocating() {
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': False, 'shape': (1000000000, 1000), }",
        &[],
    );
    assert_eq!(
        message(read(&bytes)),
        "the file is truncated: the header describes 4000000000000 bytes of data but only 0 follow it"
    );
    let bytes = npy_bytes(
        "{'descr': '<f8', 'fortran_order': False, 'shape': (1099511627776, 1099511627776), }",
        &[],
    );
    assert_eq!(
        message(read(&bytes)),
        "the header's dimensions (1099511627776, 1099511627776) are too large: the data size overflows"
    );
}

#[test]
fn refuses_bad_magic_versions_and_headers() {
    assert_eq!(message(read(b"")), "the file is empty");
    assert_eq!(
        message(read(b"PK\x03\x04 not numpy")),
        "not an NPY file: it does not start with the magic string \\x93NUMPY"
    );
    let mut bytes = fixture_bytes("f32_le_3x2.npy");
    bytes[6] = 4;
    assert_eq!(
        message(read(&bytes)),
        "unsupported NPY format version 4.0 (expected 1.0, 2.0 or 3.0)"
    );
    let huge = b"\x93NUMPY\x02\x00\xff\xff\xff\xff{}";
    assert_eq!(
        message(read(huge)),
        "the NPY header is 4294967295 bytes long, more than the 1048576 accepted"
    );
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': False, 'shapf': (1,), }",
        &[0; 4],
    );
    assert_eq!(
        message(read(&bytes)),
        "malformed NPY header: unexpected key \"shapf\""
    );
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': False, 'shape': (1,), ",
        &[0; 4],
    );
    assert!(matches!(
        read(&bytes).unwrap_err().kind(),
        LoadErrorKind::NpyBadHeader(_)
    ));
    let bytes = npy_bytes("{'descr': '<f4', 'fortran_order': False }", &[]);
    assert_eq!(
        message(read(&bytes)),
        "malformed NPY header: the key 'shape' is missing"
    );
}

#[test]
fn zero_rows_are_an_empty_dataset_and_zero_columns_an_error() {
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }",
        &[],
    );
    let data = read(&bytes).unwrap();
    assert_eq!((data.rows(), data.dim()), (0, 3));
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 0), }",
        &[],
    );
    assert_eq!(message(read(&bytes)), "the data has no feature columns");
}

/// A Fortran-order array with no rows but 10^18 columns holds no data, yet the loader
/// seeked to and read each of its columns in turn and never finished (the `npy` fuzz
/// target times out on this header). An empty range now reads nothing.
#[test]
fn regression_npy_fortran_zero_rows_huge_columns() {
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': True, 'shape': (0, 1000000000000000000), }",
        &[],
    );
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = sender.send(read(&bytes).map(|d| (d.rows(), d.dim())));
    });
    let loaded = receiver
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("loading an empty Fortran-order array finishes");
    assert_eq!(loaded.unwrap(), (0, 1_000_000_000_000_000_000));
    // The same with a row range that selects nothing, in a file with rows.
    let bytes = npy_bytes(
        "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }",
        &[0; 16],
    );
    let data = npy::read_from(Cursor::new(&bytes), &NpyOptions::new().rows(1..1)).unwrap();
    assert_eq!((data.rows(), data.dim()), (0, 2));
}

#[test]
fn writes_what_numpy_writes() {
    // The writer's output for the fixture's values is byte for byte numpy's file.
    let data = Dataset::new(a_values(), 3, 2).unwrap();
    let mut bytes = Vec::new();
    npy::write_to(&mut bytes, &data).unwrap();
    assert_eq!(bytes, fixture_bytes("f32_le_3x2.npy"));

    let path = temp_path("written.npy");
    npy::write(&path, &data).unwrap();
    let back = npy::load(&path, &NpyOptions::new()).unwrap();
    assert!(same_bits(back.values(), data.values()));
    assert_eq!((back.rows(), back.dim()), (3, 2));
}

#[test]
fn reports_a_write_failure_with_its_file() {
    let data = Dataset::new(vec![1.0], 1, 1).unwrap();
    let err = npy::write("/nonexistent/dir/out.npy", &data).unwrap_err();
    assert_eq!(
        err.to_string(),
        "/nonexistent/dir/out.npy: cannot write the file: No such file or directory (os error 2)"
    );
}

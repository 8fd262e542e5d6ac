//! Property tests: what is written as CSV or NPY reads back unchanged.

use std::io::Cursor;

use proptest::prelude::*;
use somkit_io::csv::{self, CsvOptions, Header};
use somkit_io::npy::{self, NpyOptions};
use somkit_io::Dataset;

use crate::common::same_bits;

/// A finite `f32` or a missing value.
fn cell() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => any::<f32>().prop_filter("finite", |v| v.is_finite()),
        1 => Just(f32::NAN),
        1 => -10.0f32..10.0,
    ]
}

/// A dataset of up to 12 rows and 5 columns.
fn dataset() -> impl Strategy<Value = Dataset> {
    (0usize..12, 1usize..5).prop_flat_map(|(rows, dim)| {
        proptest::collection::vec(cell(), rows * dim)
            .prop_map(move |values| Dataset::new(values, rows, dim).unwrap())
    })
}

/// Writes a CSV text: a header, a label column first, missing values as one of the markers.
fn to_csv(data: &Dataset, delimiter: char, missing: &str) -> String {
    let mut text = String::from("label");
    for j in 0..data.dim() {
        text.push_str(&format!("{delimiter}f{j}"));
    }
    text.push('\n');
    for (i, row) in data.iter_rows().enumerate() {
        text.push_str(&format!("row {i}"));
        for v in row {
            text.push(delimiter);
            if v.is_nan() {
                text.push_str(missing);
            } else {
                text.push_str(&v.to_string());
            }
        }
        text.push('\n');
    }
    text
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn csv_round_trips(
        data in dataset(),
        delimiter in prop_oneof![Just(','), Just(';'), Just('\t')],
        missing in prop_oneof![Just(""), Just("NA"), Just("nan"), Just("NaN")],
    ) {
        let text = to_csv(&data, delimiter, missing);
        let options = CsvOptions::new().delimiter(delimiter as u8).label_index(0);
        let result = csv::read_from(text.as_bytes(), &options);
        if data.rows() == 0 {
            prop_assert!(result.is_err());
            return Ok(());
        }
        let back = result.unwrap();
        prop_assert_eq!((back.rows(), back.dim()), (data.rows(), data.dim()));
        prop_assert!(same_bits(back.values(), data.values()));
        let labels: Vec<String> = (0..data.rows()).map(|i| format!("row {i}")).collect();
        prop_assert_eq!(back.labels().unwrap(), labels.as_slice());
        let names: Vec<String> = (0..data.dim()).map(|j| format!("f{j}")).collect();
        prop_assert_eq!(back.feature_names().unwrap(), names.as_slice());

        // The same text without its header reads the same values.
        let body = text.split_once('\n').unwrap().1;
        let headless = csv::read_from(body.as_bytes(), &options.clone().header(Header::Absent)).unwrap();
        prop_assert!(same_bits(headless.values(), data.values()));
    }

    #[test]
    fn csv_row_ranges_are_slices_of_the_full_load(data in dataset(), a in 0usize..13, b in 0usize..13) {
        prop_assume!(data.rows() > 0);
        let (start, end) = (a.min(b).min(data.rows()), a.max(b).min(data.rows()));
        let text = to_csv(&data, ',', "NA");
        let options = CsvOptions::new().label_index(0).rows(start..end);
        let part = csv::read_from(text.as_bytes(), &options).unwrap();
        let dim = data.dim();
        prop_assert!(same_bits(part.values(), &data.values()[start * dim..end * dim]));
    }

    #[test]
    fn npy_round_trips(data in dataset(), a in 0usize..13, b in 0usize..13) {
        let mut bytes = Vec::new();
        npy::write_to(&mut bytes, &data).unwrap();
        prop_assert_eq!(bytes.len() % 4, 0);
        let back = npy::read_from(Cursor::new(&bytes), &NpyOptions::new()).unwrap();
        prop_assert_eq!((back.rows(), back.dim()), (data.rows(), data.dim()));
        prop_assert!(same_bits(back.values(), data.values()));

        let (start, end) = (a.min(b).min(data.rows()), a.max(b).min(data.rows()));
        let part = npy::read_from(Cursor::new(&bytes), &NpyOptions::new().rows(start..end)).unwrap();
        let dim = data.dim();
        prop_assert!(same_bits(part.values(), &data.values()[start * dim..end * dim]));
    }

    #[test]
    fn loaders_never_panic_on_damaged_files(
        which in 0usize..6,
        edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..5),
        cut in proptest::option::of(any::<usize>()),
        range in proptest::option::of((0usize..4, 0usize..4)),
    ) {
        let names = [
            "f32_le_3x2.npy",
            "f64_be_fortran_4x3.npy",
            "tiny-images-idx3-ubyte",
            "tiny-images-idx3-ubyte.gz",
            "tiny-labels-idx1-ubyte.gz",
            "tiny.csv",
        ];
        let mut bytes = std::fs::read(crate::common::fixture(names[which])).unwrap();
        for (at, byte) in edits {
            let at = at % bytes.len();
            bytes[at] = byte;
        }
        if let Some(cut) = cut {
            bytes.truncate(cut % (bytes.len() + 1));
        }
        let rows = range.map(|(a, b)| a.min(b)..a.max(b));
        let mut csv_options = CsvOptions::new();
        let mut npy_options = NpyOptions::new();
        let mut idx_options = somkit_io::idx::IdxOptions::new();
        if let Some(rows) = rows.clone() {
            csv_options = csv_options.rows(rows.clone());
            npy_options = npy_options.rows(rows.clone());
            idx_options = idx_options.rows(rows);
        }
        let _ = csv::read_from(bytes.as_slice(), &csv_options.clone().label_index(0));
        let _ = csv::read_from(bytes.as_slice(), &csv_options.label_name("name"));
        let _ = npy::read_from(Cursor::new(&bytes), &npy_options);
        let _ = somkit_io::idx::read_from(Cursor::new(&bytes), &idx_options.clone().scale_u8(true));
        let _ = somkit_io::idx::read_labels_from(Cursor::new(&bytes), rows);
        let _ = somkit_io::idx::read_header_from(Cursor::new(&bytes));
    }

    #[test]
    fn loaders_never_panic_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        let _ = csv::read_from(bytes.as_slice(), &CsvOptions::new());
        let _ = npy::read_from(Cursor::new(&bytes), &NpyOptions::new());
        let _ = somkit_io::idx::read_from(Cursor::new(&bytes), &Default::default());
    }
}

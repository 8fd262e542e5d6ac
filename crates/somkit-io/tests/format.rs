//! Choosing the loader from the file name.

use somkit_io::csv::CsvOptions;
use somkit_io::idx::IdxOptions;
use somkit_io::{load, Format, LoadOptions};

use crate::common::{fixture, gzip, message, temp_file};

#[test]
fn recognises_names() {
    for (name, format) in [
        ("a.csv", Some(Format::Csv)),
        ("A.CSV", Some(Format::Csv)),
        ("a.tsv", Some(Format::Csv)),
        ("a.csv.gz", Some(Format::Csv)),
        ("a.npy", Some(Format::Npy)),
        ("a.idx", Some(Format::Idx)),
        ("train-images-idx3-ubyte", Some(Format::Idx)),
        ("t10k-labels.idx1-ubyte", Some(Format::Idx)),
        ("images-idx3-ubyte.gz", Some(Format::Idx)),
        ("something.gz", Some(Format::Idx)),
        ("a.txt", None),
        ("csv", None),
    ] {
        assert_eq!(Format::from_path(name), format, "{name}");
    }
}

#[test]
fn loads_each_format_by_name() {
    let csv = load(
        fixture("tiny.csv"),
        &LoadOptions::new().csv(CsvOptions::new().label_name("name")),
    )
    .unwrap();
    assert_eq!(csv.labels().unwrap(), ["black", "grey", "white"]);
    let npy = load(fixture("f32_le_3x2.npy"), &LoadOptions::new()).unwrap();
    assert_eq!(npy.dim(), 2);
    let idx = load(
        fixture("tiny-images-idx3-ubyte.gz"),
        &LoadOptions::new().idx(IdxOptions::new().scale_u8(true)),
    )
    .unwrap();
    assert_eq!(idx.row(0)[3], 1.0);
}

#[test]
fn applies_one_row_range_to_every_format() {
    let options = LoadOptions::new()
        .csv(CsvOptions::new().label_name("name"))
        .rows(1..3);
    assert_eq!(load(fixture("tiny.csv"), &options).unwrap().rows(), 2);
    assert_eq!(load(fixture("f32_le_3x2.npy"), &options).unwrap().rows(), 2);
    assert_eq!(
        load(fixture("tiny-images-idx3-ubyte"), &options)
            .unwrap()
            .rows(),
        2
    );
}

#[test]
fn a_forced_format_overrides_the_name() {
    let path = temp_file("numbers.txt", b"1,2\n3,4\n");
    assert_eq!(
        message(load(&path, &LoadOptions::new())),
        "cannot tell the format from the file name: expected .csv, .npy, .idx, a name ending in \"ubyte\", or .gz (IDX)"
    );
    let data = load(&path, &LoadOptions::new().format(Format::Csv)).unwrap();
    assert_eq!(data.rows(), 2);
}

#[test]
fn refuses_compressed_npy() {
    let bytes = std::fs::read(fixture("f32_le_3x2.npy")).unwrap();
    let path = temp_file("array.npy.gz", &gzip(&bytes));
    assert_eq!(
        message(load(&path, &LoadOptions::new())),
        "compressed NPY files are not supported: decompress the file first"
    );
}

//! The bundled MNIST sample, `data/mnist-10k`.

use std::collections::BTreeMap;

use somkit_io::idx::{self, IdxOptions, IdxType};

use crate::common::dataset_file;

const IMAGES: &str = "mnist-10k/images-idx3-ubyte.gz";
const LABELS: &str = "mnist-10k/labels-idx1-ubyte.gz";

#[test]
fn has_ten_thousand_labelled_images_with_the_documented_digit_counts() {
    let data = idx::load_labelled(
        dataset_file(IMAGES),
        dataset_file(LABELS),
        &IdxOptions::new().scale_u8(true),
    )
    .unwrap();
    assert_eq!((data.rows(), data.dim()), (10_000, 784));
    assert!(data.values().iter().all(|v| (0.0..=1.0).contains(v)));
    assert!(data.values().contains(&1.0) && data.values().contains(&0.0));
    let mut counts = BTreeMap::new();
    for label in data.labels().unwrap() {
        *counts.entry(label.as_str()).or_insert(0) += 1;
    }
    let expected: BTreeMap<&str, usize> = [
        ("0", 1001),
        ("1", 1127),
        ("2", 991),
        ("3", 1032),
        ("4", 980),
        ("5", 863),
        ("6", 1014),
        ("7", 1070),
        ("8", 944),
        ("9", 978),
    ]
    .into_iter()
    .collect();
    assert_eq!(counts, expected);
}

#[test]
fn headers_say_images_and_labels() {
    let images = idx::read_header(dataset_file(IMAGES)).unwrap();
    assert_eq!(
        (images.dtype, images.dims.as_slice()),
        (IdxType::U8, &[10_000, 28, 28][..])
    );
    assert!(images.compressed);
    let labels = idx::read_header(dataset_file(LABELS)).unwrap();
    assert_eq!(
        (labels.dtype, labels.dims.as_slice()),
        (IdxType::U8, &[10_000][..])
    );
}

#[test]
fn the_test_split_read_alone_matches_the_full_load() {
    let options = IdxOptions::new().scale_u8(true);
    let full = idx::load_labelled(dataset_file(IMAGES), dataset_file(LABELS), &options).unwrap();
    let test = idx::load_labelled(
        dataset_file(IMAGES),
        dataset_file(LABELS),
        &options.clone().rows(8_000..10_000),
    )
    .unwrap();
    assert_eq!(test.rows(), 2_000);
    assert_eq!(test.values(), &full.values()[8_000 * 784..]);
    assert_eq!(test.labels().unwrap(), &full.labels().unwrap()[8_000..]);
}

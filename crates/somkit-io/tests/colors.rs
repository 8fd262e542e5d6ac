//! The bundled colour tables, `data/colors`.

use somkit_io::csv::{self, CsvOptions};

use crate::common::dataset_file;

fn load(name: &str) -> somkit_io::Dataset {
    csv::load(dataset_file(name), &CsvOptions::new().label_name("name")).unwrap()
}

#[test]
fn greys5_are_the_five_grey_levels_of_table_3_1() {
    let greys = load("colors/greys5.csv");
    assert_eq!((greys.rows(), greys.dim()), (5, 3));
    assert_eq!(greys.feature_names().unwrap(), ["r", "g", "b"]);
    assert_eq!(
        greys.labels().unwrap(),
        ["black", "dark grey", "medium grey", "light grey", "white"]
    );
    let levels: Vec<f32> = greys.iter_rows().map(|row| row[0]).collect();
    assert_eq!(levels, [0.0, 0.33, 0.5, 0.66, 1.0]);
    assert!(greys
        .iter_rows()
        .all(|row| row[0] == row[1] && row[1] == row[2]));
}

#[test]
fn colors16_are_the_sixteen_colours_of_table_4_1() {
    let colours = load("colors/colors16.csv");
    assert_eq!((colours.rows(), colours.dim()), (16, 3));
    assert_eq!(colours.missing_count(), 0);
    assert!(colours.values().iter().all(|v| (0.0..=1.0).contains(v)));
    let greys = load("colors/greys5.csv");
    assert_eq!(&colours.values()[..15], greys.values());
    let labels = colours.labels().unwrap();
    let find = |name: &str| {
        colours
            .row(labels.iter().position(|l| l == name).unwrap())
            .to_vec()
    };
    assert_eq!(find("orange"), [1.0, 0.647, 0.0]);
    assert_eq!(find("lilac"), [0.6, 0.5, 1.0]);
    assert_eq!(find("grey blue"), [0.33, 0.4, 0.67]);
    assert_eq!(find("sky blue"), [0.125, 0.529, 1.0]);
    assert_eq!(find("dark blue"), [0.0, 0.0, 0.5]);
    let mut unique = labels.to_vec();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), 16);
}

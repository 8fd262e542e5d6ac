//! The numeric range end to end: random finite values across the whole f32 range, written
//! as CSV text and as NPY, go through the command line's loaders and then through the
//! SOM library's checks and training entry points. Every step either gives a typed error
//! or a finite result: no panic, no infinite or NaN distance, metric or weight.

use std::io::Cursor;

use proptest::prelude::*;
use somkit::{Grid, Init, Samples, Som, TrainConfig, VectorDistance};
use somkit_io::{csv, npy, Dataset};

/// Finite f32 values of any magnitude: most of a data set shares one decade (as real
/// data do), some are drawn from every finite bit pattern (subnormals up to `f32::MAX`).
fn value(decade: i32) -> impl Strategy<Value = f32> {
    let any_finite = prop::num::f32::POSITIVE
        | prop::num::f32::NEGATIVE
        | prop::num::f32::NORMAL
        | prop::num::f32::SUBNORMAL
        | prop::num::f32::ZERO;
    prop_oneof![
        4 => (-1.0f64..1.0).prop_map(move |u| (u * 10f64.powi(decade)) as f32),
        1 => any_finite,
    ]
}

/// A data set of 1 to 6 samples of dimension 1 to 4.
fn data() -> impl Strategy<Value = (Vec<f32>, usize)> {
    (1usize..=4, 1usize..=6, -45i32..=38).prop_flat_map(|(dim, rows, decade)| {
        (prop::collection::vec(value(decade), dim * rows), Just(dim))
    })
}

fn csv_text(values: &[f32], dim: usize) -> String {
    let mut text: String = (0..dim)
        .map(|c| format!("c{c}"))
        .collect::<Vec<_>>()
        .join(",");
    text.push('\n');
    for row in values.chunks(dim) {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    text
}

fn npy_bytes(values: &[f32], dim: usize) -> Vec<u8> {
    let data = Dataset::new(values.to_vec(), values.len() / dim, dim).unwrap();
    let mut bytes = Vec::new();
    npy::write_to(&mut bytes, &data).unwrap();
    bytes
}

/// A map's codebook, measurements and best-matching units are all finite.
fn assert_finite(som: &Som, data: &Samples, what: &str) -> Result<(), TestCaseError> {
    prop_assert!(som.codebook().iter().all(|w| w.is_finite()), "{}", what);
    let q = som
        .quality(data)
        .map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
    prop_assert!(
        q.quantization_error.is_finite() && q.topographic_error.is_finite() && q.loss.is_finite(),
        "{}: {:?}",
        what,
        q
    );
    let bmus = som
        .bmus(data)
        .map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
    prop_assert!(bmus.iter().all(|b| b.distance.is_finite()), "{}", what);
    prop_assert!(som.u_matrix().iter().all(|u| u.is_finite()), "{}", what);
    Ok(())
}

/// Loaded data through every initialisation, both training modes and two distances.
fn train_everything(data: &Samples) -> Result<(), TestCaseError> {
    let grid = Grid::hexagonal(2, 3).unwrap();
    for init in [Init::Pca, Init::Uniform, Init::Samples] {
        let Ok(som) = Som::initialised(grid, data, &init, 1) else {
            continue; // a typed error is a valid outcome
        };
        for distance in [VectorDistance::Euclidean, VectorDistance::Cosine] {
            for config in [TrainConfig::online(2), TrainConfig::batch(2)] {
                let what = format!("{init:?}, {distance:?}, {config:?}");
                let mut som = som.clone().with_distance(distance);
                assert_finite(&som, data, &what)?;
                let trainer = config.check(&grid).unwrap();
                if trainer.train(&mut som, data, &mut ()).is_ok() {
                    assert_finite(&som, data, &what)?;
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 96,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn loaders_and_training_give_a_finite_result_or_a_typed_error((values, dim) in data()) {
        let from_csv = csv::read_from(csv_text(&values, dim).as_bytes(), &csv::CsvOptions::new());
        let from_npy = npy::read_from(Cursor::new(npy_bytes(&values, dim)), &npy::NpyOptions::new());
        for loaded in [from_csv, from_npy] {
            // Every finite f32 loads (its shortest text round-trips exactly).
            let loaded = loaded.map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(loaded.values(), &values[..]);
            match Samples::new(loaded.values(), loaded.dim()) {
                Ok(samples) => {
                    let bound = somkit::data::max_magnitude(dim);
                    prop_assert!(values.iter().all(|v| v.abs() <= bound));
                    train_everything(&samples)?;
                }
                Err(e) => {
                    let message = e.to_string();
                    prop_assert!(message.contains("beyond ±"), "{}", message);
                }
            }
        }
    }

    #[test]
    fn csv_values_beyond_f32_are_a_typed_error(mantissa in 1.0f64..9.9, exponent in 39i32..308) {
        let text = format!("x,y\n0,{mantissa}e{exponent}\n");
        let err = csv::read_from(text.as_bytes(), &csv::CsvOptions::new()).unwrap_err();
        prop_assert!(err.to_string().contains("not a finite f32"), "{}", err);
    }
}

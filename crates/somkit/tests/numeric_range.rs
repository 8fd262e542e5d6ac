//! The numeric range of data and codebooks (`somkit::data::max_magnitude`): values beyond it
//! are refused where they enter, with the value, the bound and the place; values up to it
//! give finite distances, metrics and codebooks in every path.

use somkit::data::max_magnitude;
use somkit::{
    Grid, Init, Kernel, Neighbourhood, Samples, Som, SomError, TrainConfig, VectorDistance,
};

/// Finite data whose f32 squared distances overflowed (D4): |x − w| ≈ 2e20.
const BIG20: [f32; 10] = [1e20, -1e20, -1e20, 1e20, 2e20, 2e20, -2e20, 0.0, 0.0, 1e20];

#[test]
fn d4_f32_overflowing_data_is_refused_with_value_bound_and_place() {
    let err = Samples::new(&BIG20, 2).unwrap_err();
    assert_eq!(
        err,
        SomError::ValueOutOfRange {
            row: 0,
            col: 0,
            value: 1e20,
            bound: 1.6e18,
            dim: 2
        }
    );
    assert!(err
        .to_string()
        .contains("1e20 at row 0, column 0 is beyond ±1.6e18"));
    assert!(Samples::with_missing(&BIG20, 2).is_err());
    // A single sample (bmu) and a codebook are checked the same way.
    let som = Som::new(Grid::rectangular(1, 2).unwrap(), 2, vec![0.0; 4]).unwrap();
    assert!(matches!(
        som.bmu(&[1e20, 0.0]),
        Err(SomError::ValueOutOfRange { col: 0, .. })
    ));
    let err = Som::new(
        Grid::rectangular(1, 2).unwrap(),
        2,
        vec![0.0, 0.0, 0.0, 1e30],
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "codebook: unit 1, component 1 is 1e30, but every weight must be finite and within \
         ±1.6e18, the largest magnitude for maps of dimension 2"
    );
}

#[test]
fn d4_constant_init_beyond_the_bound_is_refused() {
    let x = [0.1f32, 0.2, 0.3, 0.4, 0.5, 0.6];
    let data = Samples::new(&x, 3).unwrap();
    let grid = Grid::rectangular(2, 2).unwrap();
    let err = Som::initialised(grid, &data, &Init::Constant(1e30), 0).unwrap_err();
    assert!(
        matches!(err, SomError::WeightOutOfRange { what: "constant init", value, .. } if value == 1e30),
        "{err}"
    );
    let err =
        Som::initialised(grid, &data, &Init::ConstantVector(vec![0.0, -4e18, 0.0]), 0).unwrap_err();
    assert!(
        matches!(err, SomError::WeightOutOfRange { component: 1, .. }),
        "{err}"
    );
}

#[test]
fn d6_data_at_the_f32_limit_is_refused_not_blamed_on_the_learning_rate() {
    let e = [3e38f32, 3e38, -3e38, -3e38];
    let err = Samples::new(&e, 2).unwrap_err();
    assert!(
        matches!(err, SomError::ValueOutOfRange { value, .. } if value == 3e38),
        "{err}"
    );
    assert!(!err.to_string().contains("learning rate"));
    assert!(Samples::new(&[f32::MAX, -f32::MAX], 1).is_err());
}

/// Data at ± the bound in every component, in the corners of the box: the largest
/// distances the contract allows.
fn corners(dim: usize) -> Vec<f32> {
    let b = max_magnitude(dim);
    let mut x = Vec::new();
    for i in 0..(1usize << dim.min(4)) {
        x.extend((0..dim).map(|c| if (i >> (c % 4)) & 1 == 1 { b } else { -b }));
    }
    x
}

fn assert_finite(som: &Som, data: &Samples, what: &str) {
    assert!(
        som.codebook()
            .iter()
            .all(|w| w.abs() <= max_magnitude(som.dim())),
        "{what}"
    );
    let q = som.quality(data).unwrap();
    assert!(
        q.quantization_error.is_finite() && q.topographic_error.is_finite() && q.loss.is_finite(),
        "{what}: {q:?}"
    );
    for b in som.bmus(data).unwrap() {
        assert!(b.distance.is_finite(), "{what}");
    }
    assert!(som.u_matrix().iter().all(|u| u.is_finite()), "{what}");
    let h = Neighbourhood::new(Kernel::Gaussian);
    assert!(som.distortion(data, &h, 1.0).unwrap().is_finite(), "{what}");
}

#[test]
fn data_at_the_bound_train_to_finite_metrics_in_every_path() {
    for dim in [1, 2, 3, 17] {
        let x = corners(dim);
        let data = Samples::new(&x, dim).unwrap();
        let grid = Grid::hexagonal(3, 4).unwrap();
        for init in [
            Init::Pca,
            Init::Uniform,
            Init::Samples,
            Init::Constant(max_magnitude(dim)),
        ] {
            for distance in [
                VectorDistance::Euclidean,
                VectorDistance::Cosine,
                VectorDistance::Manhattan,
            ] {
                for batch in [false, true] {
                    let what = format!("dim {dim}, {init:?}, {distance:?}, batch {batch}");
                    let mut som = Som::initialised(grid, &data, &init, 3)
                        .unwrap()
                        .with_distance(distance);
                    assert_finite(&som, &data, &what);
                    let config = if batch {
                        TrainConfig::batch(3)
                    } else {
                        TrainConfig::online(3)
                    };
                    let trainer = config.check(&grid).unwrap();
                    trainer.train(&mut som, &data, &mut ()).unwrap();
                    assert_finite(&som, &data, &what);
                }
            }
        }
    }
}

#[test]
fn a_mexican_hat_pushing_weights_beyond_the_bound_is_a_divergence() {
    let x = corners(2);
    let data = Samples::new(&x, 2).unwrap();
    let grid = Grid::rectangular(4, 4).unwrap();
    let trainer = TrainConfig::online(20)
        .neighbourhood(Neighbourhood::new(Kernel::MexicanHat))
        .learning_rate(somkit::Schedule::constant(3.0))
        .radius(somkit::Schedule::constant(3.0))
        .check(&grid)
        .unwrap();
    let mut som = Som::initialised(grid, &data, &Init::Uniform, 0).unwrap();
    let err = trainer.train(&mut som, &data, &mut ()).unwrap_err();
    assert!(
        matches!(err, SomError::Diverged { bound, dim: 2, .. } if bound == 1.6e18),
        "{err}"
    );
}

//! The dataset type's checks.

use somkit_io::{Dataset, DatasetError};

#[test]
fn refuses_parts_that_do_not_fit() {
    assert_eq!(
        Dataset::new(vec![1.0; 5], 2, 2).unwrap_err().to_string(),
        "5 values do not make 2 rows of dimension 2"
    );
    assert_eq!(
        Dataset::new(vec![], 0, 0).unwrap_err(),
        DatasetError::ZeroDimension
    );
    assert_eq!(
        Dataset::new(vec![1.0; 4], usize::MAX, 2).unwrap_err(),
        DatasetError::LengthMismatch {
            len: 4,
            rows: usize::MAX,
            dim: 2
        }
    );
    let data = Dataset::new(vec![1.0; 4], 2, 2).unwrap();
    assert_eq!(
        data.clone()
            .with_labels(vec!["a".into()])
            .unwrap_err()
            .to_string(),
        "1 labels for 2 rows"
    );
    assert_eq!(
        data.with_feature_names(vec!["a".into()])
            .unwrap_err()
            .to_string(),
        "1 feature names for dimension 2"
    );
}

#[test]
fn an_empty_dataset_keeps_its_dimension() {
    let data = Dataset::new(vec![], 0, 3).unwrap();
    assert!(data.is_empty());
    assert_eq!(data.dim(), 3);
    assert_eq!(data.iter_rows().count(), 0);
}

use somkit_assign::stats::{
    anderson_darling, hoeffding_matrix, normal_cdf, normal_percentile, qq_normal, z_score,
};

#[test]
fn anderson_darling_matches_a_known_value() {
    // Reference: scipy.stats.anderson gives A² = 0.946772 for this sample; the adjusted
    // statistic and the D'Agostino-Stephens p-value follow from it.
    let x = [
        148.0, 154.0, 158.0, 160.0, 161.0, 162.0, 166.0, 170.0, 182.0, 195.0, 236.0,
    ];
    let ad = anderson_darling(&x).unwrap();
    assert!(
        (ad.statistic - 0.9467718795988862).abs() < 1e-9,
        "{}",
        ad.statistic
    );
    assert!((ad.adjusted - 1.028929769977302).abs() < 1e-9);
    assert!((ad.p_value - 0.010454024005147776).abs() < 1e-9);
    // Small p: evidence against normality at 5 %, not at 1 %.
    assert!(ad.rejects_normality(0.05));
    assert!(!ad.rejects_normality(0.01));
    let ad = anderson_darling(&[2.1, 3.4, 1.9, 5.6, 4.4, 3.3, 2.8, 3.9, 4.1, 2.5]).unwrap();
    assert!((ad.statistic - 0.1693306479823118).abs() < 1e-9);
    assert!(ad.p_value > 0.5);
    assert!(anderson_darling(&[1.0, 1.0, 1.0]).is_err());
    assert!(anderson_darling(&[1.0, 2.0]).is_err());
}

#[test]
fn z_scores_and_percentiles() {
    // The report's 7 x 7 case, computed the right way: (14.58 - 26.84) / 5.172.
    let z = z_score(14.58, 26.84, 5.172);
    assert!((z + 2.3705).abs() < 1e-3);
    let p = normal_percentile(14.58, 26.84, 5.172);
    assert!((p - 0.888).abs() < 0.01, "{p}");
    assert!((normal_cdf(0.0) - 0.5).abs() < 1e-15);
    assert!((normal_cdf(1.959963984540054) - 0.975).abs() < 1e-9);
}

#[test]
fn hoeffding_small_case_by_hand() {
    // 3 x 3: the six permutation costs of this matrix
    let d = [1.0, 2.0, 4.0, 3.0, 1.0, 5.0, 2.0, 6.0, 1.0];
    let perms = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let costs: Vec<f64> = perms
        .iter()
        .map(|p| (0..3).map(|i| d[i * 3 + p[i]]).sum())
        .collect();
    let mean = costs.iter().sum::<f64>() / 6.0;
    let var = costs.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / 6.0;
    let (m, v) = hoeffding_matrix(&d, 3);
    assert!((m - mean).abs() < 1e-12 && (v - var).abs() < 1e-12);
}

#[test]
fn qq_points_are_sorted() {
    let q = qq_normal(&[3.0, 1.0, 2.0, 5.0, 4.0]);
    assert!(q
        .windows(2)
        .all(|w| w[0].theoretical < w[1].theoretical && w[0].observed <= w[1].observed));
    assert!((q[2].theoretical).abs() < 1e-12);
}

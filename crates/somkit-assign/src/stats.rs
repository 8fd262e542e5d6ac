//! Statistics of the arrangement space: Hoeffding's closed forms, z-scores, the
//! Anderson–Darling normality test and QQ-plot data.
//!
//! The Anderson–Darling test's null hypothesis is that the sample is normal: a *small*
//! p-value is evidence *against* normality; a large one only means normality is not
//! rejected.

use statrs::distribution::{ContinuousCDF, Normal};
use statrs::function::erf::erfc;

use crate::enumerate::Histogram;
use crate::error::{AssignError, Result};
use crate::instance::Instance;

/// Mean and variance of Σ_i d(i, π(i)) over all n! permutations π of an n × n matrix
/// (Hoeffding 1951): E = (1/n)·Σ d_ij and Var = (1/(n−1))·Σ (d_ij − d_i· − d_·j + d_··)²
/// with row means d_i·, column means d_·j and grand mean d_··. Var is 0 for n = 1.
///
/// ```
/// use somkit_assign::stats::hoeffding_matrix;
/// // Two permutations with costs 1 + 4 = 5 and 2 + 3 = 5.
/// let (mean, var) = hoeffding_matrix(&[1.0, 2.0, 3.0, 4.0], 2);
/// assert_eq!((mean, var), (5.0, 0.0));
/// ```
pub fn hoeffding_matrix(d: &[f64], n: usize) -> (f64, f64) {
    assert_eq!(d.len(), n * n, "hoeffding_matrix needs an n x n matrix");
    if n == 0 {
        return (0.0, 0.0);
    }
    let nf = n as f64;
    let mut row = vec![0.0; n];
    let mut col = vec![0.0; n];
    for i in 0..n {
        for j in 0..n {
            row[i] += d[i * n + j];
            col[j] += d[i * n + j];
        }
    }
    let total: f64 = row.iter().sum();
    let grand = total / (nf * nf);
    let mean = total / nf;
    if n == 1 {
        return (mean, 0.0);
    }
    let mut ss = 0.0;
    for i in 0..n {
        for j in 0..n {
            let r = d[i * n + j] - row[i] / nf - col[j] / nf + grand;
            ss += r * r;
        }
    }
    (mean, ss / (nf - 1.0))
}

/// Hoeffding's mean and variance of the cost of a uniformly random permutation, for an
/// instance with K = M.
pub fn hoeffding(inst: &Instance) -> Result<(f64, f64)> {
    let (k, m) = (inst.num_robots(), inst.num_targets());
    if k != m {
        return Err(AssignError::NotSquare {
            robots: k,
            targets: m,
        });
    }
    Ok(hoeffding_matrix(&inst.distance_matrix(), k))
}

/// z-score (x − μ)/σ.
///
/// ```
/// // A SOM cost of 14.58 against arrangements of mean 26.84 and standard deviation 5.172
/// // (the 7 × 7 case of the course report, see the workspace README).
/// let z = somkit_assign::stats::z_score(14.58, 26.84, 5.172);
/// assert!((z - (-2.37)).abs() < 0.005);
/// ```
pub fn z_score(x: f64, mean: f64, std_dev: f64) -> f64 {
    (x - mean) / std_dev
}

/// Standard normal distribution function Φ(z).
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

/// Standard normal quantile Φ⁻¹(p) for p in (0, 1).
pub fn normal_quantile(p: f64) -> f64 {
    Normal::standard().inverse_cdf(p)
}

/// Normal-approximation percentile of x: 100·Φ((x − μ)/σ), to set beside the exact one.
pub fn normal_percentile(x: f64, mean: f64, std_dev: f64) -> f64 {
    100.0 * normal_cdf(z_score(x, mean, std_dev))
}

/// The Anderson–Darling normality test with mean and variance estimated from the sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AndersonDarling {
    /// Sample size.
    pub n: usize,
    /// A² = −n − (1/n)·Σ (2i − 1)·[ln Φ(z_(i)) + ln(1 − Φ(z_(n+1−i)))].
    pub statistic: f64,
    /// A*² = A²·(1 + 0.75/n + 2.25/n²) (Stephens; D'Agostino & Stephens 1986).
    pub adjusted: f64,
    /// p-value from the piecewise formula of D'Agostino & Stephens (1986, table 4.9).
    pub p_value: f64,
}

impl AndersonDarling {
    /// Whether normality is rejected at significance level `alpha` (p-value below it).
    pub fn rejects_normality(&self, alpha: f64) -> bool {
        self.p_value < alpha
    }
}

/// Runs the Anderson–Darling normality test on a sample (at least 3 finite values, not all
/// equal).
///
/// ```
/// use somkit_assign::stats::anderson_darling;
/// let ad = anderson_darling(&[2.1, 3.4, 1.9, 5.6, 4.4, 3.3, 2.8, 3.9, 4.1, 2.5])?;
/// assert!(!ad.rejects_normality(0.05)); // p is large: no evidence against normality
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn anderson_darling(sample: &[f64]) -> Result<AndersonDarling> {
    let n = sample.len();
    if n < 3 {
        return Err(AssignError::InvalidParameter {
            name: "sample size",
            value: n.to_string(),
            reason: "the Anderson-Darling test needs at least 3 values",
        });
    }
    if sample.iter().any(|x| !x.is_finite()) {
        return Err(AssignError::InvalidParameter {
            name: "sample",
            value: "non-finite value".into(),
            reason: "every value must be finite",
        });
    }
    let mut x = sample.to_vec();
    x.sort_by(f64::total_cmp);
    let nf = n as f64;
    let mean = x.iter().sum::<f64>() / nf;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (nf - 1.0);
    if var <= 0.0 {
        return Err(AssignError::InvalidParameter {
            name: "sample",
            value: "constant".into(),
            reason: "the values must not all be equal",
        });
    }
    let sd = var.sqrt();
    // ln Φ(z) and ln(1 − Φ(z)) = ln Φ(−z), floored to stay finite in the far tails.
    let ln_cdf = |z: f64| normal_cdf(z).max(f64::MIN_POSITIVE).ln();
    let mut s = 0.0;
    for i in 0..n {
        let zi = (x[i] - mean) / sd;
        let zj = (x[n - 1 - i] - mean) / sd;
        s += (2 * i + 1) as f64 * (ln_cdf(zi) + ln_cdf(-zj));
    }
    let a2 = -nf - s / nf;
    let a = a2 * (1.0 + 0.75 / nf + 2.25 / (nf * nf));
    let p = if a >= 0.6 {
        (1.2937 - 5.709 * a + 0.0186 * a * a).exp()
    } else if a >= 0.34 {
        (0.9177 - 4.279 * a - 1.38 * a * a).exp()
    } else if a >= 0.2 {
        1.0 - (-8.318 + 42.796 * a - 59.938 * a * a).exp()
    } else {
        1.0 - (-13.436 + 101.14 * a - 223.73 * a * a).exp()
    };
    Ok(AndersonDarling {
        n,
        statistic: a2,
        adjusted: a,
        p_value: p.clamp(0.0, 1.0),
    })
}

/// A point of a normal QQ plot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QqPoint {
    /// Standard normal quantile.
    pub theoretical: f64,
    /// The sample value (or cost) at that quantile.
    pub observed: f64,
}

/// Normal QQ-plot data of a sample: the sorted values against the standard normal
/// quantiles of Blom's plotting positions (i − 3/8)/(n + 1/4).
pub fn qq_normal(sample: &[f64]) -> Vec<QqPoint> {
    let mut x = sample.to_vec();
    x.sort_by(f64::total_cmp);
    let nf = x.len() as f64;
    x.iter()
        .enumerate()
        .map(|(i, &v)| QqPoint {
            theoretical: normal_quantile((i as f64 + 1.0 - 0.375) / (nf + 0.25)),
            observed: v,
        })
        .collect()
}

/// Normal QQ-plot data of a histogram (for enumerations too large to keep every cost): for
/// each non-empty bin, its centre against the standard normal quantile of the share of
/// arrangements below the bin plus half of the bin's own.
pub fn qq_histogram(h: &Histogram) -> Vec<QqPoint> {
    let total = h.total() as f64;
    let edges = h.edges();
    let mut below = h.underflow as f64;
    let mut out = Vec::new();
    for (b, &c) in h.counts.iter().enumerate() {
        if c > 0 {
            let p = (below + 0.5 * c as f64) / total;
            out.push(QqPoint {
                theoretical: normal_quantile(p),
                observed: 0.5 * (edges[b] + edges[b + 1]),
            });
        }
        below += c as f64;
    }
    out
}

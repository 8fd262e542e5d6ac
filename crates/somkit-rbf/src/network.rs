//! The network: Gaussian units, their widths, and output weights by regularised least
//! squares.
//!
//! y_i(x) = Σ_k w_ik·φ_k(x) (+ a bias w_i0 when asked), φ_k(x) = exp(−‖x − c_k‖²/(2σ_k²)).
//! Fitting picks the centres c_k ([`Centres`]), the widths σ_k ([`Width`]), then solves
//! (ΦᵀΦ + λI)·W = ΦᵀY, with Φ the n × N matrix of unit responses on the training inputs,
//! by a Cholesky factorisation (faer). With one centre per training sample and a small λ
//! the network interpolates the training targets.
//!
//! Unit responses of many samples use ‖x − c‖² = ‖x‖² − 2x·c + ‖c‖², one product per
//! block of rows, when the dimension is large enough for a product to pay; blocks run in
//! parallel and each is computed the same way whatever the thread count.

use faer::linalg::matmul::matmul;
use faer::linalg::solvers::Solve;
use faer::{Accum, Mat, Par, Side};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::data::{squared_distance, Rows};
use crate::error::{RbfError, Result};
use crate::kmeans::{nearest_centres, KMeans};

/// Rows per block of the response matrix.
const ROW_BLOCK: usize = 256;
/// Below this largest response on the training set the units carry no signal (the fit
/// would only return the bias or zeros).
const MIN_RESPONSE: f64 = 1e-8;
/// From this dimension on, responses come from a matrix product.
const PRODUCT_MIN_DIM: usize = 16;

/// Where the centres come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Centres {
    /// k-means on the training inputs.
    KMeans(KMeans),
    /// Given centres, row-major (for example a trained SOM's codebook, see
    /// [`Centres::from_som`]).
    Given {
        /// The values, k × dim.
        values: Vec<f64>,
        /// Their dimension.
        dim: usize,
    },
    /// Every training sample (exact interpolation, with λ).
    Samples,
}

impl Centres {
    /// The codebook of a trained SOM: one centre per unit.
    pub fn from_som(som: &somkit::Som) -> Self {
        Centres::Given {
            values: som.codebook().iter().map(|&v| f64::from(v)).collect(),
            dim: som.dim(),
        }
    }

    fn resolve(&self, x: &Rows) -> Result<Vec<f64>> {
        match self {
            Centres::KMeans(k) => k.fit(x),
            Centres::Samples => Ok(x.values().to_vec()),
            Centres::Given { values, dim } => {
                let c = Rows::new(values, *dim, "centre")?;
                if c.dim() != x.dim() {
                    return Err(RbfError::DimensionMismatch {
                        what: "codebook",
                        got: c.dim(),
                        expected: x.dim(),
                    });
                }
                Ok(values.clone())
            }
        }
    }
}

/// How wide each Gaussian unit is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Width {
    /// σ = d_max/√(2N) for every unit, d_max the largest distance between two centres
    /// (Haykin's rule; default).
    Common,
    /// σ_k = the root-mean-square distance from centre k to its `neighbours` nearest other
    /// centres (Moody & Darken's p-nearest-neighbour rule).
    PerUnit {
        /// p ≥ 1.
        neighbours: usize,
    },
    /// The same given σ > 0 for every unit.
    Fixed(f64),
    /// σ = `factor` × the root-mean-square distance of the training inputs to their
    /// nearest centre, for every unit. In high dimensions the centre-based rules give
    /// widths far below the distances of samples to centres, so every unit's response
    /// underflows; this rule scales with the data instead.
    DataSpread {
        /// Multiplier, > 0 (1 is a good start).
        factor: f64,
    },
}

impl Width {
    fn widths(self, centres: &[f64], dim: usize, x: &Rows) -> Result<Vec<f64>> {
        let n = centres.len() / dim;
        let c = |k: usize| &centres[k * dim..(k + 1) * dim];
        let bad = |reason| RbfError::InvalidParameter {
            name: "width",
            value: format!("{self:?}"),
            reason,
        };
        match self {
            Width::Fixed(s) if s.is_finite() && s > 0.0 => Ok(vec![s; n]),
            Width::Fixed(_) => Err(bad("a fixed width must be finite and positive")),
            Width::DataSpread { factor } => {
                if !(factor.is_finite() && factor > 0.0) {
                    return Err(bad("the factor must be finite and positive"));
                }
                let nearest = nearest_centres(x, centres);
                let total: f64 = nearest
                    .iter()
                    .enumerate()
                    .map(|(i, &k)| squared_distance(x.row(i), c(k)))
                    .sum();
                let sigma = factor * (total / x.len() as f64).sqrt();
                if sigma > 0.0 {
                    Ok(vec![sigma; n])
                } else {
                    Err(bad("every sample sits on a centre; give a fixed width"))
                }
            }
            Width::Common => {
                let mut d_max: f64 = 0.0;
                for a in 0..n {
                    for b in a + 1..n {
                        d_max = d_max.max(squared_distance(c(a), c(b)));
                    }
                }
                let sigma = d_max.sqrt() / (2.0 * n as f64).sqrt();
                if sigma > 0.0 {
                    Ok(vec![sigma; n])
                } else {
                    Err(bad(
                        "the common width needs two distinct centres; give a fixed width",
                    ))
                }
            }
            Width::PerUnit { neighbours } => {
                if neighbours == 0 || neighbours >= n {
                    return Err(bad("needs 1 ≤ neighbours < number of centres"));
                }
                (0..n)
                    .map(|a| {
                        let mut d: Vec<f64> = (0..n)
                            .filter(|&b| b != a)
                            .map(|b| squared_distance(c(a), c(b)))
                            .collect();
                        d.sort_by(f64::total_cmp);
                        let s = (d[..neighbours].iter().sum::<f64>() / neighbours as f64).sqrt();
                        if s > 0.0 {
                            Ok(s)
                        } else {
                            Err(bad("a centre coincides with its nearest neighbours"))
                        }
                    })
                    .collect()
            }
        }
    }
}

/// Fitting parameters: centres, widths, regularisation and bias.
///
/// ```
/// use somkit_rbf::{Centres, KMeans, RbfParams, Rows, Width};
/// let x: Vec<f64> = (0..50).map(|i| i as f64 / 49.0).collect();
/// let y: Vec<f64> = x.iter().map(|v| (3.0 * v).sin()).collect();
/// let net = RbfParams::new(Centres::KMeans(KMeans::new(12)))
///     .width(Width::Common)
///     .lambda(1e-9)
///     .fit(&Rows::new(&x, 1, "input")?, &Rows::new(&y, 1, "target")?)?;
/// let p = net.predict(&Rows::new(&[0.5], 1, "input")?)?;
/// assert!((p[0] - 1.5f64.sin()).abs() < 1e-3);
/// # Ok::<(), somkit_rbf::RbfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RbfParams {
    /// Where the centres come from.
    pub centres: Centres,
    /// The widths (default [`Width::Common`]).
    pub width: Width,
    /// The ridge λ ≥ 0 (default 1e-6).
    pub lambda: f64,
    /// Whether a constant unit (bias) is added (default false).
    pub bias: bool,
}

impl RbfParams {
    /// Parameters with the given centres and the defaults.
    pub fn new(centres: Centres) -> Self {
        RbfParams {
            centres,
            width: Width::Common,
            lambda: 1e-6,
            bias: false,
        }
    }

    /// Sets the widths.
    pub fn width(mut self, width: Width) -> Self {
        self.width = width;
        self
    }

    /// Sets λ.
    pub fn lambda(mut self, lambda: f64) -> Self {
        self.lambda = lambda;
        self
    }

    /// Adds (or not) a bias unit.
    pub fn bias(mut self, bias: bool) -> Self {
        self.bias = bias;
        self
    }

    /// Checks λ.
    pub fn check(&self) -> Result<()> {
        if !(self.lambda.is_finite() && self.lambda >= 0.0) {
            return Err(RbfError::InvalidParameter {
                name: "lambda",
                value: self.lambda.to_string(),
                reason: "must be finite and non-negative",
            });
        }
        Ok(())
    }

    /// Fits a network to inputs `x` (n × d) and targets `y` (n × outputs).
    pub fn fit(&self, x: &Rows, y: &Rows) -> Result<RbfNetwork> {
        self.check()?;
        if x.len() != y.len() {
            return Err(RbfError::RowMismatch {
                inputs: x.len(),
                targets: y.len(),
            });
        }
        let centres = self.centres.resolve(x)?;
        let widths = self.width.widths(&centres, x.dim(), x)?;
        let mut net = RbfNetwork {
            dim: x.dim(),
            outputs: y.dim(),
            centres,
            widths,
            bias: self.bias,
            weights: Vec::new(),
        };
        let phi = net.responses(x);
        let largest = phi
            .chunks_exact(net.columns())
            .flat_map(|row| &row[..net.units()])
            .fold(0.0, |m: f64, &v| m.max(v));
        if largest < MIN_RESPONSE {
            return Err(RbfError::NarrowWidths { largest });
        }
        net.weights = least_squares(&phi, net.columns(), y, self.lambda)?;
        Ok(net)
    }
}

/// A fitted Gaussian RBF network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RbfNetwork {
    dim: usize,
    outputs: usize,
    centres: Vec<f64>,
    widths: Vec<f64>,
    bias: bool,
    /// (N [+ 1]) × outputs, row-major; the bias row last.
    weights: Vec<f64>,
}

impl RbfNetwork {
    /// Input dimension.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// Number of Gaussian units N.
    pub fn units(&self) -> usize {
        self.widths.len()
    }

    /// The centres, N × dim row-major.
    pub fn centres(&self) -> &[f64] {
        &self.centres
    }

    /// The widths σ_k.
    pub fn widths(&self) -> &[f64] {
        &self.widths
    }

    /// The output weights, (N [+ 1 bias]) × outputs row-major.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Outputs for every row of `x` (n × outputs, row-major).
    pub fn predict(&self, x: &Rows) -> Result<Vec<f64>> {
        if x.dim() != self.dim {
            return Err(RbfError::DimensionMismatch {
                what: "input",
                got: x.dim(),
                expected: self.dim,
            });
        }
        let phi = self.responses(x);
        let p = self.columns();
        let out = phi
            .par_chunks(p)
            .flat_map_iter(|row| {
                (0..self.outputs).map(move |o| {
                    row.iter()
                        .enumerate()
                        .map(|(k, v)| v * self.weights[k * self.outputs + o])
                        .sum::<f64>()
                })
            })
            .collect();
        Ok(out)
    }

    /// Columns of Φ: the units, and the bias.
    fn columns(&self) -> usize {
        self.units() + usize::from(self.bias)
    }

    /// Φ, n × columns row-major.
    pub(crate) fn responses(&self, x: &Rows) -> Vec<f64> {
        let p = self.columns();
        let mut phi = vec![0.0; x.len() * p];
        let inv: Vec<f64> = self.widths.iter().map(|s| -0.5 / (s * s)).collect();
        phi.par_chunks_mut(ROW_BLOCK * p)
            .enumerate()
            .for_each(|(b, out)| {
                let first = b * ROW_BLOCK;
                let rows = out.len() / p;
                let d2 = self.block_distances(x, first, rows);
                for r in 0..rows {
                    for k in 0..self.units() {
                        out[r * p + k] = (d2[r * self.units() + k] * inv[k]).exp();
                    }
                    if self.bias {
                        out[r * p + p - 1] = 1.0;
                    }
                }
            });
        phi
    }

    /// ‖x_r − c_k‖² for rows `first..first + rows`, rows × N.
    fn block_distances(&self, x: &Rows, first: usize, rows: usize) -> Vec<f64> {
        let (n, d) = (self.units(), self.dim);
        let c = |k: usize| &self.centres[k * d..(k + 1) * d];
        if d < PRODUCT_MIN_DIM {
            return (0..rows)
                .flat_map(|r| (0..n).map(move |k| squared_distance(x.row(first + r), c(k))))
                .collect();
        }
        let xb = Mat::<f64>::from_fn(rows, d, |r, j| x.row(first + r)[j]);
        let cm = Mat::<f64>::from_fn(d, n, |j, k| c(k)[j]);
        let mut dot = Mat::<f64>::zeros(rows, n);
        matmul(&mut dot, Accum::Replace, &xb, &cm, 1.0, Par::Seq);
        let cn: Vec<f64> = (0..n).map(|k| c(k).iter().map(|v| v * v).sum()).collect();
        let mut out = Vec::with_capacity(rows * n);
        for r in 0..rows {
            let xn: f64 = x.row(first + r).iter().map(|v| v * v).sum();
            out.extend((0..n).map(|k| (xn - 2.0 * dot[(r, k)] + cn[k]).max(0.0)));
        }
        out
    }
}

/// W = (ΦᵀΦ + λI)⁻¹ ΦᵀY by Cholesky; Φ is n × p row-major.
fn least_squares(phi: &[f64], p: usize, y: &Rows, lambda: f64) -> Result<Vec<f64>> {
    let n = phi.len() / p;
    let outputs = y.dim();
    let phi_m = Mat::<f64>::from_fn(n, p, |i, j| phi[i * p + j]);
    let y_m = Mat::<f64>::from_fn(n, outputs, |i, o| y.row(i)[o]);
    let mut gram = Mat::<f64>::zeros(p, p);
    matmul(
        &mut gram,
        Accum::Replace,
        phi_m.transpose(),
        &phi_m,
        1.0,
        Par::Seq,
    );
    for k in 0..p {
        gram[(k, k)] += lambda;
    }
    let mut rhs = Mat::<f64>::zeros(p, outputs);
    matmul(
        &mut rhs,
        Accum::Replace,
        phi_m.transpose(),
        &y_m,
        1.0,
        Par::Seq,
    );
    let llt = gram
        .llt(Side::Lower)
        .map_err(|_| RbfError::IllConditioned { lambda })?;
    let w = llt.solve(&rhs);
    let out: Vec<f64> = (0..p)
        .flat_map(|k| (0..outputs).map(move |o| (k, o)))
        .map(|(k, o)| w[(k, o)])
        .collect();
    if out.iter().any(|v| !v.is_finite()) {
        return Err(RbfError::IllConditioned { lambda });
    }
    Ok(out)
}

//! # somkit-rbf — Gaussian radial-basis-function networks
//!
//! A one-hidden-layer network y(x) = Σ_k w_k·exp(−‖x − c_k‖²/(2σ_k²)), fitted in the
//! textbook way (Haykin; Ham & Kostanic): centres first, widths from the centres, then the
//! output weights by regularised linear least squares.
//!
//! - Centres ([`Centres`]): k-means on the inputs ([`KMeans`], k-means++ seeding), a
//!   trained SOM's codebook ([`Centres::from_som`]), given points, or every sample (exact
//!   interpolation).
//! - Widths ([`Width`]): one common σ = d_max/√(2N), the p-nearest-centre rule per unit, or
//!   a fixed σ.
//! - Output weights: (ΦᵀΦ + λI)·W = ΦᵀY by Cholesky (faer), any number of outputs, with an
//!   optional bias unit.
//! - Regression ([`RbfNetwork::predict`]) and classification ([`RbfClassifier`]).
//!
//! ```
//! use somkit_rbf::{Centres, KMeans, RbfParams, Rows};
//! // y = x0·x1 on a 10 × 10 grid of [0, 1]².
//! let x: Vec<f64> = (0..100).flat_map(|i| [(i % 10) as f64 / 9.0, (i / 10) as f64 / 9.0]).collect();
//! let y: Vec<f64> = x.chunks(2).map(|p| p[0] * p[1]).collect();
//! let net = RbfParams::new(Centres::KMeans(KMeans::new(25).seed(1)))
//!     .fit(&Rows::new(&x, 2, "input")?, &Rows::new(&y, 1, "target")?)?;
//! let p = net.predict(&Rows::new(&[0.5, 0.5], 2, "input")?)?;
//! assert!((p[0] - 0.25).abs() < 0.02);
//! # Ok::<(), somkit_rbf::RbfError>(())
//! ```
//!
//! Bad input (an empty set, NaN, mismatched shapes, impossible widths, a system that is not
//! positive definite) is an [`RbfError`] naming the problem, never a panic or a NaN output.
//! Results depend only on the data and the seed, not on the number of threads.
#![deny(missing_docs)]

mod classify;
mod data;
mod error;
mod kmeans;
mod network;

pub use classify::RbfClassifier;
pub use data::Rows;
pub use error::{RbfError, Result};
pub use kmeans::KMeans;
pub use network::{Centres, RbfNetwork, RbfParams, Width};

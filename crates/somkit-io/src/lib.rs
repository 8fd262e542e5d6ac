//! # somkit-io — dataset loaders
//!
//! Loads the data a self-organizing map trains on into one [`Dataset`] type: N samples of
//! dimension D, row-major `f32`, with optional feature names and per-row labels.
//!
//! - [`csv`]: delimited text, with or without a header, with a label column by name or
//!   index; empty cells, `NA` and `nan` are missing values (NaN).
//! - [`npy`]: numpy arrays, float32 or float64, either byte order, 1-D or 2-D, C or Fortran
//!   order; and a writer for 2-D float32 arrays.
//! - [`idx`]: the IDX format of the MNIST database (every IDX element type), plain or gzip,
//!   with images and labels loaded together.
//! - [`load`]: any of these, chosen from the file name.
//!
//! Every loader can read just the rows `[start, end)`, so that each of several processes
//! loads only its slice. Malformed input gives a [`LoadError`] naming the file and the
//! line, row or column; header claims are checked against the file before anything large
//! is allocated.
//!
//! ```
//! use somkit_io::{csv, Dataset};
//!
//! let text = "x,y\n0,0\n1,0.5\n";
//! let data: Dataset = csv::read_from(text.as_bytes(), &csv::CsvOptions::new())?;
//! assert_eq!(data.iter_rows().nth(1), Some(&[1.0, 0.5][..]));
//! # Ok::<(), somkit_io::LoadError>(())
//! ```
#![deny(missing_docs)]

pub mod csv;
pub mod dataset;
mod element;
pub mod error;
pub mod format;
pub mod idx;
pub mod npy;
mod range;

pub use dataset::{Dataset, DatasetParts};
pub use error::{DatasetError, LoadError, LoadErrorKind, Result, WriteError};
pub use format::{load, read, Format, LoadOptions};

//! NPY files (numpy's `.npy`): float32 or float64, either byte order, 1-D or 2-D, C or
//! Fortran order.
//!
//! A 2-D array of shape `(n, d)` becomes `n` samples of dimension `d`; a 1-D array of shape
//! `(n,)` becomes `n` samples of dimension 1. Float64 values are rounded to `f32`; NaN is
//! kept as a missing value; an infinite value, or a float64 beyond the range of `f32`, is an
//! error naming its row and column. The file must hold exactly the data its header
//! describes: a shorter file is truncated, a longer one has trailing bytes, and both are
//! errors found before any data is read.
//!
//! A row range is read by seeking to it (in C order one seek, in Fortran order one per
//! column), so a process can load its slice of a large file without reading the rest.
//!
//! ```
//! use somkit_io::{npy, Dataset};
//!
//! let data = Dataset::new(vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 3, 2)?;
//! let mut bytes = Vec::new();
//! npy::write_to(&mut bytes, &data)?;
//!
//! let back = npy::read_from(std::io::Cursor::new(&bytes), &npy::NpyOptions::new())?;
//! assert_eq!(back, data);
//! let tail = npy::read_from(std::io::Cursor::new(&bytes), &npy::NpyOptions::new().rows(1..3))?;
//! assert_eq!(tail.values(), &[3.0, 4.0, 5.0, 6.0]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod header;
mod write;

use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::ops::Range;
use std::path::Path;

pub use header::{NpyDtype, NpyHeader};
pub use write::{write, write_to};

use crate::dataset::Dataset;
use crate::element::{read_elements, ReadFailure};
use crate::error::{shape_text, LoadError, LoadErrorKind, Result};
use crate::range;

/// Options for loading an NPY file.
///
/// ```
/// let options = somkit_io::npy::NpyOptions::new().rows(100..200);
/// assert_eq!(options.row_range(), Some(&(100..200)));
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct NpyOptions {
    rows: Option<Range<usize>>,
}

impl NpyOptions {
    /// Load every row.
    pub fn new() -> Self {
        Self::default()
    }

    /// Load only the rows `[start, end)`; the range must lie within the file.
    pub fn rows(mut self, range: Range<usize>) -> Self {
        self.rows = Some(range);
        self
    }

    /// The row range asked for, if any.
    pub fn row_range(&self) -> Option<&Range<usize>> {
        self.rows.as_ref()
    }
}

/// Loads an NPY file.
///
/// ```no_run
/// let data = somkit_io::npy::load("data.npy", &somkit_io::npy::NpyOptions::new())?;
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load(path: impl AsRef<Path>, options: &NpyOptions) -> Result<Dataset> {
    let path = path.as_ref();
    let file = File::open(path).map_err(|e| LoadError::new(LoadErrorKind::Io(e)).in_file(path))?;
    read_from(BufReader::new(file), options).map_err(|e| e.in_file(path))
}

/// Reads the header of an NPY file, to learn its shape without loading it.
///
/// ```no_run
/// let rows = somkit_io::npy::read_header("data.npy")?.rows();
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read_header(path: impl AsRef<Path>) -> Result<NpyHeader> {
    let path = path.as_ref();
    let attribute = |kind| LoadError::new(kind).in_file(path);
    let mut file = File::open(path).map_err(|e| attribute(LoadErrorKind::Io(e)))?;
    let len = file
        .metadata()
        .map_err(|e| attribute(LoadErrorKind::Io(e)))?
        .len();
    header::read(&mut BufReader::new(&mut file), Some(len)).map_err(attribute)
}

/// Reads the header of NPY data from the start of `reader`.
///
/// ```
/// let err = somkit_io::npy::read_header_from(&b"PK\x03\x04"[..]).unwrap_err();
/// assert_eq!(err.to_string(), "not an NPY file: it does not start with the magic string \\x93NUMPY");
/// ```
pub fn read_header_from<R: Read>(mut reader: R) -> Result<NpyHeader> {
    Ok(header::read(&mut reader, None)?)
}

/// Reads NPY data from `reader`, positioned at the start of the NPY data (its magic string).
///
/// ```
/// let bytes = b"PK\x03\x04";
/// let err = somkit_io::npy::read_from(std::io::Cursor::new(bytes), &Default::default()).unwrap_err();
/// assert!(matches!(err.kind(), somkit_io::LoadErrorKind::NpyBadMagic));
/// ```
pub fn read_from<R: Read + Seek>(mut reader: R, options: &NpyOptions) -> Result<Dataset> {
    Ok(read_data(&mut reader, options)?)
}

fn read_data<R: Read + Seek>(
    reader: &mut R,
    options: &NpyOptions,
) -> std::result::Result<Dataset, LoadErrorKind> {
    let io = LoadErrorKind::Io;
    let start = reader.stream_position().map_err(io)?;
    let end = reader.seek(SeekFrom::End(0)).map_err(io)?;
    reader.seek(SeekFrom::Start(start)).map_err(io)?;
    let available = end.saturating_sub(start);

    let header = header::read(reader, Some(available))?;
    let (rows, dim) = (header.rows(), header.dim());
    if dim == 0 {
        return Err(LoadErrorKind::NoFeatures);
    }
    let raw_shape: Vec<u64> = header.shape.iter().map(|&n| n as u64).collect();
    let element = header.element();
    let size = element.size() as u64;
    let expected = (rows as u64)
        .checked_mul(dim as u64)
        .and_then(|n| n.checked_mul(size))
        .ok_or_else(|| LoadErrorKind::SizeOverflow {
            shape: shape_text(&raw_shape),
        })?;
    let found = available - header.data_offset;
    if found < expected {
        return Err(LoadErrorKind::Truncated { expected, found });
    }
    if found > expected {
        return Err(LoadErrorKind::TrailingBytes {
            extra: found - expected,
        });
    }
    let wanted = range::resolve(options.rows.as_ref(), rows)?;
    let count = wanted.len() * dim; // at most rows × dim, which fits the file
    let data_start = start + header.data_offset;
    let failure = |failure: ReadFailure, row_of: &dyn Fn(u64) -> (usize, usize)| match failure {
        ReadFailure::Io { error, .. } => LoadErrorKind::Io(error),
        ReadFailure::Eof { read } => LoadErrorKind::Truncated {
            expected,
            found: read,
        },
        ReadFailure::NotFinite { index, value } => {
            let (row, column) = row_of(index);
            LoadErrorKind::NotFinite { row, column, value }
        }
    };

    let mut values = Vec::with_capacity(count);
    // Only a non-empty range is read column by column: with no rows, the header's column
    // count is not bounded by the file's length, and walking it could take forever.
    if header.fortran_order && header.shape.len() == 2 && !wanted.is_empty() {
        let mut column_values = Vec::with_capacity(wanted.len());
        values.resize(count, 0.0);
        for column in 0..dim {
            let offset = (column as u64 * rows as u64 + wanted.start as u64) * size;
            reader
                .seek(SeekFrom::Start(data_start + offset))
                .map_err(io)?;
            column_values.clear();
            read_elements(
                reader,
                element,
                wanted.len() as u64,
                &mut column_values,
                None,
            )
            .map_err(|f| failure(f, &|i| (wanted.start + i as usize, column)))?;
            for (row, value) in column_values.iter().enumerate() {
                values[row * dim + column] = *value;
            }
        }
    } else {
        let offset = wanted.start as u64 * dim as u64 * size;
        reader
            .seek(SeekFrom::Start(data_start + offset))
            .map_err(io)?;
        read_elements(reader, element, count as u64, &mut values, None).map_err(|f| {
            failure(f, &|i| {
                (
                    wanted.start + (i / dim as u64) as usize,
                    (i % dim as u64) as usize,
                )
            })
        })?;
    }
    Ok(Dataset::from_loader(values, wanted.len(), dim, None, None))
}

//! Choosing a loader from a file name.

use std::io::{Cursor, Read};
use std::ops::Range;
use std::path::Path;

use flate2::bufread::MultiGzDecoder;

use crate::csv::{self, CsvOptions};
use crate::dataset::Dataset;
use crate::error::{LoadError, LoadErrorKind, Result};
use crate::idx::{self, IdxOptions, GZIP_MAGIC};
use crate::npy::{self, NpyOptions};

/// A dataset file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated (or other delimiter) text.
    Csv,
    /// numpy's `.npy`.
    Npy,
    /// The IDX format of the MNIST database.
    Idx,
}

impl Format {
    /// The format a file name says, if it says one (case-insensitive):
    /// `.csv` or `.tsv` (also `.csv.gz`) is CSV; `.npy` is NPY; `.idx`, a name ending in
    /// `ubyte` (`train-images-idx3-ubyte`, `t10k-labels.idx1-ubyte`) and any other `.gz` is
    /// IDX. A compressed NPY name (`.npy.gz`) is recognised as NPY, and refused when loading.
    ///
    /// ```
    /// use somkit_io::Format;
    /// assert_eq!(Format::from_path("colors16.csv"), Some(Format::Csv));
    /// assert_eq!(Format::from_path("images-idx3-ubyte.gz"), Some(Format::Idx));
    /// assert_eq!(Format::from_path("t10k-labels.idx1-ubyte"), Some(Format::Idx));
    /// assert_eq!(Format::from_path("codebook.npy"), Some(Format::Npy));
    /// assert_eq!(Format::from_path("notes.txt"), None);
    /// ```
    pub fn from_path(path: impl AsRef<Path>) -> Option<Self> {
        let name = path.as_ref().file_name()?.to_str()?.to_ascii_lowercase();
        let (inner, gzip) = match name.strip_suffix(".gz") {
            Some(inner) => (inner, true),
            None => (name.as_str(), false),
        };
        if inner.ends_with(".csv") || inner.ends_with(".tsv") {
            Some(Format::Csv)
        } else if inner.ends_with(".npy") {
            Some(Format::Npy)
        } else if inner.ends_with(".idx") || inner.ends_with("ubyte") || gzip {
            Some(Format::Idx)
        } else {
            None
        }
    }
}

/// Options for [`load`]: a format (or none, to go by the file name), the options of each
/// format, and a row range for all of them.
///
/// ```
/// use somkit_io::{csv::CsvOptions, LoadOptions};
/// let options = LoadOptions::new().csv(CsvOptions::new().label_name("name")).rows(0..3);
/// assert_eq!(options.csv_options().row_range(), Some(&(0..3)));
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LoadOptions {
    format: Option<Format>,
    csv: CsvOptions,
    npy: NpyOptions,
    idx: IdxOptions,
}

impl LoadOptions {
    /// Format from the file name, default options for each format.
    pub fn new() -> Self {
        Self::default()
    }

    /// Use this format whatever the file name says.
    pub fn format(mut self, format: Format) -> Self {
        self.format = Some(format);
        self
    }

    /// Options for CSV files.
    pub fn csv(mut self, options: CsvOptions) -> Self {
        self.csv = options;
        self
    }

    /// Options for NPY files.
    pub fn npy(mut self, options: NpyOptions) -> Self {
        self.npy = options;
        self
    }

    /// Options for IDX files.
    pub fn idx(mut self, options: IdxOptions) -> Self {
        self.idx = options;
        self
    }

    /// Load only the rows `[start, end)`, whatever the format (set after the per-format
    /// options, it replaces their ranges).
    pub fn rows(mut self, range: Range<usize>) -> Self {
        self.csv = self.csv.rows(range.clone());
        self.npy = self.npy.rows(range.clone());
        self.idx = self.idx.rows(range);
        self
    }

    /// The format forced, if any.
    pub fn forced_format(&self) -> Option<Format> {
        self.format
    }

    /// The CSV options.
    pub fn csv_options(&self) -> &CsvOptions {
        &self.csv
    }

    /// The NPY options.
    pub fn npy_options(&self) -> &NpyOptions {
        &self.npy
    }

    /// The IDX options.
    pub fn idx_options(&self) -> &IdxOptions {
        &self.idx
    }
}

/// Loads a dataset, choosing the loader from the file name (see [`Format::from_path`]) or
/// from the format forced in `options`.
///
/// ```no_run
/// use somkit_io::{load, LoadOptions};
/// let greys = load("data/colors/greys5.csv", &LoadOptions::new())?;
/// assert_eq!(greys.rows(), 5);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load(path: impl AsRef<Path>, options: &LoadOptions) -> Result<Dataset> {
    let path = path.as_ref();
    let format = options
        .format
        .or_else(|| Format::from_path(path))
        .ok_or_else(|| LoadError::new(LoadErrorKind::UnknownFormat).in_file(path))?;
    match format {
        Format::Csv => csv::load(path, &options.csv),
        Format::Npy => {
            let gzip = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("gz"));
            if gzip {
                return Err(LoadError::new(LoadErrorKind::CompressedNpy).in_file(path));
            }
            npy::load(path, &options.npy)
        }
        Format::Idx => idx::load(path, &options.idx),
    }
}

/// Reads a dataset of `format` from a stream that cannot be opened by name or sought, such
/// as standard input or a pipe: the stream is read to its end into memory, then parsed as
/// [`load`] parses a file of that format (gzip-compressed CSV and IDX included).
///
/// ```
/// use somkit_io::{read, Format, LoadOptions};
/// let data = read("x,y\n1,2\n3,4\n".as_bytes(), Format::Csv, &LoadOptions::new())?;
/// assert_eq!((data.rows(), data.dim()), (2, 2));
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read(mut reader: impl Read, format: Format, options: &LoadOptions) -> Result<Dataset> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|e| LoadError::new(LoadErrorKind::Io(e)))?;
    let gzip = bytes.starts_with(&GZIP_MAGIC);
    match format {
        Format::Csv if gzip => csv::read_from(MultiGzDecoder::new(&bytes[..]), &options.csv),
        Format::Csv => csv::read_from(&bytes[..], &options.csv),
        Format::Npy if gzip => Err(LoadError::new(LoadErrorKind::CompressedNpy)),
        Format::Npy => npy::read_from(Cursor::new(bytes), &options.npy),
        Format::Idx => idx::read_from(Cursor::new(bytes), &options.idx),
    }
}

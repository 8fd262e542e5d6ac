//! Error types: what went wrong while loading, writing or building a dataset.
//!
//! A [`LoadError`] names the file (when there is one) and carries a [`LoadErrorKind`] that
//! names the line, row or column and the problem. Its message reads
//! `path/to/file.csv: line 3, column 2 ("g"): cannot read "abc" as a number`.

use std::fmt;
use std::path::{Path, PathBuf};

use thiserror::Error;

/// The result type of the loaders.
pub type Result<T, E = LoadError> = std::result::Result<T, E>;

/// A failure to load a dataset, with the file it came from.
///
/// ```
/// use somkit_io::{csv, LoadErrorKind};
///
/// let err = csv::read_from("x,y\n1,oops\n".as_bytes(), &csv::CsvOptions::new()).unwrap_err();
/// assert!(matches!(err.kind(), LoadErrorKind::NotANumber { line: 2, column: 2, .. }));
/// assert_eq!(
///     err.to_string(),
///     "line 2, column 2 (\"y\"): cannot read \"oops\" as a number"
/// );
/// ```
#[derive(Debug)]
pub struct LoadError {
    file: Option<PathBuf>,
    kind: LoadErrorKind,
}

impl LoadError {
    /// An error about no particular file (data read from a reader).
    pub fn new(kind: LoadErrorKind) -> Self {
        Self { file: None, kind }
    }

    /// The same error, attributed to `file`.
    pub fn in_file(mut self, file: impl AsRef<Path>) -> Self {
        self.file = Some(file.as_ref().to_path_buf());
        self
    }

    /// The file the error is about, if the data came from a file.
    pub fn file(&self) -> Option<&Path> {
        self.file.as_deref()
    }

    /// What went wrong.
    pub fn kind(&self) -> &LoadErrorKind {
        &self.kind
    }

    /// What went wrong, by value.
    pub fn into_kind(self) -> LoadErrorKind {
        self.kind
    }
}

impl From<LoadErrorKind> for LoadError {
    fn from(kind: LoadErrorKind) -> Self {
        Self::new(kind)
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}: ", file.display())?;
        }
        self.kind.fmt(f)
    }
}

impl std::error::Error for LoadError {}

/// Formats an optional column name as ` ("name")`, or nothing.
fn column_name(name: &Option<String>) -> String {
    match name {
        Some(name) => format!(" ({})", quoted(name)),
        None => String::new(),
    }
}

/// Characters of a cell's text a message shows at most.
const SHOWN_CHARS: usize = 60;

/// A cell's text in quotes, cut after [`SHOWN_CHARS`] characters (with the full length), so
/// that a huge cell does not make a huge message.
fn quoted(text: &str) -> String {
    let chars = text.chars().count();
    if chars <= SHOWN_CHARS {
        format!("{text:?}")
    } else {
        let head: String = text.chars().take(SHOWN_CHARS).collect();
        format!("{head:?}… ({chars} characters)")
    }
}

/// `1 byte`, `2 bytes`.
fn count(n: impl Into<u64>, noun: &str) -> String {
    let n = n.into();
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// Formats a shape as numpy prints it: `(3,)`, `(3, 4)`.
pub(crate) fn shape_text(shape: &[u64]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(u64::to_string).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// What went wrong while loading a dataset.
///
/// Lines and columns in CSV messages count from 1, as a text editor shows them; rows in
/// binary formats count from 0, as array indices.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum LoadErrorKind {
    // ---- Any format ----------------------------------------------------------------------
    /// The file could not be opened or read.
    #[error("cannot read the file: {0}")]
    Io(std::io::Error),
    /// The format could not be told from the file name.
    #[error("cannot tell the format from the file name: expected .csv, .npy, .idx, a name ending in \"ubyte\", or .gz (IDX)")]
    UnknownFormat,
    /// An option is invalid (for example a delimiter that cannot work).
    #[error("invalid option: {0}")]
    InvalidOption(String),
    /// A row range whose start lies after its end.
    #[error("invalid row range {start}..{end}: the start lies after the end")]
    InvalidRowRange {
        /// First row asked for.
        start: usize,
        /// One past the last row asked for.
        end: usize,
    },
    /// A row range that reaches past the last row.
    #[error("row range {start}..{end} reaches past the end: the file has {rows} rows")]
    RowRangeOutOfBounds {
        /// First row asked for.
        start: usize,
        /// One past the last row asked for.
        end: usize,
        /// Number of rows the file holds.
        rows: usize,
    },
    /// The rows have no feature columns.
    #[error("the data has no feature columns")]
    NoFeatures,
    /// A value in a binary file is infinite or beyond the range of `f32`.
    #[error("row {row}, column {column}: the value {value:?} is not a finite f32 (infinite or out of range)")]
    NotFinite {
        /// Row index (from 0, counted in the whole file).
        row: usize,
        /// Column index (from 0).
        column: usize,
        /// The value as read.
        value: f64,
    },
    /// The file ends before the data its header describes.
    #[error("the file is truncated: the header describes {expected} bytes of data but only {found} follow it")]
    Truncated {
        /// Bytes of data the header describes.
        expected: u64,
        /// Bytes of data present.
        found: u64,
    },
    /// The file ends inside its header.
    #[error("the file is truncated: it ends inside the header ({found} bytes, at least {expected} needed)")]
    TruncatedHeader {
        /// Bytes the header needs, at least.
        expected: u64,
        /// Bytes the file holds.
        found: u64,
    },
    /// The file holds more bytes than its header describes.
    #[error("found {} after the data the header describes", count(*.extra, "unexpected byte"))]
    TrailingBytes {
        /// Number of extra bytes.
        extra: u64,
    },
    /// The header's dimensions are too large to describe an array on this machine.
    #[error("the header's dimensions {shape} are too large: the data size overflows")]
    SizeOverflow {
        /// The dimensions, as in the header.
        shape: String,
    },

    // ---- CSV ------------------------------------------------------------------------------
    /// The file holds no rows at all.
    #[error("the file is empty")]
    EmptyFile,
    /// The file holds a header but no data rows.
    #[error("the file has a header but no data rows")]
    NoDataRows,
    /// A row has a different number of fields from the first row.
    #[error("line {line} has {}, expected {expected} as on line {first_line}", count(*.found as u64, "field"))]
    RaggedRow {
        /// Line of the offending row (from 1).
        line: u64,
        /// Number of fields found on it.
        found: usize,
        /// Number of fields of the first row.
        expected: usize,
        /// Line of the first row (from 1).
        first_line: u64,
    },
    /// A row with the wrong number of fields, one of which runs over several lines: a
    /// quote opened and not closed, most likely.
    #[error("line {line} has {}, expected {expected}: a field there starts with a quote (\") and runs on over the following lines; close the quote", count(*.found as u64, "field"))]
    UnclosedQuote {
        /// Line where the row starts (from 1).
        line: u64,
        /// Number of fields found on it.
        found: usize,
        /// Number of fields of the first row.
        expected: usize,
    },
    /// A cell is neither a number nor a missing-value marker.
    #[error("line {line}, column {column}{}: cannot read {} as a number", column_name(.name), quoted(.text))]
    NotANumber {
        /// Line (from 1).
        line: u64,
        /// Column (from 1).
        column: usize,
        /// The column's name, when the file has a header.
        name: Option<String>,
        /// The cell's text.
        text: String,
    },
    /// A cell holds a number that is infinite or beyond the range of `f32`.
    #[error("line {line}, column {column}{}: {} is not a finite f32 (infinite or out of range)", column_name(.name), quoted(.text))]
    NotFiniteText {
        /// Line (from 1).
        line: u64,
        /// Column (from 1).
        column: usize,
        /// The column's name, when the file has a header.
        name: Option<String>,
        /// The cell's text.
        text: String,
    },
    /// The CSV reader failed (for example on text that is not UTF-8).
    #[error("line {line}: {message}")]
    Csv {
        /// Line (from 1) where the reader stopped.
        line: u64,
        /// The reader's description of the problem.
        message: String,
    },
    /// A label column was named but the file has no header.
    #[error("the label column {name:?} is chosen by name, but the file has no header row")]
    LabelNeedsHeader {
        /// The name asked for.
        name: String,
    },
    /// No header column has the label column's name.
    #[error("the header has no column named {name:?} (columns: {})", .columns.join(", "))]
    LabelColumnNotFound {
        /// The name asked for.
        name: String,
        /// The header's column names.
        columns: Vec<String>,
    },
    /// Several header columns have the label column's name.
    #[error("the header has {count} columns named {name:?}: choose the label column by index")]
    AmbiguousLabelColumn {
        /// The name asked for.
        name: String,
        /// How many columns have that name.
        count: usize,
    },
    /// The label column index is not a column of the file.
    #[error("label column index {index} is out of range: the rows have {columns} columns (indices from 0)")]
    LabelIndexOutOfRange {
        /// The index asked for (from 0).
        index: usize,
        /// Number of columns.
        columns: usize,
    },

    // ---- NPY ------------------------------------------------------------------------------
    /// The file does not start with the NPY magic string.
    #[error("not an NPY file: it does not start with the magic string \\x93NUMPY")]
    NpyBadMagic,
    /// An NPY format version this reader does not know.
    #[error("unsupported NPY format version {major}.{minor} (expected 1.0, 2.0 or 3.0)")]
    NpyUnsupportedVersion {
        /// Major version.
        major: u8,
        /// Minor version.
        minor: u8,
    },
    /// The header's length is beyond the accepted maximum.
    #[error("the NPY header is {len} bytes long, more than the {max} accepted")]
    NpyHeaderTooLong {
        /// Length the file claims.
        len: u64,
        /// Longest accepted.
        max: u64,
    },
    /// The header dictionary cannot be parsed.
    #[error("malformed NPY header: {0}")]
    NpyBadHeader(String),
    /// The array's dtype is not float32 or float64.
    #[error("unsupported dtype: found {found}, expected float32 or float64 ('<f4', '>f4', '<f8' or '>f8')")]
    NpyUnsupportedDtype {
        /// The dtype as written in the header.
        found: String,
    },
    /// The array is neither 1-D nor 2-D.
    #[error("expected a 1-D or 2-D array, found a {ndim}-D array of shape {shape}")]
    NpyWrongDimensionality {
        /// Number of dimensions found.
        ndim: usize,
        /// The shape, as numpy prints it.
        shape: String,
    },

    // ---- IDX ------------------------------------------------------------------------------
    /// The file does not start with an IDX magic number.
    #[error("not an IDX file: the magic number must be 0x0000TTDD (type, dimensions), found 0x{found:08X}")]
    IdxBadMagic {
        /// The first four bytes, big-endian.
        found: u32,
    },
    /// The IDX type code is not one of the known ones.
    #[error(
        "unknown IDX data type code 0x{code:02X} (expected 0x08, 0x09, 0x0B, 0x0C, 0x0D or 0x0E)"
    )]
    IdxUnknownType {
        /// The type code (third byte of the magic number).
        code: u8,
    },
    /// The IDX header declares no dimensions.
    #[error("the IDX header declares 0 dimensions: at least 1 is needed")]
    IdxNoDimensions,
    /// Scaling to [0, 1] was asked for data that is not u8.
    #[error("scaling to [0, 1] applies to u8 data only, but the file holds {dtype}")]
    IdxScaleNotU8 {
        /// The file's element type.
        dtype: &'static str,
    },
    /// A labels file that is not a 1-D array of integers.
    #[error(
        "a labels file must be a 1-D array of integers, found {dtype} data of dimensions {shape}"
    )]
    IdxBadLabels {
        /// The file's element type.
        dtype: &'static str,
        /// The file's dimensions.
        shape: String,
    },
    /// The images and labels files hold different numbers of items.
    #[error("holds {labels} labels, but the images file {} holds {images} images", .images_file.display())]
    IdxCountMismatch {
        /// Number of images.
        images: usize,
        /// Number of labels.
        labels: usize,
        /// The images file.
        images_file: PathBuf,
    },
    /// Compressed data that cannot be decompressed.
    #[error("cannot decompress the gzip data: {0}")]
    Decompress(std::io::Error),
    /// A gzip stream that stops before its end marker.
    #[error("the gzip data is truncated or corrupt: it ends unexpectedly after {decompressed} bytes of decompressed data")]
    TruncatedGzip {
        /// Bytes of data decompressed before the end (header excluded).
        decompressed: u64,
    },
    /// A compressed NPY file (NPY loading needs to seek).
    #[error("compressed NPY files are not supported: decompress the file first")]
    CompressedNpy,
}

/// A failure to build a [`Dataset`](crate::Dataset) from parts that do not fit together.
///
/// ```
/// use somkit_io::{Dataset, DatasetError};
///
/// let err = Dataset::new(vec![1.0, 2.0, 3.0], 2, 2).unwrap_err();
/// assert_eq!(err, DatasetError::LengthMismatch { len: 3, rows: 2, dim: 2 });
/// ```
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum DatasetError {
    /// The number of values is not rows × dim.
    #[error("{len} values do not make {rows} rows of dimension {dim}")]
    LengthMismatch {
        /// Number of values given.
        len: usize,
        /// Rows asked for.
        rows: usize,
        /// Dimension asked for.
        dim: usize,
    },
    /// The dimension is zero.
    #[error("the dimension is 0: at least one feature is needed")]
    ZeroDimension,
    /// The number of labels is not the number of rows.
    #[error("{labels} labels for {rows} rows")]
    LabelCount {
        /// Number of labels given.
        labels: usize,
        /// Number of rows.
        rows: usize,
    },
    /// The number of feature names is not the dimension.
    #[error("{names} feature names for dimension {dim}")]
    FeatureNameCount {
        /// Number of names given.
        names: usize,
        /// The dimension.
        dim: usize,
    },
}

/// A failure to write a dataset to a file.
#[derive(Debug, Error)]
#[error("{}: cannot write the file: {io}", .file.display())]
pub struct WriteError {
    /// The file being written.
    pub file: PathBuf,
    /// The underlying I/O error.
    pub io: std::io::Error,
}

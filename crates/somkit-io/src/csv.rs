//! CSV files: numeric columns, an optional header, an optional label column.
//!
//! Every column except the label column is a feature. A cell is read as an `f32`; an empty
//! cell, `NA` or `nan` (any case) is a missing value, stored as NaN: the loader only marks
//! missing values, the consumer decides whether they are allowed. Any other text, and any
//! number that is infinite or beyond the range of `f32`, is an error naming the line and the
//! column. Cells are trimmed of surrounding spaces. Blank lines are skipped. Gzip data is
//! recognised by its magic bytes.
//!
//! **Header.** [`Header::Present`] and [`Header::Absent`] say whether the first row is a
//! header. [`Header::Auto`] (the default) decides from the first row: it is a header if at
//! least one of its cells, outside a label column chosen by index, is neither a number nor a
//! missing-value marker. A header whose names all look like numbers (`1,2,3`) is therefore
//! read as data: say [`Header::Present`] for such files.
//!
//! **Row ranges.** Rows count from 0 among the data rows (the header is not a row). Rows
//! before the range are read and checked for their number of fields but their values are
//! not parsed; reading stops at the end of the range, so rows after it are not read at all.
//!
//! ```
//! use somkit_io::csv::{self, CsvOptions};
//!
//! let text = "name,r,g,b\nblack,0,0,0\ngrey,0.5,NA,0.5\nwhite,1,1,1\n";
//! let data = csv::read_from(text.as_bytes(), &CsvOptions::new().label_name("name"))?;
//! assert_eq!((data.rows(), data.dim()), (3, 3));
//! assert_eq!(data.feature_names().unwrap(), ["r", "g", "b"]);
//! assert_eq!(data.labels().unwrap(), ["black", "grey", "white"]);
//! assert!(data.row(1)[1].is_nan());
//! # Ok::<(), somkit_io::LoadError>(())
//! ```

use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::ops::Range;
use std::path::Path;

use ::csv::{ByteRecord, ReaderBuilder, StringRecord, Trim};
use flate2::bufread::MultiGzDecoder;

use crate::dataset::Dataset;
use crate::error::{LoadError, LoadErrorKind, Result};
use crate::idx::GZIP_MAGIC;
use crate::range;

/// Whether the first row of a CSV file is a header.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Header {
    /// The first row is a header.
    Present,
    /// The first row is data.
    Absent,
    /// Decide from the first row: a header if any of its cells (outside a label column
    /// chosen by index) is neither a number nor a missing-value marker.
    #[default]
    Auto,
}

/// Which column holds the labels.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LabelColumn {
    /// The column with this header name (the file needs a header).
    Name(String),
    /// The column at this index, counting from 0 over all columns.
    Index(usize),
}

/// Options for loading a CSV file.
///
/// ```
/// use somkit_io::csv::{CsvOptions, Header};
///
/// let options = CsvOptions::new().header(Header::Absent).delimiter(b';').label_index(0).rows(0..10);
/// assert_eq!(options.delimiter_byte(), b';');
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CsvOptions {
    header: Header,
    delimiter: u8,
    label: Option<LabelColumn>,
    rows: Option<Range<usize>>,
}

impl Default for CsvOptions {
    fn default() -> Self {
        Self {
            header: Header::Auto,
            delimiter: b',',
            label: None,
            rows: None,
        }
    }
}

impl CsvOptions {
    /// Comma-separated, header detected, no label column, every row.
    pub fn new() -> Self {
        Self::default()
    }

    /// Whether the first row is a header.
    pub fn header(mut self, header: Header) -> Self {
        self.header = header;
        self
    }

    /// The field delimiter (`b','` by default; `b'\t'` for TSV). A quote or a line break is
    /// refused when loading.
    pub fn delimiter(mut self, delimiter: u8) -> Self {
        self.delimiter = delimiter;
        self
    }

    /// The label column.
    pub fn label(mut self, label: LabelColumn) -> Self {
        self.label = Some(label);
        self
    }

    /// The label column, by its header name.
    pub fn label_name(self, name: impl Into<String>) -> Self {
        self.label(LabelColumn::Name(name.into()))
    }

    /// The label column, by its index from 0.
    pub fn label_index(self, index: usize) -> Self {
        self.label(LabelColumn::Index(index))
    }

    /// Load only the data rows `[start, end)`; the range must lie within the file.
    pub fn rows(mut self, range: Range<usize>) -> Self {
        self.rows = Some(range);
        self
    }

    /// The header setting.
    pub fn header_mode(&self) -> Header {
        self.header
    }

    /// The delimiter.
    pub fn delimiter_byte(&self) -> u8 {
        self.delimiter
    }

    /// The label column, if any.
    pub fn label_column(&self) -> Option<&LabelColumn> {
        self.label.as_ref()
    }

    /// The row range asked for, if any.
    pub fn row_range(&self) -> Option<&Range<usize>> {
        self.rows.as_ref()
    }
}

/// Loads a CSV file (plain or gzip-compressed).
///
/// ```no_run
/// use somkit_io::csv::{self, CsvOptions};
/// let colours = csv::load("data/colors/colors16.csv", &CsvOptions::new().label_name("name"))?;
/// assert_eq!(colours.dim(), 3);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load(path: impl AsRef<Path>, options: &CsvOptions) -> Result<Dataset> {
    let path = path.as_ref();
    let reader = open(path)?;
    read_from(reader, options).map_err(|e| e.in_file(path))
}

/// Reads CSV data from `reader`.
///
/// ```
/// use somkit_io::csv::{self, CsvOptions};
/// let data = csv::read_from("1;2\n3;4\n".as_bytes(), &CsvOptions::new().delimiter(b';'))?;
/// assert_eq!(data.values(), &[1.0, 2.0, 3.0, 4.0]);
/// assert!(data.feature_names().is_none());
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read_from<R: Read>(reader: R, options: &CsvOptions) -> Result<Dataset> {
    Ok(scan(reader, options, true)?.dataset)
}

/// Counts the data rows of a CSV file (plain or gzip-compressed), without parsing values:
/// what a process needs to split the file into row ranges.
///
/// ```no_run
/// use somkit_io::csv::{self, CsvOptions};
/// let rows = csv::count_rows("data/colors/greys5.csv", &CsvOptions::new())?;
/// assert_eq!(rows, 5);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn count_rows(path: impl AsRef<Path>, options: &CsvOptions) -> Result<usize> {
    let path = path.as_ref();
    let reader = open(path)?;
    count_rows_from(reader, options).map_err(|e| e.in_file(path))
}

/// Counts the data rows of CSV data from `reader`, without parsing values.
///
/// ```
/// use somkit_io::csv::{self, CsvOptions};
/// assert_eq!(csv::count_rows_from("x,y\n1,2\n\n3,4\n".as_bytes(), &CsvOptions::new())?, 2);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn count_rows_from<R: Read>(reader: R, options: &CsvOptions) -> Result<usize> {
    Ok(scan(reader, options, false)?.total_rows)
}

/// Opens `path`, decompressing it if it starts with the gzip magic bytes.
fn open(path: &Path) -> Result<Box<dyn Read>> {
    let error = |e| LoadError::new(LoadErrorKind::Io(e)).in_file(path);
    let mut reader = BufReader::new(File::open(path).map_err(error)?);
    let start = reader.fill_buf().map_err(error)?;
    if start.starts_with(&GZIP_MAGIC) {
        Ok(Box::new(MultiGzDecoder::new(reader)))
    } else {
        Ok(Box::new(reader))
    }
}

/// What a scan of the file found.
struct Scan {
    dataset: Dataset,
    total_rows: usize,
}

/// The text is a missing-value marker.
fn is_missing(text: &str) -> bool {
    text.is_empty() || text.eq_ignore_ascii_case("na") || text.eq_ignore_ascii_case("nan")
}

/// A cell's value, or why it has none.
enum Cell {
    Value(f32),
    NotANumber,
    NotFinite,
}

fn parse_cell(text: &str) -> Cell {
    if is_missing(text) {
        return Cell::Value(f32::NAN);
    }
    match text.parse::<f32>() {
        Ok(v) if v.is_infinite() => Cell::NotFinite,
        Ok(v) => Cell::Value(v),
        Err(_) => Cell::NotANumber,
    }
}

/// Whether a cell reads as data: a number (finite or not) or a missing-value marker.
fn looks_like_data(text: &str) -> bool {
    !matches!(parse_cell(text), Cell::NotANumber)
}

fn csv_error(error: ::csv::Error) -> LoadErrorKind {
    let line = error.position().map_or(0, |p| p.line());
    match error.into_kind() {
        ::csv::ErrorKind::Io(e) => LoadErrorKind::Io(e),
        ::csv::ErrorKind::Utf8 { err, .. } => LoadErrorKind::Csv {
            line,
            message: format!("field {} is not valid UTF-8", err.field() + 1),
        },
        other => LoadErrorKind::Csv {
            line,
            message: format!("{other:?}"),
        },
    }
}

/// Reads the file once: header, label column, the rows in range (parsed if `parse`).
fn scan<R: Read>(reader: R, options: &CsvOptions, parse: bool) -> Result<Scan, LoadErrorKind> {
    let delimiter = options.delimiter;
    if matches!(delimiter, b'"' | b'\n' | b'\r') {
        return Err(LoadErrorKind::InvalidOption(format!(
            "the delimiter {:?} cannot separate fields",
            char::from(delimiter)
        )));
    }
    let wanted = options.rows.clone().unwrap_or(0..usize::MAX);
    range::check_order(&wanted)?;
    let mut csv = ReaderBuilder::new()
        .has_headers(false)
        .delimiter(delimiter)
        .flexible(true)
        .trim(Trim::All)
        .from_reader(reader);

    let mut first = StringRecord::new();
    if !csv.read_record(&mut first).map_err(csv_error)? {
        return Err(LoadErrorKind::EmptyFile);
    }
    let first_line = first.position().map_or(1, |p| p.line());
    let columns = first.len();

    let label_index_given = match &options.label {
        Some(LabelColumn::Index(index)) => {
            if *index >= columns {
                return Err(LoadErrorKind::LabelIndexOutOfRange {
                    index: *index,
                    columns,
                });
            }
            Some(*index)
        }
        _ => None,
    };
    let has_header = match options.header {
        Header::Present => true,
        Header::Absent => false,
        Header::Auto => first
            .iter()
            .enumerate()
            .any(|(i, cell)| Some(i) != label_index_given && !looks_like_data(cell)),
    };
    let label = match &options.label {
        None => None,
        Some(LabelColumn::Index(_)) => label_index_given,
        Some(LabelColumn::Name(name)) => {
            if !has_header {
                return Err(LoadErrorKind::LabelNeedsHeader { name: name.clone() });
            }
            let matches: Vec<usize> = (0..columns)
                .filter(|&i| &first[i] == name.as_str())
                .collect();
            match matches.as_slice() {
                [index] => Some(*index),
                [] => {
                    return Err(LoadErrorKind::LabelColumnNotFound {
                        name: name.clone(),
                        columns: first.iter().map(str::to_owned).collect(),
                    })
                }
                _ => {
                    return Err(LoadErrorKind::AmbiguousLabelColumn {
                        name: name.clone(),
                        count: matches.len(),
                    })
                }
            }
        }
    };
    let dim = columns - usize::from(label.is_some());
    if dim == 0 {
        return Err(LoadErrorKind::NoFeatures);
    }
    let names: Option<Vec<String>> = has_header.then(|| {
        (0..columns)
            .filter(|&i| Some(i) != label)
            .map(|i| first[i].to_owned())
            .collect()
    });

    let mut rows = Rows {
        names: names.as_deref(),
        label,
        values: Vec::new(),
        labels: label.map(|_| Vec::new()),
    };
    let check_fields = |found: usize, line: u64, multiline: bool| {
        if found != columns && multiline {
            return Err(LoadErrorKind::UnclosedQuote {
                line,
                found,
                expected: columns,
            });
        }
        if found != columns {
            return Err(LoadErrorKind::RaggedRow {
                line,
                found,
                expected: columns,
                first_line,
            });
        }
        Ok(())
    };

    // `seen` counts the data rows read so far. Reading goes on to the end of the range, and
    // always far enough to know whether the file has any data row.
    let mut seen: usize = 0;
    if !has_header {
        if parse && wanted.contains(&0) {
            rows.push(&first, first_line)?;
        }
        seen = 1;
    }
    let mut skipped = ByteRecord::new();
    let mut record = StringRecord::new();
    while seen < wanted.end || seen == 0 || !parse {
        if parse && wanted.contains(&seen) {
            if !csv.read_record(&mut record).map_err(csv_error)? {
                break;
            }
            let line = record.position().map_or(0, |p| p.line());
            check_fields(record.len(), line, record.iter().any(|f| f.contains('\n')))?;
            rows.push(&record, line)?;
        } else {
            if !csv.read_byte_record(&mut skipped).map_err(csv_error)? {
                break;
            }
            let line = skipped.position().map_or(0, |p| p.line());
            check_fields(
                skipped.len(),
                line,
                skipped.iter().any(|f| f.contains(&b'\n')),
            )?;
        }
        seen += 1;
    }
    if seen == 0 {
        return Err(LoadErrorKind::NoDataRows);
    }
    if parse && wanted.end != usize::MAX && wanted.end > seen {
        return Err(LoadErrorKind::RowRangeOutOfBounds {
            start: wanted.start,
            end: wanted.end,
            rows: seen,
        });
    }
    let count = if parse {
        wanted.end.min(seen) - wanted.start.min(seen)
    } else {
        0
    };
    let (values, labels) = (rows.values, rows.labels);
    let dataset = Dataset::from_loader(values, count, dim, names, labels);
    Ok(Scan {
        dataset,
        total_rows: seen,
    })
}

/// The rows parsed so far.
struct Rows<'a> {
    names: Option<&'a [String]>,
    label: Option<usize>,
    values: Vec<f32>,
    labels: Option<Vec<String>>,
}

impl Rows<'_> {
    /// Parses one record (already checked for its number of fields) found at `line`.
    fn push(&mut self, record: &StringRecord, line: u64) -> Result<(), LoadErrorKind> {
        let mut feature = 0;
        for (i, text) in record.iter().enumerate() {
            if Some(i) == self.label {
                if let Some(labels) = &mut self.labels {
                    labels.push(text.to_owned());
                }
                continue;
            }
            let name = || self.names.map(|n| n[feature].clone());
            match parse_cell(text) {
                Cell::Value(v) => self.values.push(v),
                Cell::NotANumber => {
                    return Err(LoadErrorKind::NotANumber {
                        line,
                        column: i + 1,
                        name: name(),
                        text: text.to_owned(),
                    })
                }
                Cell::NotFinite => {
                    return Err(LoadErrorKind::NotFiniteText {
                        line,
                        column: i + 1,
                        name: name(),
                        text: text.to_owned(),
                    })
                }
            }
            feature += 1;
        }
        Ok(())
    }
}

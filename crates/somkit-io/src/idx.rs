//! IDX files, the format of the MNIST database, plain or gzip-compressed.
//!
//! An IDX file starts with a big-endian magic number `0x0000TTDD` — `TT` the element type
//! (0x08 u8, 0x09 i8, 0x0B i16, 0x0C i32, 0x0D f32, 0x0E f64), `DD` the number of
//! dimensions — then one big-endian `u32` per dimension, then the elements, big-endian, in
//! row-major order. MNIST images are `0x00000803` (u8, 3 dimensions: n × 28 × 28), labels
//! `0x00000801` (u8, 1 dimension: n).
//!
//! The first dimension is the rows; the others are flattened, so an image file becomes `n`
//! rows of 28·28 = 784 features and a 1-D file `n` rows of dimension 1. Gzip data is
//! recognised by its magic bytes, whatever the file name.
//!
//! The header's claim is checked before anything large is allocated: in a plain file the
//! data must be exactly as long as the header says (a shorter file is truncated, a longer one
//! has trailing bytes); in a compressed file, whose length is unknown until it is read, values
//! are allocated as they arrive. A row range seeks in a plain file and is skipped over in a
//! compressed one.
//!
//! ```
//! use somkit_io::idx::{self, IdxOptions};
//!
//! // Two 2 × 2 u8 images, as an IDX file.
//! let mut bytes = vec![0, 0, 0x08, 3, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2];
//! bytes.extend_from_slice(&[0, 51, 102, 255, 255, 0, 0, 0]);
//! let data = idx::read_from(std::io::Cursor::new(&bytes), &IdxOptions::new().scale_u8(true))?;
//! assert_eq!((data.rows(), data.dim()), (2, 4));
//! assert_eq!(data.row(0), &[0.0, 0.2, 0.4, 1.0]);
//! # Ok::<(), somkit_io::LoadError>(())
//! ```

use std::fmt;
use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::ops::Range;
use std::path::Path;

use flate2::read::MultiGzDecoder;

use crate::dataset::Dataset;
use crate::element::{
    read_elements, read_up_to, skip, visit_elements, Element, ReadFailure, MAX_RESERVE,
};
use crate::error::{shape_text, LoadError, LoadErrorKind, Result};
use crate::range;

/// The two bytes every gzip stream starts with.
pub(crate) const GZIP_MAGIC: [u8; 2] = [0x1f, 0x8b];

/// The element type of an IDX file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IdxType {
    /// Unsigned byte (type code 0x08).
    U8,
    /// Signed byte (0x09).
    I8,
    /// 16-bit integer (0x0B).
    I16,
    /// 32-bit integer (0x0C).
    I32,
    /// 32-bit float (0x0D).
    F32,
    /// 64-bit float (0x0E).
    F64,
}

impl IdxType {
    /// The type for a type code, if it is a known one.
    ///
    /// ```
    /// assert_eq!(somkit_io::idx::IdxType::from_code(0x08), Some(somkit_io::idx::IdxType::U8));
    /// assert_eq!(somkit_io::idx::IdxType::from_code(0x0A), None);
    /// ```
    pub fn from_code(code: u8) -> Option<Self> {
        Some(match code {
            0x08 => IdxType::U8,
            0x09 => IdxType::I8,
            0x0B => IdxType::I16,
            0x0C => IdxType::I32,
            0x0D => IdxType::F32,
            0x0E => IdxType::F64,
            _ => return None,
        })
    }

    /// The type code of the magic number.
    pub fn code(self) -> u8 {
        match self {
            IdxType::U8 => 0x08,
            IdxType::I8 => 0x09,
            IdxType::I16 => 0x0B,
            IdxType::I32 => 0x0C,
            IdxType::F32 => 0x0D,
            IdxType::F64 => 0x0E,
        }
    }

    /// Size of one element in bytes.
    pub fn size(self) -> usize {
        self.element().size()
    }

    fn element(self) -> Element {
        match self {
            IdxType::U8 => Element::U8,
            IdxType::I8 => Element::I8,
            IdxType::I16 => Element::I16Be,
            IdxType::I32 => Element::I32Be,
            IdxType::F32 => Element::F32Be,
            IdxType::F64 => Element::F64Be,
        }
    }
}

impl fmt::Display for IdxType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.element().name())
    }
}

/// The parsed header of an IDX file: enough to size a row range before loading it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IdxHeader {
    /// Element type.
    pub dtype: IdxType,
    /// The dimensions; the first is the number of rows.
    pub dims: Vec<usize>,
    /// Whether the file is gzip-compressed.
    pub compressed: bool,
}

impl IdxHeader {
    /// Number of rows: the first dimension.
    pub fn rows(&self) -> usize {
        self.dims.first().copied().unwrap_or(0)
    }

    /// Features per row: the product of the other dimensions (1 for a 1-D file).
    pub fn dim(&self) -> usize {
        self.dims
            .iter()
            .skip(1)
            .try_fold(1usize, |acc, &d| acc.checked_mul(d))
            .unwrap_or(usize::MAX)
    }

    /// Length of the header in bytes (in the decompressed stream): where the data starts.
    pub fn byte_len(&self) -> u64 {
        4 + 4 * self.dims.len() as u64
    }
}

/// Options for loading an IDX file.
///
/// ```
/// let options = somkit_io::idx::IdxOptions::new().rows(0..8000).scale_u8(true);
/// assert!(options.scales_u8());
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct IdxOptions {
    rows: Option<Range<usize>>,
    scale_u8: bool,
}

impl IdxOptions {
    /// Load every row, values as stored.
    pub fn new() -> Self {
        Self::default()
    }

    /// Load only the rows `[start, end)`; the range must lie within the file.
    pub fn rows(mut self, range: Range<usize>) -> Self {
        self.rows = Some(range);
        self
    }

    /// Divide u8 values by 255 so they lie in [0, 1]. Asking this of a file that is not u8
    /// is an error.
    pub fn scale_u8(mut self, scale: bool) -> Self {
        self.scale_u8 = scale;
        self
    }

    /// The row range asked for, if any.
    pub fn row_range(&self) -> Option<&Range<usize>> {
        self.rows.as_ref()
    }

    /// Whether u8 values are scaled to [0, 1].
    pub fn scales_u8(&self) -> bool {
        self.scale_u8
    }
}

/// Loads an IDX file (plain or gzip-compressed) as a dataset without labels.
///
/// ```no_run
/// use somkit_io::idx::{self, IdxOptions};
/// let images = idx::load("data/mnist-10k/images-idx3-ubyte.gz", &IdxOptions::new().scale_u8(true))?;
/// assert_eq!(images.dim(), 784);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load(path: impl AsRef<Path>, options: &IdxOptions) -> Result<Dataset> {
    let path = path.as_ref();
    let reader = open(path)?;
    read_from(reader, options).map_err(|e| e.in_file(path))
}

/// Reads IDX data (plain or gzip-compressed) from `reader`, positioned at its start.
///
/// ```
/// let bytes = [0u8, 0, 0x07, 1, 0, 0, 0, 1, 9];
/// let err = somkit_io::idx::read_from(std::io::Cursor::new(&bytes), &Default::default()).unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "unknown IDX data type code 0x07 (expected 0x08, 0x09, 0x0B, 0x0C, 0x0D or 0x0E)"
/// );
/// ```
pub fn read_from<R: Read + Seek>(mut reader: R, options: &IdxOptions) -> Result<Dataset> {
    let scale = options.scale_u8;
    let check = |header: &IdxHeader| {
        if scale && header.dtype != IdxType::U8 {
            return Err(LoadErrorKind::IdxScaleNotU8 {
                dtype: header.dtype.element().name(),
            });
        }
        Ok(())
    };
    let read = |stream: &mut dyn Read, header: &IdxHeader, wanted: &Range<usize>| {
        let count = wanted.len() * header.dim();
        let mut values = Vec::with_capacity(count.min(MAX_RESERVE));
        let divisor = scale.then_some(255.0);
        read_elements(
            stream,
            header.dtype.element(),
            count as u64,
            &mut values,
            divisor,
        )?;
        Ok(values)
    };
    let (header, wanted, values) = read_rows(&mut reader, options.rows.as_ref(), check, read)?;
    Ok(Dataset::from_loader(
        values,
        wanted.len(),
        header.dim(),
        None,
        None,
    ))
}

/// Reads the header of an IDX file (plain or gzip-compressed) without loading the data.
///
/// ```no_run
/// let header = somkit_io::idx::read_header("data/mnist-10k/labels-idx1-ubyte.gz")?;
/// assert_eq!(header.rows(), 10_000);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read_header(path: impl AsRef<Path>) -> Result<IdxHeader> {
    let path = path.as_ref();
    let mut reader = open(path)?;
    read_header_from(&mut reader).map_err(|e| e.in_file(path))
}

/// Reads the header of IDX data (plain or gzip-compressed) from `reader`.
///
/// ```
/// let bytes = [0u8, 0, 0x08, 1, 0, 0, 0, 3, 1, 2, 3];
/// let header = somkit_io::idx::read_header_from(std::io::Cursor::new(&bytes))?;
/// assert_eq!((header.rows(), header.dim()), (3, 1));
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read_header_from<R: Read + Seek>(mut reader: R) -> Result<IdxHeader> {
    let mut source = Source::open(&mut reader)?;
    let (available, compressed) = (source.available(), source.is_compressed());
    Ok(parse_header(source.reader(), available, compressed)?)
}

/// Loads a 1-D integer IDX file (such as MNIST's labels) as label strings ("0" to "9").
///
/// ```no_run
/// let labels = somkit_io::idx::load_labels("data/mnist-10k/labels-idx1-ubyte.gz", None)?;
/// assert_eq!(labels.len(), 10_000);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load_labels(path: impl AsRef<Path>, rows: Option<Range<usize>>) -> Result<Vec<String>> {
    let path = path.as_ref();
    let reader = open(path)?;
    read_labels_from(reader, rows).map_err(|e| e.in_file(path))
}

/// Reads a 1-D integer IDX stream (plain or gzip-compressed) as label strings.
///
/// ```
/// let bytes = [0u8, 0, 0x08, 1, 0, 0, 0, 3, 7, 2, 1];
/// let labels = somkit_io::idx::read_labels_from(std::io::Cursor::new(&bytes), Some(1..3))?;
/// assert_eq!(labels, ["2", "1"]);
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn read_labels_from<R: Read + Seek>(
    mut reader: R,
    rows: Option<Range<usize>>,
) -> Result<Vec<String>> {
    let read = |stream: &mut dyn Read, header: &IdxHeader, wanted: &Range<usize>| {
        let mut labels = Vec::with_capacity(wanted.len().min(MAX_RESERVE));
        visit_elements(
            stream,
            header.dtype.element(),
            wanted.len() as u64,
            |_, value| {
                // Integer types up to i32 are exact in f64.
                labels.push((value as i64).to_string());
                Ok(())
            },
        )?;
        Ok(labels)
    };
    let (_, _, labels) = read_rows(&mut reader, rows.as_ref(), check_labels_header, read)?;
    Ok(labels)
}

/// Loads an images file and a labels file as one labelled dataset; the two must hold the
/// same number of items. A row range and scaling in `options` apply to both (scaling to
/// the images only).
///
/// ```no_run
/// use somkit_io::idx::{self, IdxOptions};
/// let mnist = idx::load_labelled(
///     "data/mnist-10k/images-idx3-ubyte.gz",
///     "data/mnist-10k/labels-idx1-ubyte.gz",
///     &IdxOptions::new().scale_u8(true),
/// )?;
/// assert_eq!(mnist.labels().unwrap().len(), mnist.rows());
/// # Ok::<(), somkit_io::LoadError>(())
/// ```
pub fn load_labelled(
    images: impl AsRef<Path>,
    labels: impl AsRef<Path>,
    options: &IdxOptions,
) -> Result<Dataset> {
    let (images, labels) = (images.as_ref(), labels.as_ref());
    let image_header = read_header(images)?;
    let label_header = read_header(labels)?;
    check_labels_header(&label_header).map_err(|e| LoadError::new(e).in_file(labels))?;
    if image_header.rows() != label_header.rows() {
        return Err(LoadError::new(LoadErrorKind::IdxCountMismatch {
            images: image_header.rows(),
            labels: label_header.rows(),
            images_file: images.to_path_buf(),
        })
        .in_file(labels));
    }
    let data = load(images, options)?;
    attach_labels(data, images, labels, options.rows.clone())
}

/// `data` (read from `images`: a file, a pipe or standard input) with the labels of the
/// 1-D IDX file `labels` (rows `rows` of it, as for the data), refused with
/// [`LoadErrorKind::IdxCountMismatch`] when the two counts differ.
///
/// ```
/// let labels = std::env::temp_dir().join("somkit-io-attach-labels-example.idx");
/// std::fs::write(&labels, [0u8, 0, 0x08, 1, 0, 0, 0, 2, 7, 3])?;
/// let data = somkit_io::Dataset::new(vec![0.5, 1.0, 0.25, 0.0], 2, 2)?;
/// let data = somkit_io::idx::attach_labels(data, "-".as_ref(), &labels, None)?;
/// assert_eq!(data.labels().unwrap(), ["7", "3"]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn attach_labels(
    data: Dataset,
    images: &Path,
    labels: &Path,
    rows: Option<Range<usize>>,
) -> Result<Dataset> {
    let names = load_labels(labels, rows)?;
    if names.len() != data.rows() {
        return Err(LoadError::new(LoadErrorKind::IdxCountMismatch {
            images: data.rows(),
            labels: names.len(),
            images_file: images.to_path_buf(),
        })
        .in_file(labels));
    }
    data.with_labels(names)
        .map_err(|e| LoadError::new(LoadErrorKind::InvalidOption(e.to_string())).in_file(labels))
}

/// Opens `path` for reading, buffered.
fn open(path: &Path) -> Result<BufReader<File>> {
    File::open(path)
        .map(BufReader::new)
        .map_err(|e| LoadError::new(LoadErrorKind::Io(e)).in_file(path))
}

/// A readable and seekable stream, as a trait object.
trait ReadSeek: Read + Seek {
    fn as_read(&mut self) -> &mut dyn Read;
}

impl<T: Read + Seek> ReadSeek for T {
    fn as_read(&mut self) -> &mut dyn Read {
        self
    }
}

/// IDX data after its first bytes were looked at: plain, or gzip to decompress.
enum Source<'a> {
    /// Plain data from `start`, `available` bytes long.
    Plain {
        reader: &'a mut dyn ReadSeek,
        start: u64,
        available: u64,
    },
    /// Gzip data, of unknown decompressed length.
    Gzip(Box<MultiGzDecoder<&'a mut dyn ReadSeek>>),
}

impl<'a> Source<'a> {
    /// Looks at the first bytes of `reader`, from its current position.
    fn open(reader: &'a mut dyn ReadSeek) -> Result<Self, LoadErrorKind> {
        let io = LoadErrorKind::Io;
        let start = reader.stream_position().map_err(io)?;
        let end = reader.seek(SeekFrom::End(0)).map_err(io)?;
        reader.seek(SeekFrom::Start(start)).map_err(io)?;
        let mut magic = [0u8; 2];
        let got = read_up_to(reader.as_read(), &mut magic).map_err(io)?;
        reader.seek(SeekFrom::Start(start)).map_err(io)?;
        if got == 2 && magic == GZIP_MAGIC {
            Ok(Source::Gzip(Box::new(MultiGzDecoder::new(reader))))
        } else {
            Ok(Source::Plain {
                reader,
                start,
                available: end.saturating_sub(start),
            })
        }
    }

    fn reader(&mut self) -> &mut dyn Read {
        match self {
            Source::Plain { reader, .. } => reader.as_read(),
            Source::Gzip(decoder) => decoder.as_mut(),
        }
    }

    fn available(&self) -> Option<u64> {
        match self {
            Source::Plain { available, .. } => Some(*available),
            Source::Gzip(_) => None,
        }
    }

    fn is_compressed(&self) -> bool {
        matches!(self, Source::Gzip(_))
    }

    /// Moves `offset` bytes past the header, by seeking or by skipping decompressed data.
    /// Returns how many bytes could be moved over, or the failure with that count.
    fn advance(&mut self, header_len: u64, offset: u64) -> Result<u64, (u64, std::io::Error)> {
        match self {
            Source::Plain { reader, start, .. } => {
                reader
                    .seek(SeekFrom::Start(*start + header_len + offset))
                    .map_err(|e| (0, e))?;
                Ok(offset)
            }
            Source::Gzip(decoder) => skip(decoder.as_mut(), offset),
        }
    }
}

/// Reads the header, checks it with `check`, finds the rows asked for and hands the stream,
/// positioned at them, to `read`.
fn read_rows<T>(
    reader: &mut dyn ReadSeek,
    rows: Option<&Range<usize>>,
    check: impl FnOnce(&IdxHeader) -> Result<(), LoadErrorKind>,
    read: impl FnOnce(&mut dyn Read, &IdxHeader, &Range<usize>) -> Result<T, ReadFailure>,
) -> Result<(IdxHeader, Range<usize>, T), LoadErrorKind> {
    let mut source = Source::open(reader)?;
    let (available, compressed) = (source.available(), source.is_compressed());
    let header = parse_header(source.reader(), available, compressed)?;
    check(&header)?;
    let size = header.dtype.size() as u64;
    // These products fit: parse_header checked the whole data size.
    let row_bytes = header.dim() as u64 * size;
    let expected = header.rows() as u64 * row_bytes;
    if let Some(available) = available {
        let found = available - header.byte_len();
        if found < expected {
            return Err(LoadErrorKind::Truncated { expected, found });
        }
        if found > expected {
            return Err(LoadErrorKind::TrailingBytes {
                extra: found - expected,
            });
        }
    }
    let wanted = range::resolve(rows, header.rows())?;
    let offset = wanted.start as u64 * row_bytes;
    let moved = source
        .advance(header.byte_len(), offset)
        .map_err(|(read, e)| stream_error(e, compressed, read))?;
    if moved < offset {
        return Err(LoadErrorKind::Truncated {
            expected,
            found: moved,
        });
    }
    let dim = header.dim() as u64;
    let result = read(source.reader(), &header, &wanted).map_err(|failure| match failure {
        ReadFailure::Eof { read } => LoadErrorKind::Truncated {
            expected,
            found: offset + read,
        },
        ReadFailure::Io { read, error } => stream_error(error, compressed, offset + read),
        ReadFailure::NotFinite { index, value } => LoadErrorKind::NotFinite {
            row: wanted.start + (index / dim) as usize,
            column: (index % dim) as usize,
            value,
        },
    })?;
    if compressed && wanted.end == header.rows() {
        let extra = skip(source.reader(), u64::MAX)
            .map_err(|(read, e)| stream_error(e, compressed, expected + read))?;
        if extra > 0 {
            return Err(LoadErrorKind::TrailingBytes { extra });
        }
    }
    Ok((header, wanted, result))
}

/// Parses the header; `available` is the stream length when known.
fn parse_header(
    stream: &mut dyn Read,
    available: Option<u64>,
    compressed: bool,
) -> Result<IdxHeader, LoadErrorKind> {
    let read_error = |e| {
        if compressed {
            LoadErrorKind::Decompress(e)
        } else {
            LoadErrorKind::Io(e)
        }
    };
    let mut magic = [0u8; 4];
    let got = read_up_to(stream, &mut magic).map_err(read_error)?;
    if got == 0 {
        return Err(LoadErrorKind::EmptyFile);
    }
    if got < 4 && magic[..got].iter().take(2).all(|&b| b == 0) {
        return Err(LoadErrorKind::TruncatedHeader {
            expected: 4,
            found: got as u64,
        });
    }
    if magic[0] != 0 || magic[1] != 0 {
        return Err(LoadErrorKind::IdxBadMagic {
            found: u32::from_be_bytes(magic),
        });
    }
    let dtype =
        IdxType::from_code(magic[2]).ok_or(LoadErrorKind::IdxUnknownType { code: magic[2] })?;
    let ndims = usize::from(magic[3]);
    if ndims == 0 {
        return Err(LoadErrorKind::IdxNoDimensions);
    }
    let header_len = 4 + 4 * ndims as u64;
    if let Some(available) = available {
        if available < header_len {
            return Err(LoadErrorKind::TruncatedHeader {
                expected: header_len,
                found: available,
            });
        }
    }
    let mut raw = [0u8; 4 * 255];
    let raw = &mut raw[..4 * ndims];
    let got = read_up_to(stream, raw).map_err(read_error)?;
    if got < raw.len() {
        return Err(LoadErrorKind::TruncatedHeader {
            expected: header_len,
            found: 4 + got as u64,
        });
    }
    let dims64: Vec<u64> = raw
        .chunks_exact(4)
        .map(|b| u64::from(u32::from_be_bytes([b[0], b[1], b[2], b[3]])))
        .collect();
    let overflow = || LoadErrorKind::SizeOverflow {
        shape: shape_text(&dims64),
    };
    // The whole data size must fit in u64 bytes, and its element count in usize.
    let count = dims64
        .iter()
        .try_fold(1u64, |acc, &d| acc.checked_mul(d))
        .ok_or_else(overflow)?;
    count
        .checked_mul(dtype.size() as u64)
        .ok_or_else(overflow)?;
    usize::try_from(count).map_err(|_| overflow())?;
    let dims = dims64
        .iter()
        .map(|&d| usize::try_from(d).map_err(|_| overflow()))
        .collect::<std::result::Result<Vec<usize>, _>>()?;
    let header = IdxHeader {
        dtype,
        dims,
        compressed,
    };
    // A product of dimensions can be 0 with a huge per-row size: check that too.
    dims64[1..]
        .iter()
        .try_fold(1u64, |acc, &d| acc.checked_mul(d))
        .and_then(|n| n.checked_mul(dtype.size() as u64))
        .and_then(|n| usize::try_from(n).ok())
        .ok_or_else(overflow)?;
    if header.dim() == 0 {
        return Err(LoadErrorKind::NoFeatures);
    }
    Ok(header)
}

/// The error for a failed read of a stream after `read` bytes of data.
fn stream_error(error: std::io::Error, compressed: bool, read: u64) -> LoadErrorKind {
    if !compressed {
        LoadErrorKind::Io(error)
    } else if error.kind() == std::io::ErrorKind::UnexpectedEof {
        LoadErrorKind::TruncatedGzip { decompressed: read }
    } else {
        LoadErrorKind::Decompress(error)
    }
}

/// Checks that a header describes labels: 1-D integers.
fn check_labels_header(header: &IdxHeader) -> Result<(), LoadErrorKind> {
    if !header.dtype.element().is_integer() || header.dims.len() != 1 {
        let dims: Vec<u64> = header.dims.iter().map(|&d| d as u64).collect();
        return Err(LoadErrorKind::IdxBadLabels {
            dtype: header.dtype.element().name(),
            shape: shape_text(&dims),
        });
    }
    Ok(())
}

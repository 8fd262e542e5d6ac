//! The error type of the SOM library.

use std::fmt;
use std::io;
use std::path::PathBuf;
use std::sync::Arc;

use thiserror::Error;

/// Everything that can go wrong when building, training, using, saving or loading a map.
///
/// Parameter errors are reported when a configuration is checked, before any work starts;
/// data errors name the offending row and column.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SomError {
    /// The data holds no samples.
    #[error("the data is empty: at least one sample is needed")]
    EmptyData,
    /// A sample has dimension zero.
    #[error("the samples have dimension 0: at least one feature is needed")]
    ZeroDimension,
    /// The flat buffer length is not a multiple of the dimension.
    #[error("the buffer holds {len} values, which is not a multiple of the dimension {dim}")]
    RaggedData {
        /// Number of values in the buffer.
        len: usize,
        /// The dimension that was asked for.
        dim: usize,
    },
    /// Two things that must share a dimension do not.
    #[error("dimension mismatch: {what} has dimension {found}, expected {expected}")]
    DimensionMismatch {
        /// What was being compared (for example "data" or "initial codebook").
        what: &'static str,
        /// The dimension that was expected.
        expected: usize,
        /// The dimension that was found.
        found: usize,
    },
    /// A value is NaN and missing values are not allowed.
    #[error("missing value (NaN) at row {row}, column {col}; allow missing values explicitly to skip them")]
    MissingValue {
        /// Row (sample) index.
        row: usize,
        /// Column (feature) index.
        col: usize,
    },
    /// A value is infinite.
    #[error("infinite value at row {row}, column {col}")]
    InfiniteValue {
        /// Row (sample) index.
        row: usize,
        /// Column (feature) index.
        col: usize,
    },
    /// A value is finite but too large for f32 squared distances in this dimension (see
    /// [`crate::data::max_magnitude`]).
    #[error("the value {value:e} at row {row}, column {col} is beyond ±{bound:e}, the largest magnitude for data of dimension {dim} (squared distances must stay finite in f32): rescale the data")]
    ValueOutOfRange {
        /// Row (sample) index.
        row: usize,
        /// Column (feature) index.
        col: usize,
        /// The value.
        value: f32,
        /// The bound, [`crate::data::max_magnitude`]`(dim)`.
        bound: f32,
        /// The dimension of the data.
        dim: usize,
    },
    /// A codebook weight is not finite or beyond the bound of its dimension (see
    /// [`crate::data::max_magnitude`]).
    #[error("{what}: unit {unit}, component {component} is {value:e}, but every weight must be finite and within ±{bound:e}, the largest magnitude for maps of dimension {dim}")]
    WeightOutOfRange {
        /// Where the codebook comes from ("codebook", "constant init", "pca init", ...).
        what: &'static str,
        /// The unit.
        unit: usize,
        /// The component.
        component: usize,
        /// The weight.
        value: f32,
        /// The bound, [`crate::data::max_magnitude`]`(dim)`.
        bound: f32,
        /// The dimension of the map.
        dim: usize,
    },
    /// A sample has every component missing.
    #[error("row {row} has every component missing")]
    AllMissing {
        /// Row (sample) index.
        row: usize,
    },
    /// A map needs at least one row and one column.
    #[error("the map size {rows} x {cols} is invalid: rows and columns must be at least 1")]
    ZeroSizedMap {
        /// Requested rows.
        rows: usize,
        /// Requested columns.
        cols: usize,
    },
    /// The map is too large to hold in memory.
    #[error(
        "a {rows} x {cols} map of dimension {dim} needs {bytes} bytes ({}), more than the limit of {limit} bytes ({})",
        human_bytes(*bytes),
        human_bytes(*limit)
    )]
    MapTooLarge {
        /// Requested rows.
        rows: usize,
        /// Requested columns.
        cols: usize,
        /// Dimension of each codebook vector.
        dim: usize,
        /// Bytes needed: the codebook alone, or with the buffers of training when the caller
        /// estimates those too.
        bytes: u128,
        /// The limit in bytes.
        limit: u128,
    },
    /// A toroidal hexagonal grid needs an even number of rows to wrap consistently.
    #[error("a toroidal hexagonal grid needs an even number of rows (got {rows})")]
    OddHexTorus {
        /// Requested rows.
        rows: usize,
    },
    /// A parameter is outside its allowed range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// What is allowed.
        reason: &'static str,
    },
    /// The input and output layers of a supervised map have different numbers of rows.
    #[error("the input layer has {inputs} rows but the output layer has {outputs}")]
    LayerRowMismatch {
        /// Rows of the input layer X.
        inputs: usize,
        /// Rows of the output layer Y.
        outputs: usize,
    },
    /// Labels do not match the data.
    #[error("got {labels} labels for {samples} samples")]
    LabelCountMismatch {
        /// Number of labels.
        labels: usize,
        /// Number of samples.
        samples: usize,
    },
    /// Training drove a weight to infinity, NaN or beyond the bound of the dimension (a
    /// learning rate too large for the neighbourhood, such as a mexican hat pushing units
    /// away without bound). Data within the bound cannot cause it with a gaussian, bubble
    /// or triangle neighbourhood and a learning rate of at most 1.
    #[error("training diverged in epoch {epoch}: unit {unit} has the weight {value:e}, beyond ±{bound:e} (the largest magnitude for dimension {dim}); lower the learning rate (a mexican hat with a large learning rate pushes units away without bound)")]
    Diverged {
        /// The epoch (1-based) after which the codebook was out of range.
        epoch: usize,
        /// The first unit with a weight out of range.
        unit: usize,
        /// That weight.
        value: f32,
        /// The bound, [`crate::data::max_magnitude`]`(dim)`.
        bound: f32,
        /// The dimension of the map.
        dim: usize,
    },
    /// Best matches were found for other data, or on another map or codebook, than the
    /// ones given.
    #[error("the best matches are not this map's on this data: {reason}")]
    MatchesMismatch {
        /// What differs.
        reason: String,
    },
    /// A map has no labelled unit, so it cannot classify.
    #[error("no unit of the map carries a label: train label votes before classifying")]
    NoLabels,
    /// A model file could not be read or written. The system's error is printed in the
    /// message and kept as a value, not chained as a source.
    #[error("model I/O error: {}: {error}", path.display())]
    Io {
        /// The model file.
        path: PathBuf,
        /// What the system said.
        error: IoError,
    },
    /// A model file is malformed.
    #[error("malformed model file: {0}")]
    MalformedModel(String),
    /// A model file was written by an unsupported format version.
    #[error("unsupported model format version {found} (this build reads version {supported})")]
    UnsupportedVersion {
        /// The version in the file.
        found: u32,
        /// The version this build reads.
        supported: u32,
    },
    /// A model file's checksum does not match its contents.
    #[error("model checksum mismatch: stored {stored:#010x}, computed {computed:#010x} (the file is corrupted)")]
    ChecksumMismatch {
        /// Checksum stored in the file.
        stored: u32,
        /// Checksum of the contents read.
        computed: u32,
    },
}

impl SomError {
    /// Shorthand for [`SomError::InvalidParameter`].
    pub(crate) fn param(name: &'static str, value: impl ToString, reason: &'static str) -> Self {
        SomError::InvalidParameter {
            name,
            value: value.to_string(),
            reason,
        }
    }
}

/// A byte count in binary units with three significant digits: `512 B`, `1.50 KiB`,
/// `16.0 GiB`, `1.09 TiB`.
pub fn human_bytes(bytes: u128) -> String {
    const UNITS: [&str; 6] = ["B", "KiB", "MiB", "GiB", "TiB", "PiB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < UNITS.len() {
        value /= 1024.0;
        unit += 1;
    }
    match unit {
        0 => format!("{bytes} B"),
        _ if value < 10.0 => format!("{value:.2} {}", UNITS[unit]),
        _ if value < 100.0 => format!("{value:.1} {}", UNITS[unit]),
        _ => format!("{value:.0} {}", UNITS[unit]),
    }
}

/// An I/O error kept as a value inside [`SomError`], which stays `Clone` and `PartialEq`:
/// shared, and equal to another when the kind and the message are.
#[derive(Debug, Clone)]
pub struct IoError(Arc<io::Error>);

impl IoError {
    /// The system's error.
    pub fn get(&self) -> &io::Error {
        &self.0
    }
}

impl From<io::Error> for IoError {
    fn from(e: io::Error) -> Self {
        IoError(Arc::new(e))
    }
}

impl PartialEq for IoError {
    fn eq(&self, other: &Self) -> bool {
        self.0.kind() == other.0.kind() && self.0.to_string() == other.0.to_string()
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl SomError {
    /// The I/O error of `path`.
    pub(crate) fn io(path: &std::path::Path, error: io::Error) -> SomError {
        SomError::Io {
            path: path.to_path_buf(),
            error: error.into(),
        }
    }
}

/// Result type of the SOM library.
pub type Result<T, E = SomError> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_counts_read_in_binary_units() {
        assert_eq!(human_bytes(512), "512 B");
        assert_eq!(human_bytes(1536), "1.50 KiB");
        assert_eq!(human_bytes(16 << 30), "16.0 GiB");
        assert_eq!(human_bytes(120_000_000_000), "112 GiB");
    }

    #[test]
    fn a_map_too_large_names_both_sizes() {
        let e = SomError::MapTooLarge {
            rows: 100,
            cols: 100,
            dim: 3,
            bytes: 3 << 30,
            limit: 1 << 30,
        };
        assert_eq!(
            e.to_string(),
            "a 100 x 100 map of dimension 3 needs 3221225472 bytes (3.00 GiB), more than the limit of 1073741824 bytes (1.00 GiB)"
        );
    }
}

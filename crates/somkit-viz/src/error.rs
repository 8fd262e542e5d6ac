//! The crate's error type.

use std::path::PathBuf;

/// Why a picture could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    /// The output path does not end in `.png` or `.svg`.
    #[error("cannot tell the picture format of {path:?}: the name must end in .png or .svg")]
    UnsupportedFormat {
        /// The path that was asked for.
        path: PathBuf,
    },
    /// Two inputs that must agree in length do not.
    #[error("{what}: expected {expected} values, found {found}")]
    LengthMismatch {
        /// Which input is wrong.
        what: &'static str,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        found: usize,
    },
    /// There is nothing to draw.
    #[error("{what} is empty: nothing to draw")]
    EmptyData {
        /// Which input is empty.
        what: &'static str,
    },
    /// An input that must be finite holds a NaN or an infinity.
    #[error("{what}[{index}] is not finite")]
    NonFinite {
        /// Which input holds the value.
        what: &'static str,
        /// Where in that input.
        index: usize,
    },
    /// A unit index is not on the grid.
    #[error("{what}: unit {unit} is not on a grid of {units} units")]
    UnitOutOfRange {
        /// Which input refers to the unit.
        what: &'static str,
        /// The unit asked for.
        unit: usize,
        /// How many units the grid has.
        units: usize,
    },
    /// An input or option is outside what the picture accepts.
    #[error("invalid {what}: {reason}")]
    InvalidInput {
        /// Which input or option.
        what: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// Reading or writing a file failed. The system's error is printed in the message and
    /// kept as a value, not chained as a source.
    #[error("cannot write {path:?}: {error}")]
    Io {
        /// The picture being written.
        path: PathBuf,
        /// What the system said.
        error: std::io::Error,
    },
    /// PNG encoding failed.
    #[error("cannot encode {path:?} as PNG: {message}")]
    Encode {
        /// The picture being written.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// The bundled font could not be loaded.
    #[error("the bundled font could not be loaded")]
    Font,
    /// The drawing library reported a failure.
    #[error("drawing failed: {0}")]
    Draw(String),
}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for VizError
{
    fn from(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        VizError::Draw(e.to_string())
    }
}

/// Shorthand for results of this crate.
pub type Result<T, E = VizError> = std::result::Result<T, E>;

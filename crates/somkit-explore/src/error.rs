//! The crate's error type.

use somkit::SomError;

/// Why a page could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExploreError {
    /// The map and the data do not go together, or a measure refused them.
    #[error(transparent)]
    Som(#[from] SomError),
    /// An input that must have one entry per sample or feature does not.
    #[error("{what}: expected {expected} entries, found {found}")]
    LengthMismatch {
        /// Which input is wrong.
        what: &'static str,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        found: usize,
    },
    /// The image shape does not cover the samples' dimension.
    #[error(
        "image shape {width} x {height} x {channels} holds {} values, but the samples have dimension {dim}",
        width * height * channels
    )]
    ImageShape {
        /// Image width in pixels.
        width: usize,
        /// Image height in pixels.
        height: usize,
        /// Colour channels per pixel (1 grey, 3 RGB).
        channels: usize,
        /// The samples' dimension.
        dim: usize,
    },
    /// A history curve holds a NaN or an infinity.
    #[error("history curve {name:?}: point {index} is not finite")]
    NonFiniteHistory {
        /// The curve's name.
        name: String,
        /// The point's index.
        index: usize,
    },
    /// An option is outside what the page accepts.
    #[error("invalid {what}: {reason}")]
    InvalidOption {
        /// Which option.
        what: &'static str,
        /// What is wrong with it.
        reason: String,
    },
}

/// Result type of the crate.
pub type Result<T, E = ExploreError> = std::result::Result<T, E>;

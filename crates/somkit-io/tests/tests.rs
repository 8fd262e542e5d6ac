//! Integration tests of the loaders, in one test binary.

mod colors;
mod common;
mod csv;
mod dataset;
mod format;
mod idx;
mod mnist;
mod npy;
mod numeric_range;
mod roundtrip;

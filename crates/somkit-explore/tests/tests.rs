//! The crate's one integration-test binary.

mod browser;
mod cdp;
mod common;
mod page;

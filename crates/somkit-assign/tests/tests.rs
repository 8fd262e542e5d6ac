//! Integration tests (one binary, so the crate links once).
mod common;
mod enumerate;
mod exact;
mod instance;
mod random;
mod som;
mod stats;

//! Integration tests (one binary, so the crate links once).
mod common;
mod experiment;
mod field;
mod ga;
mod genetic;
mod planners;
mod scenario;
mod stats;
mod world;

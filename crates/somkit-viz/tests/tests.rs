//! Integration tests of the pictures (one test binary; each module covers one topic).

mod common;
mod errors;
mod field;
mod forage;
mod render;

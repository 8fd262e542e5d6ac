//! Integration tests (one binary): interpolation of known functions, least squares against
//! a naive solve, k-means, classification, bad input, determinism.
mod network;

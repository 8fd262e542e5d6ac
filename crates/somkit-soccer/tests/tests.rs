//! Integration tests (one binary): the simulator's geometry and calibration, the shooters,
//! determinism, bad input, and the fast simulator against its slow reference.
mod fast_path;
mod reference;
mod shooting;

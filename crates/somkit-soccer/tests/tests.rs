//! Integration tests (one binary): the simulator's geometry and calibration, the shooters,
//! determinism, bad input.
mod shooting;

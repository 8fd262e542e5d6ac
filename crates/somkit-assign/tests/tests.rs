//! Integration tests (one binary, so the crate links once).
mod common;
mod costs;
mod demands;
mod enumerate;
mod exact;
mod instance;
mod kmneuron;
mod mtsp;
mod mtsp_data;
mod mtsp_published;
mod numeric_range;
mod random;
mod roles;
mod routing;
mod simulate;
mod som;
mod stats;

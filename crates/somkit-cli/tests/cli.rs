//! Command-line tests of the `somkit` binary: one test binary, one module per subcommand.

mod common;

mod assign;
mod assign_costs;
mod classify;
mod colors;
mod defects;
mod digits;
mod enumerate;
mod errors;
mod errors_defects;
mod explore;
mod forage;
mod help;
mod interrupt;
mod io_errors;
mod map;
mod reproduce;
mod roles;
mod route;
mod shoot;
mod train;

//! One module per subcommand: its flags, its validated plan, and its run.

pub mod assign;
pub mod assign_costs;
pub mod classify;
pub mod colours;
pub mod digits;
pub mod enumerate;
pub mod explore;
pub mod forage;
pub mod map;
pub mod reproduce;
pub mod roles;
pub mod route;
pub mod shoot;
pub mod simulate;
pub mod train;

//! The experiments more than one command runs: each takes a plan and an output folder and
//! returns what it measured, with the files it drew as typed fields. Commands call them;
//! they never call a command.

pub(crate) mod assignment;
pub(crate) mod classification;
pub(crate) mod colours;
pub(crate) mod digits;
pub(crate) mod enumeration;
pub(crate) mod forage;
pub(crate) mod roles;
pub(crate) mod shooting;

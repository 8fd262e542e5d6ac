//! Training a map, shared by `somkit train` and its distributed form: the validated plan
//! ([`plan`]), the epoch-by-epoch run ([`epochs`]) and the results written at the end
//! ([`results`]).
//!
//! `commands/train.rs` turns the flags into a [`TrainPlan`] and runs it in one process;
//! `distributed/` runs the same plan across the ranks of an MPI job. Both write their
//! results through [`write_results`], so the two write the same files.

pub(crate) mod epochs;
pub(crate) mod plan;
pub(crate) mod results;

pub(crate) use epochs::{
    train_from, train_measured, EpochRecord, EpochState, Measure, MeasuredRun, Start,
};
pub(crate) use plan::{ScheduleShape, ScheduleSpec, TrainPlan};
pub(crate) use results::{write_results, Summary};

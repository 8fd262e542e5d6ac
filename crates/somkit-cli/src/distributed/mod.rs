//! Distributed batch training over MPI: `somkit train --distributed --mode batch` under
//! `mpirun -np P`.
//!
//! Kohonen's batch map needs, each epoch, only the per-unit sums and counts of the samples
//! each unit wins ([`somkit::BatchSums`]). So every rank reads its own slice of the rows
//! (consecutive, in rank order, at most one row apart in length; no rank loads the whole
//! file), and each epoch
//!
//! 1. every rank computes the best-matching units and the sums of its slice, in f64;
//! 2. the sums are added on rank 0 along a fixed binary tree over the ranks
//!    (((s₀ + s₁) + (s₂ + s₃)) + …), the same order in every run;
//! 3. rank 0 applies the update ([`somkit::Trainer::apply_batch_sums`]) and broadcasts the
//!    new codebook, so every rank holds the same codebook bit for bit, whatever its
//!    thread count or processor.
//!
//! The quality measurements (QE, TE, loss) and the hit and label counts are computed by
//! every rank on its slice and added on rank 0. Rank 0 alone shows progress and writes
//! the model, `metrics.json` and the pictures; the other ranks print nothing but errors.
//!
//! **Failures.** Before any collective training step the ranks exchange a status flag
//! twice: after checking the settings and reading the input's size, and after loading
//! their slices. A rank that failed prints its own cause (`rank 1 of 2: input file … does
//! not exist`); every other rank prints which ranks failed; all exit with status 1, and
//! nobody waits forever. The ranks must agree on the row count, the dimension, the
//! presence of labels and the training settings, or they all stop the same way. Rank 0's
//! initialisation, each update and the final writing are checked the same way through
//! rank 0's broadcasts. A failure no other rank can hear of (a broken invariant in the
//! middle of a reduction) ends the whole job through `MPI_Abort`.
//!
//! The module is compiled with the `mpi` cargo feature; without it `--distributed` says
//! how to get it.

use anyhow::Result;

use crate::training::TrainPlan;

#[cfg(feature = "mpi")]
mod comm;
#[cfg(feature = "mpi")]
mod epochs;
#[cfg(feature = "mpi")]
mod init;
#[cfg(feature = "mpi")]
mod job;
#[cfg(feature = "mpi")]
mod results;
#[cfg(feature = "mpi")]
mod slice;

/// Runs `somkit train --distributed`. Every rank builds the plan with `make_plan` (its
/// flags name files on its own machine) and the ranks compare what they found.
#[cfg(feature = "mpi")]
pub fn run(make_plan: impl FnOnce() -> Result<TrainPlan>) -> Result<()> {
    job::run(make_plan)
}

/// Runs `somkit train --distributed`: without the `mpi` feature, an error saying so.
#[cfg(not(feature = "mpi"))]
pub fn run(_make_plan: impl FnOnce() -> Result<TrainPlan>) -> Result<()> {
    anyhow::bail!(
        "this somkit was built without MPI: rebuild it with `cargo build --release -p somkit-cli --features mpi` (needs an MPI library, e.g. libopenmpi-dev, and libclang) and start it with mpirun"
    )
}

//! One distributed `somkit train` run, from MPI's start to its end.

use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::io::Write;
use std::ops::Range;

use anyhow::{bail, Context, Result};
use mpi::Threading;
use serde_json::json;
use somkit::{Init, Quality, Samples, Som, Trainer};
use somkit_io::Dataset;

use super::comm::Comm;
use super::epochs::{rebuilt, EpochSeconds, Run};
use super::init::{self, Layout};
use super::results::hits_and_votes;
use super::slice;
use crate::memory::{self, Extra};
use crate::progress::Progress;
use crate::training::{write_results, MeasuredRun, Summary, TrainPlan};

/// Starts MPI, trains, and finalises MPI before returning. On failure every rank prints
/// its message and waits for the others before exiting with status 1: mpirun ends the
/// whole job as soon as one process exits with an error, which would cut off the
/// messages of ranks still on their way.
pub fn run(make_plan: impl FnOnce() -> Result<TrainPlan>) -> Result<()> {
    let (universe, _) = mpi::initialize_with_threading(Threading::Funneled)
        .context("MPI was already started in this process")?;
    let comm = Comm::new(universe.world());
    let result = job(make_plan, &comm);
    if let Err(e) = &result {
        say(&format!("{e:#}"));
        // The SIGTERM that mpirun sends once a rank has exited must not add a line.
        crate::interrupt::ended(1);
    }
    // Every path through `job` ends here on every rank (failures no other rank could
    // hear of have aborted the job instead).
    comm.barrier();
    drop(comm);
    drop(universe);
    if result.is_err() {
        std::process::exit(1);
    }
    Ok(())
}

/// A local failure in a phase where the other ranks cannot be told (they are inside a
/// collective operation): print it and end the whole job.
fn must<T>(comm: &Comm, result: Result<T>) -> T {
    result.unwrap_or_else(|e| {
        say(&format!("rank {} of {}: {e:#}", comm.rank(), comm.size()));
        comm.abort(1)
    })
}

/// Prints an error line with one write, so that mpirun, which merges the ranks' output,
/// does not interleave it with another rank's.
fn say(message: &str) {
    let line = format!("somkit: error: {message}\n");
    let _ = std::io::stderr().write_all(line.as_bytes());
}

/// The phases: agree on the settings and the size, load the slices, start from the same
/// map, train, and write on rank 0.
fn job(make_plan: impl FnOnce() -> Result<TrainPlan>, comm: &Comm) -> Result<()> {
    let (plan, rows) = settle_plan(comm, make_plan)?;
    let progress = if comm.is_root() {
        Progress::new(plan.quiet)
    } else {
        Progress::silent()
    };
    let range = slice::slice(rows, comm.size(), comm.rank());
    let loaded = load_slice(comm, &plan, rows, range.clone())?;
    if comm.size() > 1 && plan.init == Init::Pca {
        progress.note(format!(
            "note: --init pca uses the principal components of rank 0's rows 0..{} only; --init samples or uniform start from the single-process map",
            slice::slice(rows, comm.size(), 0).end
        ));
    }
    let samples = plan.input.samples(&loaded.data)?;
    let layout = Layout {
        rows,
        start: range.start,
        missing: loaded.per_component,
    };
    let codebook = init::codebook(comm, plan.grid, &samples, &plan.init, plan.seed, &layout)?;
    let dim = loaded.data.dim();
    let mut som = must(comm, rebuilt(plan.grid, dim, codebook, plan.distance));
    let run = Run {
        comm,
        trainer: &loaded.trainer,
        samples: &samples,
        rows,
        per_component: loaded.per_component,
        measure: plan.measure,
    };
    let mut bar = progress.bar(0, "training");
    let (measured, seconds) = run.train(&mut som, &mut bar)?;
    bar.finish();
    let hits = must(
        comm,
        hits_and_votes(comm, &mut som, &samples, loaded.data.labels()),
    );
    let written = match hits {
        Some(hits) => {
            let outcome = Outcome {
                som: &som,
                loaded: &loaded,
                hits,
                rows,
                ranks: comm.size(),
                measured,
                seconds,
            };
            write(&plan, outcome, &progress)
        }
        None => Ok(()),
    };
    comm.root_result(written.map(|_| Vec::<u8>::new()), 0, "write the results")?;
    Ok(())
}

/// Phase 1: every rank checks the settings and learns the row count on its own; then they
/// compare notes.
fn settle_plan(
    comm: &Comm,
    make_plan: impl FnOnce() -> Result<TrainPlan>,
) -> Result<(TrainPlan, usize)> {
    let (rank, ranks) = (comm.rank(), comm.size());
    let (plan, sizes) = settle(
        comm,
        || {
            let plan = make_plan()?;
            let rows = slice::count_rows(&plan.input)?;
            Ok((plan, vec![rows as u64]))
        },
        1,
        "read the settings and the size of its input",
    )?;
    let rows = sizes[0][0] as usize;
    if sizes.iter().any(|s| s[0] as usize != rows) {
        let seen: Vec<String> = sizes
            .iter()
            .enumerate()
            .map(|(r, s)| format!("rank {r}: {} rows", s[0]))
            .collect();
        bail!(
            "rank {rank} of {ranks}: the ranks see inputs of different sizes ({}); every rank must read the same data",
            seen.join(", ")
        );
    }
    if rows < ranks {
        bail!("rank {rank} of {ranks}: the input has {rows} rows, fewer than the {ranks} ranks");
    }
    Ok((plan, rows))
}

/// This rank's slice, checked and agreed on.
struct Loaded {
    data: Dataset,
    trainer: Trainer,
    image: Option<(usize, usize)>,
    /// Whether the counts are kept per component (some rank has missing values).
    per_component: bool,
}

/// Phase 2: every rank loads and checks its slice and its memory; then they compare
/// shapes and settings.
fn load_slice(comm: &Comm, plan: &TrainPlan, rows: usize, range: Range<usize>) -> Result<Loaded> {
    let (rank, ranks) = (comm.rank(), comm.size());
    let ((data, trainer, image), shapes) = settle(
        comm,
        || {
            let data = slice::load(&plan.input, range.clone())?;
            let samples = plan
                .input
                .samples(&data)
                .with_context(|| slice::rows_context(&range))?;
            let image = plan.image_shape(data.dim())?;
            check_memory(plan, &samples, data.labels(), rows, comm.is_root())?;
            let trainer = plan.trainer(rows)?;
            let facts = vec![
                data.dim() as u64,
                samples.has_missing() as u64,
                data.labels().is_some() as u64,
                fingerprint(plan),
            ];
            Ok(((data, trainer, image), facts))
        },
        4,
        "load its slice of the input",
    )?;
    for (what, col) in [("dimensions", 0), ("labels", 2), ("training settings", 3)] {
        if shapes.iter().any(|s| s[col] != shapes[0][col]) {
            bail!("rank {rank} of {ranks}: the ranks disagree on the data's {what}; every rank must read the same data with the same flags");
        }
    }
    Ok(Loaded {
        data,
        trainer,
        image,
        per_component: shapes.iter().any(|s| s[1] != 0),
    })
}

/// Runs a phase's local work, then the status exchange: `Ok` with the phase's value and
/// every rank's `len` numbers when every rank succeeded, an error on every rank otherwise.
fn settle<T>(
    comm: &Comm,
    local: impl FnOnce() -> Result<(T, Vec<u64>)>,
    len: usize,
    what: &str,
) -> Result<(T, Vec<Vec<u64>>)> {
    let (value, numbers) = match local() {
        Ok((v, n)) => (Some(v), Ok(n)),
        Err(e) => (None, Err(e)),
    };
    let all = comm.agree(numbers, len, what)?;
    Ok((value.expect("this rank succeeded"), all))
}

/// Refuses, before anything large is allocated, a map whose training would not fit in
/// this rank's memory: the single-process estimate for this rank's rows, plus the second
/// sum buffer of the tree and the codebook's broadcast copy (and, on rank 0, the `samples`
/// draw over all rows).
fn check_memory(
    plan: &TrainPlan,
    samples: &Samples,
    labels: Option<&[String]>,
    rows: usize,
    root: bool,
) -> Result<()> {
    let (k, d) = (plan.grid.len() as u128, samples.dim() as u128);
    let c = if samples.has_missing() { d } else { 1 };
    let extra = Extra {
        epoch: 8 * k * (d + c) + 4 * k * d,
        init: if root && plan.init == Init::Samples {
            16 * rows as u128
        } else {
            0
        },
    };
    memory::check_training(plan, samples, labels, plan.pictures && root, extra).map(drop)
}

/// A hash of every setting that must be the same on every rank (not the input's path,
/// which may differ from machine to machine).
fn fingerprint(plan: &TrainPlan) -> u64 {
    let mut h = DefaultHasher::new();
    format!(
        "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
        plan.grid,
        plan.config,
        plan.lr,
        plan.sigma,
        plan.init,
        plan.distance,
        plan.measure,
        plan.input.missing
    )
    .hash(&mut h);
    h.finish()
}

/// What the run did, for rank 0 to write.
struct Outcome<'a> {
    som: &'a Som,
    loaded: &'a Loaded,
    hits: Vec<u64>,
    rows: usize,
    ranks: usize,
    measured: MeasuredRun,
    seconds: EpochSeconds,
}

/// Phase 5 on rank 0: the single-process results, with the distributed facts added to
/// `metrics.json`.
fn write(plan: &TrainPlan, o: Outcome, progress: &Progress) -> Result<()> {
    let quality = o
        .measured
        .history
        .last()
        .map(|r| Quality {
            quantization_error: r.quantization_error,
            topographic_error: r.topographic_error,
            loss: r.loss,
            topology: None,
        })
        .context("the run measured nothing")?;
    let slices: Vec<[usize; 2]> = (0..o.ranks)
        .map(|r| {
            let s = slice::slice(o.rows, o.ranks, r);
            [s.start, s.end]
        })
        .collect();
    let init_from = match plan.init {
        Init::Pca => "rank 0's slice",
        Init::Constant(_) | Init::ConstantVector(_) => "no data",
        Init::Uniform | Init::Samples => "all ranks",
    };
    let summary = Summary {
        plan,
        quality,
        samples: o.rows,
        hits: Some(o.hits),
        feature_names: o.loaded.data.feature_names(),
        image: o.loaded.image,
        history: &o.measured.history,
        train_seconds: o.measured.train_seconds,
        distributed: Some(json!({
            "ranks": o.ranks,
            "slices": slices,
            "init_from": init_from,
            "threads_per_rank": rayon::current_num_threads(),
            "seconds": o.seconds,
        })),
    };
    write_results(o.som, &summary, progress)
}

//! One distributed `somkit train` run, from MPI's start to its end.

use std::collections::hash_map::DefaultHasher;
use std::collections::HashSet;
use std::hash::{Hash, Hasher};
use std::io::Write;

use anyhow::{bail, Context, Result};
use mpi::Threading;
use serde_json::json;
use somkit::{Init, Quality, Samples};
use somkit_io::Dataset;

use super::comm::Comm;
use super::epochs::{rebuilt, EpochSeconds, Run};
use super::init::{self, Layout};
use super::results::{self, Summary};
use super::slice;
use crate::commands::train::{InitArg, ModeArg, TrainArgs, TrainPlan};
use crate::memory::{self, RunShape, TrainingMemory};
use crate::progress::Progress;
use crate::training::MeasuredRun;

/// Starts MPI, trains, and finalises MPI before returning. On failure every rank prints
/// its message and waits for the others before exiting with status 1: mpirun ends the
/// whole job as soon as one process exits with an error, which would cut off the
/// messages of ranks still on their way.
pub fn run(args: TrainArgs) -> Result<()> {
    let (universe, _) = mpi::initialize_with_threading(Threading::Funneled)
        .context("MPI was already started in this process")?;
    let comm = Comm::new(universe.world());
    let result = job(&args, &comm);
    if let Err(e) = &result {
        say(&format!("{e:#}"));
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

fn job(args: &TrainArgs, comm: &Comm) -> Result<()> {
    let (rank, ranks) = (comm.rank(), comm.size());
    let progress = if comm.is_root() {
        Progress::new(args.common.quiet)
    } else {
        Progress::silent()
    };

    // 1. Every rank checks the settings and learns the row count on its own; then they
    //    compare notes.
    let (plan, sizes) = settle(
        comm,
        || {
            if args.mode != ModeArg::Batch {
                bail!("distributed training runs the batch map: give --mode batch");
            }
            let plan = args.plan()?;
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

    // 2. Every rank loads its slice; then they compare shapes and settings.
    let range = slice::slice(rows, ranks, rank);
    let ((data, trainer), shapes) = settle(
        comm,
        || {
            let data = slice::load(&plan.input, range.clone())?;
            let samples = samples_of(&data, plan.input.allow_missing)?;
            check_image(&plan, data.dim())?;
            check_memory(args, &plan, &samples, data.labels(), rows, comm.is_root())?;
            let trainer = plan.trainer(rows)?;
            let facts = vec![
                data.dim() as u64,
                samples.has_missing() as u64,
                data.labels().is_some() as u64,
                fingerprint(&plan),
            ];
            Ok(((data, trainer), facts))
        },
        4,
        "load its slice of the input",
    )?;
    let dim = data.dim();
    for (what, col) in [("dimensions", 0), ("labels", 2), ("training settings", 3)] {
        if shapes.iter().any(|s| s[col] != shapes[0][col]) {
            bail!("rank {rank} of {ranks}: the ranks disagree on the data's {what}; every rank must read the same data with the same flags");
        }
    }
    let per_component = shapes.iter().any(|s| s[1] != 0);
    if ranks > 1 && plan.init == Init::Pca {
        progress.note(format!(
            "note: --init pca uses the principal components of rank 0's rows 0..{} only; --init samples or uniform start from the single-process map",
            slice::slice(rows, ranks, 0).end
        ));
    }
    let samples = samples_of(&data, plan.input.allow_missing)?;

    // 3. The same initial map everywhere.
    let layout = Layout {
        rows,
        start: range.start,
        missing: per_component,
    };
    let codebook = init::codebook(
        comm,
        plan.grid,
        &samples,
        &plan.init,
        args.common.seed,
        &layout,
    )?;
    let mut som = must(comm, rebuilt(plan.grid, dim, codebook, plan.distance));

    // 4. The epochs.
    let run = Run {
        comm,
        trainer: &trainer,
        samples: &samples,
        rows,
        per_component,
        measure: plan.measure,
    };
    let mut bar = progress.bar(0, "training");
    let (measured, seconds) = run.train(&mut som, &mut bar)?;
    bar.finish();

    // 5. Hits and labels over all ranks; rank 0 writes.
    let hits = must(
        comm,
        results::hits_and_votes(comm, &mut som, &samples, data.labels()),
    );
    let written = match hits {
        Some(hits) => {
            let outcome = Outcome {
                som: &som,
                data: &data,
                hits: &hits,
                rows,
                ranks,
                measured,
                seconds,
            };
            write(args, &plan, outcome, &progress)
        }
        None => Ok(()),
    };
    comm.root_result(written.map(|_| Vec::<u8>::new()), 0, "write the results")?;
    Ok(())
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

fn samples_of(data: &Dataset, allow_missing: bool) -> Result<Samples<'_>> {
    let samples = if allow_missing {
        Samples::with_missing(data.values(), data.dim())
    } else {
        Samples::new(data.values(), data.dim())
    };
    samples.context("bad values")
}

/// The codebook image shape: `--image`, or 28 × 28 for 784-dimensional data.
fn image_of(plan: &TrainPlan, dim: usize) -> Option<(usize, usize)> {
    plan.image.or((dim == 784).then_some((28, 28)))
}

fn check_image(plan: &TrainPlan, dim: usize) -> Result<()> {
    if let Some((h, w)) = image_of(plan, dim) {
        if h * w != dim {
            bail!(
                "--image {h}x{w} has {} pixels, but the data has dimension {dim}",
                h * w
            );
        }
    }
    Ok(())
}

/// Refuses, before anything large is allocated, a map whose training would not fit in
/// this rank's memory: the single-process estimate for this rank's rows, plus the second
/// sum buffer of the tree and the codebook's broadcast copy (and, on rank 0, the `samples`
/// draw over all rows).
fn check_memory(
    args: &TrainArgs,
    plan: &TrainPlan,
    samples: &Samples,
    labels: Option<&[String]>,
    rows: usize,
    root: bool,
) -> Result<()> {
    let shape = RunShape {
        grid: plan.grid,
        dim: samples.dim(),
        samples: samples.len(),
        mode: plan.config.mode,
        init: &plan.init,
        missing: samples.has_missing(),
        classes: labels.map_or(0, |l| l.iter().collect::<HashSet<_>>().len()),
        pictures: plan.pictures && root,
    };
    let mut need = TrainingMemory::estimate(&shape);
    let (k, d) = (plan.grid.len() as u128, samples.dim() as u128);
    let c = if samples.has_missing() { d } else { 1 };
    need.epoch += 8 * k * (d + c) + 4 * k * d;
    if root && plan.init == Init::Samples {
        need.init += 16 * rows as u128;
    }
    need.check(&shape, memory::limit(args.memory_limit))
        .with_context(|| match args.memory_limit {
            Some(_) => "not enough memory for this map (the limit is --memory-limit)",
            None => "not enough memory for this map (the limit is the available memory; see --memory-limit)",
        })
}

/// A hash of every setting that must be the same on every rank (not the input's path,
/// which may differ from machine to machine).
fn fingerprint(plan: &TrainPlan) -> u64 {
    let mut h = DefaultHasher::new();
    format!(
        "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {}",
        plan.grid,
        plan.config,
        plan.lr,
        plan.sigma,
        plan.init,
        plan.distance,
        plan.measure,
        plan.input.allow_missing
    )
    .hash(&mut h);
    h.finish()
}

/// What the run did, for rank 0 to write.
struct Outcome<'a> {
    som: &'a somkit::Som,
    data: &'a Dataset,
    hits: &'a [u64],
    rows: usize,
    ranks: usize,
    measured: MeasuredRun,
    seconds: EpochSeconds,
}

fn write(args: &TrainArgs, plan: &TrainPlan, o: Outcome, progress: &Progress) -> Result<()> {
    let quality = o
        .measured
        .history
        .last()
        .map(|r| Quality {
            quantization_error: r.quantization_error,
            topographic_error: r.topographic_error,
            loss: r.loss,
        })
        .context("the run measured nothing")?;
    let slices: Vec<[usize; 2]> = (0..o.ranks)
        .map(|r| {
            let s = slice::slice(o.rows, o.ranks, r);
            [s.start, s.end]
        })
        .collect();
    let init_from = match args.init {
        InitArg::Pca => "rank 0's slice",
        InitArg::Constant => "no data",
        InitArg::Uniform | InitArg::Samples => "all ranks",
    };
    let summary = Summary {
        args,
        plan,
        hits: o.hits,
        quality,
        rows: o.rows,
        feature_names: o.data.feature_names(),
        image: image_of(plan, o.som.dim()),
        metrics: json!({
            "history": o.measured.history,
            "distributed": {
                "ranks": o.ranks,
                "slices": slices,
                "init_from": init_from,
                "threads_per_rank": rayon::current_num_threads(),
                "seconds": o.seconds,
            },
        }),
        train_seconds: o.measured.train_seconds,
    };
    results::write(o.som, &summary, progress)
}

//! `somkit train`: trains a map on a data file and writes the model, `metrics.json` and
//! pictures (U-matrix, hit map, component planes; the map as colours for 3-D data; a
//! codebook mosaic for image data).
//!
//! The flags become a [`TrainPlan`] ([`TrainPlan::from_args`]); [`run`] trains it in this
//! process. `--distributed` never reaches [`run`]: `cli.rs` hands the same plan to
//! [`crate::distributed`].

use anyhow::{bail, Context, Result};
use clap::Args;
use serde_json::json;
use somkit::{
    Grid, Init, InitMethod, Kernel, Mode, Neighbourhood, Order, Samples, Som, TimeUnit, Topology,
    TrainConfig, Trainer, VectorDistance,
};

use crate::args::{named, Common, InputArgs};
use crate::checkpoint;
use crate::interrupt::{self, Interrupted, Signal};
use crate::memory::{self, Extra};
use crate::output::OutDir;
use crate::progress::Progress;
use crate::training::{
    train_from, write_results, Measure, MeasuredRun, ScheduleShape, ScheduleSpec, Start, Summary,
    TrainPlan,
};

/// Flags of `somkit train`.
#[derive(Args, Debug, Clone)]
pub struct TrainArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Rows of the map.
    #[arg(long, value_name = "R", allow_negative_numbers = true, value_parser = map_side)]
    pub rows: usize,
    /// Columns of the map.
    #[arg(long, value_name = "C", allow_negative_numbers = true, value_parser = map_side)]
    pub cols: usize,
    /// Grid lattice.
    #[arg(long, value_parser = named::<Topology>(), default_value_t = Topology::Rectangular)]
    pub topology: Topology,
    /// Wrap distances around the edges (a torus).
    #[arg(long)]
    pub toroidal: bool,
    /// Neighbourhood function.
    #[arg(long, value_parser = named::<Kernel>(), default_value_t = Kernel::Gaussian)]
    pub neighbourhood: Kernel,
    /// Neighbourhood cut-off, in multiples of sigma (none by default).
    #[arg(allow_negative_numbers = true, long, value_name = "SIGMAS")]
    pub cutoff: Option<f64>,
    /// Online (sample by sample) or batch (Kohonen's batch map) training.
    #[arg(long, value_parser = named::<Mode>(), default_value_t = Mode::Online)]
    pub mode: Mode,
    /// Passes over the data.
    #[arg(long, default_value_t = 10, value_name = "E")]
    pub epochs: usize,
    /// Learning rate at the start (online training).
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 0.5,
        value_name = "A"
    )]
    pub lr: f64,
    /// How the learning rate changes.
    #[arg(long, value_enum, default_value_t = ScheduleShape::Linear)]
    pub lr_schedule: ScheduleShape,
    /// Learning rate at the end (linear schedule).
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 0.01,
        value_name = "A"
    )]
    pub lr_end: f64,
    /// Time constant of an exponential or inverse learning-rate schedule, as a fraction of
    /// the run.
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 0.5,
        value_name = "FRACTION"
    )]
    pub lr_tau: f64,
    /// Neighbourhood radius sigma at the start (default: half the larger side of the map).
    #[arg(allow_negative_numbers = true, long, value_name = "S")]
    pub sigma: Option<f64>,
    /// How sigma changes.
    #[arg(long, value_enum, default_value_t = ScheduleShape::Linear)]
    pub sigma_schedule: ScheduleShape,
    /// Sigma at the end (linear schedule; default 1, or the start value if smaller).
    #[arg(allow_negative_numbers = true, long, value_name = "S")]
    pub sigma_end: Option<f64>,
    /// Time constant of an exponential or inverse sigma schedule, as a fraction of the run.
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 0.5,
        value_name = "FRACTION"
    )]
    pub sigma_tau: f64,
    /// What the schedules' time counts (default: iterations online, epochs in batch).
    #[arg(long, value_parser = named::<TimeUnit>())]
    pub time_unit: Option<TimeUnit>,
    /// Presentation order in online training.
    #[arg(long, value_parser = named::<Order>(), default_value_t = Order::Shuffled)]
    pub order: Order,
    /// Initialisation of the codebook.
    #[arg(long, value_parser = named::<InitMethod>(), default_value_t = InitMethod::Pca)]
    pub init: InitMethod,
    /// The value of every weight with `--init constant`.
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 0.5,
        value_name = "V"
    )]
    pub init_value: f32,
    /// Distance between samples and codebook vectors.
    #[arg(long, value_parser = named::<VectorDistance>(), default_value_t = VectorDistance::Euclidean)]
    pub distance: VectorDistance,
    /// Draw the codebook as images of HxW pixels (default 28x28 for 784-dimensional data).
    #[arg(long, value_name = "HxW")]
    pub image: Option<String>,
    /// Measure the map only at the start and the end, not after every epoch.
    #[arg(long)]
    pub no_history: bool,
    /// Write no pictures.
    #[arg(long)]
    pub no_pictures: bool,
    /// Train across the processes of an MPI job (start with `mpirun -np P`; batch mode;
    /// needs a build with the `mpi` feature). Each process reads only its slice of the rows.
    #[arg(long)]
    pub distributed: bool,
    /// Save a checkpoint (`checkpoint.som` and `checkpoint.json` in the output folder) every
    /// N epochs, and when SIGINT or SIGTERM stops the run.
    #[arg(long, value_name = "N")]
    pub checkpoint_every: Option<usize>,
    /// Go on from the checkpoint in the output folder; the settings and the data must be
    /// those of the run that made it. The result is the uninterrupted run's, bit for bit.
    #[arg(long)]
    pub resume: bool,
    /// Refuse a map whose training needs more memory than this, such as 8G or 512M
    /// (default: 90 % of the memory the system reports available).
    #[arg(long, value_name = "SIZE", value_parser = memory::parse_size_arg)]
    pub memory_limit: Option<u128>,
    #[command(flatten)]
    pub common: Common,
}

impl TrainPlan {
    /// Checks every flag and builds the plan, consuming the flags so that nothing after
    /// this reads them again.
    pub(crate) fn from_args(args: TrainArgs) -> Result<TrainPlan> {
        if args.distributed && args.mode != Mode::Batch {
            bail!("distributed training runs the batch map: give --mode batch");
        }
        let input = args.input.spec()?;
        if args.rows == 0 || args.cols == 0 {
            bail!("--rows and --cols must be at least 1");
        }
        if args.checkpoint_every == Some(0) {
            bail!("--checkpoint-every must be at least 1");
        }
        if args.distributed && (args.resume || args.checkpoint_every.is_some()) {
            bail!("--checkpoint-every and --resume do not work with --distributed");
        }
        let grid = grid(&args)?;
        let config = config(&args)?;
        let (lr, sigma) = schedules(&args)?;
        let mut plan = TrainPlan {
            input,
            grid,
            config,
            lr,
            sigma,
            init: Init::Pca,
            distance: args.distance,
            image: None,
            out: OutDir::new(args.common.out_dir("out/train"), args.common.output.svg),
            measure: if args.no_history {
                Measure::Ends
            } else {
                Measure::EveryEpoch
            },
            pictures: !args.no_pictures,
            checkpoint_every: args.checkpoint_every,
            resume: args.resume,
            memory_limit: args.memory_limit,
            seed: args.common.seed,
            json: args.common.output.json,
            quiet: args.common.output.quiet,
        };
        // Everything that does not depend on the data is checked now.
        plan.check_without_data()?;
        plan.init = init(&args)?;
        plan.image = args.image.as_deref().map(parse_image).transpose()?;
        Ok(plan)
    }
}

fn grid(args: &TrainArgs) -> Result<Grid> {
    Grid::new(args.rows, args.cols, args.topology, args.toroidal).context("bad map grid")
}

/// The training settings without the schedules.
fn config(args: &TrainArgs) -> Result<TrainConfig> {
    let mut neighbourhood = Neighbourhood::new(args.neighbourhood);
    if let Some(c) = args.cutoff {
        neighbourhood = neighbourhood.with_cutoff(c).context("bad --cutoff")?;
    }
    let base = match args.mode {
        Mode::Online => TrainConfig::online(args.epochs),
        Mode::Batch => TrainConfig::batch(args.epochs),
    };
    // Without --time-unit, the mode's default: iterations online, epochs in batch.
    let time_unit = args.time_unit.unwrap_or(base.time_unit);
    Ok(base
        .time_unit(time_unit)
        .neighbourhood(neighbourhood)
        .order(args.order)
        .seed(args.common.seed))
}

/// The learning-rate and sigma schedules; sigma starts by default at half the larger side
/// of the map and ends at 1 (or its start, if smaller).
fn schedules(args: &TrainArgs) -> Result<(ScheduleSpec, ScheduleSpec)> {
    let half = (args.rows.max(args.cols) as f64 / 2.0).max(1.0);
    let sigma0 = args.sigma.unwrap_or(half);
    let sigma_end = args.sigma_end.unwrap_or(sigma0.min(1.0));
    let lr = ScheduleSpec::new(
        "learning rate",
        args.lr_schedule,
        args.lr,
        args.lr_end,
        args.lr_tau,
    )?;
    let sigma = ScheduleSpec::new(
        "sigma",
        args.sigma_schedule,
        sigma0,
        sigma_end,
        args.sigma_tau,
    )?;
    Ok((lr, sigma))
}

fn init(args: &TrainArgs) -> Result<Init> {
    if args.init == InitMethod::Constant && !args.init_value.is_finite() {
        bail!("--init-value must be finite");
    }
    Ok(args.init.with_value(args.init_value))
}

/// Parses a map side: a whole number of at least 1.
fn map_side(text: &str) -> Result<usize, String> {
    match text.trim().parse::<i128>() {
        Ok(n) if n >= 1 => usize::try_from(n).map_err(|_| format!("{n} is too large")),
        Ok(_) => Err("must be at least 1".to_string()),
        Err(_) => Err("must be a whole number of at least 1".to_string()),
    }
}

/// Parses `HxW` (for example `28x28`).
fn parse_image(text: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (h, w) = text.split_once(['x', 'X'])?;
        let (h, w) = (h.trim().parse().ok()?, w.trim().parse().ok()?);
        (h > 0 && w > 0).then_some((h, w))
    };
    parse().with_context(|| format!("--image must look like 28x28 (height x width), not {text:?}"))
}

/// Runs `somkit train` in this process: load, check the memory, start (or resume), train,
/// vote the labels, write the results.
pub(crate) fn run(args: TrainArgs) -> Result<()> {
    let plan = TrainPlan::from_args(args)?;
    // The output folder is locked and checked writable before the data are read.
    plan.out.begin("train")?;
    let progress = Progress::new(plan.quiet);
    let data = plan.input.load()?;
    let samples = plan.input.samples(&data)?;
    let image = plan.image_shape(data.dim())?;
    let trainer = plan.trainer(samples.len())?;
    let labels = data.labels();
    let limit = memory::check_training(&plan, &samples, labels, plan.pictures, Extra::default())?;
    let settings = (plan.checkpoint_every.is_some() || plan.resume)
        .then(|| run_settings(&plan, &trainer, &data));
    let (mut som, start) = start_or_resume(&plan, &samples, settings.as_ref(), limit)?;
    let run = train(
        &plan,
        &trainer,
        &mut som,
        &samples,
        start,
        settings.as_ref(),
        &progress,
    )?;
    if let Some(labels) = labels {
        som.vote_labels(&samples, labels)
            .context("cannot count the labels")?;
    }
    let summary = Summary {
        plan: &plan,
        quality: final_quality(&som, &samples, plan.seed, &progress)?,
        samples: samples.len(),
        hits: plan.pictures.then(|| som.hit_map(&samples)).transpose()?,
        feature_names: data.feature_names(),
        image,
        history: &run.history,
        train_seconds: run.train_seconds,
        distributed: None,
    };
    write_results(&som, &summary, &progress)
}

/// Maps above this many units get no topology measures in `metrics.json`: the
/// topographic product compares every pair of units.
const TOPOLOGY_MAX_UNITS: usize = 10_000;

/// The final quality with the topology measures (on a subset of 2,000 samples seeded by
/// `seed` for the rank measures); without them, and a note saying why, when the map is
/// too large or a measure is undefined for it.
fn final_quality(
    som: &somkit::Som,
    samples: &somkit::Samples,
    seed: u64,
    progress: &Progress,
) -> Result<somkit::Quality> {
    if som.units() > TOPOLOGY_MAX_UNITS {
        progress.note(format!(
            "no topology measures in metrics.json: the map has more than {TOPOLOGY_MAX_UNITS} units"
        ));
        return Ok(som.quality(samples)?);
    }
    let settings = somkit::TopologySettings {
        seed,
        ..somkit::TopologySettings::default()
    };
    match som.quality_with_topology(samples, &settings) {
        Ok(q) => Ok(q),
        Err(e) => {
            progress.note(format!("no topology measures in metrics.json: {e}"));
            Ok(som.quality(samples)?)
        }
    }
}

/// What a checkpoint must share with the run that resumes it: the version, the grid, the
/// checked training settings, the initialisation, the distance, whether every epoch is
/// measured, and a fingerprint of the data.
fn run_settings(
    plan: &TrainPlan,
    trainer: &Trainer,
    data: &somkit_io::Dataset,
) -> serde_json::Value {
    json!({
        "somkit": env!("CARGO_PKG_VERSION"),
        "grid": plan.grid,
        "training": trainer.config(),
        "init": plan.init,
        "distance": plan.distance,
        "every_epoch_measured": plan.measure == Measure::EveryEpoch,
        "data": checkpoint::data_fingerprint(data.values(), data.dim(), data.labels()),
    })
}

/// The initial map, or the checkpoint's map and epoch with `--resume`.
fn start_or_resume(
    plan: &TrainPlan,
    samples: &Samples,
    settings: Option<&serde_json::Value>,
    limit: u128,
) -> Result<(Som, Start)> {
    if let (Some(settings), true) = (settings, plan.resume) {
        return checkpoint::resume(&plan.out, settings);
    }
    let som = Som::initialised_with_limit(plan.grid, samples, &plan.init, plan.seed, limit)
        .context("cannot initialise the map")?
        .with_distance(plan.distance);
    Ok((som, Start::default()))
}

/// Trains from `start`, saving a checkpoint every `--checkpoint-every` epochs and when a
/// signal stops the run (which then ends with [`Interrupted`]).
fn train(
    plan: &TrainPlan,
    trainer: &Trainer,
    som: &mut Som,
    samples: &Samples,
    start: Start,
    settings: Option<&serde_json::Value>,
    progress: &Progress,
) -> Result<MeasuredRun> {
    let mut bar = progress.bar(0, "training");
    let mut done = start.epoch;
    let (run, stopped) = {
        let _cooperating = interrupt::cooperate();
        train_from(
            trainer,
            som,
            samples,
            plan.measure,
            &mut bar,
            start,
            |state| {
                done = state.epoch;
                match (plan.checkpoint_every, settings) {
                    (Some(every), Some(settings)) if state.epoch % every == 0 || state.stopping => {
                        checkpoint::save(&plan.out, settings, state)
                    }
                    _ => Ok(()),
                }
            },
        )?
    };
    bar.finish();
    match stopped {
        Some(signal) => Err(interrupted(plan, signal, done, trainer.config().epochs).into()),
        None => Ok(run),
    }
}

/// The error of a run stopped by `signal` after epoch `done` of `epochs`.
fn interrupted(plan: &TrainPlan, signal: Signal, done: usize, epochs: usize) -> Interrupted {
    let detail = match plan.checkpoint_every {
        Some(_) => format!(
            "after epoch {done} of {epochs}: no results written; the checkpoint of epoch {done} is in {}: train again with --resume to go on",
            plan.out.root().display()
        ),
        None => format!(
            "after epoch {done} of {epochs}: no results written (--checkpoint-every N makes a run resumable)"
        ),
    };
    Interrupted { signal, detail }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_shapes() {
        assert_eq!(parse_image("28x28").unwrap(), (28, 28));
        assert_eq!(parse_image("2X3").unwrap(), (2, 3));
        assert!(parse_image("0x3").is_err());
        assert!(parse_image("28").is_err());
    }
}

//! `somkit train`: trains a map on a data file and writes the model, `metrics.json` and
//! pictures (U-matrix, hit map, component planes; the map as colours for 3-D data; a
//! codebook mosaic for image data).

use std::collections::HashSet;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use serde::Serialize;
use serde_json::json;
use somkit::{
    Grid, Init, Kernel, Mode, Neighbourhood, Order, Samples, Schedule, Som, TimeUnit, TrainConfig,
    Trainer, VectorDistance,
};

use crate::args::{Common, InputArgs, InputSpec};
use crate::checkpoint;
use crate::interrupt::{self, Interrupted};
use crate::memory::{self, RunShape, TrainingMemory};
use crate::output::{print_json, OutDir};
use crate::pictures;
use crate::progress::Progress;
use crate::table::{num, Table};
use crate::training::{train_from, Measure, Start};

/// File name of the saved model.
pub const MODEL_FILE: &str = "model.som";

/// Flags of `somkit train`.
#[derive(Args, Debug, Clone)]
pub struct TrainArgs {
    /// The data.
    #[command(flatten)]
    pub input: InputArgs,
    /// Rows of the map.
    #[arg(long, value_name = "R", allow_negative_numbers = true, value_parser = map_side)]
    pub rows: usize,
    /// Columns of the map.
    #[arg(long, value_name = "C", allow_negative_numbers = true, value_parser = map_side)]
    pub cols: usize,
    /// Grid lattice.
    #[arg(long, value_enum, default_value_t = TopologyArg::Rect)]
    pub topology: TopologyArg,
    /// Wrap distances around the edges (a torus).
    #[arg(long)]
    pub toroidal: bool,
    /// Neighbourhood function.
    #[arg(long, value_enum, default_value_t = KernelArg::Gaussian)]
    pub neighbourhood: KernelArg,
    /// Neighbourhood cut-off, in multiples of sigma (none by default).
    #[arg(allow_negative_numbers = true, long, value_name = "SIGMAS")]
    pub cutoff: Option<f64>,
    /// Online (sample by sample) or batch (Kohonen's batch map) training.
    #[arg(long, value_enum, default_value_t = ModeArg::Online)]
    pub mode: ModeArg,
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
    #[arg(long, value_enum, default_value_t = ScheduleArg::Linear)]
    pub lr_schedule: ScheduleArg,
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
    #[arg(long, default_value_t = 0.5, value_name = "FRACTION")]
    pub lr_tau: f64,
    /// Neighbourhood radius sigma at the start (default: half the larger side of the map).
    #[arg(allow_negative_numbers = true, long, value_name = "S")]
    pub sigma: Option<f64>,
    /// How sigma changes.
    #[arg(long, value_enum, default_value_t = ScheduleArg::Linear)]
    pub sigma_schedule: ScheduleArg,
    /// Sigma at the end (linear schedule; default 1, or the start value if smaller).
    #[arg(allow_negative_numbers = true, long, value_name = "S")]
    pub sigma_end: Option<f64>,
    /// Time constant of an exponential or inverse sigma schedule, as a fraction of the run.
    #[arg(long, default_value_t = 0.5, value_name = "FRACTION")]
    pub sigma_tau: f64,
    /// What the schedules' time counts (default: iterations online, epochs in batch).
    #[arg(long, value_enum)]
    pub time_unit: Option<TimeUnitArg>,
    /// Presentation order in online training.
    #[arg(long, value_enum, default_value_t = OrderArg::Shuffled)]
    pub order: OrderArg,
    /// Initialisation of the codebook.
    #[arg(long, value_enum, default_value_t = InitArg::Pca)]
    pub init: InitArg,
    /// The value of every weight with `--init constant`.
    #[arg(long, default_value_t = 0.5, value_name = "V")]
    pub init_value: f32,
    /// Distance between samples and codebook vectors.
    #[arg(long, value_enum, default_value_t = DistanceArg::Euclidean)]
    pub distance: DistanceArg,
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
    /// Common flags.
    #[command(flatten)]
    pub common: Common,
}

/// Grid lattice.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TopologyArg {
    /// Square lattice, 8 neighbours.
    Rect,
    /// Hexagonal lattice, 6 neighbours.
    Hex,
}

/// Neighbourhood function.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum KernelArg {
    /// exp(-d^2 / (2 sigma^2)).
    Gaussian,
    /// 1 within sigma, else 0.
    Bubble,
    /// (1 - d^2/sigma^2) exp(-d^2 / (2 sigma^2)).
    MexicanHat,
    /// max(0, 1 - d/sigma).
    Triangle,
}

/// Training mode.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeArg {
    /// Sample by sample.
    Online,
    /// Kohonen's batch map.
    Batch,
}

/// Schedule shape.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ScheduleArg {
    /// The start value throughout.
    Constant,
    /// From the start to the end value.
    Linear,
    /// start * exp(-t / tau).
    Exponential,
    /// start / (1 + t / tau).
    Inverse,
}

/// What schedule time counts.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TimeUnitArg {
    /// Sample presentations.
    Iteration,
    /// Epochs.
    Epoch,
}

/// Presentation order.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum OrderArg {
    /// A new random order every epoch.
    Shuffled,
    /// The file's order.
    Sequential,
}

/// Codebook initialisation.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum InitArg {
    /// Every weight set to `--init-value`.
    Constant,
    /// Uniform within the data's bounding box.
    Uniform,
    /// Randomly drawn samples.
    Samples,
    /// The plane of the two leading principal components.
    Pca,
}

/// Vector distance.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DistanceArg {
    /// Euclidean.
    Euclidean,
    /// Sum of absolute differences.
    Manhattan,
    /// Largest absolute difference.
    Chebyshev,
    /// One minus the cosine similarity.
    Cosine,
}

/// A schedule whose time constant is a fraction of a run not yet known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduleSpec {
    shape: ScheduleArg,
    start: f64,
    end: f64,
    tau_fraction: f64,
}

impl ScheduleSpec {
    /// Checks the values.
    pub fn new(
        name: &str,
        shape: ScheduleArg,
        start: f64,
        end: f64,
        tau_fraction: f64,
    ) -> Result<Self> {
        if !(start.is_finite() && start > 0.0) {
            bail!("the {name} must start positive and finite, not {start}");
        }
        if shape == ScheduleArg::Linear && !(end.is_finite() && end >= 0.0) {
            bail!("the {name} must end non-negative and finite, not {end}");
        }
        if matches!(shape, ScheduleArg::Exponential | ScheduleArg::Inverse)
            && !(tau_fraction.is_finite() && tau_fraction > 0.0)
        {
            bail!("the {name}'s time constant must be a positive fraction of the run, not {tau_fraction}");
        }
        Ok(ScheduleSpec {
            shape,
            start,
            end,
            tau_fraction,
        })
    }

    /// The schedule for a run of `total` time steps.
    pub fn schedule(&self, total: usize) -> Schedule {
        let tau = (self.tau_fraction * total as f64).max(f64::MIN_POSITIVE);
        match self.shape {
            ScheduleArg::Constant => Schedule::constant(self.start),
            ScheduleArg::Linear => Schedule::linear(self.start, self.end),
            ScheduleArg::Exponential => Schedule::exponential(self.start, tau),
            ScheduleArg::Inverse => Schedule::inverse(self.start, tau),
        }
    }
}

/// The validated plan of a training run.
#[derive(Debug, Clone)]
pub struct TrainPlan {
    /// How to load the data.
    pub input: InputSpec,
    /// The map's grid.
    pub grid: Grid,
    /// Training settings without the schedules.
    pub config: TrainConfig,
    /// Learning-rate schedule.
    pub lr: ScheduleSpec,
    /// Radius schedule.
    pub sigma: ScheduleSpec,
    /// Initialisation.
    pub init: Init,
    /// Distance.
    pub distance: VectorDistance,
    /// Codebook image shape, if given.
    pub image: Option<(usize, usize)>,
    /// Where to write.
    pub out: OutDir,
    /// Per-epoch measurements.
    pub measure: Measure,
    /// Whether to draw.
    pub pictures: bool,
    /// Epochs between checkpoints, if checkpointing.
    pub checkpoint_every: Option<usize>,
}

impl TrainArgs {
    /// Checks every flag and builds the plan.
    pub fn plan(&self) -> Result<TrainPlan> {
        let input = self.input.spec()?;
        if self.rows == 0 || self.cols == 0 {
            bail!("--rows and --cols must be at least 1");
        }
        if self.checkpoint_every == Some(0) {
            bail!("--checkpoint-every must be at least 1");
        }
        if self.distributed && (self.resume || self.checkpoint_every.is_some()) {
            bail!("--checkpoint-every and --resume do not work with --distributed");
        }
        let topology = match self.topology {
            TopologyArg::Rect => somkit::Topology::Rectangular,
            TopologyArg::Hex => somkit::Topology::Hexagonal,
        };
        let grid =
            Grid::new(self.rows, self.cols, topology, self.toroidal).context("bad map grid")?;
        let kernel = match self.neighbourhood {
            KernelArg::Gaussian => Kernel::Gaussian,
            KernelArg::Bubble => Kernel::Bubble,
            KernelArg::MexicanHat => Kernel::MexicanHat,
            KernelArg::Triangle => Kernel::Triangle,
        };
        let mut neighbourhood = Neighbourhood::new(kernel);
        if let Some(c) = self.cutoff {
            neighbourhood = neighbourhood.with_cutoff(c).context("bad --cutoff")?;
        }
        let mode = match self.mode {
            ModeArg::Online => Mode::Online,
            ModeArg::Batch => Mode::Batch,
        };
        let time_unit = match (self.time_unit, mode) {
            (Some(TimeUnitArg::Iteration), _) => TimeUnit::Iteration,
            (Some(TimeUnitArg::Epoch), _) | (None, Mode::Batch) => TimeUnit::Epoch,
            (None, Mode::Online) => TimeUnit::Iteration,
        };
        let half = (self.rows.max(self.cols) as f64 / 2.0).max(1.0);
        let sigma0 = self.sigma.unwrap_or(half);
        let sigma_end = self.sigma_end.unwrap_or(sigma0.min(1.0));
        let lr = ScheduleSpec::new(
            "learning rate",
            self.lr_schedule,
            self.lr,
            self.lr_end,
            self.lr_tau,
        )?;
        let sigma = ScheduleSpec::new(
            "sigma",
            self.sigma_schedule,
            sigma0,
            sigma_end,
            self.sigma_tau,
        )?;
        let base = match mode {
            Mode::Online => TrainConfig::online(self.epochs),
            Mode::Batch => TrainConfig::batch(self.epochs),
        };
        let config = base
            .time_unit(time_unit)
            .neighbourhood(neighbourhood)
            .order(match self.order {
                OrderArg::Shuffled => Order::Shuffled,
                OrderArg::Sequential => Order::Sequential,
            })
            .seed(self.common.seed);
        // Check everything that does not depend on the data now, with a stand-in length.
        config
            .clone()
            .learning_rate(lr.schedule(self.epochs.max(1)))
            .radius(sigma.schedule(self.epochs.max(1)))
            .check(&grid)
            .context("bad training settings")?;
        let init = match self.init {
            InitArg::Constant => {
                if !self.init_value.is_finite() {
                    bail!("--init-value must be finite");
                }
                Init::Constant(self.init_value)
            }
            InitArg::Uniform => Init::Uniform,
            InitArg::Samples => Init::Samples,
            InitArg::Pca => Init::Pca,
        };
        let distance = match self.distance {
            DistanceArg::Euclidean => VectorDistance::Euclidean,
            DistanceArg::Manhattan => VectorDistance::Manhattan,
            DistanceArg::Chebyshev => VectorDistance::Chebyshev,
            DistanceArg::Cosine => VectorDistance::Cosine,
        };
        let image = self.image.as_deref().map(parse_image).transpose()?;
        Ok(TrainPlan {
            input,
            grid,
            config,
            lr,
            sigma,
            init,
            distance,
            image,
            out: OutDir::new(self.common.out_dir("out/train"), self.common.svg),
            measure: if self.no_history {
                Measure::Ends
            } else {
                Measure::EveryEpoch
            },
            pictures: !self.no_pictures,
            checkpoint_every: self.checkpoint_every,
        })
    }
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
pub fn parse_image(text: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (h, w) = text.split_once(['x', 'X'])?;
        let (h, w) = (h.trim().parse().ok()?, w.trim().parse().ok()?);
        (h > 0 && w > 0).then_some((h, w))
    };
    parse().with_context(|| format!("--image must look like 28x28 (height x width), not {text:?}"))
}

impl TrainPlan {
    /// The trainer for `samples` samples (the schedules' time constants need the run length).
    pub fn trainer(&self, samples: usize) -> Result<Trainer> {
        let total = match self.config.time_unit {
            TimeUnit::Iteration => self.config.epochs * samples,
            TimeUnit::Epoch => self.config.epochs,
        };
        self.config
            .clone()
            .learning_rate(self.lr.schedule(total))
            .radius(self.sigma.schedule(total))
            .check(&self.grid)
            .context("bad training settings")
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

/// Runs `somkit train`.
pub fn run(args: TrainArgs) -> Result<()> {
    if args.distributed {
        return crate::distributed::run(args);
    }
    let plan = args.plan()?;
    let progress = Progress::new(args.common.quiet);
    let data = plan.input.load()?;
    let samples = if plan.input.allow_missing {
        Samples::with_missing(data.values(), data.dim())?
    } else {
        Samples::new(data.values(), data.dim())?
    };
    let image = plan.image.or((data.dim() == 784).then_some((28, 28)));
    if let Some((h, w)) = image {
        if h * w != data.dim() {
            bail!(
                "--image {h}x{w} has {} pixels, but the data has dimension {}",
                h * w,
                data.dim()
            );
        }
    }
    let trainer = plan.trainer(samples.len())?;
    let labels = data.labels();
    // Refuse a map that does not fit before anything large is allocated.
    let shape = RunShape {
        grid: plan.grid,
        dim: samples.dim(),
        samples: samples.len(),
        mode: plan.config.mode,
        init: &plan.init,
        missing: samples.has_missing(),
        classes: labels.map_or(0, |l| l.iter().collect::<HashSet<_>>().len()),
        pictures: plan.pictures,
    };
    let limit = memory::limit(args.memory_limit);
    TrainingMemory::estimate(&shape)
        .check(&shape, limit)
        .with_context(|| match args.memory_limit {
            Some(_) => "not enough memory for this map (the limit is --memory-limit)",
            None => "not enough memory for this map (the limit is 90 % of the available memory; see --memory-limit)",
        })?;
    let settings = (plan.checkpoint_every.is_some() || args.resume)
        .then(|| run_settings(&plan, &trainer, &data));
    let (mut som, start) = match &settings {
        Some(settings) if args.resume => checkpoint::resume(&plan.out, settings)?,
        _ => {
            let som = Som::initialised_with_limit(
                plan.grid,
                &samples,
                &plan.init,
                args.common.seed,
                limit,
            )
            .context("cannot initialise the map")?
            .with_distance(plan.distance);
            (som, Start::default())
        }
    };
    let mut bar = progress.bar(0, "training");
    let mut done = start.epoch;
    let (run, stopped) = {
        let _cooperating = interrupt::cooperate();
        train_from(
            &trainer,
            &mut som,
            &samples,
            plan.measure,
            &mut bar,
            start,
            |state| {
                done = state.epoch;
                match (plan.checkpoint_every, &settings) {
                    (Some(every), Some(settings)) if state.epoch % every == 0 || state.stopping => {
                        checkpoint::save(&plan.out, settings, state)
                    }
                    _ => Ok(()),
                }
            },
        )?
    };
    bar.finish();
    if let Some(signal) = stopped {
        let epochs = trainer.config().epochs;
        let detail = match plan.checkpoint_every {
            Some(_) => format!(
                "after epoch {done} of {epochs}: no results written; the checkpoint of epoch {done} is in {}: train again with --resume to go on",
                plan.out.root().display()
            ),
            None => format!(
                "after epoch {done} of {epochs}: no results written (--checkpoint-every N makes a run resumable)"
            ),
        };
        return Err(Interrupted { signal, detail }.into());
    }
    if let Some(labels) = labels {
        som.vote_labels(&samples, labels)
            .context("cannot count the labels")?;
    }
    let quality = som.quality(&samples)?;

    // Everything is computed: now write.
    let out = &plan.out;
    let mut files = Vec::new();
    out.ensure()?;
    out.write(MODEL_FILE, &som.to_bytes())
        .with_context(|| format!("cannot save the model in {}", out.root().display()))?;
    files.push(MODEL_FILE.to_string());
    if plan.pictures {
        let names: Vec<String> = match data.feature_names() {
            Some(n) => n.to_vec(),
            None => (0..som.dim()).map(|i| format!("feature {i}")).collect(),
        };
        files.push(pictures::u_matrix(out, "u_matrix", &som, "U-matrix")?);
        files.push(pictures::hit_map(
            out, "hit_map", &som, &samples, "Hit map",
        )?);
        files.push(pictures::component_planes(
            out,
            "component_planes",
            &som,
            &names,
            "Component planes",
        )?);
        if som.dim() == 3 {
            let unit_labels = pictures::class_labels(&som);
            files.push(pictures::colour_map(
                out,
                "colour_map",
                &som,
                &unit_labels,
                "The map as colours",
            )?);
        }
        let image = plan.image.or((som.dim() == 784).then_some((28, 28)));
        if let Some((h, w)) = image {
            if h * w != som.dim() {
                bail!(
                    "--image {h}x{w} has {} pixels, but the data has dimension {}",
                    h * w,
                    som.dim()
                );
            }
            files.push(pictures::mosaic(out, "codebook", &som, (h, w), "Codebook")?);
        }
    }
    let metrics = json!({
        "quantization_error": quality.quantization_error,
        "topographic_error": quality.topographic_error,
        "loss": quality.loss,
        "train_seconds": run.train_seconds,
        "epochs": trainer.config().epochs,
        "samples": samples.len(),
        "dim": samples.dim(),
        "grid": {
            "rows": plan.grid.rows(),
            "cols": plan.grid.cols(),
            "topology": args.topology,
            "toroidal": plan.grid.is_toroidal(),
        },
        "mode": args.mode,
        "seed": args.common.seed,
        "labelled": labels.is_some(),
        "history": run.history,
        "model": MODEL_FILE,
        "files": files,
    });
    out.write_json("metrics.json", &metrics)?;
    if args.common.json {
        print_json(&metrics);
    } else {
        let mut t = Table::new(["measure", "value"]);
        t.row(["samples".to_string(), samples.len().to_string()])
            .row(["dimension".to_string(), samples.dim().to_string()])
            .row([
                "map".to_string(),
                format!(
                    "{} x {} {:?}",
                    plan.grid.rows(),
                    plan.grid.cols(),
                    plan.grid.topology()
                ),
            ])
            .row(["epochs".to_string(), trainer.config().epochs.to_string()])
            .row([
                "quantization error".to_string(),
                num(quality.quantization_error, 5),
            ])
            .row([
                "topographic error".to_string(),
                num(quality.topographic_error, 5),
            ])
            .row(["training seconds".to_string(), num(run.train_seconds, 3)]);
        print!("{t}");
        progress.note(format!(
            "wrote {} ({} files)",
            out.root().display(),
            files.len() + 1
        ));
    }
    Ok(())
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

    #[test]
    fn schedules_scale_their_time_constant_to_the_run() {
        let s = ScheduleSpec::new("x", ScheduleArg::Exponential, 1.0, 0.0, 0.5).unwrap();
        assert_eq!(s.schedule(100), Schedule::exponential(1.0, 50.0));
        assert!(ScheduleSpec::new("x", ScheduleArg::Linear, 1.0, -1.0, 0.5).is_err());
        assert!(ScheduleSpec::new("x", ScheduleArg::Inverse, 1.0, 0.0, 0.0).is_err());
    }
}

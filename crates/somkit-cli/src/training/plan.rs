//! The validated plan of a training run. `commands/train.rs` builds it from the flags
//! (`TrainPlan::from_args`), taking them by value, so that nothing after it reads a raw
//! flag; the single-process and the distributed run read only the plan.

use anyhow::{bail, Context, Result};
use clap::ValueEnum;
use serde::Serialize;
use somkit::{Grid, Init, Schedule, TimeUnit, TrainConfig, Trainer, VectorDistance};

use crate::args::InputSpec;
use crate::output::OutDir;
use crate::training::Measure;

/// Every setting of a training run.
#[derive(Debug, Clone)]
pub struct TrainPlan {
    pub input: InputSpec,
    pub grid: Grid,
    /// The training settings without the schedules, whose time constants are fractions of
    /// a run whose length is known only once the data are loaded ([`TrainPlan::trainer`]).
    pub config: TrainConfig,
    pub lr: ScheduleSpec,
    pub sigma: ScheduleSpec,
    pub init: Init,
    pub distance: VectorDistance,
    /// `--image HxW`; see [`TrainPlan::image_shape`] for the default.
    pub image: Option<(usize, usize)>,
    pub out: OutDir,
    pub measure: Measure,
    pub pictures: bool,
    pub checkpoint_every: Option<usize>,
    pub resume: bool,
    /// `--memory-limit` in bytes; `None` for the default of [`crate::memory::limit`].
    pub memory_limit: Option<u128>,
    pub seed: u64,
    /// One JSON object on standard output instead of the table.
    pub json: bool,
    pub quiet: bool,
}

impl TrainPlan {
    /// The trainer for `samples` samples (the schedules' time constants need the run length).
    pub fn trainer(&self, samples: usize) -> Result<Trainer> {
        let total = match self.config.time_unit {
            TimeUnit::Iteration => self.config.epochs * samples,
            TimeUnit::Epoch => self.config.epochs,
        };
        self.with_schedules(total)
    }

    /// Checks everything that does not depend on the data, with a stand-in run length.
    pub fn check_without_data(&self) -> Result<()> {
        self.with_schedules(self.config.epochs.max(1)).map(drop)
    }

    fn with_schedules(&self, total: usize) -> Result<Trainer> {
        self.config
            .clone()
            .learning_rate(self.lr.schedule(total))
            .radius(self.sigma.schedule(total))
            .check(&self.grid)
            .context("bad training settings")
    }

    /// The shape of the codebook pictures for data of dimension `dim`: `--image`, or
    /// 28 × 28 for 784-dimensional data; refused when its pixels are not the dimension.
    pub fn image_shape(&self, dim: usize) -> Result<Option<(usize, usize)>> {
        let image = self.image.or((dim == 784).then_some((28, 28)));
        if let Some((h, w)) = image {
            if h * w != dim {
                bail!(
                    "--image {h}x{w} has {} pixels, but the data has dimension {dim}",
                    h * w
                );
            }
        }
        Ok(image)
    }
}

/// How a schedule changes over the run.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ScheduleShape {
    /// The start value throughout.
    Constant,
    /// From the start to the end value.
    Linear,
    /// start * exp(-t / tau).
    Exponential,
    /// start / (1 + t / tau).
    Inverse,
}

/// A schedule whose time constant is a fraction of a run not yet known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduleSpec {
    shape: ScheduleShape,
    start: f64,
    end: f64,
    tau_fraction: f64,
}

impl ScheduleSpec {
    /// Checks the values; `name` says which schedule in the messages.
    pub fn new(
        name: &str,
        shape: ScheduleShape,
        start: f64,
        end: f64,
        tau_fraction: f64,
    ) -> Result<Self> {
        if !(start.is_finite() && start > 0.0) {
            bail!("the {name} must start positive and finite, not {start}");
        }
        if shape == ScheduleShape::Linear && !(end.is_finite() && end >= 0.0) {
            bail!("the {name} must end non-negative and finite, not {end}");
        }
        if matches!(shape, ScheduleShape::Exponential | ScheduleShape::Inverse)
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
            ScheduleShape::Constant => Schedule::constant(self.start),
            ScheduleShape::Linear => Schedule::linear(self.start, self.end),
            ScheduleShape::Exponential => Schedule::exponential(self.start, tau),
            ScheduleShape::Inverse => Schedule::inverse(self.start, tau),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_scale_their_time_constant_to_the_run() {
        let s = ScheduleSpec::new("x", ScheduleShape::Exponential, 1.0, 0.0, 0.5).unwrap();
        assert_eq!(s.schedule(100), Schedule::exponential(1.0, 50.0));
        assert!(ScheduleSpec::new("x", ScheduleShape::Linear, 1.0, -1.0, 0.5).is_err());
        assert!(ScheduleSpec::new("x", ScheduleShape::Inverse, 1.0, 0.0, 0.0).is_err());
    }
}

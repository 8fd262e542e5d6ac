//! Training: online (sample by sample) and batch (Kohonen's batch map).
//!
//! A [`TrainConfig`] is built with defaults and setters, then checked against the grid
//! with [`TrainConfig::check`], which turns it into a [`Trainer`]; a bad parameter fails
//! there, before any work starts.
//!
//! ```
//! use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};
//! let data: Vec<f32> = (0..40).map(|i| (i % 10) as f32 / 10.0).collect();
//! let samples = Samples::new(&data, 2).unwrap();
//! let grid = Grid::rectangular(3, 3).unwrap();
//! let mut som = Som::initialised(grid, &samples, &Init::Pca, 0).unwrap();
//! let trainer = TrainConfig::batch(10)
//!     .radius(Schedule::linear(1.5, 0.5))
//!     .check(&grid)
//!     .unwrap();
//! let report = trainer.train(&mut som, &samples, &mut ()).unwrap();
//! assert_eq!(report.epochs_run, 10);
//! ```
//!
//! Every random choice comes from a generator seeded by (seed, epoch), so a run can be
//! resumed from any epoch ([`Trainer::train_epochs`]) and gives the same map whatever the
//! number of threads.

mod batch;
mod clearance;
mod online;
mod steps;
mod sums;

pub use sums::BatchSums;

use std::ops::ControlFlow;
use std::ops::Range;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::data::Samples;
use crate::error::{Result, SomError};
use crate::grid::Grid;
use crate::matches::BestMatches;
use crate::metrics::Quality;
use crate::neighbourhood::Neighbourhood;
use crate::schedule::Schedule;
use crate::som::Som;

/// Smallest σ used, so that a schedule reaching 0 never divides by zero.
const MIN_SIGMA: f64 = 1e-6;

/// Online or batch training.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// One sample at a time: w ← w + α(t)·h(d, σ(t))·(x − w).
    Online,
    /// Kohonen's batch map: each epoch every unit becomes the h-weighted mean of the data.
    Batch,
}

/// The order samples are presented in online training.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Order {
    /// Samples in their stored order, every epoch.
    Sequential,
    /// A new seeded random permutation every epoch.
    Shuffled,
}

/// What the schedules' time `t` counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TimeUnit {
    /// Sample presentations: T = epochs × samples (online training only).
    Iteration,
    /// Epochs: T = epochs.
    Epoch,
}

/// Which measurements to record after every epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Record {
    /// Quantization error, topographic error and the loss √Σᵢ‖xᵢ − w_bmu(i)‖².
    pub quality: bool,
    /// The distortion (energy) at the epoch's σ.
    pub distortion: bool,
}

/// Training parameters, before checking. See the module documentation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainConfig {
    /// Online or batch.
    pub mode: Mode,
    /// Number of passes over the data.
    pub epochs: usize,
    /// Learning rate α(t) (online only). Default: linear from 0.5 to 0.01.
    pub learning_rate: Schedule,
    /// Neighbourhood radius σ(t). Default: linear from half the larger grid side to 1.
    pub radius: Option<Schedule>,
    /// What t counts. Default: iterations online, epochs in batch.
    pub time_unit: TimeUnit,
    /// The neighbourhood function. Default: gaussian without cut-off.
    pub neighbourhood: Neighbourhood,
    /// Presentation order (online only). Default: shuffled.
    pub order: Order,
    /// Seed of every random choice.
    pub seed: u64,
    /// Per-epoch measurements.
    pub record: Record,
}

impl TrainConfig {
    /// Online training for `epochs` epochs with the defaults.
    pub fn online(epochs: usize) -> Self {
        TrainConfig {
            mode: Mode::Online,
            epochs,
            learning_rate: Schedule::linear(0.5, 0.01),
            radius: None,
            time_unit: TimeUnit::Iteration,
            neighbourhood: Neighbourhood::default(),
            order: Order::Shuffled,
            seed: 0,
            record: Record::default(),
        }
    }

    /// Batch training for `epochs` epochs with the defaults.
    pub fn batch(epochs: usize) -> Self {
        TrainConfig {
            mode: Mode::Batch,
            time_unit: TimeUnit::Epoch,
            ..Self::online(epochs)
        }
    }

    /// Sets the learning-rate schedule.
    pub fn learning_rate(mut self, schedule: Schedule) -> Self {
        self.learning_rate = schedule;
        self
    }

    /// Sets the radius schedule.
    pub fn radius(mut self, schedule: Schedule) -> Self {
        self.radius = Some(schedule);
        self
    }

    /// Sets what the schedules' time counts.
    pub fn time_unit(mut self, unit: TimeUnit) -> Self {
        self.time_unit = unit;
        self
    }

    /// Sets the neighbourhood function.
    pub fn neighbourhood(mut self, neighbourhood: Neighbourhood) -> Self {
        self.neighbourhood = neighbourhood;
        self
    }

    /// Sets the presentation order.
    pub fn order(mut self, order: Order) -> Self {
        self.order = order;
        self
    }

    /// Sets the seed.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Sets the per-epoch measurements.
    pub fn record(mut self, record: Record) -> Self {
        self.record = record;
        self
    }

    /// Checks every parameter for `grid` and fills in the grid-dependent defaults.
    pub fn check(&self, grid: &Grid) -> Result<Trainer> {
        if self.epochs == 0 {
            return Err(SomError::param("epochs", 0, "must be at least 1"));
        }
        if self.mode == Mode::Batch && self.time_unit == TimeUnit::Iteration {
            return Err(SomError::param(
                "time unit",
                "iteration",
                "batch training counts time in epochs",
            ));
        }
        if self.mode == Mode::Online {
            self.learning_rate.check("learning rate")?;
        }
        let radius = self.radius.unwrap_or_else(|| {
            let half = grid.rows().max(grid.cols()) as f64 / 2.0;
            Schedule::linear(half.max(1.0), 1.0f64.min(half.max(0.5)))
        });
        radius.check("radius (sigma)")?;
        Ok(Trainer {
            config: TrainConfig {
                radius: Some(radius),
                ..self.clone()
            },
            grid: *grid,
        })
    }
}

impl Som {
    /// Fails with [`SomError::Diverged`] when a weight is no longer finite or has left
    /// [`crate::data::max_magnitude`]: the codebook must stay where squared distances are
    /// finite.
    fn check_finite(&self, epoch: usize) -> Result<()> {
        let bound = crate::data::max_magnitude(self.dim());
        match self
            .codebook()
            .iter()
            .position(|w| w.is_nan() || w.abs() > bound)
        {
            None => Ok(()),
            Some(pos) => Err(SomError::Diverged {
                epoch,
                unit: pos / self.dim(),
                value: self.codebook()[pos],
                bound,
                dim: self.dim(),
            }),
        }
    }
}

/// A checked training configuration, ready to train maps on its grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Trainer {
    config: TrainConfig,
    grid: Grid,
}

/// Measurements after one epoch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpochReport {
    /// The epoch just finished, counted from 1.
    pub epoch: usize,
    /// Total epochs of the run.
    pub epochs: usize,
    /// Learning rate at the end of the epoch (online).
    pub learning_rate: f64,
    /// Radius σ at the end of the epoch.
    pub sigma: f64,
    /// Quality, when recorded.
    pub quality: Option<Quality>,
    /// Distortion at this epoch's σ, when recorded.
    pub distortion: Option<f64>,
}

/// What a training run did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainReport {
    /// Epochs completed by this call.
    pub epochs_run: usize,
    /// One entry per completed epoch.
    pub history: Vec<EpochReport>,
    /// Whether the observer stopped the run early.
    pub stopped: bool,
}

/// Watches training: progress within epochs and a report after each. Return
/// `ControlFlow::Break(())` from [`Observer::on_epoch`] to stop after that epoch.
pub trait Observer {
    /// `done` of `total` sample presentations of this call are complete.
    fn on_progress(&mut self, _done: u64, _total: u64) {}
    /// An epoch has finished.
    fn on_epoch(&mut self, _report: &EpochReport) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

/// The unit observer watches nothing.
impl Observer for () {}

impl Trainer {
    /// The checked configuration.
    pub fn config(&self) -> &TrainConfig {
        &self.config
    }

    /// Trains `som` on `data` for every epoch of the configuration.
    pub fn train(
        &self,
        som: &mut Som,
        data: &Samples,
        observer: &mut dyn Observer,
    ) -> Result<TrainReport> {
        self.train_epochs(som, data, 0..self.config.epochs, observer)
    }

    /// Trains epochs `range` (0-based) of the configured run only: running `0..k` and
    /// then `k..epochs` gives the same map as one full run.
    pub fn train_epochs(
        &self,
        som: &mut Som,
        data: &Samples,
        range: Range<usize>,
        observer: &mut dyn Observer,
    ) -> Result<TrainReport> {
        self.run_epochs(som, data, range, observer, None)
    }

    /// [`Trainer::train_epochs`] when the best matches of `data` on `som` as it is now are
    /// already known, for example from a measurement after the previous epoch: a batch
    /// epoch starts from them instead of searching again (online epochs do not need them).
    /// The map is the same as from [`Trainer::train_epochs`]; matches that are not `som`'s
    /// on `data` are refused.
    ///
    /// ```
    /// use somkit::{Grid, Init, Samples, Schedule, Som, TrainConfig};
    /// let x: Vec<f32> = (0..40).map(|i| (i % 9) as f32).collect();
    /// let data = Samples::new(&x, 2)?;
    /// let grid = Grid::rectangular(2, 3)?;
    /// let trainer = TrainConfig::batch(3).radius(Schedule::linear(1.5, 0.5)).check(&grid)?;
    /// let mut som = Som::initialised(grid, &data, &Init::Pca, 1)?;
    /// let mut plain = som.clone();
    /// for epoch in 0..3 {
    ///     // Measure the map, then train the next epoch from the same search.
    ///     let matches = som.best_matches(&data)?;
    ///     let _quality = som.quality_from(&data, &matches)?;
    ///     trainer.train_epochs_matched(&mut som, &data, epoch..epoch + 1, &mut (), matches)?;
    /// }
    /// trainer.train(&mut plain, &data, &mut ())?;
    /// assert_eq!(som.codebook(), plain.codebook());
    /// # Ok::<(), somkit::SomError>(())
    /// ```
    pub fn train_epochs_matched(
        &self,
        som: &mut Som,
        data: &Samples,
        range: Range<usize>,
        observer: &mut dyn Observer,
        matches: BestMatches,
    ) -> Result<TrainReport> {
        som.check_matches(data, &matches)?;
        self.run_epochs(som, data, range, observer, Some(matches))
    }

    /// Trains epochs `range`; `known` holds the checked best matches of the current map, if
    /// any. A batch epoch uses them, and the search of a recorded quality feeds the next.
    fn run_epochs(
        &self,
        som: &mut Som,
        data: &Samples,
        range: Range<usize>,
        observer: &mut dyn Observer,
        mut known: Option<BestMatches>,
    ) -> Result<TrainReport> {
        som.check_dim(data)?;
        if *som.grid() != self.grid {
            return Err(SomError::param(
                "grid",
                format!("{:?}", som.grid()),
                "the map's grid differs from the one the trainer was checked for",
            ));
        }
        if range.end > self.config.epochs {
            return Err(SomError::param(
                "epoch range",
                format!("{range:?}"),
                "ends after the configured number of epochs",
            ));
        }
        let mut report = TrainReport {
            epochs_run: 0,
            history: Vec::new(),
            stopped: false,
        };
        let per_epoch = match self.config.mode {
            Mode::Online => data.len() as u64,
            Mode::Batch => data.len() as u64,
        };
        let total = per_epoch * range.len() as u64;
        let first = range.start;
        for epoch in range {
            let done_before = per_epoch * (epoch - first) as u64;
            let (lr, sigma) = match self.config.mode {
                Mode::Online => online::epoch(self, som, data, epoch, &mut |done| {
                    observer.on_progress(done_before + done, total)
                }),
                Mode::Batch => {
                    let sigma = self.sigma(epoch, data.len());
                    let nbh = &self.config.neighbourhood;
                    batch::epoch(som, data, nbh, sigma, known.take().as_ref());
                    observer.on_progress(done_before + per_epoch, total);
                    (0.0, sigma)
                }
            };
            som.check_finite(epoch + 1)?;
            let rec = self.config.record;
            let matches = if rec.quality || rec.distortion {
                Some(som.best_matches(data)?)
            } else {
                None
            };
            let entry = EpochReport {
                epoch: epoch + 1,
                epochs: self.config.epochs,
                learning_rate: lr,
                sigma,
                quality: match (&matches, rec.quality) {
                    (Some(m), true) => Some(som.quality_from(data, m)?),
                    _ => None,
                },
                distortion: match (&matches, rec.distortion) {
                    (Some(m), true) => {
                        Some(som.distortion_from(data, m, &self.config.neighbourhood, sigma)?)
                    }
                    _ => None,
                },
            };
            known = matches;
            report.epochs_run += 1;
            report.history.push(entry);
            if observer.on_epoch(&entry).is_break() {
                report.stopped = true;
                break;
            }
        }
        Ok(report)
    }

    /// Online training over an explicit sequence of sample indices (MiniSom's `train`):
    /// sample `presentations[s]` is presented at step `s`. With the iteration time unit the
    /// schedules run over t = s of T = `presentations.len()`; with the epoch unit over
    /// t = s / N of T = ⌈len / N⌉. The configured order and epoch count are not used.
    ///
    /// ```
    /// use somkit::{Grid, Init, Samples, Som, TrainConfig};
    /// let x = [0.0f32, 1.0, 0.5];
    /// let data = Samples::new(&x, 1).unwrap();
    /// let grid = Grid::line(3).unwrap();
    /// let mut som = Som::initialised(grid, &data, &Init::Constant(0.5), 0).unwrap();
    /// let trainer = TrainConfig::online(1).check(&grid).unwrap();
    /// trainer.train_presentations(&mut som, &data, &[0, 1, 2, 0, 1], &mut ()).unwrap();
    /// ```
    pub fn train_presentations(
        &self,
        som: &mut Som,
        data: &Samples,
        presentations: &[usize],
        observer: &mut dyn Observer,
    ) -> Result<TrainReport> {
        som.check_dim(data)?;
        if self.config.mode != Mode::Online {
            return Err(SomError::param(
                "mode",
                "batch",
                "presentations are for online training",
            ));
        }
        if let Some(&bad) = presentations.iter().find(|&&i| i >= data.len()) {
            return Err(SomError::param(
                "presentation index",
                bad,
                "must be below the number of samples",
            ));
        }
        let n = data.len();
        let len = presentations.len();
        let total = len as u64;
        let time = |step: usize| match self.config.time_unit {
            TimeUnit::Iteration => (step, len),
            TimeUnit::Epoch => (step / n, len.div_ceil(n)),
        };
        let (lr, sigma) = online::present(self, som, data, presentations, &time, &mut |done| {
            observer.on_progress(done, total)
        });
        som.check_finite(1)?;
        let entry = EpochReport {
            epoch: 1,
            epochs: 1,
            learning_rate: lr,
            sigma,
            quality: None,
            distortion: None,
        };
        let _ = observer.on_epoch(&entry);
        Ok(TrainReport {
            epochs_run: 1,
            history: vec![entry],
            stopped: false,
        })
    }

    /// Applies one batch epoch (0-based `epoch`, which sets σ) from precomputed sums: the
    /// map becomes the neighbourhood-weighted means of `sums`. Equal to
    /// [`Trainer::train_epochs`] over `epoch..epoch + 1` when `sums` are those of all the
    /// data; see [`BatchSums`] for combining sums of slices.
    pub fn apply_batch_sums(&self, som: &mut Som, sums: &BatchSums, epoch: usize) -> Result<f64> {
        if self.config.mode != Mode::Batch {
            return Err(SomError::param(
                "mode",
                "online",
                "batch sums are applied by a batch trainer",
            ));
        }
        if sums.units() != som.units() || sums.dim() != som.dim() {
            return Err(SomError::DimensionMismatch {
                what: "batch sums",
                expected: som.units() * som.dim(),
                found: sums.units() * sums.dim(),
            });
        }
        let sigma = self.sigma(epoch, 1);
        batch::apply(som, &sums.compact(), &self.config.neighbourhood, sigma);
        som.check_finite(epoch + 1)?;
        Ok(sigma)
    }

    /// Total schedule time and the time of `step` within `epoch`.
    fn time(&self, epoch: usize, step: usize, samples: usize) -> (usize, usize) {
        match self.config.time_unit {
            TimeUnit::Iteration => (epoch * samples + step, self.config.epochs * samples),
            TimeUnit::Epoch => (epoch, self.config.epochs),
        }
    }

    fn sigma(&self, epoch: usize, samples: usize) -> f64 {
        let (t, total) = self.time(epoch, 0, samples);
        self.radius().value(t, total).max(MIN_SIGMA)
    }

    fn radius(&self) -> &Schedule {
        self.config
            .radius
            .as_ref()
            .expect("check() fills in the radius")
    }

    /// The generator of one epoch's random choices.
    fn epoch_rng(&self, epoch: usize) -> ChaCha8Rng {
        let mut rng = ChaCha8Rng::seed_from_u64(self.config.seed);
        rng.set_stream(epoch as u64);
        rng
    }
}

#[cfg(test)]
mod tests;

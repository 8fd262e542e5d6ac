//! Running a trainer epoch by epoch: the training time alone, a quality record after
//! every epoch, and a hook for snapshots.
//!
//! The library resumes a run at any epoch with the same result as one call
//! ([`somkit::Trainer::train_epochs`]), so training one epoch per call lets the quality be
//! measured between epochs without counting it as training time, a run to be checkpointed
//! and resumed between epochs, and SIGINT/SIGTERM to stop it after an epoch.

use std::time::Instant;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use somkit::{BestMatches, Samples, Som, Trainer};

use crate::interrupt::Signal;
use crate::progress::{Bar, TrainProgress};

/// The map's state after one epoch (epoch 0 is the initial map).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpochRecord {
    /// Epochs completed.
    pub epoch: usize,
    /// Learning rate at the end of the epoch (online training; 0 in batch).
    pub learning_rate: f64,
    /// Neighbourhood radius σ at the end of the epoch.
    pub sigma: f64,
    /// Mean distance of a sample to its best-matching unit.
    pub quantization_error: f64,
    /// Share of samples whose two best units are not grid neighbours.
    pub topographic_error: f64,
    /// The report's loss √Σ‖x − w_bmu‖².
    pub loss: f64,
}

/// What a measured run did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeasuredRun {
    /// Epoch 0 (the initial map) and every epoch after it, when recorded.
    pub history: Vec<EpochRecord>,
    /// Seconds spent training, without the measurements.
    pub train_seconds: f64,
}

/// When to measure the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// After every epoch (and before the first).
    EveryEpoch,
    /// Only before the first and after the last epoch.
    Ends,
}

/// Where a run starts: from scratch, or from a checkpoint's epoch and history.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Start {
    /// Epochs already trained.
    pub epoch: usize,
    /// The records of those epochs (empty from scratch: epoch 0 is then measured).
    pub history: Vec<EpochRecord>,
    /// Seconds those epochs took.
    pub train_seconds: f64,
}

/// The run after an epoch, as the after-epoch hook of [`train_from`] sees it.
#[derive(Debug)]
pub struct EpochState<'a> {
    /// Epochs completed (from 1).
    pub epoch: usize,
    /// Epochs of the whole run.
    pub epochs: usize,
    pub som: &'a Som,
    /// Every record so far.
    pub history: &'a [EpochRecord],
    /// Training seconds so far.
    pub train_seconds: f64,
    /// Whether a signal asked the run to stop after this epoch.
    pub stopping: bool,
}

/// Trains `som` with `trainer` one epoch at a time, measuring it as asked and calling
/// `after_epoch(epoch, som)` after every epoch (epoch counted from 1). The bar counts
/// sample presentations over the whole run.
pub fn train_measured(
    trainer: &Trainer,
    som: &mut Som,
    samples: &Samples,
    measure: Measure,
    bar: &mut Bar,
    mut after_epoch: impl FnMut(usize, &Som) -> Result<()>,
) -> Result<MeasuredRun> {
    let (run, _) = train_from(trainer, som, samples, measure, bar, Start::default(), |s| {
        after_epoch(s.epoch, s.som)
    })?;
    Ok(run)
}

/// Trains epochs `start.epoch..` of the run, as [`train_measured`], and calls
/// `after_epoch` with the run's state after every epoch. When SIGINT or SIGTERM asked the
/// run to stop ([`crate::interrupt::requested`], checked by the observer after every epoch)
/// and epochs remain, it stops after the hook and returns the signal with what was done.
pub fn train_from(
    trainer: &Trainer,
    som: &mut Som,
    samples: &Samples,
    measure: Measure,
    bar: &mut Bar,
    start: Start,
    mut after_epoch: impl FnMut(&EpochState<'_>) -> Result<()>,
) -> Result<(MeasuredRun, Option<Signal>)> {
    let epochs = trainer.config().epochs;
    let per_epoch = samples.len() as u64;
    bar.set_total(per_epoch * epochs as u64);
    bar.set(per_epoch * start.epoch as u64);
    let radius = trainer
        .config()
        .radius
        .expect("a checked trainer has a radius");
    let lr0 = match trainer.config().mode {
        somkit::Mode::Online => trainer.config().learning_rate.start(),
        somkit::Mode::Batch => 0.0,
    };
    let batch = trainer.config().mode == somkit::Mode::Batch;
    let mut history = start.history;
    // A measurement's search is the next batch epoch's: it is handed on, not redone.
    let mut known = None;
    let mut seconds = start.train_seconds;
    if history.is_empty() {
        let (first, searched) = record(som, samples, 0, lr0, radius.start())?;
        history.push(first);
        if batch {
            // The search is the first epoch's: its time is training time.
            seconds += searched.seconds;
            known = Some(searched.matches);
        }
    }
    for epoch in start.epoch..epochs {
        let clock = Instant::now();
        let report = {
            let mut observer = TrainProgress::new(bar, per_epoch * epoch as u64);
            let range = epoch..epoch + 1;
            match known.take() {
                Some(m) => trainer.train_epochs_matched(som, samples, range, &mut observer, m),
                None => trainer.train_epochs(som, samples, range, &mut observer),
            }
            .context("training failed")?
        };
        seconds += clock.elapsed().as_secs_f64();
        let last = report.history.last().expect("one epoch was trained");
        if measure == Measure::EveryEpoch || epoch + 1 == epochs {
            let (entry, searched) =
                record(som, samples, epoch + 1, last.learning_rate, last.sigma)?;
            history.push(entry);
            if batch && epoch + 1 < epochs {
                seconds += searched.seconds;
                known = Some(searched.matches);
            }
        }
        let stopping = report.stopped && epoch + 1 < epochs;
        after_epoch(&EpochState {
            epoch: epoch + 1,
            epochs,
            som,
            history: &history,
            train_seconds: seconds,
            stopping,
        })?;
        if stopping {
            let signal = crate::interrupt::requested().unwrap_or(Signal::INT);
            let run = MeasuredRun {
                history,
                train_seconds: seconds,
            };
            return Ok((run, Some(signal)));
        }
    }
    Ok((
        MeasuredRun {
            history,
            train_seconds: seconds,
        },
        None,
    ))
}

/// The best matches a record was measured from, and the seconds their search took.
struct Searched {
    matches: BestMatches,
    seconds: f64,
}

/// The map's record after `epoch`, and the search it was measured from.
fn record(
    som: &Som,
    samples: &Samples,
    epoch: usize,
    lr: f64,
    sigma: f64,
) -> Result<(EpochRecord, Searched)> {
    let clock = Instant::now();
    let matches = som
        .best_matches(samples)
        .context("cannot measure the map")?;
    let seconds = clock.elapsed().as_secs_f64();
    let q = som
        .quality_from(samples, &matches)
        .context("cannot measure the map")?;
    let entry = EpochRecord {
        epoch,
        learning_rate: lr,
        sigma,
        quantization_error: q.quantization_error,
        topographic_error: q.topographic_error,
        loss: q.loss,
    };
    Ok((entry, Searched { matches, seconds }))
}

//! Running a trainer epoch by epoch: the training time alone, a quality record after
//! every epoch, and a hook for snapshots.
//!
//! The library resumes a run at any epoch with the same result as one call
//! ([`somkit::Trainer::train_epochs`]), so training one epoch per call lets the quality be
//! measured between epochs without counting it as training time.

use std::time::Instant;

use anyhow::{Context, Result};
use serde::Serialize;
use somkit::{Samples, Som, Trainer};

use crate::progress::{Bar, TrainProgress};

/// The map's state after one epoch (epoch 0 is the initial map).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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
    let epochs = trainer.config().epochs;
    let per_epoch = samples.len() as u64;
    bar.set_total(per_epoch * epochs as u64);
    let radius = trainer
        .config()
        .radius
        .expect("a checked trainer has a radius");
    let lr0 = match trainer.config().mode {
        somkit::Mode::Online => trainer.config().learning_rate.start(),
        somkit::Mode::Batch => 0.0,
    };
    let mut history = vec![record(som, samples, 0, lr0, radius.start())?];
    let mut seconds = 0.0;
    for epoch in 0..epochs {
        let start = Instant::now();
        let report = {
            let mut observer = TrainProgress::new(bar, per_epoch * epoch as u64);
            trainer
                .train_epochs(som, samples, epoch..epoch + 1, &mut observer)
                .context("training failed")?
        };
        seconds += start.elapsed().as_secs_f64();
        let last = report.history.last().expect("one epoch was trained");
        if measure == Measure::EveryEpoch || epoch + 1 == epochs {
            history.push(record(
                som,
                samples,
                epoch + 1,
                last.learning_rate,
                last.sigma,
            )?);
        }
        after_epoch(epoch + 1, som)?;
    }
    Ok(MeasuredRun {
        history,
        train_seconds: seconds,
    })
}

fn record(som: &Som, samples: &Samples, epoch: usize, lr: f64, sigma: f64) -> Result<EpochRecord> {
    let q = som.quality(samples).context("cannot measure the map")?;
    Ok(EpochRecord {
        epoch,
        learning_rate: lr,
        sigma,
        quantization_error: q.quantization_error,
        topographic_error: q.topographic_error,
        loss: q.loss,
    })
}

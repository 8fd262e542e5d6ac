//! The distributed batch epochs and the distributed quality measurements.

use std::time::Instant;

use anyhow::{Context, Result};
use serde::Serialize;
use somkit::{Grid, Quality, Samples, Som, Trainer, VectorDistance};

use super::comm::Comm;
use crate::progress::Bar;
use crate::training::{EpochRecord, Measure, MeasuredRun};

/// Where the training time went, in seconds summed over the epochs (rank 0's clock).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct EpochSeconds {
    /// Best-matching units and per-unit sums of this rank's slice.
    pub sums: f64,
    /// Adding the ranks' sums on rank 0 (communication and waiting for the slowest rank).
    pub combine: f64,
    /// The update on rank 0 and the broadcast of the new codebook.
    pub update: f64,
}

/// What every rank needs to train.
pub struct Run<'a> {
    pub comm: &'a Comm,
    /// The checked trainer (the same on every rank).
    pub trainer: &'a Trainer,
    /// This rank's slice.
    pub samples: &'a Samples<'a>,
    /// Rows of all slices together.
    pub rows: usize,
    /// Whether the counts are kept per component (some rank has missing values).
    pub per_component: bool,
    /// When to measure the map.
    pub measure: Measure,
}

impl Run<'_> {
    /// Trains `som` for every epoch of the trainer; rank 0 gets the measurements and
    /// timings, the others empty ones. Every rank ends with the same codebook.
    pub fn train(&self, som: &mut Som, bar: &mut Bar) -> Result<(MeasuredRun, EpochSeconds)> {
        let epochs = self.trainer.config().epochs;
        let rows = self.rows as u64;
        bar.set_total(rows * epochs as u64);
        let radius = self
            .trainer
            .config()
            .radius
            .expect("a checked trainer has a radius");
        let mut history = Vec::new();
        if let Some(q) = self.quality(som)? {
            history.push(record(0, radius.start(), q));
        }
        let mut seconds = EpochSeconds::default();
        for epoch in 0..epochs {
            let started = Instant::now();
            let mut sums = som.batch_sums(self.samples).context("training failed")?;
            if self.per_component {
                sums = sums.into_per_component();
            }
            let summed = Instant::now();
            let total = self.comm.merge_sums(sums)?;
            let merged = Instant::now();
            let (grid, dim, distance) = (*som.grid(), som.dim(), som.distance());
            let mut sigma = 0.0;
            let update = match total {
                Some(total) => self
                    .trainer
                    .apply_batch_sums(som, &total, epoch)
                    .map(|s| {
                        sigma = s;
                        som.codebook().to_vec()
                    })
                    .context("training failed"),
                None => Ok(Vec::new()),
            };
            // A failed update on rank 0 stops every rank here, cleanly.
            let codebook = self
                .comm
                .root_result(update, grid.len() * dim, "update the map")?;
            if !self.comm.is_root() {
                *som = rebuilt(grid, dim, codebook, distance)?;
            }
            let done = Instant::now();
            seconds.sums += (summed - started).as_secs_f64();
            seconds.combine += (merged - summed).as_secs_f64();
            seconds.update += (done - merged).as_secs_f64();
            bar.epoch(epoch + 1, epochs);
            bar.set(rows * (epoch + 1) as u64);
            if self.measure == Measure::EveryEpoch || epoch + 1 == epochs {
                if let Some(q) = self.quality(som)? {
                    history.push(record(epoch + 1, sigma, q));
                }
            }
        }
        let train_seconds = seconds.sums + seconds.combine + seconds.update;
        Ok((
            MeasuredRun {
                history,
                train_seconds,
            },
            seconds,
        ))
    }

    /// The map's quality on all the data, on rank 0 (`None` elsewhere): each rank measures
    /// its slice and the sums are added in the tree's order.
    pub fn quality(&self, som: &Som) -> Result<Option<Quality>> {
        let q = som
            .quality(self.samples)
            .context("cannot measure the map")?;
        let n = self.samples.len() as f64;
        let local = vec![
            q.quantization_error * n,
            (q.topographic_error * n).round(),
            q.loss * q.loss,
        ];
        let rows = self.rows as f64;
        Ok(self.comm.sum_f64(local).map(|t| Quality {
            quantization_error: t[0] / rows,
            topographic_error: t[1] / rows,
            loss: t[2].sqrt(),
            topology: None,
        }))
    }
}

fn record(epoch: usize, sigma: f64, q: Quality) -> EpochRecord {
    EpochRecord {
        epoch,
        learning_rate: 0.0,
        sigma,
        quantization_error: q.quantization_error,
        topographic_error: q.topographic_error,
        loss: q.loss,
    }
}

/// A map holding a broadcast codebook.
pub fn rebuilt(
    grid: Grid,
    dim: usize,
    codebook: Vec<f32>,
    distance: VectorDistance,
) -> Result<Som> {
    Ok(Som::new(grid, dim, codebook)
        .context("bad codebook received")?
        .with_distance(distance))
}

//! The MNIST experiment on the bundled 10,000 digits, as the course report ran it:
//!
//! - Figure 4.5: the feature map, each unit's codebook vector drawn as a 28 × 28 image.
//! - Figure 4.6: the loss √Σ‖x − w_bmu‖² per epoch for a constant (0.3), a linear
//!   (1 − t/T) and an exponential (e^(−t/T)) learning rate.
//! - Classification of the held-out digits by the majority label of their best-matching
//!   unit, for each run, and for a larger batch-trained map.
//!
//! Used by `somkit digits` and `somkit reproduce`.

use std::time::Instant;

use anyhow::Result;
use rayon::prelude::*;
use serde::{Serialize, Serializer};
use somkit::{Grid, Init, Order, Samples, Schedule, Som, TimeUnit, TrainConfig, Trainer};
use somkit_viz::{draw_curves, CurveOptions, Series};

use crate::datasets::DataDir;
use crate::experiments::classification::accuracy;
use crate::output::OutDir;
use crate::pictures::{hit_map, mosaic, u_matrix};
use crate::progress::Progress;
use crate::training::{train_measured, Measure};

/// The sizes of the experiment.
#[derive(Debug, Clone, Serialize)]
pub struct DigitsPlan {
    /// Training digits.
    pub train: usize,
    /// Held-out digits.
    pub test: usize,
    /// Side of the learning-rate runs' map.
    pub side: usize,
    /// Epochs of each learning-rate run.
    pub epochs: usize,
    pub batch_side: usize,
    pub batch_epochs: usize,
    pub seed: u64,
}

impl DigitsPlan {
    /// The full or the quick setting.
    pub fn new(quick: bool, epochs: Option<usize>, side: usize, seed: u64) -> Result<Self> {
        let epochs = epochs.unwrap_or(if quick { 3 } else { 100 });
        anyhow::ensure!(epochs >= 1, "--epochs must be at least 1");
        anyhow::ensure!(side >= 2, "--side must be at least 2");
        Ok(DigitsPlan {
            train: if quick { 1_000 } else { 8_000 },
            test: if quick { 500 } else { 2_000 },
            side,
            epochs,
            batch_side: if quick { 10 } else { 20 },
            batch_epochs: if quick { 5 } else { 20 },
            seed,
        })
    }
}

/// One training run.
#[derive(Debug, Clone, Serialize)]
pub struct DigitsRun {
    pub name: String,
    /// The learning-rate formula.
    pub schedule: String,
    /// Loss per epoch (epoch 0 first), pixels in [0, 1].
    pub loss: Vec<f64>,
    /// Loss decrease from epoch 0 to the end.
    pub loss_decrease: f64,
    /// Final quantization error on the training digits.
    pub quantization_error: f64,
    /// Final topographic error on the training digits.
    pub topographic_error: f64,
    /// Accuracy on the held-out digits.
    pub test_accuracy: f64,
    /// Seconds of training alone.
    pub train_seconds: f64,
}

/// Everything the experiment measured and drew.
#[derive(Debug, Clone, Serialize)]
pub struct DigitsResult {
    pub plan: DigitsPlan,
    /// The learning-rate runs, then the batch map.
    pub runs: Vec<DigitsRun>,
    /// Seconds the whole experiment took.
    pub seconds: f64,
    pub files: DigitsFigures,
}

/// The pictures, by figure; written to JSON as (figure, file) pairs.
#[derive(Debug, Clone, Default)]
pub struct DigitsFigures {
    /// Figure 4.5: the exponential run's codebook as images.
    pub feature_map: String,
    /// The U-matrix of that map.
    pub u_matrix: String,
    /// Figure 4.6: the loss curves.
    pub loss: String,
    /// The batch map's codebook as images.
    pub batch_map: String,
    /// The batch map's hit counts.
    pub batch_hits: String,
}

impl DigitsFigures {
    /// (figure, file) in the order they are listed.
    pub fn captioned(&self) -> [(&'static str, &str); 5] {
        [
            ("Figure 4.5", &self.feature_map),
            ("Figure 4.5 (U-matrix)", &self.u_matrix),
            ("Figure 4.6", &self.loss),
            ("Batch map", &self.batch_map),
            ("Batch map (hits)", &self.batch_hits),
        ]
    }
}

impl Serialize for DigitsFigures {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.captioned())
    }
}

/// The training and held-out digits with their labels.
struct Split<'a> {
    train: Samples<'a>,
    test: Samples<'a>,
    train_labels: &'a [String],
    test_labels: &'a [String],
}

/// Runs the experiment into `out`: the three learning-rate runs and their pictures, then
/// the batch map.
pub fn experiment(
    plan: &DigitsPlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<DigitsResult> {
    let start = Instant::now();
    let mnist = data.mnist(Some((plan.train, plan.test)))?;
    let split = Split {
        train: Samples::new(mnist.train.values(), mnist.train.dim())?,
        test: Samples::new(mnist.test.values(), mnist.test.dim())?,
        train_labels: mnist.train.labels().expect("MNIST has labels"),
        test_labels: mnist.test.labels().expect("MNIST has labels"),
    };
    let mut files = DigitsFigures::default();
    // The four trainings are independent: they run at the same time.
    let (online, batch) = rayon::join(
        || learning_rates(plan, &split, progress),
        || batch_map(plan, &split, progress),
    );
    let online = online?;
    let (batch, batch_som) = batch?;
    draw_learning_rates(plan, &online, out, &mut files)?;
    draw_batch_map(plan, &batch_som, &split, out, &mut files)?;
    let mut runs: Vec<DigitsRun> = online.into_iter().map(|o| o.run).collect();
    runs.push(batch);
    Ok(DigitsResult {
        plan: plan.clone(),
        runs,
        seconds: start.elapsed().as_secs_f64(),
        files,
    })
}

/// One online run of Figures 4.5 and 4.6, with its loss curve and its map.
struct OnlineRun {
    run: DigitsRun,
    series: Series,
    som: Som,
}

/// Figures 4.5 and 4.6: online runs with a constant, a linear and an exponential learning
/// rate, at the same time.
fn learning_rates(plan: &DigitsPlan, split: &Split, progress: &Progress) -> Result<Vec<OnlineRun>> {
    let grid = Grid::rectangular(plan.side, plan.side)?;
    let schedules = [
        ("constant", "0.3", Schedule::constant(0.3)),
        ("linear", "1 − t/T", Schedule::linear(1.0, 0.0)),
        (
            "exponential",
            "e^(−t/T)",
            Schedule::exponential(1.0, (plan.epochs * split.train.len()) as f64),
        ),
    ];
    schedules
        .into_par_iter()
        .map(|(name, formula, lr)| {
            let mut som = Som::initialised(grid, &split.train, &Init::Samples, plan.seed)?;
            let trainer = TrainConfig::online(plan.epochs)
                .learning_rate(lr)
                .radius(Schedule::linear(plan.side as f64 / 2.0, 0.5))
                .time_unit(TimeUnit::Iteration)
                .order(Order::Shuffled)
                .seed(plan.seed)
                .check(&grid)?;
            let label = format!("digits, {name} rate");
            let run = measured_run(&trainer, &mut som, split, progress, &label)?;
            let series = Series {
                name: format!("{name}: {formula}"),
                points: run
                    .loss
                    .iter()
                    .enumerate()
                    .map(|(e, &l)| (e as f64, l))
                    .collect(),
            };
            let run = DigitsRun {
                name: format!("{0} x {0} online, {name}", plan.side),
                schedule: formula.into(),
                ..run
            };
            Ok(OnlineRun { run, series, som })
        })
        .collect()
}

/// The loss curves of the three runs, and the exponential run's map as the feature map.
fn draw_learning_rates(
    plan: &DigitsPlan,
    online: &[OnlineRun],
    out: &OutDir,
    files: &mut DigitsFigures,
) -> Result<()> {
    let series: Vec<Series> = online.iter().map(|o| o.series.clone()).collect();
    let exponential = &online.last().expect("three runs").som;
    draw_feature_map(plan, exponential, &series, out, files)
}

fn draw_feature_map(
    plan: &DigitsPlan,
    som: &Som,
    series: &[Series],
    out: &OutDir,
    files: &mut DigitsFigures,
) -> Result<()> {
    let title = format!("Feature map after {} epochs", plan.epochs);
    files.feature_map = mosaic(out, "fig4_5_feature_map", som, (28, 28), &title)?;
    files.u_matrix = u_matrix(out, "fig4_5_u_matrix", som, "U-matrix of the feature map")?;
    files.loss = out.picture("fig4_6_loss", |p| {
        draw_curves(
            p,
            series,
            &CurveOptions {
                title: "Loss per epoch by learning-rate schedule".into(),
                x_label: "epoch".into(),
                y_label: "loss √Σ‖x − w_bmu‖²".into(),
                ..CurveOptions::default()
            },
        )
    })?;
    Ok(())
}

/// Beyond the report: a larger batch map from a PCA start.
fn batch_map(plan: &DigitsPlan, split: &Split, progress: &Progress) -> Result<(DigitsRun, Som)> {
    let bs = plan.batch_side;
    let grid = Grid::rectangular(bs, bs)?;
    let mut som = Som::initialised(grid, &split.train, &Init::Pca, plan.seed)?;
    let trainer = TrainConfig::batch(plan.batch_epochs)
        .radius(Schedule::linear(bs as f64 / 2.0, 0.75))
        .check(&grid)?;
    let run = measured_run(&trainer, &mut som, split, progress, "digits, batch map")?;
    let run = DigitsRun {
        name: format!("{bs} x {bs} batch, PCA start"),
        schedule: "batch (no rate)".into(),
        ..run
    };
    Ok((run, som))
}

fn draw_batch_map(
    plan: &DigitsPlan,
    som: &Som,
    split: &Split,
    out: &OutDir,
    files: &mut DigitsFigures,
) -> Result<()> {
    let bs = plan.batch_side;
    let title = format!("{bs} x {bs} batch map");
    files.batch_map = mosaic(out, "batch_feature_map", som, (28, 28), &title)?;
    files.batch_hits = hit_map(
        out,
        "batch_hit_map",
        som,
        &split.train,
        "Training digits per unit",
    )?;
    Ok(())
}

/// Trains `som` measuring every epoch, votes the training labels and classifies the
/// held-out digits; the run's name and schedule are left for the caller.
fn measured_run(
    trainer: &Trainer,
    som: &mut Som,
    split: &Split,
    progress: &Progress,
    label: &str,
) -> Result<DigitsRun> {
    let mut bar = progress.bar(0, label);
    let run = train_measured(
        trainer,
        som,
        &split.train,
        Measure::EveryEpoch,
        &mut bar,
        |_, _| Ok(()),
    )?;
    bar.finish();
    som.vote_labels(&split.train, split.train_labels)?;
    let test_accuracy = accuracy(&som.classify(&split.test)?, split.test_labels);
    let loss: Vec<f64> = run.history.iter().map(|r| r.loss).collect();
    let last = run.history.last().expect("final record");
    Ok(DigitsRun {
        name: String::new(),
        schedule: String::new(),
        loss_decrease: loss[0] - last.loss,
        loss,
        quantization_error: last.quantization_error,
        topographic_error: last.topographic_error,
        test_accuracy,
        train_seconds: run.train_seconds,
    })
}

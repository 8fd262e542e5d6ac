//! `somkit digits`: the report's MNIST experiment on the bundled 10,000 digits.
//!
//! - Figure 4.5: the feature map, each unit's codebook vector drawn as a 28 × 28 image.
//! - Figure 4.6: the report's loss √Σ‖x − w_bmu‖² per epoch for a constant (0.3), a linear
//!   (1 − t/T) and an exponential (e^(−t/T)) learning rate.
//! - Classification of the 2,000 held-out digits by the majority label of their
//!   best-matching unit, for each run, and for a larger batch-trained map.

use std::time::Instant;

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use somkit::{Grid, Init, Order, Samples, Schedule, Som, TimeUnit, TrainConfig};
use somkit_viz::{draw_curves, CurveOptions, Series};

use crate::args::{Common, DataArgs};
use crate::commands::classify::accuracy;
use crate::datasets::DataDir;
use crate::output::{print_json, OutDir};
use crate::pictures::{hit_map, mosaic, u_matrix};
use crate::progress::Progress;
use crate::table::{num, Table};
use crate::training::{train_measured, Measure};

/// Flags of `somkit digits`.
#[derive(Args, Debug, Clone)]
pub struct DigitsArgs {
    /// A reduced setting (fewer digits and epochs) that runs in a few seconds.
    #[arg(long)]
    pub quick: bool,
    /// Epochs of each learning-rate run (default 100, as the report's "100 iterations";
    /// 3 with --quick).
    #[arg(long, value_name = "E")]
    pub epochs: Option<usize>,
    /// Side of the map of the learning-rate runs.
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub side: usize,
    /// Data folder.
    #[command(flatten)]
    pub data: DataArgs,
    /// Common flags.
    #[command(flatten)]
    pub common: Common,
}

/// The sizes of the experiment.
#[derive(Debug, Clone, Serialize)]
pub struct DigitsPlan {
    /// Training digits.
    pub train: usize,
    /// Test digits.
    pub test: usize,
    /// Side of the learning-rate runs' map.
    pub side: usize,
    /// Epochs of each learning-rate run.
    pub epochs: usize,
    /// Side of the batch map.
    pub batch_side: usize,
    /// Epochs of the batch map.
    pub batch_epochs: usize,
    /// Seed.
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
    /// Name of the run.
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

/// Everything `somkit digits` measured and drew.
#[derive(Debug, Clone, Serialize)]
pub struct DigitsResult {
    /// The sizes used.
    pub plan: DigitsPlan,
    /// The learning-rate runs, then the batch map.
    pub runs: Vec<DigitsRun>,
    /// Seconds the whole experiment took.
    pub seconds: f64,
    /// Pictures written, by figure.
    pub files: Vec<(String, String)>,
}

/// Runs `somkit digits`.
pub fn run(args: DigitsArgs) -> Result<()> {
    let plan = DigitsPlan::new(args.quick, args.epochs, args.side, args.common.seed)?;
    let data = DataDir::locate(args.data.data_dir.as_deref())?;
    let progress = Progress::new(args.common.quiet);
    let out = OutDir::new(args.common.out_dir("out/digits"), args.common.svg);
    let result = experiment(&plan, &data, &out, &progress)?;
    out.write_json("digits.json", &result)?;
    if args.common.json {
        print_json(&result);
    } else {
        print!("{}", run_table(&result));
        progress.note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

/// One row per run.
pub fn run_table(r: &DigitsResult) -> Table {
    let mut t = Table::new([
        "run",
        "learning rate",
        "loss start",
        "loss end",
        "QE",
        "test accuracy",
        "train s",
    ]);
    for x in &r.runs {
        t.row([
            x.name.clone(),
            x.schedule.clone(),
            num(x.loss[0], 2),
            num(*x.loss.last().expect("loss"), 2),
            num(x.quantization_error, 4),
            format!("{:.1} %", 100.0 * x.test_accuracy),
            num(x.train_seconds, 2),
        ]);
    }
    t
}

/// Runs the MNIST experiment into `out`.
pub fn experiment(
    plan: &DigitsPlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<DigitsResult> {
    let start = Instant::now();
    let mnist = data.mnist(Some((plan.train, plan.test)))?;
    let train = Samples::new(mnist.train.values(), mnist.train.dim())?;
    let test = Samples::new(mnist.test.values(), mnist.test.dim())?;
    let train_labels = mnist.train.labels().expect("MNIST has labels");
    let test_labels = mnist.test.labels().expect("MNIST has labels");
    let grid = Grid::rectangular(plan.side, plan.side)?;
    let sigma0 = plan.side as f64 / 2.0;
    let schedules = [
        ("constant", "0.3", Schedule::constant(0.3)),
        ("linear", "1 − t/T", Schedule::linear(1.0, 0.0)),
        (
            "exponential",
            "e^(−t/T)",
            Schedule::exponential(1.0, (plan.epochs * train.len()) as f64),
        ),
    ];
    let mut runs = Vec::new();
    let mut files = Vec::new();
    let mut series = Vec::new();
    let mut feature_map = None;
    for (name, formula, lr) in schedules {
        let mut som = Som::initialised(grid, &train, &Init::Samples, plan.seed)?;
        let trainer = TrainConfig::online(plan.epochs)
            .learning_rate(lr)
            .radius(Schedule::linear(sigma0, 0.5))
            .time_unit(TimeUnit::Iteration)
            .order(Order::Shuffled)
            .seed(plan.seed)
            .check(&grid)?;
        let mut bar = progress.bar(0, &format!("digits, {name} rate"));
        let run = train_measured(
            &trainer,
            &mut som,
            &train,
            Measure::EveryEpoch,
            &mut bar,
            |_, _| Ok(()),
        )?;
        bar.finish();
        som.vote_labels(&train, train_labels)?;
        let acc = accuracy(&som.classify(&test)?, test_labels);
        let loss: Vec<f64> = run.history.iter().map(|r| r.loss).collect();
        let last = run.history.last().expect("final record");
        series.push(Series {
            name: format!("{name}: {formula}"),
            points: loss
                .iter()
                .enumerate()
                .map(|(e, &l)| (e as f64, l))
                .collect(),
        });
        runs.push(DigitsRun {
            name: format!("{0} x {0} online, {name}", plan.side),
            schedule: formula.into(),
            loss_decrease: loss[0] - last.loss,
            loss,
            quantization_error: last.quantization_error,
            topographic_error: last.topographic_error,
            test_accuracy: acc,
            train_seconds: run.train_seconds,
        });
        if name == "exponential" {
            feature_map = Some(som);
        }
    }
    let som = feature_map.expect("the exponential run");
    files.push((
        "Figure 4.5".into(),
        mosaic(
            out,
            "fig4_5_feature_map",
            &som,
            (28, 28),
            &format!("Feature map after {} epochs", plan.epochs),
        )?,
    ));
    files.push((
        "Figure 4.5 (U-matrix)".into(),
        u_matrix(out, "fig4_5_u_matrix", &som, "U-matrix of the feature map")?,
    ));
    files.push((
        "Figure 4.6".into(),
        out.picture("fig4_6_loss", |p| {
            draw_curves(
                p,
                &series,
                &CurveOptions {
                    title: "Loss per epoch by learning-rate schedule".into(),
                    x_label: "epoch".into(),
                    y_label: "loss √Σ‖x − w_bmu‖²".into(),
                    ..CurveOptions::default()
                },
            )
        })?,
    ));

    // Beyond the report: a larger batch map, PCA start.
    let bs = plan.batch_side;
    let bgrid = Grid::rectangular(bs, bs)?;
    let mut som = Som::initialised(bgrid, &train, &Init::Pca, plan.seed)?;
    let trainer = TrainConfig::batch(plan.batch_epochs)
        .radius(Schedule::linear(bs as f64 / 2.0, 0.75))
        .check(&bgrid)?;
    let mut bar = progress.bar(0, "digits, batch map");
    let run = train_measured(
        &trainer,
        &mut som,
        &train,
        Measure::EveryEpoch,
        &mut bar,
        |_, _| Ok(()),
    )?;
    bar.finish();
    som.vote_labels(&train, train_labels)?;
    let acc = accuracy(&som.classify(&test)?, test_labels);
    let loss: Vec<f64> = run.history.iter().map(|r| r.loss).collect();
    let last = run.history.last().expect("final record");
    runs.push(DigitsRun {
        name: format!("{bs} x {bs} batch, PCA start"),
        schedule: "batch (no rate)".into(),
        loss_decrease: loss[0] - last.loss,
        loss,
        quantization_error: last.quantization_error,
        topographic_error: last.topographic_error,
        test_accuracy: acc,
        train_seconds: run.train_seconds,
    });
    files.push((
        "Batch map".into(),
        mosaic(
            out,
            "batch_feature_map",
            &som,
            (28, 28),
            &format!("{bs} x {bs} batch map"),
        )?,
    ));
    files.push((
        "Batch map (hits)".into(),
        hit_map(
            out,
            "batch_hit_map",
            &som,
            &train,
            "Training digits per unit",
        )?,
    ));
    Ok(DigitsResult {
        plan: plan.clone(),
        runs,
        seconds: start.elapsed().as_secs_f64(),
        files,
    })
}

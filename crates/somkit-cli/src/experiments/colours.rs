//! The colour experiments of the course report:
//!
//! - Section 3.1 / Figure 3.2: 5 greys on a 4 × 5 map whose units all start at mid-grey
//!   0.5, with snapshots at epochs 0, 1 and the end, and the worked example of the first
//!   update.
//! - Figures 4.1 and 4.2: the 16 colours of Table 4.1 on a 50 × 50 map from a random start,
//!   with the colour names written on their best-matching units.
//! - Figures 4.3 and 4.4: the topographic error per epoch on a 15 × 15 map for learning
//!   rates 0.1 … 0.9, and the first epoch at which it reaches zero, over several seeds.
//!
//! The report's schedules are used throughout: α(t) = α0·(1 − t/T), σ(t) = σ0·(1 − t/T),
//! with t counting sample presentations. Its neighbourhood is exp(−d²/σ²), which is the
//! library's gaussian exp(−d²/(2σ'²)) with σ' = σ/√2. Used by `somkit colors` and
//! `somkit reproduce`.

use std::f64::consts::SQRT_2;
use std::time::Instant;

use anyhow::{Context, Result};
use rayon::prelude::*;
use serde::{Serialize, Serializer};
use somkit::{Grid, Init, Order, Samples, Schedule, Som, TimeUnit, TrainConfig};
use somkit_viz::{draw_curves, draw_snapshot_strip, CurveOptions, Series, Snapshot, StripOptions};

use crate::datasets::{Colours, DataDir};
use crate::output::OutDir;
use crate::pictures::{colour_map, sample_labels, unit_colours};
use crate::progress::Progress;
use crate::training::{train_measured, Measure};

/// The sizes of the experiments (the report's in brackets).
#[derive(Debug, Clone, Serialize)]
pub struct ColoursPlan {
    /// Epochs of the greys run (1500).
    pub grey_epochs: usize,
    /// Side of the large colour map (50).
    pub big_side: usize,
    /// Epochs of Figure 4.1's run (100).
    pub big_epochs: usize,
    /// Epochs of Figure 4.2's run (its snapshots go up to 1200).
    pub strip_epochs: usize,
    /// Snapshot epochs of Figure 4.2.
    pub strip_at: Vec<usize>,
    /// Side of the convergence map (15).
    pub rate_side: usize,
    /// Epochs of each convergence run (the report plots 25).
    pub rate_epochs: usize,
    /// Learning rates of the convergence experiment.
    pub rates: Vec<f64>,
    /// Initial σ of the convergence runs (3).
    pub rate_sigma: f64,
    /// Seeds per learning rate.
    pub seeds: usize,
    /// Learning rate of Figure 4.4 (the report's text: 0.3).
    pub fig44_rate: f64,
    /// First seed.
    pub seed: u64,
}

impl ColoursPlan {
    /// The full or the quick setting.
    pub fn new(quick: bool, seeds: Option<usize>, seed: u64) -> Result<Self> {
        let seeds = seeds.unwrap_or(if quick { 3 } else { 20 });
        anyhow::ensure!(seeds >= 1, "--seeds must be at least 1");
        Ok(ColoursPlan {
            grey_epochs: 1500,
            big_side: 50,
            big_epochs: 100,
            strip_epochs: if quick { 120 } else { 1200 },
            strip_at: if quick {
                vec![0, 1, 12, 120]
            } else {
                vec![0, 1, 12, 120, 1200]
            },
            rate_side: 15,
            rate_epochs: 25,
            rates: vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9],
            rate_sigma: 3.0,
            seeds,
            fig44_rate: 0.3,
            seed,
        })
    }
}

/// The worked example of Section 3.1: the first update after presenting black.
#[derive(Debug, Clone, Serialize)]
pub struct WorkedExample {
    /// Distance of black to every mid-grey unit (the report: 0.866).
    pub first_distance: f64,
    /// The winner's weight after the update (the report: 0.35).
    pub winner: f64,
    /// A direct neighbour's weight, at grid distance 1 with σ = 2 (the report writes 0.35,
    /// having used distance 0).
    pub neighbour: f64,
}

/// Convergence at one learning rate.
#[derive(Debug, Clone, Serialize)]
pub struct RateResult {
    /// Initial learning rate α0.
    pub rate: f64,
    /// Per seed, the first epoch whose topographic error is 0 (`None`: not within the run).
    pub epochs_to_zero: Vec<Option<usize>>,
    /// Mean of those that reached 0.
    pub mean_epochs_to_zero: Option<f64>,
    /// Share of seeds that reached 0.
    pub reached: f64,
    /// Mean topographic error per epoch over the seeds (epoch 0 first).
    pub mean_te: Vec<f64>,
}

/// Everything the colour experiments measured and drew.
#[derive(Debug, Clone, Serialize)]
pub struct ColoursResult {
    pub plan: ColoursPlan,
    pub worked_example: WorkedExample,
    /// The greys' quantization error at the end.
    pub greys_final_qe: f64,
    /// The greys' topographic error at the end.
    pub greys_final_te: f64,
    /// 16 colours on the big map: final quantization error.
    pub big_final_qe: f64,
    /// 16 colours on the big map: final topographic error.
    pub big_final_te: f64,
    /// Distinct best-matching units of the 16 colours on the big map (16 = all separated).
    pub big_distinct_units: usize,
    /// Convergence per learning rate.
    pub rates: Vec<RateResult>,
    /// Figure 4.4's run: topographic error per epoch.
    pub fig44_te: Vec<f64>,
    /// Figure 4.4's run: first epoch with zero topographic error.
    pub fig44_epochs_to_zero: Option<usize>,
    /// Seconds the whole experiment took.
    pub seconds: f64,
    pub files: ColoursFigures,
}

/// The pictures, by figure; written to JSON as (figure, file) pairs.
#[derive(Debug, Clone, Default)]
pub struct ColoursFigures {
    /// Figure 3.2: the greys at epochs 0, 1 and the end.
    pub greys: String,
    /// Figure 3.2: the trained greys with their names.
    pub greys_labelled: String,
    /// Figure 4.1: the random start.
    pub initial: String,
    /// Figure 4.1: the trained map with the colour names.
    pub trained: String,
    /// Figure 4.2: the snapshots.
    pub snapshots: String,
    /// Figure 4.3: topographic error per epoch for some learning rates.
    pub te_by_rate: String,
    /// Figure 4.3: epochs to zero topographic error against the learning rate.
    pub epochs_to_zero: String,
    /// Figure 4.4: the map.
    pub fig44_map: String,
    /// Figure 4.4: its topographic error per epoch.
    pub fig44_te: String,
}

impl ColoursFigures {
    /// (figure, file) in the order they are listed.
    pub fn captioned(&self) -> [(&'static str, &str); 9] {
        [
            ("Figure 3.2", &self.greys),
            ("Figure 3.2 (labelled)", &self.greys_labelled),
            ("Figure 4.1 (initial)", &self.initial),
            ("Figure 4.1 (trained)", &self.trained),
            ("Figure 4.2", &self.snapshots),
            ("Figure 4.3 (curves)", &self.te_by_rate),
            ("Figure 4.3 (rate)", &self.epochs_to_zero),
            ("Figure 4.4 (map)", &self.fig44_map),
            ("Figure 4.4 (error)", &self.fig44_te),
        ]
    }
}

impl Serialize for ColoursFigures {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.captioned())
    }
}

/// The report's online configuration: α0·(1 − t/T), σ0/√2·(1 − t/T), t in presentations.
pub fn report_config(
    epochs: usize,
    lr0: f64,
    sigma_report: f64,
    order: Order,
    seed: u64,
) -> TrainConfig {
    TrainConfig::online(epochs)
        .learning_rate(Schedule::linear(lr0, 0.0))
        .radius(Schedule::linear(sigma_report / SQRT_2, 0.0))
        .time_unit(TimeUnit::Iteration)
        .order(order)
        .seed(seed)
}

/// Quality at the end of a run.
struct Final {
    qe: f64,
    te: f64,
}

/// Runs every colour experiment into `out`.
pub fn experiment(
    plan: &ColoursPlan,
    data: &DataDir,
    out: &OutDir,
    progress: &Progress,
) -> Result<ColoursResult> {
    let start = Instant::now();
    let greys = data.greys()?;
    let colours = data.colours16()?;
    let samples = Samples::new(&colours.values, 3)?;
    let mut files = ColoursFigures::default();
    let worked_example = worked_example(&greys)?;
    let grey = greys_run(plan, &greys, out, &mut files, progress)?;
    let (big, big_distinct_units) = sixteen(plan, &colours, &samples, out, &mut files, progress)?;
    snapshots(plan, &samples, out, &mut files, progress)?;
    let rates = rates(plan, &samples, out, &mut files, progress)?;
    let fig44_te = fig44(plan, &colours, &samples, out, &mut files)?;
    Ok(ColoursResult {
        plan: plan.clone(),
        worked_example,
        greys_final_qe: grey.qe,
        greys_final_te: grey.te,
        big_final_qe: big.qe,
        big_final_te: big.te,
        big_distinct_units,
        rates,
        fig44_epochs_to_zero: first_zero(&fig44_te),
        fig44_te,
        seconds: start.elapsed().as_secs_f64(),
        files,
    })
}

/// Section 3.1 and Figure 3.2: the greys presented in order to a mid-grey 4 × 5 map.
fn greys_run(
    plan: &ColoursPlan,
    greys: &Colours,
    out: &OutDir,
    files: &mut ColoursFigures,
    progress: &Progress,
) -> Result<Final> {
    let samples = Samples::new(&greys.values, 3)?;
    let grid = Grid::rectangular(4, 5)?;
    let mut som = Som::initialised(grid, &samples, &Init::Constant(0.5), plan.seed)?;
    let trainer =
        report_config(plan.grey_epochs, 0.3, 2.0, Order::Sequential, plan.seed).check(&grid)?;
    let mut snaps = vec![(0usize, unit_colours(&som))];
    let mut bar = progress.bar(0, "greys");
    let end = plan.grey_epochs;
    let run = train_measured(
        &trainer,
        &mut som,
        &samples,
        Measure::Ends,
        &mut bar,
        |e, s| {
            if e == 1 || e == end {
                snaps.push((e, unit_colours(s)));
            }
            Ok(())
        },
    )?;
    bar.finish();
    let last = run.history.last().expect("final record");
    files.greys = strip(out, "fig3_2_greys", &grid, &snaps, "5 greys on a 4 x 5 map")?;
    let labels = sample_labels(&som, &samples, &greys.names)?;
    files.greys_labelled = colour_map(
        out,
        "fig3_2_greys_labelled",
        &som,
        &labels,
        &format!("Greys after {end} epochs"),
    )?;
    Ok(Final {
        qe: last.quantization_error,
        te: last.topographic_error,
    })
}

/// Figure 4.1: the 16 colours on the big map from a random start; also returns how many
/// distinct units the colours won.
fn sixteen(
    plan: &ColoursPlan,
    colours: &Colours,
    samples: &Samples,
    out: &OutDir,
    files: &mut ColoursFigures,
    progress: &Progress,
) -> Result<(Final, usize)> {
    let side = plan.big_side;
    let grid = Grid::rectangular(side, side)?;
    let mut som = Som::initialised(grid, samples, &Init::Uniform, plan.seed)?;
    files.initial = colour_map(out, "fig4_1_initial", &som, &[], "Random start")?;
    let sigma = side as f64 / 2.0;
    let trainer =
        report_config(plan.big_epochs, 0.3, sigma, Order::Shuffled, plan.seed).check(&grid)?;
    let mut bar = progress.bar(0, "16 colours");
    let run = train_measured(
        &trainer,
        &mut som,
        samples,
        Measure::Ends,
        &mut bar,
        |_, _| Ok(()),
    )?;
    bar.finish();
    let labels = sample_labels(&som, samples, &colours.names)?;
    let mut units: Vec<usize> = labels.iter().map(|l| l.unit).collect();
    units.sort_unstable();
    units.dedup();
    let last = run.history.last().expect("final record");
    files.trained = colour_map(
        out,
        "fig4_1_trained",
        &som,
        &labels,
        &format!("16 colours after {} epochs", plan.big_epochs),
    )?;
    let end = Final {
        qe: last.quantization_error,
        te: last.topographic_error,
    };
    Ok((end, units.len()))
}

/// Figure 4.2: a separate run on the big map, shown at the plan's snapshot epochs.
fn snapshots(
    plan: &ColoursPlan,
    samples: &Samples,
    out: &OutDir,
    files: &mut ColoursFigures,
    progress: &Progress,
) -> Result<()> {
    let side = plan.big_side;
    let grid = Grid::rectangular(side, side)?;
    let mut som = Som::initialised(grid, samples, &Init::Uniform, plan.seed)?;
    let sigma = side as f64 / 2.0;
    let trainer =
        report_config(plan.strip_epochs, 0.3, sigma, Order::Shuffled, plan.seed).check(&grid)?;
    let mut snaps = Vec::new();
    if plan.strip_at.contains(&0) {
        snaps.push((0, unit_colours(&som)));
    }
    let mut bar = progress.bar(0, "16 colours, snapshots");
    train_measured(
        &trainer,
        &mut som,
        samples,
        Measure::Ends,
        &mut bar,
        |e, s| {
            if plan.strip_at.contains(&e) {
                snaps.push((e, unit_colours(s)));
            }
            Ok(())
        },
    )?;
    bar.finish();
    let title = format!("16 colours on a {side} x {side} map");
    files.snapshots = strip(out, "fig4_2_snapshots", &grid, &snaps, &title)?;
    Ok(())
}

/// Figure 4.3: for every learning rate and seed, the topographic error per epoch and the
/// first epoch at which it is zero.
fn rates(
    plan: &ColoursPlan,
    samples: &Samples,
    out: &OutDir,
    files: &mut ColoursFigures,
    progress: &Progress,
) -> Result<Vec<RateResult>> {
    let grid = Grid::rectangular(plan.rate_side, plan.rate_side)?;
    let mut rates = Vec::new();
    let mut bar = progress.bar((plan.rates.len() * plan.seeds) as u64, "learning rates");
    // Every (rate, seed) run is independent: all of them at the same time, then summed in
    // the order of a sequential run.
    let runs: Vec<(f64, u64)> = plan
        .rates
        .iter()
        .flat_map(|&rate| (0..plan.seeds as u64).map(move |s| (rate, plan.seed + s)))
        .collect();
    let curves = runs
        .par_iter()
        .map(|&(rate, seed)| Ok(te_run(&grid, samples, plan, rate, seed)?.0))
        .collect::<Result<Vec<Vec<f64>>>>()?;
    bar.inc(curves.len() as u64);
    for (i, &rate) in plan.rates.iter().enumerate() {
        let curves = &curves[i * plan.seeds..(i + 1) * plan.seeds];
        let mut epochs_to_zero = Vec::new();
        let mut sum_te = vec![0.0; plan.rate_epochs + 1];
        for te in curves {
            epochs_to_zero.push(first_zero(te));
            for (acc, v) in sum_te.iter_mut().zip(te) {
                *acc += v;
            }
        }
        let reached: Vec<usize> = epochs_to_zero.iter().flatten().copied().collect();
        rates.push(RateResult {
            rate,
            mean_epochs_to_zero: (!reached.is_empty())
                .then(|| reached.iter().sum::<usize>() as f64 / reached.len() as f64),
            reached: reached.len() as f64 / plan.seeds as f64,
            epochs_to_zero,
            mean_te: sum_te.iter().map(|v| v / plan.seeds as f64).collect(),
        });
    }
    bar.finish();
    files.te_by_rate = te_curves(out, &rates, plan)?;
    files.epochs_to_zero = rate_curve(out, &rates, plan)?;
    Ok(rates)
}

/// Figure 4.4: one convergence run at the figure's learning rate, its map and its
/// topographic error per epoch (returned).
fn fig44(
    plan: &ColoursPlan,
    colours: &Colours,
    samples: &Samples,
    out: &OutDir,
    files: &mut ColoursFigures,
) -> Result<Vec<f64>> {
    let rs = plan.rate_side;
    let grid = Grid::rectangular(rs, rs)?;
    let (te, som) = te_run(&grid, samples, plan, plan.fig44_rate, plan.seed)?;
    let labels = sample_labels(&som, samples, &colours.names)?;
    let title = format!(
        "{rs} x {rs} map at epoch {}, learning rate {}",
        plan.rate_epochs, plan.fig44_rate
    );
    files.fig44_map = colour_map(out, "fig4_4_map", &som, &labels, &title)?;
    let series = [Series {
        name: format!("learning rate {}", plan.fig44_rate),
        points: te.iter().enumerate().map(|(e, &v)| (e as f64, v)).collect(),
    }];
    let options = CurveOptions {
        title: "Topographic error per epoch".into(),
        x_label: "epoch".into(),
        y_label: "topographic error".into(),
        ..CurveOptions::default()
    };
    files.fig44_te = out.picture("fig4_4_te", |p| draw_curves(p, &series, &options))?;
    Ok(te)
}

/// The first update of Section 3.1, computed by the library: black presented once to a
/// 4 × 5 map of mid-grey units with α = 0.3 and the report's σ = 2.
fn worked_example(greys: &Colours) -> Result<WorkedExample> {
    let black = &greys.values[0..3];
    let grid = Grid::rectangular(4, 5)?;
    let one = Samples::new(black, 3)?;
    let mut som = Som::initialised(grid, &one, &Init::Constant(0.5), 0)?;
    let first_distance = som.bmu(black)?.distance;
    let trainer = TrainConfig::online(1)
        .learning_rate(Schedule::constant(0.3))
        .radius(Schedule::constant(2.0 / SQRT_2))
        .order(Order::Sequential)
        .check(&grid)?;
    trainer
        .train(&mut som, &one, &mut ())
        .context("the worked example failed")?;
    Ok(WorkedExample {
        first_distance,
        winner: som.weights(0)[0] as f64,
        neighbour: som.weights(1)[0] as f64,
    })
}

/// Topographic error per epoch (epoch 0 first) of one convergence run at `rate`, and its
/// map.
fn te_run(
    grid: &Grid,
    samples: &Samples,
    plan: &ColoursPlan,
    rate: f64,
    seed: u64,
) -> Result<(Vec<f64>, Som)> {
    let mut som = Som::initialised(*grid, samples, &Init::Uniform, seed)?;
    let trainer = report_config(
        plan.rate_epochs,
        rate,
        plan.rate_sigma,
        Order::Shuffled,
        seed,
    )
    .check(grid)?;
    let mut bar = Progress::silent().bar(0, "");
    let run = train_measured(
        &trainer,
        &mut som,
        samples,
        Measure::EveryEpoch,
        &mut bar,
        |_, _| Ok(()),
    )?;
    Ok((
        run.history.iter().map(|r| r.topographic_error).collect(),
        som,
    ))
}

/// The first epoch (≥ 1) with zero topographic error.
pub fn first_zero(te: &[f64]) -> Option<usize> {
    te.iter()
        .enumerate()
        .skip(1)
        .find(|(_, &v)| v == 0.0)
        .map(|(e, _)| e)
}

fn strip(
    out: &OutDir,
    stem: &str,
    grid: &Grid,
    snaps: &[(usize, Vec<[f32; 3]>)],
    title: &str,
) -> Result<String> {
    let captions: Vec<String> = snaps.iter().map(|(e, _)| format!("epoch {e}")).collect();
    let frames: Vec<Snapshot<'_, f32>> = snaps
        .iter()
        .zip(&captions)
        .map(|((_, c), cap)| Snapshot {
            caption: cap,
            colours: c,
        })
        .collect();
    let options = StripOptions {
        title: title.into(),
        size: None,
        outline: grid.len() <= 400,
    };
    out.picture(stem, |p| draw_snapshot_strip(p, grid, &frames, &options))
}

fn te_curves(out: &OutDir, rates: &[RateResult], plan: &ColoursPlan) -> Result<String> {
    let series: Vec<Series> = rates
        .iter()
        .filter(|r| {
            [0.1, 0.3, 0.6, 0.9]
                .iter()
                .any(|&x| (x - r.rate).abs() < 1e-9)
        })
        .map(|r| Series {
            name: format!("learning rate {}", r.rate),
            points: r
                .mean_te
                .iter()
                .enumerate()
                .map(|(e, &v)| (e as f64, v))
                .collect(),
        })
        .collect();
    let options = CurveOptions {
        title: format!("Topographic error, mean of {} seeds", plan.seeds),
        x_label: "epoch".into(),
        y_label: "topographic error".into(),
        ..CurveOptions::default()
    };
    out.picture("fig4_3_te_by_rate", |p| draw_curves(p, &series, &options))
}

fn rate_curve(out: &OutDir, rates: &[RateResult], plan: &ColoursPlan) -> Result<String> {
    let series = [Series {
        name: format!("mean over {} seeds", plan.seeds),
        points: rates
            .iter()
            .filter_map(|r| r.mean_epochs_to_zero.map(|m| (r.rate, m)))
            .collect(),
    }];
    let options = CurveOptions {
        title: "First epoch with zero topographic error".into(),
        x_label: "learning rate".into(),
        y_label: "epoch".into(),
        ..CurveOptions::default()
    };
    out.picture("fig4_3_epochs_to_zero", |p| {
        draw_curves(p, &series, &options)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_zero_skips_the_initial_map() {
        assert_eq!(first_zero(&[0.0, 0.5, 0.0, 0.1]), Some(2));
        assert_eq!(first_zero(&[0.3, 0.2]), None);
    }
}

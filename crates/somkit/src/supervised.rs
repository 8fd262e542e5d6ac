//! Supervised maps: an input layer X and an output layer Y trained together, then the
//! output predicted from the input alone (the `xyf` map of the R package kohonen).
//!
//! Each unit holds a weight vector for both layers. Training measures a sample's distance
//! to a unit as w·‖x − w_x‖²/s_x² + (1 − w)·‖y − w_y‖²/s_y², with w the input weight and
//! s the layer's spread (the root-mean-square distance of its samples to their mean, so
//! that neither layer dominates by its units; [`LayerScaling::None`] leaves the layers as
//! they are). That is the squared Euclidean distance between the concatenated, scaled
//! vectors [√w·x/s_x, √(1 − w)·y/s_y], so the map trains on that concatenation with the
//! library's fast online or batch trainers, unchanged. To predict, the best-matching unit
//! is searched on the input part of the codebook only, and its output part is returned
//! (unscaled). A class label becomes a one-hot output layer ([`one_hot`]); the predicted
//! class is the largest output.

use crate::data::{MissingPolicy, Samples};
use crate::error::{Result, SomError};
use crate::grid::Grid;
use crate::init::Init;
use crate::som::Som;
use crate::train::Trainer;

/// How the two layers are scaled before they are joined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LayerScaling {
    /// Each layer divided by its spread (default).
    #[default]
    Spread,
    /// The layers as given.
    None,
}

/// Parameters of a supervised map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct XyfConfig {
    /// Weight w ∈ (0, 1) of the input layer in the training distance (default 0.5, as in
    /// kohonen); the output layer gets 1 − w.
    pub x_weight: f64,
    /// Layer scaling (default [`LayerScaling::Spread`]).
    pub scaling: LayerScaling,
}

impl Default for XyfConfig {
    fn default() -> Self {
        XyfConfig {
            x_weight: 0.5,
            scaling: LayerScaling::Spread,
        }
    }
}

/// A trained supervised map.
///
/// ```
/// use somkit::supervised::{SupervisedSom, XyfConfig};
/// use somkit::{Grid, Init, Samples, Schedule, TrainConfig};
/// // y = 2x on [0, 1].
/// let x: Vec<f32> = (0..200).map(|i| i as f32 / 199.0).collect();
/// let y: Vec<f32> = x.iter().map(|v| 2.0 * v).collect();
/// let grid = Grid::rectangular(1, 20)?;
/// let trainer = TrainConfig::batch(30).radius(Schedule::linear(5.0, 0.5)).check(&grid)?;
/// let map = SupervisedSom::train(grid, &Samples::new(&x, 1)?, &Samples::new(&y, 1)?,
///                                &Init::Pca, &trainer, &XyfConfig::default(), 0)?;
/// let p = map.predict(&Samples::new(&[0.5], 1)?)?;
/// assert!((p[0] - 1.0).abs() < 0.1);
/// # Ok::<(), somkit::SomError>(())
/// ```
#[derive(Debug, Clone)]
pub struct SupervisedSom {
    joint: Som,
    x_map: Som,
    x_dim: usize,
    y_dim: usize,
    x_factor: f32,
    y_factor: f32,
}

impl SupervisedSom {
    /// Initialises (with `init` and `seed`) and trains a map on `grid` from inputs `x` and
    /// outputs `y` (one row each per sample), with a trainer checked for `grid`.
    pub fn train(
        grid: Grid,
        x: &Samples,
        y: &Samples,
        init: &Init,
        trainer: &Trainer,
        config: &XyfConfig,
        seed: u64,
    ) -> Result<Self> {
        if !(config.x_weight > 0.0 && config.x_weight < 1.0) {
            return Err(SomError::param(
                "x_weight",
                config.x_weight,
                "must lie strictly between 0 and 1",
            ));
        }
        if x.len() != y.len() {
            return Err(SomError::LayerRowMismatch {
                inputs: x.len(),
                outputs: y.len(),
            });
        }
        let (x_dim, y_dim) = (x.dim(), y.dim());
        let factor = |s: &Samples, w: f64| -> f32 {
            let spread = match config.scaling {
                LayerScaling::Spread => spread(s),
                LayerScaling::None => 1.0,
            };
            (w.sqrt() / spread) as f32
        };
        let x_factor = factor(x, config.x_weight);
        let y_factor = factor(y, 1.0 - config.x_weight);
        let mut joined = Vec::with_capacity(x.len() * (x_dim + y_dim));
        for i in 0..x.len() {
            joined.extend(x.row(i).iter().map(|v| v * x_factor));
            joined.extend(y.row(i).iter().map(|v| v * y_factor));
        }
        let policy = MissingPolicy::allowing(x.has_missing() || y.has_missing());
        let z = Samples::checked(&joined, x_dim + y_dim, policy)?;
        let mut joint = Som::initialised(grid, &z, init, seed)?;
        trainer.train(&mut joint, &z, &mut ())?;
        let x_map = input_part(&joint, x_dim)?;
        Ok(SupervisedSom {
            joint,
            x_map,
            x_dim,
            y_dim,
            x_factor,
            y_factor,
        })
    }

    /// The joint map, on the scaled concatenation [√w·x/s_x, √(1 − w)·y/s_y].
    pub fn joint(&self) -> &Som {
        &self.joint
    }

    /// Input dimension.
    pub fn x_dim(&self) -> usize {
        self.x_dim
    }

    /// Output dimension.
    pub fn y_dim(&self) -> usize {
        self.y_dim
    }

    /// The best-matching unit of every input row, searched on the input layer only.
    pub fn bmus(&self, x: &Samples) -> Result<Vec<usize>> {
        if x.dim() != self.x_dim {
            return Err(SomError::DimensionMismatch {
                what: "input layer",
                expected: self.x_dim,
                found: x.dim(),
            });
        }
        let scaled: Vec<f32> = x.values().iter().map(|v| v * self.x_factor).collect();
        let s = Samples::checked(&scaled, self.x_dim, x.policy())?;
        Ok(self.x_map.bmus(&s)?.into_iter().map(|b| b.unit).collect())
    }

    /// The output layer of a unit, unscaled.
    pub fn output(&self, unit: usize) -> Vec<f32> {
        self.joint.weights(unit)[self.x_dim..]
            .iter()
            .map(|v| v / self.y_factor)
            .collect()
    }

    /// The predicted outputs of every input row (n × y_dim, row-major).
    pub fn predict(&self, x: &Samples) -> Result<Vec<f32>> {
        Ok(self
            .bmus(x)?
            .into_iter()
            .flat_map(|u| self.output(u))
            .collect())
    }

    /// The index of the largest predicted output of every row (the class, with a one-hot
    /// output layer; ties to the lower index).
    pub fn predict_class(&self, x: &Samples) -> Result<Vec<usize>> {
        let out = self.predict(x)?;
        Ok(out
            .chunks_exact(self.y_dim)
            .map(|row| {
                let mut best = 0;
                for (k, v) in row.iter().enumerate() {
                    if *v > row[best] {
                        best = k;
                    }
                }
                best
            })
            .collect())
    }
}

/// The distinct labels (sorted) and a one-hot row per label.
///
/// ```
/// let (classes, y) = somkit::supervised::one_hot(&["b", "a", "b"]);
/// assert_eq!(classes, ["a", "b"]);
/// assert_eq!(y, [0.0, 1.0, 1.0, 0.0, 0.0, 1.0]);
/// ```
pub fn one_hot<L: AsRef<str>>(labels: &[L]) -> (Vec<String>, Vec<f32>) {
    let mut classes: Vec<String> = labels.iter().map(|l| l.as_ref().to_string()).collect();
    classes.sort();
    classes.dedup();
    let c = classes.len();
    let mut y = vec![0.0; labels.len() * c];
    for (i, l) in labels.iter().enumerate() {
        let k = classes
            .binary_search_by(|s| s.as_str().cmp(l.as_ref()))
            .expect("every label is a class");
        y[i * c + k] = 1.0;
    }
    (classes, y)
}

/// Root-mean-square distance of the rows to their mean (missing values skipped); 1 when
/// the rows do not spread.
fn spread(s: &Samples) -> f64 {
    let d = s.dim();
    let mut sum = vec![0.0f64; d];
    let mut count = vec![0usize; d];
    for i in 0..s.len() {
        for (j, v) in s.row(i).iter().enumerate() {
            if !v.is_nan() {
                sum[j] += f64::from(*v);
                count[j] += 1;
            }
        }
    }
    let mean: Vec<f64> = sum
        .iter()
        .zip(&count)
        .map(|(s, &c)| if c > 0 { s / c as f64 } else { 0.0 })
        .collect();
    let mut total = 0.0;
    for i in 0..s.len() {
        for (j, v) in s.row(i).iter().enumerate() {
            if !v.is_nan() {
                total += (f64::from(*v) - mean[j]).powi(2);
            }
        }
    }
    let rms = (total / s.len() as f64).sqrt();
    if rms > 0.0 {
        rms
    } else {
        1.0
    }
}

/// A map of the joint map's input layer (same grid and distance).
fn input_part(joint: &Som, x_dim: usize) -> Result<Som> {
    let d = joint.dim();
    let codebook: Vec<f32> = joint
        .codebook()
        .chunks_exact(d)
        .flat_map(|w| w[..x_dim].iter().copied())
        .collect();
    Ok(Som::new(*joint.grid(), x_dim, codebook)?.with_distance(joint.distance()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schedule::Schedule;
    use crate::train::TrainConfig;

    fn grid_and_trainer(rows: usize, cols: usize, epochs: usize) -> (Grid, Trainer) {
        let grid = Grid::rectangular(rows, cols).unwrap();
        let t = TrainConfig::batch(epochs)
            .radius(Schedule::linear(rows.max(cols) as f64 / 2.0, 0.5))
            .check(&grid)
            .unwrap();
        (grid, t)
    }

    #[test]
    fn reproduces_a_known_mapping() {
        // y = (x0 + x1, x0 − x1) on a 20 × 20 grid of [0, 1]²: a 12 × 12 map predicts it
        // within the spacing of its units.
        let x: Vec<f32> = (0..400)
            .flat_map(|i| [(i % 20) as f32 / 19.0, (i / 20) as f32 / 19.0])
            .collect();
        let y: Vec<f32> = x
            .chunks(2)
            .flat_map(|p| [p[0] + p[1], p[0] - p[1]])
            .collect();
        let (grid, trainer) = grid_and_trainer(12, 12, 40);
        let map = SupervisedSom::train(
            grid,
            &Samples::new(&x, 2).unwrap(),
            &Samples::new(&y, 2).unwrap(),
            &Init::Pca,
            &trainer,
            &XyfConfig::default(),
            0,
        )
        .unwrap();
        let test: Vec<f32> = (0..100)
            .flat_map(|i| [0.05 + (i % 10) as f32 * 0.1, 0.05 + (i / 10) as f32 * 0.1])
            .collect();
        let p = map.predict(&Samples::new(&test, 2).unwrap()).unwrap();
        let mut mean = 0.0;
        for (q, out) in test.chunks(2).zip(p.chunks(2)) {
            let e = ((q[0] + q[1] - out[0]).abs() + (q[0] - q[1] - out[1]).abs()) / 2.0;
            mean += e / 100.0;
            assert!(e < 0.2, "{q:?} -> {out:?}");
        }
        assert!(mean < 0.06, "mean error {mean}");
    }

    #[test]
    fn classifies_by_the_output_layer() {
        // Two classes split by x0 = 0.5; the map learns the split from the labels.
        let x: Vec<f32> = (0..300)
            .flat_map(|i| {
                [
                    ((i * 37) % 300) as f32 / 300.0,
                    ((i * 91) % 300) as f32 / 300.0,
                ]
            })
            .collect();
        let labels: Vec<&str> = x
            .chunks(2)
            .map(|p| if p[0] < 0.5 { "left" } else { "right" })
            .collect();
        let (classes, y) = one_hot(&labels);
        let (grid, trainer) = grid_and_trainer(8, 8, 30);
        let map = SupervisedSom::train(
            grid,
            &Samples::new(&x, 2).unwrap(),
            &Samples::new(&y, 2).unwrap(),
            &Init::Pca,
            &trainer,
            &XyfConfig::default(),
            0,
        )
        .unwrap();
        let got = map.predict_class(&Samples::new(&x, 2).unwrap()).unwrap();
        let right = got
            .iter()
            .zip(&labels)
            .filter(|(k, l)| classes[**k] == **l)
            .count();
        assert!(right >= 285, "{right} of 300");
    }

    #[test]
    fn the_same_seed_gives_the_same_map_at_any_thread_count() {
        let x: Vec<f32> = (0..500)
            .map(|i| ((i * 7919) % 500) as f32 / 500.0)
            .collect();
        let y: Vec<f32> = x.iter().map(|v| v * v).collect();
        let (grid, trainer) = grid_and_trainer(5, 5, 10);
        let run = || {
            SupervisedSom::train(
                grid,
                &Samples::new(&x, 1).unwrap(),
                &Samples::new(&y, 1).unwrap(),
                &Init::Samples,
                &trainer,
                &XyfConfig::default(),
                3,
            )
            .unwrap()
            .joint()
            .codebook()
            .to_vec()
        };
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        assert_eq!(one.install(run), run());
    }

    #[test]
    fn bad_input_gets_clear_errors() {
        let x = [0.0f32, 1.0, 2.0];
        let y = [0.0f32, 1.0];
        let (grid, trainer) = grid_and_trainer(2, 2, 2);
        let xs = Samples::new(&x, 1).unwrap();
        let err = SupervisedSom::train(
            grid,
            &xs,
            &Samples::new(&y, 1).unwrap(),
            &Init::Pca,
            &trainer,
            &XyfConfig::default(),
            0,
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "the input layer has 3 rows but the output layer has 2"
        );
        let y = [0.0f32, 1.0, 2.0];
        let bad = XyfConfig {
            x_weight: 1.0,
            ..XyfConfig::default()
        };
        assert!(SupervisedSom::train(
            grid,
            &xs,
            &Samples::new(&y, 1).unwrap(),
            &Init::Pca,
            &trainer,
            &bad,
            0
        )
        .is_err());
        let map = SupervisedSom::train(
            grid,
            &xs,
            &Samples::new(&y, 1).unwrap(),
            &Init::Pca,
            &trainer,
            &XyfConfig::default(),
            0,
        )
        .unwrap();
        assert!(matches!(
            map.predict(&Samples::new(&[0.0, 0.0], 2).unwrap())
                .unwrap_err(),
            SomError::DimensionMismatch { .. }
        ));
    }
}

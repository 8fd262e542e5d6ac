//! A batch of experiments that runs each distinct set of runs once.
//!
//! Rows of different experiments or configurations are often the same runs: the R_t = 10
//! and w1/w2 = (300, 100) sensitivity rows are FCGA's row of Table 2, and the random search
//! and the SOM planners do not read the GA options that tell two presets apart. A row is
//! fixed by the layout recipe (everything but its name), the repetitions, the seed, the
//! method and what the method reads from the configuration ([`MethodConfig::inputs`]), since
//! a method's streams in repetition r depend only on (seed, r, method). A [`Batch`] keeps
//! every row it ran under that key and hands a copy out when the same row is asked for
//! again, so the results are those of [`run_experiment`](crate::experiment::run_experiment),
//! row for row.

use crate::error::Result;
use crate::experiment::{run_rows, Experiment, ExperimentResult, MethodRow, Prepared};
use crate::layout::Layout;
use crate::method::{Method, MethodConfig, MethodInputs};

/// What fixes a row's runs.
#[derive(Debug, Clone, PartialEq)]
struct RowKey {
    layout: Layout,
    runs: usize,
    seed: u64,
    inputs: MethodInputs,
}

/// Experiments run through one batch share every row they have in common.
///
/// ```
/// use somkit_forage::batch::Batch;
/// use somkit_forage::experiment::{run_experiment, Experiment};
/// use somkit_forage::{Method, MethodConfig};
/// let c = MethodConfig::tuned();
/// let mut batch = Batch::new();
/// let table = batch.run(&Experiment::RandomLocations, &[Method::Fcga, Method::Random], 3, 1, &c)?;
/// let rt10 = batch.run(&Experiment::FieldRadius(10.0), &[Method::Fcga], 3, 1, &c)?;
/// assert_eq!((batch.computed(), batch.reused()), (2, 1));
/// assert_eq!(rt10.rows[0], table.rows[0]);
/// assert_eq!(rt10, run_experiment(&Experiment::FieldRadius(10.0), &[Method::Fcga], 3, 1, &c)?);
/// # Ok::<(), somkit_forage::ForageError>(())
/// ```
#[derive(Debug, Default)]
pub struct Batch {
    rows: Vec<(RowKey, MethodRow)>,
    computed: usize,
    reused: usize,
}

impl Batch {
    /// An empty batch.
    pub fn new() -> Self {
        Batch::default()
    }

    /// [`run_experiment`](crate::experiment::run_experiment), running only the rows this
    /// batch has not run yet.
    pub fn run(
        &mut self,
        experiment: &Experiment,
        methods: &[Method],
        runs: usize,
        seed: u64,
        config: &MethodConfig,
    ) -> Result<ExperimentResult> {
        let Prepared {
            config,
            layout,
            cap,
        } = Prepared::new(experiment, config, seed)?;
        let key = |method: Method| RowKey {
            layout: Layout {
                name: String::new(),
                ..layout.clone()
            },
            runs,
            seed,
            inputs: config.inputs(method),
        };
        let keys: Vec<RowKey> = methods.iter().map(|&m| key(m)).collect();
        let mut missing: Vec<Method> = Vec::new();
        for (&m, k) in methods.iter().zip(&keys) {
            if self.find(k).is_none() && !missing.contains(&m) {
                missing.push(m);
            }
        }
        let fresh = run_rows(&layout, &missing, runs, seed, &config, cap)?;
        for (&m, row) in missing.iter().zip(fresh) {
            self.rows.push((key(m), row));
        }
        self.computed += missing.len();
        self.reused += methods.len() - missing.len();
        let rows = keys
            .iter()
            .map(|k| self.find(k).expect("every row is known now").clone())
            .collect();
        Ok(ExperimentResult {
            experiment: experiment.name(),
            title: experiment.title(),
            runs,
            seed,
            cap,
            rows,
        })
    }

    fn find(&self, key: &RowKey) -> Option<&MethodRow> {
        self.rows.iter().find(|(k, _)| k == key).map(|(_, r)| r)
    }

    /// Rows run so far.
    pub fn computed(&self) -> usize {
        self.computed
    }

    /// Rows handed out again instead of being run.
    pub fn reused(&self) -> usize {
        self.reused
    }
}

//! Statistics of search times, as the paper reports them and censored.
//!
//! The paper's tables are over **successful runs only** (reconstruction R16, checked
//! against its figures): max, min, mean and the sample standard deviation (n − 1), next to
//! the number of failed runs. Failed runs have no search time and are never averaged in.
//! Because that hides failures, the censored figures count them too: the median with
//! failures taken as later than any success (it exists while more than half the runs
//! succeed), and the mean with each failure counted at the cap (a lower bound on the true
//! mean).

use serde::{Deserialize, Serialize};

/// Search-time statistics of one method over a set of runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Runs.
    pub runs: usize,
    /// Runs that found every target.
    pub completed: usize,
    /// Runs that did not.
    pub failed: usize,
    /// Longest search time of a completed run.
    pub max: Option<f64>,
    /// Shortest.
    pub min: Option<f64>,
    /// Mean over completed runs.
    pub mean: Option<f64>,
    /// Sample standard deviation over completed runs (n − 1; needs two).
    pub sd: Option<f64>,
    /// Median with failures as +∞ (`None` when half the runs or more failed).
    pub median: Option<f64>,
    /// Mean with every failure counted at the cap.
    pub mean_capped: Option<f64>,
}

impl Summary {
    /// Statistics of search times (`None` for a failed run) under a step cap.
    ///
    /// ```
    /// use somkit_forage::stats::Summary;
    /// let s = Summary::of(&[Some(10), Some(20), None], 217);
    /// assert_eq!((s.completed, s.failed), (2, 1));
    /// assert_eq!(s.mean, Some(15.0));
    /// assert_eq!(s.median, Some(20.0));
    /// assert_eq!(s.mean_capped, Some((10.0 + 20.0 + 217.0) / 3.0));
    /// ```
    pub fn of(times: &[Option<usize>], cap: usize) -> Summary {
        let mut ok: Vec<f64> = times.iter().flatten().map(|&t| t as f64).collect();
        ok.sort_by(f64::total_cmp);
        let (runs, completed) = (times.len(), ok.len());
        let mean = (completed > 0).then(|| ok.iter().sum::<f64>() / completed as f64);
        let sd = mean.filter(|_| completed > 1).map(|m| {
            let ss: f64 = ok.iter().map(|t| (t - m) * (t - m)).sum();
            (ss / (completed - 1) as f64).sqrt()
        });
        Summary {
            runs,
            completed,
            failed: runs - completed,
            max: ok.last().copied(),
            min: ok.first().copied(),
            mean,
            sd,
            median: censored_median(&ok, runs),
            mean_capped: (runs > 0).then(|| {
                (ok.iter().sum::<f64>() + ((runs - completed) * cap) as f64) / runs as f64
            }),
        }
    }
}

/// The median of `runs` values of which `sorted` are the finite ones (the rest +∞).
fn censored_median(sorted: &[f64], runs: usize) -> Option<f64> {
    if runs == 0 {
        return None;
    }
    let at = |k: usize| sorted.get(k).copied();
    if runs % 2 == 1 {
        at(runs / 2)
    } else {
        Some((at(runs / 2 - 1)? + at(runs / 2)?) / 2.0)
    }
}

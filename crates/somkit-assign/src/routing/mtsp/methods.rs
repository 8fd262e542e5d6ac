//! Every method by name, run the same way: what the bench and the command line call.

use std::time::{Duration, Instant};

use super::error::{MtspError, Result};
use super::instance::{Evaluation, MtspInstance};
use super::search::{self, Budget, SearchParams};
use super::som::{self, RingParams, TourParams};
use crate::routing::Objective;
use crate::som::KmNeuronParams;

/// The elastic tour's petal balance for min-max in the methods (chosen with
/// `examples/tune_tour.rs` on generated instances: 1.034 of the descent's longest route
/// against 1.039 without, 1.041 at 2).
pub const TOUR_BALANCE: f64 = 1.0;

/// The elastic tour's runs in the methods: the best of 24 short runs, each with its petals
/// turned by a seeded angle (chosen with `examples/tune_tour.rs` on generated instances,
/// 200 and 500 cities: the longest route 0.9875 of the descent's, against 1.0014 for the
/// best of 4 runs of 300 epochs, the same time as 12 runs of 100; see
/// [`TOUR_EPOCHS`]).
pub const TOUR_RUNS: usize = 24;

/// The elastic tour's epochs per run in the methods (100: shorter runs and more of them
/// gave more than longer ones: best of 12 × 100 epochs 0.9931, of 4 × 300 1.0014, of
/// 12 × 300 0.9935, of 24 × 50 0.9920).
pub const TOUR_EPOCHS: usize = 100;

/// A routing method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Construction, local search, then the iterated search within the budget.
    Baseline,
    /// Construction and local search only.
    Descent,
    /// The K·M-neuron SOM, as it comes (its workload term on for min-max, off for min-sum).
    KmSom,
    /// The K·M-neuron SOM followed by the local search.
    KmSomLs,
    /// The elastic-ring SOM, as it comes (its ring competition on for min-max, off for
    /// min-sum).
    RingSom,
    /// The elastic-ring SOM followed by the local search.
    RingSomLs,
    /// The elastic tour: one SOM ring through every city (pinned to the depot at m
    /// neurons for min-max, the petals balanced), cut into m routes by the exact split for
    /// the objective; the best of [`TOUR_RUNS`] seeds of [`TOUR_EPOCHS`] epochs each (for
    /// min-max each run turns the petals' start by a seeded angle).
    TourSom,
    /// The elastic tour followed by the local search.
    TourSomLs,
}

impl Method {
    /// Every method, in the order of the tables.
    pub const ALL: [Method; 8] = [
        Method::Baseline,
        Method::Descent,
        Method::KmSom,
        Method::KmSomLs,
        Method::RingSom,
        Method::RingSomLs,
        Method::TourSom,
        Method::TourSomLs,
    ];

    /// The method's name (what [`str::parse`] reads).
    pub fn name(self) -> &'static str {
        match self {
            Method::Baseline => "baseline",
            Method::Descent => "descent",
            Method::KmSom => "som-km",
            Method::KmSomLs => "som-km+ls",
            Method::RingSom => "som-ring",
            Method::RingSomLs => "som-ring+ls",
            Method::TourSom => "som-tour",
            Method::TourSomLs => "som-tour+ls",
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Method {
    type Err = MtspError;

    /// ```
    /// use somkit_assign::routing::mtsp::Method;
    /// assert_eq!("som-ring+ls".parse::<Method>()?, Method::RingSomLs);
    /// assert!("sa".parse::<Method>().is_err());
    /// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
    /// ```
    fn from_str(s: &str) -> Result<Self> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| MtspError::InvalidParameter {
                name: "method",
                value: s.to_string(),
                reason:
                    "one of baseline, descent, som-km, som-km+ls, som-ring, som-ring+ls, som-tour, \
                         som-tour+ls",
            })
    }
}

/// How to run a method.
#[derive(Debug, Clone, PartialEq)]
pub struct RunParams {
    /// What is minimised.
    pub objective: Objective,
    /// The baseline's budget (the other methods run to their own end).
    pub budget: Budget,
    /// Seed of every random choice.
    pub seed: u64,
}

/// What a method gave.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// The method.
    pub method: Method,
    /// One list of cities per salesman (depot left out), checked valid.
    pub routes: Vec<Vec<usize>>,
    /// Their evaluation.
    pub evaluation: Evaluation,
    /// Iterations of the iterated search (baseline only, else 0).
    pub iterations: u64,
    /// Cities moved to repair a SOM's routes (else 0).
    pub repaired: usize,
    /// Wall-clock time.
    pub elapsed: Duration,
}

/// Runs `method` on `inst`; the routes are checked before they are returned.
///
/// ```
/// use somkit_assign::routing::mtsp::{methods::{self, Method, RunParams}, search::Budget, Metric, MtspInstance};
/// use somkit_assign::{routing::Objective, Point};
/// let pts: Vec<Point> = (0..20).map(|i| Point::new((i * 7 % 11) as f64, (i * 5 % 13) as f64)).collect();
/// let inst = MtspInstance::new("demo", pts, Metric::Euclidean, 2)?;
/// let params = RunParams { objective: Objective::MinMax, budget: Budget::iterations(50), seed: 3 };
/// for method in Method::ALL {
///     let out = methods::run(&inst, method, &params)?;
///     assert_eq!(inst.check(&out.routes)?, out.evaluation);
/// }
/// # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
/// ```
pub fn run(inst: &MtspInstance, method: Method, params: &RunParams) -> Result<RunOutcome> {
    let started = Instant::now();
    let obj = params.objective;
    let (routes, iterations, repaired) = match method {
        Method::Baseline | Method::Descent => {
            let budget = match method {
                Method::Descent => Budget::iterations(0),
                _ => params.budget,
            };
            let out = search::solve(inst, &SearchParams::new(obj, budget).with_seed(params.seed))?;
            (out.routes, out.iterations, 0)
        }
        Method::KmSom | Method::KmSomLs => {
            // The workload term balances the paths: for min-max only.
            let som_params = KmNeuronParams {
                workload: match obj {
                    Objective::MinMax => 1.0,
                    Objective::TotalLength => 0.0,
                },
                ..KmNeuronParams::default().with_seed(params.seed)
            };
            let out = som::km_neuron(inst, &som_params)?;
            (out.routes, 0, out.repaired)
        }
        Method::RingSom | Method::RingSomLs => {
            let ring_params = RingParams {
                seed: params.seed,
                balance: match obj {
                    Objective::MinMax => 1.0,
                    Objective::TotalLength => 0.0,
                },
                ..RingParams::default()
            };
            let out = som::ring(inst, &ring_params)?;
            (out.routes, 0, out.repaired)
        }
        Method::TourSom | Method::TourSomLs => {
            // The flower of m petals, balanced, for min-max; one free ring for min-sum.
            // The best of TOUR_RUNS short runs (seeds seed, seed + 1, ...), their time
            // counted; for min-max each run turns the petals' start.
            let minmax = obj == Objective::MinMax;
            let tour_params = TourParams {
                seed: params.seed,
                petals: minmax,
                balance: if minmax { TOUR_BALANCE } else { 0.0 },
                spin: minmax,
                epochs: TOUR_EPOCHS,
                runs: TOUR_RUNS,
                ..TourParams::default()
            };
            let out = som::tour(inst, obj, &tour_params)?;
            (out.routes, 0, out.repaired)
        }
    };
    let routes = match method {
        Method::KmSomLs | Method::RingSomLs | Method::TourSomLs => {
            search::improve(inst, obj, routes)?.0
        }
        _ => routes,
    };
    let evaluation = inst.check(&routes)?;
    Ok(RunOutcome {
        method,
        routes,
        evaluation,
        iterations,
        repaired,
        elapsed: started.elapsed(),
    })
}

//! Every arrangement of one instance: the distribution of their costs, where the optimum,
//! the SOM and a random arrangement stand in it, the normality test, and the histogram
//! and QQ pictures. Used by `somkit enumerate` and by `somkit reproduce`'s cases.

use std::time::Instant;

use anyhow::{Context, Result};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use somkit_assign::enumerate::{all_costs, enumerate, Enumeration, EnumerationOptions};
use somkit_assign::random::{random_assignment, RandomAssigner};
use somkit_assign::som::{KNeuronParams, KNeuronSom};
use somkit_assign::{exact, stats, AssignError, Assignment, Instance};
use somkit_viz::{draw_histogram, draw_qq, HistogramOptions, Marker, QqOptions};

use crate::output::OutDir;
use crate::table::small;

/// Arrangements up to which the normality test uses every cost; above, a random sample.
pub const POPULATION_LIMIT: u128 = 2_000_000;
/// Size of the random sample tested above [`POPULATION_LIMIT`].
pub const SAMPLE_SIZE: usize = 100_000;
/// Largest number of points drawn on the QQ plot.
const QQ_POINTS: usize = 2_000;

/// A solution and where it stands among all arrangements.
#[derive(Debug, Clone, Serialize)]
pub struct Ranked {
    pub cost: f64,
    /// One target index per robot.
    pub assignment: Vec<usize>,
    /// Arrangements strictly cheaper.
    pub cheaper: u64,
    /// Exact percentile: 100 · cheaper / count.
    pub percentile: f64,
    /// z-score (cost − mean) / std; `None` when every arrangement costs the same.
    pub z_score: Option<f64>,
    /// The normal approximation of the percentile, 100 · Φ(z); `None` without a z-score.
    pub normal_percentile: Option<f64>,
}

/// The histogram as written to JSON.
#[derive(Debug, Clone, Serialize)]
pub struct HistogramOut {
    /// Lower edge of the first bin.
    pub lo: f64,
    /// Upper edge of the last bin.
    pub hi: f64,
    /// Width of a bin.
    pub bin_width: f64,
    /// The bins + 1 edges.
    pub edges: Vec<f64>,
    /// Arrangements per bin.
    pub counts: Vec<u64>,
}

/// The Anderson–Darling result as written to JSON. The numbers are `None` (`null`) when
/// the test cannot run: fewer than 3 arrangements, or every arrangement costs the same;
/// the reading then says why.
#[derive(Debug, Clone, Serialize)]
pub struct NormalityOut {
    /// What was tested: every arrangement's cost, or a random sample of them.
    pub sample: String,
    pub n: usize,
    /// A².
    pub statistic: Option<f64>,
    /// A*² (small-sample adjusted).
    pub adjusted: Option<f64>,
    /// p-value under the null hypothesis that the costs are normal.
    pub p_value: Option<f64>,
    /// Whether normality is rejected at the 5 % level (p < 0.05).
    pub rejects_normality_at_5_percent: Option<bool>,
    /// The reading in words.
    pub reading: String,
}

/// Everything `somkit enumerate` computes.
#[derive(Debug, Clone, Serialize)]
pub struct EnumerationSummary {
    /// Robots K.
    pub robots: usize,
    /// Targets M.
    pub targets: usize,
    /// Number of arrangements M!·S(K, M).
    pub count: u64,
    /// Cheapest arrangement's cost.
    pub min: f64,
    /// Dearest arrangement's cost.
    pub max: f64,
    pub mean: f64,
    /// Standard deviation of the cost (population).
    pub std: f64,
    pub histogram: HistogramOut,
    /// Anderson–Darling normality test.
    pub anderson_darling: NormalityOut,
    pub optimum: Ranked,
    pub som: Ranked,
    pub som_epochs: usize,
    /// A uniformly random arrangement.
    pub random: Ranked,
    /// Hoeffding's closed-form mean and standard deviation (K = M only).
    pub hoeffding: Option<(f64, f64)>,
    /// Seconds the enumeration took.
    pub enumeration_seconds: f64,
    /// Normal QQ data (theoretical, observed), thinned to at most 2,000 points.
    #[serde(skip)]
    pub qq: Vec<(f64, f64)>,
}

/// Enumerates the instance and ranks the optimum, the SOM and a random arrangement.
pub fn analyse(
    inst: &Instance,
    bins: usize,
    limit: u128,
    params: &KNeuronParams,
    seed: u64,
) -> Result<EnumerationSummary> {
    check_enumerable(inst)?;
    let som = KNeuronSom::new(params.clone())?
        .solve(inst)
        .context("the SOM failed")?;
    let opt = exact::solve(inst).context("the exact solver failed")?;
    let rnd = random_assignment(inst, seed).context("cannot draw a random arrangement")?;
    let opts = EnumerationOptions::default()
        .bins(bins)
        .limit(limit)
        .query(opt.assignment.clone())
        .query(som.assignment.clone())
        .query(rnd.clone());
    let start = Instant::now();
    let e = enumerate(inst, &opts).context("cannot enumerate the arrangements")?;
    let seconds = start.elapsed().as_secs_f64();
    let costs = tested_costs(inst, seed)?;
    let h = &e.histogram;
    Ok(EnumerationSummary {
        robots: inst.num_robots(),
        targets: inst.num_targets(),
        count: e.count as u64,
        min: e.min,
        max: e.max,
        mean: e.mean,
        std: e.std_dev,
        histogram: HistogramOut {
            lo: h.lo,
            hi: h.hi,
            bin_width: h.bin_width(),
            edges: h.edges(),
            counts: h.counts.clone(),
        },
        anderson_darling: normality(&costs),
        optimum: ranked(&e, 0, &opt.assignment),
        som: ranked(&e, 1, &som.assignment),
        som_epochs: som.epochs,
        random: ranked(&e, 2, &rnd),
        hoeffding: (inst.num_robots() == inst.num_targets())
            .then(|| stats::hoeffding(inst).map(|(m, v)| (m, v.sqrt())))
            .transpose()?,
        enumeration_seconds: seconds,
        qq: thinned_qq(&costs.values),
    })
}

/// Where the `i`-th queried arrangement `a` stands.
fn ranked(e: &Enumeration, i: usize, a: &Assignment) -> Ranked {
    let r = &e.ranks[i];
    let z = (e.std_dev > 0.0).then(|| stats::z_score(r.cost, e.mean, e.std_dev));
    Ranked {
        cost: r.cost,
        assignment: a.targets().to_vec(),
        cheaper: r.cheaper,
        percentile: r.percentile(),
        z_score: z,
        normal_percentile: z.map(|z| 100.0 * stats::normal_cdf(z)),
    }
}

/// The costs the normality test sees, and what they are.
struct TestedCosts {
    values: Vec<f64>,
    what: String,
}

/// Every arrangement's cost up to [`POPULATION_LIMIT`] arrangements, else a seeded random
/// sample of [`SAMPLE_SIZE`].
fn tested_costs(inst: &Instance, seed: u64) -> Result<TestedCosts> {
    match all_costs(inst, POPULATION_LIMIT) {
        Ok(values) => {
            return Ok(TestedCosts {
                values,
                what: "every arrangement".to_string(),
            })
        }
        Err(AssignError::TooManyArrangements { .. }) => {}
        Err(e) => return Err(e.into()),
    }
    let sampler = RandomAssigner::new(inst)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(7);
    Ok(TestedCosts {
        values: (0..SAMPLE_SIZE)
            .map(|_| sampler.sample(&mut rng).cost(inst))
            .collect(),
        what: format!("a random sample of {SAMPLE_SIZE} arrangements"),
    })
}

/// Refuses, naming the reason, an instance with fewer robots than targets (or than the
/// demands ask for).
fn check_enumerable(inst: &Instance) -> Result<()> {
    inst.check_cover()
        .context("cannot enumerate the arrangements: every target needs a robot")
}

/// The Anderson–Darling test of the costs, with its reading in words; when the test cannot
/// run (fewer than 3 costs, or all equal), no numbers and the reason.
fn normality(costs: &TestedCosts) -> NormalityOut {
    let not_run = |why: String| NormalityOut {
        sample: costs.what.clone(),
        n: costs.values.len(),
        statistic: None,
        adjusted: None,
        p_value: None,
        rejects_normality_at_5_percent: None,
        reading: format!("not run: {why}"),
    };
    let (lo, hi) = costs
        .values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &c| {
            (lo.min(c), hi.max(c))
        });
    if costs.values.len() < 3 {
        return not_run(format!(
            "the test needs at least 3 arrangements, the instance has {}",
            costs.values.len()
        ));
    }
    if lo == hi {
        return not_run(format!("every arrangement costs the same ({lo})"));
    }
    let ad = match stats::anderson_darling(&costs.values) {
        Ok(ad) => ad,
        Err(e) => return not_run(e.to_string()),
    };
    let rejects = ad.rejects_normality(0.05);
    let reading = if rejects {
        format!(
            "p = {} < 0.05: the costs are not normal (normality is rejected)",
            small(ad.p_value)
        )
    } else {
        format!("p = {} ≥ 0.05: no evidence against normality (it is not rejected, which does not prove it)", small(ad.p_value))
    };
    NormalityOut {
        sample: costs.what.clone(),
        n: ad.n,
        statistic: Some(ad.statistic),
        adjusted: Some(ad.adjusted),
        p_value: Some(ad.p_value),
        rejects_normality_at_5_percent: Some(rejects),
        reading,
    }
}

/// The normal QQ points of `costs`, thinned to at most [`QQ_POINTS`].
fn thinned_qq(costs: &[f64]) -> Vec<(f64, f64)> {
    let all = stats::qq_normal(costs);
    let stride = all.len().div_ceil(QQ_POINTS).max(1);
    all.iter()
        .step_by(stride)
        .map(|q| (q.theoretical, q.observed))
        .collect()
}

/// Draws the histogram (with markers) and the QQ plot; returns their file names.
pub fn draw(out: &OutDir, prefix: &str, r: &EnumerationSummary) -> Result<(String, String)> {
    let markers = [
        Marker {
            x: r.optimum.cost,
            name: format!("optimum {:.2}", r.optimum.cost),
        },
        Marker {
            x: r.som.cost,
            name: format!("SOM {:.2}", r.som.cost),
        },
        Marker {
            x: r.random.cost,
            name: format!("random {:.2}", r.random.cost),
        },
        Marker {
            x: r.mean,
            name: format!("mean {:.2}", r.mean),
        },
    ];
    let title = format!(
        "All {} arrangements of {} robots to {} targets",
        r.count, r.robots, r.targets
    );
    let hist = out.picture(&format!("{prefix}histogram"), |p| {
        draw_histogram(
            p,
            &r.histogram.edges,
            &r.histogram.counts,
            &markers,
            &HistogramOptions {
                title: title.clone(),
                x_label: "total travelling distance".into(),
                y_label: "arrangements".into(),
                ..HistogramOptions::default()
            },
        )
    })?;
    let (t, s): (Vec<f64>, Vec<f64>) = r.qq.iter().copied().unzip();
    let qq = out.picture(&format!("{prefix}qq"), |p| {
        draw_qq(
            p,
            &t,
            &s,
            &QqOptions {
                title: match (r.anderson_darling.statistic, r.anderson_darling.p_value) {
                    (Some(a2), Some(p)) => {
                        format!("Normal QQ plot, A² = {a2:.3}, p = {}", small(p))
                    }
                    _ => "Normal QQ plot (no normality test)".to_string(),
                },
                x_label: "standard normal quantile".into(),
                y_label: "total travelling distance".into(),
                ..QqOptions::default()
            },
        )
    })?;
    Ok((hist, qq))
}

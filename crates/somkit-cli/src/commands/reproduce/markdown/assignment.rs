//! The sections on task assignment: the report's 3 × 3 and 7 × 7 cases, and the SOM over
//! many random instances.

use somkit_assign::compare::MethodSummary;
use somkit_assign::stats;

use super::{minus, pct};
use crate::commands::reproduce::experiments::Case;
use crate::commands::reproduce::published::{CASE3, CASE7};
use crate::commands::reproduce::ReproduceResult;
use crate::markdown::Markdown;
use crate::table::{num, Table};

/// Figures 4.7 and 4.8, Table 4.2.
pub fn case3(md: &mut Markdown, c: &Case) {
    let n = CASE3.figures;
    md.heading(2, "Figures 4.7 and 4.8, Table 4.2 — 3 robots and 3 targets");
    md.para(
        "The report's instance was not published; ours is a seeded random instance on the same \
         8 × 8 plane, so the costs differ while the comparison (optimum against SOM against a \
         random arrangement) is the same.",
    );
    md.table(&arrangements_table(c));
    md.table(&case3_table(c));
    md.images(
        &[
            (
                format!("Figure {}: exact optimum", n.assignment),
                format!("assign/{}", c.files.exact),
            ),
            (
                format!("Figure {}: SOM", n.assignment),
                format!("assign/{}", c.files.som),
            ),
        ],
        460,
    );
    md.image(
        &format!("Figure {}: all arrangements", n.histogram),
        &format!("assign/{}", c.files.histogram),
    );
}

/// Every arrangement of the 3 × 3 case with its cost, the optimum marked.
fn arrangements_table(c: &Case) -> Table {
    let mut t = Table::new(["arrangement", "R0", "R1", "R2", "cost"]);
    for (i, (a, cost)) in c.arrangements.iter().enumerate() {
        let mark = if a == &c.solutions.exact.assignment {
            " (optimum)"
        } else {
            ""
        };
        t.row([
            format!("Arrangement{}{mark}", i + 1),
            format!("T{}", a[0]),
            format!("T{}", a[1]),
            format!("T{}", a[2]),
            num(*cost, 3),
        ]);
    }
    t
}

fn case3_table(c: &Case) -> Table {
    let (e, s) = (&c.enumeration, &c.solutions);
    let mut t = Table::new(["quantity", "report", "ours"]);
    t.row([
        "optimum (brute force / exact)".to_string(),
        CASE3.optimum.to_string(),
        num(s.exact.cost, 3),
    ])
    .row([
        "SOM cost".to_string(),
        CASE3.som.to_string(),
        format!(
            "{} (paper defaults), {} (report preset)",
            num(s.som.cost, 3),
            num(s.preset.cost, 3)
        ),
    ])
    .row([
        "SOM travelled (trajectories)".to_string(),
        "—".into(),
        s.som.travelled.map_or("—".into(), |v| num(v, 3)),
    ])
    .row([
        "mean over all arrangements".to_string(),
        format!(
            "{} (Eq. 4.1; its rounded terms average {})",
            CASE3.mean, CASE3.mean_of_rounded_terms
        ),
        num(e.mean, 3),
    ])
    .row([
        "mean / SOM".to_string(),
        format!(
            "{} ({}/{} is in fact {:.2})",
            CASE3.mean_over_som,
            CASE3.mean,
            CASE3.som,
            CASE3.mean / CASE3.som
        ),
        num(e.mean / s.som.cost, 2),
    ]);
    t
}

/// The z-score of the 7 × 7 case's SOM, from the report's own numbers, done right.
pub(super) fn corrected_z() -> f64 {
    stats::z_score(CASE7.som, CASE7.mean, CASE7.std)
}

/// Figures 4.9 to 4.11.
pub fn case7(md: &mut Markdown, c: &Case) {
    let n = CASE7.figures;
    let cheaper = 100.0 * stats::normal_cdf(corrected_z());
    md.heading(2, "Figures 4.9 to 4.11 — 7 robots and 7 targets");
    md.para(&format!(
        "Again a seeded random instance of the report's size on an 8 × 8 plane. The report's \
         z-score divides the SOM's cost by −σ without subtracting the mean; with its own numbers \
         the z-score is ({} − {})/{} = {}, which puts the SOM at about the best {:.1} % \
         (better than about {:.1} % of arrangements), not {} %. The Anderson–Darling test's null \
         hypothesis is normality, so rejecting it is evidence *against* a normal distribution — \
         the report reads it the other way round. And −2.576 is the two-sided 99 % point of the \
         normal distribution, not 'six sigma'.",
        CASE7.som,
        CASE7.mean,
        CASE7.std,
        minus(format!("{:.2}", corrected_z())),
        cheaper,
        100.0 - cheaper,
        CASE7.better_than,
    ));
    let mut t = Table::new(["quantity", "report", "report, corrected", "ours"]);
    case7_costs(&mut t, c);
    case7_ranks(&mut t, c);
    md.table(&t);
    let image = |alt: String, file: &str| (alt, format!("assign/{file}"));
    let row = [
        image(
            format!("Figure {}: exact optimum", n.assignment),
            &c.files.exact,
        ),
        image(format!("Figure {}: SOM", n.assignment), &c.files.som),
        image(
            format!("Figure {}: SOM, report preset", n.assignment),
            &c.files.preset,
        ),
    ];
    md.images(&row, 320);
    let row = [
        image(
            format!("Figure {}: all arrangements", n.histogram),
            &c.files.histogram,
        ),
        image(format!("Figure {}: normal QQ plot", n.qq), &c.files.qq),
    ];
    md.images(&row, 460);
}

/// The 7 × 7 case's rows on the costs: count, optimum, SOM, mean, standard deviation.
fn case7_costs(t: &mut Table, c: &Case) {
    let (e, s) = (&c.enumeration, &c.solutions);
    t.row([
        "arrangements".to_string(),
        CASE7.arrangements.to_string(),
        format!("{} = 7!", CASE7.arrangements),
        e.count.to_string(),
    ])
    .row([
        "optimum".to_string(),
        CASE7.optimum.to_string(),
        "—".into(),
        num(s.exact.cost, 3),
    ])
    .row([
        "SOM cost".to_string(),
        CASE7.som.to_string(),
        "—".into(),
        format!(
            "{} (paper defaults), {} (report preset)",
            num(s.som.cost, 3),
            num(s.preset.cost, 3)
        ),
    ])
    .row([
        "mean μ".to_string(),
        CASE7.mean.to_string(),
        "—".into(),
        format!(
            "{} (Hoeffding's closed form: {})",
            num(e.mean, 3),
            e.hoeffding.map_or("—".into(), |h| num(h.0, 3))
        ),
    ])
    .row([
        "standard deviation σ".to_string(),
        CASE7.std.to_string(),
        "—".into(),
        format!(
            "{} (closed form: {})",
            num(e.std, 3),
            e.hoeffding.map_or("—".into(), |h| num(h.1, 3))
        ),
    ]);
}

/// The 7 × 7 case's rows on where the SOM stands: z-score, shares, normality.
fn case7_ranks(t: &mut Table, c: &Case) {
    let e = &c.enumeration;
    let ad = &e.anderson_darling;
    let corrected = corrected_z();
    t.row([
        "z-score of the SOM".to_string(),
        minus(format!(
            "{} = {}/(-{})",
            CASE7.z_score, CASE7.som, CASE7.std_rounded
        )),
        format!(
            "{corrected:.2} = ({} − {})/{}",
            CASE7.som, CASE7.mean, CASE7.std
        ),
        num(e.som.z_score.unwrap_or(f64::NAN), 2),
    ])
    .row([
        "share of arrangements cheaper than the SOM".to_string(),
        format!(
            "{} % (from z = {})",
            CASE7.share_cheaper,
            minus(CASE7.z_score.to_string())
        ),
        format!(
            "{:.2} % (normal approximation)",
            100.0 * stats::normal_cdf(corrected)
        ),
        format!(
            "{:.2} % exact ({} % normal approximation)",
            e.som.percentile,
            num(e.som.normal_percentile.unwrap_or(f64::NAN), 2)
        ),
    ])
    .row([
        "report preset: share cheaper".to_string(),
        "—".into(),
        "—".into(),
        format!("{:.2} %", c.preset_percentile),
    ])
    .row([
        "Anderson–Darling".to_string(),
        "'reject H0 at 0.005, so normal'".into(),
        "rejecting H0 means not normal".into(),
        match ad.statistic {
            Some(a2) => format!("A² = {a2:.3} over {}: {}", ad.sample, ad.reading),
            None => format!("over {}: {}", ad.sample, ad.reading),
        },
    ]);
}

fn comparison_table(methods: &[MethodSummary]) -> Table {
    let mut t = Table::new([
        "method",
        "mean cost",
        "mean gap",
        "worst gap",
        "optimal",
        "feasible by dynamics",
        "nearest target feasible",
        "mean epochs",
        "mean ms",
    ]);
    for m in methods {
        t.row([
            m.name.clone(),
            num(m.mean_cost, 3),
            pct(m.mean_gap),
            pct(m.worst_gap),
            pct(m.share_optimal),
            pct(m.feasible_by_dynamics),
            pct(m.nearest_feasible),
            num(m.mean_epochs, 1),
            num(1000.0 * m.mean_seconds, 3),
        ]);
    }
    t
}

/// Beyond the report: the SOM against the optimum over many random instances.
pub fn comparisons(md: &mut Markdown, r: &ReproduceResult) {
    md.heading(2, "Beyond the report — the SOM on many random instances");
    md.para(&format!(
        "One instance says little, so here are {} seeded random instances per size on the \
         8 × 8 plane. 'Gap' is (cost − optimum)/optimum; 'feasible by dynamics' is the share of \
         runs whose SOM dynamics alone left every robot on a distinct target (the others are \
         completed to a feasible assignment and the extra travel counted); 'nearest target \
         feasible' is what the report's code would have ended with by sending every robot to \
         its nearest target. The report preset has no snapping (η = 0), so its robots end \
         near, never exactly on, a target, and every one of its runs is completed.",
        r.plan.instances
    ));
    md.heading(3, "3 robots, 3 targets");
    md.table(&comparison_table(&r.comparison3));
    md.heading(3, "7 robots, 7 targets");
    md.table(&comparison_table(&r.comparison7));
}

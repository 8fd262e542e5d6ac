//! `REPORT.md`: one function per section, each setting the course report's numbers
//! ([`super::published`]) beside ours and embedding our pictures by relative links.

mod assignment;
mod forage;
mod maps;
mod shooting;

pub(super) use shooting::folder;

use super::published::CASE7;
use super::runner::seconds_table;
use super::ReproduceResult;
use crate::markdown::Markdown;
use crate::table::{num, small, Table};

/// A number's text with its minus signs typeset as − (U+2212).
fn minus(text: String) -> String {
    text.replace('-', "−")
}

/// A share in percent, one decimal.
fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// The text of `REPORT.md`.
pub fn document(r: &ReproduceResult, total_seconds: f64) -> String {
    let mut md = Markdown::new();
    let setting = if r.plan.quick {
        "quick (reduced) setting"
    } else {
        "full setting"
    };
    md.heading(1, "somkit reproduction of the course report");
    md.para(&format!(
        "Every experiment of the report *Self-organizing maps and robot task assignment* \
         (sections 1.2, 3.1 and 4.1–4.3), rerun by `somkit reproduce` in the {setting} with seed {} \
         on {} threads in {:.1} s. Each table sets the report's number beside ours; every \
         picture is embedded below and lies beside this file. All numbers are also in \
         `reproduce.json`.",
        r.plan.seed, r.threads, total_seconds
    ));
    if r.plan.quick {
        md.para(
            "**Quick setting:** fewer epochs, digits, seeds and instances than the report; \
                 run `somkit reproduce` without `--quick` for the full experiments.",
        );
    }
    table_1_1(&mut md, r);
    maps::greys(&mut md, &r.colours);
    maps::sixteen(&mut md, &r.colours);
    maps::rates(&mut md, &r.colours);
    maps::mnist(&mut md, &r.digits);
    assignment::case3(&mut md, &r.case3);
    assignment::case7(&mut md, &r.case7);
    assignment::comparisons(&mut md, r);
    forage::section(&mut md, &r.forage);
    shooting::section(&mut md, &r.shooting);
    errata(&mut md);
    md.heading(2, "Run time");
    md.para(
        "The parts are independent and run at the same time on the available cores (their \
         results are those of one part after the other), so their times add up to more than \
         the total.",
    );
    md.table(&seconds_table(&r.seconds, total_seconds));
    md.finish().to_string()
}

fn table_1_1(md: &mut Markdown, r: &ReproduceResult) {
    md.heading(
        2,
        "Table 1.1 — how many arrangements, and how long enumerating them takes",
    );
    md.para(
        "An arrangement gives every robot one target and every target at least one robot: a \
         surjection, of which there are M!·S(K, M) (S: Stirling numbers of the second kind). \
         The report's counts are right, but its formula (1.4), K!/(K−M)!·M^(K−M), overcounts \
         (it counts an arrangement once for every way of choosing which robots 'cover' the \
         targets). Our times are for streaming every arrangement of a seeded random instance \
         (with exact minimum, maximum, mean, variance and a histogram); the report's are its \
         Python brute force on an i7-9700K. The exact optimum itself needs no enumeration: it \
         is a linear assignment problem solved in O(K³) (last column), so the problem is \
         polynomial, not NP-complete as the report says.",
    );
    let mut t = Table::new([
        "M",
        "K",
        "report χ",
        "report formula K!/(K−M)!·M^(K−M)",
        "ours M!·S(K,M)",
        "report H",
        "ours log₂χ",
        "report time (s)",
        "our enumeration (s)",
        "our exact solver (s)",
    ]);
    for row in &r.table_1_1 {
        t.row([
            row.m.to_string(),
            row.k.to_string(),
            row.report_count.map_or("—".into(), |c| c.to_string()),
            row.report_formula.to_string(),
            row.count.to_string(),
            row.report_entropy.map_or("—".into(), |h| num(h, 3)),
            num(row.entropy, 3),
            row.report_seconds.map_or("—".into(), |s| s.to_string()),
            small(row.seconds),
            small(row.exact_seconds),
        ]);
    }
    md.table(&t);
    let agree = r.table_1_1.iter().all(|x| x.optimum_agrees);
    md.para(&format!(
        "The enumerated minimum equals the exact solver's optimum on every row: {}. The rows \
         with K = M are beyond the report's table (it names 8 robots and 8 tasks as its limit).",
        if agree { "yes" } else { "**no**" }
    ));
}

fn errata(md: &mut Markdown) {
    md.heading(2, "What the report got wrong, and what somkit does instead");
    let z_score = format!(
        "The z-score must subtract the mean: (x − μ)/σ, giving {}, not {}, for the 7 × 7 case.",
        minus(format!("{:.2}", assignment::corrected_z())),
        minus(CASE7.z_score.to_string())
    );
    md.bullets([
        "Formula (1.4), K!/(K−M)!·M^(K−M), overcounts the arrangements; its table's numbers are \
         M!·S(K, M), which is what we count.",
        "The problem is not NP-complete: with K ≥ M it is a linear assignment problem, solved \
         exactly in O(K³).",
        z_score.as_str(),
        "The Anderson–Darling test's null hypothesis is normality: a small p-value is evidence \
         against it. And 2.576 is the two-sided 99 % normal quantile, not 'six sigma'.",
        "The topographic error counts the samples whose best and second-best units are *not* \
         neighbours.",
        "The SOM's neighbourhood is exp(−d²/G(t)²) (the report drops the square), and its \
         workload term (Zhu & Yang's K·M-neuron SOM) is (L_k − V)/(1 + V), not (L + V)/(1 + V).",
        "The report's code stops after 8 epochs and can leave a robot off target or two robots \
         on one target; every somkit SOM run ends feasible and says when a completion was needed \
         (see the comparison above).",
        "Section 3.1's neighbour update evaluates the neighbourhood at distance 0; a direct \
         neighbour is at distance 1.",
    ]);
}

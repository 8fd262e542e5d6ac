//! The foraging section of `REPORT.md`: Ni & Yang's Tables 2–4 and §5 beside ours.

use somkit_forage::experiment::{Experiment, ExperimentResult};
use somkit_forage::paper::{RT_MEANS, WEIGHT_MEANS};
use somkit_forage::Method;

use crate::experiments::forage::{beside_paper, paper_table, summary_table, ForageReproduction};
use crate::markdown::Markdown;
use crate::table::{num, Table};

/// The foraging section: Ni & Yang's Tables 2–4 and §5 beside the runs of `somkit-forage`.
pub(super) fn section(md: &mut Markdown, f: &ForageReproduction) {
    md.heading(
        2,
        "Foraging in unknown environments — Ni & Yang (2012), Tables 2–4 and §5",
    );
    md.para(&format!(
        "Three robots search a 20 × 30 grid for six targets they know only the number of \
         (`somkit-forage`). FCGA is the paper's fuzzy-logic chaos GA, PCGA its pure chaos GA, \
         Random the random-search baseline (the best of K = 3 joint moves, calibrated against \
         Table 2); the SOM oracle is given the targets at step 0, the sensed SOM assigns them \
         once sensed. {} seeded layouts per experiment, the same for every method. As in the \
         paper, max, min, mean and SD are over the successful runs and the failed runs (a \
         target still unfound at the cap) are counted apart; the censored columns count them \
         too. *Faithful* is the specification's reading of every open point; *tuned* adds \
         reach radius 1, circular u2 (F1) and one-sided u1 (F3), a field floor of 2 in FCGA's \
         fuzzy product (its dispersal terms then rank moves where nothing is sensed), u3 on \
         six districts of 10 × 10 cells (N_d = 6, inside the paper's \"from 2 to 9\"; with \
         four a robot near a target in another robot's quarter does not step in) and, for \
         both GAs, the magnitude premature test and the best chromosome of the step, chosen \
         on seeds apart from the reported one. The crate README explains why the faithful \
         reading fails (the plateau of eq. 1, the codes' difference in u2, the sharp \
         self-adapted u1 and the centre pull of eq. 17) and gives the intermediate repaired \
         reading and the sensitivity runs of both.",
        f.runs
    ));
    for (label, results) in [("faithful", &f.tables), ("tuned", &f.tables_tuned)] {
        for r in results {
            experiment(md, r, label);
        }
    }
    sensitivity(md, f);
}

fn experiment(md: &mut Markdown, r: &ExperimentResult, label: &str) {
    md.heading(3, &format!("{} ({label})", r.title));
    if let Some(paper) = paper_table(r) {
        md.para(&format!(
            "{} of the paper (10 runs) beside ours ({} runs):",
            paper.name, r.runs
        ));
        md.table(&beside_paper(r, paper));
    }
    md.table(&summary_table(r));
}

fn mean_failed(r: Option<&ExperimentResult>) -> String {
    r.and_then(|r| r.row(Method::Fcga))
        .map_or("–".into(), |row| {
            let s = &row.summary;
            format!(
                "{} / {} of {}",
                s.mean.map_or("–".into(), |m| num(m, 1)),
                s.failed,
                s.runs
            )
        })
}

fn sensitivity(md: &mut Markdown, f: &ForageReproduction) {
    md.heading(3, "Sensitivity (§5): FCGA's mean search time / failed runs");
    md.para(
        "On the layouts of experiment 4.1. The paper's R_t means are printed in its text; its \
         w1/w2 means are read off its Fig. 18 (it prints none).",
    );
    let mut t = Table::new(["setting", "paper (10 runs)", "ours, tuned"]);
    let find = |list: &[ExperimentResult], e: &Experiment| {
        list.iter().find(|r| r.experiment == e.name()).cloned()
    };
    for (r_t, mean, failed) in RT_MEANS {
        let e = Experiment::FieldRadius(r_t);
        t.row([
            format!("R_t = {r_t}"),
            format!("{} / {failed}", num(mean, 1)),
            mean_failed(find(&f.sensitivity_tuned, &e).as_ref()),
        ]);
    }
    for (w1, w2, mean) in WEIGHT_MEANS {
        let e = Experiment::Weights(w1, w2);
        t.row([
            format!("w1 = {w1}, w2 = {w2}"),
            format!("≈ {} / 0", num(mean, 1)),
            mean_failed(find(&f.sensitivity_tuned, &e).as_ref()),
        ]);
    }
    md.table(&t);
}

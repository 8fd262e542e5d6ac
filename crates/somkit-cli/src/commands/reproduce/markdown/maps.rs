//! The sections on maps: the greys of Section 3.1, the 16 colours, the learning rates, and
//! the MNIST experiment.

use super::pct;
use crate::commands::reproduce::published::{self, worked_example};
use crate::experiments::colours::ColoursResult;
use crate::experiments::digits::DigitsResult;
use crate::markdown::Markdown;
use crate::table::{num, Table};

/// Section 3.1 and Figure 3.2.
pub fn greys(md: &mut Markdown, c: &ColoursResult) {
    let w = &c.worked_example;
    md.heading(2, "Section 3.1 and Figure 3.2 — five greys on a 4 × 5 map");
    md.para(&format!(
        "Every unit starts at mid-grey 0.5; online training presents black, dark grey, medium \
         grey, light grey and white in that order for {} epochs with α = 0.3·(1 − t/T), \
         σ = 2·(1 − t/T) and the report's neighbourhood exp(−d²/σ²).",
        c.plan.grey_epochs
    ));
    let mut t = Table::new(["quantity", "report", "ours", "note"]);
    t.row([
        "distance of black to every unit".to_string(),
        worked_example::FIRST_DISTANCE.to_string(),
        num(w.first_distance, 3),
        "√(3·0.5²)".into(),
    ])
    .row([
        "winner after the first update".to_string(),
        worked_example::WINNER.to_string(),
        num(w.winner, 3),
        "0.5 + 0.3·(0 − 0.5)".into(),
    ])
    .row([
        "direct neighbour after the first update".to_string(),
        worked_example::NEIGHBOUR.to_string(),
        num(w.neighbour, 3),
        "the report evaluates h at d = 0; a direct neighbour is at d = 1: 0.5 − 0.15·e^(−1/4)"
            .into(),
    ])
    .row([
        "quantization error at the end".to_string(),
        "—".into(),
        num(c.greys_final_qe, 4),
        String::new(),
    ])
    .row([
        "topographic error at the end".to_string(),
        "—".into(),
        num(c.greys_final_te, 4),
        String::new(),
    ]);
    md.table(&t);
    md.image(
        "Figure 3.2: the greys at epochs 0, 1 and the end",
        &format!("colors/{}", c.files.greys),
    );
    md.image(
        "Figure 3.2: the trained map with the greys' names",
        &format!("colors/{}", c.files.greys_labelled),
    );
}

/// Figures 4.1 and 4.2.
pub fn sixteen(md: &mut Markdown, c: &ColoursResult) {
    let s = c.plan.big_side;
    md.heading(
        2,
        &format!("Figures 4.1 and 4.2 — 16 colours on a {s} × {s} map"),
    );
    md.para(&format!(
        "A random start (uniform in the colours' bounding box), then {} epochs of online \
         training with α = 0.3·(1 − t/T) and σ = {}·(1 − t/T); each colour's name is written on \
         its best-matching unit. Figure 4.2 is a separate run of {} epochs, shown at epochs {:?}.",
        c.plan.big_epochs,
        s / 2,
        c.plan.strip_epochs,
        c.plan.strip_at
    ));
    let mut t = Table::new(["quantity", "report", "ours"]);
    t.row([
        "colours on distinct units".to_string(),
        "16 (by eye)".into(),
        format!("{} of 16", c.big_distinct_units),
    ])
    .row([
        "quantization error".to_string(),
        "—".into(),
        num(c.big_final_qe, 4),
    ])
    .row([
        "topographic error".to_string(),
        "—".into(),
        num(c.big_final_te, 4),
    ]);
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.1, random start",
                format!("colors/{}", c.files.initial),
            ),
            ("Figure 4.1, trained", format!("colors/{}", c.files.trained)),
        ],
        420,
    );
    md.image(
        "Figure 4.2: snapshots",
        &format!("colors/{}", c.files.snapshots),
    );
}

/// Figures 4.3 and 4.4.
pub fn rates(md: &mut Markdown, c: &ColoursResult) {
    let s = c.plan.rate_side;
    md.heading(2, "Figures 4.3 and 4.4 — learning rate against convergence");
    md.para(&format!(
        "{s} × {s} map, 16 colours, σ0 = {}, {} epochs, α = α0·(1 − t/T); the topographic \
         error is the share of colours whose best and second-best units are *not* grid \
         neighbours (the report's definition in the text is inverted). 'Epochs to TE = 0' is \
         the first epoch at which it is zero, averaged over {} seeds (the report ran one).",
        c.plan.rate_sigma, c.plan.rate_epochs, c.plan.seeds
    ));
    let report = |rate: f64| -> String {
        let published = published::EPOCHS_TO_ZERO
            .iter()
            .find(|(r, _)| (r - rate).abs() < 1e-9);
        match published {
            Some((_, epoch)) if (rate - c.plan.fig44_rate).abs() < 1e-9 => {
                format!("{epoch} (Figure 4.4)")
            }
            Some((_, epoch)) => epoch.to_string(),
            None => "—".into(),
        }
    };
    let mut t = Table::new([
        "α0",
        "report: epoch of TE = 0",
        "ours: mean epoch of TE = 0",
        "ours: seeds reaching 0",
    ]);
    for x in &c.rates {
        t.row([
            num(x.rate, 1),
            report(x.rate),
            x.mean_epochs_to_zero.map_or("—".into(), |m| num(m, 2)),
            pct(x.reached),
        ]);
    }
    md.table(&t);
    md.images(
        &[
            (
                "Figure 4.3: topographic error per epoch",
                format!("colors/{}", c.files.te_by_rate),
            ),
            (
                "Figure 4.3: epochs to zero against the learning rate",
                format!("colors/{}", c.files.epochs_to_zero),
            ),
        ],
        460,
    );
    let fig44_report = published::EPOCHS_TO_ZERO
        .iter()
        .find(|(r, _)| (r - c.plan.fig44_rate).abs() < 1e-9)
        .map_or("—".into(), |(_, e)| e.to_string());
    md.para(&format!(
        "Figure 4.4: the map after {} epochs at α0 = {} (the report's text; its caption says \
         0.5) and its topographic error per epoch. Report: zero at epoch {}; ours (seed {}): {}.",
        c.plan.rate_epochs,
        c.plan.fig44_rate,
        fig44_report,
        c.plan.seed,
        c.fig44_epochs_to_zero
            .map_or("not within the run".into(), |e| format!("epoch {e}"))
    ));
    md.images(
        &[
            ("Figure 4.4: map", format!("colors/{}", c.files.fig44_map)),
            (
                "Figure 4.4: topographic error",
                format!("colors/{}", c.files.fig44_te),
            ),
        ],
        460,
    );
}

/// Figures 4.5 and 4.6.
pub fn mnist(md: &mut Markdown, d: &DigitsResult) {
    md.heading(
        2,
        "Figures 4.5 and 4.6 — MNIST feature map and loss per learning-rate schedule",
    );
    md.para(&format!(
        "The report trains on MNIST (60,000 digits; map size not stated) for 100 iterations, \
         which we read as 100 epochs. \
         We train on the first {} of the bundled 10,000 digits (pixels scaled to [0, 1]) and \
         classify the {} held-out ones by the majority label of their best-matching unit. Each \
         online run: {} × {} map, random-sample start, {} epochs, σ from {} to 0.5. The loss is \
         the report's √Σ‖x − w_bmu‖² over the training digits. The report's only number — the \
         exponential schedule's loss 'decreases {} after 100 iterations' — is in units we \
         cannot recover (data size and pixel scale differ), so we give our own decrease beside it.",
        d.plan.train,
        d.plan.test,
        d.plan.side,
        d.plan.side,
        d.plan.epochs,
        d.plan.side as f64 / 2.0,
        published::EXPONENTIAL_LOSS_DECREASE
    ));
    let mut t = Table::new([
        "run",
        "learning rate",
        "loss at start",
        "loss at end",
        "decrease",
        "report's decrease",
        "test accuracy",
        "training s",
    ]);
    for x in &d.runs {
        t.row([
            x.name.clone(),
            x.schedule.clone(),
            num(x.loss[0], 2),
            num(*x.loss.last().unwrap_or(&f64::NAN), 2),
            num(x.loss_decrease, 2),
            if x.name.ends_with("exponential") {
                published::EXPONENTIAL_LOSS_DECREASE.to_string()
            } else {
                "—".into()
            },
            pct(x.test_accuracy),
            num(x.train_seconds, 2),
        ]);
    }
    md.table(&t);
    md.para("The last row goes beyond the report: a larger batch-trained map (Kohonen's batch map, PCA start).");
    md.image(
        "Figure 4.5: feature map",
        &format!("digits/{}", d.files.feature_map),
    );
    md.image(
        "Figure 4.6: loss per epoch",
        &format!("digits/{}", d.files.loss),
    );
    md.images(
        &[
            (
                "U-matrix of the feature map",
                format!("digits/{}", d.files.u_matrix),
            ),
            ("Batch map", format!("digits/{}", d.files.batch_map)),
            ("Batch map hits", format!("digits/{}", d.files.batch_hits)),
        ],
        300,
    );
}

//! The shooting section of `REPORT.md`: Yang et al.'s 59.7 % and 74.7 % beside ours.

use crate::experiments::shooting::{collection_table, results_table, sweep_table, ShootResult};
use crate::markdown::Markdown;
use somkit_soccer::ShotFrame;

/// The folder of a run's pictures, relative to `REPORT.md`.
pub(in crate::commands::reproduce) fn folder(frame: ShotFrame) -> &'static str {
    match frame {
        ShotFrame::Field => "shoot/field",
        ShotFrame::RelativeToGoal => "shoot/relative",
    }
}

fn frame_name(frame: ShotFrame) -> &'static str {
    match frame {
        ShotFrame::Field => "θs in the field frame (the specification's default)",
        ShotFrame::RelativeToGoal => "θs relative to the line from the ball to the goal centre",
    }
}

/// The section.
pub(super) fn section(md: &mut Markdown, runs: &[ShootResult]) {
    md.heading(
        2,
        "Shooting past two defenders — Yang et al. (2007), §4: 59.7 % and 74.7 %",
    );
    md.para(
        "One attacker shoots at the goal past two defenders that face the ball, turn by a random \
         angle when it comes within 1 m and intercept it as differential-drive robots \
         (`somkit-soccer`; the paper gives no field, robot or ball parameters, so each is a \
         named parameter with the specification's value, and the defenders' speed is \
         calibrated so that random shots score 59.7 %). Random shots between the posts are the \
         data collection; their goals, inputs ⟨d1, θd1, d2, θd2⟩ and output θs, train an RBF \
         network (30 units, k-means centres, common width) and a supervised SOM (6 × 6). Every \
         shooter plays the same seeded trials; the intervals are Wilson 95 % intervals. The \
         paper ran 300 trials of its network.",
    );
    for r in runs {
        run(md, r);
    }
    md.para(
        "The paper's four inputs do not say where the ball is. In the field frame the right θs \
         depends mostly on the ball's bearing from the goal, so a network of those inputs \
         predicts an average angle and misses; measured from the line ball → goal centre the \
         same inputs make sense and both learned shooters beat random shots. Neither reaches \
         the paper's 74.7 %: regression on the goals learns the mean successful angle of a \
         situation, which points at a defender standing in the middle of the mouth. The widest \
         gap between the defenders' shadows needs no training.",
    );
}

fn run(md: &mut Markdown, r: &ShootResult) {
    let dir = folder(r.plan.frame);
    md.heading(3, frame_name(r.plan.frame));
    md.para(&format!(
        "Data collection: {} random shots (seed {}), the paper's 597 of 1,000 beside ours:",
        r.plan.collect, r.plan.seed
    ));
    md.table(&collection_table(r));
    md.para("Every shooter on the same trials, the paper's RBF network first:");
    md.table(&results_table(r));
    if !r.sweep.is_empty() {
        md.para(&format!(
            "Goals against the number of RBF units ({} trials each):",
            r.sweep[0].rate.trials
        ));
        md.table(&sweep_table(r));
    }
    if let Some(p) = &r.sweep_picture {
        md.image(
            "goals against the number of RBF units",
            &format!("{dir}/{p}"),
        );
    }
    let shots: Vec<(String, String)> = r
        .shot_pictures
        .iter()
        .map(|p| (p.trim_end_matches(".png").to_string(), format!("{dir}/{p}")))
        .collect();
    if !shots.is_empty() {
        md.para(
            "The first trial of the first set for every shooter (the RBF network, the supervised \
             SOM, random, the goal centre, the widest gap): the defenders (blue) at the kick and \
             their paths, the chosen angle (dashed) and the ball's path.",
        );
        for row in shots.chunks(3) {
            md.images(row, 300);
        }
    }
}

//! What a finished training run writes: the model, the pictures, `metrics.json`, and the
//! summary table (or the metrics as JSON) on standard output. One function serves the
//! single-process and the distributed run, so both write the same files.

use anyhow::{Context, Result};
use serde_json::{json, Value};
use somkit::{Named, Quality, Som};

use crate::output::{print_json, OutDir};
use crate::pictures;
use crate::progress::Progress;
use crate::table::{num, Table};
use crate::training::{EpochRecord, TrainPlan};

/// File name of the saved model.
pub const MODEL_FILE: &str = "model.som";

/// What the run measured, beside the map itself.
pub struct Summary<'a> {
    pub plan: &'a TrainPlan,
    /// The final quality over all the data.
    pub quality: Quality,
    /// Samples trained on (all ranks together).
    pub samples: usize,
    /// Samples won per unit, for the hit map (`None` without pictures).
    pub hits: Option<Vec<u64>>,
    pub feature_names: Option<&'a [String]>,
    /// The codebook pictures' shape ([`TrainPlan::image_shape`]).
    pub image: Option<(usize, usize)>,
    pub history: &'a [EpochRecord],
    pub train_seconds: f64,
    /// `metrics.json`'s `distributed` entry, for a distributed run.
    pub distributed: Option<Value>,
}

/// Writes the model, the pictures and `metrics.json` into the plan's folder (taking hold
/// of it, unless the run did so when it started) and commits them, then prints the summary
/// table, or the metrics with `--json`.
pub fn write_results(som: &Som, s: &Summary, progress: &Progress) -> Result<()> {
    let out = &s.plan.out;
    out.begin("train")?;
    out.write(MODEL_FILE, &som.to_bytes())
        .with_context(|| format!("cannot save the model in {}", out.root().display()))?;
    let mut files = vec![MODEL_FILE.to_string()];
    if s.plan.pictures {
        files.extend(draw_pictures(out, som, s)?);
    }
    let metrics = metrics(som, s, &files);
    out.write_json("metrics.json", &metrics)?;
    out.commit()?;
    if s.plan.json {
        print_json(&metrics);
        return Ok(());
    }
    print!("{}", summary_table(som, s));
    progress.note(format!(
        "wrote {} ({} files)",
        out.root().display(),
        files.len() + 1
    ));
    Ok(())
}

/// The U-matrix, the hit map, the component planes, the map as colours (3-D data) and
/// the codebook mosaic (image data); returns their file names.
fn draw_pictures(out: &OutDir, som: &Som, s: &Summary) -> Result<Vec<String>> {
    let names: Vec<String> = match s.feature_names {
        Some(n) => n.to_vec(),
        None => (0..som.dim()).map(|i| format!("feature {i}")).collect(),
    };
    let hits = s.hits.as_deref().unwrap_or_default();
    let mut files = vec![
        pictures::u_matrix(out, "u_matrix", som, "U-matrix")?,
        pictures::hit_counts(out, "hit_map", som, hits, "Hit map")?,
        pictures::component_planes(out, "component_planes", som, &names, "Component planes")?,
    ];
    if som.dim() == 3 {
        let unit_labels = pictures::class_labels(som);
        files.push(pictures::colour_map(
            out,
            "colour_map",
            som,
            &unit_labels,
            "The map as colours",
        )?);
    }
    if let Some(image) = s.image {
        files.push(pictures::mosaic(out, "codebook", som, image, "Codebook")?);
    }
    Ok(files)
}

fn metrics(som: &Som, s: &Summary, files: &[String]) -> Value {
    let plan = s.plan;
    let mut metrics = json!({
        "quantization_error": s.quality.quantization_error,
        "topographic_error": s.quality.topographic_error,
        "loss": s.quality.loss,
        "topology": s.quality.topology,
        "train_seconds": s.train_seconds,
        "epochs": plan.config.epochs,
        "samples": s.samples,
        "dim": som.dim(),
        "grid": {
            "rows": plan.grid.rows(),
            "cols": plan.grid.cols(),
            "topology": plan.grid.topology().short_name(),
            "toroidal": plan.grid.is_toroidal(),
        },
        "mode": plan.config.mode.name(),
        "seed": plan.seed,
        "labelled": som.labels().is_some(),
        "history": s.history,
        "model": MODEL_FILE,
        "files": files,
    });
    if let Some(d) = &s.distributed {
        metrics["distributed"] = d.clone();
    }
    metrics
}

fn summary_table(som: &Som, s: &Summary) -> Table {
    let grid = &s.plan.grid;
    let mut t = Table::new(["measure", "value"]);
    t.row(["samples".to_string(), s.samples.to_string()])
        .row(["dimension".to_string(), som.dim().to_string()])
        .row([
            "map".to_string(),
            format!("{} x {} {:?}", grid.rows(), grid.cols(), grid.topology()),
        ])
        .row(["epochs".to_string(), s.plan.config.epochs.to_string()])
        .row([
            "quantization error".to_string(),
            num(s.quality.quantization_error, 5),
        ])
        .row([
            "topographic error".to_string(),
            num(s.quality.topographic_error, 5),
        ])
        .row(["training seconds".to_string(), num(s.train_seconds, 3)]);
    if let Some(q) = &s.quality.topology {
        t.row([
            "topographic product".to_string(),
            num(q.topographic_product, 5),
        ])
        .row([
            format!("trustworthiness (k = {})", q.neighbours),
            num(q.trustworthiness, 5),
        ])
        .row([
            format!("neighbourhood preservation (k = {})", q.neighbours),
            num(q.neighbourhood_preservation, 5),
        ])
        .row(["combined error".to_string(), num(q.combined_error, 5)]);
    }
    t
}

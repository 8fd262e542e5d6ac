//! `somkit map`: the best-matching unit and its distance for every sample, under a saved
//! model; with `--clusters K`, also the cluster of that unit.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;

use crate::args::{load_model, Common, InputArgs};
use crate::clustering::ClusterArgs;
use crate::output::{csv_cell, print_json, OutDir};
use crate::progress::Progress;

/// Flags of `somkit map`.
#[derive(Args, Debug, Clone)]
pub struct MapArgs {
    /// A model written by `somkit train`.
    #[arg(long, value_name = "FILE")]
    pub model: PathBuf,
    /// The data to map.
    #[command(flatten)]
    pub input: InputArgs,
    /// Clustering of the map's units (a `cluster` column).
    #[command(flatten)]
    pub clusters: ClusterArgs,
    /// Common flags. Without `--out`, the table goes to standard output as CSV.
    #[command(flatten)]
    pub common: Common,
}

/// One sample's best-matching unit.
#[derive(Debug, Clone, Serialize)]
pub struct Mapped {
    /// Sample index (0-based).
    pub sample: usize,
    /// Unit index (row-major).
    pub unit: usize,
    /// The unit's row.
    pub row: usize,
    /// The unit's column.
    pub col: usize,
    /// Distance between the sample and the unit's codebook vector.
    pub distance: f64,
    /// The cluster of the unit, with `--clusters`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cluster: Option<u32>,
    /// The sample's label, when the input has labels.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// The mapped samples as CSV text.
pub fn csv_text(rows: &[Mapped]) -> String {
    let labelled = rows.iter().any(|r| r.label.is_some());
    let clustered = rows.iter().any(|r| r.cluster.is_some());
    let mut s = String::from("sample,unit,row,col,distance");
    s.push_str(if clustered { ",cluster" } else { "" });
    s.push_str(if labelled { ",label\n" } else { "\n" });
    for r in rows {
        s.push_str(&format!(
            "{},{},{},{},{}",
            r.sample, r.unit, r.row, r.col, r.distance
        ));
        if let Some(c) = r.cluster {
            s.push_str(&format!(",{c}"));
        }
        if let Some(l) = &r.label {
            s.push(',');
            s.push_str(&csv_cell(l));
        }
        s.push('\n');
    }
    s
}

/// Runs `somkit map`.
pub fn run(args: MapArgs) -> Result<()> {
    let spec = args.input.spec()?;
    let progress = Progress::new(args.common.output.quiet);
    let out = args
        .common
        .output
        .out
        .as_ref()
        .map(|dir| OutDir::new(dir, false));
    if let Some(out) = &out {
        out.begin("map")?;
    }
    let som = load_model(&args.model)?;
    let data = spec.load()?;
    let samples = spec.samples(&data)?;
    let bmus = som
        .bmus(&samples)
        .with_context(|| format!("cannot map {} onto the model", spec.path.display()))?;
    let clustering = args.clusters.fit(&som, args.common.seed)?;
    let rows: Vec<Mapped> = bmus
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let (row, col) = som.grid().coords(b.unit);
            Mapped {
                sample: i,
                unit: b.unit,
                row,
                col,
                distance: b.distance,
                cluster: clustering.as_ref().map(|c| c.clusters.of_unit(b.unit)),
                label: data.labels().map(|l| l[i].clone()),
            }
        })
        .collect();
    let mean = rows.iter().map(|r| r.distance).sum::<f64>() / rows.len() as f64;
    let written = match &out {
        Some(out) => {
            let path = out.write("bmus.csv", csv_text(&rows).as_bytes())?;
            out.commit()?;
            Some(path)
        }
        None => None,
    };
    if args.common.output.json {
        print_json(&serde_json::json!({
            "samples": rows.len(),
            "units": som.units(),
            "mean_distance": mean,
            "file": written,
            "clusters": clustering.as_ref().map(|c| serde_json::json!({
                "k": c.clusters.k(),
                "method": args.clusters.method_name(),
                "davies_bouldin": c.davies_bouldin,
                "tried": c.tried,
                "units": c.clusters.of_units(),
            })),
            "bmus": rows,
        }));
    } else if let Some(path) = written {
        progress.note(format!(
            "mapped {} samples (mean distance {mean:.5}); wrote {}",
            rows.len(),
            path.display()
        ));
    } else {
        print!("{}", csv_text(&rows));
    }
    Ok(())
}

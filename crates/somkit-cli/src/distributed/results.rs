//! After training: hit counts and label votes over all ranks, then rank 0 writes the
//! model, `metrics.json` and the pictures, as a single-process `somkit train` does.

use anyhow::{Context, Result};
use serde_json::{json, Value};
use somkit::{LabelVotes, Quality, Samples, Som};

use super::comm::Comm;
use crate::commands::train::{TrainArgs, TrainPlan, MODEL_FILE};
use crate::output::print_json;
use crate::pictures;
use crate::progress::Progress;
use crate::table::{num, Table};

/// Samples won per unit, on rank 0, and (with labels) the votes stored in rank 0's map.
pub fn hits_and_votes(
    comm: &Comm,
    som: &mut Som,
    samples: &Samples,
    labels: Option<&[String]>,
) -> Result<Option<Vec<u64>>> {
    let bmus = som.bmus(samples).context("cannot find the best units")?;
    let mut hits = vec![0u64; som.units()];
    for b in &bmus {
        hits[b.unit] += 1;
    }
    let hits = comm.sum_counts(&hits);
    if let Some(labels) = labels {
        let mut classes: Vec<&str> = labels.iter().map(String::as_str).collect();
        classes.sort_unstable();
        classes.dedup();
        let classes = all_classes(comm, &classes);
        let c = classes.len();
        let mut votes = vec![0u64; som.units() * c];
        for (b, l) in bmus.iter().zip(labels) {
            let class = classes
                .binary_search_by(|x| x.as_str().cmp(l))
                .expect("the class list holds every rank's labels");
            votes[b.unit * c + class] += 1;
        }
        if let Some(votes) = comm.sum_counts(&votes) {
            let votes = LabelVotes::from_parts(classes, votes).context("no labels")?;
            som.set_labels(votes).context("cannot keep the labels")?;
        }
    }
    Ok(hits)
}

/// The sorted distinct labels of all ranks, on every rank.
fn all_classes(comm: &Comm, local: &[&str]) -> Vec<String> {
    let merged = comm.gather_bytes(&encode(local)).map(|parts| {
        let mut all: Vec<String> = parts.iter().flat_map(|p| decode(p)).collect();
        all.sort_unstable();
        all.dedup();
        all
    });
    let root_bytes = merged
        .map(|all| encode(&all.iter().map(String::as_str).collect::<Vec<_>>()))
        .unwrap_or_default();
    decode(&comm.broadcast_bytes(root_bytes))
}

/// Strings as (u32 length, bytes) pairs.
fn encode(strings: &[&str]) -> Vec<u8> {
    let mut out = Vec::new();
    for s in strings {
        out.extend_from_slice(&(s.len() as u32).to_le_bytes());
        out.extend_from_slice(s.as_bytes());
    }
    out
}

fn decode(mut bytes: &[u8]) -> Vec<String> {
    let mut out = Vec::new();
    while bytes.len() >= 4 {
        let len = u32::from_le_bytes(bytes[..4].try_into().expect("4 bytes")) as usize;
        out.push(String::from_utf8_lossy(&bytes[4..4 + len]).into_owned());
        bytes = &bytes[4 + len..];
    }
    out
}

/// What rank 0 writes beside the map.
pub struct Summary<'a> {
    /// The command line.
    pub args: &'a TrainArgs,
    /// The plan.
    pub plan: &'a TrainPlan,
    /// Samples won per unit, over all ranks.
    pub hits: &'a [u64],
    /// The final quality, over all ranks.
    pub quality: Quality,
    /// Rows of all ranks.
    pub rows: usize,
    /// Feature names, if the file has them.
    pub feature_names: Option<&'a [String]>,
    /// Codebook image shape.
    pub image: Option<(usize, usize)>,
    /// Extra entries of `metrics.json` (the run's history and the distributed facts).
    pub metrics: Value,
    /// Seconds spent training.
    pub train_seconds: f64,
}

/// Writes the model, the pictures and `metrics.json`, and prints the summary (rank 0).
pub fn write(som: &Som, s: &Summary, progress: &Progress) -> Result<()> {
    let (args, plan) = (s.args, s.plan);
    let out = &plan.out;
    let mut files = Vec::new();
    out.ensure()?;
    som.save(out.path(MODEL_FILE))
        .with_context(|| format!("cannot save the model in {}", out.root().display()))?;
    files.push(MODEL_FILE.to_string());
    if plan.pictures {
        let names: Vec<String> = match s.feature_names {
            Some(n) => n.to_vec(),
            None => (0..som.dim()).map(|i| format!("feature {i}")).collect(),
        };
        files.push(pictures::u_matrix(out, "u_matrix", som, "U-matrix")?);
        files.push(pictures::hit_counts(
            out, "hit_map", som, s.hits, "Hit map",
        )?);
        files.push(pictures::component_planes(
            out,
            "component_planes",
            som,
            &names,
            "Component planes",
        )?);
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
    }
    let mut metrics = json!({
        "quantization_error": s.quality.quantization_error,
        "topographic_error": s.quality.topographic_error,
        "loss": s.quality.loss,
        "train_seconds": s.train_seconds,
        "epochs": plan.config.epochs,
        "samples": s.rows,
        "dim": som.dim(),
        "grid": {
            "rows": plan.grid.rows(),
            "cols": plan.grid.cols(),
            "topology": args.topology,
            "toroidal": plan.grid.is_toroidal(),
        },
        "mode": args.mode,
        "seed": args.common.seed,
        "labelled": som.labels().is_some(),
        "model": MODEL_FILE,
        "files": files,
    });
    if let (Some(m), Some(extra)) = (metrics.as_object_mut(), s.metrics.as_object()) {
        m.extend(extra.clone());
    }
    out.write_json("metrics.json", &metrics)?;
    if args.common.json {
        print_json(&metrics);
        return Ok(());
    }
    let mut t = Table::new(["measure", "value"]);
    t.row(["samples".to_string(), s.rows.to_string()])
        .row(["dimension".to_string(), som.dim().to_string()])
        .row([
            "map".to_string(),
            format!(
                "{} x {} {:?}",
                plan.grid.rows(),
                plan.grid.cols(),
                plan.grid.topology()
            ),
        ])
        .row(["epochs".to_string(), plan.config.epochs.to_string()])
        .row([
            "quantization error".to_string(),
            num(s.quality.quantization_error, 5),
        ])
        .row([
            "topographic error".to_string(),
            num(s.quality.topographic_error, 5),
        ])
        .row(["training seconds".to_string(), num(s.train_seconds, 3)]);
    print!("{t}");
    progress.note(format!(
        "wrote {} ({} files)",
        out.root().display(),
        files.len() + 1
    ));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_survive_the_encoding() {
        let labels = ["", "a", "b\nc", "ünï"];
        assert_eq!(decode(&encode(&labels)), labels);
        assert!(decode(&[]).is_empty());
    }
}

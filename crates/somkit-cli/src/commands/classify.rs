//! `somkit classify`: labels samples with a labelled model (the majority label of each
//! sample's best-matching unit, else of the nearest labelled unit), with the accuracy and
//! confusion matrix when the input carries the true labels.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::Args;
use serde_json::json;

use crate::args::{load_model, Common, InputArgs};
use crate::experiments::classification::{accuracy, confusion};
use crate::output::{csv_cell, print_json, OutDir};
use crate::progress::Progress;
use crate::table::{num, Table};

/// Flags of `somkit classify`.
#[derive(Args, Debug, Clone)]
pub struct ClassifyArgs {
    /// A model trained with labels (`somkit train --labels COL`).
    #[arg(long, value_name = "FILE")]
    pub model: PathBuf,
    /// The data to classify; with `--labels` (or `--label-file`) the accuracy is measured.
    #[command(flatten)]
    pub input: InputArgs,
    /// Common flags. Without `--out`, the predictions go to standard output as CSV.
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit classify`.
pub fn run(args: ClassifyArgs) -> Result<()> {
    let spec = args.input.spec()?;
    let progress = Progress::new(args.common.output.quiet);
    let out = args
        .common
        .output
        .out
        .as_ref()
        .map(|dir| OutDir::new(dir, false));
    if let Some(out) = &out {
        out.begin("classify")?;
    }
    let som = load_model(&args.model)?;
    if som.labels().is_none() {
        bail!(
            "the model {} has no labels: train it with --labels COL (or --label-file FILE)",
            args.model.display()
        );
    }
    let data = spec.load()?;
    let samples = spec.samples(&data)?;
    let predicted = som
        .classify(&samples)
        .with_context(|| format!("cannot classify {}", spec.path.display()))?;
    let truth = data.labels();
    let acc = truth.map(|t| accuracy(&predicted, t));
    let mut csv = String::from(if truth.is_some() {
        "sample,predicted,label\n"
    } else {
        "sample,predicted\n"
    });
    for (i, p) in predicted.iter().enumerate() {
        csv.push_str(&format!("{i},{}", csv_cell(p)));
        if let Some(t) = truth {
            csv.push_str(&format!(",{}", csv_cell(&t[i])));
        }
        csv.push('\n');
    }
    let written = match &out {
        Some(out) => {
            let path = out.write("predictions.csv", csv.as_bytes())?;
            out.commit()?;
            Some(path)
        }
        None => None,
    };
    if args.common.output.json {
        print_json(&json!({
            "samples": predicted.len(),
            "accuracy": acc,
            "classes": som.labels().map(|l| l.classes().to_vec()),
            "confusion": truth.map(|t| confusion(&predicted, t)),
            "file": written,
            "predictions": predicted,
        }));
    } else if let Some(path) = written {
        let mut t = Table::new(["measure", "value"]);
        t.row(["samples".to_string(), predicted.len().to_string()]);
        if let Some(a) = acc {
            t.row(["accuracy".to_string(), num(a, 4)]);
        }
        print!("{t}");
        progress.note(format!("wrote {}", path.display()));
    } else {
        print!("{csv}");
        if let Some(a) = acc {
            progress.note(format!("accuracy {a:.4} on {} samples", predicted.len()));
        }
    }
    Ok(())
}

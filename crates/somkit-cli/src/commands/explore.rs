//! `somkit explore`: one self-contained HTML page (`explore.html`) to explore a saved map
//! with its data — cells coloured by U-matrix, hits, component planes, clusters or labels,
//! the samples behind each cell, a PCA scatter with brushing, cluster borders with k set in
//! the page, the quality measures and the run's history (see `somkit-explore`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use serde_json::{json, Value};
use somkit_explore::{Curve, Explorer, ImageShape};
use somkit_io::Format;

use crate::args::{load_model, Common, InputArgs};
use crate::output::{print_json, OutDir};
use crate::progress::Progress;

/// File name of the page.
pub const PAGE_FILE: &str = "explore.html";

/// Flags of `somkit explore`.
#[derive(Args, Debug, Clone)]
pub struct ExploreArgs {
    /// A model written by `somkit train`.
    #[arg(long, value_name = "FILE")]
    pub model: PathBuf,
    /// The data shown with the map (usually the training data).
    #[command(flatten)]
    pub input: InputArgs,
    /// Draw the samples and codebook vectors as images of HxW grey pixels (HxWx3 for
    /// colour); default: the image shape an IDX input holds.
    #[arg(long, value_name = "HxW")]
    pub image: Option<String>,
    /// The run's `metrics.json`, whose per-epoch history the page draws; default: the
    /// `metrics.json` beside the model, when there is one.
    #[arg(long, value_name = "FILE")]
    pub metrics: Option<PathBuf>,
    /// The page's title (default: the input's file name).
    #[arg(long, value_name = "TEXT")]
    pub title: Option<String>,
    /// Neighbours k of trustworthiness and neighbourhood preservation.
    #[arg(long, default_value_t = 10, value_name = "K")]
    pub neighbours: usize,
    /// Samples the two rank measures compare at most (a subset seeded by `--seed` above).
    #[arg(long, default_value_t = 2000, value_name = "N")]
    pub rank_samples: usize,
    /// Common flags; the page is written to `--out` (default `out/explore`) as
    /// `explore.html`.
    #[command(flatten)]
    pub common: Common,
}

/// Runs `somkit explore`.
pub fn run(args: ExploreArgs) -> Result<()> {
    let spec = args.input.spec()?;
    let image = image_shape(&args)?;
    let progress = Progress::new(args.common.output.quiet);
    let som = load_model(&args.model)?;
    let history = history(&args)?;
    let data = spec.load()?;
    let samples = spec.samples(&data)?;
    let title = match &args.title {
        Some(t) => t.clone(),
        None => file_name(&spec.path),
    };
    let started = Instant::now();
    let mut explorer = Explorer::new(&som, &samples)
        .title(title)
        .history(history.curves)
        .neighbours(args.neighbours)
        .rank_samples(args.rank_samples)
        .seed(args.common.seed);
    if let Some(labels) = data.labels() {
        explorer = explorer.labels(labels);
    }
    if let Some(names) = data.feature_names() {
        explorer = explorer.feature_names(names);
    }
    if let Some(shape) = image {
        explorer = explorer.images(shape);
    }
    let page = explorer
        .render()
        .with_context(|| format!("cannot make the page of {}", spec.path.display()))?;
    let seconds = started.elapsed().as_secs_f64();
    let out = OutDir::new(args.common.out_dir("out/explore"), false);
    out.begin("explore")?;
    let file = out.write(PAGE_FILE, page.html().as_bytes())?;
    out.commit()?;
    let facts = page.facts();
    if args.common.output.json {
        print_json(&json!({
            "file": file,
            "bytes": facts.bytes,
            "units": facts.units,
            "samples": facts.samples,
            "clusters": facts.clusters,
            "labelled": data.labels().is_some(),
            "image": image,
            "history_from": history.source,
            "seconds": seconds,
        }));
    } else {
        progress.note(format!(
            "wrote {} ({:.1} MB: {} units, {} samples, opens at k = {}) in {seconds:.2} s",
            file.display(),
            facts.bytes as f64 / 1e6,
            facts.units,
            facts.samples,
            facts.clusters
        ));
    }
    Ok(())
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

/// `--image`, or the shape an IDX file's header gives (rows × height × width, with a
/// fourth dimension of 3 for colour).
fn image_shape(args: &ExploreArgs) -> Result<Option<ImageShape>> {
    if let Some(text) = &args.image {
        return parse_image(text).map(Some);
    }
    if Format::from_path(&args.input.input) != Some(Format::Idx) {
        return Ok(None);
    }
    let header = somkit_io::idx::read_header(&args.input.input)
        .with_context(|| format!("cannot read {}", args.input.input.display()))?;
    Ok(match header.dims.as_slice() {
        [_, h, w] => Some(ImageShape::grey(*w, *h)),
        [_, h, w, 3] => Some(ImageShape::rgb(*w, *h)),
        _ => None,
    })
}

/// `HxW` (grey) or `HxWx3` (colour), every side at least 1.
fn parse_image(text: &str) -> Result<ImageShape> {
    let sides: Option<Vec<usize>> = text
        .split(['x', 'X'])
        .map(|s| s.trim().parse().ok().filter(|&n: &usize| n > 0))
        .collect();
    match sides.as_deref() {
        Some([h, w]) => Ok(ImageShape::grey(*w, *h)),
        Some([h, w, 3]) => Ok(ImageShape::rgb(*w, *h)),
        _ => {
            bail!("--image must look like 28x28 (height x width) or 32x32x3 (colour), not {text:?}")
        }
    }
}

/// The history curves and where they came from.
struct History {
    curves: Vec<Curve>,
    source: Option<PathBuf>,
}

/// The per-epoch curves of `--metrics`, or of the `metrics.json` beside the model.
fn history(args: &ExploreArgs) -> Result<History> {
    let beside = args.model.with_file_name("metrics.json");
    let path = match &args.metrics {
        Some(p) => p.clone(),
        None if beside.is_file() => beside,
        None => {
            return Ok(History {
                curves: Vec::new(),
                source: None,
            })
        }
    };
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read the metrics file {}", path.display()))?;
    let metrics: Value = serde_json::from_str(&text)
        .with_context(|| format!("the metrics file {} is not JSON", path.display()))?;
    let curves = curves(&metrics)
        .with_context(|| format!("bad history in the metrics file {}", path.display()))?;
    Ok(History {
        curves,
        source: Some(path),
    })
}

/// The quantization and topographic error per epoch from `metrics.json`'s `history`.
fn curves(metrics: &Value) -> Result<Vec<Curve>> {
    let Some(records) = metrics.get("history").and_then(Value::as_array) else {
        bail!("no `history` array (write it with somkit train)");
    };
    let curve = |name: &str, key: &str| -> Result<Curve> {
        let points = records
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let x = r.get("epoch").and_then(Value::as_f64);
                let y = r.get(key).and_then(Value::as_f64);
                x.zip(y)
                    .with_context(|| format!("record {i} has no numeric `epoch` and `{key}`"))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Curve {
            name: name.into(),
            points,
        })
    };
    Ok(vec![
        curve("quantization error", "quantization_error")?,
        curve("topographic error", "topographic_error")?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_shapes() {
        assert_eq!(parse_image("28x28").unwrap(), ImageShape::grey(28, 28));
        assert_eq!(parse_image("2X3").unwrap(), ImageShape::grey(3, 2));
        assert_eq!(parse_image("4x5x3").unwrap(), ImageShape::rgb(5, 4));
        for bad in ["0x3", "28", "2x2x2", "axb", ""] {
            assert!(parse_image(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn history_curves_come_from_the_records() {
        let metrics = json!({"history": [
            {"epoch": 0, "quantization_error": 0.5, "topographic_error": 0.25},
            {"epoch": 1, "quantization_error": 0.3, "topographic_error": 0.125},
        ]});
        let c = curves(&metrics).unwrap();
        assert_eq!(c[0].name, "quantization error");
        assert_eq!(c[0].points, vec![(0.0, 0.5), (1.0, 0.3)]);
        assert_eq!(c[1].points, vec![(0.0, 0.25), (1.0, 0.125)]);
        assert!(curves(&json!({"epochs": 3})).is_err());
        let e = curves(&json!({"history": [{"epoch": 0}]})).unwrap_err();
        assert!(e.to_string().contains("record 0"), "{e}");
    }
}

//! Writes the explorer page of a saved model and a data file, and says how long each
//! phase took:
//!
//! ```text
//! cargo run --release -p somkit-explore --example page -- MODEL DATA [LABELS] OUT.html
//! ```
//!
//! DATA is read as the command line reads it (CSV, NPY or IDX); for an IDX images file,
//! LABELS is the IDX labels file and the images are drawn at the file's width and height.

use std::time::Instant;

use somkit::{Samples, Som};
use somkit_explore::{Explorer, ImageShape};
use somkit_io::idx::{self, IdxOptions};
use somkit_io::LoadOptions;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (model, data, labels, out) = match args.as_slice() {
        [m, d, o] => (m, d, None, o),
        [m, d, l, o] => (m, d, Some(l), o),
        _ => return Err("usage: page MODEL DATA [LABELS] OUT.html".into()),
    };
    let t = Instant::now();
    let som = Som::load(model)?;
    let (dataset, shape) = match labels {
        Some(l) => {
            let set = idx::load_labelled(data, l, &IdxOptions::new().scale_u8(true))?;
            (set, Some(ImageShape::grey(28, 28)))
        }
        None => (somkit_io::load(data, &LoadOptions::new())?, None),
    };
    let loaded = t.elapsed();
    let samples = Samples::new(dataset.values(), dataset.dim())?;
    let mut explorer = Explorer::new(&som, &samples).title(data.as_str());
    if let Some(l) = dataset.labels() {
        explorer = explorer.labels(l);
    }
    if let Some(s) = shape.filter(|s| s.values() == dataset.dim()) {
        explorer = explorer.images(s);
    }
    let t = Instant::now();
    let page = explorer.render()?;
    let rendered = t.elapsed();
    std::fs::write(out, page.html())?;
    println!(
        "load {:.3} s, render {:.3} s, {} bytes ({:.1} MB), {} units, {} samples, k = {}",
        loaded.as_secs_f64(),
        rendered.as_secs_f64(),
        page.facts().bytes,
        page.facts().bytes as f64 / 1e6,
        page.facts().units,
        page.facts().samples,
        page.facts().clusters
    );
    Ok(())
}

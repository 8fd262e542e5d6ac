//! Everything the page shows, computed once in Rust and packed for the page's script:
//! best-matching units and distances, the U-matrix, the codebook (one byte per value, per
//! feature range), the labels, the sample images, the PCA plane, the Ward tree of the
//! codebook (the page cuts it at any k), and the quality measures.

use std::collections::BTreeMap;

use serde::Serialize;
use somkit::projection::Projection;
use somkit::{BestMatches, ClusterCount, Samples, Som, Topology, TopologySettings, WardTree};

use crate::encode::{self, Packed};
use crate::error::Result;
use crate::explorer::{Curve, Explorer, ImageShape};
use crate::palette;

/// The page's data, as JSON, and the number of clusters it opens with.
pub(crate) struct Analysis {
    pub json: String,
    pub clusters: usize,
}

#[derive(Serialize)]
struct PageData<'a> {
    version: u32,
    title: &'a str,
    grid: GridData,
    samples: usize,
    dim: usize,
    features: Vec<String>,
    bmu: Packed,
    distance: Packed,
    umatrix: Packed,
    codebook: Quantised,
    labels: Option<LabelData>,
    images: Option<ImageData>,
    projection: ProjectionData,
    ward: Packed,
    clusters: ClusterData,
    measures: Vec<Measure>,
    history: &'a [Curve],
    palette: PaletteData,
}

#[derive(Serialize)]
struct GridData {
    rows: usize,
    cols: usize,
    hexagonal: bool,
    toroidal: bool,
}

/// Values of `len / lo.len()` vectors, one byte each on their feature's range.
#[derive(Serialize)]
struct Quantised {
    lo: Vec<f32>,
    hi: Vec<f32>,
    q: Packed,
}

#[derive(Serialize)]
struct LabelData {
    classes: Vec<String>,
    index: Packed,
}

#[derive(Serialize)]
struct ImageData {
    #[serde(flatten)]
    shape: ImageShape,
    lo: f32,
    hi: f32,
    pixels: Packed,
}

#[derive(Serialize)]
struct ProjectionData {
    axes: usize,
    variances: Vec<f64>,
    samples: Packed,
    units: Packed,
}

#[derive(Serialize)]
struct ClusterData {
    k: usize,
    max_k: usize,
    tried: Vec<(usize, Option<f64>)>,
}

/// One line of the page's quality table.
#[derive(Serialize)]
struct Measure {
    name: &'static str,
    value: Option<f64>,
    note: String,
}

#[derive(Serialize)]
struct PaletteData {
    sequential: Packed,
    categorical: Vec<String>,
    empty: String,
}

pub(crate) fn analyse(page: &Explorer) -> Result<Analysis> {
    let (som, data) = (page.som, page.data);
    // The costly parts are independent: they run at the same time. One search serves the
    // page's units, the quality and the combined error.
    let (matches, (projected, (clustered, (ranks, product)))) = rayon::join(
        || som.best_matches(data),
        || {
            rayon::join(
                || projection(som, data),
                || {
                    rayon::join(
                        || clusters(som, page.max_clusters, page.chosen_up_to),
                        || (rank_measures(page), som.topographic_product()),
                    )
                },
            )
        },
    );
    let matches = matches?;
    let bmus = matches.bmus();
    let (ward, clusters) = clustered?;
    let chosen = clusters.k;
    let page_data = PageData {
        version: 1,
        title: &page.title,
        grid: grid(som),
        samples: data.len(),
        dim: data.dim(),
        features: feature_names(page),
        bmu: encode::u32s(bmus.iter().map(|b| b.unit as u32)),
        distance: encode::f32s(bmus.iter().map(|b| b.distance as f32)),
        umatrix: encode::f32s(som.u_matrix().into_iter().map(|u| u as f32)),
        codebook: quantise_by_feature(som.codebook(), som.dim()),
        labels: page.labels.map(labels),
        images: page.images.map(|shape| images(data, shape)),
        projection: projected?,
        ward,
        clusters,
        measures: measures(page, &matches, ranks, product)?,
        history: &page.history,
        palette: PaletteData {
            sequential: encode::u8s(palette::SEQUENTIAL.iter().flatten().copied()),
            categorical: palette::CATEGORICAL
                .iter()
                .map(|c| palette::hex(*c))
                .collect(),
            empty: palette::hex(palette::EMPTY),
        },
    };
    let json =
        serde_json::to_string(&page_data).map_err(|e| crate::ExploreError::InvalidOption {
            what: "page data",
            reason: e.to_string(),
        })?;
    Ok(Analysis {
        json,
        clusters: chosen,
    })
}

fn grid(som: &Som) -> GridData {
    let g = som.grid();
    GridData {
        rows: g.rows(),
        cols: g.cols(),
        hexagonal: g.topology() == Topology::Hexagonal,
        toroidal: g.is_toroidal(),
    }
}

fn feature_names(page: &Explorer) -> Vec<String> {
    match page.feature_names {
        Some(names) => names.to_vec(),
        None => (0..page.data.dim())
            .map(|f| format!("feature {f}"))
            .collect(),
    }
}

/// The Ward tree's merges as (kept, absorbed) pairs, and the cut the page opens with: the
/// k of lowest Davies–Bouldin index from 2 to `chosen_up_to` (and the slider's end).
fn clusters(som: &Som, max_clusters: usize, chosen_up_to: usize) -> Result<(Packed, ClusterData)> {
    let tree = WardTree::new(som);
    let max_k = max_clusters.min(som.units());
    let search = chosen_up_to.min(max_k);
    let (k, tried) = if search >= 2 {
        let chosen = tree.choose(
            som,
            ClusterCount::DaviesBouldin {
                min: 2,
                max: search,
            },
        )?;
        (chosen.clusters.k(), chosen.tried)
    } else {
        (1, vec![(1, None)])
    };
    let merges = tree.merges().iter().flat_map(|m| [m.kept, m.absorbed]);
    Ok((encode::u32s(merges), ClusterData { k, max_k, tried }))
}

fn quantise_by_feature(values: &[f32], dim: usize) -> Quantised {
    let ranges: Vec<(f32, f32)> = (0..dim)
        .map(|f| encode::range(values.iter().skip(f).step_by(dim).copied()))
        .collect();
    let q = values
        .chunks_exact(dim)
        .flat_map(|row| {
            row.iter()
                .zip(&ranges)
                .map(|(v, (lo, hi))| encode::quantise(*v, *lo, *hi))
        })
        .collect::<Vec<u8>>();
    Quantised {
        lo: ranges.iter().map(|r| r.0).collect(),
        hi: ranges.iter().map(|r| r.1).collect(),
        q: encode::u8s(q),
    }
}

/// Classes in sorted order (as the map's label votes number them) and each sample's class.
fn labels(labels: &[String]) -> LabelData {
    let mut classes: BTreeMap<&str, u32> = labels.iter().map(|l| (l.as_str(), 0)).collect();
    for (i, id) in classes.values_mut().enumerate() {
        *id = i as u32;
    }
    LabelData {
        index: encode::u32s(labels.iter().map(|l| classes[l.as_str()])),
        classes: classes.into_keys().map(str::to_owned).collect(),
    }
}

/// Sample pixels, one byte each on the range of all the data's values.
fn images(data: &Samples, shape: ImageShape) -> ImageData {
    let (lo, hi) = encode::range(data.values().iter().copied());
    ImageData {
        shape,
        lo,
        hi,
        pixels: encode::u8s(data.values().iter().map(|v| encode::quantise(*v, lo, hi))),
    }
}

/// Samples and codebook vectors on the data's first two principal axes (one for 1-D data).
fn projection(som: &Som, data: &Samples) -> Result<ProjectionData> {
    let axes = data.dim().min(2);
    let pca = Projection::pca(data, axes)?;
    let plane = |xy: Vec<f32>| -> Vec<f32> {
        if axes == 2 {
            xy
        } else {
            xy.into_iter().flat_map(|x| [x, 0.0]).collect()
        }
    };
    let codebook = Samples::new(som.codebook(), som.dim())?;
    Ok(ProjectionData {
        axes,
        variances: pca.variances().to_vec(),
        samples: encode::f32s(plane(pca.project_all(data))),
        units: encode::f32s(plane(pca.project_all(&codebook))),
    })
}

/// The page's quality table, from the shared search, the rank measures and the
/// topographic product.
fn measures(
    page: &Explorer,
    matches: &BestMatches,
    (trust, preservation, note): (somkit::Result<f64>, somkit::Result<f64>, String),
    product: somkit::Result<f64>,
) -> Result<Vec<Measure>> {
    let (som, data) = (page.som, page.data);
    let quality = som.quality_from(data, matches)?;
    let measure = |name, value: somkit::Result<f64>, note: String| match value {
        Ok(v) => Measure {
            name,
            value: Some(v),
            note,
        },
        Err(e) => Measure {
            name,
            value: None,
            note: e.to_string(),
        },
    };
    Ok(vec![
        measure(
            "quantization error",
            Ok(quality.quantization_error),
            String::new(),
        ),
        measure(
            "topographic error",
            Ok(quality.topographic_error),
            String::new(),
        ),
        measure("loss", Ok(quality.loss), "√Σ‖x − w_bmu‖²".into()),
        measure("topographic product", product, "0 is best".into()),
        measure("trustworthiness", trust, note.clone()),
        measure("neighbourhood preservation", preservation, note),
        measure(
            "combined error",
            som.combined_error_from(data, matches),
            "Kaski–Lagus".into(),
        ),
    ])
}

/// Trustworthiness and neighbourhood preservation on at most `rank_samples` samples, with
/// k lowered to what the sample count allows (see [`somkit::TopologySettings`]); and the
/// note saying so.
fn rank_measures(page: &Explorer) -> (somkit::Result<f64>, somkit::Result<f64>, String) {
    let settings = TopologySettings {
        neighbours: page.neighbours,
        max_samples: page.rank_samples,
        seed: page.seed,
    };
    match page.som.rank_measures(page.data, &settings) {
        Ok(r) => {
            let mut note = format!("k = {}", r.neighbours);
            if r.samples < page.data.len() {
                note += &format!(
                    ", on {} of {} samples (seed {})",
                    r.samples,
                    page.data.len(),
                    page.seed
                );
            }
            (
                Ok(r.trustworthiness),
                Ok(r.neighbourhood_preservation),
                note,
            )
        }
        Err(e) => (Err(e.clone()), Err(e), String::new()),
    }
}

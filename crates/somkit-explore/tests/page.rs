//! The page without a browser: it needs nothing outside itself, its data is what the
//! library computes, and bad inputs are refused by name.

use base64::Engine;
use serde_json::Value;
use somkit::{ClusterCount, Samples, Topology, WardTree};
use somkit_explore::{Curve, ExploreError, Explorer, ImageShape};

use crate::common::{self, Case};

/// The page's data object.
pub fn page_data(html: &str) -> Value {
    let open = r#"<script type="application/json" id="som-data">"#;
    let start = html.find(open).expect("data element") + open.len();
    let end = start + html[start..].find("</script>").expect("end of data");
    serde_json::from_str(&html[start..end]).expect("data is JSON")
}

/// The bytes of a packed array.
fn bytes(packed: &Value) -> Vec<u8> {
    base64::engine::general_purpose::STANDARD
        .decode(packed["data"].as_str().unwrap())
        .unwrap()
}

fn u32s(packed: &Value) -> Vec<u32> {
    assert_eq!(packed["type"], "u32");
    bytes(packed)
        .chunks_exact(4)
        .map(|b| u32::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

fn f32s(packed: &Value) -> Vec<f32> {
    assert_eq!(packed["type"], "f32");
    bytes(packed)
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

fn cases() -> Vec<Case> {
    let dir = tempfile::tempdir().unwrap();
    vec![
        common::colours(),
        common::labelled_csv(Topology::Hexagonal, dir.path()),
        common::labelled_csv(Topology::Rectangular, dir.path()),
    ]
}

#[test]
fn the_page_needs_nothing_outside_itself() {
    for case in cases() {
        let samples = case.samples();
        let html = case.explorer(&samples).render().unwrap().into_html();
        let code = html.replace("http://www.w3.org/2000/svg", "");
        for needle in [
            "src=",
            "href=",
            "url(",
            "@import",
            "http:",
            "https:",
            "fetch(",
            "XMLHttpRequest",
            "import(",
        ] {
            assert!(
                !code.contains(needle),
                "{}: the page holds {needle:?}",
                case.name
            );
        }
        assert_eq!(html.matches("<script").count(), 2, "{}", case.name);
        assert!(html.contains("<style>"));
    }
}

#[test]
fn the_data_is_what_the_library_computes() {
    for case in cases() {
        let samples = case.samples();
        let html = case.explorer(&samples).render().unwrap().into_html();
        let d = page_data(&html);
        let som = &case.som;
        let bmus = som.bmus(&samples).unwrap();
        let units: Vec<u32> = bmus.iter().map(|b| b.unit as u32).collect();
        assert_eq!(u32s(&d["bmu"]), units, "{}", case.name);
        let distances: Vec<f32> = bmus.iter().map(|b| b.distance as f32).collect();
        assert_eq!(f32s(&d["distance"]), distances);
        let umatrix: Vec<f32> = som.u_matrix().iter().map(|u| *u as f32).collect();
        assert_eq!(f32s(&d["umatrix"]), umatrix);
        let tree = WardTree::new(som);
        let merges: Vec<u32> = tree
            .merges()
            .iter()
            .flat_map(|m| [m.kept, m.absorbed])
            .collect();
        assert_eq!(u32s(&d["ward"]), merges);
        let chosen = tree
            .choose(
                som,
                ClusterCount::DaviesBouldin {
                    min: 2,
                    max: 10.min(som.units()),
                },
            )
            .unwrap();
        assert_eq!(d["clusters"]["k"], chosen.clusters.k());
        let labels = case.labels.as_ref().unwrap();
        let classes: Vec<&str> = d["labels"]["classes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap())
            .collect();
        let index = u32s(&d["labels"]["index"]);
        for (i, label) in labels.iter().enumerate() {
            assert_eq!(classes[index[i] as usize], label);
        }
        assert!(
            classes.windows(2).all(|w| w[0] < w[1]),
            "classes are sorted"
        );
        let quality = som.quality(&samples).unwrap();
        let measure = |name: &str| {
            d["measures"]
                .as_array()
                .unwrap()
                .iter()
                .find(|m| m["name"] == name)
                .unwrap()["value"]
                .as_f64()
                .unwrap()
        };
        // serde_json reads decimals back to within one unit in the last place.
        let same =
            |a: f64, b: f64| assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs(), "{a} vs {b}");
        same(measure("quantization error"), quality.quantization_error);
        same(measure("topographic error"), quality.topographic_error);
        same(
            measure("combined error"),
            som.combined_error(&samples).unwrap(),
        );
        // All samples are few enough to compare on all of them (k = 10, or 7 for 16 colours).
        let (t, p) = som
            .trust_and_preservation(&samples, 10.min((samples.len() - 1) / 2))
            .unwrap();
        same(measure("trustworthiness"), t);
        same(measure("neighbourhood preservation"), p);
        assert_eq!(d["grid"]["toroidal"], som.grid().is_toroidal());
    }
}

#[test]
fn rank_measures_above_the_limit_use_a_named_subset() {
    let dir = tempfile::tempdir().unwrap();
    let case = common::labelled_csv(Topology::Rectangular, dir.path());
    let samples = case.samples();
    let html = case
        .explorer(&samples)
        .rank_samples(100)
        .seed(4)
        .render()
        .unwrap()
        .into_html();
    let d = page_data(&html);
    let trust = d["measures"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "trustworthiness")
        .unwrap()
        .clone();
    assert_eq!(trust["note"], "k = 10, on 100 of 300 samples (seed 4)");
    assert!(trust["value"].as_f64().unwrap() > 0.5);
}

#[test]
fn images_are_one_byte_per_value() {
    let case = common::colours();
    let samples = case.samples();
    let d = page_data(case.explorer(&samples).render().unwrap().html());
    let pixels = bytes(&d["images"]["pixels"]);
    assert_eq!(pixels.len(), case.values.len());
    // colors16.csv: black first, white somewhere; the range is [0, 1].
    assert_eq!(
        (d["images"]["lo"].as_f64(), d["images"]["hi"].as_f64()),
        (Some(0.0), Some(1.0))
    );
    for (p, v) in pixels.iter().zip(&case.values) {
        assert_eq!(*p, (v * 255.0 + 0.5).floor() as u8);
    }
}

#[test]
fn bad_inputs_are_refused_by_name() {
    let case = common::colours();
    let samples = case.samples();
    let labels = case.labels.clone().unwrap();
    let short = &labels[..3];
    let err = Explorer::new(&case.som, &samples)
        .labels(short)
        .render()
        .unwrap_err();
    assert_eq!(err.to_string(), "labels: expected 16 entries, found 3");
    let err = Explorer::new(&case.som, &samples)
        .images(ImageShape::grey(2, 2))
        .render()
        .unwrap_err();
    assert!(
        matches!(err, ExploreError::ImageShape { dim: 3, .. }),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "image shape 2 x 2 x 1 holds 4 values, but the samples have dimension 3"
    );
    let names = vec!["r".to_string()];
    let err = Explorer::new(&case.som, &samples)
        .feature_names(&names)
        .render()
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "feature names: expected 3 entries, found 1"
    );
    let nan = vec![Curve {
        name: "qe".into(),
        points: vec![(0.0, 1.0), (1.0, f64::NAN)],
    }];
    let err = Explorer::new(&case.som, &samples)
        .history(nan)
        .render()
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "history curve \"qe\": point 1 is not finite"
    );
    let err = Explorer::new(&case.som, &samples)
        .max_clusters(0)
        .render()
        .unwrap_err();
    assert_eq!(err.to_string(), "invalid max clusters: must be at least 1");
    let other = [0.0f32; 8];
    let other = Samples::new(&other, 2).unwrap();
    let err = Explorer::new(&case.som, &other).render().unwrap_err();
    assert!(err.to_string().contains("dimension mismatch"), "{err}");
}

#[test]
fn a_one_unit_map_still_makes_a_page() {
    // One unit: no neighbours, no second cluster, no topographic product.
    let som = somkit::Som::new(somkit::Grid::line(1).unwrap(), 2, vec![0.5, 0.5]).unwrap();
    let values = [0.0f32, 1.0, 1.0, 0.0, 0.5, 0.5];
    let samples = Samples::new(&values, 2).unwrap();
    let page = Explorer::new(&som, &samples).render().unwrap();
    assert_eq!(page.facts().clusters, 1);
    let d = page_data(page.html());
    let product = d["measures"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "topographic product")
        .unwrap()
        .clone();
    assert_eq!(product["value"], Value::Null);
    assert!(product["note"]
        .as_str()
        .unwrap()
        .contains("at least two units"));
}

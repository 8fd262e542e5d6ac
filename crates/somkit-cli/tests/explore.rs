//! `somkit explore`.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::common::*;

/// The page's data object.
fn page_data(html: &str) -> Value {
    let open = r#"<script type="application/json" id="som-data">"#;
    let start = html.find(open).expect("data element") + open.len();
    let end = start + html[start..].find("</script>").expect("end of data");
    serde_json::from_str(&html[start..end]).expect("data is JSON")
}

fn explore(model: &Path, input: &Path, out: &Path) -> assert_cmd::Command {
    let mut c = somkit();
    c.arg("explore")
        .arg("--model")
        .arg(model)
        .arg("--input")
        .arg(input)
        .arg("--out")
        .arg(out);
    c
}

#[test]
fn a_labelled_csv_on_a_hexagonal_torus_makes_one_page_with_its_history() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    somkit()
        .args(["train", "--rows", "6", "--cols", "8", "--topology", "hex"])
        .args(["--toroidal", "--epochs", "20", "--labels", "name"])
        .args(["--quiet", "--no-pictures", "--input"])
        .arg(data("colors/colors16.csv"))
        .arg("--out")
        .arg(&run)
        .assert()
        .success();
    let out = dir.path().join("page");
    let v = run_json(
        explore(&run.join("model.som"), &data("colors/colors16.csv"), &out).args([
            "--labels",
            "name",
            "--title",
            "16 <colours>",
        ]),
    );
    assert_eq!(v["units"], 48);
    assert_eq!(v["samples"], 16);
    assert_eq!(v["labelled"], true);
    assert_eq!(v["image"], Value::Null);
    let file = PathBuf::from(v["file"].as_str().unwrap());
    assert_eq!(file, out.join("explore.html"));
    assert_eq!(
        PathBuf::from(v["history_from"].as_str().unwrap()),
        run.join("metrics.json")
    );
    let html = std::fs::read_to_string(&file).unwrap();
    assert_eq!(v["bytes"].as_u64().unwrap() as usize, html.len());
    assert!(html.contains("<title>16 &lt;colours&gt;</title>"));
    let page = page_data(&html);
    assert_eq!(page["grid"]["hexagonal"], true);
    assert_eq!(page["grid"]["toroidal"], true);
    assert_eq!(page["features"][0], "r");
    assert_eq!(page["labels"]["classes"].as_array().unwrap().len(), 16);
    let curves = page["history"].as_array().unwrap();
    assert_eq!(curves.len(), 2);
    assert_eq!(curves[0]["name"], "quantization error");
    // Epoch 0 (the initial map) and each of the 20 epochs, as metrics.json records them.
    let metrics: Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("metrics.json")).unwrap()).unwrap();
    let history = metrics["history"].as_array().unwrap();
    assert_eq!(curves[0]["points"].as_array().unwrap().len(), history.len());
    assert_eq!(
        curves[1]["points"][1][1].as_f64(),
        history[1]["topographic_error"].as_f64()
    );
    // The page's measures include the run's final quantization error.
    let qe = &page["measures"][0];
    assert_eq!(qe["name"], "quantization error");
    let final_qe = metrics["quantization_error"].as_f64().unwrap();
    assert!((qe["value"].as_f64().unwrap() - final_qe).abs() < 1e-9);
    no_temporaries(&out);
}

/// An IDX file of `n` images of `h × w` bytes.
fn idx_images(path: &Path, n: usize, h: usize, w: usize) {
    let mut bytes = vec![0, 0, 8, 3];
    for d in [n, h, w] {
        bytes.extend((d as u32).to_be_bytes());
    }
    bytes.extend((0..n * h * w).map(|i| ((i * 37 + i / 7) % 256) as u8));
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn idx_images_are_drawn_at_the_files_shape_without_a_history() {
    let dir = tempfile::tempdir().unwrap();
    let images = dir.path().join("digits-idx3-ubyte");
    idx_images(&images, 40, 4, 3);
    let run = dir.path().join("run");
    somkit()
        .args(["train", "--rows", "3", "--cols", "4", "--epochs", "3"])
        .args(["--quiet", "--no-pictures", "--input"])
        .arg(&images)
        .arg("--out")
        .arg(&run)
        .assert()
        .success();
    // A model without its metrics.json: the page has no history.
    let model = dir.path().join("alone.som");
    std::fs::copy(run.join("model.som"), &model).unwrap();
    let out = dir.path().join("page");
    let v = run_json(&mut explore(&model, &images, &out));
    assert_eq!(v["units"], 12);
    assert_eq!(v["history_from"], Value::Null);
    assert_eq!(
        v["image"],
        serde_json::json!({"width": 3, "height": 4, "channels": 1})
    );
    let page = page_data(&std::fs::read_to_string(out.join("explore.html")).unwrap());
    assert_eq!(page["images"]["width"], 3);
    assert_eq!(page["images"]["height"], 4);
    assert_eq!(page["history"].as_array().unwrap().len(), 0);
    assert_eq!(page["labels"], Value::Null);

    // --image overrides the file's shape, and must cover the dimension.
    let v = run_json(explore(&model, &images, &out).args(["--image", "2x6"]));
    assert_eq!(v["image"]["width"], 6);
    let line = run_error(explore(&model, &images, &dir.path().join("no")).args(["--image", "5x5"]));
    assert!(line.contains("image shape 5 x 5 x 1"), "{line}");
    assert!(!dir.path().join("no").exists());
}

#[test]
fn bad_inputs_are_refused_by_name_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let model = colour_model(&dir.path().join("model"));
    let out = dir.path().join("out");
    let colours = data("colors/colors16.csv");
    let bad_metrics = write(dir.path(), "metrics.json", "{\"epochs\": 3}");
    let line = run_error(
        explore(&model, &colours, &out)
            .args(["--labels", "name"])
            .arg("--metrics")
            .arg(&bad_metrics),
    );
    assert!(line.contains("no `history` array"), "{line}");
    let line =
        run_error(explore(&model, &colours, &out).args(["--labels", "name", "--image", "28"]));
    assert!(line.contains("--image must look like"), "{line}");
    let two = write(dir.path(), "two.csv", "x,y\n1,2\n3,4\n5,6\n");
    let line = run_error(&mut explore(&model, &two, &out));
    assert!(line.contains("dimension"), "{line}");
    let line =
        run_error(explore(&model, &colours, &out).args(["--labels", "name", "--neighbours", "0"]));
    assert!(line.contains("neighbours"), "{line}");
    assert!(!out.exists());
}

//! `somkit classify`.

use crate::common::*;

#[test]
fn classifies_with_a_labelled_model() {
    let dir = tempfile::tempdir().unwrap();
    let model = colour_model(&dir.path().join("model"));
    let v = run_json(
        somkit()
            .args(["classify", "--labels", "name"])
            .arg("--model")
            .arg(&model)
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .arg("--out")
            .arg(dir.path().join("pred")),
    );
    has_keys(
        &v,
        &["samples", "accuracy", "classes", "confusion", "predictions"],
    );
    assert_eq!(v["samples"], 16);
    assert_eq!(
        v["accuracy"].as_f64().unwrap(),
        1.0,
        "each training colour wins its own unit"
    );
    assert_eq!(v["predictions"][0], "black");
    assert_eq!(v["classes"].as_array().unwrap().len(), 16);
    let csv = std::fs::read_to_string(dir.path().join("pred/predictions.csv")).unwrap();
    assert!(
        csv.starts_with("sample,predicted,label\n0,black,black\n"),
        "{csv}"
    );

    // Without the truth: predictions only.
    let plain = write(
        dir.path(),
        "plain.csv",
        "r,g,b\n0,0,0\n0.33,0.33,0.33\n0.5,0.5,0.5\n0.66,0.66,0.66\n1,1,1\n",
    );
    let out = somkit()
        .arg("classify")
        .arg("--model")
        .arg(&model)
        .arg("--input")
        .arg(&plain)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().next(), Some("sample,predicted"));
    assert_eq!(text.lines().count(), 6);
}

#[test]
fn an_unlabelled_model_cannot_classify() {
    let dir = tempfile::tempdir().unwrap();
    let plain = write(
        dir.path(),
        "plain.csv",
        "r,g,b\n0,0,0\n0.5,0.5,0.5\n1,1,1\n",
    );
    somkit()
        .args([
            "train",
            "--rows",
            "3",
            "--cols",
            "3",
            "--epochs",
            "2",
            "--quiet",
            "--no-pictures",
        ])
        .arg("--input")
        .arg(&plain)
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let line = run_error(
        somkit()
            .arg("classify")
            .arg("--model")
            .arg(dir.path().join("model.som"))
            .arg("--input")
            .arg(&plain),
    );
    assert!(line.contains("has no labels"), "{line}");
}

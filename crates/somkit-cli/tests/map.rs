//! `somkit map`.

use crate::common::*;

#[test]
fn maps_samples_to_units_as_csv_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let model = colour_model(&dir.path().join("model"));
    let out = somkit()
        .args(["map", "--labels", "name"])
        .arg("--model")
        .arg(&model)
        .arg("--input")
        .arg(data("colors/greys5.csv"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "sample,unit,row,col,distance,label");
    assert_eq!(lines.len(), 6);
    assert!(lines[1].ends_with(",black"));

    let v = run_json(
        somkit()
            .args(["map", "--labels", "name"])
            .arg("--model")
            .arg(&model)
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .arg("--out")
            .arg(dir.path().join("mapped")),
    );
    has_keys(&v, &["samples", "units", "mean_distance", "bmus"]);
    assert_eq!(v["samples"], 16);
    assert_eq!(v["units"], 144);
    let bmus = v["bmus"].as_array().unwrap();
    assert_eq!(bmus.len(), 16);
    for b in bmus {
        let (unit, row, col) = (
            b["unit"].as_u64().unwrap(),
            b["row"].as_u64().unwrap(),
            b["col"].as_u64().unwrap(),
        );
        assert_eq!(unit, row * 12 + col);
        assert!(b["distance"].as_f64().unwrap() >= 0.0);
    }
    let csv = std::fs::read_to_string(dir.path().join("mapped/bmus.csv")).unwrap();
    assert_eq!(csv.lines().count(), 17);
}

#[test]
fn a_corrupt_model_or_a_wrong_dimension_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let model = colour_model(&dir.path().join("model"));
    let mut bytes = std::fs::read(&model).unwrap();
    let n = bytes.len();
    bytes[n / 2] ^= 0xff;
    let corrupt = dir.path().join("corrupt.som");
    std::fs::write(&corrupt, &bytes).unwrap();
    let out = dir.path().join("out");
    let line = run_error(
        somkit()
            .arg("map")
            .arg("--model")
            .arg(&corrupt)
            .arg("--input")
            .arg(data("colors/greys5.csv"))
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("cannot load the model"), "{line}");
    assert!(!out.exists());
    let two = write(dir.path(), "two.csv", "x,y\n1,2\n3,4\n");
    let line = run_error(
        somkit()
            .arg("map")
            .arg("--model")
            .arg(&model)
            .arg("--input")
            .arg(&two)
            .arg("--out")
            .arg(&out),
    );
    assert!(
        line.contains("dimension") || line.contains("data"),
        "{line}"
    );
    assert!(!out.exists());
}

#[test]
fn clusters_add_a_column_and_the_units_partition() {
    let dir = tempfile::tempdir().unwrap();
    let model = colour_model(&dir.path().join("model"));
    let map = |extra: &[&str]| {
        let mut c = somkit();
        c.args(["map", "--labels", "name"])
            .arg("--model")
            .arg(&model)
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .args(extra);
        c
    };
    let out = map(&["--clusters", "3"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "sample,unit,row,col,distance,cluster,label");
    for method in ["ward", "kmeans"] {
        let v = run_json(&mut map(&["--clusters", "3", "--cluster-method", method]));
        let c = &v["clusters"];
        assert_eq!(c["k"], 3);
        assert_eq!(c["method"], method);
        let units: Vec<u64> = c["units"]
            .as_array()
            .unwrap()
            .iter()
            .map(|u| u.as_u64().unwrap())
            .collect();
        assert_eq!(units.len(), 144);
        // Numbered by first appearance: 0, 1, 2 each used, unit 0 in cluster 0.
        assert_eq!(units[0], 0);
        for k in 0..3 {
            assert!(units.contains(&k), "{method}: cluster {k} is empty");
        }
        for b in v["bmus"].as_array().unwrap() {
            let unit = b["unit"].as_u64().unwrap() as usize;
            assert_eq!(b["cluster"].as_u64().unwrap(), units[unit]);
        }
    }
    let v = run_json(&mut map(&["--clusters", "auto"]));
    let k = v["clusters"]["k"].as_u64().unwrap();
    assert!((2..=10).contains(&k), "{k}");
    assert_eq!(v["clusters"]["tried"].as_array().unwrap().len(), 9);
    let v = run_json(&mut map(&[]));
    assert_eq!(v["clusters"], serde_json::Value::Null);
    assert!(v["bmus"][0].get("cluster").is_none());
    let line = run_error(&mut map(&["--clusters", "145"]));
    assert!(line.contains("144 units"), "{line}");
}

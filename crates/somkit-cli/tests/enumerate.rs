//! `somkit enumerate`.

use crate::common::*;

#[test]
fn enumerates_a_random_instance() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args(["enumerate", "--random", "5", "5", "--bins", "10"])
            .arg("--out")
            .arg(dir.path()),
    );
    has_keys(
        &v,
        &[
            "count",
            "min",
            "max",
            "mean",
            "std",
            "histogram",
            "anderson_darling",
            "optimum",
            "som",
            "random",
            "hoeffding",
        ],
    );
    assert_eq!(v["count"], 120);
    let counts: u64 = v["histogram"]["counts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_u64().unwrap())
        .sum();
    assert_eq!(counts, 120);
    assert_eq!(v["histogram"]["counts"].as_array().unwrap().len(), 10);
    assert_eq!(v["histogram"]["edges"].as_array().unwrap().len(), 11);
    let (min, mean, max) = (
        v["min"].as_f64().unwrap(),
        v["mean"].as_f64().unwrap(),
        v["max"].as_f64().unwrap(),
    );
    assert!(min <= mean && mean <= max);
    assert!((v["optimum"]["cost"].as_f64().unwrap() - min).abs() < 1e-9);
    assert_eq!(v["optimum"]["cheaper"], 0);
    let h = v["hoeffding"].as_array().unwrap();
    assert!(
        (h[0].as_f64().unwrap() - mean).abs() < 1e-9 * mean,
        "Hoeffding's mean is exact"
    );
    let z = v["som"]["z_score"].as_f64().unwrap();
    let expected = (v["som"]["cost"].as_f64().unwrap() - mean) / v["std"].as_f64().unwrap();
    assert!((z - expected).abs() < 1e-9, "z = (x - mean)/std");
    let ad = &v["anderson_darling"];
    assert_eq!(ad["n"], 120);
    assert_eq!(ad["sample"], "every arrangement");
    let p = ad["p_value"].as_f64().unwrap();
    assert_eq!(
        ad["rejects_normality_at_5_percent"].as_bool().unwrap(),
        p < 0.05
    );
    assert_eq!(
        files(dir.path()),
        [
            ".somkit.json",
            "enumeration.json",
            "histogram.png",
            "instance.json",
            "qq.png"
        ]
    );
}

#[test]
fn more_robots_than_targets_and_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let inst = write(
        dir.path(),
        "i.csv",
        "kind,x,y\nrobot,0,0\nrobot,1,0\nrobot,2,0\nrobot,3,1\ntarget,0,1\ntarget,3,0\n",
    );
    let v = run_json(
        somkit()
            .arg("enumerate")
            .arg("--instance")
            .arg(&inst)
            .arg("--out")
            .arg(dir.path().join("a")),
    );
    assert_eq!(v["count"], 14, "2! S(4, 2) = 14");
    assert!(v["hoeffding"].is_null());
    let out = dir.path().join("b");
    let line = run_error(
        somkit()
            .args(["enumerate", "--random", "6", "6", "--limit", "100"])
            .arg("--out")
            .arg(&out),
    );
    assert!(
        line.contains("720") || line.contains("arrangements"),
        "{line}"
    );
    assert!(!out.exists());
}

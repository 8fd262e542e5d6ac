//! `somkit assign`.

use crate::common::*;

#[test]
fn all_methods_on_a_random_instance() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args(["assign", "--random", "6", "6", "--seed", "4"])
            .arg("--out")
            .arg(dir.path()),
    );
    has_keys(&v, &["robots", "targets", "optimum", "methods", "files"]);
    let m = &v["methods"];
    let opt = m["exact"]["cost"].as_f64().unwrap();
    assert_eq!(v["optimum"].as_f64().unwrap(), opt);
    for name in ["exact", "som", "random"] {
        let cost = m[name]["cost"].as_f64().unwrap();
        assert!(cost >= opt - 1e-9, "{name}: {cost} < {opt}");
        let a: Vec<u64> = m[name]["assignment"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        let mut sorted = a.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, [0, 1, 2, 3, 4, 5], "{name}: a permutation");
    }
    has_keys(&m["som"], &["travelled", "epochs"]);
    assert!(m["som"]["travelled"].as_f64().unwrap() >= m["som"]["cost"].as_f64().unwrap() - 1e-9);
    assert_eq!(
        files(dir.path()),
        [
            ".somkit.json",
            "assignment_exact.png",
            "assignment_random.png",
            "assignment_som.png",
            "instance.json",
            "result.json"
        ]
    );
}

#[test]
fn one_method_puts_cost_and_assignment_at_the_top() {
    let dir = tempfile::tempdir().unwrap();
    let inst = write(
        dir.path(),
        "inst.json",
        r#"{"robots": [[0, 0], [4, 0], [2, 3]], "targets": [[0, 1], [4, 1]]}"#,
    );
    let v = run_json(
        somkit()
            .args(["assign", "--method", "exact"])
            .arg("--instance")
            .arg(&inst)
            .arg("--out")
            .arg(dir.path().join("o")),
    );
    assert_eq!(v["assignment"].as_array().unwrap().len(), 3);
    let expected = 1.0 + 1.0 + (4.0f64 + 4.0).sqrt();
    assert!((v["cost"].as_f64().unwrap() - expected).abs() < 1e-9, "{v}");
    let v = run_json(
        somkit()
            .args(["assign", "--method", "som", "--preset", "report"])
            .arg("--instance")
            .arg(&inst)
            .arg("--out")
            .arg(dir.path().join("s")),
    );
    has_keys(&v, &["cost", "assignment", "travelled", "epochs"]);
    assert_eq!(v["epochs"], 8, "the report preset runs 8 epochs");
    let csv = write(
        dir.path(),
        "inst.csv",
        "kind,x,y\nrobot,0,0\nrobot,1,1\ntarget,0,1\ntarget,1,0\n",
    );
    let v = run_json(
        somkit()
            .args(["assign", "--method", "random"])
            .arg("--instance")
            .arg(&csv)
            .arg("--out")
            .arg(dir.path().join("r")),
    );
    has_keys(&v, &["cost", "assignment", "expected_cost"]);
}

#[test]
fn bad_instances_are_clear_errors_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let bad = write(
        dir.path(),
        "bad.json",
        r#"{"robots": [[0, 0]], "targets": [[1, "x"]]}"#,
    );
    let line = run_error(
        somkit()
            .arg("assign")
            .arg("--instance")
            .arg(&bad)
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("bad.json"), "{line}");
    let line = run_error(
        somkit()
            .args(["assign", "--random", "2", "3"])
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("robot"), "{line}");
    let line = run_error(
        somkit()
            .args(["assign", "--random", "3", "3", "--beta", "7"])
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("beta"), "{line}");
    assert!(!out.exists());
}

//! `somkit digits`.

use crate::common::*;

#[test]
fn quick_digits_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args(["digits", "--quick", "--epochs", "1", "--side", "6"])
            .arg("--out")
            .arg(dir.path()),
    );
    has_keys(&v, &["plan", "runs", "files", "seconds"]);
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(
        runs.len(),
        4,
        "three learning-rate schedules and the batch map"
    );
    for r in runs {
        let acc = r["test_accuracy"].as_f64().unwrap();
        assert!(acc > 0.2 && acc <= 1.0, "{acc}: well above chance (0.1)");
        assert_eq!(
            r["loss"].as_array().unwrap().len(),
            if r["name"].as_str().unwrap().contains("batch") {
                6
            } else {
                2
            }
        );
    }
    for f in v["files"].as_array().unwrap() {
        assert!(dir.path().join(f[1].as_str().unwrap()).is_file());
    }
}

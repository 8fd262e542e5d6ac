//! `somkit colors`.

use crate::common::*;

#[test]
fn quick_colour_experiments() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args(["colors", "--quick", "--seeds", "2"])
            .arg("--out")
            .arg(dir.path()),
    );
    has_keys(
        &v,
        &[
            "worked_example",
            "rates",
            "fig44_te",
            "files",
            "big_distinct_units",
            "greys_final_te",
        ],
    );
    let w = &v["worked_example"];
    assert!((w["first_distance"].as_f64().unwrap() - 0.866).abs() < 1e-3);
    assert!((w["winner"].as_f64().unwrap() - 0.35).abs() < 1e-6);
    assert!((w["neighbour"].as_f64().unwrap() - (0.5 - 0.15 * (-0.25f64).exp())).abs() < 1e-6);
    let rates = v["rates"].as_array().unwrap();
    assert_eq!(rates.len(), 9);
    for r in rates {
        assert_eq!(r["epochs_to_zero"].as_array().unwrap().len(), 2);
        assert_eq!(r["mean_te"].as_array().unwrap().len(), 26);
    }
    for f in v["files"].as_array().unwrap() {
        let name = f[1].as_str().unwrap();
        assert!(dir.path().join(name).is_file(), "{name}");
    }
    assert!(dir.path().join("colors.json").is_file());
    no_temporaries(dir.path());
}

#[test]
fn a_wrong_data_folder_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let line = run_error(
        somkit()
            .args(["colors", "--quick"])
            .arg("--data-dir")
            .arg(dir.path())
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("not a somkit data folder"), "{line}");
    assert!(!out.exists());
    let line = run_error(
        somkit()
            .args(["colors", "--quick"])
            .env("SOMKIT_DATA", dir.path())
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("SOMKIT_DATA"), "{line}");
}

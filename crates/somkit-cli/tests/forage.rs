use crate::common::{data, files, run_error, run_json, somkit};

#[test]
fn forage_runs_an_experiment_and_prints_the_table_beside_the_papers() {
    let dir = tempfile::tempdir().unwrap();
    let out = somkit()
        .args([
            "forage",
            "--experiment",
            "4.1",
            "--method",
            "all",
            "--runs",
            "3",
            "--quiet",
        ])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for label in [
        "FCGA",
        "PCGA",
        "Random",
        "Sweep",
        "SOM oracle",
        "SOM sensed",
        "Exact oracle",
        "Exact sensed",
    ] {
        assert!(text.contains(label), "{label} missing:\n{text}");
    }
    assert!(text.contains("Table 2"), "{text}");
    assert!(text.contains("34.7"), "the paper's FCGA mean:\n{text}");
    assert_eq!(
        files(dir.path()),
        [".somkit.json", "forage_experiments.json"]
    );
}

#[test]
fn forage_experiments_are_deterministic_for_a_seed() {
    let run = || {
        run_json(
            somkit()
                .args([
                    "forage",
                    "--experiment",
                    "4.3",
                    "--method",
                    "fcga,random",
                    "--runs",
                    "4",
                    "--seed",
                    "9",
                ])
                .arg("--out")
                .arg(tempfile::tempdir().unwrap().path()),
        )
    };
    let (a, b) = (run(), run());
    assert_eq!(a["experiments"], b["experiments"]);
    let rows = a["experiments"][0]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["summary"]["runs"], 4);
}

#[test]
fn forage_draws_a_scenario_with_snapshots_and_an_animation() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args(["forage", "--method", "fcga,som-oracle", "--frames", "5"])
            .arg("--scenario")
            .arg(data("forage/fig5_random_locations.json"))
            .arg("--out")
            .arg(dir.path()),
    );
    assert_eq!(v["runs"].as_array().unwrap().len(), 2);
    let names = files(dir.path());
    for f in [
        "forage_fcga.png",
        "forage_fcga_step10.png",
        "forage_fcga_step20.png",
        "forage_som-oracle.png",
        "forage_fcga.gif",
        "forage.json",
    ] {
        assert!(names.iter().any(|n| n == f), "{f} missing from {names:?}");
    }
    let gif = std::fs::read(dir.path().join("forage_fcga.gif")).unwrap();
    assert_eq!(&gif[..6], b"GIF89a");
    assert_eq!(files(&dir.path().join("frames_fcga")).len(), 5);
}

#[test]
fn forage_rejects_a_bad_scenario_with_one_clear_line() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.json");
    std::fs::write(
        &bad,
        r#"{"robots": [[0, 0]], "targets": [[2, 2]], "obstacles": [[2, 2]]}"#,
    )
    .unwrap();
    let line = run_error(
        somkit()
            .args(["forage", "--scenario"])
            .arg(&bad)
            .arg("--out")
            .arg(dir.path()),
    );
    assert!(
        line.contains("target 0 at (2, 2) lies on an obstacle"),
        "{line}"
    );
    assert_eq!(files(dir.path()), ["bad.json"], "nothing written");
    let line = run_error(somkit().args(["forage", "--experiment", "4.9"]));
    assert!(line.contains("unknown experiment '4.9'"), "{line}");
    let line = run_error(somkit().args(["forage", "--experiment", "4.1", "--runs", "0"]));
    assert!(line.contains("--runs"), "{line}");
}

#[test]
fn forage_presets_choose_the_reading_and_exclude_each_other() {
    let run = |preset: &str| {
        run_json(
            somkit()
                .args([
                    "forage",
                    "--experiment",
                    "4.3",
                    "--method",
                    "fcga",
                    "--runs",
                    "3",
                ])
                .arg(preset)
                .arg("--out")
                .arg(tempfile::tempdir().unwrap().path()),
        )["experiments"][0]["rows"][0]["records"]
            .clone()
    };
    let (repaired, calibrated, tuned) = (run("--repaired"), run("--calibrated"), run("--tuned"));
    assert_ne!(repaired, tuned, "the tuned reading changes FCGA's runs");
    assert_ne!(calibrated, tuned);
    for pair in [
        ["--repaired", "--tuned"],
        ["--calibrated", "--tuned"],
        ["--repaired", "--calibrated"],
    ] {
        let out = somkit()
            .args(["forage", "--experiment", "4.1", "--runs", "1"])
            .args(pair)
            .output()
            .unwrap();
        assert!(!out.status.success(), "{pair:?} accepted");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("cannot be used with"), "{err}");
    }
}

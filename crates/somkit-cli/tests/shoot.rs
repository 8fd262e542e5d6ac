//! `somkit shoot`: collection, training, evaluation, the unit sweep and the pictures, a
//! saved training set reused, and clear errors.

use crate::common::*;

fn shoot(dir: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    run_json(
        somkit()
            .args(["shoot", "--collect", "200", "--trials", "40", "--seed", "3"])
            .args(["--units", "10", "--som-size", "3x3", "--sweep", "5,8"])
            .args(extra)
            .arg("--out")
            .arg(dir),
    )
}

#[test]
fn shoot_collects_trains_evaluates_and_draws() {
    let dir = tempfile::tempdir().unwrap();
    let v = shoot(dir.path(), &["--pictures", "1"]);
    has_keys(&v, &["collection", "shooters", "sweep", "files", "result"]);
    let c = &v["collection"];
    assert_eq!(c["trials"], 200);
    let goals = c["goals"].as_u64().unwrap();
    assert!(
        (60..=180).contains(&goals),
        "about 60 % of random shots score: {goals}"
    );
    let shooters = v["shooters"].as_array().unwrap();
    let names: Vec<&str> = shooters
        .iter()
        .map(|s| s["stem"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["rbf", "som", "random", "centre", "gap"]);
    for s in shooters {
        let r = &s["rates"][0];
        assert_eq!(r["trials"], 40);
        assert!(
            r["low"].as_f64() <= r["rate"].as_f64() && r["rate"].as_f64() <= r["high"].as_f64()
        );
    }
    let sweep = v["sweep"].as_array().unwrap();
    assert_eq!(sweep.len(), 2);
    assert_eq!(sweep[1]["units"], 8);
    let mut listed: Vec<String> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    listed.extend([
        ".somkit.json".into(),
        "collection.json".into(),
        "shoot.json".into(),
    ]);
    listed.sort();
    assert_eq!(files(dir.path()), listed);
    assert!(listed.contains(&"rbf_units.png".to_string()));
    assert!(listed.contains(&"shot1_gap.png".to_string()));
    no_temporaries(dir.path());
}

#[test]
fn a_saved_training_set_gives_the_same_results() {
    let dir = tempfile::tempdir().unwrap();
    let a = shoot(&dir.path().join("a"), &["--pictures", "0"]);
    let saved = dir.path().join("a/collection.json");
    let b = shoot(
        &dir.path().join("b"),
        &["--pictures", "0", "--collection", saved.to_str().unwrap()],
    );
    assert_eq!(a["shooters"], b["shooters"]);
    assert_eq!(a["sweep"], b["sweep"]);
    assert_eq!(a["collection"], b["collection"]);
    assert!(
        !dir.path().join("b/collection.json").exists(),
        "nothing collected"
    );
    let text = String::from_utf8(
        somkit()
            .args([
                "shoot",
                "--collect",
                "100",
                "--trials",
                "20",
                "--sweep",
                "none",
            ])
            .args([
                "--units",
                "5",
                "--som-size",
                "2x2",
                "--pictures",
                "0",
                "--quiet",
            ])
            .arg("--out")
            .arg(dir.path().join("c"))
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    for needle in [
        "paper's RBF network",
        "224/300 = 74.7 %",
        "597/1000 = 59.7 %",
        "widest gap",
    ] {
        assert!(text.contains(needle), "{needle}:\n{text}");
    }
}

#[test]
fn bad_shoot_input_gets_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let empty = write(
        dir.path(),
        "empty.json",
        r#"{"trials": 10, "inputs": [], "angles": [],
            "encoding": {"frame": "field", "order": "by_angle"}}"#,
    );
    let relative = write(
        dir.path(),
        "relative.json",
        r#"{"trials": 1, "inputs": [0.1, 0.2, 0.3, 0.4], "angles": [0.0],
            "encoding": {"frame": "relative_to_goal", "order": "by_angle"}}"#,
    );
    let broken = write(dir.path(), "broken.json", "{");
    let out = dir.path().join("out");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--trials".into(), "0".into()], "evaluation set"),
        (vec!["--collect".into(), "0".into()], "collection"),
        (vec!["--som-size".into(), "0x3".into()], "--som-size"),
        (vec!["--sweep".into(), "ten".into()], "--sweep"),
        (vec!["--units".into(), "0".into()], "at least one unit"),
        (vec!["--pictures".into(), "21".into()], "example trials"),
        (
            vec!["--collection".into(), "missing.json".into()],
            "cannot read",
        ),
        (
            vec!["--collection".into(), broken.display().to_string()],
            "bad training set",
        ),
        (
            vec!["--collection".into(), empty.display().to_string()],
            "training set is empty",
        ),
        (
            vec!["--collection".into(), relative.display().to_string()],
            "RelativeToGoal",
        ),
    ];
    for (args, needle) in cases {
        let line = run_error(
            somkit()
                .args(["shoot", "--quiet"])
                .args(&args)
                .arg("--out")
                .arg(&out),
        );
        assert!(line.contains(needle), "{args:?}: {line}");
    }
    assert!(!out.exists(), "no output for bad input");
}

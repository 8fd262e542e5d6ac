//! `somkit train`.

use crate::common::*;

#[test]
fn trains_colours_and_writes_model_metrics_and_pictures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let v = run_json(
        somkit()
            .args([
                "train", "--rows", "6", "--cols", "7", "--epochs", "5", "--labels", "name",
                "--seed", "3",
            ])
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .arg("--out")
            .arg(&out),
    );
    has_keys(
        &v,
        &[
            "quantization_error",
            "topographic_error",
            "train_seconds",
            "history",
            "files",
            "model",
        ],
    );
    let qe = v["quantization_error"].as_f64().unwrap();
    let te = v["topographic_error"].as_f64().unwrap();
    assert!(qe > 0.0 && qe < 1.0, "{qe}");
    assert!((0.0..=1.0).contains(&te));
    assert!(v["train_seconds"].as_f64().unwrap() >= 0.0);
    let history = v["history"].as_array().unwrap();
    assert_eq!(history.len(), 6, "epoch 0 and 5 epochs");
    for (i, h) in history.iter().enumerate() {
        assert_eq!(h["epoch"].as_u64().unwrap() as usize, i);
        has_keys(
            h,
            &[
                "quantization_error",
                "topographic_error",
                "loss",
                "learning_rate",
                "sigma",
            ],
        );
    }
    assert_eq!(history[5]["quantization_error"].as_f64().unwrap(), qe);
    assert_eq!(
        files(&out),
        [
            ".somkit.json",
            "colour_map.png",
            "component_planes.png",
            "hit_map.png",
            "metrics.json",
            "model.som",
            "u_matrix.png"
        ]
    );
    let on_disk: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(on_disk, v);
    no_temporaries(&out);
}

#[test]
fn the_same_seed_gives_the_same_model() {
    let dir = tempfile::tempdir().unwrap();
    let train = |name: &str, seed: &str| {
        somkit()
            .args([
                "train",
                "--rows",
                "5",
                "--cols",
                "5",
                "--epochs",
                "4",
                "--init",
                "uniform",
                "--quiet",
                "--no-pictures",
                "--labels",
                "name",
                "--seed",
                seed,
            ])
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .arg("--out")
            .arg(dir.path().join(name))
            .assert()
            .success();
        std::fs::read(dir.path().join(name).join("model.som")).unwrap()
    };
    assert_eq!(train("a", "7"), train("b", "7"));
    assert_ne!(train("a", "7"), train("c", "8"));
}

#[test]
fn batch_hexagonal_toroidal_with_svg() {
    let dir = tempfile::tempdir().unwrap();
    let v = run_json(
        somkit()
            .args([
                "train",
                "--rows",
                "4",
                "--cols",
                "6",
                "--topology",
                "hex",
                "--toroidal",
                "--mode",
                "batch",
            ])
            .args([
                "--epochs",
                "3",
                "--sigma",
                "2",
                "--sigma-end",
                "0.5",
                "--neighbourhood",
                "bubble",
                "--svg",
                "--labels",
                "name",
            ])
            .arg("--input")
            .arg(data("colors/colors16.csv"))
            .arg("--out")
            .arg(dir.path()),
    );
    assert_eq!(v["grid"]["topology"], "hex");
    assert_eq!(v["grid"]["toroidal"], true);
    let f = files(dir.path());
    assert!(f.contains(&"u_matrix.svg".to_string()), "{f:?}");
    assert!(f.contains(&"u_matrix.png".to_string()), "{f:?}");
}

#[test]
fn every_schedule_and_init_runs() {
    let dir = tempfile::tempdir().unwrap();
    for (sched, init) in [
        ("constant", "constant"),
        ("exponential", "samples"),
        ("inverse", "pca"),
        ("linear", "uniform"),
    ] {
        let v = run_json(
            somkit()
                .args([
                    "train",
                    "--rows",
                    "3",
                    "--cols",
                    "3",
                    "--epochs",
                    "2",
                    "--no-pictures",
                ])
                .args([
                    "--lr-schedule",
                    sched,
                    "--sigma-schedule",
                    sched,
                    "--init",
                    init,
                    "--time-unit",
                    "epoch",
                    "--labels",
                    "name",
                ])
                .arg("--input")
                .arg(data("colors/greys5.csv"))
                .arg("--out")
                .arg(dir.path().join(sched)),
        );
        assert!(v["quantization_error"].as_f64().unwrap().is_finite());
    }
}

#[test]
fn trains_on_npy_and_on_idx_with_labels() {
    let dir = tempfile::tempdir().unwrap();
    let values: Vec<f32> = (0..60).map(|i| ((i * 7) % 11) as f32 / 10.0).collect();
    let ds = somkit_io::Dataset::new(values, 20, 3).unwrap();
    let npy = dir.path().join("points.npy");
    somkit_io::npy::write(&npy, &ds).unwrap();
    let v = run_json(
        somkit()
            .args(["train", "--rows", "3", "--cols", "3", "--epochs", "2"])
            .arg("--input")
            .arg(&npy)
            .arg("--out")
            .arg(dir.path().join("npy")),
    );
    assert_eq!(v["samples"], 20);
    assert_eq!(v["dim"], 3);

    let v = run_json(
        somkit()
            .args([
                "train",
                "--rows",
                "3",
                "--cols",
                "3",
                "--epochs",
                "1",
                "--mode",
                "batch",
                "--no-history",
            ])
            .arg("--input")
            .arg(data("mnist-10k/images-idx3-ubyte.gz"))
            .arg("--label-file")
            .arg(data("mnist-10k/labels-idx1-ubyte.gz"))
            .arg("--out")
            .arg(dir.path().join("idx")),
    );
    assert_eq!(v["samples"], 10_000);
    assert_eq!(v["dim"], 784);
    assert_eq!(v["labelled"], true);
    assert_eq!(v["history"].as_array().unwrap().len(), 2);
    assert!(
        dir.path().join("idx/codebook.png").is_file(),
        "784-dimensional data gets a mosaic"
    );
}

#[test]
fn a_malformed_csv_is_one_clear_error_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad = write(
        dir.path(),
        "bad.csv",
        "name,r,g,b\nblack,0,0,0\nwhite,1,oops,1\n",
    );
    let out = dir.path().join("out");
    let line = run_error(
        somkit()
            .args(["train", "--rows", "2", "--cols", "2", "--labels", "name"])
            .arg("--input")
            .arg(&bad)
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("bad.csv"), "{line}");
    assert!(
        line.contains("oops") || line.contains("line 3") || line.contains("row"),
        "{line}"
    );
    assert!(!out.exists(), "no output for a failed run");
}

#[test]
fn a_text_column_without_labels_gets_a_hint() {
    let line = run_error(
        somkit()
            .args(["train", "--rows", "2", "--cols", "2", "--input"])
            .arg(data("colors/greys5.csv")),
    );
    assert!(
        line.contains("--labels COL") && line.contains("black"),
        "{line}"
    );
}

#[test]
fn missing_values_need_allow_missing() {
    let dir = tempfile::tempdir().unwrap();
    let gaps = write(dir.path(), "gaps.csv", "a,b\n0,0\n1,\n0.5,0.5\n1,1\n");
    let out = dir.path().join("out");
    let line = run_error(
        somkit()
            .args(["train", "--rows", "2", "--cols", "2"])
            .arg("--input")
            .arg(&gaps)
            .arg("--out")
            .arg(&out),
    );
    assert!(line.contains("--allow-missing"), "{line}");
    assert!(!out.exists());
    run_json(
        somkit()
            .args([
                "train",
                "--rows",
                "2",
                "--cols",
                "2",
                "--allow-missing",
                "--init",
                "uniform",
            ])
            .arg("--input")
            .arg(&gaps)
            .arg("--out")
            .arg(&out),
    );
}

#[test]
fn bad_settings_fail_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let input = data("colors/greys5.csv");
    let cases: &[(&[&str], &str)] = &[
        (&["--rows", "3", "--cols", "3", "--lr=-1"], "learning rate"),
        (&["--rows", "3", "--cols", "3", "--epochs", "0"], "epochs"),
        (&["--rows", "3", "--cols", "3", "--cutoff", "0"], "cutoff"),
        (
            &[
                "--rows",
                "3",
                "--cols",
                "3",
                "--topology",
                "hex",
                "--toroidal",
            ],
            "grid",
        ),
        (&["--rows", "3", "--cols", "3", "--image", "2y2"], "--image"),
        (&["--rows", "3", "--cols", "3", "--image", "2x2"], "pixels"),
    ];
    for (args, needle) in cases {
        let line = run_error(
            somkit()
                .arg("train")
                .args(*args)
                .args(["--labels", "name"])
                .arg("--input")
                .arg(&input)
                .arg("--out")
                .arg(&out),
        );
        assert!(line.contains(needle), "{args:?}: {line}");
    }
    let line = run_error(somkit().args([
        "train",
        "--rows",
        "2",
        "--cols",
        "2",
        "--input",
        "/nonexistent.csv",
    ]));
    assert!(line.contains("does not exist"), "{line}");
    let line = run_error(
        somkit()
            .args(["train", "--rows", "2", "--cols", "2", "--input"])
            .arg(data("README.md")),
    );
    assert!(line.contains("format"), "{line}");
}

//! Distributed training under `mpirun` (built and run only with `--features mpi`):
//!
//! ```text
//! cargo test -p somkit-cli --features mpi --test mpi
//! ```
//!
//! Each test starts `mpirun --allow-run-as-root --oversubscribe -np P` on this machine
//! under `timeout`, so a hang fails the test instead of blocking it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::Value;
use somkit::Som;
use somkit_io::Dataset;

/// Seconds a whole mpirun may take before `timeout` ends it (exit status 124).
const TIMEOUT_SECONDS: &str = "120";

fn somkit() -> &'static str {
    env!("CARGO_BIN_EXE_somkit")
}

/// `somkit train ARGS` in one process, which must succeed.
fn single(args: &[&str]) {
    let out = Command::new(somkit())
        .arg("train")
        .args(args)
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .expect("somkit runs");
    assert!(
        out.status.success(),
        "single-process run failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `mpirun` with the given program groups (`-np N somkit train --distributed ARGS`, joined
/// by `:` as an MPMD job), under a timeout.
fn mpirun(groups: &[(usize, Vec<&str>)]) -> Output {
    let mut c = Command::new("timeout");
    c.args([
        TIMEOUT_SECONDS,
        "mpirun",
        "--allow-run-as-root",
        "--oversubscribe",
    ]);
    for (i, (ranks, args)) in groups.iter().enumerate() {
        if i > 0 {
            c.arg(":");
        }
        c.args([
            "-np",
            &ranks.to_string(),
            somkit(),
            "train",
            "--distributed",
        ]);
        c.args(args);
    }
    c.env("RAYON_NUM_THREADS", "1");
    let out = c
        .output()
        .expect("mpirun runs (install openmpi-bin, or another MPI, to test the mpi feature)");
    assert_ne!(
        out.status.code(),
        Some(124),
        "mpirun did not finish within {TIMEOUT_SECONDS} s: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn mpirun_ok(ranks: usize, args: &[&str]) {
    let out = mpirun(&[(ranks, args.to_vec())]);
    assert!(
        out.status.success(),
        "distributed run failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Seeded values that are multiples of 2^-24 in [0, 1): every f64 sum of them is exact.
fn uniform(rows: usize, dim: usize, seed: u64) -> Vec<f32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..rows * dim)
        .map(|_| (rng.next_u32() >> 8) as f32 / 16_777_216.0)
        .collect()
}

/// Seeded values spread over 30 binades, so that f64 sums of them round.
fn spread(rows: usize, dim: usize, seed: u64) -> Vec<f32> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..rows * dim)
        .map(|_| {
            let mantissa = 1.0 + (rng.next_u32() >> 9) as f32 / 8_388_608.0;
            let exponent = (rng.next_u32() % 31) as i32 - 20;
            mantissa * 2f32.powi(exponent)
        })
        .collect()
}

fn write_npy(dir: &Path, name: &str, values: Vec<f32>, dim: usize) -> PathBuf {
    let rows = values.len() / dim;
    let path = dir.join(name);
    somkit_io::npy::write(&path, &Dataset::new(values, rows, dim).unwrap()).unwrap();
    path
}

fn metrics(dir: &Path) -> Value {
    let text = std::fs::read_to_string(dir.join("metrics.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn model(dir: &Path) -> Som {
    Som::load(dir.join("model.som")).unwrap()
}

/// Largest absolute difference between two codebooks.
fn max_difference(a: &Som, b: &Som) -> f32 {
    assert_eq!(a.codebook().len(), b.codebook().len());
    a.codebook()
        .iter()
        .zip(b.codebook())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

fn relative_close(a: &Value, b: &Value, what: &str) {
    let (a, b) = (a[what].as_f64().unwrap(), b[what].as_f64().unwrap());
    assert!(
        (a - b).abs() <= 1e-12 * a.abs().max(1e-300),
        "{what}: {a} vs {b}"
    );
}

#[test]
fn two_ranks_give_the_single_process_map_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let input = write_npy(dir.path(), "data.npy", uniform(1001, 5, 7), 5);
    let input = input.to_str().unwrap();
    for init in ["samples", "uniform"] {
        let one = dir.path().join(format!("one-{init}"));
        let two = dir.path().join(format!("two-{init}"));
        let common = [
            "--input", input, "--rows", "6", "--cols", "7", "--mode", "batch", "--epochs", "8",
            "--init", init, "--quiet",
        ];
        single(&[&common[..], &["--out", one.to_str().unwrap()]].concat());
        mpirun_ok(
            2,
            &[&common[..], &["--out", two.to_str().unwrap()]].concat(),
        );
        let (a, b) = (model(&one), model(&two));
        assert_eq!(a.codebook(), b.codebook(), "--init {init}");
        let (ma, mb) = (metrics(&one), metrics(&two));
        for what in ["quantization_error", "topographic_error", "loss"] {
            relative_close(&ma, &mb, what);
        }
        assert_eq!(mb["samples"], 1001);
        assert_eq!(mb["distributed"]["ranks"], 2);
        assert_eq!(
            mb["distributed"]["slices"],
            serde_json::json!([[0, 500], [500, 1001]])
        );
        assert_eq!(ma["history"].as_array().unwrap().len(), 9);
        assert_eq!(mb["history"].as_array().unwrap().len(), 9);
        assert!(two.join("hit_map.png").is_file());
    }
}

#[test]
fn three_uneven_ranks_with_labels_and_rounding_sums_stay_within_f32_rounding() {
    let dir = tempfile::tempdir().unwrap();
    let (rows, dim) = (301, 4);
    let values = spread(rows, dim, 11);
    let mut csv = String::from("a,b,c,d,name\n");
    for (i, row) in values.chunks(dim).enumerate() {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        csv += &format!("{},class{}\n", cells.join(","), i % 3);
    }
    let input = dir.path().join("data.csv");
    std::fs::write(&input, csv).unwrap();
    let (one, three) = (dir.path().join("one"), dir.path().join("three"));
    let common = [
        "--input",
        input.to_str().unwrap(),
        "--labels",
        "name",
        "--rows",
        "4",
        "--cols",
        "5",
        "--mode",
        "batch",
        "--epochs",
        "6",
        "--init",
        "samples",
        "--no-pictures",
        "--quiet",
    ];
    single(&[&common[..], &["--out", one.to_str().unwrap()]].concat());
    mpirun_ok(
        3,
        &[&common[..], &["--out", three.to_str().unwrap()]].concat(),
    );
    let (a, b) = (model(&one), model(&three));
    let scale = values.iter().fold(0f32, |m, v| m.max(v.abs()));
    let diff = max_difference(&a, &b);
    eprintln!("largest codebook difference {diff:e} (data up to {scale:e})");
    assert!(
        diff <= 1e-6 * scale,
        "codebooks differ by {diff} (data up to {scale})"
    );
    assert_eq!(a.labels(), b.labels(), "label votes");
    assert!(b.labels().is_some());
    assert_eq!(metrics(&three)["samples"], 301);
    assert_eq!(metrics(&three)["labelled"], true);
}

/// The error lines of a failed run, one per rank expected.
fn error_lines(out: &Output) -> Vec<String> {
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.starts_with("somkit: error: "))
        .map(str::to_string)
        .collect()
}

#[test]
fn a_missing_input_on_one_rank_stops_every_rank() {
    let dir = tempfile::tempdir().unwrap();
    let input = write_npy(dir.path(), "data.npy", uniform(100, 3, 1), 3);
    let missing = dir.path().join("missing.npy");
    let out_dir = dir.path().join("out");
    let args = |input: &Path| -> Vec<String> {
        [
            "--input",
            input.to_str().unwrap(),
            "--rows",
            "3",
            "--cols",
            "3",
            "--mode",
            "batch",
            "--out",
            out_dir.to_str().unwrap(),
        ]
        .map(String::from)
        .to_vec()
    };
    let (good, bad) = (args(&input), args(&missing));
    let out = mpirun(&[
        (1, good.iter().map(String::as_str).collect()),
        (1, bad.iter().map(String::as_str).collect()),
    ]);
    assert!(!out.status.success());
    let lines = error_lines(&out);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines
            .iter()
            .any(|l| l.contains("rank 1 of 2: input file") && l.contains("does not exist")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("rank 0 of 2: stopping, because rank 1 could not")),
        "{lines:?}"
    );
    assert!(!out_dir.exists(), "nothing is written");
}

#[test]
fn a_bad_row_in_one_slice_stops_every_rank() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("x,y\n");
    for i in 0..40 {
        csv += &if i == 30 {
            "0.5,oops\n".to_string()
        } else {
            format!("{},{}\n", i as f32 / 40.0, 1.0 - i as f32 / 40.0)
        };
    }
    let input = dir.path().join("data.csv");
    std::fs::write(&input, csv).unwrap();
    let out_dir = dir.path().join("out");
    let out = mpirun(&[(
        2,
        vec![
            "--input",
            input.to_str().unwrap(),
            "--rows",
            "2",
            "--cols",
            "2",
            "--mode",
            "batch",
            "--out",
            out_dir.to_str().unwrap(),
        ],
    )]);
    assert!(!out.status.success());
    let lines = error_lines(&out);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines
            .iter()
            .any(|l| l.contains("rank 1 of 2: cannot load rows 20..40")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("rank 0 of 2: stopping, because rank 1 could not load its slice")),
        "{lines:?}"
    );
    assert!(!out_dir.exists(), "nothing is written");
}

//! Helpers shared by the command-line tests.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use serde_json::Value;

/// The `somkit` binary, with the data folder found from the source tree.
pub fn somkit() -> Command {
    let mut c = Command::cargo_bin("somkit").expect("the somkit binary is built");
    c.env_remove("SOMKIT_DATA");
    c
}

/// A file of the bundled data folder.
pub fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data")
        .join(rel)
}

/// Parses standard output as one JSON object.
pub fn json(stdout: &[u8]) -> Value {
    let text = std::str::from_utf8(stdout).expect("UTF-8 output");
    let v: Value = serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"));
    assert!(v.is_object(), "not an object: {text}");
    v
}

/// Runs a command that must succeed with `--json` and returns its JSON.
pub fn run_json(cmd: &mut Command) -> Value {
    let out = cmd.arg("--json").arg("--quiet").output().expect("runs");
    assert!(
        out.status.success(),
        "failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    json(&out.stdout)
}

/// Runs a command that must fail with exit code 1 and one error line; returns the line.
pub fn run_error(cmd: &mut Command) -> String {
    let out = cmd.output().expect("runs");
    assert_eq!(
        out.status.code(),
        Some(1),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "one error line expected: {err}");
    assert!(lines[0].starts_with("somkit: error: "), "{err}");
    lines[0].to_string()
}

/// The names of the files in a folder, sorted.
pub fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    v.sort();
    v
}

/// Asserts that a folder holds no leftover temporary file.
pub fn no_temporaries(dir: &Path) {
    for f in files(dir) {
        assert!(!f.starts_with(".somkit-"), "temporary file left: {f}");
        let p = dir.join(&f);
        if p.is_dir() {
            no_temporaries(&p);
        }
    }
}

/// Writes a text file into `dir`.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Asserts that a JSON object has every key.
pub fn has_keys(v: &Value, keys: &[&str]) {
    for k in keys {
        assert!(v.get(k).is_some(), "missing key {k} in {v}");
    }
}

/// Trains a small labelled colour model into `dir` and returns the model path.
pub fn colour_model(dir: &Path) -> PathBuf {
    somkit()
        .args([
            "train",
            "--rows",
            "12",
            "--cols",
            "12",
            "--epochs",
            "50",
            "--labels",
            "name",
            "--quiet",
            "--no-pictures",
        ])
        .arg("--input")
        .arg(data("colors/colors16.csv"))
        .arg("--out")
        .arg(dir)
        .assert()
        .success();
    dir.join("model.som")
}

//! Interrupted training: a run stopped by SIGTERM (or killed by SIGKILL) after a checkpoint
//! leaves the earlier results of its folder intact and no partial or temporary file, and
//! `--resume` then writes the uninterrupted run's model byte for byte.
//!
//! The data (4,000 samples of dimension 8 on a 15 x 15 map) make an epoch last about a
//! tenth of a second in the dev profile, so the run is still going when its first
//! checkpoint appears; the test waits for that file, with a timeout, before it signals.

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

use crate::common::*;

/// Epochs of the run; a checkpoint every [`EVERY`].
const EPOCHS: usize = 20;
const EVERY: usize = 2;
/// How long a checkpoint may take to appear.
const PATIENCE: Duration = Duration::from_secs(120);

/// Writes `d.csv`: 4,000 deterministic samples of dimension 8 in [0, 1].
fn data(dir: &Path) {
    let mut text = String::new();
    for i in 0..4000 {
        let row: Vec<String> = (0..8)
            .map(|j| {
                format!(
                    "{:.4}",
                    (i as f64 * 0.37 * (j + 1) as f64).sin() * 0.5 + 0.5
                )
            })
            .collect();
        text.push_str(&row.join(","));
        text.push('\n');
    }
    write(dir, "d.csv", &text);
}

/// `somkit train` on `d.csv` into `out` for `epochs` epochs, with `extra` flags.
fn train(dir: &Path, out: &str, epochs: usize, extra: &[&str]) -> Command {
    let mut c = Command::new(assert_cmd::cargo::cargo_bin("somkit"));
    c.current_dir(dir)
        .env_remove("SOMKIT_DATA")
        .args(["train", "--input", "d.csv", "--rows", "15", "--cols", "15"])
        .args(["--epochs", &epochs.to_string(), "--no-pictures", "--quiet"])
        .args(["--out", out])
        .args(extra);
    c
}

fn run_ok(mut c: Command) {
    let out = c.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Waits until `path` exists; fails if the child ends first or time runs out.
fn wait_for(path: &Path, child: &mut Child) {
    let start = Instant::now();
    while !path.exists() {
        if let Some(status) = child.try_wait().unwrap() {
            panic!(
                "the run ended ({status}) before {} appeared",
                path.display()
            );
        }
        assert!(
            start.elapsed() < PATIENCE,
            "{} did not appear in time",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Waits until the process catches `signal` (its handler is installed: the bit is set in
/// `SigCgt` of `/proc/PID/status`).
fn wait_until_caught(child: &mut Child, signal: libc::c_int) {
    let start = Instant::now();
    loop {
        let status =
            std::fs::read_to_string(format!("/proc/{}/status", child.id())).unwrap_or_default();
        let caught = status
            .lines()
            .find_map(|l| l.strip_prefix("SigCgt:"))
            .and_then(|hex| u64::from_str_radix(hex.trim(), 16).ok())
            .is_some_and(|mask| mask >> (signal - 1) & 1 == 1);
        if caught {
            return;
        }
        assert!(child.try_wait().unwrap().is_none(), "the process ended");
        assert!(
            start.elapsed() < PATIENCE,
            "the signal handler did not appear"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// metrics.json without its timing, which differs between runs.
fn metrics_without_time(dir: &Path) -> Value {
    let text = std::fs::read_to_string(dir.join("metrics.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v.as_object_mut().unwrap().remove("train_seconds");
    v
}

/// The checkpoint in `dir` is a complete, matching pair; returns its epoch.
fn checkpoint_epoch(dir: &Path) -> usize {
    let state: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("checkpoint.json")).unwrap())
            .expect("checkpoint.json is complete JSON");
    let bytes = std::fs::read(dir.join("checkpoint.som")).unwrap();
    let next = std::fs::read(dir.join("checkpoint.som.next")).ok();
    let crc = state["model_crc32"].as_u64().unwrap() as u32;
    let matching = [Some(bytes), next]
        .into_iter()
        .flatten()
        .find(|b| crc32fast::hash(b) == crc)
        .expect("a map with the CRC-32 the state names");
    somkit::Som::from_bytes(&matching).expect("the checkpoint map loads");
    state["epoch"].as_u64().unwrap() as usize
}

/// An earlier run's results in `out`, which the interrupted run must leave as they are.
fn earlier_results(dir: &Path, out: &str) -> Vec<(String, Vec<u8>)> {
    run_ok(train(dir, out, 1, &["--seed", "9"]));
    files(&dir.join(out))
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(dir.join(out).join(&f)).unwrap();
            (f, bytes)
        })
        .collect()
}

fn still_there(dir: &Path, out: &str, earlier: &[(String, Vec<u8>)]) {
    for (name, bytes) in earlier {
        let now = std::fs::read(dir.join(out).join(name)).unwrap();
        assert!(&now == bytes, "{name} of the earlier run changed");
    }
}

#[test]
fn sigterm_or_sigkill_after_a_checkpoint_then_resume_gives_the_uninterrupted_model() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    data(dir);
    run_ok(train(dir, "full", EPOCHS, &[]));
    let full_model = std::fs::read(dir.join("full/model.som")).unwrap();
    let full_metrics = metrics_without_time(&dir.join("full"));
    let every = EVERY.to_string();
    let checkpointing = ["--checkpoint-every", every.as_str()];

    // SIGTERM: the run stops after the epoch under way, saves a checkpoint and says so.
    let earlier = earlier_results(dir, "term");
    let mut child = train(dir, "term", EPOCHS, &checkpointing)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for(&dir.join("term/checkpoint.json"), &mut child);
    // SAFETY: kill(2) on the child's process id.
    assert_eq!(
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) },
        0
    );
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{stderr}");
    let epoch = checkpoint_epoch(&dir.join("term"));
    assert!((1..EPOCHS).contains(&epoch), "stopped at epoch {epoch}");
    assert_eq!(
        stderr.trim_end(),
        format!(
            "somkit: error: interrupted by SIGTERM after epoch {epoch} of {EPOCHS}: no results written; \
             the checkpoint of epoch {epoch} is in term: train again with --resume to go on"
        )
    );
    still_there(dir, "term", &earlier);
    no_temporaries(&dir.join("term"));
    let mut resume = train(dir, "term", EPOCHS, &checkpointing);
    resume.arg("--resume");
    run_ok(resume);
    assert!(
        std::fs::read(dir.join("term/model.som")).unwrap() == full_model,
        "the resumed model differs from the uninterrupted one"
    );
    assert_eq!(metrics_without_time(&dir.join("term")), full_metrics);
    no_temporaries(&dir.join("term"));

    // SIGKILL: nothing can be saved, but the last checkpoint is a complete pair.
    let earlier = earlier_results(dir, "kill");
    let mut child = train(dir, "kill", EPOCHS, &checkpointing)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_for(&dir.join("kill/checkpoint.json"), &mut child);
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success());
    let epoch = checkpoint_epoch(&dir.join("kill"));
    assert!(
        epoch.is_multiple_of(EVERY) && epoch < EPOCHS,
        "checkpoint of epoch {epoch}"
    );
    still_there(dir, "kill", &earlier);
    let mut resume = train(dir, "kill", EPOCHS, &checkpointing);
    resume.arg("--resume");
    run_ok(resume);
    assert!(
        std::fs::read(dir.join("kill/model.som")).unwrap() == full_model,
        "the model resumed after SIGKILL differs from the uninterrupted one"
    );
    assert_eq!(metrics_without_time(&dir.join("kill")), full_metrics);
    no_temporaries(&dir.join("kill"));
}

#[test]
fn sigint_outside_training_stops_at_once_without_partial_files() {
    // An enumeration of 12! (about 4.8 x 10^8) arrangements, seconds of work, checks no
    // flag: the first signal ends it, and it had written nothing yet.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::create_dir_all(dir.join("out")).unwrap();
    write(&dir.join("out"), "earlier.txt", "earlier\n");
    let mut child = Command::new(assert_cmd::cargo::cargo_bin("somkit"))
        .current_dir(dir)
        .args([
            "enumerate",
            "--random",
            "12",
            "12",
            "--quiet",
            "--out",
            "out",
        ])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_until_caught(&mut child, libc::SIGINT);
    std::thread::sleep(Duration::from_millis(200));
    // SAFETY: kill(2) on the child's process id.
    assert_eq!(
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) },
        0
    );
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "somkit: error: interrupted by SIGINT: stopped at once; every file written so far is complete"
    );
    assert_eq!(files(&dir.join("out")), ["earlier.txt"]);
    no_temporaries(dir);
}

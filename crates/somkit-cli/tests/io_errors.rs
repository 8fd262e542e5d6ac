//! Every I/O error reaches the user once: each layer either prints the system's message or
//! chains it, never both, so the one error line never repeats it.

use crate::common::*;

/// Checks that the system's message (`… (os error N)`) stands exactly once in `line`, and
/// that no `: `-separated part of the line repeats.
fn says_it_once(line: &str) {
    let os = line
        .find("(os error")
        .unwrap_or_else(|| panic!("no system error in {line}"));
    let start = line[..os].rfind(": ").map_or(0, |i| i + 2);
    let end = os + line[os..].find(')').unwrap() + 1;
    let system = &line[start..end];
    assert_eq!(
        line.matches(system).count(),
        1,
        "{system:?} repeated in {line}"
    );
    let parts: Vec<&str> = line.split(": ").collect();
    for (i, p) in parts.iter().enumerate() {
        assert!(!parts[i + 1..].contains(p), "{p:?} repeated in {line}");
    }
}

#[test]
fn a_missing_model_file_is_named_once() {
    let dir = tempfile::tempdir().unwrap();
    let line = run_error(
        somkit()
            .arg("map")
            .arg("--model")
            .arg(dir.path().join("missing.som"))
            .arg("--input")
            .arg(data("colors/greys5.csv")),
    );
    assert!(line.contains("missing.som"), "{line}");
    says_it_once(&line);
}

#[test]
fn an_input_that_cannot_be_opened_is_named_once() {
    let dir = tempfile::tempdir().unwrap();
    // A file name longer than the system allows: looking it up fails.
    let input = dir.path().join(format!("{}.csv", "x".repeat(300)));
    let line = run_error(
        somkit()
            .args(["train", "--rows", "2", "--cols", "2", "--quiet"])
            .arg("--input")
            .arg(&input)
            .arg("--out")
            .arg(dir.path().join("out")),
    );
    assert!(line.contains("xxx.csv"), "{line}");
    says_it_once(&line);
}

#[test]
fn a_missing_routing_instance_is_named_once() {
    let dir = tempfile::tempdir().unwrap();
    let line = run_error(
        somkit()
            .arg("route")
            .arg("--instance")
            .arg(dir.path().join("missing.txt")),
    );
    assert!(line.contains("missing.txt"), "{line}");
    says_it_once(&line);
}

#[test]
fn an_output_folder_that_cannot_be_made_is_named_once() {
    let dir = tempfile::tempdir().unwrap();
    // A folder name longer than the system allows: creating it fails.
    let out = dir.path().join("x".repeat(300));
    let line = run_error(
        somkit()
            .args(["assign", "--random", "3", "3", "--quiet"])
            .arg("--out")
            .arg(&out),
    );
    says_it_once(&line);
}

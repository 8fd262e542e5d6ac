//! `somkit assign --costs FILE`: a given cost matrix, CSV or NPY.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::common::*;

/// The least (or greatest) total of `min(rows, cols)` pairs, by trying every injection of
/// the shorter side into the longer one.
fn brute_force(m: &[Vec<f64>], maximise: bool) -> f64 {
    fn go(m: &[Vec<f64>], i: usize, used: &mut Vec<bool>, sign: f64) -> f64 {
        if i == m.len() {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        for j in 0..used.len() {
            if !used[j] && m[i][j].is_finite() {
                used[j] = true;
                best = best.min(sign * m[i][j] + go(m, i + 1, used, sign));
                used[j] = false;
            }
        }
        best
    }
    let tall = m.len() > m[0].len();
    let t: Vec<Vec<f64>> = if tall {
        (0..m[0].len())
            .map(|j| m.iter().map(|r| r[j]).collect())
            .collect()
    } else {
        m.to_vec()
    };
    let sign = if maximise { -1.0 } else { 1.0 };
    sign * go(&t, 0, &mut vec![false; t[0].len()], sign)
}

fn csv_text(m: &[Vec<f64>]) -> String {
    m.iter()
        .map(|r| {
            r.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn indices(v: &Value, key: &str) -> Vec<usize> {
    v[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key} in {v}"))
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect()
}

/// Checks the JSON of a solved matrix: valid pairs, their sum, and the brute-force optimum.
fn check(v: &Value, m: &[Vec<f64>], maximise: bool) {
    let (rows, cols) = (indices(v, "row_ind"), indices(v, "col_ind"));
    assert_eq!(rows.len(), m.len().min(m[0].len()));
    assert!(rows.windows(2).all(|w| w[0] < w[1]), "row_ind ascending");
    let mut c = cols.clone();
    c.sort_unstable();
    c.dedup();
    assert_eq!(c.len(), cols.len(), "distinct columns");
    let sum: f64 = rows.iter().zip(&cols).map(|(&i, &j)| m[i][j]).sum();
    let cost = v["cost"].as_f64().unwrap();
    assert!((sum - cost).abs() < 1e-9, "{sum} vs {cost}");
    let best = brute_force(m, maximise);
    assert!((cost - best).abs() < 1e-9, "{cost} vs brute force {best}");
}

fn solve(dir: &Path, file: &Path, extra: &[&str]) -> Value {
    run_json(
        somkit()
            .args(["assign", "--costs"])
            .arg(file)
            .args(extra)
            .arg("--out")
            .arg(dir.join("out")),
    )
}

/// Fixed pseudo-random entries in [0, 10).
fn matrix(rows: usize, cols: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut s = seed;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 33) % 1000) as f64 / 100.0
    };
    (0..rows)
        .map(|_| (0..cols).map(|_| next()).collect())
        .collect()
}

#[test]
fn csv_square_wide_and_tall_match_brute_force_both_ways() {
    let dir = tempfile::tempdir().unwrap();
    for (seed, (r, c)) in [(5, 5), (3, 6), (6, 4), (1, 4), (4, 1)]
        .into_iter()
        .enumerate()
    {
        let m = matrix(r, c, seed as u64);
        let file = write(dir.path(), &format!("m{seed}.csv"), &csv_text(&m));
        for maximise in [false, true] {
            let extra: &[&str] = if maximise { &["--maximize"] } else { &[] };
            let v = solve(dir.path(), &file, extra);
            assert_eq!(
                (v["rows"].as_u64(), v["cols"].as_u64()),
                (Some(r as u64), Some(c as u64))
            );
            let goal = if maximise { "maximise" } else { "minimise" };
            assert_eq!(v["goal"], goal);
            check(&v, &m, maximise);
        }
    }
    assert_eq!(
        files(&dir.path().join("out")),
        [".somkit.json", "result.json"]
    );
}

#[test]
fn infinite_entries_forbid_pairs() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "m.csv", "10,inf,inf\ninf,inf,1\ninf,7,inf\n");
    let v = solve(dir.path(), &file, &[]);
    assert_eq!(indices(&v, "col_ind"), [0, 2, 1]);
    assert_eq!(v["cost"].as_f64(), Some(18.0));
    assert_eq!(v["assignment"], serde_json::json!([0, 2, 1]));
    let file = write(dir.path(), "t.csv", "1,-inf\n-inf,2\n5,-inf\n");
    let v = solve(dir.path(), &file, &["--maximise"]);
    assert_eq!(v["assignment"], serde_json::json!([null, 1, 0]));
    assert_eq!(v["cost"].as_f64(), Some(7.0));
}

/// An NPY file of float64 values, C order.
fn npy(dir: &Path, name: &str, shape: &str, values: &[f64]) -> PathBuf {
    let mut header =
        format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {shape}, }}").into_bytes();
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(b' ');
    }
    header.push(b'\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend((header.len() as u16).to_le_bytes());
    bytes.extend(header);
    bytes.extend(values.iter().flat_map(|v| v.to_le_bytes()));
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn npy_matrix_and_the_table() {
    let dir = tempfile::tempdir().unwrap();
    let m = matrix(4, 6, 9);
    let flat: Vec<f64> = m.iter().flatten().copied().collect();
    let file = npy(dir.path(), "m.npy", "(4, 6)", &flat);
    check(&solve(dir.path(), &file, &[]), &m, false);
    let out = somkit()
        .args(["assign", "--quiet", "--costs"])
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("row  column"), "{text}");
    assert_eq!(text.lines().count(), 2 + 4 + 1, "{text}");
    assert!(text.contains("total cost"), "{text}");
}

#[test]
fn bad_matrices_are_errors_naming_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let costs = |file: &Path| {
        let mut c = somkit();
        c.args(["assign", "--costs"])
            .arg(file)
            .arg("--out")
            .arg(&out);
        c
    };
    let cases = [
        (
            "nan.csv",
            "1,2\nnan,3\n",
            "entry (1, 0) is NaN (NaN is not a cost)",
        ),
        ("neg.csv", "1,-inf\n2,3\n", "entry (0, 1) is -inf"),
        ("inf.csv", "inf,inf\n1,2\n", "the cost matrix is infeasible"),
        (
            "ragged.csv",
            "1,2\n3\n",
            "line 2 has 1 values, the first row 2",
        ),
        (
            "text.csv",
            "1,2\n3,four\n",
            "line 2, column 2: \"four\" is not a number",
        ),
        ("empty.csv", "", "no rows"),
    ];
    for (name, text, message) in cases {
        let file = write(dir.path(), name, text);
        let line = run_error(&mut costs(&file));
        assert!(line.contains(message), "{name}: {line}");
        assert!(line.contains(name), "{name}: the file is named: {line}");
    }
    let one_d = npy(dir.path(), "v.npy", "(3,)", &[1.0, 2.0, 3.0]);
    let line = run_error(&mut costs(&one_d));
    assert!(line.contains("a cost matrix is a 2-D array"), "{line}");
    let short = npy(dir.path(), "s.npy", "(2, 2)", &[1.0, 2.0, 3.0]);
    let line = run_error(&mut costs(&short));
    assert!(line.contains("the file holds 24 bytes of data"), "{line}");
    let line = run_error(&mut costs(&dir.path().join("none.csv")));
    assert!(line.contains("cannot read cost matrix file"), "{line}");
    assert!(!out.exists(), "nothing written on failure");
}

#[test]
fn costs_conflicts_with_an_instance_and_maximize_needs_costs() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "m.csv", "1,2\n3,4\n");
    let with = |args: &[&str]| {
        somkit()
            .args(["assign", "--costs"])
            .arg(&file)
            .args(args)
            .assert()
    };
    with(&["--random", "3", "3"]).code(2);
    with(&["--method", "som"]).code(2);
    let line = run_error(
        somkit()
            .args(["assign", "--random", "3", "3", "--maximize", "--out"])
            .arg(dir.path().join("out")),
    );
    assert!(
        line.contains("--maximize applies to a cost matrix"),
        "{line}"
    );
    assert!(!dir.path().join("out").exists());
    somkit().arg("assign").assert().code(2);
}

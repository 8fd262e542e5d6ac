//! `somkit roles`: the comparison tables, the examples with their pictures, determinism
//! and clear errors.

use crate::common::*;

fn roles(dir: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    run_json(
        somkit()
            .args(["roles", "--sizes", "3x3", "--instances", "6", "--seed", "4"])
            .args(extra)
            .arg("--out")
            .arg(dir),
    )
}

/// The comparisons without the clock's figures.
fn without_micros(v: &serde_json::Value) -> serde_json::Value {
    let mut v = v.clone();
    for c in v.as_array_mut().unwrap() {
        for row in c["rows"].as_array_mut().unwrap() {
            row.as_object_mut().unwrap().remove("micros");
        }
    }
    v
}

#[test]
fn roles_compares_every_method_and_draws_the_examples() {
    let dir = tempfile::tempdir().unwrap();
    let v = roles(dir.path(), &[]);
    has_keys(&v, &["comparisons", "examples", "files", "result"]);
    let comparisons = v["comparisons"].as_array().unwrap();
    // Two rules, each on the random 3 x 3 set and the soccer scenario.
    assert_eq!(comparisons.len(), 4);
    for c in comparisons {
        assert_eq!(c["instances"], 6);
        let rows = c["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 5);
        assert_eq!(rows[0]["method"], "exact");
        assert_eq!(rows[0]["benefit_ratio"], 1.0);
        for r in rows {
            assert!(r["benefit_ratio"].as_f64().unwrap() <= 1.0 + 1e-9, "{r}");
        }
        if c["unqualified"] == "forbidden" {
            for r in &rows[..3] {
                assert_eq!(r["unqualified"], 0.0, "{r}");
            }
        }
    }
    let soccer = &comparisons[1];
    assert_eq!(
        (soccer["robots"].as_u64(), soccer["tasks"].as_u64()),
        (Some(5), Some(4))
    );
    let examples = v["examples"].as_array().unwrap();
    assert_eq!(examples.len(), 2);
    assert!(examples[1]["soccer"].is_array(), "the ball and the phase");
    let files_listed = v["files"].as_array().unwrap();
    assert_eq!(files_listed.len(), 10);
    let written = files(dir.path());
    for f in files_listed {
        assert!(written.contains(&f.as_str().unwrap().to_string()), "{f}");
    }
    assert!(written.contains(&"roles.json".to_string()));
    assert!(
        written.contains(&"soccer_roles_exact.png".to_string()),
        "{written:?}"
    );
    no_temporaries(dir.path());
}

#[test]
fn roles_are_deterministic_for_a_seed_and_print_tables() {
    let dir = tempfile::tempdir().unwrap();
    let a = roles(&dir.path().join("a"), &["--unqualified", "zero"]);
    let b = roles(&dir.path().join("b"), &["--unqualified", "zero"]);
    assert_eq!(a["comparisons"].as_array().unwrap().len(), 2);
    assert_eq!(
        without_micros(&a["comparisons"]),
        without_micros(&b["comparisons"])
    );
    assert_eq!(a["examples"], b["examples"]);
    let out = somkit()
        .args([
            "roles",
            "--sizes",
            "3x3",
            "--instances",
            "2",
            "--no-soccer",
            "--quiet",
        ])
        .args(["--unqualified", "forbidden"])
        .arg("--out")
        .arg(dir.path().join("c"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "random 3 x 3",
        "forbidden",
        "exact (max benefit)",
        "SOM, qualification masks",
    ] {
        assert!(text.contains(needle), "{needle}:\n{text}");
    }
}

#[test]
fn bad_roles_flags_get_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["--sizes", "0x3"], "ROBOTSxROLES"),
        (&["--sizes", "five"], "ROBOTSxROLES"),
        (&["--instances", "0"], "--instances"),
        (&["--sizes", "3x3", "--instances", "100001"], "--instances"),
    ];
    for (args, needle) in cases {
        let line = run_error(
            somkit()
                .arg("roles")
                .args(args)
                .arg("--out")
                .arg(dir.path()),
        );
        assert!(line.contains(needle), "{args:?}: {line}");
    }
    assert!(files(dir.path()).is_empty());
}

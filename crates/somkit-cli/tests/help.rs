//! Every subcommand has a help text naming its stable flags.

use crate::common::somkit;

#[test]
fn every_subcommand_has_help_with_its_stable_flags() {
    let cases: &[(&str, &[&str])] = &[
        (
            "train",
            &[
                "--input", "--labels", "--rows", "--cols", "--mode", "--epochs", "--lr", "--sigma",
                "--init", "--seed", "--out", "--quiet", "--json",
            ],
        ),
        ("map", &["--model", "--input", "--out", "--json"]),
        ("classify", &["--model", "--input", "--labels"]),
        ("colors", &["--quick", "--data-dir", "--seed"]),
        ("digits", &["--quick", "--epochs", "--data-dir"]),
        (
            "assign",
            &[
                "--instance",
                "--random",
                "--method",
                "--costs",
                "--maximize",
                "--seed",
                "--json",
            ],
        ),
        ("enumerate", &["--instance", "--random", "--bins", "--json"]),
        ("reproduce", &["--out", "--quick"]),
        (
            "route",
            &[
                "--instance",
                "--objective",
                "--method",
                "--time",
                "--iterations",
                "--seed",
                "--json",
                "--out",
            ],
        ),
    ];
    for (cmd, flags) in cases {
        let out = somkit().args([cmd, "--help"]).output().unwrap();
        assert!(out.status.success(), "{cmd} --help");
        let text = String::from_utf8_lossy(&out.stdout);
        for f in *flags {
            assert!(text.contains(f), "{cmd} --help lacks {f}:\n{text}");
        }
    }
}

#[test]
fn usage_errors_exit_with_2() {
    somkit().assert().code(2);
    somkit().arg("nonsense").assert().code(2);
    somkit()
        .args(["train", "--mode", "sideways"])
        .assert()
        .code(2);
    somkit().args(["assign", "--random", "3"]).assert().code(2);
}

#[test]
fn version_prints() {
    somkit().arg("--version").assert().success();
}

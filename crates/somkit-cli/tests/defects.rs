//! The defects of the adversarial pass of 2026-12-15 whose fix is a run that now does the
//! right thing (the refusals are rows of [`crate::errors`]). Every entry is a test and a row
//! of the second table of `docs/errors.md`, generated from [`fixed`] like the first one
//! (`SOMKIT_BLESS=1` rewrites it).

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::*;

/// A defect and the check that it is gone.
struct Fixed {
    /// The test function.
    test: &'static str,
    /// What went wrong, in words (Markdown).
    input: &'static str,
    /// The command, after `somkit`.
    command: &'static str,
    /// What happens now, in words (Markdown).
    now: &'static str,
    /// Runs the check in a fresh folder.
    check: fn(&Path),
}

const GOOD_CSV: &str = "r,g,b\n0.1,0.2,0.3\n0.4,0.5,0.6\n0.9,0.8,0.7\n0.2,0.9,0.4\n";

/// Trains from standard input, maps through a FIFO, and compares with the same file read
/// by name.
fn d8_check(d: &Path) {
    let file = write(d, "good.csv", GOOD_CSV);
    let train = [
        "train",
        "--rows",
        "2",
        "--cols",
        "2",
        "--epochs",
        "3",
        "--no-pictures",
    ];
    let from_file = json_in(
        d,
        &[&train[..], &["--input", "good.csv", "--out", "a"]].concat(),
    );
    let piped = somkit()
        .current_dir(d)
        .args(train)
        .args(["--json", "--quiet"])
        .args(["--input", "-", "--format", "csv", "--out", "b"])
        .write_stdin(std::fs::read(&file).unwrap())
        .output()
        .unwrap();
    assert!(
        piped.status.success(),
        "{}",
        String::from_utf8_lossy(&piped.stderr)
    );
    let piped = json(&piped.stdout);
    assert_eq!(piped["quantization_error"], from_file["quantization_error"]);
    assert_eq!(
        std::fs::read(d.join("a/model.som")).unwrap(),
        std::fs::read(d.join("b/model.som")).unwrap()
    );
    // A FIFO (what `<(…)` gives), with no format in its name.
    let fifo = d.join("fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let writer = {
        let (fifo, text) = (fifo.clone(), GOOD_CSV.to_string());
        std::thread::spawn(move || std::fs::write(fifo, text).unwrap())
    };
    let mapped = json_in(
        d,
        &[
            "map",
            "--model",
            "a/model.som",
            "--input",
            "fifo",
            "--format",
            "csv",
        ],
    );
    writer.join().unwrap();
    assert_eq!(mapped["bmus"].as_array().unwrap().len(), 4, "{mapped}");
    let line = run_error(
        somkit()
            .current_dir(d)
            .args(["map", "--model", "a/model.som", "--input", "-"])
            .write_stdin(""),
    );
    assert!(
        line.contains("give --format csv, tsv, npy or idx"),
        "{line}"
    );
}

/// Runs `somkit args` in `dir` and returns its JSON (`--json --quiet` added).
fn json_in(dir: &Path, args: &[&str]) -> serde_json::Value {
    run_json(somkit().current_dir(dir).args(args))
}

fn fixed() -> Vec<Fixed> {
    vec![
        Fixed {
            test: "d8_standard_input_and_pipes_are_read",
            input: "D8: there was no way to read the data from standard input or a pipe (`-`, `/dev/stdin`, a FIFO, `<(…)`)",
            command: "somkit train --input - --format csv … < data.csv; somkit map --model m.som --input fifo --format csv",
            now: "`--input -` reads standard input and a pipe or device is read to its end; `--format csv|tsv|npy|idx` names the format when the name does not tell it",
            check: d8_check,
        },
        Fixed {
            test: "d9_a_tsv_file_is_read_with_tabs",
            input: "D9: a `.tsv` file was read with commas",
            command: "somkit train --input t.tsv --rows 2 --cols 2 --out o",
            now: "a `.tsv` file is read with tabs unless `--delimiter` says otherwise",
            check: |d| {
                write(d, "t.tsv", "x\ty\n0.1\t0.2\n0.3\t0.4\n0.5\t0.1\n");
                let v = json_in(d, &["train", "--input", "t.tsv", "--rows", "2", "--cols", "2", "--no-pictures", "--out", "o"]);
                assert_eq!(v["dim"], 2);
                assert_eq!(v["samples"], 3);
            },
        },
        Fixed {
            test: "d12_enumerate_with_too_few_arrangements_reports_without_the_test",
            input: "D12: `enumerate` failed as a whole when the normality test could not run (fewer than 3 arrangements, or all costs equal)",
            command: "somkit enumerate --random 2 2 --out o",
            now: "the count, moments and histogram are written; the test's numbers are `null` and its reading says why it did not run",
            check: |d| {
                let v = json_in(d, &["enumerate", "--random", "2", "2", "--out", "o"]);
                assert_eq!(v["count"], 2);
                let ad = &v["anderson_darling"];
                assert!(ad["statistic"].is_null(), "{ad}");
                assert_eq!(ad["reading"], "not run: the test needs at least 3 arrangements, the instance has 2");
                write(d, "same.json", "{\"robots\": [[0, 0], [0, 0], [0, 0]], \"targets\": [[0, 0], [0, 0]]}\n");
                let v = json_in(d, &["enumerate", "--instance", "same.json", "--out", "o2"]);
                assert_eq!(v["count"], 6);
                assert!(v["som"]["z_score"].is_null(), "{v}");
                let reading = v["anderson_darling"]["reading"].as_str().unwrap();
                assert!(reading.starts_with("not run: every arrangement costs the same"), "{reading}");
                let v = json_in(d, &["enumerate", "--random", "1", "1", "--out", "o3"]);
                assert_eq!(v["count"], 1);
            },
        },
        Fixed {
            test: "d13_an_instance_with_demands_runs_every_method_and_enumerates",
            input: "D13: an instance with demands failed under the default `--method all` and in `enumerate` (the random baseline did not support demands)",
            command: "somkit assign --instance d.json --out o; somkit enumerate --instance d.json --out o2",
            now: "the random baseline draws uniformly among the arrangements that meet the demands, so `all` runs exact, random and the SOM; `enumerate` walks every arrangement in which target j gets at least n_j robots",
            check: |d| {
                write(d, "d.json", "{\"robots\": [[0, 0], [1, 1], [0.5, 0.2]], \"targets\": [[0.5, 0.5], [0.1, 0.9]], \"demands\": [2, 1]}\n");
                let v = json_in(d, &["assign", "--instance", "d.json", "--out", "o"]);
                let methods: Vec<&String> = v["methods"].as_object().unwrap().keys().collect();
                assert_eq!(methods, ["exact", "random", "som"]);
                for (name, m) in v["methods"].as_object().unwrap() {
                    let targets: Vec<u64> = serde_json::from_value(m["assignment"].clone()).unwrap();
                    assert_eq!(targets.iter().filter(|&&t| t == 0).count(), 2, "{name}: {m}");
                }
                assert!(v.get("skipped").is_none(), "{v}");
                // Target 0 takes two of the three robots: 3 arrangements.
                let e = json_in(d, &["enumerate", "--instance", "d.json", "--out", "o2"]);
                assert_eq!(e["count"], 3, "{e}");
                assert_eq!(e["optimum"]["cheaper"], 0);
                let ad = &e["anderson_darling"];
                assert_eq!((ad["n"].as_u64(), ad["sample"].as_str()), (Some(3), Some("every arrangement")), "{ad}");
            },
        },
        Fixed {
            test: "d14_a_second_run_into_a_busy_folder_is_refused_at_once",
            input: "D14: two runs into one `--out` both succeeded and mixed their files",
            command: "somkit train … --out oc & somkit train … --out oc",
            now: "the folder is locked while a run writes into it: the second run stops at once with `another somkit run is writing into oc; wait for it to finish, or give another --out`",
            check: d14_check,
        },
        Fixed {
            test: "d15_simulate_with_frames_0_keeps_no_frames",
            input: "D15: `simulate --frames 0` kept and wrote a frame for every step",
            command: "somkit simulate --scenario r.json --frames 0 --out o",
            now: "no frames are kept (the animation is drawn from the trajectories), and `max_steps` is checked against the memory limit before the run",
            check: |d| {
                write(d, "r.json", "{\"robots\": [[0.1, 0.1], [0.9, 0.9]], \"targets\": [[0.5, 0.5]], \"speed\": 1e-9, \"max_steps\": 2000}\n");
                json_in(d, &["simulate", "--scenario", "r.json", "--frames", "0", "--out", "o"]);
                let text = std::fs::read_to_string(d.join("o/simulation_som.json")).unwrap();
                let run: serde_json::Value = serde_json::from_str(&text).unwrap();
                assert_eq!(run["frames"].as_array().unwrap().len(), 0);
                assert_eq!(run["trajectories"][0].as_array().unwrap().len(), 2001);
            },
        },
        Fixed {
            test: "d17_a_later_run_removes_the_stale_files_of_the_earlier_one",
            input: "D17: a later run into the same folder left the earlier run's files, unmarked",
            command: "somkit train … --svg --out o; somkit train … --no-pictures --out o",
            now: "the folder's manifest `.somkit.json` lists each command's files; a later run of the command removes the files of its earlier run it did not write again (other commands' files and files no run wrote stay)",
            check: |d| {
                write(d, "good.csv", GOOD_CSV);
                write(d, "mine.txt", "a file of the user's\n");
                let train = |rows: &str, extra: &[&str]| {
                    let mut c = somkit();
                    c.current_dir(d)
                        .args(["train", "--input", "good.csv", "--rows", rows, "--cols", rows])
                        .args(extra)
                        .args(["--quiet", "--out", "."]);
                    c.assert().success();
                };
                train("2", &["--svg"]);
                assert!(d.join("u_matrix.svg").is_file());
                somkit()
                    .current_dir(d)
                    .args(["map", "--model", "model.som", "--input", "good.csv", "--quiet", "--out", "."])
                    .assert()
                    .success();
                train("3", &["--no-pictures"]);
                assert_eq!(files(d), [".somkit.json", "bmus.csv", "good.csv", "metrics.json", "mine.txt", "model.som"]);
            },
        },
        Fixed {
            test: "d20b_a_json_instance_with_a_bom_is_read",
            input: "D20b: a JSON instance starting with a UTF-8 byte-order mark was refused",
            command: "somkit assign --instance bom.json --out o",
            now: "the mark is skipped, as in CSV files",
            check: |d| {
                write(d, "bom.json", "\u{feff}{\"robots\": [[0, 0], [1, 1]], \"targets\": [[0.5, 0.5], [0.1, 0.9]]}\n");
                let v = json_in(d, &["assign", "--instance", "bom.json", "--method", "exact", "--out", "o"]);
                assert_eq!(v["robots"], 2);
            },
        },
    ]
}

/// A long training run holds the folder; a second run into it stops at once.
fn d14_check(d: &Path) {
    write(d, "good.csv", GOOD_CSV);
    let mut first = Command::new(assert_cmd::cargo::cargo_bin("somkit"))
        .current_dir(d)
        .args(["train", "--input", "good.csv", "--rows", "2", "--cols", "2"])
        .args([
            "--epochs",
            "100000000",
            "--no-history",
            "--quiet",
            "--out",
            "oc",
        ])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // The first run holds the folder once its staging folder exists.
    let start = Instant::now();
    while !std::fs::read_dir(d.join("oc")).is_ok_and(|mut e| e.next().is_some()) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the first run never started"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let line = run_error(somkit().current_dir(d).args([
        "train", "--input", "good.csv", "--rows", "3", "--cols", "3", "--out", "oc",
    ]));
    first.kill().unwrap();
    first.wait().unwrap();
    assert_eq!(
        line,
        "somkit: error: another somkit run is writing into oc; wait for it to finish, or give another --out"
    );
    // The killed run's staging folder goes with the next run, which succeeds.
    somkit()
        .current_dir(d)
        .args([
            "train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--epochs", "2",
        ])
        .args(["--no-pictures", "--quiet", "--out", "oc"])
        .assert()
        .success();
    no_temporaries(&d.join("oc"));
}

fn run(test: &str) {
    let f = fixed()
        .into_iter()
        .find(|f| f.test == test)
        .unwrap_or_else(|| panic!("no entry {test}"));
    let dir = tempfile::tempdir().unwrap();
    (f.check)(dir.path());
}

macro_rules! fixed_tests {
    ($($name:ident)*) => {
        $(
            #[test]
            fn $name() {
                run(stringify!($name));
            }
        )*

        /// The names of the generated tests, to check every entry has one.
        const TESTS: &[&str] = &[$(stringify!($name)),*];
    };
}

fixed_tests! {
    d8_standard_input_and_pipes_are_read
    d9_a_tsv_file_is_read_with_tabs
    d12_enumerate_with_too_few_arrangements_reports_without_the_test
    d13_an_instance_with_demands_runs_every_method_and_enumerates
    d14_a_second_run_into_a_busy_folder_is_refused_at_once
    d15_simulate_with_frames_0_keeps_no_frames
    d17_a_later_run_removes_the_stale_files_of_the_earlier_one
    d20b_a_json_instance_with_a_bom_is_read
}

/// The Markdown table of the entries.
fn table() -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut t = String::from(
        "| what went wrong | command | what happens now | test |\n|---|---|---|---|\n",
    );
    for f in fixed() {
        t.push_str(&format!(
            "| {} | `{}` | {} | `defects::{}` |\n",
            cell(f.input),
            cell(f.command),
            cell(f.now),
            f.test
        ));
    }
    t
}

const DOC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/errors.md");
const START: &str = "<!-- defects:start (generated from crates/somkit-cli/tests/defects.rs) -->\n";
const END: &str = "<!-- defects:end -->";

#[test]
fn every_entry_has_its_test() {
    let names: Vec<&str> = fixed().iter().map(|f| f.test).collect();
    assert_eq!(names, TESTS);
}

#[test]
fn the_defects_table_in_docs_errors_md_is_the_entries() {
    let doc = std::fs::read_to_string(DOC).unwrap();
    let (head, rest) = doc.split_once(START).expect("the table's start marker");
    let (_, tail) = rest.split_once(END).expect("the table's end marker");
    let fresh = format!("{head}{START}{}{END}{tail}", table());
    if std::env::var_os("SOMKIT_BLESS").is_some() {
        std::fs::write(DOC, &fresh).unwrap();
    } else {
        assert!(
            doc == fresh,
            "docs/errors.md is out of date: run `SOMKIT_BLESS=1 cargo test -p somkit-cli --test cli defects::` to regenerate its table"
        );
    }
}

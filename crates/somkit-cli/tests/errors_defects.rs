//! The rows of `docs/errors.md` for the defects of the adversarial pass of 2026-12-15
//! (`D1`…`D20`) that end in a refusal, and for `route` and `forage`. Each is a case of
//! [`crate::errors`], run by the same harness: the exact first line, the exit code, and the
//! folder unchanged afterwards.

use std::path::Path;

use crate::common::write;
use crate::errors::{copy_fixture, good_csv, idx, Case};

/// Trains a 2 x 2 map into `dir/out` (the earlier run of a case).
fn trained(dir: &Path) {
    good_csv(dir);
    crate::common::somkit()
        .current_dir(dir)
        .args(["train", "--input", "good.csv", "--rows", "2", "--cols", "2"])
        .args(["--quiet", "--out", "out"])
        .assert()
        .success();
}

/// A scenario file `s.json` with two robots, one target at (0.5, 0.5) and `extra` fields.
fn scenario(dir: &Path, extra: &str) {
    write(
        dir,
        "s.json",
        &format!(
            "{{\"robots\": [[0.1, 0.1], [0.9, 0.9]], \"targets\": [[0.5, 0.5]], \"speed\": 0.01{extra}}}\n"
        ),
    );
}

/// A CSV file of 2 rows and `d` columns (a header `c0,c1,…`).
fn wide_csv(dir: &Path, d: usize) {
    let header: Vec<String> = (0..d).map(|i| format!("c{i}")).collect();
    let row = vec!["0.5"; d].join(",");
    write(
        dir,
        "wide.csv",
        &format!("{}\n{row}\n{row}\n", header.join(",")),
    );
}

pub fn cases() -> Vec<Case> {
    vec![
        Case {
            test: "d2_failed_train_leaves_old_folder_intact",
            input: "D2: a later `train` into a folder whose `metrics.json` is a folder (nothing may change: the earlier model and pictures stay)",
            fixture: |d| {
                trained(d);
                std::fs::remove_file(d.join("out/metrics.json")).unwrap();
                std::fs::create_dir(d.join("out/metrics.json")).unwrap();
                write(&d.join("out/metrics.json"), "x.txt", "in the way\n");
            },
            args: &["train", "--input", "good.csv", "--rows", "3", "--cols", "3", "--quiet", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot write out/metrics.json: something other than a file (a folder?) has that name; move it away or give another --out",
        },
        Case {
            test: "d3_failed_assign_leaves_no_files_and_names_the_value",
            input: "D3: an instance with a robot at (0, 10¹⁵²), which can be solved but not drawn",
            fixture: |d| drop(write(d, "b.json", "{\"robots\": [[0, 1e152], [1, 1]], \"targets\": [[0.5, 0.5], [0.1, 0.9]]}\n")),
            args: &["assign", "--instance", "b.json", "--method", "exact", "--out", "out"],
            code: 1,
            message: "somkit: error: bad instance file b.json: robot 0 has the coordinate y = 1e152, beyond ±1e100, the largest coordinate magnitude (squared distances must stay finite in f64): rescale the coordinates",
        },
        Case {
            test: "d3_a_scenario_beyond_the_coordinate_bound_is_refused_before_it_runs",
            input: "D3: a scenario with a robot at (0.1, 10³⁰⁰)",
            fixture: |d| drop(write(d, "s.json", "{\"robots\": [[0.1, 1e300], [0.9, 0.9]], \"targets\": [[0.5, 0.5]], \"speed\": 0.01, \"max_steps\": 50}\n")),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file s.json: robot 0 has the coordinate y = 1e300, beyond ±1e100, the largest coordinate magnitude (squared distances must stay finite in f64): rescale the coordinates",
        },
        Case {
            test: "d7_pca_memory_refusal_names_the_covariance_and_the_way_out",
            input: "D7: 2 samples of dimension 20,000 with the default PCA initialisation (a 3.2 GB covariance; limit 1 GiB)",
            fixture: |d| wide_csv(d, 20_000),
            args: &["train", "--input", "wide.csv", "--rows", "1", "--cols", "2", "--memory-limit", "1G", "--out", "out"],
            code: 1,
            message: "somkit: error: not enough memory for the PCA initialisation (the limit is --memory-limit): for 2 samples of dimension 20000 it needs 4868708864 bytes (4.53 GiB), mostly the 20000 x 20000 covariance, more than the limit of 1073741824 bytes (1.00 GiB); --init samples (or uniform) trains the same map with 335704320 bytes (320 MiB)",
        },
        Case {
            test: "d8_a_folder_as_input_is_named_a_folder",
            input: "D8: a folder as the input (`d.csv/`)",
            fixture: |d| std::fs::create_dir(d.join("d.csv")).unwrap(),
            args: &["train", "--input", "d.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: input d.csv is a folder, not a file; give --input a data file",
        },
        Case {
            test: "d8_a_device_as_input_without_a_format_is_asked_for_one",
            input: "D8: a device or pipe whose name tells no format (`/dev/null`; the same for `/dev/stdin`, a FIFO, `<(…)`)",
            fixture: |_| {},
            args: &["train", "--input", "/dev/null", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot tell the format of /dev/null: the name must end in .csv, .tsv, .npy, .idx, ubyte or .gz, or give --format csv, tsv, npy or idx",
        },
        Case {
            test: "d10_npy_labels_say_where_labels_can_come_from",
            input: "D10: NPY data with `--label-file`",
            fixture: |d| {
                copy_fixture(d, "f32_le_3x2.npy", "ok.npy");
                copy_fixture(d, "tiny-labels-idx1-ubyte", "lab-idx1-ubyte");
            },
            args: &["train", "--input", "ok.npy", "--label-file", "lab-idx1-ubyte", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: --label-file is for IDX data, and an NPY file holds numbers only: to train with labels, give the data as CSV with a label column (--labels COL) or as IDX with a --label-file",
        },
        Case {
            test: "d11_float_idx_names_raw_bytes",
            input: "D11: an IDX file of f32 values (type 0x0D)",
            fixture: |d| {
                let b = idx([0, 0, 0x0D, 2], &[2, 2], &[0; 16]);
                std::fs::write(d.join("float-idx2-ubyte"), b).unwrap();
            },
            args: &["train", "--input", "float-idx2-ubyte", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data (give --raw-bytes to load the values as they are, unscaled): float-idx2-ubyte: scaling to [0, 1] applies to u8 data only, but the file holds f32",
        },
        Case {
            test: "d15_simulate_checks_the_memory_of_max_steps",
            input: "D15: a scenario of 10⁸ steps (limit 1 GiB)",
            fixture: |d| scenario(d, ", \"max_steps\": 100000000"),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--memory-limit", "1G", "--out", "out"],
            code: 1,
            message: "somkit: error: not enough memory for this simulation (the limit is --memory-limit): 3 planners x 100000001 steps of 2 robot(s) and 1 target(s) need 45935544776 bytes (42.8 GiB), more than the limit of 1073741824 bytes (1.00 GiB); lower max_steps in the scenario",
        },
        Case {
            test: "d16_bounds_must_contain_a_walking_target",
            input: "D16: bounds [2, 3] x [2, 3] for a random walk of a target at (0.5, 0.5)",
            fixture: |d| scenario(d, ", \"bounds\": {\"min\": [2, 2], \"max\": [3, 3]}, \"events\": [{\"type\": \"random_walk\", \"at\": 0, \"targets\": [0], \"step\": 0.004, \"until\": 40}]"),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file s.json: invalid scenario: target 0 starts at (0.5, 0.5), outside the bounds [2, 3] x [2, 3] that the random_walk event at step 0 reflects it into; move the target or the bounds",
        },
        Case {
            test: "d16_a_huge_random_walk_step_is_refused",
            input: "D16: a random walk with `step` 10³⁰⁰",
            fixture: |d| scenario(d, ", \"events\": [{\"type\": \"random_walk\", \"at\": 0, \"targets\": [0], \"step\": 1e300}]"),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file s.json: invalid scenario: the random_walk event at step 0 can take target 0 beyond ±1e150, the largest coordinate a scenario may use (10000 steps of 1e300 from (0.5, 0.5)); shorten the step or give bounds",
        },
        Case {
            test: "d16_a_far_away_new_target_is_refused",
            input: "D16: a `new_target` at (10³⁰⁰, 0)",
            fixture: |d| scenario(d, ", \"events\": [{\"type\": \"new_target\", \"at\": 5, \"position\": [1e300, 0]}]"),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file s.json: target 1 has the coordinate x = 1e300, beyond ±1e100, the largest coordinate magnitude (squared distances must stay finite in f64): rescale the coordinates",
        },
        Case {
            test: "d16_a_far_away_waypoint_is_refused",
            input: "D16: a `path` to (10³⁰⁰, 0)",
            fixture: |d| scenario(d, ", \"events\": [{\"type\": \"path\", \"at\": 0, \"target\": 0, \"waypoints\": [[1e300, 0]], \"speed\": 0.01}]"),
            args: &["simulate", "--scenario", "s.json", "--frames", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file s.json: invalid scenario: a waypoint of the path event at step 0 at (1e300, 0) lies beyond ±1e150, the largest coordinate a scenario may use",
        },
        Case {
            test: "d18_an_unusable_output_folder_is_found_before_training",
            input: "D18: `--out` below a file (`out/earlier.txt/run`): found before the data are read",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--out", "out/earlier.txt/run"],
            code: 1,
            message: "somkit: error: cannot use out/earlier.txt as the output folder: it is a file, not a folder; give --out a folder",
        },
        Case {
            test: "d19_a_huge_bad_field_is_cut_in_the_message",
            input: "D19: a CSV field of 100,000 digits",
            fixture: |d| drop(write(d, "l.csv", &format!("x\n{}\n", "1".repeat(100_000)))),
            args: &["train", "--input", "l.csv", "--rows", "1", "--cols", "1", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: l.csv: line 2, column 1 (\"x\"): \"111111111111111111111111111111111111111111111111111111111111\"… (100000 characters) is not a finite f32 (infinite or out of range)",
        },
        Case {
            test: "d19_a_huge_number_is_shown_short_in_the_message",
            input: "D19: `--side 1e300` (beyond the coordinate bound)",
            fixture: |_| {},
            args: &["assign", "--random", "3", "3", "--side", "1e300", "--out", "out"],
            code: 1,
            message: "somkit: error: --side must be a positive number of at most 1e100 (the largest coordinate magnitude), not 1e300",
        },
        Case {
            test: "d20a_a_point_of_three_numbers_is_named",
            input: "D20a: an instance point with 3 numbers",
            fixture: |d| drop(write(d, "p.json", "{\"robots\": [[0, 0, 0], [1, 1]], \"targets\": [[0.5, 0.5]]}\n")),
            args: &["assign", "--instance", "p.json", "--out", "out"],
            code: 1,
            message: "somkit: error: bad instance file p.json: cannot parse the instance (JSON) at line 1: a point is [x, y], two numbers, but this one has 3 at line 1 column 23",
        },
        Case {
            test: "d20c_a_multibyte_delimiter_is_named",
            input: "D20c: `--delimiter '§'` (one character, two bytes)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--delimiter", "§", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: --delimiter must be one ASCII character (or `tab`), and \"§\" takes 2 bytes in UTF-8",
        },
        Case {
            test: "d20d_a_negative_tau_gets_the_real_message",
            input: "D20d: `--lr-tau -1` (a negative number after a flag)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--lr-schedule", "exponential", "--lr-tau", "-1", "--out", "out"],
            code: 1,
            message: "somkit: error: the learning rate's time constant must be a positive fraction of the run, not -1",
        },
        Case {
            test: "d20j_an_unclosed_quote_is_named",
            input: "D20j: a CSV quote that is not closed (`x,y` / `\"0.1,0.2` / `0.3,0.4`)",
            fixture: |d| drop(write(d, "q.csv", "x,y\n\"0.1,0.2\n0.3,0.4\n")),
            args: &["train", "--input", "q.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: q.csv: line 2 has 1 field, expected 2: a field there starts with a quote (\") and runs on over the following lines; close the quote",
        },
        Case {
            test: "d20k_enumerate_with_fewer_robots_than_targets",
            input: "D20k: `enumerate` of 2 robots and 3 targets",
            fixture: |_| {},
            args: &["enumerate", "--random", "2", "3", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot enumerate the arrangements: every target needs a robot: 2 robots cannot cover 3 targets when each robot takes one target (K < M)",
        },
        Case {
            test: "route_a_bad_instance_file",
            input: "`route`: a MILS instance with a bad coordinate (`bad EUC_2D 3 1` / `1 0 0` / `2 1 x` / `3 2 2`)",
            fixture: |d| drop(write(d, "bad_3.txt", "bad EUC_2D 3 1\n1 0 0\n2 1 x\n3 2 2\n")),
            args: &["route", "--instance", "bad_3.txt", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the instance bad_3.txt: cannot parse the MILS instance file at line 3: bad y coordinate \"x\"",
        },
        Case {
            test: "forage_a_target_on_an_obstacle",
            input: "`forage`: a scenario whose target lies on an obstacle",
            fixture: |d| drop(write(d, "bad.json", "{\"robots\": [[0, 0]], \"targets\": [[2, 2]], \"obstacles\": [[2, 2]]}\n")),
            args: &["forage", "--scenario", "bad.json", "--out", "out"],
            code: 1,
            message: "somkit: error: bad scenario file bad.json: target 0 at (2, 2) lies on an obstacle",
        },
    ]
}

//! The bad inputs of `docs/errors.md`: every row of its table is a case here, run as its own
//! test, and the table itself is generated from the cases (`SOMKIT_BLESS=1` rewrites it).
//!
//! Each case runs one command in a fresh folder that holds the case's files and an output
//! folder `out/` from an earlier run. The command must fail with the exact first line of
//! standard error and the exit code of the table (1 for a run error, printed as one line;
//! 2 for a command-line error, printed by the parser), and leave every file in the folder as
//! it was: no new output, no temporary file, the earlier results untouched.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::common::*;

/// One bad input and what the user gets.
pub struct Case {
    /// The test function that runs the case.
    pub test: &'static str,
    /// The bad input, in words (Markdown).
    pub input: &'static str,
    /// Writes the case's files into the folder.
    pub fixture: fn(&Path),
    /// The command line after `somkit`.
    pub args: &'static [&'static str],
    /// The exit code.
    pub code: i32,
    /// The first line of standard error.
    pub message: &'static str,
}

/// D1's instance: a robot at y = 1e155, whose squared distances overflow f64.
const D1_INSTANCE: &str = r#"{"robots": [[0,1e155],[1,1]], "targets": [[0.5,0.5],[0.1,0.9]]}"#;

/// D4's data: finite f32 values whose squared distances overflow f32.
const BIG20_CSV: &str = "x,y\n1e20,-1e20\n-1e20,1e20\n2e20,2e20\n-2e20,0\n0,1e20\n";

/// A small three-column data file every case can use.
const GOOD_CSV: &str = "r,g,b\n0.1,0.2,0.3\n0.4,0.5,0.6\n0.9,0.8,0.7\n";

pub fn good_csv(dir: &Path) {
    write(dir, "good.csv", GOOD_CSV);
}

pub fn copy_fixture(dir: &Path, from: &str, to: &str) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../somkit-io/tests/data")
        .join(from);
    std::fs::copy(&src, dir.join(to)).unwrap_or_else(|e| panic!("{}: {e}", src.display()));
}

/// An IDX file: magic (type 0x08 = u8, `dims.len()` dimensions), sizes, then `data`.
pub fn idx(magic: [u8; 4], dims: &[u32], data: &[u8]) -> Vec<u8> {
    let mut b = magic.to_vec();
    for d in dims {
        b.extend_from_slice(&d.to_be_bytes());
    }
    b.extend_from_slice(data);
    b
}

/// A 3 x 3 model of dimension 3 with fixed weights (beside `good.csv`), in the model format.
fn model_bytes(dir: &Path) -> Vec<u8> {
    good_csv(dir);
    let grid = somkit::Grid::rectangular(3, 3).unwrap();
    let weights = (0..27).map(|i| i as f32 / 27.0).collect();
    somkit::Som::new(grid, 3, weights).unwrap().to_bytes()
}

/// Trains 4 epochs with a checkpoint every 2 into `dir/out`, beside the earlier results.
fn checkpointed_run(dir: &Path) {
    good_csv(dir);
    somkit()
        .current_dir(dir)
        .args([
            "train",
            "--input",
            "good.csv",
            "--rows",
            "3",
            "--cols",
            "3",
            "--epochs",
            "4",
            "--checkpoint-every",
            "2",
            "--no-pictures",
            "--quiet",
            "--out",
            "out",
        ])
        .assert()
        .success();
}

fn cases() -> Vec<Case> {
    let mut cases = earlier_cases();
    cases.extend(crate::errors_defects::cases());
    cases
}

fn earlier_cases() -> Vec<Case> {
    vec![
        Case {
            test: "nan_in_a_csv_file",
            input: "NaN in a CSV file (`nan.csv`: `a,b` / `0.1,nan` / `0.2,0.3`)",
            fixture: |d| drop(write(d, "nan.csv", "a,b\n0.1,nan\n0.2,0.3\n")),
            args: &["train", "--input", "nan.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: bad values in nan.csv: sample 0, feature 1 (both counted from 0) is NaN, a missing value; give --allow-missing to train with missing values",
        },
        Case {
            test: "infinity_in_a_csv_file",
            input: "infinity in a CSV file (`inf.csv`: `a,b` / `0.1,inf` / `0.2,0.3`)",
            fixture: |d| drop(write(d, "inf.csv", "a,b\n0.1,inf\n0.2,0.3\n")),
            args: &["train", "--input", "inf.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: inf.csv: line 2, column 2 (\"b\"): \"inf\" is not a finite f32 (infinite or out of range)",
        },
        Case {
            test: "infinity_in_an_npy_file",
            input: "infinity in an NPY file (2 x 2 float32, `inf` at row 1)",
            fixture: |d| copy_fixture(d, "f32_inf_2x2.npy", "inf.npy"),
            args: &["train", "--input", "inf.npy", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: inf.npy: row 1, column 0: the value inf is not a finite f32 (infinite or out of range)",
        },
        Case {
            test: "an_empty_file",
            input: "an empty file (`empty.csv`, 0 bytes)",
            fixture: |d| drop(write(d, "empty.csv", "")),
            args: &["train", "--input", "empty.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: empty.csv: the file is empty",
        },
        Case {
            test: "ragged_csv_rows",
            input: "ragged CSV rows (`ragged.csv`: `a,b` / `0.1,0.2` / `0.3`)",
            fixture: |d| drop(write(d, "ragged.csv", "a,b\n0.1,0.2\n0.3\n")),
            args: &["train", "--input", "ragged.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: ragged.csv: line 3 has 1 field, expected 2 as on line 1",
        },
        Case {
            test: "a_header_where_none_is_expected",
            input: "a header where none is expected (`--header no`, `good.csv` starts with `r,g,b`)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--header", "no", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data (line 1 looks like a header: give --header yes, or leave out --header no): good.csv: line 1, column 1: cannot read \"r\" as a number",
        },
        Case {
            test: "an_npy_file_of_integers",
            input: "wrong NPY dtype (int64)",
            fixture: |d| copy_fixture(d, "i64.npy", "ints.npy"),
            args: &["train", "--input", "ints.npy", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: ints.npy: unsupported dtype: found '<i8', expected float32 or float64 ('<f4', '>f4', '<f8' or '>f8')",
        },
        Case {
            test: "a_3d_npy_array",
            input: "wrong NPY shape (a 2 x 2 x 2 array)",
            fixture: |d| copy_fixture(d, "f32_3d.npy", "cube.npy"),
            args: &["train", "--input", "cube.npy", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: cube.npy: expected a 1-D or 2-D array, found a 3-D array of shape (2, 2, 2)",
        },
        Case {
            test: "a_truncated_idx_file",
            input: "truncated IDX (3 images of 2 x 2 bytes announced, 5 bytes present)",
            fixture: |d| {
                let b = idx([0, 0, 8, 3], &[3, 2, 2], &[0; 5]);
                std::fs::write(d.join("cut-idx3-ubyte"), b).unwrap();
            },
            args: &["train", "--input", "cut-idx3-ubyte", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: cut-idx3-ubyte: the file is truncated: the header describes 12 bytes of data but only 5 follow it",
        },
        Case {
            test: "an_idx_file_with_a_wrong_magic_number",
            input: "IDX with a wrong magic number (`01 02 08 03`)",
            fixture: |d| {
                let b = idx([1, 2, 8, 3], &[1, 2, 2], &[0; 4]);
                std::fs::write(d.join("bad-idx3-ubyte"), b).unwrap();
            },
            args: &["train", "--input", "bad-idx3-ubyte", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the data: bad-idx3-ubyte: not an IDX file: the magic number must be 0x0000TTDD (type, dimensions), found 0x01020803",
        },
        Case {
            test: "a_truncated_model_file",
            input: "truncated model file (a 3 x 3 model without its last 10 bytes)",
            fixture: |d| {
                let b = model_bytes(d);
                std::fs::write(d.join("cut.som"), &b[..b.len() - 10]).unwrap();
            },
            args: &["map", "--model", "cut.som", "--input", "good.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the model cut.som: malformed model file: truncated (or its header is corrupted): the file has 234 bytes, its header describes 244",
        },
        Case {
            test: "a_bit_flipped_model_file",
            input: "bit-flipped model file (one bit of the last weight changed)",
            fixture: |d| {
                let mut b = model_bytes(d);
                let n = b.len();
                b[n - 8] ^= 0x10;
                std::fs::write(d.join("flipped.som"), b).unwrap();
            },
            args: &["map", "--model", "flipped.som", "--input", "good.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the model flipped.som: model checksum mismatch: stored 0xa17cc0f3, computed 0xf165976c (the file is corrupted)",
        },
        Case {
            test: "a_model_file_of_another_version",
            input: "wrong-version model file (version 2, checksum valid)",
            fixture: |d| {
                let mut b = model_bytes(d);
                b[8] = 2;
                let n = b.len();
                let crc = crc32fast::hash(&b[..n - 4]);
                b[n - 4..].copy_from_slice(&crc.to_le_bytes());
                std::fs::write(d.join("v2.som"), b).unwrap();
            },
            args: &["map", "--model", "v2.som", "--input", "good.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot load the model v2.som: unsupported model format version 2 (this build reads version 1)",
        },
        Case {
            test: "an_instance_without_targets",
            input: "instance JSON with a missing field (`{\"robots\": [[0, 0], [1, 1]]}`)",
            fixture: |d| drop(write(d, "robots.json", "{\"robots\": [[0, 0], [1, 1]]}\n")),
            args: &["assign", "--instance", "robots.json", "--out", "out"],
            code: 1,
            message: "somkit: error: bad instance file robots.json: cannot parse the instance (JSON) at line 1: missing field `targets` at line 1 column 28",
        },
        Case {
            test: "a_cost_matrix_with_nan",
            input: "cost matrix with a NaN entry",
            fixture: |d| drop(write(d, "costs.csv", "1,2\nnan,3\n")),
            args: &["assign", "--costs", "costs.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot assign the 2 x 2 cost matrix of costs.csv: the cost matrix contains invalid numeric entries: entry (1, 0) is NaN (NaN is not a cost)",
        },
        Case {
            test: "an_infeasible_cost_matrix",
            input: "cost matrix whose every assignment uses a forbidden pair (`inf`)",
            fixture: |d| drop(write(d, "costs.csv", "inf,inf\n1,2\n")),
            args: &["assign", "--costs", "costs.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot assign the 2 x 2 cost matrix of costs.csv: the cost matrix is infeasible: every assignment of 2 pairs uses a forbidden (infinite) entry",
        },
        Case {
            test: "a_ragged_cost_matrix",
            input: "cost matrix CSV with rows of different lengths",
            fixture: |d| drop(write(d, "costs.csv", "1,2\n3\n")),
            args: &["assign", "--costs", "costs.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: bad cost matrix file costs.csv: line 2 has 1 values, the first row 2: a cost matrix has rows of equal length",
        },
        Case {
            test: "a_negative_map_size",
            input: "negative map size",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "-3", "--cols", "2", "--out", "out"],
            code: 2,
            message: "error: invalid value '-3' for '--rows <R>': must be at least 1",
        },
        Case {
            test: "a_zero_map_size",
            input: "zero map size",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "0", "--out", "out"],
            code: 2,
            message: "error: invalid value '0' for '--cols <C>': must be at least 1",
        },
        Case {
            test: "a_learning_rate_of_zero",
            input: "learning rate 0",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--lr", "0", "--out", "out"],
            code: 1,
            message: "somkit: error: the learning rate must start positive and finite, not 0",
        },
        Case {
            test: "a_negative_learning_rate",
            input: "negative learning rate",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--lr", "-0.5", "--out", "out"],
            code: 1,
            message: "somkit: error: the learning rate must start positive and finite, not -0.5",
        },
        Case {
            test: "a_map_too_large_for_memory",
            input: "a map too large for memory (10¹⁰ units of dimension 3)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "100000", "--cols", "100000", "--memory-limit", "8G", "--out", "out"],
            code: 1,
            message: "somkit: error: not enough memory for this map (the limit is --memory-limit): a 100000 x 100000 map of dimension 3 needs 360067908939 bytes (335 GiB), more than the limit of 8589934592 bytes (8.00 GiB)",
        },
        Case {
            test: "batch_buffers_too_large_for_memory",
            input: "a map whose codebook fits but whose batch-training buffers do not (48 MB codebook, 256 MiB limit)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2000", "--cols", "2000", "--mode", "batch", "--no-pictures", "--memory-limit", "256M", "--out", "out"],
            code: 1,
            message: "somkit: error: not enough memory for this map (the limit is --memory-limit): a 2000 x 2000 map of dimension 3 needs 419108912 bytes (400 MiB), more than the limit of 268435456 bytes (256 MiB)",
        },
        Case {
            test: "an_exact_assignment_too_large_for_memory",
            input: "an exact assignment too large for memory (100,000 robots and targets: an 80 GB cost matrix)",
            fixture: |_| {},
            args: &["assign", "--random", "100000", "100000", "--method", "exact", "--memory-limit", "8G", "--out", "out"],
            code: 1,
            message: "somkit: error: not enough memory for the exact solver (the limit is --memory-limit): a 100000 x 100000 cost matrix needs 80073508864 bytes (74.6 GiB), more than the limit of 8589934592 bytes (8.00 GiB)",
        },
        Case {
            test: "an_enumeration_over_the_limit",
            input: "enumeration larger than the limit (6 robots, 6 targets: 720 arrangements; limit 100)",
            fixture: |_| {},
            args: &["enumerate", "--random", "6", "6", "--limit", "100", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot enumerate the arrangements: the enumeration has 720 arrangements, more than the limit 100; raise the limit to run it",
        },
        Case {
            test: "a_missing_input_file",
            input: "an input file that does not exist",
            fixture: |_| {},
            args: &["train", "--input", "missing.csv", "--rows", "2", "--cols", "2", "--out", "out"],
            code: 1,
            message: "somkit: error: input file missing.csv does not exist",
        },
        Case {
            test: "data_of_another_dimension_than_the_model",
            input: "data whose dimension differs from the model's (2 columns, model of dimension 3)",
            fixture: |d| {
                let b = model_bytes(d);
                std::fs::write(d.join("model.som"), b).unwrap();
                write(d, "two.csv", "x,y\n1,2\n3,4\n");
            },
            args: &["map", "--model", "model.som", "--input", "two.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot map two.csv onto the model: dimension mismatch: data has dimension 2, expected 3",
        },
        Case {
            test: "resume_without_a_checkpoint",
            input: "`--resume` with no checkpoint in the output folder",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "3", "--cols", "3", "--resume", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot resume: no checkpoint in out (checkpoint.json is missing; train with --checkpoint-every N to make one)",
        },
        Case {
            test: "resume_with_other_settings",
            input: "`--resume` with settings other than the checkpoint's (`--epochs 6` after `--epochs 4`)",
            fixture: checkpointed_run,
            args: &["train", "--input", "good.csv", "--rows", "3", "--cols", "3", "--epochs", "6", "--resume", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot resume: the checkpoint in out was made with other settings (training.epochs: 4 in the checkpoint, 6 now); give the same settings, or train without --resume to start again",
        },
        Case {
            test: "resume_from_a_corrupted_checkpoint",
            input: "`--resume` when `checkpoint.som` no longer matches `checkpoint.json`",
            fixture: |d| {
                checkpointed_run(d);
                let p = d.join("out/checkpoint.som");
                let mut b = std::fs::read(&p).unwrap();
                let n = b.len();
                b[n - 8] ^= 1;
                std::fs::write(&p, b).unwrap();
            },
            args: &["train", "--input", "good.csv", "--rows", "3", "--cols", "3", "--epochs", "4", "--resume", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot resume: out/checkpoint.som does not match out/checkpoint.json (its CRC-32 differs from the one recorded)",
        },
        Case {
            test: "d1_exact_huge_coordinates",
            input: "a coordinate whose squared distances overflow f64 (`b.json`: a robot at `[0, 1e155]`)",
            fixture: |d| drop(write(d, "b.json", D1_INSTANCE)),
            args: &["assign", "--instance", "b.json", "--method", "exact", "--out", "out"],
            code: 1,
            message: "somkit: error: bad instance file b.json: robot 0 has the coordinate y = 1e155, beyond ±1e100, the largest coordinate magnitude (squared distances must stay finite in f64): rescale the coordinates",
        },
        Case {
            test: "d4_f32_overflowing_data",
            input: "finite data whose f32 squared distances overflow (`big20.csv`: values of ±1e20 and ±2e20)",
            fixture: |d| drop(write(d, "big20.csv", BIG20_CSV)),
            args: &["train", "--input", "big20.csv", "--rows", "2", "--cols", "2", "--init", "samples", "--no-pictures", "--out", "out"],
            code: 1,
            message: "somkit: error: bad values in big20.csv: sample 0, feature 0 (both counted from 0) is 1e20, beyond ±1.6e18, the largest magnitude for data of dimension 2 (squared distances must stay finite in f32); rescale the data",
        },
        Case {
            test: "d4_f32_overflowing_data_mapped",
            input: "`map` of data beyond the range onto a model (`big.csv`: `1e20` in a 3-column file)",
            fixture: |d| {
                let model = model_bytes(d);
                std::fs::write(d.join("model.som"), model).unwrap();
                write(d, "big.csv", "r,g,b\n0.1,0.2,0.3\n0.4,1e20,0.6\n");
            },
            args: &["map", "--model", "model.som", "--input", "big.csv", "--out", "out"],
            code: 1,
            message: "somkit: error: bad values in big.csv: sample 1, feature 1 (both counted from 0) is 1e20, beyond ±1.3e18, the largest magnitude for data of dimension 3 (squared distances must stay finite in f32); rescale the data",
        },
        Case {
            test: "d4_constant_init_beyond_the_range",
            input: "a constant initial weight beyond the range (`--init-value 1e30`)",
            fixture: good_csv,
            args: &["train", "--input", "good.csv", "--rows", "2", "--cols", "2", "--init", "constant", "--init-value", "1e30", "--no-pictures", "--out", "out"],
            code: 1,
            message: "somkit: error: cannot initialise the map: constant init: unit 0, component 0 is 1e30, but every weight must be finite and within ±1.3e18, the largest magnitude for maps of dimension 3",
        },
        Case {
            test: "d6_data_at_the_f32_limit",
            input: "finite data at the f32 limit (`e.csv`: `3e38,3e38` / `-3e38,-3e38`) with a small learning rate",
            fixture: |d| drop(write(d, "e.csv", "x,y\n3e38,3e38\n-3e38,-3e38\n")),
            args: &["train", "--input", "e.csv", "--rows", "1", "--cols", "2", "--lr", "0.0001", "--init", "samples", "--out", "out"],
            code: 1,
            message: "somkit: error: bad values in e.csv: sample 0, feature 0 (both counted from 0) is 3e38, beyond ±1.6e18, the largest magnitude for data of dimension 2 (squared distances must stay finite in f32); rescale the data",
        },
    ]
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let bytes = std::fs::read(&p).unwrap();
                out.insert(p.strip_prefix(dir).unwrap().to_path_buf(), bytes);
            }
        }
    }
    out
}

/// Runs the case named `test`.
fn run(test: &str) {
    let case = cases()
        .into_iter()
        .find(|c| c.test == test)
        .unwrap_or_else(|| panic!("no case {test}"));
    let dir = tempfile::tempdir().unwrap();
    (case.fixture)(dir.path());
    std::fs::create_dir_all(dir.path().join("out")).unwrap();
    write(
        &dir.path().join("out"),
        "earlier.txt",
        "results of an earlier run\n",
    );
    let before = snapshot(dir.path());
    let out = somkit()
        .current_dir(dir.path())
        .args(case.args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    let first = stderr.lines().next().unwrap_or("");
    assert_eq!(first, case.message, "{test}: {stderr}");
    assert_eq!(out.status.code(), Some(case.code), "{test}: {stderr}");
    if case.code == 1 {
        assert_eq!(stderr.lines().count(), 1, "{test}: one line: {stderr}");
    }
    assert!(out.stdout.is_empty(), "{test}: nothing on stdout");
    let after = snapshot(dir.path());
    assert_eq!(
        before.keys().collect::<Vec<_>>(),
        after.keys().collect::<Vec<_>>(),
        "{test}: files appeared or vanished"
    );
    assert!(before == after, "{test}: a file changed");
}

macro_rules! case_tests {
    ($($name:ident)*) => {
        $(
            #[test]
            fn $name() {
                run(stringify!($name));
            }
        )*

        /// The names of the generated tests, to check every case has one.
        const TESTS: &[&str] = &[$(stringify!($name)),*];
    };
}

case_tests! {
    nan_in_a_csv_file
    infinity_in_a_csv_file
    infinity_in_an_npy_file
    an_empty_file
    ragged_csv_rows
    a_header_where_none_is_expected
    an_npy_file_of_integers
    a_3d_npy_array
    a_truncated_idx_file
    an_idx_file_with_a_wrong_magic_number
    a_truncated_model_file
    a_bit_flipped_model_file
    a_model_file_of_another_version
    an_instance_without_targets
    a_cost_matrix_with_nan
    an_infeasible_cost_matrix
    a_ragged_cost_matrix
    a_negative_map_size
    a_zero_map_size
    a_learning_rate_of_zero
    a_negative_learning_rate
    a_map_too_large_for_memory
    batch_buffers_too_large_for_memory
    an_exact_assignment_too_large_for_memory
    an_enumeration_over_the_limit
    a_missing_input_file
    data_of_another_dimension_than_the_model
    resume_without_a_checkpoint
    resume_with_other_settings
    resume_from_a_corrupted_checkpoint
    d1_exact_huge_coordinates
    d4_f32_overflowing_data
    d4_f32_overflowing_data_mapped
    d4_constant_init_beyond_the_range
    d6_data_at_the_f32_limit
    d2_failed_train_leaves_old_folder_intact
    d3_failed_assign_leaves_no_files_and_names_the_value
    d3_a_scenario_beyond_the_coordinate_bound_is_refused_before_it_runs
    d7_pca_memory_refusal_names_the_covariance_and_the_way_out
    d8_a_folder_as_input_is_named_a_folder
    d8_a_device_as_input_without_a_format_is_asked_for_one
    d10_npy_labels_say_where_labels_can_come_from
    d11_float_idx_names_raw_bytes
    d15_simulate_checks_the_memory_of_max_steps
    d16_bounds_must_contain_a_walking_target
    d16_a_huge_random_walk_step_is_refused
    d16_a_far_away_new_target_is_refused
    d16_a_far_away_waypoint_is_refused
    d18_an_unusable_output_folder_is_found_before_training
    d19_a_huge_bad_field_is_cut_in_the_message
    d19_a_huge_number_is_shown_short_in_the_message
    d20a_a_point_of_three_numbers_is_named
    d20c_a_multibyte_delimiter_is_named
    d20d_a_negative_tau_gets_the_real_message
    d20j_an_unclosed_quote_is_named
    d20k_enumerate_with_fewer_robots_than_targets
    route_a_bad_instance_file
    forage_a_target_on_an_obstacle
}

/// The Markdown table of the cases.
fn table() -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    // A code span; one with a backtick inside is fenced by two.
    let code = |s: &str| {
        if s.contains('`') {
            format!("`` {} ``", cell(s))
        } else {
            format!("`{}`", cell(s))
        }
    };
    let mut t = String::from(
        "| bad input | command | exit | what the user sees (first line of standard error) | test |\n|---|---|---|---|---|\n",
    );
    for c in cases() {
        t.push_str(&format!(
            "| {} | {} | {} | {} | `errors::{}` |\n",
            cell(c.input),
            code(&format!("somkit {}", c.args.join(" "))),
            c.code,
            code(c.message),
            c.test
        ));
    }
    t
}

const DOC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/errors.md");
const START: &str = "<!-- table:start (generated from crates/somkit-cli/tests/errors.rs) -->\n";
const END: &str = "<!-- table:end -->";

#[test]
fn every_case_has_its_test() {
    let names: Vec<&str> = cases().iter().map(|c| c.test).collect();
    assert_eq!(names, TESTS);
}

#[test]
fn the_table_in_docs_errors_md_is_the_cases() {
    let doc = std::fs::read_to_string(DOC).unwrap();
    let (head, rest) = doc.split_once(START).expect("the table's start marker");
    let (_, tail) = rest.split_once(END).expect("the table's end marker");
    let fresh = format!("{head}{START}{}{END}{tail}", table());
    if std::env::var_os("SOMKIT_BLESS").is_some() {
        std::fs::write(DOC, &fresh).unwrap();
    } else {
        assert!(
            doc == fresh,
            "docs/errors.md is out of date: run `SOMKIT_BLESS=1 cargo test -p somkit-cli --test cli errors::` to regenerate its table"
        );
    }
}

//! `somkit assign --costs FILE`: the optimal assignment of a cost matrix read from a file,
//! by the solver behind scipy-compatible `linear_sum_assignment`
//! ([`somkit_assign::exact::linear_sum_assignment`]).
//!
//! The matrix is a CSV file (one row of the matrix per line, comma-separated numbers, no
//! header) or an NPY file (a 2-D float32 or float64 array, C or Fortran order), told apart
//! by the extension. `inf` (`-inf` with `--maximize`) forbids a pair; the rules and errors
//! are scipy's: a NaN or the other infinity is refused with its place, and a matrix whose
//! every assignment uses a forbidden pair is infeasible.

use std::path::{Path, PathBuf};

use anyhow::{bail, ensure, Context, Result};
use clap::Args;
use serde_json::{json, Value};
use somkit_assign::exact::{linear_sum_assignment, Costs, Goal, LapSolution};
use somkit_io::npy::{self, NpyDtype};

use crate::args::Common;
use crate::output::{print_json, OutDir};
use crate::progress::Progress;
use crate::table::Table;

/// The flags of `somkit assign` that solve a given cost matrix.
#[derive(Args, Debug, Clone, Default)]
pub struct CostsArgs {
    /// Solve this cost matrix instead of a robots-and-targets instance: CSV (one matrix row
    /// per line, no header) or NPY (2-D float32 or float64); `inf` forbids a pair.
    #[arg(
        long,
        value_name = "FILE",
        conflicts_with_all = ["instance", "random", "side", "method", "preset", "beta",
            "radius", "max_epochs", "memory_limit"]
    )]
    pub costs: Option<PathBuf>,
    /// With --costs: maximise the total instead of minimising it (`-inf` forbids a pair).
    #[arg(long, alias = "maximise")]
    pub maximize: bool,
}

/// A dense cost matrix read from a file, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct CostFile {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// `rows × cols` entries, row by row.
    pub values: Vec<f64>,
}

/// Runs `somkit assign --costs FILE`: solves, writes `result.json`, prints JSON or a table.
pub fn run(path: &Path, args: &CostsArgs, common: &Common) -> Result<()> {
    let out = OutDir::new(common.out_dir("out/assign"), common.output.svg);
    out.begin("assign")?;
    let matrix = read(path)?;
    let goal = if args.maximize {
        Goal::Maximise
    } else {
        Goal::Minimise
    };
    let costs = Costs::new(matrix.rows, matrix.cols, &matrix.values)?;
    let solution = linear_sum_assignment(costs, goal).with_context(|| {
        format!(
            "cannot assign the {} x {} cost matrix of {}",
            matrix.rows,
            matrix.cols,
            path.display()
        )
    })?;
    let obj = result_json(path, &matrix, goal, &solution);
    out.write_json("result.json", &obj)?;
    out.commit()?;
    if common.output.json {
        print_json(&obj);
    } else {
        print!("{}", pairs_table(&matrix, &solution));
        println!("total cost {}", solution.cost);
        Progress::new(common.output.quiet).note(format!("wrote {}", out.root().display()));
    }
    Ok(())
}

/// `result.json`: the matrix's size, the goal, the total, and the pairs as scipy returns
/// them (`row_ind` ascending, `col_ind`), with the column of every row (`null` for a row
/// left over when there are more rows than columns).
fn result_json(path: &Path, m: &CostFile, goal: Goal, s: &LapSolution) -> Value {
    let (row_ind, col_ind): (Vec<usize>, Vec<usize>) = s
        .row_to_col
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.map(|j| (i, j)))
        .unzip();
    json!({
        "costs": path.display().to_string(),
        "rows": m.rows,
        "cols": m.cols,
        "goal": if goal == Goal::Maximise { "maximise" } else { "minimise" },
        "pairs": row_ind.len(),
        "cost": s.cost,
        "row_ind": row_ind,
        "col_ind": col_ind,
        "assignment": s.row_to_col,
    })
}

/// One line per assigned pair: row, column, entry.
fn pairs_table(m: &CostFile, s: &LapSolution) -> Table {
    let mut t = Table::new(["row", "column", "cost"]);
    for (i, j) in s.row_to_col.iter().enumerate() {
        if let Some(j) = j {
            t.row([
                i.to_string(),
                j.to_string(),
                m.values[i * m.cols + j].to_string(),
            ]);
        }
    }
    t
}

/// Reads a cost matrix: NPY for a `.npy` extension, CSV otherwise.
pub fn read(path: &Path) -> Result<CostFile> {
    let bytes = std::fs::read(path)
        .with_context(|| format!("cannot read cost matrix file {}", path.display()))?;
    let is_npy = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("npy"));
    let matrix = if is_npy {
        parse_npy(&bytes)
    } else {
        parse_csv(&bytes)
    };
    matrix.with_context(|| format!("bad cost matrix file {}", path.display()))
}

/// A CSV matrix: every line one row, every row as long as the first. Cells are trimmed;
/// `inf`, `-inf` and `nan` are read as such (the solver decides what it accepts).
pub fn parse_csv(bytes: &[u8]) -> Result<CostFile> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let mut values = Vec::new();
    let (mut rows, mut cols) = (0, 0);
    for record in reader.records() {
        let record = record.context("not a CSV file")?;
        let line = record.position().map_or(rows + 1, |p| p.line() as usize);
        if rows == 0 {
            cols = record.len();
        } else if record.len() != cols {
            bail!(
                "line {line} has {} values, the first row {cols}: a cost matrix has rows of equal length",
                record.len()
            );
        }
        for (c, cell) in record.iter().enumerate() {
            let v: f64 = cell.parse().map_err(|_| {
                anyhow::anyhow!("line {line}, column {}: {cell:?} is not a number", c + 1)
            })?;
            values.push(v);
        }
        rows += 1;
    }
    ensure!(rows > 0, "the file holds no rows of numbers");
    Ok(CostFile { rows, cols, values })
}

/// An NPY matrix: a 2-D float32 or float64 array of either byte order, C or Fortran order,
/// holding exactly the data its header describes.
pub fn parse_npy(bytes: &[u8]) -> Result<CostFile> {
    let header = npy::read_header_from(bytes)?;
    let &[rows, cols] = header.shape.as_slice() else {
        bail!(
            "a cost matrix is a 2-D array, not one of shape {:?}",
            header.shape
        );
    };
    let size = match header.dtype {
        NpyDtype::F32 => 4,
        NpyDtype::F64 => 8,
    };
    let data = usize::try_from(header.data_offset)
        .ok()
        .and_then(|start| bytes.get(start..))
        .unwrap_or_default();
    let expected = rows
        .checked_mul(cols)
        .and_then(|n| n.checked_mul(size))
        .context("the array's shape is too large")?;
    ensure!(
        data.len() == expected,
        "the header describes {rows} x {cols} values ({expected} bytes), the file holds {} bytes of data",
        data.len()
    );
    let decode = |b: &[u8]| -> f64 {
        match (header.dtype, header.big_endian) {
            (NpyDtype::F32, false) => f64::from(f32::from_le_bytes(b.try_into().expect("4"))),
            (NpyDtype::F32, true) => f64::from(f32::from_be_bytes(b.try_into().expect("4"))),
            (NpyDtype::F64, false) => f64::from_le_bytes(b.try_into().expect("8")),
            (NpyDtype::F64, true) => f64::from_be_bytes(b.try_into().expect("8")),
        }
    };
    let stored: Vec<f64> = data.chunks_exact(size).map(decode).collect();
    let values = if header.fortran_order {
        let mut v = Vec::with_capacity(stored.len());
        for i in 0..rows {
            v.extend((0..cols).map(|j| stored[j * rows + i]));
        }
        v
    } else {
        stored
    };
    Ok(CostFile { rows, cols, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An NPY file of `values` (row-major) with the given header fields.
    fn npy_bytes(descr: &str, fortran: bool, shape: &str, data: &[u8]) -> Vec<u8> {
        let dict = format!(
            "{{'descr': '{descr}', 'fortran_order': {}, 'shape': {shape}, }}",
            if fortran { "True" } else { "False" }
        );
        let mut header = dict.into_bytes();
        while (10 + header.len() + 1) % 64 != 0 {
            header.push(b' ');
        }
        header.push(b'\n');
        let mut out = b"\x93NUMPY\x01\x00".to_vec();
        out.extend((header.len() as u16).to_le_bytes());
        out.extend(header);
        out.extend(data);
        out
    }

    fn f64_le(values: &[f64]) -> Vec<u8> {
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    #[test]
    fn csv_rows_cells_and_infinities() {
        let m = parse_csv(b" 1, 2.5 ,inf\n\n-3,1e3,NaN\n").unwrap();
        assert_eq!((m.rows, m.cols), (2, 3));
        assert_eq!(&m.values[..5], &[1.0, 2.5, f64::INFINITY, -3.0, 1000.0]);
        assert!(m.values[5].is_nan());
    }

    #[test]
    fn csv_errors_name_the_place() {
        let e = parse_csv(b"1,2\n3\n").unwrap_err().to_string();
        assert!(e.contains("line 2 has 1 values, the first row 2"), "{e}");
        let e = parse_csv(b"1,2\n3,x\n").unwrap_err().to_string();
        assert!(e.contains("line 2, column 2: \"x\" is not a number"), "{e}");
        let e = parse_csv(b"1,,2\n").unwrap_err().to_string();
        assert!(e.contains("line 1, column 2: \"\" is not a number"), "{e}");
        let e = parse_csv(b"\n\n").unwrap_err().to_string();
        assert!(e.contains("no rows"), "{e}");
    }

    #[test]
    fn npy_c_and_fortran_order_and_both_widths() {
        let c = npy_bytes("<f8", false, "(2, 3)", &f64_le(&[1., 2., 3., 4., 5., 6.]));
        let m = parse_npy(&c).unwrap();
        assert_eq!(
            (m.rows, m.cols, m.values.clone()),
            (2, 3, vec![1., 2., 3., 4., 5., 6.])
        );
        let f = npy_bytes("<f8", true, "(2, 3)", &f64_le(&[1., 4., 2., 5., 3., 6.]));
        assert_eq!(parse_npy(&f).unwrap(), m);
        let be: Vec<u8> = [1f32, 2., 3., 4., 5., 6.]
            .iter()
            .flat_map(|v| v.to_be_bytes())
            .collect();
        assert_eq!(
            parse_npy(&npy_bytes(">f4", false, "(2, 3)", &be)).unwrap(),
            m
        );
    }

    #[test]
    fn npy_errors() {
        let one_d = npy_bytes("<f8", false, "(3,)", &f64_le(&[1., 2., 3.]));
        let e = parse_npy(&one_d).unwrap_err().to_string();
        assert!(e.contains("2-D array, not one of shape [3]"), "{e}");
        let short = npy_bytes("<f8", false, "(2, 2)", &f64_le(&[1., 2., 3.]));
        let e = parse_npy(&short).unwrap_err().to_string();
        assert!(
            e.contains("2 x 2 values (32 bytes), the file holds 24"),
            "{e}"
        );
        let e = parse_npy(b"1,2\n").unwrap_err().to_string();
        assert!(e.contains("not an NPY file"), "{e}");
        let ints = npy_bytes("<i8", false, "(1, 1)", &7i64.to_le_bytes());
        assert!(parse_npy(&ints).is_err());
    }
}

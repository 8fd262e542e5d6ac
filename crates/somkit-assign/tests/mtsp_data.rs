//! Access to the public mTSP benchmark data (read in place, never copied): the data folder,
//! the zipped MILS instances and certificates, the tables of best-known values and the
//! route-size bounds of Necula's min-sum variant. Shared by the tests and the routing
//! bench (`examples/mtsp_bench.rs` includes this file).
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use somkit_assign::routing::mtsp::{mils, tsplib, MtspInstance};

/// The data folder: `$SOMKIT_MTSP_DATA` when set, else `../shared/data/mtsp` beside the
/// repository; `None` (with a note on stderr) when it is absent.
pub fn data_dir() -> Option<PathBuf> {
    let dir = match std::env::var_os("SOMKIT_MTSP_DATA") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/mtsp"),
    };
    if dir.join("mtsp_minmax_bks.csv").is_file() {
        Some(dir)
    } else {
        eprintln!(
            "note: mTSP benchmark data not found at {} (set SOMKIT_MTSP_DATA); skipped",
            dir.display()
        );
        None
    }
}

/// Every file of a zip archive as text, by name.
pub fn zip_texts(path: &Path) -> BTreeMap<String, String> {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut archive = zip::ZipArchive::new(file).expect("a zip archive");
    let mut out = BTreeMap::new();
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("an entry");
        let mut text = String::new();
        entry.read_to_string(&mut text).expect("a text entry");
        out.insert(entry.name().expect("a UTF-8 name").to_string(), text);
    }
    out
}

/// The 77 MILS instances, by file name (`NAME_m.txt`).
pub fn mils_instances(dir: &Path) -> BTreeMap<String, String> {
    zip_texts(&dir.join("he-hao-xia-2026-mils/instances.zip"))
}

/// The 72 MILS certificates, by file name (`NAME_m_run.txt`).
pub fn mils_certificates(dir: &Path) -> BTreeMap<String, String> {
    zip_texts(&dir.join("he-hao-xia-2026-mils/Certification.zip"))
}

/// The MILS instance file named by a certificate (`kroA200_20_1.txt` → `kroa200_20.txt`).
pub fn instance_of_certificate(cert: &str) -> String {
    let mut parts = cert.trim_end_matches(".txt").rsplitn(2, '_');
    let _run = parts.next();
    format!("{}.txt", parts.next().expect("NAME_m_run").to_lowercase())
}

/// A row of `mtsp_minmax_bks.csv`.
#[derive(Debug, Clone)]
pub struct MinMaxRow {
    pub set: String,
    pub instance: String,
    pub m: usize,
    pub nodes: usize,
    pub best: f64,
    /// The MILS certificate's value recomputed at full precision, when there is one.
    pub certificate: Option<f64>,
    pub lower_bound: f64,
    pub proven_optimal: bool,
}

/// The rows of `mtsp_minmax_bks.csv` (its last column, a note, may hold commas).
pub fn minmax_rows(dir: &Path) -> Vec<MinMaxRow> {
    let text = std::fs::read_to_string(dir.join("mtsp_minmax_bks.csv")).expect("the table");
    text.lines()
        .skip(1)
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.splitn(13, ',').collect();
            MinMaxRow {
                set: f[0].into(),
                instance: f[1].into(),
                m: f[2].parse().expect("m"),
                nodes: f[3].parse().expect("n"),
                best: f[9].parse().expect("best_of_these"),
                certificate: f[8].parse().ok(),
                lower_bound: f[10].parse().expect("lower bound"),
                proven_optimal: f[11] == "True",
            }
        })
        .collect()
}

/// A min-sum instance of Necula's variant with its bounds and best-known value.
#[derive(Debug, Clone)]
pub struct NeculaRow {
    pub instance: String,
    pub m: usize,
    pub min_size: usize,
    pub max_size: usize,
    /// The better of the table's BKS and LKH-3 columns.
    pub best: f64,
}

/// Necula's min-sum variant (eil51, berlin52, eil76, rat99 with m = 2, 3, 5, 7): the
/// route-size bounds and best-known values of the LKH-3 MINSUM_EXACT tables.
pub fn necula_rows(dir: &Path) -> Vec<NeculaRow> {
    let text =
        std::fs::read_to_string(dir.join("lkh3_mtsp_results_tables.txt")).expect("the tables");
    let mut rows = Vec::new();
    let mut m = None;
    for line in text.lines() {
        if line.starts_with("===") {
            m = line
                .split("MTSP_MINSUM_EXACT_")
                .nth(1)
                .and_then(|s| s.split('.').next())
                .and_then(|s| s.parse::<usize>().ok());
            continue;
        }
        let Some(m) = m else { continue };
        let t: Vec<&str> = line
            .split(|c: char| c == '|' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .collect();
        if t.len() >= 5 && ["eil51", "berlin52", "eil76", "rat99"].contains(&t[0]) {
            let num = |s: &str| s.parse::<f64>().expect("a number");
            rows.push(NeculaRow {
                instance: t[0].into(),
                m,
                min_size: t[1].parse().expect("min size"),
                max_size: t[2].parse().expect("max size"),
                best: num(t[3]).min(num(t[4])),
            });
        }
    }
    rows
}

/// An LKH-3 TSPLIB instance with m salesmen (`mtsp150` is the file `mTSP150.tsp`).
pub fn lkh3_instance(dir: &Path, name: &str, m: usize) -> MtspInstance {
    let file = if name == "mtsp150" { "mTSP150" } else { name };
    tsplib::read_problem(dir.join(format!("lkh3-mtsp/INSTANCES/{file}.tsp")))
        .expect("a TSPLIB instance")
        .into_instance(Some(m))
        .expect("a valid instance")
}

/// A MILS instance from the zip, by instance name and m.
pub fn mils_instance(files: &BTreeMap<String, String>, name: &str, m: usize) -> MtspInstance {
    let text = &files[&format!("{}_{m}.txt", name.to_lowercase())];
    mils::parse_instance(text).expect("a valid MILS instance")
}

//! The initial codebook, the same on every rank.
//!
//! - `constant`: computed on rank 0 (it needs no data).
//! - `uniform`: the bounding box of all the data, from a minimum and maximum over the
//!   ranks (exact), then the library's draw on rank 0 — the codebook of a single-process
//!   run.
//! - `samples`: rank 0 draws the row numbers exactly as the library draws them from all N
//!   rows; the ranks holding those rows send them — again the codebook of a
//!   single-process run (with missing values, they are filled with the feature means of
//!   all the data, added in the tree's order).
//! - `pca`: the principal components of rank 0's slice only (no process holds all the
//!   data). With P = 1 this is the single-process map; with more ranks it differs, as a
//!   PCA of a subset does; for rows stored in a sorted order, shuffle the file first or use
//!   `samples`.

use anyhow::{bail, Context, Result};
use somkit::{Grid, Init, Samples, Som};

use super::comm::Comm;
use super::slice;

/// Largest row count whose row numbers the `samples` draw can carry exactly.
const MAX_SAMPLE_ROWS: usize = 1 << 36;

/// Where the data lie: total rows, and this rank's slice.
pub struct Layout {
    /// Rows of the whole data set.
    pub rows: usize,
    /// This rank's first row.
    pub start: usize,
    /// Whether any rank has missing values.
    pub missing: bool,
}

/// The initial codebook on every rank (units × dim, row-major). A failure on rank 0 stops
/// every rank with a clear error.
pub fn codebook(
    comm: &Comm,
    grid: Grid,
    local: &Samples,
    init: &Init,
    seed: u64,
    layout: &Layout,
) -> Result<Vec<f32>> {
    let len = grid.len() * local.dim();
    match init {
        Init::Uniform => {
            let (lo, hi) = local.bounds();
            let (lo, hi) = (comm.min_f32(&lo), comm.max_f32(&hi));
            let computed = if comm.is_root() {
                uniform(grid, &lo, &hi, seed)
            } else {
                Ok(Vec::new())
            };
            comm.root_result(computed, len, "initialise the map")
        }
        Init::Samples => drawn_samples(comm, grid, local, seed, layout),
        _ => {
            let computed = if comm.is_root() {
                Som::initialised(grid, local, init, seed)
                    .map(|s| s.codebook().to_vec())
                    .context("cannot initialise the map")
            } else {
                Ok(Vec::new())
            };
            comm.root_result(computed, len, "initialise the map")
        }
    }
}

/// The library's uniform draw inside the box `[lo, hi]`.
fn uniform(grid: Grid, lo: &[f32], hi: &[f32], seed: u64) -> Result<Vec<f32>> {
    if lo.iter().chain(hi).any(|v| !v.is_finite()) {
        bail!("cannot initialise the map uniformly: a column has no values");
    }
    // The bounding box of these two rows is [lo, hi] itself.
    let corners: Vec<f32> = lo.iter().chain(hi).copied().collect();
    let samples = Samples::new(&corners, lo.len())?;
    Ok(Som::initialised(grid, &samples, &Init::Uniform, seed)
        .context("cannot initialise the map")?
        .codebook()
        .to_vec())
}

/// The `samples` initialisation: the library's draw of rows among all `layout.rows`.
fn drawn_samples(
    comm: &Comm,
    grid: Grid,
    local: &Samples,
    seed: u64,
    layout: &Layout,
) -> Result<Vec<f32>> {
    let units = grid.len();
    let dim = local.dim();
    let picks = if comm.is_root() {
        picked_rows(grid, layout.rows, seed)
    } else {
        Ok(Vec::new())
    };
    let picks = comm.root_result(picks, units, "draw the initial samples")?;
    let means = if layout.missing {
        feature_means(comm, local)
    } else {
        Vec::new()
    };
    let mut codebook = vec![0f32; units * dim];
    for r in 0..comm.size() {
        let range = slice::slice(layout.rows, comm.size(), r);
        let owned: Vec<usize> = (0..units)
            .filter(|&k| range.contains(&(picks[k] as usize)))
            .collect();
        let mut rows = vec![0f32; owned.len() * dim];
        if r == comm.rank() {
            for (row, &k) in rows.chunks_exact_mut(dim).zip(&owned) {
                let x = local.row(picks[k] as usize - layout.start);
                for c in 0..dim {
                    row[c] = if x[c].is_nan() { means[c] } else { x[c] };
                }
            }
        }
        comm.broadcast(r, &mut rows);
        for (row, &k) in rows.chunks_exact(dim).zip(&owned) {
            codebook[k * dim..(k + 1) * dim].copy_from_slice(row);
        }
    }
    Ok(codebook)
}

/// The rows the library's `samples` initialisation picks from `rows` rows: it draws on
/// a stand-in data set whose rows hold their own row numbers (high and low 12 bits, exact
/// in f32), so the draw is the library's own.
fn picked_rows(grid: Grid, rows: usize, seed: u64) -> Result<Vec<u64>> {
    if rows >= MAX_SAMPLE_ROWS {
        bail!("--init samples supports at most 2^36 rows in distributed training");
    }
    let numbers: Vec<f32> = (0..rows)
        .flat_map(|i| [(i >> 12) as f32, (i & 0xfff) as f32])
        .collect();
    let stand_in = Samples::new(&numbers, 2)?;
    let som = Som::initialised(grid, &stand_in, &Init::Samples, seed)
        .context("cannot draw the initial samples")?;
    Ok(som
        .codebook()
        .chunks_exact(2)
        .map(|p| ((p[0] as u64) << 12) | p[1] as u64)
        .collect())
}

/// The mean of every feature over all ranks, ignoring missing values, on every rank.
fn feature_means(comm: &Comm, local: &Samples) -> Vec<f32> {
    let dim = local.dim();
    let mut sums = vec![0f64; 2 * dim];
    for x in local.values().chunks_exact(dim) {
        for c in 0..dim {
            if !x[c].is_nan() {
                sums[c] += x[c] as f64;
                sums[dim + c] += 1.0;
            }
        }
    }
    let means = comm.sum_f64(sums).map(|t| {
        (0..dim)
            .map(|c| {
                if t[dim + c] > 0.0 {
                    (t[c] / t[dim + c]) as f32
                } else {
                    0.0
                }
            })
            .collect::<Vec<f32>>()
    });
    let mut means = means.unwrap_or_else(|| vec![0f32; dim]);
    comm.broadcast(0, &mut means);
    means
}

//! How much memory a training run needs, checked before anything large is allocated.
//!
//! The data are already in memory when the check runs; what remains is the codebook and
//! the working buffers of whichever phase needs most, since the phases run one after the
//! other (the codebook lives throughout):
//!
//! | phase | buffers (K units, D dimensions, N samples, c count columns: 1, or D with missing values) |
//! |---|---|
//! | initialisation | PCA: a centred copy of the data 4·N·D and the covariance 12·D²; random samples: 8·N |
//! | online epoch | neighbourhood weights and the touched list 12·K, the order and flags 9·N |
//! | batch epoch | f64 sums and counts 8·K·(D + c) while their f32 copy 4·K·(D + c) is made, then two products 8·K·(D + c) beside it; the separable gaussian's axis tables 4·(rows² + cols²) |
//! | every epoch | best-matching units 16·N + 12·K for the quality record |
//! | saving | the model file's bytes 4·K·D + 8·K·classes |
//! | pictures | at most 256 MiB (a picture has at most 50 million pixels) |
//!
//! and 64 MiB for the program itself. Measured peaks (resident set) stay below the
//! estimate: 1.46 GiB for an estimate of 1.88 GiB (batch, 400 x 400 units of dimension
//! 784), 5.85 GiB for 5.90 GiB (online, 1000 x 1000 x 784); see `docs/limits.md`.
//!
//! The limit is `--memory-limit`, else 90 % of the memory the system reports as available
//! (`MemAvailable` in `/proc/meminfo`) when the check runs, else 16 GiB. The margin is
//! there because `MemAvailable` counts page cache the kernel may not give back in time: an
//! allocation of all of it can still meet the out-of-memory killer.

use std::collections::HashSet;
use std::path::Path;

use anyhow::{bail, Context, Result};
use somkit::error::human_bytes;
use somkit::{Grid, Init, Mode, Samples, SomError};

use crate::training::TrainPlan;

/// The program itself, its threads' stacks and its small buffers (bytes).
pub const BASE_BYTES: u128 = 64 << 20;

/// Memory the pictures may take (bytes).
pub const PICTURE_BYTES: u128 = 256 << 20;

/// The limit when neither the flag nor the system says otherwise (bytes).
pub const FALLBACK_LIMIT: u128 = somkit::som::DEFAULT_MEMORY_LIMIT;

/// What a training run will allocate, in bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrainingMemory {
    /// The codebook, 4·K·D.
    pub codebook: u128,
    /// The initialisation's buffers.
    pub init: u128,
    /// One epoch's buffers, with the quality record.
    pub epoch: u128,
    /// Saving the model (and checkpoints).
    pub save: u128,
    /// The pictures (0 without).
    pub pictures: u128,
}

/// The shape of a training run, as far as memory goes.
#[derive(Debug, Clone, Copy)]
pub struct RunShape<'a> {
    pub grid: Grid,
    pub dim: usize,
    pub samples: usize,
    pub mode: Mode,
    pub init: &'a Init,
    /// Whether values may be missing (counts per component in batch training).
    pub missing: bool,
    /// Label classes voted after training (0 without labels).
    pub classes: usize,
    /// Whether pictures are drawn.
    pub pictures: bool,
}

impl TrainingMemory {
    /// The estimate for a run.
    pub fn estimate(run: &RunShape<'_>) -> Self {
        let k = run.grid.len() as u128;
        let d = run.dim as u128;
        let n = run.samples as u128;
        let c = if run.missing { d } else { 1 };
        let (rows, cols) = (run.grid.rows() as u128, run.grid.cols() as u128);
        let init = match run.init {
            Init::Pca => 4 * n * d + 12 * d * d + 64 * d,
            Init::Samples => 8 * n + 8 * d,
            Init::Uniform | Init::Constant(_) | Init::ConstantVector(_) => 8 * d,
        };
        let quality = 16 * n + 12 * k;
        let training = match run.mode {
            Mode::Online => 12 * k + 9 * n + 4 * (rows + cols),
            Mode::Batch => {
                let sums = 24 * n + 16 * (k + 1);
                let compact = 12 * k * (d + c) + 8 * k;
                let smooth = 12 * k * (d + c) + 8 * k + 4 * (rows * rows + cols * cols);
                sums.max(compact).max(smooth)
            }
        };
        TrainingMemory {
            codebook: 4 * k * d,
            init,
            epoch: training + quality,
            save: 4 * k * d + 8 * k * run.classes as u128 + 4096,
            pictures: if run.pictures { PICTURE_BYTES } else { 0 },
        }
    }

    /// The peak: the program, the codebook and the largest phase.
    pub fn total(&self) -> u128 {
        BASE_BYTES + self.codebook + self.init.max(self.epoch).max(self.save).max(self.pictures)
    }

    /// Refuses the run when its peak exceeds `limit` bytes, with the library's
    /// [`SomError::MapTooLarge`] naming the bytes needed.
    pub fn check(&self, run: &RunShape<'_>, limit: u128) -> Result<(), SomError> {
        let bytes = self.total();
        if bytes > limit {
            return Err(SomError::MapTooLarge {
                rows: run.grid.rows(),
                cols: run.grid.cols(),
                dim: run.dim,
                bytes,
                limit,
            });
        }
        Ok(())
    }
}

/// What a run needs beside the single-process estimate for its samples (a distributed
/// rank's second sum buffer and broadcast copy, rank 0's draw over all rows), in bytes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Extra {
    /// Added to every epoch's buffers.
    pub epoch: u128,
    /// Added to the initialisation's buffers.
    pub init: u128,
}

/// Refuses, before anything large is allocated, a run of `plan` on `samples` (with
/// `labels` to vote, drawing the pictures when `pictures`) whose training needs more than
/// the memory limit, `extra` included; returns the limit.
pub fn check_training(
    plan: &TrainPlan,
    samples: &Samples,
    labels: Option<&[String]>,
    pictures: bool,
    extra: Extra,
) -> Result<u128> {
    let shape = RunShape {
        grid: plan.grid,
        dim: samples.dim(),
        samples: samples.len(),
        mode: plan.config.mode,
        init: &plan.init,
        missing: samples.has_missing(),
        classes: labels.map_or(0, |l| l.iter().collect::<HashSet<_>>().len()),
        pictures,
    };
    let with_extra = |shape: &RunShape<'_>| {
        let mut need = TrainingMemory::estimate(shape);
        need.epoch += extra.epoch;
        need.init += extra.init;
        need
    };
    let need = with_extra(&shape);
    let limit = limit(plan.memory_limit);
    let source = match plan.memory_limit {
        Some(_) => "the limit is --memory-limit",
        None => "the limit is 90 % of the available memory; see --memory-limit",
    };
    let by_samples = with_extra(&RunShape {
        init: &Init::Samples,
        ..shape
    });
    if need.total() > limit && plan.init == Init::Pca && by_samples.total() <= limit {
        // The principal components are the peak, not the map: say so, and how to do without.
        anyhow::bail!(
            "not enough memory for the PCA initialisation ({source}): for {} samples of dimension {} it needs {} bytes ({}), mostly the {d} x {d} covariance, more than the limit of {limit} bytes ({}); --init samples (or uniform) trains the same map with {} bytes ({})",
            shape.samples,
            shape.dim,
            need.total(),
            human_bytes(need.total()),
            human_bytes(limit),
            by_samples.total(),
            human_bytes(by_samples.total()),
            d = shape.dim,
        );
    }
    need.check(&shape, limit)
        .with_context(|| format!("not enough memory for this map ({source})"))?;
    Ok(limit)
}

/// Share of the available memory a run may plan to use, in percent.
pub const AVAILABLE_SHARE: u128 = 90;

/// The memory limit: `flag` when given, else [`AVAILABLE_SHARE`] % of the system's
/// available memory, else [`FALLBACK_LIMIT`].
pub fn limit(flag: Option<u128>) -> u128 {
    flag.or_else(|| available(Path::new("/proc/meminfo")).map(|a| a / 100 * AVAILABLE_SHARE))
        .unwrap_or(FALLBACK_LIMIT)
}

/// `MemAvailable` of a `/proc/meminfo`-style file, in bytes.
pub fn available(meminfo: &Path) -> Option<u128> {
    let text = std::fs::read_to_string(meminfo).ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u128 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Parses a size: bytes, or a number with a suffix K, M, G or T (powers of 1024; `KiB`,
/// `GB` and the like are read the same way).
pub fn parse_size(text: &str) -> Result<u128> {
    let t = text.trim();
    let split = t
        .find(|ch: char| !(ch.is_ascii_digit() || ch == '.'))
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let scale: u128 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1,
        "k" | "kb" | "kib" => 1 << 10,
        "m" | "mb" | "mib" => 1 << 20,
        "g" | "gb" | "gib" => 1 << 30,
        "t" | "tb" | "tib" => 1 << 40,
        _ => bail!("a size must look like 512M, 8G or 1000000 (bytes), not {text:?}"),
    };
    let value: f64 = match number.parse() {
        Ok(v) if f64::is_finite(v) && v > 0.0 => v,
        _ => bail!("a size must be a positive number of bytes, such as 512M or 8G, not {text:?}"),
    };
    Ok((value * scale as f64).round() as u128)
}

/// [`parse_size`] for a command-line flag.
pub fn parse_size_arg(text: &str) -> Result<u128, String> {
    parse_size(text).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(grid: Grid, dim: usize, samples: usize, mode: Mode, init: &Init) -> RunShape<'_> {
        RunShape {
            grid,
            dim,
            samples,
            mode,
            init,
            missing: false,
            classes: 0,
            pictures: false,
        }
    }

    #[test]
    fn sizes_parse_with_binary_suffixes() {
        assert_eq!(parse_size("1000").unwrap(), 1000);
        assert_eq!(parse_size("8G").unwrap(), 8 << 30);
        assert_eq!(parse_size("1.5 GiB").unwrap(), 3 << 29);
        assert_eq!(parse_size("512m").unwrap(), 512 << 20);
        assert!(parse_size("0").is_err());
        assert!(parse_size("-1G").is_err());
        assert!(parse_size("8 parsecs").is_err());
    }

    #[test]
    fn batch_needs_more_than_online_and_both_more_than_the_codebook() {
        let grid = Grid::rectangular(100, 100).unwrap();
        let init = Init::Uniform;
        let online = TrainingMemory::estimate(&shape(grid, 784, 1000, Mode::Online, &init));
        let batch = TrainingMemory::estimate(&shape(grid, 784, 1000, Mode::Batch, &init));
        assert_eq!(online.codebook, 4 * 10_000 * 784);
        assert!(online.total() >= 2 * online.codebook, "saving copies it");
        assert!(
            batch.total() >= 4 * batch.codebook,
            "sums, copies and products"
        );
        assert!(batch.total() > online.total());
    }

    #[test]
    fn a_long_line_map_counts_the_separable_tables() {
        let grid = Grid::line(100_000).unwrap();
        let m = TrainingMemory::estimate(&shape(grid, 2, 10, Mode::Batch, &Init::Uniform));
        assert!(m.total() >= 4 * 100_000u128 * 100_000, "{m:?}");
    }

    #[test]
    fn the_check_names_the_bytes_and_the_limit() {
        let grid = Grid::rectangular(1000, 1000).unwrap();
        let init = Init::Pca;
        let s = shape(grid, 3, 10, Mode::Online, &init);
        let m = TrainingMemory::estimate(&s);
        assert!(m.check(&s, m.total()).is_ok());
        match m.check(&s, 1 << 20).unwrap_err() {
            SomError::MapTooLarge { bytes, limit, .. } => {
                assert_eq!((bytes, limit), (m.total(), 1 << 20));
            }
            e => panic!("{e}"),
        }
    }

    #[test]
    fn reads_mem_available() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("meminfo");
        std::fs::write(&p, "MemTotal: 100 kB\nMemAvailable:      2048 kB\n").unwrap();
        assert_eq!(available(&p), Some(2 << 20));
        assert_eq!(available(&dir.path().join("none")), None);
        assert_eq!(limit(Some(5)), 5);
    }
}

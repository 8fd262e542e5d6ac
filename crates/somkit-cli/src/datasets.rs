//! The bundled datasets: where they are and how to load them.
//!
//! The data folder is, in order: `--data-dir`, the `SOMKIT_DATA` environment variable, a
//! `data/` folder next to the executable's build tree (`target/<profile>/somkit` →
//! `data/`), the `data/` folder of the source tree this binary was built from, and
//! `data/` in the current folder. The first that holds the colour tables is used.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use somkit_io::csv::CsvOptions;
use somkit_io::idx::IdxOptions;
use somkit_io::{Dataset, LoadOptions};

/// The environment variable naming the data folder.
pub const DATA_ENV: &str = "SOMKIT_DATA";

/// A file every data folder holds, used to recognise one.
const MARKER: &str = "colors/colors16.csv";

/// A located data folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DataDir {
    root: PathBuf,
}

/// Named colours: one RGB triple in [0, 1] per name.
#[derive(Debug, Clone, PartialEq)]
pub struct Colours {
    /// The colour names.
    pub names: Vec<String>,
    /// Row-major RGB values, three per colour.
    pub values: Vec<f32>,
}

/// The MNIST sample split into training and test digits.
#[derive(Debug, Clone)]
pub struct Mnist {
    /// Training digits (the first 8,000 of the bundled 10,000).
    pub train: Dataset,
    /// Held-out test digits (the last 2,000).
    pub test: Dataset,
}

/// Digits of the bundled sample used for training; the rest are the test set.
pub const MNIST_TRAIN: usize = 8_000;
/// Digits in the bundled sample.
pub const MNIST_TOTAL: usize = 10_000;

impl DataDir {
    /// Finds the data folder (see the module documentation).
    pub fn locate(flag: Option<&Path>) -> Result<DataDir> {
        if let Some(dir) = flag {
            return DataDir::checked(dir).context("the folder given by --data-dir");
        }
        if let Some(dir) = std::env::var_os(DATA_ENV) {
            return DataDir::checked(Path::new(&dir))
                .with_context(|| format!("the folder given by {DATA_ENV}"));
        }
        let mut tried = Vec::new();
        for dir in Self::candidates() {
            if dir.join(MARKER).is_file() {
                return Ok(DataDir { root: dir });
            }
            tried.push(dir.display().to_string());
        }
        bail!(
            "cannot find the bundled data folder (tried {}); give --data-dir DIR or set {DATA_ENV}",
            tried.join(", ")
        )
    }

    fn checked(dir: &Path) -> Result<DataDir> {
        if !dir.join(MARKER).is_file() {
            bail!(
                "{} is not a somkit data folder (it has no {MARKER})",
                dir.display()
            );
        }
        Ok(DataDir {
            root: dir.to_path_buf(),
        })
    }

    fn candidates() -> Vec<PathBuf> {
        let mut out = Vec::new();
        if let Ok(exe) = std::env::current_exe() {
            // target/<profile>/somkit and target/<profile>/deps/... → ../../data, ../../../data
            for up in [2usize, 3] {
                let mut p = exe.clone();
                for _ in 0..=up {
                    p.pop();
                }
                out.push(p.join("data"));
            }
        }
        out.push(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data"));
        out.push(PathBuf::from("data"));
        out
    }

    /// The 5 greys of the report's Table 3.1.
    pub fn greys(&self) -> Result<Colours> {
        load_colours(&self.root.join("colors/greys5.csv"))
    }

    /// The 16 colours of the report's Table 4.1.
    pub fn colours16(&self) -> Result<Colours> {
        load_colours(&self.root.join("colors/colors16.csv"))
    }

    /// The bundled MNIST sample: images in [0, 1], split 8,000 / 2,000. `limit` keeps
    /// only the first digits of each part (for quick runs).
    pub fn mnist(&self, limit: Option<(usize, usize)>) -> Result<Mnist> {
        let images = self.root.join("mnist-10k/images-idx3-ubyte.gz");
        let labels = self.root.join("mnist-10k/labels-idx1-ubyte.gz");
        let (n_train, n_test) = limit.unwrap_or((MNIST_TRAIN, MNIST_TOTAL - MNIST_TRAIN));
        let n_train = n_train.min(MNIST_TRAIN);
        let n_test = n_test.min(MNIST_TOTAL - MNIST_TRAIN);
        let part = |range: std::ops::Range<usize>| {
            somkit_io::idx::load_labelled(
                &images,
                &labels,
                &IdxOptions::new().scale_u8(true).rows(range),
            )
            .with_context(|| format!("cannot load the MNIST sample in {}", images.display()))
        };
        Ok(Mnist {
            train: part(0..n_train)?,
            test: part(MNIST_TRAIN..MNIST_TRAIN + n_test)?,
        })
    }
}

/// Loads a colour table (`name,r,g,b` with a header).
pub fn load_colours(path: &Path) -> Result<Colours> {
    let data = somkit_io::load(
        path,
        &LoadOptions::new().csv(CsvOptions::new().label_name("name")),
    )
    .with_context(|| format!("cannot load the colour table {}", path.display()))?;
    if data.dim() != 3 {
        bail!(
            "{}: a colour table has 3 columns r,g,b, not {}",
            path.display(),
            data.dim()
        );
    }
    let names = data
        .labels()
        .map(<[String]>::to_vec)
        .context("the colour table has no name column")?;
    Ok(Colours {
        names,
        values: data.values().to_vec(),
    })
}

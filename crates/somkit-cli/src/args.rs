//! Flags shared by several subcommands, and how they become validated settings.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, ValueEnum};
use somkit::{MissingPolicy, Named, Samples, Som, SomError};
use somkit_assign::generate::Generator;
use somkit_assign::som::KNeuronParams;
use somkit_assign::Instance;
use somkit_io::csv::{CsvOptions, Header};
use somkit_io::idx::IdxOptions;
use somkit_io::{Dataset, Format, LoadError, LoadErrorKind, LoadOptions};

/// Where the results go and how they are shown.
#[derive(Args, Debug, Clone, Default)]
pub struct OutputArgs {
    /// Folder the results are written to (created when needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print one JSON object on standard output instead of a table.
    #[arg(long)]
    pub json: bool,
    /// No progress bars or messages on standard error.
    #[arg(long, short)]
    pub quiet: bool,
    /// Also write every picture as SVG beside its PNG.
    #[arg(long)]
    pub svg: bool,
}

impl OutputArgs {
    /// The output folder: `--out`, or `default` in the current folder.
    pub fn out_dir(&self, default: &str) -> PathBuf {
        self.out.clone().unwrap_or_else(|| PathBuf::from(default))
    }
}

/// Flags every subcommand takes: a seed and the output flags.
#[derive(Args, Debug, Clone, Default)]
pub struct Common {
    /// Seed of every random choice (the same seed gives the same results).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seed: u64,
    #[command(flatten)]
    pub output: OutputArgs,
}

impl Common {
    /// The output folder: `--out`, or `default` in the current folder.
    pub fn out_dir(&self, default: &str) -> PathBuf {
        self.output.out_dir(default)
    }
}

/// Where the bundled datasets are.
#[derive(Args, Debug, Clone, Default)]
pub struct DataArgs {
    /// Folder holding the bundled datasets (`colors/`, `mnist-10k/`); default: the
    /// `SOMKIT_DATA` environment variable, else the `data/` folder of the source tree.
    #[arg(long, value_name = "DIR")]
    pub data_dir: Option<PathBuf>,
}

/// Whether a CSV file starts with a header row.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HeaderArg {
    /// Decide from the first row.
    #[default]
    Auto,
    /// The first row is a header.
    Yes,
    /// The first row is data.
    No,
}

/// A data format named on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum FormatArg {
    /// Comma-separated text (another delimiter with --delimiter).
    Csv,
    /// Tab-separated text.
    Tsv,
    /// numpy's `.npy`.
    Npy,
    /// The IDX format of the MNIST database.
    Idx,
}

/// Where the data are read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A regular file, opened by name.
    File,
    /// Standard input (`-`), a pipe or a device: read once, to its end, into memory.
    Stream,
}

/// A data file and how to read it.
#[derive(Args, Debug, Clone, Default)]
pub struct InputArgs {
    /// Data file: CSV (`.csv`, `.tsv`, also gzip), NPY (`.npy`, f32/f64) or IDX (MNIST
    /// format, `*-ubyte`, `.idx`, `.gz`); `-` reads standard input, and a pipe such as
    /// `<(zcat data.csv.gz)` is read too (give --format when the name does not tell it).
    #[arg(long, value_name = "FILE")]
    pub input: PathBuf,
    /// The data's format, whatever the name says: csv, tsv, npy or idx (needed for `-`
    /// and for pipes).
    #[arg(long, value_enum, value_name = "FORMAT")]
    pub format: Option<FormatArg>,
    /// CSV column holding the labels, by header name or 0-based index.
    #[arg(allow_negative_numbers = true, long, value_name = "COL")]
    pub labels: Option<String>,
    /// IDX file holding one label per sample (for IDX inputs such as MNIST).
    #[arg(long, value_name = "FILE")]
    pub label_file: Option<PathBuf>,
    /// Whether the CSV file starts with a header row.
    #[arg(long, value_enum, default_value_t = HeaderArg::Auto)]
    pub header: HeaderArg,
    /// CSV delimiter: one ASCII character, or `tab` (default: a tab for `.tsv` files, else a
    /// comma).
    #[arg(allow_negative_numbers = true, long, value_name = "CHAR")]
    pub delimiter: Option<String>,
    /// Keep IDX bytes as 0–255 instead of scaling them to [0, 1].
    #[arg(long)]
    pub raw_bytes: bool,
    /// Treat empty cells, `NA` and `nan` as missing values instead of refusing them.
    #[arg(long)]
    pub allow_missing: bool,
}

/// A checked description of how to load a data file.
#[derive(Debug, Clone)]
pub struct InputSpec {
    pub path: PathBuf,
    /// A file, or a stream read once.
    pub source: Source,
    /// The format: from `--format`, else from the name.
    pub format: Format,
    pub options: LoadOptions,
    /// IDX labels file, if any.
    pub label_file: Option<PathBuf>,
    /// Whether NaN values are missing values (`--allow-missing`) or an error.
    pub missing: MissingPolicy,
    /// Whether labels were asked for.
    pub wants_labels: bool,
    /// What `--header` said.
    pub header: HeaderArg,
}

impl InputArgs {
    /// Checks the flags (file exists, format known, delimiter one byte).
    pub fn spec(&self) -> Result<InputSpec> {
        let source = input_source(&self.input)?;
        let format = match self.format {
            Some(FormatArg::Csv | FormatArg::Tsv) => Format::Csv,
            Some(FormatArg::Npy) => Format::Npy,
            Some(FormatArg::Idx) => Format::Idx,
            None => Format::from_path(&self.input).with_context(|| {
                format!(
                    "cannot tell the format of {}: the name must end in .csv, .tsv, .npy, .idx, ubyte or .gz, or give --format csv, tsv, npy or idx",
                    self.input.display()
                )
            })?,
        };
        let tsv = self.format == Some(FormatArg::Tsv);
        let delimiter = delimiter(self.delimiter.as_deref(), &self.input, tsv)?;
        let header = match self.header {
            HeaderArg::Auto => Header::Auto,
            HeaderArg::Yes => Header::Present,
            HeaderArg::No => Header::Absent,
        };
        let mut csv = CsvOptions::new().header(header).delimiter(delimiter);
        if let Some(col) = &self.labels {
            match format {
                Format::Csv => {}
                Format::Idx => bail!("--labels names a CSV column; for IDX data give --label-file"),
                Format::Npy => bail!("--labels names a CSV column, and an NPY file holds numbers only: to train with labels, give the data as CSV with a label column (--labels COL) or as IDX with a --label-file"),
            }
            csv = match col.parse::<usize>() {
                Ok(i) => csv.label_index(i),
                Err(_) => csv.label_name(col.clone()),
            };
        }
        if let Some(f) = &self.label_file {
            match format {
                Format::Idx => {}
                Format::Csv => bail!("--label-file is for IDX data; for CSV give --labels COL"),
                Format::Npy => bail!("--label-file is for IDX data, and an NPY file holds numbers only: to train with labels, give the data as CSV with a label column (--labels COL) or as IDX with a --label-file"),
            }
            if !f.is_file() {
                bail!("label file {} does not exist", f.display());
            }
        }
        let options = LoadOptions::new()
            .format(format)
            .csv(csv)
            .idx(IdxOptions::new().scale_u8(!self.raw_bytes));
        Ok(InputSpec {
            path: self.input.clone(),
            source,
            format,
            options,
            label_file: self.label_file.clone(),
            missing: MissingPolicy::allowing(self.allow_missing),
            wants_labels: self.labels.is_some() || self.label_file.is_some(),
            header: self.header,
        })
    }
}

impl InputSpec {
    /// Loads the data (and labels); [`InputSpec::samples`] checks the values.
    pub fn load(&self) -> Result<Dataset> {
        let loaded = match (&self.label_file, self.source) {
            (Some(labels), Source::File) => {
                somkit_io::idx::load_labelled(&self.path, labels, self.options.idx_options())
            }
            (None, Source::File) => somkit_io::load(&self.path, &self.options),
            (labels, Source::Stream) => self.read_stream(labels.as_deref()),
        };
        loaded.map_err(|e| {
            let first_line = matches!(e.kind(), LoadErrorKind::NotANumber { line: 1, .. });
            let text_column =
                matches!(e.kind(), LoadErrorKind::NotANumber { .. }) && !self.wants_labels;
            let hint = if first_line && self.header == HeaderArg::No {
                " (line 1 looks like a header: give --header yes, or leave out --header no)"
            } else if matches!(e.kind(), LoadErrorKind::IdxScaleNotU8 { .. }) {
                " (give --raw-bytes to load the values as they are, unscaled)"
            } else if text_column {
                " (a text column? name it with --labels COL)"
            } else {
                ""
            };
            anyhow::Error::new(e).context(format!("cannot load the data{hint}"))
        })
    }

    /// Reads standard input or the pipe to its end, then its labels file, if any.
    fn read_stream(&self, labels: Option<&Path>) -> somkit_io::Result<Dataset> {
        let format = self.format;
        let data = if self.path == Path::new("-") {
            somkit_io::read(std::io::stdin().lock(), format, &self.options)
                .map_err(|e| e.in_file("standard input"))?
        } else {
            let file = std::fs::File::open(&self.path)
                .map_err(|e| LoadError::new(LoadErrorKind::Io(e)).in_file(&self.path))?;
            somkit_io::read(file, format, &self.options).map_err(|e| e.in_file(&self.path))?
        };
        let Some(labels) = labels else {
            return Ok(data);
        };
        let rows = self.options.idx_options().row_range().cloned();
        somkit_io::idx::attach_labels(data, &self.path, labels, rows)
    }

    /// The loaded values as checked samples, under the `--allow-missing` policy.
    pub fn samples<'a>(&self, data: &'a Dataset) -> Result<Samples<'a>> {
        Samples::checked(data.values(), data.dim(), self.missing).map_err(|e| match e {
            SomError::MissingValue { row, col } => anyhow!(
                "bad values in {}: sample {row}, feature {col} (both counted from 0) is NaN, a missing value; give --allow-missing to train with missing values",
                self.path.display()
            ),
            SomError::ValueOutOfRange {
                row,
                col,
                value,
                bound,
                dim,
            } => anyhow!(
                "bad values in {}: sample {row}, feature {col} (both counted from 0) is {value:e}, beyond ±{bound:e}, the largest magnitude for data of dimension {dim} (squared distances must stay finite in f32); rescale the data",
                self.path.display()
            ),
            e => anyhow::Error::new(e).context(format!("bad values in {}", self.path.display())),
        })
    }
}

/// A number as a message shows it: in scientific notation when it is huge or tiny (so
/// that 1e300 takes 6 characters, not 301), else as typed.
pub fn short_number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// Where `path` is read from: a regular file, or a stream (`-`, a pipe, a device); a
/// missing path or a folder is refused, named as what it is.
fn input_source(path: &Path) -> Result<Source> {
    if path == Path::new("-") {
        return Ok(Source::Stream);
    }
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => Ok(Source::File),
        Ok(m) if m.is_dir() => bail!(
            "input {} is a folder, not a file; give --input a data file",
            path.display()
        ),
        Ok(_) => Ok(Source::Stream),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            bail!("input file {} does not exist", path.display())
        }
        Err(e) => Err(e).with_context(|| format!("cannot read input file {}", path.display())),
    }
}

/// The CSV delimiter byte: `--delimiter` (one ASCII character, or `tab`), else a tab for
/// `--format tsv` or a `.tsv` file and a comma for any other.
fn delimiter(flag: Option<&str>, input: &Path, tsv: bool) -> Result<u8> {
    let Some(d) = flag else {
        let name = input.to_string_lossy().to_ascii_lowercase();
        let tsv = tsv || name.ends_with(".tsv") || name.ends_with(".tsv.gz");
        return Ok(if tsv { b'\t' } else { b',' });
    };
    match d {
        "tab" | "\\t" => Ok(b'\t'),
        d if d.len() == 1 => Ok(d.as_bytes()[0]),
        d if d.chars().count() == 1 => bail!(
            "--delimiter must be one ASCII character (or `tab`), and {d:?} takes {} bytes in UTF-8",
            d.len()
        ),
        d => bail!("--delimiter must be one character (or `tab`), not {d:?}"),
    }
}

/// Loads a model with a clear error.
pub fn load_model(path: &Path) -> Result<Som> {
    Som::load(path).with_context(|| format!("cannot load the model {}", path.display()))
}

/// Where an assignment instance comes from.
#[derive(Args, Debug, Clone, Default)]
pub struct InstanceArgs {
    /// Instance file: JSON (`{"robots": [[x, y], ...], "targets": [...]}`) or CSV
    /// (`kind,x,y` lines, kind `robot` or `target`).
    #[arg(
        long,
        value_name = "FILE",
        conflicts_with = "random",
        required_unless_present = "random"
    )]
    pub instance: Option<PathBuf>,
    /// A seeded random instance of K robots and M targets (seed from `--seed`).
    #[arg(long, num_args = 2, value_names = ["K", "M"])]
    pub random: Option<Vec<usize>>,
    /// Side of the square a random instance is drawn in.
    #[arg(
        allow_negative_numbers = true,
        long,
        default_value_t = 1.0,
        value_name = "S"
    )]
    pub side: f64,
}

impl InstanceArgs {
    /// Reads or generates the instance.
    pub fn instance(&self, seed: u64) -> Result<Instance> {
        match (&self.instance, &self.random) {
            (Some(path), _) => read_instance(path),
            (None, Some(km)) => {
                let (k, m) = (km[0], km[1]);
                if !(self.side > 0.0 && self.side <= somkit_assign::point::COORDINATE_BOUND) {
                    bail!(
                        "--side must be a positive number of at most 1e100 (the largest \
                         coordinate magnitude), not {}",
                        short_number(self.side)
                    );
                }
                Generator::new(k, m)
                    .side(self.side)
                    .generate(seed)
                    .with_context(|| format!("cannot generate a random {k} x {m} instance"))
            }
            (None, None) => bail!("give --instance FILE or --random K M"),
        }
    }
}

/// Reads an instance from a JSON or CSV file (by extension; JSON when unsure).
pub fn read_instance(path: &Path) -> Result<Instance> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read instance file {}", path.display()))?;
    let is_csv = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let inst = if is_csv {
        Instance::from_csv(&text)
    } else {
        Instance::from_json(&text)
    };
    inst.with_context(|| format!("bad instance file {}", path.display()))
}

/// Which parameter set the K-neuron SOM starts from.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SomPreset {
    /// The defaults of Zhu & Yang (2006) in a 1 x 1 workspace, run to convergence.
    #[default]
    Paper,
    /// The report's code: beta 0.5, r 0.4, a fixed 8 epochs, raw coordinates.
    Report,
}

/// Settings of the K-neuron SOM solver.
#[derive(Args, Debug, Clone, Default)]
pub struct SomArgs {
    /// Parameter set of the K-neuron SOM.
    #[arg(long, value_enum, default_value_t = SomPreset::Paper)]
    pub preset: SomPreset,
    /// Learning rate beta (overrides the preset).
    #[arg(allow_negative_numbers = true, long, value_name = "B")]
    pub beta: Option<f64>,
    /// Neighbourhood cut-off radius r between weights (overrides the preset).
    #[arg(allow_negative_numbers = true, long, value_name = "R")]
    pub radius: Option<f64>,
    /// Maximum number of epochs (overrides the preset).
    #[arg(long, value_name = "N")]
    pub max_epochs: Option<usize>,
}

impl SomArgs {
    /// The checked parameters, seeded with `seed`.
    pub fn params(&self, seed: u64) -> Result<KNeuronParams> {
        let mut p = match self.preset {
            SomPreset::Paper => KNeuronParams::default(),
            SomPreset::Report => KNeuronParams::report_preset(),
        }
        .with_seed(seed);
        if let Some(b) = self.beta {
            p.beta = b;
        }
        if let Some(r) = self.radius {
            p.radius = r;
        }
        if let Some(e) = self.max_epochs {
            p.max_epochs = e;
        }
        p.check().context("bad SOM parameters")?;
        Ok(p)
    }
}

/// The parser of a flag that names one of the library's choices: the possible values are
/// the names the library gives ([`Named::names`]; the first of each listed, the others
/// accepted as well).
pub fn named<T: Named + Send + Sync>() -> impl TypedValueParser<Value = T> {
    let values = T::VALUES
        .iter()
        .map(|v| PossibleValue::new(v.name()).aliases(v.names()[1..].iter().copied()));
    PossibleValuesParser::new(values).try_map(|name| T::from_name(&name))
}

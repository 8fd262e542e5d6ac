//! # somkit-cli — the `somkit` command line
//!
//! Train, inspect and use self-organizing maps, assign robots to targets, and reproduce
//! every experiment of the course report the toolkit grew from, with one command each:
//!
//! | command | what it does |
//! |---|---|
//! | `train` | trains a map on a CSV/NPY/IDX file; writes the model, `metrics.json` and pictures |
//! | `map` | best-matching unit and distance of every sample under a saved model; `--clusters K` adds its cluster |
//! | `explore` | one self-contained HTML page to explore a saved map with its data |
//! | `classify` | labels samples with a labelled model; accuracy when the truth is known |
//! | `colors` | the report's colour experiments (greys, 16 colours, learning rates) |
//! | `digits` | the report's MNIST experiment (feature map, loss curves, accuracy) |
//! | `assign` | solves a robot task assignment by SOM, exactly or at random |
//! | `enumerate` | the distribution of every arrangement of an instance |
//! | `forage` | foraging in unknown grid worlds: Ni & Yang's FCGA, its baselines and the SOM planners, with pictures and the paper's tables |
//! | `roles` | role assignment with heterogeneous robots: exact, greedy and SOM, random and soccer instances |
//! | `shoot` | the shooting experiment: data collection, RBF and supervised-SOM decisions, baselines, pictures |
//! | `reproduce` | everything above, with `REPORT.md` setting the report's numbers beside ours |
//!
//! Every subcommand turns its flags into one validated plan before any work starts, writes
//! each file atomically (a temporary file in the same folder, then renamed), prints a table
//! or, with `--json`, one JSON object on standard output, and reports errors as one line
//! with their causes.
//!
//! The modules are the binary's own: only [`main_with_args`] and [`interrupt`] are used
//! from outside. `commands/` holds one module per subcommand (its flags, its plan, its
//! run); the experiments several commands share sit below it in `experiments/`, and
//! training, shared by `train` and its distributed form, in `training/`.

mod animation;
mod args;
mod checkpoint;
mod cli;
mod clustering;
mod commands;
mod datasets;
mod distributed;
mod experiments;
pub mod interrupt;
mod markdown;
mod memory;
mod output;
mod pictures;
mod progress;
mod table;
mod training;

use std::ffi::OsString;
use std::process::ExitCode;

use clap::Parser;

/// Parses `args` (the program name first), runs the subcommand and returns the process
/// exit code: 0 on success, 1 on a run error (printed as one line with its causes), 2 on a
/// command-line error (printed by the parser with the usage), 128 + the signal's number
/// when SIGINT or SIGTERM stopped the run (130, 143; see [`interrupt`]).
pub fn main_with_args<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match cli::Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let code = e.exit_code();
            // Help and version requests print to stdout and succeed.
            let _ = e.print();
            return ExitCode::from(code.clamp(0, 255) as u8);
        }
    };
    match cli.command.run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("somkit: error: {e:#}");
            let code = match e.downcast_ref::<interrupt::Interrupted>() {
                Some(stop) => stop.signal.exit_code(),
                None => 1,
            };
            interrupt::ended(code);
            ExitCode::from(code)
        }
    }
}

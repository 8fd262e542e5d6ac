//! The `somkit` binary: parses the command line and runs one subcommand.

use std::process::ExitCode;

fn main() -> ExitCode {
    if let Err(e) = somkit_cli::interrupt::install() {
        eprintln!("somkit: warning: cannot watch SIGINT and SIGTERM ({e}): an interrupted run may leave temporary files");
    }
    somkit_cli::main_with_args(std::env::args_os())
}

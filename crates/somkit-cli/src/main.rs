//! The `somkit` binary: parses the command line and runs one subcommand.

use std::process::ExitCode;

fn main() -> ExitCode {
    somkit_cli::main_with_args(std::env::args_os())
}

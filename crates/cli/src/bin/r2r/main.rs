//! `r2r`: the analyses of the core from the command line, for any machine
//! description (a preset name or a TOML path), in CSV or JSON.
//!
//!     r2r COMMAND MACHINE [--set NAME=VALUE ...] [options] [--format csv|json]
//!
//! Commands: modes, frequencies, wickert-mote, simulate, linearise,
//! schematic (`r2r COMMAND --help` for each). Numbers are written in the
//! shortest form that reads back bit for bit, laid out as Python's `repr`
//! (`r2r_core::numbers::repr`). The argument
//! parser is hand-written (src/bin/r2r/args.rs): a few flags per command,
//! and the binary builds without another dependency. The commands are the
//! crate's library (src/lib.rs), which the Python wheel runs too.

use r2r_cli::{args, commands};
use std::process::ExitCode;

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match commands::run(&argv) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(args::CliError::Help(text)) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(args::CliError::Usage(msg)) => {
            eprintln!("r2r: error: {msg}\n(see r2r --help)");
            ExitCode::from(2)
        }
        Err(args::CliError::Failed(msg)) => {
            eprintln!("r2r: error: {msg}");
            ExitCode::from(1)
        }
    }
}

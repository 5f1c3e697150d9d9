//! Prints the SVG schematic of a machine (src/schematic.rs) to standard output.
//!
//!     cargo run --release --example schematic -- MACHINE > MACHINE.svg
//!
//! MACHINE is a preset name (one of r2r_core::machine::PRESETS) or a TOML path.

use r2r_core::Machine;
use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(arg) = std::env::args().nth(1) else {
        eprintln!("usage: schematic MACHINE  (a preset name or a TOML path)");
        return ExitCode::FAILURE;
    };
    let machine = match Machine::preset(&arg) {
        Some(m) => Ok(m),
        None => std::fs::read_to_string(&arg)
            .map_err(|e| format!("{arg}: {e}"))
            .and_then(|text| Machine::from_toml(&text).map_err(|e| format!("{arg}: {e}"))),
    };
    match machine {
        Ok(m) => {
            print!("{}", r2r_interface::schematic::svg(&m));
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}

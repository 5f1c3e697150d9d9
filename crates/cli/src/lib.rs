//! The commands of `r2r` as a library, so the `r2r` binary and the Python
//! wheel (crates/python: `r2r modes ...` and `r2r_web.modes`) run the same
//! code and print the same numbers. The files stay beside the binary's
//! main.rs (src/bin/r2r/), where docs/cli.md points.

#[path = "bin/r2r/args.rs"]
pub mod args;
#[path = "bin/r2r/commands.rs"]
pub mod commands;

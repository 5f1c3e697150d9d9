//! `r2r_web._native`: the Rust half of the Python package r2r-web
//! (crates/python/python/r2r_web is the other half, docs/python.md the
//! user's page). Each function is a thin door to code that already exists,
//! so the wheel cannot drift from the Rust tools:
//! - [`build_fmu`]: fmu-build's own packing (`fmu_build::write_fmu`), with
//!   the FMU binaries that the wheel carries passed in by path, so an FMU
//!   built here has the same bytes as `fmu-build`'s and a bad description
//!   the same message;
//! - [`cli`]: the `r2r` command's own commands (`r2r_cli::commands`), whose
//!   JSON the Python analyses read;
//! - the presets' TOML text and the conversion of a Python dict to TOML.

use fmu_build::{parse_machine, write_component_fmu, write_fmu, BuildError as Refusal, Platform};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use r2r_cli::args::CliError;
use r2r_core::machine::PRESETS;
use r2r_interface::component::ComponentKind;
use std::path::PathBuf;

pyo3::create_exception!(
    r2r_web,
    BuildError,
    PyValueError,
    "An FMU fmu-build would not build (a refused machine description, a missing binary), with fmu-build's message."
);

fn refused(e: Refusal) -> PyErr {
    // fmu-build prints `e.trim_end()` after "fmu-build: error: ".
    BuildError::new_err(e.to_string().trim_end().to_string())
}

fn platform(name: &str) -> PyResult<Platform> {
    Platform::ALL
        .into_iter()
        .find(|p| p.fmi_name() == name)
        .ok_or_else(|| {
            PyValueError::new_err(format!("platform '{name}': not one of linux64, win64"))
        })
}

/// Packs the FMU of the machine described at `path` (read from disk, or
/// `text` when given: `path` then only names it, its file name going to
/// `resources/`) with `binaries` ([(platform, library path)], as
/// fmu-build's `--lib PLATFORM=PATH`) into `out_dir`; with `components`
/// also its controller FMUs, with `drive` the drive FMU (fmu-build writes
/// one, from its first machine), as fmu-build writes them.
/// Returns the paths written, the plant's first.
#[pyfunction]
#[pyo3(signature = (path, text, binaries, out_dir, components=false, drive=false))]
fn build_fmu(
    path: PathBuf,
    text: Option<String>,
    binaries: Vec<(String, PathBuf)>,
    out_dir: PathBuf,
    components: bool,
    drive: bool,
) -> PyResult<Vec<PathBuf>> {
    let mut libs = Vec::with_capacity(binaries.len());
    for (name, lib) in binaries {
        libs.push((platform(&name)?, lib));
    }
    // fmu-build packs its platforms in this order (Platform::parse_list sorts).
    libs.sort_by_key(|(p, _)| *p);
    let source = match text {
        Some(text) => parse_machine(&path, text),
        None => fmu_build::load_machine(&path),
    }
    .map_err(refused)?;
    let mut written = vec![write_fmu(&source, &libs, &out_dir).map_err(refused)?];
    for kind in ComponentKind::ALL {
        if (kind.per_machine() && components) || (!kind.per_machine() && drive) {
            written.push(write_component_fmu(&source, kind, &libs, &out_dir).map_err(refused)?);
        }
    }
    Ok(written)
}

/// Runs one `r2r` command (argv without the program name) as the `r2r`
/// binary does; returns (exit code, text): 0 and the output (or the help),
/// 2 and the message of a usage error, 1 and the message of a refused
/// machine or a failed analysis.
#[pyfunction]
fn cli(argv: Vec<String>) -> (u8, String) {
    match r2r_cli::commands::run(&argv) {
        Ok(text) | Err(CliError::Help(text)) => (0, text),
        Err(CliError::Usage(msg)) => (2, msg),
        Err(CliError::Failed(msg)) => (1, msg),
    }
}

/// The TOML text of each preset machine, by name (the files of
/// modelDescription/ that the core embeds).
#[pyfunction]
fn presets() -> Vec<(&'static str, &'static str)> {
    PRESETS.to_vec()
}

/// A machine description given as JSON (a Python dict through json.dumps)
/// as TOML text; `what` names it in the message of a value TOML cannot hold.
#[pyfunction]
fn toml_from_json(json: &str, what: &str) -> PyResult<String> {
    let value: toml::Value = serde_json::from_str(json).map_err(|e| {
        PyValueError::new_err(format!(
            "{what}: not a machine description TOML can hold: {e} (None and nested None are not allowed)"
        ))
    })?;
    toml::to_string(&value).map_err(|e| PyValueError::new_err(format!("{what}: {e}")))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("BuildError", m.py().get_type::<BuildError>())?;
    m.add_function(wrap_pyfunction!(build_fmu, m)?)?;
    m.add_function(wrap_pyfunction!(cli, m)?)?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(toml_from_json, m)?)?;
    Ok(())
}

//! Packing of FMUs: one machine description plus the release cdylib of each
//! platform become `r2r_<name>.fmu` with the layout of FMU.md ("Files").
//!
//! Kept apart from `main.rs` (argument handling, running cargo) so the
//! packing itself is testable without building a release library.

use r2r_core::{Machine, MachineError};
use r2r_interface::component::{ComponentKind, ComponentSpec, SPEC_FILE};
use r2r_interface::description::{
    component_description_xml, component_description_xml3, component_documentation_html,
    documentation_html, model_description_xml, model_description_xml3,
};
use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

pub mod cross;
mod platform;
pub use platform::Platform;

/// A machine description read from disk, validated, with the file it came from.
#[derive(Debug, Clone)]
pub struct MachineSource {
    pub path: PathBuf,
    /// The file's name, kept for `resources/` (the runtime loads the single *.toml there).
    pub file_name: String,
    /// The exact text of the file: the FMU carries what the user wrote.
    pub text: String,
    pub machine: Machine,
}

/// Why an FMU could not be built; every message names the file concerned.
#[derive(Debug)]
pub enum BuildError {
    /// The machine description could not be read.
    Read { path: PathBuf, reason: String },
    /// TOML syntax or shape error.
    Parse { path: PathBuf, reason: String },
    /// The machine is invalid: every offending field with its reason.
    Invalid {
        path: PathBuf,
        errors: Vec<r2r_core::FieldError>,
    },
    /// The generated description is unusable (e.g. empty, wrong identifier).
    Description { machine: String, reason: String },
    /// The shared library to pack is missing or unreadable.
    Library { path: PathBuf, reason: String },
    /// Writing the .fmu failed.
    Write { path: PathBuf, reason: String },
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Read { path, reason } => {
                write!(
                    f,
                    "{}: cannot read machine description: {reason}",
                    path.display()
                )
            }
            BuildError::Parse { path, reason } => {
                write!(
                    f,
                    "{}: not a valid machine description: {reason}",
                    path.display()
                )
            }
            BuildError::Invalid { path, errors } => {
                writeln!(
                    f,
                    "{}: invalid machine description ({} error{}):",
                    path.display(),
                    errors.len(),
                    if errors.len() == 1 { "" } else { "s" }
                )?;
                for e in errors {
                    writeln!(f, "  {}: {}", e.field, e.reason)?;
                }
                Ok(())
            }
            BuildError::Description { machine, reason } => {
                write!(f, "machine '{machine}': {reason}")
            }
            BuildError::Library { path, reason } => {
                write!(f, "{}: cannot pack the library: {reason}", path.display())
            }
            BuildError::Write { path, reason } => {
                write!(f, "{}: cannot write the FMU: {reason}", path.display())
            }
        }
    }
}

impl std::error::Error for BuildError {}

/// Reads and validates one machine description.
pub fn load_machine(path: &Path) -> Result<MachineSource, BuildError> {
    let text = fs::read_to_string(path).map_err(|e| BuildError::Read {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    parse_machine(path, text)
}

/// Validates the text of a machine description that `path` names (its file
/// name goes to `resources/`; messages name the path): [`load_machine`]
/// without the reading, for a description held in memory (the Python
/// package's `r2r_web.build` of a dict).
pub fn parse_machine(path: &Path, text: String) -> Result<MachineSource, BuildError> {
    let machine = Machine::from_toml(&text).map_err(|e| match e {
        MachineError::Parse(e) => BuildError::Parse {
            path: path.to_path_buf(),
            reason: e.to_string(),
        },
        MachineError::Invalid(errors) => BuildError::Invalid {
            path: path.to_path_buf(),
            errors: errors.0,
        },
    })?;
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| format!("{}.toml", machine.name));
    if !file_name.ends_with(".toml") {
        // The runtime looks for the single *.toml in resources/.
        return Err(BuildError::Read {
            path: path.to_path_buf(),
            reason: "the machine description's file name must end in .toml".into(),
        });
    }
    Ok(MachineSource {
        path: path.to_path_buf(),
        file_name,
        text,
        machine,
    })
}

/// The four generated or copied parts of an FMU, checked before writing.
struct FmuParts {
    model_identifier: String,
    model_description: String,
    documentation: String,
}

fn generate(machine: &Machine) -> Result<FmuParts, BuildError> {
    check_parts(
        machine,
        machine.model_identifier(),
        model_description_xml(machine),
        documentation_html(machine),
    )
}

/// The parts of the FMU of a hosted controller or drive (r2r_interface::component).
fn generate_component(machine: &Machine, kind: ComponentKind) -> Result<FmuParts, BuildError> {
    let bad = |reason: String| BuildError::Description {
        machine: machine.name.clone(),
        reason,
    };
    check_parts(
        machine,
        kind.model_identifier(machine),
        component_description_xml(kind, machine).map_err(bad)?,
        component_documentation_html(kind, machine).map_err(bad)?,
    )
}

fn check_parts(
    machine: &Machine,
    model_identifier: String,
    model_description: String,
    documentation: String,
) -> Result<FmuParts, BuildError> {
    let bad = |reason: String| BuildError::Description {
        machine: machine.name.clone(),
        reason,
    };
    if model_description.trim().is_empty() {
        return Err(bad(
            "the description generator returned an empty modelDescription.xml".into(),
        ));
    }
    if !model_description.contains(&format!("modelIdentifier=\"{model_identifier}\"")) {
        return Err(bad(format!(
            "modelDescription.xml does not declare modelIdentifier=\"{model_identifier}\""
        )));
    }
    if documentation.trim().is_empty() {
        return Err(bad(
            "the description generator returned an empty documentation/index.html".into(),
        ));
    }
    Ok(FmuParts {
        model_identifier,
        model_description,
        documentation,
    })
}

/// Writes `<out_dir>/r2r_<name>.fmu` from `source` and, for each platform,
/// its cdylib (`binaries/<platform>/`); returns the path written. The file appears complete or not at all
/// (written beside it, then renamed), so a failed build never leaves a
/// half-written FMU for an importer to pick up.
pub fn write_fmu(
    source: &MachineSource,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, BuildError> {
    pack(&generate(&source.machine)?, source, None, binaries, out_dir)
}

/// How one FMI version names a platform's binary: its entry in the FMU
/// (`binaries/<folder>/<id>.<ext>`) and its folder.
type Names = (fn(Platform, &str) -> String, fn(Platform) -> &'static str);

/// The binaries' entries and folders of an FMI 3.0 FMU.
const FMI3_NAMES: Names = (Platform::fmu_entry3, Platform::fmi3_name);

/// Writes the FMI 3.0 FMU of `source` (`<out_dir>/r2r_<name>.fmu`, out_dir
/// being `target/fmu3` by default): the FMI 3.0 description
/// (`model_description_xml3`), each platform's `r2r-fmi3` cdylib under its
/// FMI 3.0 folder name, the same resources and documentation.
pub fn write_fmu3(
    source: &MachineSource,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, BuildError> {
    let machine = &source.machine;
    let parts = check_parts(
        machine,
        machine.model_identifier(),
        model_description_xml3(machine),
        documentation_html(machine),
    )?;
    pack_as(&parts, source, None, binaries, out_dir, FMI3_NAMES)
}

/// Writes the FMI 3.0 FMU of component `kind` (beside the machines' in
/// `target/fmu3`): [`write_component_fmu`]'s contents with the FMI 3.0
/// description and binaries.
pub fn write_component_fmu3(
    source: &MachineSource,
    kind: ComponentKind,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, BuildError> {
    let machine = &source.machine;
    let bad = |reason: String| BuildError::Description {
        machine: machine.name.clone(),
        reason,
    };
    let parts = check_parts(
        machine,
        kind.model_identifier(machine),
        component_description_xml3(kind, machine).map_err(bad)?,
        component_documentation_html(kind, machine).map_err(bad)?,
    )?;
    pack_as(
        &parts,
        source,
        Some(ComponentSpec::text(kind)),
        binaries,
        out_dir,
        FMI3_NAMES,
    )
}

/// Writes the FMU of component `kind` (`r2r_<name>_<kind>.fmu`,
/// `r2r_drive.fmu`): the same cdylib and machine description, and
/// `resources/component.toml` naming the component.
pub fn write_component_fmu(
    source: &MachineSource,
    kind: ComponentKind,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, BuildError> {
    let parts = generate_component(&source.machine, kind)?;
    pack(
        &parts,
        source,
        Some(ComponentSpec::text(kind)),
        binaries,
        out_dir,
    )
}

fn pack(
    parts: &FmuParts,
    source: &MachineSource,
    component: Option<String>,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, BuildError> {
    pack_as(
        parts,
        source,
        component,
        binaries,
        out_dir,
        (Platform::fmu_entry, Platform::fmi_name),
    )
}

/// [`pack`] with the binaries' entries and the documentation's folders
/// named by `entry` and `folder` (FMI 2.0's or 3.0's names).
fn pack_as(
    parts: &FmuParts,
    source: &MachineSource,
    component: Option<String>,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
    (entry, folder): Names,
) -> Result<PathBuf, BuildError> {
    if binaries.is_empty() {
        return Err(BuildError::Description {
            machine: source.machine.name.clone(),
            reason: "no platform binary to pack".into(),
        });
    }
    let mut libs: Vec<(String, Vec<u8>)> = Vec::new();
    for (platform, library) in binaries {
        let bytes = fs::read(library).map_err(|e| BuildError::Library {
            path: library.clone(),
            reason: e.to_string(),
        })?;
        if bytes.is_empty() {
            return Err(BuildError::Library {
                path: library.clone(),
                reason: "the file is empty".into(),
            });
        }
        libs.push((entry(*platform, &parts.model_identifier), bytes));
    }
    let platforms: Vec<Platform> = binaries.iter().map(|(p, _)| *p).collect();
    let documentation = with_platforms_in(&parts.documentation, &platforms, folder);
    fs::create_dir_all(out_dir).map_err(|e| BuildError::Write {
        path: out_dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let target = out_dir.join(format!("{}.fmu", parts.model_identifier));
    let partial = out_dir.join(format!(".{}.fmu.partial", parts.model_identifier));
    let write_err = |e: String| BuildError::Write {
        path: target.clone(),
        reason: e,
    };

    let mut entries: Vec<(String, &[u8], u32)> = vec![(
        "modelDescription.xml".into(),
        parts.model_description.as_bytes(),
        0o644,
    )];
    for (name, bytes) in &libs {
        entries.push((name.clone(), bytes, 0o755));
    }
    entries.push((
        format!("resources/{}", source.file_name),
        source.text.as_bytes(),
        0o644,
    ));
    entries.push((
        "documentation/index.html".into(),
        documentation.as_bytes(),
        0o644,
    ));
    if let Some(spec) = &component {
        entries.push((format!("resources/{SPEC_FILE}"), spec.as_bytes(), 0o644));
    }

    let file = fs::File::create(&partial).map_err(|e| write_err(e.to_string()))?;
    let mut zip = ZipWriter::new(file);
    for (name, bytes, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .unix_permissions(mode);
        zip.start_file(name.as_str(), options)
            .map_err(|e| write_err(format!("{name}: {e}")))?;
        zip.write_all(bytes)
            .map_err(|e| write_err(format!("{name}: {e}")))?;
    }
    zip.finish().map_err(|e| write_err(e.to_string()))?;
    fs::rename(&partial, &target).map_err(|e| write_err(e.to_string()))?;
    Ok(target)
}

/// The documentation with a "Platforms" section naming the binaries this FMU
/// carries (only fmu-build knows which were built), before `</body>`.
pub fn with_platforms(documentation: &str, platforms: &[Platform]) -> String {
    with_platforms_in(documentation, platforms, Platform::fmi_name)
}

/// [`with_platforms`] with the folders named by `folder` (FMI 2.0's or 3.0's).
fn with_platforms_in(
    documentation: &str,
    platforms: &[Platform],
    folder: fn(Platform) -> &'static str,
) -> String {
    let mut section = String::from("<h2>Platforms</h2>\n<ul>\n");
    for p in platforms {
        let what = match p {
            Platform::Linux64 => "x86-64 Linux (glibc)",
            Platform::Win64 => "x86-64 Windows 10 and later",
            Platform::Aarch64Linux => "aarch64 Linux (glibc)",
        };
        section += &format!("<li><code>binaries/{}/</code>: {what}</li>\n", folder(*p));
    }
    section += "</ul>\n<p>Each binary implements every interface this modelDescription.xml \
        declares (Model Exchange and Co-Simulation for a plant FMU). The binaries compute the same \
        results bit for bit: sin, cos, exp and pow come from r2r-web's own code (the Rust \
        <code>libm</code> crate), not from the platform's C library; r2r-web's tests run the same \
        scenario through both interfaces on every platform (win64 under Wine) and compare every \
        output.</p>\n";
    section += "<p>Other platforms: build the FMU from the r2r-web sources (<code>cargo run --release -p fmu-build -- --help</code>).</p>\n";
    match documentation.rfind("</body>") {
        Some(i) => format!("{}{section}{}", &documentation[..i], &documentation[i..]),
        None => format!("{documentation}{section}"),
    }
}

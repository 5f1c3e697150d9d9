//! `cargo run --release -p fmu-build [--] [--platforms LIST] [--no-build] [--lib [PLATFORM=]PATH] [--out DIR] [MACHINE.toml ...]`
//!
//! Builds the release library of r2r-web for each platform (linux64 natively,
//! win64 with the cross toolchain of `fmu_build::cross`) and packs one FMU per
//! machine description into `target/fmu/` (default: every preset of
//! `r2r_core::machine::PRESETS`, read from its file in `modelDescription/`). Every machine is read and validated before anything
//! is built, so a typo costs no compile time, and all errors are reported.

use fmu_build::cross::{self, Face};
use fmu_build::{
    load_machine, write_component_fmu, write_component_fmu3, write_fmu, write_fmu3, BuildError,
    MachineSource, Platform,
};
use r2r_interface::component::ComponentKind;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "\
usage: fmu-build [--fmi 2|3] [--platforms LIST] [--no-build] [--lib [PLATFORM=]PATH] [--out DIR] [MACHINE.toml ...]

Builds the r2r-web release library for each platform and writes
target/fmu/r2r_<name>.fmu for each machine description
(default: the presets, modelDescription/{one_span,two_span,uflex,
dancer_line,pendulum_dancer,pull_roll}.toml).

  --fmi 2|3         the FMI version to pack: 2 writes target/fmu/ (the
                    machines and their controllers and drive), 3 writes
                    target/fmu3/ (the machines, their controllers and the drive;
                    FMI 3.0's x86_64-linux, x86_64-windows, aarch64-linux).
                    Default: both
  --platforms LIST  comma-separated, of linux64, win64 and aarch64-linux (FMI
                    3.0 only); a platform that cannot be built is an error.
                    Default: linux64, win64 and (FMI 3.0) aarch64-linux, where
                    a cross platform is left out, with a message, when its
                    cross toolchain is missing (scripts/setup.sh installs them)
  --no-build        do not run cargo (pack the libraries already built:
                    <target>/release/libr2r_fmi2.so, <target>/win64/r2r_fmi2.dll)
  --lib [PLATFORM=]PATH
                    pack this library for PLATFORM (default linux64), no build
  --out DIR         where to write the FMUs (default: <target>/fmu)

Environment: R2R_CROSS_TARGET_DIR (the cross build's target directory,
default <target>/cross), R2R_CROSS_CARGO, R2R_CROSS_RUSTC (default
/usr/bin/cargo, /usr/bin/rustc: Debian's cargo-web, rustc-web).";

struct Args {
    build: bool,
    /// The FMI versions to pack (2, 3 or both).
    fmi: Vec<u8>,
    /// `None`: every platform that can be built here.
    platforms: Option<Vec<Platform>>,
    libs: BTreeMap<Platform, PathBuf>,
    out: Option<PathBuf>,
    machines: Vec<PathBuf>,
}

fn parse_lib(value: &str) -> Result<(Platform, PathBuf), String> {
    if let Some((head, path)) = value.split_once('=') {
        if let Ok([p]) = Platform::parse_list(head).as_deref() {
            return Ok((*p, path.into()));
        }
    }
    Ok((Platform::Linux64, value.into()))
}

fn parse_args(mut it: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut args = Args {
        build: true,
        fmi: vec![2, 3],
        platforms: None,
        libs: BTreeMap::new(),
        out: None,
        machines: Vec::new(),
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--no-build" => args.build = false,
            "--fmi" => {
                args.fmi = match it.next().as_deref() {
                    Some("2") => vec![2],
                    Some("3") => vec![3],
                    other => {
                        return Err(format!(
                            "--fmi needs 2 or 3, not {}",
                            other.unwrap_or("nothing")
                        ))
                    }
                }
            }
            "--lib" => {
                let (p, path) = parse_lib(&it.next().ok_or("--lib needs a path")?)?;
                args.libs.insert(p, path);
            }
            "--platforms" => {
                let list = it
                    .next()
                    .ok_or("--platforms needs a list, e.g. linux64,win64")?;
                args.platforms = Some(Platform::parse_list(&list)?);
            }
            "--out" => args.out = Some(it.next().ok_or("--out needs a directory")?.into()),
            "-h" | "--help" => return Err(String::new()),
            s if s.starts_with('-') => return Err(format!("unknown option {s}")),
            _ => args.machines.push(a.into()),
        }
    }
    Ok(args)
}

/// The workspace root: fmu-build lives one level below it.
fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => root.join(d),
        None => root.join("target"),
    }
}

fn build_library(root: &Path, crate_name: &str) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    eprintln!("fmu-build: cargo build --release --lib -p {crate_name}");
    let status = Command::new(&cargo)
        .args(["build", "--release", "--lib", "-p", crate_name])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run cargo ({}): {e}", cargo.to_string_lossy()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build --release --lib -p {crate_name} failed ({status})"
        ))
    }
}

/// Where each platform's library comes from: `--lib`, the native build, or
/// the cross build; each is built here unless `--no-build`.
fn platform_binaries(
    args: &Args,
    root: &Path,
    target: &Path,
    cross: &CrossBinaries,
) -> Result<Vec<(Platform, PathBuf)>, String> {
    // aarch64-linux is an FMI 3.0 platform only.
    let wanted: Vec<Platform> = args
        .platforms
        .clone()
        .unwrap_or_else(|| Platform::ALL.to_vec())
        .into_iter()
        .filter(|p| Platform::ALL.contains(p))
        .collect();
    let host = Platform::host();
    let mut out = Vec::new();
    for p in wanted {
        if let Some(lib) = args.libs.get(&p) {
            out.push((p, lib.clone()));
        } else if Some(p) == host {
            if args.build && args.fmi.contains(&2) {
                build_library(root, "r2r-fmi2")?;
            }
            out.push((p, target.join("release").join(p.cargo_library_name())));
        } else if p == Platform::Win64 && host == Some(Platform::Linux64) {
            match cross.get(&(p, Face::Fmi2)) {
                Some(dest) => out.push((p, dest.clone())),
                // Built: cross_binaries said why not; else say it here.
                None if !args.build => eprintln!(
                    "fmu-build: note: {p} left out: {} is not built.\n\
                     fmu-build: the FMUs carry binaries/linux64 only (--platforms linux64 silences this).",
                    cross_dest(target, p, Face::Fmi2).display()
                ),
                None => {}
            }
        } else {
            return Err(format!(
                "{p}: cannot be built on this host ({} {}); pass a built library with --lib {p}=PATH",
                std::env::consts::OS,
                std::env::consts::ARCH
            ));
        }
    }
    if out.is_empty() {
        return Err("no platform left to pack".into());
    }
    Ok(out)
}

/// The cross-built libraries at hand, by platform and face.
type CrossBinaries = BTreeMap<(Platform, Face), PathBuf>;

/// Where a cross-built library is kept for packing: `<target>/<platform>/`.
fn cross_dest(target: &Path, p: Platform, face: Face) -> PathBuf {
    let name = match face {
        Face::Fmi2 => p.cargo_library_name(),
        Face::Fmi3 => p.cargo_library_name3(),
    };
    target.join(p.fmi_name()).join(name)
}

/// The cross platforms' libraries: win64's for each FMI version packed (FMI
/// 2.0's unless `--lib win64=`), aarch64-linux's for FMI 3.0; each wanted
/// when `--platforms` names it, or by default where its toolchain is found
/// (left out with a note otherwise; named, a missing toolchain is an error).
/// Built in one cargo run ([`cross::build_many`]) unless `--no-build`, which
/// takes those already built.
fn cross_binaries(args: &Args, root: &Path, target: &Path) -> Result<CrossBinaries, String> {
    let mut jobs: Vec<cross::Job> = Vec::new();
    if Platform::host() == Some(Platform::Linux64) {
        for (p, face) in [
            (Platform::Win64, Face::Fmi2),
            (Platform::Win64, Face::Fmi3),
            (Platform::Aarch64Linux, Face::Fmi3),
        ] {
            let version = if face == Face::Fmi2 { 2 } else { 3 };
            let wanted = args.platforms.as_ref().is_none_or(|l| l.contains(&p));
            let given = face == Face::Fmi2 && args.libs.contains_key(&p);
            if wanted && !given && args.fmi.contains(&version) {
                let dest = cross_dest(target, p, face);
                jobs.push(cross::Job {
                    platform: p,
                    face,
                    dest,
                });
            }
        }
    }
    let explicit = |p: Platform| args.platforms.as_ref().is_some_and(|l| l.contains(&p));
    if !args.build {
        return Ok(jobs
            .into_iter()
            .filter(|j| j.dest.exists() || explicit(j.platform))
            .map(|j| ((j.platform, j.face), j.dest))
            .collect());
    }
    let mut toolchains = Vec::new();
    for p in [Platform::Win64, Platform::Aarch64Linux] {
        if !jobs.iter().any(|j| j.platform == p) {
            continue;
        }
        let found = match p {
            Platform::Win64 => cross::find_windows_toolchain(),
            _ => cross::find_aarch64_toolchain(),
        };
        match found {
            Ok(tc) => toolchains.push((p, tc)),
            Err(why) if explicit(p) => {
                return Err(format!("{p}: its cross toolchain is missing: {why}"))
            }
            Err(why) => {
                let hint = match p {
                    Platform::Win64 => cross::INSTALL_HINT,
                    _ => "apt-get install crossbuild-essential-arm64 qemu-user adds it",
                };
                eprintln!(
                    "fmu-build: note: {p} left out: its cross toolchain is missing: {why}; {hint}.\n\
                     fmu-build: (--platforms without {p} silences this)"
                );
                jobs.retain(|j| j.platform != p);
            }
        }
    }
    if jobs.is_empty() {
        return Ok(CrossBinaries::new());
    }
    let start = std::time::Instant::now();
    cross::build_many(&toolchains, &jobs, root, &cross::cross_target_dir(target))?;
    let names: Vec<String> = toolchains.iter().map(|(p, _)| p.to_string()).collect();
    eprintln!(
        "fmu-build: {} built in {:.0} s",
        names.join(" and "),
        start.elapsed().as_secs_f64()
    );
    Ok(jobs
        .into_iter()
        .map(|j| ((j.platform, j.face), j.dest))
        .collect())
}

/// The FMI 3.0 FMUs of the machines and components in `<target>/fmu3` (or
/// `--out`/fmu3): the native `r2r-fmi3` library (`--lib linux64=PATH` names
/// it when only FMI 3.0 is packed), and win64's cross-built one where the
/// FMI 2.0 FMUs get win64 too (`--platforms`, or the toolchain found).
fn pack_fmi3(
    args: &Args,
    root: &Path,
    target: &Path,
    sources: &[MachineSource],
    cross: &CrossBinaries,
) -> Result<Vec<PathBuf>, Vec<String>> {
    let host = Platform::Linux64;
    if Platform::host() != Some(host) {
        return Err(vec![
            "--fmi 3: FMI 3.0 FMUs are built on x86-64 Linux only for now".into(),
        ]);
    }
    let wanted = args
        .platforms
        .clone()
        .unwrap_or_else(|| Platform::ALL.to_vec());
    let mut binaries = Vec::new();
    if wanted.contains(&host) {
        let lib = match (args.fmi.as_slice(), args.libs.get(&host)) {
            // `--lib` names the FMI 2.0 library when both are packed.
            ([3], Some(lib)) => lib.clone(),
            _ => {
                if args.build {
                    build_library(root, "r2r-fmi3").map_err(|e| vec![e])?;
                }
                target.join("release").join(host.cargo_library_name3())
            }
        };
        binaries.push((host, lib));
    }
    for p in [Platform::Win64, Platform::Aarch64Linux] {
        if let Some(dest) = cross.get(&(p, Face::Fmi3)) {
            binaries.push((p, dest.clone()));
        }
    }
    if binaries.is_empty() {
        return Err(vec!["--fmi 3: no platform left to pack".into()]);
    }
    let out = match &args.out {
        Some(dir) if args.fmi.len() > 1 => dir.join("fmu3"),
        Some(dir) => dir.clone(),
        None => target.join("fmu3"),
    };
    let mut written = Vec::new();
    let mut errors = Vec::new();
    for s in sources {
        match write_fmu3(s, &binaries, &out) {
            Ok(p) => written.push(p),
            Err(e) => errors.push(e.to_string()),
        }
    }
    // The components as for FMI 2.0: every machine's controllers, one drive.
    for (i, s) in sources.iter().enumerate() {
        for kind in ComponentKind::ALL {
            if kind.per_machine() || i == 0 {
                match write_component_fmu3(s, kind, &binaries, &out) {
                    Ok(p) => written.push(p),
                    Err(e) => errors.push(e.to_string()),
                }
            }
        }
    }
    if errors.is_empty() {
        Ok(written)
    } else {
        Err(errors)
    }
}

fn run(args: Args) -> Result<Vec<PathBuf>, Vec<String>> {
    let root = workspace_root();
    let machines: Vec<PathBuf> = if args.machines.is_empty() {
        // The core's list, so a preset added there gets its FMU here.
        r2r_core::machine::PRESETS
            .iter()
            .map(|(name, _)| root.join("modelDescription").join(format!("{name}.toml")))
            .collect()
    } else {
        args.machines.clone()
    };

    // Validate every machine first and report every problem at once.
    let mut sources: Vec<MachineSource> = Vec::new();
    let mut errors: Vec<String> = Vec::new();
    for path in &machines {
        match load_machine(path) {
            Ok(s) => sources.push(s),
            Err(e) => errors.push(e.to_string()),
        }
    }
    let mut by_name: BTreeMap<String, &Path> = BTreeMap::new();
    for s in &sources {
        if let Some(other) = by_name.insert(s.machine.name.clone(), &s.path) {
            errors.push(format!(
                "{} and {}: both describe machine '{}' and would write the same {}.fmu",
                other.display(),
                s.path.display(),
                s.machine.name,
                s.machine.model_identifier()
            ));
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }

    let target = target_dir(&root);
    let cross = cross_binaries(&args, &root, &target).map_err(|e| vec![e])?;
    let mut written = Vec::new();
    if args.fmi.contains(&3) {
        written.extend(pack_fmi3(&args, &root, &target, &sources, &cross)?);
    }
    if !args.fmi.contains(&2) {
        return Ok(written);
    }
    let binaries = platform_binaries(&args, &root, &target, &cross).map_err(|e| vec![e])?;
    let out = args.out.clone().unwrap_or_else(|| target.join("fmu"));
    let names: Vec<&str> = binaries.iter().map(|(p, _)| p.fmi_name()).collect();
    eprintln!("fmu-build: binaries for {}", names.join(", "));

    for s in &sources {
        match write_fmu(s, &binaries, &out) {
            Ok(p) => written.push(p),
            Err(e @ BuildError::Library { .. }) if !args.build => {
                errors.push(format!("{e} (build it first, or drop --no-build)"))
            }
            Err(e) => errors.push(e.to_string()),
        }
    }
    // The controllers of every machine, and one drive (its variables do
    // not depend on the machine).
    for (i, s) in sources.iter().enumerate() {
        for kind in ComponentKind::ALL {
            if kind.per_machine() || i == 0 {
                match write_component_fmu(s, kind, &binaries, &out) {
                    Ok(p) => written.push(p),
                    Err(e) => errors.push(e.to_string()),
                }
            }
        }
    }
    if errors.is_empty() {
        Ok(written)
    } else {
        Err(errors)
    }
}

fn main() -> ExitCode {
    let args = match parse_args(std::env::args().skip(1)) {
        Ok(a) => a,
        Err(msg) => {
            if !msg.is_empty() {
                eprintln!("fmu-build: {msg}");
            }
            eprintln!("{USAGE}");
            return if msg.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(2)
            };
        }
    };
    match run(args) {
        Ok(written) => {
            for p in written {
                println!("{}", p.display());
            }
            ExitCode::SUCCESS
        }
        Err(errors) => {
            for e in errors {
                eprintln!("fmu-build: error: {}", e.trim_end());
            }
            ExitCode::FAILURE
        }
    }
}

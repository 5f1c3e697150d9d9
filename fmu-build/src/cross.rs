//! Building the win64 DLL on Linux: Debian's `rustc-web`/`cargo-web` with
//! their exactly matching standard-library source build std for
//! `x86_64-pc-windows-gnu` (`-Zbuild-std`; rustup's toolchain here has no
//! `rust-src` and cannot download another target), and mingw-w64 links.
//! `scripts/setup.sh` (`ensure_windows_toolchain`) installs all of it.
//!
//! The default rustup toolchain is never touched: the Debian pair is called
//! by full path, with its own target directory (a std built by one compiler
//! is no use to another).

use crate::Platform;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// How to install what is missing, said with every "missing" message.
pub const INSTALL_HINT: &str =
    "install it with `bash -c '. scripts/setup.sh && ensure_windows_toolchain'` \
     (apt: rustc-web cargo-web rust-web-src libstd-rust-web-dev gcc-mingw-w64-x86-64)";

const LINKER: &str = "x86_64-w64-mingw32-gcc";

/// The tools of a working win64 cross build.
#[derive(Debug, Clone)]
pub struct CrossToolchain {
    pub cargo: PathBuf,
    pub rustc: PathBuf,
    /// `-I<clang resource dir>/include` for bindgen (fmi-sys): with the mingw
    /// headers clang otherwise misses its own `mm_malloc.h`.
    pub bindgen_args: Option<String>,
}

fn env_path(var: &str, default: &str) -> PathBuf {
    std::env::var_os(var)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(default))
}

fn runs(program: &Path, arg: &str) -> Option<String> {
    let out = Command::new(program).arg(arg).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The include folder of the clang resource directory that bindgen's libclang
/// uses: `clang -print-resource-dir` when clang is installed, else the
/// newest `/usr/lib/llvm-*/lib/clang/*/include` (libclang-common-*-dev).
fn clang_resource_include() -> Option<PathBuf> {
    if let Some(dir) = runs(Path::new("clang"), "-print-resource-dir") {
        let inc = Path::new(&dir).join("include");
        if inc.join("mm_malloc.h").exists() {
            return Some(inc);
        }
    }
    let mut found: Vec<PathBuf> = fs::read_dir("/usr/lib")
        .ok()?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("llvm-"))
        })
        .filter_map(|llvm| fs::read_dir(llvm.join("lib/clang")).ok())
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path().join("include")))
        .filter(|inc| inc.join("mm_malloc.h").exists())
        .collect();
    // Version folders sort as numbers would only by luck; compare numerically.
    found.sort_by_key(|p| {
        p.iter()
            .map(|c| {
                c.to_string_lossy()
                    .trim_start_matches("llvm-")
                    .split('.')
                    .map(|n| n.parse::<u32>().unwrap_or(0))
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    });
    found.pop()
}

/// Debian's cargo and rustc with their standard library's source (every
/// cross build's), or what is missing.
fn find_rust_toolchain() -> Result<CrossToolchain, String> {
    let cargo = env_path("R2R_CROSS_CARGO", "/usr/bin/cargo");
    let rustc = env_path("R2R_CROSS_RUSTC", "/usr/bin/rustc");
    if runs(&cargo, "--version").is_none() {
        return Err(format!("{} (cargo-web) does not run", cargo.display()));
    }
    let sysroot = runs(&rustc, "--print=sysroot")
        .ok_or_else(|| format!("{} (rustc-web) does not run", rustc.display()))?;
    let std_src = Path::new(&sysroot).join("lib/rustlib/src/rust/library/std");
    if !std_src.is_dir() {
        return Err(format!(
            "the standard-library source of {} is missing ({}; rust-web-src)",
            rustc.display(),
            std_src.display()
        ));
    }
    Ok(CrossToolchain {
        cargo,
        rustc,
        bindgen_args: None,
    })
}

/// Finds the win64 cross toolchain, or says what is missing. `R2R_CROSS_CARGO`
/// and `R2R_CROSS_RUSTC` override `/usr/bin/cargo` and `/usr/bin/rustc`.
pub fn find_windows_toolchain() -> Result<CrossToolchain, String> {
    let CrossToolchain { cargo, rustc, .. } = find_rust_toolchain()?;
    if runs(Path::new(LINKER), "--version").is_none() {
        return Err(format!(
            "the linker {LINKER} is missing (gcc-mingw-w64-x86-64)"
        ));
    }
    let var = "BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu";
    let bindgen_args = match std::env::var(var) {
        Ok(v) => Some(v),
        Err(_) => Some(format!(
            "-I{}",
            clang_resource_include()
                .ok_or("clang's resource headers (mm_malloc.h) are missing (libclang-dev)")?
                .display()
        )),
    };
    Ok(CrossToolchain {
        cargo,
        rustc,
        bindgen_args,
    })
}

/// The linker of the aarch64-linux cross build (crossbuild-essential-arm64).
const AARCH64_LINKER: &str = "aarch64-linux-gnu-gcc";

/// Finds the aarch64-linux cross toolchain (the FMI 3.0 FMUs' third
/// binary): the same Debian rustc-web and std source as win64's, with
/// Debian's aarch64 gcc and its sysroot for bindgen; or says what is missing.
pub fn find_aarch64_toolchain() -> Result<CrossToolchain, String> {
    let mut tc = find_rust_toolchain()?;
    if runs(Path::new(AARCH64_LINKER), "--version").is_none() {
        return Err(format!(
            "the linker {AARCH64_LINKER} is missing (apt: crossbuild-essential-arm64)"
        ));
    }
    let var = "BINDGEN_EXTRA_CLANG_ARGS_aarch64_unknown_linux_gnu";
    tc.bindgen_args = Some(match std::env::var(var) {
        Ok(v) => v,
        Err(_) => format!(
            "--sysroot=/usr/aarch64-linux-gnu -I{}",
            clang_resource_include()
                .ok_or("clang's resource headers are missing (libclang-dev)")?
                .display()
        ),
    });
    Ok(tc)
}

/// Where the cross build keeps its output: `R2R_CROSS_TARGET_DIR`, else
/// `<target>/cross`. The std build takes minutes, so scripts/setup.sh points
/// it at a cache outside the clone (see docs/platforms.md).
pub fn cross_target_dir(target: &Path) -> PathBuf {
    std::env::var_os("R2R_CROSS_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| target.join("cross"))
}

/// Which FMI face's cdylib a cross build makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Face {
    Fmi2,
    Fmi3,
}

impl Face {
    fn crate_name(self) -> &'static str {
        match self {
            Face::Fmi2 => "r2r-fmi2",
            Face::Fmi3 => "r2r-fmi3",
        }
    }

    fn library_name(self, platform: Platform) -> &'static str {
        match self {
            Face::Fmi2 => platform.cargo_library_name(),
            Face::Fmi3 => platform.cargo_library_name3(),
        }
    }
}

/// One cross-built library: `face`'s cdylib for `platform`, copied to `dest`.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    pub platform: Platform,
    pub face: Face,
    pub dest: PathBuf,
}

/// Builds every job in one cargo run, a `--target` per platform (each with
/// its toolchain's linker and bindgen arguments; one cargo and rustc, the
/// first's), and copies each library to its `dest`. One run, not one per
/// platform: each target's std build is mostly one long serial compile of
/// `core`, which cargo then overlaps with the other target's, and the host's
/// build scripts and proc macros are built once. Every package asked for is
/// built for every target (the FMI 2.0 cdylib for aarch64-linux too: one
/// link more, its rlib is built for the FMI 3.0 one anyway).
pub fn build_many(
    toolchains: &[(Platform, CrossToolchain)],
    jobs: &[Job],
    root: &Path,
    cross_dir: &Path,
) -> Result<(), String> {
    let Some((_, tc)) = toolchains.first() else {
        return Ok(());
    };
    fs::create_dir_all(cross_dir).map_err(|e| format!("{}: {e}", cross_dir.display()))?;
    let lock_path = cross_dir.join(".fmu-build.lock");
    let lock = fs::File::create(&lock_path).map_err(|e| format!("{}: {e}", lock_path.display()))?;
    lock.lock()
        .map_err(|e| format!("cannot lock {}: {e}", lock_path.display()))?;

    let mut cmd = Command::new(&tc.cargo);
    cmd.args(["build", "--release", "--lib"]);
    let mut crates: Vec<&str> = jobs.iter().map(|j| j.face.crate_name()).collect();
    crates.sort_unstable();
    crates.dedup();
    for c in &crates {
        cmd.args(["-p", c]);
    }
    let mut triples = Vec::new();
    for (platform, tc) in toolchains {
        let triple = platform.target_triple();
        triples.push(triple);
        cmd.args(["--target", triple]);
        // win64 links through the export filter; aarch64 Linux with its gcc
        // (the crate's build script keeps the dependencies' symbols out).
        let (linker, new_script) = match platform {
            Platform::Win64 => install_linker_script(cross_dir)?,
            _ => (PathBuf::from(AARCH64_LINKER), false),
        };
        for face in [Face::Fmi2, Face::Fmi3] {
            if crates.contains(&face.crate_name()) {
                forget_other_clones_library(
                    cross_dir,
                    triple,
                    face.library_name(*platform),
                    root,
                    new_script,
                )?;
            }
        }
        let upper = triple.to_uppercase().replace('-', "_");
        cmd.env(format!("CARGO_TARGET_{upper}_LINKER"), &linker);
        if let Some(args) = &tc.bindgen_args {
            cmd.env(
                format!("BINDGEN_EXTRA_CLANG_ARGS_{}", triple.replace('-', "_")),
                args,
            );
        }
    }
    eprintln!(
        "fmu-build: {} build --release --lib -p {} --target {} -Zbuild-std (into {})",
        tc.cargo.display(),
        crates.join(" -p "),
        triples.join(" --target "),
        cross_dir.display()
    );
    cmd.args(["-Zbuild-std=std,panic_unwind", "--target-dir"])
        .arg(cross_dir)
        .current_dir(root)
        // -Z flags on a stable compiler; the std source matches it exactly.
        .env("RUSTC_BOOTSTRAP", "1")
        .env("RUSTC", &tc.rustc)
        // mingw's gcc behind a filter of rustc's export list (the script says why).
        .env("R2R_MINGW_GCC", LINKER)
        // Inherited from `cargo run`: they name rustup's tools, not Debian's.
        .env_remove("CARGO_TARGET_DIR")
        .env_remove("RUSTC_WRAPPER")
        .env_remove("RUSTDOC");
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", tc.cargo.display()))?;
    if !status.success() {
        let names: Vec<String> = toolchains.iter().map(|(p, _)| p.to_string()).collect();
        return Err(format!(
            "the {} cross build failed ({status})",
            names.join(" and ")
        ));
    }
    for job in jobs {
        let built = cross_dir
            .join(job.platform.target_triple())
            .join("release")
            .join(job.face.library_name(job.platform));
        if let Some(parent) = job.dest.parent() {
            fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        fs::copy(&built, &job.dest).map_err(|e| {
            format!(
                "cannot copy {} to {}: {e}",
                built.display(),
                job.dest.display()
            )
        })?;
    }
    Ok(())
}

/// A cdylib's file name carries no hash, so clones sharing the target
/// directory write the same `r2r_fmi2.dll`, while cargo keeps each clone's
/// fingerprint apart (they hash the package's path): after another clone's
/// build cargo would take the other DLL for ours. Removing it when the last
/// build came from another clone makes cargo rebuild r2r-web alone (std and
/// the dependencies stay cached); so does a changed linker script, whose text
/// cargo does not fingerprint. Called with the lock held.
fn forget_other_clones_library(
    cross_dir: &Path,
    triple: &str,
    library: &str,
    root: &Path,
    relink: bool,
) -> Result<(), String> {
    let stamp = cross_dir.join(format!(".{triple}.{library}.built-from"));
    let ours = root.to_string_lossy().into_owned();
    let last = fs::read_to_string(&stamp).unwrap_or_default();
    if last != ours || relink {
        let release = cross_dir.join(triple).join("release");
        for f in [release.join(library), release.join("deps").join(library)] {
            match fs::remove_file(&f) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(format!("cannot remove {}: {e}", f.display())),
            }
        }
        fs::write(&stamp, &ours).map_err(|e| format!("{}: {e}", stamp.display()))?;
    }
    Ok(())
}

/// The linker script, copied into the cross target directory: cargo's
/// fingerprints include the linker's path, so a path inside the clone would
/// make every fresh clone rebuild std and every dependency. Called with the
/// lock held; rewritten only when its text changed (then it says so).
fn install_linker_script(cross_dir: &Path) -> Result<(PathBuf, bool), String> {
    const SCRIPT: &str = include_str!("../link-win64.sh");
    let path = cross_dir.join("link-win64.sh");
    let changed = fs::read_to_string(&path).ok().as_deref() != Some(SCRIPT);
    if changed {
        let partial = cross_dir.join(".link-win64.sh.partial");
        fs::write(&partial, SCRIPT).map_err(|e| format!("{}: {e}", partial.display()))?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            fs::set_permissions(&partial, fs::Permissions::from_mode(0o755))
                .map_err(|e| format!("{}: {e}", partial.display()))?;
        }
        fs::rename(&partial, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok((path, changed))
}

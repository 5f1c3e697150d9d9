//! The FMI 3.0 FMUs on their three platforms (docs/platforms.md): each FMU
//! in `target/fmu3` carries `x86_64-linux`, `x86_64-windows` and
//! `aarch64-linux` binaries; every binary exports the same FMI 3.0 functions
//! and nothing else, and is stripped; the C importer `tests/c/smoke3.c`,
//! compiled with each target's C compiler, runs each binary (natively, under
//! Wine, under qemu-user) through Co-Simulation, Configuration Mode, the
//! arrays, a serialized FMU state and Model Exchange, and the three runs
//! print the same bits.
//!
//! Prerequisites (./scripts/test.sh provides them): the FMUs packed with
//! `cargo run --release -p fmu-build -- --platforms linux64,win64,aarch64-linux`,
//! gcc, mingw-w64 and Wine (`ensure_windows_toolchain` in scripts/setup.sh),
//! aarch64-linux-gnu-gcc and qemu-aarch64 (`ensure_aarch64_toolchain`).
//! `R2R_SKIP_WIN64=1` / `R2R_SKIP_AARCH64=1` leave a platform out on a
//! machine without its tools.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use crate::platform_support;
use platform_support::{
    fmi_headers, have, pe_exports, root, run, skip, stdout_of, tmp_root, unpack, wine, wine_path,
    wine_prefix, MINGW_GCC,
};

const AARCH64_GCC: &str = "aarch64-linux-gnu-gcc";
const AARCH64_SYSROOT: &str = "/usr/aarch64-linux-gnu";

/// A thesis machine and a real line (geometry, a dancer, load cells).
const PRESETS: [&str; 2] = ["one_span", "dancer_line"];

#[derive(Clone, Copy, PartialEq, Debug)]
enum Platform {
    X86_64Linux,
    X86_64Windows,
    Aarch64Linux,
}

impl Platform {
    fn dir(self) -> &'static str {
        match self {
            Self::X86_64Linux => "x86_64-linux",
            Self::X86_64Windows => "x86_64-windows",
            Self::Aarch64Linux => "aarch64-linux",
        }
    }

    fn library(self, name: &str) -> String {
        match self {
            Self::X86_64Windows => format!("r2r_{name}.dll"),
            _ => format!("r2r_{name}.so"),
        }
    }
}

/// The platforms checked here: all three, less those skipped by name; the
/// tools of each checked platform must be present.
fn platforms() -> &'static [Platform] {
    static CHECKED: OnceLock<Vec<Platform>> = OnceLock::new();
    CHECKED.get_or_init(|| {
        let mut out = vec![Platform::X86_64Linux];
        for (p, var, tools, how) in [
            (
                Platform::X86_64Windows,
                "R2R_SKIP_WIN64",
                &[MINGW_GCC, "x86_64-w64-mingw32-objdump", "wine"][..],
                "ensure_windows_toolchain",
            ),
            (
                Platform::Aarch64Linux,
                "R2R_SKIP_AARCH64",
                &[AARCH64_GCC, "aarch64-linux-gnu-nm", "qemu-aarch64"][..],
                "ensure_aarch64_toolchain",
            ),
        ] {
            if skip(var) {
                eprintln!("{var} is set: {} not checked", p.dir());
                continue;
            }
            for tool in tools {
                assert!(
                    have(tool),
                    "{tool} is missing: install it with `bash -c '. scripts/setup.sh && {how}'` \
                     (or set {var}=1 to leave {} out)",
                    p.dir()
                );
            }
            out.push(p);
        }
        out
    })
}

fn fmu3_path(name: &str) -> PathBuf {
    let p = root().join(format!("target/fmu3/r2r_{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: pack the FMI 3.0 FMUs first with `cargo run --release -p fmu-build -- \
         --platforms linux64,win64,aarch64-linux` (./scripts/test.sh runs it before cargo test)",
        p.display()
    );
    p
}

/// The names a binary exports (its dynamic symbol table or its PE export
/// table), read with the target's own binutils.
fn exports(p: Platform, lib: &Path) -> BTreeSet<String> {
    match p {
        Platform::X86_64Windows => {
            let header = stdout_of(
                Command::new("x86_64-w64-mingw32-objdump")
                    .arg("-p")
                    .arg(lib),
            );
            pe_exports(&header, lib)
        }
        _ => {
            let nm = if p == Platform::Aarch64Linux {
                "aarch64-linux-gnu-nm"
            } else {
                "nm"
            };
            let defined = stdout_of(Command::new(nm).args(["-D", "--defined-only"]).arg(lib));
            // nm of a stripped library still lists its dynamic symbols; and
            // without -D it must list none.
            let symtab = Command::new(nm).arg(lib).output().expect("nm");
            assert!(
                symtab.stdout.is_empty()
                    && String::from_utf8_lossy(&symtab.stderr).contains("no symbols"),
                "{}: not stripped (nm lists a symbol table)",
                lib.display()
            );
            defined
                .lines()
                .filter_map(|l| l.split_whitespace().last())
                .map(String::from)
                .collect()
        }
    }
}

/// The ELF machine of a Linux binary (e_machine: 62 x86-64, 183 AArch64).
fn elf_machine(lib: &Path) -> u16 {
    let bytes = std::fs::read(lib).expect("read library");
    assert_eq!(&bytes[..4], b"\x7fELF", "{}: not ELF", lib.display());
    u16::from_le_bytes([bytes[18], bytes[19]])
}

#[test]
fn every_fmu3_carries_three_platforms_exporting_only_fmi3() {
    let checked = platforms();
    let entries = std::fs::read_dir(root().join("target/fmu3")).expect("target/fmu3");
    let mut fmus: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    // Measured: 19 (6 machines with their two controllers, and the drive).
    assert!(fmus.len() >= 19, "{fmus:?}");
    for fmu in &fmus {
        let name = fmu
            .file_stem()
            .and_then(|s| s.to_str())
            .and_then(|s| s.strip_prefix("r2r_"))
            .expect("r2r_<name>.fmu");
        let dir = tempfile::tempdir().expect("tempdir");
        unpack(fmu, dir.path());
        let bin = dir.path().join("binaries");
        let mut reference: Option<BTreeSet<String>> = None;
        for &p in checked {
            let lib = bin.join(p.dir()).join(p.library(name));
            assert!(
                lib.exists(),
                "{} has no {}: fmu-build left {} out (see its message)",
                fmu.display(),
                lib.strip_prefix(dir.path()).unwrap_or(&lib).display(),
                p.dir()
            );
            match p {
                Platform::X86_64Linux => assert_eq!(elf_machine(&lib), 62),
                Platform::Aarch64Linux => assert_eq!(elf_machine(&lib), 183),
                Platform::X86_64Windows => {}
            }
            let names = exports(p, &lib);
            assert!(
                names.len() >= 40 && names.iter().all(|n| n.starts_with("fmi3")),
                "{}: exports {names:?}",
                lib.display()
            );
            match &reference {
                None => reference = Some(names),
                Some(r) => assert_eq!(&names, r, "{}: exports differ", lib.display()),
            }
        }
    }
}

/// The C importer built for each checked platform, once per test run.
fn drivers() -> &'static Vec<(Platform, PathBuf)> {
    static DRIVERS: OnceLock<Vec<(Platform, PathBuf)>> = OnceLock::new();
    DRIVERS.get_or_init(|| {
        let dir = tmp_root().join("smoke3");
        std::fs::create_dir_all(&dir).expect("driver dir");
        let src = root().join("tests/c/smoke3.c");
        let headers = fmi_headers("fmi-standard3");
        let flags = ["-std=c99", "-O1", "-Wall", "-Werror"];
        platforms()
            .iter()
            .map(|&p| {
                let (cc, exe, extra): (&str, PathBuf, &[&str]) = match p {
                    Platform::X86_64Linux => ("gcc", dir.join("smoke3"), &["-ldl"]),
                    Platform::Aarch64Linux => (AARCH64_GCC, dir.join("smoke3-aarch64"), &["-ldl"]),
                    // -static: the driver carries its own mingw runtime.
                    Platform::X86_64Windows => (MINGW_GCC, dir.join("smoke3.exe"), &["-static"]),
                };
                run(Command::new(cc)
                    .args(flags)
                    .arg("-o")
                    .arg(&exe)
                    .arg(&src)
                    .arg("-I")
                    .arg(&headers)
                    .args(extra));
                (p, exe)
            })
            .collect()
    })
}

/// smoke3's output for the unpacked FMU in `dir` on platform `p`.
fn smoke3(p: Platform, exe: &Path, dir: &Path, name: &str) -> String {
    let lib = dir.join("binaries").join(p.dir()).join(p.library(name));
    match p {
        Platform::X86_64Linux => stdout_of(Command::new(exe).arg(dir).arg(&lib)),
        Platform::Aarch64Linux => stdout_of(
            Command::new("qemu-aarch64")
                .args(["-L", AARCH64_SYSROOT])
                .arg(exe)
                .arg(dir)
                .arg(&lib),
        ),
        Platform::X86_64Windows => {
            let out = run(wine(&wine_prefix())
                .arg(wine_path(exe))
                .arg(wine_path(dir))
                .arg(wine_path(&lib)));
            String::from_utf8_lossy(&out.stdout).replace('\r', "")
        }
    }
}

#[test]
fn smoke3_gives_the_same_bits_on_every_platform() {
    for name in PRESETS {
        let dir = tempfile::tempdir().expect("tempdir");
        unpack(&fmu3_path(name), dir.path());
        let mut outputs: Vec<(Platform, String)> = Vec::new();
        for (p, exe) in drivers() {
            outputs.push((*p, smoke3(*p, exe, dir.path(), name)));
        }
        let (_, native) = &outputs[0];
        // Every value smoke3 read, as 16 hex digits of its bits (measured:
        // 39 on one_span).
        let values = native
            .split_whitespace()
            .filter(|w| w.len() == 16 && w.chars().all(|c| c.is_ascii_hexdigit()))
            .count();
        eprintln!("{name}: {values} values");
        assert!(values > 20, "{name}: {native}");
        for (p, out) in &outputs[1..] {
            if out != native {
                let first = native
                    .lines()
                    .zip(out.lines())
                    .find(|(a, b)| a != b)
                    .map(|(a, b)| format!("x86_64-linux: {a}\n{}: {b}", p.dir()));
                panic!(
                    "{name}: {} differs from x86_64-linux ({} vs {} lines)\n{}",
                    p.dir(),
                    out.lines().count(),
                    native.lines().count(),
                    first.unwrap_or_default()
                );
            }
        }
        eprintln!(
            "{name}: {:?} give the same {values} values",
            outputs.iter().map(|(p, _)| p.dir()).collect::<Vec<_>>()
        );
    }
}

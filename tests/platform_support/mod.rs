//! What the platform tests (tests/fmu_platforms.rs for FMI 2.0,
//! tests/fmi3_platforms.rs for FMI 3.0) share: running tools, unpacking an
//! FMU, and the tests' own Wine prefix.
#![allow(dead_code)] // each test binary uses its own part

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn tmp_root() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
}

/// Whether the environment variable `var` asks to skip a platform
/// (set, not empty, not "0").
pub fn skip(var: &str) -> bool {
    std::env::var_os(var).is_some_and(|v| v != "0" && !v.is_empty())
}

/// Runs `cmd`, which must succeed.
pub fn run(cmd: &mut Command) -> Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {:?}: {e}", cmd.get_program()));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

pub fn stdout_of(cmd: &mut Command) -> String {
    String::from_utf8_lossy(&run(cmd).stdout).into_owned()
}

pub fn have(program: &str) -> bool {
    Command::new(program)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Unpacks `fmu` into `dir`.
pub fn unpack(fmu: &Path, dir: &Path) {
    let file = std::fs::File::open(fmu).expect("open FMU");
    zip::ZipArchive::new(file)
        .expect("FMU is a zip")
        .extract(dir)
        .expect("unpack FMU");
}

/// The directory of the FMI headers `fmi-standard2` or `fmi-standard3`
/// shipped with the fmi-sys crate.
pub fn fmi_headers(standard: &str) -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let text = stdout_of(
        Command::new(cargo)
            .args(["metadata", "--format-version", "1"])
            .current_dir(root()),
    );
    text.split("\"manifest_path\":\"")
        .skip(1)
        .filter_map(|part| part.split('"').next())
        .filter(|p| p.contains("/fmi-sys-"))
        .filter_map(|p| Path::new(p).parent())
        .map(|d| d.join(standard).join("headers"))
        .find(|d| d.is_dir())
        .unwrap_or_else(|| panic!("the {standard} headers of fmi-sys"))
}

/// The names in a Windows DLL's export table (mingw's `objdump -p`: the
/// lines "\t[   3] fmi2DoStep" after its heading).
pub fn pe_exports(objdump_output: &str, dll: &Path) -> BTreeSet<String> {
    objdump_output
        .split("[Ordinal/Name Pointer] Table")
        .nth(1)
        .unwrap_or_else(|| panic!("{}: no export table", dll.display()))
        .lines()
        .map(str::trim)
        .take_while(|l| l.is_empty() || l.starts_with('['))
        .filter_map(|l| l.split(']').nth(1))
        .map(|n| n.trim().to_string())
        .filter(|n| !n.is_empty())
        .collect()
}

/// What Wine calls a Linux path: its drive Z: is the root.
pub fn wine_path(p: &Path) -> String {
    format!("Z:{}", p.display()).replace('/', "\\")
}

pub fn wine(prefix: &Path) -> Command {
    let mut cmd = Command::new("wine");
    cmd.env("WINEPREFIX", prefix)
        .env("WINEARCH", "win64")
        .env("WINEDEBUG", "-all")
        // No Mono or Gecko installer dialogs; no display needed.
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .env_remove("DISPLAY");
    cmd
}

/// The tests' Wine prefix: created once (wineboot), then the ProcessPrng shim
/// goes into its system32, where Windows 10 has bcryptprimitives.dll (Rust's
/// std calls ProcessPrng, which this Wine lacks: tests/c/wine_process_prng.c).
/// Once per test process: the FMI 2.0 and FMI 3.0 platform tests run side by
/// side in one binary, and a shim rewritten while the other's Wine loads an
/// FMU made its LoadLibrary fail (error 126, seen once in a fresh clone).
pub fn wine_prefix() -> PathBuf {
    static PREFIX: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PREFIX.get_or_init(make_wine_prefix).clone()
}

fn make_wine_prefix() -> PathBuf {
    let prefix = tmp_root().join("wine-prefix");
    let system32 = prefix.join("drive_c/windows/system32");
    if !system32.join("kernel32.dll").exists() {
        let start = std::time::Instant::now();
        run(wine(&prefix).args(["wineboot", "--init"]));
        run(Command::new("wineserver")
            .arg("-w")
            .env("WINEPREFIX", &prefix));
        eprintln!(
            "Wine prefix {} created in {:.0} s",
            prefix.display(),
            start.elapsed().as_secs_f64()
        );
    }
    run(Command::new(MINGW_GCC)
        .args(["-O2", "-Wall", "-Werror", "-shared", "-s", "-o"])
        .arg(system32.join("bcryptprimitives.dll"))
        .arg(root().join("tests/c/wine_process_prng.c"))
        .arg("-ladvapi32"));
    prefix
}

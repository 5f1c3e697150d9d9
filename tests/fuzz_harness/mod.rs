//! The fuzz harness, in one place for the libFuzzer targets in `fuzz/` and
//! their replay on stable (`tests/fuzz_replay.rs`). Every target drives the
//! FMU through its C ABI only (the `r2r_fmi2::fmi2Xxx` exports, with
//! the fmi2 C types, as an importer would); the machine-description target
//! also calls `Machine::from_toml`. Nothing here reads the instance or the
//! variable table, so a restructuring of `src/fmi2` cannot break it.
//! docs/fuzzing.md says what each target checks and what it found.
#![allow(dead_code)]

pub mod calls;
pub mod calls3;
pub mod machine_text;
pub mod state_bytes;

use fmi_sys::fmi2::*;
use r2r_core::Machine;
use r2r_fmi2 as fmi;
use std::ffi::{c_char, CString};
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::OnceLock;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

/// The three thesis machines (MODEL.md §9), as FMU.md names them.
pub const PRESETS: [&str; 3] = ["one_span", "two_span", "uflex"];

/// The importer's logger given to every instance (tests/c/fuzz_logger.c,
/// linked by the fuzz crate, loaded by the replay test); None logs nothing.
static LOGGER: OnceLock<fmi2CallbackLogger> = OnceLock::new();

pub fn install_logger(logger: fmi2CallbackLogger) {
    let _ = LOGGER.set(logger);
}

pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: LOGGER.get().copied().flatten(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    }
}

/// What an importer has of an unpacked FMU: the GUID of its
/// modelDescription.xml and the URI of its resources folder.
pub struct FmuFiles {
    pub name: String,
    pub guid: CString,
    pub uri: CString,
}

/// Where the harness writes resources folders (one per machine text,
/// reused across runs, so repeated runs do not fill the temp dir).
fn scratch() -> PathBuf {
    std::env::temp_dir().join("r2r-web-fuzz")
}

/// A resources folder holding `toml`, like the one of an unpacked FMU.
pub fn resources(toml: &str, tag: &str) -> PathBuf {
    let dir = scratch().join(tag);
    let file = dir.join("machine.toml");
    if std::fs::read_to_string(&file).ok().as_deref() != Some(toml) {
        std::fs::create_dir_all(&dir).expect("create the fuzz resources folder");
        // Written aside and renamed: parallel fuzz jobs may share the folder.
        let tmp = dir.join(format!("machine.{}.part", std::process::id()));
        std::fs::write(&tmp, toml).expect("write the machine description");
        std::fs::rename(&tmp, &file).expect("rename the machine description");
    }
    dir
}

pub fn file_uri(dir: &Path) -> CString {
    let uri = format!("file://{}", dir.display()).replace(' ', "%20");
    CString::new(uri).expect("no NUL in a temp path")
}

/// The FMU of one machine: its GUID is the one fmu-build writes into
/// modelDescription.xml (`interface::fmu_guid`).
pub fn fmu_files(machine: &Machine, tag: &str) -> FmuFiles {
    let dir = resources(&machine.to_toml(), tag);
    FmuFiles {
        name: machine.name.clone(),
        guid: CString::new(r2r_interface::fmu_guid(machine)).expect("GUID text"),
        uri: file_uri(&dir),
    }
}

/// The presets' FMUs, in [`PRESETS`] order.
pub fn presets() -> &'static [FmuFiles] {
    static FILES: OnceLock<Vec<FmuFiles>> = OnceLock::new();
    FILES.get_or_init(|| {
        PRESETS
            .iter()
            .map(|name| {
                let m = Machine::preset(name).expect("a preset parses");
                fmu_files(&m, &format!("preset-{name}"))
            })
            .collect()
    })
}

/// fmi2Instantiate as an importer calls it (Co-Simulation, logging on).
pub fn instantiate(files: &FmuFiles) -> fmi2Component {
    let cb = callbacks();
    // SAFETY: every pointer lives across the call.
    unsafe {
        fmi::fmi2Instantiate(
            c"fuzz".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            files.guid.as_ptr(),
            files.uri.as_ptr(),
            &cb,
            0,
            1,
        )
    }
}

/// Instantiates, sets up (tolerance 1e-6 from t = 0), initializes: a
/// component in Step Complete, or None with the failing step.
pub fn initialized(files: &FmuFiles) -> Result<fmi2Component, String> {
    let c = instantiate(files);
    if c.is_null() {
        return Err("fmi2Instantiate returned NULL".into());
    }
    // SAFETY: c is live.
    let steps = unsafe {
        [
            (
                "fmi2SetupExperiment",
                fmi::fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                fmi::fmi2EnterInitializationMode(c),
            ),
            (
                "fmi2ExitInitializationMode",
                fmi::fmi2ExitInitializationMode(c),
            ),
        ]
    };
    for (name, s) in steps {
        if s != OK {
            // SAFETY: c is live and freed once.
            unsafe { fmi::fmi2FreeInstance(c) };
            return Err(format!("{name} returned {s}"));
        }
    }
    Ok(c)
}

/// The FMU's time: fmi2LastSuccessfulTime (legal after initialization).
///
/// # Safety
/// `c` is a live component.
pub unsafe fn fmu_time(c: fmi2Component) -> (fmi2Status, f64) {
    let mut t = f64::NAN;
    // SAFETY: the caller's contract; t lives across the call.
    let s = unsafe { fmi::fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
    (s, t)
}

/// fmi2SerializedFMUstateSize then fmi2SerializeFMUstate.
///
/// # Safety
/// `c` is a live component, `s` NULL or a state it may use.
pub unsafe fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Result<Vec<u8>, fmi2Status> {
    let mut n = 0usize;
    // SAFETY: the caller's contract.
    let st = unsafe { fmi::fmi2SerializedFMUstateSize(c, s, &mut n) };
    if st != OK {
        return Err(st);
    }
    let mut buf = vec![0u8; n];
    // SAFETY: buf holds n bytes.
    let st = unsafe { fmi::fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut c_char, n) };
    if st != OK {
        return Err(st);
    }
    Ok(buf)
}

/// fmi2DeSerializeFMUstate into `slot`.
///
/// # Safety
/// `c` is a live component, `*slot` NULL or a state it may use.
pub unsafe fn deserialize(c: fmi2Component, bytes: &[u8], slot: &mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: bytes and slot live across the call.
    unsafe { fmi::fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), slot) }
}

/// Fails the run on fmi2Fatal (a panic caught at the C boundary) or on a
/// value outside fmi2Status.
pub fn never_fatal(call: &str, s: fmi2Status) {
    assert!(
        s != FATAL,
        "{call} returned fmi2Fatal: a panic reached the C boundary"
    );
    assert!(s <= FATAL, "{call} returned {s}, not an fmi2Status");
}

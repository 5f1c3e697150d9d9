//! Drives the built cdylib (target/<profile>/deps/libr2r_fmi2.so) through
//! its C ABI with libloading, as an importer would. The logger is a small
//! variadic C function (tests/c/log_capture.c, compiled with gcc on first
//! use) that hands each formatted message to a Rust sink.
#![allow(dead_code, non_snake_case)]

use fmi_sys::fmi2::*;
use libloading::Library;
use r2r_core::machine::Machine;
use r2r_interface::VariableTable;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr;
use std::sync::{Mutex, OnceLock};

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The directory the test executables and the cdylib are built into.
fn deps_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current exe");
    exe.parent().expect("deps dir").to_path_buf()
}

pub fn library_path() -> PathBuf {
    let deps = deps_dir();
    for p in [deps.join("libr2r_fmi2.so"), deps.join("../libr2r_fmi2.so")] {
        if p.exists() {
            return p;
        }
    }
    panic!(
        "libr2r_fmi2.so not found next to {}; `cargo test` builds it with the lib target",
        deps.display()
    );
}

/// Compiles a C source of tests/c into a shared library in the target tmp dir.
pub fn compile_c_shared(source: &str, name: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/c")
        .join(source);
    let out =
        Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("lib{name}-{}.so", std::process::id()));
    let status = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&out)
        .arg(&src)
        .status()
        .expect("gcc must be installed to build the test logger");
    assert!(status.success(), "gcc failed on {}", src.display());
    out
}

pub struct Api {
    _lib: Library,
    _logger_lib: Library,
    pub logger: fmi2CallbackLogger,
    pub fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    pub fmi2GetVersion: fmi2GetVersionTYPE,
    pub fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    pub fmi2Instantiate: fmi2InstantiateTYPE,
    pub fmi2FreeInstance: fmi2FreeInstanceTYPE,
    pub fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    pub fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    pub fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    pub fmi2Terminate: fmi2TerminateTYPE,
    pub fmi2Reset: fmi2ResetTYPE,
    pub fmi2GetReal: fmi2GetRealTYPE,
    pub fmi2GetInteger: fmi2GetIntegerTYPE,
    pub fmi2GetBoolean: fmi2GetBooleanTYPE,
    pub fmi2GetString: fmi2GetStringTYPE,
    pub fmi2SetReal: fmi2SetRealTYPE,
    pub fmi2SetInteger: fmi2SetIntegerTYPE,
    pub fmi2SetBoolean: fmi2SetBooleanTYPE,
    pub fmi2SetString: fmi2SetStringTYPE,
    pub fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    pub fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    pub fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    pub fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    pub fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    pub fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    pub fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    pub fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    pub fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    pub fmi2DoStep: fmi2DoStepTYPE,
    pub fmi2CancelStep: fmi2CancelStepTYPE,
    pub fmi2GetStatus: fmi2GetStatusTYPE,
    pub fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    pub fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    pub fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    pub fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

// The symbol types carry the `TYPE` suffix; map names to them.
macro_rules! api {
    ($lib:expr, $logger_lib:expr, $logger:expr, $($f:ident : $t:ident),* $(,)?) => {
        Api {
            $($f: {
                // SAFETY: the symbol has the FMI 2.0 type $t.
                let s = unsafe { $lib.get::<$t>(concat!(stringify!($f), "\0").as_bytes()) };
                let f = *s.unwrap_or_else(|e| panic!("{} not exported: {e}", stringify!($f)));
                assert!(f.is_some(), "{} is NULL", stringify!($f));
                f
            },)*
            logger: $logger,
            _lib: $lib,
            _logger_lib: $logger_lib,
        }
    };
}

pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| {
        // SAFETY: loading our own library and the test logger.
        let lib = unsafe { Library::new(library_path()) }.expect("load libr2r_fmi2.so");
        let logger_lib = unsafe { Library::new(compile_c_shared("log_capture.c", "log_capture")) }
            .expect("load logger");
        // SAFETY: capture_logger has the fmi2CallbackLogger signature.
        let logger: fmi2CallbackLogger =
            *unsafe { logger_lib.get::<fmi2CallbackLogger>(b"capture_logger\0") }
                .expect("capture_logger");
        api!(lib, logger_lib, logger,
            fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
            fmi2GetVersion: fmi2GetVersionTYPE,
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
            fmi2Instantiate: fmi2InstantiateTYPE,
            fmi2FreeInstance: fmi2FreeInstanceTYPE,
            fmi2SetupExperiment: fmi2SetupExperimentTYPE,
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
            fmi2Terminate: fmi2TerminateTYPE,
            fmi2Reset: fmi2ResetTYPE,
            fmi2GetReal: fmi2GetRealTYPE,
            fmi2GetInteger: fmi2GetIntegerTYPE,
            fmi2GetBoolean: fmi2GetBooleanTYPE,
            fmi2GetString: fmi2GetStringTYPE,
            fmi2SetReal: fmi2SetRealTYPE,
            fmi2SetInteger: fmi2SetIntegerTYPE,
            fmi2SetBoolean: fmi2SetBooleanTYPE,
            fmi2SetString: fmi2SetStringTYPE,
            fmi2GetFMUstate: fmi2GetFMUstateTYPE,
            fmi2SetFMUstate: fmi2SetFMUstateTYPE,
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
            fmi2DoStep: fmi2DoStepTYPE,
            fmi2CancelStep: fmi2CancelStepTYPE,
            fmi2GetStatus: fmi2GetStatusTYPE,
            fmi2GetRealStatus: fmi2GetRealStatusTYPE,
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
            fmi2GetStringStatus: fmi2GetStringStatusTYPE,
        )
    })
}

/// One logged line.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub status: u32,
    pub category: String,
    pub message: String,
}

/// Layout of `struct capture_env` in log_capture.c.
#[repr(C)]
pub struct CaptureEnv {
    sink: extern "C" fn(*mut c_void, *const c_char, u32, *const c_char, *const c_char),
    ctx: *mut c_void,
}

pub type Log = Mutex<Vec<LogLine>>;

extern "C" fn sink(
    ctx: *mut c_void,
    _inst: *const c_char,
    status: u32,
    cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: ctx is the Log of the CaptureEnv built in `Resources::instantiate`,
    // which outlives the instance; the strings are NUL-terminated.
    let log = unsafe { &*(ctx as *const Log) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    if let Ok(mut l) = log.lock() {
        l.push(LogLine {
            status,
            category: text(cat),
            message: text(msg),
        });
    }
}

/// A resources folder with one machine description, like an unpacked FMU.
pub struct Resources {
    pub dir: tempfile::TempDir,
    pub machine: Machine,
}

impl Resources {
    pub fn new(machine: &Machine) -> Resources {
        let dir = tempfile::tempdir().expect("tempdir");
        let res = dir.path().join("resources dir");
        std::fs::create_dir_all(&res).expect("mkdir");
        std::fs::write(
            res.join(format!("{}.toml", machine.name)),
            machine.to_toml(),
        )
        .expect("write toml");
        Resources {
            dir,
            machine: machine.clone(),
        }
    }

    pub fn preset(name: &str) -> Resources {
        Resources::new(&Machine::preset(name).expect("preset"))
    }

    pub fn path(&self) -> PathBuf {
        self.dir.path().join("resources dir")
    }

    /// file:// URI with the space escaped, as importers write it.
    pub fn uri(&self) -> String {
        format!("file://{}", self.path().display()).replace(' ', "%20")
    }

    pub fn guid(&self) -> String {
        r2r_interface::fmu_guid(&self.machine)
    }

    pub fn instantiate(&self) -> Fmu {
        Fmu::instantiate(&self.uri(), &self.guid(), &self.machine)
            .expect("fmi2Instantiate returned NULL")
    }
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    env: Box<CaptureEnv>,
    pub table: VariableTable,
    pub machine: Machine,
}

/// Instantiates with the capture logger; Err carries the log of a refusal.
pub fn try_instantiate(
    uri: Option<&str>,
    guid_text: Option<&str>,
    fmu_type: fmi2Type,
) -> (fmi2Component, Vec<LogLine>, Box<Log>, Box<CaptureEnv>) {
    let a = api();
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let mut env = Box::new(CaptureEnv {
        sink,
        ctx: &*log as *const Log as *mut c_void,
    });
    let callbacks = fmi2CallbackFunctions {
        logger: a.logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &mut *env as *mut CaptureEnv as *mut c_void,
    };
    let name = CString::new("test").expect("name");
    let uri = uri.map(|u| CString::new(u).expect("uri"));
    let g = guid_text.map(|g| CString::new(g).expect("guid"));
    // SAFETY: FMI calling contract; all pointers live across the call.
    let c = unsafe {
        (a.fmi2Instantiate.unwrap())(
            name.as_ptr(),
            fmu_type,
            g.as_ref().map_or(ptr::null(), |g| g.as_ptr()),
            uri.as_ref().map_or(ptr::null(), |u| u.as_ptr()),
            &callbacks,
            0,
            1,
        )
    };
    let lines = log.lock().map(|l| l.clone()).unwrap_or_default();
    (c, lines, log, env)
}

impl Fmu {
    pub fn instantiate(uri: &str, guid_text: &str, machine: &Machine) -> Result<Fmu, Vec<LogLine>> {
        Fmu::instantiate_as(uri, guid_text, machine, fmi2Type_fmi2CoSimulation)
    }

    /// A Model Exchange instance, as [`Fmu::instantiate`].
    pub fn instantiate_me(
        uri: &str,
        guid_text: &str,
        machine: &Machine,
    ) -> Result<Fmu, Vec<LogLine>> {
        Fmu::instantiate_as(uri, guid_text, machine, fmi2Type_fmi2ModelExchange)
    }

    fn instantiate_as(
        uri: &str,
        guid_text: &str,
        machine: &Machine,
        kind: fmi2Type,
    ) -> Result<Fmu, Vec<LogLine>> {
        let (c, lines, log, env) = try_instantiate(Some(uri), Some(guid_text), kind);
        if c.is_null() {
            return Err(lines);
        }
        Ok(Fmu {
            c,
            log,
            env,
            table: VariableTable::new(machine),
            machine: machine.clone(),
        })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    /// Every log line so far, and clears the log.
    pub fn take_log(&self) -> Vec<LogLine> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    /// True when some log line contains every one of `words`.
    pub fn logged(&self, words: &[&str]) -> bool {
        self.log
            .lock()
            .map(|l| {
                l.iter()
                    .any(|line| words.iter().all(|w| line.message.contains(w)))
            })
            .unwrap_or(false)
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64) -> fmi2Status {
        // SAFETY: FMI contract.
        unsafe {
            (api().fmi2SetupExperiment.unwrap())(
                self.c,
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                0,
                0.0,
            )
        }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (api().fmi2EnterInitializationMode.unwrap())(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (api().fmi2ExitInitializationMode.unwrap())(self.c) }
    }
    /// setup + enter + exit, asserting OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(Some(1e-6), 0.0), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.take_log());
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (api().fmi2DoStep.unwrap())(self.c, t, h, 1) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { (api().fmi2Reset.unwrap())(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (api().fmi2Terminate.unwrap())(self.c) }
    }
    pub fn cancel_step(&self) -> fmi2Status {
        unsafe { (api().fmi2CancelStep.unwrap())(self.c) }
    }

    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            (api().fmi2GetReal.unwrap())(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        };
        (s, v)
    }
    pub fn get_real(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[self.vr(name)]);
        assert_eq!(s, OK, "fmi2GetReal({name}): {:?}", self.take_log());
        v[0]
    }
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { (api().fmi2SetReal.unwrap())(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_real(&self, name: &str, x: f64) -> fmi2Status {
        self.set_reals(&[self.vr(name)], &[x])
    }
    pub fn get_integers(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let s = unsafe {
            (api().fmi2GetInteger.unwrap())(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        };
        (s, v)
    }
    pub fn set_integer(&self, name: &str, x: i32) -> fmi2Status {
        let vr = [self.vr(name)];
        unsafe { (api().fmi2SetInteger.unwrap())(self.c, vr.as_ptr(), 1, [x].as_ptr()) }
    }
    pub fn get_booleans(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![-1; vrs.len()];
        let s = unsafe {
            (api().fmi2GetBoolean.unwrap())(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        };
        (s, v)
    }
    pub fn set_boolean(&self, name: &str, x: bool) -> fmi2Status {
        let vr = [self.vr(name)];
        unsafe { (api().fmi2SetBoolean.unwrap())(self.c, vr.as_ptr(), 1, [x as i32].as_ptr()) }
    }
    pub fn set_derivative(&self, name: &str, order: i32, x: f64) -> fmi2Status {
        let vr = [self.vr(name)];
        unsafe {
            (api().fmi2SetRealInputDerivatives.unwrap())(
                self.c,
                vr.as_ptr(),
                1,
                [order].as_ptr(),
                [x].as_ptr(),
            )
        }
    }
    pub fn terminated(&self) -> (fmi2Status, bool) {
        let mut b = -1;
        let s = unsafe {
            (api().fmi2GetBooleanStatus.unwrap())(self.c, fmi2StatusKind_fmi2Terminated, &mut b)
        };
        (s, b != 0)
    }
    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe {
            (api().fmi2GetRealStatus.unwrap())(
                self.c,
                fmi2StatusKind_fmi2LastSuccessfulTime,
                &mut t,
            )
        };
        (s, t)
    }

    pub fn get_state(&self, slot: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2GetFMUstate.unwrap())(self.c, slot) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2SetFMUstate.unwrap())(self.c, s) }
    }
    pub fn free_state(&self, slot: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2FreeFMUstate.unwrap())(self.c, slot) }
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let mut n = 0usize;
        let st = unsafe { (api().fmi2SerializedFMUstateSize.unwrap())(self.c, s, &mut n) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let st = unsafe {
            (api().fmi2SerializeFMUstate.unwrap())(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
        };
        (st, buf)
    }
    pub fn deserialize(&self, bytes: &[u8], slot: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            (api().fmi2DeSerializeFMUstate.unwrap())(
                self.c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                slot,
            )
        }
    }

    /// Every Real variable that is an output, in table order.
    pub fn real_outputs(&self) -> Vec<u32> {
        use r2r_interface::{Causality, VarType};
        self.table
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// Steps `n` times by `h` from `t0`, recording the bits of every Real
    /// output after each step (and the step statuses).
    pub fn record(&self, t0: f64, h: f64, n: usize) -> Vec<u64> {
        let outs = self.real_outputs();
        let mut bits = Vec::new();
        for k in 0..n {
            let t = t0 + k as f64 * h;
            let s = self.do_step(t, h);
            assert!(
                s == OK || s == WARNING,
                "fmi2DoStep at t = {t}: {s} {:?}",
                self.take_log()
            );
            bits.push(s as u64);
            let (s, v) = self.get_reals(&outs);
            assert_eq!(s, OK);
            bits.extend(v.iter().map(|x| x.to_bits()));
        }
        bits
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: c came from fmi2Instantiate and is freed once.
        unsafe { (api().fmi2FreeInstance.unwrap())(self.c) };
        let _ = &self.env;
    }
}

//! Drives the FMI 3.0 face (`r2r_fmi3`, linked as a library: its exports
//! are ordinary `extern "C"` functions) as an importer would: resources in
//! a folder, the instantiation token of the machine, a logger that keeps
//! every message. FMI 3.0's logger is not variadic, so it is Rust here.
#![allow(dead_code)]

use fmi_sys::fmi3::*;
use r2r_core::machine::Machine;
use r2r_interface::component::{self, ComponentKind, ComponentSpec, SPEC_FILE};
use r2r_interface::description::component_token3;
use r2r_interface::{Causality, VarType, VariableTable};
use std::ffi::{CStr, CString};
use std::ptr;
use std::sync::Mutex;

pub const OK: fmi3Status = fmi3Status_fmi3OK;
pub const WARNING: fmi3Status = fmi3Status_fmi3Warning;
pub const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
pub const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// The messages of one instance (its environment pointer).
type Log = Mutex<Vec<String>>;

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: env is the instance's Box<Log>; the strings are the FMU's.
    unsafe {
        let log = &*(env as *const Log);
        let text = format!(
            "[{}] {}",
            CStr::from_ptr(category).to_string_lossy(),
            CStr::from_ptr(message).to_string_lossy()
        );
        if let Ok(mut l) = log.lock() {
            l.push(text);
        }
    }
}

/// What fmi3DoStep returned.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    pub status: fmi3Status,
    pub event: bool,
    pub terminate: bool,
    pub early: bool,
    pub last: f64,
}

/// One instance, freed on drop, with its resources folder.
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub table: VariableTable,
    pub machine: Machine,
    log: Box<Log>,
    _dir: tempfile::TempDir,
}

impl Fmu3 {
    fn new(machine: &Machine, me: bool) -> Fmu3 {
        Fmu3::with(machine, me, false, false, None)
    }

    /// A Co-Simulation instance of the FMU of component `kind`.
    pub fn component(machine: &Machine, kind: ComponentKind) -> Fmu3 {
        Fmu3::with(machine, false, false, false, Some(kind))
    }

    /// A Co-Simulation instance in event mode and/or allowed to return early.
    pub fn cs_events(machine: &Machine, event_mode: bool, early: bool) -> Fmu3 {
        Fmu3::with(machine, false, event_mode, early, None)
    }

    fn with(
        machine: &Machine,
        me: bool,
        event_mode: bool,
        early: bool,
        component: Option<ComponentKind>,
    ) -> Fmu3 {
        let dir = tempfile::tempdir().expect("tempdir");
        std::fs::write(
            dir.path().join(format!("{}.toml", machine.name)),
            machine.to_toml(),
        )
        .expect("write toml");
        let (token, table) = match component {
            None => (
                r2r_interface::fmu_token3(machine),
                VariableTable::new(machine),
            ),
            Some(k) => {
                std::fs::write(dir.path().join(SPEC_FILE), ComponentSpec::text(k)).expect("spec");
                let table = component::build(k, machine)
                    .expect("component")
                    .table()
                    .clone();
                (component_token3(k, machine).expect("token"), table)
            }
        };
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("fmi3-test").expect("name");
        let token = CString::new(token).expect("token");
        let path = CString::new(format!("{}/", dir.path().display())).expect("path");
        let env = &*log as *const Log as fmi3InstanceEnvironment;
        // SAFETY: valid strings and our logger; env outlives the instance.
        let c = unsafe {
            if me {
                r2r_fmi3::fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    token.as_ptr(),
                    path.as_ptr(),
                    false,
                    true,
                    env,
                    Some(log_message),
                )
            } else {
                r2r_fmi3::fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
                    path.as_ptr(),
                    false,
                    true,
                    event_mode,
                    early,
                    ptr::null(),
                    0,
                    env,
                    Some(log_message),
                    None,
                )
            }
        };
        assert!(
            !c.is_null(),
            "instantiate: {:?}",
            log.lock().map(|l| l.clone())
        );
        Fmu3 {
            c,
            table,
            machine: machine.clone(),
            log,
            _dir: dir,
        }
    }

    pub fn cs(machine: &Machine) -> Fmu3 {
        Fmu3::new(machine, false)
    }

    pub fn me(machine: &Machine) -> Fmu3 {
        Fmu3::new(machine, true)
    }

    pub fn log(&self) -> Vec<String> {
        self.log.lock().map(|l| l.clone()).unwrap_or_default()
    }

    pub fn logged(&self, words: &[&str]) -> bool {
        self.log()
            .iter()
            .any(|l| words.iter().all(|w| l.contains(w)))
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    pub fn initialize(&self, tolerance: Option<f64>) {
        // SAFETY: a live instance.
        unsafe {
            let s = r2r_fmi3::fmi3EnterInitializationMode(
                self.c,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                0.0,
                false,
                0.0,
            );
            assert_eq!(s, OK, "{:?}", self.log());
            assert_eq!(
                r2r_fmi3::fmi3ExitInitializationMode(self.c),
                OK,
                "{:?}",
                self.log()
            );
        }
    }

    pub fn get_f64(&self, vrs: &[u32], n_values: usize) -> (fmi3Status, Vec<f64>) {
        let mut v = vec![0.0; n_values];
        // SAFETY: sized buffers.
        let s = unsafe {
            r2r_fmi3::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (s, v)
    }

    pub fn set_f64(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        // SAFETY: sized buffers.
        unsafe {
            r2r_fmi3::fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn set_i32(&self, vrs: &[u32], values: &[i32]) -> fmi3Status {
        // SAFETY: sized buffers.
        unsafe {
            r2r_fmi3::fmi3SetInt32(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_u64(&self, vrs: &[u32]) -> (fmi3Status, Vec<u64>) {
        let mut v = vec![0; vrs.len()];
        // SAFETY: sized buffers.
        let s = unsafe {
            r2r_fmi3::fmi3GetUInt64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (s, v)
    }

    pub fn set_u64(&self, vrs: &[u32], values: &[u64]) -> fmi3Status {
        // SAFETY: sized buffers.
        unsafe {
            r2r_fmi3::fmi3SetUInt64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    /// fmi3DoStep: its status and lastSuccessfulTime.
    pub fn do_step(&self, t: f64, h: f64) -> (fmi3Status, f64) {
        let s = self.step(t, h);
        (s.status, s.last)
    }

    /// fmi3DoStep with every flag it returns.
    pub fn step(&self, t: f64, h: f64) -> Step {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: valid out pointers.
        let s = unsafe {
            r2r_fmi3::fmi3DoStep(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        Step {
            status: s,
            event,
            terminate,
            early,
            last,
        }
    }

    /// The value references of the outputs of type `ty`.
    pub fn outputs(&self, ty: VarType) -> Vec<u32> {
        self.table
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == ty)
            .map(|v| v.vr)
            .collect()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: c came from fmi3Instantiate* and is freed once.
        unsafe { r2r_fmi3::fmi3FreeInstance(self.c) };
    }
}

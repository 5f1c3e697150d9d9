//! The common functions: types platform, version, logging, instantiation,
//! setup, initialization, termination and reset.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, text};
use crate::instance::{Instance, Kind, ERROR, OK};
use crate::logger::{c_text, emit, Logger};
use crate::resources::{load_component, load_machine, uri_to_path};
use crate::state_machine::Call;
use fmi_sys::fmi2::*;
use std::ffi::c_char;
use std::panic::catch_unwind;
use std::ptr;

// ---------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr() as *const c_char
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    fmi2Version.as_ptr() as *const c_char
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointers.
    unsafe {
        dispatch(c, Call::SetDebugLogging, |inst| {
            let Some(cats) = slice(categories, nCategories) else {
                return null_arg(inst, Call::SetDebugLogging, "categories");
            };
            let names: Vec<String> = cats.iter().map(|&s| text(s).unwrap_or_default()).collect();
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let result = catch_unwind(|| {
        // SAFETY: FMI contract: NULL or valid strings and callback struct.
        let (name, guid, location, callbacks) = unsafe {
            (
                text(instanceName),
                text(fmuGUID),
                text(fmuResourceLocation),
                functions.as_ref().copied(),
            )
        };
        let name = name.unwrap_or_default();
        let (logger_fn, env) = callbacks.map_or((None, ptr::null_mut()), |f| {
            (f.logger, f.componentEnvironment)
        });
        let fail = |msg: String| {
            // SAFETY: the importer's own callback and environment.
            unsafe {
                emit(
                    logger_fn,
                    env,
                    &c_text(&name),
                    ERROR,
                    "logStatusError",
                    &format!("fmi2Instantiate: {msg}"),
                )
            };
            ptr::null_mut()
        };
        if callbacks.is_none() {
            return fail("functions (the callback functions) is NULL".into());
        }
        #[allow(non_upper_case_globals)]
        let kind = match fmuType {
            fmi2Type_fmi2CoSimulation => Kind::CoSimulation,
            fmi2Type_fmi2ModelExchange => Kind::ModelExchange,
            _ => {
                return fail(format!(
                    "fmuType = {fmuType}: must be fmi2ModelExchange (0) or fmi2CoSimulation (1)"
                ))
            }
        };
        let Some(location) = location else {
            return fail("fmuResourceLocation is NULL".into());
        };
        let loaded =
            uri_to_path(&location).and_then(|dir| Ok((load_machine(&dir)?, load_component(&dir)?)));
        let (machine, component) = match loaded {
            Ok(m) => m,
            Err(e) => return fail(e.to_string()),
        };
        // A hosted controller or drive (r2r_interface::component) or the plant.
        let hosted = match component.map(|k| r2r_interface::component::build(k, &machine)) {
            None => None,
            Some(Ok(c)) => Some(c),
            Some(Err(e)) => return fail(e.to_string()),
        };
        if hosted.is_some() && kind == Kind::ModelExchange {
            return fail(
                "fmuType = fmi2ModelExchange: this controller/drive FMU is Co-Simulation only"
                    .into(),
            );
        }
        // SAFETY: the importer's callback and environment, given together
        // for the instance's lifetime (FMI 2.0 fmi2Instantiate).
        let logger = unsafe { Logger::new(logger_fn, env, &name, loggingOn != 0) };
        let inst = match hosted {
            Some(c) => Instance::hosting(logger, machine, c),
            None => Instance::of_kind(logger, machine, kind),
        };
        // The instance's GUID covers the machine and every variable
        // (`VariableTable::guid`), as the XML's does.
        if guid.as_deref() != Some(inst.guid()) {
            let expected = inst.guid().to_string();
            drop(inst);
            return fail(format!(
                "fmuGUID {} does not match the machine description in the resources ({expected})",
                guid.as_deref().unwrap_or("NULL")
            ));
        }
        Box::into_raw(Box::new(inst)) as fmi2Component
    });
    result.unwrap_or(ptr::null_mut())
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: c comes from fmi2Instantiate; after the legality check nothing
    // else refers to it, and the importer may not use it again.
    unsafe {
        let status = dispatch(c, Call::FreeInstance, |_| OK);
        if status == OK {
            let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Instance)));
        }
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let tol = (toleranceDefined != 0).then_some(tolerance);
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SetupExperiment, |inst| {
            inst.setup_experiment(tol, startTime, stop)
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::EnterInitializationMode, |inst| {
            inst.enter_initialization_mode()
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::ExitInitializationMode, |inst| {
            inst.exit_initialization_mode()
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(c, Call::Terminate, |inst| inst.terminate()) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(c, Call::Reset, |inst| inst.reset()) }
}

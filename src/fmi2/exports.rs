//! The exported FMI 2.0 Co-Simulation functions. Each is a few lines: turn
//! C pointers into Rust values, check the state machine, call the instance
//! method, all inside `catch_unwind` so that no panic crosses the C ABI.
//! The `const _` lines below make any signature mismatch with the FMI 2.0
//! types of `fmi-sys` a compile error.

// Function and parameter names are the standard's.
#![allow(non_snake_case, non_upper_case_globals)]

use super::fmu_state::FmuState;
use super::instance::{Instance, ERROR, FATAL, OK};
use super::logger::{c_text, emit, Category, Logger};
use super::resources::{load_machine, uri_to_path};
use super::state_machine::{self as sm, Call, FmiState};
use super::variables::{Value, VarType};
use crate::description;
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Marks our FMU state allocations, so a foreign pointer is refused.
const STATE_TAG: u64 = 0x5232_5257_5354_4154;

/// What an `fmi2FMUstate` points to.
struct StateBox {
    tag: u64,
    guid: String,
    state: FmuState,
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c` when `call` is legal in its state.
/// fmi2Error moves the instance to the error state, fmi2Fatal (and any
/// panic, caught here) to the fatal state.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not freed.
unsafe fn dispatch(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller (FMI: c comes from fmi2Instantiate).
    let Some(inst) = (unsafe { (c as *mut Instance).as_mut() }) else {
        return ERROR;
    };
    if let Err(msg) = sm::check(call, inst.state) {
        inst.logger.log(ERROR, Category::StatusError, &msg);
        if inst.state != FmiState::Fatal {
            inst.state = FmiState::Error;
        }
        return ERROR;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => {
            if status == ERROR {
                inst.state = FmiState::Error;
            } else if status == FATAL {
                inst.state = FmiState::Fatal;
            }
            status
        }
        Err(payload) => {
            inst.state = FmiState::Fatal;
            let msg = format!(
                "{}: internal error: {}",
                sm::name(call),
                panic_text(&*payload)
            );
            // The logger itself could be what panicked: contain a second panic too.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.logger.log(FATAL, Category::StatusFatal, &msg)
            }));
            FATAL
        }
    }
}

/// `n` values at `p`, or None for a NULL pointer with `n > 0`.
///
/// # Safety
/// `p` is NULL or points to `n` valid values.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: guaranteed by the caller.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// `p` is NULL or points to `n` writable values.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: guaranteed by the caller.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// # Safety
/// `s` is NULL or a NUL-terminated string.
unsafe fn text(s: fmi2String) -> Option<String> {
    // SAFETY: guaranteed by the caller.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

fn null_arg(inst: &Instance, call: Call, arg: &str) -> fmi2Status {
    inst.error(&format!("{}: {arg} is NULL", sm::name(call)))
}

/// Common body of fmi2GetReal/Integer/Boolean.
///
/// # Safety
/// FMI pointer contract: `vr` and `value` hold `nvr` elements.
unsafe fn get_values<T>(
    c: fmi2Component,
    call: Call,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(Value) -> T,
) -> fmi2Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, call, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return null_arg(inst, call, "vr or value");
            };
            match inst.get(sm::name(call), vrs, ty) {
                Ok(values) => {
                    for (o, v) in out.iter_mut().zip(values) {
                        *o = convert(v);
                    }
                    OK
                }
                Err(status) => status,
            }
        })
    }
}

/// Common body of fmi2SetReal/Integer/Boolean.
///
/// # Safety
/// FMI pointer contract: `vr` and `value` hold `nvr` elements.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    call: Call,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, call, |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(value, nvr)) else {
                return null_arg(inst, call, "vr or value");
            };
            let vals: Vec<Value> = vals.iter().map(|&v| convert(v)).collect();
            inst.set(sm::name(call), vrs, &vals, ty)
        })
    }
}

/// The FmuState behind an `fmi2FMUstate`, checked to be one of ours and of
/// this machine.
///
/// # Safety
/// `s` is NULL or a pointer from fmi2GetFMUstate / fmi2DeSerializeFMUstate.
unsafe fn state_ref<'a>(
    inst: &Instance,
    call: Call,
    s: fmi2FMUstate,
) -> Result<&'a mut StateBox, fmi2Status> {
    // SAFETY: guaranteed by the caller.
    match unsafe { (s as *mut StateBox).as_mut() } {
        None => Err(null_arg(inst, call, "FMUstate")),
        Some(b) if b.tag != STATE_TAG => Err(inst.error(&format!(
            "{}: FMUstate is not a state of this FMU",
            sm::name(call)
        ))),
        Some(b) if b.guid != inst.guid() => Err(inst.error(&format!(
            "{}: FMUstate belongs to another machine (GUID {})",
            sm::name(call),
            b.guid
        ))),
        Some(b) => Ok(b),
    }
}

/// Stores `state` in `*slot`, reusing a previous allocation of ours.
///
/// # Safety
/// `slot` points to NULL or to a state of this FMU.
unsafe fn store_state(
    inst: &Instance,
    call: Call,
    slot: *mut fmi2FMUstate,
    state: FmuState,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller.
    let Some(slot) = (unsafe { slot.as_mut() }) else {
        return null_arg(inst, call, "FMUstate");
    };
    if slot.is_null() {
        let b = Box::new(StateBox {
            tag: STATE_TAG,
            guid: inst.guid().to_string(),
            state,
        });
        *slot = Box::into_raw(b) as fmi2FMUstate;
        return OK;
    }
    // SAFETY: `*slot` is a state returned earlier (FMI contract).
    match unsafe { state_ref(inst, call, *slot) } {
        Ok(b) => {
            b.state = state;
            OK
        }
        Err(status) => status,
    }
}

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
        if fmuType != fmi2Type_fmi2CoSimulation {
            return fail(format!(
                "fmuType = {fmuType}: this FMU supports Co-Simulation only"
            ));
        }
        let Some(location) = location else {
            return fail("fmuResourceLocation is NULL".into());
        };
        let machine = match uri_to_path(&location).and_then(|dir| load_machine(&dir)) {
            Ok(m) => m,
            Err(msg) => return fail(msg),
        };
        let expected = description::guid(&machine);
        if guid.as_deref() != Some(expected.as_str()) {
            return fail(format!(
                "fmuGUID {} does not match the machine description in the resources ({expected})",
                guid.as_deref().unwrap_or("NULL")
            ));
        }
        let logger = Logger::new(logger_fn, env, &name, loggingOn != 0);
        Box::into_raw(Box::new(Instance::new(logger, machine))) as fmi2Component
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

// ---------------------------------------------------------------------------
// Getting and setting values
// ---------------------------------------------------------------------------

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let conv = |v| match v {
        Value::Real(x) => x,
        _ => f64::NAN,
    };
    // SAFETY: FMI contract.
    unsafe { get_values(c, Call::GetReal, VarType::Real, vr, nvr, value, conv) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let conv = |v| match v {
        Value::Integer(i) => i.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as fmi2Integer,
        _ => 0,
    };
    // SAFETY: FMI contract.
    unsafe { get_values(c, Call::GetInteger, VarType::Integer, vr, nvr, value, conv) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let conv = |v| match v {
        Value::Boolean(b) => fmi2Boolean::from(b),
        _ => 0,
    };
    // SAFETY: FMI contract.
    unsafe { get_values(c, Call::GetBoolean, VarType::Boolean, vr, nvr, value, conv) }
}

/// This FMU has no String variables: any value reference is refused.
///
/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetString, |inst| {
            match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(vrs), Some(_)) => inst.no_strings("fmi2GetString", vrs),
                _ => null_arg(inst, Call::GetString, "vr or value"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { set_values(c, Call::SetReal, VarType::Real, vr, nvr, value, Value::Real) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        set_values(c, Call::SetInteger, VarType::Integer, vr, nvr, value, |i| {
            Value::Integer(i64::from(i))
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        set_values(c, Call::SetBoolean, VarType::Boolean, vr, nvr, value, |b| {
            Value::Boolean(b != 0)
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SetString, |inst| {
            match (slice(vr, nvr), slice(value, nvr)) {
                (Some(vrs), Some(_)) => inst.no_strings("fmi2SetString", vrs),
                _ => null_arg(inst, Call::SetString, "vr or value"),
            }
        })
    }
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetFMUstate, |inst| {
            let s = inst.get_fmu_state();
            store_state(inst, Call::GetFMUstate, FMUstate, s)
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SetFMUstate, |inst| {
            match state_ref(inst, Call::SetFMUstate, FMUstate) {
                Ok(b) => inst.set_fmu_state(&b.state),
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::FreeFMUstate, |inst| {
            let Some(slot) = FMUstate.as_mut() else {
                return OK;
            };
            if slot.is_null() {
                return OK;
            }
            match state_ref(inst, Call::FreeFMUstate, *slot) {
                Ok(b) => {
                    b.tag = 0;
                    drop(Box::from_raw(b as *mut StateBox));
                    *slot = ptr::null_mut();
                    OK
                }
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SerializedFMUstateSize, |inst| {
            let b = match state_ref(inst, Call::SerializedFMUstateSize, FMUstate) {
                Ok(b) => b,
                Err(status) => return status,
            };
            match size.as_mut() {
                Some(out) => {
                    *out = inst.serialize(&b.state).len();
                    OK
                }
                None => null_arg(inst, Call::SerializedFMUstateSize, "size"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SerializeFMUstate, |inst| {
            let b = match state_ref(inst, Call::SerializeFMUstate, FMUstate) {
                Ok(b) => b,
                Err(status) => return status,
            };
            let bytes = inst.serialize(&b.state);
            if size < bytes.len() {
                return inst.error(&format!(
                    "fmi2SerializeFMUstate: size = {size} is too small; fmi2SerializedFMUstateSize gives {}",
                    bytes.len()
                ));
            }
            match slice_mut(serializedState as *mut u8, bytes.len()) {
                Some(out) => {
                    out.copy_from_slice(&bytes);
                    OK
                }
                None => null_arg(inst, Call::SerializeFMUstate, "serializedState"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::DeSerializeFMUstate, |inst| {
            let Some(bytes) = slice(serializedState as *const u8, size) else {
                return null_arg(inst, Call::DeSerializeFMUstate, "serializedState");
            };
            match inst.deserialize(bytes) {
                Ok(s) => store_state(inst, Call::DeSerializeFMUstate, FMUstate, s),
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetDirectionalDerivative, |inst| {
            inst.error("fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative = false)")
        })
    }
}

// ---------------------------------------------------------------------------
// Co-Simulation
// ---------------------------------------------------------------------------

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::SetRealInputDerivatives, |inst| {
            match (slice(vr, nvr), slice(order, nvr), slice(value, nvr)) {
                (Some(v), Some(o), Some(x)) => inst.set_input_derivatives(v, o, x),
                _ => null_arg(inst, Call::SetRealInputDerivatives, "vr, order or value"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetRealOutputDerivatives, |inst| {
            inst.error("fmi2GetRealOutputDerivatives: not provided by this FMU (maxOutputDerivativeOrder = 0)")
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::DoStep, |inst| {
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

/// Steps are synchronous: there is never a step to cancel.
///
/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(c, Call::CancelStep, |_| OK) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetStatus, |inst| match (value.as_mut(), s) {
            (None, _) => null_arg(inst, Call::GetStatus, "value"),
            (Some(v), fmi2StatusKind_fmi2DoStepStatus) => {
                *v = inst.last_step_status();
                OK
            }
            _ => inst.status_unavailable("fmi2GetStatus", s),
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetRealStatus, |inst| match (value.as_mut(), s) {
            (None, _) => null_arg(inst, Call::GetRealStatus, "value"),
            (Some(v), fmi2StatusKind_fmi2LastSuccessfulTime) => {
                *v = inst.last_successful_time();
                OK
            }
            _ => inst.status_unavailable("fmi2GetRealStatus", s),
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetIntegerStatus, |inst| {
            inst.status_unavailable("fmi2GetIntegerStatus", s)
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetBooleanStatus, |inst| {
            match (value.as_mut(), s) {
                (None, _) => null_arg(inst, Call::GetBooleanStatus, "value"),
                (Some(v), fmi2StatusKind_fmi2Terminated) => {
                    *v = fmi2Boolean::from(inst.terminated());
                    OK
                }
                _ => inst.status_unavailable("fmi2GetBooleanStatus", s),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetStringStatus, |inst| {
            inst.status_unavailable("fmi2GetStringStatus", s)
        })
    }
}

// Every export has exactly the FMI 2.0 signature of fmi-sys.
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: fmi2TerminateTYPE = Some(fmi2Terminate);
const _: fmi2ResetTYPE = Some(fmi2Reset);
const _: fmi2GetRealTYPE = Some(fmi2GetReal);
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: fmi2GetStringTYPE = Some(fmi2GetString);
const _: fmi2SetRealTYPE = Some(fmi2SetReal);
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: fmi2SetStringTYPE = Some(fmi2SetString);
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
const _: fmi2DoStepTYPE = Some(fmi2DoStep);
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::machine::Machine;

    #[test]
    fn a_panic_becomes_fmi2_fatal_and_only_free_remains_legal() {
        let m = Machine::preset("one_span").expect("preset");
        let inst = Instance::new(Logger::new(None, ptr::null_mut(), "t", true), m);
        let c = Box::into_raw(Box::new(inst)) as fmi2Component;
        // SAFETY: c is a live instance pointer throughout.
        unsafe {
            let status = dispatch(c, Call::SetupExperiment, |_| panic!("boom"));
            assert_eq!(status, FATAL);
            assert_eq!((*(c as *mut Instance)).state, FmiState::Fatal);
            assert_eq!(fmi2Reset(c), ERROR);
            assert_eq!((*(c as *mut Instance)).state, FmiState::Fatal);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_instance_is_an_error_not_a_crash() {
        // SAFETY: NULL is handled before any dereference.
        unsafe {
            assert_eq!(fmi2DoStep(ptr::null_mut(), 0.0, 1.0, 0), ERROR);
            fmi2FreeInstance(ptr::null_mut());
        }
    }
}

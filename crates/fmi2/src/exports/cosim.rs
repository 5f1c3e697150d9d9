//! Co-Simulation: input derivatives, stepping, cancel and status.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, slice_mut};
use crate::instance::{Instance, OK};
use crate::state_machine::{name, Call};
use fmi_sys::fmi2::*;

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
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::GetRealOutputDerivatives, |inst| {
            match (slice(vr, nvr), slice(order, nvr), slice_mut(value, nvr)) {
                (Some(v), Some(o), Some(x)) => inst.output_derivatives(v, o, x),
                _ => null_arg(inst, Call::GetRealOutputDerivatives, "vr, order or value"),
            }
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

/// Common body of the status functions that provide a kind: `provided`
/// is read by `read`, any other kind is unavailable.
///
/// # Safety
/// `c` as for `dispatch`; `value` is NULL or writable.
unsafe fn status<T>(
    c: fmi2Component,
    call: Call,
    s: fmi2StatusKind,
    value: *mut T,
    provided: fmi2StatusKind,
    read: impl FnOnce(&Instance) -> T,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller.
    unsafe {
        dispatch(c, call, |inst| match value.as_mut() {
            None => null_arg(inst, call, "value"),
            Some(v) if s == provided => {
                *v = read(inst);
                OK
            }
            Some(_) => inst.status_unavailable(name(call), s),
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let (call, kind) = (Call::GetStatus, fmi2StatusKind_fmi2DoStepStatus);
    // SAFETY: FMI contract.
    unsafe { status(c, call, s, value, kind, |inst| inst.last_step_status()) }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let (call, kind) = (Call::GetRealStatus, fmi2StatusKind_fmi2LastSuccessfulTime);
    // SAFETY: FMI contract.
    unsafe { status(c, call, s, value, kind, |inst| inst.last_successful_time()) }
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
    let (call, kind) = (Call::GetBooleanStatus, fmi2StatusKind_fmi2Terminated);
    // SAFETY: FMI contract.
    unsafe {
        status(c, call, s, value, kind, |inst| {
            fmi2Boolean::from(inst.terminated())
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

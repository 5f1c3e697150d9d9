//! Co-Simulation: input derivatives, stepping, cancel and status.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, slice_mut};
use crate::instance::OK;
use crate::state_machine::Call;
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

//! Getting and setting Real, Integer, Boolean and String values.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, get_values, null_arg, set_values, slice, slice_mut};
use crate::state_machine::Call;
use fmi_sys::fmi2::*;
use r2r_interface::{Value, VarType};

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

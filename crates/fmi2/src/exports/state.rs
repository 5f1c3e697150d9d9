//! FMU states: get, set, free, serialize, deserialize; and the directional
//! derivatives this FMU does not provide.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, slice_mut, state_ref, store_state, StateBox};
use crate::instance::OK;
use crate::state_machine::Call;
use fmi_sys::fmi2::*;
use std::ptr;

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
    // SAFETY: FMI contract on the pointers.
    unsafe {
        dispatch(c, Call::GetDirectionalDerivative, |inst| {
            match (
                slice(vUnknown_ref, nUnknown),
                slice(vKnown_ref, nKnown),
                slice(dvKnown, nKnown),
                slice_mut(dvUnknown, nUnknown),
            ) {
                (Some(u), Some(k), Some(dk), Some(du)) => inst.directional_derivative(u, k, dk, du),
                _ => null_arg(
                    inst,
                    Call::GetDirectionalDerivative,
                    "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown",
                ),
            }
        })
    }
}

//! FMU states (get, set, free, serialize, deserialize: the core's format,
//! `r2r_fmi2::fmu_state`, with the FMI 3.0 state in a leading byte) and
//! the directional and adjoint derivatives (exact, from the core's
//! directional derivative: the adjoint one column per known).

use super::{dispatch, null_arg, put, slice, slice_mut, ERROR, OK};
use crate::instance::Instance;
use crate::state_machine::{Call, State};
use fmi_sys::fmi3::*;
use r2r_fmi2::fmu_state::FmuState;
use std::ptr;

const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
const _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
const _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);

/// Marks our FMU state allocations, so a foreign pointer is refused.
const TAG: u64 = 0x5232_5233_5354_4154;

/// What an `fmi3FMUState` points to.
struct StateBox {
    tag: u64,
    state: State,
    core: FmuState,
}

/// # Safety
/// `p` is NULL or a pointer this library returned in an fmi3FMUState.
unsafe fn state_ref<'a>(
    inst: &Instance,
    name: &str,
    p: fmi3FMUState,
) -> Result<&'a mut StateBox, fmi3Status> {
    // SAFETY: a pointer we made is a live StateBox; the tag catches others.
    match unsafe { (p as *mut StateBox).as_mut() } {
        Some(b) if b.tag == TAG => Ok(b),
        _ => Err(inst.error(&format!("{name}: FMUState is not a state of this FMU"))),
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetFmuState, F, |inst| {
            let Some(slot) = FMUState.as_mut() else {
                return null_arg(inst, F, "FMUState");
            };
            let (state, core) = (inst.state, inst.core.get_fmu_state());
            if !slot.is_null() {
                // The importer passes a state to overwrite.
                match state_ref(inst, F, *slot) {
                    Ok(b) => {
                        b.state = state;
                        b.core = core;
                        return OK;
                    }
                    Err(s) => return s,
                }
            }
            *slot = Box::into_raw(Box::new(StateBox {
                tag: TAG,
                state,
                core,
            })) as fmi3FMUState;
            OK
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::SetFmuState, F, |inst| {
            match state_ref(inst, F, FMUState) {
                Ok(b) => {
                    let s = inst.core.set_fmu_state(&b.core) as fmi3Status;
                    if s != ERROR {
                        inst.state = b.state;
                    }
                    s
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::FreeFmuState, F, |inst| {
            let Some(slot) = FMUState.as_mut() else {
                return OK;
            };
            if slot.is_null() {
                return OK;
            }
            match state_ref(inst, F, *slot) {
                Ok(b) => {
                    b.tag = 0;
                    drop(Box::from_raw(b as *mut StateBox));
                    *slot = ptr::null_mut();
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// The serialized form: the FMI 3.0 state's byte, then the core's format
/// (magic, version, token, checksum: `r2r_fmi2::fmu_state`).
fn bytes_of(inst: &Instance, b: &StateBox) -> Vec<u8> {
    let mut out = vec![b.state.to_byte()];
    out.extend(inst.core.serialize(&b.core));
    out
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::Serialize, F, |inst| {
            match state_ref(inst, F, FMUState) {
                Ok(b) => {
                    put(size, bytes_of(inst, b).len());
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::Serialize, F, |inst| {
            let b = match state_ref(inst, F, FMUState) {
                Ok(b) => b,
                Err(s) => return s,
            };
            let bytes = bytes_of(inst, b);
            if bytes.len() != size {
                return inst.error(&format!(
                    "{F}: size = {size}, but the state takes {} bytes (fmi3SerializedFMUStateSize)",
                    bytes.len()
                ));
            }
            let Some(out) = slice_mut(serializedState, size) else {
                return null_arg(inst, F, "serializedState");
            };
            out.copy_from_slice(&bytes);
            OK
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::Deserialize, F, |inst| {
            let (Some(bytes), Some(slot)) = (slice(serializedState, size), FMUState.as_mut())
            else {
                return null_arg(inst, F, "serializedState or FMUState");
            };
            let Some((&first, rest)) = bytes.split_first() else {
                return inst.error(&format!("{F}: the buffer is empty"));
            };
            let Some(state) = State::from_byte(first) else {
                return inst.error(&format!(
                    "{F}: the buffer is not a state of this FMU (state byte {first})"
                ));
            };
            match inst.core.deserialize(rest) {
                Ok(core) => {
                    *slot = Box::into_raw(Box::new(StateBox {
                        tag: TAG,
                        state,
                        core,
                    })) as fmi3FMUState;
                    OK
                }
                Err(s) => s as fmi3Status,
            }
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetDirectionalDerivative, F, |inst| {
            let (Some(u), Some(k), Some(s), Some(out)) = (
                slice(unknowns, nUnknowns),
                slice(knowns, nKnowns),
                slice(seed, nSeed),
                slice_mut(sensitivity, nSensitivity),
            ) else {
                return null_arg(inst, F, "unknowns, knowns, seed or sensitivity");
            };
            inst.directional(F, u, k, s, out)
        })
    }
}

/// `sensitivity[j] = sum_i seed[i] * d unknown_i / d known_j`, arrays
/// serialized: one exact directional derivative per known (the Jacobian's
/// column), so the adjoint is exact as the directional derivative is
/// (`crate::instance`'s `derivatives`).
///
/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetAdjointDerivative";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetAdjointDerivative, F, |inst| {
            let (Some(u), Some(k), Some(s), Some(out)) = (
                slice(unknowns, nUnknowns),
                slice(knowns, nKnowns),
                slice(seed, nSeed),
                slice_mut(sensitivity, nSensitivity),
            ) else {
                return null_arg(inst, F, "unknowns, knowns, seed or sensitivity");
            };
            inst.adjoint(F, u, k, s, out)
        })
    }
}

//! The Model Exchange functions (FMI 2.0 section 3.2): time, continuous
//! states, derivatives, event indicators and the event iteration. Each is
//! checked against the Model Exchange states of `state_machine` by `dispatch`, which also moves the
//! instance to the state the table names.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, slice_mut};
use crate::instance::Instance;
use crate::state_machine::Call;
use fmi_sys::fmi2::*;

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(c, Call::SetTime, |inst| inst.set_time(time)) }
}

/// # Safety
/// FMI 2.0 calling contract: `x` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(c, Call::SetContinuousStates, |inst| match slice(x, nx) {
            Some(x) => inst.set_continuous_states(x),
            None => null_arg(inst, Call::SetContinuousStates, "x"),
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(c, Call::EnterEventMode, |inst| inst.enter_event_mode()) }
}

/// # Safety
/// FMI 2.0 calling contract: `fmi2eventInfo` points to a writable struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(c, Call::NewDiscreteStates, |inst| {
            let Some(info) = fmi2eventInfo.as_mut() else {
                return null_arg(inst, Call::NewDiscreteStates, "fmi2eventInfo");
            };
            let (status, flags) = inst.new_discrete_states();
            // Inputs are held between settings: no time events. The states
            // change at a dancer's stop and at a break (LINES.md §2, §5).
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: flags.terminate_simulation.into(),
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: flags.states_changed.into(),
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            status
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(c, Call::EnterContinuousTimeMode, |inst| {
            inst.enter_continuous_time_mode()
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract: both flags point to writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: FMI contract on the pointers.
    unsafe {
        dispatch(c, Call::CompletedIntegratorStep, |inst| {
            let (Some(enter), Some(term)) = (enterEventMode.as_mut(), terminateSimulation.as_mut())
            else {
                return null_arg(
                    inst,
                    Call::CompletedIntegratorStep,
                    "enterEventMode or terminateSimulation",
                );
            };
            let (status, flags) = inst.completed_integrator_step();
            *enter = flags.enter_event_mode.into();
            *term = flags.terminate_simulation.into();
            status
        })
    }
}

/// Common body of the functions that fill an array of `n` Reals: the
/// array checked (`arg` names it), then `get` of the instance.
///
/// # Safety
/// `c` as for `dispatch`; `p` is NULL or holds `n` writable values.
unsafe fn fill_reals(
    c: fmi2Component,
    call: Call,
    p: *mut fmi2Real,
    n: usize,
    arg: &str,
    get: fn(&mut Instance, &mut [f64]) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller.
    unsafe {
        dispatch(c, call, |inst| match slice_mut(p, n) {
            Some(values) => get(inst, values),
            None => null_arg(inst, call, arg),
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract: `derivatives` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let (call, get) = (Call::GetDerivatives, Instance::get_derivatives);
    // SAFETY: FMI contract on the pointer.
    unsafe { fill_reals(c, call, derivatives, nx, "derivatives", get) }
}

/// # Safety
/// FMI 2.0 calling contract: `eventIndicators` holds `ni` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    let (call, get) = (Call::GetEventIndicators, Instance::get_event_indicators);
    // SAFETY: FMI contract on the pointer.
    unsafe { fill_reals(c, call, eventIndicators, ni, "eventIndicators", get) }
}

/// # Safety
/// FMI 2.0 calling contract: `x` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let (call, get) = (Call::GetContinuousStates, Instance::get_continuous_states);
    // SAFETY: FMI contract on the pointer.
    unsafe { fill_reals(c, call, x, nx, "x", get) }
}

/// # Safety
/// FMI 2.0 calling contract: `x_nominal` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    let (call, get) = (Call::GetNominalsOfContinuousStates, Instance::get_nominals);
    // SAFETY: FMI contract on the pointer.
    unsafe { fill_reals(c, call, x_nominal, nx, "x_nominal", get) }
}

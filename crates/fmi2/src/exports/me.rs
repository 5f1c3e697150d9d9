//! The Model Exchange functions (FMI 2.0 section 3.2): time, continuous
//! states, derivatives, event indicators and the event iteration. Each is
//! checked against the Model Exchange states of `state_machine` by `dispatch`, which also moves the
//! instance to the state the table names.

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use super::{dispatch, null_arg, slice, slice_mut};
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
            // Inputs are held between settings: no time events; the states
            // are continuous across events (no re-initialisation).
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: flags.terminate_simulation.into(),
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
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

/// # Safety
/// FMI 2.0 calling contract: `derivatives` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(c, Call::GetDerivatives, |inst| {
            match slice_mut(derivatives, nx) {
                Some(dx) => inst.get_derivatives(dx),
                None => null_arg(inst, Call::GetDerivatives, "derivatives"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract: `eventIndicators` holds `ni` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(c, Call::GetEventIndicators, |inst| {
            match slice_mut(eventIndicators, ni) {
                Some(z) => inst.get_event_indicators(z),
                None => null_arg(inst, Call::GetEventIndicators, "eventIndicators"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract: `x` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(c, Call::GetContinuousStates, |inst| {
            match slice_mut(x, nx) {
                Some(x) => inst.get_continuous_states(x),
                None => null_arg(inst, Call::GetContinuousStates, "x"),
            }
        })
    }
}

/// # Safety
/// FMI 2.0 calling contract: `x_nominal` holds `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: FMI contract on the pointer.
    unsafe {
        dispatch(
            c,
            Call::GetNominalsOfContinuousStates,
            |inst| match slice_mut(x_nominal, nx) {
                Some(x) => inst.get_nominals(x),
                None => null_arg(inst, Call::GetNominalsOfContinuousStates, "x_nominal"),
            },
        )
    }
}

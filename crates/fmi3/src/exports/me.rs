//! The Model Exchange functions (FMI 3.0 section 3.2): the core's
//! (`r2r_fmi2::instance`'s Model Exchange methods, the same work as the
//! FMI 2.0 face's), and fmi3UpdateDiscreteStates, which Co-Simulation's
//! Event Mode shares.

use super::{dispatch, null_arg, put, slice, slice_mut, OK};
use crate::state_machine::{Call, Kind};
use fmi_sys::fmi3::*;

const _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
const _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
const _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
const _: fmi3SetTimeTYPE = Some(fmi3SetTime);
const _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
const _: fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
const _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
const _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
const _: fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
const _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
const _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: FMI contract: each pointer NULL or writable.
    unsafe {
        dispatch(
            instance,
            Call::UpdateDiscreteStates,
            "fmi3UpdateDiscreteStates",
            |inst| {
                // One update settles every switch (the core's
                // fmi2NewDiscreteStates): no second pass is needed.
                let (status, flags) = match inst.kind {
                    Kind::ModelExchange => {
                        let (s, f) = inst.core.new_discrete_states();
                        (s as fmi3Status, (f.terminate_simulation, f.states_changed))
                    }
                    Kind::CoSimulation => (OK, (inst.core.terminated(), false)),
                };
                put(discreteStatesNeedUpdate, false);
                put(terminateSimulation, flags.0);
                put(nominalsOfContinuousStatesChanged, false);
                put(valuesOfContinuousStatesChanged, flags.1);
                put(nextEventTimeDefined, false);
                put(nextEventTime, 0.0);
                status
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::EnterContinuousTimeMode,
            "fmi3EnterContinuousTimeMode",
            |inst| inst.core.enter_continuous_time_mode() as fmi3Status,
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::CompletedIntegratorStep,
            "fmi3CompletedIntegratorStep",
            |inst| {
                let (s, f) = inst.core.completed_integrator_step();
                put(enterEventMode, f.enter_event_mode);
                put(terminateSimulation, f.terminate_simulation);
                s as fmi3Status
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::SetTime, "fmi3SetTime", |inst| {
            inst.core.set_time(time) as fmi3Status
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetContinuousStates";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::SetContinuousStates, F, |inst| {
            let Some(x) = slice(continuousStates, nContinuousStates) else {
                return null_arg(inst, F, "continuousStates");
            };
            inst.core.set_continuous_states(x) as fmi3Status
        })
    }
}

/// The body of the getters of one vector of the Model Exchange core.
///
/// # Safety
/// `p` is NULL or holds `n` writable values.
unsafe fn vector(
    instance: fmi3Instance,
    call: Call,
    name: &str,
    (p, n): (*mut fmi3Float64, usize),
    f: impl FnOnce(&mut r2r_fmi2::instance::Instance, &mut [f64]) -> u32,
) -> fmi3Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(instance, call, name, |inst| {
            let Some(out) = slice_mut(p, n) else {
                return null_arg(inst, name, "the output vector");
            };
            f(&mut inst.core, out) as fmi3Status
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        vector(
            instance,
            Call::GetDerivatives,
            "fmi3GetContinuousStateDerivatives",
            (derivatives, nContinuousStates),
            |c, out| c.get_derivatives(out),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        vector(
            instance,
            Call::GetEventIndicators,
            "fmi3GetEventIndicators",
            (eventIndicators, nEventIndicators),
            |c, out| c.get_event_indicators(out),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        vector(
            instance,
            Call::GetContinuousStates,
            "fmi3GetContinuousStates",
            (continuousStates, nContinuousStates),
            |c, out| c.get_continuous_states(out),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        vector(
            instance,
            Call::GetNominals,
            "fmi3GetNominalsOfContinuousStates",
            (nominals, nContinuousStates),
            |c, out| c.get_nominals(out),
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::GetNumbers,
            "fmi3GetNumberOfEventIndicators",
            |inst| {
                put(nEventIndicators, inst.core.declared_indicators());
                OK
            },
        )
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        dispatch(
            instance,
            Call::GetNumbers,
            "fmi3GetNumberOfContinuousStates",
            |inst| {
                put(nContinuousStates, inst.core.declared_states());
                OK
            },
        )
    }
}

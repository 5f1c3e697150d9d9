//! The Co-Simulation functions (FMI 3.0 section 4.2): fmi3DoStep on the
//! core's stepping (the FMI 2.0 face's, so the results are its bits),
//! fmi3EnterStepMode and fmi3GetOutputDerivatives.

use super::{dispatch, null_arg, put, slice, slice_mut, OK, WARNING};
use crate::state_machine::Call;
use fmi_sys::fmi3::*;
use r2r_fmi2::instance::DISCARD;

const _: fmi3DoStepTYPE = Some(fmi3DoStep);
const _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
const _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: FMI contract: each pointer NULL or writable.
    unsafe {
        dispatch(instance, Call::DoStep, "fmi3DoStep", |inst| {
            let mode = inst.cosim;
            // Switches are located (and, with early return, stepped to)
            // when the importer wants to hear of them.
            let locate = mode.early_return_allowed || mode.event_mode_used;
            let t_end = inst.core.current_time() + communicationStepSize;
            let (mut t_c, mut h) = (currentCommunicationPoint, communicationStepSize);
            let (mut early, mut event) = (false, false);
            let mut status;
            loop {
                let (s, crossed) = inst.core.step(t_c, h, locate);
                status = s as fmi3Status;
                event |= crossed;
                let stopped = crossed && inst.core.current_time() < t_end;
                if !stopped || (status != OK && status != WARNING) {
                    break;
                }
                // Stopped at a switch inside the step. Returning there is
                // the FMU's choice only with earlyReturnAllowed; the
                // importer's callback, if any, is asked first.
                let mut requested = mode.early_return_allowed;
                if let Some(update) = mode.intermediate_update {
                    let mut t_req = 0.0;
                    requested = false;
                    update(
                        mode.env,
                        inst.core.current_time(),
                        false,
                        false,
                        true,
                        true,
                        &mut requested,
                        &mut t_req,
                    );
                }
                if requested {
                    early = true;
                    break;
                }
                t_c = inst.core.current_time();
                h = t_end - t_c;
            }
            // A switch is an event for an importer in event mode (it then
            // enters Event Mode and fmi3UpdateDiscreteStates, which has
            // nothing left to do: the core applied the switch).
            put(eventHandlingNeeded, mode.event_mode_used && event);
            // The run ended inside the step (a winder at its core, a state
            // not finite): fmi3Discard, and the importer should terminate.
            put(terminateSimulation, status == DISCARD as fmi3Status);
            put(earlyReturn, early);
            put(lastSuccessfulTime, inst.core.last_successful_time());
            status
        })
    }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract.
    unsafe { dispatch(instance, Call::EnterStepMode, "fmi3EnterStepMode", |_| OK) }
}

/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    // SAFETY: FMI contract.
    unsafe {
        dispatch(instance, Call::GetOutputDerivatives, F, |inst| {
            let (Some(vrs), Some(ords), Some(out)) = (
                slice(valueReferences, nValueReferences),
                slice(orders, nValueReferences),
                slice_mut(values, nValues),
            ) else {
                return null_arg(inst, F, "valueReferences, orders or values");
            };
            inst.output_derivatives(F, vrs, ords, out)
        })
    }
}

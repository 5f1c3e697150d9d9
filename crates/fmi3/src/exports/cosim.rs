//! The Co-Simulation functions (FMI 3.0 section 4.2): fmi3DoStep on the
//! core's stepping (the FMI 2.0 face's, so the results are its bits),
//! fmi3EnterStepMode and fmi3GetOutputDerivatives.

use super::{dispatch, null_arg, put, slice, slice_mut, OK};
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
            let status = inst
                .core
                .do_step(currentCommunicationPoint, communicationStepSize);
            put(eventHandlingNeeded, false);
            // The run ended inside the step (a winder at its core, a state
            // not finite): fmi3Discard, and the importer should terminate.
            put(terminateSimulation, status == DISCARD);
            put(earlyReturn, false);
            put(lastSuccessfulTime, inst.core.last_successful_time());
            status as fmi3Status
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
            if nValues != nValueReferences {
                return inst.error(&format!(
                    "{F}: nValues = {nValues}: the output derivatives are of scalar outputs, one value each ({nValueReferences})"
                ));
            }
            inst.core.output_derivatives(vrs, ords, out) as fmi3Status
        })
    }
}

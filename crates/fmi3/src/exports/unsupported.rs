//! The functions for variable types and features this FMU does not have
//! (Float32, the 8/16/32/64-bit integers but Int32 and UInt64, String,
//! Binary, clocks, intervals, shifts, Scheduled Execution): each exists,
//! as FMI 3.0 requires of every binary, and refuses with fmi3Error and a
//! message naming itself.

use super::{dispatch, ERROR};
use crate::state_machine::Call;
use fmi_sys::fmi3::*;
use std::ptr;

/// Refuses `name` on `instance`.
///
/// # Safety
/// `instance` is NULL or an instance of this library.
unsafe fn refuse(instance: fmi3Instance, name: &str, what: &str) -> fmi3Status {
    // SAFETY: the caller's contract.
    unsafe {
        dispatch(instance, Call::Unsupported, name, |inst| {
            inst.error(&format!("{name}: {what}"))
        })
    }
}

/// Exports getters or setters of a type this FMU has no variable of.
macro_rules! no_variables_of {
    ($($f:ident: $ty:ident = ($($arg:ident: $t:ty),*);)*) => {$(
        const _: $ty = Some($f);
        /// # Safety
        /// FMI 3.0 calling contract.
        #[no_mangle]
        pub unsafe extern "C" fn $f(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            let _ = ($($arg),*);
            // SAFETY: FMI contract.
            unsafe { refuse(instance, stringify!($f), "this FMU has no variable of this type (its types: Float64, Int32, Boolean, UInt64)") }
        }
    )*};
}

type Vr = *const fmi3ValueReference;

no_variables_of! {
    fmi3GetFloat32: fmi3GetFloat32TYPE = (vr: Vr, nvr: usize, v: *mut fmi3Float32, n: usize);
    fmi3GetInt8: fmi3GetInt8TYPE = (vr: Vr, nvr: usize, v: *mut fmi3Int8, n: usize);
    fmi3GetUInt8: fmi3GetUInt8TYPE = (vr: Vr, nvr: usize, v: *mut fmi3UInt8, n: usize);
    fmi3GetInt16: fmi3GetInt16TYPE = (vr: Vr, nvr: usize, v: *mut fmi3Int16, n: usize);
    fmi3GetUInt16: fmi3GetUInt16TYPE = (vr: Vr, nvr: usize, v: *mut fmi3UInt16, n: usize);
    fmi3GetUInt32: fmi3GetUInt32TYPE = (vr: Vr, nvr: usize, v: *mut fmi3UInt32, n: usize);
    fmi3GetInt64: fmi3GetInt64TYPE = (vr: Vr, nvr: usize, v: *mut fmi3Int64, n: usize);
    fmi3GetString: fmi3GetStringTYPE = (vr: Vr, nvr: usize, v: *mut fmi3String, n: usize);
    fmi3GetBinary: fmi3GetBinaryTYPE = (vr: Vr, nvr: usize, sizes: *mut usize, v: *mut fmi3Binary, n: usize);
    fmi3GetClock: fmi3GetClockTYPE = (vr: Vr, nvr: usize, v: *mut fmi3Clock);
    fmi3SetFloat32: fmi3SetFloat32TYPE = (vr: Vr, nvr: usize, v: *const fmi3Float32, n: usize);
    fmi3SetInt8: fmi3SetInt8TYPE = (vr: Vr, nvr: usize, v: *const fmi3Int8, n: usize);
    fmi3SetUInt8: fmi3SetUInt8TYPE = (vr: Vr, nvr: usize, v: *const fmi3UInt8, n: usize);
    fmi3SetInt16: fmi3SetInt16TYPE = (vr: Vr, nvr: usize, v: *const fmi3Int16, n: usize);
    fmi3SetUInt16: fmi3SetUInt16TYPE = (vr: Vr, nvr: usize, v: *const fmi3UInt16, n: usize);
    fmi3SetUInt32: fmi3SetUInt32TYPE = (vr: Vr, nvr: usize, v: *const fmi3UInt32, n: usize);
    fmi3SetInt64: fmi3SetInt64TYPE = (vr: Vr, nvr: usize, v: *const fmi3Int64, n: usize);
    fmi3SetString: fmi3SetStringTYPE = (vr: Vr, nvr: usize, v: *const fmi3String, n: usize);
    fmi3SetBinary: fmi3SetBinaryTYPE = (vr: Vr, nvr: usize, sizes: *const usize, v: *const fmi3Binary, n: usize);
    fmi3SetClock: fmi3SetClockTYPE = (vr: Vr, nvr: usize, v: *const fmi3Clock);
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE = (vr: Vr, nvr: usize, v: *mut fmi3Float64, q: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE = (vr: Vr, nvr: usize, c: *mut fmi3UInt64, r: *mut fmi3UInt64, q: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE = (vr: Vr, nvr: usize, v: *mut fmi3Float64);
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE = (vr: Vr, nvr: usize, c: *mut fmi3UInt64, r: *mut fmi3UInt64);
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE = (vr: Vr, nvr: usize, v: *const fmi3Float64);
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE = (vr: Vr, nvr: usize, c: *const fmi3UInt64, r: *const fmi3UInt64);
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE = (vr: Vr, nvr: usize, v: *const fmi3Float64);
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE = (vr: Vr, nvr: usize, c: *const fmi3UInt64, r: *const fmi3UInt64);
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE = ();
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE = (clock: fmi3ValueReference, t: fmi3Float64);
}

const _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);

/// Scheduled Execution is not declared: no instance.
///
/// # Safety
/// FMI 3.0 calling contract.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        lockPreemption,
        unlockPreemption,
        clockUpdate,
    );
    if let Some(f) = logMessage {
        let msg =
            c"fmi3InstantiateScheduledExecution: this FMU does not provide Scheduled Execution";
        // SAFETY: the importer's callback and environment.
        let _ = std::panic::catch_unwind(|| unsafe {
            f(
                instanceEnvironment,
                ERROR,
                c"logStatusError".as_ptr(),
                msg.as_ptr(),
            )
        });
    }
    ptr::null_mut()
}

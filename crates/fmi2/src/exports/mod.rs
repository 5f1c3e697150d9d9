//! The exported FMI 2.0 functions (Co-Simulation and Model Exchange). Each is a few lines: turn
//! C pointers into Rust values, check the state machine, call the instance
//! method, all inside `catch_unwind` so that no panic crosses the C ABI.
//! The `const _` lines below make any signature mismatch with the FMI 2.0
//! types of `fmi-sys` a compile error. The functions are split by job:
//! `common` (instantiation, setup, initialization, reset), `getset`
//! (values), `state` (FMU states), `cosim` (stepping and status), `me`
//! (Model Exchange: time, states, derivatives, events); this file
//! holds what they share.

// Function and parameter names are the standard's.
#![allow(non_snake_case, non_upper_case_globals)]

use super::fmu_state::FmuState;
use super::instance::{Instance, Kind, ERROR, FATAL, OK};
use super::logger::Category;
use super::state_machine::{self as sm, Call, FmiState, MeState};
use fmi_sys::fmi2::*;
use r2r_interface::{Value, VarType};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Marks our FMU state allocations, so a foreign pointer is refused.
pub(super) const STATE_TAG: u64 = 0x5232_5257_5354_4154;

/// What an `fmi2FMUstate` points to.
pub(super) struct StateBox {
    pub(super) tag: u64,
    pub(super) guid: String,
    pub(super) state: FmuState,
}

pub(super) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Where `call` leads on `inst` if legal (None: the state does not
/// change), or the log message: checked against the table's states of the
/// kind the instance was instantiated as.
fn legality(inst: &Instance, call: Call) -> Result<Option<MeState>, String> {
    match inst.kind {
        Kind::CoSimulation => sm::check_cs(call, inst.state).map(|()| None),
        Kind::ModelExchange => {
            let next = sm::check_me(call, inst.me_state)?;
            Ok((next != inst.me_state).then_some(next))
        }
    }
}

fn enter_error_state(inst: &mut Instance, fatal: bool) {
    if fatal {
        inst.state = FmiState::Fatal;
        inst.me_state = MeState::Fatal;
    } else {
        if inst.state != FmiState::Fatal {
            inst.state = FmiState::Error;
        }
        if inst.me_state != MeState::Fatal {
            inst.me_state = MeState::Error;
        }
    }
}

/// Runs `f` on the instance behind `c` when `call` is legal in its state
/// (the table of the kind it was instantiated as).
/// fmi2Error moves the instance to the error state, fmi2Fatal (and any
/// panic, caught here) to the fatal state.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not freed.
pub(super) unsafe fn dispatch(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller (FMI: c comes from fmi2Instantiate).
    let Some(inst) = (unsafe { (c as *mut Instance).as_mut() }) else {
        return ERROR;
    };
    let next = match legality(inst, call) {
        Ok(next) => next,
        Err(msg) => {
            inst.logger.log(ERROR, Category::StatusError, &msg);
            enter_error_state(inst, false);
            return ERROR;
        }
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => {
            if status == ERROR {
                enter_error_state(inst, false);
            } else if status == FATAL {
                enter_error_state(inst, true);
            } else if let Some(next) = next {
                inst.me_state = next;
            }
            status
        }
        Err(payload) => {
            enter_error_state(inst, true);
            let msg = format!(
                "{}: internal error: {}",
                sm::name(call),
                panic_text(&*payload)
            );
            // The logger itself could be what panicked: contain a second panic too.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.logger.log(FATAL, Category::StatusFatal, &msg)
            }));
            FATAL
        }
    }
}

/// `n` values at `p`, or None for a NULL pointer with `n > 0` (the FMI
/// 3.0 face's too: its pointers follow the same contract).
///
/// # Safety
/// `p` is NULL or points to `n` valid values.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: guaranteed by the caller.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// `p` is NULL or points to `n` writable values.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: guaranteed by the caller.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// # Safety
/// `s` is NULL or a NUL-terminated string.
pub unsafe fn text(s: fmi2String) -> Option<String> {
    // SAFETY: guaranteed by the caller.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

pub(super) fn null_arg(inst: &Instance, call: Call, arg: &str) -> fmi2Status {
    inst.error(&format!("{}: {arg} is NULL", sm::name(call)))
}

/// Common body of fmi2GetReal/Integer/Boolean.
///
/// # Safety
/// FMI pointer contract: `vr` and `value` hold `nvr` elements.
pub(super) unsafe fn get_values<T>(
    c: fmi2Component,
    call: Call,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(Value) -> T,
) -> fmi2Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, call, |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return null_arg(inst, call, "vr or value");
            };
            match inst.get(sm::name(call), vrs, ty) {
                Ok(values) => {
                    for (o, v) in out.iter_mut().zip(values) {
                        *o = convert(v);
                    }
                    OK
                }
                Err(status) => status,
            }
        })
    }
}

/// Common body of fmi2SetReal/Integer/Boolean.
///
/// # Safety
/// FMI pointer contract: `vr` and `value` hold `nvr` elements.
pub(super) unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    call: Call,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    // SAFETY: see the function's contract.
    unsafe {
        dispatch(c, call, |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(value, nvr)) else {
                return null_arg(inst, call, "vr or value");
            };
            let vals: Vec<Value> = vals.iter().map(|&v| convert(v)).collect();
            inst.set(sm::name(call), vrs, &vals, ty)
        })
    }
}

/// The FmuState behind an `fmi2FMUstate`, checked to be one of ours and of
/// this machine.
///
/// # Safety
/// `s` is NULL or a pointer from fmi2GetFMUstate / fmi2DeSerializeFMUstate.
pub(super) unsafe fn state_ref<'a>(
    inst: &Instance,
    call: Call,
    s: fmi2FMUstate,
) -> Result<&'a mut StateBox, fmi2Status> {
    // SAFETY: guaranteed by the caller.
    match unsafe { (s as *mut StateBox).as_mut() } {
        None => Err(null_arg(inst, call, "FMUstate")),
        Some(b) if b.tag != STATE_TAG => Err(inst.error(&format!(
            "{}: FMUstate is not a state of this FMU",
            sm::name(call)
        ))),
        Some(b) if b.guid != inst.guid() => Err(inst.error(&format!(
            "{}: FMUstate belongs to another machine (GUID {})",
            sm::name(call),
            b.guid
        ))),
        Some(b) => Ok(b),
    }
}

/// Stores `state` in `*slot`, reusing a previous allocation of ours.
///
/// # Safety
/// `slot` points to NULL or to a state of this FMU.
pub(super) unsafe fn store_state(
    inst: &Instance,
    call: Call,
    slot: *mut fmi2FMUstate,
    state: FmuState,
) -> fmi2Status {
    // SAFETY: guaranteed by the caller.
    let Some(slot) = (unsafe { slot.as_mut() }) else {
        return null_arg(inst, call, "FMUstate");
    };
    if slot.is_null() {
        let b = Box::new(StateBox {
            tag: STATE_TAG,
            guid: inst.guid().to_string(),
            state,
        });
        *slot = Box::into_raw(b) as fmi2FMUstate;
        return OK;
    }
    // SAFETY: `*slot` is a state returned earlier (FMI contract).
    match unsafe { state_ref(inst, call, *slot) } {
        Ok(b) => {
            b.state = state;
            OK
        }
        Err(status) => status,
    }
}

mod common;
mod cosim;
mod getset;
mod me;
mod state;

pub use common::*;
pub use cosim::*;
pub use getset::*;
pub use me::*;
pub use state::*;

const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: fmi2TerminateTYPE = Some(fmi2Terminate);
const _: fmi2ResetTYPE = Some(fmi2Reset);
const _: fmi2GetRealTYPE = Some(fmi2GetReal);
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: fmi2GetStringTYPE = Some(fmi2GetString);
const _: fmi2SetRealTYPE = Some(fmi2SetReal);
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: fmi2SetStringTYPE = Some(fmi2SetString);
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
const _: fmi2DoStepTYPE = Some(fmi2DoStep);
const _: fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
const _: fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);
const _: fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
const _: fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
const _: fmi2SetTimeTYPE = Some(fmi2SetTime);
const _: fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
const _: fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
const _: fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
const _: fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
const _: fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logger::Logger;
    use r2r_core::machine::Machine;
    use std::ptr;

    #[test]
    fn a_panic_becomes_fmi2_fatal_and_only_free_remains_legal() {
        let m = Machine::preset("one_span").expect("preset");
        // SAFETY: no callback: nothing is ever called.
        let logger = unsafe { Logger::new(None, ptr::null_mut(), "t", true) };
        let inst = Instance::new(logger, m);
        let c = Box::into_raw(Box::new(inst)) as fmi2Component;
        // SAFETY: c is a live instance pointer throughout.
        unsafe {
            let status = dispatch(c, Call::SetupExperiment, |_| panic!("boom"));
            assert_eq!(status, FATAL);
            assert_eq!((*(c as *mut Instance)).state, FmiState::Fatal);
            assert_eq!(fmi2Reset(c), ERROR);
            assert_eq!((*(c as *mut Instance)).state, FmiState::Fatal);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn each_kind_is_checked_against_its_own_table() {
        let m = Machine::preset("one_span").expect("preset");
        // SAFETY: no callback: nothing is ever called.
        let logger = |n| unsafe { Logger::new(None, ptr::null_mut(), n, true) };
        let me = Instance::of_kind(logger("me"), m.clone(), Kind::ModelExchange);
        let cs = Instance::of_kind(logger("cs"), m, Kind::CoSimulation);
        let me = Box::into_raw(Box::new(me)) as fmi2Component;
        let cs = Box::into_raw(Box::new(cs)) as fmi2Component;
        // SAFETY: live instance pointers throughout.
        unsafe {
            for c in [me, cs] {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(fmi2ExitInitializationMode(c), OK);
            }
            assert_eq!((*(me as *mut Instance)).me_state, MeState::EventMode);
            assert_eq!(fmi2EnterContinuousTimeMode(me), OK);
            assert_eq!(
                (*(me as *mut Instance)).me_state,
                MeState::ContinuousTimeMode
            );
            assert_eq!(fmi2SetTime(me, 1e-3), OK);
            // Co-Simulation calls on ME, ME calls on CS: errors.
            assert_eq!(fmi2DoStep(me, 0.0, 1e-3, 1), ERROR);
            assert_eq!((*(me as *mut Instance)).me_state, MeState::Error);
            assert_eq!(fmi2SetTime(cs, 1e-3), ERROR);
            assert_eq!((*(cs as *mut Instance)).state, FmiState::Error);
            fmi2FreeInstance(me);
            fmi2FreeInstance(cs);
        }
    }

    /// A break under ME (LINES.md §5): fmi2NewDiscreteStates breaks the
    /// span whose tension is past `sigma_break*A`, says the states changed
    /// (its `T~` is 0), once; fmi2Reset brings the span back.
    #[test]
    fn a_break_changes_the_continuous_states_once_and_reset_undoes_it() {
        use crate::instance::WARNING;
        let text = include_str!("../../../../modelDescription/dancer_line.toml").replacen(
            "sigma_break = 400e6",
            "sigma_break = 1.6e6",
            1,
        );
        let m = Machine::from_toml(&text).expect("machine");
        let last = m.spans.len() - 1;
        // SAFETY: no callback: nothing is ever called.
        let logger = unsafe { Logger::new(None, ptr::null_mut(), "me", true) };
        let inst = Instance::of_kind(logger, m, Kind::ModelExchange);
        let c = Box::into_raw(Box::new(inst)) as fmi2Component;
        let inst = |c: fmi2Component| c as *mut Instance;
        // The broken flag and the state index of the last span's `T~`.
        // SAFETY: c is a live instance pointer throughout.
        let probe = |c: fmi2Component| unsafe {
            let ex = (*inst(c)).running_exchange().expect("running");
            (
                ex.model().modes().broken[last],
                ex.model().layout().tension(last),
                ex.state_len(),
            )
        };
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        // SAFETY: live instance pointer and buffers of the sizes given.
        unsafe {
            for _ in 0..2 {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(fmi2ExitInitializationMode(c), OK);
                assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
                assert_eq!(info.valuesOfContinuousStatesChanged, 0);
                let (broken, at, n) = probe(c);
                assert!(!broken);
                assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
                let mut x = vec![0.0; n];
                assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), n), OK);
                // 50 N against the limit 1.6e6 Pa * 2.75e-5 m2 = 44 N.
                x[at] = 50.0;
                assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), n), OK);
                assert_eq!(fmi2EnterEventMode(c), OK);
                // A warning: the break.
                assert_eq!(fmi2NewDiscreteStates(c, &mut info), WARNING);
                assert_eq!(info.valuesOfContinuousStatesChanged, 1);
                assert!(probe(c).0);
                assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), n), OK);
                assert_eq!(x[at], 0.0);
                // Once: the next pass has nothing to do.
                assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
                assert_eq!(info.valuesOfContinuousStatesChanged, 0);
                assert_eq!(fmi2Reset(c), OK);
            }
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_instance_is_an_error_not_a_crash() {
        // SAFETY: NULL is handled before any dereference.
        unsafe {
            assert_eq!(fmi2DoStep(ptr::null_mut(), 0.0, 1.0, 0), ERROR);
            fmi2FreeInstance(ptr::null_mut());
        }
    }
}

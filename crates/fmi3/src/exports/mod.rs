//! The exported FMI 3.0 functions. Each is a few lines: turn C pointers
//! into Rust values, check the state machine (`crate::state_machine`),
//! call the instance, all inside `catch_unwind` so that no panic crosses
//! the C ABI. The `const _` lines make any signature mismatch with the
//! FMI 3.0 types of `fmi-sys` a compile error. Split by job: `common`
//! (instantiation, modes, reset), `getset` (values), `me` (Model
//! Exchange), `cosim` (stepping), `state` (FMU states and derivatives),
//! `dependencies` (per-element variable dependencies), `unsupported` (clocks, strings, binaries: this FMU has none).

// Function and parameter names are the standard's.
#![allow(non_snake_case)]

use crate::instance::{Instance, Status};
use crate::state_machine::{self as sm, Call, State};
use fmi_sys::fmi3::*;
use r2r_fmi2::logger::Category;
use std::panic::{catch_unwind, AssertUnwindSafe};

mod common;
mod cosim;
mod dependencies;
mod getset;
mod me;
mod state;
mod unsupported;

pub use common::*;
pub use cosim::*;
pub use dependencies::*;
pub use getset::*;
pub use me::*;
pub use state::*;
pub use unsupported::*;

pub(crate) const OK: Status = fmi3Status_fmi3OK;
pub(crate) const WARNING: Status = fmi3Status_fmi3Warning;
pub(crate) const ERROR: Status = fmi3Status_fmi3Error;
pub(crate) const FATAL: Status = fmi3Status_fmi3Fatal;

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c` when `call` is legal in its state;
/// on success the state moves where the table says (or where `f` put it).
/// fmi3Error moves the instance to Error, fmi3Fatal and any panic (caught
/// here) to Fatal.
///
/// # Safety
/// `c` is NULL or a pointer returned by an fmi3Instantiate function and
/// not freed.
pub(crate) unsafe fn dispatch(
    c: fmi3Instance,
    call: Call,
    name: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> Status {
    // SAFETY: guaranteed by the caller (c comes from fmi3Instantiate*).
    let Some(inst) = (unsafe { (c as *mut Instance).as_mut() }) else {
        return ERROR;
    };
    let next = match sm::check(call, inst.kind, inst.state, name) {
        Ok(next) => next,
        Err(msg) => {
            inst.error(&msg);
            if inst.state != State::Fatal {
                inst.state = State::Error;
            }
            inst.sync_me_state();
            return ERROR;
        }
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => {
            if status == ERROR {
                inst.state = State::Error;
            } else if status == FATAL {
                inst.state = State::Fatal;
            } else if let Some(next) = next {
                inst.state = next;
            }
            inst.sync_me_state();
            status
        }
        Err(payload) => {
            inst.state = State::Fatal;
            let msg = format!("{name}: internal error: {}", panic_text(&*payload));
            // The logger itself could be what panicked: contain a second panic too.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.core
                    .logger
                    .log(FATAL as _, Category::StatusFatal, &msg)
            }));
            FATAL
        }
    }
}

// The pointer helpers of the FMI 2.0 face: the same C contract.
pub(crate) use r2r_fmi2::exports::{slice, slice_mut, text};

/// Writes `value` through `p` when it is not NULL.
///
/// # Safety
/// `p` is NULL or valid for a write.
pub(crate) unsafe fn put<T>(p: *mut T, value: T) {
    // SAFETY: guaranteed by the caller.
    if let Some(r) = unsafe { p.as_mut() } {
        *r = value;
    }
}

pub(crate) fn null_arg(inst: &Instance, name: &str, arg: &str) -> Status {
    inst.error(&format!("{name}: {arg} is NULL"))
}

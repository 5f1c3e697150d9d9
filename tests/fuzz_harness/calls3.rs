//! The FMI 3.0 call-sequence target: an `arbitrary`-decoded script of FMI
//! 3.0 calls on one Co-Simulation or Model Exchange instance of a preset
//! (`r2r_fmi3::fmi3Xxx`, as an importer calls them): Configuration Mode
//! and the structural parameters with any value, values of any reference
//! and any count (arrays included), steps of any size, event mode, FMU
//! states got, set, serialized (whole or cut) and deserialized, reset;
//! directional and adjoint derivatives of any reference (arrays included)
//! with any count, and variable dependencies of any reference.
//!
//! The oracle is FMI 3.0's state machine as FMU.md and
//! crates/fmi3/src/state_machine.rs state it, kept here independently:
//! nothing returns fmi3Fatal (a caught panic), a call out of its states is
//! fmi3Error, after fmi3Error only fmi3Reset brings the instance back, and
//! after fmi3Reset the instance runs as a new one.

use super::calls::Real;
use super::*;
use arbitrary::{Arbitrary, Unstructured};
use fmi_sys::fmi3::{fmi3FMUState, fmi3Instance, fmi3Status};
use r2r_fmi3 as fmi3;
use std::ffi::CString;

const MAX_OPS: usize = 96;
const MAX_STEP: f64 = 2e-3;

const OK3: fmi3Status = 0;
const ERROR3: fmi3Status = 3;
const FATAL3: fmi3Status = 4;

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Op {
    EnterConfig,
    ExitConfig,
    SetN(i16),
    SetNodes(u16),
    EnterInit {
        tolerance: Option<Real>,
    },
    ExitInit,
    /// Any value reference (modulo the FMU's count plus some), any count.
    GetF64 {
        vr: u16,
        extra: i8,
    },
    SetF64 {
        vr: u16,
        x: Real,
    },
    DoStep {
        h: Real,
    },
    EnterEventMode,
    UpdateDiscrete,
    EnterStepMode,
    EnterContinuous,
    GetState,
    SetState,
    Serialize {
        cut: u16,
    },
    Terminate,
    Reset,
    /// One unknown along one known, any count of sensitivities (directional)
    /// or seeds (adjoint).
    Derivative {
        unknown: u16,
        known: u16,
        extra: i8,
        adjoint: bool,
    },
    /// fmi3GetNumberOfVariableDependencies, then fmi3GetVariableDependencies
    /// with that count (or one more).
    Dependencies {
        vr: u16,
        off: bool,
    },
}

#[derive(Arbitrary, Debug)]
pub struct Script {
    preset: u8,
    me: bool,
    ops: Vec<Op>,
}

unsafe extern "C" fn quiet(
    _env: fmi_sys::fmi3::fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi_sys::fmi3::fmi3String,
    _message: fmi_sys::fmi3::fmi3String,
) {
}

/// Runs one script; panics (the fuzzer's finding) when the oracle fails.
pub fn run(data: &[u8]) {
    let Ok(script) = Script::arbitrary(&mut Unstructured::new(data)) else {
        return;
    };
    let name = PRESETS[usize::from(script.preset) % PRESETS.len()];
    let Some(machine) = Machine::preset(name) else {
        return;
    };
    let dir = resources(&machine.to_toml(), &format!("fmi3-{name}"));
    let path = CString::new(format!("{}/", dir.display())).expect("path");
    let token = CString::new(r2r_interface::fmu_token3(&machine)).expect("token");
    let inst_name = CString::new("fuzz3").expect("name");
    // SAFETY: valid strings, a logger that reads nothing.
    let c: fmi3Instance = unsafe {
        if script.me {
            fmi3::fmi3InstantiateModelExchange(
                inst_name.as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                true,
                std::ptr::null_mut(),
                Some(quiet),
            )
        } else {
            fmi3::fmi3InstantiateCoSimulation(
                inst_name.as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                true,
                true,
                true,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(quiet),
                None,
            )
        }
    };
    assert!(!c.is_null(), "{name}: instantiation failed");
    let vars = r2r_interface::VariableTable::new(&machine)
        .variables()
        .len() as u32;
    let mut state: fmi3FMUState = std::ptr::null_mut();
    let (mut t, mut error) = (0.0, false);
    // Whether the state held was taken in Error (setting it back leaves the
    // instance there).
    let mut state_in_error = false;
    for op in script.ops.iter().take(MAX_OPS) {
        let mut n = 0usize;
        // SAFETY: a live instance; every buffer sized as passed.
        let status = unsafe {
            match *op {
                Op::EnterConfig => fmi3::fmi3EnterConfigurationMode(c),
                Op::ExitConfig => fmi3::fmi3ExitConfigurationMode(c),
                Op::SetN(k) => {
                    let vr = 1 + vars; // not n: a wrong reference is an error too
                    let n_vr = r2r_interface::VariableTable::new(&machine)
                        .by_name("n")
                        .map_or(vr, |v| v.vr);
                    let x = i32::from(k);
                    fmi3::fmi3SetInt32(c, &n_vr, 1, &x, 1)
                }
                Op::SetNodes(k) => {
                    let vr = vars + 1;
                    let x = u64::from(k);
                    fmi3::fmi3SetUInt64(c, &vr, 1, &x, 1)
                }
                Op::EnterInit { tolerance } => {
                    let tol = tolerance.map(Real::get);
                    fmi3::fmi3EnterInitializationMode(
                        c,
                        tol.is_some(),
                        tol.unwrap_or(0.0),
                        0.0,
                        false,
                        0.0,
                    )
                }
                Op::ExitInit => fmi3::fmi3ExitInitializationMode(c),
                Op::GetF64 { vr, extra } => {
                    let vr = u32::from(vr) % (vars + 64);
                    n = (1 + i64::from(extra)).clamp(0, 6000) as usize;
                    let mut v = vec![0.0; n];
                    fmi3::fmi3GetFloat64(c, &vr, 1, v.as_mut_ptr(), n)
                }
                Op::SetF64 { vr, x } => {
                    let vr = u32::from(vr) % (vars + 64);
                    let x = x.get();
                    fmi3::fmi3SetFloat64(c, &vr, 1, &x, 1)
                }
                Op::DoStep { h } => {
                    let h = h.get().min(MAX_STEP);
                    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let s =
                        fmi3::fmi3DoStep(c, t, h, true, &mut e, &mut term, &mut early, &mut last);
                    if s <= 1 {
                        t = last;
                    }
                    s
                }
                Op::EnterEventMode => fmi3::fmi3EnterEventMode(c),
                Op::UpdateDiscrete => {
                    let (mut a, mut b, mut d, mut e, mut f, mut g) =
                        (false, false, false, false, false, 0.0);
                    fmi3::fmi3UpdateDiscreteStates(
                        c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut g,
                    )
                }
                Op::EnterStepMode => fmi3::fmi3EnterStepMode(c),
                Op::EnterContinuous => fmi3::fmi3EnterContinuousTimeMode(c),
                Op::GetState => fmi3::fmi3GetFMUState(c, &mut state),
                Op::SetState if state.is_null() => OK3,
                Op::SetState => fmi3::fmi3SetFMUState(c, state),
                Op::Serialize { .. } if state.is_null() => OK3,
                Op::Serialize { cut } => {
                    let mut size = 0;
                    let s = fmi3::fmi3SerializedFMUStateSize(c, state, &mut size);
                    if s != OK3 {
                        s
                    } else {
                        let mut bytes = vec![0u8; size];
                        let s = fmi3::fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size);
                        let keep = size.saturating_sub(usize::from(cut) % 4);
                        let mut back = std::ptr::null_mut();
                        let d = fmi3::fmi3DeserializeFMUState(c, bytes.as_ptr(), keep, &mut back);
                        // A whole buffer reads back; a cut one is refused.
                        if s == OK3 && keep == size && !error {
                            assert_eq!(d, OK3, "{name}: a whole serialized state refused");
                        }
                        if keep < size {
                            assert_eq!(d, ERROR3, "{name}: a cut state accepted");
                        }
                        if !back.is_null() {
                            fmi3::fmi3FreeFMUState(c, &mut back);
                        }
                        d
                    }
                }
                Op::Terminate => fmi3::fmi3Terminate(c),
                Op::Reset => fmi3::fmi3Reset(c),
                Op::Derivative {
                    unknown,
                    known,
                    extra,
                    adjoint,
                } => {
                    let (u, k) = (
                        u32::from(unknown) % (vars + 64),
                        u32::from(known) % (vars + 64),
                    );
                    n = (1 + i64::from(extra)).clamp(0, 6000) as usize;
                    let mut many = vec![1.0; n];
                    let mut one = [1.0];
                    if adjoint {
                        fmi3::fmi3GetAdjointDerivative(
                            c,
                            &u,
                            1,
                            &k,
                            1,
                            many.as_ptr(),
                            n,
                            one.as_mut_ptr(),
                            1,
                        )
                    } else {
                        fmi3::fmi3GetDirectionalDerivative(
                            c,
                            &u,
                            1,
                            &k,
                            1,
                            one.as_ptr(),
                            1,
                            many.as_mut_ptr(),
                            n,
                        )
                    }
                }
                Op::Dependencies { vr, off } => {
                    let vr = u32::from(vr) % (vars + 64);
                    let mut count = 0usize;
                    let s = fmi3::fmi3GetNumberOfVariableDependencies(c, vr, &mut count);
                    if s != OK3 {
                        s
                    } else {
                        let m = count + usize::from(off);
                        let (mut e, mut i, mut ei) =
                            (vec![0usize; m], vec![0u32; m], vec![0usize; m]);
                        let mut kinds = vec![0; m];
                        let g = fmi3::fmi3GetVariableDependencies(
                            c,
                            vr,
                            e.as_mut_ptr(),
                            i.as_mut_ptr(),
                            ei.as_mut_ptr(),
                            kinds.as_mut_ptr(),
                            m,
                        );
                        // The count just given is the one taken.
                        if !off && !error {
                            assert_eq!(
                                g, OK3,
                                "{name}: the dependencies of {vr} as counted refused"
                            );
                        }
                        g
                    }
                }
            }
        };
        assert_ne!(status, FATAL3, "{name}: {op:?} returned fmi3Fatal");
        let _ = n;
        if matches!(op, Op::GetState) && status == OK3 {
            state_in_error = error;
        }
        if matches!(op, Op::SetState) && status == OK3 && !state.is_null() {
            error = state_in_error;
        } else if matches!(op, Op::Reset) {
            // Back to Instantiated with the start values, from any state.
            assert_eq!(status, OK3, "{name}: fmi3Reset");
            error = false;
            t = 0.0;
        } else if status == ERROR3 {
            error = true;
        } else if error
            && !matches!(
                op,
                Op::GetF64 { .. }
                    | Op::GetState
                    | Op::SetState
                    | Op::Serialize { .. }
                    | Op::Derivative { .. }
                    | Op::Dependencies { .. }
            )
        {
            panic!(
                "{name}: {op:?} returned {status} after an fmi3Error (the instance is in Error)"
            );
        }
    }
    // SAFETY: a live instance and its own state.
    unsafe {
        if !state.is_null() {
            fmi3::fmi3FreeFMUState(c, &mut state);
        }
        fmi3::fmi3FreeInstance(c);
    }
}

//! The call-sequence target: an `arbitrary`-decoded script of FMI calls
//! over one or two instances (of one machine or of two), with any value
//! reference, any value (NaN, ±Inf, huge, negative), any step size and FMU
//! states got, set, freed, serialized and deserialized in any order.
//!
//! An oracle of its own follows the FMI 2.0 Co-Simulation state machine
//! (standard section 4.2.4, with the deviations FMU.md and
//! crates/fmi2/src/state_machine.rs document). After every call it checks that the
//! status is one the standard allows for that call in that state, exactly
//! where FMU.md says what happens (an illegal call is fmi2Error, an invalid
//! step is fmi2Error, a refused write applies nothing, a serialized state
//! round-trips and refuses any corruption), and that nothing returns
//! fmi2Fatal (the exports turn a caught panic into fmi2Fatal).

use super::*;
use arbitrary::{Arbitrary, Unstructured};

/// Longest script run from one input (libFuzzer inputs are short anyway).
const MAX_OPS: usize = 128;

/// Relative time mismatch FMU.md accepts as an importer's round-off.
const TIME_MATCH: f64 = 1e-9;

/// Longest communication step the fuzzer asks for (a longer one is
/// shortened to it): longer steps are legal but only cost simulated time
/// (uflex under AddressSanitizer needs ~50 ms of CPU for 20 ms simulated),
/// and the target is after call sequences, not the physics (the long runs
/// of bench/src/soak.rs are).
const MAX_STEP: f64 = 2e-3;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}
use St::*;

const ALL: &[St] = &[
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const READ: &[St] = &[Init, StepComplete, StepFailed, Terminated, Error];
const WRITE: &[St] = &[Instantiated, Init, StepComplete];
const STATUS: &[St] = &[StepComplete, StepFailed, Terminated, Error];

/// A Real the fuzzer picks: the special values first.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Real {
    Nan,
    Inf,
    NegInf,
    Zero,
    NegZero,
    Max,
    NegMax,
    Subnormal,
    /// k / 16
    Small(i8),
    /// k * 1e-3
    Milli(i16),
    Raw(f64),
}

impl Real {
    pub fn get(self) -> f64 {
        match self {
            Real::Nan => f64::NAN,
            Real::Inf => f64::INFINITY,
            Real::NegInf => f64::NEG_INFINITY,
            Real::Zero => 0.0,
            Real::NegZero => -0.0,
            Real::Max => f64::MAX,
            Real::NegMax => -f64::MAX,
            Real::Subnormal => 5e-324,
            Real::Small(k) => f64::from(k) / 16.0,
            Real::Milli(k) => f64::from(k) * 1e-3,
            Real::Raw(x) => x,
        }
    }
}

/// A value reference: mostly near the declared ones, sometimes any.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Vr {
    Near(u8),
    Any(u32),
}

impl Vr {
    fn get(self) -> u32 {
        match self {
            Vr::Near(k) => u32::from(k),
            Vr::Any(k) => k,
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Step {
    /// (k + 1) * 1e-5 s
    Short(u8),
    Value(Real),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum When {
    Now,
    /// now + k/16 of the accepted mismatch
    Near(i8),
    At(Real),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Category {
    Known(u8),
    Unknown,
    Null,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum BadInstantiate {
    None,
    WrongGuid,
    NullGuid,
    NullLocation,
    RelativeLocation,
    MissingFolder,
    RemoteHost,
    ModelExchange,
    NullCallbacks,
    NullName,
}

#[derive(Arbitrary, Debug, Clone)]
pub enum Op {
    Instantiate {
        i: bool,
        preset: u8,
        bad: BadInstantiate,
    },
    FreeInstance {
        i: bool,
    },
    NullComponent {
        call: u8,
    },
    SetDebugLogging {
        i: bool,
        on: bool,
        cats: Vec<Category>,
        null: bool,
    },
    Setup {
        i: bool,
        tol: Option<Real>,
        start: Real,
        stop: Option<Real>,
    },
    Enter {
        i: bool,
    },
    Exit {
        i: bool,
    },
    Terminate {
        i: bool,
    },
    Reset {
        i: bool,
    },
    GetReal {
        i: bool,
        vrs: Vec<Vr>,
        null: bool,
    },
    GetInteger {
        i: bool,
        vrs: Vec<Vr>,
    },
    GetBoolean {
        i: bool,
        vrs: Vec<Vr>,
    },
    GetString {
        i: bool,
        vrs: Vec<Vr>,
    },
    SetReal {
        i: bool,
        w: Vec<(Vr, Real)>,
        null: bool,
    },
    SetInteger {
        i: bool,
        w: Vec<(Vr, i32)>,
    },
    SetBoolean {
        i: bool,
        w: Vec<(Vr, i32)>,
    },
    SetString {
        i: bool,
        vrs: Vec<Vr>,
    },
    GetState {
        i: bool,
        slot: u8,
    },
    SetState {
        i: bool,
        slot: u8,
    },
    FreeState {
        i: bool,
        slot: u8,
    },
    Serialize {
        i: bool,
        slot: u8,
        short_by: u8,
    },
    Deserialize {
        i: bool,
        slot: u8,
        buf: u8,
        flip: Option<(u16, u8)>,
        cut: Option<u16>,
    },
    DirectionalDerivative {
        i: bool,
    },
    SetInputDerivatives {
        i: bool,
        d: Vec<(Vr, i32, Real)>,
    },
    GetOutputDerivatives {
        i: bool,
    },
    DoStep {
        i: bool,
        at: When,
        h: Step,
    },
    CancelStep {
        i: bool,
    },
    GetStatus {
        i: bool,
        kind: u8,
        null: bool,
    },
    GetRealStatus {
        i: bool,
        kind: u8,
        null: bool,
    },
    GetIntegerStatus {
        i: bool,
        kind: u8,
    },
    GetBooleanStatus {
        i: bool,
        kind: u8,
        null: bool,
    },
    GetStringStatus {
        i: bool,
        kind: u8,
    },
}

#[derive(Arbitrary, Debug, Clone)]
pub struct Script {
    pub first: u8,
    pub second: Option<u8>,
    pub ops: Vec<Op>,
}

/// One live instance and what the oracle knows of it.
struct Live {
    c: fmi2Component,
    preset: usize,
    st: St,
    /// fmi2Terminated: true after fmi2DoStep returned fmi2Discard.
    terminated: bool,
}

/// An FMU state held by the importer, with the instance state it copies.
struct Saved {
    s: fmi2FMUstate,
    preset: usize,
    st: St,
    terminated: bool,
}

/// A serialized state, with the same knowledge.
struct Bytes {
    b: Vec<u8>,
    preset: usize,
    st: St,
    terminated: bool,
}

const SLOTS: usize = 4;

struct Run {
    inst: [Option<Live>; 2],
    slots: [Option<Saved>; SLOTS],
    bufs: Vec<Bytes>,
    /// The calls so far, for the failure message.
    trace: Vec<String>,
}

fn preset(k: u8) -> usize {
    usize::from(k) % PRESETS.len()
}

fn legal(st: St, states: &[St]) -> bool {
    states.contains(&st)
}

/// Runs the script decoded from `data` (any bytes).
pub fn run(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let Ok(script) = Script::arbitrary(&mut u) else {
        return;
    };
    run_script(&script);
}

pub fn run_script(script: &Script) {
    let mut run = Run {
        inst: [None, None],
        slots: Default::default(),
        bufs: Vec::new(),
        trace: Vec::new(),
    };
    run.instantiate(0, preset(script.first), BadInstantiate::None);
    if let Some(p) = script.second {
        run.instantiate(1, preset(p), BadInstantiate::None);
    }
    for op in script.ops.iter().take(MAX_OPS) {
        run.trace.push(format!("{op:?}"));
        run.op(op);
    }
    run.cleanup();
}

impl Run {
    fn fail(&self, what: &str) -> ! {
        let tail: Vec<&String> = self.trace.iter().rev().take(12).collect();
        panic!("{what}\nlast calls (newest first):\n{tail:#?}");
    }

    /// Checks `s` against the allowed statuses; on fmi2Error the oracle's
    /// instance moves to the error state.
    fn check(&mut self, i: usize, call: &str, s: fmi2Status, allowed: &[fmi2Status]) {
        never_fatal(call, s);
        if !allowed.contains(&s) {
            let st = self.inst[i].as_ref().map(|l| l.st);
            self.fail(&format!(
                "{call} returned {s} in state {st:?}; allowed here: {allowed:?}"
            ));
        }
        if s == ERROR {
            if let Some(l) = self.inst[i].as_mut() {
                l.st = Error;
            }
        }
    }

    /// The component of instance `i` when the call is legal in its state;
    /// when it is not, makes the call through `illegal` and checks that it
    /// is refused with fmi2Error. None (call skipped) without an instance.
    fn gate(
        &mut self,
        i: usize,
        call: &str,
        states: &[St],
        illegal: impl FnOnce(fmi2Component) -> fmi2Status,
    ) -> Option<fmi2Component> {
        let l = self.inst[i].as_ref()?;
        if legal(l.st, states) {
            return Some(l.c);
        }
        let s = illegal(l.c);
        self.check(i, call, s, &[ERROR]);
        None
    }

    fn st(&self, i: usize) -> St {
        self.inst[i].as_ref().map_or(Error, |l| l.st)
    }

    fn set_st(&mut self, i: usize, st: St) {
        if let Some(l) = self.inst[i].as_mut() {
            l.st = st;
        }
    }

    fn instantiate(&mut self, i: usize, p: usize, bad: BadInstantiate) {
        self.free_instance(i);
        let files = &presets()[p];
        let other = &presets()[(p + 1) % PRESETS.len()];
        let cb = callbacks();
        let missing = CString::new("file:///nonexistent/r2r-web-fuzz").expect("text");
        let (mut name, mut ty, mut guid, mut uri, mut cbp) = (
            c"fuzz".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            files.guid.as_ptr(),
            files.uri.as_ptr(),
            &cb as *const fmi2CallbackFunctions,
        );
        let mut expect_null = true;
        let mut exchange = false;
        match bad {
            BadInstantiate::None => expect_null = false,
            BadInstantiate::WrongGuid => guid = other.guid.as_ptr(),
            BadInstantiate::NullGuid => guid = ptr::null(),
            BadInstantiate::NullLocation => uri = ptr::null(),
            BadInstantiate::RelativeLocation => uri = c"resources".as_ptr(),
            BadInstantiate::MissingFolder => uri = missing.as_ptr(),
            BadInstantiate::RemoteHost => uri = c"file://server/share/resources".as_ptr(),
            // Model Exchange is a kind of its own, with its own states
            // (crates/fmi2/src/state_machine.rs) that this oracle does
            // not model: it must instantiate, and is freed at once.
            BadInstantiate::ModelExchange => {
                ty = fmi2Type_fmi2ModelExchange;
                expect_null = false;
                exchange = true;
            }
            BadInstantiate::NullCallbacks => cbp = ptr::null(),
            BadInstantiate::NullName => {
                name = ptr::null();
                expect_null = false;
            }
        }
        // SAFETY: every pointer is NULL or lives across the call.
        let c = unsafe { fmi::fmi2Instantiate(name, ty, guid, uri, cbp, 0, 1) };
        if c.is_null() != expect_null {
            self.fail(&format!(
                "fmi2Instantiate({bad:?}) returned {}",
                if c.is_null() { "NULL" } else { "an instance" }
            ));
        }
        if exchange {
            // SAFETY: c is the live instance just made, forgotten here.
            unsafe { fmi::fmi2FreeInstance(c) };
            return;
        }
        if !c.is_null() {
            self.inst[i] = Some(Live {
                c,
                preset: p,
                st: Instantiated,
                terminated: false,
            });
        }
    }

    fn free_instance(&mut self, i: usize) {
        if let Some(l) = self.inst[i].take() {
            // SAFETY: l.c is live and forgotten here.
            unsafe { fmi::fmi2FreeInstance(l.c) };
        }
    }

    fn op(&mut self, op: &Op) {
        let ix = |b: &bool| usize::from(*b);
        match op {
            Op::Instantiate { i, preset: p, bad } => self.instantiate(ix(i), preset(*p), *bad),
            Op::FreeInstance { i } => self.free_instance(ix(i)),
            Op::NullComponent { call } => self.null_component(*call),
            Op::SetDebugLogging { i, on, cats, null } => {
                self.debug_logging(ix(i), *on, cats, *null)
            }
            Op::Setup {
                i,
                tol,
                start,
                stop,
            } => self.setup(ix(i), *tol, *start, *stop),
            Op::Enter { i } => {
                let i = ix(i);
                // SAFETY (all closures below): c is the live component of instance i.
                if let Some(c) = self.gate(
                    i,
                    "fmi2EnterInitializationMode",
                    &[Instantiated],
                    |c| unsafe { fmi::fmi2EnterInitializationMode(c) },
                ) {
                    let s = unsafe { fmi::fmi2EnterInitializationMode(c) };
                    self.check(i, "fmi2EnterInitializationMode", s, &[OK]);
                    self.set_st(i, Init);
                }
            }
            Op::Exit { i } => {
                let i = ix(i);
                if let Some(c) = self.gate(i, "fmi2ExitInitializationMode", &[Init], |c| unsafe {
                    fmi::fmi2ExitInitializationMode(c)
                }) {
                    let s = unsafe { fmi::fmi2ExitInitializationMode(c) };
                    self.check(i, "fmi2ExitInitializationMode", s, &[OK, ERROR]);
                    if s == OK {
                        self.set_st(i, StepComplete);
                    }
                }
            }
            Op::Terminate { i } => {
                let i = ix(i);
                let states = &[StepComplete, StepFailed];
                if let Some(c) = self.gate(i, "fmi2Terminate", states, |c| unsafe {
                    fmi::fmi2Terminate(c)
                }) {
                    let s = unsafe { fmi::fmi2Terminate(c) };
                    self.check(i, "fmi2Terminate", s, &[OK]);
                    self.set_st(i, Terminated);
                }
            }
            Op::Reset { i } => {
                let i = ix(i);
                if let Some(c) = self.gate(i, "fmi2Reset", ALL, |c| unsafe { fmi::fmi2Reset(c) }) {
                    let s = unsafe { fmi::fmi2Reset(c) };
                    self.check(i, "fmi2Reset", s, &[OK]);
                    self.set_st(i, Instantiated);
                    if let Some(l) = self.inst[i].as_mut() {
                        l.terminated = false;
                    }
                }
            }
            Op::GetReal { i, vrs, null } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| v.get()).collect();
                self.get_reals(ix(i), &vrs, *null);
            }
            Op::GetInteger { i, vrs } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| v.get()).collect();
                self.get_ints(ix(i), &vrs, false);
            }
            Op::GetBoolean { i, vrs } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| v.get()).collect();
                self.get_ints(ix(i), &vrs, true);
            }
            Op::GetString { i, vrs } => self.strings(ix(i), vrs, false),
            Op::SetString { i, vrs } => self.strings(ix(i), vrs, true),
            Op::SetReal { i, w, null } => self.set_reals(ix(i), w, *null),
            Op::SetInteger { i, w } => self.set_ints(ix(i), w, false),
            Op::SetBoolean { i, w } => self.set_ints(ix(i), w, true),
            Op::GetState { i, slot } => self.get_state(ix(i), usize::from(*slot) % SLOTS),
            Op::SetState { i, slot } => self.set_state(ix(i), usize::from(*slot) % SLOTS),
            Op::FreeState { i, slot } => self.free_state(ix(i), usize::from(*slot) % SLOTS),
            Op::Serialize { i, slot, short_by } => {
                self.serialize(ix(i), usize::from(*slot) % SLOTS, usize::from(*short_by))
            }
            Op::Deserialize {
                i,
                slot,
                buf,
                flip,
                cut,
            } => self.deserialize(
                ix(i),
                usize::from(*slot) % SLOTS,
                usize::from(*buf),
                *flip,
                *cut,
            ),
            Op::DirectionalDerivative { i } => {
                let i = ix(i);
                let call = |c| unsafe {
                    let (u, k, dv, mut out) = ([0u32], [1u32], [1.0], [0.0]);
                    fmi::fmi2GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        1,
                        k.as_ptr(),
                        1,
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                if let Some(c) = self.gate(i, "fmi2GetDirectionalDerivative", READ, call) {
                    let s = call(c);
                    self.check(i, "fmi2GetDirectionalDerivative", s, &[ERROR]);
                }
            }
            Op::GetOutputDerivatives { i } => {
                let i = ix(i);
                let call = |c| unsafe {
                    let (vr, order, mut out) = ([0u32], [1], [0.0]);
                    fmi::fmi2GetRealOutputDerivatives(
                        c,
                        vr.as_ptr(),
                        1,
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                if let Some(c) = self.gate(i, "fmi2GetRealOutputDerivatives", STATUS, call) {
                    let s = call(c);
                    self.check(i, "fmi2GetRealOutputDerivatives", s, &[ERROR]);
                }
            }
            Op::SetInputDerivatives { i, d } => self.input_derivatives(ix(i), d),
            Op::DoStep { i, at, h } => self.do_step(ix(i), *at, *h),
            Op::CancelStep { i } => {
                let i = ix(i);
                // Steps are synchronous: fmi2CancelStep is legal in no reachable state.
                let _ = self.gate(i, "fmi2CancelStep", &[], |c| unsafe {
                    fmi::fmi2CancelStep(c)
                });
            }
            Op::GetStatus { i, kind, null } => self.status(ix(i), StatusCall::Status, *kind, *null),
            Op::GetRealStatus { i, kind, null } => {
                self.status(ix(i), StatusCall::Real, *kind, *null)
            }
            Op::GetIntegerStatus { i, kind } => {
                self.status(ix(i), StatusCall::Integer, *kind, false)
            }
            Op::GetBooleanStatus { i, kind, null } => {
                self.status(ix(i), StatusCall::Boolean, *kind, *null)
            }
            Op::GetStringStatus { i, kind } => self.status(ix(i), StatusCall::String, *kind, false),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum StatusCall {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

#[path = "calls_ops.rs"]
mod ops;

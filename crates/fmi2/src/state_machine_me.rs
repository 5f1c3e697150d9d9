//! The FMI 2.0 Model Exchange state machine (standard section 3.2.3) as
//! data, the sibling of the Co-Simulation one in `state_machine.rs`: one row
//! per function that takes an instance, the set of states in which it may
//! be called, the state it leads to, and one check.
//!
//! Footnotes of the standard's table that the caller enforces, not this
//! table: `fmi2SetReal` in Continuous-Time Mode is for continuous-time
//! inputs only (tunable parameters change in Event Mode), and
//! `fmi2SetInteger`/`fmi2SetBoolean`/`fmi2SetString` in Event Mode for
//! discrete inputs and tunable parameters only.

/// States of one Model Exchange instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeState {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    /// After `fmi2Terminate`.
    Terminated,
    /// After any `fmi2Error`.
    Error,
    /// After `fmi2Fatal` (a caught panic).
    Fatal,
}

const ALL_STATES: [MeState; 7] = [
    MeState::Instantiated,
    MeState::InitializationMode,
    MeState::EventMode,
    MeState::ContinuousTimeMode,
    MeState::Terminated,
    MeState::Error,
    MeState::Fatal,
];

impl MeState {
    const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    pub fn to_byte(self) -> u8 {
        self as u8
    }

    pub fn from_byte(b: u8) -> Option<MeState> {
        ALL_STATES.get(b as usize).copied()
    }
}

/// Every function of the ME interface that takes an instance (the common
/// ones and the ME-specific ones of section 3.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeCall {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
}

/// A set of states, as a bit mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeStates(u8);

impl MeStates {
    pub fn contains(self, s: MeState) -> bool {
        self.0 & s.bit() != 0
    }
}

const fn set(states: &[MeState]) -> MeStates {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    MeStates(m)
}

use MeState::{
    ContinuousTimeMode as CT, Error as E, EventMode as EV, Fatal as F, InitializationMode as IM,
    Instantiated as I, Terminated as T,
};

/// Everywhere but the fatal state.
const ALIVE: MeStates = set(&[I, IM, EV, CT, T, E]);
/// Where values may be read (not before initialization).
const READABLE: MeStates = set(&[IM, EV, CT, T, E]);
/// Where real inputs and parameters may be written.
const WRITABLE_REAL: MeStates = set(&[I, IM, EV, CT]);
/// Where discrete values may be written (no Continuous-Time Mode).
const WRITABLE_DISCRETE: MeStates = set(&[I, IM, EV]);
/// The two modes of a running simulation.
const RUNNING: MeStates = set(&[EV, CT]);
/// Where the continuous part may be evaluated after initialization.
const EVALUATED: MeStates = set(&[EV, CT, T, E]);

/// Where a successful call leaves the instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Next {
    /// The state does not change.
    Same,
    To(MeState),
}

/// Which call is legal in which state, and where it leads (section 3.2.3;
/// an `fmi2Error` leads to `Error`, an `fmi2Fatal` to `Fatal`, whatever the
/// row). Deviations from the standard's table, each deliberate and as in
/// the CS table: `fmi2FreeInstance` is also accepted after `fmi2Fatal`
/// (freeing memory can always be done safely here), and `fmi2GetFMUstate`
/// is refused in the error state (a state taken there could not be
/// continued from).
pub const TABLE: [(MeCall, &str, MeStates, Next); 32] = [
    (
        MeCall::SetDebugLogging,
        "fmi2SetDebugLogging",
        ALIVE,
        Next::Same,
    ),
    (
        MeCall::FreeInstance,
        "fmi2FreeInstance",
        set(&[I, IM, EV, CT, T, E, F]),
        Next::Same,
    ),
    (
        MeCall::SetupExperiment,
        "fmi2SetupExperiment",
        set(&[I]),
        Next::Same,
    ),
    (
        MeCall::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        set(&[I]),
        Next::To(IM),
    ),
    (
        MeCall::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        set(&[IM]),
        Next::To(EV),
    ),
    (MeCall::Terminate, "fmi2Terminate", RUNNING, Next::To(T)),
    (MeCall::Reset, "fmi2Reset", ALIVE, Next::To(I)),
    (MeCall::GetReal, "fmi2GetReal", READABLE, Next::Same),
    (MeCall::GetInteger, "fmi2GetInteger", READABLE, Next::Same),
    (MeCall::GetBoolean, "fmi2GetBoolean", READABLE, Next::Same),
    (MeCall::GetString, "fmi2GetString", READABLE, Next::Same),
    (MeCall::SetReal, "fmi2SetReal", WRITABLE_REAL, Next::Same),
    (
        MeCall::SetInteger,
        "fmi2SetInteger",
        WRITABLE_DISCRETE,
        Next::Same,
    ),
    (
        MeCall::SetBoolean,
        "fmi2SetBoolean",
        WRITABLE_DISCRETE,
        Next::Same,
    ),
    (
        MeCall::SetString,
        "fmi2SetString",
        WRITABLE_DISCRETE,
        Next::Same,
    ),
    (
        MeCall::GetFMUstate,
        "fmi2GetFMUstate",
        set(&[I, IM, EV, CT, T]),
        Next::Same,
    ),
    // The state restored decides the mode; the FMI layer stores it with
    // the snapshot and sets it (hence `Same` here).
    (MeCall::SetFMUstate, "fmi2SetFMUstate", ALIVE, Next::Same),
    (MeCall::FreeFMUstate, "fmi2FreeFMUstate", ALIVE, Next::Same),
    (
        MeCall::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        ALIVE,
        Next::Same,
    ),
    (
        MeCall::SerializeFMUstate,
        "fmi2SerializeFMUstate",
        ALIVE,
        Next::Same,
    ),
    (
        MeCall::DeSerializeFMUstate,
        "fmi2DeSerializeFMUstate",
        ALIVE,
        Next::Same,
    ),
    (
        MeCall::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        READABLE,
        Next::Same,
    ),
    (
        MeCall::EnterEventMode,
        "fmi2EnterEventMode",
        RUNNING,
        Next::To(EV),
    ),
    (
        MeCall::NewDiscreteStates,
        "fmi2NewDiscreteStates",
        set(&[EV]),
        Next::Same,
    ),
    (
        MeCall::EnterContinuousTimeMode,
        "fmi2EnterContinuousTimeMode",
        set(&[EV]),
        Next::To(CT),
    ),
    (
        MeCall::CompletedIntegratorStep,
        "fmi2CompletedIntegratorStep",
        set(&[CT]),
        Next::Same,
    ),
    (MeCall::SetTime, "fmi2SetTime", RUNNING, Next::Same),
    (
        MeCall::SetContinuousStates,
        "fmi2SetContinuousStates",
        set(&[CT]),
        Next::Same,
    ),
    (
        MeCall::GetEventIndicators,
        "fmi2GetEventIndicators",
        READABLE,
        Next::Same,
    ),
    (
        MeCall::GetContinuousStates,
        "fmi2GetContinuousStates",
        READABLE,
        Next::Same,
    ),
    (
        MeCall::GetDerivatives,
        "fmi2GetDerivatives",
        EVALUATED,
        Next::Same,
    ),
    (
        MeCall::GetNominalsOfContinuousStates,
        "fmi2GetNominalsOfContinuousStates",
        set(&[I, EV, CT, T, E]),
        Next::Same,
    ),
];

fn row(call: MeCall) -> &'static (MeCall, &'static str, MeStates, Next) {
    // The table lists the calls in declaration order (tested below).
    &TABLE[call as usize]
}

/// The C name of `call`.
pub fn name(call: MeCall) -> &'static str {
    row(call).1
}

/// Ok with the state after a successful call when `call` is legal in
/// `state`, else the log message.
pub fn check(call: MeCall, state: MeState) -> Result<MeState, String> {
    let (_, fname, states, next) = row(call);
    if states.contains(state) {
        Ok(match next {
            Next::Same => state,
            Next::To(s) => *s,
        })
    } else {
        Err(format!(
            "{fname}: Illegal call sequence: {fname} is not allowed in state {state:?}"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_in_declaration_order() {
        for (i, (call, _, _, _)) in TABLE.iter().enumerate() {
            assert_eq!(*call as usize, i);
        }
    }

    /// Every row against the standard's table (section 3.2.3), written out
    /// state by state: I, IM, EV, CT, T, E, F (1 = legal).
    #[test]
    fn every_row_matches_the_standard() {
        let expected: [(MeCall, [u8; 7]); 32] = [
            (MeCall::SetDebugLogging, [1, 1, 1, 1, 1, 1, 0]),
            // Standard: not in Fatal; accepted there on purpose (see TABLE).
            (MeCall::FreeInstance, [1, 1, 1, 1, 1, 1, 1]),
            (MeCall::SetupExperiment, [1, 0, 0, 0, 0, 0, 0]),
            (MeCall::EnterInitializationMode, [1, 0, 0, 0, 0, 0, 0]),
            (MeCall::ExitInitializationMode, [0, 1, 0, 0, 0, 0, 0]),
            (MeCall::Terminate, [0, 0, 1, 1, 0, 0, 0]),
            (MeCall::Reset, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetReal, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetInteger, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetBoolean, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetString, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::SetReal, [1, 1, 1, 1, 0, 0, 0]),
            (MeCall::SetInteger, [1, 1, 1, 0, 0, 0, 0]),
            (MeCall::SetBoolean, [1, 1, 1, 0, 0, 0, 0]),
            (MeCall::SetString, [1, 1, 1, 0, 0, 0, 0]),
            // Standard: also in Error; refused there on purpose (see TABLE).
            (MeCall::GetFMUstate, [1, 1, 1, 1, 1, 0, 0]),
            (MeCall::SetFMUstate, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::FreeFMUstate, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::SerializedFMUstateSize, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::SerializeFMUstate, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::DeSerializeFMUstate, [1, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetDirectionalDerivative, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::EnterEventMode, [0, 0, 1, 1, 0, 0, 0]),
            (MeCall::NewDiscreteStates, [0, 0, 1, 0, 0, 0, 0]),
            (MeCall::EnterContinuousTimeMode, [0, 0, 1, 0, 0, 0, 0]),
            (MeCall::CompletedIntegratorStep, [0, 0, 0, 1, 0, 0, 0]),
            (MeCall::SetTime, [0, 0, 1, 1, 0, 0, 0]),
            (MeCall::SetContinuousStates, [0, 0, 0, 1, 0, 0, 0]),
            (MeCall::GetEventIndicators, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetContinuousStates, [0, 1, 1, 1, 1, 1, 0]),
            (MeCall::GetDerivatives, [0, 0, 1, 1, 1, 1, 0]),
            (MeCall::GetNominalsOfContinuousStates, [1, 0, 1, 1, 1, 1, 0]),
        ];
        for (call, legal) in expected {
            for (s, &ok) in ALL_STATES.iter().zip(&legal) {
                assert_eq!(check(call, *s).is_ok(), ok == 1, "{} in {s:?}", name(call));
            }
        }
    }

    #[test]
    fn transitions_follow_a_run() {
        use MeState::*;
        let mut s = Instantiated;
        for (call, after) in [
            (MeCall::SetupExperiment, Instantiated),
            (MeCall::EnterInitializationMode, InitializationMode),
            (MeCall::ExitInitializationMode, EventMode),
            (MeCall::NewDiscreteStates, EventMode),
            (MeCall::EnterContinuousTimeMode, ContinuousTimeMode),
            (MeCall::SetTime, ContinuousTimeMode),
            (MeCall::SetContinuousStates, ContinuousTimeMode),
            (MeCall::GetDerivatives, ContinuousTimeMode),
            (MeCall::CompletedIntegratorStep, ContinuousTimeMode),
            (MeCall::EnterEventMode, EventMode),
            (MeCall::NewDiscreteStates, EventMode),
            (MeCall::Terminate, Terminated),
            (MeCall::GetReal, Terminated),
            (MeCall::Reset, Instantiated),
        ] {
            s = check(call, s).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(s, after, "after {}", name(call));
        }
        let msg = check(MeCall::SetContinuousStates, EventMode).unwrap_err();
        assert!(msg.contains("Illegal call sequence") && msg.contains("fmi2SetContinuousStates"));
        for b in 0..7u8 {
            assert_eq!(MeState::from_byte(b).map(|s| s.to_byte()), Some(b));
        }
        assert_eq!(MeState::from_byte(7), None);
    }
}

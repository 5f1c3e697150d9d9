//! The FMI 2.0 Co-Simulation state machine (standard section 4.2.4) as data:
//! one row per function, the set of states in which it may be called, and
//! one check. `StepInProgress` and `StepCanceled` never occur: `fmi2DoStep`
//! is synchronous (it never returns `fmi2Pending`), so `fmi2CancelStep` is
//! legal in no reachable state.

/// States of one instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// After `fmi2Discard` from `fmi2DoStep` (the run ended early).
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// After any `fmi2Error`.
    Error,
    /// After `fmi2Fatal` (a caught panic).
    Fatal,
}

impl FmiState {
    const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    pub fn to_byte(self) -> u8 {
        self as u8
    }

    pub fn from_byte(b: u8) -> Option<FmiState> {
        use FmiState::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            Fatal,
        ]
        .get(b as usize)
        .copied()
    }
}

/// Every function that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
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
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// A set of states, as a bit mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct States(u8);

impl States {
    pub fn contains(self, s: FmiState) -> bool {
        self.0 & s.bit() != 0
    }
}

const fn set(states: &[FmiState]) -> States {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    States(m)
}

use FmiState::{
    Error as E, Fatal as F, InitializationMode as IM, Instantiated as I, StepComplete as SC,
    StepFailed as SF, Terminated as T,
};

const NONE: States = set(&[]);
/// Where instance data may be read (not before initialization).
const READABLE: States = set(&[IM, SC, SF, T, E]);
/// Everywhere but the fatal state.
const ALIVE: States = set(&[I, IM, SC, SF, T, E]);
/// Where the importer may write values.
const WRITABLE: States = set(&[I, IM, SC]);
/// Status functions: after steps and, as FMU.md asks, after an error.
const STATUS: States = set(&[SC, SF, T, E]);

/// Which call is legal in which state. Deviations from the standard's
/// table, each deliberate: `fmi2FreeInstance` is also accepted after
/// `fmi2Fatal` (freeing memory can always be done safely here), and
/// `fmi2GetFMUstate` is refused in the error state (a state taken there
/// could not be continued from); the status functions are also legal in
/// the error state (FMU.md).
pub const TABLE: [(Call, &str, States); 31] = [
    (Call::SetDebugLogging, "fmi2SetDebugLogging", ALIVE),
    (
        Call::FreeInstance,
        "fmi2FreeInstance",
        set(&[I, IM, SC, SF, T, E, F]),
    ),
    (Call::SetupExperiment, "fmi2SetupExperiment", set(&[I])),
    (
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        set(&[I]),
    ),
    (
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        set(&[IM]),
    ),
    (Call::Terminate, "fmi2Terminate", set(&[SC, SF])),
    (Call::Reset, "fmi2Reset", ALIVE),
    (Call::GetReal, "fmi2GetReal", READABLE),
    (Call::GetInteger, "fmi2GetInteger", READABLE),
    (Call::GetBoolean, "fmi2GetBoolean", READABLE),
    (Call::GetString, "fmi2GetString", READABLE),
    (Call::SetReal, "fmi2SetReal", WRITABLE),
    (Call::SetInteger, "fmi2SetInteger", WRITABLE),
    (Call::SetBoolean, "fmi2SetBoolean", WRITABLE),
    (Call::SetString, "fmi2SetString", WRITABLE),
    (
        Call::GetFMUstate,
        "fmi2GetFMUstate",
        set(&[I, IM, SC, SF, T]),
    ),
    (Call::SetFMUstate, "fmi2SetFMUstate", ALIVE),
    (Call::FreeFMUstate, "fmi2FreeFMUstate", ALIVE),
    (
        Call::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        ALIVE,
    ),
    (Call::SerializeFMUstate, "fmi2SerializeFMUstate", ALIVE),
    (Call::DeSerializeFMUstate, "fmi2DeSerializeFMUstate", ALIVE),
    (
        Call::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        READABLE,
    ),
    (
        Call::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        WRITABLE,
    ),
    (
        Call::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        set(&[SC, SF, T, E]),
    ),
    (Call::DoStep, "fmi2DoStep", set(&[SC])),
    (Call::CancelStep, "fmi2CancelStep", NONE),
    (Call::GetStatus, "fmi2GetStatus", STATUS),
    (Call::GetRealStatus, "fmi2GetRealStatus", STATUS),
    (Call::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    (Call::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    (Call::GetStringStatus, "fmi2GetStringStatus", STATUS),
];

fn row(call: Call) -> &'static (Call, &'static str, States) {
    // The table lists the calls in declaration order.
    &TABLE[call as usize]
}

/// The C name of `call`.
pub fn name(call: Call) -> &'static str {
    row(call).1
}

/// Ok when `call` is legal in `state`, else the log message.
pub fn check(call: Call, state: FmiState) -> Result<(), String> {
    let (_, fname, states) = row(call);
    if states.contains(state) {
        Ok(())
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
        for (i, (call, _, _)) in TABLE.iter().enumerate() {
            assert_eq!(*call as usize, i);
        }
    }

    #[test]
    fn some_rows() {
        assert!(check(Call::DoStep, FmiState::StepComplete).is_ok());
        assert!(check(Call::DoStep, FmiState::Instantiated).is_err());
        assert!(check(Call::DoStep, FmiState::StepFailed).is_err());
        assert!(check(Call::GetReal, FmiState::Instantiated).is_err());
        assert!(check(Call::GetReal, FmiState::Error).is_ok());
        assert!(check(Call::SetReal, FmiState::Error).is_err());
        assert!(check(Call::SetFMUstate, FmiState::Error).is_ok());
        assert!(check(Call::Reset, FmiState::Fatal).is_err());
        assert!(check(Call::FreeInstance, FmiState::Fatal).is_ok());
        let msg = check(Call::CancelStep, FmiState::StepComplete).unwrap_err();
        assert!(msg.contains("Illegal call sequence") && msg.contains("fmi2CancelStep"));
        for b in 0..7u8 {
            assert_eq!(FmiState::from_byte(b).map(|s| s.to_byte()), Some(b));
        }
        assert_eq!(FmiState::from_byte(7), None);
    }
}

//! The FMI 2.0 state machines of Co-Simulation (standard section 4.2.4) and
//! Model Exchange (section 3.2.3) as one table of data: one row per function
//! that takes an instance, the kinds that have it, the states in which it may
//! be called, where it leads a Model Exchange instance, and one check per
//! kind. The functions both kinds have (section 2.1) are written once; the
//! columns are the states of both machines, each once, so a shared row's
//! set holds the states of either machine in which the function is legal.
//!
//! `StepInProgress` and `StepCanceled` never occur: `fmi2DoStep` is
//! synchronous (it never returns `fmi2Pending`), so `fmi2CancelStep` is
//! legal in no reachable state.
//!
//! Footnotes of the standard's tables that the caller enforces, not this
//! table: which variables may be set or read in which state (e.g.
//! `fmi2SetReal` in Continuous-Time Mode is for continuous-time inputs
//! only, `fmi2SetInteger`/`fmi2SetBoolean`/`fmi2SetString` in Event Mode
//! for discrete inputs and tunable parameters only).

/// States of one Co-Simulation instance. The byte (`to_byte`) is part of
/// the serialized FMU state.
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

const CS_STATES: [FmiState; 7] = [
    FmiState::Instantiated,
    FmiState::InitializationMode,
    FmiState::StepComplete,
    FmiState::StepFailed,
    FmiState::Terminated,
    FmiState::Error,
    FmiState::Fatal,
];

impl FmiState {
    const fn column(self) -> Column {
        match self {
            FmiState::Instantiated => Column::Instantiated,
            FmiState::InitializationMode => Column::InitializationMode,
            FmiState::StepComplete => Column::StepComplete,
            FmiState::StepFailed => Column::StepFailed,
            FmiState::Terminated => Column::Terminated,
            FmiState::Error => Column::Error,
            FmiState::Fatal => Column::Fatal,
        }
    }

    pub fn to_byte(self) -> u8 {
        self as u8
    }

    /// Whether fmi2ExitInitializationMode has been passed (fixed
    /// parameters are frozen then, a hosted component's block is built).
    pub fn initialized(self) -> bool {
        !matches!(self, FmiState::Instantiated | FmiState::InitializationMode)
    }

    pub fn from_byte(b: u8) -> Option<FmiState> {
        CS_STATES.get(b as usize).copied()
    }
}

/// States of one Model Exchange instance. The byte (`to_byte`) is part of
/// the serialized FMU state.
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

const ME_STATES: [MeState; 7] = [
    MeState::Instantiated,
    MeState::InitializationMode,
    MeState::EventMode,
    MeState::ContinuousTimeMode,
    MeState::Terminated,
    MeState::Error,
    MeState::Fatal,
];

impl MeState {
    const fn column(self) -> Column {
        match self {
            MeState::Instantiated => Column::Instantiated,
            MeState::InitializationMode => Column::InitializationMode,
            MeState::EventMode => Column::EventMode,
            MeState::ContinuousTimeMode => Column::ContinuousTimeMode,
            MeState::Terminated => Column::Terminated,
            MeState::Error => Column::Error,
            MeState::Fatal => Column::Fatal,
        }
    }

    pub fn to_byte(self) -> u8 {
        self as u8
    }

    pub fn from_byte(b: u8) -> Option<MeState> {
        ME_STATES.get(b as usize).copied()
    }
}

/// The columns of the table: the states of both machines, those they share
/// (instantiated, initialization, terminated, error, fatal) once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
    Fatal,
}

impl Column {
    const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// Every function that takes an instance: those of both kinds (section
/// 2.1), then those of Co-Simulation (4.2), then those of Model Exchange
/// (3.2), in the order of the table.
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
    // Co-Simulation only.
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // Model Exchange only.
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

/// Which interfaces have a function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kinds {
    Both,
    CoSimulation,
    ModelExchange,
}

/// A set of states (of either machine), as a bit mask over the columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub fn contains_cs(self, s: FmiState) -> bool {
        self.0 & s.column().bit() != 0
    }

    pub fn contains_me(self, s: MeState) -> bool {
        self.0 & s.column().bit() != 0
    }
}

const fn set(columns: &[Column]) -> States {
    let mut m = 0;
    let mut i = 0;
    while i < columns.len() {
        m |= columns[i].bit();
        i += 1;
    }
    States(m)
}

/// Where a successful call leaves a Model Exchange instance. A
/// Co-Simulation instance's state is set by the instance's methods, which
/// know the step's outcome (`StepComplete` or `StepFailed`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Next {
    /// The state does not change.
    Same,
    To(MeState),
}

use Column::{
    ContinuousTimeMode as CT, Error as E, EventMode as EV, Fatal as F, InitializationMode as IM,
    Instantiated as I, StepComplete as SC, StepFailed as SF, Terminated as T,
};
use Kinds::{Both as BOTH, CoSimulation as CS, ModelExchange as ME};
use Next::Same as SAME;

const NONE: States = set(&[]);
/// Every state.
const ANY: States = set(&[I, IM, SC, SF, EV, CT, T, E, F]);
/// Everywhere but the fatal state.
const ALIVE: States = set(&[I, IM, SC, SF, EV, CT, T, E]);
/// Where a state may be taken: not after an error.
const SNAPSHOT: States = set(&[I, IM, SC, SF, EV, CT, T]);
/// Where values may be read (not before initialization).
const READABLE: States = set(&[IM, SC, SF, EV, CT, T, E]);
/// Where Real inputs and parameters may be written.
const REAL_IN: States = set(&[I, IM, SC, EV, CT]);
/// Where discrete values may be written (no Continuous-Time Mode).
const DISCRETE_IN: States = set(&[I, IM, SC, EV]);
/// Where input derivatives may be given: before and between steps.
const RATES_IN: States = set(&[I, IM, SC]);
/// Where a run is going on: stepping, or the importer integrating.
const RUNNING: States = set(&[SC, SF, EV, CT]);
/// After a step: its results and, as FMU.md asks of the status functions,
/// also after an error.
const STEPPED: States = set(&[SC, SF, T, E]);
/// The two modes of a Model Exchange run.
const ME_RUNNING: States = set(&[EV, CT]);
/// Where the Model Exchange core exists (from fmi2ExitInitializationMode).
const EVALUATED: States = set(&[EV, CT, T, E]);
/// Where state nominals are given: not in Initialization Mode (FMI 2.0).
const NOMINALS: States = set(&[I, EV, CT, T, E]);

const TO_I: Next = Next::To(MeState::Instantiated);
const TO_IM: Next = Next::To(MeState::InitializationMode);
const TO_EV: Next = Next::To(MeState::EventMode);
const TO_CT: Next = Next::To(MeState::ContinuousTimeMode);
const TO_T: Next = Next::To(MeState::Terminated);

/// One row: the function, its C name, the kinds that have it, the states
/// in which it is legal, where it leads a Model Exchange instance.
pub type Row = (Call, &'static str, Kinds, States, Next);

/// Which call is legal in which state, and where it leads (an `fmi2Error`
/// leads to `Error`, an `fmi2Fatal` to `Fatal`, whatever the row).
/// Deviations from the standard's tables, each deliberate (and tested):
/// `fmi2FreeInstance` is also accepted after `fmi2Fatal` (freeing memory
/// can always be done safely here); `fmi2GetFMUstate` is refused in the
/// error state (a state taken there could not be continued from); the
/// Co-Simulation status functions are also legal in the error state
/// (FMU.md); `fmi2GetDerivatives` needs the Model Exchange core, so not in
/// Initialization Mode; `fmi2GetNominalsOfContinuousStates` follows the
/// table of FMI 2.0 (not in Initialization Mode, which 2.0.3 allows).
/// `fmi2SetFMUstate` leaves the mode to the FMI layer, which stores it
/// with the snapshot and sets it (hence `SAME`).
#[rustfmt::skip]
pub const TABLE: [Row; 41] = [
    // Both kinds (section 2.1).
    (Call::SetDebugLogging,               "fmi2SetDebugLogging",               BOTH, ALIVE,       SAME),
    (Call::FreeInstance,                  "fmi2FreeInstance",                  BOTH, ANY,         SAME),
    (Call::SetupExperiment,               "fmi2SetupExperiment",               BOTH, set(&[I]),   SAME),
    (Call::EnterInitializationMode,       "fmi2EnterInitializationMode",       BOTH, set(&[I]),   TO_IM),
    (Call::ExitInitializationMode,        "fmi2ExitInitializationMode",        BOTH, set(&[IM]),  TO_EV),
    (Call::Terminate,                     "fmi2Terminate",                     BOTH, RUNNING,     TO_T),
    (Call::Reset,                         "fmi2Reset",                         BOTH, ALIVE,       TO_I),
    (Call::GetReal,                       "fmi2GetReal",                       BOTH, READABLE,    SAME),
    (Call::GetInteger,                    "fmi2GetInteger",                    BOTH, READABLE,    SAME),
    (Call::GetBoolean,                    "fmi2GetBoolean",                    BOTH, READABLE,    SAME),
    (Call::GetString,                     "fmi2GetString",                     BOTH, READABLE,    SAME),
    (Call::SetReal,                       "fmi2SetReal",                       BOTH, REAL_IN,     SAME),
    (Call::SetInteger,                    "fmi2SetInteger",                    BOTH, DISCRETE_IN, SAME),
    (Call::SetBoolean,                    "fmi2SetBoolean",                    BOTH, DISCRETE_IN, SAME),
    (Call::SetString,                     "fmi2SetString",                     BOTH, DISCRETE_IN, SAME),
    (Call::GetFMUstate,                   "fmi2GetFMUstate",                   BOTH, SNAPSHOT,    SAME),
    (Call::SetFMUstate,                   "fmi2SetFMUstate",                   BOTH, ALIVE,       SAME),
    (Call::FreeFMUstate,                  "fmi2FreeFMUstate",                  BOTH, ALIVE,       SAME),
    (Call::SerializedFMUstateSize,        "fmi2SerializedFMUstateSize",        BOTH, ALIVE,       SAME),
    (Call::SerializeFMUstate,             "fmi2SerializeFMUstate",             BOTH, ALIVE,       SAME),
    (Call::DeSerializeFMUstate,           "fmi2DeSerializeFMUstate",           BOTH, ALIVE,       SAME),
    (Call::GetDirectionalDerivative,      "fmi2GetDirectionalDerivative",      BOTH, READABLE,    SAME),
    // Co-Simulation only (section 4.2).
    (Call::SetRealInputDerivatives,       "fmi2SetRealInputDerivatives",       CS,   RATES_IN,    SAME),
    (Call::GetRealOutputDerivatives,      "fmi2GetRealOutputDerivatives",      CS,   STEPPED,     SAME),
    (Call::DoStep,                        "fmi2DoStep",                        CS,   set(&[SC]),  SAME),
    (Call::CancelStep,                    "fmi2CancelStep",                    CS,   NONE,        SAME),
    (Call::GetStatus,                     "fmi2GetStatus",                     CS,   STEPPED,     SAME),
    (Call::GetRealStatus,                 "fmi2GetRealStatus",                 CS,   STEPPED,     SAME),
    (Call::GetIntegerStatus,              "fmi2GetIntegerStatus",              CS,   STEPPED,     SAME),
    (Call::GetBooleanStatus,              "fmi2GetBooleanStatus",              CS,   STEPPED,     SAME),
    (Call::GetStringStatus,               "fmi2GetStringStatus",               CS,   STEPPED,     SAME),
    // Model Exchange only (section 3.2).
    (Call::EnterEventMode,                "fmi2EnterEventMode",                ME,   ME_RUNNING,  TO_EV),
    (Call::NewDiscreteStates,             "fmi2NewDiscreteStates",             ME,   set(&[EV]),  SAME),
    (Call::EnterContinuousTimeMode,       "fmi2EnterContinuousTimeMode",       ME,   set(&[EV]),  TO_CT),
    (Call::CompletedIntegratorStep,       "fmi2CompletedIntegratorStep",       ME,   set(&[CT]),  SAME),
    (Call::SetTime,                       "fmi2SetTime",                       ME,   ME_RUNNING,  SAME),
    (Call::SetContinuousStates,           "fmi2SetContinuousStates",           ME,   set(&[CT]),  SAME),
    (Call::GetEventIndicators,            "fmi2GetEventIndicators",            ME,   READABLE,    SAME),
    (Call::GetContinuousStates,           "fmi2GetContinuousStates",           ME,   READABLE,    SAME),
    (Call::GetDerivatives,                "fmi2GetDerivatives",                ME,   EVALUATED,   SAME),
    (Call::GetNominalsOfContinuousStates, "fmi2GetNominalsOfContinuousStates", ME,   NOMINALS,    SAME),
];

fn row(call: Call) -> &'static Row {
    // The table lists the calls in declaration order (tested below).
    &TABLE[call as usize]
}

/// The C name of `call`.
pub fn name(call: Call) -> &'static str {
    row(call).1
}

fn illegal(fname: &str, state: impl std::fmt::Debug) -> String {
    format!("{fname}: Illegal call sequence: {fname} is not allowed in state {state:?}")
}

/// Ok when `call` is legal on a Co-Simulation instance in `state`, else
/// the log message.
pub fn check_cs(call: Call, state: FmiState) -> Result<(), String> {
    let (_, fname, kinds, states, _) = row(call);
    if *kinds == Kinds::ModelExchange {
        Err(format!(
            "{fname}: {fname} is a Model Exchange function; this instance was instantiated as fmi2CoSimulation"
        ))
    } else if states.contains_cs(state) {
        Ok(())
    } else {
        Err(illegal(fname, state))
    }
}

/// Ok with the state after a successful call when `call` is legal on a
/// Model Exchange instance in `state`, else the log message.
pub fn check_me(call: Call, state: MeState) -> Result<MeState, String> {
    let (_, fname, kinds, states, next) = row(call);
    if *kinds == Kinds::CoSimulation {
        Err(format!(
            "{fname}: {fname} is a Co-Simulation function; this instance was instantiated as fmi2ModelExchange"
        ))
    } else if states.contains_me(state) {
        Ok(match next {
            Next::Same => state,
            Next::To(s) => *s,
        })
    } else {
        Err(illegal(fname, state))
    }
}

#[cfg(test)]
mod tests;

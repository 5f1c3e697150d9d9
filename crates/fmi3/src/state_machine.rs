//! The FMI 3.0 state machines of Model Exchange (standard section 3.3) and
//! Co-Simulation (section 4.3) as one table of data: one row per function
//! that takes an instance, the states in which each kind may call it, and
//! where it leads. A call out of its states returns `fmi3Error` with the
//! log message `Illegal call sequence` and the function's name (FMU.md).
//!
//! Not reachable here: Reconfiguration Mode (no structural parameter is
//! tunable), Clock Activation Mode and Scheduled Execution (no clocks).
//! Which variables may be set in which state is the caller's check
//! (`crate::instance`).

/// The states of one instance, either kind. The byte is part of a
/// serialized FMU state (`crate::exports::state`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated = 0,
    ConfigurationMode = 1,
    InitializationMode = 2,
    EventMode = 3,
    /// Model Exchange only.
    ContinuousTimeMode = 4,
    /// Co-Simulation only.
    StepMode = 5,
    Terminated = 6,
    Error = 7,
    Fatal = 8,
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::ConfigurationMode,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepMode,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    const fn bit(self) -> u16 {
        1 << self as u16
    }

    pub fn to_byte(self) -> u8 {
        self as u8
    }

    pub fn from_byte(b: u8) -> Option<State> {
        State::ALL.get(b as usize).copied()
    }
}

/// Which interface the instance was instantiated as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// Every function of the table (those without an instance are not in it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetStructural,
    SetStructural,
    GetNumberOfVariableDependencies,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    Serialize,
    Deserialize,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominals,
    GetNumbers,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    /// The clock, interval, shift and binary/string functions: this FMU
    /// has no such variables, so each call is an error with a message,
    /// in any state but Fatal.
    Unsupported,
}

use State::*;

const fn mask(states: &[State]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

/// Every state but Fatal.
const LIVE: u16 = mask(&State::ALL) & !Fatal.bit();
/// States with values to read: from initialization on, and after an error
/// (for diagnostics, as the standard allows).
const READABLE: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
    Error,
]);
const ME_READ: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);

/// One function: its name, its legal states per kind, and where it leads
/// (None: the state does not change, or the code decides, as
/// ExitInitializationMode does).
pub struct Row {
    pub call: Call,
    pub name: &'static str,
    pub me: u16,
    pub cs: u16,
    pub to: Option<State>,
}

const fn row(call: Call, name: &'static str, me: u16, cs: u16, to: Option<State>) -> Row {
    Row {
        call,
        name,
        me,
        cs,
        to,
    }
}

/// The table, in the order of `Call`.
pub static TABLE: [Row; 35] = [
    row(
        Call::SetDebugLogging,
        "fmi3SetDebugLogging",
        LIVE,
        LIVE,
        None,
    ),
    row(
        Call::FreeInstance,
        "fmi3FreeInstance",
        mask(&State::ALL),
        mask(&State::ALL),
        None,
    ),
    row(
        Call::EnterConfigurationMode,
        "fmi3EnterConfigurationMode",
        mask(&[Instantiated]),
        mask(&[Instantiated]),
        Some(ConfigurationMode),
    ),
    row(
        Call::ExitConfigurationMode,
        "fmi3ExitConfigurationMode",
        mask(&[ConfigurationMode]),
        mask(&[ConfigurationMode]),
        Some(Instantiated),
    ),
    row(
        Call::EnterInitializationMode,
        "fmi3EnterInitializationMode",
        mask(&[Instantiated]),
        mask(&[Instantiated]),
        Some(InitializationMode),
    ),
    row(
        Call::ExitInitializationMode,
        "fmi3ExitInitializationMode",
        mask(&[InitializationMode]),
        mask(&[InitializationMode]),
        None,
    ),
    row(
        Call::EnterEventMode,
        "fmi3EnterEventMode",
        mask(&[ContinuousTimeMode]),
        mask(&[StepMode]),
        Some(EventMode),
    ),
    row(
        Call::Terminate,
        "fmi3Terminate",
        mask(&[EventMode, ContinuousTimeMode]),
        mask(&[EventMode, StepMode]),
        Some(Terminated),
    ),
    row(Call::Reset, "fmi3Reset", LIVE, LIVE, Some(Instantiated)),
    row(Call::Get, "fmi3Get", READABLE, READABLE, None),
    row(
        Call::Set,
        "fmi3Set",
        mask(&[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
        ]),
        mask(&[Instantiated, InitializationMode, EventMode, StepMode]),
        None,
    ),
    row(
        Call::GetStructural,
        "fmi3GetUInt64",
        READABLE | mask(&[Instantiated, ConfigurationMode]),
        READABLE | mask(&[Instantiated, ConfigurationMode]),
        None,
    ),
    row(
        Call::SetStructural,
        "fmi3SetUInt64",
        mask(&[Instantiated, ConfigurationMode]),
        mask(&[Instantiated, ConfigurationMode]),
        None,
    ),
    row(
        Call::GetNumberOfVariableDependencies,
        "fmi3GetNumberOfVariableDependencies",
        LIVE,
        LIVE,
        None,
    ),
    row(Call::GetFmuState, "fmi3GetFMUState", LIVE, LIVE, None),
    row(Call::SetFmuState, "fmi3SetFMUState", LIVE, LIVE, None),
    row(
        Call::FreeFmuState,
        "fmi3FreeFMUState",
        mask(&State::ALL),
        mask(&State::ALL),
        None,
    ),
    row(Call::Serialize, "fmi3SerializeFMUState", LIVE, LIVE, None),
    row(
        Call::Deserialize,
        "fmi3DeserializeFMUState",
        LIVE,
        LIVE,
        None,
    ),
    row(
        Call::GetDirectionalDerivative,
        "fmi3GetDirectionalDerivative",
        ME_READ,
        READABLE,
        None,
    ),
    row(
        Call::GetAdjointDerivative,
        "fmi3GetAdjointDerivative",
        ME_READ,
        READABLE,
        None,
    ),
    row(
        Call::UpdateDiscreteStates,
        "fmi3UpdateDiscreteStates",
        mask(&[EventMode]),
        mask(&[EventMode]),
        None,
    ),
    row(
        Call::EnterContinuousTimeMode,
        "fmi3EnterContinuousTimeMode",
        mask(&[EventMode]),
        0,
        Some(ContinuousTimeMode),
    ),
    row(
        Call::CompletedIntegratorStep,
        "fmi3CompletedIntegratorStep",
        mask(&[ContinuousTimeMode]),
        0,
        None,
    ),
    row(
        Call::SetTime,
        "fmi3SetTime",
        mask(&[EventMode, ContinuousTimeMode]),
        0,
        None,
    ),
    row(
        Call::SetContinuousStates,
        "fmi3SetContinuousStates",
        mask(&[ContinuousTimeMode, EventMode]),
        0,
        None,
    ),
    row(
        Call::GetDerivatives,
        "fmi3GetContinuousStateDerivatives",
        ME_READ,
        0,
        None,
    ),
    row(
        Call::GetEventIndicators,
        "fmi3GetEventIndicators",
        ME_READ,
        0,
        None,
    ),
    row(
        Call::GetContinuousStates,
        "fmi3GetContinuousStates",
        ME_READ,
        0,
        None,
    ),
    row(
        Call::GetNominals,
        "fmi3GetNominalsOfContinuousStates",
        ME_READ,
        0,
        None,
    ),
    row(
        Call::GetNumbers,
        "fmi3GetNumberOfContinuousStates",
        ME_READ | mask(&[Instantiated, ConfigurationMode]),
        0,
        None,
    ),
    row(
        Call::EnterStepMode,
        "fmi3EnterStepMode",
        0,
        mask(&[EventMode]),
        Some(StepMode),
    ),
    row(
        Call::GetOutputDerivatives,
        "fmi3GetOutputDerivatives",
        0,
        mask(&[StepMode, Terminated, Error]),
        None,
    ),
    row(Call::DoStep, "fmi3DoStep", 0, mask(&[StepMode]), None),
    row(Call::Unsupported, "fmi3", LIVE, LIVE, None),
];

pub fn row_of(call: Call) -> &'static Row {
    // The table is in the order of `Call` (`table_is_in_call_order`).
    &TABLE[call as usize]
}

/// Where `call` leads an instance of `kind` in `state` (None: it stays),
/// or the log message when it is illegal there.
pub fn check(call: Call, kind: Kind, state: State, name: &str) -> Result<Option<State>, String> {
    let r = row_of(call);
    let legal = match kind {
        Kind::ModelExchange => r.me,
        Kind::CoSimulation => r.cs,
    };
    if legal & state.bit() == 0 {
        let why = if legal == 0 {
            format!("this function is not part of {kind:?}")
        } else {
            format!("not allowed in state {state:?}")
        };
        return Err(format!("{name}: Illegal call sequence: {why}"));
    }
    Ok(r.to)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_in_call_order() {
        for (i, r) in TABLE.iter().enumerate() {
            assert_eq!(r.call as usize, i, "{}", r.name);
        }
    }

    #[test]
    fn the_life_cycle_of_each_kind_is_legal_and_out_of_order_calls_are_not() {
        let run = |kind, calls: &[(Call, State)]| {
            let mut s = Instantiated;
            for &(call, then) in calls {
                let to = check(call, kind, s, "f").unwrap_or_else(|e| panic!("{e}"));
                s = to.unwrap_or(then);
                assert_eq!(s, then, "{call:?}");
            }
        };
        run(
            Kind::CoSimulation,
            &[
                (Call::EnterConfigurationMode, ConfigurationMode),
                (Call::SetStructural, ConfigurationMode),
                (Call::ExitConfigurationMode, Instantiated),
                (Call::EnterInitializationMode, InitializationMode),
                (Call::ExitInitializationMode, StepMode),
                (Call::DoStep, StepMode),
                (Call::Get, StepMode),
                (Call::Terminate, Terminated),
                (Call::Reset, Instantiated),
            ],
        );
        run(
            Kind::ModelExchange,
            &[
                (Call::EnterInitializationMode, InitializationMode),
                (Call::ExitInitializationMode, EventMode),
                (Call::UpdateDiscreteStates, EventMode),
                (Call::EnterContinuousTimeMode, ContinuousTimeMode),
                (Call::CompletedIntegratorStep, ContinuousTimeMode),
                (Call::EnterEventMode, EventMode),
                (Call::Terminate, Terminated),
            ],
        );
        for (call, kind, state) in [
            (Call::DoStep, Kind::CoSimulation, InitializationMode),
            (Call::DoStep, Kind::ModelExchange, ContinuousTimeMode),
            (Call::SetStructural, Kind::CoSimulation, InitializationMode),
            (Call::Get, Kind::CoSimulation, Fatal),
            (Call::Reset, Kind::ModelExchange, Fatal),
            (Call::EnterContinuousTimeMode, Kind::CoSimulation, EventMode),
        ] {
            let e = check(call, kind, state, "fmi3X").unwrap_err();
            assert!(e.contains("Illegal call sequence"), "{e}");
        }
    }
}

use super::*;

#[test]
fn table_is_in_declaration_order() {
    for (i, (call, _, _, _, _)) in TABLE.iter().enumerate() {
        assert_eq!(*call as usize, i);
    }
}

/// The standard's tables as written in FMI 2.0.5 (the last 2.0 release),
/// one row per function, independent of `TABLE`. Co-Simulation (section
/// 4.2.4), nine columns: instantiated, Initialization Mode, stepComplete,
/// stepInProgress, stepFailed, stepCanceled, terminated, error, fatal.
/// Model Exchange (section 3.2.3), seven: instantiated, Initialization
/// Mode, Event Mode, Continuous-Time Mode, terminated, error, fatal (the
/// standard leaves fatal blank throughout). A cell as printed: `x` legal,
/// a digit legal under that footnote, `.` blank; "" where the kind does
/// not have the function. The footnotes 1 to 7 say which variables may be
/// set or read, which the caller checks; 8 (fmi2SetTime in Event Mode only
/// for a pure discrete-time FMU, since 2.0.1; 2.0 printed `x`) is not
/// checked: the call is accepted as in 2.0.
#[rustfmt::skip]
const STANDARD: [(Call, &str, &str); 41] = [
    //                                        CS: I IM SC SP SF SX T E F   ME: I IM EV CT T E F
    (Call::SetDebugLogging,                   "xxxxxxxx.",                 "xxxxxx."),
    (Call::FreeInstance,                      "xxx.xxxx.",                 "xxxxxx."),
    (Call::SetupExperiment,                   "x........",                 "x......"),
    (Call::EnterInitializationMode,           "x........",                 "x......"),
    (Call::ExitInitializationMode,            ".x.......",                 ".x....."),
    (Call::Terminate,                         "..x.x....",                 "..xx..."),
    (Call::Reset,                             "xxx.xxxx.",                 "xxxxxx."),
    (Call::GetReal,                           ".2x.87x7.",                 ".2xxx7."),
    (Call::GetInteger,                        ".2x.87x7.",                 ".2xxx7."),
    (Call::GetBoolean,                        ".2x.87x7.",                 ".2xxx7."),
    (Call::GetString,                         ".2x.87x7.",                 ".2xxx7."),
    (Call::SetReal,                           "136......",                 "1345..."),
    (Call::SetInteger,                        "136......",                 "134...."),
    (Call::SetBoolean,                        "136......",                 "134...."),
    (Call::SetString,                         "136......",                 "134...."),
    (Call::GetFMUstate,                       "xxx.87x7.",                 "xxxxx7."),
    (Call::SetFMUstate,                       "xxx.xxxx.",                 "xxxxxx."),
    (Call::FreeFMUstate,                      "xxx.xxxx.",                 "xxxxxx."),
    (Call::SerializedFMUstateSize,            "xxx.xxxx.",                 "xxxxxx."),
    (Call::SerializeFMUstate,                 "xxx.xxxx.",                 "xxxxxx."),
    (Call::DeSerializeFMUstate,               "xxx.xxxx.",                 "xxxxxx."),
    (Call::GetDirectionalDerivative,          ".xx.87x7.",                 ".xxxx7."),
    (Call::SetRealInputDerivatives,           "xxx......",                 ""),
    (Call::GetRealOutputDerivatives,          "..x.8xx7.",                 ""),
    (Call::DoStep,                            "..x......",                 ""),
    (Call::CancelStep,                        "...x.....",                 ""),
    (Call::GetStatus,                         "..xxx.x..",                 ""),
    (Call::GetRealStatus,                     "..xxx.x..",                 ""),
    (Call::GetIntegerStatus,                  "..xxx.x..",                 ""),
    (Call::GetBooleanStatus,                  "..xxx.x..",                 ""),
    (Call::GetStringStatus,                   "..xxx.x..",                 ""),
    (Call::EnterEventMode,                    "",                          "..xx..."),
    (Call::NewDiscreteStates,                 "",                          "..x...."),
    (Call::EnterContinuousTimeMode,           "",                          "..x...."),
    (Call::CompletedIntegratorStep,           "",                          "...x..."),
    (Call::SetTime,                           "",                          "..8x..."),
    (Call::SetContinuousStates,               "",                          "...x..."),
    (Call::GetEventIndicators,                "",                          ".xxxx7."),
    (Call::GetContinuousStates,               "",                          ".xxxx7."),
    (Call::GetDerivatives,                    "",                          ".xxxx7."),
    (Call::GetNominalsOfContinuousStates,     "",                          "xxxxx7."),
];

/// The Co-Simulation columns an instance can be in (stepInProgress and
/// stepCanceled are never reached), in the order of `CS_STATES`.
const CS_COLUMNS: [usize; 7] = [0, 1, 2, 4, 6, 7, 8];

/// Where this FMU departs from the standard on purpose (see `TABLE`):
/// the call, the state, and whether it is legal here.
const CS_DEVIATIONS: [(Call, FmiState, bool); 7] = [
    (Call::FreeInstance, FmiState::Fatal, true),
    (Call::GetFMUstate, FmiState::Error, false),
    (Call::GetStatus, FmiState::Error, true),
    (Call::GetRealStatus, FmiState::Error, true),
    (Call::GetIntegerStatus, FmiState::Error, true),
    (Call::GetBooleanStatus, FmiState::Error, true),
    (Call::GetStringStatus, FmiState::Error, true),
];
const ME_DEVIATIONS: [(Call, MeState, bool); 4] = [
    (Call::FreeInstance, MeState::Fatal, true),
    (Call::GetFMUstate, MeState::Error, false),
    (Call::GetDerivatives, MeState::InitializationMode, false),
    (
        Call::GetNominalsOfContinuousStates,
        MeState::InitializationMode,
        false,
    ),
];

fn printed_legal(cell: u8) -> bool {
    match cell {
        b'x' | b'1'..=b'9' => true,
        b'.' => false,
        other => panic!("cell {:?} is not x, a digit or .", other as char),
    }
}

/// One kind's side of a row of `STANDARD`: `cells` (the standard's
/// columns, of which `columns` are the states in `states`' order, or ""
/// when the kind has not the function) against `check`, but where
/// `deviations` say otherwise (each must differ from the standard: one
/// equal to it is a stale entry). Returns how many deviations it used.
#[allow(clippy::too_many_arguments)]
fn check_side<S: Copy + PartialEq + std::fmt::Debug>(
    call: Call,
    cells: &str,
    width: usize,
    columns: &[usize],
    states: &[S],
    deviations: &[(Call, S, bool)],
    other_kind: &str,
    check: impl Fn(Call, S) -> Result<(), String>,
) -> usize {
    let fname = name(call);
    if cells.is_empty() {
        for &s in states {
            let msg = check(call, s).unwrap_err();
            assert!(msg.contains(other_kind), "{msg}");
        }
        return 0;
    }
    assert_eq!(cells.len(), width, "{fname}");
    let mut used = 0;
    for (&s, &col) in states.iter().zip(columns) {
        let standard = printed_legal(cells.as_bytes()[col]);
        let want = match deviations.iter().find(|d| d.0 == call && d.1 == s) {
            Some(&(_, _, here)) => {
                assert_ne!(
                    here, standard,
                    "{fname} in {s:?}: the deviation is the standard"
                );
                used += 1;
                here
            }
            None => standard,
        };
        assert_eq!(check(call, s).is_ok(), want, "{fname} in {s:?}");
    }
    used
}

#[test]
fn every_row_matches_the_standard_but_for_the_deviations() {
    let (mut cs_used, mut me_used) = (0, 0);
    for (i, &(call, cs, me)) in STANDARD.iter().enumerate() {
        // Every function once, none left out.
        assert_eq!(call as usize, i, "{}", name(call));
        cs_used += check_side(
            call,
            cs,
            9,
            &CS_COLUMNS,
            &CS_STATES,
            &CS_DEVIATIONS,
            "is a Model Exchange function",
            check_cs,
        );
        me_used += check_side(
            call,
            me,
            7,
            &[0, 1, 2, 3, 4, 5, 6],
            &ME_STATES,
            &ME_DEVIATIONS,
            "is a Co-Simulation function",
            |c, s| check_me(c, s).map(|_| ()),
        );
    }
    assert_eq!(STANDARD.len(), TABLE.len());
    assert_eq!(
        (cs_used, me_used),
        (CS_DEVIATIONS.len(), ME_DEVIATIONS.len())
    );
}

#[test]
fn some_rows() {
    assert!(check_cs(Call::DoStep, FmiState::StepComplete).is_ok());
    assert!(check_cs(Call::DoStep, FmiState::Instantiated).is_err());
    assert!(check_cs(Call::DoStep, FmiState::StepFailed).is_err());
    assert!(check_cs(Call::GetReal, FmiState::Instantiated).is_err());
    assert!(check_cs(Call::GetReal, FmiState::Error).is_ok());
    assert!(check_cs(Call::SetReal, FmiState::Error).is_err());
    assert!(check_cs(Call::SetFMUstate, FmiState::Error).is_ok());
    assert!(check_cs(Call::Reset, FmiState::Fatal).is_err());
    assert!(check_cs(Call::FreeInstance, FmiState::Fatal).is_ok());
    let msg = check_cs(Call::CancelStep, FmiState::StepComplete).unwrap_err();
    assert!(msg.contains("Illegal call sequence") && msg.contains("fmi2CancelStep"));
    for b in 0..7u8 {
        assert_eq!(FmiState::from_byte(b).map(|s| s.to_byte()), Some(b));
    }
    assert_eq!(FmiState::from_byte(7), None);
}

#[test]
fn transitions_follow_a_run() {
    use MeState::*;
    let mut s = Instantiated;
    for (call, after) in [
        (Call::SetupExperiment, Instantiated),
        (Call::EnterInitializationMode, InitializationMode),
        (Call::ExitInitializationMode, EventMode),
        (Call::NewDiscreteStates, EventMode),
        (Call::EnterContinuousTimeMode, ContinuousTimeMode),
        (Call::SetTime, ContinuousTimeMode),
        (Call::SetContinuousStates, ContinuousTimeMode),
        (Call::GetDerivatives, ContinuousTimeMode),
        (Call::CompletedIntegratorStep, ContinuousTimeMode),
        (Call::EnterEventMode, EventMode),
        (Call::NewDiscreteStates, EventMode),
        (Call::Terminate, Terminated),
        (Call::GetReal, Terminated),
        (Call::Reset, Instantiated),
    ] {
        s = check_me(call, s).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s, after, "after {}", name(call));
    }
    let msg = check_me(Call::SetContinuousStates, EventMode).unwrap_err();
    assert!(msg.contains("Illegal call sequence") && msg.contains("fmi2SetContinuousStates"));
    for b in 0..7u8 {
        assert_eq!(MeState::from_byte(b).map(|s| s.to_byte()), Some(b));
    }
    assert_eq!(MeState::from_byte(7), None);
}

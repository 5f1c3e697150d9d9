//! The names of the importer's functions that the core's messages cite.
//! The core serves both faces, so each face gives its own table: FMI 2.0's
//! ([`FMI2`], the default) and FMI 3.0's (in r2r-fmi3). A message then
//! names the function the importer called, and FMI 2.0's stay as they were.

/// One face's function names (and the one flag a message cites).
#[derive(Debug)]
pub struct Api {
    pub set_debug_logging: &'static str,
    /// Where the tolerance, start and stop time are given.
    pub setup_experiment: &'static str,
    pub exit_initialization_mode: &'static str,
    pub do_step: &'static str,
    pub reset: &'static str,
    /// What tells the importer that the run has ended in fmi2DoStep's place.
    pub terminated_flag: &'static str,
    pub set_time: &'static str,
    pub set_continuous_states: &'static str,
    pub get_continuous_states: &'static str,
    pub get_derivatives: &'static str,
    pub get_event_indicators: &'static str,
    pub get_nominals: &'static str,
    pub new_discrete_states: &'static str,
    pub completed_integrator_step: &'static str,
    pub set_fmu_state: &'static str,
    pub deserialize_fmu_state: &'static str,
    pub directional_derivative: &'static str,
    pub output_derivatives: &'static str,
}

/// FMI 2.0's names.
pub static FMI2: Api = Api {
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    do_step: "fmi2DoStep",
    reset: "fmi2Reset",
    terminated_flag: "fmi2Terminated",
    set_time: "fmi2SetTime",
    set_continuous_states: "fmi2SetContinuousStates",
    get_continuous_states: "fmi2GetContinuousStates",
    get_derivatives: "fmi2GetDerivatives",
    get_event_indicators: "fmi2GetEventIndicators",
    get_nominals: "fmi2GetNominalsOfContinuousStates",
    new_discrete_states: "fmi2NewDiscreteStates",
    completed_integrator_step: "fmi2CompletedIntegratorStep",
    set_fmu_state: "fmi2SetFMUstate",
    deserialize_fmu_state: "fmi2DeSerializeFMUstate",
    directional_derivative: "fmi2GetDirectionalDerivative",
    output_derivatives: "fmi2GetRealOutputDerivatives",
};

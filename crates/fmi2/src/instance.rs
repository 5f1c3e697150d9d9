//! One FMU instance: parameters, inputs, the stepping core and the logger,
//! with one method per FMI function. The exports check the state machine
//! before calling a method and move to the error state after an fmi2Error;
//! the methods only do the work, mapping the interface table
//! (`r2r_interface`) to FMI value references. No `unsafe` here.
//!
//! This file: the instance and its life cycle (instantiation, setup,
//! initialization, terminate, reset). The methods of the other FMI
//! functions are split by job: `values` (get and set by value reference),
//! `cosim` (input derivatives, fmi2DoStep, status), `output_rates`,
//! `directional`, `state` (FMU states), `exchange` (Model Exchange).

use super::logger::{Category, Logger};
use super::state_machine::{FmiState, MeState};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::exchange::Exchange;
use r2r_core::machine::{FieldError, Machine};
use r2r_core::model::{InputValues, Outputs};
use r2r_core::numbers::Short;
use r2r_core::simulation::Simulation;
use r2r_interface::{start_inputs, VariableTable};

pub const OK: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Fatal;

/// Relative mismatch of `currentCommunicationPoint` accepted as round-off.
pub const TIME_MATCH: f64 = 1e-9;

/// The round-off accepted at time `t`: `TIME_MATCH` relative, absolute
/// below 1 s.
pub fn time_slack(t: f64) -> f64 {
    TIME_MATCH * t.abs().max(1.0)
}

mod api;
mod cosim;
mod directional;
mod exchange;
mod output_rates;
mod state;
mod values;

pub use api::{Api, FMI2};
pub(crate) use values::wrong_type;

/// Which interface the importer instantiated (fmi2Instantiate's fmuType):
/// it decides the state machine the calls are checked against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    CoSimulation,
    ModelExchange,
}

/// The parameters before the run, or the run.
// One per instance, moved rarely: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
enum Phase {
    /// Until fmi2ExitInitializationMode: the parameters set so far (checked
    /// one by one against their rows, as a whole only on leaving), and the
    /// outputs of their initial state, computed when asked (None: stale).
    Setup {
        machine: Machine,
        preview: Option<Outputs>,
    },
    /// The stepping core, which owns the machine from then on.
    Running(Simulation),
    /// The Model Exchange core, the importer integrating.
    Exchange(Exchange),
}

pub struct Instance {
    pub logger: Logger,
    pub state: FmiState,
    pub kind: Kind,
    /// The Model Exchange state (used when `kind` is ModelExchange).
    pub me_state: MeState,
    guid: String,
    table: VariableTable,
    /// A hosted component (`r2r_interface::component`, `hosted.rs`) instead of the
    /// plant: None for the plant's FMU.
    pub(super) component: Option<Box<dyn r2r_interface::component::Component + Send>>,
    /// The machine as loaded from the resources: the start values, for
    /// fmi2Reset and for reading serialized states.
    base: Machine,
    phase: Phase,
    inputs: InputValues,
    rates: InputValues,
    pub(super) start_time: f64,
    tolerance: Option<f64>,
    pub(super) stop_time: Option<f64>,
    pub(super) terminated: bool,
    pub(super) last_successful_time: f64,
    pub(super) last_step_status: fmi2Status,
    /// A hosted component's out-of-range measurements this episode.
    pub(super) input_notices: super::hosted::InputNotices,
    /// The names the messages give the functions: the face's (FMI 2.0's
    /// unless the FMI 3.0 face sets its own).
    pub api: &'static Api,
}

impl Instance {
    /// An instance of the FMU built from `machine`, in state Instantiated.
    pub fn new(logger: Logger, machine: Machine) -> Instance {
        Instance::of_kind(logger, machine, Kind::CoSimulation)
    }

    /// An instance of either kind, in state Instantiated.
    pub fn of_kind(logger: Logger, machine: Machine, kind: Kind) -> Instance {
        let table = VariableTable::new(&machine);
        let guid = table.guid(&machine.guid());
        let rates = InputValues::zeros(machine.rolls.len(), machine.spans.len());
        Instance {
            logger,
            state: FmiState::Instantiated,
            kind,
            me_state: MeState::Instantiated,
            guid,
            table,
            component: None,
            inputs: start_inputs(&machine),
            rates,
            phase: Phase::Setup {
                machine: machine.clone(),
                preview: None,
            },
            base: machine,
            start_time: 0.0,
            tolerance: None,
            stop_time: None,
            terminated: false,
            last_successful_time: 0.0,
            last_step_status: OK,
            input_notices: Default::default(),
            api: &FMI2,
        }
    }

    /// An instance of the FMU of `component` for `machine` (its rolls and
    /// spans), in state Instantiated.
    pub fn hosting(
        logger: Logger,
        machine: Machine,
        component: Box<dyn r2r_interface::component::Component + Send>,
    ) -> Instance {
        let mut inst = Instance::new(logger, machine);
        inst.table = component.table().clone();
        inst.guid = inst.table.guid(&r2r_interface::component::guid(
            component.kind(),
            &inst.base,
        ));
        inst.component = Some(component);
        inst
    }

    /// The current parameters.
    fn machine(&self) -> &Machine {
        match &self.phase {
            Phase::Setup { machine, .. } => machine,
            Phase::Running(sim) => sim.model().machine(),
            Phase::Exchange(ex) => ex.model().machine(),
        }
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// Logs `msg` as an error and returns fmi2Error.
    pub fn error(&self, msg: &str) -> fmi2Status {
        self.logger.log(ERROR, Category::StatusError, msg);
        ERROR
    }

    /// Inputs or parameters changed: the core's outputs follow at once (its
    /// inputs are replaced, rates included), the preview is recomputed.
    fn inputs_changed(&mut self) {
        let held = match &mut self.phase {
            Phase::Setup { preview, .. } => {
                *preview = None;
                Ok(())
            }
            Phase::Running(sim) => sim
                .set_inputs_from(&self.inputs, &self.rates)
                .map_err(|e| e.to_string()),
            Phase::Exchange(ex) => ex
                .set_inputs(self.inputs.clone())
                .map_err(|e| e.to_string()),
        };
        // The instance sizes its inputs from its own machine and checks
        // them finite, so a refusal would be a bug: logged, never a default.
        if let Err(e) = held {
            self.error(&e);
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> fmi2Status {
        match self.logger.set_debug_logging(on, names) {
            Ok(()) => OK,
            Err(unknown) => self.error(&format!(
                "{}: unknown log categor{} {}; known: logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll",
                self.api.set_debug_logging,
                if unknown.len() == 1 { "y" } else { "ies" },
                unknown.join(", ")
            )),
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status {
        let f = self.api.setup_experiment;
        if let Some(tol) = tolerance {
            // The importer's tolerance replaces `rtol`: the same rule.
            if let Some(why) = r2r_core::machine::tolerance_refusal(tol) {
                return self.error(&format!("{f}: tolerance = {} {why}", Short(tol)));
            }
        }
        if !start.is_finite() {
            return self.error(&format!("{f}: startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.error(&format!(
                    "{f}: stopTime = {} must be finite and >= startTime = {}",
                    Short(stop),
                    Short(start)
                ));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.last_successful_time = start;
        self.inputs_changed();
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.state = FmiState::InitializationMode;
        self.inputs_changed();
        OK
    }

    pub(crate) fn log_field_errors(&self, fname: &str, errs: &[FieldError]) -> fmi2Status {
        for e in errs {
            self.error(&format!(
                "{fname}: invalid parameter {}: {}",
                e.field, e.reason
            ));
        }
        ERROR
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        let f = self.api.exit_initialization_mode;
        if self.component.is_some() {
            return super::hosted::exit_initialization_mode(self);
        }
        if self.kind == Kind::ModelExchange {
            return self.exit_to_exchange();
        }
        let machine = self.machine().clone();
        let rtol = self.tolerance.unwrap_or(machine.parameters.rtol);
        match Simulation::new(machine, self.start_time, rtol) {
            Ok(sim) => {
                self.phase = Phase::Running(sim);
                self.state = FmiState::StepComplete;
                self.last_successful_time = self.start_time;
                self.inputs_changed();
                OK
            }
            Err(r2r_core::simulation::SetupError::Machine(errs)) => self.log_field_errors(f, &errs),
            Err(e) => self.error(&format!("{f}: {e}")),
        }
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.state = FmiState::Terminated;
        OK
    }

    /// Back to Instantiated with the start values (logging settings kept).
    pub fn reset(&mut self) -> fmi2Status {
        self.state = FmiState::Instantiated;
        self.phase = Phase::Setup {
            machine: self.base.clone(),
            preview: None,
        };
        self.inputs = start_inputs(&self.base);
        self.rates = InputValues::zeros(self.base.rolls.len(), self.base.spans.len());
        self.start_time = 0.0;
        self.tolerance = None;
        self.stop_time = None;
        self.terminated = false;
        self.last_successful_time = 0.0;
        self.last_step_status = OK;
        super::hosted::reset(self);
        self.inputs_changed();
        OK
    }

    /// Every span's whole profile now (`r2r_core::model::SpanProfile`):
    /// the FMI 3.0 face's array variables.
    pub fn span_profiles(&self) -> Result<Vec<r2r_core::model::SpanProfile>, String> {
        let (model, t, y) = self.model_here()?;
        Ok(model.span_profiles(t, &y))
    }

    /// The time now: the start time before the run, then the core's.
    pub fn current_time(&self) -> f64 {
        match &self.phase {
            Phase::Setup { .. } => self.start_time,
            Phase::Running(sim) => sim.time(),
            Phase::Exchange(ex) => ex.time(),
        }
    }

    /// The machine's parameters as set so far (before the run) or running.
    pub fn current_machine(&self) -> &Machine {
        self.machine()
    }

    /// The variable table (tests and the exports' diagnostics).
    pub fn table(&self) -> &VariableTable {
        &self.table
    }
}

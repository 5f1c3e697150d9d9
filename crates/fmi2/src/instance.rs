//! One FMU instance: parameters, inputs, the stepping core and the logger,
//! with one method per FMI function. The exports check the state machine
//! before calling a method and move to the error state after an fmi2Error;
//! the methods only do the work, mapping the interface table
//! (`r2r_interface`) to FMI value references. No `unsafe` here.

use super::fmu_state::{Core, FmuState};
use super::logger::{Category, Logger};
use super::state_machine::{FmiState, MeState};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::exchange::Exchange;
use r2r_core::machine::{FieldError, Machine};
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_core::numbers::Short;
use r2r_core::simulation::{EndReason, NoticeKind, SimError, Simulation, StepOutcome};
use r2r_interface::{
    input_slot, read_input, read_output, start_inputs, Binding, Causality, Value, VarType,
    Variability, Variable, VariableTable,
};

pub const OK: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi_sys::fmi2::fmi2Status_fmi2Fatal;

/// Relative mismatch of `currentCommunicationPoint` accepted as round-off.
pub const TIME_MATCH: f64 = 1e-9;

mod directional;
mod exchange;
mod output_rates;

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
                .set_inputs(self.inputs.clone(), self.rates.clone())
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
                "fmi2SetDebugLogging: unknown log categor{} {}; known: logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll",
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
        if let Some(tol) = tolerance {
            // The importer's tolerance replaces `rtol`: the same rule.
            if let Some(why) = r2r_core::machine::parameter_row("rtol")
                .map_or(Some("must be in (0, 1)".into()), |r| {
                    r.refusal(Value::Real(tol))
                })
            {
                return self.error(&format!(
                    "fmi2SetupExperiment: tolerance = {} {why}",
                    Short(tol)
                ));
            }
        }
        if !start.is_finite() {
            return self.error(&format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.error(&format!(
                    "fmi2SetupExperiment: stopTime = {} must be finite and >= startTime = {}",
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
        const F: &str = "fmi2ExitInitializationMode";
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
            Err(r2r_core::simulation::SetupError::Machine(errs)) => self.log_field_errors(F, &errs),
            Err(e) => self.error(&format!("{F}: {e}")),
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

    fn lookup(&self, fname: &str, vr: u32, ty: VarType) -> Result<&Variable, String> {
        let v = self
            .table
            .get(vr)
            .ok_or_else(|| format!("{fname}: unknown value reference {vr}"))?;
        if v.ty != ty {
            return Err(format!(
                "{fname}: value reference {vr} ({}) is a {}, not a {}",
                v.name,
                v.ty.name(),
                ty.name()
            ));
        }
        Ok(v)
    }

    /// Outputs at the current time for the current inputs and parameters:
    /// from the core, or before it exists from the initial state.
    fn outputs(&mut self) -> Result<&Outputs, String> {
        let t = self.start_time;
        match &mut self.phase {
            Phase::Running(sim) => Ok(sim.outputs()),
            Phase::Exchange(ex) => Ok(ex.outputs()),
            Phase::Setup { machine, preview } => {
                if preview.is_none() {
                    let mut model = Model::new(machine.clone())
                        .map_err(|errs| format!("outputs cannot be computed: {errs}"))?;
                    let mut y = vec![0.0; model.state_len()];
                    model.initial_state(&mut y);
                    model
                        .set_inputs(InputRamp {
                            t0: t,
                            value: self.inputs.clone(),
                            rate: self.rates.clone(),
                        })
                        .map_err(|e| format!("outputs cannot be computed: {e}"))?;
                    let mut out = Outputs::default();
                    model.outputs(t, &y, &mut out);
                    *preview = Some(out);
                }
                preview
                    .as_ref()
                    .ok_or_else(|| "outputs unavailable".to_string())
            }
        }
    }

    /// Values of `vrs`, all of type `ty`.
    pub fn get(&mut self, fname: &str, vrs: &[u32], ty: VarType) -> Result<Vec<Value>, fmi2Status> {
        if self.component.is_some() {
            return super::hosted::get(self, fname, vrs, ty);
        }
        let mut bindings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.lookup(fname, vr, ty) {
                Ok(v) => bindings.push((v.causality, v.binding)),
                Err(msg) => return Err(self.error(&msg)),
            }
        }
        let mut values = Vec::with_capacity(vrs.len());
        for (causality, binding) in bindings {
            let value = match (causality, binding) {
                (Causality::Parameter, Binding::Parameter(p)) => self.machine().parameter(p),
                (Causality::Parameter, _) => None,
                (Causality::Input, _) => read_input(&self.inputs, binding).map(Value::Real),
                (Causality::Output, _) => match self.outputs() {
                    Ok(out) => read_output(out, binding),
                    Err(msg) => return Err(self.error(&format!("{fname}: {msg}"))),
                },
                (Causality::Local, _) => match self.local_value(binding) {
                    Ok(x) => Some(Value::Real(x)),
                    Err(msg) => return Err(self.error(&format!("{fname}: {msg}"))),
                },
            };
            match value {
                Some(v) => values.push(v),
                None => {
                    return Err(self.error(&format!("{fname}: internal: no value for {binding:?}")))
                }
            }
        }
        Ok(values)
    }

    /// Why `value` may not be written to `v` now, or None.
    fn refuse_write(&self, fname: &str, v: &Variable, value: &Value) -> Option<String> {
        let name = &v.name;
        if v.causality == Causality::Output {
            return Some(format!("{fname}: {name} is an output and cannot be set"));
        }
        if v.causality == Causality::Local {
            return Some(format!(
                "{fname}: {name} is a continuous state or derivative; states are set with fmi2SetContinuousStates (Model Exchange)"
            ));
        }
        let before_init = matches!(
            self.state,
            FmiState::Instantiated | FmiState::InitializationMode
        );
        if v.variability == Variability::Fixed && !before_init {
            return Some(format!(
                "{fname}: {name} is a fixed parameter and cannot be set after fmi2ExitInitializationMode"
            ));
        }
        let x = match *value {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(_) => return None,
        };
        if !x.is_finite() {
            return Some(format!(
                "{fname}: {name} = {x} refused: the value is not finite"
            ));
        }
        // The range is the row's (parameters) or none (inputs). The refused
        // value is printed exactly (`{x}`, not numbers::Short): rounded, it
        // could read as the very bound it breaks.
        v.range
            .violation(x)
            .map(|why| format!("{fname}: {name} = {x} is out of range: {why}"))
    }

    /// Writes `values` to `vrs`: everything is checked first, and on any
    /// refusal nothing is applied.
    pub fn set(&mut self, fname: &str, vrs: &[u32], values: &[Value], ty: VarType) -> fmi2Status {
        if self.component.is_some() {
            return super::hosted::set(self, fname, vrs, values, ty);
        }
        let mut refusals = Vec::new();
        let mut targets = Vec::with_capacity(vrs.len());
        for (&vr, value) in vrs.iter().zip(values) {
            match self.lookup(fname, vr, ty) {
                Ok(v) => match self.refuse_write(fname, v, value) {
                    Some(msg) => refusals.push(msg),
                    None => targets.push((v.causality, v.binding)),
                },
                Err(msg) => refusals.push(msg),
            }
        }
        if !refusals.is_empty() {
            for msg in &refusals {
                self.error(msg);
            }
            if refusals.len() < vrs.len() {
                self.error(&format!("{fname}: nothing of this call was applied"));
            }
            return ERROR;
        }
        // Parameters of a running core are all or nothing too: tried on a
        // copy first (tunable parameters are a handful, the copy is cheap).
        let running = match &self.phase {
            Phase::Running(sim) => Some(sim.model()),
            Phase::Exchange(ex) => Some(ex.model()),
            Phase::Setup { .. } => None,
        };
        if let Some(model) = running {
            let mut trial = model.clone();
            for ((_, binding), value) in targets.iter().zip(values) {
                if let Binding::Parameter(p) = binding {
                    if let Err(errs) = trial.set_parameter(*p, *value) {
                        return self.log_field_errors(fname, &errs);
                    }
                }
            }
        }
        for ((_, binding), value) in targets.into_iter().zip(values) {
            if let Err(errs) = self.apply(binding, *value) {
                return self.log_field_errors(fname, &errs);
            }
        }
        self.inputs_changed();
        OK
    }

    /// Writes one checked value: a parameter into the one machine (the
    /// setup's, or the running core's through its validating setter), an
    /// input into the inputs.
    fn apply(&mut self, binding: Binding, value: Value) -> Result<(), Vec<FieldError>> {
        match (binding, &mut self.phase) {
            (Binding::Parameter(p), Phase::Setup { machine, .. }) => {
                machine.set_parameter(p, value).map_err(|e| vec![e])
            }
            (Binding::Parameter(p), Phase::Running(sim)) => {
                sim.set_parameter(p, value).map_err(|e| e.0)
            }
            (Binding::Parameter(p), Phase::Exchange(ex)) => {
                ex.set_parameter(p, value).map_err(|e| e.0)
            }
            (b, _) => {
                if let (Some(slot), Value::Real(x)) = (input_slot(&mut self.inputs, b), value) {
                    *slot = x;
                }
                Ok(())
            }
        }
    }

    /// First derivatives of Real inputs for the next fmi2DoStep.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> fmi2Status {
        if self.component.is_some() {
            return self.error("fmi2SetRealInputDerivatives: this component does not interpolate inputs (canInterpolateInputs = false)");
        }
        const F: &str = "fmi2SetRealInputDerivatives";
        let mut refusals = Vec::new();
        let mut targets = Vec::new();
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = match self.lookup(F, vr, VarType::Real) {
                Ok(v) => v,
                Err(msg) => {
                    refusals.push(msg);
                    continue;
                }
            };
            if v.causality != Causality::Input {
                refusals.push(format!("{F}: {} is not an input", v.name));
            } else if order != 1 {
                refusals.push(format!(
                    "{F}: {}: derivative order {order} refused; this FMU interpolates inputs to first order only",
                    v.name
                ));
            } else if !x.is_finite() {
                refusals.push(format!(
                    "{F}: {} derivative = {x} refused: the value is not finite",
                    v.name
                ));
            } else {
                targets.push(v.binding);
            }
        }
        if !refusals.is_empty() {
            for msg in &refusals {
                self.error(msg);
            }
            return ERROR;
        }
        for (binding, &x) in targets.into_iter().zip(values) {
            if let Some(slot) = input_slot(&mut self.rates, binding) {
                *slot = x;
            }
        }
        self.inputs_changed();
        OK
    }

    pub fn do_step(&mut self, t_c: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        if self.component.is_some() {
            return super::hosted::do_step(self, t_c, h);
        }
        let stop_time = self.stop_time;
        let Phase::Running(sim) = &mut self.phase else {
            return self.error(&format!("{F}: internal: no simulation"));
        };
        let t = sim.time();
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "{F}: communicationStepSize = {} must be finite and > 0",
                Short(h)
            ));
        }
        if !t_c.is_finite() || (t_c - t).abs() > TIME_MATCH * t.abs().max(1.0) {
            return self.error(&format!(
                "{F}: currentCommunicationPoint = {} does not match the FMU's time {}",
                Short(t_c),
                Short(t)
            ));
        }
        // FMI 2.0 (fmi2SetupExperiment): with a defined stop time the FMU
        // may not be stepped past it; round-off is accepted as for t_c.
        if let Some(stop) = stop_time {
            if t + h > stop + TIME_MATCH * stop.abs().max(1.0) {
                let msg = format!(
                    "{F}: the step to t = {} s passes the stop time {} s set by fmi2SetupExperiment",
                    Short(t + h),
                    Short(stop)
                );
                return self.error(&msg);
            }
        }
        // The derivatives hold for this step only.
        let zero = InputValues::zeros(self.base.rolls.len(), self.base.spans.len());
        let rates = std::mem::replace(&mut self.rates, zero);
        if let Err(e) = sim.set_inputs(self.inputs.clone(), rates) {
            let msg = format!("{F}: {e}");
            return self.error(&msg);
        }
        let outcome = sim.do_step(h);
        let t_end = sim.time();
        let status = match outcome {
            Ok(StepOutcome::Ok) => {
                self.last_successful_time = t_end;
                OK
            }
            Ok(StepOutcome::Warning(notices)) => {
                self.last_successful_time = t_end;
                for n in notices {
                    let what = match n.kind {
                        NoticeKind::Slack => "went slack (it carries no tension)",
                        NoticeKind::Supercritical => "became supercritical (v* >= 1)",
                    };
                    let msg = format!(
                        "{F}: {} {what} in the step ending at t = {} s",
                        Machine::span_name(n.span),
                        Short(t_end)
                    );
                    let cat = if self.logger_category_on(Category::StatusWarning) {
                        Category::StatusWarning
                    } else {
                        Category::Events
                    };
                    self.logger.log(WARNING, cat, &msg);
                }
                WARNING
            }
            Ok(StepOutcome::Discard(reason)) => {
                self.last_successful_time = t_end;
                self.terminated = true;
                self.state = FmiState::StepFailed;
                let why = match reason {
                    EndReason::WinderAtCore { roll } => format!(
                        "{} reached its core radius",
                        self.base
                            .rolls
                            .get(roll)
                            .map_or("a winder", |r| r.name.as_str())
                    ),
                    EndReason::NonFinite => "a state became non-finite".to_string(),
                    EndReason::StepSizeUnderflow => {
                        "the integrator could not make progress (step size at round-off)"
                            .to_string()
                    }
                };
                self.logger.log(
                    DISCARD,
                    Category::StatusDiscard,
                    &format!(
                        "{F}: the run ended at t = {} s: {why}; fmi2Terminated is now true",
                        Short(t_end)
                    ),
                );
                DISCARD
            }
            Err(SimError::Terminated) => self.error(&format!("{F}: the run has already ended")),
            Err(e) => self.error(&format!("{F}: {e}")),
        };
        self.last_step_status = status;
        status
    }

    fn logger_category_on(&self, c: Category) -> bool {
        self.logger.is_enabled(c)
    }

    pub fn get_fmu_state(&self) -> FmuState {
        FmuState {
            fmi_state: self.state,
            core: match (&self.component, &self.phase) {
                (Some(c), _) => Core::Component(c.save()),
                (None, phase) => match phase {
                    Phase::Setup { machine, .. } => Core::Setup(machine.clone()),
                    Phase::Running(sim) => Core::Running(Box::new(sim.snapshot())),
                    Phase::Exchange(ex) => Core::Exchange(Box::new(ex.snapshot()), self.me_state),
                },
            },
            inputs: self.inputs.clone(),
            rates: self.rates.clone(),
            start_time: self.start_time,
            tolerance: self.tolerance,
            stop_time: self.stop_time,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
            last_step_status: self.last_step_status,
        }
    }

    /// What a state holds of the FMI record for plant and component alike:
    /// the machine's state, the experiment's times, the last step's outcome.
    pub(super) fn restore_fmi_record(&mut self, s: &FmuState) {
        self.state = s.fmi_state;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.terminated = s.terminated;
        self.last_successful_time = s.last_successful_time;
        self.last_step_status = s.last_step_status;
    }

    pub fn set_fmu_state(&mut self, s: &FmuState) -> fmi2Status {
        const F: &str = "fmi2SetFMUstate";
        if matches!(s.fmi_state, FmiState::Error | FmiState::Fatal) {
            return self.error(&format!(
                "{F}: the state was taken in state {:?}",
                s.fmi_state
            ));
        }
        if self.component.is_some() {
            return super::hosted::set_fmu_state(self, s);
        }
        let me_core = matches!(s.core, Core::Exchange(..));
        if matches!(s.core, Core::Exchange(..) | Core::Running(_))
            && me_core != (self.kind == Kind::ModelExchange)
        {
            return self.error(&format!(
                "{F}: the state was taken from an instance of the other kind (Model Exchange / Co-Simulation) than this one ({:?})",
                self.kind
            ));
        }
        self.phase = match &s.core {
            Core::Setup(machine) => Phase::Setup {
                machine: machine.clone(),
                preview: None,
            },
            // The snapshot carries machine, method and tolerances.
            Core::Running(snap) => match Simulation::from_snapshot(snap) {
                Ok(sim) => Phase::Running(sim),
                Err(e) => return self.error(&format!("{F}: {e}")),
            },
            Core::Component(_) => {
                return self.error(&format!("{F}: the state is a component's, not the plant's"))
            }
            Core::Exchange(snap, _) => match Exchange::new(snap.machine().clone(), snap.time()) {
                Ok(mut ex) => match ex.restore(snap) {
                    Ok(()) => Phase::Exchange(ex),
                    Err(e) => return self.error(&format!("{F}: {e}")),
                },
                Err(e) => return self.error(&format!("{F}: {e}")),
            },
        };
        self.me_state = match &s.core {
            Core::Exchange(_, mode) => *mode,
            Core::Setup(_) if s.fmi_state == FmiState::InitializationMode => {
                MeState::InitializationMode
            }
            _ => MeState::Instantiated,
        };
        self.restore_fmi_record(s);
        self.inputs = s.inputs.clone();
        self.rates = s.rates.clone();
        self.tolerance = s.tolerance;
        // The core's inputs are those of the snapshot (so its outputs are
        // as they were when the state was taken).
        OK
    }

    pub fn serialize(&self, s: &FmuState) -> Vec<u8> {
        s.to_bytes(&self.guid)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState, fmi2Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        let s = FmuState::from_bytes(bytes, &self.guid, &self.base)
            .map_err(|msg| self.error(&format!("{F}: {msg}")))?;
        if self.component.is_some() {
            super::hosted::check_state(self, &s)?;
        }
        Ok(s)
    }

    /// fmi2Get/SetString: this FMU has no String variables.
    pub fn no_strings(&self, fname: &str, vrs: &[u32]) -> fmi2Status {
        for &vr in vrs {
            let msg = match self.table.get(vr) {
                Some(v) => format!(
                    "{fname}: value reference {vr} ({}) is a {}, not a String",
                    v.name,
                    v.ty.name()
                ),
                None => format!("{fname}: unknown value reference {vr}"),
            };
            self.error(&msg);
        }
        if vrs.is_empty() {
            OK
        } else {
            ERROR
        }
    }

    /// A status kind this FMU does not provide: fmi2Discard, as the
    /// standard asks for a status that is not available.
    pub fn status_unavailable(&self, fname: &str, kind: u32) -> fmi2Status {
        self.logger.log(
            DISCARD,
            Category::StatusDiscard,
            &format!("{fname}: status kind {kind} is not available from this FMU"),
        );
        DISCARD
    }

    pub fn last_step_status(&self) -> fmi2Status {
        self.last_step_status
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    pub fn terminated(&self) -> bool {
        self.terminated
    }

    /// The variable table (tests and the exports' diagnostics).
    pub fn table(&self) -> &VariableTable {
        &self.table
    }
}

//! Model Exchange core: the model of MODEL.md handed to the importer's
//! integrator. Interface-neutral (no FMI types): the FMI layer maps
//! `fmi2SetTime`, `fmi2SetContinuousStates`, `fmi2GetDerivatives`,
//! `fmi2GetEventIndicators`, `fmi2NewDiscreteStates` and
//! `fmi2CompletedIntegratorStep` onto the methods here.
//!
//! Semantics of the switches (see `events` for the list): the right-hand
//! side is the model's own, the same function Co-Simulation integrates
//! (the `max(.., 0)` of the transmitted tension evaluated at the current
//! state, no mode frozen between events). So `derivatives` equals the CS
//! right-hand side bit for bit, and the outputs agree with CS whatever the
//! importer's integrator does between events. The event indicators change
//! sign exactly where the model switches, so an integrator that locates
//! them (CVode) restarts at each discontinuity instead of stepping over it;
//! the discrete memory (slack and supercritical episodes, the end of the
//! run) changes only at events, as the CS run's does at its steps.
//!
//! The real line's switches (LINES.md §2, §5) are modes of the model
//! (`Model::modes`: a dancer held at a stop, a span broken) that its
//! right-hand side honours; they change at events only, in
//! [`Exchange::update_discrete_states`], and there the continuous states
//! change too (a dancer clamped at its stop, a broken span's `T~ := 0`).

pub mod events;
pub mod snapshot;

pub use events::Indicator;
pub use snapshot::ExchangeSnapshot;

use crate::machine::{FieldError, InvalidMachine, Machine, ParamRef, Value};
use crate::model::{InputRamp, InputValues, Model, Outputs};
use crate::numbers::Short;
use crate::simulation::{line_notices, EndReason, Notice, NoticeKind, SetupError, SnapshotError};
use crate::solver::System;

/// Misuse of the interface: which quantity, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExchangeError {
    /// A value the importer passed is unusable (names the variable).
    Invalid(FieldError),
    /// The run has ended (MODEL.md §8); only reading is possible.
    Terminated(EndReason),
}

impl std::fmt::Display for ExchangeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExchangeError::Invalid(e) => write!(f, "{}: {}", e.field, e.reason),
            ExchangeError::Terminated(r) => write!(f, "the run has ended ({r:?})"),
        }
    }
}

fn invalid(field: &str, reason: String) -> ExchangeError {
    ExchangeError::Invalid(FieldError {
        field: field.into(),
        reason,
    })
}

/// Result of an event update (`fmi2NewDiscreteStates`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EventUpdate {
    /// Episodes that began at this event (log once, `fmi2Warning`).
    pub notices: Vec<Notice>,
    /// The run ends here (MODEL.md §8): `terminateSimulation`.
    pub end: Option<EndReason>,
    /// Passes of the event iteration until the discrete memory settled.
    pub iterations: usize,
    /// The continuous states changed at this event (a dancer reached its
    /// stop, a span broke): `valuesOfContinuousStatesChanged`.
    pub states_changed: bool,
}

/// Result of the completed-integrator-step hook.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepHook {
    /// The discrete memory would change (an indicator crossed twice within
    /// the step, or the importer does not locate events): enter event mode.
    pub enter_event_mode: bool,
    /// The run cannot continue (a non-finite state).
    pub terminate: bool,
}

/// The discrete memory of one run: per-span episode flags and the end.
#[derive(Debug, Clone, PartialEq)]
struct Memory {
    slack: Vec<bool>,
    supercritical: Vec<bool>,
    end: Option<EndReason>,
}

/// One machine under Model Exchange: time, continuous states, inputs and the
/// discrete memory.
#[derive(Debug, Clone)]
pub struct Exchange {
    model: Model,
    t: f64,
    y: Vec<f64>,
    inputs: InputValues,
    memory: Memory,
    indicators: Vec<Indicator>,
    outputs: Outputs,
    outputs_current: bool,
}

/// Upper bound of the event iteration; the memory is a function of the
/// continuous state, so it settles in one pass and the second confirms;
/// a line switch may bring another with it (a break that frees a dancer:
/// `Model::apply_line_switches` takes the breaks first), one more pass.
const MAX_EVENT_ITERATIONS: usize = 6;

impl Exchange {
    /// MODEL.md §7 initial state at `start_time`, inputs at their start
    /// values ([`crate::model::start_inputs`], as in CS). Episodes present
    /// at the start are known, not news (as in CS).
    pub fn new(machine: Machine, start_time: f64) -> Result<Exchange, SetupError> {
        if !start_time.is_finite() {
            return Err(SetupError::StartTime(start_time));
        }
        let model = Model::new(machine).map_err(SetupError::Machine)?;
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let ns = model.machine().spans.len();
        let inputs = crate::model::start_inputs(model.machine());
        let indicators = events::indicators(&model);
        let mut ex = Exchange {
            model,
            t: start_time,
            y,
            inputs: inputs.clone(),
            memory: Memory {
                slack: vec![false; ns],
                supercritical: vec![false; ns],
                end: None,
            },
            indicators,
            outputs: Outputs::default(),
            outputs_current: false,
        };
        ex.apply_inputs(inputs);
        ex.update_episodes();
        Ok(ex)
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Sets a tunable parameter (validated, all or nothing; see
    /// [`Model::set_parameter`]).
    pub fn set_parameter(&mut self, p: ParamRef, value: Value) -> Result<(), InvalidMachine> {
        self.model.set_parameter(p, value)?;
        self.outputs_current = false;
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    pub fn set_time(&mut self, t: f64) -> Result<(), ExchangeError> {
        if !t.is_finite() {
            return Err(invalid(
                "time",
                format!("{} is not a finite time", Short(t)),
            ));
        }
        // Inputs are held between settings (rate 0: no input derivatives
        // in ME), so the ramp's origin needs no update.
        self.t = t;
        self.outputs_current = false;
        Ok(())
    }

    pub fn state_len(&self) -> usize {
        self.y.len()
    }

    pub fn states(&self) -> &[f64] {
        &self.y
    }

    /// The continuous states from the importer's integrator. Refuses a wrong
    /// length or a non-finite value (naming the state's index).
    pub fn set_states(&mut self, x: &[f64]) -> Result<(), ExchangeError> {
        if x.len() != self.y.len() {
            return Err(invalid(
                "continuous states",
                format!("{} values given, the model has {}", x.len(), self.y.len()),
            ));
        }
        if let Some(j) = x.iter().position(|v| !v.is_finite()) {
            return Err(invalid(
                &format!("x[{j}]"),
                format!("state value {} is not finite", x[j]),
            ));
        }
        self.y.copy_from_slice(x);
        self.outputs_current = false;
        Ok(())
    }

    /// Nominal value of every state: its absolute-tolerance scale (per kind,
    /// from the machine's magnitudes; `Model::tolerance_scales`).
    pub fn nominals(&self) -> Vec<f64> {
        self.model.abs_tolerances(1.0)
    }

    pub fn inputs(&self) -> &InputValues {
        &self.inputs
    }

    /// Input values from now on, held until the next setting.
    pub fn set_inputs(&mut self, value: InputValues) -> Result<(), ExchangeError> {
        let (nr, ns) = (self.model.machine().rolls.len(), self.y_spans());
        if !value.fits(nr, ns) {
            return Err(invalid(
                "inputs",
                format!(
                    "{} torques, {} disturbances and {} disturbance rates given, the machine has {nr} rolls and {ns} spans",
                    value.tau.len(),
                    value.disturbance.len(),
                    value.disturbance_rate.len()
                ),
            ));
        }
        if let Some(v) = value.all().find(|v| !v.is_finite()) {
            return Err(invalid("inputs", format!("input value {v} is not finite")));
        }
        // LINES.md §3: a nip presses, it cannot pull.
        for k in self.model.machine().traction_rolls() {
            let r = &self.model.machine().rolls[k];
            if r.has_nip() && value.load[k] < 0.0 {
                return Err(invalid(
                    &format!("{}.N_nip", r.name),
                    format!(
                        "{} N: a nip's load must be >= 0",
                        crate::numbers::Short(value.load[k])
                    ),
                ));
            }
        }
        self.apply_inputs(value);
        Ok(())
    }

    fn y_spans(&self) -> usize {
        self.model.machine().spans.len()
    }

    fn apply_inputs(&mut self, value: InputValues) {
        let (nr, ns) = (self.model.machine().rolls.len(), self.y_spans());
        self.model
            .set_inputs(InputRamp {
                t0: self.t,
                value: value.clone(),
                rate: InputValues::zeros(nr, ns),
            })
            // Shapes checked by `set_inputs` or taken from the model itself.
            .expect("inputs shaped by the machine");
        self.inputs = value;
        self.outputs_current = false;
    }

    /// `dx/dt` at the current (t, x, inputs): the model's right-hand side.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), ExchangeError> {
        if dx.len() != self.y.len() {
            return Err(invalid(
                "derivatives",
                format!("{} slots given, the model has {}", dx.len(), self.y.len()),
            ));
        }
        self.model.rhs(self.t, &self.y, dx);
        Ok(())
    }

    /// Every output at the current (t, x, inputs).
    pub fn outputs(&mut self) -> &Outputs {
        if !self.outputs_current {
            self.model.outputs(self.t, &self.y, &mut self.outputs);
            self.outputs_current = true;
        }
        &self.outputs
    }

    /// What each event indicator watches, in order.
    pub fn indicator_list(&self) -> &[Indicator] {
        &self.indicators
    }

    /// Every event indicator at the current (t, x, inputs) into `z`.
    pub fn event_indicators(&self, z: &mut [f64]) -> Result<(), ExchangeError> {
        if z.len() != self.indicators.len() {
            return Err(invalid(
                "event indicators",
                format!(
                    "{} slots given, the model has {}",
                    z.len(),
                    self.indicators.len()
                ),
            ));
        }
        events::values(&self.model, &self.indicators, self.t, &self.y, z);
        Ok(())
    }

    /// Episode flags from the current state; notices for episodes begun.
    /// Returns whether any flag changed.
    fn update_episodes(&mut self) -> (Vec<Notice>, bool) {
        let mut notices = Vec::new();
        let mut changed = false;
        for i in 0..self.memory.slack.len() {
            let slack = self.model.is_slack(self.t, i, &self.y);
            let supercritical = !slack && self.model.v_star(self.t, i, &self.y) >= 1.0;
            // A broken span is slack for good: its break is the notice.
            let broken = || self.model.modes().broken.get(i).copied().unwrap_or(false);
            if slack && !self.memory.slack[i] && !broken() {
                notices.push(Notice {
                    span: i,
                    kind: NoticeKind::Slack,
                });
            }
            if supercritical && !self.memory.supercritical[i] {
                notices.push(Notice {
                    span: i,
                    kind: NoticeKind::Supercritical,
                });
            }
            changed |=
                slack != self.memory.slack[i] || supercritical != self.memory.supercritical[i];
            self.memory.slack[i] = slack;
            self.memory.supercritical[i] = supercritical;
        }
        (notices, changed)
    }

    /// The discrete-state update at an event (and after initialisation):
    /// iterates until the episode memory no longer changes, and ends the run
    /// when a winder has reached its core radius (MODEL.md §8).
    pub fn update_discrete_states(&mut self) -> Result<EventUpdate, ExchangeError> {
        if let Some(end) = self.memory.end {
            return Err(ExchangeError::Terminated(end));
        }
        let mut notices = Vec::new();
        let mut iterations = 0;
        let mut states_changed = false;
        loop {
            iterations += 1;
            // The line's switches first: they change the state the
            // episodes are read from.
            let events = self.model.apply_line_switches(self.t, &mut self.y);
            // A stop clamps `q`, `q'` and a break zeroes `T~`; a release
            // changes the mode only.
            states_changed |= events
                .iter()
                .any(|e| !matches!(e, crate::model::LineEvent::Released { .. }))
                // The web's speed over a roll jumps at a slip onset or a grip:
                // no state, but the derivatives do, and D = 0 moves T~.
                || events.iter().any(|e| {
                    matches!(
                        e,
                        crate::model::LineEvent::Slipped { .. } | crate::model::LineEvent::Gripped { .. }
                    )
                });
            notices.extend(line_notices(&self.model, &events));
            let (mut begun, changed) = self.update_episodes();
            notices.append(&mut begun);
            if (!changed && events.is_empty()) || iterations >= MAX_EVENT_ITERATIONS {
                break;
            }
        }
        if let Some(roll) = self.model.winder_at_core(&self.y) {
            self.memory.end = Some(EndReason::WinderAtCore { roll });
        }
        self.outputs_current = false;
        Ok(EventUpdate {
            notices,
            end: self.memory.end,
            iterations,
            states_changed,
        })
    }

    /// After every accepted step of the importer's integrator: a non-finite
    /// state ends the run; a discrete memory that would change (an event the
    /// integrator did not locate) asks for event mode.
    pub fn completed_integrator_step(&mut self) -> StepHook {
        if !self.y.iter().all(|v| v.is_finite()) {
            self.memory.end = Some(EndReason::NonFinite);
            return StepHook {
                enter_event_mode: false,
                terminate: true,
            };
        }
        let mut stale = self.model.winder_at_core(&self.y).is_some();
        for i in 0..self.memory.slack.len() {
            let slack = self.model.is_slack(self.t, i, &self.y);
            let supercritical = !slack && self.model.v_star(self.t, i, &self.y) >= 1.0;
            stale |= slack != self.memory.slack[i] || supercritical != self.memory.supercritical[i];
        }
        // A line indicator below 0 is a switch not yet applied (a broken
        // span's stays below 0 for good: nothing more to apply there).
        for which in &self.indicators {
            if let Some(w) = which.line_switch() {
                let broken = match w {
                    crate::model::LineSwitch::Break { span } => self.model.modes().broken[span],
                    _ => false,
                };
                stale |= !broken && self.model.line_indicator(self.t, w, &self.y) < 0.0;
            }
        }
        StepHook {
            enter_event_mode: stale,
            terminate: false,
        }
    }

    /// Why the run ended, if it has.
    pub fn terminated(&self) -> Option<EndReason> {
        self.memory.end
    }

    /// The episode flags: span slack, span supercritical (0-based spans).
    pub fn episodes(&self) -> (&[bool], &[bool]) {
        (&self.memory.slack, &self.memory.supercritical)
    }

    /// A message for the importer's log naming what ended the run and when.
    pub fn end_message(&self, reason: EndReason) -> String {
        let machine = self.model.machine();
        match reason {
            EndReason::WinderAtCore { roll } => {
                let r = &machine.rolls[roll];
                let what = match r.kind {
                    crate::machine::RollKind::Unwinder => "the unwinder is empty",
                    _ => "web has run back off the rewinder",
                };
                format!(
                    "end of web at t = {} s: roll '{}' reached its core radius {} m ({what}; MODEL.md §8)",
                    Short(self.t),
                    r.name,
                    Short(r.Rc.unwrap_or(0.0))
                )
            }
            EndReason::NonFinite => format!(
                "the run stopped at t = {} s: a state is no longer finite",
                Short(self.t)
            ),
            EndReason::StepSizeUnderflow => format!(
                "the run stopped at t = {} s: the integrator could not make progress",
                Short(self.t)
            ),
        }
    }

    /// Everything needed to continue exactly as this run would.
    pub fn snapshot(&self) -> ExchangeSnapshot {
        ExchangeSnapshot {
            machine: self.model.machine().clone(),
            t: self.t,
            y: self.y.clone(),
            inputs: self.inputs.clone(),
            slack: self.memory.slack.clone(),
            supercritical: self.memory.supercritical.clone(),
            end: self.memory.end,
            modes: self.model.modes().clone(),
        }
    }

    /// Returns to a snapshot of this machine (same state layout).
    pub fn restore(&mut self, s: &ExchangeSnapshot) -> Result<(), SnapshotError> {
        let model = Model::new(s.machine.clone()).map_err(SnapshotError::Machine)?;
        if model.layout() != self.model.layout() || s.y.len() != self.y.len() {
            return Err(SnapshotError::OtherLayout);
        }
        if s.slack.len() != self.memory.slack.len()
            || s.supercritical.len() != self.memory.slack.len()
            || s.inputs.tau.len() != self.model.machine().rolls.len()
            || s.inputs.disturbance.len() != self.memory.slack.len()
        {
            return Err(SnapshotError::OtherLayout);
        }
        let mut model = model;
        model
            .set_modes(s.modes.clone())
            .map_err(|_| SnapshotError::OtherLayout)?;
        self.model = model;
        self.t = s.t;
        self.y.copy_from_slice(&s.y);
        self.apply_inputs(s.inputs.clone());
        self.memory = Memory {
            slack: s.slack.clone(),
            supercritical: s.supercritical.clone(),
            end: s.end,
        };
        Ok(())
    }
}

//! The Model Exchange methods of an instance (FMI 2.0 section 3): the
//! importer sets time, states and inputs and reads derivatives, event
//! indicators and outputs; the work is `r2r_core::exchange::Exchange`'s. The
//! exports first check the calls against the Model Exchange states of
//! `state_machine`.

use super::{Instance, Phase, DISCARD, OK, WARNING};
use crate::logger::Category;
use fmi_sys::fmi2::fmi2Status;
use r2r_core::exchange::{events, Exchange, ExchangeError};
use r2r_core::model::{InputRamp, Model};
use r2r_core::numbers::Short;
use r2r_core::simulation::SetupError;
use r2r_core::solver::System;
use r2r_interface::Binding;

/// What fmi2NewDiscreteStates reports in its fmi2EventInfo.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EventFlags {
    pub terminate_simulation: bool,
    /// The event changed continuous states (a dancer at its stop, a broken
    /// span): valuesOfContinuousStatesChanged.
    pub states_changed: bool,
}

/// What fmi2CompletedIntegratorStep reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepFlags {
    pub enter_event_mode: bool,
    pub terminate_simulation: bool,
}

impl Instance {
    /// The number of continuous states declared in modelDescription.xml.
    /// The running Model Exchange core, for the crate's tests.
    #[cfg(test)]
    pub(crate) fn running_exchange(&self) -> Option<&Exchange> {
        match &self.phase {
            Phase::Exchange(ex) => Some(ex),
            _ => None,
        }
    }

    pub fn declared_states(&self) -> usize {
        self.table.states().count()
    }

    /// The model of the setup phase with the current inputs, and its
    /// initial state (MODEL.md §7), for values asked before the run.
    pub(super) fn setup_model(&self) -> Result<(Model, Vec<f64>), String> {
        let machine = match &self.phase {
            Phase::Setup { machine, .. } => machine.clone(),
            _ => return Err("internal: not in setup".into()),
        };
        let mut model =
            Model::new(machine).map_err(|errs| format!("the parameters are invalid: {errs}"))?;
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let (nr, ns) = (self.base.rolls.len(), self.base.spans.len());
        model
            .set_inputs(InputRamp {
                t0: self.start_time,
                value: self.inputs.clone(),
                rate: r2r_core::model::InputValues::zeros(nr, ns),
            })
            .map_err(|e| e.to_string())?;
        Ok((model, y))
    }

    /// Value of a state or derivative variable, in either kind.
    pub(super) fn local_value(&mut self, binding: Binding) -> Result<f64, String> {
        let (j, derivative) = match binding {
            Binding::State(j) => (j, false),
            Binding::Derivative(j) => (j, true),
            other => return Err(format!("internal: {other:?} is not a state")),
        };
        let missing = || format!("state {j} does not exist with the parameters set");
        let (t, y, mut model) = match &mut self.phase {
            Phase::Exchange(ex) => {
                if !derivative {
                    return ex.states().get(j).copied().ok_or_else(missing);
                }
                let mut dx = vec![0.0; ex.state_len()];
                ex.derivatives(&mut dx).map_err(|e| e.to_string())?;
                return dx.get(j).copied().ok_or_else(missing);
            }
            Phase::Running(sim) => (sim.time(), sim.state().to_vec(), sim.model().clone()),
            Phase::Setup { .. } => {
                let (model, y) = self.setup_model()?;
                (self.start_time, y, model)
            }
        };
        if !derivative {
            return y.get(j).copied().ok_or_else(missing);
        }
        let mut dx = vec![0.0; y.len()];
        model.rhs(t, &y, &mut dx);
        dx.get(j).copied().ok_or_else(missing)
    }

    /// fmi2ExitInitializationMode of Model Exchange: the core starts, in
    /// Event Mode. The parameters must give the declared state layout
    /// (n and the boundary-control gains fix the number of states).
    pub(super) fn exit_to_exchange(&mut self) -> fmi2Status {
        let f = self.api.exit_initialization_mode;
        let machine = self.machine().clone();
        match Exchange::new(machine, self.start_time) {
            Ok(mut ex) => {
                let declared = self.declared_states();
                if ex.state_len() != declared {
                    return self.error(&format!(
                        "{f}: the parameters set give {} continuous states, but this FMU declares {declared} in modelDescription.xml (n = {} and boundary control fix the state layout; in Model Exchange they must stay as built)",
                        ex.state_len(),
                        ex.model().machine().parameters.n
                    ));
                }
                // The same count can hold other states (a grid's nodes as
                // as many modes, string_model and K): the names must agree.
                let built = self.table.states().map(|v| v.name.as_str());
                let now = r2r_interface::state_rows(ex.model().machine());
                if !built.eq(now.iter().map(|r| r.name.as_str())) {
                    return self.error(&format!(
                        "{f}: the parameters set give other continuous states than this FMU declares in modelDescription.xml (string_model and K fix them, as n does; in Model Exchange they must stay as built)"
                    ));
                }
                if let Err(e) = ex.set_inputs(self.inputs.clone()) {
                    return self.error(&format!("{f}: {e}"));
                }
                self.phase = Phase::Exchange(ex);
                self.state = crate::state_machine::FmiState::StepComplete;
                self.last_successful_time = self.start_time;
                OK
            }
            Err(SetupError::Machine(errs)) => self.log_field_errors(f, &errs.0),
            Err(e) => self.error(&format!("{f}: {e}")),
        }
    }

    fn exchange(&mut self, fname: &str) -> Result<&mut Exchange, fmi2Status> {
        if !matches!(self.phase, Phase::Exchange(_)) {
            return Err(self.error(&format!("{fname}: internal: no Model Exchange run")));
        }
        match &mut self.phase {
            Phase::Exchange(ex) => Ok(ex),
            _ => unreachable!("checked just above"),
        }
    }

    fn exchange_error(&self, fname: &str, e: ExchangeError) -> fmi2Status {
        self.error(&format!("{fname}: {e}"))
    }

    fn check_len(&self, fname: &str, what: &str, given: usize, expected: usize) -> fmi2Status {
        if given == expected {
            OK
        } else {
            self.error(&format!(
                "{fname}: {what} = {given}, but this FMU has {expected}"
            ))
        }
    }

    /// `f` on the Model Exchange core, its refusal logged as `fname`'s.
    fn on_exchange(
        &mut self,
        fname: &str,
        f: impl FnOnce(&mut Exchange) -> Result<(), ExchangeError>,
    ) -> fmi2Status {
        let ex = match self.exchange(fname) {
            Ok(ex) => ex,
            Err(s) => return s,
        };
        match f(ex) {
            Ok(()) => OK,
            Err(e) => self.exchange_error(fname, e),
        }
    }

    pub fn set_time(&mut self, t: f64) -> fmi2Status {
        self.on_exchange(self.api.set_time, |ex| ex.set_time(t))
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> fmi2Status {
        let f = self.api.set_continuous_states;
        let st = self.check_len(f, "nx", x.len(), self.declared_states());
        if st != OK {
            return st;
        }
        self.on_exchange(f, |ex| ex.set_states(x))
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> fmi2Status {
        let f = self.api.get_continuous_states;
        let st = self.check_len(f, "nx", x.len(), self.declared_states());
        if st != OK {
            return st;
        }
        let y = match &self.phase {
            Phase::Exchange(ex) => ex.states().to_vec(),
            Phase::Setup { .. } => match self.setup_model() {
                Ok((_, y)) => y,
                Err(msg) => return self.error(&format!("{f}: {msg}")),
            },
            Phase::Running(sim) => sim.state().to_vec(),
        };
        if y.len() != x.len() {
            return self.check_len(f, "the states of the parameters set", y.len(), x.len());
        }
        x.copy_from_slice(&y);
        OK
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> fmi2Status {
        let f = self.api.get_derivatives;
        let st = self.check_len(f, "nx", dx.len(), self.declared_states());
        if st != OK {
            return st;
        }
        self.on_exchange(f, |ex| ex.derivatives(dx))
    }

    /// The number of event indicators (numberOfEventIndicators).
    pub fn declared_indicators(&self) -> usize {
        Model::new(self.base.clone()).map_or(0, |m| events::indicators(&m).len())
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> fmi2Status {
        let f = self.api.get_event_indicators;
        let st = self.check_len(f, "ni", z.len(), self.declared_indicators());
        if st != OK {
            return st;
        }
        let result = match &self.phase {
            Phase::Exchange(ex) => ex.event_indicators(z).map_err(|e| e.to_string()),
            Phase::Setup { .. } => self.setup_model().and_then(|(model, y)| {
                let list = events::indicators(&model);
                if list.len() != z.len() {
                    return Err(format!(
                        "the parameters set give {} event indicators, this FMU declares {}",
                        list.len(),
                        z.len()
                    ));
                }
                events::values(&model, &list, self.start_time, &y, z);
                Ok(())
            }),
            Phase::Running(_) => Err("not available in Co-Simulation".into()),
        };
        match result {
            Ok(()) => OK,
            Err(msg) => self.error(&format!("{f}: {msg}")),
        }
    }

    pub fn get_nominals(&mut self, x: &mut [f64]) -> fmi2Status {
        let f = self.api.get_nominals;
        let st = self.check_len(f, "nx", x.len(), self.declared_states());
        if st != OK {
            return st;
        }
        // The absolute-tolerance scales of the states (FMU.md); before the
        // parameters form a valid machine, those of the machine as built.
        let nominals = match &self.phase {
            Phase::Exchange(ex) => ex.nominals(),
            _ => Model::new(self.machine().clone())
                .or_else(|_| Model::new(self.base.clone()))
                .map(|m| m.abs_tolerances(1.0))
                .unwrap_or_else(|_| vec![1.0; x.len()]),
        };
        if nominals.len() != x.len() {
            x.fill(1.0);
        } else {
            x.copy_from_slice(&nominals);
        }
        OK
    }

    pub fn enter_event_mode(&mut self) -> fmi2Status {
        OK
    }

    pub fn enter_continuous_time_mode(&mut self) -> fmi2Status {
        OK
    }

    /// One pass of the importer's event iteration: the discrete memory
    /// settles here (the core iterates itself), so newDiscreteStatesNeeded
    /// is always false; the end of the web sets terminateSimulation.
    pub fn new_discrete_states(&mut self) -> (fmi2Status, EventFlags) {
        let f = self.api.new_discrete_states;
        let ex = match self.exchange(f) {
            Ok(ex) => ex,
            Err(s) => return (s, EventFlags::default()),
        };
        let t = ex.time();
        let update = match ex.update_discrete_states() {
            Ok(u) => u,
            Err(ExchangeError::Terminated(reason)) => {
                let msg = ex.end_message(reason);
                self.logger
                    .log(DISCARD, Category::StatusDiscard, &format!("{f}: {msg}"));
                return (
                    OK,
                    EventFlags {
                        terminate_simulation: true,
                        states_changed: false,
                    },
                );
            }
            Err(e) => return (self.exchange_error(f, e), EventFlags::default()),
        };
        let end_msg = update.end.map(|r| ex.end_message(r));
        let mut status = OK;
        for n in &update.notices {
            self.log_notice(f, n, &format!("at t = {} s", Short(t)));
            if n.kind.is_warning() {
                status = WARNING;
            }
        }
        if let Some(msg) = &end_msg {
            self.terminated = true;
            self.logger
                .log(DISCARD, Category::StatusDiscard, &format!("{f}: {msg}"));
        }
        (
            status,
            EventFlags {
                terminate_simulation: end_msg.is_some(),
                states_changed: update.states_changed,
            },
        )
    }

    pub fn completed_integrator_step(&mut self) -> (fmi2Status, StepFlags) {
        let f = self.api.completed_integrator_step;
        let ex = match self.exchange(f) {
            Ok(ex) => ex,
            Err(s) => return (s, StepFlags::default()),
        };
        let hook = ex.completed_integrator_step();
        let t = ex.time();
        self.last_successful_time = t;
        if hook.terminate {
            self.terminated = true;
            return (
                self.error(&format!("{f}: a state is not finite at t = {t} s")),
                StepFlags {
                    enter_event_mode: false,
                    terminate_simulation: true,
                },
            );
        }
        (
            OK,
            StepFlags {
                enter_event_mode: hook.enter_event_mode,
                terminate_simulation: false,
            },
        )
    }
}

//! The Co-Simulation methods of an instance (FMI 2.0 section 4): input
//! derivatives, fmi2DoStep on the stepping core and what the status
//! functions report of the last step.

use super::{time_slack, Instance, Phase, DISCARD, ERROR, OK, WARNING};
use crate::logger::Category;
use crate::state_machine::FmiState;
use fmi_sys::fmi2::fmi2Status;
use r2r_core::machine::Machine;
use r2r_core::numbers::Short;
use r2r_core::simulation::{EndReason, Notice, NoticeKind, SimError, StepOutcome};
use r2r_interface::{input_slot, Causality, VarType};

impl Instance {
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
        self.step(t_c, h, false).0
    }

    /// fmi2DoStep's work; with `early` it returns at the first switch
    /// inside the step (`Simulation::advance_to_event`: FMI 3.0's early
    /// return, which the FMI 2.0 face never asks). The flag: whether the
    /// step crossed a switch (an event), only known with `early`.
    pub fn step(&mut self, t_c: f64, h: f64, early: bool) -> (fmi2Status, bool) {
        if self.component.is_some() {
            return (crate::hosted::do_step(self, t_c, h), false);
        }
        let mut returned_early = false;
        let status = self.step_inner(t_c, h, early, &mut returned_early);
        (status, returned_early)
    }

    fn step_inner(
        &mut self,
        t_c: f64,
        h: f64,
        early: bool,
        returned_early: &mut bool,
    ) -> fmi2Status {
        let f = self.api.do_step;
        let stop_time = self.stop_time;
        let Phase::Running(sim) = &mut self.phase else {
            return self.error(&format!("{f}: internal: no simulation"));
        };
        let t = sim.time();
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "{f}: communicationStepSize = {} must be finite and > 0",
                Short(h)
            ));
        }
        if !t_c.is_finite() || (t_c - t).abs() > time_slack(t) {
            return self.error(&format!(
                "{f}: currentCommunicationPoint = {} does not match the FMU's time {}",
                Short(t_c),
                Short(t)
            ));
        }
        // FMI 2.0 (fmi2SetupExperiment): with a defined stop time the FMU
        // may not be stepped past it; round-off is accepted as for t_c.
        if let Some(stop) = stop_time {
            if t + h > stop + time_slack(stop) {
                let msg = format!(
                    "{f}: the step to t = {} s passes the stop time {} s set by {}",
                    Short(t + h),
                    Short(stop),
                    self.api.setup_experiment
                );
                return self.error(&msg);
            }
        }
        // The derivatives hold for this step only (copied, then cleared in
        // place: a step allocates nothing for its inputs).
        let held = sim.set_inputs_from(&self.inputs, &self.rates);
        self.rates.clear();
        if let Err(e) = held {
            let msg = format!("{f}: {e}");
            return self.error(&msg);
        }
        let outcome = if early {
            sim.advance_to_event(t + h).map(|(o, e)| {
                *returned_early = e;
                o
            })
        } else {
            sim.do_step(h)
        };
        let t_end = sim.time();
        let status = match outcome {
            Ok(StepOutcome::Ok) => {
                self.last_successful_time = t_end;
                OK
            }
            Ok(StepOutcome::Warning(notices)) => {
                self.last_successful_time = t_end;
                let when = format!("in the step ending at t = {} s", Short(t_end));
                for n in &notices {
                    self.log_notice(f, n, &when);
                }
                // A dancer at or off its stop is the line working: news.
                if notices.iter().any(|n| n.kind.is_warning()) {
                    WARNING
                } else {
                    OK
                }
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
                        "{f}: the run ended at t = {} s: {why}; {} is now true",
                        Short(t_end),
                        self.api.terminated_flag
                    ),
                );
                DISCARD
            }
            Err(SimError::Terminated) => self.error(&format!("{f}: the run has already ended")),
            Err(e) => self.error(&format!("{f}: {e}")),
        };
        self.last_step_status = status;
        status
    }

    /// Logs a notice (`when`: at what time): a warning (a span slack,
    /// supercritical or broken) in logStatusWarning when that is on, else
    /// in logEvents; a dancer's stop or release in logEvents, status OK.
    pub(super) fn log_notice(&self, fname: &str, n: &Notice, when: &str) {
        let roll = |k: usize| {
            self.base
                .rolls
                .get(k)
                .map_or("a roll", |r| r.name.as_str())
                .to_string()
        };
        let span = || Machine::span_name(n.span);
        let msg = match n.kind {
            NoticeKind::Slack => format!("{} went slack (it carries no tension)", span()),
            NoticeKind::Supercritical => format!("{} became supercritical (v* >= 1)", span()),
            NoticeKind::Break => format!(
                "{} broke: its tension reached sigma_break*A; it carries no tension for the rest of the run (only {} undoes it)",
                span(),
                self.api.reset
            ),
            NoticeKind::AtStop { roll: k, stop } => format!(
                "dancer '{}' reached its stop at {}",
                roll(k),
                if stop < 0 { "q_min" } else { "q_max" }
            ),
            NoticeKind::OffStop { roll: k } => format!("dancer '{}' left its stop", roll(k)),
            NoticeKind::Slip { roll: k, slip } => format!(
                "the web started to slip on '{}' (the roll {} than the web: the tension difference reached the traction limit)",
                roll(k),
                if slip > 0 { "faster" } else { "slower" }
            ),
            NoticeKind::Grip { roll: k } => format!("the web gripped '{}' again", roll(k)),
            NoticeKind::Held { roll: k } => format!(
                "'{}' came to rest and its brake holds it (the torque on it within C_static)",
                roll(k)
            ),
            NoticeKind::BreakAway { roll: k, turning } => format!(
                "'{}' broke away {} (the torque on it reached C_static)",
                roll(k),
                if turning > 0 { "forward" } else { "backward" }
            ),
        };
        let msg = format!("{fname}: {msg} {when}");
        if !n.kind.is_warning() {
            self.logger.log(OK, Category::Events, &msg);
            return;
        }
        let cat = if self.logger.is_enabled(Category::StatusWarning) {
            Category::StatusWarning
        } else {
            Category::Events
        };
        self.logger.log(WARNING, cat, &msg);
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
}

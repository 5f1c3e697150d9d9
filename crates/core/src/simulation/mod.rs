//! The generic stepping core: one model, its integrator, its inputs and the
//! run's events, advanced one communication step at a time. The FMI layer
//! and the tests drive the physics through this type only.

mod snapshot;
mod switches;

pub(crate) use snapshot::{
    read_end, read_inputs, read_modes, write_end, write_inputs, write_modes,
};
pub use snapshot::{Snapshot, SnapshotError};
pub(crate) use switches::line_notices;

use crate::machine::{tolerance_refusal, InvalidMachine, Machine, ParamRef, Value};
use crate::model::{
    InputRamp, InputShapeError, InputValues, LineSpans, LineSwitch, Model, Outputs, SpanCondition,
};
use crate::numbers::Short;
use crate::solver::{Integrator, Method, Norm, SolverError, SolverStats, Stepper, Tolerances};
use std::fmt;

/// Something the importer should hear about: the start of an episode
/// (FMU.md: logged once per episode, `fmi2Warning` from that step), or a
/// dancer's stop or release (news, logged in the events category).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Notice {
    /// 0-based span index; for a dancer's notice the span arriving at the
    /// dancer (the kind names its roll).
    pub span: usize,
    pub kind: NoticeKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoticeKind {
    /// The span stopped carrying tension.
    Slack,
    /// The span's transport speed reached its wave speed (`v* >= 1`).
    Supercritical,
    /// The span broke (its tension reached `sigma_break*A`, LINES.md §5):
    /// it carries no tension for the rest of the run. Never undone, so
    /// given once; its slack episode is not given besides.
    Break,
    /// The dancer on roll `roll` (0-based) reached its stop (-1 `q_min`,
    /// +1 `q_max`, LINES.md §2).
    AtStop { roll: usize, stop: i8 },
    /// The dancer on roll `roll` left its stop.
    OffStop { roll: usize },
    /// The web started to slip on roll `roll` (LINES.md §3; `slip` +1 the
    /// roll faster than the web, -1 slower).
    Slip { roll: usize, slip: i8 },
    /// The web gripped roll `roll` again.
    Grip { roll: usize },
    /// Braked roll `roll` came to rest and its brake holds it (MODEL.md §2).
    Held { roll: usize },
    /// Braked roll `roll` broke away from rest: `turning` +1 forward, -1
    /// backward.
    BreakAway { roll: usize, turning: i8 },
}

impl NoticeKind {
    /// Whether the notice is a warning (`fmi2Warning`): the episodes, a
    /// break and a slip onset are; a dancer's stop and release and a grip
    /// are the line working.
    pub fn is_warning(&self) -> bool {
        match self {
            NoticeKind::Slack | NoticeKind::Supercritical | NoticeKind::Break => true,
            NoticeKind::Slip { .. } => true,
            NoticeKind::AtStop { .. }
            | NoticeKind::OffStop { .. }
            | NoticeKind::Grip { .. }
            | NoticeKind::Held { .. }
            | NoticeKind::BreakAway { .. } => false,
        }
    }
}

/// Why the run ended (MODEL.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndReason {
    /// A winder's radius reached its core radius (0-based roll index).
    WinderAtCore { roll: usize },
    /// A state stopped being finite.
    NonFinite,
    /// The integrator could not make progress (step size at round-off).
    StepSizeUnderflow,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StepOutcome {
    Ok,
    /// The step went through and has news ([`NoticeKind::is_warning`]
    /// tells the warnings from a dancer's stops).
    Warning(Vec<Notice>),
    /// The run ended inside the step; `Simulation::time` is the time reached.
    Discard(EndReason),
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// The step size is not a positive finite number.
    InvalidStep(f64),
    /// The run has ended; nothing more can be integrated.
    Terminated,
    /// The integrator refused a request of the stepping core.
    Solver(SolverError),
    /// A winder crossed its end of run in the step from `t_old` to `t_new`
    /// (`Model::end_of_web`), yet at the located time `t` no winder is at
    /// its core (`Model::winder_at_core`): the two queries disagree, which
    /// is a bug, reported rather than blamed on some roll.
    EndOfWebNotLocated { t_old: f64, t_new: f64, t: f64 },
    /// A nip's load input (LINES.md §3) would be negative in the step: the
    /// input's name and its value there.
    NegativeNipLoad { input: String, value: f64 },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidStep(h) => write!(f, "step size {} must be finite and > 0", Short(*h)),
            SimError::Terminated => write!(f, "the run has ended"),
            SimError::Solver(e) => write!(f, "integrator: {e}"),
            SimError::EndOfWebNotLocated { t_old, t_new, t } => write!(
                f,
                "internal: a winder reached its end of run in the step from t = {} s to {} s, but no winder is at its core radius at the located time t = {} s",
                Short(*t_old),
                Short(*t_new),
                Short(*t)
            ),
            SimError::NegativeNipLoad { input, value } => write!(
                f,
                "{input} = {} N: a nip's load must be >= 0 (the step is not taken)",
                Short(*value)
            ),
        }
    }
}

impl std::error::Error for SimError {}

impl From<SolverError> for SimError {
    fn from(e: SolverError) -> SimError {
        SimError::Solver(e)
    }
}

/// Why a simulation could not be set up.
#[derive(Debug, Clone, PartialEq)]
pub enum SetupError {
    Machine(InvalidMachine),
    /// The start time is not finite.
    StartTime(f64),
    /// The relative tolerance is not in (0, 1).
    Tolerance(f64),
}

impl fmt::Display for SetupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SetupError::Machine(e) => e.fmt(f),
            SetupError::StartTime(t) => write!(f, "start time {} is not finite", Short(*t)),
            SetupError::Tolerance(r) => {
                write!(f, "relative tolerance {} must be in (0, 1)", Short(*r))
            }
        }
    }
}

impl std::error::Error for SetupError {}

impl From<InvalidMachine> for SetupError {
    fn from(e: InvalidMachine) -> SetupError {
        SetupError::Machine(e)
    }
}

/// Whether every value is finite, branch-free: `0*inf` and `0*NaN` are NaN,
/// and NaN stays in a sum. Eight independent sums: one would be a chain of
/// dependent additions (about 4 cycles per state) the compiler may not
/// reorder, a quarter of the solver's own time per step.
fn all_finite(y: &[f64]) -> bool {
    const LANES: usize = 8;
    let mut acc = [0.0f64; LANES];
    let chunks = y.chunks_exact(LANES);
    let rest = chunks.remainder();
    for c in chunks {
        for l in 0..LANES {
            acc[l] += c[l] * 0.0;
        }
    }
    for (a, v) in acc.iter_mut().zip(rest) {
        *a += v * 0.0;
    }
    acc.iter().sum::<f64>().is_finite()
}

#[derive(Debug, Clone)]
pub struct Simulation {
    model: Model,
    solver: Stepper,
    t: f64,
    y: Vec<f64>,
    /// Scratch for the event search.
    y_probe: Vec<f64>,
    outputs: Outputs,
    outputs_current: bool,
    slack: Vec<bool>,
    supercritical: Vec<bool>,
    /// Every span's condition at (t, y), formed once after each step for
    /// both the slack switch and the episodes.
    conditions: Vec<SpanCondition>,
    /// The real line's switches (empty without a line) and the side of
    /// each at the current (t, y) (`switches::line_side`), recorded after
    /// each step next to `slack`.
    line_switches: Vec<LineSwitch>,
    line_sides: Vec<bool>,
    /// The line's spans at (t, y) (empty without geometry), formed once
    /// after each step for both the span conditions and the line switches.
    line_spans: LineSpans,
    end: Option<EndReason>,
}

impl Simulation {
    /// Validates the machine and sets up the initial state (MODEL.md §7) at
    /// `start_time`, integrating with relative tolerance `rtol` and the
    /// machine's `integrator` parameter. The inputs start at their start
    /// values ([`start_inputs`](crate::model::start_inputs): the holding torques, no disturbance,
    /// `v_ref = v0`), as in the FMU.
    pub fn new(machine: Machine, start_time: f64, rtol: f64) -> Result<Simulation, SetupError> {
        // The row's range admits only the indices of methods; validation
        // (in `with_method`) reports any other value by the parameter's name.
        let method = Method::from_index(machine.parameters.integrator).unwrap_or_default();
        Simulation::with_method(machine, start_time, rtol, method)
    }

    /// As [`Simulation::new`], with a chosen integration method.
    pub fn with_method(
        machine: Machine,
        start_time: f64,
        rtol: f64,
        method: Method,
    ) -> Result<Simulation, SetupError> {
        if !start_time.is_finite() {
            return Err(SetupError::StartTime(start_time));
        }
        // The importer's tolerance obeys the rule of the `rtol` parameter.
        if tolerance_refusal(rtol).is_some() {
            return Err(SetupError::Tolerance(rtol));
        }
        let model = Model::new(machine)?;
        let len = model.state_len();
        let mut y = vec![0.0; len];
        model.initial_state(&mut y);
        let tolerances = Tolerances {
            rtol,
            atol: model.abs_tolerances(rtol),
            // A handful of roll and tension states sit beside hundreds of
            // string states: an RMS would let each drift with the
            // communication step (docs/PERFORMANCE.md).
            norm: Norm::Max,
        };
        Ok(Simulation::assemble(
            model,
            Stepper::new(method, tolerances),
            start_time,
            y,
        ))
    }

    fn assemble(model: Model, solver: Stepper, t: f64, y: Vec<f64>) -> Simulation {
        let len = y.len();
        let spans = model.machine().spans.len();
        let mut sim = Simulation {
            model,
            solver,
            t,
            y,
            y_probe: vec![0.0; len],
            outputs: Outputs::default(),
            outputs_current: false,
            slack: vec![false; spans],
            supercritical: vec![false; spans],
            conditions: vec![SpanCondition::default(); spans],
            line_switches: Vec::new(),
            line_sides: Vec::new(),
            line_spans: LineSpans::default(),
            end: None,
        };
        sim.model.hold_start_inputs(t);
        sim.solver.invalidate_derivative();
        (sim.line_switches, sim.line_sides) = switches::line_switches_at(&sim.model, t, &sim.y);
        // A machine that starts slack or supercritical is an episode already
        // known at the start, not news from the first step.
        sim.look_at_spans();
        sim.update_episodes();
        sim
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Sets a tunable parameter from now on (see [`Model::set_parameter`]);
    /// the outputs and the next step follow it. Refused values change nothing.
    pub fn set_parameter(&mut self, p: ParamRef, value: Value) -> Result<(), InvalidMachine> {
        self.model.set_parameter(p, value)?;
        self.outputs_current = false;
        self.solver.invalidate_derivative();
        Ok(())
    }

    pub fn method(&self) -> Method {
        self.solver.method()
    }

    pub fn state(&self) -> &[f64] {
        &self.y
    }

    pub fn stats(&self) -> SolverStats {
        self.solver.stats()
    }

    pub fn terminated(&self) -> Option<EndReason> {
        self.end
    }

    pub fn tolerances(&self) -> &Tolerances {
        self.solver.tolerances()
    }

    /// Inputs from now on: `value + rate*(t - now)`, with rate `rate`.
    /// Outputs reflect them at once; the next `do_step` ramps from them.
    pub fn set_inputs(
        &mut self,
        value: InputValues,
        rate: InputValues,
    ) -> Result<(), InputShapeError> {
        let ramp = InputRamp {
            t0: self.t,
            value,
            rate,
        };
        // Inputs that continue the current ones exactly (held inputs, or a
        // ramp given its own value) leave the derivative at this time as it
        // is: the next step need not evaluate it again.
        let unchanged = self.model.inputs_agree_at_start(&ramp);
        self.model.set_inputs(ramp)?;
        if !unchanged {
            self.solver.invalidate_derivative();
        }
        self.outputs_current = false;
        Ok(())
    }

    /// [`Simulation::set_inputs`] from borrowed values, copied into the
    /// model's own vectors: the same ramp without an allocation, for an
    /// importer that keeps its inputs between steps (the FMU's fmi2DoStep).
    pub fn set_inputs_from(
        &mut self,
        value: &InputValues,
        rate: &InputValues,
    ) -> Result<(), InputShapeError> {
        let unchanged = self.model.copy_inputs(self.t, value, rate)?;
        if !unchanged {
            self.solver.invalidate_derivative();
        }
        self.outputs_current = false;
        Ok(())
    }

    /// Every output at the current time.
    pub fn outputs(&mut self) -> &Outputs {
        if !self.outputs_current {
            self.model.outputs(self.t, &self.y, &mut self.outputs);
            self.outputs_current = true;
        }
        &self.outputs
    }

    /// The time derivative of every output at the current time, along the
    /// trajectory with the current inputs and their rates
    /// ([`Model::output_rates`]). The outputs themselves stay those of
    /// [`Simulation::outputs`] (the dual evaluation divides differently in
    /// the last bit).
    pub fn output_rates(&mut self) -> Outputs {
        let (mut values, mut rates) = (Outputs::default(), Outputs::default());
        self.model
            .output_rates(self.t, &self.y, &mut values, &mut rates);
        rates
    }

    /// Integrates to exactly `time() + h`, or to the end of the run.
    pub fn do_step(&mut self, h: f64) -> Result<StepOutcome, SimError> {
        if self.end.is_some() {
            return Err(SimError::Terminated);
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::InvalidStep(h));
        }
        self.advance(self.t + h, false).map(|(outcome, _)| outcome)
    }

    /// Integrates towards `t_target` as [`Simulation::do_step`] does, but
    /// returns at the first switch landed on inside the step (a span going
    /// slack or taut, a dancer reaching or leaving a stop, a break):
    /// `time()` is then the switch's, before `t_target`. The flag says
    /// whether the step crossed a switch (an event). Called again with the same target
    /// it goes on from there with the same integrator. FMI 3.0's early
    /// return (Co-Simulation with event mode).
    pub fn advance_to_event(&mut self, t_target: f64) -> Result<(StepOutcome, bool), SimError> {
        if !(t_target.is_finite() && t_target > self.t) {
            return Err(SimError::InvalidStep(t_target - self.t));
        }
        self.advance(t_target, true)
    }

    fn advance(
        &mut self,
        t_target: f64,
        stop_at_switch: bool,
    ) -> Result<(StepOutcome, bool), SimError> {
        if self.end.is_some() {
            return Err(SimError::Terminated);
        }
        // The ramp is linear: its values at the step's ends bound it.
        if let Some((input, value)) = self.model.negative_nip_load(&[self.t, t_target]) {
            return Err(SimError::NegativeNipLoad { input, value });
        }
        self.solver.set_stop_time(t_target);
        let mut notices = Vec::new();
        let mut crossed = false;
        while self.t < t_target {
            self.outputs_current = false;
            let info = match self.solver.step(&mut self.model, &mut self.t, &mut self.y) {
                Ok(info) => info,
                Err(SolverError::StepSizeUnderflow { .. }) => {
                    self.end = Some(EndReason::StepSizeUnderflow);
                    return Ok((StepOutcome::Discard(EndReason::StepSizeUnderflow), false));
                }
                Err(e) => return Err(e.into()),
            };
            if !all_finite(&self.y) {
                // Back to the last finite state: that is the time reached.
                self.solver.interpolate(info.t_old, &mut self.y)?;
                self.t = info.t_old;
                self.end = Some(EndReason::NonFinite);
                return Ok((StepOutcome::Discard(EndReason::NonFinite), false));
            }
            if self.model.end_of_web(&self.y) <= 0.0 {
                let roll = self.locate_end_of_web(info.t_old, info.t_new)?;
                self.end = Some(EndReason::WinderAtCore { roll });
                return Ok((
                    StepOutcome::Discard(EndReason::WinderAtCore { roll }),
                    false,
                ));
            }
            // A span went slack or recovered inside the step: end the step
            // there and restart, as Model Exchange stops at its `Taut`
            // event (MODEL.md §3; the string freezes from that instant).
            self.look_at_spans();
            // The same for a dancer reaching or leaving a stop and a span
            // breaking (LINES.md §2, §5), which then happen there.
            let switched = self
                .conditions
                .iter()
                .zip(&self.slack)
                .any(|(c, &was)| (c.taut_margin <= 0.0) != was)
                || self.line_switched_on_look();
            // Whether the landing crossed a switch (it may stop short of
            // one the continuous extension misplaced: the next step meets
            // it again).
            let mut landed = false;
            if switched {
                self.land_on_switch(info.t_old, info.t_new, t_target)?;
                let line = self.apply_line_switches();
                landed = !line.is_empty();
                notices.extend(line);
                self.look_at_spans();
                landed |= self
                    .conditions
                    .iter()
                    .zip(&self.slack)
                    .any(|(c, &was)| (c.taut_margin <= 0.0) != was);
            }
            notices.extend(self.update_episodes());
            crossed |= landed;
            if landed && stop_at_switch && self.t < t_target {
                return Ok((StepOutcome::Warning(notices), true));
            }
        }
        if notices.is_empty() {
            Ok((StepOutcome::Ok, crossed))
        } else {
            Ok((StepOutcome::Warning(notices), crossed))
        }
    }

    /// The time inside the last step where a winder reaches its core, by
    /// bisection on the continuous extension (monotone radius, so a bracket
    /// is enough); leaves the state there and returns the roll.
    ///
    /// `self.y` always holds the state at `hi`, one on which
    /// `Model::end_of_web` was found <= 0: first the step's own end, then
    /// each probe that moved `hi` (swapped in, not interpolated again, so
    /// a continuous extension that misses the step's end by round-off
    /// cannot lose the crossing). `end_of_web` is the minimum of the
    /// winders' margins and `winder_at_core` picks a margin <= 0, so on
    /// that state it finds a winder; if the two ever disagreed, that is
    /// [`SimError::EndOfWebNotLocated`], not a guessed roll.
    fn locate_end_of_web(&mut self, t_old: f64, t_new: f64) -> Result<usize, SimError> {
        let (mut lo, mut hi) = (t_old, t_new);
        while hi - lo > 1e-12 * hi.abs().max(1.0) {
            let mid = 0.5 * (lo + hi);
            self.solver.interpolate(mid, &mut self.y_probe)?;
            if self.model.end_of_web(&self.y_probe) <= 0.0 {
                hi = mid;
                std::mem::swap(&mut self.y, &mut self.y_probe);
            } else {
                lo = mid;
            }
        }
        self.t = hi;
        self.outputs_current = false;
        self.model
            .winder_at_core(&self.y)
            .ok_or(SimError::EndOfWebNotLocated {
                t_old,
                t_new,
                t: hi,
            })
    }

    /// Every span's condition at the current (t, y) into `self.conditions`.
    /// (With the line's spans into `self.line_spans`, which
    /// [`Simulation::line_switched_on_look`] reads.)
    fn look_at_spans(&mut self) {
        self.model
            .look_at_line(self.t, &self.y, &mut self.line_spans);
        for (i, c) in self.conditions.iter_mut().enumerate() {
            *c = self
                .model
                .span_condition_on(self.t, i, &self.y, &self.line_spans);
        }
    }

    /// Slack and supercritical episodes that began since the last call,
    /// from the span conditions of [`Simulation::look_at_spans`] at the
    /// current (t, y): the model's per-span quantities (a few flops each),
    /// not the full outputs.
    fn update_episodes(&mut self) -> Vec<Notice> {
        let mut notices = Vec::new();
        for i in 0..self.slack.len() {
            let slack = self.conditions[i].taut_margin <= 0.0;
            let supercritical = !slack && self.conditions[i].v_star >= 1.0;
            // A broken span is slack for good: its break is the notice.
            let broken = || self.model.modes().broken.get(i).copied().unwrap_or(false);
            if slack && !self.slack[i] && !broken() {
                notices.push(Notice {
                    span: i,
                    kind: NoticeKind::Slack,
                });
            }
            if supercritical && !self.supercritical[i] {
                notices.push(Notice {
                    span: i,
                    kind: NoticeKind::Supercritical,
                });
            }
            self.slack[i] = slack;
            self.supercritical[i] = supercritical;
        }
        notices
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            machine: self.model.machine().clone(),
            method: self.solver.method(),
            t: self.t,
            y: self.y.clone(),
            solver: self.solver.checkpoint(),
            inputs: self.model.inputs().clone(),
            slack: self.slack.clone(),
            supercritical: self.supercritical.clone(),
            end: self.end,
            modes: self.model.modes().clone(),
            line_sides: self.line_sides.clone(),
        }
    }

    /// The simulation a snapshot was taken of, as it was then: the snapshot
    /// carries the machine, the method and the tolerances.
    pub fn from_snapshot(s: &Snapshot) -> Result<Simulation, SnapshotError> {
        let model = Model::new(s.machine.clone()).map_err(SnapshotError::Machine)?;
        let solver = Stepper::new(s.method, s.solver.tolerances.clone());
        let mut sim = Simulation::assemble(model, solver, s.t, vec![0.0; s.y.len()]);
        sim.restore(s)?;
        Ok(sim)
    }

    /// Returns to a snapshot of this machine (same state layout; tunable
    /// parameters and the method may differ, and are the snapshot's
    /// afterwards, so that the run goes on as it went from the snapshot).
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), SnapshotError> {
        let model = Model::new(s.machine.clone()).map_err(SnapshotError::Machine)?;
        if model.layout() != self.model.layout() || s.y.len() != self.y.len() {
            return Err(SnapshotError::OtherLayout);
        }
        // Every per-roll and per-span vector: a crafted snapshot may
        // differ in any of them (tests/fuzz_replay.rs).
        let (nr, ns) = (self.model.machine().rolls.len(), self.slack.len());
        let sizes_ok = |u: &InputValues| u.tau.len() == nr && u.disturbance.len() == ns;
        if s.slack.len() != ns
            || s.supercritical.len() != ns
            || s.line_sides.len() != self.line_sides.len()
            || !sizes_ok(&s.inputs.value)
            || !sizes_ok(&s.inputs.rate)
        {
            return Err(SnapshotError::OtherLayout);
        }
        let mut model = model;
        model
            .set_modes(s.modes.clone())
            .map_err(|_| SnapshotError::OtherLayout)?;
        // Each method has its own stage buffers: a snapshot of another
        // method (the `integrator` parameter is in its machine) gets its own.
        let mut solver = if s.method == self.solver.method() {
            None
        } else {
            Some(Stepper::new(s.method, s.solver.tolerances.clone()))
        };
        solver
            .as_mut()
            .unwrap_or(&mut self.solver)
            .restore(&s.solver)
            .map_err(SnapshotError::Solver)?;
        if let Some(solver) = solver {
            self.solver = solver;
        }
        self.model = model;
        // The sizes were checked above.
        self.model
            .set_inputs(s.inputs.clone())
            .map_err(|_| SnapshotError::OtherLayout)?;
        self.t = s.t;
        self.y.copy_from_slice(&s.y);
        self.slack.clone_from(&s.slack);
        self.supercritical.clone_from(&s.supercritical);
        self.line_sides.clone_from(&s.line_sides);
        self.end = s.end;
        self.outputs_current = false;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{all_finite, Method, SetupError, Simulation};
    use crate::Machine;

    #[test]
    fn the_integrator_parameter_chooses_the_method_and_refuses_others() {
        let mut m = Machine::preset("one_span").expect("preset");
        let sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
        assert_eq!(sim.method(), Method::Rk43);
        m.parameters.integrator = 1;
        let sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
        assert_eq!(sim.method(), Method::DormandPrince54);
        m.parameters.integrator = 2;
        let sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
        assert_eq!(sim.method(), Method::Verner65);
        m.parameters.integrator = 3;
        match Simulation::new(m, 0.0, 1e-6) {
            Err(SetupError::Machine(e)) => {
                let text = e.to_string();
                assert!(text.contains("integrator"), "{text}");
            }
            other => panic!("integrator = 3 accepted: {:?}", other.map(|s| s.method())),
        }
    }

    /// Setting the inputs the model already has costs no evaluation and
    /// changes nothing, bit for bit; other inputs are taken up at once.
    #[test]
    fn inputs_that_continue_the_current_ones_keep_the_derivative() {
        let mut m = Machine::preset("one_span").expect("preset");
        m.parameters.control_mode = crate::machine::ControlMode::SpeedRegulation;
        m.spans[0].b0 = 0.1;
        let base = Simulation::new(m, 0.0, 1e-6).expect("valid");
        let (value, rate) = (
            base.model().inputs().value.clone(),
            base.model().inputs().rate.clone(),
        );
        let (mut quiet, mut repeated, mut changed) = (base.clone(), base.clone(), base);
        for _ in 0..20 {
            quiet.do_step(1e-3).expect("step");
            repeated
                .set_inputs(value.clone(), rate.clone())
                .expect("shape");
            repeated.do_step(1e-3).expect("step");
            let mut v = value.clone();
            v.v_ref += 1e-3;
            changed.set_inputs(v, rate.clone()).expect("shape");
            changed.do_step(1e-3).expect("step");
        }
        assert_eq!(quiet.stats(), repeated.stats());
        assert!(quiet
            .state()
            .iter()
            .zip(repeated.state())
            .all(|(a, b)| a.to_bits() == b.to_bits()));
        // A changed input (value or rate) makes the stored derivative stale.
        assert!(repeated.snapshot().solver.derivative_valid);
        let mut v = value.clone();
        v.v_ref += 2e-3;
        changed.set_inputs(v, rate.clone()).expect("shape");
        assert!(!changed.snapshot().solver.derivative_valid);
        let mut r = rate.clone();
        r.disturbance[0] = 1e-9;
        repeated.set_inputs(value, r).expect("shape");
        assert!(!repeated.snapshot().solver.derivative_valid);
        assert_ne!(quiet.state(), changed.state());
    }

    #[test]
    fn all_finite_finds_any_non_finite_value_in_any_lane() {
        for len in [0usize, 1, 7, 8, 9, 406] {
            let y: Vec<f64> = (0..len).map(|k| 1e300 * (k as f64).cos()).collect();
            assert!(all_finite(&y), "len {len}");
            for at in 0..len {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut z = y.clone();
                    z[at] = bad;
                    assert!(!all_finite(&z), "len {len}: {bad} at {at}");
                }
            }
        }
    }
}

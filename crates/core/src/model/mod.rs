//! The coupled model of MODEL.md §1-8: state layout, right-hand side and
//! outputs. Each equation lives in the file named after it:
//! `roll` (§2), `tension` (§3), `string` (§4 grid, boundary sources and
//! boundary control), `control` (§5), `energy` (§4 energy, f1, v*).
//! The right-hand side and the outputs are written once over
//! [`scalar::Scalar`]: on `f64` for integration, on dual numbers for the
//! exact directional derivatives and Jacobians of `derivatives`.
//!
//! This module knows nothing of FMI: the FMI layer and the tests drive it
//! through [`crate::simulation::Simulation`].

mod brake;
pub mod control;
pub mod derivatives;
pub mod energy;
mod evaluation;
mod inputs;
pub mod keys;
pub mod layout;
pub mod line;
mod line_rhs;
mod line_span;
pub mod modal;
mod outputs;
mod profile;
pub mod roll;
pub mod scalar;
mod span_checks;
pub mod start;
pub mod string;
mod switches;
pub mod tension;
pub mod traction;
mod traction_switches;

pub use derivatives::{Direction, Jacobian};
use inputs::ramp;
pub use inputs::{InputRamp, InputShapeError, InputValues};
pub use keys::{
    DancerOutput, InputKind, LoadCellOutput, OutputKey, Owner, RollOutput, SpanOutput,
    TractionOutput,
};
pub use layout::{StateKind, StateLayout};
pub use line_span::LineSpans;
pub use outputs::{
    DancerOutputs, LoadCellOutputs, Outputs, RollOutputs, SpanOutputs, TractionOutputs,
};
pub use profile::SpanProfile;
pub use scalar::Scalar;
pub use start::{holding_torque, start_inputs};
pub use switches::{LineEvent, LineSwitch};
pub use traction_switches::TractionReading;

use crate::geometry;
use crate::machine::{
    FieldError, InvalidMachine, Machine, ParamRef, Value, Variability, CORE_RADIUS_MARGIN,
};
use crate::solver::System;
use evaluation::{derivatives_of, evaluate, outputs_of};
use num_dual::Dual64;
use string::EndNodes;

/// Scales of the per-kind absolute tolerances (`atol = rtol*scale`), taken
/// from the machine's own magnitudes so that results do not depend on units.
/// docs/model.md states the formulas.
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceScales {
    /// Tension (N): `max(|T_init|, T_unwind, 1e-6*EA)`.
    pub tension: f64,
    /// Surface speed (m/s): `tension/sqrt(EA*m)`, the speed jump of an axial
    /// wave carrying a tension jump of `tension`.
    pub surface_speed: f64,
    /// Angular speed per roll (rad/s): `surface_speed/R0_k`.
    pub omega: Vec<f64>,
    /// Angle per roll (rad): `displacement/R0_k`, the turn that moves the
    /// surface by one displacement scale.
    pub angle: Vec<f64>,
    /// Transverse displacement (m): the web thickness `h`.
    pub displacement: f64,
    /// Transverse velocity (m/s): `displacement*sqrt(tension/m)/min_i L_i`,
    /// the rate of the first string mode at that amplitude.
    pub velocity: f64,
}

/// One roll's quantities at one instant (MODEL.md §2).
#[derive(Debug, Clone, Copy)]
struct RollState<T> {
    r: T,
    dr: T,
    j: T,
    dj: T,
    /// Angular speed in effect (the state, or v_ref/R under prescribed transport).
    omega: T,
    domega: T,
    /// Surface speed and its rate.
    v: T,
    dv: T,
    /// Motor torque applied (0 for idlers and under prescribed transport).
    tau: T,
    /// The web's speed over the roll: `v` where the web sticks (LINES.md §3).
    vw: T,
}

/// One span's quantities at one instant (MODEL.md §3, §4).
#[derive(Debug, Clone, Copy)]
struct SpanState<T> {
    tension: T,
    dtension: T,
    speed: T,
    dspeed: T,
    ends: EndNodes<T>,
    /// The string's stencil factors (grid strings).
    stencil: string::Stencil<T>,
    /// The string's coefficients (modal strings).
    modal: modal::Coefficients<T>,
}

/// Everything one evaluation derives from (t, y), before the string grids:
/// the right-hand side and the outputs both read it. Sized once in
/// [`Model::new`], so evaluating allocates nothing. One record per roll and
/// per span (not one vector per quantity): the per-roll and per-span code
/// reads and writes each record in one place.
#[derive(Debug, Clone)]
struct Buffers<T> {
    rolls: Vec<RollState<T>>,
    spans: Vec<SpanState<T>>,
    /// The real line's (empty without geometry): each span's path, each
    /// dancer's quantities, each load cell's web force.
    paths: Vec<line::PathState<T>>,
    dancers: Vec<line::DancerState<T>>,
    cells: Vec<geometry::Vec2<T>>,
    /// Traction (empty without): each traction roll's quantities, each
    /// span's linear form in the slip speeds, the elimination's factors
    /// and each roll's slip speed `V_web - R*Omega`.
    traction: Vec<traction::TractionState<T>>,
    linear: Vec<traction::SpanLinear<T>>,
    solve: Vec<(T, T)>,
    slip_dv: Vec<T>,
}

impl<T: Scalar> Buffers<T> {
    fn new(
        rolls: usize,
        spans: usize,
        line: Option<&line::LineData>,
        grip: Option<&traction::TractionData>,
    ) -> Buffers<T> {
        let zero = T::cst(0.0);
        let (nt, sl, sr) = match grip {
            Some(g) => (g.rolls.len(), spans, rolls),
            None => (0, 0, 0),
        };
        let (paths, dancers, cells) = match line {
            Some(l) => (spans, l.dancers.len(), l.cells.len()),
            None => (0, 0, 0),
        };
        Buffers {
            rolls: vec![
                RollState {
                    r: zero,
                    dr: zero,
                    j: zero,
                    dj: zero,
                    omega: zero,
                    domega: zero,
                    v: zero,
                    dv: zero,
                    tau: zero,
                    vw: zero,
                };
                rolls
            ],
            spans: vec![
                SpanState {
                    tension: zero,
                    dtension: zero,
                    speed: zero,
                    dspeed: zero,
                    ends: EndNodes {
                        w0: zero,
                        w0_rate: zero,
                        wn: zero,
                        wn_rate: zero,
                        z0_rate: zero,
                    },
                    stencil: string::Stencil {
                        slope: zero,
                        mixed: zero,
                        curvature: zero,
                        damping: 0.0,
                    },
                    modal: modal::Coefficients::zero(),
                };
                spans
            ],
            paths: vec![line::PathState::zero(); paths],
            dancers: vec![line::DancerState::zero(); dancers],
            cells: vec![geometry::Vec2::new(zero, zero); cells],
            traction: vec![traction::TractionState::zero(); nt],
            linear: vec![
                traction::SpanLinear {
                    base: zero,
                    up: zero,
                    down: zero
                };
                sl
            ],
            solve: vec![(zero, zero); sr],
            slip_dv: vec![zero; sr],
        }
    }
}

/// The buffers of the `f64` evaluation and those of the dual one
/// (`derivatives`); the dual state vectors are sized at their first use.
#[derive(Debug, Clone)]
struct Scratch {
    real: Buffers<f64>,
    dual: Buffers<Dual64>,
    dual_y: Vec<Dual64>,
    dual_dy: Vec<Dual64>,
    /// Values and derivatives of the outputs, for the Jacobian.
    dual_outputs: (Outputs, Outputs),
    /// Seed, value and derivative of the Jacobian's columns.
    columns: (derivatives::Direction, Vec<f64>, Vec<f64>),
}

impl Scratch {
    fn new(
        rolls: usize,
        spans: usize,
        line: Option<&line::LineData>,
        grip: Option<&traction::TractionData>,
    ) -> Scratch {
        Scratch {
            real: Buffers::new(rolls, spans, line, grip),
            dual: Buffers::new(rolls, spans, line, grip),
            dual_y: Vec::new(),
            dual_dy: Vec::new(),
            dual_outputs: Default::default(),
            columns: Default::default(),
        }
    }
}

/// No input direction: what the `f64` evaluation passes.
static NO_INPUT_DIRECTION: InputValues = InputValues {
    tau: Vec::new(),
    disturbance: Vec::new(),
    v_ref: 0.0,
    disturbance_rate: Vec::new(),
    v_ref_rate: 0.0,
    load: Vec::new(),
};

/// The model of one machine: parameters, state layout, current inputs and
/// the scratch buffers the right-hand side works in (it allocates nothing).
#[derive(Debug, Clone)]
pub struct Model {
    machine: Machine,
    /// Each roll's inertia law, from the validated machine.
    inertia: Vec<roll::Inertia>,
    /// Each span's string grid (its length and `n` are fixed parameters).
    grids: Vec<string::Grid>,
    /// The modes of a modal string (`None` on the grid).
    basis: Option<modal::Basis>,
    layout: StateLayout,
    inputs: InputRamp,
    /// The real line's fixed data (`None` without geometry) and its
    /// discrete state (dancer stops, breaks), which events change.
    line: Option<line::LineData>,
    /// Traction on the rolls (`None` where no roll gives `mu`).
    traction: Option<traction::TractionData>,
    modes: line::Modes,
    scratch: Scratch,
}

/// The string grid of every span on `n` intervals.
fn grids(machine: &Machine, n: usize) -> Vec<string::Grid> {
    machine
        .spans
        .iter()
        .map(|s| string::Grid::new(s.L, n))
        .collect()
}

/// A span's taut margin ([`Model::taut_margin`]: slack at `<= 0`) and its
/// `v*` ([`Model::v_star`]: supercritical at `>= 1`) at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpanCondition {
    pub taut_margin: f64,
    pub v_star: f64,
}

impl Model {
    /// Validates the machine and lays out the state vector.
    pub fn new(machine: Machine) -> Result<Model, InvalidMachine> {
        machine.validate()?;
        // Validation guarantees both; refused again rather than assumed.
        let n = usize::try_from(machine.parameters.n)
            .map_err(|_| FieldError::new("n", "must be an integer from 2 to 5000"))?;
        let inertia = machine
            .rolls
            .iter()
            .map(|r| {
                roll::Inertia::of(r).ok_or_else(|| {
                    FieldError::new(format!("{}.J_roll", r.name), "the roll has no inertia")
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let layout = StateLayout::new(&machine, n);
        let grids = grids(&machine, n);
        let basis = layout.modes.map(|k| {
            let mut basis = modal::Basis::new(k);
            // The fractions `outputs_of` reads at every output evaluation.
            let probes = machine.spans.iter().map(|s| s.x_probe);
            basis.cache_fractions([0.25, 0.5, 0.75].into_iter().chain(probes));
            basis
        });
        let (nr, ns) = (machine.rolls.len(), machine.spans.len());
        let inputs = InputRamp {
            t0: 0.0,
            value: InputValues::zeros(nr, ns),
            rate: InputValues::zeros(nr, ns),
        };
        let line = line::LineData::of(&machine);
        if machine.has_geometry() && line.is_none() {
            // Validation has checked every key LineData reads.
            return Err(FieldError::new("x", "the line's geometry could not be formed").into());
        }
        let traction = traction::TractionData::of(&machine);
        let nt = traction.as_ref().map_or(0, |t| t.rolls.len());
        let mut modes = line::Modes::new(layout.dancers.len(), ns, nt);
        // A braked roll starts turning with the line (`Omega = v0/R0`), or
        // held where the line starts at rest (MODEL.md §2).
        let start = machine.parameters.v0;
        let turning = if start > 0.0 {
            1
        } else if start < 0.0 {
            -1
        } else {
            0
        };
        modes.brake = machine.braked_rolls().map(|_| turning).collect();
        let scratch = Scratch::new(nr, ns, line.as_ref(), traction.as_ref());
        Ok(Model {
            machine,
            inertia,
            grids,
            basis,
            layout,
            inputs,
            line,
            traction,
            modes,
            scratch,
        })
    }

    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    /// Sets a tunable parameter (variability `Tunable` in
    /// `crate::machine::PARAMETERS`: `control_mode`, `lambda`, `<roll>.C`,
    /// `<roll>.b_v`, `span[i].x_probe`); it takes effect at the next
    /// evaluation. Fixed parameters, which decide the state layout, the
    /// initial state or the tolerances, are refused, and so is a value the
    /// row or the machine's rules refuse; nothing changes then.
    pub fn set_parameter(&mut self, p: ParamRef, value: Value) -> Result<(), InvalidMachine> {
        if p.row().variability != Variability::Tunable {
            return Err(FieldError::new(
                self.machine.parameter_name(p),
                "is a fixed parameter and cannot change during a run",
            )
            .into());
        }
        let mut m = self.machine.clone();
        m.set_parameter(p, value)?;
        m.validate()?;
        // Tunable parameters leave the grids as they are; formed again all
        // the same, so that they can never belong to another machine.
        self.grids = grids(&m, self.layout.n);
        self.machine = m;
        Ok(())
    }

    pub fn layout(&self) -> &StateLayout {
        &self.layout
    }

    /// The modes of a modal string (`None` on the grid).
    pub fn modal_basis(&self) -> Option<&modal::Basis> {
        self.basis.as_ref()
    }

    pub fn state_len(&self) -> usize {
        self.layout.len()
    }

    /// MODEL.md §7 and §4 initial shape: `theta = 0`, `Omega = v0/R0`,
    /// `T~ = T_init`, `w = a0*sin(a0_mode*pi*x/L)`,
    /// `wdot = b0*exp(x/L)*sin(pi*x/L)`, and a controlled end node `w_n`
    /// starting at its fixed-end value 0.
    pub fn initial_state(&self, y: &mut [f64]) {
        let p = &self.machine.parameters;
        y.fill(0.0);
        for (k, roll) in self.machine.rolls.iter().enumerate() {
            y[self.layout.theta(k)] = 0.0;
            y[self.layout.omega(k)] = p.v0 / roll.R0;
        }
        let n = self.layout.n;
        for (i, span) in self.machine.spans.iter().enumerate() {
            y[self.layout.tension(i)] = p.T_init;
            let b = self.layout.strings[i];
            if let Some(basis) = &self.basis {
                let k = basis.len();
                let (q, r) = y[b.w..b.wdot + k].split_at_mut(k);
                basis.initial(span.a0, span.a0_mode, span.b0, q, r);
            }
            for j in (1..n).filter(|_| self.basis.is_none()) {
                let s = j as f64 / n as f64;
                y[b.w + j - 1] = string::initial_displacement(span.a0, span.a0_mode, s);
                y[b.wdot + j - 1] = string::initial_velocity(span.b0, s);
            }
            if let Some(e) = b.w_end {
                y[e] = 0.0;
            }
            if let Some(e) = b.w_start {
                y[e] = 0.0;
            }
        }
        // LINES.md §2, §4: each dancer at rest at `q_init`, each lagged
        // load cell at the force of the start state.
        if let Some(line) = &self.line {
            for (d, &q) in line.dancers.iter().zip(&self.layout.dancers) {
                y[q] = d.q_init;
                y[q + 1] = 0.0;
            }
            for (cell, f) in line.cells.iter().zip(&self.layout.cells) {
                if let Some(f) = *f {
                    y[f] = line.start_force(cell.roll, p.T_init).dot(cell.axis);
                }
            }
        }
    }

    /// The real line's fixed data, if the machine has geometry.
    pub fn line(&self) -> Option<&line::LineData> {
        self.line.as_ref()
    }

    /// The machine's traction, if any roll gives `mu`.
    pub fn traction(&self) -> Option<&traction::TractionData> {
        self.traction.as_ref()
    }

    /// The discrete state of the real line: dancer stops, breaks, slips.
    pub fn modes(&self) -> &line::Modes {
        &self.modes
    }

    /// Replaces the discrete state (an FMU state being restored); refused
    /// when shaped for another machine.
    pub fn set_modes(&mut self, modes: line::Modes) -> Result<(), InputShapeError> {
        if modes.stops.len() != self.modes.stops.len()
            || modes.broken.len() != self.modes.broken.len()
            || modes.slip.len() != self.modes.slip.len()
            || modes.brake.len() != self.modes.brake.len()
            || modes
                .stops
                .iter()
                .chain(&modes.slip)
                .chain(&modes.brake)
                .any(|s| !(-1..=1).contains(s))
        {
            return Err(InputShapeError {
                rolls: self.machine.rolls.len(),
                spans: self.machine.spans.len(),
            });
        }
        self.modes = modes;
        Ok(())
    }

    /// The scales behind [`Model::abs_tolerances`].
    pub fn tolerance_scales(&self) -> ToleranceScales {
        let p = &self.machine.parameters;
        let ea = self.machine.web.ea();
        let m = self.machine.web.mass_per_length();
        let tension = p.T_init.abs().max(p.T_unwind).max(1e-6 * ea);
        let surface_speed = tension / (ea * m).sqrt();
        let displacement = self.machine.web.h;
        let l_min = self
            .machine
            .spans
            .iter()
            .map(|s| s.L)
            .fold(f64::INFINITY, f64::min);
        let velocity = displacement * (tension / m).sqrt() / l_min;
        ToleranceScales {
            tension,
            surface_speed,
            omega: self
                .machine
                .rolls
                .iter()
                .map(|r| surface_speed / r.R0)
                .collect(),
            angle: self
                .machine
                .rolls
                .iter()
                .map(|r| displacement / r.R0)
                .collect(),
            displacement,
            velocity,
        }
    }

    /// Absolute tolerance of every state for relative tolerance `rtol`,
    /// per kind of state and scaled by the machine's own magnitudes.
    pub fn abs_tolerances(&self, rtol: f64) -> Vec<f64> {
        let s = self.tolerance_scales();
        let mut atol: Vec<f64> = self
            .layout
            .kinds()
            .into_iter()
            .map(|kind| match kind {
                StateKind::Tension => s.tension,
                StateKind::Displacement => s.displacement,
                StateKind::Velocity => s.velocity,
                StateKind::Force => s.tension,
                // per roll and per dancer below
                StateKind::Angle
                | StateKind::Speed
                | StateKind::DancerPosition
                | StateKind::DancerSpeed => 0.0,
            })
            .collect();
        for k in 0..self.layout.rolls {
            atol[self.layout.theta(k)] = s.angle[k];
            atol[self.layout.omega(k)] = s.omega[k];
        }
        // A dancer's coordinate as a roll's surface: the displacement and
        // the surface speed scales, per radian of arm for a pendulum.
        if let Some(line) = &self.line {
            for (d, &q) in line.dancers.iter().zip(&self.layout.dancers) {
                let per = d.guide.centre_rate(d.q_init).norm();
                atol[q] = s.displacement / per;
                atol[q + 1] = s.surface_speed / per;
            }
        }
        atol.iter_mut().for_each(|a| *a *= rtol);
        atol
    }

    /// Surface speed of roll `k` at (t, y).
    fn surface_speed(&self, t: f64, k: usize, y: &[f64]) -> f64 {
        if self.machine.parameters.r2r_coupled {
            let r = roll::radius(
                &self.machine.rolls[k],
                self.machine.web.h,
                y[self.layout.theta(k)],
            );
            r * y[self.layout.omega(k)]
        } else {
            self.v_ref(t).0
        }
    }

    /// Fills the `f64` scratch with everything but the string accelerations
    /// (see [`evaluate`]).
    fn evaluate(&mut self, t: f64, y: &[f64]) {
        evaluate(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.inertia,
            &self.grids,
            self.basis.as_ref(),
            &self.layout,
            &self.inputs,
            (&NO_INPUT_DIRECTION, &NO_INPUT_DIRECTION),
            t,
            y,
            &mut self.scratch.real,
        );
    }

    /// Every output at time `t` for state `y`.
    pub fn outputs(&mut self, t: f64, y: &[f64], out: &mut Outputs) {
        self.evaluate(t, y);
        outputs_of(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.layout,
            self.basis.as_ref(),
            &self.scratch.real,
            y,
            out,
            None,
        );
    }

    /// Distance of the nearest winder from the end of the run (m):
    /// `R - (Rc - CORE_RADIUS_MARGIN)`, minimum over winders. The run ends
    /// when it reaches 0 (MODEL.md §8).
    pub fn end_of_web(&self, y: &[f64]) -> f64 {
        (0..self.machine.rolls.len())
            .filter_map(|k| self.winder_margin(k, y))
            .fold(f64::INFINITY, f64::min)
    }

    /// `R - (Rc - CORE_RADIUS_MARGIN)` of roll `k` if it is a winder.
    fn winder_margin(&self, k: usize, y: &[f64]) -> Option<f64> {
        let r = &self.machine.rolls[k];
        let rc = r.Rc.filter(|_| r.kind.is_winder())?;
        Some(
            roll::radius(r, self.machine.web.h, y[self.layout.theta(k)])
                - (rc - CORE_RADIUS_MARGIN),
        )
    }

    /// The winder (0-based roll index) whose radius is at or below its end
    /// of run, if any (MODEL.md §8); the nearest one when several are.
    pub fn winder_at_core(&self, y: &[f64]) -> Option<usize> {
        (0..self.machine.rolls.len())
            .filter_map(|k| self.winder_margin(k, y).map(|d| (k, d)))
            .filter(|&(_, d)| d <= 0.0)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k)
    }
}

impl System for Model {
    fn len(&self) -> usize {
        self.state_len()
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluate(t, y);
        derivatives_of(
            self.line.as_ref(),
            &self.layout,
            self.basis.as_ref(),
            &self.scratch.real,
            y,
            dy,
        );
    }
}

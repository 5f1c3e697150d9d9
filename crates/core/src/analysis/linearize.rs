//! The linearised plant at an operating point (steady running at speed `v`
//! and tension `T`): `dx/dt = A dx + B du`, `dy = C dx + D du`, its poles
//! and its frequency response `G(jw) = C (jwI - A)^-1 B + D`.
//! docs/linearisation.md derives the tension and roll part by hand; the
//! tests check the matrices against it and the string blocks against
//! `analysis::modal`.
//!
//! Inputs `u`, in this order: the motor torque of every roll with a motor
//! (web order), the disturbance of every span, `v_ref`. Outputs `y`: the
//! tension `T` of every span, then its mid-span displacement `w_50_rel`,
//! then the surface speed `V` of every roll.
//!
//! Columns of the Jacobians come from [`Columns`]: today the central
//! difference of the f64 right-hand side; an exact Jacobian-vector product
//! of the model (forward-mode dual numbers) is a drop-in replacement of
//! [`Columns::column`], the only place that differentiates.

use crate::machine::{ControlMode, FieldError, Machine, RollKind};
use crate::model::{roll, InputRamp, InputValues, Model, Outputs};
use crate::solver::System;
use nalgebra::{Complex, DMatrix, DVector};

/// Steady running: every surface speed `v` (m/s) and the first span's
/// tension `T` (N).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)]
pub struct OperatingPoint {
    pub v: f64,
    pub T: f64,
}

/// A machine at an operating point: state, inputs, and the model there.
#[derive(Debug, Clone)]
pub struct Steady {
    pub model: Model,
    pub x: Vec<f64>,
    pub u: InputValues,
    /// Transmitted tension of every span at the point (N).
    pub tensions: Vec<f64>,
    /// Surface speed of every roll at the point (m/s).
    pub speeds: Vec<f64>,
}

/// The steady state of running at `op` (MODEL.md §2, §3 set stationary):
/// `T_unwind = T` (web wound in at the running tension, else span 1's
/// tension drifts at `(T_unwind - T)*v/L`), every angle 0 (radii `R0`),
/// flat strings. Across an idler the tension steps by its friction,
/// `T_down = T_up + (C*sgn(Omega) + b_v*Omega)/R`, and each span's speed
/// ratio keeps its tension stationary, `V_{i+1}*(EA - T_i) = V_i*(EA - T_in)`
/// (equal speeds and equal tensions without idlers). Rolls with a motor get
/// their holding torque `tau = -R*(T_down - T_up) + C*sgn(Omega) + b_v*Omega`.
/// The open-loop plant: `control_mode` is set to 0 (torque inputs).
/// Winder radii still change at `h*Omega/(2*pi)`: the point is steady in
/// everything but the slow radius drift.
pub fn steady_state(machine: &Machine, op: OperatingPoint) -> Result<Steady, Vec<FieldError>> {
    let bad = |field: &str, reason: &str| {
        vec![FieldError {
            field: field.into(),
            reason: reason.into(),
        }]
    };
    if !(op.v.is_finite() && op.v > 0.0) {
        return Err(bad("v", "the operating speed must be finite and > 0"));
    }
    if !(op.T.is_finite() && op.T > 0.0) {
        return Err(bad("T", "the operating tension must be finite and > 0"));
    }
    let mut m = machine.clone();
    m.parameters.T_unwind = op.T;
    m.parameters.T_init = op.T;
    m.parameters.v0 = op.v;
    m.parameters.control_mode = ControlMode::ExternalTorque;
    let mut model = Model::new(m).map_err(|e| e.0)?;
    let machine = model.machine().clone();
    let ea = machine.web.ea();
    let eps = machine.parameters.friction_eps;
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    if op.T >= ea {
        return Err(bad("T", "the operating tension must be below EA"));
    }
    let mut speeds = vec![op.v; nr];
    let mut tensions = vec![op.T; ns];
    let friction = |k: usize, v: f64| {
        let r = &machine.rolls[k];
        roll::friction_torque(r, v / r.R0, eps)
    };
    let mut t_in = op.T;
    for i in 0..ns {
        if i > 0 {
            // Idler i (or a driven roll, which holds with its motor instead).
            let r = &machine.rolls[i];
            tensions[i] = if r.kind == RollKind::Idler {
                tensions[i - 1] + friction(i, speeds[i]) / r.R0
            } else {
                tensions[i - 1]
            };
            t_in = tensions[i - 1];
        }
        speeds[i + 1] = speeds[i] * (ea - t_in) / (ea - tensions[i]);
    }
    let lay = model.layout().clone();
    let mut x = vec![0.0; lay.len()];
    for (k, r) in machine.rolls.iter().enumerate() {
        x[lay.omega(k)] = speeds[k] / r.R0;
    }
    for (i, span) in machine.spans.iter().enumerate() {
        x[lay.tension(i)] = tensions[i] - machine.web.D * (speeds[i + 1] - speeds[i]) / span.L;
    }
    let mut u = InputValues::zeros(nr, ns);
    u.v_ref = op.v;
    for (k, r) in machine.rolls.iter().enumerate() {
        if r.kind.has_motor() {
            let t_down = if k < ns { tensions[k] } else { 0.0 };
            let t_up = if k > 0 { tensions[k - 1] } else { 0.0 };
            u.tau[k] = -r.R0 * (t_down - t_up) + friction(k, speeds[k]);
        }
    }
    model
        .set_inputs(ramp(&u, nr, ns))
        .map_err(|e| bad("inputs", &e.to_string()))?;
    Ok(Steady {
        model,
        x,
        u,
        tensions,
        speeds,
    })
}

fn ramp(u: &InputValues, nr: usize, ns: usize) -> InputRamp {
    InputRamp {
        t0: 0.0,
        value: u.clone(),
        rate: InputValues::zeros(nr, ns),
    }
}

/// The input vector's layout over [`InputValues`].
fn input_slots(machine: &Machine) -> Vec<Slot> {
    let mut slots: Vec<Slot> = machine
        .rolls
        .iter()
        .enumerate()
        .filter(|(_, r)| r.kind.has_motor())
        .map(|(k, _)| Slot::Tau(k))
        .collect();
    slots.extend((0..machine.spans.len()).map(Slot::Disturbance));
    slots.push(Slot::VRef);
    slots
}

#[derive(Debug, Clone, Copy)]
enum Slot {
    Tau(usize),
    Disturbance(usize),
    VRef,
}

fn add(u: &mut InputValues, slot: Slot, delta: f64) {
    match slot {
        Slot::Tau(k) => u.tau[k] += delta,
        Slot::Disturbance(i) => u.disturbance[i] += delta,
        Slot::VRef => u.v_ref += delta,
    }
}

/// Names of the inputs and outputs (FMU.md names), in matrix order.
pub fn signal_names(machine: &Machine) -> (Vec<String>, Vec<String>) {
    let inputs = input_slots(machine)
        .into_iter()
        .map(|s| match s {
            Slot::Tau(k) => format!("{}.tau", machine.rolls[k].name),
            Slot::Disturbance(i) => format!("span[{}].disturbance", i + 1),
            Slot::VRef => "v_ref".to_string(),
        })
        .collect();
    let ns = machine.spans.len();
    let mut outputs: Vec<String> = (1..=ns).map(|i| format!("span[{i}].T")).collect();
    outputs.extend((1..=ns).map(|i| format!("span[{i}].w_50_rel")));
    outputs.extend(machine.rolls.iter().map(|r| format!("{}.V", r.name)));
    (inputs, outputs)
}

fn output_vector(out: &Outputs, y: &mut Vec<f64>) {
    y.clear();
    y.extend(out.spans.iter().map(|s| s.T));
    y.extend(out.spans.iter().map(|s| s.w_50_rel));
    y.extend(out.rolls.iter().map(|r| r.V));
}

/// Directional derivatives of (f, y) at the operating point.
pub struct Columns<'a> {
    steady: &'a Steady,
    model: Model,
    slots: Vec<Slot>,
    nominal: Vec<f64>,
    out: Outputs,
}

impl<'a> Columns<'a> {
    pub fn new(steady: &'a Steady) -> Columns<'a> {
        let model = steady.model.clone();
        // Per-state scale of the difference step: the tolerance scales,
        // except for a winder's angle, which acts through its radius
        // `R0 -/+ h*theta/(2*pi)`: its scale is the turn `2*pi*R0/h` that
        // moves the radius by R0 (the tolerance scale, h/R0, would move it
        // by 1e-12 of itself and leave the difference to rounding).
        let mut nominal = model.abs_tolerances(1.0);
        let machine = model.machine();
        for (k, r) in machine.rolls.iter().enumerate() {
            let j = model.layout().theta(k);
            nominal[j] = if r.kind.is_winder() {
                2.0 * std::f64::consts::PI * r.R0 / machine.web.h
            } else {
                nominal[j].max(1.0)
            };
        }
        Columns {
            slots: input_slots(steady.model.machine()),
            steady,
            model,
            nominal,
            out: Outputs::default(),
        }
    }

    /// f and y at (x, u).
    fn eval(&mut self, x: &[f64], u: &InputValues, f: &mut [f64], y: &mut Vec<f64>) {
        let (nr, ns) = (u.tau.len(), u.disturbance.len());
        // `u` is the operating point's inputs or a perturbation of them,
        // shaped by this machine.
        self.model
            .set_inputs(ramp(u, nr, ns))
            .expect("inputs shaped by the machine");
        self.model.rhs(0.0, x, f);
        self.model.outputs(0.0, x, &mut self.out);
        output_vector(&self.out, y);
    }

    /// `(df, dy)` along the state direction `e_j` (`Some(j)`) or the input
    /// direction of input `k` (`None, Some(k)`): central difference with a
    /// step of `1e-6` of the state's scale (or of the input's magnitude,
    /// at least 1e-6), error O(step^2) ~ 1e-12 relative for these smooth
    /// terms, rounding ~ 1e-10 relative.
    pub fn column(&mut self, state: Option<usize>, input: Option<usize>) -> (Vec<f64>, Vec<f64>) {
        let n = self.steady.x.len();
        let mut x = self.steady.x.clone();
        let mut u = self.steady.u.clone();
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        let (mut yp, mut ym) = (Vec::new(), Vec::new());
        let step;
        if let Some(j) = state {
            step = 1e-6 * self.nominal[j].max(x[j].abs());
            x[j] += step;
            self.eval(&x, &u, &mut fp, &mut yp);
            x[j] -= 2.0 * step;
            self.eval(&x, &u, &mut fm, &mut ym);
        } else {
            let slot = self.slots[input.unwrap_or(0)];
            let base = match slot {
                Slot::Tau(k) => u.tau[k],
                Slot::Disturbance(i) => u.disturbance[i],
                Slot::VRef => u.v_ref,
            };
            step = 1e-6 * base.abs().max(1.0);
            add(&mut u, slot, step);
            self.eval(&x, &u, &mut fp, &mut yp);
            add(&mut u, slot, -2.0 * step);
            self.eval(&x, &u, &mut fm, &mut ym);
        }
        let df = fp
            .iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * step))
            .collect();
        let dy = yp
            .iter()
            .zip(&ym)
            .map(|(a, b)| (a - b) / (2.0 * step))
            .collect();
        (df, dy)
    }
}

/// The linearised plant.
#[derive(Debug, Clone)]
#[allow(non_snake_case)]
pub struct Linearization {
    pub A: DMatrix<f64>,
    pub B: DMatrix<f64>,
    pub C: DMatrix<f64>,
    pub D: DMatrix<f64>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
}

/// A, B, C, D at the steady state.
pub fn linearize(steady: &Steady) -> Linearization {
    let n = steady.x.len();
    let (inputs, outputs) = signal_names(steady.model.machine());
    let (m, p) = (inputs.len(), outputs.len());
    let mut cols = Columns::new(steady);
    let (mut a, mut b) = (DMatrix::zeros(n, n), DMatrix::zeros(n, m));
    let (mut c, mut d) = (DMatrix::zeros(p, n), DMatrix::zeros(p, m));
    for j in 0..n {
        let (df, dy) = cols.column(Some(j), None);
        a.set_column(j, &DVector::from_vec(df));
        c.set_column(j, &DVector::from_vec(dy));
    }
    for k in 0..m {
        let (df, dy) = cols.column(None, Some(k));
        b.set_column(k, &DVector::from_vec(df));
        d.set_column(k, &DVector::from_vec(dy));
    }
    Linearization {
        A: a,
        B: b,
        C: c,
        D: d,
        inputs,
        outputs,
    }
}

impl Linearization {
    /// Eigenvalues of A (1/s), by the Schur form after balancing (the
    /// string blocks' scales differ by their frequencies, up to 2c/dx).
    pub fn poles(&self) -> Option<Vec<Complex<f64>>> {
        let mut a = self.A.clone();
        let _ = nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
        let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 100_000)?;
        Some(schur.complex_eigenvalues().iter().copied().collect())
    }

    /// `G(jw) = C (jwI - A)^-1 B + D` (outputs x inputs) at `omega` rad/s,
    /// by an LU solve of `(jwI - A) X = B`; None where `jw` is a pole.
    pub fn frequency_response(&self, omega: f64) -> Option<DMatrix<Complex<f64>>> {
        let n = self.A.nrows();
        let jw = Complex::new(0.0, omega);
        let mut s = self.A.map(|v| Complex::new(-v, 0.0));
        for i in 0..n {
            s[(i, i)] += jw;
        }
        let b = self.B.map(|v| Complex::new(v, 0.0));
        let x = s.lu().solve(&b)?;
        let c = self.C.map(|v| Complex::new(v, 0.0));
        Some(c * x + self.D.map(|v| Complex::new(v, 0.0)))
    }
}

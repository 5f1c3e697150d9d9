//! Directional derivatives and Jacobians of the right-hand side and the
//! outputs with respect to the states and the inputs, exact to rounding:
//! the model's own equations (`model::evaluation`, written once over
//! [`Scalar`]) evaluated on forward-mode dual numbers ([`Dual64`]), one
//! direction per evaluation.
//!
//! Inputs, in the order of the columns of [`Jacobian::b`] and
//! [`Jacobian::d`] ([`Model::input_keys`]): every roll's motor torque
//! `tau` (the columns of idlers, and all of them under `control_mode = 1`,
//! are zero), every span's `disturbance`, `v_ref`, then the rates the
//! right-hand side reads: `span[i].disturbance_rate` (the string's source
//! rate) and `v_ref_rate` (computed torque, prescribed transport). These are
//! the inputs of those names, which add to the inputs' derivatives of
//! Co-Simulation: a column is also the derivative along that input
//! derivative.
//!
//! The full Jacobian is compressed by column colouring (Curtis, Powell and
//! Reid): columns that never touch the same row are seeded together in one
//! dual evaluation. [`Model::state_jacobian`] (dense) and
//! [`Model::state_jacobian_entries`] (sparse, for banded or sparse stores)
//! use the grid's stencil (each string node reaches its neighbours only),
//! so `2*rolls + spans + 6` evaluations give `A` for any `n`; [`Model::jacobian`] also needs the
//! outputs, whose span energy sums a whole string, so it seeds string
//! nodes of equal position in every span together instead
//! (`2*rolls + spans + 2n - 1` evaluations).

use super::evaluation::{derivatives_of, evaluate, outputs_of};
use super::keys::{DancerOutput, LoadCellOutput, TractionOutput};
use super::scalar::Scalar;
use super::{InputKind, InputValues, Model, Outputs, RollOutput, SpanOutput};
use crate::machine::Machine;
use nalgebra::DMatrix;
use num_dual::Dual64;

/// A direction in the space of states and inputs. Entries missing from a
/// shorter vector count as 0.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Direction {
    /// One entry per state.
    pub states: Vec<f64>,
    /// Of the inputs' values at the time of evaluation.
    pub inputs: InputValues,
    /// Of the inputs' rates; the right-hand side reads those of
    /// `disturbance` and `v_ref` (not of `tau`).
    pub input_rates: InputValues,
}

/// The linearisation at one point: `d(dy/dt) = a*dx + b*du`,
/// `d(outputs) = c*dx + d*du`, outputs in the order of
/// [`Model::output_keys`], inputs in that of [`Model::input_keys`].
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobian {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    /// Dual evaluations spent.
    pub evaluations: usize,
}

/// Rolls and tensions: the states every string row depends on, one colour
/// each.
fn shared_states(m: &Machine) -> usize {
    2 * m.rolls.len() + m.spans.len()
}

impl Model {
    /// A zero direction of the right sizes.
    pub fn zero_direction(&self) -> Direction {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        Direction {
            states: vec![0.0; self.state_len()],
            inputs: InputValues::zeros(nr, ns),
            input_rates: InputValues::zeros(nr, ns),
        }
    }

    /// Number of inputs of [`Model::input_keys`].
    pub fn input_len(&self) -> usize {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        let m = &self.machine;
        let nips = m.traction_rolls().filter(|&k| m.rolls[k].has_nip()).count();
        nr + 2 * ns + 2 + m.dancers().count() + nips
    }

    /// Names of the inputs of [`Model::input_keys`] as in FMU.md
    /// (`<roll>.tau`, `span[i].disturbance`, `v_ref`, ...).
    pub fn input_names(&self) -> Vec<String> {
        self.input_keys()
            .into_iter()
            .map(|(kind, at)| kind.owner().variable_name(&self.machine, at, kind.name()))
            .collect()
    }

    /// Number of real outputs of [`Model::output_keys`].
    pub fn output_len(&self) -> usize {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        ns * SpanOutput::REAL.len()
            + nr * RollOutput::ALL.len()
            + self.layout.dancers.len() * DancerOutput::REAL.len()
            + self.layout.cells.len() * LoadCellOutput::ALL.len()
            + self.modes.slip.len()
                * TractionOutput::REAL
                    .iter()
                    .filter(|o| o.applies(&self.machine))
                    .count()
    }

    /// Names of the real outputs of [`Model::output_keys`] as in FMU.md.
    pub fn output_names(&self) -> Vec<String> {
        self.output_keys()
            .into_iter()
            .map(|k| k.name(&self.machine))
            .collect()
    }

    /// Outputs in the order of [`Model::output_keys`].
    pub fn flatten_outputs(out: &Outputs, flat: &mut [f64]) {
        let mut it = flat.iter_mut();
        let spans = out.spans.iter().flat_map(|s| s.values());
        let rolls = out.rolls.iter().flat_map(|r| r.values());
        let dancers = out.dancers.iter().flat_map(|d| d.values());
        let cells = out.load_cells.iter().flat_map(|c| c.values());
        let traction = out.traction.iter().flat_map(|t| t.values());
        let all = spans
            .chain(rolls)
            .chain(dancers)
            .chain(cells)
            .chain(traction);
        for (slot, v) in (&mut it).zip(all) {
            *slot = v;
        }
    }

    /// The direction along input `k` of [`Model::input_keys`] (unit seed).
    pub(super) fn seed_input(&self, dir: &mut Direction, k: usize) {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        // Index arithmetic over the order of `input_keys` (no allocation
        // per column); `seeds_follow_the_input_keys` checks the two agree.
        let (kind, at) = if k < nr {
            (InputKind::Torque, k)
        } else if k < nr + ns {
            (InputKind::Disturbance, k - nr)
        } else if k == nr + ns {
            (InputKind::SpeedReference, 0)
        } else if k < nr + 2 * ns + 1 {
            (InputKind::DisturbanceRate, k - nr - ns - 1)
        } else if k == nr + 2 * ns + 1 {
            (InputKind::SpeedReferenceRate, 0)
        } else {
            // The dancers' loading inputs: the linear ones, then the
            // pendulums (few: found by search).
            let j = k - (nr + 2 * ns + 2);
            let m = &self.machine;
            let linear = m
                .dancers()
                .filter(|&r| InputKind::DancerForce.applies(m, r));
            let pendulum = m
                .dancers()
                .filter(|&r| InputKind::DancerTorque.applies(m, r));
            match linear
                .map(|r| (InputKind::DancerForce, r))
                .chain(pendulum.map(|r| (InputKind::DancerTorque, r)))
                .chain(
                    m.traction_rolls()
                        .filter(|&r| InputKind::NipLoad.applies(m, r))
                        .map(|r| (InputKind::NipLoad, r)),
                )
                .nth(j)
            {
                Some(key) => key,
                None => return,
            }
        };
        if let Some(x) = dir.inputs.slot(kind, at) {
            *x = 1.0;
        }
    }

    /// Evaluates the model on dual numbers along `dir` at (t, y): the dual
    /// scratch then holds everything the right-hand side and the outputs
    /// need. Allocates only at the first call (the dual state vectors).
    pub(super) fn evaluate_dual(&mut self, t: f64, y: &[f64], dir: &Direction) {
        let sc = &mut self.scratch;
        sc.dual_y.clear();
        sc.dual_y.extend(
            y.iter()
                .enumerate()
                .map(|(i, &x)| Dual64::seeded(x, dir.states.get(i).copied().unwrap_or(0.0))),
        );
        evaluate(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.inertia,
            &self.grids,
            self.basis.as_ref(),
            &self.layout,
            &self.inputs,
            (&dir.inputs, &dir.input_rates),
            t,
            &sc.dual_y,
            &mut sc.dual,
        );
    }

    /// The right-hand side `dy` at (t, y) and its directional derivative
    /// `jvp = J_x*dir.states + J_u*(dir.inputs, dir.input_rates)`. `dy`
    /// equals [`crate::solver::System::rhs`] to rounding (dual numbers
    /// divide by multiplying with the reciprocal); every branch of the
    /// model is taken on these values.
    pub fn rhs_jvp(&mut self, t: f64, y: &[f64], dir: &Direction, dy: &mut [f64], jvp: &mut [f64]) {
        self.evaluate_dual(t, y, dir);
        let sc = &mut self.scratch;
        sc.dual_dy.resize(y.len(), Dual64::cst(0.0));
        derivatives_of(
            self.line.as_ref(),
            &self.layout,
            self.basis.as_ref(),
            &sc.dual,
            &sc.dual_y,
            &mut sc.dual_dy,
        );
        for ((d, j), x) in dy.iter_mut().zip(jvp.iter_mut()).zip(&sc.dual_dy) {
            *d = x.re;
            *j = x.eps;
        }
    }

    /// The outputs at (t, y) into `out` and their directional derivatives
    /// along `dir` into `d_out` (its `slack` flags are false).
    pub fn outputs_jvp(
        &mut self,
        t: f64,
        y: &[f64],
        dir: &Direction,
        out: &mut Outputs,
        d_out: &mut Outputs,
    ) {
        self.evaluate_dual(t, y, dir);
        let sc = &self.scratch;
        outputs_of(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.layout,
            self.basis.as_ref(),
            &sc.dual,
            &sc.dual_y,
            out,
            Some(d_out),
        );
    }

    /// The outputs at (t, y) into `out` and their time derivatives along the
    /// trajectory into `d_out`: the directional derivative along the state
    /// rate `dy/dt` (the right-hand side at (t, y)) and the inputs' own rates
    /// (the ramp of [`Model::inputs`], whose second derivatives are 0). This
    /// is what FMI 2.0 calls the first output derivative
    /// (`fmi2GetRealOutputDerivatives`); exact to rounding, one real and one
    /// dual evaluation. One-sided where an output is not smooth (a slack
    /// span's tension), as the branch the real evaluation takes.
    pub fn output_rates(&mut self, t: f64, y: &[f64], out: &mut Outputs, d_out: &mut Outputs) {
        let mut dir = self.zero_direction();
        crate::solver::System::rhs(self, t, y, &mut dir.states);
        dir.inputs = self.inputs.rate.clone();
        self.outputs_jvp(t, y, &dir, out, d_out);
    }

    /// One dual evaluation for both: the right-hand side's derivative into
    /// `jvp`, the flattened outputs' into `d_flat`.
    fn jvp_all(&mut self, t: f64, y: &[f64], dir: &Direction, jvp: &mut [f64], d_flat: &mut [f64]) {
        self.evaluate_dual(t, y, dir);
        let sc = &mut self.scratch;
        sc.dual_dy.resize(y.len(), Dual64::cst(0.0));
        derivatives_of(
            self.line.as_ref(),
            &self.layout,
            self.basis.as_ref(),
            &sc.dual,
            &sc.dual_y,
            &mut sc.dual_dy,
        );
        for (j, x) in jvp.iter_mut().zip(&sc.dual_dy) {
            *j = x.eps;
        }
        let (out, d_out) = &mut sc.dual_outputs;
        outputs_of(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.layout,
            self.basis.as_ref(),
            &sc.dual,
            &sc.dual_y,
            out,
            Some(d_out),
        );
        Model::flatten_outputs(d_out, d_flat);
    }

    /// `A = d(dy/dt)/dx` at (t, y), compressed by the grid's stencil:
    /// `2*rolls + spans + 6` dual evaluations whatever `n`. `a` is resized
    /// to `state_len` squared if needed. Returns the evaluations spent.
    pub fn state_jacobian(&mut self, t: f64, y: &[f64], a: &mut DMatrix<f64>) -> usize {
        let len = self.state_len();
        if a.shape() != (len, len) {
            *a = DMatrix::zeros(len, len);
        }
        a.fill(0.0);
        self.state_jacobian_entries(t, y, |r, c, v| a[(r, c)] = v)
    }

    /// The entries of `A` that the model's structure allows to be nonzero,
    /// as `put(row, column, value)`, each once: whole columns for the rolls
    /// and tensions, the stencil's rows for the string states. The pattern
    /// depends only on the layout, so a sparse or banded store can be
    /// built once. Same evaluations as [`Model::state_jacobian`]; allocates
    /// nothing after the first call.
    pub fn state_jacobian_entries(
        &mut self,
        t: f64,
        y: &[f64],
        mut put: impl FnMut(usize, usize, f64),
    ) -> usize {
        let len = self.state_len();
        let shared = shared_states(&self.machine);
        let (spans, n) = (self.layout.spans, self.layout.n);
        let (mut dir, mut dy, mut jvp) = std::mem::take(&mut self.scratch.columns);
        if dir.states.len() != len {
            dir = self.zero_direction();
        }
        dy.resize(len, 0.0);
        jvp.resize(len, 0.0);
        // Rolls and tensions reach every row: one evaluation each.
        for c in 0..shared {
            dir.states.fill(0.0);
            dir.states[c] = 1.0;
            self.rhs_jvp(t, y, &dir, &mut dy, &mut jvp);
            for (r, v) in jvp.iter().enumerate() {
                put(r, c, *v);
            }
        }
        if self.layout.modes.is_some() {
            let colours = self.modal_columns(t, y, &mut dir, &mut dy, &mut jvp, &mut put);
            return self.finish_entries(t, y, (dir, dy, jvp), &mut put, shared + colours);
        }
        // String node j (1..n-1, the controlled ends as j = n and j = 0) of a
        // displacement reaches the accelerations of nodes j-1..j+1 (and the
        // end's rate from j = n-1), of a velocity also its own displacement
        // rate: nodes three apart, in any span, share a colour.
        for colour in 0..6 {
            let (velocity, phase) = (colour >= 3, colour % 3);
            dir.states.fill(0.0);
            for i in 0..spans {
                let b = self.layout.strings[i];
                for j in (1..n).filter(|j| j % 3 == phase) {
                    dir.states[if velocity { b.wdot } else { b.w } + j - 1] = 1.0;
                }
                if let (Some(e), false, true) = (b.w_end, velocity, n % 3 == phase) {
                    dir.states[e] = 1.0;
                }
                if let (Some(e), false, 0) = (b.w_start, velocity, phase) {
                    dir.states[e] = 1.0;
                }
            }
            self.rhs_jvp(t, y, &dir, &mut dy, &mut jvp);
            for i in 0..spans {
                let b = self.layout.strings[i];
                let wdot_rows =
                    |j: usize| (j.max(2) - 1..=(j + 1).min(n - 1)).map(|k| b.wdot + k - 1);
                for j in (1..n).filter(|j| j % 3 == phase) {
                    let col = if velocity { b.wdot } else { b.w } + j - 1;
                    for r in wdot_rows(j) {
                        put(r, col, jvp[r]);
                    }
                    if velocity {
                        put(b.w + j - 1, col, jvp[b.w + j - 1]);
                    } else {
                        if let (Some(e), true) = (b.w_end, j == n - 1) {
                            put(e, col, jvp[e]);
                        }
                        if let (Some(e), true) = (b.w_start, j == 1) {
                            put(e, col, jvp[e]);
                        }
                    }
                }
                if let (Some(e), false, true) = (b.w_end, velocity, n % 3 == phase) {
                    put(b.wdot + n - 2, e, jvp[b.wdot + n - 2]);
                    put(e, e, jvp[e]);
                }
                if let (Some(e), false, 0) = (b.w_start, velocity, phase) {
                    put(b.wdot, e, jvp[b.wdot]);
                    put(e, e, jvp[e]);
                }
            }
        }
        self.finish_entries(t, y, (dir, dy, jvp), &mut put, shared + 6)
    }

    /// The modal strings' columns of `A`: a mode reaches every state of its
    /// own span's block (the skew matrix couples the modes), so the states
    /// at the same offset in every span's block share an evaluation.
    /// Returns the evaluations spent.
    fn modal_columns(
        &mut self,
        t: f64,
        y: &[f64],
        dir: &mut Direction,
        dy: &mut [f64],
        jvp: &mut [f64],
        put: &mut impl FnMut(usize, usize, f64),
    ) -> usize {
        let block = |lay: &super::StateLayout, i: usize| {
            let b = lay.strings[i];
            let len = b
                .w_start
                .or(b.w_end)
                .map_or(2 * lay.nodes(), |e| e + 1 - b.w);
            (b.w, len)
        };
        let spans = self.layout.spans;
        let widest = (0..spans)
            .map(|i| block(&self.layout, i).1)
            .max()
            .unwrap_or(0);
        for q in 0..widest {
            dir.states.fill(0.0);
            for i in 0..spans {
                let (w, len) = block(&self.layout, i);
                if q < len {
                    dir.states[w + q] = 1.0;
                }
            }
            self.rhs_jvp(t, y, dir, dy, jvp);
            for i in 0..spans {
                let (w, len) = block(&self.layout, i);
                if q < len {
                    for (r, v) in jvp.iter().enumerate().skip(w).take(len) {
                        put(r, w + q, *v);
                    }
                }
            }
        }
        widest
    }

    /// The real line's states (dancers, lagged load cells) move the path,
    /// so every row: one evaluation each, as the rolls. Returns
    /// `spent` plus those evaluations.
    fn finish_entries(
        &mut self,
        t: f64,
        y: &[f64],
        (mut dir, mut dy, mut jvp): (Direction, Vec<f64>, Vec<f64>),
        put: &mut impl FnMut(usize, usize, f64),
        spent: usize,
    ) -> usize {
        let line = self.line_states();
        for &c in &line {
            dir.states.fill(0.0);
            dir.states[c] = 1.0;
            self.rhs_jvp(t, y, &dir, &mut dy, &mut jvp);
            for (r, v) in jvp.iter().enumerate() {
                put(r, c, *v);
            }
        }
        self.scratch.columns = (dir, dy, jvp);
        spent + line.len()
    }

    /// The states of the real line (LINES.md §2, §4): each dancer's `q`,
    /// `q'`, each lagged load cell's force.
    fn line_states(&self) -> Vec<usize> {
        let dancers = self.layout.dancers.iter().flat_map(|&q| [q, q + 1]);
        dancers
            .chain(self.layout.cells.iter().flatten().copied())
            .collect()
    }

    /// `A, B, C, D` at (t, y): the state columns compressed by span (string
    /// nodes at the same offset in every span's block share an evaluation),
    /// the input columns one by one.
    pub fn jacobian(&mut self, t: f64, y: &[f64]) -> Jacobian {
        let (len, nu, ny) = (self.state_len(), self.input_len(), self.output_len());
        let mut jac = Jacobian {
            a: DMatrix::zeros(len, len),
            b: DMatrix::zeros(len, nu),
            c: DMatrix::zeros(ny, len),
            d: DMatrix::zeros(ny, nu),
            evaluations: 0,
        };
        let lay = self.layout.clone();
        let shared = shared_states(&self.machine);
        let span_outputs = SpanOutput::REAL.len();
        let block_len = |i: usize| {
            let b = lay.strings[i];
            b.w_start
                .or(b.w_end)
                .map_or(2 * lay.nodes(), |e| e + 1 - b.w)
        };
        let widest = (0..lay.spans).map(block_len).max().unwrap_or(0);
        let mut dir = self.zero_direction();
        let mut jvp = vec![0.0; len];
        let mut d_flat = vec![0.0; ny];
        for c in 0..shared + widest {
            dir.states.fill(0.0);
            if c < shared {
                dir.states[c] = 1.0;
            } else {
                for (i, b) in lay.strings.iter().enumerate() {
                    if c - shared < block_len(i) {
                        dir.states[b.w + c - shared] = 1.0;
                    }
                }
            }
            self.jvp_all(t, y, &dir, &mut jvp, &mut d_flat);
            jac.evaluations += 1;
            if c < shared {
                jac.a.column_mut(c).copy_from_slice(&jvp);
                jac.c.column_mut(c).copy_from_slice(&d_flat);
                continue;
            }
            // A string state reaches only its own span's block and outputs.
            for (i, b) in lay.strings.iter().enumerate() {
                let q = c - shared;
                if q >= block_len(i) {
                    continue;
                }
                let (col, rows) = (b.w + q, b.w..b.w + block_len(i));
                let outputs = i * span_outputs..(i + 1) * span_outputs;
                jac.a
                    .view_mut((rows.start, col), (rows.len(), 1))
                    .copy_from_slice(&jvp[rows]);
                jac.c
                    .view_mut((outputs.start, col), (outputs.len(), 1))
                    .copy_from_slice(&d_flat[outputs]);
            }
        }
        for c in self.line_states() {
            dir.states.fill(0.0);
            dir.states[c] = 1.0;
            self.jvp_all(t, y, &dir, &mut jvp, &mut d_flat);
            jac.evaluations += 1;
            jac.a.column_mut(c).copy_from_slice(&jvp);
            jac.c.column_mut(c).copy_from_slice(&d_flat);
        }
        dir.states.fill(0.0);
        for k in 0..nu {
            let mut seeded = dir.clone();
            self.seed_input(&mut seeded, k);
            self.jvp_all(t, y, &seeded, &mut jvp, &mut d_flat);
            jac.evaluations += 1;
            jac.b.column_mut(k).copy_from_slice(&jvp);
            jac.d.column_mut(k).copy_from_slice(&d_flat);
        }
        jac
    }
}

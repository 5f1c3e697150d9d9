//! A span's whole displacement profile: the grid's nodes `w_0..w_n` with
//! the end nodes (MODEL.md §4: roll-borne source, disturbance, boundary
//! control), their rates, and the nodes' positions. The FMI 3.0 face's
//! array variables read it; the right-hand side does not (it keeps the
//! interior nodes only, in the state vector). With the modal string the
//! profile is its field at the same `n + 1` points. Written once over
//! [`Scalar`]: on `f64` for the values, on dual numbers for their exact
//! directional derivatives (the arrays' `fmi3GetDirectionalDerivative`)
//! and time derivatives (`fmi3GetOutputDerivatives`).

use super::derivatives::Direction;
use super::scalar::Scalar;
use super::Buffers;
use super::Model;

/// One span's profile at one instant: `n + 1` values each, upstream first.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SpanProfile {
    /// Transverse displacement at each node (m).
    pub w: Vec<f64>,
    /// Its rate (m/s).
    pub wdot: Vec<f64>,
    /// Each node's distance from the upstream contact point along the
    /// span's nominal length `L` (m).
    pub x: Vec<f64>,
}

impl Model {
    /// Every span's profile at `(t, y)`, in web order. Evaluates the model
    /// once, on a copy of its scratch (this is read between steps, not in
    /// the right-hand side, so the allocation does not matter).
    pub fn span_profiles(&self, t: f64, y: &[f64]) -> Vec<SpanProfile> {
        let mut real = self.scratch.real.clone();
        super::evaluation::evaluate(
            &self.machine,
            (self.line.as_ref(), self.traction.as_ref()),
            &self.modes,
            &self.inertia,
            &self.grids,
            self.basis.as_ref(),
            &self.layout,
            &self.inputs,
            (&super::NO_INPUT_DIRECTION, &super::NO_INPUT_DIRECTION),
            t,
            y,
            &mut real,
        );
        (0..self.machine.spans.len())
            .map(|i| {
                let (w, wdot) = self.profile_of(i, &real, y);
                SpanProfile {
                    w,
                    wdot,
                    x: self.node_positions(i),
                }
            })
            .collect()
    }

    /// Every span's profile at `(t, y)` (`.0`) and its directional
    /// derivative along `dir` (`.1`; `x` is fixed: its derivative is 0),
    /// exact to rounding: the same equations on dual numbers, one
    /// evaluation. The values equal [`Model::span_profiles`] to rounding.
    pub fn span_profiles_jvp(
        &mut self,
        t: f64,
        y: &[f64],
        dir: &Direction,
    ) -> (Vec<SpanProfile>, Vec<SpanProfile>) {
        self.evaluate_dual(t, y, dir);
        let (mut values, mut slopes) = (Vec::new(), Vec::new());
        for i in 0..self.machine.spans.len() {
            let (w, wdot) = self.profile_of(i, &self.scratch.dual, &self.scratch.dual_y);
            let x = self.node_positions(i);
            let re = |v: &[num_dual::Dual64]| v.iter().map(|d| d.re).collect();
            let eps = |v: &[num_dual::Dual64]| v.iter().map(|d| d.eps).collect();
            values.push(SpanProfile {
                w: re(&w),
                wdot: re(&wdot),
                x: x.clone(),
            });
            slopes.push(SpanProfile {
                w: eps(&w),
                wdot: eps(&wdot),
                x: vec![0.0; x.len()],
            });
        }
        (values, slopes)
    }

    /// The time derivative of every span's profile along the trajectory at
    /// `(t, y)`: along the state rate and the inputs' own rates, as
    /// [`Model::output_rates`] takes the outputs'.
    pub fn span_profile_rates(&mut self, t: f64, y: &[f64]) -> Vec<SpanProfile> {
        let mut dir = self.zero_direction();
        crate::solver::System::rhs(self, t, y, &mut dir.states);
        dir.inputs = self.inputs.rate.clone();
        self.span_profiles_jvp(t, y, &dir).1
    }

    fn node_positions(&self, i: usize) -> Vec<f64> {
        let n = self.layout.n;
        let length = self.machine.spans[i].L;
        (0..=n).map(|j| length * j as f64 / n as f64).collect()
    }

    /// Span `i`'s `w` and `wdot` at the `n + 1` nodes from an evaluation
    /// `buf` at the states `y`.
    fn profile_of<T: Scalar>(&self, i: usize, buf: &Buffers<T>, y: &[T]) -> (Vec<T>, Vec<T>) {
        let n = self.layout.n;
        let b = self.layout.strings[i];
        let ends = &buf.spans[i].ends;
        if let Some(basis) = &self.basis {
            let (q, r) = (&y[b.w..b.w + basis.len()], &y[b.wdot..b.wdot + basis.len()]);
            let at = |j: usize| j as f64 / n as f64;
            let w = (0..=n)
                .map(|j| basis.displacement(q, ends.w0, ends.wn, at(j)))
                .collect();
            let wdot = (0..=n)
                .map(|j| basis.velocity(r, ends.w0_rate, ends.wn_rate, at(j)))
                .collect();
            return (w, wdot);
        }
        let mut w = Vec::with_capacity(n + 1);
        w.push(ends.w0);
        w.extend_from_slice(&y[b.w..b.w + n - 1]);
        w.push(ends.wn);
        let mut wdot = Vec::with_capacity(n + 1);
        wdot.push(ends.w0_rate);
        wdot.extend_from_slice(&y[b.wdot..b.wdot + n - 1]);
        wdot.push(ends.wn_rate);
        (w, wdot)
    }
}

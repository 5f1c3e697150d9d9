//! A span's whole displacement profile: the grid's nodes `w_0..w_n` with
//! the end nodes (MODEL.md §4: roll-borne source, disturbance, boundary
//! control), their rates, and the nodes' positions. The FMI 3.0 face's
//! array variables read it; the right-hand side does not (it keeps the
//! interior nodes only, in the state vector).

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
            self.line.as_ref(),
            &self.modes,
            &self.inertia,
            &self.grids,
            &self.layout,
            &self.inputs,
            (&super::NO_INPUT_DIRECTION, &super::NO_INPUT_DIRECTION),
            t,
            y,
            &mut real,
        );
        let n = self.layout.n;
        self.machine
            .spans
            .iter()
            .enumerate()
            .map(|(i, span)| {
                let b = self.layout.strings[i];
                let ends = &real.spans[i].ends;
                let mut w = Vec::with_capacity(n + 1);
                w.push(ends.w0);
                w.extend_from_slice(&y[b.w..b.w + n - 1]);
                w.push(ends.wn);
                let mut wdot = Vec::with_capacity(n + 1);
                wdot.push(ends.w0_rate);
                wdot.extend_from_slice(&y[b.wdot..b.wdot + n - 1]);
                wdot.push(ends.wn_rate);
                let x = (0..=n).map(|j| span.L * j as f64 / n as f64).collect();
                SpanProfile { w, wdot, x }
            })
            .collect()
    }
}

//! A span's whole displacement profile: the grid's nodes `w_0..w_n` with
//! the end nodes (MODEL.md §4: roll-borne source, disturbance, boundary
//! control), their rates, and the nodes' positions. The FMI 3.0 face's
//! array variables read it; the right-hand side does not (it keeps the
//! interior nodes only, in the state vector). With the modal string the
//! profile is its field at the same `n + 1` points.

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
        let n = self.layout.n;
        self.machine
            .spans
            .iter()
            .enumerate()
            .map(|(i, span)| {
                let b = self.layout.strings[i];
                let ends = &real.spans[i].ends;
                let x = (0..=n).map(|j| span.L * j as f64 / n as f64).collect();
                if let Some(basis) = &self.basis {
                    let (q, r) = (&y[b.w..b.w + basis.len()], &y[b.wdot..b.wdot + basis.len()]);
                    let at = |j: usize| j as f64 / n as f64;
                    let w = (0..=n)
                        .map(|j| basis.displacement(q, ends.w0, ends.wn, at(j)))
                        .collect();
                    let wdot = (0..=n)
                        .map(|j| basis.velocity(r, ends.w0_rate, ends.wn_rate, at(j)))
                        .collect();
                    return SpanProfile { w, wdot, x };
                }
                let mut w = Vec::with_capacity(n + 1);
                w.push(ends.w0);
                w.extend_from_slice(&y[b.w..b.w + n - 1]);
                w.push(ends.wn);
                let mut wdot = Vec::with_capacity(n + 1);
                wdot.push(ends.w0_rate);
                wdot.extend_from_slice(&y[b.wdot..b.wdot + n - 1]);
                wdot.push(ends.wn_rate);
                SpanProfile { w, wdot, x }
            })
            .collect()
    }
}

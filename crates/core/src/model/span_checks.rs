//! A span's checks as `f64` functions of (t, y): its transmitted tension,
//! taut margin (the slack switch), transport speed and `v*`, what Model
//! Exchange's indicators and the checks after every Co-Simulation step
//! read. Each has an `_on` form reading a look at the line
//! ([`Model::look_at_line`]) at the same (t, y): the same value, bit for
//! bit, with the line's spans and, where rolls slip, their one evaluation
//! formed once for every check.

use super::line_span::{LineSpan, LineSpans};
use super::{energy, tension, Buffers, Model, SpanCondition};

impl Model {
    /// The web's speeds at span `i`'s ends on a line without geometry: the
    /// rolls' surface speeds, or over a slipping roll the web's own
    /// (LINES.md §3, from an evaluation).
    #[inline(always)]
    fn end_speeds(&self, t: f64, i: usize, y: &[f64]) -> (f64, f64) {
        self.end_speeds_from(t, i, y, None)
    }

    /// [`Model::end_speeds`] with the evaluation at (t, y) given, if one is
    /// at hand ([`LineSpans::evaluation`]).
    #[inline(always)]
    fn end_speeds_from(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        evaluation: Option<&Buffers<f64>>,
    ) -> (f64, f64) {
        if self.any_slip() {
            let speeds = |sc: &Buffers<f64>| (sc.rolls[i].vw, sc.rolls[i + 1].vw);
            return match evaluation {
                Some(sc) => speeds(sc),
                None => speeds(&self.evaluated(t, y)),
            };
        }
        (self.surface_speed(t, i, y), self.surface_speed(t, i + 1, y))
    }

    /// Transmitted tension of span `i` (MODEL.md §3) at (t, y).
    pub fn span_tension(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        self.tension_with(t, i, y, self.line_span(t, i, y), None)
    }

    /// [`Model::span_tension`] with the look at the line at the same (t, y).
    pub fn span_tension_on(&self, t: f64, i: usize, y: &[f64], ends: &LineSpans) -> f64 {
        self.tension_with(t, i, y, ends.get(i), ends.evaluation())
    }

    /// [`Model::span_tension`] with span `i`'s ends on a line given, and
    /// the evaluation at (t, y) if one is at hand.
    pub(super) fn tension_with(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        line_span: Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        if let Some(e) = line_span {
            return e.tension(y[self.layout.tension(i)], self.machine.web.D);
        }
        let (v_up, v_down) = self.end_speeds_from(t, i, y, evaluation);
        self.tension_between(i, y, v_up, v_down)
    }

    /// Span `i`'s transmitted tension between surface speeds `v_up` and `v_down`.
    fn tension_between(&self, i: usize, y: &[f64], v_up: f64, v_down: f64) -> f64 {
        tension::transmitted(
            y[self.layout.tension(i)],
            self.machine.web.D,
            v_up,
            v_down,
            self.machine.spans[i].L,
        )
    }

    /// Span `i` carries no tension at (t, y): its taut margin is `<= 0`.
    pub fn is_slack(&self, t: f64, i: usize, y: &[f64]) -> bool {
        self.taut_margin(t, i, y) <= 0.0
    }

    /// The slack switch of span `i` (MODEL.md §3) as a function of (t, y)
    /// whose sign changes exactly where the switch does:
    /// `min(T~, T~ + D*dV/L)`, `<= 0` exactly when the transmitted tension
    /// is 0 (the expression of [`tension::transmitted`], term for term).
    /// The one source of Model Exchange's `Taut` indicator
    /// (src/exchange/events.rs) and of the switches Co-Simulation locates
    /// (src/simulation/mod.rs).
    pub fn taut_margin(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        self.margin_with(t, i, y, self.line_span(t, i, y), None)
    }

    /// [`Model::taut_margin`] with the look at the line at the same (t, y).
    pub fn taut_margin_on(&self, t: f64, i: usize, y: &[f64], ends: &LineSpans) -> f64 {
        self.margin_with(t, i, y, ends.get(i), ends.evaluation())
    }

    fn margin_with(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        line_span: Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        if let Some(e) = line_span {
            return e.taut_margin(y[self.layout.tension(i)], self.machine.web.D);
        }
        let (v_up, v_down) = self.end_speeds_from(t, i, y, evaluation);
        self.margin_between(i, y, v_up, v_down)
    }

    /// [`Model::taut_margin`] between surface speeds `v_up` and `v_down`.
    fn margin_between(&self, i: usize, y: &[f64], v_up: f64, v_down: f64) -> f64 {
        let elastic = y[self.layout.tension(i)];
        let damped = elastic + (v_down - v_up) * self.machine.web.D / self.machine.spans[i].L;
        elastic.min(damped)
    }

    /// Transport speed of span `i`: `(V_i + V_{i+1})/2`, or `v_ref` under
    /// prescribed transport.
    pub fn span_speed(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        self.speed_with(t, i, y, self.line_span(t, i, y), None)
    }

    /// [`Model::span_speed`] with the look at the line at the same (t, y).
    pub fn span_speed_on(&self, t: f64, i: usize, y: &[f64], ends: &LineSpans) -> f64 {
        self.speed_with(t, i, y, ends.get(i), ends.evaluation())
    }

    fn speed_with(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        line_span: Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        if let Some(e) = line_span {
            return 0.5 * (e.v_up + e.v_down);
        }
        let (v_up, v_down) = self.end_speeds_from(t, i, y, evaluation);
        0.5 * (v_up + v_down)
    }

    /// `v* = |v|/max(c, 1e-9 m/s)` of span `i` at (t, y).
    pub fn v_star(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        if let Some(e) = self.line_span(t, i, y) {
            return e.v_star(y[self.layout.tension(i)], &self.machine.web);
        }
        let (v_up, v_down) = self.end_speeds(t, i, y);
        self.v_star_between(i, y, v_up, v_down)
    }

    /// [`Model::v_star`] between surface speeds `v_up` and `v_down`.
    fn v_star_between(&self, i: usize, y: &[f64], v_up: f64, v_down: f64) -> f64 {
        let tension = self.tension_between(i, y, v_up, v_down);
        let c = (tension / self.machine.web.mass_per_length()).sqrt();
        energy::v_star(0.5 * (v_up + v_down), c)
    }

    /// Span `i`'s taut margin and `v*` at (t, y) together, each roll's
    /// surface speed formed once: the values of [`Model::taut_margin`] and
    /// [`Model::v_star`], bit for bit. What Co-Simulation checks after
    /// every step.
    pub fn span_condition(&self, t: f64, i: usize, y: &[f64]) -> SpanCondition {
        self.condition_with(t, i, y, self.line_span(t, i, y), None)
    }

    /// [`Model::span_condition`] with the line's spans from
    /// [`Model::look_at_line`] at the same (t, y).
    pub fn span_condition_on(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        ends: &LineSpans,
    ) -> SpanCondition {
        self.condition_with(t, i, y, ends.get(i), ends.evaluation())
    }

    fn condition_with(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        line_span: Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> SpanCondition {
        if let Some(e) = line_span {
            let elastic = y[self.layout.tension(i)];
            return SpanCondition {
                taut_margin: e.taut_margin(elastic, self.machine.web.D),
                v_star: e.v_star(elastic, &self.machine.web),
            };
        }
        let (v_up, v_down) = self.end_speeds_from(t, i, y, evaluation);
        SpanCondition {
            taut_margin: self.margin_between(i, y, v_up, v_down),
            v_star: self.v_star_between(i, y, v_up, v_down),
        }
    }
}

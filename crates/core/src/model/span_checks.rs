//! A span's checks as `f64` functions of (t, y): its transmitted tension,
//! taut margin (the slack switch), transport speed and `v*`, what Model
//! Exchange's indicators and the checks after every Co-Simulation step
//! read. Each has an `_on` form reading a look at the line
//! ([`Model::look_at_line`]) at the same (t, y): the same value, bit for
//! bit, with the line's spans and, where rolls slip, their one evaluation
//! formed once for every check.

use super::line_span::{LineSpan, LineSpans};
use super::{energy, tension, Buffers, Model, SpanCondition};

/// Span `i`'s ends at (t, y), as each check reads them: on a line with
/// geometry its [`LineSpan`], else the web's speeds at its two rolls.
#[derive(Clone, Copy)]
pub(super) enum Ends {
    Line(LineSpan),
    Rolls { v_up: f64, v_down: f64 },
}

impl Model {
    /// Span `i`'s ends at (t, y), each formed on its own.
    fn ends(&self, t: f64, i: usize, y: &[f64]) -> Ends {
        self.ends_with(t, i, y, self.line_span(t, i, y), None)
    }

    /// Span `i`'s ends from the look at the line at the same (t, y).
    fn ends_on(&self, t: f64, i: usize, y: &[f64], look: &LineSpans) -> Ends {
        self.ends_with(t, i, y, look.get(i), look.evaluation())
    }

    /// Span `i`'s ends with its [`LineSpan`] given (a line with geometry),
    /// else the web's speeds at its rolls: their surface speeds, or over a
    /// slipping roll the web's own (LINES.md §3), from `evaluation` if one
    /// is at hand.
    pub(super) fn ends_with(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        line_span: Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> Ends {
        if let Some(e) = line_span {
            return Ends::Line(e);
        }
        let (v_up, v_down) = if self.any_slip() {
            self.evaluated_or(t, y, evaluation, |sc| (sc.rolls[i].vw, sc.rolls[i + 1].vw))
        } else {
            (self.surface_speed(t, i, y), self.surface_speed(t, i + 1, y))
        };
        Ends::Rolls { v_up, v_down }
    }

    /// Transmitted tension of span `i` (MODEL.md §3) at (t, y).
    pub fn span_tension(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        self.tension_of(i, y, self.ends(t, i, y))
    }

    /// [`Model::span_tension`] with the look at the line at the same (t, y).
    pub fn span_tension_on(&self, t: f64, i: usize, y: &[f64], look: &LineSpans) -> f64 {
        self.tension_of(i, y, self.ends_on(t, i, y, look))
    }

    pub(super) fn tension_of(&self, i: usize, y: &[f64], ends: Ends) -> f64 {
        match ends {
            Ends::Line(e) => e.tension(y[self.layout.tension(i)], self.machine.web.D),
            Ends::Rolls { v_up, v_down } => self.tension_between(i, y, v_up, v_down),
        }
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
        self.margin_of(i, y, self.ends(t, i, y))
    }

    /// [`Model::taut_margin`] with the look at the line at the same (t, y).
    pub fn taut_margin_on(&self, t: f64, i: usize, y: &[f64], look: &LineSpans) -> f64 {
        self.margin_of(i, y, self.ends_on(t, i, y, look))
    }

    fn margin_of(&self, i: usize, y: &[f64], ends: Ends) -> f64 {
        let elastic = y[self.layout.tension(i)];
        match ends {
            Ends::Line(e) => e.taut_margin(elastic, self.machine.web.D),
            Ends::Rolls { v_up, v_down } => {
                let d = self.machine.web.D;
                let damped = elastic + (v_down - v_up) * d / self.machine.spans[i].L;
                elastic.min(damped)
            }
        }
    }

    /// Transport speed of span `i`: `(V_i + V_{i+1})/2`, or `v_ref` under
    /// prescribed transport.
    pub fn span_speed(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        speed_of(self.ends(t, i, y))
    }

    /// [`Model::span_speed`] with the look at the line at the same (t, y).
    pub fn span_speed_on(&self, t: f64, i: usize, y: &[f64], look: &LineSpans) -> f64 {
        speed_of(self.ends_on(t, i, y, look))
    }

    /// `v* = |v|/max(c, 1e-9 m/s)` of span `i` at (t, y).
    pub fn v_star(&self, t: f64, i: usize, y: &[f64]) -> f64 {
        self.v_star_of(i, y, self.ends(t, i, y))
    }

    fn v_star_of(&self, i: usize, y: &[f64], ends: Ends) -> f64 {
        match ends {
            Ends::Line(e) => e.v_star(y[self.layout.tension(i)], &self.machine.web),
            Ends::Rolls { v_up, v_down } => {
                let tension = self.tension_between(i, y, v_up, v_down);
                let c = (tension / self.machine.web.mass_per_length()).sqrt();
                energy::v_star(0.5 * (v_up + v_down), c)
            }
        }
    }

    /// Span `i`'s taut margin and `v*` at (t, y) together, its ends formed
    /// once: the values of [`Model::taut_margin`] and [`Model::v_star`],
    /// bit for bit. What Co-Simulation checks after every step.
    pub fn span_condition(&self, t: f64, i: usize, y: &[f64]) -> SpanCondition {
        self.condition_of(i, y, self.ends(t, i, y))
    }

    /// [`Model::span_condition`] with the line's spans from
    /// [`Model::look_at_line`] at the same (t, y).
    pub fn span_condition_on(
        &self,
        t: f64,
        i: usize,
        y: &[f64],
        look: &LineSpans,
    ) -> SpanCondition {
        self.condition_of(i, y, self.ends_on(t, i, y, look))
    }

    fn condition_of(&self, i: usize, y: &[f64], ends: Ends) -> SpanCondition {
        SpanCondition {
            taut_margin: self.margin_of(i, y, ends),
            v_star: self.v_star_of(i, y, ends),
        }
    }
}

/// [`Model::span_speed`] of span ends.
fn speed_of(ends: Ends) -> f64 {
    match ends {
        Ends::Line(e) => 0.5 * (e.v_up + e.v_down),
        Ends::Rolls { v_up, v_down } => 0.5 * (v_up + v_down),
    }
}

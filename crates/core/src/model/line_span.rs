//! A span's ends on a line with geometry as `f64` functions of (t, y):
//! what the slack and `v*` checks after each step and Model Exchange's
//! indicators read ([`Model::taut_margin`] and its kin), with the same
//! expressions as the evaluation (`line_rhs.rs`).

use super::line::LineData;
use super::{energy, roll, tension, Buffers, Model};
use crate::geometry;

/// One span's ends on a line with geometry ([`Model::line_span`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct LineSpan {
    pub(super) v_up: f64,
    pub(super) v_down: f64,
    inverse_length: f64,
    length_rate: f64,
    /// The span's direction of travel.
    pub(super) direction: geometry::Vec2<f64>,
    broken: bool,
}

impl LineSpan {
    /// LINES.md §1: Kelvin-Voigt on the strain rate with moving ends; a
    /// broken span carries nothing (§5).
    pub(super) fn tension(&self, elastic: f64, damping: f64) -> f64 {
        if self.broken {
            return 0.0;
        }
        tension::transmitted_stretching(elastic, damping, self.stretching(), self.inverse_length)
    }

    /// As [`line::PathState::stretching_speed`] forms it.
    fn stretching(&self) -> f64 {
        self.v_down - self.v_up + self.length_rate
    }

    /// [`Model::taut_margin`]'s expression with moving ends (0 once broken:
    /// a broken span is slack for good).
    pub(super) fn taut_margin(&self, elastic: f64, damping: f64) -> f64 {
        if self.broken {
            return 0.0;
        }
        let damped = elastic + self.stretching() * damping * self.inverse_length;
        elastic.min(damped)
    }

    pub(super) fn v_star(&self, elastic: f64, web: &crate::machine::Web) -> f64 {
        let c = (self.tension(elastic, web.D) / web.mass_per_length()).sqrt();
        energy::v_star(0.5 * (self.v_up + self.v_down), c)
    }
}

/// Every span's ends at one (t, y) ([`Model::look_at_line`]): what the
/// checks after a step read, formed in one pass over the rolls. Empty
/// without geometry.
#[derive(Debug, Clone, Default)]
pub struct LineSpans {
    spans: Vec<LineSpan>,
    /// The evaluation at the same (t, y) on a machine with traction or
    /// braked rolls: each of their indicators, and every span's ends while
    /// a roll slips, read it (each formed its own before: pull_roll's two
    /// traction rolls cost two evaluations after every step, and a slip
    /// one more per span).
    evaluation: Option<Buffers<f64>>,
}

impl LineSpans {
    /// Span `i`'s ends, `None` without geometry.
    pub(super) fn get(&self, i: usize) -> Option<LineSpan> {
        self.spans.get(i).copied()
    }

    /// The evaluation at the spans' (t, y), where the machine has traction
    /// or braked rolls.
    pub(super) fn evaluation(&self) -> Option<&Buffers<f64>> {
        self.evaluation.as_ref()
    }
}

/// A roll's circle, motion and surface speed at (t, y).
type LineRoll = (
    geometry::RollCircle<f64>,
    geometry::rates::RollMotion<f64>,
    f64,
);

impl Model {
    /// Span `i`'s ends on a line with geometry (LINES.md §1): the web's
    /// speeds relative to its moving tangent points, its length and the
    /// length's rate, at (t, y). `None` without geometry.
    pub(super) fn line_span(&self, t: f64, i: usize, y: &[f64]) -> Option<LineSpan> {
        let line = self.line.as_ref()?;
        let mut a = self.line_roll(line, t, i, y);
        let mut b = self.line_roll(line, t, i + 1, y);
        if self.any_slip() {
            // Over a slipping roll the web moves at its own speed (LINES.md §3).
            let sc = self.evaluated(t, y);
            (a.2, b.2) = (sc.rolls[i].vw, sc.rolls[i + 1].vw);
        }
        Some(self.span_between(line, i, &a, &b))
    }

    /// Every span's [`Model::line_span`] at (t, y) into `out`, each roll's
    /// circle and motion formed once rather than once per adjacent span
    /// (the same values, bit for bit): the checks after every step read
    /// each span's ends twice (its condition, its break).
    pub fn look_at_line(&self, t: f64, y: &[f64], out: &mut LineSpans) {
        out.spans.clear();
        let switches_read_it = self.traction.is_some() || !self.modes.brake.is_empty();
        out.evaluation = switches_read_it.then(|| self.evaluated(t, y));
        let Some(line) = self.line.as_ref() else {
            return;
        };
        // Over a slipping roll the web moves at its own speed (LINES.md §3):
        // one evaluation gives every roll's.
        let web_speeds = if self.any_slip() {
            out.evaluation.as_ref()
        } else {
            None
        };
        let roll = |k: usize| {
            let mut r = self.line_roll(line, t, k, y);
            if let Some(sc) = web_speeds {
                r.2 = sc.rolls[k].vw;
            }
            r
        };
        let mut upstream = roll(0);
        for i in 0..self.machine.spans.len() {
            let downstream = roll(i + 1);
            out.spans
                .push(self.span_between(line, i, &upstream, &downstream));
            upstream = downstream;
        }
    }

    fn line_roll(&self, line: &LineData, t: f64, k: usize, y: &[f64]) -> LineRoll {
        let h = self.machine.web.h;
        let roll = &self.machine.rolls[k];
        let r = roll::radius(roll, h, y[self.layout.theta(k)]);
        let v = self.surface_speed(t, k, y);
        let omega = if self.machine.parameters.r2r_coupled {
            y[self.layout.omega(k)]
        } else {
            v / r
        };
        let (q, q_rate, rate) = match line.dancer_of[k] {
            Some(d) => {
                let at = self.layout.dancers[d];
                let (q, q_rate) = (y[at], y[at + 1]);
                (q, q_rate, line.dancers[d].guide.centre_rate(q))
            }
            None => (0.0, 0.0, geometry::Vec2::cst(0.0, 0.0)),
        };
        let circle = line.circle(k, r, q);
        let motion = geometry::rates::RollMotion {
            velocity: rate.scale(q_rate),
            radius_rate: roll::radius_rate(roll, h, omega),
        };
        (circle, motion, v)
    }

    fn span_between(&self, line: &LineData, i: usize, a: &LineRoll, b: &LineRoll) -> LineSpan {
        let ((a, ma, va), (b, mb, vb)) = (a, b);
        let span = geometry::tangent(a, b).unwrap_or(line.reference[i]);
        let rates = geometry::rates::span_rates(&span, a, b, ma, mb);
        LineSpan {
            v_up: geometry::rates::relative_end_speed(*va, a, rates.angle_rate),
            v_down: geometry::rates::relative_end_speed(*vb, b, rates.angle_rate),
            inverse_length: span.inverse_length,
            length_rate: rates.length_rate,
            direction: span.direction,
            broken: self.modes.broken[i],
        }
    }
}

//! A span's ends on a line with geometry as `f64` functions of (t, y):
//! what the slack and `v*` checks after each step and Model Exchange's
//! indicators read ([`Model::taut_margin`] and its kin), with the same
//! expressions as the evaluation (`line_rhs.rs`).

use super::{energy, roll, tension, Model};
use crate::geometry;

/// One span's ends on a line with geometry ([`Model::line_span`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct LineSpan {
    pub(super) v_up: f64,
    pub(super) v_down: f64,
    length: f64,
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
        tension::transmitted_stretching(elastic, damping, self.stretching(), self.length)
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
        let damped = elastic + self.stretching() * damping / self.length;
        elastic.min(damped)
    }

    pub(super) fn v_star(&self, elastic: f64, web: &crate::machine::Web) -> f64 {
        let c = (self.tension(elastic, web.D) / web.mass_per_length()).sqrt();
        energy::v_star(0.5 * (self.v_up + self.v_down), c)
    }
}

impl Model {
    /// Span `i`'s ends on a line with geometry (LINES.md §1): the web's
    /// speeds relative to its moving tangent points, its length and the
    /// length's rate, at (t, y). `None` without geometry.
    pub(super) fn line_span(&self, t: f64, i: usize, y: &[f64]) -> Option<LineSpan> {
        let line = self.line.as_ref()?;
        let h = self.machine.web.h;
        let roll_at = |k: usize| {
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
        };
        let (a, ma, mut va) = roll_at(i);
        let (b, mb, mut vb) = roll_at(i + 1);
        if self.any_slip() {
            // Over a slipping roll the web moves at its own speed (LINES.md §3).
            let sc = self.evaluated(t, y);
            (va, vb) = (sc.rolls[i].vw, sc.rolls[i + 1].vw);
        }
        let span = geometry::tangent_span(&a, &b, i).unwrap_or(line.reference[i]);
        let rates = geometry::rates::span_rates(&span, &a, &b, &ma, &mb);
        Some(LineSpan {
            v_up: geometry::rates::relative_end_speed(va, &a, rates.angle_rate),
            v_down: geometry::rates::relative_end_speed(vb, &b, rates.angle_rate),
            length: span.length,
            length_rate: rates.length_rate,
            direction: span.direction,
            broken: self.modes.broken[i],
        })
    }
}

//! The switches Co-Simulation locates inside a step: a span going slack or
//! recovering (MODEL.md §3), and the real line's switches (LINES.md §2,
//! §5: a dancer reaching or leaving a stop, a span breaking), each the
//! sign of a function of (t, y) recorded after every step. The step is
//! ended at the first switch and the integrator restarted there, as Model
//! Exchange stops at its event indicators (`crate::exchange::events`).

use super::{Notice, NoticeKind, SimError, Simulation};
use crate::model::{LineEvent, LineSwitch, Model};
use crate::solver::Integrator;

/// The side of a line indicator: `>= 0` counts as positive, so that a
/// dancer released exactly at its stop (`min(q - q_min, q_max - q) = 0`)
/// or stopped dead and pulled off at once is on the free side it is
/// moving into, and is not found switching again as it leaves.
pub(super) fn line_side(z: f64) -> bool {
    z >= 0.0
}

/// The notices of the line's events: a break is a warning (an episode
/// that never ends, so logged once), a dancer's stop and release are news.
pub(crate) fn line_notices(model: &Model, events: &[LineEvent]) -> Vec<Notice> {
    let roll_of = |dancer: usize| model.line().map_or(0, |l| l.dancers[dancer].roll);
    events
        .iter()
        .map(|e| match *e {
            LineEvent::Stopped { dancer, stop } => {
                let roll = roll_of(dancer);
                Notice {
                    // A dancer is never a winder: span `roll - 1` arrives at it.
                    span: roll.saturating_sub(1),
                    kind: NoticeKind::AtStop { roll, stop },
                }
            }
            LineEvent::Released { dancer } => {
                let roll = roll_of(dancer);
                Notice {
                    span: roll.saturating_sub(1),
                    kind: NoticeKind::OffStop { roll },
                }
            }
            LineEvent::Broke { span } => Notice {
                span,
                kind: NoticeKind::Break,
            },
            // The span arriving at the roll (a traction roll is never a winder).
            LineEvent::Slipped { roll, slip } => Notice {
                span: roll.saturating_sub(1),
                kind: NoticeKind::Slip { roll, slip },
            },
            LineEvent::Gripped { roll } => Notice {
                span: roll.saturating_sub(1),
                kind: NoticeKind::Grip { roll },
            },
            // A braked roll is an idler: span `roll - 1` arrives at it.
            LineEvent::Held { roll } => Notice {
                span: roll.saturating_sub(1),
                kind: NoticeKind::Held { roll },
            },
            LineEvent::BrokeAway { roll, turning } => Notice {
                span: roll.saturating_sub(1),
                kind: NoticeKind::BreakAway { roll, turning },
            },
        })
        .collect()
}

impl Simulation {
    /// Each line switch's side at the current (t, y) into `self.line_sides`
    /// (nothing without a line).
    pub(super) fn record_line_sides(&mut self) {
        for (side, &which) in self.line_sides.iter_mut().zip(&self.line_switches) {
            *side = line_side(self.model.line_indicator(self.t, which, &self.y));
        }
    }

    /// Some line switch's side at (t, y) differs from the recorded one.
    pub(super) fn line_switched(&self, t: f64, y: &[f64]) -> bool {
        self.line_switches
            .iter()
            .zip(&self.line_sides)
            .any(|(&which, &was)| line_side(self.model.line_indicator(t, which, y)) != was)
    }

    /// [`Simulation::line_switched`] at the current (t, y), with the line's
    /// spans [`Simulation::look_at_spans`] formed there.
    pub(super) fn line_switched_on_look(&self) -> bool {
        self.line_switches
            .iter()
            .zip(&self.line_sides)
            .any(|(&which, &was)| {
                let value = self
                    .model
                    .line_indicator_on(self.t, which, &self.y, &self.line_spans);
                line_side(value) != was
            })
    }

    /// Some span's slack state at (t, y) differs from the one at the start
    /// of the step (`self.slack`, set by [`Simulation::update_episodes`]),
    /// or some line switch's side does. A few flops a span (and a dancer):
    /// the check after every step costs no evaluation.
    pub(super) fn switched(&self, t: f64, y: &[f64]) -> bool {
        self.slack
            .iter()
            .enumerate()
            .any(|(i, &was)| (self.model.taut_margin(t, i, y) <= 0.0) != was)
            || self.line_switched(t, y)
    }

    /// After a step that ended on a switch: what the line's switches do
    /// there (`Model::apply_line_switches`: a dancer clamped at or freed
    /// from its stop, a span broken), the integrator restarted when the
    /// state or the modes changed, the new sides recorded; the notices.
    pub(super) fn apply_line_switches(&mut self) -> Vec<Notice> {
        if self.line_switches.is_empty() || !self.line_switched(self.t, &self.y) {
            return Vec::new();
        }
        let events = self.model.apply_line_switches(self.t, &mut self.y);
        if !events.is_empty() {
            self.outputs_current = false;
            self.solver.restart();
        }
        self.record_line_sides();
        line_notices(&self.model, &events)
    }

    /// Ends the last step (from `t_old` to `t_new`, a switch happened in
    /// it) at the switch, and restarts the integrator there.
    ///
    /// A step that straddles the switch saw the other side in its stages:
    /// the string's derivatives drop to 0 when the span goes slack
    /// (MODEL.md §4), so a stage beyond the switch takes its share of the
    /// increment away (an RK4 step whose last stage was slack held the
    /// displacements 1/6 of the step's increment short: measured, 2.7e-5
    /// of their magnitude at rtol 1e-12). So: locate the switch on the
    /// continuous extension, take the step again to just before it, and if
    /// that shorter step still crossed (its stages are nearer the switch,
    /// so its extension is better), locate again inside it; then one step
    /// of at most the bisection's 1e-12 s across the switch.
    pub(super) fn land_on_switch(
        &mut self,
        t_old: f64,
        mut t_new: f64,
        t_target: f64,
    ) -> Result<(), SimError> {
        // Each pass halves at least the bracket; 60 passes reach round-off.
        for _ in 0..60 {
            let (lo, hi) = self.locate_switch(t_old, t_new)?;
            if lo <= t_old {
                // The switch is within the bisection's width of the step's
                // start: take the step to just past it.
                self.solver
                    .retake(&mut self.model, hi, &mut self.t, &mut self.y)?;
                break;
            }
            self.solver
                .retake(&mut self.model, lo, &mut self.t, &mut self.y)?;
            if self.switched(self.t, &self.y) {
                t_new = lo;
                continue;
            }
            // Just before the switch, on this side: the short step across.
            self.solver.set_stop_time(hi);
            let mut stepped = true;
            while stepped && self.t < hi {
                stepped = self
                    .solver
                    .step(&mut self.model, &mut self.t, &mut self.y)
                    .is_ok();
            }
            self.solver.set_stop_time(t_target);
            // A failed step changed nothing: the run's own next step meets
            // the failure and ends the run as usual.
            if !stepped || !self.switched(self.t, &self.y) {
                // The switch lies beyond the extension's estimate: the
                // next step finds it again.
                return Ok(());
            }
            break;
        }
        self.outputs_current = false;
        self.solver.restart();
        Ok(())
    }

    /// The first switch inside the last step, by bisection on the
    /// continuous extension to 1e-12 s (relative beyond 1 s), as
    /// [`Simulation::locate_end_of_web`]: the bracket `(lo, hi)`, the
    /// switch not yet seen at `lo`, seen at `hi`.
    fn locate_switch(&mut self, t_old: f64, t_new: f64) -> Result<(f64, f64), SimError> {
        let (mut lo, mut hi) = (t_old, t_new);
        while hi - lo > 1e-12 * hi.abs().max(1.0) {
            let mid = 0.5 * (lo + hi);
            self.solver.interpolate(mid, &mut self.y_probe)?;
            if self.switched(mid, &self.y_probe) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok((lo, hi))
    }
}

/// The line switches of a fresh model, and their sides at (t, y).
pub(super) fn line_switches_at(model: &Model, t: f64, y: &[f64]) -> (Vec<LineSwitch>, Vec<bool>) {
    let switches = model.line_switches();
    let sides = switches
        .iter()
        .map(|&w| line_side(model.line_indicator(t, w, y)))
        .collect();
    (switches, sides)
}

//! The real line's switches (LINES.md §2, §5): a dancer reaching or
//! leaving an end stop, a span breaking. Each is a function of (t, y)
//! whose sign changes where the switch does, the one source of Model
//! Exchange's indicators (`exchange::events`) and of the switches
//! Co-Simulation locates (`simulation`), as the taut margin is for slack;
//! [`Model::apply_line_switches`] is what happens there.

use super::line::LineData;
use super::line_span::{LineSpan, LineSpans};
use super::{ramp, Buffers, Model};
use crate::geometry::dancer::{generalised_force, web_force};
use crate::geometry::Vec2;

/// One switch of the line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineSwitch {
    /// Dancer `dancer` (index in web order): while free,
    /// `min(q - q_min, q_max - q)` (within `AT_STOP` of a stroke of a stop,
    /// the rate or else the net force away from it); held, the net generalised
    /// force pushing it into the stop (`-Q` at `q_min`, `Q` at `q_max`).
    Stop { dancer: usize },
    /// Span `span` while intact: `sigma_break*A - T` (LINES.md §5); once
    /// broken a negative constant.
    Break { span: usize },
    /// Traction roll `traction` (index in web order among the rolls with
    /// `mu`, LINES.md §3): sticking, `F_max(mu) - |T_down - T_up|`;
    /// slipping, `sgn(V_web - R*Omega)*(V_web - R*Omega)` in its mode's sign.
    Slip { traction: usize },
    /// Braked roll `brake` (index in web order among the rolls with
    /// `C_static`, MODEL.md §2): held, `C_static - |torque|`; turning,
    /// `Omega` in its mode's sense.
    Brake { brake: usize },
}

/// What [`Model::apply_line_switches`] changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineEvent {
    /// The dancer reached a stop (-1 `q_min`, +1 `q_max`) and stays there.
    Stopped { dancer: usize, stop: i8 },
    /// The net force pulls the dancer off its stop: free again.
    Released { dancer: usize },
    /// The span broke: it carries no tension from now on.
    Broke { span: usize },
    /// The web started to slip on roll `roll` (machine index): `slip` +1
    /// the roll faster than the web, -1 slower.
    Slipped { roll: usize, slip: i8 },
    /// The web gripped roll `roll` again.
    Gripped { roll: usize },
    /// Braked roll `roll` (machine index) came to rest and is held.
    Held { roll: usize },
    /// Braked roll `roll` broke away: `turning` +1 forward, -1 backward.
    BrokeAway { roll: usize, turning: i8 },
}

/// A dancer within this fraction of its stroke beyond a stop is at it:
/// an importer's event location lands within its tolerance of the
/// crossing, on either side.
const AT_STOP: f64 = 1e-9;

impl Model {
    /// Every switch of the machine: each dancer's, then each span's break
    /// when the web can break, then each traction roll's slip, then each
    /// braked roll's stiction (empty for a machine without them).
    pub fn line_switches(&self) -> Vec<LineSwitch> {
        let slips = self.modes.slip.len();
        let brakes = (0..self.modes.brake.len()).map(|brake| LineSwitch::Brake { brake });
        let slips = (0..slips)
            .map(|traction| LineSwitch::Slip { traction })
            .chain(brakes);
        let Some(line) = &self.line else {
            return slips.collect();
        };
        let stops = (0..line.dancers.len()).map(|dancer| LineSwitch::Stop { dancer });
        let breaks = line
            .breaking_tension
            .map(|_| self.machine.spans.len())
            .unwrap_or(0);
        stops
            .chain((0..breaks).map(|span| LineSwitch::Break { span }))
            .chain(slips)
            .collect()
    }

    /// The value of `which` at (t, y): its sign changes where it switches.
    pub fn line_indicator(&self, t: f64, which: LineSwitch, y: &[f64]) -> f64 {
        self.indicator_with(t, which, y, |i| self.line_span(t, i, y), None)
    }

    /// [`Model::line_indicator`] with the spans from [`Model::look_at_line`]
    /// at the same (t, y): the same value, bit for bit.
    pub fn line_indicator_on(&self, t: f64, which: LineSwitch, y: &[f64], ends: &LineSpans) -> f64 {
        self.indicator_with(t, which, y, |i| ends.get(i), ends.evaluation())
    }

    /// `evaluation`: the one at (t, y), if at hand (the traction and brake
    /// switches read one).
    fn indicator_with(
        &self,
        t: f64,
        which: LineSwitch,
        y: &[f64],
        span: impl Fn(usize) -> Option<LineSpan>,
        evaluation: Option<&Buffers<f64>>,
    ) -> f64 {
        if let LineSwitch::Slip { traction } = which {
            return self.traction_indicator(t, traction, y, evaluation);
        }
        if let LineSwitch::Brake { brake } = which {
            return self.brake_indicator(t, brake, y, evaluation);
        }
        let Some(line) = &self.line else {
            return 1.0;
        };
        match which {
            LineSwitch::Stop { dancer } => {
                let d = &line.dancers[dancer];
                let q = y[self.layout.dancers[dancer]];
                match self.modes.stops[dancer] {
                    0 => {
                        let distance = (q - d.q_min).min(d.q_max - q);
                        let near = AT_STOP * (d.q_max - d.q_min);
                        if distance > near {
                            return distance;
                        }
                        // Within `near` of a stop (where `apply_line_switches`
                        // takes the dancer as at it) the motion gives the
                        // side: pressing in < 0, leaving > 0. A distance
                        // alone would sit at 0 after a stop and release at
                        // once, and a dancer arriving slowly would cross 0
                        // by less than the last bit of `q` in the 1e-12 s
                        // step across the switch (found looping in CS).
                        let into = if d.q_max - q <= q - d.q_min {
                            1.0
                        } else {
                            -1.0
                        };
                        let rate = y[self.layout.dancers[dancer] + 1] * into;
                        if rate != 0.0 {
                            -rate
                        } else {
                            -into * self.net_force_with(line, t, dancer, y, &span)
                        }
                    }
                    -1 => -self.net_force_with(line, t, dancer, y, &span),
                    _ => self.net_force_with(line, t, dancer, y, &span),
                }
            }
            LineSwitch::Break { span: i } => {
                let limit = line.breaking_tension.unwrap_or(f64::INFINITY);
                if self.modes.broken[i] {
                    -limit
                } else {
                    limit - self.tension_of(i, y, self.ends_with(t, i, y, span(i), evaluation))
                }
            }
            LineSwitch::Slip { .. } | LineSwitch::Brake { .. } => 1.0,
        }
    }

    /// The net generalised force on dancer `d` off its stops at (t, y):
    /// the right-hand side of its equation (LINES.md §2), `M_q*q''` if free.
    fn dancer_net_force(&self, line: &LineData, t: f64, d: usize, y: &[f64]) -> f64 {
        self.net_force_with(line, t, d, y, &|i| self.line_span(t, i, y))
    }

    fn net_force_with(
        &self,
        line: &LineData,
        t: f64,
        d: usize,
        y: &[f64],
        span: &impl Fn(usize) -> Option<LineSpan>,
    ) -> f64 {
        let data = &line.dancers[d];
        let k = data.roll;
        let at = self.layout.dancers[d];
        let (q, q_rate) = (y[at], y[at + 1]);
        // A dancer is never a winder: spans k-1 and k exist (validation).
        let side = |i: usize| {
            span(i)
                .map(|s| {
                    (
                        s.tension(y[self.layout.tension(i)], self.machine.web.D),
                        s.direction,
                    )
                })
                .unwrap_or((0.0, Vec2::cst(0.0, 0.0)))
        };
        let (t_in, d_in) = side(k - 1);
        let (t_out, d_out) = side(k);
        let rate = data.guide.centre_rate(q);
        let i = &self.inputs;
        let (q_in, _) = ramp(&i.value.load, &i.rate.load, k, t - i.t0);
        let web = generalised_force(web_force(t_in, d_in, t_out, d_out), rate);
        data.dynamics.net_force(q, q_rate, web, q_in, rate)
    }

    /// At a switch: clamps a dancer that has reached a stop there (`q` at
    /// the stop, `q' = 0`: a plastic stop) while the net force pushes it in,
    /// frees one the net force pulls off, breaks a span whose tension has
    /// reached `sigma_break*A` (its `T~ := 0`). Changes `y` and the modes;
    /// the integrator must restart after any event.
    pub fn apply_line_switches(&mut self, t: f64, y: &mut [f64]) -> Vec<LineEvent> {
        let mut events = Vec::new();
        for (roll, slip) in self.apply_traction_switches(t, y) {
            events.push(if slip == 0 {
                LineEvent::Gripped { roll }
            } else {
                LineEvent::Slipped { roll, slip }
            });
        }
        events.extend(self.apply_brake_switches(t, y));
        // A copy, not `take`: the tensions and net forces read below go
        // through `self.line` (`line_span`), and without it would be those
        // of a line without geometry. Only at a switch, so the copy is cheap.
        let Some(line) = self.line.clone() else {
            return events;
        };
        if let Some(limit) = line.breaking_tension {
            for span in 0..self.machine.spans.len() {
                if !self.modes.broken[span] && self.span_tension(t, span, y) >= limit {
                    self.modes.broken[span] = true;
                    y[self.layout.tension(span)] = 0.0;
                    events.push(LineEvent::Broke { span });
                }
            }
        }
        for (dancer, d) in line.dancers.iter().enumerate() {
            let at = self.layout.dancers[dancer];
            let near = AT_STOP * (d.q_max - d.q_min);
            if self.modes.stops[dancer] == 0 {
                let (q, q_rate) = (y[at], y[at + 1]);
                let stop = if q <= d.q_min + near && q_rate <= 0.0 {
                    -1
                } else if q >= d.q_max - near && q_rate >= 0.0 {
                    1
                } else {
                    continue;
                };
                // At rest there (released at once before, say), it stops
                // again only if the net force presses it in: as the
                // indicator says, so that nothing happens where it does not
                // change sign.
                if q_rate == 0.0
                    && self.dancer_net_force(&line, t, dancer, y) * f64::from(stop) <= 0.0
                {
                    continue;
                }
                y[at] = if stop < 0 { d.q_min } else { d.q_max };
                y[at + 1] = 0.0;
                // Held only while the net force pushes into the stop.
                let net = self.dancer_net_force(&line, t, dancer, y);
                events.push(LineEvent::Stopped { dancer, stop });
                if net * f64::from(stop) > 0.0 {
                    self.modes.stops[dancer] = stop;
                } else {
                    // Stopped dead, and pulled off at once: free, at rest.
                    events.push(LineEvent::Released { dancer });
                }
            } else {
                let stop = self.modes.stops[dancer];
                let net = self.dancer_net_force(&line, t, dancer, y);
                if net * f64::from(stop) < 0.0 {
                    self.modes.stops[dancer] = 0;
                    events.push(LineEvent::Released { dancer });
                }
            }
        }
        events
    }
}

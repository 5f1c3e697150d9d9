//! Event indicators of Model Exchange: the switches of MODEL.md as
//! functions of (t, x) whose sign changes exactly where the switch does.
//!
//! Which switches are events, and why:
//! - a span going slack or recovering (§3): the transmitted tension
//!   `T = max(T~ + D*dV/L, 0)` for `T~ > 0`, else 0, jumps (at `T~ = 0`
//!   with `dV > 0`) or kinks, and the string freezes (§4). Indicator
//!   `min(T~, T~ + D*dV/L)`: the span is slack exactly when it is `<= 0`,
//!   evaluated with the same floating-point expression as the model.
//! - supercritical entry and exit, `v* = 1` (§4): not a change of the
//!   equations, but an episode logged once as in Co-Simulation.
//!   Indicator `max(c, 1e-9 m/s) - |v|`, `<= 0` exactly when `v* >= 1`.
//! - a winder reaching its core radius (§8): the run ends. Indicator
//!   `R - (Rc - CORE_RADIUS_MARGIN)` per winder, the model's `end_of_web`.
//! - a dancer reaching or leaving an end stop (LINES.md §2): the dancer is
//!   clamped there (`q` at the stop, `q' = 0`, a plastic stop) and held
//!   while the net force pushes into the stop. Indicator `<dancer>.stop`:
//!   free, the distance to the nearer stop; held, the net force into the
//!   stop (`Model::line_indicator`).
//! - a span breaking (LINES.md §5), only where `web.sigma_break` is given:
//!   indicator `span[i].intact`, `sigma_break*A - T` while intact, a
//!   negative constant once broken (never undone).
//! - the web starting to slip on a roll with `mu`, or gripping it again
//!   (LINES.md §3): indicator `<roll>.grip`, sticking the margin
//!   `F_max(mu) - |T_down - T_up|`, slipping the web's speed less the
//!   roll's in the slip's sense. The equations change (the web's speed
//!   over the roll, and with `web.D = 0, mu_k < mu` the tensions jump).
//!
//! At the last two the continuous states change (the dancer's `q`, `q'`;
//! the broken span's `T~ := 0`): `Exchange::update_discrete_states` says
//! so, and the importer takes them again.
//!
//! - a braked idler (`C_static`, MODEL.md §2) coming to rest and held, or
//!   breaking away: indicator `<roll>.brake`, held the margin
//!   `C_static - |torque|`, turning `Omega` in the turning sense. The
//!   equations change (`Omega' = 0` held, `-C*sign` turning), and at a hold
//!   `Omega := 0`.
//!
//! Not events: the friction sign of a roll without `C_static` is
//! regularised (§2, smooth); the upwind
//! switch of the transport terms (§3, at `V_k = 0`) and the `max(.., 0)` of
//! boundary control (§4) are continuous, so an integrator passes them
//! without restarting, and a roll at rest (the default `v0 = 0`) would sit
//! on such an indicator's zero for the whole start-up.

use crate::machine::row::parameter;
use crate::machine::{Causality, Row, Variability, CORE_RADIUS_MARGIN};
use crate::model::energy::MIN_WAVE_SPEED;
use crate::model::Owner;
use crate::model::{roll, LineSpans, LineSwitch, Model};

/// The kinds of indicator, in the order of [`indicators`]: the access of
/// their rows ([`INDICATORS`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IndicatorKind {
    /// One per span: `span[i].taut`.
    Taut,
    /// One per span: `span[i].subcritical`.
    Subcritical,
    /// One per winder with a core: `<roll>.web_left`.
    WebLeft,
    /// One per dancer: `<roll>.stop`.
    Stop,
    /// One per span where the web can break: `span[i].intact`.
    Break,
    /// One per roll with traction: `<roll>.grip`.
    Slip,
    /// One per roll with a breakaway torque: `<roll>.brake`.
    Brake,
}

const fn indicator(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    kind: IndicatorKind,
) -> Row<IndicatorKind> {
    Row {
        causality: Causality::Local,
        variability: Variability::Continuous,
        description,
        ..parameter(name, unit, kind)
    }
}

/// The event indicators' rows (the same row type as every variable's,
/// `crate::machine::row`): FMI 2.0 declares only their number; a face
/// that declares them as variables names them `span[i].taut`, ...
pub static INDICATORS: [Row<IndicatorKind>; 7] = [
    indicator(
        "taut",
        "N",
        "tension margin min(T~, T~ + D*dV/L): the span is slack where it is <= 0",
        IndicatorKind::Taut,
    ),
    indicator(
        "subcritical",
        "m/s",
        "max(c, 1e-9 m/s) - |v|: the span is supercritical (v* >= 1) where it is <= 0",
        IndicatorKind::Subcritical,
    ),
    indicator(
        "web_left",
        "m",
        "R - (Rc - margin): the winder has reached its core radius where it is <= 0",
        IndicatorKind::WebLeft,
    ),
    // Its unit is the free dancer's (m or rad); held at a stop the value
    // is the net force (N or N m) whose sign alone matters.
    indicator(
        "stop",
        "",
        "free: the distance to the nearer end stop (q - q_min, q_max - q); at a stop: the net force into it; the dancer reaches or leaves its stop where it is <= 0",
        IndicatorKind::Stop,
    ),
    indicator(
        "intact",
        "N",
        "sigma_break*A - T while intact, negative once broken: the span breaks where it is <= 0",
        IndicatorKind::Break,
    ),
    // Sticking a force (N), slipping a speed (m/s): the sign alone matters.
    indicator(
        "grip",
        "",
        "sticking: F_max(mu) - |T_down - T_up|; slipping: the web's speed less the roll's, in the slip's sense; the web starts to slip or grips again where it is <= 0",
        IndicatorKind::Slip,
    ),
    // Held a torque (N m), turning a speed (rad/s): the sign alone matters.
    indicator(
        "brake",
        "",
        "held: C_static - |R*(T_down - T_up) - b_v*Omega|; turning: Omega in the turning sense; the braked roll is held or breaks away where it is <= 0",
        IndicatorKind::Brake,
    ),
];

/// What one indicator watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Indicator {
    /// Span (0-based) carries tension while positive.
    Taut { span: usize },
    /// Span (0-based) is subcritical (`v* < 1`) while positive.
    Subcritical { span: usize },
    /// Winder (0-based roll index) has web left while positive.
    WebLeft { roll: usize },
    /// The dancer on roll `roll` (0-based; `dancer` in web order) is free
    /// inside its stroke, or held at its stop, while positive.
    Stop { dancer: usize, roll: usize },
    /// Span (0-based) is intact while positive.
    Break { span: usize },
    /// The web keeps its mode (stick or slip) on roll `roll` (0-based;
    /// `traction` among the rolls with `mu`) while positive.
    Slip { traction: usize, roll: usize },
    /// Braked roll `roll` (0-based; `brake` among the rolls with
    /// `C_static`) keeps its mode (held or turning) while positive.
    Brake { brake: usize, roll: usize },
}

impl Indicator {
    /// Its row.
    pub fn row(&self) -> &'static Row<IndicatorKind> {
        let kind = match self {
            Indicator::Taut { .. } => IndicatorKind::Taut,
            Indicator::Subcritical { .. } => IndicatorKind::Subcritical,
            Indicator::WebLeft { .. } => IndicatorKind::WebLeft,
            Indicator::Stop { .. } => IndicatorKind::Stop,
            Indicator::Break { .. } => IndicatorKind::Break,
            Indicator::Slip { .. } => IndicatorKind::Slip,
            Indicator::Brake { .. } => IndicatorKind::Brake,
        };
        // Every kind has its row (`indicators_follow_their_rows`).
        INDICATORS
            .iter()
            .find(|r| r.access == kind)
            .unwrap_or(&INDICATORS[0])
    }

    /// Its name in `model`'s machine: `span[1].taut`, `unwinder.web_left`.
    pub fn name(&self, model: &Model) -> String {
        let name = self.row().name;
        match *self {
            Indicator::Taut { span }
            | Indicator::Subcritical { span }
            | Indicator::Break { span } => Owner::Span.variable_name(model.machine(), span, name),
            Indicator::WebLeft { roll }
            | Indicator::Stop { roll, .. }
            | Indicator::Slip { roll, .. }
            | Indicator::Brake { roll, .. } => {
                Owner::Roll.variable_name(model.machine(), roll, name)
            }
        }
    }

    /// A short description for logs and the FMU documentation.
    pub fn describe(&self, model: &Model) -> String {
        format!("{}: {}", self.name(model), self.row().description)
    }
}

/// The indicators of one machine, in the order of their rows: every span's
/// `Taut`, then every span's `Subcritical`, then every winder's `WebLeft`,
/// then every dancer's `Stop`, then every span's `Break` where the web can
/// break (the model's own list of line switches, `Model::line_switches`).
pub fn indicators(model: &Model) -> Vec<Indicator> {
    let machine = model.machine();
    let spans = machine.spans.len();
    let switches = model.line_switches();
    let mut list = Vec::new();
    for row in &INDICATORS {
        match row.access {
            IndicatorKind::Taut => list.extend((0..spans).map(|span| Indicator::Taut { span })),
            IndicatorKind::Subcritical => {
                list.extend((0..spans).map(|span| Indicator::Subcritical { span }))
            }
            IndicatorKind::WebLeft => list.extend(
                machine
                    .rolls
                    .iter()
                    .enumerate()
                    .filter(|(_, r)| r.kind.is_winder() && r.Rc.is_some())
                    .map(|(roll, _)| Indicator::WebLeft { roll }),
            ),
            IndicatorKind::Stop => list.extend(switches.iter().filter_map(|w| match *w {
                LineSwitch::Stop { dancer } => Some(Indicator::Stop {
                    dancer,
                    roll: model.line().map_or(0, |l| l.dancers[dancer].roll),
                }),
                _ => None,
            })),
            IndicatorKind::Break => list.extend(switches.iter().filter_map(|w| match *w {
                LineSwitch::Break { span } => Some(Indicator::Break { span }),
                _ => None,
            })),
            IndicatorKind::Slip => list.extend(switches.iter().filter_map(|w| match *w {
                LineSwitch::Slip { traction } => Some(Indicator::Slip {
                    traction,
                    roll: model.traction().map_or(0, |t| t.rolls[traction].roll),
                }),
                _ => None,
            })),
            IndicatorKind::Brake => {
                let mut rolls = machine.braked_rolls();
                list.extend(switches.iter().filter_map(|w| match *w {
                    LineSwitch::Brake { brake } => Some(Indicator::Brake {
                        brake,
                        roll: rolls.next().unwrap_or(0),
                    }),
                    _ => None,
                }))
            }
        }
    }
    list
}

/// Value of indicator `which` at (t, y).
pub fn value(model: &Model, which: Indicator, t: f64, y: &[f64]) -> f64 {
    let machine = model.machine();
    match which {
        Indicator::Taut { span } => model.taut_margin(t, span, y),
        Indicator::Subcritical { span } => subcritical_margin(
            model,
            model.span_tension(t, span, y),
            model.span_speed(t, span, y),
        ),
        Indicator::WebLeft { roll: k } => {
            let r = &machine.rolls[k];
            let rc = r.Rc.unwrap_or(0.0);
            roll::radius(r, machine.web.h, y[model.layout().theta(k)]) - (rc - CORE_RADIUS_MARGIN)
        }
        Indicator::Stop { dancer, .. } => model.line_indicator(t, LineSwitch::Stop { dancer }, y),
        Indicator::Break { span } => model.line_indicator(t, LineSwitch::Break { span }, y),
        Indicator::Slip { traction, .. } => {
            model.line_indicator(t, LineSwitch::Slip { traction }, y)
        }
        Indicator::Brake { brake, .. } => model.line_indicator(t, LineSwitch::Brake { brake }, y),
    }
}

/// The `Subcritical` indicator of a span with transmitted tension
/// `tension` and transport speed `speed`: `max(c, MIN_WAVE_SPEED) - |v|`.
fn subcritical_margin(model: &Model, tension: f64, speed: f64) -> f64 {
    let c = (tension / model.machine().web.mass_per_length()).sqrt();
    c.max(MIN_WAVE_SPEED) - speed.abs()
}

impl Indicator {
    /// The line switch it watches, if it is one.
    pub fn line_switch(&self) -> Option<LineSwitch> {
        match *self {
            Indicator::Stop { dancer, .. } => Some(LineSwitch::Stop { dancer }),
            Indicator::Break { span } => Some(LineSwitch::Break { span }),
            Indicator::Slip { traction, .. } => Some(LineSwitch::Slip { traction }),
            Indicator::Brake { brake, .. } => Some(LineSwitch::Brake { brake }),
            _ => None,
        }
    }
}

/// Every indicator at (t, y) into `z` (same order as [`indicators`]).
///
/// Every indicator reads one look at the line at (t, y) (the spans' ends
/// and, on a machine with traction or braked rolls, one evaluation): the
/// values of [`value`], bit for bit, where each of pull_roll's traction
/// indicators, and each span's two while a roll slipped, formed an
/// evaluation of its own.
pub fn values(model: &Model, list: &[Indicator], t: f64, y: &[f64], z: &mut [f64]) {
    let mut look = LineSpans::default();
    model.look_at_line(t, y, &mut look);
    for (zi, which) in z.iter_mut().zip(list) {
        *zi = match *which {
            Indicator::Taut { span } => model.taut_margin_on(t, span, y, &look),
            Indicator::Subcritical { span } => subcritical_margin(
                model,
                model.span_tension_on(t, span, y, &look),
                model.span_speed_on(t, span, y, &look),
            ),
            other => match other.line_switch() {
                Some(w) => model.line_indicator_on(t, w, y, &look),
                None => value(model, other, t, y),
            },
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::machine::Machine;

    /// Each indicator has its own row, and their names are distinct.
    #[test]
    fn indicators_follow_their_rows() {
        let model = Model::new(Machine::preset("uflex").expect("preset")).expect("model");
        let list = indicators(&model);
        let mut names: Vec<String> = list.iter().map(|i| i.name(&model)).collect();
        assert_eq!(names[0], "span[1].taut");
        assert_eq!(names.last().map(String::as_str), Some("rewinder.web_left"));
        for i in &list {
            assert_eq!(i.row().causality, Causality::Local);
            assert!(i.describe(&model).starts_with(&i.name(&model)));
        }
        let kinds: Vec<IndicatorKind> = INDICATORS.iter().map(|r| r.access).collect();
        assert_eq!(
            kinds,
            [
                IndicatorKind::Taut,
                IndicatorKind::Subcritical,
                IndicatorKind::WebLeft,
                IndicatorKind::Stop,
                IndicatorKind::Break,
                IndicatorKind::Slip,
                IndicatorKind::Brake
            ]
        );
        let n = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n);
    }

    /// A line with a dancer and a web that can break has a `stop` row per
    /// dancer and an `intact` row per span, named after them, their values
    /// the model's line indicators.
    #[test]
    fn a_line_has_its_stop_and_break_indicators() {
        let model = Model::new(
            Machine::from_toml(include_str!(
                "../../../../modelDescription/dancer_line.toml"
            ))
            .expect("machine"),
        )
        .expect("model");
        let list = indicators(&model);
        let names: Vec<String> = list.iter().map(|i| i.name(&model)).collect();
        let spans = model.machine().spans.len();
        assert!(names.contains(&"dancer.stop".to_string()), "{names:?}");
        for i in 1..=spans {
            assert!(names.contains(&format!("span[{i}].intact")), "{names:?}");
        }
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        for which in &list {
            if let Some(w) = which.line_switch() {
                assert_eq!(
                    value(&model, *which, 0.0, &y).to_bits(),
                    model.line_indicator(0.0, w, &y).to_bits()
                );
                assert!(value(&model, *which, 0.0, &y) > 0.0);
            }
        }
        // Without a line: no such rows.
        let plain = Model::new(Machine::preset("uflex").expect("preset")).expect("model");
        assert!(indicators(&plain).iter().all(|i| i.line_switch().is_none()));
    }
}

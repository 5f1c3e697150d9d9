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
//!
//! Not events: the friction sign is regularised (§2, smooth); the upwind
//! switch of the transport terms (§3, at `V_k = 0`) and the `max(.., 0)` of
//! boundary control (§4) are continuous, so an integrator passes them
//! without restarting, and a roll at rest (the default `v0 = 0`) would sit
//! on such an indicator's zero for the whole start-up.

use crate::machine::CORE_RADIUS_MARGIN;
use crate::model::energy::MIN_WAVE_SPEED;
use crate::model::{roll, Model};

/// What one indicator watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Indicator {
    /// Span (0-based) carries tension while positive.
    Taut { span: usize },
    /// Span (0-based) is subcritical (`v* < 1`) while positive.
    Subcritical { span: usize },
    /// Winder (0-based roll index) has web left while positive.
    WebLeft { roll: usize },
}

impl Indicator {
    /// A short description for logs and the FMU documentation.
    pub fn describe(&self, model: &Model) -> String {
        match *self {
            Indicator::Taut { span } => format!("span[{}] taut", span + 1),
            Indicator::Subcritical { span } => format!("span[{}] subcritical", span + 1),
            Indicator::WebLeft { roll } => {
                format!("{} above its core radius", model.machine().rolls[roll].name)
            }
        }
    }
}

/// The indicators of one machine, in a fixed order: every span's `Taut`,
/// then every span's `Subcritical`, then every winder's `WebLeft`.
pub fn indicators(model: &Model) -> Vec<Indicator> {
    let machine = model.machine();
    let spans = machine.spans.len();
    let mut list: Vec<Indicator> = (0..spans).map(|span| Indicator::Taut { span }).collect();
    list.extend((0..spans).map(|span| Indicator::Subcritical { span }));
    list.extend(
        machine
            .rolls
            .iter()
            .enumerate()
            .filter(|(_, r)| r.kind.is_winder() && r.Rc.is_some())
            .map(|(roll, _)| Indicator::WebLeft { roll }),
    );
    list
}

/// Value of indicator `which` at (t, y).
pub fn value(model: &Model, which: Indicator, t: f64, y: &[f64]) -> f64 {
    let machine = model.machine();
    match which {
        Indicator::Taut { span } => model.taut_margin(t, span, y),
        Indicator::Subcritical { span } => {
            let c = (model.span_tension(t, span, y) / machine.web.mass_per_length()).sqrt();
            c.max(MIN_WAVE_SPEED) - model.span_speed(t, span, y).abs()
        }
        Indicator::WebLeft { roll: k } => {
            let r = &machine.rolls[k];
            let rc = r.Rc.unwrap_or(0.0);
            roll::radius(r, machine.web.h, y[model.layout().theta(k)]) - (rc - CORE_RADIUS_MARGIN)
        }
    }
}

/// Every indicator at (t, y) into `z` (same order as [`indicators`]).
pub fn values(model: &Model, list: &[Indicator], t: f64, y: &[f64], z: &mut [f64]) {
    for (zi, which) in z.iter_mut().zip(list) {
        *zi = value(model, *which, t, y);
    }
}

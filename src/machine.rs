//! Machine descriptions (MODEL.md §1, §9): the web, the rolls in web order,
//! the spans and the machine-level parameters, read from TOML.
//!
//! The TOML files under `modelDescription/` are the source of truth for the
//! FMUs: `fmu-build` packs one into `resources/` and the runtime loads it at
//! instantiation. Field names are those of MODEL.md and FMU.md so that a
//! validation message names the same thing the importer sees.

use serde::{Deserialize, Serialize};
use std::fmt;

/// The three thesis machines, by name, with their TOML text.
pub const PRESETS: [(&str, &str); 3] = [
    (
        "one_span",
        include_str!("../modelDescription/one_span.toml"),
    ),
    (
        "two_span",
        include_str!("../modelDescription/two_span.toml"),
    ),
    ("uflex", include_str!("../modelDescription/uflex.toml")),
];

/// Tolerance below a winder's core radius before the run ends (MODEL.md §8).
pub const CORE_RADIUS_MARGIN: f64 = 1e-6;

/// Valid range of the grid resolution `n` (MODEL.md §9).
pub const N_MIN: i64 = 2;
pub const N_MAX: i64 = 5000;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Machine {
    /// Machine name; the FMU's modelIdentifier is `r2r_<name>`.
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub parameters: MachineParameters,
    pub web: Web,
    #[serde(rename = "roll")]
    pub rolls: Vec<Roll>,
    #[serde(rename = "span")]
    pub spans: Vec<Span>,
}

/// Machine-level parameters (MODEL.md §2-7, FMU.md "machine").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct MachineParameters {
    /// Grid intervals per span.
    pub n: i64,
    /// Wound-in tension of the unwind roll (N).
    pub T_unwind: f64,
    /// Initial elastic tension of every span (N).
    pub T_init: f64,
    /// Initial surface speed (m/s).
    pub v0: f64,
    /// 0: external torques, 1: speed regulation (MODEL.md §5).
    pub control_mode: i64,
    /// Speed-error decay rate of the regulation (1/s).
    pub lambda: f64,
    /// false: prescribed transport (MODEL.md §6).
    pub r2r_coupled: bool,
    /// true keeps the seed's -(dJ/dt)*Omega term (MODEL.md §2 erratum).
    pub inertia_rate_term: bool,
    /// Winder contact points move with the radius (MODEL.md §4).
    pub radius_coupling: bool,
    /// Regularisation of sgn(Omega) in the Coulomb friction (rad/s).
    pub friction_eps: f64,
    /// Integrator relative tolerance (the importer's tolerance overrides it).
    pub rtol: f64,
}

/// Web material and cross-section (MODEL.md §1, §3, §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Web {
    /// Young's modulus (Pa).
    pub E: f64,
    /// Thickness (m).
    pub h: f64,
    /// Width (m).
    pub b: f64,
    /// Density (kg/m3).
    pub rho: f64,
    /// Kelvin-Voigt material damping (N.s).
    pub D: f64,
    /// Transverse air damping (N.s/m2).
    pub d: f64,
}

impl Web {
    /// Cross-section area `A = b*h`.
    pub fn area(&self) -> f64 {
        self.b * self.h
    }
    /// Axial stiffness `EA`.
    pub fn ea(&self) -> f64 {
        self.E * self.area()
    }
    /// Mass per unit length `m = rho*A`.
    pub fn mass_per_length(&self) -> f64 {
        self.rho * self.area()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RollKind {
    /// First roll: web leaves it, radius shrinks, motor torque input.
    Unwinder,
    /// Last roll: web arrives, radius grows, motor torque input.
    Rewinder,
    /// Free roll of constant radius and inertia.
    Idler,
    /// Motor-driven roll of constant radius and inertia.
    Driven,
}

impl RollKind {
    pub fn is_winder(self) -> bool {
        matches!(self, RollKind::Unwinder | RollKind::Rewinder)
    }
    /// Rolls with a motor torque input `<roll>.tau`.
    pub fn has_motor(self) -> bool {
        !matches!(self, RollKind::Idler)
    }
}

/// One roll. Winders use `Rc`, `rho_r`, `W`; idlers and driven rolls `J_roll`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Roll {
    pub name: String,
    pub kind: RollKind,
    /// Initial (winders) or constant radius (m).
    pub R0: f64,
    /// Eccentricity (m).
    #[serde(default)]
    pub e: f64,
    /// Coulomb friction torque (N.m).
    pub C: f64,
    /// Viscous friction coefficient (N.m.s/rad).
    #[serde(default)]
    pub b_v: f64,
    /// Core radius (m), winders.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub Rc: Option<f64>,
    /// Core density (kg/m3), winders.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rho_r: Option<f64>,
    /// Roll width (m), winders.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub W: Option<f64>,
    /// Moment of inertia (kg.m2), idlers and driven rolls.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub J_roll: Option<f64>,
}

/// One free span between roll `i` and roll `i+1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Span {
    /// Free length (m).
    pub L: f64,
    /// Initial displacement amplitude (m).
    #[serde(default)]
    pub a0: f64,
    /// Mode number of the initial displacement.
    #[serde(default = "one")]
    pub a0_mode: i64,
    /// Initial velocity amplitude (m/s).
    #[serde(default)]
    pub b0: f64,
    /// Boundary-control gain on the transport speed.
    #[serde(default)]
    pub g_v: f64,
    /// Boundary-control gain on the wave speed.
    #[serde(default)]
    pub g_c: f64,
    /// Position of the movable sensor, fraction of L.
    #[serde(default = "half")]
    pub x_probe: f64,
}

fn one() -> i64 {
    1
}
fn half() -> f64 {
    0.5
}

impl Span {
    /// Boundary control makes the downstream end node a state.
    pub fn has_boundary_control(&self) -> bool {
        self.g_v + self.g_c > 0.0
    }
}

/// One invalid field: the FMU variable name (or TOML field) and the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    pub field: String,
    pub reason: String,
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

/// Why a machine description was refused: every invalid field, or a TOML error.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MachineError {
    Parse(String),
    Invalid(Vec<FieldError>),
}

impl fmt::Display for MachineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MachineError::Parse(m) => write!(f, "machine description: {m}"),
            MachineError::Invalid(errs) => {
                let parts: Vec<String> = errs.iter().map(|e| e.to_string()).collect();
                write!(f, "invalid machine description: {}", parts.join("; "))
            }
        }
    }
}

impl std::error::Error for MachineError {}

impl Machine {
    /// Parses and validates a TOML machine description.
    pub fn from_toml(text: &str) -> Result<Machine, MachineError> {
        let m: Machine = toml::from_str(text).map_err(|e| MachineError::Parse(e.to_string()))?;
        m.validate().map_err(MachineError::Invalid)?;
        Ok(m)
    }

    /// The TOML text of this machine (round-trips through `from_toml`).
    pub fn to_toml(&self) -> String {
        // Serializing plain structs of numbers, strings and vectors cannot fail.
        toml::to_string(self).unwrap_or_default()
    }

    /// One of the thesis presets (`one_span`, `two_span`, `uflex`).
    pub fn preset(name: &str) -> Option<Machine> {
        PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .and_then(|(_, text)| Machine::from_toml(text).ok())
    }

    /// The FMU's model identifier.
    pub fn model_identifier(&self) -> String {
        format!("r2r_{}", self.name)
    }

    pub fn span_count(&self) -> usize {
        self.spans.len()
    }

    /// FMU name of span `i` (0-based index): `span[i+1]`.
    pub fn span_name(i: usize) -> String {
        format!("span[{}]", i + 1)
    }

    /// Every invalid field with its reason; empty when the machine is valid.
    pub fn validate(&self) -> Result<(), Vec<FieldError>> {
        let mut errs = Vec::new();
        let mut err = |field: String, reason: &str| {
            errs.push(FieldError {
                field,
                reason: reason.to_string(),
            })
        };
        let finite = |x: f64| x.is_finite();
        let p = &self.parameters;

        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            err(
                "name".into(),
                "must be a non-empty identifier ([A-Za-z0-9_])",
            );
        }
        if p.n < N_MIN || p.n > N_MAX {
            err("n".into(), "must be an integer from 2 to 5000");
        }
        if !finite(p.T_unwind) || p.T_unwind < 0.0 {
            err("T_unwind".into(), "must be finite and >= 0");
        }
        if !finite(p.T_init) {
            err("T_init".into(), "must be finite");
        }
        if !finite(p.v0) {
            err("v0".into(), "must be finite");
        }
        if p.control_mode != 0 && p.control_mode != 1 {
            err(
                "control_mode".into(),
                "must be 0 (external torques) or 1 (speed regulation)",
            );
        }
        if !finite(p.lambda) || p.lambda < 0.0 {
            err("lambda".into(), "must be finite and >= 0");
        }
        if !finite(p.friction_eps) || p.friction_eps <= 0.0 {
            err("friction_eps".into(), "must be finite and > 0");
        }
        if !finite(p.rtol) || p.rtol <= 0.0 || p.rtol >= 1.0 {
            err("rtol".into(), "must be in (0, 1)");
        }

        let w = &self.web;
        for (name, value) in [
            ("web.E", w.E),
            ("web.h", w.h),
            ("web.b", w.b),
            ("web.rho", w.rho),
        ] {
            if !finite(value) || value <= 0.0 {
                err(name.into(), "must be finite and > 0");
            }
        }
        for (name, value) in [("web.D", w.D), ("web.d", w.d)] {
            if !finite(value) || value < 0.0 {
                err(name.into(), "must be finite and >= 0");
            }
        }

        let nr = self.rolls.len();
        if nr < 2 {
            err(
                "roll".into(),
                "a machine needs at least 2 rolls (unwinder and rewinder)",
            );
        }
        if self.spans.len() + 1 != nr {
            err(
                "span".into(),
                &format!(
                    "there must be one span fewer than rolls ({} rolls, {} spans)",
                    nr,
                    self.spans.len()
                ),
            );
        }
        for (k, r) in self.rolls.iter().enumerate() {
            let f = |field: &str| format!("{}.{}", r.name, field);
            if r.name.is_empty()
                || !r
                    .name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_')
                || r.name.starts_with("span")
                || r.name.starts_with("web")
            {
                err(
                    format!("roll[{}].name", k + 1),
                    "must be a non-empty identifier ([A-Za-z0-9_]) not starting with 'span' or 'web'",
                );
            }
            if self.rolls[..k].iter().any(|o| o.name == r.name) {
                err(f("name"), "duplicate roll name");
            }
            let expected_first = k == 0;
            let expected_last = k + 1 == nr;
            if expected_first && r.kind != RollKind::Unwinder {
                err(f("kind"), "the first roll must be the unwinder");
            }
            if expected_last && r.kind != RollKind::Rewinder {
                err(f("kind"), "the last roll must be the rewinder");
            }
            if !expected_first && r.kind == RollKind::Unwinder {
                err(f("kind"), "only the first roll may be an unwinder");
            }
            if !expected_last && r.kind == RollKind::Rewinder {
                err(f("kind"), "only the last roll may be a rewinder");
            }
            if !finite(r.R0) || r.R0 <= 0.0 {
                err(f("R0"), "must be finite and > 0");
            }
            if !finite(r.e) || r.e < 0.0 {
                err(f("e"), "must be finite and >= 0");
            }
            if !finite(r.C) || r.C < 0.0 {
                err(f("C"), "must be finite and >= 0");
            }
            if !finite(r.b_v) || r.b_v < 0.0 {
                err(f("b_v"), "must be finite and >= 0");
            }
            if r.kind.is_winder() {
                for (name, value) in [("Rc", r.Rc), ("rho_r", r.rho_r), ("W", r.W)] {
                    match value {
                        None => err(f(name), "required for a winder"),
                        Some(v) if !finite(v) || v <= 0.0 => err(f(name), "must be finite and > 0"),
                        _ => {}
                    }
                }
                if r.J_roll.is_some() {
                    err(
                        f("J_roll"),
                        "not used by a winder (its inertia follows from Rc, rho_r, W)",
                    );
                }
                if let Some(rc) = r.Rc {
                    if rc.is_finite() && r.R0.is_finite() {
                        if r.kind == RollKind::Unwinder && rc >= r.R0 {
                            err(
                                f("Rc"),
                                "the unwinder's core radius must be below its initial radius R0",
                            );
                        }
                        if r.kind == RollKind::Rewinder && rc > r.R0 {
                            err(
                                f("Rc"),
                                "the rewinder's core radius must not exceed its initial radius R0",
                            );
                        }
                    }
                }
            } else {
                match r.J_roll {
                    None => err(f("J_roll"), "required for an idler or driven roll"),
                    Some(v) if !finite(v) || v <= 0.0 => err(f("J_roll"), "must be finite and > 0"),
                    _ => {}
                }
                for (name, value) in [("Rc", r.Rc), ("rho_r", r.rho_r), ("W", r.W)] {
                    if value.is_some() {
                        err(
                            f(name),
                            "only winders have a core (idlers and driven rolls use J_roll)",
                        );
                    }
                }
            }
        }

        for (i, s) in self.spans.iter().enumerate() {
            let f = |field: &str| format!("{}.{}", Machine::span_name(i), field);
            if !finite(s.L) || s.L <= 0.0 {
                err(f("L"), "must be finite and > 0");
            }
            if !finite(s.a0) {
                err(f("a0"), "must be finite");
            }
            if s.a0_mode < 1 {
                err(f("a0_mode"), "must be an integer >= 1");
            }
            if !finite(s.b0) {
                err(f("b0"), "must be finite");
            }
            if !finite(s.g_v) || s.g_v < 0.0 {
                err(f("g_v"), "must be finite and >= 0");
            }
            if !finite(s.g_c) || s.g_c < 0.0 {
                err(f("g_c"), "must be finite and >= 0");
            }
            if !finite(s.x_probe) || !(0.0..=1.0).contains(&s.x_probe) {
                err(f("x_probe"), "must be in [0, 1]");
            }
        }

        if errs.is_empty() {
            Ok(())
        } else {
            Err(errs)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_parse_and_validate() {
        for (name, _) in PRESETS {
            let m = Machine::preset(name).expect(name);
            assert_eq!(m.name, name);
            assert_eq!(m.rolls.len(), m.spans.len() + 1);
            let back = Machine::from_toml(&m.to_toml()).expect("round trip");
            assert_eq!(back, m);
        }
    }
}

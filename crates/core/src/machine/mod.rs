//! Machine descriptions (MODEL.md §1, §9): the web, the rolls in web order,
//! the spans and the machine-level parameters, read from TOML.
//!
//! The TOML files under `modelDescription/` are the source of truth for the
//! FMUs: `fmu-build` packs one into `resources/` and the runtime loads it at
//! instantiation. Field names are those of MODEL.md and FMU.md so that a
//! validation message names the same thing the importer sees.

mod brake;
mod error;
mod line;
mod line_rows;
mod parameters;
pub mod row;
mod traction;
mod validate;
mod value;

pub use error::{FieldError, InvalidMachine, MachineError};
pub use line::{
    load_cell_axis, load_cell_gain, DancerType, Wrap, LENGTH_AGREEMENT, LOAD_CELL_MIN_GAIN,
};
pub use parameters::{
    parameter_row, tolerance_refusal, Access, ParamRef, Parameter, ParameterRow, RollAccess, Rolls,
    CONTROL_MODE, COULOMB_FRICTION, FRICTION_EPS, INERTIA_RATE_TERM, INTEGRATOR, K, LAMBDA, N,
    PARAMETERS, RTOL, STRING_MODEL, VISCOUS_FRICTION,
};
pub use row::{Causality, Row};
pub use traction::ETA_AIR;
pub use value::{Range, Value, VarType, Variability, WrongType};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The machines of `modelDescription/`, by name, with their TOML text: the
/// three thesis machines first, then the real lines of LINES.md §6.
pub const PRESETS: [(&str, &str); 6] = [
    (
        "one_span",
        include_str!("../../../../modelDescription/one_span.toml"),
    ),
    (
        "two_span",
        include_str!("../../../../modelDescription/two_span.toml"),
    ),
    (
        "uflex",
        include_str!("../../../../modelDescription/uflex.toml"),
    ),
    (
        "dancer_line",
        include_str!("../../../../modelDescription/dancer_line.toml"),
    ),
    (
        "pendulum_dancer",
        include_str!("../../../../modelDescription/pendulum_dancer.toml"),
    ),
    (
        "pull_roll",
        include_str!("../../../../modelDescription/pull_roll.toml"),
    ),
];

/// Tolerance below a winder's core radius before the run ends (MODEL.md §8).
pub const CORE_RADIUS_MARGIN: f64 = 1e-6;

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
    /// External torques or speed regulation (MODEL.md §5).
    pub control_mode: ControlMode,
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
    /// Integration method: 0 RK4(3), 1 Dormand-Prince 5(4), 2 Verner 6(5)
    /// (`solver::Method::from_index`; docs/PERFORMANCE.md compares them).
    #[serde(default)]
    pub integrator: i64,
    /// Gravity on the dancers (LINES.md §2; default true, machines with
    /// dancers only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<bool>,
    /// The strings' discretisation: the grid of MODEL.md §4 (default) or
    /// `K` sine modes per span (docs/model.md "The modal string").
    #[serde(default, skip_serializing_if = "StringModel::is_grid")]
    pub string_model: StringModel,
    /// Sine modes per span of the modal string (read only with
    /// `string_model = "modal"`).
    #[serde(default = "default_modes")]
    pub K: i64,
}

/// Modes per span of the modal string when a machine does not say.
pub const DEFAULT_MODES: i64 = 8;

fn default_modes() -> i64 {
    DEFAULT_MODES
}

/// The discretisation of every span's string: written `"grid"` or
/// `"modal"` in the TOML files, the Integer 0 or 1 in the FMU's variable
/// `string_model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StringModel {
    /// MODEL.md §4's central differences on `n` intervals.
    #[default]
    Grid,
    /// `K` sine modes on the span's current length with a linear lifting
    /// of the end nodes (docs/model.md "The modal string").
    Modal,
}

impl StringModel {
    /// Every model, in the order of its integer.
    pub const ALL: [StringModel; 2] = [StringModel::Grid, StringModel::Modal];

    /// The integer of the FMU variable.
    pub fn index(self) -> i64 {
        // The declaration order is that of `ALL`.
        self as i64
    }

    pub fn is_grid(&self) -> bool {
        *self == StringModel::Grid
    }
}

/// Who sets the motor torques (MODEL.md §5). Written as the integer 0 or 1
/// in the TOML files and in the FMU's Integer variable `control_mode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "i64", into = "i64")]
pub enum ControlMode {
    /// 0: the inputs `<roll>.tau`.
    ExternalTorque,
    /// 1: computed torques regulating every roll to `v_ref`.
    SpeedRegulation,
}

impl ControlMode {
    /// Every mode, in the order of its integer.
    pub const ALL: [ControlMode; 2] = [ControlMode::ExternalTorque, ControlMode::SpeedRegulation];

    /// The integer of the TOML files and the FMU variable.
    pub fn index(self) -> i64 {
        // The declaration order is that of `ALL`.
        self as i64
    }
}

impl From<ControlMode> for i64 {
    fn from(c: ControlMode) -> i64 {
        c.index()
    }
}

impl TryFrom<i64> for ControlMode {
    type Error = String;
    /// The mode of integer `i`, refused by the rule of its row
    /// ([`parameters::CONTROL_MODE`]).
    fn try_from(i: i64) -> Result<ControlMode, String> {
        parameters::CONTROL_MODE
            .check("control_mode", Value::Integer(i))
            .map_err(|e| e.to_string())?;
        usize::try_from(i)
            .ok()
            .and_then(|k| ControlMode::ALL.get(k).copied())
            .ok_or_else(|| format!("control_mode = {i}: no such mode"))
    }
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
    /// Breaking stress (Pa; LINES.md §5): absent, the web never breaks.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma_break: Option<f64>,
    /// Combined rms roughness of web and rolls (m; LINES.md §3): absent,
    /// no air entrainment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma_air: Option<f64>,
    /// Air viscosity (Pa.s), default [`ETA_AIR`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eta_air: Option<f64>,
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
    /// An idler whose centre moves with one coordinate (LINES.md §2).
    Dancer,
}

impl RollKind {
    /// The name the TOML key `kind` spells.
    pub fn name(self) -> &'static str {
        match self {
            RollKind::Unwinder => "unwinder",
            RollKind::Rewinder => "rewinder",
            RollKind::Idler => "idler",
            RollKind::Driven => "driven",
            RollKind::Dancer => "dancer",
        }
    }
    pub fn is_winder(self) -> bool {
        matches!(self, RollKind::Unwinder | RollKind::Rewinder)
    }
    /// Rolls with a motor torque input `<roll>.tau`.
    pub fn has_motor(self) -> bool {
        !matches!(self, RollKind::Idler | RollKind::Dancer)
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
    // The real line (LINES.md §1, §2, §4); `machine/line.rs` has the rules.
    /// Centre (m; y up), all rolls or none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// The sense the web turns round the roll.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wrap: Option<Wrap>,
    /// A dancer's guide (kind = "dancer").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dancer: Option<DancerType>,
    /// Linear guide's direction (degrees from the x axis).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
    /// Linear dancer's moving mass (kg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub M: Option<f64>,
    /// Pendulum's inertia about its pivot (kg.m2), roll included.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub J_arm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pivot_x: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pivot_y: Option<f64>,
    /// Spring stiffness (N/m or N.m/rad), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_d: Option<f64>,
    /// The spring's free position (m or rad), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_0: Option<f64>,
    /// Damper (N.s/m or N.m.s/rad), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_d: Option<f64>,
    /// The mass gravity acts on (kg): default M (linear), 0 (pendulum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub m_g: Option<f64>,
    /// End stops (required for a dancer).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_min: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_max: Option<f64>,
    /// Start position, default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_init: Option<f64>,
    /// A load cell's measuring axis (degrees from the x axis).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_cell_angle: Option<f64>,
    /// The load cell's first-order lag (s), default 0 = none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_lc: Option<f64>,
    // Traction (LINES.md §3); `machine/traction.rs` has the rules.
    /// Static friction coefficient between web and roll: absent, the web
    /// never slips on it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// Kinetic coefficient, default `mu`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_k: Option<f64>,
    /// Wrap angle (rad) of a machine without geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// A nip roll presses the web on this roll with the input `<name>.N_nip`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nip: Option<bool>,
    /// Breakaway torque (N m) of an idler's brake, at least `C`: with it the
    /// friction is exact Coulomb with stiction (MODEL.md §2; the rules in
    /// `machine/brake.rs`); absent, the regularised `C*sgn(Omega)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub C_static: Option<f64>,
}

/// One free span between roll `i` and roll `i+1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Span {
    /// Free length (m); with geometry, the geometry's at the start when
    /// left out ([`Machine::resolve_lengths`]).
    #[serde(default = "line::length_from_geometry")]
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
    /// Upstream boundary-control gain on the transport speed.
    #[serde(default)]
    pub g_v_up: f64,
    /// Upstream boundary-control gain on the wave speed.
    #[serde(default)]
    pub g_c_up: f64,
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

    /// Upstream boundary control makes the upstream end's control
    /// displacement a state (MODEL.md §4).
    pub fn has_upstream_control(&self) -> bool {
        self.g_v_up + self.g_c_up > 0.0
    }
}

impl Machine {
    /// Parses and validates a TOML machine description.
    pub fn from_toml(text: &str) -> Result<Machine, MachineError> {
        let mut m: Machine = toml::from_str(text).map_err(MachineError::Parse)?;
        m.resolve_lengths();
        m.validate()?;
        Ok(m)
    }

    /// The TOML text of this machine (round-trips through `from_toml`).
    pub fn to_toml(&self) -> String {
        // Serializing plain structs of numbers, strings and vectors cannot fail.
        toml::to_string(self).unwrap_or_default()
    }

    /// One of the [`PRESETS`], by name.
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

    /// The machine's part of its FMUs' GUID: SHA-256 of its canonical TOML
    /// and the crate version, as `{8-4-4-4-12}` hex digits. A property of the
    /// description, so every interface built from it agrees; the FMU's GUID
    /// adds the declaration of its variables (`VariableTable::guid`).
    pub fn guid(&self) -> String {
        let mut h = Sha256::new();
        h.update(self.to_toml().as_bytes());
        h.update(b"\0r2r-web ");
        h.update(env!("CARGO_PKG_VERSION").as_bytes());
        uuid(&h.finalize())
    }
}

/// The first 16 bytes of a digest as a GUID, `{8-4-4-4-12}` hex digits.
pub fn uuid(digest: &[u8]) -> String {
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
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

    #[test]
    fn guid_is_stable_and_differs_between_machines() {
        let a = Machine::preset("one_span").expect("preset");
        let b = Machine::preset("two_span").expect("preset");
        let g = a.guid();
        assert_eq!(g, a.clone().guid());
        assert_ne!(g, b.guid());
        assert_eq!(g.len(), 38);
        let parts: Vec<usize> = g
            .trim_matches(|c| c == '{' || c == '}')
            .split('-')
            .map(str::len)
            .collect();
        assert_eq!(parts, [8, 4, 4, 4, 12]);
        let mut c = a.clone();
        c.spans[0].L = 1.5;
        assert_ne!(c.guid(), g);
    }

    #[test]
    fn control_mode_reads_and_writes_as_the_integer() {
        let text = PRESETS[0].1;
        let m = Machine::from_toml(text).expect("preset");
        assert_eq!(m.parameters.control_mode, ControlMode::ExternalTorque);
        assert!(m.to_toml().contains("control_mode = 0"));
        let one = text.replace("control_mode = 0", "control_mode = 1");
        assert_ne!(one, text, "the preset spells control_mode = 0");
        let m1 = Machine::from_toml(&one).expect("mode 1");
        assert_eq!(m1.parameters.control_mode, ControlMode::SpeedRegulation);
        match Machine::from_toml(&text.replace("control_mode = 0", "control_mode = 2")) {
            Err(MachineError::Parse(e)) => {
                // The rule of the row, naming the variable and the value.
                let want = "control_mode: must be an integer from 0 to 1 (got 2)";
                assert!(e.to_string().contains(want), "{e}")
            }
            other => panic!("control_mode = 2 gave {other:?}"),
        }
    }
}

//! The one variable table of an FMU (FMU.md "Variables"): every variable with
//! its value reference, type, causality, variability, unit, start, range and
//! meaning, built from a machine description. The runtime resolves every
//! get/set through it and `description.rs` writes modelDescription.xml from
//! it, so the two cannot disagree. No `unsafe` here.

use crate::machine::{Machine, RollKind};
use crate::model::{InputValues, Outputs};

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// A value of one of the three types the FMUs use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
}

impl Value {
    /// As a number (Booleans as 0 and 1).
    pub fn to_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }
}

/// Declared range; `*_exclusive` marks the physics' strict bounds (`> 0`),
/// which XML cannot say: the XML declares the bound, the setter refuses it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Range {
    pub min: Option<f64>,
    pub min_exclusive: bool,
    pub max: Option<f64>,
    pub max_exclusive: bool,
}

impl Range {
    const NONE: Range = Range {
        min: None,
        min_exclusive: false,
        max: None,
        max_exclusive: false,
    };
    const POSITIVE: Range = Range {
        min: Some(0.0),
        min_exclusive: true,
        max: None,
        max_exclusive: false,
    };
    const NON_NEGATIVE: Range = Range {
        min: Some(0.0),
        min_exclusive: false,
        max: None,
        max_exclusive: false,
    };
    const UNIT_INTERVAL: Range = Range {
        min: Some(0.0),
        min_exclusive: false,
        max: Some(1.0),
        max_exclusive: false,
    };
    const OPEN_UNIT_INTERVAL: Range = Range {
        min: Some(0.0),
        min_exclusive: true,
        max: Some(1.0),
        max_exclusive: true,
    };
    const fn closed(min: f64, max: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: false,
            max: Some(max),
            max_exclusive: false,
        }
    }
    const fn at_least(min: f64) -> Range {
        Range {
            min: Some(min),
            min_exclusive: false,
            max: None,
            max_exclusive: false,
        }
    }

    /// Why `x` is outside the range, or `None` when it is inside.
    pub fn violation(&self, x: f64) -> Option<String> {
        let below = match self.min {
            Some(m) if self.min_exclusive => x <= m,
            Some(m) => x < m,
            None => false,
        };
        let above = match self.max {
            Some(m) if self.max_exclusive => x >= m,
            Some(m) => x > m,
            None => false,
        };
        if below || above {
            Some(self.describe())
        } else {
            None
        }
    }

    /// "must be > 0", "must be in [0, 1]", ...
    pub fn describe(&self) -> String {
        match (self.min, self.max) {
            (Some(a), Some(b)) => format!(
                "must be in {}{}, {}{}",
                if self.min_exclusive { "(" } else { "[" },
                a,
                b,
                if self.max_exclusive { ")" } else { "]" }
            ),
            (Some(a), None) => format!(
                "must be {} {}",
                if self.min_exclusive { ">" } else { ">=" },
                a
            ),
            (None, Some(b)) => format!(
                "must be {} {}",
                if self.max_exclusive { "<" } else { "<=" },
                b
            ),
            (None, None) => "any finite value".to_string(),
        }
    }
}

/// Machine-level parameter fields.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineField {
    N,
    TUnwind,
    TInit,
    V0,
    ControlMode,
    Lambda,
    R2rCoupled,
    InertiaRateTerm,
    RadiusCoupling,
    FrictionEps,
    Rtol,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WebField {
    E,
    H,
    B,
    Rho,
    D,
    AirD,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollField {
    R0,
    E,
    C,
    Bv,
    Rc,
    RhoR,
    W,
    JRoll,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpanField {
    L,
    A0,
    A0Mode,
    B0,
    Gv,
    Gc,
    XProbe,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpanOutput {
    T,
    V,
    VStar,
    W25,
    W50,
    W75,
    WProbe,
    W50Rel,
    E,
    F1,
    Slack,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollOutput {
    Omega,
    Theta,
    R,
    J,
    V,
    TauMotor,
}

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    Machine(MachineField),
    Web(WebField),
    Roll(usize, RollField),
    Span(usize, SpanField),
    Tau(usize),
    Disturbance(usize),
    VRef,
    SpanOut(usize, SpanOutput),
    RollOut(usize, RollOutput),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    /// Start value (parameters and inputs; outputs are calculated).
    pub start: Option<Value>,
    pub range: Range,
    pub description: String,
    pub binding: Binding,
    /// Value references of the inputs this output depends on directly
    /// (outputs only; see [`VariableTable::new`]).
    pub depends_on: Vec<u32>,
}

impl Variable {
    /// `initial` attribute of the XML (parameters exact, outputs calculated,
    /// inputs none: FMI 2.0 forbids `initial` on inputs).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            Causality::Input => None,
        }
    }
}

/// Every unit the table uses, with its SI base-unit exponents
/// (kg, m, s, rad), for `UnitDefinitions`.
pub const UNITS: [(&str, [i32; 4]); 16] = [
    ("1", [0, 0, 0, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("Hz", [0, 0, -1, 0]),
    ("J", [1, 2, -2, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N.m.s/rad", [1, 2, -1, -1]),
    ("N.s", [1, 1, -1, 0]),
    ("N.s/m2", [1, -1, -1, 0]),
    ("Pa", [1, -1, -2, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
];

/// The variable table of one machine.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableTable {
    vars: Vec<Variable>,
}

/// Description of the tunable machine parameters, kept in one place.
pub fn is_tunable(binding: Binding) -> bool {
    matches!(
        binding,
        Binding::Machine(MachineField::ControlMode)
            | Binding::Machine(MachineField::Lambda)
            | Binding::Roll(_, RollField::C)
            | Binding::Roll(_, RollField::Bv)
            | Binding::Span(_, SpanField::XProbe)
    )
}

struct Builder {
    vars: Vec<Variable>,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: String,
        ty: VarType,
        causality: Causality,
        unit: Option<&'static str>,
        start: Option<Value>,
        range: Range,
        description: &str,
        binding: Binding,
    ) {
        let variability = match causality {
            Causality::Parameter if is_tunable(binding) => Variability::Tunable,
            Causality::Parameter => Variability::Fixed,
            _ if ty == VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        let vr = self.vars.len() as u32 + 1;
        self.vars.push(Variable {
            name,
            vr,
            ty,
            causality,
            variability,
            unit,
            start,
            range,
            description: description.to_string(),
            binding,
            depends_on: Vec::new(),
        });
    }

    fn param(
        &mut self,
        machine: &Machine,
        name: String,
        unit: Option<&'static str>,
        range: Range,
        description: &str,
        binding: Binding,
    ) {
        let start = read_parameter(machine, binding);
        let ty = match start {
            Some(Value::Integer(_)) => VarType::Integer,
            Some(Value::Boolean(_)) => VarType::Boolean,
            _ => VarType::Real,
        };
        self.push(
            name,
            ty,
            Causality::Parameter,
            unit,
            start,
            range,
            description,
            binding,
        );
    }

    fn output(
        &mut self,
        name: String,
        ty: VarType,
        unit: Option<&'static str>,
        description: &str,
        binding: Binding,
    ) {
        self.push(
            name,
            ty,
            Causality::Output,
            unit,
            None,
            Range::NONE,
            description,
            binding,
        );
    }
}

impl VariableTable {
    /// The table of `machine`: parameters (start values from the machine),
    /// inputs, outputs, numbered 1, 2, ... in that order.
    pub fn new(machine: &Machine) -> VariableTable {
        use Binding as B;
        use MachineField as MF;
        let mut b = Builder { vars: Vec::new() };
        let m = machine;
        let p = Range::POSITIVE;
        let nn = Range::NON_NEGATIVE;

        b.param(
            m,
            "n".into(),
            None,
            Range::closed(2.0, 5000.0),
            "grid intervals per span",
            B::Machine(MF::N),
        );
        b.param(
            m,
            "T_unwind".into(),
            Some("N"),
            nn,
            "wound-in tension of the unwind roll (tension of the web entering span 1)",
            B::Machine(MF::TUnwind),
        );
        b.param(
            m,
            "T_init".into(),
            Some("N"),
            Range::NONE,
            "initial elastic tension of every span",
            B::Machine(MF::TInit),
        );
        b.param(
            m,
            "v0".into(),
            Some("m/s"),
            Range::NONE,
            "initial surface speed of every roll",
            B::Machine(MF::V0),
        );
        b.param(
            m,
            "control_mode".into(),
            None,
            Range::closed(0.0, 1.0),
            "0: external motor torques <roll>.tau, 1: speed regulation to v_ref",
            B::Machine(MF::ControlMode),
        );
        b.param(
            m,
            "lambda".into(),
            Some("1/s"),
            nn,
            "speed-error decay rate of the speed regulation",
            B::Machine(MF::Lambda),
        );
        b.param(
            m,
            "r2r_coupled".into(),
            None,
            Range::NONE,
            "true: coupled roll/tension dynamics; false: prescribed transport at v_ref",
            B::Machine(MF::R2rCoupled),
        );
        b.param(
            m,
            "inertia_rate_term".into(),
            None,
            Range::NONE,
            "true keeps the seed's -(dJ/dt)*Omega term in the winder equations",
            B::Machine(MF::InertiaRateTerm),
        );
        b.param(
            m,
            "radius_coupling".into(),
            None,
            Range::NONE,
            "winder contact points move with the radius",
            B::Machine(MF::RadiusCoupling),
        );
        b.param(
            m,
            "friction_eps".into(),
            Some("rad/s"),
            p,
            "regularisation of sgn(Omega) in the Coulomb friction",
            B::Machine(MF::FrictionEps),
        );
        b.param(
            m,
            "rtol".into(),
            Some("1"),
            Range::OPEN_UNIT_INTERVAL,
            "integrator relative tolerance (the importer's tolerance replaces it when given)",
            B::Machine(MF::Rtol),
        );

        b.param(
            m,
            "web.E".into(),
            Some("Pa"),
            p,
            "Young's modulus of the web",
            B::Web(WebField::E),
        );
        b.param(
            m,
            "web.h".into(),
            Some("m"),
            p,
            "web thickness",
            B::Web(WebField::H),
        );
        b.param(
            m,
            "web.b".into(),
            Some("m"),
            p,
            "web width",
            B::Web(WebField::B),
        );
        b.param(
            m,
            "web.rho".into(),
            Some("kg/m3"),
            p,
            "web density",
            B::Web(WebField::Rho),
        );
        b.param(
            m,
            "web.D".into(),
            Some("N.s"),
            nn,
            "Kelvin-Voigt material damping of the web",
            B::Web(WebField::D),
        );
        b.param(
            m,
            "web.d".into(),
            Some("N.s/m2"),
            nn,
            "transverse air damping of the web",
            B::Web(WebField::AirD),
        );

        for (k, r) in m.rolls.iter().enumerate() {
            let n = |f: &str| format!("{}.{}", r.name, f);
            let winder = r.kind.is_winder();
            b.param(
                m,
                n("R0"),
                Some("m"),
                p,
                if winder { "initial radius" } else { "radius" },
                B::Roll(k, RollField::R0),
            );
            b.param(
                m,
                n("e"),
                Some("m"),
                nn,
                "eccentricity (out-of-roundness) of the roll",
                B::Roll(k, RollField::E),
            );
            b.param(
                m,
                n("C"),
                Some("N.m"),
                nn,
                "Coulomb friction torque",
                B::Roll(k, RollField::C),
            );
            b.param(
                m,
                n("b_v"),
                Some("N.m.s/rad"),
                nn,
                "viscous friction coefficient",
                B::Roll(k, RollField::Bv),
            );
            if winder {
                b.param(
                    m,
                    n("Rc"),
                    Some("m"),
                    p,
                    "core radius",
                    B::Roll(k, RollField::Rc),
                );
                b.param(
                    m,
                    n("rho_r"),
                    Some("kg/m3"),
                    p,
                    "core density",
                    B::Roll(k, RollField::RhoR),
                );
                b.param(
                    m,
                    n("W"),
                    Some("m"),
                    p,
                    "roll width",
                    B::Roll(k, RollField::W),
                );
            } else {
                b.param(
                    m,
                    n("J_roll"),
                    Some("kg.m2"),
                    p,
                    "moment of inertia",
                    B::Roll(k, RollField::JRoll),
                );
            }
        }
        for i in 0..m.spans.len() {
            let n = |f: &str| format!("{}.{}", Machine::span_name(i), f);
            b.param(
                m,
                n("L"),
                Some("m"),
                p,
                "free length of the span",
                B::Span(i, SpanField::L),
            );
            b.param(
                m,
                n("a0"),
                Some("m"),
                Range::NONE,
                "initial displacement amplitude a0*sin(a0_mode*pi*x/L)",
                B::Span(i, SpanField::A0),
            );
            b.param(
                m,
                n("a0_mode"),
                None,
                Range::at_least(1.0),
                "mode number of the initial displacement",
                B::Span(i, SpanField::A0Mode),
            );
            b.param(
                m,
                n("b0"),
                Some("m/s"),
                Range::NONE,
                "initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)",
                B::Span(i, SpanField::B0),
            );
            b.param(
                m,
                n("g_v"),
                Some("1"),
                nn,
                "boundary-control gain on the transport speed (downstream end)",
                B::Span(i, SpanField::Gv),
            );
            b.param(
                m,
                n("g_c"),
                Some("1"),
                nn,
                "boundary-control gain on the wave speed (downstream end)",
                B::Span(i, SpanField::Gc),
            );
            b.param(
                m,
                n("x_probe"),
                Some("1"),
                Range::UNIT_INTERVAL,
                "position of the movable displacement sensor, fraction of L",
                B::Span(i, SpanField::XProbe),
            );
        }

        // Inputs.
        let p0 = &m.parameters;
        for (k, r) in m.rolls.iter().enumerate() {
            if r.kind.has_motor() {
                let start = holding_torque(m, k);
                b.push(
                    format!("{}.tau", r.name),
                    VarType::Real,
                    Causality::Input,
                    Some("N.m"),
                    Some(Value::Real(start)),
                    Range::NONE,
                    "motor torque (control_mode = 0; ignored with control_mode = 1)",
                    B::Tau(k),
                );
            }
        }
        for i in 0..m.spans.len() {
            b.push(
                format!("{}.disturbance", Machine::span_name(i)),
                VarType::Real,
                Causality::Input,
                Some("m"),
                Some(Value::Real(0.0)),
                Range::NONE,
                "transverse displacement imposed at the span's upstream end",
                B::Disturbance(i),
            );
        }
        b.push(
            "v_ref".into(),
            VarType::Real,
            Causality::Input,
            Some("m/s"),
            Some(Value::Real(p0.v0)),
            Range::NONE,
            "speed set-point (control_mode = 1) or prescribed speed (r2r_coupled = false)",
            B::VRef,
        );

        // Outputs.
        use SpanOutput as SO;
        for i in 0..m.spans.len() {
            let n = |f: &str| format!("{}.{}", Machine::span_name(i), f);
            let r = VarType::Real;
            b.output(
                n("T"),
                r,
                Some("N"),
                "transmitted tension",
                B::SpanOut(i, SO::T),
            );
            b.output(
                n("v"),
                r,
                Some("m/s"),
                "transport speed",
                B::SpanOut(i, SO::V),
            );
            b.output(
                n("v_star"),
                r,
                Some("1"),
                "dimensionless speed abs(v)/max(c, 1e-9 m/s); >= 1 is supercritical",
                B::SpanOut(i, SO::VStar),
            );
            b.output(
                n("w_25"),
                r,
                Some("m"),
                "transverse displacement at x = 0.25 L",
                B::SpanOut(i, SO::W25),
            );
            b.output(
                n("w_50"),
                r,
                Some("m"),
                "transverse displacement at x = 0.5 L",
                B::SpanOut(i, SO::W50),
            );
            b.output(
                n("w_75"),
                r,
                Some("m"),
                "transverse displacement at x = 0.75 L",
                B::SpanOut(i, SO::W75),
            );
            b.output(
                n("w_probe"),
                r,
                Some("m"),
                "transverse displacement at x = x_probe*L",
                B::SpanOut(i, SO::WProbe),
            );
            b.output(
                n("w_50_rel"),
                r,
                Some("m"),
                "mid-span displacement relative to the chord between the contact points",
                B::SpanOut(i, SO::W50Rel),
            );
            b.output(
                n("E"),
                r,
                Some("J"),
                "vibration energy of the span",
                B::SpanOut(i, SO::E),
            );
            b.output(
                n("f1"),
                r,
                Some("Hz"),
                "first natural frequency at the current v, T (0 when slack or supercritical)",
                B::SpanOut(i, SO::F1),
            );
            b.output(
                n("slack"),
                VarType::Boolean,
                None,
                "true while the span carries no tension",
                B::SpanOut(i, SO::Slack),
            );
        }
        use RollOutput as RO;
        for (k, r) in m.rolls.iter().enumerate() {
            let n = |f: &str| format!("{}.{}", r.name, f);
            b.output(
                n("omega"),
                VarType::Real,
                Some("rad/s"),
                "angular speed",
                B::RollOut(k, RO::Omega),
            );
            b.output(
                n("theta"),
                VarType::Real,
                Some("rad"),
                "angle turned since the start",
                B::RollOut(k, RO::Theta),
            );
            b.output(
                n("R"),
                VarType::Real,
                Some("m"),
                "radius",
                B::RollOut(k, RO::R),
            );
            b.output(
                n("J"),
                VarType::Real,
                Some("kg.m2"),
                "moment of inertia",
                B::RollOut(k, RO::J),
            );
            b.output(
                n("V"),
                VarType::Real,
                Some("m/s"),
                "surface speed R*omega",
                B::RollOut(k, RO::V),
            );
            if r.kind.has_motor() {
                b.output(
                    n("tau_motor"),
                    VarType::Real,
                    Some("N.m"),
                    "motor torque actually applied",
                    B::RollOut(k, RO::TauMotor),
                );
            }
        }

        let mut table = VariableTable { vars: b.vars };
        table.fill_dependencies();
        table
    }

    /// Direct feedthrough of the inputs to the outputs, conservative over
    /// every value of the fixed parameters an importer may choose:
    /// - `tau_motor` on its own `tau` (control_mode 0) and on `v_ref` (the
    ///   computed torque of control_mode 1 uses v_d and its rate);
    /// - with prescribed transport (r2r_coupled = false) every speed is set by
    ///   `v_ref`: omega, V, span v, v_star, f1 and E depend on it;
    /// - span i's upstream boundary node w_0 is its `disturbance`: w_50_rel
    ///   (chord), E (end-cell slope and boundary rate), w_probe (x_probe may be
    ///   0) and w_25 (inside the first cell when n < 4) depend on it. w_50 and
    ///   w_75 lie at or beyond node 1 for every n >= 2.
    fn fill_dependencies(&mut self) {
        let vr_of =
            |vars: &[Variable], b: Binding| vars.iter().find(|v| v.binding == b).map(|v| v.vr);
        let v_ref = vr_of(&self.vars, Binding::VRef);
        let mut deps: Vec<Vec<u32>> = Vec::with_capacity(self.vars.len());
        for v in &self.vars {
            let mut d = Vec::new();
            match v.binding {
                Binding::RollOut(k, RollOutput::TauMotor) => {
                    d.extend(vr_of(&self.vars, Binding::Tau(k)));
                    d.extend(v_ref);
                }
                Binding::RollOut(_, RollOutput::Omega | RollOutput::V) => d.extend(v_ref),
                Binding::SpanOut(i, o) => {
                    if matches!(
                        o,
                        SpanOutput::V | SpanOutput::VStar | SpanOutput::F1 | SpanOutput::E
                    ) {
                        d.extend(v_ref);
                    }
                    if matches!(
                        o,
                        SpanOutput::W25 | SpanOutput::WProbe | SpanOutput::W50Rel | SpanOutput::E
                    ) {
                        d.extend(vr_of(&self.vars, Binding::Disturbance(i)));
                    }
                }
                _ => {}
            }
            d.sort_unstable();
            deps.push(d);
        }
        for (v, d) in self.vars.iter_mut().zip(deps) {
            v.depends_on = d;
        }
    }

    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with value reference `vr` (numbered 1..=len, in order).
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        let i = (vr as usize).checked_sub(1)?;
        self.vars.get(i).filter(|v| v.vr == vr)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// 1-based index in ModelVariables (equal to the value reference).
    pub fn index_of(&self, vr: u32) -> usize {
        vr as usize
    }

    /// Sets the parameter `name` from its text form (`3.5`, `20`, `true`)
    /// in `machine`, checking the declared type but not the range: the
    /// machine is validated once all parameters are set. For tools and
    /// tests that take parameters by their FMU names.
    pub fn set_parameter_text(
        &self,
        machine: &mut Machine,
        name: &str,
        text: &str,
    ) -> Result<(), String> {
        let var = self
            .by_name(name)
            .filter(|v| v.causality == Causality::Parameter)
            .ok_or_else(|| format!("{name}: no such parameter"))?;
        let text = text.trim();
        let value = match var.ty {
            VarType::Real => text.parse().map(Value::Real).ok(),
            VarType::Integer => text.parse().map(Value::Integer).ok(),
            VarType::Boolean => match text {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
        }
        .ok_or_else(|| format!("{name}: '{text}' is not a {}", var.ty.xml_name()))?;
        if write_parameter(machine, var.binding, value) {
            Ok(())
        } else {
            Err(format!("{name}: not a parameter of this machine"))
        }
    }

    /// Every output, in table order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// Every parameter, in table order.
    pub fn parameters(&self) -> impl Iterator<Item = &Variable> {
        self.vars
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
    }
}

/// The torque that holds the machine at rest under `T_init` (FMU.md):
/// unwinder `-R0*T_init`, rewinder `+R0*T_init`, driven rolls 0.
pub fn holding_torque(machine: &Machine, roll: usize) -> f64 {
    let r = &machine.rolls[roll];
    match r.kind {
        RollKind::Unwinder => -r.R0 * machine.parameters.T_init,
        RollKind::Rewinder => r.R0 * machine.parameters.T_init,
        _ => 0.0,
    }
}

/// Start values of the inputs of `machine`.
pub fn start_inputs(machine: &Machine) -> InputValues {
    let mut u = InputValues::zeros(machine.rolls.len(), machine.spans.len());
    for k in 0..machine.rolls.len() {
        if machine.rolls[k].kind.has_motor() {
            u.tau[k] = holding_torque(machine, k);
        }
    }
    u.v_ref = machine.parameters.v0;
    u
}

/// Current value of a parameter binding in `machine`.
pub fn read_parameter(m: &Machine, binding: Binding) -> Option<Value> {
    use MachineField as MF;
    use Value::*;
    let p = &m.parameters;
    Some(match binding {
        Binding::Machine(f) => match f {
            MF::N => Integer(p.n),
            MF::TUnwind => Real(p.T_unwind),
            MF::TInit => Real(p.T_init),
            MF::V0 => Real(p.v0),
            MF::ControlMode => Integer(p.control_mode),
            MF::Lambda => Real(p.lambda),
            MF::R2rCoupled => Boolean(p.r2r_coupled),
            MF::InertiaRateTerm => Boolean(p.inertia_rate_term),
            MF::RadiusCoupling => Boolean(p.radius_coupling),
            MF::FrictionEps => Real(p.friction_eps),
            MF::Rtol => Real(p.rtol),
        },
        Binding::Web(f) => Real(match f {
            WebField::E => m.web.E,
            WebField::H => m.web.h,
            WebField::B => m.web.b,
            WebField::Rho => m.web.rho,
            WebField::D => m.web.D,
            WebField::AirD => m.web.d,
        }),
        Binding::Roll(k, f) => {
            let r = m.rolls.get(k)?;
            Real(match f {
                RollField::R0 => r.R0,
                RollField::E => r.e,
                RollField::C => r.C,
                RollField::Bv => r.b_v,
                RollField::Rc => r.Rc?,
                RollField::RhoR => r.rho_r?,
                RollField::W => r.W?,
                RollField::JRoll => r.J_roll?,
            })
        }
        Binding::Span(i, f) => {
            let s = m.spans.get(i)?;
            match f {
                SpanField::L => Real(s.L),
                SpanField::A0 => Real(s.a0),
                SpanField::A0Mode => Integer(s.a0_mode),
                SpanField::B0 => Real(s.b0),
                SpanField::Gv => Real(s.g_v),
                SpanField::Gc => Real(s.g_c),
                SpanField::XProbe => Real(s.x_probe),
            }
        }
        _ => return None,
    })
}

/// Writes a parameter binding into `machine`; the caller has checked type
/// and range. Returns false for a binding that is not a parameter.
pub fn write_parameter(m: &mut Machine, binding: Binding, value: Value) -> bool {
    use MachineField as MF;
    let p = &mut m.parameters;
    let real = value.to_f64();
    let int = match value {
        Value::Integer(i) => i,
        _ => real as i64,
    };
    let boolean = real != 0.0;
    match binding {
        Binding::Machine(f) => match f {
            MF::N => p.n = int,
            MF::TUnwind => p.T_unwind = real,
            MF::TInit => p.T_init = real,
            MF::V0 => p.v0 = real,
            MF::ControlMode => p.control_mode = int,
            MF::Lambda => p.lambda = real,
            MF::R2rCoupled => p.r2r_coupled = boolean,
            MF::InertiaRateTerm => p.inertia_rate_term = boolean,
            MF::RadiusCoupling => p.radius_coupling = boolean,
            MF::FrictionEps => p.friction_eps = real,
            MF::Rtol => p.rtol = real,
        },
        Binding::Web(f) => match f {
            WebField::E => m.web.E = real,
            WebField::H => m.web.h = real,
            WebField::B => m.web.b = real,
            WebField::Rho => m.web.rho = real,
            WebField::D => m.web.D = real,
            WebField::AirD => m.web.d = real,
        },
        Binding::Roll(k, f) => {
            let Some(r) = m.rolls.get_mut(k) else {
                return false;
            };
            match f {
                RollField::R0 => r.R0 = real,
                RollField::E => r.e = real,
                RollField::C => r.C = real,
                RollField::Bv => r.b_v = real,
                RollField::Rc => r.Rc = Some(real),
                RollField::RhoR => r.rho_r = Some(real),
                RollField::W => r.W = Some(real),
                RollField::JRoll => r.J_roll = Some(real),
            }
        }
        Binding::Span(i, f) => {
            let Some(s) = m.spans.get_mut(i) else {
                return false;
            };
            match f {
                SpanField::L => s.L = real,
                SpanField::A0 => s.a0 = real,
                SpanField::A0Mode => s.a0_mode = int,
                SpanField::B0 => s.b0 = real,
                SpanField::Gv => s.g_v = real,
                SpanField::Gc => s.g_c = real,
                SpanField::XProbe => s.x_probe = real,
            }
        }
        _ => return false,
    }
    true
}

/// Current value of an input binding.
pub fn read_input(u: &InputValues, binding: Binding) -> Option<f64> {
    match binding {
        Binding::Tau(k) => u.tau.get(k).copied(),
        Binding::Disturbance(i) => u.disturbance.get(i).copied(),
        Binding::VRef => Some(u.v_ref),
        _ => None,
    }
}

/// Mutable slot of an input binding.
pub fn input_slot(u: &mut InputValues, binding: Binding) -> Option<&mut f64> {
    match binding {
        Binding::Tau(k) => u.tau.get_mut(k),
        Binding::Disturbance(i) => u.disturbance.get_mut(i),
        Binding::VRef => Some(&mut u.v_ref),
        _ => None,
    }
}

/// Current value of an output binding.
pub fn read_output(out: &Outputs, binding: Binding) -> Option<Value> {
    match binding {
        Binding::SpanOut(i, o) => {
            let s = out.spans.get(i)?;
            Some(match o {
                SpanOutput::T => Value::Real(s.T),
                SpanOutput::V => Value::Real(s.v),
                SpanOutput::VStar => Value::Real(s.v_star),
                SpanOutput::W25 => Value::Real(s.w_25),
                SpanOutput::W50 => Value::Real(s.w_50),
                SpanOutput::W75 => Value::Real(s.w_75),
                SpanOutput::WProbe => Value::Real(s.w_probe),
                SpanOutput::W50Rel => Value::Real(s.w_50_rel),
                SpanOutput::E => Value::Real(s.E),
                SpanOutput::F1 => Value::Real(s.f1),
                SpanOutput::Slack => Value::Boolean(s.slack),
            })
        }
        Binding::RollOut(k, o) => {
            let r = out.rolls.get(k)?;
            Some(Value::Real(match o {
                RollOutput::Omega => r.omega,
                RollOutput::Theta => r.theta,
                RollOutput::R => r.R,
                RollOutput::J => r.J,
                RollOutput::V => r.V,
                RollOutput::TauMotor => r.tau_motor,
            }))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_vrs_sequential() {
        for name in ["one_span", "two_span", "uflex"] {
            let m = Machine::preset(name).expect("preset");
            let t = VariableTable::new(&m);
            let mut names: Vec<&str> = t.variables().iter().map(|v| v.name.as_str()).collect();
            let n = names.len();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), n, "{name}: duplicate variable names");
            for (i, v) in t.variables().iter().enumerate() {
                assert_eq!(v.vr as usize, i + 1);
                assert_eq!(t.get(v.vr), Some(v));
                if v.causality != Causality::Output {
                    assert!(v.start.is_some(), "{} has no start", v.name);
                }
                if let Some(u) = v.unit {
                    assert!(UNITS.iter().any(|(n, _)| *n == u), "unit {u} undeclared");
                }
            }
        }
    }

    #[test]
    fn holding_torques_and_roundtrip_of_parameters() {
        let m = Machine::preset("two_span").expect("preset");
        let t = VariableTable::new(&m);
        let tau = |n: &str| match t.by_name(n).and_then(|v| v.start) {
            Some(Value::Real(x)) => x,
            other => panic!("{n}: {other:?}"),
        };
        assert_eq!(tau("unwinder.tau"), -0.15 * 30.0);
        assert_eq!(tau("rewinder.tau"), 0.04 * 30.0);
        assert!(t.by_name("idler.tau").is_none());
        assert!(t.by_name("idler.J_roll").is_some());
        assert!(t.by_name("idler.Rc").is_none());
        let mut m2 = m.clone();
        for v in t.parameters() {
            let value = read_parameter(&m, v.binding).expect("value");
            assert!(write_parameter(&mut m2, v.binding, value));
        }
        assert_eq!(m2, m);
    }

    #[test]
    fn ranges_describe_their_bounds() {
        assert_eq!(
            Range::POSITIVE.violation(0.0).as_deref(),
            Some("must be > 0")
        );
        assert_eq!(Range::POSITIVE.violation(1e-300), None);
        assert_eq!(
            Range::UNIT_INTERVAL.violation(1.5).as_deref(),
            Some("must be in [0, 1]")
        );
        assert_eq!(
            Range::OPEN_UNIT_INTERVAL.violation(1.0).as_deref(),
            Some("must be in (0, 1)")
        );
        assert_eq!(
            Range::closed(2.0, 5000.0).violation(1.0).as_deref(),
            Some("must be in [2, 5000]")
        );
    }
}

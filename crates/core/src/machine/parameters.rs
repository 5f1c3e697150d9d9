//! The parameter rows: every parameter of a machine declared once, with its
//! name, type, unit, range, variability, description and accessor into the
//! [`Machine`]. Validation (`validate.rs`), the variable table
//! (`crate::interface`), get/set in every interface, modelDescription.xml
//! and documentation/index.html all derive from [`PARAMETERS`]; a range
//! lives here and nowhere else. docs/architecture.md shows how to add one.

use super::row::Row;
use super::value::{Range, Value, VarType, Variability, WrongType};
use super::{brake, line_rows, traction};
use super::{ControlMode, DancerType, FieldError, Machine, Roll, Span, StringModel};
use crate::solver::Method;

/// Which rolls a roll parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rolls {
    All,
    /// Unwinder and rewinder (core geometry).
    Winders,
    /// Idlers, dancers and driven rolls (constant inertia).
    Others,
    /// Every roll of a machine with geometry (LINES.md §1).
    Geometry,
    /// Dancers of either kind (LINES.md §2).
    Dancers,
    LinearDancers,
    PendulumDancers,
    /// Rolls with a load cell (LINES.md §4).
    LoadCells,
    /// Rolls with a friction coefficient `mu` (LINES.md §3).
    Traction,
    /// Rolls that give `beta` (traction without geometry).
    WrapAngle,
    /// Rolls with a breakaway torque `C_static` (MODEL.md §2).
    Braked,
}

impl Rolls {
    pub fn contains(self, roll: &Roll) -> bool {
        let kind = roll.kind;
        match self {
            Rolls::All => true,
            Rolls::Winders => kind.is_winder(),
            Rolls::Others => !kind.is_winder(),
            Rolls::Geometry => roll.has_geometry_keys(),
            Rolls::Dancers => roll.is_dancer(),
            Rolls::LinearDancers => roll.dancer_type() == Some(DancerType::Linear),
            Rolls::PendulumDancers => roll.dancer_type() == Some(DancerType::Pendulum),
            Rolls::LoadCells => roll.has_load_cell(),
            Rolls::Traction => roll.has_traction(),
            Rolls::WrapAngle => roll.beta.is_some(),
            Rolls::Braked => roll.has_brake(),
        }
    }
}

type Set<T> = fn(&mut T, Value) -> Result<(), WrongType>;
/// A roll parameter's writer.
pub type SetRoll = Set<Roll>;

/// Where a parameter lives: its owner and how to read and write it there.
/// Roll getters return `None` for an optional field a description leaves
/// out (validation says which are required).
#[derive(Clone, Copy)]
pub enum Access {
    /// Machine level; the row's name is the variable's name (`n`, `web.E`).
    Machine(fn(&Machine) -> Value, Set<Machine>),
    /// Machine level, in the table only where the getter gives a value
    /// (`web.sigma_break` when given, `gravity` with dancers).
    MachineIf(fn(&Machine) -> Option<Value>, Set<Machine>),
    /// One per roll of the set, named `<roll>.<name>`.
    Roll(RollAccess),
    /// One per span, named `span[i].<name>`.
    Span(fn(&Span) -> Value, Set<Span>),
}

/// A roll parameter's rolls and accessor.
#[derive(Clone, Copy)]
pub struct RollAccess {
    pub rolls: Rolls,
    /// A winder's own description, where it differs (`R0`).
    pub winder_description: Option<&'static str>,
    pub get: fn(&Roll) -> Option<Value>,
    pub set: Set<Roll>,
}

const fn roll(rolls: Rolls, get: fn(&Roll) -> Option<Value>, set: Set<Roll>) -> Access {
    Access::Roll(RollAccess {
        rolls,
        winder_description: None,
        get,
        set,
    })
}

/// One parameter's facts: the crate's one row type ([`Row`]) with the
/// machine's accessor.
pub type ParameterRow = Row<Access>;

/// One parameter of one machine: row `row` of [`PARAMETERS`], for roll or
/// span `at` (0 for machine-level rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ParamRef {
    pub row: usize,
    pub at: usize,
}

impl ParamRef {
    pub fn row(self) -> &'static ParameterRow {
        &PARAMETERS[self.row]
    }
}

const TUNABLE: Variability = Variability::Tunable;
const P: Range = Range::POSITIVE;
const NN: Range = Range::NON_NEGATIVE;

/// A row with the common defaults (a fixed Real of no range); each entry
/// below overrides what differs.
const fn row(name: &'static str, unit: &'static str, access: Access) -> ParameterRow {
    super::row::parameter(name, unit, access)
}

/// `n`: its range is that of every grid (`layout_of` in r2r-interface).
pub const N: ParameterRow = ParameterRow {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(2.0, 5000.0),
    description: "grid intervals per span",
    ..row(
        "n",
        "",
        Access::Machine(
            |m| Value::Integer(m.parameters.n),
            |m, v| v.integer().map(|x| m.parameters.n = x),
        ),
    )
};

/// `string_model`: its range is that of [`StringModel`]'s integers.
pub const STRING_MODEL: ParameterRow = ParameterRow {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(0.0, (StringModel::ALL.len() - 1) as f64),
    description: "string discretisation: 0 the grid of n intervals per span, 1 K sine modes per span on the span's length (docs/model.md, The modal string)",
    ..row(
        "string_model",
        "",
        Access::Machine(
            |m| Value::Integer(m.parameters.string_model.index()),
            |m, v| {
                // The range is checked before any write: the index exists.
                let i = usize::try_from(v.integer()?).unwrap_or(0);
                m.parameters.string_model = StringModel::ALL[i.min(StringModel::ALL.len() - 1)];
                Ok(())
            },
        ),
    )
};

/// `K`: its range is that of every modal string (`layout_of` in r2r-interface).
pub const K: ParameterRow = ParameterRow {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(1.0, 200.0),
    description: "sine modes per span of the modal string (string_model = 1)",
    ..row(
        "K",
        "",
        Access::Machine(
            |m| Value::Integer(m.parameters.K),
            |m, v| v.integer().map(|x| m.parameters.K = x),
        ),
    )
};

/// `control_mode`: its range is that of [`ControlMode`]'s integers.
pub const CONTROL_MODE: ParameterRow = ParameterRow {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(0.0, (ControlMode::ALL.len() - 1) as f64),
    variability: TUNABLE,
    description: "0: external motor torques <roll>.tau, 1: speed regulation to v_ref",
    ..row(
        "control_mode",
        "",
        Access::Machine(
            |m| Value::Integer(m.parameters.control_mode.index()),
            |m, v| {
                // The range is checked before any write: the index exists.
                let i = usize::try_from(v.integer()?).unwrap_or(0);
                m.parameters.control_mode = ControlMode::ALL[i.min(ControlMode::ALL.len() - 1)];
                Ok(())
            },
        ),
    )
};

/// `rtol`: its rule is also the importer's tolerance's ([`tolerance_refusal`]).
pub const RTOL: ParameterRow = ParameterRow {
    range: Range::OPEN_UNIT_INTERVAL,
    description: "integrator relative tolerance (the importer's tolerance replaces it when given)",
    ..row(
        "rtol",
        "1",
        Access::Machine(
            |m| Value::Real(m.parameters.rtol),
            |m, v| v.real().map(|x| m.parameters.rtol = x),
        ),
    )
};

/// `integrator`: one index per [`Method::ALL`].
pub const INTEGRATOR: ParameterRow = ParameterRow {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(0.0, (Method::ALL.len() - 1) as f64),
    description: "integration method: 0 RK4(3) (results independent of the communication step), 1 Dormand-Prince 5(4) (fewer evaluations at tight tolerances; its fast axial modes may then depend on the communication step), 2 Verner 6(5) (6th order, stable on the imaginary axis almost as far as RK4: on coarse string grids fewer evaluations and much smaller errors; on fine grids, n = 200, the top string mode holds its step and it needs more)",
    ..row(
        "integrator",
        "",
        Access::Machine(
            |m| Value::Integer(m.parameters.integrator),
            |m, v| v.integer().map(|x| m.parameters.integrator = x),
        ),
    )
};

/// `lambda`: shared by the speed-law FMU.
pub const LAMBDA: ParameterRow = ParameterRow {
    range: NN,
    variability: TUNABLE,
    description: "speed-error decay rate of the speed regulation",
    ..row(
        "lambda",
        "1/s",
        Access::Machine(
            |m| Value::Real(m.parameters.lambda),
            |m, v| v.real().map(|x| m.parameters.lambda = x),
        ),
    )
};

/// `friction_eps`: shared by the speed-law FMU.
pub const FRICTION_EPS: ParameterRow = ParameterRow {
    range: P,
    description: "regularisation of sgn(Omega) in the Coulomb friction",
    ..row(
        "friction_eps",
        "rad/s",
        Access::Machine(
            |m| Value::Real(m.parameters.friction_eps),
            |m, v| v.real().map(|x| m.parameters.friction_eps = x),
        ),
    )
};

/// `inertia_rate_term`: shared by the speed-law FMU.
pub const INERTIA_RATE_TERM: ParameterRow = ParameterRow {
    ty: VarType::Boolean,
    unit: None,
    description: "true keeps the seed's -(dJ/dt)*Omega term in the winder equations",
    ..row(
        "inertia_rate_term",
        "",
        Access::Machine(
            |m| Value::Boolean(m.parameters.inertia_rate_term),
            |m, v| v.boolean().map(|x| m.parameters.inertia_rate_term = x),
        ),
    )
};

/// `<roll>.C`: shared by the speed-law FMU for its motor rolls.
pub const COULOMB_FRICTION: ParameterRow = ParameterRow {
    range: NN,
    variability: TUNABLE,
    description: "Coulomb friction torque",
    ..row(
        "C",
        "N.m",
        roll(
            Rolls::All,
            |r| Some(Value::Real(r.C)),
            |r, v| v.real().map(|x| r.C = x),
        ),
    )
};

/// `<roll>.b_v`: shared by the speed-law FMU for its motor rolls.
pub const VISCOUS_FRICTION: ParameterRow = ParameterRow {
    range: NN,
    variability: TUNABLE,
    description: "viscous friction coefficient",
    ..row(
        "b_v",
        "N.m.s/rad",
        roll(
            Rolls::All,
            |r| Some(Value::Real(r.b_v)),
            |r, v| v.real().map(|x| r.b_v = x),
        ),
    )
};

/// Every parameter, in the order of the variable table: machine rows, then
/// per roll (web order) the roll rows, then per span the span rows.
pub static PARAMETERS: [ParameterRow; 67] = [
    N,
    ParameterRow {
        range: NN,
        description: "wound-in tension of the unwind roll (tension of the web entering span 1)",
        ..row(
            "T_unwind",
            "N",
            Access::Machine(
                |m| Value::Real(m.parameters.T_unwind),
                |m, v| v.real().map(|x| m.parameters.T_unwind = x),
            ),
        )
    },
    ParameterRow {
        description: "initial elastic tension of every span",
        ..row(
            "T_init",
            "N",
            Access::Machine(
                |m| Value::Real(m.parameters.T_init),
                |m, v| v.real().map(|x| m.parameters.T_init = x),
            ),
        )
    },
    ParameterRow {
        description: "initial surface speed of every roll",
        ..row(
            "v0",
            "m/s",
            Access::Machine(
                |m| Value::Real(m.parameters.v0),
                |m, v| v.real().map(|x| m.parameters.v0 = x),
            ),
        )
    },
    CONTROL_MODE,
    LAMBDA,
    ParameterRow {
        ty: VarType::Boolean,
        unit: None,
        description: "true: coupled roll/tension dynamics; false: prescribed transport at v_ref",
        ..row(
            "r2r_coupled",
            "",
            Access::Machine(
                |m| Value::Boolean(m.parameters.r2r_coupled),
                |m, v| v.boolean().map(|x| m.parameters.r2r_coupled = x),
            ),
        )
    },
    INERTIA_RATE_TERM,
    ParameterRow {
        ty: VarType::Boolean,
        unit: None,
        description: "winder contact points move with the radius",
        ..row(
            "radius_coupling",
            "",
            Access::Machine(
                |m| Value::Boolean(m.parameters.radius_coupling),
                |m, v| v.boolean().map(|x| m.parameters.radius_coupling = x),
            ),
        )
    },
    FRICTION_EPS,
    RTOL,
    INTEGRATOR,
    line_rows::GRAVITY,
    STRING_MODEL,
    K,
    // The web.
    ParameterRow {
        range: P,
        description: "Young's modulus of the web",
        ..row(
            "web.E",
            "Pa",
            Access::Machine(
                |m| Value::Real(m.web.E),
                |m, v| v.real().map(|x| m.web.E = x),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "web thickness",
        ..row(
            "web.h",
            "m",
            Access::Machine(
                |m| Value::Real(m.web.h),
                |m, v| v.real().map(|x| m.web.h = x),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "web width",
        ..row(
            "web.b",
            "m",
            Access::Machine(
                |m| Value::Real(m.web.b),
                |m, v| v.real().map(|x| m.web.b = x),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "web density",
        ..row(
            "web.rho",
            "kg/m3",
            Access::Machine(
                |m| Value::Real(m.web.rho),
                |m, v| v.real().map(|x| m.web.rho = x),
            ),
        )
    },
    ParameterRow {
        range: NN,
        description: "Kelvin-Voigt material damping of the web",
        ..row(
            "web.D",
            "N.s",
            Access::Machine(
                |m| Value::Real(m.web.D),
                |m, v| v.real().map(|x| m.web.D = x),
            ),
        )
    },
    ParameterRow {
        range: NN,
        description: "transverse air damping of the web",
        ..row(
            "web.d",
            "N.s/m2",
            Access::Machine(
                |m| Value::Real(m.web.d),
                |m, v| v.real().map(|x| m.web.d = x),
            ),
        )
    },
    line_rows::SIGMA_BREAK,
    traction::SIGMA_AIR,
    traction::ETA_AIR_ROW,
    // Per roll.
    ParameterRow {
        range: P,
        description: "radius",
        ..row(
            "R0",
            "m",
            Access::Roll(RollAccess {
                rolls: Rolls::All,
                winder_description: Some("initial radius"),
                get: |r| Some(Value::Real(r.R0)),
                set: |r, v| v.real().map(|x| r.R0 = x),
            }),
        )
    },
    ParameterRow {
        range: NN,
        description: "eccentricity (out-of-roundness) of the roll",
        ..row(
            "e",
            "m",
            roll(
                Rolls::All,
                |r| Some(Value::Real(r.e)),
                |r, v| v.real().map(|x| r.e = x),
            ),
        )
    },
    COULOMB_FRICTION,
    VISCOUS_FRICTION,
    ParameterRow {
        range: P,
        description: "core radius",
        ..row(
            "Rc",
            "m",
            roll(
                Rolls::Winders,
                |r| r.Rc.map(Value::Real),
                |r, v| v.real().map(|x| r.Rc = Some(x)),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "core density",
        ..row(
            "rho_r",
            "kg/m3",
            roll(
                Rolls::Winders,
                |r| r.rho_r.map(Value::Real),
                |r, v| v.real().map(|x| r.rho_r = Some(x)),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "roll width",
        ..row(
            "W",
            "m",
            roll(
                Rolls::Winders,
                |r| r.W.map(Value::Real),
                |r, v| v.real().map(|x| r.W = Some(x)),
            ),
        )
    },
    ParameterRow {
        range: P,
        description: "moment of inertia",
        ..row(
            "J_roll",
            "kg.m2",
            roll(
                Rolls::Others,
                |r| r.J_roll.map(Value::Real),
                |r, v| v.real().map(|x| r.J_roll = Some(x)),
            ),
        )
    },
    line_rows::X,
    line_rows::Y,
    line_rows::ANGLE,
    line_rows::MASS,
    line_rows::J_ARM,
    line_rows::PIVOT_X,
    line_rows::PIVOT_Y,
    // A dancer has one of each pair: the linear's or the pendulum's unit.
    line_rows::K_D,
    line_rows::K_D_PENDULUM,
    line_rows::Q_0,
    line_rows::Q_0_PENDULUM,
    line_rows::C_D,
    line_rows::C_D_PENDULUM,
    line_rows::M_G,
    line_rows::Q_MIN,
    line_rows::Q_MIN_PENDULUM,
    line_rows::Q_MAX,
    line_rows::Q_MAX_PENDULUM,
    line_rows::Q_INIT,
    line_rows::Q_INIT_PENDULUM,
    line_rows::LOAD_CELL_ANGLE,
    line_rows::TAU_LC,
    traction::MU,
    traction::MU_K,
    traction::BETA,
    brake::C_STATIC,
    // Per span.
    ParameterRow {
        range: P,
        description: "free length of the span",
        ..row(
            "L",
            "m",
            Access::Span(|s| Value::Real(s.L), |s, v| v.real().map(|x| s.L = x)),
        )
    },
    ParameterRow {
        description: "initial displacement amplitude a0*sin(a0_mode*pi*x/L)",
        ..row(
            "a0",
            "m",
            Access::Span(|s| Value::Real(s.a0), |s, v| v.real().map(|x| s.a0 = x)),
        )
    },
    ParameterRow {
        ty: VarType::Integer,
        unit: None,
        range: Range::at_least(1.0),
        description: "mode number of the initial displacement",
        ..row(
            "a0_mode",
            "",
            Access::Span(
                |s| Value::Integer(s.a0_mode),
                |s, v| v.integer().map(|x| s.a0_mode = x),
            ),
        )
    },
    ParameterRow {
        description: "initial velocity amplitude b0*exp(x/L)*sin(pi*x/L)",
        ..row(
            "b0",
            "m/s",
            Access::Span(|s| Value::Real(s.b0), |s, v| v.real().map(|x| s.b0 = x)),
        )
    },
    ParameterRow {
        range: NN,
        description: "boundary-control gain on the transport speed (downstream end)",
        ..row(
            "g_v",
            "1",
            Access::Span(|s| Value::Real(s.g_v), |s, v| v.real().map(|x| s.g_v = x)),
        )
    },
    ParameterRow {
        range: NN,
        description: "boundary-control gain on the wave speed (downstream end)",
        ..row(
            "g_c",
            "1",
            Access::Span(|s| Value::Real(s.g_c), |s, v| v.real().map(|x| s.g_c = x)),
        )
    },
    ParameterRow {
        range: NN,
        description: "boundary-control gain on the transport speed (upstream end)",
        ..row(
            "g_v_up",
            "1",
            Access::Span(
                |s| Value::Real(s.g_v_up),
                |s, v| v.real().map(|x| s.g_v_up = x),
            ),
        )
    },
    ParameterRow {
        range: NN,
        description: "boundary-control gain on the wave speed (upstream end)",
        ..row(
            "g_c_up",
            "1",
            Access::Span(
                |s| Value::Real(s.g_c_up),
                |s, v| v.real().map(|x| s.g_c_up = x),
            ),
        )
    },
    ParameterRow {
        range: Range::UNIT_INTERVAL,
        variability: TUNABLE,
        description: "position of the movable displacement sensor, fraction of L",
        ..row(
            "x_probe",
            "1",
            Access::Span(
                |s| Value::Real(s.x_probe),
                |s, v| v.real().map(|x| s.x_probe = x),
            ),
        )
    },
];

/// Why the importer's tolerance `rtol` may not replace the `rtol`
/// parameter (the rule of [`RTOL`]), or `None`: for `fmi2SetupExperiment`
/// and [`crate::simulation::Simulation::new`].
pub fn tolerance_refusal(rtol: f64) -> Option<String> {
    RTOL.refusal(Value::Real(rtol))
}

/// The row named `name` (`rtol`, `web.E`, `R0` for every roll's `R0`).
pub fn parameter_row(name: &str) -> Option<&'static ParameterRow> {
    PARAMETERS.iter().find(|r| r.name == name)
}

/// One parameter of a machine, resolved: its reference, name and row.
#[derive(Debug, Clone)]
pub struct Parameter {
    pub at: ParamRef,
    pub name: String,
    pub row: &'static ParameterRow,
    /// The row's description for this roll (winders may differ).
    pub description: &'static str,
}

impl Machine {
    /// Every parameter of this machine, in table order.
    pub fn parameter_list(&self) -> Vec<Parameter> {
        let mut out = Vec::new();
        let mut push = |row: usize, at: usize, name: String, description| {
            out.push(Parameter {
                at: ParamRef { row, at },
                name,
                row: &PARAMETERS[row],
                description,
            })
        };
        for (i, r) in PARAMETERS.iter().enumerate() {
            match r.access {
                Access::Machine(..) => push(i, 0, r.name.to_string(), r.description),
                Access::MachineIf(get, _) if get(self).is_some() => {
                    push(i, 0, r.name.to_string(), r.description)
                }
                _ => {}
            }
        }
        for (k, roll) in self.rolls.iter().enumerate() {
            for (i, r) in PARAMETERS.iter().enumerate() {
                if let Access::Roll(a) = r.access {
                    if a.rolls.contains(roll) {
                        let d = match a.winder_description {
                            Some(w) if roll.kind.is_winder() => w,
                            _ => r.description,
                        };
                        push(i, k, format!("{}.{}", roll.name, r.name), d);
                    }
                }
            }
        }
        for k in 0..self.spans.len() {
            for (i, r) in PARAMETERS.iter().enumerate() {
                if let Access::Span(..) = r.access {
                    push(
                        i,
                        k,
                        format!("{}.{}", Machine::span_name(k), r.name),
                        r.description,
                    );
                }
            }
        }
        out
    }

    /// The value of parameter `p`; `None` when the machine has no such roll
    /// or span, or leaves that optional field out.
    pub fn parameter(&self, p: ParamRef) -> Option<Value> {
        match p.row().access {
            Access::Machine(get, _) => Some(get(self)),
            Access::MachineIf(get, _) => get(self),
            Access::Roll(a) => self.rolls.get(p.at).and_then(a.get),
            Access::Span(get, _) => self.spans.get(p.at).map(get),
        }
    }

    /// Name of parameter `p` in this machine (`span[2].L`).
    pub fn parameter_name(&self, p: ParamRef) -> String {
        let r = p.row();
        match r.access {
            Access::Machine(..) | Access::MachineIf(..) => r.name.to_string(),
            Access::Roll(..) => match self.rolls.get(p.at) {
                Some(roll) => format!("{}.{}", roll.name, r.name),
                None => format!("roll[{}].{}", p.at + 1, r.name),
            },
            Access::Span(..) => format!("{}.{}", Machine::span_name(p.at), r.name),
        }
    }

    /// Writes parameter `p` after checking the value against its row (type,
    /// finiteness, range). Rules between fields are checked by
    /// [`Machine::validate`].
    pub fn set_parameter(&mut self, p: ParamRef, value: Value) -> Result<(), FieldError> {
        let r = p.row();
        let refuse = |m: &Machine, reason: String| FieldError::new(m.parameter_name(p), reason);
        r.check(&self.parameter_name(p), value)?;
        let missing = || "this machine has no such roll or span".to_string();
        let written = match r.access {
            Access::Machine(_, set) | Access::MachineIf(_, set) => set(self, value),
            Access::Roll(a) => match self.rolls.get_mut(p.at) {
                Some(roll) if a.rolls.contains(roll) => (a.set)(roll, value),
                Some(_) => return Err(refuse(self, "not a parameter of this kind of roll".into())),
                None => return Err(refuse(self, missing())),
            },
            Access::Span(_, set) => match self.spans.get_mut(p.at) {
                Some(span) => set(span, value),
                None => return Err(refuse(self, missing())),
            },
        };
        written.map_err(|e| refuse(self, e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_within_an_owner_and_types_match_the_accessors() {
        let m = Machine::preset("uflex").expect("preset");
        let list = m.parameter_list();
        let mut names: Vec<&str> = list.iter().map(|p| p.name.as_str()).collect();
        let n = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n);
        for p in &list {
            let v = m.parameter(p.at).expect(&p.name);
            assert_eq!(v.ty(), p.row.ty, "{}", p.name);
            assert_eq!(m.parameter_name(p.at), p.name);
        }
    }
}

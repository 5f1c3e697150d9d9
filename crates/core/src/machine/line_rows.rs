//! The parameter rows of the real line (LINES.md §1, §2, §4, §5, §6): each
//! key of a roll's geometry, dancer and load cell, and the web's breaking
//! stress and gravity, with unit, range, variability and documentation.
//! They appear in a machine's table only where its description uses them
//! ([`super::Rolls`], [`super::Access::MachineIf`]), so a machine without
//! these keys has the table it had before. `wrap` and `dancer` are no rows:
//! like `kind` they choose the line's structure, not a value.

use super::parameters::{Access, ParameterRow, RollAccess, Rolls};
use super::value::{Range, Value, VarType, Variability};

pub(super) const fn row(name: &'static str, unit: &'static str, access: Access) -> ParameterRow {
    super::row::parameter(name, unit, access)
}

pub(super) const fn on(
    rolls: Rolls,
    get: fn(&super::Roll) -> Option<Value>,
    set: super::parameters::SetRoll,
) -> Access {
    Access::Roll(RollAccess {
        rolls,
        winder_description: None,
        get,
        set,
    })
}

macro_rules! real_key {
    ($field:ident) => {
        (
            |r: &super::Roll| r.$field.map(Value::Real),
            |r: &mut super::Roll, v: Value| v.real().map(|x| r.$field = Some(x)),
        )
    };
}

macro_rules! roll_row {
    ($name:literal, $unit:literal, $rolls:expr, $field:ident, $range:expr, $var:expr, $doc:literal) => {
        ParameterRow {
            range: $range,
            variability: $var,
            description: $doc,
            ..row($name, $unit, {
                let (get, set) = real_key!($field);
                on($rolls, get, set)
            })
        }
    };
}

/// A dancer key with a default: the table shows the value in effect.
macro_rules! defaulted_row {
    ($name:literal, $unit:literal, $rolls:expr, $field:ident, $default:expr, $range:expr, $var:expr, $doc:literal) => {
        ParameterRow {
            range: $range,
            variability: $var,
            description: $doc,
            ..row(
                $name,
                $unit,
                on(
                    $rolls,
                    |r| Some(Value::Real(r.$field.unwrap_or_else(|| $default(r)))),
                    |r, v| v.real().map(|x| r.$field = Some(x)),
                ),
            )
        }
    };
}

/// A linear dancer's row as a pendulum has it: the same key and field,
/// with the unit of an angle where the linear one has a length (`q` is the
/// arm's angle, LINES.md §2), so an importer shows and converts it right.
const fn pendulum(
    row: ParameterRow,
    unit: &'static str,
    description: &'static str,
) -> ParameterRow {
    let access = match row.access {
        Access::Roll(a) => Access::Roll(RollAccess {
            rolls: Rolls::PendulumDancers,
            ..a
        }),
        // Evaluated at compile time: a misuse does not build.
        _ => panic!("pendulum(): a roll's row"),
    };
    ParameterRow {
        unit: Some(unit),
        description,
        access,
        ..row
    }
}

const FIXED: Variability = Variability::Fixed;
const TUNABLE: Variability = Variability::Tunable;

fn zero(_: &super::Roll) -> f64 {
    0.0
}

pub const X: ParameterRow = roll_row!(
    "x",
    "m",
    Rolls::Geometry,
    x,
    Range::NONE,
    FIXED,
    "x of the roll's centre (a dancer's: at q = 0) in the schematic's plane"
);
pub const Y: ParameterRow = roll_row!(
    "y",
    "m",
    Rolls::Geometry,
    y,
    Range::NONE,
    FIXED,
    "y of the roll's centre (y up; a dancer's: at q = 0)"
);
pub const ANGLE: ParameterRow = roll_row!(
    "angle",
    "deg",
    Rolls::LinearDancers,
    angle,
    Range::NONE,
    FIXED,
    "direction u = (cos, sin) of the linear dancer's guide, degrees from the x axis"
);
pub const MASS: ParameterRow = roll_row!(
    "M",
    "kg",
    Rolls::LinearDancers,
    M,
    Range::POSITIVE,
    FIXED,
    "moving mass of the linear dancer (carriage and roll)"
);
pub const J_ARM: ParameterRow = roll_row!(
    "J_arm",
    "kg.m2",
    Rolls::PendulumDancers,
    J_arm,
    Range::POSITIVE,
    FIXED,
    "inertia of the pendulum dancer about its pivot, roll included"
);
pub const PIVOT_X: ParameterRow = roll_row!(
    "pivot_x",
    "m",
    Rolls::PendulumDancers,
    pivot_x,
    Range::NONE,
    FIXED,
    "x of the pendulum's pivot"
);
pub const PIVOT_Y: ParameterRow = roll_row!(
    "pivot_y",
    "m",
    Rolls::PendulumDancers,
    pivot_y,
    Range::NONE,
    FIXED,
    "y of the pendulum's pivot"
);
pub const K_D: ParameterRow = defaulted_row!(
    "k_d",
    "N/m",
    Rolls::LinearDancers,
    k_d,
    zero,
    Range::NON_NEGATIVE,
    TUNABLE,
    "dancer spring stiffness along the guide"
);
pub const K_D_PENDULUM: ParameterRow =
    pendulum(K_D, "N.m/rad", "dancer spring stiffness about the pivot");
pub const Q_0: ParameterRow = defaulted_row!(
    "q_0",
    "m",
    Rolls::LinearDancers,
    q_0,
    zero,
    Range::NONE,
    TUNABLE,
    "the spring's free position"
);
pub const Q_0_PENDULUM: ParameterRow = pendulum(Q_0, "rad", "the spring's free angle");
pub const C_D: ParameterRow = defaulted_row!(
    "c_d",
    "N.s/m",
    Rolls::LinearDancers,
    c_d,
    zero,
    Range::NON_NEGATIVE,
    TUNABLE,
    "dancer damper along the guide"
);
pub const C_D_PENDULUM: ParameterRow = pendulum(C_D, "N.m.s/rad", "dancer damper about the pivot");
pub const M_G: ParameterRow = defaulted_row!(
    "m_g",
    "kg",
    Rolls::Dancers,
    m_g,
    super::Roll::gravity_mass,
    Range::NON_NEGATIVE,
    FIXED,
    "the mass gravity acts on (default M for a linear dancer, 0 for a pendulum)"
);
pub const Q_MIN: ParameterRow = roll_row!(
    "q_min",
    "m",
    Rolls::LinearDancers,
    q_min,
    Range::NONE,
    FIXED,
    "lower end stop of the dancer"
);
pub const Q_MIN_PENDULUM: ParameterRow =
    pendulum(Q_MIN, "rad", "lower end stop of the arm's angle");
pub const Q_MAX: ParameterRow = roll_row!(
    "q_max",
    "m",
    Rolls::LinearDancers,
    q_max,
    Range::NONE,
    FIXED,
    "upper end stop of the dancer"
);
pub const Q_MAX_PENDULUM: ParameterRow =
    pendulum(Q_MAX, "rad", "upper end stop of the arm's angle");
pub const Q_INIT: ParameterRow = defaulted_row!(
    "q_init",
    "m",
    Rolls::LinearDancers,
    q_init,
    zero,
    Range::NONE,
    FIXED,
    "start position of the dancer, between the stops"
);
pub const Q_INIT_PENDULUM: ParameterRow = pendulum(
    Q_INIT,
    "rad",
    "start angle of the arm from rest, between the stops",
);
pub const LOAD_CELL_ANGLE: ParameterRow = roll_row!(
    "load_cell_angle",
    "deg",
    Rolls::LoadCells,
    load_cell_angle,
    Range::NONE,
    FIXED,
    "the load cell's measuring axis, degrees from the x axis"
);
pub const TAU_LC: ParameterRow = defaulted_row!(
    "tau_lc",
    "s",
    Rolls::LoadCells,
    tau_lc,
    zero,
    Range::NON_NEGATIVE,
    FIXED,
    "first-order lag of the load cell and its amplifier (0: none)"
);

/// `web.sigma_break`: in the table when the description gives it.
pub const SIGMA_BREAK: ParameterRow = ParameterRow {
    range: Range::POSITIVE,
    description: "breaking stress of the web: a span whose transmitted tension reaches sigma_break*A breaks (LINES.md §5)",
    ..row(
        "web.sigma_break",
        "Pa",
        Access::MachineIf(
            |m| m.web.sigma_break.map(Value::Real),
            |m, v| v.real().map(|x| m.web.sigma_break = Some(x)),
        ),
    )
};

/// `gravity`: in the table of a machine with dancers.
pub const GRAVITY: ParameterRow = ParameterRow {
    ty: VarType::Boolean,
    unit: None,
    description: "gravity acts on the dancers (m_g*g along the guide)",
    ..row(
        "gravity",
        "",
        Access::MachineIf(
            |m| (m.dancers().next().is_some()).then(|| Value::Boolean(m.gravity_on())),
            |m, v| v.boolean().map(|x| m.parameters.gravity = Some(x)),
        ),
    )
};

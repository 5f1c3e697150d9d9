//! The output rows (FMU.md "Outputs", LINES.md §2, §4, §5): one [`Row`]
//! per output of a span, of a roll, of a dancer and of a load cell, whose
//! access is its typed key (`r2r_core::model::SpanOutput`, `RollOutput`,
//! `DancerOutput`, `LoadCellOutput`): the key owns the name and the
//! accessor into [`Outputs`], the row the unit and the description.

use super::table::Binding;
use r2r_core::machine::row::{flag, output};
use r2r_core::machine::{DancerType, Range, Row, Value, VarType, Variability};
use r2r_core::model::{
    DancerOutput, LoadCellOutput, Outputs, RollOutput, SpanOutput, TractionOutput,
};

/// Where a roll output lives: its key, and whether only rolls with a motor
/// have it (`tau_motor`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RollOutputAccess {
    pub key: RollOutput,
    pub motor_only: bool,
}

const fn span(key: SpanOutput, unit: &'static str, description: &'static str) -> Row<SpanOutput> {
    Row {
        description,
        ..output(key.name(), unit, key)
    }
}

const fn roll(
    key: RollOutput,
    unit: &'static str,
    description: &'static str,
) -> Row<RollOutputAccess> {
    Row {
        description,
        ..output(
            key.name(),
            unit,
            RollOutputAccess {
                key,
                motor_only: false,
            },
        )
    }
}

/// Every output of a span, in table order (that of [`SpanOutput::ALL`]).
pub static SPAN_OUTPUTS: [Row<SpanOutput>; 11] = [
    span(SpanOutput::T, "N", "transmitted tension"),
    span(SpanOutput::V, "m/s", "transport speed"),
    span(
        SpanOutput::VStar,
        "1",
        "dimensionless speed abs(v)/max(c, 1e-9 m/s); >= 1 is supercritical",
    ),
    span(
        SpanOutput::W25,
        "m",
        "transverse displacement at x = 0.25 L",
    ),
    span(SpanOutput::W50, "m", "transverse displacement at x = 0.5 L"),
    span(
        SpanOutput::W75,
        "m",
        "transverse displacement at x = 0.75 L",
    ),
    span(
        SpanOutput::WProbe,
        "m",
        "transverse displacement at x = x_probe*L",
    ),
    span(
        SpanOutput::W50Rel,
        "m",
        "mid-span displacement relative to the chord between the contact points",
    ),
    span(SpanOutput::E, "J", "vibration energy of the span"),
    span(
        SpanOutput::F1,
        "Hz",
        "first natural frequency at the current v, T (0 when slack or supercritical)",
    ),
    Row {
        description: "true while the span carries no tension",
        ..flag(SpanOutput::Slack.name(), SpanOutput::Slack)
    },
];

/// Every output of a roll, in table order (that of [`RollOutput::ALL`]).
pub static ROLL_OUTPUTS: [Row<RollOutputAccess>; 6] = [
    roll(RollOutput::Omega, "rad/s", "angular speed"),
    roll(RollOutput::Theta, "rad", "angle turned since the start"),
    roll(RollOutput::R, "m", "radius"),
    roll(RollOutput::J, "kg.m2", "moment of inertia"),
    roll(RollOutput::V, "m/s", "surface speed R*omega"),
    Row {
        access: RollOutputAccess {
            key: RollOutput::TauMotor,
            motor_only: true,
        },
        ..roll(RollOutput::TauMotor, "N.m", "motor torque actually applied")
    },
];

/// `span[i].broken` (LINES.md §5): in the table of a machine whose web can
/// break (`web.sigma_break` given), after the span's `slack`.
pub static SPAN_BROKEN: Row<SpanOutput> = Row {
    description: "true once the span has broken (its tension reached web.sigma_break*A): it carries no tension from then on; only fmi2Reset undoes it",
    ..flag(SpanOutput::Broken.name(), SpanOutput::Broken)
};

const fn dancer(
    key: DancerOutput,
    unit: &'static str,
    description: &'static str,
) -> Row<DancerOutput> {
    Row {
        description,
        ..output(key.name(), unit, key)
    }
}

/// `<dancer>.at_stop`, either kind of dancer.
const AT_STOP: Row<DancerOutput> = Row {
    ty: VarType::Integer,
    unit: None,
    range: Range::closed(-1.0, 1.0),
    variability: Variability::Discrete,
    description: "-1 held at the stop q_min, 0 free, +1 held at q_max",
    ..output(DancerOutput::AtStop.name(), "", DancerOutput::AtStop)
};

/// Every output of a linear dancer (q in m along its guide), in table
/// order (that of [`DancerOutput::ALL`]).
pub static LINEAR_DANCER_OUTPUTS: [Row<DancerOutput>; 4] = [
    dancer(
        DancerOutput::Q,
        "m",
        "position of the dancer along its guide u, from its rest centre",
    ),
    dancer(
        DancerOutput::QDot,
        "m/s",
        "speed of the dancer along its guide",
    ),
    dancer(
        DancerOutput::FWeb,
        "N",
        "the web's force on the roll along the guide u (F_web . dc/dq)",
    ),
    AT_STOP,
];

/// Every output of a pendulum dancer (q the arm's angle from rest, ccw),
/// in table order.
pub static PENDULUM_DANCER_OUTPUTS: [Row<DancerOutput>; 4] = [
    dancer(
        DancerOutput::Q,
        "rad",
        "angle of the dancer's arm from rest, ccw positive",
    ),
    dancer(
        DancerOutput::QDot,
        "rad/s",
        "angular speed of the dancer's arm",
    ),
    dancer(
        DancerOutput::FWeb,
        "N.m",
        "the web's torque on the arm about its pivot (F_web . dc/dq)",
    ),
    AT_STOP,
];

/// The output rows of a dancer of type `t`.
pub fn dancer_outputs(t: DancerType) -> &'static [Row<DancerOutput>; 4] {
    match t {
        DancerType::Linear => &LINEAR_DANCER_OUTPUTS,
        DancerType::Pendulum => &PENDULUM_DANCER_OUTPUTS,
    }
}

const fn cell(key: LoadCellOutput, description: &'static str) -> Row<LoadCellOutput> {
    Row {
        description,
        ..output(key.name(), "N", key)
    }
}

/// Every output of a load cell (LINES.md §4), in table order (that of
/// [`LoadCellOutput::ALL`]).
pub static LOAD_CELL_OUTPUTS: [Row<LoadCellOutput>; 4] = [
    cell(
        LoadCellOutput::Fx,
        "x component of the web's force on the roll",
    ),
    cell(
        LoadCellOutput::Fy,
        "y component of the web's force on the roll",
    ),
    cell(
        LoadCellOutput::Flc,
        "the web's force along the load cell's axis (load_cell_angle), after its lag tau_lc",
    ),
    cell(
        LoadCellOutput::TInd,
        "the tension an indicator calibrated for equal tensions shows: F_lc/|(d_out - d_in).a|",
    ),
];

/// Every output of a roll with traction (LINES.md §3), in table order
/// (that of [`TractionOutput::ALL`]; `h_air` only with air entrainment).
pub static TRACTION_OUTPUTS: [Row<TractionOutput>; 4] = [
    Row {
        description: "the web's speed over the roll: its surface speed R*omega while the web sticks",
        ..output(TractionOutput::VWeb.name(), "m/s", TractionOutput::VWeb)
    },
    Row {
        ty: VarType::Integer,
        unit: None,
        range: Range::closed(-1.0, 1.0),
        variability: Variability::Discrete,
        description: "0 the web sticks, +1 it slips with the roll faster than the web, -1 slower (a braked idler)",
        ..output(TractionOutput::Slip.name(), "", TractionOutput::Slip)
    },
    Row {
        description: "the friction coefficient in use: mu sticking, mu_k slipping, scaled by the air film where air entrainment is on",
        ..output(TractionOutput::MuEff.name(), "1", TractionOutput::MuEff)
    },
    Row {
        description: "thickness of the entrained air film 0.643*R*(6*eta_air*U/T_w)^(2/3) (Knox and Sweeney)",
        ..output(TractionOutput::HAir.name(), "m", TractionOutput::HAir)
    },
];

/// Current value of an output binding; `dancers` and `cells` are the roll
/// indices of the machine's dancers and load cells in web order (its
/// [`crate::VariableTable`] keeps them), since [`Outputs`] keeps their
/// outputs one per dancer or cell while a binding names the roll.
pub(crate) fn read_output(
    out: &Outputs,
    binding: Binding,
    dancers: &[usize],
    cells: &[usize],
    traction: &[usize],
) -> Option<Value> {
    match binding {
        Binding::SpanOut(i, o) => Some(o.get(out.spans.get(i)?)),
        Binding::RollOut(k, o) => Some(o.get(out.rolls.get(k)?)),
        Binding::DancerOut(k, o) => {
            let d = dancers.iter().position(|&j| j == k)?;
            Some(o.get(out.dancers.get(d)?))
        }
        Binding::CellOut(k, o) => {
            let c = cells.iter().position(|&j| j == k)?;
            Some(o.get(out.load_cells.get(c)?))
        }
        Binding::TractionOut(k, o) => {
            let j = traction.iter().position(|&j| j == k)?;
            Some(o.get(out.traction.get(j)?))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rows follow the keys' order, and take their names from them.
    #[test]
    fn rows_are_in_key_order() {
        for (r, k) in SPAN_OUTPUTS.iter().zip(SpanOutput::ALL) {
            assert_eq!((r.access, r.name), (k, k.name()));
        }
        for (r, k) in ROLL_OUTPUTS.iter().zip(RollOutput::ALL) {
            assert_eq!((r.access.key, r.name), (k, k.name()));
        }
        assert_eq!(SPAN_OUTPUTS.len(), SpanOutput::ALL.len());
        assert_eq!(ROLL_OUTPUTS.len(), RollOutput::ALL.len());
        for rows in [&LINEAR_DANCER_OUTPUTS, &PENDULUM_DANCER_OUTPUTS] {
            for (r, k) in rows.iter().zip(DancerOutput::ALL) {
                assert_eq!((r.access, r.name), (k, k.name()));
            }
        }
        for (r, k) in LOAD_CELL_OUTPUTS.iter().zip(LoadCellOutput::ALL) {
            assert_eq!((r.access, r.name), (k, k.name()));
        }
        assert_eq!(SPAN_BROKEN.name, SpanOutput::Broken.name());
        for (r, k) in TRACTION_OUTPUTS.iter().zip(TractionOutput::ALL) {
            assert_eq!((r.access, r.name), (k, k.name()));
        }
    }
}

//! The output rows (FMU.md "Outputs"): one [`Row`] per output of a span
//! and of a roll, whose access is its typed key (`r2r_core::model::
//! SpanOutput`, `RollOutput`): the key owns the name and the accessor into
//! [`Outputs`], the row the unit and the description.

use super::table::Binding;
use r2r_core::machine::row::{flag, output};
use r2r_core::machine::{Row, Value};
use r2r_core::model::{Outputs, RollOutput, SpanOutput};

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

/// Current value of an output binding.
pub fn read_output(out: &Outputs, binding: Binding) -> Option<Value> {
    match binding {
        Binding::SpanOut(i, o) => Some(o.get(out.spans.get(i)?)),
        Binding::RollOut(k, o) => Some(o.get(out.rolls.get(k)?)),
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
    }
}

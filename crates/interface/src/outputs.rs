//! The output rows (FMU.md "Outputs"): one declaration per output of a
//! span and of a roll, with its accessor into [`Outputs`].

use super::table::Binding;
use r2r_core::machine::{Value, VarType};
use r2r_core::model::{Outputs, RollOutputs, SpanOutputs};

/// The outputs of a span; the discriminant is the row's index in
/// [`SPAN_OUTPUTS`].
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

/// The outputs of a roll; the discriminant is the row's index in
/// [`ROLL_OUTPUTS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollOutput {
    Omega,
    Theta,
    R,
    J,
    V,
    TauMotor,
}

/// One output of each span or each roll.
#[derive(Clone, Copy)]
pub struct OutputRow<K, T> {
    pub key: K,
    /// The name's last part: `span[i].<name>`, `<roll>.<name>`.
    pub name: &'static str,
    pub ty: VarType,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// Only rolls with a motor have it (`tau_motor`).
    pub motor_only: bool,
    pub get: fn(&T) -> Value,
}

const fn real<K, T>(
    key: K,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    get: fn(&T) -> Value,
) -> OutputRow<K, T> {
    OutputRow {
        key,
        name,
        ty: VarType::Real,
        unit: Some(unit),
        description,
        motor_only: false,
        get,
    }
}

/// Every output of a span, in table order.
pub static SPAN_OUTPUTS: [OutputRow<SpanOutput, SpanOutputs>; 11] = [
    real(SpanOutput::T, "T", "N", "transmitted tension", |s| {
        Value::Real(s.T)
    }),
    real(SpanOutput::V, "v", "m/s", "transport speed", |s| {
        Value::Real(s.v)
    }),
    real(
        SpanOutput::VStar,
        "v_star",
        "1",
        "dimensionless speed abs(v)/max(c, 1e-9 m/s); >= 1 is supercritical",
        |s| Value::Real(s.v_star),
    ),
    real(
        SpanOutput::W25,
        "w_25",
        "m",
        "transverse displacement at x = 0.25 L",
        |s| Value::Real(s.w_25),
    ),
    real(
        SpanOutput::W50,
        "w_50",
        "m",
        "transverse displacement at x = 0.5 L",
        |s| Value::Real(s.w_50),
    ),
    real(
        SpanOutput::W75,
        "w_75",
        "m",
        "transverse displacement at x = 0.75 L",
        |s| Value::Real(s.w_75),
    ),
    real(
        SpanOutput::WProbe,
        "w_probe",
        "m",
        "transverse displacement at x = x_probe*L",
        |s| Value::Real(s.w_probe),
    ),
    real(
        SpanOutput::W50Rel,
        "w_50_rel",
        "m",
        "mid-span displacement relative to the chord between the contact points",
        |s| Value::Real(s.w_50_rel),
    ),
    real(
        SpanOutput::E,
        "E",
        "J",
        "vibration energy of the span",
        |s| Value::Real(s.E),
    ),
    real(
        SpanOutput::F1,
        "f1",
        "Hz",
        "first natural frequency at the current v, T (0 when slack or supercritical)",
        |s| Value::Real(s.f1),
    ),
    OutputRow {
        key: SpanOutput::Slack,
        name: "slack",
        ty: VarType::Boolean,
        unit: None,
        description: "true while the span carries no tension",
        motor_only: false,
        get: |s| Value::Boolean(s.slack),
    },
];

/// Every output of a roll, in table order.
pub static ROLL_OUTPUTS: [OutputRow<RollOutput, RollOutputs>; 6] = [
    real(RollOutput::Omega, "omega", "rad/s", "angular speed", |r| {
        Value::Real(r.omega)
    }),
    real(
        RollOutput::Theta,
        "theta",
        "rad",
        "angle turned since the start",
        |r| Value::Real(r.theta),
    ),
    real(RollOutput::R, "R", "m", "radius", |r| Value::Real(r.R)),
    real(RollOutput::J, "J", "kg.m2", "moment of inertia", |r| {
        Value::Real(r.J)
    }),
    real(RollOutput::V, "V", "m/s", "surface speed R*omega", |r| {
        Value::Real(r.V)
    }),
    OutputRow {
        motor_only: true,
        ..real(
            RollOutput::TauMotor,
            "tau_motor",
            "N.m",
            "motor torque actually applied",
            |r| Value::Real(r.tau_motor),
        )
    },
];

/// Current value of an output binding.
pub fn read_output(out: &Outputs, binding: Binding) -> Option<Value> {
    match binding {
        Binding::SpanOut(i, o) => Some((SPAN_OUTPUTS[o as usize].get)(out.spans.get(i)?)),
        Binding::RollOut(k, o) => Some((ROLL_OUTPUTS[o as usize].get)(out.rolls.get(k)?)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_index_their_rows() {
        for (i, r) in SPAN_OUTPUTS.iter().enumerate() {
            assert_eq!(r.key as usize, i, "{}", r.name);
        }
        for (i, r) in ROLL_OUTPUTS.iter().enumerate() {
            assert_eq!(r.key as usize, i, "{}", r.name);
        }
    }
}

//! The continuous states of Model Exchange as variables: one row per entry
//! of the state vector (`r2r_core::model::StateLayout`, MODEL.md §4) and one
//! for its time derivative. Names follow the layout: `state.<roll>.theta`,
//! `state.<roll>.Omega`, `state.span[i].T_elastic`, `state.span[i].w[j]`,
//! `state.span[i].wdot[j]`, `state.span[i].w_end`, and `der(<state>)`.

use r2r_core::machine::{Machine, Value, N};
use r2r_core::model::layout::StateLayout;

/// One state of the layout: its name, the units of it and of its
/// derivative, and what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct StateRow {
    pub name: String,
    pub unit: &'static str,
    pub der_unit: &'static str,
    pub description: String,
}

/// The layout of `machine` as it is set (None when `n` is outside its
/// range; the machine's validation names the field then).
pub fn layout_of(machine: &Machine) -> Option<StateLayout> {
    // The range is the `n` row's, written there once.
    let n = machine.parameters.n;
    if N.refusal(Value::Integer(n)).is_some() {
        return None;
    }
    Some(StateLayout::new(machine, usize::try_from(n).ok()?))
}

/// Every state of `machine`, in state-vector order (empty if `n` is out of
/// range).
pub fn state_rows(machine: &Machine) -> Vec<StateRow> {
    let Some(l) = layout_of(machine) else {
        return Vec::new();
    };
    let mut rows = vec![
        StateRow {
            name: String::new(),
            unit: "1",
            der_unit: "1",
            description: String::new(),
        };
        l.len()
    ];
    let mut put = |j: usize, name: String, unit, der_unit, description: String| {
        rows[j] = StateRow {
            name,
            unit,
            der_unit,
            description,
        };
    };
    for (k, r) in machine.rolls.iter().enumerate() {
        put(
            l.theta(k),
            format!("state.{}.theta", r.name),
            "rad",
            "rad/s",
            format!("angle of roll {} (MODEL.md §4)", r.name),
        );
        put(
            l.omega(k),
            format!("state.{}.Omega", r.name),
            "rad/s",
            "rad/s2",
            format!("angular speed of roll {} (MODEL.md §4)", r.name),
        );
    }
    for (i, b) in l.strings.iter().enumerate() {
        let span = Machine::span_name(i);
        put(
            l.tension(i),
            format!("state.{span}.T_elastic"),
            "N",
            "N/s",
            format!("elastic tension of {span} (MODEL.md §4)"),
        );
        for j in 1..l.n {
            put(
                b.w + j - 1,
                format!("state.{span}.w[{j}]"),
                "m",
                "m/s",
                format!("transverse displacement of {span} at grid node {j}"),
            );
            put(
                b.wdot + j - 1,
                format!("state.{span}.wdot[{j}]"),
                "m/s",
                "m/s2",
                format!("transverse velocity of {span} at grid node {j}"),
            );
        }
        if let Some(e) = b.w_end {
            put(
                e,
                format!("state.{span}.w_end"),
                "m",
                "m/s",
                format!("downstream end displacement of {span} (boundary control)"),
            );
        }
    }
    rows
}

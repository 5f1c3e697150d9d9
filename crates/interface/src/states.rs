//! The continuous states of Model Exchange as variables: one row per entry
//! of the state vector (`r2r_core::model::StateLayout`, MODEL.md §4) and one
//! for its time derivative. Names follow the layout: `state.<roll>.theta`,
//! `state.<roll>.Omega`, `state.span[i].T_elastic`, `state.span[i].w[j]`,
//! `state.span[i].wdot[j]`, `state.span[i].w_end`, `state.span[i].z_0`,
//! `state.<dancer>.q`, `state.<dancer>.qdot`, `state.<roll>.F_lc` (a load
//! cell with a lag), and `der(<state>)`. A modal string has
//! `state.span[i].w_mode[k]`, `state.span[i].wdot_mode[k]`, `k = 1..K`, in
//! place of the grid nodes.

use r2r_core::machine::row::parameter;
use r2r_core::machine::{
    Causality, DancerType, Machine, Range, Row, Value, VarType, Variability, K, N,
};
use r2r_core::model::layout::StateLayout;
use r2r_core::model::Owner;

/// Where a state's row applies: each roll's or each span's, at each
/// interior grid node (`[j]`) or once; and its derivative's unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateSlot {
    pub of: Owner,
    pub per_node: bool,
    pub der_unit: &'static str,
}

const fn state(
    name: &'static str,
    unit: &'static str,
    der_unit: &'static str,
    of: Owner,
    per_node: bool,
    description: &'static str,
) -> Row<StateSlot> {
    Row {
        causality: Causality::Local,
        variability: Variability::Continuous,
        description,
        ..parameter(
            name,
            unit,
            StateSlot {
                of,
                per_node,
                der_unit,
            },
        )
    }
}

/// The rows of the states (the one row type, `Row`): `{item}` in a
/// description is the roll's or span's name, `{node}` the grid node. The
/// real line's (LINES.md §2, §4) follow the thesis line's, as in the layout:
/// a dancer's coordinate in its own units (linear m, pendulum rad), a load
/// cell's lagged force.
pub static STATES: [Row<StateSlot>; 14] = [
    state(
        "theta",
        "rad",
        "rad/s",
        Owner::Roll,
        false,
        "angle of roll {item} (MODEL.md §4)",
    ),
    state(
        "Omega",
        "rad/s",
        "rad/s2",
        Owner::Roll,
        false,
        "angular speed of roll {item} (MODEL.md §4)",
    ),
    state(
        "T_elastic",
        "N",
        "N/s",
        Owner::Span,
        false,
        "elastic tension of {item} (MODEL.md §4)",
    ),
    state(
        "w",
        "m",
        "m/s",
        Owner::Span,
        true,
        "transverse displacement of {item} at grid node {node}",
    ),
    state(
        "wdot",
        "m/s",
        "m/s2",
        Owner::Span,
        true,
        "transverse velocity of {item} at grid node {node}",
    ),
    state(
        "w_end",
        "m",
        "m/s",
        Owner::Span,
        false,
        "downstream end displacement of {item} (boundary control)",
    ),
    state(
        "z_0",
        "m",
        "m/s",
        Owner::Span,
        false,
        "upstream end's control displacement of {item} (upstream boundary control)",
    ),
    state(
        "q",
        "m",
        "m/s",
        Owner::Roll,
        false,
        "position along its guide of the linear dancer on roll {item} (LINES.md §2)",
    ),
    state(
        "qdot",
        "m/s",
        "m/s2",
        Owner::Roll,
        false,
        "speed along its guide of the linear dancer on roll {item}",
    ),
    state(
        "q",
        "rad",
        "rad/s",
        Owner::Roll,
        false,
        "arm angle of the pendulum dancer on roll {item} (LINES.md §2)",
    ),
    state(
        "qdot",
        "rad/s",
        "rad/s2",
        Owner::Roll,
        false,
        "arm angular speed of the pendulum dancer on roll {item}",
    ),
    state(
        "F_lc",
        "N",
        "N/s",
        Owner::Roll,
        false,
        "lagged force of the load cell on {item} (LINES.md §4)",
    ),
    state(
        "w_mode",
        "m",
        "m/s",
        Owner::Span,
        true,
        "sine coefficient {node} of the transverse displacement of {item} beyond the line between its end nodes (modal string, docs/model.md)",
    ),
    state(
        "wdot_mode",
        "m/s",
        "m/s2",
        Owner::Span,
        true,
        "sine coefficient {node} of the transverse velocity of {item} (modal string, docs/model.md)",
    ),
];

/// One state of the layout, its row expanded: its name, the units of it
/// and of its derivative, and what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct StateRow {
    pub name: String,
    /// The row's facts (a continuous local Real of no range); the
    /// derivative shares them.
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub range: Range,
    pub unit: &'static str,
    pub der_unit: &'static str,
    pub description: String,
}

/// The layout of `machine` as it is set (None when `n` is outside its
/// range; the machine's validation names the field then).
pub fn layout_of(machine: &Machine) -> Option<StateLayout> {
    // The range is the `n` row's, written there once.
    let n = machine.parameters.n;
    if N.refusal(Value::Integer(n)).is_some()
        || K.refusal(Value::Integer(machine.parameters.K)).is_some()
    {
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
            ty: VarType::Real,
            causality: Causality::Local,
            variability: Variability::Continuous,
            range: Range::NONE,
            unit: "1",
            der_unit: "1",
            description: String::new(),
        };
        l.len()
    ];
    // Row `r` of STATES for item `at` (roll or span) at grid node `node`,
    // into entry `j` of the state vector.
    let mut put = |j: usize, r: usize, at: usize, node: usize| {
        let row = &STATES[r];
        let item = match row.access.of {
            Owner::Roll => machine.rolls[at].name.clone(),
            _ => Machine::span_name(at),
        };
        let mut name = format!(
            "state.{}",
            row.access.of.variable_name(machine, at, row.name)
        );
        if row.access.per_node {
            name.push_str(&format!("[{node}]"));
        }
        rows[j] = StateRow {
            name,
            ty: row.ty,
            causality: row.causality,
            variability: row.variability,
            range: row.range,
            unit: row.unit.unwrap_or("1"),
            der_unit: row.access.der_unit,
            description: row
                .description
                .replace("{item}", &item)
                .replace("{node}", &node.to_string()),
        };
    };
    for k in 0..machine.rolls.len() {
        put(l.theta(k), 0, k, 0);
        put(l.omega(k), 1, k, 0);
    }
    for (i, b) in l.strings.iter().enumerate() {
        put(l.tension(i), 2, i, 0);
        // Grid nodes 1..n-1, or modes 1..K (rows 12, 13).
        let (w_row, nodes) = match l.modes {
            None => (3, l.n - 1),
            Some(k) => (12, k),
        };
        for j in 1..=nodes {
            put(b.w + j - 1, w_row, i, j);
            put(b.wdot + j - 1, w_row + 1, i, j);
        }
        if let Some(e) = b.w_end {
            put(e, 5, i, 0);
        }
        if let Some(z) = b.w_start {
            put(z, 6, i, 0);
        }
    }
    for (&q, k) in l.dancers.iter().zip(machine.dancers()) {
        let r = match machine.rolls[k].dancer_type() {
            Some(DancerType::Pendulum) => 9,
            _ => 7,
        };
        put(q, r, k, 0);
        put(q + 1, r + 1, k, 0);
    }
    for (f, k) in l.cells.iter().zip(machine.load_cells()) {
        if let Some(f) = *f {
            put(f, 11, k, 0);
        }
    }
    rows
}

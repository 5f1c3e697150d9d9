//! The variable table of one machine: every parameter, input and output
//! with its value reference (1, 2, ... in table order), type, causality,
//! variability, unit, start, range, description and binding, derived from
//! the rows. No row is written here.

use super::dependencies::direct_dependencies;
use super::inputs::INPUTS;
use super::outputs::{
    dancer_outputs, LOAD_CELL_OUTPUTS, ROLL_OUTPUTS, SPAN_BROKEN, SPAN_OUTPUTS, TRACTION_OUTPUTS,
};
pub use r2r_core::machine::Causality;
use r2r_core::machine::{Machine, ParamRef, Range, Value, VarType, Variability};
use r2r_core::model::{
    start_inputs, DancerOutput, InputKind, LoadCellOutput, OutputKey, Outputs, Owner, RollOutput,
    SpanOutput, TractionOutput,
};

/// Where a variable's value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// A parameter of the machine.
    Parameter(ParamRef),
    /// An input: its kind and the roll or span (0 for `v_ref`).
    Input(InputKind, usize),
    SpanOut(usize, SpanOutput),
    RollOut(usize, RollOutput),
    /// An output of the dancer or the load cell on roll `k` (LINES.md §2, §4).
    DancerOut(usize, DancerOutput),
    CellOut(usize, LoadCellOutput),
    /// An output of the traction roll `k` (LINES.md §3).
    TractionOut(usize, TractionOutput),
    /// A variable of a hosted component (`crate::component`): its row.
    Component(usize),
    /// Entry of the state vector (`r2r_core::model::layout`).
    State(usize),
    /// Time derivative of that entry.
    Derivative(usize),
}

impl From<OutputKey> for Binding {
    fn from(k: OutputKey) -> Binding {
        match k {
            OutputKey::Span(i, o) => Binding::SpanOut(i, o),
            OutputKey::Roll(k, o) => Binding::RollOut(k, o),
            OutputKey::Dancer(k, o) => Binding::DancerOut(k, o),
            OutputKey::LoadCell(k, o) => Binding::CellOut(k, o),
            OutputKey::Traction(k, o) => Binding::TractionOut(k, o),
        }
    }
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
    /// (outputs only; declared in `dependencies.rs`).
    pub depends_on: Vec<u32>,
    /// For a derivative: the value reference of its state.
    pub derivative_of: Option<u32>,
}

/// The variable table of one machine.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableTable {
    vars: Vec<Variable>,
    /// The roll indices of the machine's dancers and load cells, in web
    /// order: where their outputs sit in `Outputs` ([`Self::read_output`]).
    dancers: Vec<usize>,
    cells: Vec<usize>,
    /// The traction rolls' indices, in web order.
    traction: Vec<usize>,
}

impl VariableTable {
    /// The table of `machine`: parameters (start values from the machine),
    /// inputs (start values from [`start_inputs`]), outputs, numbered 1, 2,
    /// ... in that order.
    pub fn new(machine: &Machine) -> VariableTable {
        let mut vars: Vec<Variable> = Vec::new();
        let mut push = |name: String,
                        ty: VarType,
                        causality: Causality,
                        variability: Variability,
                        unit: Option<&'static str>,
                        start: Option<Value>,
                        range: Range,
                        description: &str,
                        binding: Binding| {
            let vr = vars.len() as u32 + 1;
            vars.push(Variable {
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
                derivative_of: None,
            });
        };

        for p in machine.parameter_list() {
            let r = p.row;
            push(
                p.name,
                r.ty,
                r.causality,
                r.variability,
                r.unit,
                machine.parameter(p.at),
                r.range,
                p.description,
                Binding::Parameter(p.at),
            );
        }

        let start = start_inputs(machine);
        for row in &INPUTS {
            let kind = row.access;
            let items: Vec<usize> = match kind.owner() {
                // The FMU has the torques of the rolls with a motor only,
                // and a dancer's loading where its kind applies.
                Owner::Roll => (0..machine.rolls.len())
                    .filter(|&k| match kind {
                        InputKind::Torque => machine.rolls[k].kind.has_motor(),
                        _ => kind.applies(machine, k),
                    })
                    .collect(),
                Owner::Span => (0..machine.spans.len()).collect(),
                Owner::Machine => vec![0],
            };
            for at in items {
                let binding = Binding::Input(kind, at);
                push(
                    kind.owner().variable_name(machine, at, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    super::read_input(&start, binding).map(Value::Real),
                    row.range,
                    row.description,
                    binding,
                );
            }
        }

        // `broken` only where the web can break (LINES.md §5), after `slack`.
        let broken = machine.web.sigma_break.map(|_| &SPAN_BROKEN);
        for i in 0..machine.spans.len() {
            for row in SPAN_OUTPUTS.iter().chain(broken) {
                push(
                    Owner::Span.variable_name(machine, i, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    None,
                    row.range,
                    row.description,
                    Binding::SpanOut(i, row.access),
                );
            }
        }
        for (k, roll) in machine.rolls.iter().enumerate() {
            for row in ROLL_OUTPUTS
                .iter()
                .filter(|r| !r.access.motor_only || roll.kind.has_motor())
            {
                push(
                    Owner::Roll.variable_name(machine, k, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    None,
                    row.range,
                    row.description,
                    Binding::RollOut(k, row.access.key),
                );
            }
        }

        // The real line's after the thesis line's (LINES.md §2, §4), in the
        // order of `Model::output_keys`: every dancer's, then every load
        // cell's, in web order.
        for k in machine.dancers() {
            let Some(kind) = machine.rolls[k].dancer_type() else {
                continue;
            };
            for row in dancer_outputs(kind) {
                push(
                    Owner::Roll.variable_name(machine, k, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    None,
                    row.range,
                    row.description,
                    Binding::DancerOut(k, row.access),
                );
            }
        }
        for k in machine.load_cells() {
            for row in &LOAD_CELL_OUTPUTS {
                push(
                    Owner::Roll.variable_name(machine, k, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    None,
                    row.range,
                    row.description,
                    Binding::CellOut(k, row.access),
                );
            }
        }

        // Traction (LINES.md §3), after them: every traction roll's.
        for k in machine.traction_rolls() {
            for row in TRACTION_OUTPUTS
                .iter()
                .filter(|r| r.access.applies(machine))
            {
                push(
                    Owner::Roll.variable_name(machine, k, row.name),
                    row.ty,
                    row.causality,
                    row.variability,
                    row.unit,
                    None,
                    row.range,
                    row.description,
                    Binding::TractionOut(k, row.access),
                );
            }
        }

        // The continuous states, then their derivatives (Model Exchange).
        let states = super::states::state_rows(machine);
        for (j, s) in states.iter().enumerate() {
            push(
                s.name.clone(),
                s.ty,
                s.causality,
                s.variability,
                Some(s.unit),
                None,
                s.range,
                &s.description,
                Binding::State(j),
            );
        }
        for (j, s) in states.iter().enumerate() {
            push(
                format!("der({})", s.name),
                s.ty,
                s.causality,
                s.variability,
                Some(s.der_unit),
                None,
                s.range,
                &format!("time derivative of {}", s.name),
                Binding::Derivative(j),
            );
        }
        let state_vr = |j: usize| {
            vars.iter()
                .find(|v| v.binding == Binding::State(j))
                .map(|v| v.vr)
        };
        let der_of: Vec<Option<u32>> = vars
            .iter()
            .map(|v| match v.binding {
                Binding::Derivative(j) => state_vr(j),
                _ => None,
            })
            .collect();
        for (v, d) in vars.iter_mut().zip(der_of) {
            v.derivative_of = d;
        }

        let deps: Vec<Vec<u32>> = vars
            .iter()
            .map(|v| {
                let mut d: Vec<u32> = direct_dependencies(machine, v.binding)
                    .into_iter()
                    .filter_map(|b| vars.iter().find(|u| u.binding == b).map(|u| u.vr))
                    .collect();
                d.sort_unstable();
                d.dedup();
                d
            })
            .collect();
        for (v, d) in vars.iter_mut().zip(deps) {
            v.depends_on = d;
        }
        VariableTable {
            vars,
            dancers: machine.dancers().collect(),
            cells: machine.load_cells().collect(),
            traction: machine.traction_rolls().collect(),
        }
    }

    /// A table of already numbered variables (a hosted component's,
    /// `crate::component`).
    pub fn from_variables(vars: Vec<Variable>) -> VariableTable {
        VariableTable {
            vars,
            dancers: Vec::new(),
            cells: Vec::new(),
            traction: Vec::new(),
        }
    }

    /// The value of output `binding` in `out` (the outputs of this table's
    /// machine, or their derivatives); None for any other binding.
    pub fn read_output(&self, out: &Outputs, binding: Binding) -> Option<Value> {
        super::outputs::read_output(out, binding, &self.dancers, &self.cells, &self.traction)
    }

    /// Sets every variable's direct dependencies to `deps(variable)`.
    pub fn set_dependencies(&mut self, deps: impl Fn(&Variable) -> Vec<u32>) {
        for i in 0..self.vars.len() {
            let d = deps(&self.vars[i]);
            self.vars[i].depends_on = d;
        }
    }

    /// The FMU's GUID: `base` (the machine's, [`Machine::guid`], or a
    /// component's) with the declaration of every variable hashed in
    /// (name, value reference, type, causality, variability), so that a
    /// modelDescription.xml and a binary that name or number any variable
    /// differently cannot be paired, even within one crate version.
    pub fn guid(&self, base: &str) -> String {
        use sha2::{Digest, Sha256};
        let mut h = Sha256::new();
        h.update(base.as_bytes());
        for v in &self.vars {
            h.update(b"\0");
            h.update(v.name.as_bytes());
            h.update(v.vr.to_le_bytes());
            h.update(v.ty.name().as_bytes());
            h.update(v.causality.name().as_bytes());
            h.update(v.variability.name().as_bytes());
        }
        r2r_core::machine::uuid(&h.finalize())
    }

    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with value reference `vr` (numbered 1..=len, in order).
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        let i = (vr as usize).checked_sub(1)?;
        self.vars.get(i).filter(|v| v.vr == vr)
    }

    /// The variable bound to `binding`, if the FMU has it.
    pub fn by_binding(&self, binding: Binding) -> Option<&Variable> {
        self.vars.iter().find(|v| v.binding == binding)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// 1-based index in the list of variables (equal to the value reference).
    pub fn index_of(&self, vr: u32) -> usize {
        vr as usize
    }

    pub fn of_causality(&self, c: Causality) -> impl Iterator<Item = &Variable> {
        self.vars.iter().filter(move |v| v.causality == c)
    }

    /// Every output, in table order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.of_causality(Causality::Output)
    }

    /// Every input, in table order.
    pub fn inputs(&self) -> impl Iterator<Item = &Variable> {
        self.of_causality(Causality::Input)
    }

    /// Every continuous state, in state-vector order.
    pub fn states(&self) -> impl Iterator<Item = &Variable> {
        self.vars
            .iter()
            .filter(|v| matches!(v.binding, Binding::State(_)))
    }

    /// Every state derivative, in state-vector order.
    pub fn derivatives(&self) -> impl Iterator<Item = &Variable> {
        self.vars.iter().filter(|v| v.derivative_of.is_some())
    }

    /// Every parameter, in table order.
    pub fn parameters(&self) -> impl Iterator<Item = &Variable> {
        self.of_causality(Causality::Parameter)
    }
}

/// Current value of a parameter binding in `machine`.
pub fn read_parameter(m: &Machine, binding: Binding) -> Option<Value> {
    match binding {
        Binding::Parameter(p) => m.parameter(p),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::UNITS;
    use r2r_core::machine::DancerType;

    #[test]
    fn names_are_unique_and_vrs_sequential() {
        for (name, _) in r2r_core::machine::PRESETS {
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
                if matches!(v.causality, Causality::Parameter | Causality::Input) {
                    assert!(v.start.is_some(), "{} has no start", v.name);
                }
                if let Some(u) = v.unit {
                    assert!(UNITS.iter().any(|(n, _)| *n == u), "unit {u} undeclared");
                }
            }
        }
    }

    /// The start torques are the holding torques of the machine's own
    /// numbers; idlers have neither torque input nor core.
    #[test]
    fn holding_torques_are_the_start_of_the_torque_inputs() {
        let m = Machine::preset("two_span").expect("preset");
        let t = VariableTable::new(&m);
        let tau = |n: &str| match t.by_name(n).and_then(|v| v.start) {
            Some(Value::Real(x)) => x,
            other => panic!("{n}: {other:?}"),
        };
        let t_init = m.parameters.T_init;
        assert_eq!(tau("unwinder.tau"), -m.rolls[0].R0 * t_init);
        assert_eq!(tau("rewinder.tau"), m.rolls[2].R0 * t_init);
        assert!(t.by_name("idler.tau").is_none());
        assert!(t.by_name("idler.J_roll").is_some());
        assert!(t.by_name("idler.Rc").is_none());
    }

    /// The real line's variables (LINES.md §2, §4, §5): the dancer's
    /// loading input of its own kind, starting at the holding value; its
    /// outputs; the load cell's; `broken` where the web can break.
    #[test]
    fn a_dancer_line_has_its_dancer_load_cell_and_break_variables() {
        for (name, input, unit, q_unit, f_unit) in [
            ("dancer_line", "dancer.F", "N", "m", "N"),
            ("pendulum_dancer", "dancer.tau", "N.m", "rad", "N.m"),
        ] {
            let m = Machine::preset(name).expect("preset");
            let t = VariableTable::new(&m);
            let var = |n: &str| t.by_name(n).unwrap_or_else(|| panic!("{}: no {n}", m.name));
            let k = m.dancers().next().expect("a dancer");
            let v = var(input);
            assert_eq!(
                (v.causality, v.ty, v.variability, v.unit),
                (
                    Causality::Input,
                    VarType::Real,
                    Variability::Continuous,
                    Some(unit)
                ),
                "{input}"
            );
            assert_eq!(v.start, Some(Value::Real(start_inputs(&m).load[k])));
            // The holding value against the machines' own statics at rest
            // (both spans vertical, T_init each, `dc/dq` (0, -1) or (0, -0.3 m)):
            // linear F = 2*T - M*g, pendulum tau = (2*T - m_g*g)*0.3 m.
            let r = &m.rolls[k];
            let g = 9.81;
            let t_init = m.parameters.T_init;
            let expected = match r.dancer_type() {
                Some(DancerType::Linear) => 2.0 * t_init - r.gravity_mass() * g,
                _ => (2.0 * t_init - r.gravity_mass() * g) * 0.3,
            };
            let Some(Value::Real(start)) = v.start else {
                panic!("{input}: no Real start")
            };
            assert!(
                (start - expected).abs() < 1e-9 * expected.abs(),
                "{input}: {start} vs {expected}"
            );
            // The other kind's input and a motor torque are not there.
            let other = if input == "dancer.F" {
                "dancer.tau"
            } else {
                "dancer.F"
            };
            assert!(t.by_name(other).is_none(), "{other}");
            assert_eq!(
                t.inputs().filter(|v| v.name.starts_with("dancer.")).count(),
                1,
                "{}",
                m.name
            );
            for (name, ty, unit) in [
                ("dancer.q", VarType::Real, Some(q_unit)),
                ("dancer.F_web", VarType::Real, Some(f_unit)),
                ("dancer.at_stop", VarType::Integer, None),
                ("idler2.F_x", VarType::Real, Some("N")),
                ("idler2.F_y", VarType::Real, Some("N")),
                ("idler2.F_lc", VarType::Real, Some("N")),
                ("idler2.T_ind", VarType::Real, Some("N")),
            ] {
                let v = var(name);
                assert_eq!(
                    (v.causality, v.ty, v.unit),
                    (Causality::Output, ty, unit),
                    "{name}"
                );
                assert!(v.start.is_none(), "{name}");
            }
            assert!(var("dancer.qdot").unit.is_some());
            let at_stop = var("dancer.at_stop");
            assert_eq!(at_stop.variability, Variability::Discrete);
            assert_eq!(
                (at_stop.range.min, at_stop.range.max),
                (Some(-1.0), Some(1.0))
            );
            assert!(t.by_name("idler1.F_x").is_none(), "idler1 has no load cell");
            for i in 0..m.spans.len() {
                let v = var(&format!("span[{}].broken", i + 1));
                assert_eq!(
                    (v.causality, v.ty, v.variability),
                    (Causality::Output, VarType::Boolean, Variability::Discrete)
                );
            }
            // Every output of the thesis rows is there as before, and the
            // new ones follow their group: `broken` after the span's
            // `slack`, the dancer's and the cell's after every roll's.
            let names: Vec<&str> = t.outputs().map(|v| v.name.as_str()).collect();
            let at = |n: &str| names.iter().position(|x| *x == n).expect(n);
            assert_eq!(at("span[1].broken"), at("span[1].slack") + 1);
            assert!(at("dancer.q") > at("rewinder.tau_motor"));
            assert!(at("idler2.F_x") > at("dancer.at_stop"));

            let mut unbreakable = m.clone();
            unbreakable.web.sigma_break = None;
            let t = VariableTable::new(&unbreakable);
            assert!(t.variables().iter().all(|v| !v.name.ends_with(".broken")));
        }
    }

    /// Every parameter written through the table lands in its own field: a
    /// machine whose every parameter differs from the preset's is copied
    /// into the preset through the table, and the two must then be equal.
    #[test]
    fn parameters_round_trip_from_a_perturbed_machine() {
        for (name, _) in r2r_core::machine::PRESETS {
            let base = Machine::preset(name).expect("preset");
            let t = VariableTable::new(&base);
            let mut perturbed = base.clone();
            for (k, v) in t.parameters().enumerate() {
                let Binding::Parameter(p) = v.binding else {
                    panic!("{}: not a parameter binding", v.name)
                };
                // A distinct value per parameter, inside its range.
                let new = match perturbed.parameter(p).expect(&v.name) {
                    Value::Real(x) => {
                        let y = x + 1e-3 * (k + 1) as f64 * x.abs().max(1e-3);
                        Value::Real(if v.range.contains(y) { y } else { x * 0.999 })
                    }
                    Value::Integer(i) => {
                        let j = i + 1;
                        Value::Integer(if v.range.contains(j as f64) { j } else { i - 1 })
                    }
                    Value::Boolean(b) => Value::Boolean(!b),
                };
                perturbed.set_parameter(p, new).expect(&v.name);
                assert_ne!(perturbed.parameter(p), base.parameter(p), "{}", v.name);
            }
            assert_ne!(perturbed, base);
            let mut copy = base.clone();
            for v in t.parameters() {
                let value = read_parameter(&perturbed, v.binding).expect(&v.name);
                let Binding::Parameter(p) = v.binding else {
                    unreachable!()
                };
                copy.set_parameter(p, value).expect(&v.name);
            }
            assert_eq!(copy, perturbed, "{name}");
        }
    }
}

//! Components other than the plant that the same FMU library hosts
//! (docs/coupling.md): the speed law, the tension PI controller and the
//! drive of `r2r_core::controllers`, each with its variables declared once as
//! rows (`r2r_core::controllers::rows`, the crate's one [`Row`] type: name,
//! type, causality, variability, unit, range, description and the access;
//! the speed law shares the plant's own parameter rows), expanded here per
//! motor roll and span into [`Entry`]s, from which the variable table
//! (`crate`), the get/set of r2r-fmi2 and the modelDescription.xml
//! (`crate::description::component_xml`) follow. A value is checked by its
//! row alone ([`Row::check`]); the block then checks the rules between
//! fields. Which component an FMU
//! holds is named by `resources/component.toml` ([`ComponentSpec`]); the
//! machine description beside it gives the rolls and spans. No FFI here.

mod drive;
mod line;
mod state;

use crate::{Binding, Causality, Variable, VariableTable};
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::rows::{ControllerRow, Each, Item, Slot};
use r2r_core::controllers::{BlockError, LimitNotice};
use r2r_core::machine::{Machine, ParamRef, Parameter, Row, Value, VarType, Variability};

/// The file in `resources/` that names the hosted component.
pub const SPEC_FILE: &str = "component.toml";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComponentKind {
    SpeedLaw,
    TensionPi,
    Drive,
}

impl ComponentKind {
    pub const ALL: [ComponentKind; 3] = [
        ComponentKind::SpeedLaw,
        ComponentKind::TensionPi,
        ComponentKind::Drive,
    ];

    /// The name in component.toml and in the FMU's file name.
    pub fn name(self) -> &'static str {
        match self {
            ComponentKind::SpeedLaw => "speed_law",
            ComponentKind::TensionPi => "tension_pi",
            ComponentKind::Drive => "drive",
        }
    }

    /// Whether the machine's rolls decide the variables (one FMU per machine).
    pub fn per_machine(self) -> bool {
        self != ComponentKind::Drive
    }

    /// The FMU's model identifier: `r2r_<machine>_<kind>`, `r2r_drive`.
    pub fn model_identifier(self, machine: &Machine) -> String {
        if self.per_machine() {
            format!("{}_{}", machine.model_identifier(), self.name())
        } else {
            "r2r_drive".into()
        }
    }

    pub fn description(self, machine: &Machine) -> String {
        match self {
            ComponentKind::SpeedLaw => format!(
                "Computed-torque speed law (MODEL.md section 5) of the machine {} as an external controller",
                machine.name
            ),
            ComponentKind::TensionPi => format!(
                "Decentralised tension PI control of the machine {}: master roll in speed control, taper on the rewinder",
                machine.name
            ),
            ComponentKind::Drive => {
                "Motor drive: first-order current loop with torque and rate limits".into()
            }
        }
    }
}

/// The content of `resources/component.toml`: `kind = "tension_pi"`.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentSpec {
    pub kind: String,
}

impl ComponentSpec {
    /// The kind named in `text`, or why it is refused.
    pub fn parse(text: &str) -> Result<ComponentKind, String> {
        let spec: ComponentSpec = toml::from_str(text).map_err(|e| format!("{SPEC_FILE}: {e}"))?;
        ComponentKind::ALL
            .into_iter()
            .find(|k| k.name() == spec.kind)
            .ok_or_else(|| {
                format!(
                    "{SPEC_FILE}: kind = {:?} is not one of speed_law, tension_pi, drive",
                    spec.kind
                )
            })
    }

    pub fn text(kind: ComponentKind) -> String {
        format!(
            "# The component this FMU hosts (src/component/mod.rs)\nkind = \"{}\"\n",
            kind.name()
        )
    }
}

/// A controller row over `S`'s block.
type RowOf<S> = ControllerRow<<S as Hosted>::Params, <S as Hosted>::Inputs, <S as Hosted>::Outputs>;

/// Where an entry's value lives.
enum Access<S: Hosted> {
    /// A controller row (`r2r_core::controllers::rows`) over the block's
    /// parameters, inputs or outputs.
    Row(Item<S::Params, S::Inputs, S::Outputs>),
    /// A parameter of the plant that the component shares (the speed law's
    /// `lambda`, ...): the plant's own row.
    Plant(ParamRef),
    /// [`STRICT_INPUTS`]: how the FMU treats a measurement outside its
    /// range (read by the FMI layer when an input is set).
    StrictInputs,
}

/// The controllers' `strict_inputs` parameter. Masters commonly start
/// every connector at 0 before the first real values arrive (fmpy's
/// simulate_ssp does), and a radius of 0 is no measurement: by default
/// the FMU keeps the input's start value (or its last value in range) and
/// warns; with `strict_inputs = true` such a value is an error.
pub const STRICT_INPUTS: Row<()> = Row {
    ty: VarType::Boolean,
    unit: None,
    description: "true: a measurement input outside its range is refused (fmi2Error); \
                  false: it is kept at its start value or last value in range, with fmi2Warning",
    ..r2r_core::machine::row::parameter("strict_inputs", "", ())
};

/// One variable of a component: its row's facts (with the range this
/// machine gives it), its name and item, and where it lives.
pub struct Entry<S: Hosted> {
    pub name: String,
    pub row: Row<()>,
    /// Motor, span or plant-parameter index the accessor reads.
    pub at: usize,
    access: Access<S>,
}

impl<S: Hosted> Entry<S> {
    /// The entries of `groups` (rows of one kind of item each; every item's
    /// rows together, items in order), for `machine` (None: rows of one
    /// item only, the drive's), its motor rolls and the spans the block
    /// measures.
    fn expand(
        groups: &[&[RowOf<S>]],
        machine: Option<&Machine>,
        motors: &[usize],
        measured: &[usize],
    ) -> Vec<Entry<S>> {
        let mut out = Vec::new();
        for group in groups {
            let Some(first) = group.first() else { continue };
            let items: Vec<usize> = match (first.access.each, machine) {
                (Each::One, _) | (_, None) => vec![0],
                (Each::MotorRoll, _) => (0..motors.len()).collect(),
                (Each::Span, Some(m)) => (0..m.spans.len()).collect(),
                (Each::MeasuredSpan, _) => measured.to_vec(),
                (Each::Dancer, Some(m)) => (0..m.dancers().count()).collect(),
                (Each::LoadCell, Some(m)) => (0..m.load_cells().count()).collect(),
            };
            for at in items {
                for r in group.iter() {
                    let (name, range) = match machine {
                        Some(m) => (r.access.each.name(m, motors, at, r.name), r.range_in(m)),
                        None => (r.name.to_string(), r.range),
                    };
                    out.push(Entry {
                        name,
                        row: Row {
                            range,
                            ..r.with(())
                        },
                        at,
                        access: Access::Row(r.access),
                    });
                }
            }
        }
        out
    }

    /// The entry of the plant's parameter `p`, with the plant's row.
    fn plant(p: &Parameter) -> Entry<S> {
        Entry {
            name: p.name.clone(),
            row: Row {
                description: p.description,
                ..p.row.with(())
            },
            at: 0,
            access: Access::Plant(p.at),
        }
    }

    fn get(&self, d: &S) -> Value {
        match self.access {
            Access::Row(item) => match item.slot {
                Slot::Parameter(get, _) => get(d.params(), self.at),
                Slot::Input(get, _) => get(d.inputs(), self.at),
                Slot::Output(get) => get(&d.outputs(), self.at),
            },
            Access::Plant(p) => d
                .plant()
                .and_then(|m| m.parameter(p))
                .unwrap_or(Value::Real(f64::NAN)),
            Access::StrictInputs => Value::Boolean(d.strict_inputs().unwrap_or(true)),
        }
    }

    /// The entry of [`STRICT_INPUTS`] (components whose data hold it).
    fn strict_inputs() -> Entry<S> {
        Entry {
            name: STRICT_INPUTS.name.to_string(),
            row: STRICT_INPUTS,
            at: 0,
            access: Access::StrictInputs,
        }
    }

    fn settable(&self) -> bool {
        !matches!(
            self.access,
            Access::Row(Item {
                slot: Slot::Output(_),
                ..
            })
        )
    }

    /// Writes `v` (already checked against the row).
    fn set(&self, d: &mut S, v: Value) {
        match self.access {
            Access::Row(item) => match item.slot {
                Slot::Parameter(_, set) => {
                    set(d.params_mut(), self.at, v);
                    d.wrote(self.row.name);
                }
                Slot::Input(_, set) => set(d.inputs_mut(), self.at, v),
                Slot::Output(_) => {}
            },
            Access::Plant(p) => {
                if let Some(m) = d.plant_mut() {
                    // Checked against the same row before: cannot fail.
                    let _ = m.set_parameter(p, v);
                }
            }
            Access::StrictInputs => {
                if let Some(on) = d.strict_inputs_mut() {
                    *on = v == Value::Boolean(true);
                }
            }
        }
    }
}

/// Adds `entry` after the last parameter of `rows`: the table lists
/// parameters, then inputs, then outputs (docs/fmi.md).
fn push_parameter<S: Hosted>(rows: &mut Vec<Entry<S>>, entry: Entry<S>) {
    let at = rows
        .iter()
        .position(|r| r.row.causality != Causality::Parameter)
        .unwrap_or(rows.len());
    rows.insert(at, entry);
}

/// The working data of a component: its parameters and inputs, and the
/// block they make.
pub trait Hosted: Clone {
    type Params;
    type Inputs;
    type Outputs;
    fn params(&self) -> &Self::Params;
    fn params_mut(&mut self) -> &mut Self::Params;
    fn inputs(&self) -> &Self::Inputs;
    fn inputs_mut(&mut self) -> &mut Self::Inputs;
    /// The block's outputs now.
    fn outputs(&self) -> Self::Outputs;
    /// The plant description whose parameters the component shares.
    fn plant(&self) -> Option<&Machine> {
        None
    }
    fn plant_mut(&mut self) -> Option<&mut Machine> {
        None
    }
    /// After parameter `name` was written (the drive starts its command at
    /// `tau_start`).
    fn wrote(&mut self, _name: &'static str) {}
    /// [`STRICT_INPUTS`] of a component that measures the plant (None: the
    /// component has no bounded input, as the drive).
    fn strict_inputs(&self) -> Option<bool> {
        None
    }
    fn strict_inputs_mut(&mut self) -> Option<&mut bool> {
        None
    }
    /// Rebuilds or updates the block from the parameters (validated as a
    /// whole) and the inputs, at time `t0` when `restart`.
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError>;
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError>;
    fn time(&self) -> f64;
    /// The block's own state (`controllers::Block::snapshot`) as bytes
    /// (`state.rs`).
    fn write_block(&self, w: &mut Writer);
    /// Restores the block's state from [`Hosted::write_block`]'s bytes,
    /// refusing counts that are not this component's.
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError>;
}

/// What an FMU instance sees of a hosted component.
pub trait Component {
    fn kind(&self) -> ComponentKind;
    fn table(&self) -> &VariableTable;
    /// Value of the variable of value reference `vr`.
    fn get(&self, vr: u32) -> Option<Value>;
    /// Sets one variable; refused (naming it and the reason) if out of its
    /// range, or if the whole then fails validation while running.
    fn set(&mut self, vr: u32, v: Value, running: bool) -> Result<(), String>;
    /// Leaves initialization: the parameters validated as a whole, the
    /// block started at `t0`.
    fn start(&mut self, t0: f64) -> Result<(), BlockError>;
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError>;
    fn time(&self) -> f64;
    /// Back to the values loaded from the resources.
    fn reset(&mut self);
    fn boxed_clone(&self) -> Box<dyn Component + Send>;
    /// The whole state as bytes (an FMU state): the value of every
    /// parameter and input in row order, then the block's state.
    fn save(&self) -> Vec<u8>;
    /// Back to the state `bytes` of [`Component::save`]; `running`: it was
    /// taken after initialization, so the block is first rebuilt from the
    /// parameters. Nothing changes on a refusal, which says why.
    fn load(&mut self, bytes: &[u8], running: bool) -> Result<(), String>;
}

/// A component as its entries and its working data.
pub struct Table<S: Hosted> {
    kind: ComponentKind,
    rows: std::sync::Arc<Vec<Entry<S>>>,
    table: VariableTable,
    data: S,
    base: S,
}

impl<S: Hosted> Table<S> {
    fn new(kind: ComponentKind, rows: Vec<Entry<S>>, data: S) -> Table<S> {
        let vars = rows
            .iter()
            .enumerate()
            .map(|(i, r)| Variable {
                name: r.name.clone(),
                vr: i as u32 + 1,
                ty: r.row.ty,
                causality: r.row.causality,
                variability: r.row.variability,
                unit: r.row.unit,
                start: (r.row.causality != Causality::Output).then(|| r.get(&data)),
                range: r.row.range,
                description: r.row.description.to_string(),
                binding: Binding::Component(i),
                depends_on: Vec::new(),
                derivative_of: None,
            })
            .collect();
        let mut table = VariableTable::from_variables(vars);
        // Outputs feed through from every input (the laws are static in
        // their inputs; the drive's torque is a state but its limit flags
        // read the command).
        let inputs: Vec<u32> = table.inputs().map(|v| v.vr).collect();
        table.set_dependencies(|v| {
            let feeds = kind != ComponentKind::Drive || v.ty == VarType::Boolean;
            if v.causality == Causality::Output && feeds {
                inputs.clone()
            } else {
                Vec::new()
            }
        });
        Table {
            kind,
            rows: std::sync::Arc::new(rows),
            table,
            base: data.clone(),
            data,
        }
    }

    fn row(&self, vr: u32) -> Option<&Entry<S>> {
        self.rows.get((vr as usize).checked_sub(1)?)
    }

    /// The entries an importer sets (parameters and inputs): what a state
    /// holds besides the block's own.
    fn settable(&self) -> impl Iterator<Item = &Entry<S>> {
        self.rows.iter().filter(|r| r.settable())
    }

    fn read_state(&self, bytes: &[u8], running: bool) -> Result<S, String> {
        let bad = |e: CodecError| format!("the component state is {e}");
        let mut r = Reader::new(bytes);
        let mut next = self.data.clone();
        let n = r.len(9).map_err(bad)?;
        let expected = self.settable().count();
        if n != expected {
            return Err(format!(
                "the component state has {n} parameters and inputs, this component {expected}"
            ));
        }
        for row in self.settable() {
            let v = r.value().map_err(bad)?;
            if v.ty() != row.row.ty {
                return Err(format!(
                    "the component state gives {} a {}, not a {}",
                    row.name,
                    v.ty().name(),
                    row.row.ty.name()
                ));
            }
            row.set(&mut next, v);
        }
        if running {
            next.apply(Some(0.0))
                .map_err(|e| format!("the component state's parameters: {e}"))?;
        }
        next.read_block(&mut r).map_err(bad)?;
        r.finish().map_err(bad)?;
        Ok(next)
    }
}

impl<S: Hosted + Send + 'static> Component for Table<S> {
    fn kind(&self) -> ComponentKind {
        self.kind
    }
    fn table(&self) -> &VariableTable {
        &self.table
    }
    fn get(&self, vr: u32) -> Option<Value> {
        Some(self.row(vr)?.get(&self.data))
    }
    fn set(&mut self, vr: u32, v: Value, running: bool) -> Result<(), String> {
        let Some(r) = self.row(vr) else {
            return Err(format!("no variable has value reference {vr}"));
        };
        if !r.settable() {
            return Err(format!("{} is an output and cannot be set", r.name));
        }
        // The row's rule and message: type, finiteness, range.
        r.row.check(&r.name, v).map_err(|e| e.to_string())?;
        let fixed = r.row.variability == Variability::Fixed;
        if running && r.row.causality == Causality::Parameter && fixed {
            return Err(format!("{} is fixed after initialization", r.name));
        }
        let mut next = self.data.clone();
        r.set(&mut next, v);
        if running || r.row.causality == Causality::Input {
            next.apply(None).map_err(|e| e.to_string())?;
        }
        self.data = next;
        Ok(())
    }
    fn start(&mut self, t0: f64) -> Result<(), BlockError> {
        self.data.apply(Some(t0))
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.data.step(t, h)
    }
    fn time(&self) -> f64 {
        self.data.time()
    }
    fn reset(&mut self) {
        self.data = self.base.clone();
    }
    fn boxed_clone(&self) -> Box<dyn Component + Send> {
        Box::new(Table {
            kind: self.kind,
            rows: self.rows.clone(),
            table: self.table.clone(),
            data: self.data.clone(),
            base: self.base.clone(),
        })
    }
    fn save(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.len(self.settable().count());
        for row in self.settable() {
            w.value(row.get(&self.data));
        }
        self.data.write_block(&mut w);
        w.into_bytes()
    }
    fn load(&mut self, bytes: &[u8], running: bool) -> Result<(), String> {
        self.data = self.read_state(bytes, running)?;
        Ok(())
    }
}

/// The GUID of the FMU of component `kind` for `machine`, as its
/// modelDescription.xml declares it.
pub fn fmu_guid(kind: ComponentKind, machine: &Machine) -> Result<String, BlockError> {
    Ok(build(kind, machine)?.table().guid(&guid(kind, machine)))
}

/// The component `kind` for `machine`, with its default parameters.
pub fn build(
    kind: ComponentKind,
    machine: &Machine,
) -> Result<Box<dyn Component + Send>, BlockError> {
    Ok(match kind {
        ComponentKind::Drive => Box::new(drive::table()?),
        ComponentKind::SpeedLaw => Box::new(line::speed_law_table(machine)?),
        ComponentKind::TensionPi => Box::new(line::tension_pi_table(machine)?),
    })
}

/// The base of the component FMU's GUID (`VariableTable::guid` adds its
/// variables): the machine's (rolls and spans decide the variables) and the
/// kind; the drive's depends on the kind only.
pub fn guid(kind: ComponentKind, machine: &Machine) -> String {
    use sha2::{Digest, Sha256};
    let mut h = Sha256::new();
    if kind.per_machine() {
        h.update(machine.guid().as_bytes());
    }
    h.update(b"\0component ");
    h.update(kind.name().as_bytes());
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    r2r_core::machine::uuid(&h.finalize())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::UNITS;

    #[test]
    fn every_component_table_is_complete_and_refuses_by_name() {
        for (name, _) in r2r_core::machine::PRESETS {
            let m = Machine::preset(name).expect("preset");
            for kind in ComponentKind::ALL {
                let mut c = build(kind, &m).expect("component");
                let t = c.table().clone();
                let mut names: Vec<&str> = t.variables().iter().map(|v| v.name.as_str()).collect();
                let n = names.len();
                names.sort_unstable();
                names.dedup();
                assert_eq!(names.len(), n, "{name} {}: duplicate names", kind.name());
                for v in t.variables() {
                    assert_eq!(t.get(v.vr), Some(v));
                    if v.causality != Causality::Output {
                        assert!(v.start.is_some(), "{} has no start", v.name);
                    }
                    if let Some(u) = v.unit {
                        assert!(UNITS.iter().any(|(n, _)| *n == u), "unit {u} undeclared");
                    }
                    assert!(c.get(v.vr).is_some(), "{} unreadable", v.name);
                }
                // A radius or a time constant <= 0 is refused, naming it.
                let bad = t
                    .variables()
                    .iter()
                    .find(|v| v.name.ends_with(".R") || v.name == "T_i")
                    .expect("a positive variable");
                let err = c
                    .set(bad.vr, Value::Real(-1.0), false)
                    .expect_err("refused");
                assert!(err.contains(&bad.name), "{err}");
            }
        }
    }

    /// A value just outside a variable's declared range, of its type.
    fn outside(v: &Variable) -> Option<Value> {
        let r = v.range;
        let x = match (r.min, r.max) {
            (Some(a), _) if r.min_exclusive => a,
            (Some(a), _) => a - 1.0,
            (None, Some(b)) => b + 1.0,
            (None, None) => return None,
        };
        match v.ty {
            VarType::Real => Some(Value::Real(x)),
            VarType::Integer => Some(Value::Integer(x as i64)),
            VarType::Boolean => None,
        }
    }

    /// Every bounded variable of every table (the plant's and each
    /// component's, for every preset) refuses a value just outside its
    /// bound, with a message naming the variable and the value; and every
    /// table has some (the loop cannot pass by finding none).
    #[test]
    fn every_bounded_row_of_every_table_refuses_its_bound_by_name_and_value() {
        let shown = |v: Value| match v {
            Value::Real(x) => r2r_core::numbers::Short(x).to_string(),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
        };
        for (name, _) in r2r_core::machine::PRESETS {
            let m = Machine::preset(name).expect("preset");
            let plant = VariableTable::new(&m);
            let mut checked = 0;
            for v in plant.parameters() {
                let (Some(bad), Binding::Parameter(p)) = (outside(v), v.binding) else {
                    continue;
                };
                let err = m
                    .clone()
                    .set_parameter(p, bad)
                    .expect_err(&v.name)
                    .to_string();
                let got = format!("(got {})", shown(bad));
                assert!(err.contains(&v.name) && err.contains(&got), "{err}");
                checked += 1;
            }
            // uflex: 61 bounded parameters (n, rtol, the web, every roll's
            // and span's).
            eprintln!("COUNT {name} plant {checked}");
            assert!(checked > 15, "{name}: {checked} plant rows");
            for kind in ComponentKind::ALL {
                let mut c = build(kind, &m).expect("component");
                let t = c.table().clone();
                let mut checked = 0;
                for v in t.variables() {
                    if v.causality == Causality::Output {
                        continue;
                    }
                    let Some(bad) = outside(v) else { continue };
                    let err = c.set(v.vr, bad, false).expect_err(&v.name);
                    let got = format!("(got {})", shown(bad));
                    assert!(err.contains(&v.name) && err.contains(&got), "{err}");
                    checked += 1;
                }
                // The drive has 3 (T_i, tau_max, rate_max); the speed law
                // shares lambda, friction_eps and the motor rolls' friction.
                eprintln!("COUNT {name} {} {checked}", kind.name());
                assert!(checked >= 3, "{name} {}: {checked} rows", kind.name());
            }
        }
    }

    #[test]
    fn the_drive_follows_its_command_through_the_table() {
        let m = Machine::preset("one_span").expect("preset");
        let mut c = build(ComponentKind::Drive, &m).expect("drive");
        let vr = |n: &str| c_vr(c.table(), n);
        let (tau_ref, tau) = (vr("tau_ref"), vr("tau"));
        c.start(0.0).expect("start");
        c.set(tau_ref, Value::Real(0.5), true).expect("set");
        for k in 0..100 {
            c.step(k as f64 * 1e-3, 1e-3).expect("step");
        }
        // 100 time constants of the current loop (T_i = 1 ms): at the command.
        let Some(Value::Real(x)) = c.get(tau) else {
            panic!("tau")
        };
        assert!((x - 0.5).abs() < 1e-12, "{x}");
    }

    /// Every Real input of `c` at step `k`: its start value perturbed by a
    /// few percent (additively where it starts at 0), so that integrators,
    /// filters and lags all move.
    fn perturbed_inputs(c: &mut dyn Component, k: usize) {
        let inputs: Vec<(u32, f64)> = c
            .table()
            .inputs()
            .filter_map(|v| match v.start {
                Some(Value::Real(x)) => Some((v.vr, x)),
                _ => None,
            })
            .collect();
        for (i, (vr, x0)) in inputs.into_iter().enumerate() {
            let s = (0.7 * k as f64 + i as f64).sin();
            let x = if x0 == 0.0 {
                0.1 * s
            } else {
                x0 * (1.0 + 0.05 * s)
            };
            c.set(vr, Value::Real(x), true).expect("perturbed input");
        }
    }

    /// Steps `k0..k1` of 1 ms with perturbed inputs; every output after each.
    fn replay(c: &mut dyn Component, k0: usize, k1: usize) -> Vec<Value> {
        let outputs: Vec<u32> = c.table().outputs().map(|v| v.vr).collect();
        let mut seen = Vec::new();
        for k in k0..k1 {
            perturbed_inputs(c, k);
            c.step(k as f64 * 1e-3, 1e-3).expect("step");
            seen.extend(outputs.iter().map(|&vr| c.get(vr).expect("output")));
        }
        seen
    }

    #[test]
    fn a_saved_state_replays_bit_identically_and_bad_bytes_are_refused() {
        let m = Machine::preset("uflex").expect("preset");
        let other = Machine::preset("two_span").expect("preset");
        for kind in ComponentKind::ALL {
            let mut c = build(kind, &m).expect("component");
            c.start(0.0).expect("start");
            replay(c.as_mut(), 0, 20);
            let saved = c.save();
            let first = replay(c.as_mut(), 20, 40);
            c.load(&saved, true).expect("own state");
            assert_eq!(replay(c.as_mut(), 20, 40), first, "{}", kind.name());
            // Into a fresh instance, which rebuilds the block from the state.
            let mut fresh = build(kind, &m).expect("component");
            fresh.load(&saved, true).expect("into a fresh instance");
            assert_eq!(replay(fresh.as_mut(), 20, 40), first, "{}", kind.name());
            for cut in [0, 8, saved.len() - 1] {
                let err = fresh.load(&saved[..cut], true).expect_err("truncated");
                assert!(err.contains("truncated"), "{err}");
            }
            let mut longer = saved.clone();
            longer.push(0);
            assert!(fresh.load(&longer, true).is_err());
            // A NaN where the block's state ends (the drive's command, the
            // PI's filtered acceleration, the speed law's last held tension)
            // is refused, not restored.
            let mut nan = saved.clone();
            let at = saved.len() - if kind == ComponentKind::Drive { 9 } else { 8 };
            nan[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
            let err = fresh.load(&nan, true).expect_err("NaN in the state");
            assert!(err.contains("corrupted") && err.contains("NaN"), "{err}");
            // Taken before initialization: the parameters set so far come
            // back, and the run started from them is the same.
            let mut setup = build(kind, &m).expect("component");
            let (name, x) = match kind {
                ComponentKind::Drive => ("T_i", 2e-3),
                ComponentKind::TensionPi => ("T_acc", 0.03),
                ComponentKind::SpeedLaw => ("lambda", 15.0),
            };
            let vr = c_vr(setup.table(), name);
            setup.set(vr, Value::Real(x), false).expect("parameter");
            let early = setup.save();
            let mut again = build(kind, &m).expect("component");
            again
                .load(&early, false)
                .expect("state before initialization");
            assert_eq!(again.get(vr), Some(Value::Real(x)), "{name}");
            setup.start(0.0).expect("start");
            again.start(0.0).expect("start");
            assert_eq!(replay(again.as_mut(), 0, 20), replay(setup.as_mut(), 0, 20));
            if kind.per_machine() {
                let mut two = build(kind, &other).expect("component");
                let err = two.load(&saved, true).expect_err("another machine's");
                assert!(err.contains("this component"), "{err}");
            }
        }
    }

    fn c_vr(t: &VariableTable, name: &str) -> u32 {
        t.by_name(name).map(|v| v.vr).expect(name)
    }
}

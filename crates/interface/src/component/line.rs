//! The rows of `r2r_<machine>_speed_law.fmu` and
//! `r2r_<machine>_tension_pi.fmu` (docs/coupling.md): the measurements of
//! the plant in, one torque per motor roll out.

use super::{above, real, state, ComponentKind, Hosted, Row, Table};
use crate::{Binding, Causality, VariableTable};
use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::speed_law::SpeedLaw;
use r2r_core::controllers::tension_pi::{LoopMode, TaperMode, TensionPi, TensionPiParameters};
use r2r_core::controllers::{motor_rolls, Block, BlockError, LimitNotice, LineInputs};
use r2r_core::machine::{Machine, ParamRef, Range, Value, VarType, Variability};

/// Data with the line inputs of `controllers::LineInputs`.
trait HasInputs {
    fn inputs(&self) -> &LineInputs;
    fn inputs_mut(&mut self) -> &mut LineInputs;
}

#[allow(clippy::too_many_arguments)]
fn row<S>(
    name: String,
    ty: VarType,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    range: Range,
    description: &str,
    at: usize,
    get: fn(&S, usize) -> Value,
    set: Option<fn(&mut S, usize, Value)>,
) -> Row<S> {
    Row {
        name,
        ty,
        causality,
        variability,
        unit,
        range,
        description: description.into(),
        at,
        get,
        set,
    }
}

fn input<S>(
    name: String,
    unit: &'static str,
    range: Range,
    description: &str,
    at: usize,
    get: fn(&S, usize) -> Value,
    set: fn(&mut S, usize, Value),
) -> Row<S> {
    row(
        name,
        VarType::Real,
        Causality::Input,
        Variability::Continuous,
        Some(unit),
        range,
        description,
        at,
        get,
        Some(set),
    )
}

/// `v_ref`, `v_ref_rate`, `<roll>.omega`, `<roll>.R`, `<roll>.J` of every
/// motor roll and `span[i].T` of the spans in `spans`.
fn input_rows<S: HasInputs>(machine: &Machine, spans: &[usize]) -> Vec<Row<S>> {
    let mut rows = vec![
        input(
            "v_ref".into(),
            "m/s",
            Range::NONE,
            "line speed set-point v_d",
            0,
            |d: &S, _| Value::Real(d.inputs().v_ref),
            |d: &mut S, _, v| d.inputs_mut().v_ref = real(v),
        ),
        input(
            "v_ref_rate".into(),
            "m/s2",
            Range::NONE,
            "its rate dv_d/dt",
            0,
            |d: &S, _| Value::Real(d.inputs().v_ref_rate),
            |d: &mut S, _, v| d.inputs_mut().v_ref_rate = real(v),
        ),
    ];
    for (m, &k) in motor_rolls(machine).iter().enumerate() {
        let name = &machine.rolls[k].name;
        rows.push(input(
            format!("{name}.omega"),
            "rad/s",
            Range::NONE,
            "measured angular speed",
            m,
            |d: &S, m| Value::Real(d.inputs().rolls[m].omega),
            |d: &mut S, m, v| d.inputs_mut().rolls[m].omega = real(v),
        ));
        rows.push(input(
            format!("{name}.R"),
            "m",
            above(0.0, true),
            "measured radius",
            m,
            |d: &S, m| Value::Real(d.inputs().rolls[m].R),
            |d: &mut S, m, v| d.inputs_mut().rolls[m].R = real(v),
        ));
        rows.push(input(
            format!("{name}.J"),
            "kg.m2",
            above(0.0, true),
            "measured inertia",
            m,
            |d: &S, m| Value::Real(d.inputs().rolls[m].J),
            |d: &mut S, m, v| d.inputs_mut().rolls[m].J = real(v),
        ));
    }
    for &i in spans {
        rows.push(input(
            format!("{}.T", Machine::span_name(i)),
            "N",
            Range::NONE,
            "measured tension (the plant's transmitted span tension)",
            i,
            |d: &S, i| Value::Real(d.inputs().T[i]),
            |d: &mut S, i, v| d.inputs_mut().T[i] = real(v),
        ));
    }
    rows
}

/// Held inputs in a state that an importer could not have set.
fn held_inputs(e: BlockError) -> CodecError {
    CodecError::Corrupted(format!("held inputs: {e}"))
}

fn torque_outputs<S>(machine: &Machine, get: fn(&S, usize) -> Value) -> Vec<Row<S>> {
    motor_rolls(machine)
        .iter()
        .enumerate()
        .map(|(m, &k)| {
            row(
                format!("{}.tau", machine.rolls[k].name),
                VarType::Real,
                Causality::Output,
                Variability::Continuous,
                Some("N.m"),
                Range::NONE,
                "motor torque command (to the plant's <roll>.tau or a drive's tau_ref)",
                m,
                get,
                None,
            )
        })
        .collect()
}

// ---------------------------------------------------------------------------
// Speed law
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
pub struct SpeedLawData {
    machine: Machine,
    /// The plant parameters the law reads, as the plant's table binds them.
    refs: Vec<ParamRef>,
    inputs: LineInputs,
    block: SpeedLaw,
}

impl HasInputs for SpeedLawData {
    fn inputs(&self) -> &LineInputs {
        &self.inputs
    }
    fn inputs_mut(&mut self) -> &mut LineInputs {
        &mut self.inputs
    }
}

impl Hosted for SpeedLawData {
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError> {
        match restart {
            Some(t0) => self.block = SpeedLaw::new(self.machine.clone(), t0)?,
            None => self.block.set_machine(self.machine.clone())?,
        }
        self.block.set_inputs(&self.inputs)
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.block.step(t, h)
    }
    fn time(&self) -> f64 {
        self.block.time()
    }
    fn write_block(&self, w: &mut Writer) {
        state::write_speed_law(w, &self.block.snapshot());
    }
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError> {
        let (motors, spans) = (self.block.motors().len(), self.machine.spans.len());
        let s = state::read_speed_law(r, motors, spans)?;
        // The held inputs pass the checks of fmi2SetReal.
        self.block.set_inputs(&s.inputs).map_err(held_inputs)?;
        self.block.restore(&s);
        Ok(())
    }
}

pub fn speed_law_table(machine: &Machine) -> Result<Table<SpeedLawData>, BlockError> {
    let block = SpeedLaw::new(machine.clone(), 0.0)?;
    let spans = block.tension_inputs();
    let plant = VariableTable::new(machine);
    // The law's parameters are the plant's own rows (same names, units,
    // ranges, checks): `lambda`, `friction_eps`, `inertia_rate_term` and the
    // friction of the motor rolls.
    let mut names = vec![
        "lambda".to_string(),
        "friction_eps".into(),
        "inertia_rate_term".into(),
    ];
    for &k in block.motors() {
        for p in ["C", "b_v"] {
            names.push(format!("{}.{p}", machine.rolls[k].name));
        }
    }
    let mut refs = Vec::new();
    let mut rows = Vec::new();
    for name in names {
        let Some(v) = plant.by_name(&name) else {
            continue;
        };
        let Binding::Parameter(p) = v.binding else {
            continue;
        };
        rows.push(row(
            v.name.clone(),
            v.ty,
            Causality::Parameter,
            v.variability,
            v.unit,
            v.range,
            &v.description,
            refs.len(),
            |d: &SpeedLawData, i| {
                d.machine
                    .parameter(d.refs[i])
                    .unwrap_or(Value::Real(f64::NAN))
            },
            Some(|d: &mut SpeedLawData, i, v| {
                let _ = d.machine.set_parameter(d.refs[i], v);
            }),
        ));
        refs.push(p);
    }
    let data = SpeedLawData {
        machine: machine.clone(),
        refs,
        inputs: block.snapshot().inputs,
        block,
    };
    rows.extend(input_rows(machine, &spans));
    rows.extend(torque_outputs(machine, |d: &SpeedLawData, m| {
        Value::Real(d.block.outputs().tau[m])
    }));
    Ok(Table::new(ComponentKind::SpeedLaw, rows, data))
}

// ---------------------------------------------------------------------------
// Tension PI
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
pub struct TensionPiData {
    machine: Machine,
    params: TensionPiParameters,
    inputs: LineInputs,
    block: TensionPi,
}

impl HasInputs for TensionPiData {
    fn inputs(&self) -> &LineInputs {
        &self.inputs
    }
    fn inputs_mut(&mut self) -> &mut LineInputs {
        &mut self.inputs
    }
}

impl Hosted for TensionPiData {
    fn apply(&mut self, restart: Option<f64>) -> Result<(), BlockError> {
        match restart {
            Some(t0) => {
                let mut block = TensionPi::new(self.machine.clone(), self.params.clone(), t0)?;
                block.set_inputs(&self.inputs)?;
                block.settle_acceleration_filter();
                self.block = block;
                Ok(())
            }
            None => {
                self.block.set_parameters(self.params.clone())?;
                self.block.set_inputs(&self.inputs)
            }
        }
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        self.block.step(t, h)
    }
    fn time(&self) -> f64 {
        self.block.time()
    }
    fn write_block(&self, w: &mut Writer) {
        state::write_tension_pi(w, &self.block.snapshot());
    }
    fn read_block(&mut self, r: &mut Reader) -> Result<(), CodecError> {
        let (motors, spans) = (self.block.motors().len(), self.machine.spans.len());
        let s = state::read_tension_pi(r, motors, spans)?;
        self.block.set_inputs(&s.inputs).map_err(held_inputs)?;
        self.block.restore(&s);
        Ok(())
    }
}

type Tp = TensionPiData;

fn loop_real(
    name: String,
    unit: &'static str,
    range: Range,
    description: &str,
    m: usize,
    get: fn(&Tp, usize) -> Value,
    set: fn(&mut Tp, usize, Value),
) -> Row<Tp> {
    row(
        name,
        VarType::Real,
        Causality::Parameter,
        Variability::Tunable,
        Some(unit),
        range,
        description,
        m,
        get,
        Some(set),
    )
}

pub fn tension_pi_table(machine: &Machine) -> Result<Table<TensionPiData>, BlockError> {
    let params = TensionPiParameters::for_machine(machine)?;
    let block = TensionPi::new(machine.clone(), params.clone(), 0.0)?;
    let motors = motor_rolls(machine);
    let spans: Vec<usize> = r2r_core::controllers::speed_law::adjacent_spans(machine, &motors);
    let nonneg = above(0.0, false);
    let mut rows: Vec<Row<Tp>> = Vec::new();
    for i in 0..machine.spans.len() {
        rows.push(loop_real(
            format!("{}.T_ref", Machine::span_name(i)),
            "N",
            nonneg,
            "tension set-point",
            i,
            |d, i| Value::Real(d.params.T_ref[i]),
            |d, i, v| d.params.T_ref[i] = real(v),
        ));
    }
    for (m, &k) in motors.iter().enumerate() {
        let n = &machine.rolls[k].name;
        let int_range = |lo: f64, hi: f64| Range {
            min: Some(lo),
            max: Some(hi),
            ..Range::NONE
        };
        rows.push(row(
            format!("{n}.mode"),
            VarType::Integer,
            Causality::Parameter,
            Variability::Fixed,
            None,
            int_range(0.0, 1.0),
            "0 speed control (master), 1 tension control",
            m,
            |d: &Tp, m| Value::Integer(d.params.rolls[m].mode.to_integer()),
            Some(|d: &mut Tp, m, v| {
                if let Ok(mode) = LoopMode::from_integer("mode", real(v) as i64) {
                    d.params.rolls[m].mode = mode;
                }
            }),
        ));
        rows.push(row(
            format!("{n}.span"),
            VarType::Integer,
            Causality::Parameter,
            Variability::Fixed,
            None,
            int_range(1.0, machine.spans.len() as f64),
            "span whose tension the roll holds (1-based, next to the roll)",
            m,
            |d: &Tp, m| Value::Integer(d.params.rolls[m].span as i64 + 1),
            Some(|d: &mut Tp, m, v| d.params.rolls[m].span = (real(v) as usize).saturating_sub(1)),
        ));
        rows.push(loop_real(
            format!("{n}.Kp_T"),
            "1",
            nonneg,
            "tension PI, proportional (tension trim per N of error)",
            m,
            |d, m| Value::Real(d.params.rolls[m].Kp_T),
            |d, m, v| d.params.rolls[m].Kp_T = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.Ki_T"),
            "1/s",
            nonneg,
            "tension PI, integral",
            m,
            |d, m| Value::Real(d.params.rolls[m].Ki_T),
            |d, m, v| d.params.rolls[m].Ki_T = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.Kp_v"),
            "N.m.s/m",
            nonneg,
            "speed PI, proportional",
            m,
            |d, m| Value::Real(d.params.rolls[m].Kp_v),
            |d, m, v| d.params.rolls[m].Kp_v = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.Ki_v"),
            "N",
            nonneg,
            "speed PI, integral (N.m per m of position error)",
            m,
            |d, m| Value::Real(d.params.rolls[m].Ki_v),
            |d, m, v| d.params.rolls[m].Ki_v = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.Tt"),
            "s",
            above(0.0, true),
            "back-calculation anti-windup tracking time",
            m,
            |d, m| Value::Real(d.params.rolls[m].Tt),
            |d, m, v| d.params.rolls[m].Tt = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.tau_min"),
            "N.m",
            Range::NONE,
            "lower torque limit (< tau_max)",
            m,
            |d, m| Value::Real(d.params.rolls[m].tau_min),
            |d, m, v| d.params.rolls[m].tau_min = real(v),
        ));
        rows.push(loop_real(
            format!("{n}.tau_max"),
            "N.m",
            Range::NONE,
            "upper torque limit",
            m,
            |d, m| Value::Real(d.params.rolls[m].tau_max),
            |d, m, v| d.params.rolls[m].tau_max = real(v),
        ));
    }
    rows.push(row(
        "inertia_compensation".into(),
        VarType::Boolean,
        Causality::Parameter,
        Variability::Tunable,
        None,
        Range::NONE,
        "add J*d(omega_ref)/dt",
        0,
        |d: &Tp, _| Value::Boolean(d.params.inertia_compensation),
        Some(|d: &mut Tp, _, v| d.params.inertia_compensation = matches!(v, Value::Boolean(true))),
    ));
    rows.push(loop_real(
        "T_acc".into(),
        "s",
        above(0.0, false),
        "time constant of the first-order filter on the compensated acceleration v_ref_rate (0: none)",
        0,
        |d, _| Value::Real(d.params.T_acc),
        |d, _, v| d.params.T_acc = real(v),
    ));
    rows.push(row(
        "taper.mode".into(),
        VarType::Integer,
        Causality::Parameter,
        Variability::Tunable,
        None,
        Range {
            min: Some(0.0),
            max: Some(2.0),
            ..Range::NONE
        },
        "taper of the last span's set-point: 0 none, 1 linear, 2 hyperbolic",
        0,
        |d: &Tp, _| Value::Integer(d.params.taper.mode.to_integer()),
        Some(|d: &mut Tp, _, v| {
            if let Ok(m) = TaperMode::from_integer(real(v) as i64) {
                d.params.taper.mode = m;
            }
        }),
    ));
    rows.push(loop_real(
        "taper.k".into(),
        "1",
        Range {
            min: Some(0.0),
            max: Some(1.0),
            ..Range::NONE
        },
        "taper fraction",
        0,
        |d, _| Value::Real(d.params.taper.k),
        |d, _, v| d.params.taper.k = real(v),
    ));
    rows.push(loop_real(
        "taper.R_core".into(),
        "m",
        above(0.0, true),
        "radius where the taper starts",
        0,
        |d, _| Value::Real(d.params.taper.R_core),
        |d, _, v| d.params.taper.R_core = real(v),
    ));
    rows.push(loop_real(
        "taper.R_max".into(),
        "m",
        above(0.0, true),
        "radius where the linear taper reaches 1 - k (> taper.R_core)",
        0,
        |d, _| Value::Real(d.params.taper.R_max),
        |d, _, v| d.params.taper.R_max = real(v),
    ));
    rows.extend(input_rows(machine, &spans));
    rows.extend(torque_outputs(machine, |d: &Tp, m| {
        Value::Real(d.block.outputs().tau[m])
    }));
    for (m, &k) in motors.iter().enumerate() {
        rows.push(row(
            format!("{}.limited", machine.rolls[k].name),
            VarType::Boolean,
            Causality::Output,
            Variability::Discrete,
            None,
            Range::NONE,
            "command at tau_min or tau_max",
            m,
            |d: &Tp, m| Value::Boolean(d.block.outputs().limited[m]),
            None,
        ));
    }
    for i in 0..machine.spans.len() {
        rows.push(row(
            format!("{}.T_set", Machine::span_name(i)),
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
            Some("N"),
            Range::NONE,
            "set-point in effect (tapered on the last span)",
            i,
            |d: &Tp, i| Value::Real(d.block.outputs().T_set[i]),
            None,
        ));
    }
    let data = TensionPiData {
        machine: machine.clone(),
        params,
        inputs: block.snapshot().inputs,
        block,
    };
    Ok(Table::new(ComponentKind::TensionPi, rows, data))
}

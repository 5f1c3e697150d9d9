//! The rows of every variable of the hosted controllers (docs/coupling.md):
//! the drive's, the tension PI's and the line inputs and torque outputs
//! the speed law shares with it, each one [`Row`] (the crate's one row
//! type, `crate::machine::row`) whose access says which item of the line
//! it belongs to ([`Each`]) and where its value lives ([`Slot`]). The
//! blocks validate their parameters and inputs against these rows
//! ([`check_rows`]: one rule and one message per variable); the rules
//! between fields stay with the block (`DriveParameters::validate`,
//! `TensionPiParameters::validate`). r2r-interface builds the component
//! FMUs' variables from the same rows.

use super::drive::{DriveInputs, DriveOutputs, DriveParameters};
use super::speed_law::SpeedLawOutputs;
use super::tension_pi::{LoopMode, TaperMode, TensionPiOutputs, TensionPiParameters};
use super::LineInputs;
use crate::machine::row::{flag, input, output, parameter};
use crate::machine::{Causality, FieldError, Machine, Range, Row, Value, VarType, Variability};

/// Which items of the line a row has one variable for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Each {
    /// One: the row's name is the variable's.
    One,
    /// Each motor roll (`<roll>.<name>`), index in `motor_rolls` order.
    MotorRoll,
    /// Each span (`span[i].<name>`).
    Span,
    /// Each span whose tension the block reads (`span[i].T`; every span
    /// for the block's own checks).
    MeasuredSpan,
    /// Each dancer (`<dancer>.<name>`), index in `Machine::dancers` order.
    Dancer,
    /// Each load cell (`<roll>.<name>`), index in `Machine::load_cells` order.
    LoadCell,
}

impl Each {
    /// The variable's name for item `at`.
    pub fn name(self, machine: &Machine, motors: &[usize], at: usize, name: &str) -> String {
        match self {
            Each::One => name.to_string(),
            Each::MotorRoll => match motors.get(at).and_then(|&k| machine.rolls.get(k)) {
                Some(r) => format!("{}.{name}", r.name),
                None => format!("motor[{}].{name}", at + 1),
            },
            Each::Span | Each::MeasuredSpan => format!("{}.{name}", Machine::span_name(at)),
            Each::Dancer | Each::LoadCell => {
                let k = if self == Each::Dancer {
                    machine.dancers().nth(at)
                } else {
                    machine.load_cells().nth(at)
                };
                match k.and_then(|k| machine.rolls.get(k)) {
                    Some(r) => format!("{}.{name}", r.name),
                    None => format!("roll[{}].{name}", at + 1),
                }
            }
        }
    }
}

/// Where a value lives: in the parameters `P`, the inputs `I` or the
/// outputs `O` of a block, item `at`.
pub enum Slot<P, I, O> {
    Parameter(fn(&P, usize) -> Value, fn(&mut P, usize, Value)),
    Input(fn(&I, usize) -> Value, fn(&mut I, usize, Value)),
    Output(fn(&O, usize) -> Value),
}

impl<P, I, O> Clone for Slot<P, I, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P, I, O> Copy for Slot<P, I, O> {}

/// The access of a controller row.
pub struct Item<P, I, O> {
    pub each: Each,
    pub slot: Slot<P, I, O>,
    /// The range's maximum is the machine's number of spans (`<roll>.span`,
    /// 1-based): the only range that depends on the machine.
    pub span_number: bool,
}

impl<P, I, O> Clone for Item<P, I, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P, I, O> Copy for Item<P, I, O> {}

pub type ControllerRow<P, I, O> = Row<Item<P, I, O>>;

impl<P, I, O> Row<Item<P, I, O>> {
    /// The range of this row's variables in `machine`.
    pub fn range_in(&self, machine: &Machine) -> Range {
        if self.access.span_number {
            Range {
                max: Some(machine.spans.len() as f64),
                ..self.range
            }
        } else {
            self.range
        }
    }
}

pub(super) const fn item<P, I, O>(each: Each, slot: Slot<P, I, O>) -> Item<P, I, O> {
    Item {
        each,
        slot,
        span_number: false,
    }
}

/// Every parameter or input value of `rows` in `p`/`u`, checked against its
/// row, with `count(each)` items per kind of item; every refusal named.
/// `machine` names the rolls and spans (None for a block of `Each::One`
/// rows only, the drive).
pub fn check_rows<P, I, O>(
    rows: &[&[ControllerRow<P, I, O>]],
    p: Option<&P>,
    u: Option<&I>,
    machine: Option<&Machine>,
    motors: &[usize],
    count: impl Fn(Each) -> usize,
) -> Vec<FieldError> {
    let mut errs = Vec::new();
    for group in rows {
        let Some(first) = group.first() else { continue };
        for at in 0..count(first.access.each) {
            for r in group.iter() {
                let value = match (r.access.slot, p, u) {
                    (Slot::Parameter(get, _), Some(p), _) => get(p, at),
                    (Slot::Input(get, _), _, Some(u)) => get(u, at),
                    _ => continue,
                };
                let (range, name) = match machine {
                    Some(m) => (r.range_in(m), r.access.each.name(m, motors, at, r.name)),
                    None => (r.range, r.name.to_string()),
                };
                let row = Row { range, ..*r };
                if let Err(e) = row.check(&name, value) {
                    errs.push(e);
                }
            }
        }
    }
    errs
}

pub(super) fn real(v: Value) -> f64 {
    v.to_f64()
}

// ---------------------------------------------------------------------------
// Drive
// ---------------------------------------------------------------------------

type DriveRow = ControllerRow<DriveParameters, DriveInputs, DriveOutputs>;

const fn drive_param(
    name: &'static str,
    unit: &'static str,
    range: Range,
    variability: Variability,
    description: &'static str,
    get: fn(&DriveParameters, usize) -> Value,
    set: fn(&mut DriveParameters, usize, Value),
) -> DriveRow {
    Row {
        range,
        variability,
        description,
        ..parameter(name, unit, item(Each::One, Slot::Parameter(get, set)))
    }
}

/// `tau_start`: the drive FMU also starts its command there.
pub const DRIVE_TAU_START: DriveRow = drive_param(
    "tau_start",
    "N.m",
    Range::NONE,
    Variability::Fixed,
    "shaft torque at the start (set it to the plant's holding torque), within tau_max",
    |p, _| Value::Real(p.tau_start),
    |p, _, v| p.tau_start = real(v),
);

/// The drive's parameters, in table order.
pub static DRIVE_PARAMETERS: [DriveRow; 4] = [
    drive_param(
        "T_i",
        "s",
        Range::POSITIVE,
        Variability::Tunable,
        "current-loop time constant",
        |p, _| Value::Real(p.T_i),
        |p, _, v| p.T_i = real(v),
    ),
    drive_param(
        "tau_max",
        "N.m",
        Range::POSITIVE,
        Variability::Tunable,
        "torque limit (both directions)",
        |p, _| Value::Real(p.tau_max),
        |p, _, v| p.tau_max = real(v),
    ),
    drive_param(
        "rate_max",
        "N.m/s",
        Range::POSITIVE,
        Variability::Tunable,
        "torque rate limit",
        |p, _| Value::Real(p.rate_max),
        |p, _, v| p.rate_max = real(v),
    ),
    DRIVE_TAU_START,
];

/// The drive's input and outputs, in table order.
pub static DRIVE_SIGNALS: [DriveRow; 4] = [
    Row {
        description: "torque command",
        ..input(
            "tau_ref",
            "N.m",
            item(
                Each::One,
                Slot::Input(|u, _| Value::Real(u.tau_ref), |u, _, v| u.tau_ref = real(v)),
            ),
        )
    },
    Row {
        description: "shaft torque",
        ..output(
            "tau",
            "N.m",
            item(Each::One, Slot::Output(|o, _| Value::Real(o.tau))),
        )
    },
    Row {
        description: "command beyond tau_max",
        ..flag(
            "torque_limited",
            item(
                Each::One,
                Slot::Output(|o, _| Value::Boolean(o.torque_limited)),
            ),
        )
    },
    Row {
        description: "shaft torque moving at rate_max",
        ..flag(
            "rate_limited",
            item(
                Each::One,
                Slot::Output(|o, _| Value::Boolean(o.rate_limited)),
            ),
        )
    },
];

// ---------------------------------------------------------------------------
// Line inputs and torque outputs (speed law and tension PI)
// ---------------------------------------------------------------------------

/// A line input row for a block of parameters `P` and outputs `O`.
const fn line_input<P, O>(
    each: Each,
    name: &'static str,
    unit: &'static str,
    range: Range,
    description: &'static str,
    get: fn(&LineInputs, usize) -> Value,
    set: fn(&mut LineInputs, usize, Value),
) -> ControllerRow<P, LineInputs, O> {
    Row {
        range,
        description,
        ..input(name, unit, item(each, Slot::Input(get, set)))
    }
}

/// The line inputs in table order, in groups of one kind of item.
pub struct LineInputRows<P, O> {
    /// `v_ref`, `v_ref_rate`.
    pub speed: [ControllerRow<P, LineInputs, O>; 2],
    /// Each motor roll's `omega`, `R`, `J`.
    pub rolls: [ControllerRow<P, LineInputs, O>; 3],
    /// Each measured span's `T`.
    pub tension: [ControllerRow<P, LineInputs, O>; 1],
}

impl<P, O> LineInputRows<P, O> {
    /// The groups, in table order.
    pub fn groups(&self) -> [&[ControllerRow<P, LineInputs, O>]; 3] {
        [&self.speed, &self.rolls, &self.tension]
    }
}

/// The line inputs of a block of parameters `P` and outputs `O` (the
/// speed law's and the tension PI's: written once for both).
pub const fn line_inputs<P, O>() -> LineInputRows<P, O> {
    LineInputRows {
        speed: [
            line_input(
                Each::One,
                "v_ref",
                "m/s",
                Range::NONE,
                "line speed set-point v_d",
                |u, _| Value::Real(u.v_ref),
                |u, _, v| u.v_ref = real(v),
            ),
            line_input(
                Each::One,
                "v_ref_rate",
                "m/s2",
                Range::NONE,
                "its rate dv_d/dt",
                |u, _| Value::Real(u.v_ref_rate),
                |u, _, v| u.v_ref_rate = real(v),
            ),
        ],
        rolls: [
            line_input(
                Each::MotorRoll,
                "omega",
                "rad/s",
                Range::NONE,
                "measured angular speed",
                |u, m| Value::Real(u.rolls[m].omega),
                |u, m, v| u.rolls[m].omega = real(v),
            ),
            line_input(
                Each::MotorRoll,
                "R",
                "m",
                Range::POSITIVE,
                "measured radius",
                |u, m| Value::Real(u.rolls[m].R),
                |u, m, v| u.rolls[m].R = real(v),
            ),
            line_input(
                Each::MotorRoll,
                "J",
                "kg.m2",
                Range::POSITIVE,
                "measured inertia",
                |u, m| Value::Real(u.rolls[m].J),
                |u, m, v| u.rolls[m].J = real(v),
            ),
        ],
        tension: [line_input(
            Each::MeasuredSpan,
            "T",
            "N",
            Range::NONE,
            "measured tension (the plant's transmitted span tension)",
            |u, i| Value::Real(u.T[i]),
            |u, i, v| u.T[i] = real(v),
        )],
    }
}

/// The torque command of each motor roll, read by `get` from the outputs.
pub const fn torque_output<P, I, O>(get: fn(&O, usize) -> Value) -> ControllerRow<P, I, O> {
    Row {
        description: "motor torque command (to the plant's <roll>.tau or a drive's tau_ref)",
        ..output("tau", "N.m", item(Each::MotorRoll, Slot::Output(get)))
    }
}

// ---------------------------------------------------------------------------
// Speed law: its parameters are the plant's own rows
// ---------------------------------------------------------------------------

/// The speed law's line inputs (its parameters are the plant's).
pub const LAW_INPUTS: LineInputRows<Machine, SpeedLawOutputs> = line_inputs();

/// The speed law's outputs: each motor roll's torque.
pub static LAW_TORQUES: [ControllerRow<Machine, LineInputs, SpeedLawOutputs>; 1] =
    [torque_output(|o: &SpeedLawOutputs, m| {
        Value::Real(o.tau[m])
    })];

// ---------------------------------------------------------------------------
// Tension PI
// ---------------------------------------------------------------------------

pub(super) type PiRow = ControllerRow<TensionPiParameters, LineInputs, TensionPiOutputs>;

pub(super) const fn tunable(
    each: Each,
    name: &'static str,
    unit: &'static str,
    range: Range,
    description: &'static str,
    get: fn(&TensionPiParameters, usize) -> Value,
    set: fn(&mut TensionPiParameters, usize, Value),
) -> PiRow {
    Row {
        range,
        variability: Variability::Tunable,
        description,
        ..parameter(name, unit, item(each, Slot::Parameter(get, set)))
    }
}

const NN: Range = Range::NON_NEGATIVE;

/// `<roll>.mode`'s integers, one per [`LoopMode::ALL`].
const LOOP_MODES: Range = Range::closed(0.0, (LoopMode::ALL.len() - 1) as f64);
/// `taper.mode`'s integers, one per [`TaperMode::ALL`].
const TAPER_MODES: Range = Range::closed(0.0, (TaperMode::ALL.len() - 1) as f64);

/// Each span's set-point.
pub static PI_SET_POINTS: [PiRow; 1] = [tunable(
    Each::Span,
    "T_ref",
    "N",
    NN,
    "tension set-point",
    |p, i| Value::Real(p.T_ref[i]),
    |p, i, v| p.T_ref[i] = real(v),
)];

/// Each motor roll's loop.
pub static PI_LOOPS: [PiRow; 9] = [
    Row {
        ty: VarType::Integer,
        unit: None,
        range: LOOP_MODES,
        description: "0 speed control (master), 1 tension control, 2 speed control trimmed by the nearest dancer's position",
        ..parameter(
            "mode",
            "",
            item(
                Each::MotorRoll,
                Slot::Parameter(
                    |p, m| Value::Integer(p.rolls[m].mode.to_integer()),
                    |p, m, v| {
                        // The row's range is checked before any write.
                        if let Ok(mode) = LoopMode::from_integer("mode", v.to_f64() as i64) {
                            p.rolls[m].mode = mode;
                        }
                    },
                ),
            ),
        )
    },
    Row {
        ty: VarType::Integer,
        unit: None,
        range: Range::at_least(1.0),
        description: "span whose tension the roll holds (1-based, next to the roll)",
        ..parameter(
            "span",
            "",
            Item {
                span_number: true,
                ..item(
                    Each::MotorRoll,
                    Slot::Parameter(
                        |p, m| Value::Integer(p.rolls[m].span as i64 + 1),
                        |p, m, v| p.rolls[m].span = (v.to_f64() as usize).saturating_sub(1),
                    ),
                )
            },
        )
    },
    tunable(
        Each::MotorRoll,
        "Kp_T",
        "1",
        NN,
        "tension PI, proportional (tension trim per N of error)",
        |p, m| Value::Real(p.rolls[m].Kp_T),
        |p, m, v| p.rolls[m].Kp_T = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Ki_T",
        "1/s",
        NN,
        "tension PI, integral",
        |p, m| Value::Real(p.rolls[m].Ki_T),
        |p, m, v| p.rolls[m].Ki_T = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Kp_v",
        "N.m.s/m",
        NN,
        "speed PI, proportional",
        |p, m| Value::Real(p.rolls[m].Kp_v),
        |p, m, v| p.rolls[m].Kp_v = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Ki_v",
        "N",
        NN,
        "speed PI, integral (N.m per m of position error)",
        |p, m| Value::Real(p.rolls[m].Ki_v),
        |p, m, v| p.rolls[m].Ki_v = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Tt",
        "s",
        Range::POSITIVE,
        "back-calculation anti-windup tracking time",
        |p, m| Value::Real(p.rolls[m].Tt),
        |p, m, v| p.rolls[m].Tt = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "tau_min",
        "N.m",
        Range::NONE,
        "lower torque limit (< tau_max)",
        |p, m| Value::Real(p.rolls[m].tau_min),
        |p, m, v| p.rolls[m].tau_min = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "tau_max",
        "N.m",
        Range::NONE,
        "upper torque limit",
        |p, m| Value::Real(p.rolls[m].tau_max),
        |p, m, v| p.rolls[m].tau_max = real(v),
    ),
];

/// The parameters of the whole line: compensation, filter, taper.
pub static PI_LINE: [PiRow; 6] = [
    Row {
        ty: VarType::Boolean,
        unit: None,
        variability: Variability::Tunable,
        description: "add J*d(omega_ref)/dt",
        ..parameter(
            "inertia_compensation",
            "",
            item(
                Each::One,
                Slot::Parameter(
                    |p, _| Value::Boolean(p.inertia_compensation),
                    |p, _, v| p.inertia_compensation = matches!(v, Value::Boolean(true)),
                ),
            ),
        )
    },
    tunable(
        Each::One,
        "T_acc",
        "s",
        NN,
        "time constant of the first-order filter on the compensated acceleration v_ref_rate (0: none)",
        |p, _| Value::Real(p.T_acc),
        |p, _, v| p.T_acc = real(v),
    ),
    Row {
        ty: VarType::Integer,
        unit: None,
        range: TAPER_MODES,
        variability: Variability::Tunable,
        description: "taper of the last span's set-point: 0 none, 1 linear, 2 hyperbolic",
        ..parameter(
            "taper.mode",
            "",
            item(
                Each::One,
                Slot::Parameter(
                    |p, _| Value::Integer(p.taper.mode.to_integer()),
                    |p, _, v| {
                        // The row's range is checked before any write.
                        if let Ok(m) = TaperMode::from_integer(v.to_f64() as i64) {
                            p.taper.mode = m;
                        }
                    },
                ),
            ),
        )
    },
    tunable(
        Each::One,
        "taper.k",
        "1",
        Range::UNIT_INTERVAL,
        "taper fraction",
        |p, _| Value::Real(p.taper.k),
        |p, _, v| p.taper.k = real(v),
    ),
    tunable(
        Each::One,
        "taper.R_core",
        "m",
        Range::POSITIVE,
        "radius where the taper starts",
        |p, _| Value::Real(p.taper.R_core),
        |p, _, v| p.taper.R_core = real(v),
    ),
    tunable(
        Each::One,
        "taper.R_max",
        "m",
        Range::POSITIVE,
        "radius where the linear taper reaches 1 - k (> taper.R_core)",
        |p, _| Value::Real(p.taper.R_max),
        |p, _, v| p.taper.R_max = real(v),
    ),
];

/// The tension PI's line inputs.
pub const PI_INPUTS: LineInputRows<TensionPiParameters, TensionPiOutputs> = line_inputs();

/// The tension PI's outputs: each motor roll's torque, each one's limit
/// flag, each span's set-point in effect.
pub static PI_TORQUES: [PiRow; 1] = [torque_output(|o: &TensionPiOutputs, m| {
    Value::Real(o.tau[m])
})];
pub static PI_LIMITED: [PiRow; 1] = [Row {
    description: "command at tau_min or tau_max",
    ..flag(
        "limited",
        item(
            Each::MotorRoll,
            Slot::Output(|o: &TensionPiOutputs, m| Value::Boolean(o.limited[m])),
        ),
    )
}];
pub static PI_SET_POINTS_IN_EFFECT: [PiRow; 1] = [Row {
    description: "set-point in effect (tapered on the last span)",
    ..output(
        "T_set",
        "N",
        item(
            Each::Span,
            Slot::Output(|o: &TensionPiOutputs, i| Value::Real(o.T_set[i])),
        ),
    )
}];

/// The tension PI's parameters, in table order (the winder functions'
/// after the loops', `winder_rows.rs`).
pub fn tension_pi_parameters() -> [&'static [PiRow]; 7] {
    use super::winder_rows as w;
    [
        &PI_SET_POINTS,
        &PI_LOOPS,
        &w::WINDER_LOOPS,
        &PI_LINE,
        &w::WINDER_LINE,
        &w::GAIN_SCHEDULE,
        &w::DANCER_LOOPS,
    ]
}

/// The number of items of each kind in `machine` (every span measured).
pub fn items(machine: &Machine, motors: &[usize]) -> impl Fn(Each) -> usize {
    let (nm, ns) = (motors.len(), machine.spans.len());
    let (nd, nc) = (machine.dancers().count(), machine.load_cells().count());
    move |each| match each {
        Each::One => 1,
        Each::MotorRoll => nm,
        Each::Span | Each::MeasuredSpan => ns,
        Each::Dancer => nd,
        Each::LoadCell => nc,
    }
}

/// The causality of a row's slot (for the tables that check it).
pub fn causality_of<P, I, O>(slot: Slot<P, I, O>) -> Causality {
    match slot {
        Slot::Parameter(..) => Causality::Parameter,
        Slot::Input(..) => Causality::Input,
        Slot::Output(..) => Causality::Output,
    }
}

#[cfg(test)]
mod tests {
    use super::super::winder_rows::WINDER_BOUNDED;
    use super::*;

    /// Each row's causality is its slot's.
    #[test]
    fn rows_and_slots_agree() {
        let line: LineInputRows<(), ()> = line_inputs();
        for r in line.groups().concat() {
            assert_eq!(r.causality, causality_of(r.access.slot), "{}", r.name);
        }
        for g in tension_pi_parameters() {
            for r in g {
                assert_eq!(r.causality, causality_of(r.access.slot), "{}", r.name);
            }
        }
        for r in PI_TORQUES
            .iter()
            .chain(&PI_LIMITED)
            .chain(&PI_SET_POINTS_IN_EFFECT)
        {
            assert_eq!(r.causality, causality_of(r.access.slot), "{}", r.name);
        }
        for r in DRIVE_PARAMETERS.iter().chain(&DRIVE_SIGNALS) {
            assert_eq!(r.causality, causality_of(r.access.slot), "{}", r.name);
        }
    }

    /// A value just outside `range`, of type `ty`.
    fn outside(range: Range, ty: VarType) -> Option<Value> {
        let x = match (range.min, range.max) {
            (Some(a), _) if range.min_exclusive => a,
            (Some(a), _) => a - 1.0,
            (None, Some(b)) => b + 1.0,
            (None, None) => return None,
        };
        match ty {
            VarType::Real => Some(Value::Real(x)),
            VarType::Integer => Some(Value::Integer(x as i64)),
            VarType::Boolean => None,
        }
    }

    /// The blocks themselves refuse every bounded parameter of theirs just
    /// outside its row's bound, naming the variable and the value (the
    /// rows are their only range check).
    #[test]
    fn the_blocks_refuse_each_row_bound_by_name_and_value() {
        use crate::controllers::drive::Drive;
        use crate::controllers::motor_rolls;
        use crate::controllers::tension_pi::TensionPi;
        let mut checked = 0;
        for r in &DRIVE_PARAMETERS {
            let (Some(bad), Slot::Parameter(_, set)) = (outside(r.range, r.ty), r.access.slot)
            else {
                continue;
            };
            let mut p = DriveParameters::default();
            set(&mut p, 0, bad);
            let err = Drive::new(p).expect_err(r.name).to_string();
            let want = format!("{}: {} (got {})", r.name, r.range.rule(r.ty), bad.to_f64());
            assert!(err.contains(&want), "{err} lacks {want}");
            checked += 1;
        }
        assert_eq!(checked, 3, "T_i, tau_max, rate_max");
        let machine = Machine::preset("uflex").expect("preset");
        let motors = motor_rolls(&machine);
        let base = TensionPiParameters::for_machine(&machine).expect("tuning");
        let mut checked = 0;
        let count = items(&machine, &motors);
        for group in tension_pi_parameters() {
            for r in group {
                if count(r.access.each) == 0 {
                    continue;
                }
                let range = r.range_in(&machine);
                let (Some(bad), Slot::Parameter(_, set)) = (outside(range, r.ty), r.access.slot)
                else {
                    continue;
                };
                let mut p = base.clone();
                set(&mut p, 0, bad);
                let err = match TensionPi::new(machine.clone(), p, 0.0) {
                    Err(e) => e.to_string(),
                    // The enum setters keep their value and `span` 0 saturates
                    // to the first span (1-based in, 0-based held): the
                    // block cannot hold those values, the FMU's set refuses
                    // them by the row.
                    Ok(_) if r.ty == VarType::Integer => continue,
                    Ok(_) => panic!("{} = {bad:?} accepted", r.name),
                };
                let name = r.access.each.name(&machine, &motors, 0, r.name);
                let want = format!("{name}: {} (got {})", range.rule(r.ty), bad.to_f64());
                assert!(err.contains(&want), "{err} lacks {want}");
                checked += 1;
            }
        }
        // T_ref, Kp_T, Ki_T, Kp_v, Ki_v, Tt, T_acc, taper.k, taper.R_core,
        // taper.R_max (mode, span and taper.mode: above), and the winder
        // functions' 18 bounded rows (winder_rows.rs; uflex has no dancer).
        assert_eq!(checked, 10 + WINDER_BOUNDED);
    }
}

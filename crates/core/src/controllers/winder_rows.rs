//! The rows of the tension PI's winder functions (`winder.rs`,
//! docs/coupling.md "Winder functions"): parameters, inputs and outputs,
//! each with its unit, range and description, in the row system of
//! `rows.rs` (the FMU's variables, its modelDescription.xml and the
//! block's validation all come from them).

use super::rows::{item, real, tunable, Each, PiRow, Slot};
use super::tension_pi::{TensionPiOutputs, TensionPiParameters};
use super::winder::GS_POINTS;
use super::LineInputs;
use crate::machine::row::{flag, input, output, parameter};
use crate::machine::{Range, Row, Value, VarType, Variability};

const NN: Range = Range::NON_NEGATIVE;
const POS: Range = Range::POSITIVE;

/// `break.fraction`: 0 (off) up to, not including, 1.
const FRACTION: Range = Range {
    max: Some(1.0),
    max_exclusive: true,
    ..Range::NON_NEGATIVE
};

/// A tunable Boolean parameter.
const fn switch(
    each: Each,
    name: &'static str,
    description: &'static str,
    get: fn(&TensionPiParameters, usize) -> Value,
    set: fn(&mut TensionPiParameters, usize, Value),
) -> PiRow {
    Row {
        ty: VarType::Boolean,
        unit: None,
        variability: Variability::Tunable,
        description,
        ..parameter(name, "", item(each, Slot::Parameter(get, set)))
    }
}

fn on(v: Value) -> bool {
    matches!(v, Value::Boolean(true))
}

/// The number of bounded rows here outside the dancers' (for the tests
/// that refuse each bound): 6 + 8 per motor roll, 8 of the line, 4
/// breakpoints.
pub const WINDER_BOUNDED: usize = 6 + 2 * GS_POINTS + 8 + GS_POINTS;

/// A gain-schedule factor row of loop `K` (`Kp_s<k>` or `Ki_s<k>`).
macro_rules! factor {
    ($name:literal, $field:ident, $k:literal, $what:literal) => {
        tunable(
            Each::MotorRoll,
            $name,
            "1",
            NN,
            concat!(
                "gain schedule: factor on the loop's ",
                $what,
                " at gain_schedule.v",
                $k
            ),
            |p, m| Value::Real(p.rolls[m].$field[$k - 1]),
            |p, m, v| p.rolls[m].$field[$k - 1] = real(v),
        )
    };
}

/// Each motor roll's winder functions.
pub static WINDER_LOOPS: [PiRow; 7 + 2 * GS_POINTS] = [
    tunable(
        Each::MotorRoll,
        "Kp_x",
        "1/s",
        NN,
        "dancer PI (mode 2), proportional: speed trim per m of dancer position error",
        |p, m| Value::Real(p.rolls[m].Kp_x),
        |p, m, v| p.rolls[m].Kp_x = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Ki_x",
        "1/s2",
        NN,
        "dancer PI (mode 2), integral",
        |p, m| Value::Real(p.rolls[m].Ki_x),
        |p, m, v| p.rolls[m].Ki_x = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "Kd_x",
        "1",
        NN,
        "dancer PI (mode 2): speed trim per m/s of dancer speed qdot",
        |p, m| Value::Real(p.rolls[m].Kd_x),
        |p, m, v| p.rolls[m].Kd_x = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "tau_c",
        "N.m",
        NN,
        "friction compensation, Coulomb: tau_c*sgn(omega) added to the feed-forward",
        |p, m| Value::Real(p.rolls[m].tau_c),
        |p, m, v| p.rolls[m].tau_c = real(v),
    ),
    tunable(
        Each::MotorRoll,
        "b_f",
        "N.m.s/rad",
        NN,
        "friction compensation, viscous: b_f*omega added to the feed-forward",
        |p, m| Value::Real(p.rolls[m].b_f),
        |p, m, v| p.rolls[m].b_f = real(v),
    ),
    Row {
        variability: Variability::Fixed,
        ..tunable(
            Each::MotorRoll,
            "R_est0",
            "m",
            POS,
            "start of the radius estimate R_est",
            |p, m| Value::Real(p.rolls[m].R_est0),
            |p, m, v| p.rolls[m].R_est0 = real(v),
        )
    },
    switch(
        Each::MotorRoll,
        "load_cell",
        "true: the tension loop closes on the indicated tension T_ind of the load cell at an \
         end of its span (with the cell's lag) instead of span[i].T",
        |p, m| Value::Boolean(p.rolls[m].load_cell),
        |p, m, v| p.rolls[m].load_cell = on(v),
    ),
    factor!("Kp_s1", Kp_s, 1, "proportional gain"),
    factor!("Kp_s2", Kp_s, 2, "proportional gain"),
    factor!("Kp_s3", Kp_s, 3, "proportional gain"),
    factor!("Kp_s4", Kp_s, 4, "proportional gain"),
    factor!("Ki_s1", Ki_s, 1, "integral gain"),
    factor!("Ki_s2", Ki_s, 2, "integral gain"),
    factor!("Ki_s3", Ki_s, 3, "integral gain"),
    factor!("Ki_s4", Ki_s, 4, "integral gain"),
];

/// A line parameter of the winder functions.
const fn line(
    name: &'static str,
    unit: &'static str,
    range: Range,
    description: &'static str,
    get: fn(&TensionPiParameters, usize) -> Value,
    set: fn(&mut TensionPiParameters, usize, Value),
) -> PiRow {
    tunable(Each::One, name, unit, range, description, get, set)
}

/// The line's winder parameters: diameter estimate, friction, web break.
pub static WINDER_LINE: [PiRow; 9] = [
    line(
        "diameter.T_f",
        "s",
        NN,
        "time constant of the radius estimate's filter on |v_line/omega| (0: none)",
        |p, _| Value::Real(p.diameter.T_f),
        |p, _, v| p.diameter.T_f = real(v),
    ),
    line(
        "diameter.v_min",
        "m/s",
        POS,
        "the radius estimate is held while |v_line| is below this",
        |p, _| Value::Real(p.diameter.v_min),
        |p, _, v| p.diameter.v_min = real(v),
    ),
    switch(
        Each::One,
        "diameter.use_estimate",
        "true: the winders' loops use R_est (and the inertia at it) instead of the measured R \
         and J in the feed-forward, the inertia compensation and the speed error",
        |p, _| Value::Boolean(p.diameter.use_estimate),
        |p, _, v| p.diameter.use_estimate = on(v),
    ),
    line(
        "friction.omega_eps",
        "rad/s",
        POS,
        "regularisation of the Coulomb compensation's sign, omega/sqrt(omega^2 + eps^2)",
        |p, _| Value::Real(p.friction_eps),
        |p, _, v| p.friction_eps = real(v),
    ),
    line(
        "break.fraction",
        "1",
        FRACTION,
        "web break: a monitored tension below this fraction of its set-point is a break's \
         sign (0: detection off)",
        |p, _| Value::Real(p.brk.fraction),
        |p, _, v| p.brk.fraction = real(v),
    ),
    line(
        "break.t_detect",
        "s",
        NN,
        "web break: how long a sign (low tension, dancer at a stop) must last",
        |p, _| Value::Real(p.brk.t_detect),
        |p, _, v| p.brk.t_detect = real(v),
    ),
    line(
        "break.v_run",
        "m/s",
        NN,
        "web break: signs count only while |v_ref| is above this",
        |p, _| Value::Real(p.brk.v_run),
        |p, _, v| p.brk.v_run = real(v),
    ),
    line(
        "break.decel",
        "m/s2",
        POS,
        "web break: deceleration of the stop ramp v_line_ref",
        |p, _| Value::Real(p.brk.decel),
        |p, _, v| p.brk.decel = real(v),
    ),
    line(
        "break.tau_stop",
        "N.m",
        POS,
        "web break: every roll's torque limit during the stop",
        |p, _| Value::Real(p.brk.tau_stop),
        |p, _, v| p.brk.tau_stop = real(v),
    ),
];

/// A breakpoint row.
macro_rules! breakpoint {
    ($name:literal, $k:literal) => {
        line(
            $name,
            "m/s",
            NN,
            "gain schedule: breakpoint over |v_ref| (increasing); factors held beyond the ends",
            |p, _| Value::Real(p.schedule.v[$k - 1]),
            |p, _, v| p.schedule.v[$k - 1] = real(v),
        )
    };
}

/// The gain schedule's breakpoints.
pub static GAIN_SCHEDULE: [PiRow; GS_POINTS] = [
    breakpoint!("gain_schedule.v1", 1),
    breakpoint!("gain_schedule.v2", 2),
    breakpoint!("gain_schedule.v3", 3),
    breakpoint!("gain_schedule.v4", 4),
];

/// Each dancer's loading and set-point.
pub static DANCER_LOOPS: [PiRow; 3] = [
    tunable(
        Each::Dancer,
        "G",
        "1",
        NN,
        "geometry factor of the loading force F = G*T_set - F_0 (2 for a 180 degree wrap)",
        |p, d| Value::Real(p.dancers[d].G),
        |p, d, v| p.dancers[d].G = real(v),
    ),
    tunable(
        Each::Dancer,
        "F_0",
        "N",
        Range::NONE,
        "loading force's offset: what the dancer's weight and spring add at q_ref \
         (N.m for a pendulum)",
        |p, d| Value::Real(p.dancers[d].F_0),
        |p, d, v| p.dancers[d].F_0 = real(v),
    ),
    Row {
        unit: None,
        ..tunable(
            Each::Dancer,
            "q_ref",
            "",
            Range::NONE,
            "dancer position set-point (m; rad for a pendulum)",
            |p, d| Value::Real(p.dancers[d].q_ref),
            |p, d, v| p.dancers[d].q_ref = real(v),
        )
    },
];

type PiInputRow = PiRow;

/// The measured line speed.
pub static LINE_SPEED: [PiInputRow; 1] = [Row {
    description: "measured line speed (an idler's surface speed <idler>.V) for the radius \
                  estimate",
    ..input(
        "v_line",
        "m/s",
        item(
            Each::One,
            Slot::Input(
                |u: &LineInputs, _| Value::Real(u.v_line),
                |u, _, v| u.v_line = real(v),
            ),
        ),
    )
}];

/// Each dancer's measured position and speed.
pub static DANCER_INPUTS: [PiInputRow; 2] = [
    Row {
        unit: None,
        description: "measured dancer position (the plant's <dancer>.q; m, rad for a pendulum)",
        ..input(
            "q",
            "",
            item(
                Each::Dancer,
                Slot::Input(
                    |u: &LineInputs, d| Value::Real(u.dancers[d].q),
                    |u, d, v| u.dancers[d].q = real(v),
                ),
            ),
        )
    },
    Row {
        unit: None,
        description: "measured dancer speed (the plant's <dancer>.qdot; m/s, rad/s)",
        ..input(
            "qdot",
            "",
            item(
                Each::Dancer,
                Slot::Input(
                    |u: &LineInputs, d| Value::Real(u.dancers[d].qdot),
                    |u, d, v| u.dancers[d].qdot = real(v),
                ),
            ),
        )
    },
];

/// Each load cell's indicated tension.
pub static LOAD_CELL_INPUTS: [PiInputRow; 1] = [Row {
    description: "indicated tension of the load cell (the plant's <roll>.T_ind)",
    ..input(
        "T_ind",
        "N",
        item(
            Each::LoadCell,
            Slot::Input(
                |u: &LineInputs, c| Value::Real(u.T_ind[c]),
                |u, c, v| u.T_ind[c] = real(v),
            ),
        ),
    )
}];

/// Each dancer's loading force.
pub static DANCER_FORCE: [PiRow; 1] = [Row {
    description: "loading force G*T_set - F_0 (to the plant's <dancer>.F; N.m for a pendulum's \
                  .tau)",
    ..output(
        "F",
        "N",
        item(
            Each::Dancer,
            Slot::Output(|o: &TensionPiOutputs, d| Value::Real(o.F[d])),
        ),
    )
}];

/// Each motor roll's radius estimate.
pub static RADIUS_ESTIMATE: [PiRow; 1] = [Row {
    description: "radius estimate (filtered |v_line/omega|)",
    ..output(
        "R_est",
        "m",
        item(
            Each::MotorRoll,
            Slot::Output(|o: &TensionPiOutputs, m| Value::Real(o.R_est[m])),
        ),
    )
}];

/// The web-break flag and the line speed reference in effect.
pub static BREAK_OUTPUTS: [PiRow; 2] = [
    Row {
        description: "a web break was detected (latched until reset)",
        ..flag(
            "web_break",
            item(
                Each::One,
                Slot::Output(|o: &TensionPiOutputs, _| Value::Boolean(o.web_break)),
            ),
        )
    },
    Row {
        description: "line speed reference in effect: v_ref, or the stop ramp after a web break \
                      (for the other controllers of the line)",
        ..output(
            "v_line_ref",
            "m/s",
            item(
                Each::One,
                Slot::Output(|o: &TensionPiOutputs, _| Value::Real(o.v_line_ref)),
            ),
        )
    },
];

/// The winder functions' inputs, in table order.
pub fn winder_inputs() -> [&'static [PiRow]; 3] {
    [&LINE_SPEED, &DANCER_INPUTS, &LOAD_CELL_INPUTS]
}

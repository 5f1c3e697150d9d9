//! The bytes of a hosted component's state (its FMU state, docs/fmi.md):
//! the value of every parameter and input in row order, then the block's
//! own state (`controllers::Block::snapshot`), all through the crate's one
//! codec (`r2r_core::codec`). The counts are checked against the component's
//! machine, so bytes of another machine's component are refused, not
//! misread. No FFI here.

use r2r_core::codec::{CodecError, Reader, Writer};
use r2r_core::controllers::drive::{DriveInputs, DriveState};
use r2r_core::controllers::speed_law::SpeedLawState;
use r2r_core::controllers::tension_pi::TensionPiState;
use r2r_core::controllers::{motor_rolls, DancerMeasurement, LineInputs, RollMeasurement};
use r2r_core::machine::Machine;

/// A number read back must be finite (a time, an integrator, a torque):
/// no writer produces another.
fn finite(what: &str, values: &[f64]) -> Result<(), CodecError> {
    match values.iter().find(|x| !x.is_finite()) {
        None => Ok(()),
        Some(x) => Err(CodecError::Corrupted(format!("{what} = {x}"))),
    }
}

/// A count read back must be this component's.
fn expect_len(what: &str, found: usize, expected: usize) -> Result<(), CodecError> {
    if found == expected {
        Ok(())
    } else {
        Err(CodecError::Corrupted(format!(
            "{what}: {found} values, this component has {expected}"
        )))
    }
}

/// The counts a component's state must have: its machine's.
pub(crate) struct Shape {
    motors: usize,
    spans: usize,
    dancers: usize,
    cells: usize,
}

impl Shape {
    pub(crate) fn of(m: &Machine) -> Shape {
        Shape {
            motors: motor_rolls(m).len(),
            spans: m.spans.len(),
            dancers: m.dancers().count(),
            cells: m.load_cells().count(),
        }
    }
}

pub(crate) fn write_line_inputs(w: &mut Writer, u: &LineInputs) {
    w.f64(u.v_ref);
    w.f64(u.v_ref_rate);
    w.len(u.rolls.len());
    for m in &u.rolls {
        w.f64(m.omega);
        w.f64(m.R);
        w.f64(m.J);
    }
    w.f64(u.v_line);
    w.f64s(&u.dancers.iter().map(|d| d.q).collect::<Vec<_>>());
    w.f64s(&u.dancers.iter().map(|d| d.qdot).collect::<Vec<_>>());
    w.f64s(&u.T_ind);
    // Last, where the state-corruption test writes its NaN.
    w.f64s(&u.T);
}

/// Line inputs of a machine of `shape`.
pub(crate) fn read_line_inputs(r: &mut Reader, shape: &Shape) -> Result<LineInputs, CodecError> {
    let v_ref = r.f64()?;
    let v_ref_rate = r.f64()?;
    let n = r.len(24)?;
    expect_len("roll measurements", n, shape.motors)?;
    let rolls = (0..n)
        .map(|_| {
            Ok(RollMeasurement {
                omega: r.f64()?,
                R: r.f64()?,
                J: r.f64()?,
            })
        })
        .collect::<Result<Vec<_>, CodecError>>()?;
    let v_line = r.f64()?;
    let q = r.f64s()?;
    let qdot = r.f64s()?;
    expect_len("dancer positions", q.len(), shape.dancers)?;
    expect_len("dancer speeds", qdot.len(), shape.dancers)?;
    let t_ind = r.f64s()?;
    expect_len("indicated tensions", t_ind.len(), shape.cells)?;
    let t = r.f64s()?;
    expect_len("span tensions", t.len(), shape.spans)?;
    Ok(LineInputs {
        v_ref,
        v_ref_rate,
        rolls,
        T: t,
        v_line,
        dancers: q
            .into_iter()
            .zip(qdot)
            .map(|(q, qdot)| DancerMeasurement { q, qdot })
            .collect(),
        T_ind: t_ind,
    })
}

pub(crate) fn write_tension_pi(w: &mut Writer, s: &TensionPiState) {
    w.f64(s.t);
    write_line_inputs(w, &s.inputs);
    w.f64s(&s.integral);
    w.bools(&s.limited);
    w.f64s(&s.integral_x);
    w.f64s(&s.R_est);
    w.f64(s.break_timer);
    w.bool(s.broken);
    w.f64(s.v_stop);
    // Last, where the state-corruption test writes its NaN.
    w.f64(s.acceleration);
}

pub(crate) fn read_tension_pi(r: &mut Reader, shape: &Shape) -> Result<TensionPiState, CodecError> {
    let t = r.f64()?;
    let inputs = read_line_inputs(r, shape)?;
    let integral = r.f64s()?;
    expect_len("integrators", integral.len(), shape.motors)?;
    let limited = r.bools()?;
    expect_len("limit flags", limited.len(), shape.motors)?;
    let integral_x = r.f64s()?;
    expect_len("dancer integrators", integral_x.len(), shape.motors)?;
    let r_est = r.f64s()?;
    expect_len("radius estimates", r_est.len(), shape.motors)?;
    let break_timer = r.f64()?;
    let broken = r.bool()?;
    let v_stop = r.f64()?;
    let acceleration = r.f64()?;
    finite("time", &[t])?;
    finite("integrator", &integral)?;
    finite("dancer integrator", &integral_x)?;
    finite("radius estimate", &r_est)?;
    finite("break timer or stop reference", &[break_timer, v_stop])?;
    finite("filtered acceleration", &[acceleration])?;
    if r_est.iter().any(|&x| x <= 0.0) {
        return Err(CodecError::Corrupted("a radius estimate <= 0".into()));
    }
    Ok(TensionPiState {
        t,
        inputs,
        integral,
        limited,
        acceleration,
        integral_x,
        R_est: r_est,
        break_timer,
        broken,
        v_stop,
    })
}

pub(crate) fn write_speed_law(w: &mut Writer, s: &SpeedLawState) {
    w.f64(s.t);
    write_line_inputs(w, &s.inputs);
}

pub(crate) fn read_speed_law(r: &mut Reader, shape: &Shape) -> Result<SpeedLawState, CodecError> {
    let t = r.f64()?;
    finite("time", &[t])?;
    Ok(SpeedLawState {
        t,
        inputs: read_line_inputs(r, shape)?,
    })
}

pub(crate) fn write_drive(w: &mut Writer, s: &DriveState) {
    w.f64(s.t);
    w.f64(s.tau);
    w.f64(s.inputs.tau_ref);
    w.bool(s.torque_limited);
}

pub(crate) fn read_drive(r: &mut Reader) -> Result<DriveState, CodecError> {
    let (t, tau, tau_ref) = (r.f64()?, r.f64()?, r.f64()?);
    finite("time, shaft torque or command", &[t, tau, tau_ref])?;
    Ok(DriveState {
        t,
        tau,
        inputs: DriveInputs { tau_ref },
        torque_limited: r.bool()?,
    })
}

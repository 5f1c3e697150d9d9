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
use r2r_core::controllers::{LineInputs, RollMeasurement};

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

pub(crate) fn write_line_inputs(w: &mut Writer, u: &LineInputs) {
    w.f64(u.v_ref);
    w.f64(u.v_ref_rate);
    w.len(u.rolls.len());
    for m in &u.rolls {
        w.f64(m.omega);
        w.f64(m.R);
        w.f64(m.J);
    }
    w.f64s(&u.T);
}

/// Line inputs of `motors` motor rolls and `spans` spans.
pub(crate) fn read_line_inputs(
    r: &mut Reader,
    motors: usize,
    spans: usize,
) -> Result<LineInputs, CodecError> {
    let v_ref = r.f64()?;
    let v_ref_rate = r.f64()?;
    let n = r.len(24)?;
    expect_len("roll measurements", n, motors)?;
    let rolls = (0..n)
        .map(|_| {
            Ok(RollMeasurement {
                omega: r.f64()?,
                R: r.f64()?,
                J: r.f64()?,
            })
        })
        .collect::<Result<Vec<_>, CodecError>>()?;
    let t = r.f64s()?;
    expect_len("span tensions", t.len(), spans)?;
    Ok(LineInputs {
        v_ref,
        v_ref_rate,
        rolls,
        T: t,
    })
}

pub(crate) fn write_tension_pi(w: &mut Writer, s: &TensionPiState) {
    w.f64(s.t);
    write_line_inputs(w, &s.inputs);
    w.f64s(&s.integral);
    w.bools(&s.limited);
    w.f64(s.acceleration);
}

pub(crate) fn read_tension_pi(
    r: &mut Reader,
    motors: usize,
    spans: usize,
) -> Result<TensionPiState, CodecError> {
    let t = r.f64()?;
    let inputs = read_line_inputs(r, motors, spans)?;
    let integral = r.f64s()?;
    expect_len("integrators", integral.len(), motors)?;
    let limited = r.bools()?;
    expect_len("limit flags", limited.len(), motors)?;
    let acceleration = r.f64()?;
    finite("time", &[t])?;
    finite("integrator", &integral)?;
    finite("filtered acceleration", &[acceleration])?;
    Ok(TensionPiState {
        t,
        inputs,
        integral,
        limited,
        acceleration,
    })
}

pub(crate) fn write_speed_law(w: &mut Writer, s: &SpeedLawState) {
    w.f64(s.t);
    write_line_inputs(w, &s.inputs);
}

pub(crate) fn read_speed_law(
    r: &mut Reader,
    motors: usize,
    spans: usize,
) -> Result<SpeedLawState, CodecError> {
    let t = r.f64()?;
    finite("time", &[t])?;
    Ok(SpeedLawState {
        t,
        inputs: read_line_inputs(r, motors, spans)?,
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

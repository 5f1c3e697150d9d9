//! The FMI face of a hosted component (`r2r_interface::component`): the instance
//! methods that differ from the plant's when the resources name a
//! component (`resources/component.toml`). Everything else (state machine,
//! logger, setup, value-reference lookup through the instance's table) is
//! the plant's own code. No `unsafe` here.

use super::fmu_state::{Core, FmuState};
use super::instance::{time_slack, wrong_type, Instance, ERROR, OK, WARNING};
use super::logger::Category;
use super::state_machine::FmiState;
use r2r_core::controllers::BlockError;
use r2r_core::machine::row::shown;
use r2r_interface::component::STRICT_INPUTS;
use r2r_interface::{Causality, Value, VarType};

pub(super) fn get(
    inst: &mut Instance,
    fname: &str,
    vrs: &[u32],
    ty: VarType,
) -> Result<Vec<Value>, fmi2_status::Status> {
    let mut out = Vec::with_capacity(vrs.len());
    for &vr in vrs {
        if let Err(msg) = inst.lookup(fname, vr, ty).map(|_| ()) {
            return Err(inst.error(&msg));
        }
        match inst.component.as_deref().and_then(|c| c.get(vr)) {
            Some(v) => out.push(v),
            None => return Err(inst.error(&format!("{fname}: unknown value reference {vr}"))),
        }
    }
    Ok(out)
}

/// Sets `values` one by one; on a refusal the values before it stay set
/// and the refusal is named.
pub(super) fn set(
    inst: &mut Instance,
    fname: &str,
    vrs: &[u32],
    values: &[Value],
    ty: VarType,
) -> fmi2_status::Status {
    let run = inst.state.initialized();
    let mut status = OK;
    for (&vr, &v) in vrs.iter().zip(values) {
        // An unknown reference is the component's to name.
        if let Some(var) = inst.table().get(vr).filter(|var| var.ty != ty) {
            return inst.error(&wrong_type(fname, vr, var, ty.name()));
        }
        if let Some(kept) = outside_measurement(inst, vr, v) {
            warn_once(inst, fname, vr, v, kept);
            status = WARNING;
            continue;
        }
        let result = inst
            .component
            .as_deref_mut()
            .map_or(Err("no component".into()), |c| c.set(vr, v, run));
        if let Err(why) = result {
            return inst.error(&format!("{fname}: {why}"));
        }
        inst.input_notices.valid.insert(vr);
    }
    status
}

/// Which measurement inputs have had a value in range, and which have been
/// warned about, since fmi2Instantiate or fmi2Reset (an episode).
#[derive(Debug, Default, Clone)]
pub(crate) struct InputNotices {
    valid: std::collections::BTreeSet<u32>,
    warned: std::collections::BTreeSet<u32>,
}

/// For an input (a measurement of the plant) that `v` puts outside its
/// range while `strict_inputs` is false: the value the component keeps
/// (its start value or the last one in range). Masters commonly start every
/// connector at 0 before the first real values arrive (fmpy's
/// simulate_ssp does), and a radius of 0 is no measurement: the component
/// goes on with what it has rather than stopping the whole simulation.
/// Non-finite values are still refused: no master sends them by default.
fn outside_measurement(inst: &Instance, vr: u32, v: Value) -> Option<Value> {
    let var = inst.table().get(vr)?;
    let x = match v {
        Value::Real(x) if x.is_finite() => x,
        Value::Integer(i) => i as f64,
        _ => return None,
    };
    if var.causality != Causality::Input || var.range.contains(x) {
        return None;
    }
    let component = inst.component.as_deref()?;
    let strict = inst
        .table()
        .by_name(STRICT_INPUTS.name)
        .and_then(|p| component.get(p.vr));
    if strict == Some(Value::Boolean(true)) {
        return None;
    }
    component.get(vr)
}

/// Logs, once per input and episode, that `v` was not taken and `kept` is
/// used instead (every such set still returns fmi2Warning).
fn warn_once(inst: &mut Instance, fname: &str, vr: u32, v: Value, kept: Value) {
    if !inst.input_notices.warned.insert(vr) {
        return;
    }
    let Some(var) = inst.table().get(vr) else {
        return;
    };
    let unit = var.unit.map_or(String::new(), |u| format!(" {u}"));
    let which = if inst.input_notices.valid.contains(&vr) {
        "the last value in range"
    } else {
        "its start value"
    };
    let msg = format!(
        "{fname}: {} = {} is outside its range ({}): the controller uses {which}, {}{unit}, \
         until a value in range arrives (logged once per input until {}; \
         {} = true refuses such values)",
        var.name,
        shown(v),
        var.range.rule(var.ty),
        shown(kept),
        inst.api.reset,
        STRICT_INPUTS.name,
    );
    inst.logger
        .log_always(WARNING, Category::StatusWarning, &msg);
}

pub(super) fn exit_initialization_mode(inst: &mut Instance) -> fmi2_status::Status {
    let f = inst.api.exit_initialization_mode;
    let t0 = inst.start_time;
    let result = inst.component.as_deref_mut().map(|c| c.start(t0));
    match result {
        Some(Ok(())) => {
            inst.state = FmiState::StepComplete;
            inst.last_successful_time = t0;
            OK
        }
        Some(Err(BlockError::Invalid(errs))) => {
            for e in errs {
                inst.error(&format!("{f}: invalid parameter {}: {}", e.field, e.reason));
            }
            ERROR
        }
        Some(Err(e)) => inst.error(&format!("{f}: {e}")),
        None => inst.error(&format!("{f}: no component")),
    }
}

pub(super) fn do_step(inst: &mut Instance, t_c: f64, h: f64) -> fmi2_status::Status {
    let f = inst.api.do_step;
    let t = inst.component.as_deref().map_or(t_c, |c| c.time());
    if let Some(stop) = inst.stop_time {
        if t + h > stop + time_slack(stop) {
            return inst.error(&format!(
                "{f}: the step to t = {} s passes the stop time {stop} s set by {}",
                t + h,
                inst.api.setup_experiment
            ));
        }
    }
    let result = inst.component.as_deref_mut().map(|c| c.step(t_c, h));
    let status = match result {
        Some(Ok(notices)) if notices.is_empty() => OK,
        Some(Ok(notices)) => {
            for n in notices {
                inst.logger.log(
                    WARNING,
                    Category::StatusWarning,
                    &format!("{f}: {}: {}", n.variable, n.message),
                );
            }
            WARNING
        }
        Some(Err(e)) => inst.error(&format!("{f}: {e}")),
        None => inst.error(&format!("{f}: no component")),
    };
    if status != ERROR {
        inst.last_successful_time = inst.component.as_deref().map_or(t_c, |c| c.time());
    }
    inst.last_step_status = status;
    status
}

/// The component's bytes of `s`, or why there are none (a plant's state).
fn component_bytes(s: &FmuState) -> Result<&[u8], String> {
    match &s.core {
        Core::Component(bytes) => Ok(bytes),
        _ => Err("the state is the plant's, not this component's".into()),
    }
}

/// fmi2SetFMUstate: the component's own state (`Component::load`, which
/// rebuilds the block of a state taken after initialization); a plant's
/// state is refused.
pub(super) fn set_fmu_state(inst: &mut Instance, s: &FmuState) -> fmi2_status::Status {
    let f = inst.api.set_fmu_state;
    let running = s.fmi_state.initialized();
    let loaded = match inst.component.as_deref_mut() {
        Some(c) => component_bytes(s).and_then(|bytes| c.load(bytes, running)),
        None => Err("no component".into()),
    };
    if let Err(why) = loaded {
        return inst.error(&format!("{f}: {why}"));
    }
    inst.restore_fmi_record(s);
    OK
}

/// fmi2DeSerializeFMUstate: the component's bytes are read now, on a copy,
/// so that a state that cannot be set is refused here rather than at
/// fmi2SetFMUstate.
pub(super) fn check_state(inst: &Instance, s: &FmuState) -> Result<(), fmi2_status::Status> {
    let f = inst.api.deserialize_fmu_state;
    let running = s.fmi_state.initialized();
    let checked = match inst.component.as_deref() {
        Some(c) => component_bytes(s).and_then(|bytes| c.boxed_clone().load(bytes, running)),
        None => Err("no component".into()),
    };
    checked.map_err(|why| inst.error(&format!("{f}: {why}")))
}

pub(super) fn reset(inst: &mut Instance) {
    if let Some(c) = inst.component.as_deref_mut() {
        c.reset();
    }
    inst.input_notices = InputNotices::default();
}

/// fmi2Status under a name this file can use in signatures.
mod fmi2_status {
    pub type Status = fmi_sys::fmi2::fmi2Status;
}

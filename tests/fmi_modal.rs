//! The modal string (docs/model.md "The modal string") through the C ABI:
//! a machine built with `string_model = "modal"` runs in Co-Simulation with
//! the grid's outputs, replays bit for bit from an FMU state, and in Model
//! Exchange declares its modes as states (`state.span[i].w_mode[k]`,
//! `state.span[i].wdot_mode[k]`) whose derivatives and exact directional
//! derivatives are the core's; switching a grid instance to the modal
//! string in Model Exchange is refused (it changes the states).

use crate::fmi_support;
use fmi_support::*;
use fmi_sys::fmi2::*;
use r2r_core::machine::StringModel;
use r2r_core::model::Model;
use r2r_core::solver::System;
use r2r_core::Machine;
use std::ptr::null_mut;

const H: f64 = 0.01;

/// one_span with the modal string of `k` modes and the seed's initial velocity.
fn modal(k: i64) -> Machine {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.string_model = StringModel::Modal;
    m.parameters.K = k;
    m.spans[0].b0 = 0.1;
    m
}

#[test]
fn modal_string_runs_and_replays_from_an_fmu_state() {
    let m = modal(6);
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    assert_eq!(f.set_real("unwinder.tau", -4.0), OK);
    f.record(0.0, H, 10);
    let w = f.get_real("span[1].w_50");
    assert!(w.is_finite() && w != 0.0, "w_50 = {w}");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let a = f.record(10.0 * H, H, 10);
    assert_eq!(f.set_state(s), OK);
    let b = f.record(10.0 * H, H, 10);
    assert_eq!(a, b, "replay from the FMU state");
    // Serialized into a fresh instance of the same FMU: the same run.
    let (st, bytes) = f.serialize(s);
    assert_eq!(st, OK);
    let g = r.instantiate();
    let mut s2: fmi2FMUstate = null_mut();
    assert_eq!(g.deserialize(&bytes, &mut s2), OK, "{:?}", g.take_log());
    assert_eq!(g.set_state(s2), OK, "{:?}", g.take_log());
    assert_eq!(g.record(10.0 * H, H, 10), a);
    assert_eq!(f.free_state(&mut s), OK);
    assert_eq!(g.free_state(&mut s2), OK);
}

#[test]
fn model_exchange_declares_the_modes_and_their_derivatives() {
    type GetDerivatives = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    type Enter = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
    // SAFETY: the library the tests load; the symbols have these FMI types.
    let lib = unsafe { libloading::Library::new(library_path()) }.expect("library");
    let get_derivatives: libloading::Symbol<GetDerivatives> =
        unsafe { lib.get(b"fmi2GetDerivatives\0") }.expect("fmi2GetDerivatives");
    let enter_ct: libloading::Symbol<Enter> =
        unsafe { lib.get(b"fmi2EnterContinuousTimeMode\0") }.expect("symbol");
    let k = 5;
    let m = modal(k);
    let r = Resources::new(&m);
    let f = Fmu::instantiate_me(&r.uri(), &r.guid(), &m).expect("ME instance");
    f.initialize();
    assert_eq!(unsafe { enter_ct(f.c) }, OK, "{:?}", f.take_log());
    let names: Vec<String> = f.table.states().map(|v| v.name.clone()).collect();
    let k = k as usize;
    assert_eq!(names.len(), 2 * 2 + 1 + 2 * k);
    assert_eq!(names[5], "state.span[1].w_mode[1]");
    assert_eq!(names[5 + k], "state.span[1].wdot_mode[1]");
    // The core's right-hand side at the start, bit for bit.
    let mut model = Model::new(m.clone()).expect("valid");
    model.hold_start_inputs(0.0);
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let mut expected = vec![0.0; y.len()];
    model.rhs(0.0, &y, &mut expected);
    let mut dx = vec![f64::NAN; names.len()];
    assert_eq!(
        unsafe { get_derivatives(f.c, dx.as_mut_ptr(), names.len()) },
        OK
    );
    assert_eq!(dx, expected);
    // At rest, d(r_1')/d(q_1) = -(c^2 - v^2)*(pi/L)^2 = -(T/m)*(pi/L)^2.
    let unknown = [f.vr("der(state.span[1].wdot_mode[1])")];
    let known = [f.vr("state.span[1].w_mode[1]")];
    let mut dv = [f64::NAN];
    // SAFETY: FMI contract; the arrays outlive the call.
    let s = unsafe {
        (api().fmi2GetDirectionalDerivative.unwrap())(
            f.c,
            unknown.as_ptr(),
            1,
            known.as_ptr(),
            1,
            [1.0].as_ptr(),
            dv.as_mut_ptr(),
        )
    };
    assert_eq!(s, OK, "{:?}", f.take_log());
    let c2 = m.parameters.T_init / m.web.mass_per_length();
    let expected = -c2 * (std::f64::consts::PI / m.spans[0].L).powi(2);
    assert!(
        (dv[0] / expected - 1.0).abs() < 1e-12,
        "{} vs {expected}",
        dv[0]
    );
}

#[test]
fn switching_a_grid_instance_to_modes_in_model_exchange_is_refused() {
    let m = Machine::preset("one_span").expect("preset");
    let r = Resources::new(&m);
    let f = Fmu::instantiate_me(&r.uri(), &r.guid(), &m).expect("ME instance");
    assert_eq!(f.setup(None, 0.0), OK);
    assert_eq!(f.set_integer("string_model", 1), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(f.logged(&["continuous states"]), "{:?}", f.take_log());
}

#[test]
fn as_many_modes_as_grid_nodes_are_refused_in_model_exchange_too() {
    // one_span at n = 50 has 49 interior nodes: K = 49 modes give the same
    // number of states, with other meanings.
    let m = Machine::preset("one_span").expect("preset");
    let r = Resources::new(&m);
    let f = Fmu::instantiate_me(&r.uri(), &r.guid(), &m).expect("ME instance");
    assert_eq!(f.setup(None, 0.0), OK);
    assert_eq!(f.set_integer("string_model", 1), OK);
    assert_eq!(f.set_integer("K", 49), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.exit_init(), ERROR);
    assert!(f.logged(&["string_model and K"]), "{:?}", f.take_log());
}

//! FMU state through the C ABI: get/set replay, serialization round trip
//! across instances, and refusal of foreign or damaged buffers.

use crate::fmi_support;
use fmi_support::*;
use fmi_sys::fmi2::fmi2FMUstate;
use std::ptr::null_mut;

const H: f64 = 0.01;

/// one_span with a torque and a disturbance ramp, stepped to t = 10*H.
fn started(r: &Resources) -> Fmu {
    let f = r.instantiate();
    f.initialize();
    assert_eq!(f.set_real("unwinder.tau", -4.0), OK);
    assert_eq!(f.set_real("span[1].disturbance", 1e-4), OK);
    f.record(0.0, H, 10);
    f
}

/// Ten steps from t = 10*H with a derivative set for the first one.
fn continue_run(f: &Fmu) -> Vec<u64> {
    assert_eq!(f.set_derivative("span[1].disturbance", 1, 2e-3), OK);
    f.record(10.0 * H, H, 10)
}

#[test]
fn get_set_replay_is_bit_identical() {
    let r = Resources::preset("one_span");
    let f = started(&r);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let a = continue_run(&f);
    assert_eq!(f.set_state(s), OK);
    let b = continue_run(&f);
    assert_eq!(a, b);
    // Getting into the same slot reuses it; replay once more.
    let before = s;
    assert_eq!(f.set_state(s), OK);
    assert_eq!(f.get_state(&mut s), OK);
    assert_eq!(s, before);
    let c = continue_run(&f);
    assert_eq!(a, c);
    assert_eq!(f.free_state(&mut s), OK);
    assert!(s.is_null());
}

#[test]
fn serialized_state_round_trips_into_another_instance() {
    let r = Resources::preset("one_span");
    let f = started(&r);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let (st, bytes) = f.serialize(s);
    assert_eq!(st, OK);
    let a = continue_run(&f);

    // A fresh instance, still in Instantiated, takes the whole state.
    let g = r.instantiate();
    let mut s2: fmi2FMUstate = null_mut();
    assert_eq!(g.deserialize(&bytes, &mut s2), OK, "{:?}", g.take_log());
    assert_eq!(g.set_state(s2), OK, "{:?}", g.take_log());
    let b = continue_run(&g);
    assert_eq!(a, b);
    // Serializing the deserialized state gives the same bytes.
    let (st, again) = g.serialize(s2);
    assert_eq!(st, OK);
    assert_eq!(again, bytes);
    assert_eq!(g.free_state(&mut s2), OK);
    assert_eq!(f.free_state(&mut s), OK);
}

#[test]
fn state_taken_in_initialization_mode_restores_parameters() {
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    assert_eq!(f.setup(Some(1e-6), 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_integer("n", 20), OK);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    assert_eq!(f.set_integer("n", 30), OK);
    assert_eq!(f.set_state(s), OK);
    assert_eq!(f.get_integers(&[f.vr("n")]).1, vec![20]);
    assert_eq!(f.exit_init(), OK);
    assert_eq!(f.do_step(0.0, H), OK);
    assert_eq!(f.free_state(&mut s), OK);
}

#[test]
fn damaged_or_foreign_buffers_are_refused() {
    let r = Resources::preset("one_span");
    let f = started(&r);
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let (_, bytes) = f.serialize(s);

    let other = Resources::preset("two_span");
    let o = other.instantiate();
    o.initialize();
    let mut so: fmi2FMUstate = null_mut();
    assert_eq!(o.get_state(&mut so), OK);
    let (_, foreign) = o.serialize(so);

    let g = r.instantiate();
    let mut out: fmi2FMUstate = null_mut();
    let mut refused = |blob: &[u8], words: &[&str]| {
        g.take_log();
        assert_eq!(g.deserialize(blob, &mut out), ERROR);
        assert!(out.is_null());
        assert!(g.logged(words), "{words:?}: {:?}", g.take_log());
    };
    refused(
        &bytes[..bytes.len() - 1],
        &["fmi2DeSerializeFMUstate", "truncated"],
    );
    refused(&bytes[..30], &["fmi2DeSerializeFMUstate"]);
    refused(&[], &["fmi2DeSerializeFMUstate", "too short"]);
    let mut corrupt = bytes.clone();
    let k = corrupt.len() - 20;
    corrupt[k] ^= 1;
    refused(&corrupt, &["fmi2DeSerializeFMUstate", "corrupted"]);
    let mut version = bytes.clone();
    version[8] = 99;
    refused(&version, &["fmi2DeSerializeFMUstate", "version 99"]);
    refused(&foreign, &["fmi2DeSerializeFMUstate", "another machine"]);
    let mut longer = bytes.clone();
    longer.push(0);
    refused(&longer, &["fmi2DeSerializeFMUstate", "trailing"]);

    // A state of another machine is refused by fmi2SetFMUstate too.
    let h = r.instantiate();
    assert_eq!(h.set_state(so), ERROR);
    assert!(h.logged(&["fmi2SetFMUstate", "another machine"]));
    assert_eq!(o.free_state(&mut so), OK);
    assert_eq!(f.free_state(&mut s), OK);
}

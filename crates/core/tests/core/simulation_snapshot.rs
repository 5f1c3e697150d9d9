//! The stepping core's snapshot: restoring and repeating an interval
//! reproduces it bit for bit, also through the byte format (issue 2 item 3).

use r2r_core::machine::ControlMode;
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, Snapshot};
use r2r_core::solver::Method;
use r2r_core::Machine;

/// The ramp with `method`, chosen by the `integrator` parameter.
fn ramp_machine(method: Method) -> Simulation {
    let mut m = Machine::preset("uflex").expect("preset");
    m.parameters.control_mode = ControlMode::SpeedRegulation;
    m.parameters.integrator = method.index();
    m.spans[0].b0 = 0.1;
    let sim = Simulation::new(m, 0.0, 1e-6).expect("valid machine");
    assert_eq!(sim.method(), method);
    sim
}

/// v_ref ramping at 0.5 m/s^2, given as value + rate at each step.
fn advance(sim: &mut Simulation, steps: usize, h: f64) -> Vec<u64> {
    let (rolls, spans) = {
        let m = sim.model().machine();
        (m.rolls.len(), m.spans.len())
    };
    let mut trace = Vec::new();
    for _ in 0..steps {
        let t = sim.time();
        let mut value = InputValues::zeros(rolls, spans);
        let mut rate = InputValues::zeros(rolls, spans);
        value.v_ref = 0.5 * t;
        rate.v_ref = 0.5;
        value.disturbance[1] = 1e-3 * (40.0 * t).sin();
        rate.disturbance[1] = 40e-3 * (40.0 * t).cos();
        sim.set_inputs(value, rate).expect("inputs of this machine");
        sim.do_step(h).expect("step");
        trace.extend(sim.state().iter().map(|v| v.to_bits()));
        let out = sim.outputs();
        trace.extend(out.spans.iter().map(|s| s.T.to_bits()));
    }
    trace
}

#[test]
fn restore_replays_bit_for_bit() {
    for method in Method::ALL {
        let mut sim = ramp_machine(method);
        advance(&mut sim, 20, 0.01);
        let snap = sim.snapshot();
        let first = advance(&mut sim, 10, 0.01);
        let stats_first = sim.stats();
        sim.restore(&snap).expect("same machine");
        let second = advance(&mut sim, 10, 0.01);
        assert_eq!(first, second, "{method:?}");
        assert_eq!(stats_first, sim.stats(), "{method:?}");
    }
}

/// A snapshot carries its method (the `integrator` parameter is in its
/// machine): restored into a simulation of another method, the run goes on
/// with the snapshot's method, as it went from the snapshot.
#[test]
fn restore_into_another_method_takes_the_snapshots_method() {
    for (from, into) in [
        (Method::Verner65, Method::Rk43),
        (Method::Rk43, Method::DormandPrince54),
    ] {
        let mut sim = ramp_machine(from);
        advance(&mut sim, 20, 0.01);
        let snap = sim.snapshot();
        let first = advance(&mut sim, 10, 0.01);
        let mut other = ramp_machine(into);
        advance(&mut other, 3, 0.01);
        other.restore(&snap).expect("same machine");
        assert_eq!(other.method(), from);
        assert_eq!(other.model().machine().parameters.integrator, from.index());
        assert_eq!(
            first,
            advance(&mut other, 10, 0.01),
            "{from:?} into {into:?}"
        );
    }
}

#[test]
fn byte_format_round_trips_and_refuses_damage() {
    for method in Method::ALL {
        let mut sim = ramp_machine(method);
        advance(&mut sim, 5, 0.01);
        let snap = sim.snapshot();
        let bytes = snap.to_bytes();
        let back = Snapshot::from_bytes(&bytes).expect("round trip");
        assert_eq!(back, snap, "{method:?}");
        assert_eq!(back.to_bytes(), bytes, "{method:?}");
        let first = advance(&mut sim, 5, 0.01);
        sim.restore(&back).expect("same machine");
        assert_eq!(sim.method(), method);
        assert_eq!(first, advance(&mut sim, 5, 0.01), "{method:?}");
    }

    let mut sim = ramp_machine(Method::default());
    advance(&mut sim, 5, 0.01);
    let bytes = sim.snapshot().to_bytes();

    for cut in [0, 7, bytes.len() / 2, bytes.len() - 1] {
        assert!(
            Snapshot::from_bytes(&bytes[..cut]).is_err(),
            "truncated at {cut}"
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(Snapshot::from_bytes(&longer).is_err());
    let mut bad_version = bytes.clone();
    bad_version[0] ^= 0xff;
    assert!(Snapshot::from_bytes(&bad_version).is_err());
}

#[test]
fn snapshot_of_another_layout_is_refused() {
    let mut sim = ramp_machine(Method::default());
    let mut other = Machine::preset("uflex").expect("preset");
    other.parameters.n = 20;
    let other = Simulation::new(other, 0.0, 1e-6).expect("valid");
    assert!(sim.restore(&other.snapshot()).is_err());
}

#[test]
fn invalid_steps_are_refused() {
    let mut sim = ramp_machine(Method::default());
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(sim.do_step(h).is_err(), "h = {h}");
    }
    assert_eq!(sim.time(), 0.0);
}

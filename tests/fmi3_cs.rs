//! FMI 3.0 Co-Simulation beyond FMI 2.0's: event mode and early return at
//! a switch, the adjoint derivative against the directional one, FMU
//! states that give the same run twice.

use crate::fmi3_support;

use fmi3_support::{Fmu3, OK, WARNING};
use r2r_core::machine::Machine;
use r2r_interface::VarType;

/// one_span without holding torques goes slack inside the first 0.1 s
/// (tests/fmi_events.rs): with early return the step ends there, says
/// so, and the importer goes through Event Mode and on.
#[test]
fn a_step_returns_early_at_a_slack_event_and_event_mode_follows() {
    let machine = Machine::preset("one_span").expect("preset");
    let f = Fmu3::cs_events(&machine, true, true);
    f.initialize(Some(1e-6));
    let taus = [f.vr("unwinder.tau"), f.vr("rewinder.tau")];
    assert_eq!(f.set_f64(&taus, &[0.0, 0.0]), OK);
    let slack = f.vr("span[1].slack");
    let h = 0.1;
    let (mut t, mut early_at) = (0.0, None);
    for _ in 0..20 {
        let s = f.step(t, h);
        assert!(s.status == OK || s.status == WARNING, "{s:?} {:?}", f.log());
        if s.early {
            assert!(s.event, "an early return in event mode is an event");
            assert!(s.last > t && s.last < t + h, "{s:?}");
            early_at = Some(s.last);
            t = s.last;
            break;
        }
        t = s.last;
    }
    let _ = t;
    let t_event = early_at.expect("no early return in 2 s");
    let mut b = [false];
    // SAFETY: a live instance, sized buffers.
    unsafe {
        assert_eq!(
            r2r_fmi3::fmi3GetBoolean(f.c, &slack, 1, b.as_mut_ptr(), 1),
            OK
        );
        assert!(
            b[0],
            "span[1] is slack at the early return t = {t_event}: {:?}",
            f.log()
        );
        assert_eq!(r2r_fmi3::fmi3EnterEventMode(f.c), OK);
        let (mut a, mut term, mut c, mut d, mut e, mut tn) = (true, true, true, true, true, 0.0);
        assert_eq!(
            r2r_fmi3::fmi3UpdateDiscreteStates(
                f.c, &mut a, &mut term, &mut c, &mut d, &mut e, &mut tn
            ),
            OK
        );
        assert!(!a && !term && !e);
        assert_eq!(r2r_fmi3::fmi3EnterStepMode(f.c), OK);
    }
    // On from the event's time, which the FMU keeps as its own, to the end
    // of this run (the rewinder, unheld, runs to its core: fmi3Discard
    // with terminateSimulation).
    let s = f.step(t_event, h);
    assert!(s.last > t_event, "{s:?} {:?}", f.log());
    assert!(s.status != fmi3_support::ERROR, "{s:?} {:?}", f.log());
    assert_eq!(s.terminate, s.status == fmi3_support::DISCARD);
}

/// The adjoint with a unit seed on output i is row i of the Jacobian: the
/// directional derivatives with unit seeds on each input, bit for bit.
#[test]
fn the_adjoint_derivative_is_the_transpose_of_the_directional_one() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    let (s, _) = f.do_step(0.0, 0.01);
    assert_eq!(s, OK);
    let unknowns = [
        f.vr("span[1].T"),
        f.vr("unwinder.tau_motor"),
        f.vr("span[2].w_50"),
    ];
    let knowns = [
        f.vr("unwinder.tau"),
        f.vr("v_ref"),
        f.vr("span[1].disturbance"),
    ];
    for (i, _) in unknowns.iter().enumerate() {
        let mut seed = [0.0; 3];
        seed[i] = 1.0;
        let mut adj = [0.0; 3];
        // SAFETY: sized buffers.
        let s = unsafe {
            r2r_fmi3::fmi3GetAdjointDerivative(
                f.c,
                unknowns.as_ptr(),
                3,
                knowns.as_ptr(),
                3,
                seed.as_ptr(),
                3,
                adj.as_mut_ptr(),
                3,
            )
        };
        assert_eq!(s, OK, "{:?}", f.log());
        for (j, &known) in knowns.iter().enumerate() {
            let mut d = [0.0; 3];
            // SAFETY: sized buffers.
            let s = unsafe {
                r2r_fmi3::fmi3GetDirectionalDerivative(
                    f.c,
                    unknowns.as_ptr(),
                    3,
                    &known,
                    1,
                    [1.0].as_ptr(),
                    1,
                    d.as_mut_ptr(),
                    3,
                )
            };
            assert_eq!(s, OK);
            assert_eq!(adj[j].to_bits(), d[i].to_bits(), "d{i}/d{j}");
        }
    }
    let mut rate = [0.0];
    // SAFETY: sized buffers.
    let s = unsafe {
        r2r_fmi3::fmi3GetOutputDerivatives(f.c, &unknowns[0], 1, [1].as_ptr(), rate.as_mut_ptr(), 1)
    };
    assert_eq!(s, OK);
    assert!(rate[0].is_finite());
}

/// A state taken, serialized and read back gives the same steps again.
#[test]
fn a_serialized_state_gives_the_same_run_twice() {
    let machine = Machine::preset("two_span").expect("preset");
    let f = Fmu3::cs(&machine);
    f.initialize(Some(1e-6));
    let dist = f.vr("span[1].disturbance");
    let outs = f.outputs(VarType::Real);
    let run = |t0: f64| {
        let mut bits = Vec::new();
        for k in 0..5 {
            assert_eq!(f.set_f64(&[dist], &[1e-4 * k as f64]), OK, "{:?}", f.log());
            let (s, _) = f.do_step(t0 + k as f64 * 0.01, 0.01);
            assert_eq!(s, OK, "{:?}", f.log());
            bits.extend(f.get_f64(&outs, outs.len()).1.iter().map(|x| x.to_bits()));
        }
        bits
    };
    run(0.0);
    let mut state = std::ptr::null_mut();
    let mut size = 0;
    // SAFETY: a live instance and our own state.
    let bytes = unsafe {
        assert_eq!(r2r_fmi3::fmi3GetFMUState(f.c, &mut state), OK);
        assert_eq!(
            r2r_fmi3::fmi3SerializedFMUStateSize(f.c, state, &mut size),
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            r2r_fmi3::fmi3SerializeFMUState(f.c, state, bytes.as_mut_ptr(), size),
            OK
        );
        assert_eq!(r2r_fmi3::fmi3FreeFMUState(f.c, &mut state), OK);
        bytes
    };
    let first = run(0.05);
    // SAFETY: as above.
    unsafe {
        let mut back = std::ptr::null_mut();
        assert_eq!(
            r2r_fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), size, &mut back),
            OK
        );
        assert_eq!(r2r_fmi3::fmi3SetFMUState(f.c, back), OK, "{:?}", f.log());
        assert_eq!(r2r_fmi3::fmi3FreeFMUState(f.c, &mut back), OK);
    }
    assert_eq!(run(0.05), first);
    // A cut buffer is refused (and, an error, ends the instance).
    let mut cut = std::ptr::null_mut();
    // SAFETY: as above.
    let s = unsafe { r2r_fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), size - 1, &mut cut) };
    assert_ne!(s, OK);
    assert!(f.logged(&["truncated"]), "{:?}", f.log());
}

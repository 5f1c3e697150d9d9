//! The real line's variables through the C ABI (LINES.md §2, §4, §5): a
//! dancer's loading input set with fmi2SetReal moves the dancer, in
//! Co-Simulation and in Model Exchange; `at_stop` reads as an Integer,
//! `span[i].broken` as a Boolean, the load cell's forces as Reals; a bad
//! loading value is refused by name.

use crate::fmi_support;
use fmi_support::*;
use fmi_sys::fmi2::*;
use r2r_core::machine::Machine;
use r2r_core::model::start_inputs;
use r2r_interface::{Value, VariableTable};

fn machine(name: &str) -> Machine {
    Machine::preset(name).expect("preset")
}

/// The start of input `name` as the table declares it.
fn start(table: &VariableTable, name: &str) -> f64 {
    match table.by_name(name).and_then(|v| v.start) {
        Some(Value::Real(x)) => x,
        other => panic!("{name}: start {other:?}"),
    }
}

fn step_to(f: &Fmu, t_end: f64, h: f64) {
    let mut t = 0.0;
    while t < t_end - 1e-12 {
        let s = f.do_step(t, h);
        assert!(
            s == OK || s == WARNING,
            "step at t = {t}: {:?}",
            f.take_log()
        );
        t += h;
    }
}

#[test]
fn a_dancer_force_set_through_fmi2_moves_the_dancer() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let (held, pushed) = (r.instantiate(), r.instantiate());
    held.initialize();
    pushed.initialize();
    let f0 = start(&held.table, "dancer.F");
    assert_eq!(held.get_real("dancer.F"), f0);
    let k = m.dancers().next().expect("a dancer");
    assert_eq!(f0, start_inputs(&m).load[k]);
    // 5 N less along u (down): the spans' 2*T lift the dancer (q < 0) and
    // the winders, which hold T_init, take up the web. (More would pull the
    // dancer down and the web off the rewinder, which starts at its core.)
    assert_eq!(pushed.set_real("dancer.F", f0 - 5.0), OK);
    assert_eq!(pushed.get_real("dancer.F"), f0 - 5.0);
    step_to(&held, 0.2, 0.01);
    step_to(&pushed, 0.2, 0.01);
    let (q_held, q_pushed) = (held.get_real("dancer.q"), pushed.get_real("dancer.q"));
    // Measured: q_held = -5.8e-15 m (held), q_pushed = -5.5e-3 m at 0.2 s.
    println!("q held {q_held:e}, pushed {q_pushed:e}");
    assert!(q_held.abs() < 1e-9, "held dancer moved to {q_held}");
    assert!(
        q_held - q_pushed > 1e-3,
        "pushed {q_pushed} vs held {q_held}"
    );
    assert!(pushed.get_real("dancer.qdot") < 0.0);
    // The web's force along u (down) is negative: both spans pull up.
    assert!(pushed.get_real("dancer.F_web") < 0.0);
    // The load cell reads the tension near idler2: T_ind near span 3's T.
    let (t3, t_ind) = (held.get_real("span[3].T"), held.get_real("idler2.T_ind"));
    // Measured: 29.999986 and 30.000000 N.
    println!("span[3].T {t3}, idler2.T_ind {t_ind}");
    assert!((t_ind - t3).abs() < 1e-5 * t3, "T_ind {t_ind} vs T {t3}");
    for name in ["idler2.F_x", "idler2.F_y", "idler2.F_lc"] {
        assert!(held.get_real(name).is_finite(), "{name}");
    }
}

#[test]
fn a_bad_dancer_load_is_refused_by_name_and_nothing_applied() {
    let m = machine("pendulum_dancer");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    let tau0 = start(&f.table, "dancer.tau");
    let vrs = [f.vr("dancer.tau"), f.vr("v_ref")];
    assert_eq!(f.set_reals(&vrs, &[f64::NAN, 0.5]), ERROR);
    assert!(
        f.logged(&["dancer.tau", "not finite"]),
        "{:?}",
        f.take_log()
    );
    let (s, v) = f.get_reals(&vrs);
    assert_eq!(s, OK);
    assert_eq!(v[0], tau0);
}

#[test]
fn at_stop_reads_as_an_integer() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    let vr = f.vr("dancer.at_stop");
    assert_eq!(f.get_integers(&[vr]), (OK, vec![0]));
    // Read as a Real it is refused, by name.
    let (s, _) = f.get_reals(&[vr]);
    assert_eq!(s, ERROR);
    assert!(f.logged(&["dancer.at_stop", "Integer"]));
}

/// Needs the simulation to locate the line's switches in Co-Simulation
/// (`r2r_core::model::switches`): on main at 6c6ebbb the dancer runs
/// through q_min (q = -0.55 m at t = 1.2 s, then the web path fails).
#[test]
fn the_dancer_reaches_its_stop_in_co_simulation() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    let vr = f.vr("dancer.at_stop");
    // Most of the load taken off: the web lifts the dancer to q_min.
    let f0 = start(&f.table, "dancer.F");
    assert_eq!(f.set_real("dancer.F", f0 - 30.0), OK);
    let q_min = m.rolls[m.dancers().next().expect("dancer")]
        .q_min
        .expect("q_min");
    let (mut t, h) = (0.0, 0.01);
    while f.get_integers(&[vr]).1[0] == 0 {
        let s = f.do_step(t, h);
        assert!(s == OK || s == WARNING, "t = {t}: {:?}", f.take_log());
        t += h;
        assert!(
            t < 5.0,
            "no stop by t = {t}, q = {}",
            f.get_real("dancer.q")
        );
    }
    println!("at the stop at t = {t}");
    assert_eq!(f.get_integers(&[vr]), (OK, vec![-1]));
    assert!(
        (f.get_real("dancer.q") - q_min).abs() < 1e-9,
        "q at the stop"
    );
    assert_eq!(f.get_real("dancer.qdot"), 0.0);
}

#[test]
fn broken_reads_as_a_boolean() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    let broken: Vec<u32> = (1..=m.spans.len())
        .map(|i| f.vr(&format!("span[{i}].broken")))
        .collect();
    assert_eq!(f.get_booleans(&broken), (OK, vec![0; broken.len()]));
    // As an Integer it is refused, by name.
    assert_eq!(f.get_integers(&broken[..1]).0, ERROR);
    assert!(f.logged(&["span[1].broken", "Boolean"]));
    // A machine whose web cannot break has no such variable.
    let mut whole = m.clone();
    whole.web.sigma_break = None;
    assert!(VariableTable::new(&whole)
        .by_name("span[1].broken")
        .is_none());
}

/// Needs the simulation to locate the breaks in Co-Simulation: on main at
/// 6c6ebbb the tensions reach 40 N against a breaking 33 N and no span
/// breaks.
#[test]
fn a_span_breaks_in_co_simulation() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let broken: Vec<u32> = {
        let t = VariableTable::new(&m);
        (1..=m.spans.len())
            .map(|i| t.by_name(&format!("span[{i}].broken")).expect("broken").vr)
            .collect()
    };
    // Breaking stress just above the start's: the holding 30 N is
    // 30/(b*h) = 1.09 MPa; 1.2 MPa breaks at 33 N.
    let f = r.instantiate();
    assert_eq!(f.setup(Some(1e-6), 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_real("web.sigma_break", 1.2e6), OK);
    // The winders regulated to rest (v_ref = v0 = 0) hold the web, so the
    // dancer pulled down stretches it (the rewinder, at its core, could
    // not give any) and the tension rises towards (F + M*g)/2.
    assert_eq!(f.set_integer("control_mode", 1), OK);
    assert_eq!(f.exit_init(), OK, "{:?}", f.take_log());
    let f0 = start(&f.table, "dancer.F");
    assert_eq!(f.set_real("dancer.F", f0 + 20.0), OK);
    let (mut t, h) = (0.0, 0.01);
    while f.get_booleans(&broken).1.iter().all(|&b| b == 0) {
        let s = f.do_step(t, h);
        assert!(s == OK || s == WARNING, "t = {t}: {:?}", f.take_log());
        t += h;
        assert!(
            t < 2.0,
            "no break by t = {t}: T = {:?}",
            (1..=4)
                .map(|i| f.get_real(&format!("span[{i}].T")))
                .collect::<Vec<_>>()
        );
    }
    let (_, now) = f.get_booleans(&broken);
    println!("broken at t = {t}: {now:?}");
    for (i, &b) in now.iter().enumerate() {
        if b != 0 {
            assert_eq!(f.get_real(&format!("span[{}].T", i + 1)), 0.0);
        }
    }
}

/// Model Exchange: the dancer's acceleration moves by exactly the added
/// load over its inertia (LINES.md §2: `M_q*q'' = ... + Q_in`).
#[test]
fn a_dancer_load_set_in_model_exchange_moves_its_acceleration() {
    type GetDerivatives = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    type Enter = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
    // SAFETY: the library the tests load; the symbols have these FMI types.
    let lib = unsafe { libloading::Library::new(library_path()) }.expect("library");
    let get_derivatives: libloading::Symbol<GetDerivatives> =
        unsafe { lib.get(b"fmi2GetDerivatives\0") }.expect("fmi2GetDerivatives");
    let enter_ct: libloading::Symbol<Enter> =
        unsafe { lib.get(b"fmi2EnterContinuousTimeMode\0") }.expect("symbol");
    for (name, input) in [
        ("dancer_line", "dancer.F"),
        ("pendulum_dancer", "dancer.tau"),
    ] {
        let m = machine(name);
        let r = Resources::new(&m);
        let f = Fmu::instantiate_me(&r.uri(), &r.guid(), &m).expect("ME instance");
        f.initialize();
        assert_eq!(unsafe { enter_ct(f.c) }, OK, "{:?}", f.take_log());
        let n = f.table.states().count();
        let j = f
            .table
            .states()
            .position(|v| v.name == "state.dancer.qdot")
            .expect("the dancer's rate is a state");
        let derivatives = |f: &Fmu| {
            let mut dx = vec![f64::NAN; n];
            assert_eq!(unsafe { get_derivatives(f.c, dx.as_mut_ptr(), n) }, OK);
            dx
        };
        let before = derivatives(&f);
        let q0 = start(&f.table, input);
        assert_eq!(f.set_real(input, q0 + 1.0), OK, "{:?}", f.take_log());
        let after = derivatives(&f);
        let d = &m.rolls[m.dancers().next().expect("dancer")];
        let inertia = d.dancer_inertia().expect("M or J_arm");
        let change = after[j] - before[j];
        assert!(
            (change - 1.0 / inertia).abs() < 1e-9 / inertia,
            "{name}: {change} vs {}",
            1.0 / inertia
        );
        // Nothing else moves at once: the load enters the dancer's equation only.
        for (i, (a, b)) in before.iter().zip(&after).enumerate() {
            if i != j {
                assert_eq!(a, b, "{name}: state {i}");
            }
        }
        // The exact directional derivative says the same: 1/M_q.
        let unknown = [f.vr("der(state.dancer.qdot)")];
        let known = [f.vr(input)];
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
        assert!(
            (dv[0] - 1.0 / inertia).abs() < 1e-12 / inertia,
            "{name}: {} vs {}",
            dv[0],
            1.0 / inertia
        );
    }
}

/// A ramp of the loading through fmi2SetRealInputDerivatives (Co-Simulation,
/// as for the torques) moves the dancer as the held value does not, and
/// the dancer's exact output rate (fmi2GetRealOutputDerivatives) is its
/// own qdot: dq/dt = qdot.
#[test]
fn a_dancer_load_ramp_moves_the_dancer_and_q_has_the_rate_qdot() {
    let m = machine("dancer_line");
    let r = Resources::new(&m);
    let (held, ramped) = (r.instantiate(), r.instantiate());
    held.initialize();
    ramped.initialize();
    // -50 N/s over the first 0.1 s: the load falls by 5 N.
    assert_eq!(ramped.set_derivative("dancer.F", 1, -50.0), OK);
    for f in [&held, &ramped] {
        let s = f.do_step(0.0, 0.1);
        assert!(s == OK || s == WARNING, "{:?}", f.take_log());
    }
    let (q_held, q_ramped) = (held.get_real("dancer.q"), ramped.get_real("dancer.q"));
    // Measured: q_held = 5.7e-15 m, q_ramped = -4.5e-4 m.
    println!("q held {q_held:e}, ramped {q_ramped:e}");
    assert!(q_held.abs() < 1e-9, "{q_held}");
    assert!(q_ramped < -1e-4, "{q_ramped}");
    let vrs = [ramped.vr("dancer.q")];
    let mut rate = [f64::NAN];
    // SAFETY: FMI contract; the arrays outlive the call.
    let s = unsafe {
        (api().fmi2GetRealOutputDerivatives.unwrap())(
            ramped.c,
            vrs.as_ptr(),
            1,
            [1].as_ptr(),
            rate.as_mut_ptr(),
        )
    };
    assert_eq!(s, OK, "{:?}", ramped.take_log());
    let qdot = ramped.get_real("dancer.qdot");
    assert!(qdot < 0.0);
    assert!(
        (rate[0] - qdot).abs() <= 1e-12 * qdot.abs(),
        "{} vs {qdot}",
        rate[0]
    );
}

/// LINES.md, issue 17 item 6: a description of a real line that breaks a
/// rule is refused by fmi2Instantiate with the roll, the key, the value and
/// the reason, as fmu-build refuses it (fmu-build/tests/pack.rs).
#[test]
fn instantiate_names_the_real_lines_bad_keys() {
    let good = Resources::preset("dancer_line");
    let text = good.machine.to_toml();
    let cases = [
        // q_init outside the stops.
        ("q_init = 0.0", "q_init = 0.2", ["dancer.q_init", "0.2"]),
        // The dancer's stop missing.
        ("q_max = 0.05\n", "", ["dancer.q_max", "required"]),
    ];
    for (from, to, words) in cases {
        assert_eq!(text.matches(from).count(), 1, "{from}");
        let bad = text.replacen(from, to, 1);
        let dir = tempfile::tempdir().expect("tempdir");
        std::fs::write(dir.path().join("dancer_line.toml"), &bad).expect("write");
        let uri = format!("file://{}", dir.path().display()).replace(' ', "%20");
        let (c, log, _l, _e) =
            try_instantiate(Some(&uri), Some(&good.guid()), fmi2Type_fmi2CoSimulation);
        assert!(c.is_null(), "{from} -> {to}: instantiated");
        assert!(
            log.iter()
                .any(|l| words.iter().all(|w| l.message.contains(w))),
            "{words:?} not in {log:?}"
        );
    }
}

/// pull_roll's bad traction keys (MODEL.md §16) are named by
/// fmi2Instantiate with their values: a kinetic coefficient above the
/// static one, `beta` where the geometry gives the wrap.
#[test]
fn instantiate_names_the_bad_traction_keys() {
    let good = Resources::preset("pull_roll");
    let text = good.machine.to_toml();
    let cases = [
        (
            "mu_k = 0.15\nnip",
            "mu_k = 0.3\nnip",
            ["pull2.mu_k", "0.3", "0.2"],
        ),
        (
            "mu_k = 0.15\nnip",
            "mu_k = 0.15\nbeta = 1.0\nnip",
            ["pull2.beta", "geometry", "beta"],
        ),
    ];
    for (from, to, words) in cases {
        assert_eq!(text.matches(from).count(), 1, "{from}");
        let bad = text.replacen(from, to, 1);
        let dir = tempfile::tempdir().expect("tempdir");
        std::fs::write(dir.path().join("pull_roll.toml"), &bad).expect("write");
        let uri = format!("file://{}", dir.path().display()).replace(' ', "%20");
        let (c, log, _l, _e) =
            try_instantiate(Some(&uri), Some(&good.guid()), fmi2Type_fmi2CoSimulation);
        assert!(c.is_null(), "{from} -> {to}: instantiated");
        assert!(
            log.iter()
                .any(|l| words.iter().all(|w| l.message.contains(w))),
            "{words:?} not in {log:?}"
        );
    }
}

/// pull_roll through the C ABI (MODEL.md §16): a torque on pull2 beyond
/// the traction limit makes the web slip there (a warning, `pull2.slip`
/// an Integer, `V_web` off the roll's speed); an FMU state taken before
/// the onset replays across it bit for bit; a nip raises the limit; a
/// negative nip load is refused by name.
#[test]
fn pull_roll_slips_through_fmi2_and_its_state_replays() {
    let m = machine("pull_roll");
    let r = Resources::new(&m);
    let f = r.instantiate();
    f.initialize();
    assert_eq!(f.get_real("pull2.N_nip"), 0.0);
    // 10 N m on pull2 (R = 0.1 m): 100 N of tension difference against a
    // limit of 30*(exp(0.2*2.67) - 1) = 21 N.
    assert_eq!(f.set_real("pull2.tau", 10.0), OK, "{:?}", f.take_log());
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut state), OK);
    let vrs = f.real_outputs();
    let run = |f: &Fmu| {
        let mut statuses = Vec::new();
        let mut t = 0.0;
        for _ in 0..20 {
            statuses.push(f.do_step(t, 1e-3));
            t += 1e-3;
        }
        let (s, y) = f.get_reals(&vrs);
        assert_eq!(s, OK);
        (statuses, y.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
    };
    let first = run(&f);
    assert!(first.0.contains(&WARNING), "{:?}", first.0);
    assert!(f.logged(&["slip", "pull2"]), "{:?}", f.take_log());
    let (s, slip) = f.get_integers(&[f.vr("pull2.slip")]);
    assert_eq!((s, slip[0]), (OK, 1));
    assert!(f.get_real("pull2.V_web") < f.get_real("pull2.V"));
    // Back to before the onset: the same run, bit for bit.
    assert_eq!(f.set_state(state), OK);
    let (_, slip) = f.get_integers(&[f.vr("pull2.slip")]);
    assert_eq!(slip[0], 0);
    let again = {
        let mut statuses = Vec::new();
        let mut t = 0.0;
        for _ in 0..20 {
            statuses.push(f.do_step(t, 1e-3));
            t += 1e-3;
        }
        let (_, y) = f.get_reals(&vrs);
        (statuses, y.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
    };
    assert_eq!(again, first);
    assert_eq!(f.free_state(&mut state), OK);
    // A nip of 1 kN (2*0.2*1000 = 400 N more) holds the web.
    let g = r.instantiate();
    g.initialize();
    assert_eq!(g.set_real("pull2.tau", 10.0), OK);
    assert_eq!(g.set_real("pull2.N_nip", 1000.0), OK);
    step_to(&g, 0.02, 1e-3);
    let (_, slip) = g.get_integers(&[g.vr("pull2.slip")]);
    assert_eq!(slip[0], 0);
    // A nip cannot pull: refused by name, nothing applied.
    let h = r.instantiate();
    h.initialize();
    assert_eq!(h.set_real("pull2.N_nip", -1.0), ERROR);
    assert!(h.logged(&["pull2.N_nip", "-1"]), "{:?}", h.take_log());
}

//! A braked idler's stiction (MODEL.md §2, `C_static`): at low constant
//! line speed the idler between two spans holds, breaks away, overshoots
//! and holds again (the stick-slip oscillator of roll inertia, span
//! elasticity and a breakaway torque above the running one); the events
//! alternate and converge as the tolerance falls, each hold lasts as long
//! as the span equations say, and the cycle is gone without stiction or at
//! a higher speed.

use r2r_core::exchange::Exchange;
use r2r_core::machine::Machine;
use r2r_core::simulation::{NoticeKind, Simulation, Snapshot, StepOutcome};

const TWO_SPAN: &str = include_str!("../../../../modelDescription/two_span.toml");

/// The braked idler's running torque (N m) and its breakaway torque.
const C: f64 = 0.4;
const C_STATIC: f64 = 0.8;
/// A line speed slow enough to cycle (m/s).
const SLOW: f64 = 0.002;

/// two_span on a coarse grid (n = 8), its winders regulated to a constant
/// line speed `v0`, the idler's running torque `c` and its breakaway
/// torque if given.
fn braked(v0: f64, c: f64, c_static: Option<f64>) -> Machine {
    let mut text = TWO_SPAN.replacen("n = 50", "n = 8", 1);
    text = text.replacen("v0 = 0.0", &format!("v0 = {v0:e}"), 1);
    text = text.replacen("control_mode = 0", "control_mode = 1", 1);
    let key = c_static.map_or(String::new(), |s| format!("\nC_static = {s:e}"));
    text = text.replacen(
        "J_roll = 0.001\nC = 0.004",
        &format!("J_roll = 0.001\nC = {c:e}{key}"),
        1,
    );
    Machine::from_toml(&text).expect("machine")
}

fn brake_notices(outcome: &StepOutcome) -> Vec<NoticeKind> {
    match outcome {
        StepOutcome::Warning(n) => n
            .iter()
            .map(|n| n.kind)
            .filter(|k| matches!(k, NoticeKind::Held { .. } | NoticeKind::BreakAway { .. }))
            .collect(),
        StepOutcome::Ok => Vec::new(),
        StepOutcome::Discard(r) => panic!("run ended: {r:?}"),
    }
}

/// One brake event: its time, kind and the two tensions there.
#[derive(Debug, Clone, Copy)]
struct Event {
    t: f64,
    kind: NoticeKind,
    t_up: f64,
    t_down: f64,
}

/// The brake's events to `t_end`, each located by the run itself
/// (`advance_to_event` returns at every switch it lands on).
fn events(m: Machine, rtol: f64, t_end: f64) -> Vec<Event> {
    let mut sim = Simulation::new(m, 0.0, rtol).expect("sim");
    let mut seen = Vec::new();
    while sim.time() < t_end {
        let (outcome, _) = sim.advance_to_event(t_end).expect("step");
        let kinds = brake_notices(&outcome);
        let t = sim.time();
        let out = sim.outputs();
        let (t_up, t_down) = (out.spans[0].T, out.spans[1].T);
        seen.extend(kinds.into_iter().map(|kind| Event {
            t,
            kind,
            t_up,
            t_down,
        }));
    }
    seen
}

const HELD: NoticeKind = NoticeKind::Held { roll: 1 };
const AWAY: NoticeKind = NoticeKind::BreakAway {
    roll: 1,
    turning: 1,
};

/// 30 ms at 2 mm/s: the idler, slowed by its brake from the line's speed,
/// stops and is held, breaks away forward, and stops again, 11 cycles
/// (23 events) at each of rtol 1e-6, 1e-8, 1e-10, holds and breakaways
/// strictly alternating (no chattering), and the event times converge:
/// their distance from those at 1e-10 shrinks with the tolerance.
#[test]
fn a_braked_idler_cycles_without_chattering() {
    let runs: Vec<Vec<Event>> = [1e-6, 1e-8, 1e-10]
        .iter()
        .map(|&rtol| events(braked(SLOW, C, Some(C_STATIC)), rtol, 0.03))
        .collect();
    for run in &runs {
        let kinds: Vec<NoticeKind> = run.iter().map(|e| e.kind).collect();
        // Measured: 23 at each tolerance (a hold every 2.65 ms).
        assert_eq!(kinds.len(), 23, "{kinds:?}");
        for (i, k) in kinds.iter().enumerate() {
            assert_eq!(*k, if i % 2 == 0 { HELD } else { AWAY }, "{kinds:?}");
        }
    }
    let distance = |a: &[Event], b: &[Event]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x.t - y.t).abs())
            .fold(0.0f64, f64::max)
    };
    let (coarse, middle) = (distance(&runs[0], &runs[2]), distance(&runs[1], &runs[2]));
    // Measured: 5.6e-8 s at 1e-6, 6.4e-10 s at 1e-8.
    assert!(middle < 0.1 * coarse, "{coarse:e} {middle:e}");
    assert!(coarse < 5e-7, "{coarse:e}");
}

/// While held the roll is at rest (`V = 0`), so by MODEL.md §3
/// `L*dT_up/dt = (T_unwind - EA)*V` and `L*dT_down/dt = (EA - T_down)*V`
/// (the Kelvin-Voigt parts constant): the torque `R*(T_down - T_up)`
/// rises at `R*V*(2*EA - T_unwind - T_down)/L`, and the hold lasts
/// `(C_static - R*(T_down - T_up) at the hold)/rate`. Every hold of the
/// run against that, and the breakaway at `C_static`.
#[test]
fn each_hold_lasts_as_the_span_equations_say() {
    let m = braked(SLOW, C, Some(C_STATIC));
    let (ea, r, l, t_unwind) = (
        m.web.ea(),
        m.rolls[1].R0,
        m.spans[0].L,
        m.parameters.T_unwind,
    );
    let run = events(m, 1e-10, 0.03);
    let (mut worst, mut worst_at) = (0.0f64, 0.0f64);
    let mut holds = 0;
    for pair in run.windows(2).filter(|p| p[0].kind == HELD) {
        let (hold, away) = (pair[0], pair[1]);
        assert_eq!(away.kind, AWAY);
        let torque = r * (hold.t_down - hold.t_up);
        let t_down = 0.5 * (hold.t_down + away.t_down);
        let rate = r * SLOW * (2.0 * ea - t_unwind - t_down) / l;
        let expected = (C_STATIC - torque) / rate;
        let measured = away.t - hold.t;
        worst = worst.max((measured / expected - 1.0).abs());
        // The breakaway where the torque reaches C_static.
        let at = r * (away.t_down - away.t_up);
        worst_at = worst_at.max((at / C_STATIC - 1.0).abs());
        holds += 1;
    }
    assert_eq!(holds, 11);
    // Measured 4.9e-10 of the hold's length.
    assert!(worst < 5e-9, "{worst:e}");
    // Measured 4.3e-10: the located breakaway is where the torque is C_static.
    assert!(worst_at < 5e-9, "{worst_at:e}");
}

/// The stiction is what cycles: with `C_static = C` the idler stops once
/// and runs on (the damped span does not bring it back to rest), and at
/// ten times the speed it never stops; without the key the idler is the
/// regularised one of old and no brake event is seen.
#[test]
fn the_cycle_needs_stiction_and_a_low_speed() {
    let once = events(braked(SLOW, C, Some(C)), 1e-8, 0.03);
    let kinds: Vec<NoticeKind> = once.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, [HELD, AWAY]);
    let fast = events(braked(10.0 * SLOW, C, Some(C_STATIC)), 1e-8, 0.03);
    assert!(fast.is_empty(), "{fast:?}");
    let plain = events(braked(SLOW, C, None), 1e-8, 0.03);
    assert!(plain.is_empty());
}

/// Without the key nothing changes: no brake modes or indicators, and the
/// run's bits are those of the same machine through the regularised
/// friction (a roll's `C_static` read nowhere else).
#[test]
fn without_the_key_there_is_no_brake() {
    let m = braked(SLOW, C, None);
    let sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    assert!(sim.model().modes().brake.is_empty());
    assert!(sim.model().line_switches().is_empty());
    let ex = Exchange::new(m, 0.0).expect("exchange");
    let names: Vec<String> = ex
        .indicator_list()
        .iter()
        .map(|i| i.name(ex.model()))
        .collect();
    assert!(!names.iter().any(|n| n.ends_with(".brake")), "{names:?}");
}

/// Bad keys named with the roll, the key, the values and the reason.
#[test]
fn bad_brake_keys_are_named() {
    let refused = |text: &str, needle: &str| {
        let err = Machine::from_toml(text)
            .and_then(|m| m.validate().map_err(Into::into))
            .expect_err(needle)
            .to_string();
        assert!(err.contains(needle), "{err}");
        err
    };
    let base = || {
        TWO_SPAN
            .replacen("control_mode = 0", "control_mode = 1", 1)
            .replacen("J_roll = 0.001\nC = 0.004", "J_roll = 0.001\nC = 0.4", 1)
    };
    let idler = |key: &str| {
        base().replacen(
            "J_roll = 0.001\nC = 0.4",
            &format!("J_roll = 0.001\nC = 0.4\n{key}"),
            1,
        )
    };
    let err = refused(&idler("C_static = 0.3"), "idler.C_static");
    assert!(err.contains("0.3") && err.contains("C = 0.4"), "{err}");
    refused(&idler("C_static = -1.0"), "idler.C_static");
    refused(&idler("C_static = nan"), "idler.C_static");
    refused(&idler("C_static = inf"), "idler.C_static");
    let err = refused(
        &idler("C_static = 0.8\nmu = 0.3\nbeta = 1.0"),
        "idler.C_static",
    );
    assert!(err.contains("mu"), "{err}");
    let err = refused(
        &idler("C_static = 0.8").replacen("r2r_coupled = true", "r2r_coupled = false", 1),
        "idler.C_static",
    );
    assert!(err.contains("r2r_coupled"), "{err}");
    let winder = base().replacen(
        "W = 0.1\nC = 0.004",
        "W = 0.1\nC = 0.004\nC_static = 0.01",
        1,
    );
    let err = refused(&winder, "unwinder.C_static");
    assert!(err.contains("unwinder"), "{err}");
}

/// A snapshot taken while turning replays bit for bit across the hold and
/// the breakaway, and one taken while held restores the mode.
#[test]
fn a_snapshot_replays_across_a_hold() {
    let m = braked(SLOW, C, Some(C_STATIC));
    let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
    sim.do_step(1e-5).expect("step");
    assert_eq!(sim.model().modes().brake, [1]);
    let snap = Snapshot::from_bytes(&sim.snapshot().to_bytes()).expect("bytes");
    let run = |s: &mut Simulation| {
        let mut seen = Vec::new();
        for _ in 0..20 {
            seen.extend(brake_notices(&s.do_step(1e-4).expect("step")));
        }
        (
            s.state().iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            s.model().modes().clone(),
            seen,
        )
    };
    let first = run(&mut sim);
    assert_eq!(first.2, [HELD, AWAY], "{:?}", first.2);
    let mut again = Simulation::from_snapshot(&snap).expect("restore");
    assert_eq!(run(&mut again), first);
    // Into the next hold, and a snapshot there.
    while sim.model().modes().brake != [0] {
        sim.do_step(1e-4).expect("step");
    }
    let held = Snapshot::from_bytes(&sim.snapshot().to_bytes()).expect("bytes");
    let restored = Simulation::from_snapshot(&held).expect("restore");
    assert_eq!(restored.model().modes().brake, [0]);
    let omega = restored.model().layout().omega(1);
    assert_eq!(restored.state()[omega], 0.0);
}

/// Within a mode the directional derivative is exact: held, the idler's
/// `Omega'` row is zero (`Omega' = 0` whatever moves); turning, the
/// dual-number product against central differences.
#[test]
fn derivatives_are_exact_in_each_mode() {
    use r2r_core::solver::System;
    let m = braked(SLOW, C, Some(C_STATIC));
    let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
    let check = |sim: &Simulation| {
        let (t, y) = (sim.time(), sim.state().to_vec());
        let mut model = sim.model().clone();
        let n = y.len();
        let lay = model.layout().clone();
        let mut dir = model.zero_direction();
        dir.states[lay.tension(0)] = 1.0;
        dir.states[lay.tension(1)] = -0.5;
        dir.states[lay.omega(1)] = 0.3;
        let (mut dy, mut jvp) = (vec![0.0; n], vec![0.0; n]);
        model.rhs_jvp(t, &y, &dir, &mut dy, &mut jvp);
        let eps = 1e-7;
        let mut shifted = |s: f64| {
            let yy: Vec<f64> = (0..n).map(|i| y[i] + s * dir.states[i]).collect();
            let mut f = vec![0.0; n];
            model.rhs(t, &yy, &mut f);
            f
        };
        let (fp, fm) = (shifted(eps), shifted(-eps));
        let scale = jvp.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let worst = (0..n)
            .map(|i| ((fp[i] - fm[i]) / (2.0 * eps) - jvp[i]).abs())
            .fold(0.0f64, f64::max);
        (worst / scale, jvp[lay.omega(1)], dy[lay.omega(1)])
    };
    sim.do_step(5e-5).expect("step");
    assert_eq!(sim.model().modes().brake, [1]);
    let (turning, row, _) = check(&sim);
    // Measured 4.3e-11 of the largest entry.
    assert!(turning < 5e-10, "{turning:e}");
    assert!(row != 0.0);
    while sim.model().modes().brake != [0] {
        sim.do_step(1e-4).expect("step");
    }
    let (held, row, rate) = check(&sim);
    // Measured 2.4e-7 (the differences' truncation).
    assert!(held < 2e-6, "{held:e}");
    assert_eq!((row, rate), (0.0, 0.0));
}

/// Under Model Exchange the brake is the indicator `idler.brake`: explicit
/// Euler to its first sign change, and the event there holds the idler.
#[test]
fn a_hold_is_an_event_under_model_exchange() {
    let m = braked(SLOW, C, Some(C_STATIC));
    let mut ex = Exchange::new(m, 0.0).expect("exchange");
    ex.update_discrete_states().expect("initial");
    let names: Vec<String> = ex
        .indicator_list()
        .iter()
        .map(|i| i.name(ex.model()))
        .collect();
    let at = names
        .iter()
        .position(|n| n == "idler.brake")
        .expect("indicator");
    let n = ex.states().len();
    let mut z0 = vec![0.0; names.len()];
    ex.event_indicators(&mut z0).expect("z");
    let (mut t, h) = (0.0, 1e-7);
    let mut dx = vec![0.0; n];
    let mut found = false;
    for _ in 0..10_000 {
        ex.derivatives(&mut dx).expect("dx");
        let y: Vec<f64> = ex
            .states()
            .iter()
            .zip(&dx)
            .map(|(y, d)| y + h * d)
            .collect();
        t += h;
        ex.set_time(t).expect("t");
        ex.set_states(&y).expect("y");
        let mut z = vec![0.0; names.len()];
        ex.event_indicators(&mut z).expect("z");
        if (z[at] >= 0.0) != (z0[at] >= 0.0) {
            found = true;
            break;
        }
        z0 = z;
    }
    assert!(found);
    let u = ex.update_discrete_states().expect("event");
    assert!(u.states_changed);
    assert!(u.notices.iter().any(|n| n.kind == HELD), "{:?}", u.notices);
    assert_eq!(ex.model().modes().brake, [0]);
    let omega = ex.model().layout().omega(1);
    assert_eq!(ex.states()[omega], 0.0);
    // Measured 0.13870 ms, the CS run's first hold (0.138679 ms) to the
    // Euler step.
    assert!((t - 1.38679e-4).abs() < 2e-7, "{t}");
}

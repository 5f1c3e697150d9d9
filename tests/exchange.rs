//! The Model Exchange core (`r2r_core::exchange`) driven as an importer
//! would, by a fixed-step classical RK4 written here (so that a defect in
//! event handling is not hidden by an adaptive solver), with events located
//! by the indicators and bisection, against the Co-Simulation core
//! (`Simulation`, its adaptive Dormand-Prince at rtol 1e-10) on the same
//! inputs: every output within 1e-5 of its largest magnitude, slack onsets
//! within 1e-5 s. Scenarios: the three golden ones (parameters and inputs
//! of the golden JSON/CSV files restated below, so no data files are
//! needed, as values held over each communication step: ME has no input
//! derivatives, so g1's `v_ref` ramp becomes a staircase, which makes the
//! span go slack at 0.71 s) and a slack episode with recovery.

use r2r_core::exchange::{EventUpdate, Exchange};
use r2r_core::machine::ControlMode;
use r2r_core::model::{InputValues, Outputs};
use r2r_core::simulation::{NoticeKind, Simulation, StepOutcome};
use r2r_core::solver::{Method, System};
use r2r_core::Machine;

struct Scenario {
    machine: Machine,
    stop: f64,
    step: f64,
    /// Input values held over the step starting at `t`.
    inputs: fn(f64, &Machine) -> InputValues,
}

fn zeros(m: &Machine) -> InputValues {
    InputValues::zeros(m.rolls.len(), m.spans.len())
}

/// g1: one_span, speed regulation, `v_ref` ramp 0.5 m/s^2 to 1 m/s.
fn g1() -> Scenario {
    let mut machine = Machine::preset("one_span").expect("preset");
    machine.parameters.control_mode = ControlMode::SpeedRegulation;
    machine.spans[0].b0 = 0.1;
    Scenario {
        machine,
        stop: 3.0,
        step: 0.01,
        inputs: |t, m| InputValues {
            v_ref: (0.5 * t).min(1.0),
            ..zeros(m)
        },
    }
}

/// g2: uflex at n = 20, torques (-4.5, 1.4) N.m, a 0.5 mm, 5 Hz
/// disturbance on span 2.
fn g2() -> Scenario {
    let mut machine = Machine::preset("uflex").expect("preset");
    machine.parameters.n = 20;
    Scenario {
        machine,
        stop: 1.0,
        step: 0.01,
        inputs: |t, m| {
            let mut u = zeros(m);
            u.tau[0] = -4.5;
            u.tau[4] = 1.4;
            u.disturbance[1] = 0.0005 * (10.0 * std::f64::consts::PI * t).sin();
            u
        },
    }
}

/// g3: one_span, prescribed transport at v* = 0.5, the seed's initial
/// velocity, one period of the first mode.
fn g3() -> Scenario {
    let mut machine = Machine::preset("one_span").expect("preset");
    let p = &mut machine.parameters;
    p.r2r_coupled = false;
    p.radius_coupling = false;
    p.v0 = 5.770618103811176;
    machine.spans[0].b0 = 0.11541236207622353;
    Scenario {
        machine,
        stop: 0.519874984972349,
        step: 0.004332291541436242,
        inputs: |_, m| InputValues {
            v_ref: 5.770618103811176,
            ..zeros(m)
        },
    }
}

/// one_span with both torques 0 for 5 ms: the unwinder pays web out and the
/// rewinder runs back, so the span goes slack within about a millisecond;
/// then holding torques plus 0.3 N.m on the rewinder take the slack up.
fn slack_episode() -> Scenario {
    let mut machine = Machine::preset("one_span").expect("preset");
    // A moving string, so that the held transverse states are seen.
    machine.spans[0].b0 = 0.05;
    Scenario {
        machine,
        stop: 0.01,
        step: 0.0005,
        inputs: |t, m| {
            let mut u = zeros(m);
            if t >= 0.005 - 1e-12 {
                u.tau[0] = -4.5;
                u.tau[1] = 1.5;
            }
            u
        },
    }
}

/// The scalar signals of one output record, named.
fn signals(out: &Outputs) -> Vec<(String, f64)> {
    let mut s = Vec::new();
    for (i, o) in out.spans.iter().enumerate() {
        let p = format!("span[{}].", i + 1);
        for (name, v) in [
            ("T", o.T),
            ("v", o.v),
            ("w_25", o.w_25),
            ("w_50", o.w_50),
            ("w_75", o.w_75),
            ("w_probe", o.w_probe),
            ("w_50_rel", o.w_50_rel),
            ("E", o.E),
            ("slack", o.slack as u8 as f64),
        ] {
            s.push((format!("{p}{name}"), v));
        }
        // v* and f1 are only compared while taut (v* is |v|/1e-9 when slack).
        if !o.slack {
            s.push((format!("{p}v_star"), o.v_star));
            s.push((format!("{p}f1"), o.f1));
        }
    }
    for (k, o) in out.rolls.iter().enumerate() {
        for (name, v) in [
            ("omega", o.omega),
            ("theta", o.theta),
            ("R", o.R),
            ("J", o.J),
            ("V", o.V),
            ("tau_motor", o.tau_motor),
        ] {
            s.push((format!("roll{k}.{name}"), v));
        }
    }
    s
}

/// A CS run: outputs at every communication point, and the slack onsets
/// (span, time) located to 1e-9 s by re-running the step from a snapshot.
fn run_cs(sc: &Scenario) -> (Vec<Outputs>, Vec<(usize, f64)>) {
    // Dormand-Prince at rtol 1e-10, the smoother reference: the CS run
    // locates its slack switches (tests/core/simulation_slack.rs), but
    // before it did, its default RK4(3) landed after a slack onset on
    // values that moved by 5e-4 of the displacements' magnitude between
    // rtol 1e-8, 1e-10 and 1e-12 in g1 (measured); DP54 moved by 1e-11.
    let mut sim = Simulation::with_method(sc.machine.clone(), 0.0, 1e-10, Method::DormandPrince54)
        .expect("valid machine");
    let mut records = vec![sim.outputs().clone()];
    let mut onsets = Vec::new();
    let steps = (sc.stop / sc.step).round() as usize;
    for k in 0..steps {
        let t = k as f64 * sc.step;
        let u = (sc.inputs)(t, &sc.machine);
        sim.set_inputs(u, zeros(&sc.machine))
            .expect("inputs of this machine");
        let before = sim.snapshot();
        match sim.do_step(sc.step).expect("step") {
            StepOutcome::Ok => {}
            StepOutcome::Warning(notices) => {
                for n in notices.iter().filter(|n| n.kind == NoticeKind::Slack) {
                    onsets.push((n.span, cs_onset(&mut sim, &before, sc.step, n.span)));
                }
            }
            StepOutcome::Discard(r) => panic!("CS run ended at {}: {r:?}", sim.time()),
        }
        records.push(sim.outputs().clone());
    }
    (records, onsets)
}

/// Bisection on the CS run for the first time span `span` is slack within
/// the step from `before`; leaves `sim` at the step's end again.
fn cs_onset(
    sim: &mut Simulation,
    before: &r2r_core::simulation::Snapshot,
    h: f64,
    span: usize,
) -> f64 {
    let after = sim.snapshot();
    let (mut lo, mut hi) = (0.0, h);
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        sim.restore(before).expect("restore");
        // Ten sub-steps so that a short episode inside the interval is seen.
        let mut slack = false;
        for _ in 0..10 {
            sim.do_step(mid / 10.0).expect("step");
            slack |= sim.model().is_slack(sim.time(), span, sim.state());
        }
        if slack {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    sim.restore(&after).expect("restore");
    before.time() + hi
}

/// Classical RK4 step of the importer: derivatives through the interface.
fn rk4(ex: &mut Exchange, t: f64, y: &[f64], h: f64, out: &mut [f64]) {
    let n = y.len();
    let mut k = vec![vec![0.0; n]; 4];
    let mut tmp = y.to_vec();
    for s in 0..4 {
        let (c, prev) = match s {
            0 => (0.0, None),
            1 | 2 => (0.5, Some(s - 1)),
            _ => (1.0, Some(2)),
        };
        if let Some(p) = prev {
            for j in 0..n {
                tmp[j] = y[j] + c * h * k[p][j];
            }
        }
        ex.set_time(t + c * h).expect("time");
        ex.set_states(&tmp).expect("states");
        ex.derivatives(&mut k[s]).expect("derivatives");
    }
    for j in 0..n {
        out[j] = y[j] + h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
    }
}

fn crossed(z0: &[f64], z1: &[f64]) -> bool {
    z0.iter().zip(z1).any(|(a, b)| (*a > 0.0) != (*b > 0.0))
}

/// An ME run: RK4 at steps of at most `h_max`, landing on every
/// communication point; an indicator sign change inside a step is located
/// by bisection to 1e-12 s and the event handled there. Returns the
/// outputs at the communication points and the events (time, update).
fn run_me(sc: &Scenario, h_max: f64) -> (Vec<Outputs>, Vec<(f64, EventUpdate)>) {
    let mut ex = Exchange::new(sc.machine.clone(), 0.0).expect("valid machine");
    ex.update_discrete_states().expect("initial event");
    let nz = ex.indicator_list().len();
    let (mut z0, mut z1) = (vec![0.0; nz], vec![0.0; nz]);
    let mut y = ex.states().to_vec();
    let mut y1 = y.clone();
    let mut records = vec![ex.outputs().clone()];
    let mut events = Vec::new();
    let steps = (sc.stop / sc.step).round() as usize;
    let mut t = 0.0;
    'run: for k in 0..steps {
        let t_end = (k + 1) as f64 * sc.step;
        ex.set_inputs((sc.inputs)(k as f64 * sc.step, &sc.machine))
            .expect("inputs");
        let subs = ((t_end - t) / h_max).ceil().max(1.0);
        let h = (t_end - t) / subs;
        while t < t_end {
            let hs = if t_end - t < 1.5 * h { t_end - t } else { h };
            ex.set_time(t).expect("time");
            ex.set_states(&y).expect("states");
            ex.event_indicators(&mut z0).expect("indicators");
            rk4(&mut ex, t, &y, hs, &mut y1);
            ex.set_time(t + hs).expect("time");
            ex.set_states(&y1).expect("states");
            ex.event_indicators(&mut z1).expect("indicators");
            let mut t_next = t + hs;
            if crossed(&z0, &z1) {
                let (mut lo, mut hi) = (0.0, hs);
                while hi - lo > 1e-12 {
                    let mid = 0.5 * (lo + hi);
                    rk4(&mut ex, t, &y, mid, &mut y1);
                    ex.set_time(t + mid).expect("time");
                    ex.set_states(&y1).expect("states");
                    ex.event_indicators(&mut z1).expect("indicators");
                    if crossed(&z0, &z1) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                // To the last point before the crossing (all four stages on
                // the old side of the switch), then one Euler step of at
                // most 1e-12 s across it: a step ending on the switch would
                // sample the new side in its last stage (an error of
                // step/6 times the jump of the derivative).
                let mut y_lo = y.clone();
                if lo > 0.0 {
                    rk4(&mut ex, t, &y, lo, &mut y_lo);
                }
                ex.set_time(t + lo).expect("time");
                ex.set_states(&y_lo).expect("states");
                let mut f = vec![0.0; y.len()];
                ex.derivatives(&mut f).expect("derivatives");
                for j in 0..y.len() {
                    y1[j] = y_lo[j] + (hi - lo) * f[j];
                }
                t_next = if hi == hs { t + hs } else { t + hi };
                ex.set_time(t_next).expect("time");
                ex.set_states(&y1).expect("states");
                let update = ex.update_discrete_states().expect("event");
                let end = update.end;
                events.push((t_next, update));
                if end.is_some() {
                    break 'run;
                }
            }
            let hook = ex.completed_integrator_step();
            assert!(!hook.terminate, "non-finite state at {t_next}");
            if hook.enter_event_mode {
                events.push((t_next, ex.update_discrete_states().expect("event")));
            }
            t = if t_end - t_next < 1e-12 {
                t_end
            } else {
                t_next
            };
            y.copy_from_slice(&y1);
        }
        ex.set_time(t).expect("time");
        ex.set_states(&y).expect("states");
        records.push(ex.outputs().clone());
    }
    (records, events)
}

/// Largest deviation of every signal relative to its largest magnitude
/// over both runs; returns the worst (name, relative deviation).
fn worst(me: &[Outputs], cs: &[Outputs]) -> (String, f64) {
    assert_eq!(me.len(), cs.len(), "records");
    let names: Vec<String> = signals(&cs[0]).into_iter().map(|(n, _)| n).collect();
    let mut worst = (String::new(), 0.0);
    for name in names {
        let (mut dev, mut mag) = (0.0f64, 0.0f64);
        for (a, b) in me.iter().zip(cs) {
            let (sa, sb) = (signals(a), signals(b));
            let find = |s: &[(String, f64)]| s.iter().find(|(n, _)| *n == name).map(|x| x.1);
            if let (Some(x), Some(y)) = (find(&sa), find(&sb)) {
                dev = dev.max((x - y).abs());
                mag = mag.max(x.abs()).max(y.abs());
            }
        }
        let rel = if mag > 0.0 { dev / mag } else { dev };
        if rel > worst.1 {
            worst = (name, rel);
        }
    }
    worst
}

/// ME against CS: the worst signal within `bound` of its largest magnitude,
/// the same slack onsets within `onset_bound` seconds.
fn compare(sc: Scenario, h_max: f64, bound: f64, onset_bound: f64) -> Vec<(f64, EventUpdate)> {
    let (cs, cs_onsets) = run_cs(&sc);
    let (me, events) = run_me(&sc, h_max);
    let (name, rel) = worst(&me, &cs);
    eprintln!("worst signal {name}: {rel:e} of its largest magnitude");
    assert!(
        rel < bound,
        "{name} deviates by {rel:e} of its largest magnitude"
    );
    let me_onsets: Vec<(usize, f64)> = events
        .iter()
        .flat_map(|(t, u)| {
            u.notices
                .iter()
                .filter(|n| n.kind == NoticeKind::Slack)
                .map(move |n| (n.span, *t))
        })
        .collect();
    eprintln!("slack onsets CS {cs_onsets:?} ME {me_onsets:?}");
    assert_eq!(me_onsets.len(), cs_onsets.len(), "slack episodes");
    for ((sa, ta), (sb, tb)) in me_onsets.iter().zip(&cs_onsets) {
        assert_eq!(sa, sb);
        assert!((ta - tb).abs() < onset_bound, "slack onset {ta} vs {tb}");
    }
    events
}

#[test]
fn g1_one_span_ramp_agrees_with_cs() {
    // Measured: 4.2e-9 (span[1].v_star), slack onset 4.9e-10 s apart.
    compare(g1(), 5e-6, 4e-8, 5e-9);
}

#[test]
fn g2_uflex_torques_agrees_with_cs() {
    // Measured: 5.0e-9 (span[2].E); no slack.
    compare(g2(), 5e-6, 5e-8, 5e-9);
}

#[test]
fn g3_prescribed_agrees_with_cs() {
    // Measured: 3.9e-11 (span[1].w_50); no slack.
    compare(g3(), 5e-6, 4e-10, 5e-9);
}

#[test]
fn slack_episode_agrees_with_cs() {
    // RK4 at 1e-6 s: at 5e-6 s the rolls after the recovery were 3e-5 off
    // (measured), at 1e-6 s within 1e-6. Measured: 2.5e-8 (roll0.theta),
    // slack onset 8.5e-10 s apart.
    let events = compare(slack_episode(), 1e-6, 2.5e-7, 1e-8);
    // The episode begins and ends at located events.
    assert!(events.iter().any(|(_, u)| !u.notices.is_empty()));
    assert!(events.iter().all(|(_, u)| u.iterations <= 2));
}

/// `derivatives` is the CS model's right-hand side, bit for bit, at a
/// state of a CS run perturbed off its trajectory (slack and taut spans).
#[test]
fn derivatives_are_the_cs_right_hand_side() {
    let sc = g2();
    let mut sim = Simulation::new(sc.machine.clone(), 0.0, 1e-8).expect("valid machine");
    let u = (sc.inputs)(0.0, &sc.machine);
    sim.set_inputs(u.clone(), zeros(&sc.machine))
        .expect("inputs of this machine");
    sim.do_step(0.05).expect("step");
    let mut y = sim.state().to_vec();
    for (j, v) in y.iter_mut().enumerate() {
        *v *= 1.0 + 1e-3 * ((j as f64) * 0.7).sin();
    }
    // Span 3 slack: its elastic tension below zero.
    let lay = sim.model().layout().clone();
    y[lay.tension(2)] = -5.0;
    let t = sim.time();
    let mut model = sim.model().clone();
    let mut expected = vec![0.0; y.len()];
    model.rhs(t, &y, &mut expected);
    let mut ex = Exchange::new(sc.machine.clone(), 0.0).expect("valid machine");
    ex.set_inputs(u).expect("inputs");
    ex.set_time(t).expect("time");
    ex.set_states(&y).expect("states");
    let mut got = vec![0.0; y.len()];
    ex.derivatives(&mut got).expect("derivatives");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&got), bits(&expected));
    assert!(ex.model().is_slack(t, 2, &y));
    // The slack indicator is <= 0 exactly for the slack span.
    let mut z = vec![0.0; ex.indicator_list().len()];
    ex.event_indicators(&mut z).expect("indicators");
    for (i, zi) in z.iter().take(lay.spans).enumerate() {
        assert_eq!(*zi <= 0.0, ex.model().is_slack(t, i, &y), "span {i}");
    }
}

/// Snapshot, bytes, restore into a fresh instance: both continue
/// bit-identically, through the slack episode.
#[test]
fn snapshot_restore_replays_bit_identically() {
    let sc = slack_episode();
    let mut ex = Exchange::new(sc.machine.clone(), 0.0).expect("valid machine");
    let (n, h) = (ex.state_len(), 1e-6);
    let mut y = ex.states().to_vec();
    let mut y1 = vec![0.0; n];
    let mut t = 0.0;
    let run =
        |ex: &mut Exchange, t: &mut f64, y: &mut Vec<f64>, y1: &mut Vec<f64>, steps: usize| {
            let mut trace = Vec::new();
            for _ in 0..steps {
                ex.set_inputs((sc.inputs)(*t, &sc.machine)).expect("inputs");
                rk4(ex, *t, y, h, y1);
                *t += h;
                ex.set_time(*t).expect("time");
                ex.set_states(y1).expect("states");
                if ex.completed_integrator_step().enter_event_mode {
                    ex.update_discrete_states().expect("event");
                }
                y.copy_from_slice(y1);
                trace.push((ex.outputs().spans[0].T.to_bits(), ex.episodes().0[0]));
            }
            trace
        };
    run(&mut ex, &mut t, &mut y, &mut y1, 1000);
    let bytes = ex.snapshot().to_bytes();
    let (t0, y0) = (t, y.clone());
    let first = run(&mut ex, &mut t, &mut y, &mut y1, 3000);
    assert!(
        first.iter().any(|(_, slack)| *slack),
        "the episode is inside the replay"
    );

    let snap = r2r_core::exchange::ExchangeSnapshot::from_bytes(&bytes).expect("decode");
    assert_eq!(snap.time(), t0);
    let mut other = Exchange::new(sc.machine.clone(), 0.0).expect("valid machine");
    other.restore(&snap).expect("restore");
    let (mut t2, mut y2) = (t0, other.states().to_vec());
    assert_eq!(y2, y0);
    let second = run(&mut other, &mut t2, &mut y2, &mut y1, 3000);
    assert_eq!(first, second);
    // Corrupted bytes are refused with a reason.
    let mut bad = bytes.clone();
    bad.truncate(bytes.len() - 3);
    assert!(r2r_core::exchange::ExchangeSnapshot::from_bytes(&bad).is_err());
}

/// An unwinder 30 um above its core at 2 m/s under holding torques: the
/// `WebLeft` indicator ends the ME run where the CS run ends (MODEL.md §8),
/// with a message naming the roll.
#[test]
fn end_of_web_terminates_where_cs_does() {
    let mut machine = Machine::preset("one_span").expect("preset");
    machine.rolls[0].R0 = 0.04003;
    machine.parameters.v0 = 2.0;
    let sc = Scenario {
        machine,
        stop: 0.1,
        step: 0.001,
        inputs: |_, m| {
            let mut u = zeros(m);
            u.tau[0] = -m.rolls[0].R0 * 30.0;
            u.tau[1] = m.rolls[1].R0 * 30.0;
            u
        },
    };
    let mut sim = Simulation::with_method(sc.machine.clone(), 0.0, 1e-10, Method::DormandPrince54)
        .expect("valid machine");
    sim.set_inputs((sc.inputs)(0.0, &sc.machine), zeros(&sc.machine))
        .expect("inputs of this machine");
    let cs_end = loop {
        match sim.do_step(sc.step).expect("step") {
            StepOutcome::Discard(reason) => break (sim.time(), reason),
            _ => assert!(sim.time() < sc.stop, "CS never reached the core"),
        }
    };
    let (_, events) = run_me(&sc, 1e-6);
    let (t_end, update) = events.last().expect("an event");
    assert_eq!(update.end, Some(cs_end.1));
    assert_eq!(
        update.end,
        Some(r2r_core::simulation::EndReason::WinderAtCore { roll: 0 })
    );
    eprintln!(
        "end of web: |t_ME - t_CS| = {:.2e} s",
        (t_end - cs_end.0).abs()
    );
    // Measured: the two end times agree to 1.8e-13 s.
    assert!(
        (t_end - cs_end.0).abs() < 2e-12,
        "ME {t_end} CS {}",
        cs_end.0
    );
    let mut ex = Exchange::new(sc.machine.clone(), 0.0).expect("valid machine");
    let msg = ex.end_message(r2r_core::simulation::EndReason::WinderAtCore { roll: 0 });
    assert!(
        msg.contains("unwinder") && msg.contains("core radius"),
        "{msg}"
    );
    // After the end, events are refused with the reason.
    let lay = ex.model().layout().clone();
    let mut y = ex.states().to_vec();
    y[lay.theta(0)] = 1.0; // 44 um of web unwound: below the core
    ex.set_states(&y).expect("states");
    assert!(ex.update_discrete_states().expect("event").end.is_some());
    assert!(ex.update_discrete_states().is_err());
}

/// The rate inputs act as the CS input derivatives do (MODEL.md §4-§6 as
/// docs/contract-notes.md reads them): at the ramp's origin the right-hand
/// side with `v_ref_rate = a` and `disturbance_rate = b` equals, bit for
/// bit, the one with the input derivatives `a` and `b`, under the speed law
/// and under prescribed transport; and the rates matter.
#[test]
fn rate_inputs_equal_the_input_derivatives() {
    use r2r_core::model::{start_inputs, InputRamp, Model};
    for coupled in [true, false] {
        let mut machine = Machine::preset("two_span").expect("preset");
        machine.parameters.control_mode = ControlMode::SpeedRegulation;
        machine.parameters.r2r_coupled = coupled;
        machine.spans[1].b0 = 0.05;
        let mut model = Model::new(machine.clone()).expect("valid machine");
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        for (j, v) in y.iter_mut().enumerate() {
            *v += 1e-4 * ((j as f64) * 0.3).cos();
        }
        let mut value = start_inputs(&machine);
        value.v_ref = 0.7;
        value.disturbance[1] = 1e-4;
        let (t0, a, b) = (0.3, 0.5, 0.02);
        let mut rate = zeros(&machine);
        rate.v_ref = a;
        rate.disturbance[1] = b;
        let rhs = |model: &mut Model, value: &InputValues, rate: &InputValues| {
            model
                .set_inputs(InputRamp {
                    t0,
                    value: value.clone(),
                    rate: rate.clone(),
                })
                .expect("inputs of this machine");
            let mut dy = vec![0.0; y.len()];
            model.rhs(t0, &y, &mut dy);
            dy.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        };
        let by_derivatives = rhs(&mut model, &value, &rate);
        let mut given = value.clone();
        given.v_ref_rate = a;
        given.disturbance_rate[1] = b;
        let by_inputs = rhs(&mut model, &given, &zeros(&machine));
        assert_eq!(by_inputs, by_derivatives, "r2r_coupled = {coupled}");
        let held = rhs(&mut model, &value, &zeros(&machine));
        assert_ne!(held, by_inputs, "the rates change the right-hand side");
    }
}

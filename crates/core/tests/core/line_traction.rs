//! Traction on the rolls (LINES.md §3): the capstan relation in slip, stick
//! bit for bit below the limit, slip onsets and grips located as events,
//! the air film's onset speed, and bad input named.

use r2r_core::exchange::Exchange;
use r2r_core::machine::Machine;
use r2r_core::model::start_inputs;
use r2r_core::simulation::{NoticeKind, SimError, Simulation, StepOutcome};

const TWO_SPAN: &str = include_str!("../../../../modelDescription/two_span.toml");

/// two_span on a coarse grid (n = 8) at line speed `v0`, the idler's
/// Coulomb torque `c` and its traction keys `keys` (TOML lines).
fn two_span(v0: f64, c: f64, keys: &str) -> Machine {
    let mut text = TWO_SPAN.replacen("n = 50", "n = 8", 1);
    text = text.replacen("v0 = 0.0", &format!("v0 = {v0:e}"), 1);
    let idler = "J_roll = 0.001\nC = 0.004";
    text = text.replacen(idler, &format!("J_roll = 0.001\nC = {c:e}\n{keys}"), 1);
    Machine::from_toml(&text).expect("machine")
}

fn slip_notices(outcome: &StepOutcome) -> Vec<NoticeKind> {
    match outcome {
        StepOutcome::Warning(n) => n
            .iter()
            .map(|n| n.kind)
            .filter(|k| matches!(k, NoticeKind::Slip { .. } | NoticeKind::Grip { .. }))
            .collect(),
        StepOutcome::Ok => Vec::new(),
        StepOutcome::Discard(r) => panic!("run ended: {r:?}"),
    }
}

/// A braked idler at constant line speed slips (the roll slower than the
/// web, -1), and then `T_down/T_up = exp(mu_k*beta)` to rounding: with
/// `D > 0` the relation is algebraic at every instant.
#[test]
fn a_braked_idler_slips_on_the_capstan_relation() {
    let (mu, mu_k, beta) = (0.3, 0.2, std::f64::consts::FRAC_PI_2);
    let m = two_span(
        1.0,
        2.0,
        &format!("mu = {mu}\nmu_k = {mu_k}\nbeta = {beta:e}"),
    );
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("sim");
    let mut onsets: Vec<NoticeKind> = Vec::new();
    for _ in 0..20 {
        let outcome = sim.do_step(1e-3).expect("step");
        onsets.extend(slip_notices(&outcome));
    }
    assert_eq!(onsets, [NoticeKind::Slip { roll: 1, slip: -1 }]);
    let out = sim.outputs().clone();
    assert_eq!(out.traction[0].slip, -1);
    assert_eq!(out.traction[0].mu_eff, mu_k);
    let ratio = out.spans[1].T / out.spans[0].T;
    let expected = (mu_k * beta).exp();
    // Measured -6.7e-16: the relation is solved exactly at every instant.
    assert!((ratio / expected - 1.0).abs() < 1e-6, "{ratio} {expected}");
    assert!(out.traction[0].V_web > out.rolls[1].V);
}

/// Tensions within the limit: the machine with `mu` runs bit for bit as
/// the one without.
#[test]
fn stick_below_the_limit_is_bit_identical() {
    let plain = two_span(1.0, 0.004, "");
    let grip = two_span(1.0, 0.004, "mu = 0.3\nbeta = 3.0");
    let mut a = Simulation::new(plain, 0.0, 1e-6).expect("sim");
    let mut b = Simulation::new(grip, 0.0, 1e-6).expect("sim");
    for _ in 0..20 {
        a.do_step(1e-3).expect("step");
        b.do_step(1e-3).expect("step");
    }
    let bits = |y: &[f64]| y.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(a.state()), bits(b.state()));
    assert_eq!(b.outputs().traction[0].slip, 0);
}

/// The times of the first `count` traction switches (onset or grip) of
/// `sim` run with steps `h`, each found to 1e-9 s by taking the step that
/// switched again from a snapshot in halves, and the notices seen.
fn switch_times(
    mut sim: Simulation,
    h: f64,
    t_end: f64,
    count: usize,
    mut inputs: impl FnMut(&mut Simulation),
) -> (Vec<f64>, Vec<NoticeKind>) {
    let mut times = Vec::new();
    let mut kinds = Vec::new();
    while sim.time() < t_end && times.len() < count {
        inputs(&mut sim);
        let before = sim.snapshot();
        let t0 = sim.time();
        let outcome = sim.do_step(h).expect("step");
        let seen = slip_notices(&outcome);
        if seen.is_empty() {
            continue;
        }
        kinds.extend(seen.iter().copied());
        // The first switch lies in (lo, hi]: halve the step from `before`.
        let (mut lo, mut hi) = (0.0, h);
        while hi - lo > 1e-9 {
            let mid = 0.5 * (lo + hi);
            let mut probe = Simulation::from_snapshot(&before).expect("restore");
            let o = probe.do_step(mid).expect("step");
            if slip_notices(&o).is_empty() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        times.push(t0 + hi);
        times.extend(std::iter::repeat_n(t0 + hi, seen.len() - 1));
    }
    (times, kinds)
}

/// two_span with a heavy idler (`J_roll`) with traction, at rest, and
/// the line accelerated by a `v_ref` ramp of `a` for `ramp` s, then held.
fn accelerated(j: f64, keys: &str, rtol: f64) -> Simulation {
    let mut text = TWO_SPAN.replacen("n = 50", "n = 8", 1);
    text = text.replacen("J_roll = 0.001", &format!("J_roll = {j:e}\n{keys}"), 1);
    text = text.replacen("control_mode = 0", "control_mode = 1", 1);
    let m = Machine::from_toml(&text).expect("machine");
    Simulation::new(m, 0.0, rtol).expect("sim")
}

fn ramp_inputs(sim: &mut Simulation, a: f64, ramp: f64) {
    let m = sim.model().machine().clone();
    let t = sim.time();
    let mut u = start_inputs(&m);
    let mut rate = r2r_core::model::InputValues::zeros(m.rolls.len(), m.spans.len());
    if t < ramp - 1e-12 {
        u.v_ref = a * t;
        rate.v_ref = a;
    } else {
        u.v_ref = a * ramp;
    }
    sim.set_inputs(u, rate).expect("inputs");
}

/// A heavy idler sticks at rest, slips while the line accelerates (its
/// inertia needs more tension difference than the limit), and grips again
/// once the line runs at constant speed: the two switch times converge as
/// the tolerance falls.
#[test]
fn a_heavy_idler_slips_while_the_line_accelerates_and_grips_again() {
    let keys = "mu = 0.3\nmu_k = 0.25\nbeta = 1.0";
    let (a, ramp) = (5.0, 0.04);
    let mut runs = Vec::new();
    for rtol in [1e-5, 1e-7, 1e-9] {
        let sim = accelerated(0.005, keys, rtol);
        let (times, kinds) = switch_times(sim, 2e-3, 0.2, 2, |s| ramp_inputs(s, a, ramp));
        assert_eq!(
            kinds,
            [
                NoticeKind::Slip { roll: 1, slip: -1 },
                NoticeKind::Grip { roll: 1 }
            ],
            "rtol {rtol:e}"
        );
        runs.push(times);
    }
    // Measured: onset 0.7361822, 0.7361641, 0.7361631 ms; grip 94.60336,
    // 94.60289, 94.60289 ms at rtol 1e-5, 1e-7, 1e-9.
    let onset_gap = [
        (runs[0][0] - runs[2][0]).abs(),
        (runs[1][0] - runs[2][0]).abs(),
    ];
    let grip_gap = [
        (runs[0][1] - runs[2][1]).abs(),
        (runs[1][1] - runs[2][1]).abs(),
    ];
    // The onset is early in the ramp; the grip after the ramp's end.
    assert!(runs[2][0] < ramp && runs[2][1] > ramp, "{runs:?}");
    assert!(
        onset_gap[1] <= onset_gap[0] && onset_gap[1] < 1e-5,
        "{onset_gap:?}"
    );
    assert!(
        grip_gap[1] <= grip_gap[0] && grip_gap[1] < 1e-5,
        "{grip_gap:?}"
    );
}

/// Stick-slip cycles: the line speeds up and slows down in turn (ramps
/// of 5 m/s2 for 40 ms between 0 and 0.2 m/s, held 80 ms between), and
/// the heavy idler slips in each ramp (behind the web speeding up, ahead of
/// it slowing down) and grips in each hold: two events a ramp, onsets and
/// grips alternating (no chattering), the same count at every tolerance.
#[test]
fn stick_slip_cycles_do_not_chatter() {
    let keys = "mu = 0.3\nmu_k = 0.25\nbeta = 1.0";
    let profile = |t: f64| -> (f64, f64) {
        let (ramp, hold) = (0.04, 0.08);
        let period = 2.0 * (ramp + hold);
        let p = t % period;
        let a = 5.0;
        if p < ramp {
            (a * p, a)
        } else if p < ramp + hold {
            (a * ramp, 0.0)
        } else if p < 2.0 * ramp + hold {
            (a * ramp - a * (p - ramp - hold), -a)
        } else {
            (0.0, 0.0)
        }
    };
    let mut counts = Vec::new();
    for rtol in [1e-5, 1e-7] {
        let mut sim = accelerated(0.005, keys, rtol);
        let m = sim.model().machine().clone();
        let mut kinds = Vec::new();
        for _ in 0..480 {
            let (v, a) = profile(sim.time() + 1e-12);
            let mut u = start_inputs(&m);
            let mut rate = r2r_core::model::InputValues::zeros(m.rolls.len(), m.spans.len());
            u.v_ref = v;
            rate.v_ref = a;
            sim.set_inputs(u, rate).expect("inputs");
            kinds.extend(slip_notices(&sim.do_step(1e-3).expect("step")));
        }
        // Onsets and grips alternate: no chattering.
        for pair in kinds.windows(2) {
            assert_ne!(
                matches!(pair[0], NoticeKind::Slip { .. }),
                matches!(pair[1], NoticeKind::Slip { .. }),
                "{kinds:?}"
            );
        }
        counts.push(kinds);
    }
    // Measured: 8 at both, slip -1 speeding up, +1 slowing down.
    assert_eq!(counts[0].len(), 8, "{:?}", counts[0]);
    assert_eq!(counts[0], counts[1]);
    assert_eq!(counts[0][2], NoticeKind::Slip { roll: 1, slip: 1 });
}

/// Bad keys named with their values and the reason.
#[test]
fn bad_traction_keys_are_named() {
    let refused = |keys: &str| {
        let mut text = TWO_SPAN.replacen("J_roll = 0.001", &format!("J_roll = 0.001\n{keys}"), 1);
        text = text.replacen("n = 50", "n = 8", 1);
        match Machine::from_toml(&text).and_then(|m| m.validate().map_err(Into::into)) {
            Ok(_) => panic!("accepted: {keys}"),
            Err(e) => e.to_string(),
        }
    };
    let e = refused("mu = 0.2\nmu_k = 0.3\nbeta = 1.0");
    assert!(
        e.contains("idler.mu_k") && e.contains("0.3") && e.contains("0.2"),
        "{e}"
    );
    let e = refused("mu = 0.2");
    assert!(e.contains("idler.beta") && e.contains("geometry"), "{e}");
    let e = refused("beta = 1.0");
    assert!(e.contains("idler.beta") && e.contains("without mu"), "{e}");
}

/// A negative nip load is refused at the step with the input's name and
/// value, and the step is not taken; in Model Exchange when it is set.
#[test]
fn a_negative_nip_load_is_refused() {
    let m = two_span(1.0, 0.004, "mu = 0.3\nbeta = 1.0\nnip = true");
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    sim.do_step(1e-3).expect("step");
    let mut u = start_inputs(&m);
    assert_eq!(u.load[1], 0.0);
    u.load[1] = -5.0;
    let zero = r2r_core::model::InputValues::zeros(3, 2);
    sim.set_inputs(u.clone(), zero.clone()).expect("shape");
    let y = sim.state().to_vec();
    match sim.do_step(1e-3) {
        Err(SimError::NegativeNipLoad { input, value }) => {
            assert_eq!((input.as_str(), value), ("idler.N_nip", -5.0));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(sim.time(), 1e-3);
    assert_eq!(sim.state(), &y[..]);
    let text = SimError::NegativeNipLoad {
        input: "idler.N_nip".into(),
        value: -5.0,
    }
    .to_string();
    assert!(text.contains("idler.N_nip = -5 N"), "{text}");
    let mut ex = Exchange::new(m, 0.0).expect("exchange");
    let e = ex.set_inputs(u).expect_err("refused").to_string();
    assert!(e.contains("idler.N_nip") && e.contains("-5"), "{e}");
}

/// The nip adds `2*mu*N` to the limit: a braked idler that slips without
/// the nip sticks with it.
#[test]
fn the_nip_raises_the_traction_limit() {
    let m = two_span(1.0, 2.0, "mu = 0.3\nbeta = 1.0\nnip = true");
    let run = |n: f64| {
        let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
        let mut u = start_inputs(&m);
        u.load[1] = n;
        sim.set_inputs(u, r2r_core::model::InputValues::zeros(3, 2))
            .expect("inputs");
        for _ in 0..10 {
            sim.do_step(1e-3).expect("step");
        }
        sim.outputs().traction[0].slip
    };
    // C/R = 53 N of tension difference: 30*(e^0.3 - 1) = 10 N without the
    // nip, 10 + 2*0.3*200 = 130 N with 200 N.
    assert_eq!(run(0.0), -1);
    assert_eq!(run(200.0), 0);
}

/// A snapshot taken before a slip onset replays across it bit for bit.
#[test]
fn a_snapshot_replays_across_a_slip_onset() {
    let m = two_span(1.0, 2.0, "mu = 0.3\nmu_k = 0.2\nbeta = 1.5");
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("sim");
    sim.do_step(1e-4).expect("step");
    assert_eq!(sim.model().modes().slip, [0]);
    let snap =
        r2r_core::simulation::Snapshot::from_bytes(&sim.snapshot().to_bytes()).expect("bytes");
    let run = |s: &mut Simulation| {
        for _ in 0..5 {
            s.do_step(1e-3).expect("step");
        }
        (
            s.state().iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            s.model().modes().clone(),
        )
    };
    let first = run(&mut sim);
    assert_eq!(first.1.slip, [-1]);
    let mut again = Simulation::from_snapshot(&snap).expect("restore");
    assert_eq!(run(&mut again), first);
    // Restored in the slip, the mode comes with it.
    let slipping = sim.snapshot();
    let restored = Simulation::from_snapshot(&slipping).expect("restore");
    assert_eq!(restored.model().modes().slip, [-1]);
}

/// Within a mode the directional derivative is exact: the dual-number
/// Jacobian-vector product against central differences while slipping.
#[test]
fn derivatives_are_exact_while_slipping() {
    let m = two_span(1.0, 2.0, "mu = 0.3\nmu_k = 0.2\nbeta = 1.5");
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("sim");
    for _ in 0..3 {
        sim.do_step(1e-3).expect("step");
    }
    assert_eq!(sim.model().modes().slip, [-1]);
    let (t, y) = (sim.time(), sim.state().to_vec());
    let mut model = sim.model().clone();
    let n = y.len();
    let mut dir = model.zero_direction();
    // Along the tensions and the idler's speed: the slip's unknowns.
    let lay = model.layout().clone();
    dir.states[lay.tension(0)] = 1.0;
    dir.states[lay.tension(1)] = -0.5;
    dir.states[lay.omega(1)] = 0.3;
    let (mut dy, mut jvp) = (vec![0.0; n], vec![0.0; n]);
    model.rhs_jvp(t, &y, &dir, &mut dy, &mut jvp);
    let eps = 1e-6;
    let shifted = |s: f64, model: &mut r2r_core::model::Model| {
        use r2r_core::solver::System;
        let yy: Vec<f64> = (0..n).map(|i| y[i] + s * dir.states[i]).collect();
        let mut f = vec![0.0; n];
        model.rhs(t, &yy, &mut f);
        f
    };
    let (fp, fm) = (shifted(eps, &mut model), shifted(-eps, &mut model));
    let scale = jvp.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let worst = (0..n)
        .map(|i| ((fp[i] - fm[i]) / (2.0 * eps) - jvp[i]).abs())
        .fold(0.0f64, f64::max);
    // Measured 1e-9 of the largest entry (the differences' truncation).
    assert!(worst < 1e-6 * scale, "{worst:e} of {scale:e}");
}

/// Air entrainment: an idler braked by viscous friction (`b_v`, so that
/// the tension difference grows smoothly with the speed) that sticks at
/// low speed slips where
/// the air film has taken enough traction away, at the line speed the
/// film's formula gives for the tensions there (LINES.md §3, Knox and
/// Sweeney, Ducotey and Good), within 1 %.
#[test]
fn air_entrainment_slip_onset_speed_matches_the_formula() {
    let (mu, beta, sigma, eta) = (0.3, std::f64::consts::PI, 2e-6, 1.8e-5);
    let (r, b) = (0.038, 0.1);
    let mut text = TWO_SPAN.replacen("n = 50", "n = 8", 1);
    text = text.replacen("control_mode = 0", "control_mode = 1", 1);
    text = text.replacen("d = 0.0", &format!("d = 0.0\nsigma_air = {sigma:e}"), 1);

    text = text.replacen(
        "J_roll = 0.001\nC = 0.004\nb_v = 0.0",
        &format!("J_roll = 0.001\nC = 0.004\nb_v = 0.0022\nmu = {mu}\nbeta = {beta:e}"),
        1,
    );
    let m = Machine::from_toml(&text).expect("machine");
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("sim");
    let a = 10.0;
    let mut before = None;
    let mut onset = None;
    for _ in 0..1500 {
        let mut u = start_inputs(&m);
        let mut rate = r2r_core::model::InputValues::zeros(3, 2);
        u.v_ref = a * sim.time();
        rate.v_ref = a;
        sim.set_inputs(u, rate).expect("inputs");
        let o = sim.outputs().clone();
        let seen = slip_notices(&sim.do_step(1e-3).expect("step"));
        if !seen.is_empty() {
            onset = Some((sim.outputs().clone(), o));
            break;
        }
        before = Some(o);
    }
    let (at, _) = onset.expect("the idler slips");
    let before = before.expect("a step before");
    // The formula, from the tensions just before the onset.
    let (t_up, t_down) = (before.spans[0].T, before.spans[1].T);
    let f = (1.0 + (t_down - t_up).abs() / t_up.min(t_down)).ln() / (mu * beta);
    let h = 3.0 * sigma - 2.0 * sigma * f;
    let t_w = 0.5 * (t_up + t_down) / b;
    let u = (h / (0.643 * r)).powf(1.5) * t_w / (6.0 * eta);
    let v = at.rolls[1].V;
    // Measured: 4.7600 m/s against 4.7693 m/s, 0.2 % (the 1 ms step's
    // resolution of the speed, 0.01 m/s).
    assert!(
        (v / u - 1.0).abs() < 0.01,
        "onset at {v} m/s, formula {u} m/s"
    );
    assert!(at.traction[0].h_air > 0.0 && at.traction[0].mu_eff < mu);
}

/// Under Model Exchange the onset is an event that changes the equations:
/// the update says so, and the mode is kept in the ME snapshot.
#[test]
fn a_slip_onset_is_an_event_under_model_exchange() {
    let m = two_span(1.0, 2.0, "mu = 0.3\nmu_k = 0.2\nbeta = 1.5");
    let mut ex = Exchange::new(m, 0.0).expect("exchange");
    ex.update_discrete_states().expect("initial");
    let names: Vec<String> = ex
        .indicator_list()
        .iter()
        .map(|i| i.name(ex.model()))
        .collect();
    assert!(names.contains(&"idler.grip".to_string()), "{names:?}");
    // Explicit Euler to the first sign change of any indicator.
    let n = ex.states().len();
    let mut z0 = vec![0.0; names.len()];
    ex.event_indicators(&mut z0).expect("z");
    let (mut t, h) = (0.0, 1e-6);
    let mut dx = vec![0.0; n];
    for _ in 0..5000 {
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
        if z.iter().zip(&z0).any(|(a, b)| (*a > 0.0) != (*b > 0.0)) {
            break;
        }
        z0 = z;
    }
    let u = ex.update_discrete_states().expect("event");
    assert!(u.states_changed);
    assert!(u
        .notices
        .iter()
        .any(|n| n.kind == NoticeKind::Slip { roll: 1, slip: -1 }));
    assert_eq!(ex.model().modes().slip, [-1]);
    // Measured: onset near 0.26 ms at this explicit step.
    assert!(t > 1e-5 && t < 4e-3, "{t}");
}

/// The preset pull_roll wraps its pull rolls as an S-wrap: each more than
/// 140 degrees, the first clockwise and the second anticlockwise.
#[test]
fn pull_roll_is_an_s_wrap() {
    let m = Machine::from_toml(include_str!("../../../../modelDescription/pull_roll.toml"))
        .expect("machine");
    let model = r2r_core::model::Model::new(m.clone()).expect("model");
    let line = model.line().expect("line");
    let wrap = |k: usize| {
        let (a, b) = (line.reference[k - 1].direction, line.reference[k].direction);
        r2r_core::geometry::wrap_angle(a, b, line.senses[k].sign()).to_degrees()
    };
    // Measured: 145.4 and 153.0 degrees.
    for name in ["pull1", "pull2"] {
        let k = m.rolls.iter().position(|r| r.name == name).expect(name);
        assert!(wrap(k) > 140.0 && wrap(k) < 180.0, "{name}: {}", wrap(k));
    }
    assert_ne!(line.senses[2], line.senses[3]);
}

/// With `web.D = 0` the kinetic relation is held through its rate (and the
/// tensions jump onto it at the onset, the web length between them kept):
/// the braked idler of the test above slips once and then holds
/// `T_down/T_up = exp(mu_k*beta)` to the integration tolerance.
#[test]
fn without_damping_the_capstan_relation_holds_through_its_rate() {
    let (mu, mu_k, beta) = (0.3, 0.2, std::f64::consts::FRAC_PI_2);
    let mut m = two_span(
        1.0,
        2.0,
        &format!("mu = {mu}\nmu_k = {mu_k}\nbeta = {beta:e}"),
    );
    m.web.D = 0.0;
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("sim");
    let mut onsets: Vec<NoticeKind> = Vec::new();
    let mut worst = 0.0f64;
    let expected = (mu_k * beta).exp();
    for _ in 0..40 {
        let outcome = sim.do_step(1e-3).expect("step");
        onsets.extend(slip_notices(&outcome));
        let out = sim.outputs().clone();
        if out.traction[0].slip != 0 {
            worst = worst.max((out.spans[1].T / out.spans[0].T / expected - 1.0).abs());
        }
    }
    assert_eq!(onsets, [NoticeKind::Slip { roll: 1, slip: -1 }]);
    // Measured 2.0e-14 over the 40 ms after the onset: with a constant
    // wrap and no air film the rate form leaves out nothing, and the jump
    // at the onset put the tensions on the relation.
    assert!(worst < 2e-13, "{worst}");
}

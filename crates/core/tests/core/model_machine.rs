//! The coupled machine through the stepping core (issue 2 item 5): rest,
//! speed regulation, the idlers' friction, slack, the web-length identity
//! and the end of the web.

use r2r_core::machine::ControlMode;
use r2r_core::model::InputValues;
use r2r_core::simulation::{EndReason, Simulation, StepOutcome};
use r2r_core::Machine;
use std::f64::consts::PI;

fn zeros(m: &Machine) -> InputValues {
    InputValues::zeros(m.rolls.len(), m.spans.len())
}

/// FMU.md's holding torques: unwinder -R0*T_init, rewinder +R0*T_init.
fn holding(m: &Machine) -> InputValues {
    let mut u = zeros(m);
    let last = m.rolls.len() - 1;
    u.tau[0] = -m.rolls[0].R0 * m.parameters.T_init;
    u.tau[last] = m.rolls[last].R0 * m.parameters.T_init;
    u
}

#[test]
fn resting_machine_stays_at_rest() {
    for name in ["one_span", "two_span", "uflex"] {
        let m = Machine::preset(name).expect("preset");
        let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
        for _ in 0..100 {
            sim.set_inputs(holding(&m), zeros(&m))
                .expect("inputs of this machine");
            assert_eq!(sim.do_step(0.01).expect("step"), StepOutcome::Ok);
        }
        let out = sim.outputs();
        let omega = out.rolls.iter().map(|r| r.omega.abs()).fold(0.0, f64::max);
        let dt = out
            .spans
            .iter()
            .map(|s| (s.T - m.parameters.T_init).abs())
            .fold(0.0, f64::max);
        let w = out.spans.iter().map(|s| s.w_50.abs()).fold(0.0, f64::max);
        assert!(
            omega == 0.0 && dt == 0.0 && w == 0.0,
            "{name}: |omega| {omega:e}, |T - T_init| {dt:e}, |w| {w:e}"
        );
    }
}

/// v_ref ramping at `rate` up to `v_max`, given as value + rate per step.
fn ramp_inputs(m: &Machine, t: f64, rate: f64, v_max: f64) -> (InputValues, InputValues) {
    let (mut value, mut slope) = (zeros(m), zeros(m));
    let t_end = v_max / rate;
    if t < t_end - 1e-12 {
        value.v_ref = rate * t;
        slope.v_ref = rate;
    } else {
        value.v_ref = v_max;
    }
    (value, slope)
}

#[test]
fn speed_regulation_tracks_a_ramp() {
    for name in ["one_span", "uflex"] {
        let mut m = Machine::preset(name).expect("preset");
        m.parameters.control_mode = ControlMode::SpeedRegulation;
        m.spans[0].b0 = 0.1;
        let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
        // 1 m/s in 2 s, then one second at constant set-point.
        for _ in 0..300 {
            let (value, rate) = ramp_inputs(&m, sim.time(), 0.5, 1.0);
            sim.set_inputs(value, rate).expect("inputs of this machine");
            assert!(!matches!(
                sim.do_step(0.01).expect("step"),
                StepOutcome::Discard(_)
            ));
        }
        assert!((sim.time() - 3.0).abs() < 1e-12);
        let out = sim.outputs();
        let err_rolls = out
            .rolls
            .iter()
            .map(|r| (r.V - 1.0).abs())
            .fold(0.0, f64::max);
        let err_spans = out
            .spans
            .iter()
            .map(|s| (s.v - 1.0).abs())
            .fold(0.0, f64::max);
        eprintln!("{name}: speed error 1 s after the ramp: rolls {err_rolls:.3e}, spans {err_spans:.3e} m/s");
        // Measured at rtol 1e-6: rolls 1.1e-16, spans 0 (one_span);
        // rolls 1.6e-7, spans 1.3e-7 (uflex) m/s.
        let bound = match name {
            "one_span" => 1e-15,
            _ => 1.6e-6,
        };
        assert!(err_rolls < bound && err_spans < bound, "{name}");
        assert!(out.spans.iter().all(|s| !s.slack));
    }
}

#[test]
fn each_idler_raises_the_downstream_tension_by_c_over_r() {
    for name in ["two_span", "uflex"] {
        let mut m = Machine::preset(name).expect("preset");
        m.parameters.control_mode = ControlMode::SpeedRegulation;
        m.parameters.v0 = 5.0;
        let mut sim = Simulation::new(m.clone(), 0.0, 1e-8).expect("valid");
        let mut value = zeros(&m);
        value.v_ref = 5.0;
        sim.set_inputs(value, zeros(&m))
            .expect("inputs of this machine");
        sim.do_step(3.0).expect("steady running");
        let out = sim.outputs();
        for (k, roll) in m.rolls.iter().enumerate() {
            if roll.kind.has_motor() {
                continue;
            }
            let rise = out.spans[k].T - out.spans[k - 1].T;
            let expected = roll.C / roll.R0;
            eprintln!(
                "{name} {}: T rise {rise:.6e} N, C/R {expected:.6e} N, relative difference {:.2e}",
                roll.name,
                (rise - expected).abs() / expected
            );
            // measured at rtol 1e-8: at most 1.1e-9 relative (uflex impression);
            // the regularised friction alone is off by (eps/Omega)^2/2
            assert!(
                (rise - expected).abs() < 5e-9 * expected,
                "{name} {}: rise {rise:e}, C/R {expected:e}",
                roll.name
            );
        }
        // And the last span carries the wound-in tension (the flux balance).
        let last = out.spans[m.spans.len() - 1].T;
        let rel = (last - m.parameters.T_unwind).abs() / m.parameters.T_unwind;
        eprintln!("{name}: last span T {last:.9e} N, relative difference from T_unwind {rel:.2e}");
        // measured 6.5e-7 (two_span), 1.6e-8 (uflex) after 3 s
        assert!(rel < 2e-6, "{name}: {rel:e}");
    }
}

/// Slack (MODEL.md §3): the unwinder overruns, the web goes slack, then the
/// rewinder takes the slack up and tension returns (and the web snaps back
/// and forth a few times: the light rewinder rebounds off the stiff web).
/// The rewinder carries some web (R0 = 0.08 m) so that running backwards
/// does not end the run.
#[test]
fn slack_web_carries_no_tension_until_taken_up() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.spans[0].b0 = 0.1;
    m.rolls[1].R0 = 0.08;
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-8).expect("valid");
    let lay = sim.model().layout().clone();
    let b = lay.strings[0];
    let n = lay.n;
    let h = 1e-3;
    let mut slack_seen = 0;
    let mut returned = false;
    let mut held_checks = 0;
    let mut prev: Option<(bool, Vec<f64>)> = None;
    let mut warned = false;
    for step in 0..200 {
        let t = sim.time();
        let mut u = zeros(&m);
        if t < 0.03 {
            u.tau[0] = 1.0; // unwinder overruns, rewinder free
        } else {
            u.tau[0] = -1.0;
            u.tau[1] = 0.2; // rewinder takes the slack up
        }
        sim.set_inputs(u, zeros(&m))
            .expect("inputs of this machine");
        let outcome = sim.do_step(h).expect("step");
        if let StepOutcome::Warning(notices) = &outcome {
            warned |= notices
                .iter()
                .any(|n| n.kind == r2r_core::simulation::NoticeKind::Slack);
        }
        assert!(
            !matches!(outcome, StepOutcome::Discard(_)),
            "ended at {}",
            sim.time()
        );
        let y = sim.state().to_vec();
        let t_elastic = y[lay.tension(0)];
        let tension = sim.outputs().spans[0].T;
        let slack = sim.outputs().spans[0].slack;
        assert!(tension >= 0.0, "negative tension {tension} at step {step}");
        if t_elastic <= 0.0 {
            assert!(
                tension == 0.0 && slack,
                "T = {tension} with T~ = {t_elastic}"
            );
        }
        if slack {
            slack_seen += 1;
        }
        if slack_seen > 0 && !slack {
            assert!(t_elastic > 0.0);
            returned = true;
        }
        let string = y[b.w..b.wdot + n - 1].to_vec();
        // Deep in the slack episode (T~ well below 0 at both ends of the step)
        // the string is held exactly.
        if let Some((prev_deep, prev_string)) = &prev {
            if *prev_deep && t_elastic < -1.0 {
                assert_eq!(
                    &string, prev_string,
                    "string moved while slack at step {step}"
                );
                held_checks += 1;
            }
        }
        prev = Some((t_elastic < -1.0, string));
    }
    eprintln!("slack samples {slack_seen}, held checks {held_checks}, returned {returned}");
    assert!(warned, "no slack notice");
    assert!(slack_seen >= 10 && held_checks >= 5 && returned);
}

/// MODEL.md §10: sum_i L_i (T~_i(t) - T~_i(0))/EA equals
/// Int [V_N - V_1 + (T_unwind V_1 - T_{N-1} V_N)/EA] dt for forward
/// transport; with the upwind rule of §3 the inflow is T_1 V_1 while web
/// runs back onto the unwinder, and the outflow T_{N-1} V_N either way.
/// Int V_k dt is exact from the angles (theta (R(0) + R)/2, R linear in
/// theta); only the small flux term (of relative size T/EA) needs a
/// quadrature: composite Simpson on fine communication points, checked
/// against the trapezoid rule to bound its own error. Returns the identity's
/// error and the quadrature's uncertainty, both relative to the web length
/// moved Int |V_1| dt (also by quadrature).
fn web_length_error(
    m: Machine,
    steps: usize,
    h: f64,
    inputs: &dyn Fn(f64) -> (InputValues, InputValues),
) -> (f64, f64) {
    let ea = m.web.ea();
    let nr = m.rolls.len();
    let ns = m.spans.len();
    let t_unwind = m.parameters.T_unwind;
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-10).expect("valid");
    let lay = sim.model().layout().clone();
    let y0 = sim.state().to_vec();
    let flux = |sim: &mut Simulation| {
        let out = sim.outputs();
        let v1 = out.rolls[0].V;
        let inflow = if v1 >= 0.0 { t_unwind } else { out.spans[0].T } * v1;
        (inflow - out.spans[ns - 1].T * out.rolls[nr - 1].V, v1.abs())
    };
    let mut samples = vec![flux(&mut sim)];
    for _ in 0..steps {
        let (value, rate) = inputs(sim.time());
        sim.set_inputs(value, rate).expect("inputs of this machine");
        assert!(!matches!(
            sim.do_step(h).expect("step"),
            StepOutcome::Discard(_)
        ));
        samples.push(flux(&mut sim));
    }
    assert!(steps.is_multiple_of(2));
    let simpson = |f: &dyn Fn(&(f64, f64)) -> f64| -> f64 {
        (0..steps / 2)
            .map(|k| {
                h / 3.0
                    * (f(&samples[2 * k]) + 4.0 * f(&samples[2 * k + 1]) + f(&samples[2 * k + 2]))
            })
            .sum()
    };
    let net_flux = simpson(&|s| s.0);
    let moved = simpson(&|s| s.1);
    let trapezoid: f64 = samples
        .windows(2)
        .map(|w| 0.5 * h * (w[0].0 + w[1].0))
        .sum();
    let radii: Vec<f64> = sim.outputs().rolls.iter().map(|r| r.R).collect();
    let y = sim.state();
    let length = |k: usize| y[lay.theta(k)] * (m.rolls[k].R0 + radii[k]) / 2.0;
    let (l1, ln) = (length(0), length(nr - 1));
    let lhs: f64 = (0..ns)
        .map(|i| m.spans[i].L * (y[lay.tension(i)] - y0[lay.tension(i)]) / ea)
        .sum();
    let rhs = ln - l1 + net_flux / ea;
    let quadrature = (net_flux - trapezoid).abs() / ea;
    eprintln!(
        "{}: web moved {moved:.4} m, identity error {:.3e} of it, quadrature uncertainty {:.3e} of it",
        m.name,
        (lhs - rhs).abs() / moved,
        quadrature / moved
    );
    ((lhs - rhs).abs() / moved, quadrature / moved)
}

#[test]
fn web_length_is_conserved() {
    // Speed regulation ramping two_span to 1 m/s in 2 s.
    let mut m = Machine::preset("two_span").expect("preset");
    m.parameters.control_mode = ControlMode::SpeedRegulation;
    m.spans[0].b0 = 0.1;
    let mm = m.clone();
    let (err, quad) = web_length_error(m, 3000, 1e-3, &|t| ramp_inputs(&mm, t, 0.5, 1.0));
    // measured: error 5.7e-11, quadrature uncertainty 5.8e-11
    assert!(
        quad < 1e-10 && err < 2e-10,
        "error {err:e}, quadrature {quad:e}"
    );

    // External torques on uflex (the g2 scenario's), ringing tensions.
    let m = Machine::preset("uflex").expect("preset");
    let mm = m.clone();
    let (err, quad) = web_length_error(m, 1000, 1e-3, &|_| {
        let mut u = zeros(&mm);
        u.tau[0] = -4.5;
        u.tau[4] = 1.4;
        (u, zeros(&mm))
    });
    // measured: error 4.8e-12, quadrature uncertainty 2.9e-11
    assert!(
        quad < 1e-10 && err < 1e-10,
        "error {err:e}, quadrature {quad:e}"
    );
}

/// Runs `m` at `v_ref = v` in 10 ms steps until a winder reaches its core
/// (at the latest 1 s after the `expected` time): the simulation and why it
/// ended.
fn run_to_end_of_web(m: &Machine, v: f64, expected: f64) -> (Simulation, EndReason) {
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("valid");
    let mut value = zeros(m);
    value.v_ref = v;
    let end = loop {
        sim.set_inputs(value.clone(), zeros(m))
            .expect("inputs of this machine");
        match sim.do_step(0.01).expect("step") {
            StepOutcome::Discard(reason) => break reason,
            _ => assert!(sim.time() < expected + 1.0, "no end of web"),
        }
    };
    eprintln!(
        "end of web at {:.9} s, expected {expected:.9} s, difference {:.2e} s",
        sim.time(),
        sim.time() - expected
    );
    (sim, end)
}

#[test]
fn end_of_web_stops_the_run() {
    let mut m = Machine::preset("one_span").expect("preset");
    let v = 40.0;
    m.parameters.r2r_coupled = false;
    m.parameters.v0 = v;
    m.parameters.T_init = 2000.0;
    m.parameters.T_unwind = 2000.0;
    let (r0, rc, h) = (m.rolls[0].R0, m.rolls[0].Rc.unwrap(), m.web.h);
    // The run ends when R reaches Rc - CORE_RADIUS_MARGIN (MODEL.md §8):
    // the web area unwound over the web area per second, h*v.
    let r_end = rc - r2r_core::machine::CORE_RADIUS_MARGIN;
    let expected = PI * (r0 * r0 - r_end * r_end) / (h * v);
    let (mut sim, end) = run_to_end_of_web(&m, v, expected);
    assert_eq!(end, EndReason::WinderAtCore { roll: 0 });
    let err = (sim.time() - expected).abs();
    // measured 1.9e-12 s (the event is located to round-off of the radius)
    assert!(err < 2e-11);
    assert!(sim.do_step(0.01).is_err());
}

/// The run names the winder that reached its core, whichever it is: the
/// line run backwards unwinds the rewinder (roll 1, the one not at index 0),
/// which ends the run when its radius reaches Rc - CORE_RADIUS_MARGIN.
#[test]
fn end_of_web_names_the_rewinder_when_the_line_runs_backwards() {
    let mut m = Machine::preset("one_span").expect("preset");
    let v = -40.0;
    m.parameters.r2r_coupled = false;
    m.parameters.v0 = v;
    // Perturbed: the rewinder starts 2 mm above its core.
    let rc = m.rolls[1].Rc.expect("the rewinder has a core");
    m.rolls[1].R0 = rc + 2e-3;
    let (r0, h) = (m.rolls[1].R0, m.web.h);
    let r_end = rc - r2r_core::machine::CORE_RADIUS_MARGIN;
    let expected = PI * (r0 * r0 - r_end * r_end) / (h * v.abs());
    let (sim, end) = run_to_end_of_web(&m, v, expected);
    assert_eq!(end, EndReason::WinderAtCore { roll: 1 });
    let err = (sim.time() - expected).abs();
    // measured 5.5e-13 s
    assert!(err < 5e-12);
}

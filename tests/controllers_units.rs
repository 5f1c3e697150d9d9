//! The controller and drive models against theory (src/controllers/):
//! the sampled PI on a first-order plant and its back-calculation
//! anti-windup, the drive's exact lag, rate and torque limits, the taper
//! laws, the speed law against the plant's own torque, validation and
//! snapshots.

use r2r_core::controllers::drive::{lag_with_rate_limit, Drive, DriveInputs, DriveParameters};
use r2r_core::controllers::pi::Pi;
use r2r_core::controllers::speed_law::SpeedLaw;
use r2r_core::controllers::tension_pi::{
    LoopMode, Taper, TaperMode, TensionPi, TensionPiParameters,
};
use r2r_core::controllers::{Block, BlockError, LineInputs};
use r2r_core::machine::ControlMode;
use r2r_core::model::InputValues;
use r2r_core::simulation::Simulation;
use r2r_core::Machine;

fn wide_pi(kp: f64, ki: f64) -> Pi {
    Pi {
        kp,
        ki,
        tt: 1.0,
        u_min: -1e9,
        u_max: 1e9,
    }
}

/// Largest deviation of the sampled PI loop around `dy/dt = (K*u - y)/tau`
/// (held `u`, so the plant is stepped exactly) from the continuous
/// closed-loop response `1 - exp(-t/tau_cl)`, with `Ti = tau` cancelling
/// the plant pole.
fn first_order_step_error(h: f64) -> f64 {
    let (k, tau, tau_cl) = (2.0, 0.05, 0.01);
    let pi = wide_pi(tau / (k * tau_cl), 1.0 / (k * tau_cl));
    let (mut y, mut integral, mut worst) = (0.0_f64, 0.0, 0.0_f64);
    let steps = (0.1 / h).round() as usize;
    for n in 0..steps {
        let e = 1.0 - y;
        let u = pi.command(0.0, 1.0, e, integral).u;
        integral = pi.advance(0.0, 1.0, e, integral, h);
        y = k * u + (y - k * u) * (-h / tau).exp();
        let t = (n + 1) as f64 * h;
        worst = worst.max((y - (1.0 - (-t / tau_cl).exp())).abs());
    }
    worst
}

#[test]
fn pi_step_response_of_a_first_order_plant_converges_to_theory_at_first_order() {
    let errs: Vec<f64> = [1e-3, 5e-4, 2.5e-4]
        .iter()
        .map(|&h| first_order_step_error(h))
        .collect();
    eprintln!("PI step response, max error at h = 1, 0.5, 0.25 ms: {errs:?}");
    // Measured: 0.0158, 0.0078, 0.0038: the sample-and-hold delays a loop
    // of tau_cl = 10 ms by about h/2, so the error halves with h.
    assert!(errs[0] < 0.02, "{errs:?}");
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (order - 1.0).abs() < 0.1,
            "observed order {order}, errors {errs:?}"
        );
    }
}

/// First time the sampled PI around the integrator `dy/dt = u` (limit
/// `u_max = 1`) leaves its limit after a set-point step of `e0`.
fn desaturation_time(tt: f64, h: f64) -> f64 {
    let (kp, ki, e0) = (2.0, 1.0, 10.0);
    let pi = Pi {
        kp,
        ki,
        tt,
        u_min: -1.0,
        u_max: 1.0,
    };
    let (mut y, mut integral) = (0.0, 0.0);
    let mut t = 0.0;
    for n in 0..100_000 {
        t = n as f64 * h;
        let e = e0 - y;
        let cmd = pi.command(0.0, 1.0, e, integral);
        if !cmd.limited() {
            return t;
        }
        integral = pi.advance(0.0, 1.0, e, integral, h);
        y += cmd.u * h;
    }
    t
}

/// When theory says the PI of [`desaturation_time`] leaves its limit.
/// Saturated at `u_max = 1` the error falls as `e0 - t`, and
/// `dI/dt = Ki*e + (u_max - Kp*e - I)/Tt` is linear with the solution
/// `I = alpha + beta*t + (I0 - alpha)*exp(-t/Tt)`,
/// `alpha = u_max + (Ki*Tt - Kp)*(e0 + Tt)`, `beta = -(Ki*Tt - Kp)`; so the
/// excess of the unlimited command is
/// `Ki*Tt*e + (Ki*Tt - Kp)*Tt - alpha*exp(-t/Tt)` (I0 = 0), whose first zero
/// is found by bisection.
fn desaturation_theory(tt: f64) -> f64 {
    let (kp, ki, e0, u_max) = (2.0, 1.0, 10.0, 1.0);
    let alpha = u_max + (ki * tt - kp) * (e0 + tt);
    let excess = |t: f64| ki * tt * (e0 - t) + (ki * tt - kp) * tt - alpha * (-t / tt).exp();
    // First sign change on a fine scan, then bisection.
    let mut lo = 0.0;
    while excess(lo + 1e-3) > 0.0 {
        lo += 1e-3;
    }
    let mut hi = lo + 1e-3;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

#[test]
fn back_calculation_leaves_the_limit_when_theory_says() {
    // Without the transient, the limit is left at t_d = e0/u_max + Tt - Kp/Ki:
    // with Tt = Kp/Ki exactly when the error crosses zero.
    let (kp, ki, e0, h) = (2.0, 1.0, 10.0, 1e-3);
    for tt in [0.5, 1.0, 2.0, 4.0] {
        let theory = desaturation_theory(tt);
        let t_d = desaturation_time(tt, h);
        eprintln!("Tt {tt}: leaves the limit at {t_d} s, theory {theory} s");
        // Measured: within one sample of the theory (the error is held
        // over each sample).
        assert!(
            (t_d - theory).abs() <= 2.0 * h,
            "Tt {tt}: {t_d} vs {theory}"
        );
    }
    // (Tt = 1: the transient, 10*exp(-9), still shifts it by 1.2 ms.)
    assert!((desaturation_theory(1.0) - (e0 + 1.0 - kp / ki)).abs() < 2e-3);
    // Without anti-windup (Tt very long) the integrator winds up to
    // Ki*(e0*t - t^2/2): the limit is left when Kp*(e0 - t) + that = 1,
    // the root of the quadratic below, 18.1 s instead of 10 s.
    let a = 0.5 * ki;
    let b = kp - ki * e0;
    let c = 1.0 - kp * e0;
    let windup = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let t_d = desaturation_time(1e9, h);
    assert!((t_d - windup).abs() <= 2.0 * h, "{t_d} vs {windup}");
    assert!(t_d > desaturation_time(kp / ki, h) + 7.0);
}

fn drive(t_i: f64, tau_max: f64, rate_max: f64) -> Drive {
    Drive::new(DriveParameters {
        T_i: t_i,
        tau_max,
        rate_max,
        tau_start: 0.0,
    })
    .expect("valid drive")
}

#[test]
fn drive_lag_is_exact_for_any_step() {
    let t_i = 2e-3;
    for h in [2e-4, 1e-3, 1e-2] {
        let mut d = drive(t_i, 10.0, 1e9);
        d.set_inputs(&DriveInputs { tau_ref: 1.0 }).unwrap();
        let mut worst = 0.0_f64;
        for n in 1..=20 {
            d.step(d.time(), h).unwrap();
            let exact = 1.0 - (-(n as f64) * h / t_i).exp();
            worst = worst.max((d.outputs().tau - exact).abs());
        }
        // Measured: 1e-16 (exact but for round-off), whatever h/T_i.
        assert!(worst < 1e-13, "h {h}: {worst}");
    }
}

/// `dtau/dt = clamp((c - tau)/T, -r, r)` by classical RK4 with a step far
/// below T: an independent reference for the closed form.
fn rk4_reference(tau0: f64, c: f64, t_i: f64, r: f64, t_end: f64) -> f64 {
    let f = |x: f64| ((c - x) / t_i).clamp(-r, r);
    let n = 200_000;
    let dt = t_end / n as f64;
    let mut x = tau0;
    for _ in 0..n {
        let k1 = f(x);
        let k2 = f(x + 0.5 * dt * k1);
        let k3 = f(x + 0.5 * dt * k2);
        let k4 = f(x + dt * k3);
        x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    x
}

#[test]
fn drive_rate_limit_gives_the_slope_then_the_lag() {
    let (t_i, r) = (1e-3, 100.0);
    let mut d = drive(t_i, 10.0, r);
    d.set_inputs(&DriveInputs { tau_ref: -5.0 }).unwrap();
    let h = 1e-3;
    let mut prev = d.outputs().tau;
    // Ramp until the distance is r*T_i = 0.1 N.m: (5 - 0.1)/100 = 49 ms.
    for _ in 0..40 {
        assert!(d.outputs().rate_limited);
        d.step(d.time(), h).unwrap();
        let slope = (d.outputs().tau - prev) / h;
        assert!((slope + r).abs() < 1e-9, "slope {slope}");
        prev = d.outputs().tau;
    }
    for t_end in [0.0485, 0.049, 0.05, 0.06] {
        let exact = lag_with_rate_limit(0.0, -5.0, t_i, r, t_end);
        let reference = rk4_reference(0.0, -5.0, t_i, r, t_end);
        // Measured: 1e-10 (the RK4 step straddles the knee).
        assert!(
            (exact - reference).abs() < 1e-8,
            "{t_end}: {exact} vs {reference}"
        );
    }
}

#[test]
fn drive_torque_limit_holds_and_warns_once_per_episode() {
    let mut d = drive(1e-3, 2.0, 1e4);
    d.set_inputs(&DriveInputs { tau_ref: 7.5 }).unwrap();
    let notices = d.step(0.0, 1e-3).unwrap();
    assert_eq!(notices.len(), 1);
    assert_eq!(notices[0].variable, "tau_ref");
    assert!(
        notices[0].message.contains("tau_max = 2.000"),
        "{}",
        notices[0].message
    );
    for _ in 0..50 {
        assert!(d.step(d.time(), 1e-3).unwrap().is_empty());
    }
    let o = d.outputs();
    assert!(o.torque_limited);
    assert!((o.tau - 2.0).abs() < 1e-12 && o.tau <= 2.0, "{}", o.tau);
    // Leaving the limit and coming back is a new episode.
    d.set_inputs(&DriveInputs { tau_ref: 1.0 }).unwrap();
    assert!(d.step(d.time(), 1e-3).unwrap().is_empty());
    d.set_inputs(&DriveInputs { tau_ref: -9.0 }).unwrap();
    assert_eq!(d.step(d.time(), 1e-3).unwrap().len(), 1);
}

#[test]
fn drive_refuses_bad_parameters_and_inputs_by_name() {
    let bad = DriveParameters {
        T_i: 0.0,
        tau_max: -1.0,
        rate_max: f64::NAN,
        tau_start: 0.0,
    };
    let Err(BlockError::Invalid(errs)) = Drive::new(bad) else {
        panic!("accepted")
    };
    let fields: Vec<&str> = errs.iter().map(|e| e.field.as_str()).collect();
    assert_eq!(fields, ["T_i", "tau_max", "rate_max", "tau_start"]);
    let mut d = drive(1e-3, 1.0, 1.0);
    let e = d.set_inputs(&DriveInputs {
        tau_ref: f64::INFINITY,
    });
    assert!(matches!(e, Err(BlockError::Invalid(ref v)) if v[0].field == "tau_ref"));
    assert!(matches!(d.step(0.5, 1e-3), Err(BlockError::InvalidStep(_))));
    assert!(matches!(d.step(0.0, 0.0), Err(BlockError::InvalidStep(_))));
}

#[test]
fn taper_laws() {
    let (t_ref, r_core, r_max, k) = (30.0, 0.04, 0.2, 0.4);
    let linear = Taper {
        mode: TaperMode::Linear,
        k,
        R_core: r_core,
        R_max: r_max,
    };
    let hyperbolic = Taper {
        mode: TaperMode::Hyperbolic,
        ..linear
    };
    assert_eq!(linear.set_point(t_ref, r_core), t_ref);
    assert!((linear.set_point(t_ref, r_max) - t_ref * (1.0 - k)).abs() < 1e-12);
    // Constant slope -k*T_ref/(R_max - R_core), clamped outside the range.
    let slope = -k * t_ref / (r_max - r_core);
    for r in [0.05, 0.1, 0.15] {
        let d = (linear.set_point(t_ref, r + 1e-4) - linear.set_point(t_ref, r - 1e-4)) / 2e-4;
        assert!((d - slope).abs() < 1e-9 * slope.abs(), "{d} vs {slope}");
    }
    assert_eq!(linear.set_point(t_ref, 0.3), linear.set_point(t_ref, r_max));
    assert_eq!(linear.set_point(t_ref, 0.01), t_ref);
    // Hyperbolic: T_ref at the core, tends to T_ref*(1 - k); with k = 1 the
    // winding torque T*R is constant.
    assert_eq!(hyperbolic.set_point(t_ref, r_core), t_ref);
    assert!((hyperbolic.set_point(t_ref, 1e6) - t_ref * (1.0 - k)).abs() < 1e-4);
    let constant_torque = Taper {
        k: 1.0,
        ..hyperbolic
    };
    for r in [0.04, 0.07, 0.13, 0.2] {
        let torque = constant_torque.set_point(t_ref, r) * r;
        assert!((torque - t_ref * r_core).abs() < 1e-12, "{torque}");
    }
    let none = Taper {
        mode: TaperMode::None,
        ..linear
    };
    assert_eq!(none.set_point(t_ref, 0.1), t_ref);
}

/// The plant's measurements as a line controller's inputs.
fn measurements(sim: &mut Simulation, motors: &[usize], v_ref: f64, rate: f64) -> LineInputs {
    let out = sim.outputs();
    LineInputs::from_outputs(out, motors, v_ref, rate)
}

#[test]
fn speed_law_is_the_plants_own_torque() {
    for preset in ["one_span", "two_span", "uflex"] {
        let mut machine = Machine::preset(preset).unwrap();
        machine.parameters.control_mode = ControlMode::SpeedRegulation;
        machine.parameters.n = 10;
        // Friction and inertia-rate terms active, a perturbed lambda.
        machine.parameters.lambda = 7.3;
        machine.parameters.inertia_rate_term = preset == "two_span";
        machine.rolls[0].b_v = 1e-3;
        let (nr, ns) = (machine.rolls.len(), machine.spans.len());
        let mut sim = Simulation::new(machine.clone(), 0.0, 1e-6).unwrap();
        let mut law = SpeedLaw::new(machine, 0.0).unwrap();
        let motors = law.motors().to_vec();
        let mut value = InputValues::zeros(nr, ns);
        let mut rate = InputValues::zeros(nr, ns);
        let mut worst = 0.0_f64;
        for n in 0..200 {
            let t = n as f64 * 1e-3;
            value.v_ref = 0.5 * t;
            rate.v_ref = 0.5;
            sim.set_inputs(value.clone(), rate.clone())
                .expect("inputs of this machine");
            let inputs = measurements(&mut sim, &motors, value.v_ref, rate.v_ref);
            law.set_inputs(&inputs).unwrap();
            let tau = law.outputs().tau;
            let out = sim.outputs();
            for (m, &k) in motors.iter().enumerate() {
                let plant = out.rolls[k].tau_motor;
                worst = worst.max((tau[m] - plant).abs() / plant.abs().max(1e-3));
            }
            sim.do_step(1e-3).unwrap();
            law.step(t, 1e-3).unwrap();
        }
        // Measured: 0 (the same function on the same numbers).
        assert!(worst < 1e-12, "{preset}: {worst}");
    }
}

fn uflex() -> Machine {
    Machine::preset("uflex").unwrap()
}

#[test]
fn tension_loops_push_the_right_way() {
    let machine = uflex();
    let mut params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    assert_eq!(params.rolls[0].mode, LoopMode::Speed);
    assert_eq!(params.rolls[1].mode, LoopMode::Tension);
    assert_eq!(params.rolls[1].span, 3);
    let mut pi = TensionPi::new(machine.clone(), params.clone(), 0.0).unwrap();
    let mut inputs = pi.snapshot().inputs;
    // At rest at the set-points: the holding torques -R0*T and +R0*T.
    let o = pi.outputs();
    assert!((o.tau[0] + 0.15 * 30.0).abs() < 1e-12, "{:?}", o.tau);
    assert!((o.tau[1] - 0.04 * 30.0).abs() < 1e-12, "{:?}", o.tau);
    // Too little tension in span 4: the rewinder pulls harder.
    inputs.T[3] = 25.0;
    pi.set_inputs(&inputs).unwrap();
    let low = pi.outputs().tau[1];
    assert!(low > 0.04 * 30.0, "{low}");
    // The unwinder holding span 1 (rewinder the master): it brakes harder.
    params.rolls[0].mode = LoopMode::Tension;
    params.rolls[0].Tt = params.rolls[0].Kp_T / params.rolls[0].Ki_T;
    params.rolls[1].mode = LoopMode::Speed;
    let mut pi = TensionPi::new(machine, params, 0.0).unwrap();
    inputs.T[0] = 25.0;
    pi.set_inputs(&inputs).unwrap();
    assert!(pi.outputs().tau[0] < -0.15 * 30.0);
}

#[test]
fn tension_pi_refuses_bad_parameters_by_name() {
    let machine = uflex();
    let mut params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    params.rolls[0].mode = LoopMode::Tension;
    params.rolls[1].span = 1;
    params.rolls[1].tau_max = -20.0;
    params.T_ref[2] = -1.0;
    params.taper.k = 1.5;
    params.taper.R_max = 0.01;
    let Err(BlockError::Invalid(errs)) = TensionPi::new(machine, params, 0.0) else {
        panic!("accepted")
    };
    let fields: Vec<&str> = errs.iter().map(|e| e.field.as_str()).collect();
    for f in [
        "span[3].T_ref",
        "rewinder.tau_max",
        "rewinder.span",
        "mode",
        "taper.k",
        "taper.R_max",
    ] {
        assert!(fields.contains(&f), "{f} not in {errs:?}");
    }
}

#[test]
fn tension_pi_warns_when_a_torque_limit_is_too_low() {
    let machine = uflex();
    let mut params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    // The rewinder needs 0.04 m * 30 N = 1.2 N.m to hold its span.
    params.rolls[1].tau_max = 0.5;
    let mut pi = TensionPi::new(machine, params, 0.0).unwrap();
    let notices = pi.step(0.0, 1e-3).unwrap();
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].variable, "rewinder.tau_max");
    assert!(
        notices[0].message.contains("span[4]"),
        "{}",
        notices[0].message
    );
    assert!(pi.outputs().limited[1]);
    assert_eq!(pi.outputs().tau[1], 0.5);
    assert!(pi.step(1e-3, 1e-3).unwrap().is_empty());
}

#[test]
fn snapshots_resume_exactly() {
    let machine = uflex();
    let params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    let mut pi = TensionPi::new(machine, params, 0.0).unwrap();
    let mut inputs = pi.snapshot().inputs;
    inputs.T[3] = 27.0;
    inputs.v_ref = 0.2;
    pi.set_inputs(&inputs).unwrap();
    let mut d = drive(1e-3, 5.0, 500.0);
    for n in 0..10 {
        pi.step(n as f64 * 1e-3, 1e-3).unwrap();
        d.set_inputs(&DriveInputs {
            tau_ref: pi.outputs().tau[1],
        })
        .unwrap();
        d.step(n as f64 * 1e-3, 1e-3).unwrap();
    }
    let (sp, sd) = (pi.snapshot(), d.snapshot());
    let run = |pi: &mut TensionPi, d: &mut Drive| {
        for _ in 0..10 {
            pi.step(pi.time(), 1e-3).unwrap();
            d.step(d.time(), 1e-3).unwrap();
        }
        (pi.outputs(), d.outputs())
    };
    let first = run(&mut pi, &mut d);
    pi.restore(&sp);
    d.restore(&sd);
    assert_eq!(run(&mut pi, &mut d), first);
}

#[test]
fn controllers_refuse_bad_measurements_by_name() {
    let machine = uflex();
    let mut law = SpeedLaw::new(machine.clone(), 0.0).unwrap();
    let mut inputs = law.snapshot().inputs;
    let before = law.outputs();
    inputs.rolls[1].R = 0.0;
    inputs.T[1] = f64::NAN;
    inputs.v_ref_rate = f64::INFINITY;
    let Err(BlockError::Invalid(errs)) = law.set_inputs(&inputs) else {
        panic!("accepted")
    };
    let fields: Vec<&str> = errs.iter().map(|e| e.field.as_str()).collect();
    assert_eq!(fields, ["v_ref_rate", "rewinder.R", "span[2].T"]);
    // Nothing of the refused call applied.
    assert_eq!(law.outputs(), before);
    let params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    let mut pi = TensionPi::new(machine, params, 0.0).unwrap();
    inputs.rolls.pop();
    let Err(BlockError::Invalid(errs)) = pi.set_inputs(&inputs) else {
        panic!("accepted")
    };
    assert!(errs.iter().any(|e| e.field == "rolls"), "{errs:?}");
}

#[test]
fn integer_modes_map_both_ways_and_name_bad_values() {
    for m in LoopMode::ALL {
        assert_eq!(LoopMode::from_integer("x", m.to_integer()), Ok(m));
    }
    for m in [TaperMode::None, TaperMode::Linear, TaperMode::Hyperbolic] {
        assert_eq!(TaperMode::from_integer(m.to_integer()), Ok(m));
    }
    assert_eq!(
        LoopMode::from_integer("rewinder.mode", 3)
            .unwrap_err()
            .field,
        "rewinder.mode"
    );
    assert_eq!(TaperMode::from_integer(-1).unwrap_err().field, "taper.mode");
}

/// The inertia compensation's acceleration filter against its closed form:
/// a step of `v_ref_rate` to `u` at t = 0 gives `a(t) = u*(1 - exp(-t/T_acc))`
/// at every communication point, for any step (the lag is solved exactly),
/// seen in the rewinder's torque `R*T + J*a/R` (line at rest at the
/// set-points, so the PI terms stay 0).
#[test]
fn the_acceleration_filter_is_the_exact_first_order_lag() {
    let machine = uflex();
    let params = TensionPiParameters::for_machine(&machine).expect("default tuning");
    assert!(params.T_acc > 0.0, "the default filters");
    let (u, t_acc) = (0.5, params.T_acc);
    for h in [1e-3, 3.7e-3, 0.05] {
        let mut pi = TensionPi::new(machine.clone(), params.clone(), 0.0).unwrap();
        let mut inputs = pi.snapshot().inputs;
        assert_eq!(inputs.rolls[1].omega, 0.0, "at rest: no winding term");
        let (r, j) = (inputs.rolls[1].R, inputs.rolls[1].J);
        let hold = r * params.T_ref[3];
        inputs.v_ref_rate = u;
        pi.set_inputs(&inputs).unwrap();
        let mut worst: f64 = 0.0;
        for n in 0..40 {
            let t = n as f64 * h;
            let a = (pi.outputs().tau[1] - hold) * r / j;
            let theory = -u * (-t / t_acc).exp_m1();
            worst = worst.max((a - theory).abs());
            pi.step(t, h).unwrap();
        }
        // Measured 1e-16 (round-off).
        assert!(worst < 1e-12, "h = {h}: {worst}");
    }
    // T_acc = 0: the rate acts at once; settled at the start, also.
    let mut off = params.clone();
    off.T_acc = 0.0;
    for (p, settle) in [(off, false), (params.clone(), true)] {
        let mut pi = TensionPi::new(machine.clone(), p, 0.0).unwrap();
        let mut inputs = pi.snapshot().inputs;
        let (r, j) = (inputs.rolls[1].R, inputs.rolls[1].J);
        inputs.v_ref_rate = u;
        pi.set_inputs(&inputs).unwrap();
        if settle {
            pi.settle_acceleration_filter();
        }
        let a = (pi.outputs().tau[1] - r * params.T_ref[3]) * r / j;
        assert!((a - u).abs() < 1e-12, "settle {settle}: {a}");
    }
    let mut bad = params;
    bad.T_acc = -1e-3;
    let Err(BlockError::Invalid(errs)) = TensionPi::new(machine, bad, 0.0) else {
        panic!("accepted")
    };
    assert!(errs.iter().any(|e| e.field == "T_acc"), "{errs:?}");
}

//! The external speed law against the built-in `control_mode = 1`, through
//! the core (no FMI), with the torque held over the communication step or
//! extrapolated with its exact time derivative (docs/coupling.md, "External
//! speed law vs built-in"). At each communication point the master gives
//! the law the plant's outputs, sets the law's torque on the plant, asks the
//! plant for its outputs' time derivatives (`Simulation::output_rates`, the
//! state rate through the outputs, exact), gives the law those as its
//! inputs' rates, and sets the law's torque rate (`SpeedLaw::output_rates`,
//! the chain rule through MODEL.md §5) as the plant's input derivative: the
//! FMI 2.0 loop of output and input derivatives.
//!
//! Run with `-- --nocapture` to see the measured numbers.

use r2r_core::controllers::speed_law::SpeedLaw;
use r2r_core::controllers::{Block, LineInputs, RollMeasurement};
use r2r_core::model::{InputValues, Outputs};
use r2r_core::simulation::{EndReason, Simulation, StepOutcome};
use r2r_core::Machine;

use crate::speed_loop;
use speed_loop::{builtin_run, max_difference, tensions, v_ref, Tensions};

const T_END: f64 = 3.0;
/// Tensions are compared every 10 ms (a point of every step tried).
const SAMPLE: f64 = 0.01;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Torque {
    /// Held over the step (zero-order hold).
    Held,
    /// `tau + dtau/dt*(t - t_k)` with the exact rate.
    Extrapolated,
    /// Extrapolated with the rate of the law without its friction
    /// compensation (the friction term held).
    ExtrapolatedFrictionHeld,
}

/// The external law at communication step `h`.
fn external_run(m: &Machine, h: f64, torque: Torque) -> Tensions {
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).unwrap();
    let mut law = SpeedLaw::new(m.clone(), 0.0).unwrap();
    let mut frictionless = m.clone();
    for r in frictionless.rolls.iter_mut() {
        r.C = 0.0;
        r.b_v = 0.0;
    }
    let mut law_nf = SpeedLaw::new(frictionless, 0.0).unwrap();
    let motors = law.motors().to_vec();
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let every = (SAMPLE / h).round() as usize;
    let steps = (T_END / h).round() as usize;
    let mut rec = Vec::new();
    for n in 0..=steps {
        let t = n as f64 * h;
        let (v, dv) = v_ref(t);
        let out = sim.outputs().clone();
        law.set_inputs(&LineInputs::from_outputs(&out, &motors, v, dv))
            .unwrap();
        if n % every == 0 {
            rec.push(tensions(&mut sim));
        }
        if n == steps {
            break;
        }
        let tau = law.outputs().tau;
        let mut value = InputValues::zeros(nr, ns);
        for (&k, &x) in motors.iter().zip(&tau) {
            value.tau[k] = x;
        }
        value.v_ref = v;
        let mut rate = InputValues::zeros(nr, ns);
        sim.set_inputs(value.clone(), rate.clone()).unwrap();
        if torque != Torque::Held {
            // The plant's rates at t_k depend on the torque at t_k (the
            // roll equation), not on its rate: no loop to solve.
            let d_out = sim.output_rates();
            // The reference is linear within a step: d2v/dt2 = 0.
            let rates = LineInputs::from_outputs(&d_out, &motors, dv, 0.0);
            let dtau = if torque == Torque::Extrapolated {
                law.output_rates(&rates).unwrap()
            } else {
                law_nf
                    .set_inputs(&LineInputs::from_outputs(&out, &motors, v, dv))
                    .unwrap();
                law_nf.output_rates(&rates).unwrap()
            };
            for (&k, &x) in motors.iter().zip(&dtau) {
                rate.tau[k] = x;
            }
            sim.set_inputs(value, rate).unwrap();
        }
        match sim.do_step(h).unwrap() {
            StepOutcome::Ok | StepOutcome::Warning(_) => {}
            // A diverged loop can wind a winder to its core (uflex without
            // friction at h = 2 ms, since the CS run locates its slack
            // switches: the rewinder at 2.65 s): no convergence, the
            // largest difference.
            StepOutcome::Discard(EndReason::WinderAtCore { roll }) => {
                eprintln!("h = {h}: roll {roll} at its core at t = {}", sim.time());
                let ended = vec![f64::INFINITY; ns];
                rec.resize(steps / every + 1, ended);
                return rec;
            }
            StepOutcome::Discard(why) => panic!("plant stopped at t = {t}: {why:?}"),
        }
        law.step(t, h).unwrap();
        law_nf.step(t, h).unwrap();
    }
    rec
}

const STEPS: [f64; 5] = [1e-2, 5e-3, 2e-3, 1e-3, 5e-4];

/// max |T_ext - T_builtin|/T_init over 3 s at each of [`STEPS`], printed
/// with the observed orders.
fn convergence(label: &str, m: &Machine, torque: Torque) -> Vec<f64> {
    let reference = builtin_run(m, T_END, SAMPLE);
    let scale = m.parameters.T_init;
    let diffs: Vec<f64> = STEPS
        .iter()
        .map(|&h| max_difference(&external_run(m, h, torque), &reference) / scale)
        .collect();
    let orders: Vec<String> = diffs
        .windows(2)
        .zip(STEPS.windows(2))
        .map(|(d, h)| format!("{:.2}", (d[0] / d[1]).ln() / (h[0] / h[1]).ln()))
        .collect();
    let shown: Vec<String> = diffs.iter().map(|x| format!("{x:.3e}")).collect();
    eprintln!("{label} {torque:?}: h = {STEPS:?}: {shown:?}; orders {orders:?}");
    diffs
}

fn without_friction(mut m: Machine) -> Machine {
    for r in m.rolls.iter_mut() {
        r.C = 0.0;
        r.b_v = 0.0;
    }
    m
}

/// The exact torque rate does not make the external law converge on
/// one_span in 10..1 ms. Measured max |T_ext - T_builtin|/T_init over 3 s
/// at h = 10, 5, 2, 1, 0.5 ms:
/// - held: 4.86e-2, 4.80e-2, 5.06e-2, 4.92e-2, 4.77e-2 (orders ~0);
/// - extrapolated: 12.5, 6.19, 12.6, 1.54, 0.294: far worse than held. The
///   line starts at rest, where the regularised Coulomb sign
///   `omega/sqrt(omega^2 + eps^2)` (eps = 1e-3 rad/s) has the slope 1/eps:
///   its exact rate, extrapolated over a step in which omega grows by
///   `h*dv/dt/R` = 12.5e-3 rad/s at 1 ms, asks ~12 times the friction
///   torque; the speed error it leaves turns into web length that speed
///   regulation never gives back;
/// - extrapolated with the friction term held (its rate left out): 1.00,
///   0.410, 0.512, 0.229, 0.105: still worse than held;
/// - without friction (C = b_v = 0 in plant and law), extrapolated: 0.121,
///   0.0908, 0.0746, 2.63e-4, 8.38e-5 (held 4.78e-2 .. 4.54e-2): below 1e-3
///   at 1 ms, order 1.65 from 1 to 0.5 ms, but nothing at 2 ms and above:
///   the extrapolated loop is stable only when h resolves the span's axial
///   mode; at 0.2, 0.1, 0.05 ms (with friction) 3.0e-2, 5.3e-3, 1.3e-3,
///   orders 2.5, 2.1: the rates are right, the extrapolation over coarse
///   steps is what fails.
#[test]
fn exact_torque_rates_do_not_make_the_speed_law_converge_on_one_span() {
    let m = Machine::preset("one_span").unwrap();
    let held = convergence("one_span", &m, Torque::Held);
    let extrapolated = convergence("one_span", &m, Torque::Extrapolated);
    let friction_held = convergence("one_span", &m, Torque::ExtrapolatedFrictionHeld);
    let frictionless = convergence(
        "one_span, C = b_v = 0",
        &without_friction(m),
        Torque::Extrapolated,
    );
    for d in &held {
        assert!((0.04..0.06).contains(d), "{held:?}");
    }
    // Extrapolating with the exact rate is worse than holding at every step.
    for (e, h) in extrapolated.iter().zip(&held) {
        assert!(e > &(4.0 * h), "{extrapolated:?}");
    }
    assert!(extrapolated[3] > 1.0, "{extrapolated:?}");
    for (e, h) in friction_held.iter().zip(&held) {
        assert!(e > &(1.5 * h), "{friction_held:?}");
    }
    // Without friction: no better than held down to 2 ms, then below 1e-3.
    for d in &frictionless[..3] {
        assert!(*d > 0.05, "{frictionless:?}");
    }
    assert!(frictionless[3] < 5e-4, "{frictionless:?}");
    assert!(frictionless[4] < 0.5 * frictionless[3], "{frictionless:?}");
}

/// uflex: the idlers' spans ring at 143 Hz (docs/coupling.md), and the
/// extrapolated law amplifies the ringing. Measured max |T_ext -
/// T_builtin|/T_init at h = 10, 5, 2, 1, 0.5 ms: extrapolated 2.78e4,
/// 2.06e3, 4.65e3, 2.17, 0.455 (the web goes slack and the winders spin
/// away at 2 ms and above); without friction 6.16e3, 129, inf (the
/// rewinder at its core at 2.65 s; 25.0 before the CS run located its
/// slack switches), 1.00, 0.103; held 9.34e-2, 8.83e-2, 8.11e-2, 8.36e-2, 7.41e-2.
#[test]
fn exact_torque_rates_do_not_make_the_speed_law_converge_on_uflex() {
    let m = Machine::preset("uflex").unwrap();
    let extrapolated = convergence("uflex", &m, Torque::Extrapolated);
    let frictionless = convergence(
        "uflex, C = b_v = 0",
        &without_friction(m),
        Torque::Extrapolated,
    );
    for d in extrapolated.iter().chain(&frictionless) {
        assert!(*d > 0.05, "{extrapolated:?} {frictionless:?}");
    }
    assert!(
        extrapolated[3] > 1.0 && frictionless[3] > 0.5,
        "{extrapolated:?} {frictionless:?}"
    );
}

/// uflex in motion: the benchmark's disturbance on span 1 (the strings
/// move), 0.3 s of the held external law, then a torque ramp of its own.
fn moving_uflex() -> (Simulation, SpeedLaw) {
    let mut m = Machine::preset("uflex").unwrap();
    m.spans[0].b0 = 0.1;
    m.parameters.rtol = 1e-10;
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-10).unwrap();
    let mut law = SpeedLaw::new(m.clone(), 0.0).unwrap();
    let motors = law.motors().to_vec();
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let h = 1e-3;
    for n in 0..300 {
        let t = n as f64 * h;
        let (v, dv) = v_ref(t);
        let out = sim.outputs().clone();
        law.set_inputs(&LineInputs::from_outputs(&out, &motors, v, dv))
            .unwrap();
        let mut value = InputValues::zeros(nr, ns);
        for (&k, &x) in motors.iter().zip(&law.outputs().tau) {
            value.tau[k] = x;
        }
        value.v_ref = v;
        sim.set_inputs(value, InputValues::zeros(nr, ns)).unwrap();
        sim.do_step(h).unwrap();
        law.step(t, h).unwrap();
    }
    (sim, law)
}

/// `Simulation::output_rates` against a finite difference of the outputs
/// over two short steps, `(-3 y(t) + 4 y(t + d) - y(t + 2 d))/(2 d)`, with
/// the inputs moving (torque and disturbance rates) as the importer's input
/// derivatives make them. Measured worst |rate - difference| /
/// (|rate| + 1e-3 * scale of the output): 1.6e-3, span[3].T, the
/// difference's own truncation error (see below).
#[test]
fn plant_output_rates_match_a_finite_difference() {
    let (mut sim, _) = moving_uflex();
    let m = sim.model().machine().clone();
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let mut value = InputValues::zeros(nr, ns);
    let mut rate = InputValues::zeros(nr, ns);
    value.tau[0] = -4.0;
    value.tau[nr - 1] = 1.3;
    rate.tau[0] = -30.0;
    rate.tau[nr - 1] = 20.0;
    value.v_ref = 0.15;
    rate.v_ref = 0.5;
    rate.disturbance[0] = 1e-3;
    sim.set_inputs(value, rate).unwrap();
    let model = sim.model().clone();
    let names = model.output_names();
    let flat = |o: &Outputs| {
        let mut f = vec![0.0; model.output_len()];
        r2r_core::model::Model::flatten_outputs(o, &mut f);
        f
    };
    let rates = flat(&sim.output_rates());
    // The idlers' spans ring (their tension's curvature is large): the
    // difference of span[3].T reaches the rate -0.1171 N/s only below 1 us
    // (-0.397, -0.141, -0.1196, -0.11733 at d = 10, 3, 1, 0.3 us).
    let d = 3e-7;
    let y0 = flat(sim.outputs());
    sim.do_step(d).unwrap();
    let y1 = flat(sim.outputs());
    sim.do_step(d).unwrap();
    let y2 = flat(sim.outputs());
    let mut worst = (0.0, String::new());
    for (i, name) in names.iter().enumerate() {
        let fd = (-3.0 * y0[i] + 4.0 * y1[i] - y2[i]) / (2.0 * d);
        // An output's own scale: its size, or its rate over 1 ms.
        let scale = y0[i].abs().max(1e-3 * rates[i].abs()).max(1e-12);
        let err = (rates[i] - fd).abs() / (rates[i].abs() + 1e-3 * scale);
        if err > worst.0 {
            worst = (err, format!("{name}: rate {} difference {fd}", rates[i]));
        }
    }
    eprintln!("worst output rate against the difference: {worst:?}");
    assert!(worst.0 < 5e-3, "{worst:?}");
}

/// `SpeedLaw::output_rates` against a central difference of its torques
/// with the inputs moved along the rates (every input moving). Measured
/// worst relative difference: 1.1e-9.
#[test]
fn speed_law_output_rates_match_a_finite_difference() {
    let (_, mut law) = moving_uflex();
    let u = {
        let mut s = law.snapshot();
        s.inputs.v_ref_rate = 0.5;
        s.inputs
    };
    let du = LineInputs {
        v_ref: 0.5,
        v_ref_rate: -3.0,
        rolls: u
            .rolls
            .iter()
            .enumerate()
            .map(|(m, r)| RollMeasurement {
                omega: 10.0 + m as f64,
                R: -1e-4 * (m as f64 + 1.0),
                J: 2e-3 * r.J,
            })
            .collect(),
        T: (0..u.T.len()).map(|i| 100.0 - 30.0 * i as f64).collect(),
        ..u.clone()
    };
    law.set_inputs(&u).unwrap();
    let rates = law.output_rates(&du).unwrap();
    let d = 1e-6;
    let moved = |s: f64| {
        let mut x = u.clone();
        x.v_ref += s * du.v_ref;
        x.v_ref_rate += s * du.v_ref_rate;
        for (r, dr) in x.rolls.iter_mut().zip(&du.rolls) {
            r.omega += s * dr.omega;
            r.R += s * dr.R;
            r.J += s * dr.J;
        }
        for (t, dt) in x.T.iter_mut().zip(&du.T) {
            *t += s * dt;
        }
        x
    };
    law.set_inputs(&moved(d)).unwrap();
    let up = law.outputs().tau;
    law.set_inputs(&moved(-d)).unwrap();
    let down = law.outputs().tau;
    let mut worst: f64 = 0.0;
    for ((r, a), b) in rates.iter().zip(&up).zip(&down) {
        let fd = (a - b) / (2.0 * d);
        worst = worst.max((r - fd).abs() / r.abs());
        assert!(r.abs() > 0.1, "{rates:?}");
    }
    eprintln!("speed law rates {rates:?}, worst relative difference {worst:e}");
    assert!(worst < 1e-6, "{rates:?} {worst}");
    // A non-finite rate is refused by name.
    let mut bad = du.clone();
    bad.T[0] = f64::NAN;
    let err = law.output_rates(&bad).unwrap_err().to_string();
    assert!(err.contains("der(span[1].T)"), "{err}");
}

//! Closed loops through the core (no FMI): the uflex plant
//! (`Simulation`), the controllers of src/controllers/ and, for the tension
//! loops, one drive per motor, coupled at a fixed communication step the
//! way an FMU master couples them (docs/coupling.md): at each communication
//! point the plant's outputs go to the controller, its torque commands to
//! the drives, the drives' shaft torques to the plant, then every block
//! steps over `h` with its inputs held.
//!
//! Run with `-- --nocapture` to see the measured numbers.

use r2r_core::controllers::drive::{Drive, DriveInputs, DriveParameters};
use r2r_core::controllers::speed_law::SpeedLaw;
use r2r_core::controllers::tension_pi::{LoopMode, TaperMode, TensionPi, TensionPiParameters};
use r2r_core::controllers::{Block, LineInputs};
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;

use crate::speed_loop;
use speed_loop::{builtin_run, max_difference, tensions, v_ref, Tensions};

/// The speed reference of the tension-control runs: 0 to 1 m/s in 2 s as
/// an S-curve `0.5*(1 - cos(pi*t/2))`, whose acceleration starts and ends
/// at 0 as a line's jerk-limited ramp does (the benchmark's linear ramp
/// steps the acceleration by 0.5 m/s^2 at its end, which rings the line's
/// axial modes whatever the controller).
fn s_curve(t: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    const T_RAMP: f64 = 2.0;
    if t < T_RAMP {
        (
            0.5 * (1.0 - (PI * t / T_RAMP).cos()),
            0.5 * PI / T_RAMP * (PI * t / T_RAMP).sin(),
        )
    } else {
        (1.0, 0.0)
    }
}

type Profile = fn(f64) -> (f64, f64);

fn measurements(sim: &mut Simulation, motors: &[usize], t: f64, profile: Profile) -> LineInputs {
    let (v, rate) = profile(t);
    let out = sim.outputs();
    LineInputs::from_outputs(out, motors, v, rate)
}

/// Plant step with the torques `tau` (per motor roll) held; `v` is the
/// speed reference (which the plant ignores with `control_mode = 0`).
fn step_plant(sim: &mut Simulation, motors: &[usize], tau: &[f64], v: f64, h: f64) {
    let m = sim.model().machine();
    let mut value = InputValues::zeros(m.rolls.len(), m.spans.len());
    for (&k, &x) in motors.iter().zip(tau) {
        value.tau[k] = x;
    }
    value.v_ref = v;
    let rate = InputValues::zeros(m.rolls.len(), m.spans.len());
    sim.set_inputs(value, rate).expect("inputs of this machine");
    match sim.do_step(h).expect("plant step") {
        StepOutcome::Ok | StepOutcome::Warning(_) => {}
        StepOutcome::Discard(why) => panic!("plant stopped at t = {}: {why:?}", sim.time()),
    }
}

/// The benchmark machine: uflex, n = 50, b0 = 0.1 m/s on span 1.
fn benchmark_machine() -> Machine {
    let mut m = Machine::preset("uflex").expect("preset");
    m.spans[0].b0 = 0.1;
    m
}

/// The external speed law at communication step `h`, torques held.
fn external_run(h: f64, t_end: f64, sample: f64) -> Tensions {
    let m = benchmark_machine();
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).unwrap();
    let mut law = SpeedLaw::new(m, 0.0).unwrap();
    let motors = law.motors().to_vec();
    let every = (sample / h).round() as usize;
    let steps = (t_end / h).round() as usize;
    let mut rec = Vec::new();
    for n in 0..=steps {
        let t = n as f64 * h;
        law.set_inputs(&measurements(&mut sim, &motors, t, v_ref))
            .unwrap();
        if n % every == 0 {
            rec.push(tensions(&mut sim));
        }
        if n == steps {
            break;
        }
        let tau = law.outputs().tau;
        step_plant(&mut sim, &motors, &tau, v_ref(t).0, h);
        law.step(t, h).unwrap();
    }
    rec
}

/// The external speed law against the built-in one. The difference does
/// NOT fall with the communication step in 10..1 ms and is not below 1e-3
/// of the tension at 1 ms: measured max |T_ext - T_builtin|/T_init over 3 s
/// 0.093, 0.088, 0.081, 0.084 at h = 10, 5, 2, 1 ms (observed orders 0.08,
/// 0.09, -0.04). The built-in law cancels the span tensions on the winders
/// continuously (MODEL.md §5: `- R*(T_down - T_up)`); a sampled law cancels
/// the tension of the last communication point, and the 250 Hz ringing the
/// ramp's start excites is not resolved at these steps. Under speed
/// regulation tension has no restoring feedback (§5: it follows the
/// integral of the speed differences), so the web-length difference of
/// that first transient stays: 1.6 N in every span is 0.6 um of web. At
/// 0.1 ms and 20 us over 0.3 s the difference is still 1.4 N and 0.8 N
/// (the same with rtol 1e-9 and without friction, so neither the integrator
/// nor the friction sign); over 0.1 s, 1.07, 0.77, 0.49, 0.28 N at 40, 20,
/// 10, 5 us: the order rises towards 1 only below `2*D/EA = 60 us`, where
/// the hold's added damping `EA*h/(2L)` falls below the web's own `D/L`.
/// docs/coupling.md discusses it.
/// This test holds what is true: the sampled law runs the benchmark stably
/// and within 10 % of the built-in tensions at every step tried.
#[test]
fn external_speed_law_stays_near_the_builtin_one() {
    let (t_end, sample) = (3.0, 0.01);
    let reference = builtin_run(&benchmark_machine(), t_end, sample);
    let t_scale = benchmark_machine().parameters.T_init;
    let steps = [1e-2, 5e-3, 2e-3, 1e-3];
    let diffs: Vec<f64> = steps
        .iter()
        .map(|&h| max_difference(&external_run(h, t_end, sample), &reference) / t_scale)
        .collect();
    let orders: Vec<f64> = diffs
        .windows(2)
        .zip(steps.windows(2))
        .map(|(d, h)| (d[0] / d[1]).ln() / (h[0] / h[1]).ln())
        .collect();
    eprintln!(
        "speed law: max |T_ext - T_builtin|/T_init at h = {steps:?}: {diffs:?}; observed orders {orders:?}"
    );
    for d in &diffs {
        assert!(*d < 0.1, "{diffs:?}");
    }
}

/// Result of a tension-control run.
struct TensionRun {
    /// Largest |T - T_set|/T_set of each controlled span after 0.5 s.
    worst: Vec<(usize, f64)>,
    /// Set-point of the last span at the start and at the end.
    t_set_last: (f64, f64),
    /// Largest |V - 1 m/s| of any roll's surface speed at the end: the
    /// line must have reached the S-curve's 1 m/s.
    speed_error_end: f64,
    /// Largest |tau_ref - holding torque| of each motor's command over the
    /// run: the controller must have accelerated the line.
    torque_moved: Vec<f64>,
    notices: Vec<String>,
}

fn tension_run(
    params: TensionPiParameters,
    drive: DriveParameters,
    h: f64,
    t_end: f64,
) -> TensionRun {
    let m = Machine::preset("uflex").unwrap();
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).unwrap();
    let controlled: Vec<usize> = params
        .rolls
        .iter()
        .filter(|l| l.mode == LoopMode::Tension)
        .map(|l| l.span)
        .collect();
    let mut pi = TensionPi::new(m.clone(), params, 0.0).unwrap();
    let motors = pi.motors().to_vec();
    // Each drive starts at the torque that holds the line at rest (FMU.md).
    let holds: Vec<f64> = motors
        .iter()
        .map(|&k| match k {
            0 => -m.rolls[0].R0 * m.parameters.T_init,
            _ => m.rolls[k].R0 * m.parameters.T_init,
        })
        .collect();
    let mut drives: Vec<Drive> = holds
        .iter()
        .map(|&hold| {
            Drive::new(DriveParameters {
                tau_start: hold,
                ..drive.clone()
            })
            .unwrap()
        })
        .collect();
    let mut torque_moved = vec![0.0_f64; motors.len()];
    let mut worst: Vec<(usize, f64)> = controlled.iter().map(|&s| (s, 0.0)).collect();
    let mut notices = Vec::new();
    let steps = (t_end / h).round() as usize;
    let mut t_set_last = (0.0, 0.0);
    for n in 0..=steps {
        let t = n as f64 * h;
        pi.set_inputs(&measurements(&mut sim, &motors, t, s_curve))
            .unwrap();
        let out = pi.outputs();
        let tensions = tensions(&mut sim);
        if n == 0 {
            t_set_last.0 = *out.T_set.last().unwrap();
        }
        t_set_last.1 = *out.T_set.last().unwrap();
        if t >= 0.5 {
            for (s, w) in worst.iter_mut() {
                *w = w.max((tensions[*s] - out.T_set[*s]).abs() / out.T_set[*s]);
            }
        }
        for ((w, &cmd), &hold) in torque_moved.iter_mut().zip(&out.tau).zip(&holds) {
            *w = w.max((cmd - hold).abs());
        }
        if n == steps {
            break;
        }
        let mut shaft = Vec::new();
        for (d, &cmd) in drives.iter_mut().zip(&out.tau) {
            d.set_inputs(&DriveInputs { tau_ref: cmd }).unwrap();
            shaft.push(d.outputs().tau);
        }
        step_plant(&mut sim, &motors, &shaft, s_curve(t).0, h);
        notices.extend(pi.step(t, h).unwrap().into_iter().map(|n| n.message));
        for d in drives.iter_mut() {
            notices.extend(d.step(t, h).unwrap().into_iter().map(|n| n.message));
        }
    }
    let speed_error_end = sim
        .outputs()
        .rolls
        .iter()
        .map(|r| (r.V - 1.0).abs())
        .fold(0.0, f64::max);
    TensionRun {
        worst,
        t_set_last,
        speed_error_end,
        torque_moved,
        notices,
    }
}

impl TensionRun {
    /// The loop really ran the line: it reached the S-curve's 1 m/s to
    /// within `speed_error`, and each motor's command left its holding
    /// torque by more than `torque_min` (a controller that outputs the
    /// holding torques keeps the line at rest at T_set = T_init, which
    /// passes the tension bounds).
    fn assert_line_ran(&self, speed_error: f64, torque_min: [f64; 2]) {
        assert!(
            self.speed_error_end < speed_error,
            "end |V - 1| = {} m/s",
            self.speed_error_end
        );
        for (moved, min) in self.torque_moved.iter().zip(torque_min) {
            assert!(*moved > min, "torques moved {:?} N.m", self.torque_moved);
        }
    }
}

#[test]
fn tension_loops_hold_every_controlled_span() {
    let m = Machine::preset("uflex").unwrap();
    let (h, t_end) = (1e-3, 3.0);
    // Default: the unwinder is the master, the rewinder holds span 4.
    let params = TensionPiParameters::for_machine(&m).expect("default tuning");
    let run = tension_run(params.clone(), DriveParameters::default(), h, t_end);
    eprintln!(
        "rewinder on span[4]: worst |T - T_set|/T_set after 0.5 s {:?}; end |V - 1| {:.3e} m/s; torques moved {:?} N.m",
        run.worst, run.speed_error_end, run.torque_moved
    );
    assert!(run.notices.is_empty(), "{:?}", run.notices);
    for (s, w) in &run.worst {
        // Asked: within 2 %. Measured: 4.0e-4 (default T_acc = 10 ms;
        // 4.3e-4 unfiltered).
        assert!(*w < 2e-3, "span[{}]: {w}", s + 1);
    }
    // Measured: end |V - 1| 2.7e-6 m/s; commands moved 4.1 (unwinder),
    // 0.076 (rewinder) N.m from the holding torques.
    run.assert_line_ran(3e-5, [0.4, 7e-3]);
    // The other way round: the rewinder is the master, the unwinder holds span 1.
    let mut swapped = params;
    swapped.rolls[0].mode = LoopMode::Tension;
    swapped.rolls[0].span = 0;
    swapped.rolls[0].Tt = swapped.rolls[0].Kp_T / swapped.rolls[0].Ki_T;
    swapped.rolls[1].mode = LoopMode::Speed;
    swapped.rolls[1].Tt = swapped.rolls[1].Kp_v / swapped.rolls[1].Ki_v;
    let run = tension_run(swapped, DriveParameters::default(), h, t_end);
    eprintln!(
        "unwinder on span[1]: worst |T - T_set|/T_set after 0.5 s {:?}; end |V - 1| {:.3e} m/s; torques moved {:?} N.m",
        run.worst, run.speed_error_end, run.torque_moved
    );
    assert!(run.notices.is_empty(), "{:?}", run.notices);
    for (s, w) in &run.worst {
        // Measured: 6.2e-3 (the heavy unwinder follows the master's speed
        // errors; 4.8e-3 with T_acc = 0).
        assert!(*w < 1e-2, "span[{}]: {w}", s + 1);
    }
    // Measured: end |V - 1| 2.7e-5 m/s; commands moved 3.4, 0.26 N.m.
    run.assert_line_ran(3e-4, [0.3, 0.025]);
}

#[test]
fn tension_loops_track_a_taper() {
    let m = Machine::preset("uflex").unwrap();
    let (h, t_end) = (1e-3, 3.0);
    // Measured: end |V - 1| 1.4e-3 (linear), 1.9e-4 (hyperbolic) m/s;
    // commands moved 4.3, 0.38 and 4.1, 0.068 N.m.
    for (mode, k, r_max, speed_error, torque_min) in [
        (TaperMode::Linear, 0.5, 0.043, 1.4e-2, [0.4, 0.038]),
        (TaperMode::Hyperbolic, 1.0, 0.043, 1.9e-3, [0.4, 6.8e-3]),
    ] {
        let mut params = TensionPiParameters::for_machine(&m).expect("default tuning");
        params.taper.mode = mode;
        params.taper.k = k;
        params.taper.R_max = r_max;
        let run = tension_run(params, DriveParameters::default(), h, t_end);
        eprintln!(
            "{mode:?} taper: T_set {:.2} -> {:.2} N, worst |T - T_set|/T_set after 0.5 s {:?}; end |V - 1| {:.3e} m/s; torques moved {:?} N.m",
            run.t_set_last.0, run.t_set_last.1, run.worst, run.speed_error_end, run.torque_moved
        );
        // The set-point must really move.
        assert!(
            run.t_set_last.1 < 0.97 * run.t_set_last.0,
            "{:?}",
            run.t_set_last
        );
        for (s, w) in &run.worst {
            // Asked: within 2 %. Measured: 5.3e-4 (linear), 4.2e-4 (hyperbolic).
            assert!(*w < 2e-3, "{mode:?}, span[{}]: {w}", s + 1);
        }
        run.assert_line_ran(speed_error, torque_min);
    }
}

#[test]
fn a_torque_limit_too_low_warns_and_does_not_crash() {
    let m = Machine::preset("uflex").unwrap();
    let params = TensionPiParameters::for_machine(&m).expect("default tuning");
    // The rewinder needs 1.2 N.m to hold 30 N on its 0.04 m core.
    let drive = DriveParameters {
        tau_max: 5.0,
        ..DriveParameters::default()
    };
    let mut low = params.clone();
    low.rolls[1].tau_max = 0.8;
    let run = tension_run(low, drive, 1e-3, 0.3);
    assert!(
        run.notices.iter().any(|n| n.contains("rewinder.tau_max")),
        "{:?}",
        run.notices
    );
}

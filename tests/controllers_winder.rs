//! The tension PI's winder functions (src/controllers/winder.rs) in closed
//! loop with the dancer_line plant through the core (no FMI), at a 1 ms
//! communication step, the torques and the dancer's loading force held
//! over each step as an FMU master holds them: dancer-position control,
//! the diameter estimate through a whole unwind, web-break detection and
//! the stop. Each test also runs a controller with the function turned off
//! by its parameter and shows that it fails the same bounds. The FMU
//! versions are tests/python/test_winder.py.
//!
//! Run with `-- --nocapture` to see the measured numbers.

use r2r_core::controllers::tension_pi::{LoopMode, TensionPi, TensionPiParameters};
use r2r_core::controllers::{Block, LineInputs};
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;

const DANCER_LINE: &str = include_str!("../modelDescription/dancer_line.toml");
const H: f64 = 1e-3;

/// dancer_line with the rewinder's core at 0.03 m under its 0.04 m radius
/// (crates/core/tests/core/line_events.rs: the preset's empty rewinder
/// cannot pay web out), n = 8, the dancer at `q_init`, the unwinder at
/// radius `r_unwind` and `sigma_break` if given.
fn dancer_line(q_init: f64, r_unwind: f64, sigma_break: Option<f64>) -> Machine {
    let at = DANCER_LINE.rfind("Rc = 0.04").expect("the rewinder's core");
    let mut text = format!("{}Rc = 0.03{}", &DANCER_LINE[..at], &DANCER_LINE[at + 9..]);
    text = text.replacen("n = 50", "n = 8", 1);
    text = text.replacen("q_init = 0.0", &format!("q_init = {q_init:e}"), 1);
    text = text.replacen("R0 = 0.15", &format!("R0 = {r_unwind:e}"), 1);
    if let Some(s) = sigma_break {
        text = text.replacen("sigma_break = 400e6", &format!("sigma_break = {s:e}"), 1);
    }
    Machine::from_toml(&text).expect("machine")
}

/// 0 to `v` in `t_ramp` as an S-curve (acceleration 0 at both ends).
fn s_curve(t: f64, v: f64, t_ramp: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    if t < t_ramp {
        (
            0.5 * v * (1.0 - (PI * t / t_ramp).cos()),
            0.5 * v * PI / t_ramp * (PI * t / t_ramp).sin(),
        )
    } else {
        (v, 0.0)
    }
}

/// The rewinder in dancer-position control (mode 2), the unwinder the
/// speed master: the dancer sets every span's tension.
fn dancer_control(m: &Machine) -> TensionPiParameters {
    let mut p = TensionPiParameters::for_machine(m).expect("tuning");
    p.rolls[1].mode = LoopMode::Dancer;
    p
}

/// What one sample of a run records.
#[derive(Debug, Clone, Copy)]
struct Sample {
    t: f64,
    q: f64,
    /// Worst |T - T_set|/T_set over the dancer's spans, and over all.
    t_err: f64,
    t_err_all: f64,
    /// |R_est - R|/R of the unwinder and the rewinder.
    r_err: [f64; 2],
    broken: bool,
    web_break: bool,
    /// Rewinder surface speed and the line speed before the break.
    v_rewinder: f64,
    unwinder_r: f64,
}

/// The closed loop from 0 to `t_end` with speed profile `profile`; `at`
/// changes the parameters at a time (a set-point step).
fn run(
    m: &Machine,
    params: TensionPiParameters,
    t_end: f64,
    profile: impl Fn(f64) -> (f64, f64),
    change: Option<(f64, TensionPiParameters)>,
) -> Vec<Sample> {
    let mut sim = Simulation::new(m.clone(), 0.0, 1e-6).expect("plant");
    let mut pi = TensionPi::new(m.clone(), params, 0.0).expect("controller");
    let motors = pi.motors().to_vec();
    let dancer = m.rolls.iter().position(|r| r.is_dancer()).expect("dancer");
    let idler1 = 1;
    let steps = (t_end / H).round() as usize;
    let mut rec = Vec::with_capacity(steps);
    let mut change = change;
    for n in 0..=steps {
        let t = n as f64 * H;
        if let Some((at, p)) = change.take() {
            if t >= at {
                pi.set_parameters(p).expect("new parameters");
            } else {
                change = Some((at, p));
            }
        }
        let (v, rate) = profile(t);
        let out = sim.outputs().clone();
        let u = LineInputs::from_outputs(&out, &motors, v, rate).with_line_speed(&out, idler1);
        pi.set_inputs(&u).expect("inputs");
        let y = pi.outputs();
        // The tensions the dancer controls: the spans either side of it.
        let t_err = [dancer - 1, dancer]
            .iter()
            .map(|&i| ((out.spans[i].T - y.T_set[i]) / y.T_set[i]).abs())
            .fold(0.0, f64::max);
        let t_err_all = out
            .spans
            .iter()
            .zip(&y.T_set)
            .map(|(s, set)| ((s.T - set) / set).abs())
            .fold(0.0, f64::max);
        let r_err = [0, 1].map(|i| {
            let r = out.rolls[motors[i]].R;
            ((y.R_est[i] - r) / r).abs()
        });
        let rew = &out.rolls[motors[1]];
        rec.push(Sample {
            t,
            q: out.dancers[0].q,
            t_err,
            t_err_all,
            r_err,
            broken: out.spans.iter().any(|s| s.broken),
            web_break: y.web_break,
            v_rewinder: rew.omega * rew.R,
            unwinder_r: out.rolls[motors[0]].R,
        });
        if n == steps || out.rolls[motors[0]].R < m.rolls[0].Rc.unwrap_or(0.0) + 2e-4 {
            break;
        }
        let mut value = InputValues::zeros(m.rolls.len(), m.spans.len());
        for (&k, &x) in motors.iter().zip(&y.tau) {
            value.tau[k] = x;
        }
        value.load[dancer] = y.F[0];
        value.v_ref = v;
        let rate0 = InputValues::zeros(m.rolls.len(), m.spans.len());
        sim.set_inputs(value, rate0).expect("plant inputs");
        match sim.do_step(H).expect("plant step") {
            StepOutcome::Ok | StepOutcome::Warning(_) => {}
            StepOutcome::Discard(why) => panic!("plant stopped at t = {t}: {why:?}"),
        }
        pi.step(t, H).expect("controller step");
    }
    rec
}

/// Worst dancer excursion from the centre in stroke fractions, and worst
/// tension error, after `t0`.
fn dancer_and_tension(rec: &[Sample], t0: f64) -> (f64, f64) {
    rec.iter()
        .filter(|s| s.t >= t0)
        .fold((0.0, 0.0), |(q, e), s| {
            (f64::max(q, s.q.abs() / 0.1), f64::max(e, s.t_err))
        })
}

/// dancer_line ramped 0 to 1 m/s in 2 s from the dancer 0.03 m off centre
/// (30 % of its 0.1 m stroke): after 0.5 s the dancer within 10 % of its
/// stroke of centre and the spans either side of it (the tensions it
/// controls) within 2 % of their set-point. Measured: 0.0147 of the stroke,
/// 0.0161 of the set-point (the dancer's damping c_d*qdot while it still
/// moves; the spans beyond the idlers differ by the idlers' inertia on the
/// ramp, 4 % at 0.785 m/s2). Off: 0.25 of the stroke, 0.60 of the set-point. With no dancer loop
/// (Kp_x = Ki_x = 0) and no loading (G = 0, F_0 = 0) the dancer stays
/// off centre and the tensions sag to what the dancer's weight holds.
#[test]
fn the_dancer_loop_centres_the_dancer_and_holds_the_tensions() {
    let m = dancer_line(0.03, 0.15, None);
    let profile = |t| s_curve(t, 1.0, 2.0);
    let rec = run(&m, dancer_control(&m), 3.0, profile, None);
    let (q, e) = dancer_and_tension(&rec, 0.5);
    eprintln!("dancer loop: max |q|/stroke {q:.4}, max |T - T_set|/T_set {e:.4} after 0.5 s");
    let all = rec
        .iter()
        .filter(|s| s.t >= 0.5)
        .map(|s| s.t_err_all)
        .fold(0.0, f64::max);
    eprintln!("every span: max |T - T_set|/T_set {all:.4} after 0.5 s");
    assert!(q < 0.1 && e < 0.02, "{q} {e}");
    let mut off = dancer_control(&m);
    off.rolls[1].Kp_x = 0.0;
    off.rolls[1].Ki_x = 0.0;
    off.dancers[0].G = 0.0;
    off.dancers[0].F_0 = 0.0;
    let rec = run(&m, off, 3.0, profile, None);
    let (q_off, e_off) = dancer_and_tension(&rec, 0.5);
    eprintln!("no dancer loop: max |q|/stroke {q_off:.4}, max |T - T_set|/T_set {e_off:.4}");
    assert!(q_off >= 0.1 && e_off >= 0.02, "{q_off} {e_off}");
}

/// The radius estimates of both winders within 0.5 % of the plant's radii
/// from 1 s on, through a whole unwind (a 0.045 m unwinder on its 0.04 m
/// core, 2 m/s, unwound at 2.59 s). Measured: 0.00273. With the estimate held
/// (`diameter.v_min` above the line speed) it stays at R_est0 and fails.
#[test]
fn the_diameter_estimate_follows_a_whole_unwind() {
    let m = dancer_line(0.0, 0.045, None);
    let profile = |t| s_curve(t, 2.0, 0.5);
    let rec = run(&m, dancer_control(&m), 10.0, profile, None);
    let last = rec.last().expect("samples");
    let worst = rec
        .iter()
        .filter(|s| s.t >= 1.0)
        .map(|s| s.r_err[0].max(s.r_err[1]))
        .fold(0.0, f64::max);
    eprintln!(
        "diameter: unwound to R = {:.5} m at t = {:.3} s; max |R_est - R|/R {worst:.5} after 1 s",
        last.unwinder_r, last.t
    );
    assert!(
        last.unwinder_r < 0.0405,
        "not a whole unwind: {}",
        last.unwinder_r
    );
    assert!(worst < 0.005, "{worst}");
    let mut held = dancer_control(&m);
    held.diameter.v_min = 10.0;
    let rec = run(&m, held, 10.0, profile, None);
    let worst_held = rec
        .iter()
        .filter(|s| s.t >= 1.0)
        .map(|s| s.r_err[0].max(s.r_err[1]))
        .fold(0.0, f64::max);
    eprintln!("diameter held: max |R_est - R|/R {worst_held:.5}");
    assert!(worst_held >= 0.005, "{worst_held}");
}

/// A web break: the set-point steps from 30 to 50 N at 1.5 s, the web
/// (sigma_break*A = 45 N) breaks; detected within 100 ms, and the rewinder
/// brought to rest without its surface speed exceeding 110 % of the line
/// speed. Measured: detected 6 ms after the break (span[4].T below 0.3 of
/// its set-point for t_detect = 5 ms), peak 1.066 m/s (1.078 through the
/// FMUs with drives), at rest at the end. With detection off
/// (`break.fraction = 0`) the rewinder runs away: 1.747 m/s at the end.
#[test]
fn a_web_break_is_detected_and_the_rewinder_stopped() {
    let area = 0.1 * 0.000275;
    let m = dancer_line(0.0, 0.15, Some(45.0 / area));
    let profile = |t| s_curve(t, 1.0, 1.0);
    let run_break = |p: TensionPiParameters| {
        let mut step = p.clone();
        step.T_ref = vec![50.0; m.spans.len()];
        run(&m, p, 4.0, profile, Some((1.5, step)))
    };
    let rec = run_break(dancer_control(&m));
    let t_break = rec.iter().find(|s| s.broken).expect("the web breaks").t;
    let t_detect = rec.iter().find(|s| s.web_break).expect("detected").t;
    let after = rec.iter().filter(|s| s.t >= t_break);
    let peak = after.clone().map(|s| s.v_rewinder).fold(0.0, f64::max);
    let end = rec.last().expect("samples").v_rewinder;
    eprintln!(
        "web break at {t_break:.3} s, detected {:.1} ms later; rewinder peak {peak:.4} m/s, \
         at the end {end:.5} m/s",
        (t_detect - t_break) * 1e3
    );
    assert!(t_detect - t_break < 0.1, "{t_break} {t_detect}");
    assert!(peak < 1.1 && end.abs() < 0.01, "{peak} {end}");
    let mut off = dancer_control(&m);
    off.brk.fraction = 0.0;
    let rec = run_break(off);
    let peak_off = rec
        .iter()
        .filter(|s| s.broken)
        .map(|s| s.v_rewinder)
        .fold(0.0, f64::max);
    let end_off = rec.last().expect("samples").v_rewinder;
    eprintln!("no detection: rewinder peak {peak_off:.4} m/s, at the end {end_off:.4} m/s");
    assert!(rec.iter().all(|s| !s.web_break));
    assert!(
        peak_off >= 1.1 || end_off.abs() >= 0.01,
        "{peak_off} {end_off}"
    );
}

/// `diameter.use_estimate`: the loops run on R_est (and J at it) instead of
/// the measured radius, the unwinder's estimate started 10 % high
/// (0.0495 m for 0.045 m). Through the same unwind the dancer's tensions
/// stay within 2 % of the set-point after 1 s and the estimate within
/// 0.5 %. Measured: 0.00335 of the radius, 0.0030 of the set-point.
#[test]
fn the_loops_run_on_the_estimate_through_an_unwind() {
    let m = dancer_line(0.0, 0.045, None);
    let profile = |t| s_curve(t, 2.0, 0.5);
    let mut p = dancer_control(&m);
    p.diameter.use_estimate = true;
    p.rolls[0].R_est0 = 0.0495;
    let rec = run(&m, p, 10.0, profile, None);
    let late = rec.iter().filter(|s| s.t >= 1.0);
    let r = late
        .clone()
        .map(|s| s.r_err[0].max(s.r_err[1]))
        .fold(0.0, f64::max);
    let (_, e) = dancer_and_tension(&rec, 1.0);
    eprintln!("on the estimate: max |R_est - R|/R {r:.5}, max |T - T_set|/T_set {e:.4} after 1 s");
    assert!(r < 0.005 && e < 0.02, "{r} {e}");
}

//! End of run (fmi2Discard) and slack / supercritical episodes
//! (fmi2Warning with one log line) through the C ABI.

use crate::fmi_support;
use fmi_support::*;
use r2r_core::machine::{Machine, CORE_RADIUS_MARGIN};

#[test]
fn running_the_unwinder_empty_discards_at_the_core_radius() {
    // Prescribed transport at 40 m/s, T_init = T_unwind = 2000 N (issue 3);
    // a coarse grid keeps the test fast, the kinematics do not depend on it.
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    assert_eq!(f.setup(Some(1e-6), 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_boolean("r2r_coupled", false), OK);
    for (name, x) in [
        ("v0", 40.0),
        ("v_ref", 40.0),
        ("T_init", 2000.0),
        ("T_unwind", 2000.0),
    ] {
        assert_eq!(f.set_real(name, x), OK, "{name}");
    }
    assert_eq!(f.set_integer("n", 8), OK);
    assert_eq!(f.exit_init(), OK, "{:?}", f.take_log());
    let m: &Machine = &r.machine;
    let (r0, rc, h) = (m.rolls[0].R0, m.rolls[0].Rc.unwrap(), m.web.h);
    // R^2 = R0^2 - h*v*t/pi for R*dR/dt = -h*v/(2*pi).
    let rc_end = rc - CORE_RADIUS_MARGIN;
    let t_core = std::f64::consts::PI * (r0 * r0 - rc_end * rc_end) / (h * 40.0);
    let step = 0.1;
    let mut t = 0.0;
    let status = loop {
        let s = f.do_step(t, step);
        if s != OK && s != WARNING {
            break s;
        }
        t += step;
        assert!(t < t_core + 1.0, "no discard by t = {t}");
    };
    assert_eq!(status, DISCARD, "{:?}", f.take_log());
    assert_eq!(f.terminated(), (OK, true));
    let (s, t_end) = f.last_successful_time();
    assert_eq!(s, OK);
    assert!(
        (t_end - t_core).abs() < 1e-3,
        "t_end = {t_end}, core reached at {t_core}"
    );
    assert!(
        f.logged(&["fmi2DoStep", "unwinder reached its core radius"]),
        "{:?}",
        f.take_log()
    );
    // No further steps.
    assert_eq!(f.do_step(t_end, step), ERROR);
    assert!(f.logged(&["Illegal call sequence", "fmi2DoStep"]));
    assert_eq!(f.terminated(), (OK, true));
}

#[test]
fn slack_web_gives_one_warning_and_one_log_line() {
    // No holding torques: the rolls give way and the span goes slack (the
    // rewinder, at its core, then runs empty backwards: fmi2Discard).
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    f.initialize();
    assert_eq!(f.set_real("unwinder.tau", 0.0), OK);
    assert_eq!(f.set_real("rewinder.tau", 0.0), OK);
    f.take_log();
    let mut warnings = 0;
    let h = 0.01;
    for k in 0..100 {
        match f.do_step(k as f64 * h, h) {
            WARNING => warnings += 1,
            OK => {}
            DISCARD => break,
            s => panic!("status {s}: {:?}", f.take_log()),
        }
    }
    let log = f.take_log();
    let slack: Vec<_> = log
        .iter()
        .filter(|l| l.message.contains("span[1] went slack"))
        .collect();
    assert!(warnings >= 1, "no warning in 1 s: {log:?}");
    // One line per episode, each from a step that returned fmi2Warning.
    assert_eq!(slack.len(), 1, "{log:?}");
    assert_eq!(warnings, 1);
    assert!(slack
        .iter()
        .all(|l| l.status == WARNING && l.category == "logStatusWarning"));
}

#[test]
fn supercritical_speed_gives_a_warning() {
    // Prescribed transport ramped through the wave speed c = sqrt(T/m).
    let r = Resources::preset("one_span");
    let f = r.instantiate();
    assert_eq!(f.setup(Some(1e-6), 0.0), OK);
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.set_boolean("r2r_coupled", false), OK);
    assert_eq!(f.set_real("T_init", 1.0), OK);
    assert_eq!(f.set_integer("n", 8), OK);
    assert_eq!(f.exit_init(), OK, "{:?}", f.take_log());
    let m = &r.machine;
    let c = (1.0 / (m.web.rho * m.web.b * m.web.h)).sqrt();
    let (h, rate) = (0.01, 10.0);
    let mut first_warning = None;
    for k in 0..60 {
        let t = k as f64 * h;
        assert_eq!(f.set_real("v_ref", rate * t), OK);
        assert_eq!(f.set_derivative("v_ref", 1, rate), OK);
        let s = f.do_step(t, h);
        assert!(s == OK || s == WARNING, "{s}");
        if s == WARNING && first_warning.is_none() {
            first_warning = Some(t + h);
        }
    }
    let t_w = first_warning.expect("no supercritical warning");
    // v = rate*t reaches c inside the step that ends at t_w.
    assert!(
        rate * (t_w - h) < c && c <= rate * t_w + 1e-12,
        "c = {c}, warning at {t_w}"
    );
    assert!(f.logged(&["span[1] became supercritical"]));
}

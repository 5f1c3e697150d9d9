//! Co-Simulation locates a span's slack onset and recovery (MODEL.md §3)
//! inside its steps, as Model Exchange stops at its `Taut` event: the held
//! string displacements converge with the tolerance, the onset time agrees
//! across methods, and a snapshot replays bit for bit across the onset.
//! The scenario is tests/exchange.rs's slack episode: one_span with both
//! torques 0 for 5 ms (the span goes slack within about a millisecond),
//! then holding torques plus 0.3 N.m on the rewinder take the slack up.

use r2r_core::model::InputValues;
use r2r_core::simulation::{NoticeKind, Simulation, Snapshot, StepOutcome};
use r2r_core::solver::Method;
use r2r_core::Machine;

const STEP: f64 = 5e-4;
const RELEASE: f64 = 0.005;
const STOP: f64 = 0.01;

fn machine() -> Machine {
    let mut m = Machine::preset("one_span").expect("preset");
    // A moving string, so that the held transverse states are seen.
    m.spans[0].b0 = 0.05;
    m
}

fn inputs(t: f64, m: &Machine) -> InputValues {
    let mut u = InputValues::zeros(m.rolls.len(), m.spans.len());
    if t >= RELEASE - 1e-12 {
        u.tau[0] = -4.5;
        u.tau[1] = 1.5;
    }
    u
}

fn set_inputs(sim: &mut Simulation) {
    let m = sim.model().machine().clone();
    let u = inputs(sim.time(), &m);
    sim.set_inputs(u, InputValues::zeros(m.rolls.len(), m.spans.len()))
        .expect("inputs of this machine");
}

/// Span 1's held displacements (w_25, w_50, w_75) at the last
/// communication point before the release, and the snapshot before the
/// step in which the span went slack.
fn held(method: Method, rtol: f64) -> ([f64; 3], Snapshot) {
    let mut sim = Simulation::with_method(machine(), 0.0, rtol, method).expect("valid");
    let mut before_onset = None;
    let mut held = [0.0; 3];
    for _ in 0..(RELEASE / STEP).round() as usize {
        set_inputs(&mut sim);
        let before = sim.snapshot();
        if let StepOutcome::Warning(n) = sim.do_step(STEP).expect("step") {
            if n.iter().any(|n| n.kind == NoticeKind::Slack) {
                before_onset.get_or_insert(before);
            }
        }
        let s = &sim.outputs().spans[0];
        let slack_since_onset = before_onset.is_none() || s.slack;
        assert!(
            slack_since_onset,
            "span 1 slack until the release at t = {}",
            sim.time()
        );
        held = [s.w_25, s.w_50, s.w_75];
    }
    (held, before_onset.expect("the span went slack"))
}

/// The CS onset as an importer sees it: bisection on the length of the
/// step from `before` for the first time the span is slack, to 1e-12 s.
fn onset(before: &Snapshot) -> f64 {
    let mut sim = Simulation::from_snapshot(before).expect("snapshot");
    let (mut lo, mut hi) = (0.0, STEP);
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        sim.restore(before).expect("restore");
        sim.do_step(mid).expect("step");
        if sim.model().is_slack(sim.time(), 0, sim.state()) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    before.time() + hi
}

fn rel_diff(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn held_displacements_converge_with_the_tolerance() {
    let runs: Vec<_> = [1e-8, 1e-10, 1e-12]
        .iter()
        .map(|&rtol| held(Method::Rk43, rtol).0)
        .collect();
    let (d1, d2) = (rel_diff(&runs[0], &runs[1]), rel_diff(&runs[1], &runs[2]));
    let d_dp = rel_diff(&runs[2], &held(Method::DormandPrince54, 1e-12).0);
    eprintln!("held: 1e-8 vs 1e-10 {d1:.2e}, 1e-10 vs 1e-12 {d2:.2e}, vs DP54 {d_dp:.2e}");
    // Measured 9.4e-7, 8.8e-9 and 2.2e-10 (RK4(3) at 1e-12 against
    // Dormand-Prince at 1e-12). Stepping over the onset unlocated they
    // moved by some 5e-5 between tolerances; an RK4 step retaken to just
    // past the onset, its last stage slack, by 2.7e-5.
    assert!(d1 < 3e-6, "rtol 1e-8 vs 1e-10: {d1:e}");
    assert!(
        d2 < 3e-8 && d2 < 0.1 * d1,
        "rtol 1e-10 vs 1e-12: {d2:e} (vs {d1:e})"
    );
    assert!(d_dp < 1e-9, "RK4(3) vs Dormand-Prince at 1e-12: {d_dp:e}");
}

/// Verner 6(5) locates the onset with its own continuous extension.
#[test]
fn verner_onset_and_held_state_agree_with_dormand_prince() {
    let (held_dp, snap_dp) = held(Method::DormandPrince54, 1e-12);
    let reference = onset(&snap_dp);
    // Measured: onset 2.8e-12 s and 0 s off (the onset is located to
    // 1e-12 s), held state 2.2e-9 and 1.1e-10 (RK4(3) at 1e-8: 1.1e-9 s).
    for (rtol, held_bound) in [(1e-8, 1e-8), (1e-10, 1e-9)] {
        let (held_v, snap) = held(Method::Verner65, rtol);
        let off = (onset(&snap) - reference).abs();
        let d = rel_diff(&held_v, &held_dp);
        eprintln!("Verner at {rtol:e}: onset {off:.2e} s off, held state {d:.2e}");
        assert!(off < 3e-11, "rtol {rtol:e}: onset {off:e} s off");
        assert!(d < held_bound, "rtol {rtol:e}: held state {d:e} off");
    }
}

#[test]
fn onset_time_agrees_with_dormand_prince() {
    let reference = onset(&held(Method::DormandPrince54, 1e-12).1);
    // Measured 1.1e-9 s at rtol 1e-8 and 1.0e-11 s at 1e-10.
    for (rtol, bound) in [(1e-8, 3e-9), (1e-10, 1e-10)] {
        let t = onset(&held(Method::Rk43, rtol).1);
        let off = (t - reference).abs();
        eprintln!("onset at rtol {rtol:e}: {t} s, {off:.2e} s from Dormand-Prince");
        assert!(off < bound, "rtol {rtol:e}: onset {t} s vs {reference} s");
    }
}

/// Every state and output bit of the run from `sim` to the end, through
/// the release and the recovery.
fn trace_to_stop(sim: &mut Simulation) -> Vec<u64> {
    let mut trace = Vec::new();
    while sim.time() < STOP - 1e-12 {
        set_inputs(sim);
        sim.do_step(STEP).expect("step");
        trace.extend(sim.state().iter().map(|v| v.to_bits()));
        let out = sim.outputs().spans[0];
        trace.extend([out.T, out.w_50, out.slack as u8 as f64].map(f64::to_bits));
    }
    trace
}

#[test]
fn snapshot_replays_bit_for_bit_across_the_onset() {
    let (_, before) = held(Method::Rk43, 1e-8);
    let mut sim = Simulation::from_snapshot(&before).expect("snapshot");
    let first = trace_to_stop(&mut sim);
    let stats = sim.stats();
    // Through the bytes, as an FMU state travels.
    let bytes = before.to_bytes();
    let again = Snapshot::from_bytes(&bytes).expect("own bytes");
    sim.restore(&again).expect("same machine");
    assert_eq!(trace_to_stop(&mut sim), first);
    assert_eq!(sim.stats(), stats);
    // And from the step just after the onset (the restarted integrator).
    let mut sim = Simulation::from_snapshot(&before).expect("snapshot");
    set_inputs(&mut sim);
    sim.do_step(STEP).expect("step");
    assert!(sim.outputs().spans[0].slack);
    let after = sim.snapshot();
    let first = trace_to_stop(&mut sim);
    sim.restore(&after).expect("same machine");
    assert_eq!(trace_to_stop(&mut sim), first);
}

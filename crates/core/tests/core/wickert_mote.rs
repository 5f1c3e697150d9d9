//! The grid solution of the real model converges to the Wickert-Mote modal
//! solution (MODEL.md §10; issue 2 item 5): one_span, prescribed transport
//! (`r2r_coupled = false`), fixed ends (`radius_coupling = false`, `e = 0`,
//! no disturbance, `g_v = g_c = 0`), `a0 = 0`, `b0 = 0.01*c`, constant
//! `v_ref = v0 = v*c`; `w(0.5 L)` over 6 dimensionless time units `L/c`.

use r2r_core::analysis::{DimensionalWickertMote, FreeResponse, SpanParameters};
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use std::f64::consts::PI;

/// Communication step in units of L/c: 267 samples per fundamental period
/// at v* = 0.5 (2/(1 - v*^2)), so the sampled peak is within 1e-3 of the true one.
const STEP: f64 = 0.01;
/// Dimensionless duration.
const DURATION: f64 = 6.0;
/// Tight enough that the time-integration error (~rtol of the signal) is
/// negligible beside the discretisation error (1e-4..1e-2 of the peak).
const RTOL: f64 = 1e-9;
/// Modes of the reference: the series' truncation at 150 is below 1e-6 of the peak.
const MODES: usize = 150;

/// one_span set up as above at `v_star`, grid `n`.
fn machine(v_star: f64, n: i64) -> Machine {
    let mut machine = Machine::preset("one_span").unwrap();
    let m = machine.web.mass_per_length();
    let tension = machine.parameters.T_init;
    let c = (tension / m).sqrt();
    let v0 = v_star * c;
    let b0 = 0.01 * c;
    let p = &mut machine.parameters;
    p.n = n;
    p.r2r_coupled = false;
    p.radius_coupling = false;
    p.v0 = v0;
    for roll in &mut machine.rolls {
        roll.e = 0.0;
    }
    for span in &mut machine.spans {
        span.a0 = 0.0;
        span.b0 = b0;
        span.g_v = 0.0;
        span.g_c = 0.0;
    }
    machine
}

/// The simulation of [`machine`] with `v_ref = v0` held, and the span's
/// parameters as the modal analysis takes them from its model at the start.
fn simulation(v_star: f64, n: i64) -> (Simulation, SpanParameters) {
    let machine = machine(v_star, n);
    let (v0, rolls, spans) = (
        machine.parameters.v0,
        machine.rolls.len(),
        machine.spans.len(),
    );
    let mut sim = Simulation::new(machine, 0.0, RTOL).unwrap();
    let mut value = r2r_core::model::InputValues::zeros(rolls, spans);
    value.v_ref = v0;
    sim.set_inputs(value, r2r_core::model::InputValues::zeros(rolls, spans))
        .expect("inputs of this machine");
    let p = SpanParameters::of_span(sim.model(), sim.time(), sim.state(), 0).unwrap();
    assert!((p.v_star() - v_star).abs() < 1e-12, "v* = {}", p.v_star());
    (sim, p)
}

/// Runs the model and compares `w(0.5 L)` at every communication point with
/// `reference(t)`; returns max |error| / max |reference|.
fn run_against(mut sim: Simulation, p: &SpanParameters, reference: impl Fn(f64) -> f64) -> f64 {
    let (c, length, v0, tension) = (p.wave_speed(), p.L, p.v, p.T);
    let h = STEP * length / c;
    let steps = (DURATION / STEP).round() as usize;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        let outcome = sim.do_step(h).unwrap();
        assert_eq!(
            outcome,
            StepOutcome::Ok,
            "v*={} n={} t={}",
            p.v_star(),
            p.n,
            sim.time()
        );
        let t = sim.time();
        let expected = reference(t);
        let out = sim.outputs().spans[0];
        // prescribed transport keeps the tension and the speed
        assert!((out.T - tension).abs() < 1e-12 * tension, "T = {}", out.T);
        assert!((out.v - v0).abs() < 1e-12 * v0.max(1.0));
        worst = worst.max((out.w_50 - expected).abs());
        peak = peak.max(expected.abs());
    }
    assert!((sim.time() - DURATION * length / c).abs() < 1e-9);
    assert!(peak > 1e-3, "the reference must move: peak {peak}");
    let rel = worst / peak;
    println!(
        "v*={} n={}: max error {rel:.3e} of peak {peak:.3e} m, {} rhs evaluations",
        p.v_star(),
        p.n,
        sim.stats().rhs_evals
    );
    rel
}

/// Max |grid - Wickert-Mote| over the run, relative to max |Wickert-Mote|.
fn relative_error(v_star: f64, n: i64) -> f64 {
    let (sim, p) = simulation(v_star, n);
    let (length, b0) = (p.L, sim.model().machine().spans[0].b0);
    let reference = DimensionalWickertMote::of_span(
        &p,
        MODES,
        |_| 0.0,
        |x| b0 * (x / length).exp() * (PI * x / length).sin(),
    )
    .unwrap();
    run_against(sim, &p, |t| reference.displacement(0.5 * length, t))
}

/// The errors at n = 50 and 200 against absolute bounds, and the observed
/// order `log(coarse/fine)/log(4)` against the measured one: the central
/// differences of MODEL.md §4 are second order, so an order above 2 (with
/// round-off margin) would mean the errors are not the grid's.
fn check_convergence(v_star: f64, bounds: (f64, f64), min_order: f64) {
    let coarse = relative_error(v_star, 50);
    let fine = relative_error(v_star, 200);
    let order = (coarse / fine).ln() / 4f64.ln();
    println!("v*={v_star}: n=50 {coarse:.3e}, n=200 {fine:.3e}, observed order {order:.3}");
    assert!(coarse < bounds.0, "v*={v_star} n=50: {coarse:e}");
    assert!(fine < bounds.1, "v*={v_star} n=200: {fine:e}");
    assert!(
        (min_order..2.1).contains(&order),
        "v*={v_star}: observed order {order:.3}, expected {min_order}..2.1"
    );
}

#[test]
fn converges_to_wickert_mote_at_v_star_0_1() {
    // measured: 4.35e-3 (n=50), 3.91e-4 (n=200), order 1.74
    check_convergence(0.1, (5e-3, 4.5e-4), 1.65);
}

#[test]
fn converges_to_wickert_mote_at_v_star_0_5() {
    // measured: 1.88e-2 (n=50), 3.08e-3 (n=200), order 1.30 (the faster
    // string is further from the asymptotic range at n = 50)
    check_convergence(0.5, (2.2e-2, 3.5e-3), 1.2);
}

#[test]
fn remaining_error_is_the_grids_not_the_models() {
    // The exact solution of the discretised span (every mode of the
    // first-order system, from the modal analysis) at n = 50, v* = 0.5: the
    // model must follow it to the time integration's accuracy, so the 1.9%
    // from Wickert-Mote above is discretisation error alone.
    let n = 50;
    let (sim, p) = simulation(0.5, n);
    // Expand the model's own initial state (MODEL.md §7), checked here
    // against the formula: w = 0, wdot = b0*exp(x/L)*sin(pi*x/L).
    let b0 = sim.model().machine().spans[0].b0;
    let block = sim.model().layout().strings[0];
    let w0 = sim.state()[block.w..block.w + p.n - 1].to_vec();
    let wdot0 = sim.state()[block.wdot..block.wdot + p.n - 1].to_vec();
    assert!(w0.iter().all(|&w| w == 0.0));
    for (j, wd) in wdot0.iter().enumerate() {
        let x = (j + 1) as f64 / p.n as f64;
        let formula = b0 * x.exp() * (PI * x).sin();
        assert!(
            (wd - formula).abs() <= 1e-15 * b0,
            "node {}: {wd} vs {formula}",
            j + 1
        );
    }
    let exact = FreeResponse::new(&p, &w0, &wdot0).unwrap();
    let mid = p.n / 2 - 1; // w_25 is state index 24
    let rel = run_against(sim, &p, |t| exact.state(t)[mid]);
    // measured 4.5e-10 at rtol 1e-9
    assert!(rel < 1.5e-9, "{rel:e}");
}

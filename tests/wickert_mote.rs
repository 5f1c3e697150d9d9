//! The grid solution of the real model converges to the Wickert-Mote modal
//! solution (MODEL.md §10; issue 2 item 5): one_span, prescribed transport
//! (`r2r_coupled = false`), fixed ends (`radius_coupling = false`, `e = 0`,
//! no disturbance, `g_v = g_c = 0`), `a0 = 0`, `b0 = 0.01*c`, constant
//! `v_ref = v0 = v*c`; `w(0.5 L)` over 6 dimensionless time units `L/c`.

use r2r_web::analysis::DimensionalWickertMote;
use r2r_web::simulation::{Simulation, StepOutcome};
use r2r_web::Machine;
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

/// Max |grid - modal| over the run, relative to max |modal|.
fn relative_error(v_star: f64, n: i64) -> f64 {
    let mut machine = Machine::preset("one_span").unwrap();
    let m = machine.web.mass_per_length();
    let tension = machine.parameters.T_init;
    let c = (tension / m).sqrt();
    let length = machine.spans[0].L;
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

    let reference = DimensionalWickertMote::new(
        v0,
        tension,
        m,
        length,
        MODES,
        |_| 0.0,
        |x| b0 * (x / length).exp() * (PI * x / length).sin(),
    )
    .unwrap();

    let mut sim = Simulation::new(machine, 0.0, RTOL).unwrap();
    let (rolls, spans) = (2, 1);
    let mut value = r2r_web::model::InputValues::zeros(rolls, spans);
    value.v_ref = v0;
    sim.set_inputs(value, r2r_web::model::InputValues::zeros(rolls, spans));

    let h = STEP * length / c;
    let steps = (DURATION / STEP).round() as usize;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        let outcome = sim.do_step(h).unwrap();
        assert_eq!(
            outcome,
            StepOutcome::Ok,
            "v*={v_star} n={n} t={}",
            sim.time()
        );
        let t = sim.time();
        let expected = reference.displacement(0.5 * length, t);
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
        "v*={v_star} n={n}: max error {rel:.3e} of peak {peak:.3e} m, {} rhs evaluations",
        sim.stats().rhs_evals
    );
    rel
}

#[test]
fn converges_to_wickert_mote_at_v_star_0_1() {
    let coarse = relative_error(0.1, 50);
    let fine = relative_error(0.1, 200);
    assert!(fine < 2e-3, "n=200: {fine:e}");
    assert!(
        coarse / fine >= 2.4,
        "n=50 -> 200 falls only {:.2}x",
        coarse / fine
    );
}

#[test]
fn converges_to_wickert_mote_at_v_star_0_5() {
    let coarse = relative_error(0.5, 50);
    let fine = relative_error(0.5, 200);
    assert!(
        coarse / fine >= 2.4,
        "n=50 -> 200 falls only {:.2}x",
        coarse / fine
    );
}

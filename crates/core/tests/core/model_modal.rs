//! The modal string (docs/model.md "The modal string") under prescribed
//! transport, as model_string.rs and wickert_mote.rs check the grid: its
//! Hamiltonian is conserved with fixed ends, its frequencies tend to
//! Wickert and Mote's, its free response converges to theirs as `K`
//! grows, and a controlled end drains the energy as the grid's does.

use r2r_core::analysis::{DimensionalWickertMote, SpanParameters};
use r2r_core::machine::{ControlMode, StringModel};
use r2r_core::model::InputValues;
use r2r_core::simulation::{Simulation, StepOutcome};
use r2r_core::Machine;
use std::f64::consts::PI;

/// one_span, prescribed transport at `v_star`, fixed ends, the seed's
/// initial velocity `b0 = 0.01 c`, `K` modes.
fn string_machine(v_star: f64, k: i64, g_v: f64, g_c: f64) -> (Machine, f64, f64) {
    let mut m = Machine::preset("one_span").expect("preset");
    let mass = m.web.mass_per_length();
    let c = (m.parameters.T_init / mass).sqrt();
    let v = v_star * c;
    let p = &mut m.parameters;
    p.r2r_coupled = false;
    p.radius_coupling = false;
    p.v0 = v; // v_ref starts at v0
    p.string_model = StringModel::Modal;
    p.K = k;
    m.spans[0].b0 = 0.01 * c;
    m.spans[0].g_v = g_v;
    m.spans[0].g_c = g_c;
    (m, c, v)
}

/// The simulation of `m` with `v_ref = v0` held.
fn simulation(m: Machine, rtol: f64) -> Simulation {
    let (v0, nr, ns) = (m.parameters.v0, m.rolls.len(), m.spans.len());
    let mut sim = Simulation::new(m, 0.0, rtol).expect("valid");
    let mut value = InputValues::zeros(nr, ns);
    value.v_ref = v0;
    sim.set_inputs(value, InputValues::zeros(nr, ns))
        .expect("inputs of this machine");
    sim
}

#[test]
fn modal_hamiltonian_is_conserved_over_ten_periods() {
    let (m, c, v) = string_machine(0.5, 16, 0.0, 0.0);
    let (l, mass) = (m.spans[0].L, m.web.mass_per_length());
    let period = 2.0 * l / (c * (1.0 - 0.25));
    let mut sim = simulation(m, 1e-6);
    let b = sim.model().layout().strings[0];
    let basis = sim.model().modal_basis().expect("modal").clone();
    let k = basis.len();
    let h_of =
        |y: &[f64]| basis.hamiltonian(mass, c * c, v, l, &y[b.w..b.w + k], &y[b.wdot..b.wdot + k]);
    let h0 = h_of(sim.state());
    assert!(h0 > 0.0);
    let mut worst = 0.0f64;
    for _ in 0..500 {
        sim.do_step(period / 50.0).expect("step");
        worst = worst.max((h_of(sim.state()) - h0).abs() / h0);
    }
    eprintln!("modal H: largest relative drift over ten periods {worst:.3e}");
    // measured 4.1e-8 (RK4(3), rtol 1e-6)
    assert!(worst < 2e-7, "H drifted by {worst:e} of its start");
}

/// The magnitudes of the eigenvalues of the string block of the modal
/// model's Jacobian (constant v and T: the system is linear), ascending.
fn modal_frequencies(v_star: f64, k: i64) -> (Vec<f64>, SpanParameters) {
    let (m, _, _) = string_machine(v_star, k, 0.0, 0.0);
    let sim = simulation(m, 1e-6);
    let (t, y) = (sim.time(), sim.state().to_vec());
    let p = SpanParameters::of_span(sim.model(), t, &y, 0).expect("span");
    let b = sim.model().layout().strings[0];
    let len = 2 * sim.model().layout().nodes();
    let jac = sim.model().clone().jacobian(t, &y);
    let block = jac.a.view((b.w, b.w), (len, len)).clone_owned();
    let mut omega: Vec<f64> = block
        .complex_eigenvalues()
        .iter()
        .map(|z| z.im.abs())
        .collect();
    omega.sort_by(f64::total_cmp);
    omega.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * b.abs());
    (omega, p)
}

#[test]
fn modal_frequencies_tend_to_wickert_mote() {
    let mut errors = vec![];
    for k in [4, 8, 16] {
        let (omega, p) = modal_frequencies(0.5, k);
        let err: f64 = (1..=3)
            .map(|j| (omega[j - 1] / p.continuum_omega(j) - 1.0).abs())
            .fold(0.0, f64::max);
        eprintln!("K = {k}: omega_1..3 largest relative error {err:.3e}");
        errors.push(err);
    }
    // measured: 1.6e-1 (K = 4), 2.4e-3 (K = 8), 2.8e-4 (K = 16): about
    // K^-3 once resolved (the sine series of the moving string's modes
    // decays as k^-3, docs/model.md "The modal string")
    assert!(errors[1] < 1e-2, "{errors:?}");
    assert!(errors[2] < 1e-3, "{errors:?}");
    assert!(errors.windows(2).all(|e| e[1] < 0.2 * e[0]), "{errors:?}");
    // At rest the sines are the string's own modes: exact.
    let (omega, p) = modal_frequencies(0.0, 4);
    for j in 1..=4 {
        let e = (omega[j - 1] / p.continuum_omega(j) - 1.0).abs();
        assert!(e < 1e-12, "v = 0, mode {j}: {e:e}");
    }
}

/// Max |w(0.5 L) - Wickert-Mote| over 6 L/c relative to its peak.
fn free_response_error(v_star: f64, k: i64) -> f64 {
    let (m, c, _) = string_machine(v_star, k, 0.0, 0.0);
    let l = m.spans[0].L;
    let b0 = m.spans[0].b0;
    let mut sim = simulation(m, 1e-9);
    let p = SpanParameters::of_span(sim.model(), sim.time(), sim.state(), 0).expect("span");
    let reference = DimensionalWickertMote::of_span(
        &p,
        150,
        |_| 0.0,
        |x| b0 * (x / l).exp() * (PI * x / l).sin(),
    )
    .expect("subcritical");
    let h = 0.01 * l / c;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..600 {
        sim.do_step(h).expect("step");
        let expected = reference.displacement(0.5 * l, sim.time());
        worst = worst.max((sim.outputs().spans[0].w_50 - expected).abs());
        peak = peak.max(expected.abs());
    }
    worst / peak
}

/// The errors of K = 4..32 at v* = 0.1 and 0.5 (docs/model.md's table).
#[test]
#[ignore]
fn modal_survey() {
    for v_star in [0.1, 0.5] {
        for k in [4, 8, 16, 32] {
            let (omega, p) = modal_frequencies(v_star, k);
            let err: f64 = (1..=3)
                .map(|j| (omega[j - 1] / p.continuum_omega(j) - 1.0).abs())
                .fold(0.0, f64::max);
            let w = free_response_error(v_star, k);
            eprintln!("v* = {v_star} K = {k}: omega_1..3 {err:.2e}, w_50 {w:.2e}");
        }
    }
}

#[test]
fn modal_free_response_converges_to_wickert_mote() {
    let errors: Vec<f64> = [4, 8, 16]
        .into_iter()
        .map(|k| free_response_error(0.1, k))
        .collect();
    eprintln!("modal w_50 vs Wickert-Mote, v* = 0.1, K = 4, 8, 16: {errors:?}");
    // measured: 5.3e-3, 1.65e-3, 2.6e-4 (K^-2 to K^-2.7), against the
    // grid's 4.35e-3 at n = 50 and 3.9e-4 at n = 200 (wickert_mote.rs)
    assert!(errors[1] < 4e-3, "{errors:?}");
    assert!(errors[2] < 6e-4, "{errors:?}");
    assert!(errors.windows(2).all(|e| e[1] < 0.5 * e[0]), "{errors:?}");
}

/// E at every sample until the clearing time L/(c-v) + L/(c+v).
fn energy_history(g_v: f64, g_c: f64) -> Vec<f64> {
    let (m, c, v) = string_machine(0.5, 16, g_v, g_c);
    let l = m.spans[0].L;
    let clearing = l / (c - v) + l / (c + v);
    let mut sim = simulation(m, 1e-6);
    let mut e = vec![sim.outputs().spans[0].E];
    for _ in 0..200 {
        sim.do_step(clearing / 200.0).expect("step");
        e.push(sim.outputs().spans[0].E);
    }
    e
}

#[test]
fn modal_controlled_end_drains_the_energy() {
    let e_v = energy_history(1.0, 0.0);
    let e_vc = energy_history(1.0, 1.0);
    let e0 = e_v[0];
    let rise = e_v
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let (end_v, end_vc) = (e_v[200] / e0, e_vc[200] / e0);
    eprintln!(
        "modal E: largest rise {:.3e} of E0; at the clearing time E/E0 = {end_v:.3e} \
         (g_v = 1), {end_vc:.3e} (g_v = g_c = 1)",
        rise / e0
    );
    // Measured: E falls between every two samples; 0.111 (g_v = 1) and
    // 5.6e-5 (g_v = g_c = 1) at the clearing time, as the grid's 0.111
    // and 4.4e-5 (model_string.rs).
    assert!(rise < 0.0, "E rose by {:e} of E0", rise / e0);
    assert!((end_v - 0.111).abs() < 0.02, "g_v = 1 leaves {end_v:e}");
    assert!(end_vc < 5e-4, "g_v = g_c = 1 leaves {end_vc:e}");
}

/// On a line with geometry the modes live on the moving span (docs/model.md
/// "The modal string"): dancer_line with its dancer pushed and every span
/// vibrating follows the fine grid, as the coarse grid does.
#[test]
fn modal_string_on_a_real_line_follows_the_fine_grid() {
    const DANCER_LINE: &str = include_str!("../../../../modelDescription/dancer_line.toml");
    let run = |string: StringModel, n: i64, k: i64| -> Vec<Vec<f64>> {
        let mut m = Machine::from_toml(DANCER_LINE).expect("machine");
        // Running forward under speed regulation, so that the rewinder
        // winds on while the dancer moves.
        m.parameters.control_mode = ControlMode::SpeedRegulation;
        m.parameters.v0 = 0.5;
        m.parameters.n = n;
        m.parameters.string_model = string;
        m.parameters.K = k;
        for s in &mut m.spans {
            s.b0 = 0.05;
        }
        let mut sim = Simulation::new(m, 0.0, 1e-9).expect("sim");
        let mut u = sim.model().inputs().value.clone();
        u.v_ref = 0.5;
        let kd = sim.model().machine().dancers().next().expect("dancer");
        u.load[kd] += 10.0;
        let rate = InputValues::zeros(u.tau.len(), u.disturbance.len());
        sim.set_inputs(u, rate).expect("inputs");
        (0..100)
            .map(|_| {
                let outcome = sim.do_step(2e-3);
                assert!(
                    matches!(outcome, Ok(StepOutcome::Ok | StepOutcome::Warning(_))),
                    "{string:?} n = {n} K = {k} at t = {}: {outcome:?}",
                    sim.time()
                );
                let o = sim.outputs();
                o.spans
                    .iter()
                    .map(|s| s.w_50)
                    .chain([o.dancers[0].q])
                    .collect()
            })
            .collect()
    };
    let error = |a: &[Vec<f64>], r: &[Vec<f64>]| -> f64 {
        (0..r[0].len())
            .map(|s| {
                let peak = r.iter().map(|x| x[s].abs()).fold(0.0, f64::max);
                let d = a.iter().zip(r).map(|(x, y)| (x[s] - y[s]).abs());
                d.fold(0.0, f64::max) / peak
            })
            .fold(0.0, f64::max)
    };
    let fine = run(StringModel::Grid, 400, 8);
    let coarse = error(&run(StringModel::Grid, 50, 8), &fine);
    let modal = error(&run(StringModel::Modal, 50, 16), &fine);
    eprintln!(
        "dancer_line against grid n = 400: grid n = 50 {coarse:.2e}, modal K = 16 {modal:.2e}"
    );
    // measured: grid n = 50 1.9e-3, modal K = 16 1.2e-4 (of the order of
    // the fine grid's own error, about 1/64 of n = 50's)
    assert!(
        modal < 0.2 * coarse,
        "modal {modal:e}, grid n = 50 {coarse:e}"
    );
}

/// The profile the FMI 3.0 arrays read (`Model::span_profiles`) of the
/// modal string: its field at the `n + 1` points, the middle one the
/// `w_50` output to the bit, and its rate the field's time derivative
/// (against a central difference over 2 us of the run, with g_v = 0.5
/// moving the downstream end).
#[test]
fn modal_profile_is_the_field_and_its_rate() {
    let (m, _, _) = string_machine(0.3, 8, 0.5, 0.0);
    let n = m.parameters.n as usize;
    let mut sim = simulation(m, 1e-10);
    sim.do_step(0.013).expect("step");
    let h = 1e-6;
    let mut profiles = Vec::new();
    for _ in 0..3 {
        profiles.push(sim.model().span_profiles(sim.time(), sim.state()).remove(0));
        sim.do_step(h).expect("step");
    }
    let (p1, p2, p3) = (&profiles[0], &profiles[1], &profiles[2]);
    assert_eq!(p2.w.len(), n + 1);
    let mut sim_outputs = simulation(string_machine(0.3, 8, 0.5, 0.0).0, 1e-10);
    sim_outputs.do_step(0.013).expect("step");
    let w50 = sim_outputs.outputs().spans[0].w_50;
    assert_eq!(p1.w[n / 2].to_bits(), w50.to_bits());
    let largest = p2.wdot.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(largest > 0.0);
    let worst = (0..=n)
        .map(|j| ((p3.w[j] - p1.w[j]) / (2.0 * h) - p2.wdot[j]).abs() / largest)
        .fold(0.0f64, f64::max);
    // Measured 5.5e-10 of the largest rate (0.18 m/s): the difference's
    // own error, of order h^2 times the third derivative.
    assert!(worst < 5e-9, "rate off by {worst:e} of {largest:e}");
}

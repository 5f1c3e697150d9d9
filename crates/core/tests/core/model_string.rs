//! The axially moving string under prescribed transport (MODEL.md §4, §10):
//! the discrete Hamiltonian is conserved with fixed ends, and the seed's
//! energy E leaves through a controlled downstream end.

use r2r_core::model::energy::hamiltonian;
use r2r_core::simulation::Simulation;
use r2r_core::Machine;

/// one_span, prescribed transport at v* = 0.5, fixed ends (MODEL.md §10),
/// the seed's initial velocity b0 = 0.01 c, n = 50.
fn string_machine(g_v: f64, g_c: f64) -> (Machine, f64, f64) {
    let mut m = Machine::preset("one_span").expect("preset");
    let mass = m.web.mass_per_length();
    let c = (m.parameters.T_init / mass).sqrt();
    let v = 0.5 * c;
    m.parameters.r2r_coupled = false;
    m.parameters.radius_coupling = false;
    m.parameters.v0 = v; // v_ref starts at v0
    m.parameters.n = 50;
    m.spans[0].b0 = 0.01 * c;
    m.spans[0].g_v = g_v;
    m.spans[0].g_c = g_c;
    (m, c, v)
}

#[test]
fn hamiltonian_is_conserved_over_ten_periods() {
    let (m, c, v) = string_machine(0.0, 0.0);
    let l = m.spans[0].L;
    let mass = m.web.mass_per_length();
    let n = m.parameters.n as usize;
    let period = 2.0 * l / (c * (1.0 - 0.25));
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("valid");
    let b = sim.model().layout().strings[0];
    let h_of = |y: &[f64]| {
        hamiltonian(
            mass,
            c * c,
            v,
            l / n as f64,
            &y[b.w..b.w + n - 1],
            &y[b.wdot..b.wdot + n - 1],
        )
    };
    let h0 = h_of(sim.state());
    assert!(h0 > 0.0);
    let mut worst = 0.0f64;
    for _ in 0..500 {
        sim.do_step(period / 50.0).expect("step");
        worst = worst.max((h_of(sim.state()) - h0).abs() / h0);
    }
    eprintln!("H: largest relative drift over ten periods {worst:.3e}");
    // measured 5.3e-8 (RK4(3), rtol 1e-6): bound 2.8x that
    assert!(worst < 1.5e-7, "H drifted by {worst:e} of its start");
}

/// E at every sample until the clearing time L/(c-v) + L/(c+v).
fn energy_history(g_v: f64, g_c: f64) -> Vec<f64> {
    let (m, c, v) = string_machine(g_v, g_c);
    let l = m.spans[0].L;
    let clearing = l / (c - v) + l / (c + v);
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("valid");
    let mut e = vec![sim.outputs().spans[0].E];
    let samples = 200;
    for _ in 0..samples {
        sim.do_step(clearing / samples as f64).expect("step");
        e.push(sim.outputs().spans[0].E);
    }
    e
}

#[test]
fn controlled_end_drains_the_energy() {
    let e_v = energy_history(1.0, 0.0);
    let e_vc = energy_history(1.0, 1.0);
    let e0 = e_v[0];
    assert_eq!(e0, e_vc[0]);
    let worst_rise = e_v
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let (end_v, end_vc) = (*e_v.last().unwrap(), *e_vc.last().unwrap());
    eprintln!(
        "E: largest rise between samples with g_v = 1: {:.3e} of E0; at the clearing time \
         E/E0 = {:.3e} (g_v = 1), {:.3e} (g_v = g_c = 1)",
        worst_rise / e0,
        end_v / e0,
        end_vc / e0
    );
    // Measured: E falls between every two samples (largest change -8.0e-6
    // of E0); at the clearing time 0.111 of E0 with g_v = 1 and 4.4e-5 with
    // g_v = g_c = 1 (2500x lower).
    assert!(worst_rise < 0.0, "E rose by {:e} of E0", worst_rise / e0);
    assert!(
        (end_v / e0 - 0.111).abs() < 0.02,
        "g_v = 1 leaves {:e} of E0",
        end_v / e0
    );
    assert!(
        end_vc < 1e-4 * e0,
        "g_v = g_c = 1 leaves {:e} of E0",
        end_vc / e0
    );
    assert!(
        end_vc * 1000.0 <= end_v,
        "characteristic end {end_vc:e} not 1000x below g_v = 1 alone {end_v:e}"
    );
}

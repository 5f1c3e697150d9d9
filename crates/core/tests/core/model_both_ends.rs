//! Boundary control at both ends of a span (MODEL.md §4, "Boundary control
//! at the upstream end"): with the upstream end controlled as well, the
//! seed's energy E of the isolated string falls faster than with the
//! downstream end alone, at every speed of the chapter 6 study.

use r2r_core::simulation::Simulation;
use r2r_core::Machine;

/// Downstream and upstream gains `(g_v, g_c, g_v_up, g_c_up)`.
type Gains = (f64, f64, f64, f64);

/// E/E0 of one_span under prescribed transport at `v_star`, the seed's
/// initial velocity b0 = 0.01 c, n = 50, after the clearing time
/// L/(c-v) + L/(c+v), with the largest rise between samples (of E0).
fn energy_left(v_star: f64, g: Gains) -> (f64, f64) {
    let mut m = Machine::preset("one_span").expect("preset");
    let c = (m.parameters.T_init / m.web.mass_per_length()).sqrt();
    let v = v_star * c;
    m.parameters.r2r_coupled = false;
    m.parameters.radius_coupling = false;
    m.parameters.v0 = v;
    m.parameters.n = 50;
    let s = &mut m.spans[0];
    s.b0 = 0.01 * c;
    (s.g_v, s.g_c, s.g_v_up, s.g_c_up) = g;
    let l = s.L;
    let clearing = l / (c - v) + l / (c + v);
    let mut sim = Simulation::new(m, 0.0, 1e-6).expect("valid");
    let e0 = sim.outputs().spans[0].E;
    let (mut last, mut rise) = (e0, 0.0f64);
    for _ in 0..100 {
        sim.do_step(clearing / 100.0).expect("step");
        let e = sim.outputs().spans[0].E;
        rise = rise.max(e - last);
        last = e;
    }
    (last / e0, rise / e0)
}

#[test]
fn both_ends_drain_the_energy_faster_than_the_downstream_end() {
    for v_star in [0.1, 0.2, 0.3, 0.4, 0.5, 0.6] {
        let (down, _) = energy_left(v_star, (1.0, 1.0, 0.0, 0.0));
        let (both, rise) = energy_left(v_star, (1.0, 1.0, 1.0, 1.0));
        let (seed_down, _) = energy_left(v_star, (1.0, 0.0, 0.0, 0.0));
        let (seed_both, _) = energy_left(v_star, (1.0, 0.0, 1.0, 1.0));
        eprintln!(
            "v* = {v_star}: E/E0 characteristic downstream {down:.3e}, both {both:.3e} \
             (largest rise {rise:.1e}); g_v = 1 downstream {seed_down:.3e}, \
             with the characteristic upstream {seed_both:.3e}"
        );
        // Measured (v* = 0.1 .. 0.6): characteristic at both ends leaves
        // 8.0e-6 .. 1.2e-6 of E0, 18x .. 37x less than downstream alone
        // (2.1e-4 .. 2.9e-5).
        assert!(
            both < 1.2e-5,
            "v* = {v_star}: both ends leave {both:e} of E0"
        );
        assert!(
            both * 12.0 < down,
            "v* = {v_star}: both ends {both:e} not 12x below downstream alone {down:e}"
        );
        // Measured: the seed's g_v = 1 downstream leaves 0.67 .. 0.062 of
        // E0; the characteristic upstream end added, 2.8e-4 .. 3.2e-4
        // (2400x .. 190x less).
        assert!(
            seed_both * 100.0 < seed_down,
            "v* = {v_star}: upstream control adds too little: {seed_both:e} vs {seed_down:e}"
        );
        // The discrete E is not exactly monotone: largest rise between
        // samples measured 3.8e-5 of E0 (v* = 0.1), none from v* = 0.3.
        assert!(rise < 1e-4, "v* = {v_star}: E rose by {rise:e} of E0");
    }
}

//! Modal analysis of the discretised span (MODEL.md §10, issue 2 item 5):
//! frequencies against Wickert-Mote, purely imaginary eigenvalues, the first
//! frequency vanishing at the critical speed, mode shapes against the
//! continuum's `exp(i*k*pi*v*x)*sin(k*pi*x)`.

use r2r_core::analysis::modal::{eigenvalues, modes, SpanParameters};
use r2r_core::model::{Model, Outputs};
use r2r_core::Machine;
use std::f64::consts::PI;

/// The one_span preset at its start state with `v0 = v_star*c` (both rolls
/// at that surface speed, tension `T_init`) on `n` intervals, undamped.
fn one_span_model(v_star: f64, n: i64) -> (Model, Vec<f64>) {
    let mut machine = Machine::preset("one_span").expect("preset");
    let c = (machine.parameters.T_init / machine.web.mass_per_length()).sqrt();
    machine.parameters.v0 = v_star * c;
    machine.parameters.n = n;
    machine.web.d = 0.0;
    let model = Model::new(machine).expect("valid");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    (model, y)
}

/// The span of [`one_span_model`] as the modal analysis takes it from the model.
fn one_span(v_star: f64, n: i64) -> SpanParameters {
    let (model, y) = one_span_model(v_star, n);
    let p = SpanParameters::of_span(&model, 0.0, &y, 0).expect("span 0");
    assert!((p.v_star() - v_star).abs() < 1e-12, "v* = {}", p.v_star());
    p
}

#[test]
fn first_three_frequencies_near_wickert_mote() {
    // The grid's error: for the static string exactly 1 - sin(q)/q ~ q^2/6,
    // q = k*pi/(2n) (4.1e-5 for k = 1, n = 100); measured up to 1.55x that
    // at v* = 0.6 (5.7e-4 for k = 3). Bound: 2x.
    for v_star in [0.0, 0.3, 0.6] {
        let p = one_span(v_star, 100);
        let m = modes(&p, 3).unwrap();
        for (i, mode) in m.iter().enumerate() {
            let k = i + 1;
            let exact = p.continuum_omega(k);
            let rel = (mode.omega - exact).abs() / exact;
            let q = k as f64 * PI / (2.0 * p.n as f64);
            println!(
                "v*={v_star} k={k} omega={:.6} exact={exact:.6} rel={rel:.2e} ({:.2} of q^2/6)",
                mode.omega,
                rel / (q * q / 6.0)
            );
            assert!(
                rel < 2.0 * q * q / 6.0,
                "v*={v_star} k={k}: relative error {rel:e}"
            );
            assert!((mode.hz - mode.omega / (2.0 * PI)).abs() < 1e-12 * mode.hz);
        }
    }
}

#[test]
fn every_eigenvalue_is_purely_imaginary() {
    for v_star in [0.0, 0.3, 0.6] {
        let p = one_span(v_star, 100);
        let lambdas = eigenvalues(&p).unwrap();
        assert_eq!(lambdas.len(), 2 * 99);
        let worst = lambdas
            .iter()
            .map(|l| l.re.abs() / l.norm())
            .fold(0.0, f64::max);
        println!("v*={v_star}: max |Re|/|lambda| = {worst:.2e}");
        assert!(worst < 1e-9, "v*={v_star}: {worst:e}");
        // and they come in conjugate pairs +-i*omega
        let upper = lambdas.iter().filter(|l| l.im > 0.0).count();
        assert_eq!(upper, 99);
    }
}

#[test]
fn first_frequency_vanishes_at_the_critical_speed() {
    let mut previous = f64::INFINITY;
    for v_star in [0.9, 0.99, 0.999] {
        let p = one_span(v_star, 100);
        let first = modes(&p, 1).unwrap()[0].omega;
        let omega0 = PI * p.wave_speed() / p.L;
        println!(
            "v*={v_star}: omega_1 = {first:.3e} ({:.3e} of the static)",
            first / omega0
        );
        assert!(first < previous);
        // tends to 0 like (1 - v*^2) with a relative error that stays small:
        // measured 2.4e-4 (v* = 0.9) to 3.3e-4 (v* = 0.999), against
        // q^2/6 = 4.1e-5 (q = pi/200) at v* = 0
        let exact = p.continuum_omega(1);
        let rel = (first - exact).abs() / exact;
        println!("v*={v_star}: relative error from Wickert-Mote {rel:.2e}");
        assert!(rel < 5e-4, "v*={v_star}: {rel:e}");
        previous = first;
    }
    assert!(previous < 3e-3 * PI * one_span(0.0, 100).wave_speed());
}

#[test]
fn mode_shapes_tend_to_the_continuum_shapes() {
    // correlation |<w, phi>|/(|w||phi|) with phi_k(x) = exp(i*k*pi*v*x) sin(k*pi*x)
    for v_star in [0.0, 0.3, 0.6] {
        let p = one_span(v_star, 100);
        for (i, mode) in modes(&p, 3).unwrap().iter().enumerate() {
            let k = (i + 1) as f64;
            let (mut dot, mut nw, mut nphi) = (nalgebra::Complex::new(0.0, 0.0), 0.0, 0.0);
            for (j, w) in mode.shape.iter().enumerate() {
                let x = (j + 1) as f64 / p.n as f64;
                let phi = nalgebra::Complex::from_polar((k * PI * x).sin(), k * PI * v_star * x);
                dot += w * phi.conj();
                nw += w.norm_sqr();
                nphi += phi.norm_sqr();
            }
            let corr = dot.norm() / (nw * nphi).sqrt();
            println!("v*={v_star} k={k}: 1 - correlation = {:.2e}", 1.0 - corr);
            // measured: at most 3.0e-7 (v* = 0.6, k = 3)
            assert!(1.0 - corr < 1e-6, "v*={v_star} k={k}: {corr}");
            let max = mode.shape.iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!((max - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn air_damping_decays_every_mode() {
    // d/m = 2 1/s. Static string: Q(lambda) = lambda^2 + lambda*d/m + omega_k^2
    // on each sine mode, so lambda = -d/(2m) +- i*sqrt(omega_k^2 - (d/(2m))^2).
    let mut p = one_span(0.0, 40);
    p.d = 2.0 * p.m;
    let undamped = modes(&one_span(0.0, 40), 5).unwrap();
    for (mode, free) in modes(&p, 5).unwrap().iter().zip(&undamped) {
        assert!(
            (mode.eigenvalue.re + 1.0).abs() < 1e-9,
            "{:?}",
            mode.eigenvalue
        );
        let expected = (free.omega * free.omega - 1.0).sqrt();
        assert!((mode.omega - expected).abs() < 1e-9 * expected);
    }
    p.v = 0.4 * p.wave_speed();
    for mode in modes(&p, 5).unwrap() {
        assert!(mode.eigenvalue.re < 0.0, "{:?}", mode.eigenvalue);
    }
}

#[test]
fn span_parameters_are_the_models_at_a_perturbed_state() {
    // Rolls at different speeds and an elastic tension off T_init: the
    // analysis must see the model's transport speed (the mean surface
    // speed) and transmitted tension (MODEL.md §3), which its outputs show.
    for v_star in [0.0, 0.3, 0.6] {
        let (mut model, mut y) = one_span_model(v_star, 100);
        let lay = model.layout().clone();
        y[lay.omega(1)] = 1.02 * y[lay.omega(1)] + 0.5;
        y[lay.tension(0)] *= 0.8;
        let mut out = Outputs::default();
        model.outputs(0.0, &y, &mut out);
        let span = out.spans[0];
        let p = SpanParameters::of_span(&model, 0.0, &y, 0).expect("span 0");
        assert_eq!(p.v, span.v);
        assert_eq!(p.T, span.T);
        assert!((p.T - 0.8 * model.machine().parameters.T_init).abs() > 1e-3 * p.T);
        // one definition of v* and of the first frequency
        assert_eq!(p.v_star(), span.v_star);
        assert_eq!(p.continuum_omega(1), 2.0 * PI * span.f1);
        // the grid's first mode against the model's closed-form f1 output
        let first = modes(&p, 1).expect("modes")[0].hz;
        let rel = (first - span.f1).abs() / span.f1;
        println!(
            "v*={:.3}: grid f1 {first:.6} Hz, output f1 {:.6} Hz, rel {rel:.2e}",
            p.v_star(),
            span.f1
        );
        // measured: at most 4.1e-5 (the static string's q^2/6)
        assert!(rel < 1e-4, "v*={v_star}: {rel:e}");
    }
}

#[test]
fn span_parameters_refuse_a_slack_span_and_a_wrong_index() {
    let (model, mut y) = one_span_model(0.3, 20);
    let field = |r: Result<SpanParameters, r2r_core::analysis::ModalError>| match r {
        Err(r2r_core::analysis::ModalError::InvalidParameter { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    assert_eq!(field(SpanParameters::of_span(&model, 0.0, &y, 1)), "span");
    assert_eq!(field(SpanParameters::of_span(&model, 0.0, &y[1..], 0)), "y");
    let tension = model.layout().tension(0);
    y[tension] = -1.0;
    assert_eq!(field(SpanParameters::of_span(&model, 0.0, &y, 0)), "T");
}

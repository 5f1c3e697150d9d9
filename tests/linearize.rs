//! The linearised plant (`analysis::linearize`) against theory:
//! - prescribed transport: the poles of the string block are
//!   `analysis::modal`'s eigenvalues of the discretised span;
//! - one_span coupled: the torque-to-tension response equals the hand
//!   linearisation of MODEL.md §2-3 (docs/linearisation.md) at every
//!   frequency, and its low-frequency band the rigid-line tension division
//!   `-R1*J2/(R1^2*J2 + R2^2*J1)`;
//! - the steady state is steady (tension and speed rates 0).

use nalgebra::Complex;
use r2r_core::analysis::linearize::{linearize, steady_state, OperatingPoint};
use r2r_core::analysis::modal::{eigenvalues, SpanParameters};
use r2r_core::model::roll;
use r2r_core::solver::System;
use r2r_core::Machine;
use std::f64::consts::PI;

#[test]
fn steady_state_is_stationary() {
    for preset in ["one_span", "two_span", "uflex"] {
        let mut m = Machine::preset(preset).expect("preset");
        m.parameters.n = 10;
        // The contact points move with the winders' radii (MODEL.md §4),
        // which forces the strings: flat strings are steady only without.
        m.parameters.radius_coupling = preset != "two_span";
        let mut st = steady_state(&m, OperatingPoint { v: 1.3, T: 45.0 }).expect("steady");
        let mut f = vec![0.0; st.x.len()];
        st.model.rhs(0.0, &st.x, &mut f);
        let lay = st.model.layout().clone();
        for k in 0..lay.rolls {
            // Holding torques: |dOmega/dt| at rounding (measured 6e-12 1/s^2).
            assert!(
                f[lay.omega(k)].abs() < 1e-9,
                "{preset} roll {k}: {}",
                f[lay.omega(k)]
            );
        }
        for i in 0..lay.spans {
            assert!(
                // Measured 2.4e-9 N/s (against EA*dV/L ~ 1e7 N/s per m/s).
                f[lay.tension(i)].abs() < 1e-6,
                "{preset} span {i}: {}",
                f[lay.tension(i)]
            );
        }
        assert!((st.tensions[0] - 45.0).abs() < 1e-12);
        if !m.parameters.radius_coupling {
            assert!(f.iter().skip(2 * lay.rolls + lay.spans).all(|v| *v == 0.0));
        }
    }
}

#[test]
fn prescribed_span_poles_are_the_modal_eigenvalues() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.r2r_coupled = false;
    m.parameters.radius_coupling = false;
    m.parameters.n = 24;
    // Perturbed from round numbers: v* = 0.37.
    let (v, t) = (4.27, 33.0);
    let st = steady_state(&m, OperatingPoint { v, T: t }).expect("steady");
    let lin = linearize(&st);
    let poles = lin.poles().expect("poles");
    let web = &st.model.machine().web;
    let modal = eigenvalues(&SpanParameters {
        v,
        T: t,
        m: web.mass_per_length(),
        L: st.model.machine().spans[0].L,
        n: 24,
        d: web.d,
    })
    .expect("modal");
    let mut worst = 0.0f64;
    for lambda in &modal {
        let nearest = poles
            .iter()
            .map(|p| (p - lambda).norm())
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(nearest / lambda.norm());
    }
    // Measured 3e-13 (the string block is linear: differences exact to rounding).
    assert!(worst < 1e-9, "worst relative pole distance {worst:e}");
    // The other poles are the kinematics (angles, speeds, held tension): near 0.
    let string_like = poles.iter().filter(|p| p.im.abs() > 1e-6).count();
    assert_eq!(string_like, modal.len());
}

/// The hand linearisation of docs/linearisation.md for one_span: unknowns
/// (dOmega1, dOmega2, dT~), `dtheta = dOmega/s`; returns dT/dtau_k.
#[allow(non_snake_case)]
fn hand_response(m: &Machine, v: f64, T: f64, omega: f64, k: usize) -> Complex<f64> {
    let s = Complex::new(0.0, omega);
    let web = &m.web;
    let (ea, d, l) = (web.ea(), web.D, m.spans[0].L);
    let (r1, r2) = (m.rolls[0].R0, m.rolls[1].R0);
    let j1 = roll::inertia(
        &roll::Inertia::of(&m.rolls[0]).expect("a winder"),
        web.rho,
        r1,
    );
    let j2 = roll::inertia(
        &roll::Inertia::of(&m.rolls[1]).expect("a winder"),
        web.rho,
        r2,
    );
    let (o1, o2) = (v / r1, v / r2);
    let eps = m.parameters.friction_eps;
    let fr = |c: f64, b: f64, o: f64| c * eps * eps / (o * o + eps * eps).powf(1.5) + b;
    let (f1, f2) = (
        fr(m.rolls[0].C, m.rolls[0].b_v, o1),
        fr(m.rolls[1].C, m.rolls[1].b_v, o2),
    );
    let g = web.h / (2.0 * PI);
    // Residuals of the three equations at z = (dO1, dO2, dTe) and torque dtau.
    let residual = |z: [Complex<f64>; 3], dtau: [f64; 2]| {
        let (do1, do2, dte) = (z[0], z[1], z[2]);
        let (dr1, dr2) = (-g * do1 / s, g * do2 / s);
        let dv1 = do1 * r1 + dr1 * o1;
        let dv2 = do2 * r2 + dr2 * o2;
        let dt = dte + (dv2 - dv1) * (d / l);
        [
            do1 * s * j1 - (dt * r1 + dr1 * T + dtau[0] - do1 * f1),
            do2 * s * j2 - (-dt * r2 - dr2 * T + dtau[1] - do2 * f2),
            dte * s * l - ((dv2 - dv1) * ea + dv1 * T - dv2 * T - dt * v),
            // T_unwind = T at the operating point.
        ]
    };
    let zero = Complex::new(0.0, 0.0);
    let mut dtau = [0.0; 2];
    dtau[k] = 1.0;
    let r0 = residual([zero; 3], dtau);
    let mut mat = nalgebra::Matrix3::<Complex<f64>>::zeros();
    for c in 0..3 {
        let mut z = [zero; 3];
        z[c] = Complex::new(1.0, 0.0);
        let rc = residual(z, [0.0; 2]);
        for r in 0..3 {
            mat[(r, c)] = rc[r];
        }
    }
    let rhs = nalgebra::Vector3::new(-r0[0], -r0[1], -r0[2]);
    let z = mat.lu().solve(&rhs).expect("solvable");
    let (do1, do2, dte) = (z[0], z[1], z[2]);
    let dv1 = do1 * r1 - do1 / s * g * o1;
    let dv2 = do2 * r2 + do2 / s * g * o2;
    dte + (dv2 - dv1) * (d / l)
}

#[test]
fn one_span_tension_response_matches_the_hand_linearisation() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.n = 16;
    let (v, t) = (0.63, 37.0);
    let st = steady_state(&m, OperatingPoint { v, T: t }).expect("steady");
    let lin = linearize(&st);
    let machine = st.model.machine().clone();
    let out = lin
        .outputs
        .iter()
        .position(|n| n == "span[1].T")
        .expect("T");
    let mut worst = 0.0f64;
    for omega in [0.05, 0.3, 2.0, 30.0, 300.0, 1000.0, 3000.0] {
        let g = lin.frequency_response(omega).expect("regular");
        for (k, input) in ["unwinder.tau", "rewinder.tau"].iter().enumerate() {
            let col = lin.inputs.iter().position(|n| n == input).expect("input");
            let hand = hand_response(&machine, v, t, omega, k);
            let rel = (g[(out, col)] - hand).norm() / hand.norm();
            worst = worst.max(rel);
        }
    }
    // Central differences: measured 6e-9 worst (at 0.05 rad/s, where the
    // rewinder's response passes near a zero), 3e-11 elsewhere.
    assert!(worst < 1e-7, "worst relative deviation {worst:e}");

    // The rigid-line division of a torque between the two inertias.
    let web = &machine.web;
    let (r1, r2) = (machine.rolls[0].R0, machine.rolls[1].R0);
    let j1 = roll::inertia(
        &roll::Inertia::of(&machine.rolls[0]).expect("a winder"),
        web.rho,
        r1,
    );
    let j2 = roll::inertia(
        &roll::Inertia::of(&machine.rolls[1]).expect("a winder"),
        web.rho,
        r2,
    );
    let rigid = -r1 * j2 / (r1 * r1 * j2 + r2 * r2 * j1);
    let g = lin.frequency_response(30.0).expect("regular");
    let col = lin
        .inputs
        .iter()
        .position(|n| n == "unwinder.tau")
        .expect("input");
    let rel = (g[(out, col)] - rigid).norm() / rigid.abs();
    // Radius drift (v*h/(2*pi*R^2*w)) and inertia ((w/w_axial)^2) corrections:
    // measured 5.6e-4 at 30 rad/s (-0.43557 against -0.43556 1/m).
    assert!(rel < 5e-3, "low-frequency tension division off by {rel:e}");
}

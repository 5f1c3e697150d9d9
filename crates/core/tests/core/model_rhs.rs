//! The right-hand side and outputs of the model at chosen states, without
//! time integration: equilibria, invariants of the discretisation, the
//! control law's error dynamics, slack, and the output formulas.

use r2r_core::machine::ControlMode;
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_core::solver::System;
use r2r_core::Machine;
use std::f64::consts::PI;

/// A deterministic pseudo-random sequence in [-1, 1) (xorshift).
struct Noise(u64);
impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn holding_inputs(m: &Machine) -> InputRamp {
    let mut value = InputValues::zeros(m.rolls.len(), m.spans.len());
    let last = m.rolls.len() - 1;
    value.tau[0] = -m.rolls[0].R0 * m.parameters.T_init;
    value.tau[last] = m.rolls[last].R0 * m.parameters.T_init;
    InputRamp {
        t0: 0.0,
        value,
        rate: InputValues::zeros(m.rolls.len(), m.spans.len()),
    }
}

#[test]
fn rest_with_holding_torques_is_an_equilibrium() {
    for name in ["one_span", "two_span", "uflex"] {
        let m = Machine::preset(name).expect("preset");
        let mut model = Model::new(m.clone()).expect("valid");
        model
            .set_inputs(holding_inputs(&m))
            .expect("inputs of this machine");
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let mut dy = vec![1.0; y.len()];
        model.rhs(0.0, &y, &mut dy);
        let worst = dy.iter().fold(0.0f64, |a, d| a.max(d.abs()));
        assert!(
            worst <= 1e-12,
            "{name}: largest derivative at rest {worst:e}"
        );
    }
}

/// Fixed ends, prescribed transport: dH/dt from the right-hand side
/// vanishes (the mixed term is skew, MODEL.md §10) for any grid state.
#[test]
fn hamiltonian_rate_vanishes_on_the_grid() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.r2r_coupled = false;
    m.parameters.radius_coupling = false;
    m.parameters.n = 40;
    let web = m.web.clone();
    let (mass, t) = (web.mass_per_length(), m.parameters.T_init);
    let c2 = t / mass;
    let v = 0.5 * c2.sqrt();
    let mut model = Model::new(m.clone()).expect("valid");
    let mut ramp = holding_inputs(&m);
    ramp.value.v_ref = v;
    model.set_inputs(ramp).expect("inputs of this machine");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let b = model.layout().strings[0];
    let n = model.layout().n;
    let dx = m.spans[0].L / n as f64;
    let mut noise = Noise(0x9e3779b97f4a7c15);
    for j in 0..n - 1 {
        y[b.w + j] = 1e-3 * noise.next();
        y[b.wdot + j] = 1e-1 * noise.next();
    }
    let mut dy = vec![0.0; y.len()];
    model.rhs(0.0, &y, &mut dy);
    let w = |j: usize| {
        if j == 0 || j == n {
            0.0
        } else {
            y[b.w + j - 1]
        }
    };
    let (mut rate, mut scale) = (0.0, 0.0);
    for j in 1..n {
        let dh_dw = mass * (c2 - v * v) * (2.0 * w(j) - w(j - 1) - w(j + 1)) / dx;
        let dh_dwdot = mass * y[b.wdot + j - 1] * dx;
        let terms = [dh_dw * dy[b.w + j - 1], dh_dwdot * dy[b.wdot + j - 1]];
        rate += terms[0] + terms[1];
        scale += terms[0].abs() + terms[1].abs();
    }
    assert!(
        rate.abs() <= 1e-12 * scale,
        "dH/dt = {rate:e}, sum of |terms| {scale:e}"
    );
}

/// Summed over the spans, the tension rates telescope to the web-length
/// balance of MODEL.md §10, whatever the direction of each roll: the upwind
/// flux at a roll leaves one span and enters the next (MODEL.md §3). At the
/// ends the inflow is T_unwind*V_1 (V_1 >= 0) or T_1*V_1, the outflow
/// T_{N-1}*V_N.
#[test]
fn tension_rates_telescope() {
    for name in ["one_span", "two_span", "uflex"] {
        for pattern in 0..4u64 {
            let mut m = Machine::preset(name).expect("preset");
            m.parameters.T_unwind = 17.0;
            let mut model = Model::new(m.clone()).expect("valid");
            model
                .set_inputs(holding_inputs(&m))
                .expect("inputs of this machine");
            let mut y = vec![0.0; model.state_len()];
            model.initial_state(&mut y);
            let mut noise = Noise(12345 + pattern);
            let lay = model.layout().clone();
            for k in 0..m.rolls.len() {
                // 0: all forward, 1: all backward, 2-3: random directions
                let sign = match pattern {
                    0 => 1.0,
                    1 => -1.0,
                    _ => noise.next().signum(),
                };
                y[lay.theta(k)] = 3.0 * (1.0 + noise.next());
                y[lay.omega(k)] = sign * (1.0 + 0.1 * noise.next()) / m.rolls[k].R0;
            }
            for i in 0..m.spans.len() {
                y[lay.tension(i)] = 30.0 + 10.0 * noise.next();
            }
            let mut dy = vec![0.0; y.len()];
            model.rhs(0.0, &y, &mut dy);
            let mut out = Outputs::default();
            model.outputs(0.0, &y, &mut out);
            let ea = m.web.ea();
            let lhs: f64 = (0..m.spans.len())
                .map(|i| m.spans[i].L * dy[lay.tension(i)] / ea)
                .sum();
            let (v1, vn) = (out.rolls[0].V, out.rolls[m.rolls.len() - 1].V);
            let t_in = if v1 >= 0.0 {
                m.parameters.T_unwind
            } else {
                out.spans[0].T
            };
            let t_last = out.spans[m.spans.len() - 1].T;
            let rhs = vn - v1 + (t_in * v1 - t_last * vn) / ea;
            assert!(
                (lhs - rhs).abs() <= 1e-12 * v1.abs(),
                "{name} pattern {pattern}: sum L dT/dt/EA = {lhs:e}, balance {rhs:e}"
            );
        }
    }
}

/// Computed torque (MODEL.md §5): the speed error e = V - v_d of every
/// motor roll obeys d(J e/R)/dt = -lambda (J/R) e, in both inertia forms.
#[test]
fn computed_torque_gives_the_error_dynamics() {
    for inertia_rate_term in [false, true] {
        let mut m = Machine::preset("uflex").expect("preset");
        m.parameters.control_mode = ControlMode::SpeedRegulation;
        m.parameters.inertia_rate_term = inertia_rate_term;
        m.parameters.lambda = 7.0;
        m.rolls[2].kind = r2r_core::machine::RollKind::Driven;
        let mut model = Model::new(m.clone()).expect("valid");
        let (v_d, dv_d) = (0.8, 0.3);
        let mut ramp = holding_inputs(&m);
        ramp.value.v_ref = v_d;
        ramp.rate.v_ref = dv_d;
        ramp.value.tau.iter_mut().for_each(|t| *t = 123.0); // ignored in mode 1
        model.set_inputs(ramp).expect("inputs of this machine");
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let lay = model.layout().clone();
        let mut noise = Noise(777);
        for k in 0..m.rolls.len() {
            y[lay.theta(k)] = 40.0 * (1.0 + noise.next());
            y[lay.omega(k)] = (v_d + 0.2 * noise.next()) / m.rolls[k].R0;
        }
        for i in 0..m.spans.len() {
            y[lay.tension(i)] = 30.0 + 5.0 * noise.next();
        }
        let mut dy = vec![0.0; y.len()];
        model.rhs(0.0, &y, &mut dy);
        let mut out = Outputs::default();
        model.outputs(0.0, &y, &mut out);
        let h = m.web.h;
        for (k, roll) in m.rolls.iter().enumerate() {
            if !roll.kind.has_motor() {
                assert_eq!(out.rolls[k].tau_motor, 0.0);
                continue;
            }
            let (r, omega, j) = (out.rolls[k].R, y[lay.omega(k)], out.rolls[k].J);
            let dr = match roll.kind {
                r2r_core::machine::RollKind::Unwinder => -h * omega / (2.0 * PI),
                r2r_core::machine::RollKind::Rewinder => h * omega / (2.0 * PI),
                _ => 0.0,
            };
            let dj = if roll.kind.is_winder() {
                2.0 * PI * roll.W.unwrap() * m.web.rho * r.powi(3) * dr
            } else {
                0.0
            };
            let e = r * omega - v_d;
            let de = r * dy[lay.omega(k)] + omega * dr - dv_d;
            // d(J e/R)/dt with J held when the seed's form is not used.
            let dj_used = if inertia_rate_term { dj } else { 0.0 };
            let lhs = dj_used * e / r + j * (de / r - e * dr / (r * r));
            let rhs = -m.parameters.lambda * j / r * e;
            assert!(
                (lhs - rhs).abs() <= 1e-9 * rhs.abs().max(1e-12),
                "{}: irt {inertia_rate_term}: d(Je/R)/dt {lhs:e} vs {rhs:e}",
                roll.name
            );
        }
    }
}

/// Slack (MODEL.md §3, §4): T~ <= 0 gives T = 0, slack, and the span's
/// transverse states are held; a taut neighbour keeps moving.
#[test]
fn slack_span_holds_its_string() {
    let mut m = Machine::preset("two_span").expect("preset");
    m.spans[0].b0 = 0.1;
    m.spans[1].b0 = 0.1;
    m.spans[0].g_v = 1.0;
    let mut model = Model::new(m.clone()).expect("valid");
    model
        .set_inputs(holding_inputs(&m))
        .expect("inputs of this machine");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let lay = model.layout().clone();
    let b = lay.strings[0];
    y[b.w_end.expect("controlled end")] = 1e-4;
    y[lay.tension(0)] = -1.0;
    let mut dy = vec![0.0; y.len()];
    model.rhs(0.0, &y, &mut dy);
    let mut out = Outputs::default();
    model.outputs(0.0, &y, &mut out);
    assert_eq!(out.spans[0].T, 0.0);
    assert!(out.spans[0].slack && !out.spans[1].slack);
    assert_eq!(out.spans[0].f1, 0.0);
    let n = lay.n;
    assert!(dy[b.w..b.wdot + n - 1].iter().all(|d| *d == 0.0));
    assert_eq!(dy[b.w_end.expect("end")], 0.0);
    let b2 = lay.strings[1];
    assert!(dy[b2.w..b2.wdot + n - 1].iter().any(|d| *d != 0.0));

    // Taut elastic state but compressing faster than the damping allows:
    // the transmitted tension is clamped at 0.
    y[lay.tension(0)] = 1.0;
    y[lay.omega(0)] = 1.0 / m.rolls[0].R0; // unwinder feeds web at 1 m/s
    model.outputs(0.0, &y, &mut out);
    let expected = 1.0 + m.web.D * (0.0 - 1.0) / m.spans[0].L;
    assert!(expected < 0.0);
    assert_eq!(out.spans[0].T, 0.0);
}

/// Energy, f1, v*, interpolation and w_50_rel at a known state.
#[test]
fn outputs_follow_their_formulas() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.radius_coupling = false;
    m.parameters.v0 = 2.0;
    m.spans[0].a0 = 1e-3;
    m.spans[0].x_probe = 0.37;
    let mut model = Model::new(m.clone()).expect("valid");
    let mut ramp = holding_inputs(&m);
    ramp.value.disturbance[0] = 2e-4;
    model.set_inputs(ramp).expect("inputs of this machine");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let mut out = Outputs::default();
    model.outputs(0.0, &y, &mut out);
    let s = &out.spans[0];
    let (mass, t, l) = (m.web.mass_per_length(), m.parameters.T_init, m.spans[0].L);
    let c = (t / mass).sqrt();
    assert!((s.T - t).abs() < 1e-12 && (s.v - 2.0).abs() < 1e-12);
    assert!((s.v_star - 2.0 / c).abs() < 1e-12);
    let f1 = c / (2.0 * l) * (1.0 - (2.0 / c).powi(2));
    assert!((s.f1 - f1).abs() < 1e-12 * f1);
    // Linear interpolation between grid nodes, end nodes included.
    let n = m.parameters.n as f64;
    let node = |j: f64| {
        if j == 0.0 {
            2e-4
        } else {
            1e-3 * (PI * j / n).sin()
        }
    };
    let probe = 0.37 * n;
    let lin =
        node(probe.floor()) + (probe - probe.floor()) * (node(probe.ceil()) - node(probe.floor()));
    assert!((s.w_probe - lin).abs() < 1e-15);
    assert!((s.w_25 - 0.5 * (node(12.0) + node(13.0))).abs() < 1e-15);
    assert!((s.w_50 - 1e-3).abs() < 1e-15);
    assert!((s.w_50_rel - (1e-3 - 0.5 * (2e-4 + 0.0))).abs() < 1e-15);
    // E: transport term 0.5 m v^2 Int w_x^2 plus strain 0.5 T Int w_x^2
    // (w_t = 0), summed cell by cell.
    let mut sum = 0.0;
    for j in 0..m.parameters.n {
        let wx = (node(j as f64 + 1.0) - node(j as f64)) / (l / n);
        sum += wx * wx * (l / n);
    }
    let e = 0.5 * (mass * 4.0 + t) * sum;
    assert!((s.E - e).abs() < 1e-12 * e, "E {} vs {e}", s.E);
    // ... which for the sine alone is the continuum 0.5 (m v^2 + T) a0^2 pi^2/(2L)
    // times the cell-difference factor (sin(q)/q)^2, q = pi/(2n).
    model
        .set_inputs(holding_inputs(&m))
        .expect("inputs of this machine");
    model.outputs(0.0, &y, &mut out);
    let q = PI / (2.0 * n);
    let e_grid = 0.5 * (mass * 4.0 + t) * 1e-6 * PI * PI / (2.0 * l) * (q.sin() / q).powi(2);
    assert!((out.spans[0].E - e_grid).abs() < 1e-12 * e_grid);
    // Rolls.
    let (r, r0) = (&out.rolls[0], m.rolls[0].R0);
    assert!((r.V - 2.0).abs() < 1e-12 && (r.omega - 2.0 / r0).abs() < 1e-12);
    assert!((r.tau_motor + r0 * t).abs() < 1e-12);
}

#[test]
fn end_of_web_measures_the_nearest_winder() {
    let m = Machine::preset("one_span").expect("preset");
    let model = Model::new(m.clone()).expect("valid");
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    // The rewinder starts on its core: margin 1e-6 m.
    assert!((model.end_of_web(&y) - 1e-6).abs() < 1e-15);
    assert_eq!(model.winder_at_core(&y), None);
    // Unwind 0.11 m of radius: theta = 2 pi 0.11/h.
    let lay = model.layout();
    y[lay.theta(0)] = 2.0 * PI * 0.11 / m.web.h;
    y[lay.theta(1)] = 1.0;
    assert!((model.end_of_web(&y) - 1e-6).abs() < 1e-12);
    y[lay.theta(0)] *= 1.0001;
    assert_eq!(model.winder_at_core(&y), Some(0));
}

/// Boundary sources (MODEL.md §4): radius term, eccentricity and the
/// disturbance input, values and rates, recovered from the outputs and from
/// the accelerations of the nodes next to the ends (prescribed transport at
/// constant v, zero interior displacement and velocity).
#[test]
fn boundary_sources_and_their_rates() {
    let mut m = Machine::preset("one_span").expect("preset");
    m.parameters.r2r_coupled = false;
    m.rolls[0].e = 2e-4;
    m.rolls[1].e = 1e-4;
    m.spans[0].x_probe = 0.0;
    let v = 2.0;
    let mut model = Model::new(m.clone()).expect("valid");
    let mut ramp = holding_inputs(&m);
    ramp.t0 = 1.0;
    ramp.value.v_ref = v;
    ramp.value.disturbance[0] = 3e-4;
    ramp.rate.disturbance[0] = -0.02;
    model.set_inputs(ramp).expect("inputs of this machine");
    let lay = model.layout().clone();
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let (th0, th1) = (70.0, 130.0);
    y[lay.theta(0)] = th0;
    y[lay.theta(1)] = th1;
    let t = 1.5;
    let mut dy = vec![0.0; y.len()];
    model.rhs(t, &y, &mut dy);
    let mut out = Outputs::default();
    model.outputs(t, &y, &mut out);

    let h = m.web.h;
    let (r0_u, r0_r) = (m.rolls[0].R0, m.rolls[1].R0);
    let r_u = r0_u - h * th0 / (2.0 * PI);
    let r_r = r0_r + h * th1 / (2.0 * PI);
    let (om_u, om_r) = (v / r_u, v / r_r);
    let w0 = (r_u - r0_u) + 2e-4 * th0.sin() + (3e-4 - 0.02 * 0.5);
    let w0_rate = -h * om_u / (2.0 * PI) + 2e-4 * th0.cos() * om_u - 0.02;
    let wn = (r_r - r0_r) + 1e-4 * th1.sin();
    let wn_rate = h * om_r / (2.0 * PI) + 1e-4 * th1.cos() * om_r;
    assert!((out.spans[0].w_probe - w0).abs() < 1e-15, "w_0");
    assert!((out.rolls[0].omega - om_u).abs() < 1e-12 * om_u);
    assert!((dy[lay.theta(1)] - om_r).abs() < 1e-12 * om_r);
    // Tunable: read at each evaluation.
    let x_probe = m.parameter_ref("span[1].x_probe").expect("x_probe");
    model
        .set_parameter(x_probe, r2r_core::machine::Value::Real(1.0))
        .expect("tunable");
    model.outputs(t, &y, &mut out);
    assert!((out.spans[0].w_probe - wn).abs() < 1e-15, "w_n");
    assert!((out.spans[0].w_50_rel - (out.spans[0].w_50 - 0.5 * (w0 + wn))).abs() < 1e-18);

    let n = lay.n;
    let dx = m.spans[0].L / n as f64;
    let c2 = m.parameters.T_init / m.web.mass_per_length();
    let b = lay.strings[0];
    // wdd_1 = v*w0_rate/dx - (v^2 - c^2)*w0/dx^2 with the interior at rest.
    let got0 = (dy[b.wdot] + (v * v - c2) * w0 / (dx * dx)) * dx / v;
    let gotn = -(dy[b.wdot + n - 2] + (v * v - c2) * wn / (dx * dx)) * dx / v;
    assert!(
        (got0 - w0_rate).abs() < 1e-9 * w0_rate.abs(),
        "{got0} vs {w0_rate}"
    );
    assert!(
        (gotn - wn_rate).abs() < 1e-9 * wn_rate.abs(),
        "{gotn} vs {wn_rate}"
    );
}

/// MODEL.md §2 erratum: an unwinding roll with no tension, no torque and no
/// friction keeps its speed; the seed's d(J*Omega)/dt form spins it up by
/// -(dJ/dt)*Omega/J.
#[test]
fn inertia_forms_of_a_free_unwinder() {
    for seed_form in [false, true] {
        let mut m = Machine::preset("one_span").expect("preset");
        m.parameters.inertia_rate_term = seed_form;
        m.rolls[0].C = 0.0;
        let mut model = Model::new(m.clone()).expect("valid");
        let lay = model.layout().clone();
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        y[lay.tension(0)] = -1.0; // slack: no tension
        y[lay.omega(0)] = 10.0;
        let mut dy = vec![0.0; y.len()];
        model.rhs(0.0, &y, &mut dy);
        // MODEL.md §2 at theta = 0: J = (pi/2) W (Rc^4 (rho_r - rho) + rho R^4),
        // dJ/dt = 2 pi W rho R^3 dR/dt, dR/dt = -h Omega/(2 pi).
        let roll = &m.rolls[0];
        let (r, w, rho) = (roll.R0, roll.W.unwrap(), m.web.rho);
        let (rc, rho_r) = (roll.Rc.unwrap(), roll.rho_r.unwrap());
        let j = 0.5 * PI * w * (rc.powi(4) * (rho_r - rho) + rho * r.powi(4));
        let dj = 2.0 * PI * w * rho * r.powi(3) * (-m.web.h * 10.0 / (2.0 * PI));
        let expected = if seed_form { -dj * 10.0 / j } else { 0.0 };
        assert!(
            (dy[lay.omega(0)] - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "seed form {seed_form}: dOmega/dt {} vs {expected}",
            dy[lay.omega(0)]
        );
        if seed_form {
            assert!(expected > 0.0);
        }
    }
}

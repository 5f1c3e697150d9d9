//! The real line's model (LINES.md §1, §2, §4): the start state holds
//! still, the web-length identity with a dancer moving and winders
//! changing radius, the dancer's equilibrium tension and frequency, the
//! load cell's reading and lag, the exact Jacobian.

use nalgebra::DMatrix;
use r2r_core::geometry::rates::{relative_end_speed, span_rates, RollMotion};
use r2r_core::geometry::{tangent_span, wrap_angle, Vec2};
use r2r_core::machine::Machine;
use r2r_core::model::{roll, Model, Outputs};
use r2r_core::simulation::Simulation;
use r2r_core::solver::System;

const DANCER_LINE: &str = include_str!("../../../../modelDescription/dancer_line.toml");
const PENDULUM: &str = include_str!("../../../../modelDescription/pendulum_dancer.toml");

/// A preset's text with `edits` (`from` -> `to`, each found once).
fn line(text: &str, edits: &[(&str, &str)]) -> Machine {
    let mut t = text.to_string();
    for (from, to) in edits {
        assert_eq!(t.matches(from).count(), 1, "{from}");
        t = t.replacen(from, to, 1);
    }
    Machine::from_toml(&t).expect("machine")
}

/// The dancer's roll index and its load.
fn set_load(sim: &mut Simulation, k: usize, value: f64) {
    let mut u = sim.model().inputs().value.clone();
    u.load[k] = value;
    let rate = r2r_core::model::InputValues::zeros(u.tau.len(), u.disturbance.len());
    sim.set_inputs(u, rate).expect("inputs");
}

fn run(sim: &mut Simulation, seconds: f64, h: f64) {
    let steps = (seconds / h).round() as usize;
    for _ in 0..steps {
        sim.do_step(h).expect("step");
    }
}

#[test]
fn start_state_is_at_rest() {
    for text in [DANCER_LINE, PENDULUM] {
        let m = line(text, &[("n = 50", "n = 10")]);
        let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
        run(&mut sim, 0.5, 0.05);
        let o = sim.outputs().clone();
        // Measured: |q| 7e-15, |T - 30| 1.3e-5 at rtol 1e-6 over 1 s (n = 50).
        assert!(o.dancers[0].q.abs() < 1e-10, "q {}", o.dancers[0].q);
        for s in &o.spans {
            assert!((s.T - 30.0).abs() < 1e-4, "T {}", s.T);
        }
        assert_eq!(o.dancers[0].at_stop, 0);
    }
}

/// LINES.md §2, first check: a linear dancer whose spans run parallel to
/// its guide sets `T = (Q_in - k_d*(q - q_0) + m_g*g.u)/2` in both, at rest
/// and at constant line speed (speed-regulated winders: the dancer alone
/// sets the tension).
#[test]
fn dancer_sets_the_tension_of_its_spans() {
    for v0 in ["0.0", "0.5"] {
        let m = line(
            DANCER_LINE,
            &[
                ("n = 50", "n = 10"),
                ("control_mode = 0", "control_mode = 1"),
                ("v0 = 0.0", &format!("v0 = {v0}")),
            ],
        );
        let k = 2;
        let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
        let f = sim.model().inputs().value.load[k] + 10.0;
        set_load(&mut sim, k, f);
        run(&mut sim, 1.5, 0.05);
        let expected = (f + 2.5 * 9.81) / 2.0;
        let o = sim.outputs().clone();
        // The two spans share the load; the dancer roll's bearing friction
        // `C` (spinning at line speed) makes the leaving span's tension
        // larger by C/R (0.08 N here), so the check is on their mean.
        let (t1, t2) = (o.spans[1].T, o.spans[2].T);
        let rel = ((t1 + t2) / 2.0 - expected).abs() / expected;
        // Measured: 5.5e-12 at rest, 2.9e-7 at 0.5 m/s (rtol 1e-8, 1.5 s).
        assert!(rel < 3e-6, "v0 {v0}: T {t1}, {t2} against {expected}");
        let friction = if v0 == "0.0" { 0.0 } else { 0.004 / 0.05 };
        // Measured: 1.7e-7 at rest, 4e-10 off C/R at 0.5 m/s.
        assert!(((t2 - t1) - friction).abs() < 2e-6, "v0 {v0}: {t2} - {t1}");
        assert!(o.dancers[0].q > 0.0, "the dancer moved down");
    }
}

/// LINES.md §2, second check: with the rolls either side held, the
/// dancer's small free oscillations have `f = sqrt((k_d + sum EA*(dL/dq)^2/L)/M)/(2 pi)`;
/// the exact linearisation is the Jacobian's eigenvalue.
#[test]
fn dancer_frequency_from_the_jacobian() {
    let m = line(
        DANCER_LINE,
        &[
            ("n = 50", "n = 10"),
            ("control_mode = 0", "control_mode = 1"),
            (
                "name = \"idler1\"\nkind = \"idler\"",
                "name = \"idler1\"\nkind = \"driven\"",
            ),
            (
                "name = \"idler2\"\nkind = \"idler\"",
                "name = \"idler2\"\nkind = \"driven\"",
            ),
        ],
    );
    let web = m.web.clone();
    let mut model = Model::new(m).expect("model");
    model.hold_start_inputs(0.0);
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let line = model.line().expect("geometry").clone();
    let d = &line.dancers[0];
    let rate = d.guide.centre_rate(0.0);
    // dL_i/dq: the span's stretch per unit q, signed toward the dancer.
    let stiffness: f64 = [(1usize, 1.0), (2, -1.0)]
        .iter()
        .map(|&(i, toward)| {
            let s = &line.reference[i];
            let e = s.direction.dot(rate) * toward;
            web.ea() * e * e / s.length
        })
        .sum();
    let omega = (stiffness / d.dynamics.inertia).sqrt();
    let mut a = DMatrix::zeros(y.len(), y.len());
    model.state_jacobian(0.0, &y, &mut a);
    let eig = a.complex_eigenvalues();
    let nearest = eig
        .iter()
        .map(|l| l.im.abs())
        .min_by(|p, q| (p - omega).abs().total_cmp(&(q - omega).abs()))
        .expect("eigenvalues");
    let rel = (nearest - omega).abs() / omega;
    // Measured: 6.9e-4 (the formula neglects T/L and the roll's spin);
    // LINES.md asks 1 %.
    assert!(rel < 0.01, "omega {nearest} against {omega} ({rel})");
}

/// The web's length (LINES.md §1 check) as rates at one state: the spans'
/// unstretched lengths plus the wraps' change only by what the winders
/// exchange. Computed from the geometry here, independently of the model.
fn length_identity(model: &mut Model, t: f64, y: &[f64]) -> (f64, f64) {
    let m = model.machine().clone();
    let line = model.line().expect("geometry").clone();
    let (ea, h) = (m.web.ea(), m.web.h);
    let lay = model.layout().clone();
    let mut dy = vec![0.0; y.len()];
    model.rhs(t, y, &mut dy);
    let nr = m.rolls.len();
    let mut circles = Vec::new();
    let mut motions = Vec::new();
    let mut speeds = Vec::new();
    for k in 0..nr {
        let r = roll::radius(&m.rolls[k], h, y[lay.theta(k)]);
        let omega = y[lay.omega(k)];
        let (q, qd, cr) = match line.dancer_of[k] {
            Some(d) => {
                let at = lay.dancers[d];
                (y[at], y[at + 1], line.dancers[d].guide.centre_rate(y[at]))
            }
            None => (0.0, 0.0, Vec2::cst(0.0, 0.0)),
        };
        circles.push(line.circle(k, r, q));
        motions.push(RollMotion {
            velocity: cr.scale(qd),
            radius_rate: roll::radius_rate(&m.rolls[k], h, omega),
        });
        speeds.push(r * omega);
    }
    let mut spans_rate = 0.0;
    let mut wraps_rate = 0.0;
    let mut rates = Vec::new();
    let mut tensions = Vec::new();
    let mut ends = Vec::new();
    for i in 0..m.spans.len() {
        let s = tangent_span(&circles[i], &circles[i + 1], i).expect("span");
        let r = span_rates(
            &s,
            &circles[i],
            &circles[i + 1],
            &motions[i],
            &motions[i + 1],
        );
        let elastic = y[lay.tension(i)];
        // d/dt [L*(1 - T~/EA)]
        spans_rate += r.length_rate * (1.0 - elastic / ea) - s.length * dy[lay.tension(i)] / ea;
        tensions.push(model.span_tension(t, i, y));
        ends.push((
            relative_end_speed(speeds[i], &circles[i], r.angle_rate),
            relative_end_speed(speeds[i + 1], &circles[i + 1], r.angle_rate),
        ));
        rates.push(r);
    }
    for k in 1..nr - 1 {
        let beta_rate = (rates[k].angle_rate - rates[k - 1].angle_rate) * circles[k].sense.sign();
        wraps_rate += (1.0 - tensions[k - 1] / ea) * circles[k].radius * beta_rate;
    }
    let exchanged = ends[0].0 * (1.0 - m.parameters.T_unwind / ea)
        - ends[nr - 2].1 * (1.0 - tensions[nr - 2] / ea);
    (
        spans_rate + wraps_rate - exchanged,
        exchanged.abs() + speeds[0].abs(),
    )
}

/// LINES.md §1 and §2's third check: a step of the dancer's load on a
/// running line (winders changing radius) moves the dancer to its new
/// equilibrium, and the web-length identity holds at every state on the way.
#[test]
fn web_length_identity_with_the_dancer_moving() {
    for (text, k) in [(DANCER_LINE, 2), (PENDULUM, 2)] {
        let m = line(
            text,
            &[
                ("n = 50", "n = 10"),
                ("control_mode = 0", "control_mode = 1"),
                ("v0 = 0.0", "v0 = 1.0"),
            ],
        );
        let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
        let f = sim.model().inputs().value.load[k];
        set_load(&mut sim, k, f * 1.2);
        let mut model = sim.model().clone();
        let mut worst: f64 = 0.0;
        let mut moved: f64 = 0.0;
        for _ in 0..40 {
            sim.do_step(0.01).expect("step");
            let (residual, scale) = length_identity(&mut model, sim.time(), sim.state());
            worst = worst.max(residual.abs() / scale);
            moved = moved.max(sim.outputs().dancers[0].q.abs());
        }
        // The identity holds to rounding. The winders
        // hold their speed, so the load step moves the dancer only by the
        // web's stretch (1.8e-6 m, 7.6e-6 rad for the pendulum). Measured
        // residual: 3.9e-16 of the exchanged rate.
        assert!(worst < 1e-14, "identity residual {worst}");
        assert!(moved > 1e-7, "the dancer moved {moved}");
    }
}

/// LINES.md §4: with equal tensions either side `|F_web| = 2*T*sin(beta/2)`,
/// and the indicator reads T.
#[test]
fn load_cell_reads_the_wrap() {
    let m = line(DANCER_LINE, &[("n = 50", "n = 10")]);
    let mut model = Model::new(m).expect("model");
    model.hold_start_inputs(0.0);
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let mut o = Outputs::default();
    model.outputs(0.0, &y, &mut o);
    let line = model.line().expect("geometry").clone();
    let k = line.cells[0].roll;
    let beta = wrap_angle(
        line.reference[k - 1].direction,
        line.reference[k].direction,
        line.senses[k].sign(),
    );
    let c = o.load_cells[0];
    let expected = 2.0 * 30.0 * (beta / 2.0).sin();
    let force = (c.F_x * c.F_x + c.F_y * c.F_y).sqrt();
    // Measured: 1.5e-16 relative, T_ind exact.
    assert!(
        (force - expected).abs() < 1e-14 * expected,
        "{force} against {expected}"
    );
    assert!((c.T_ind - 30.0).abs() < 1e-12, "T_ind {}", c.T_ind);
}

/// LINES.md §4: the cell's lag is first order with time constant tau_lc:
/// a reading off the force by e0 decays as e0*exp(-t/tau_lc) (RK4 here on
/// the model's right-hand side, the line otherwise at rest).
#[test]
fn load_cell_lag_has_its_time_constant() {
    let m = line(DANCER_LINE, &[("n = 50", "n = 10")]);
    let tau = m.rolls[3].tau_lc.expect("lag");
    let mut model = Model::new(m).expect("model");
    model.hold_start_inputs(0.0);
    let mut y = vec![0.0; model.state_len()];
    model.initial_state(&mut y);
    let at = model.layout().cells[0].expect("lag state");
    let f0 = y[at];
    y[at] = f0 - 10.0;
    let (steps, h) = (1000, tau / 1000.0);
    let len = y.len();
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
        vec![0.0; len],
    );
    let mut t = 0.0;
    for _ in 0..steps {
        model.rhs(t, &y, &mut k1);
        (0..len).for_each(|j| tmp[j] = y[j] + 0.5 * h * k1[j]);
        model.rhs(t + 0.5 * h, &tmp, &mut k2);
        (0..len).for_each(|j| tmp[j] = y[j] + 0.5 * h * k2[j]);
        model.rhs(t + 0.5 * h, &tmp, &mut k3);
        (0..len).for_each(|j| tmp[j] = y[j] + h * k3[j]);
        model.rhs(t + h, &tmp, &mut k4);
        (0..len).for_each(|j| y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
        t += h;
    }
    let ratio = (f0 - y[at]) / 10.0;
    let expected = (-1.0f64).exp();
    // Measured: 2.8e-16.
    assert!(
        (ratio - expected).abs() < 1e-13,
        "{ratio} against {expected}"
    );
}

/// The Jacobian through the line's terms is exact: its columns against
/// central differences of the right-hand side at a moving state.
#[test]
fn jacobian_matches_differences_on_a_moving_line() {
    for text in [DANCER_LINE, PENDULUM] {
        let m = line(
            text,
            &[
                ("n = 50", "n = 6"),
                ("control_mode = 0", "control_mode = 1"),
                ("v0 = 0.0", "v0 = 1.0"),
            ],
        );
        let mut sim = Simulation::new(m, 0.0, 1e-8).expect("sim");
        let k = 2;
        let f = sim.model().inputs().value.load[k];
        set_load(&mut sim, k, f * 1.2);
        run(&mut sim, 0.05, 0.01);
        let mut model = sim.model().clone();
        let y = sim.state().to_vec();
        let t = sim.time();
        let len = y.len();
        let mut a = DMatrix::zeros(len, len);
        model.state_jacobian(t, &y, &mut a);
        let scales = model.abs_tolerances(1.0);
        let (mut yp, mut ym) = (y.clone(), y.clone());
        let (mut fp, mut fm) = (vec![0.0; len], vec![0.0; len]);
        let mut fd = DMatrix::zeros(len, len);
        for c in 0..len {
            let hc = 1e-3 * scales[c].max(y[c].abs() * 1e-6);
            yp[c] = y[c] + hc;
            ym[c] = y[c] - hc;
            model.rhs(t, &yp, &mut fp);
            model.rhs(t, &ym, &mut fm);
            yp[c] = y[c];
            ym[c] = y[c];
            for r in 0..len {
                fd[(r, c)] = (fp[r] - fm[r]) / (2.0 * hc);
            }
        }
        // Each entry against its row's size (an entry far below the row's
        // largest is differenced from noise).
        let mut worst: f64 = 0.0;
        for r in 0..len {
            let row = (0..len)
                .map(|c| a[(r, c)].abs() * scales[c])
                .fold(0.0, f64::max);
            for c in 0..len {
                let e = (a[(r, c)] - fd[(r, c)]).abs() * scales[c] / row.max(1e-300);
                worst = worst.max(e);
            }
        }
        // Measured: 9.6e-11 for both dancers (differences' own error).
        assert!(worst < 1e-9, "Jacobian against differences: {worst}");
    }
}

//! Exact derivatives of the right-hand side and the outputs
//! (`model::derivatives`): against a sixth-order central difference of the
//! f64 model on every preset at perturbed, moving, tensioned, vibrating
//! states, against hand-derived entries of the tension and string
//! equations, and the compressed Jacobians against column-by-column ones.

use r2r_core::machine::{ControlMode, StringModel};
use r2r_core::model::{Direction, InputRamp, InputValues, Model, Outputs};
use r2r_core::solver::System;
use r2r_core::Machine;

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

/// How the machine runs at the test point.
#[derive(Debug, Clone, Copy)]
enum Mode {
    /// External torques (`control_mode = 0`).
    Torques,
    /// Speed regulation (`control_mode = 1`) during a `v_ref` ramp.
    Regulated,
    /// Prescribed transport (`r2r_coupled = false`).
    Prescribed,
}

const MODES: [Mode; 3] = [Mode::Torques, Mode::Regulated, Mode::Prescribed];
const PRESETS: [&str; 3] = ["one_span", "two_span", "uflex"];

/// Every preset in every mode on the grid and on the modal string.
fn cases() -> impl Iterator<Item = (&'static str, Mode, StringModel)> {
    StringModel::ALL.into_iter().flat_map(|string| {
        PRESETS
            .into_iter()
            .flat_map(move |name| MODES.into_iter().map(move |mode| (name, mode, string)))
    })
}

/// A model at a perturbed operating point: rolls turning at about 1 m/s
/// surface speed and at random angles (eccentric first roll), tensions
/// 30 N +- 20 %, every string displaced and moving, air damping, boundary control on
/// the last span, inputs with values and rates, `t0 = t` so that values
/// and rates are independent directions.
fn operating_point(name: &str, mode: Mode, n: i64, seed: u64) -> (Model, f64, Vec<f64>) {
    operating_point_as(name, mode, n, seed, StringModel::Grid)
}

/// [`operating_point`] with the strings of `string_model` (`K = 6` modes
/// for the modal string).
fn operating_point_as(
    name: &str,
    mode: Mode,
    n: i64,
    seed: u64,
    string_model: StringModel,
) -> (Model, f64, Vec<f64>) {
    let mut m = Machine::preset(name).expect("preset");
    m.parameters.n = n;
    m.parameters.string_model = string_model;
    m.parameters.K = 6;
    m.parameters.control_mode = if matches!(mode, Mode::Regulated) {
        ControlMode::SpeedRegulation
    } else {
        ControlMode::ExternalTorque
    };
    m.parameters.r2r_coupled = !matches!(mode, Mode::Prescribed);
    m.rolls[0].e = 2e-4;
    m.web.d = 0.02;
    let last = m.spans.len() - 1;
    m.spans[last].g_v = 0.8;
    m.spans[last].g_c = 0.3;
    // Upstream control on the first span (on one_span both ends of one span).
    m.spans[0].g_v_up = 0.4;
    m.spans[0].g_c_up = 1.1;
    m.spans[0].x_probe = 0.37;
    let mut model = Model::new(m.clone()).expect("valid");
    let (nr, ns) = (m.rolls.len(), m.spans.len());
    let mut noise = Noise(0x9e3779b97f4a7c15 ^ seed);
    let t = 0.4;
    let mut value = InputValues::zeros(nr, ns);
    let mut rate = InputValues::zeros(nr, ns);
    for k in 0..nr {
        value.tau[k] = 2.0 * noise.next();
        rate.tau[k] = noise.next();
    }
    for i in 0..ns {
        value.disturbance[i] = 1e-4 * noise.next();
        rate.disturbance[i] = 1e-3 * noise.next();
    }
    value.v_ref = 1.0 + 0.1 * noise.next();
    rate.v_ref = 0.5;
    model
        .set_inputs(InputRamp { t0: t, value, rate })
        .expect("inputs of this machine");
    let lay = model.layout().clone();
    let mut y = vec![0.0; model.state_len()];
    for (k, roll) in m.rolls.iter().enumerate() {
        y[lay.theta(k)] = 4.0 * noise.next();
        y[lay.omega(k)] = (1.0 + 0.05 * noise.next()) / roll.R0;
    }
    for i in 0..ns {
        y[lay.tension(i)] = 30.0 * (1.0 + 0.2 * noise.next());
    }
    for b in &lay.strings {
        for j in 0..lay.nodes() {
            y[b.w + j] = 1e-3 * noise.next();
            y[b.wdot + j] = 0.1 * noise.next();
        }
        if let Some(e) = b.w_end {
            y[e] = 1e-3 * noise.next();
        }
        if let Some(e) = b.w_start {
            y[e] = 1e-3 * noise.next();
        }
    }
    (model, t, y)
}

/// A random direction with every state and input at its own scale.
fn random_direction(model: &Model, y: &[f64], seed: u64) -> Direction {
    let mut noise = Noise(seed);
    let mut dir = model.zero_direction();
    let lay = model.layout().clone();
    for (d, x) in dir.states.iter_mut().zip(y) {
        *d = (0.1 * x.abs() + 1e-4) * noise.next();
    }
    for k in 0..lay.rolls {
        dir.states[lay.theta(k)] = noise.next();
    }
    for v in dir.inputs.tau.iter_mut() {
        *v = 0.3 * noise.next();
    }
    for v in dir.inputs.disturbance.iter_mut() {
        *v = 1e-5 * noise.next();
    }
    dir.inputs.v_ref = 0.05 * noise.next();
    for v in dir.input_rates.disturbance.iter_mut() {
        *v = 1e-4 * noise.next();
    }
    dir.input_rates.v_ref = 0.05 * noise.next();
    dir
}

/// The model moved by `s` along `dir`: state and input ramp.
fn moved(model: &Model, y: &[f64], dir: &Direction, s: f64) -> (Model, Vec<f64>) {
    let mut m = model.clone();
    let mut ramp = model.inputs().clone();
    let add = |a: &mut Vec<f64>, d: &[f64]| a.iter_mut().zip(d).for_each(|(a, d)| *a += s * d);
    add(&mut ramp.value.tau, &dir.inputs.tau);
    add(&mut ramp.value.disturbance, &dir.inputs.disturbance);
    add(&mut ramp.rate.tau, &dir.input_rates.tau);
    add(&mut ramp.rate.disturbance, &dir.input_rates.disturbance);
    ramp.value.v_ref += s * dir.inputs.v_ref;
    ramp.rate.v_ref += s * dir.input_rates.v_ref;
    m.set_inputs(ramp).expect("inputs of this machine");
    let y2 = y.iter().zip(&dir.states).map(|(x, d)| x + s * d).collect();
    (m, y2)
}

/// Sixth-order central difference of `f` along `dir`, step `h`.
fn central_difference(
    model: &Model,
    y: &[f64],
    dir: &Direction,
    h: f64,
    f: impl Fn(&mut Model, &[f64]) -> Vec<f64>,
) -> Vec<f64> {
    let weights = [(1.0, 45.0), (2.0, -9.0), (3.0, 1.0)];
    let mut d = vec![];
    for (k, w) in weights {
        let (mut mp, yp) = moved(model, y, dir, k * h);
        let (mut mm, ym) = moved(model, y, dir, -k * h);
        let (fp, fm) = (f(&mut mp, &yp), f(&mut mm, &ym));
        d.resize(fp.len(), 0.0);
        for ((d, p), m) in d.iter_mut().zip(&fp).zip(&fm) {
            *d += w * (p - m) / (60.0 * h);
        }
    }
    d
}

fn rhs_of(model: &mut Model, t: f64, y: &[f64]) -> Vec<f64> {
    let mut dy = vec![0.0; y.len()];
    model.rhs(t, y, &mut dy);
    dy
}

fn outputs_of(model: &mut Model, t: f64, y: &[f64]) -> Vec<f64> {
    let mut out = Outputs::default();
    model.outputs(t, y, &mut out);
    let mut flat = vec![0.0; model.output_len()];
    Model::flatten_outputs(&out, &mut flat);
    flat
}

/// Row blocks of the state vector that share a unit: angles, speeds,
/// tensions, and each span's displacements, velocities and end node.
fn state_blocks(model: &Model) -> Vec<(String, Vec<usize>)> {
    let lay = model.layout();
    let mut blocks = vec![
        (
            "theta".to_string(),
            (0..lay.rolls).map(|k| lay.theta(k)).collect(),
        ),
        (
            "omega".to_string(),
            (0..lay.rolls).map(|k| lay.omega(k)).collect(),
        ),
        (
            "tension".to_string(),
            (0..lay.spans).map(|i| lay.tension(i)).collect(),
        ),
    ];
    for (i, b) in lay.strings.iter().enumerate() {
        blocks.push((format!("span {i} w"), (b.w..b.w + lay.nodes()).collect()));
        blocks.push((
            format!("span {i} wdot"),
            (b.wdot..b.wdot + lay.nodes()).collect(),
        ));
        if let Some(e) = b.w_end {
            blocks.push((format!("span {i} w_n"), vec![e]));
        }
        if let Some(e) = b.w_start {
            blocks.push((format!("span {i} z_0"), vec![e]));
        }
    }
    blocks
}

/// Largest `|a - b|` over a block relative to the block's largest `|b|`.
fn block_error(a: &[f64], b: &[f64], rows: &[usize]) -> f64 {
    let scale = rows.iter().map(|&r| b[r].abs()).fold(0.0, f64::max);
    let diff = rows
        .iter()
        .map(|&r| (a[r] - b[r]).abs())
        .fold(0.0, f64::max);
    if scale == 0.0 {
        diff
    } else {
        diff / scale
    }
}

#[test]
fn rhs_jvp_matches_a_sixth_order_difference() {
    let mut worst: f64 = 0.0;
    for (name, mode, string) in cases() {
        {
            let (mut model, t, y) = operating_point_as(name, mode, 20, 1, string);
            let dir = random_direction(&model, &y, 7);
            let (mut dy, mut jvp) = (vec![0.0; y.len()], vec![0.0; y.len()]);
            model.rhs_jvp(t, &y, &dir, &mut dy, &mut jvp);
            let fd = central_difference(&model, &y, &dir, 1e-2, |m, y| rhs_of(m, t, y));
            let f64_dy = rhs_of(&mut model, t, &y);
            for (block, rows) in state_blocks(&model) {
                let e = block_error(&jvp, &fd, &rows);
                worst = worst.max(e);
                assert!(
                    e <= 1e-7,
                    "{name} {mode:?} {string:?} {block}: jvp vs difference {e:e}"
                );
                // The dual's real part is the f64 right-hand side up to the
                // reciprocal-based division of num-dual.
                let e = block_error(&dy, &f64_dy, &rows);
                assert!(
                    e <= 1e-14,
                    "{name} {mode:?} {string:?} {block}: real part {e:e}"
                );
            }
        }
    }
    eprintln!("largest block error of the rhs jvp: {worst:e}");
}

#[test]
fn outputs_jvp_matches_a_sixth_order_difference() {
    let mut worst: f64 = 0.0;
    for (name, mode, string) in cases() {
        {
            let (mut model, t, y) = operating_point_as(name, mode, 20, 2, string);
            let dir = random_direction(&model, &y, 11);
            let (mut out, mut d_out) = (Outputs::default(), Outputs::default());
            model.outputs_jvp(t, &y, &dir, &mut out, &mut d_out);
            let mut jvp = vec![0.0; model.output_len()];
            Model::flatten_outputs(&d_out, &mut jvp);
            let fd = central_difference(&model, &y, &dir, 1e-2, |m, y| outputs_of(m, t, y));
            let value = outputs_of(&mut model, t, &y);
            let mut flat = vec![0.0; value.len()];
            Model::flatten_outputs(&out, &mut flat);
            for (r, label) in model.output_names().iter().enumerate() {
                let scale = fd[r].abs().max(jvp[r].abs());
                // Measured: largest 8.6e-10 (roundoff of the difference).
                let e = (jvp[r] - fd[r]).abs() / if scale > 0.0 { scale } else { 1.0 };
                worst = worst.max(e);
                assert!(
                    e <= 1e-7,
                    "{name} {mode:?} {string:?} {label}: jvp {} vs difference {}",
                    jvp[r],
                    fd[r]
                );
                let e = (flat[r] - value[r]).abs() / value[r].abs().max(f64::MIN_POSITIVE);
                assert!(
                    e <= 1e-14,
                    "{name} {mode:?} {string:?} {label}: real part {e:e}"
                );
            }
        }
    }
    eprintln!("largest relative error of the outputs jvp: {worst:e}");
}

/// `one_span` under external torques, MODEL.md §3 worked by hand:
/// `L*dT~/dt = EA*(V_1 - V_0) + T_unwind*V_0 - T*V_1`,
/// `T = T~ + D*(V_1 - V_0)/L`, `V_k = R_k*Omega_k`, all speeds positive.
#[test]
fn tension_equation_derivatives_are_those_worked_by_hand() {
    let (mut model, t, y) = operating_point("one_span", Mode::Torques, 10, 3);
    let m = model.machine().clone();
    let lay = model.layout().clone();
    let jac = model.jacobian(t, &y);
    let mut out = Outputs::default();
    model.outputs(t, &y, &mut out);
    let (l, ea, damping) = (m.spans[0].L, m.web.ea(), m.web.D);
    let (v1, r1, tension) = (out.rolls[1].V, out.rolls[1].R, out.spans[0].T);
    let row = lay.tension(0);
    // d/dT~: only the outflow carries T; dual arithmetic does the same
    // operations, so the entry is bitwise the hand value.
    assert_eq!(jac.a[(row, lay.tension(0))], -v1 / l);
    // d/dOmega_1 (the rewinder's radius depends on theta only).
    let by_hand = (ea * r1 - (damping * r1 / l * v1 + tension * r1)) / l;
    let entry = jac.a[(row, lay.omega(1))];
    assert!(
        (entry - by_hand).abs() <= 1e-14 * by_hand.abs(),
        "dT~/dOmega_1 {entry} by hand {by_hand}"
    );
    // d(dtheta/dt)/dOmega and d(w_j)/d(wdot_j) are exactly 1.
    assert_eq!(jac.a[(lay.theta(1), lay.omega(1))], 1.0);
    let b = lay.strings[0];
    assert_eq!(jac.a[(b.w + 3, b.wdot + 3)], 1.0);
}

/// The string rows, MODEL.md §4: `wdd_j` depends on its neighbours through
/// `slope = -(dv/dt + (d/m)*v)/(2dx)`, `mixed = -2v/(2dx)`,
/// `curvature = (c^2 - v^2)/dx^2` and the air damping `d/m`; the
/// upstream disturbance enters node 1 as `w_0` does (and, on a span with
/// upstream control, through the rate of `w_0`).
#[test]
fn string_rows_are_the_stencil_coefficients() {
    for mode in MODES {
        let (mut model, t, y) = operating_point("two_span", mode, 16, 4);
        let m = model.machine().clone();
        let lay = model.layout().clone();
        let jac = model.jacobian(t, &y);
        let mut out = Outputs::default();
        model.outputs(t, &y, &mut out);
        let mut dy = vec![0.0; y.len()];
        model.rhs(t, &y, &mut dy);
        let (n, mass) = (lay.n, m.web.mass_per_length());
        for i in 0..lay.spans {
            let b = lay.strings[i];
            let dx = m.spans[i].L / n as f64;
            let (v, c2) = (out.spans[i].v, out.spans[i].T / mass);
            let rate = |k: usize| match mode {
                Mode::Prescribed => model.inputs().rate.v_ref,
                _ => {
                    out.rolls[k].R * dy[lay.omega(k)]
                        + out.rolls[k].omega * {
                            // dR/dt of winders: one thickness per turn.
                            let r = &m.rolls[k];
                            let sign = match r.kind {
                                r2r_core::machine::RollKind::Unwinder => -1.0,
                                r2r_core::machine::RollKind::Rewinder => 1.0,
                                _ => 0.0,
                            };
                            sign * m.web.h * out.rolls[k].omega / (2.0 * std::f64::consts::PI)
                        }
                }
            };
            let dv = 0.5 * (rate(i) + rate(i + 1));
            let damping = m.web.d / mass;
            let slope = -(dv + damping * v) / (2.0 * dx);
            let mixed = -2.0 * v / (2.0 * dx);
            let curvature = (c2 - v * v) / (dx * dx);
            let j = n / 2;
            let row = b.wdot + j - 1;
            let expected = [
                (b.w + j - 2, curvature - slope),
                (b.w + j - 1, -2.0 * curvature),
                (b.w + j, curvature + slope),
                (b.wdot + j - 2, -mixed),
                (b.wdot + j - 1, -damping),
                (b.wdot + j, mixed),
            ];
            for (col, value) in expected {
                let entry = jac.a[(row, col)];
                assert!(
                    (entry - value).abs() <= 1e-14 * value.abs(),
                    "{mode:?} span {i} column {col}: {entry} by hand {value}"
                );
            }
            // Disturbance of span i: the upstream end node w_0 of node 1,
            // and through w_0 the rate k*(w_1 - w_0)/dx of upstream control.
            let col = lay.rolls + i;
            let entry = jac.b[(b.wdot, col)];
            let sp = &m.spans[i];
            let k = if sp.has_upstream_control() {
                (sp.g_c_up * c2.sqrt() - sp.g_v_up * v).max(0.0)
            } else {
                0.0
            };
            let value = curvature - slope + mixed * k / dx;
            assert!(
                (entry - value).abs() <= 1e-14 * value.abs(),
                "{mode:?} span {i} d wdd_1/d disturbance {entry} by hand {value}"
            );
        }
    }
}

/// The compressed Jacobians against one dual evaluation per column, and
/// the JVP against `A*dx + B*du`.
#[test]
fn compressed_jacobians_equal_column_by_column() {
    for (name, mode, string) in cases() {
        {
            let (mut model, t, y) = operating_point_as(name, mode, 11, 5, string);
            let len = y.len();
            let jac = model.jacobian(t, &y);
            let mut a = nalgebra::DMatrix::zeros(0, 0);
            let evaluations = model.state_jacobian(t, &y, &mut a);
            let lay = model.layout().clone();
            // The grid's stencil: 6 colours; the modal string: one per
            // offset in the widest span block.
            let widest = lay
                .strings
                .iter()
                .map(|b| {
                    b.w_start
                        .or(b.w_end)
                        .map_or(2 * lay.nodes(), |e| e + 1 - b.w)
                })
                .max()
                .unwrap_or(0);
            let colours = if lay.modes.is_some() { widest } else { 6 };
            assert_eq!(evaluations, 2 * lay.rolls + lay.spans + colours);
            // The sparse form: each entry once, the values of the dense one.
            let mut seen = std::collections::HashSet::new();
            model.state_jacobian_entries(t, &y, |r, c, v| {
                assert!(seen.insert((r, c)), "{name} {mode:?} ({r}, {c}) twice");
                assert_eq!(v, a[(r, c)], "{name} {mode:?} entry ({r}, {c})");
            });
            let (mut dy, mut col) = (vec![0.0; len], vec![0.0; len]);
            let (mut out, mut d_out) = (Outputs::default(), Outputs::default());
            let mut d_flat = vec![0.0; model.output_len()];
            for c in 0..len + model.input_len() {
                let mut dir = model.zero_direction();
                let (dense_a, dense_c) = if c < len {
                    dir.states[c] = 1.0;
                    (jac.a.column(c), jac.c.column(c))
                } else {
                    let k = c - len;
                    let (nr, ns) = (lay.rolls, lay.spans);
                    match k {
                        k if k < nr => dir.inputs.tau[k] = 1.0,
                        k if k < nr + ns => dir.inputs.disturbance[k - nr] = 1.0,
                        k if k == nr + ns => dir.inputs.v_ref = 1.0,
                        k if k < nr + 2 * ns + 1 => {
                            dir.input_rates.disturbance[k - nr - ns - 1] = 1.0
                        }
                        _ => dir.input_rates.v_ref = 1.0,
                    }
                    (jac.b.column(k), jac.d.column(k))
                };
                model.rhs_jvp(t, &y, &dir, &mut dy, &mut col);
                model.outputs_jvp(t, &y, &dir, &mut out, &mut d_out);
                Model::flatten_outputs(&d_out, &mut d_flat);
                for r in 0..len {
                    assert_eq!(col[r], dense_a[r], "{name} {mode:?} A/B ({r}, {c})");
                    if c < len {
                        assert_eq!(col[r], a[(r, c)], "{name} {mode:?} banded A ({r}, {c})");
                    }
                }
                for (r, v) in d_flat.iter().enumerate() {
                    assert_eq!(*v, dense_c[r], "{name} {mode:?} C/D ({r}, {c})");
                }
            }
            // The JVP along a random direction is A*dx + B*du.
            let dir = random_direction(&model, &y, 13);
            model.rhs_jvp(t, &y, &dir, &mut dy, &mut col);
            let mut du = vec![];
            du.extend(&dir.inputs.tau);
            du.extend(&dir.inputs.disturbance);
            du.push(dir.inputs.v_ref);
            du.extend(&dir.input_rates.disturbance);
            du.push(dir.input_rates.v_ref);
            let dx = nalgebra::DVector::from_column_slice(&dir.states);
            let du = nalgebra::DVector::from_vec(du);
            let product = &jac.a * dx + &jac.b * du;
            for (block, rows) in state_blocks(&model) {
                let e = block_error(product.as_slice(), &col, &rows);
                assert!(
                    e <= 1e-13,
                    "{name} {mode:?} {string:?} {block}: A*dx + B*du vs jvp {e:e}"
                );
            }
        }
    }
}

/// A slack span's strings are held and its tension clamped at 0: every
/// derivative of its rows is 0, as the f64 branch taken is constant; a
/// span whose Kelvin-Voigt term pulls the tension below 0 while `T~ > 0`
/// transmits none, and its tension output has zero derivative.
#[test]
fn slack_branches_have_the_derivative_of_the_branch_taken() {
    let (mut model, t, mut y) = operating_point("two_span", Mode::Torques, 10, 6);
    let lay = model.layout().clone();
    y[lay.tension(0)] = -0.5;
    let m = model.machine().clone();
    // Span 2: T~ = 1 N, but the downstream roll runs slower by twice the
    // speed difference whose Kelvin-Voigt term cancels it.
    y[lay.tension(1)] = 1.0;
    let slower = 2.0 * 1.0 * m.spans[1].L / m.web.D;
    y[lay.omega(2)] = (y[lay.omega(1)] * m.rolls[1].R0 - slower) / m.rolls[2].R0;
    let jac = model.jacobian(t, &y);
    let mut out = Outputs::default();
    model.outputs(t, &y, &mut out);
    assert!(
        out.spans[0].slack && out.spans[1].T == 0.0,
        "{:?}",
        out.spans
    );
    let b = lay.strings[0];
    for r in b.w..b.wdot + lay.n - 1 {
        for c in 0..y.len() {
            assert_eq!(jac.a[(r, c)], 0.0, "slack span row {r} column {c}");
        }
    }
    let names = model.output_names();
    let row = names.iter().position(|s| s == "span[2].T").expect("output");
    for c in 0..y.len() {
        assert_eq!(jac.c[(row, c)], 0.0, "clamped tension, column {c}");
    }
}

/// The same for the real lines (LINES.md §2, §4): the dancers' and lagged
/// load cells' state columns reach the rolls', tensions' and string ends'
/// rows through the web path, so the compressed Jacobians must seed them.
#[test]
fn real_line_jacobians_equal_column_by_column() {
    for name in ["dancer_line", "pendulum_dancer"] {
        let mut m = Machine::preset(name).expect("preset");
        m.parameters.n = 11;
        let mut model = Model::new(m).expect("model");
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        // Off the rest state: every state moved, the dancer off centre.
        let scales = model.abs_tolerances(1.0);
        for (k, (x, s)) in y.iter_mut().zip(&scales).enumerate() {
            *x += 1e-3 * (1.0 + (k % 7) as f64) * x.abs().max(1e3 * s);
        }
        let t = 0.01;
        let len = y.len();
        let jac = model.jacobian(t, &y);
        let mut a = nalgebra::DMatrix::zeros(0, 0);
        let evaluations = model.state_jacobian(t, &y, &mut a);
        let lay = model.layout().clone();
        let lagged = lay.cells.iter().flatten().count();
        assert_eq!(
            evaluations,
            2 * lay.rolls + lay.spans + 6 + 2 * lay.dancers.len() + lagged
        );
        let (mut dy, mut col) = (vec![0.0; len], vec![0.0; len]);
        let (mut out, mut d_out) = (Outputs::default(), Outputs::default());
        let mut d_flat = vec![0.0; model.output_len()];
        let mut real_line_entries = 0;
        for c in 0..len {
            let mut dir = model.zero_direction();
            dir.states[c] = 1.0;
            model.rhs_jvp(t, &y, &dir, &mut dy, &mut col);
            model.outputs_jvp(t, &y, &dir, &mut out, &mut d_out);
            Model::flatten_outputs(&d_out, &mut d_flat);
            for r in 0..len {
                assert_eq!(col[r], jac.a[(r, c)], "{name} A ({r}, {c})");
                assert_eq!(col[r], a[(r, c)], "{name} banded A ({r}, {c})");
            }
            for (r, v) in d_flat.iter().enumerate() {
                assert_eq!(*v, jac.c[(r, c)], "{name} C ({r}, {c})");
            }
            if lay.dancers.iter().any(|&q| c == q || c == q + 1) {
                real_line_entries += col.iter().filter(|x| **x != 0.0).count();
            }
        }
        // The dancer's columns are not empty (they were, when only the
        // thesis line's states were seeded): measured 96 nonzero entries
        // (dancer_line) and 97 (pendulum_dancer) at n = 11.
        println!("{name}: {real_line_entries} entries in the dancer columns");
        assert!(real_line_entries >= 20, "{name}: {real_line_entries}");
    }
}

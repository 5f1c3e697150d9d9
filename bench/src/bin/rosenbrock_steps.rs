//! How many steps an L-stable linearly implicit method needs on the
//! benchmark scenario (src/scenario.rs: uflex, speed ramp, `b0 = 0.1`
//! on span 1, 1 ms communication steps) with the FMUs' error norm (each state
//! its own scale, max over the states) and controller. A measurement for
//! docs/PERFORMANCE.md, not a solver: ROS34PW2 (Rang & Angermann 2005,
//! 4 stages, order 3, embedded order 2, L-stable, a W-method), the exact
//! Jacobian (`Model::state_jacobian`, dual numbers) at every communication
//! point and a dense LU of `I/(h*gamma) - J` at every step (nalgebra), so
//! the time it takes (minutes) says nothing; the step count is the result.
//!
//!     cargo run --release -p r2r-bench --bin rosenbrock_steps -- 50 1e-6
//!
//! The tableau is the published one (alpha, gamma, b, b-hat), turned into
//! Hairer & Wanner's form (IV.7.25) without matrix-vector products:
//! `(I/(h*gamma) - J) U_i = f(t + alpha_i h, y + sum a_ij U_j) + sum c_ij/h U_j`,
//! `y1 = y + sum m_i U_i`; the time derivative is left out, which a
//! W-method allows (it is the Jacobian of the autonomous form with a zero
//! time column).
use nalgebra::{DMatrix, DVector};
use r2r_bench::scenario;

use r2r_core::model::{InputRamp, InputValues, Model};
use r2r_core::solver::System;

const G: f64 = 0.435_866_521_508_459;
/// `a`, `c` (strictly lower), `m`, `m - m_hat` and the nodes `alpha_i`.
type Tableau = ([[f64; 4]; 4], [[f64; 4]; 4], [f64; 4], [f64; 4], [f64; 4]);

fn tableau() -> Tableau {
    let alpha = [
        [0.0; 4],
        [0.871_733_043_016_918, 0.0, 0.0, 0.0],
        [0.844_570_600_153_694_2, -0.112_990_642_364_841_85, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    let gam = [
        [G, 0.0, 0.0, 0.0],
        [-0.871_733_043_016_918, G, 0.0, 0.0],
        [-0.903_380_570_130_440_8, 0.054_180_672_388_095_326, G, 0.0],
        [
            0.242_123_807_060_953_46,
            -1.223_250_583_904_514_7,
            0.545_260_255_335_102_1,
            G,
        ],
    ];
    let b = [
        0.242_123_807_060_953_46,
        -1.223_250_583_904_514_7,
        1.545_260_255_335_102,
        G,
    ];
    let bh = [
        0.378_109_031_458_193_7,
        -0.096_042_292_212_423_18,
        0.5,
        0.217_933_260_754_229_5,
    ];
    let g = DMatrix::from_fn(4, 4, |i, j| gam[i][j]);
    let gi = g
        .try_inverse()
        .expect("gamma is triangular with gamma != 0");
    let a = DMatrix::from_fn(4, 4, |i, j| alpha[i][j]) * &gi;
    let mut c = [[0.0; 4]; 4];
    let mut at = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..i {
            c[i][j] = -gi[(i, j)];
            at[i][j] = a[(i, j)];
        }
    }
    let m = DVector::from_row_slice(&b).transpose() * &gi;
    let mh = DVector::from_row_slice(&bh).transpose() * &gi;
    let mut al = [0.0; 4];
    for i in 0..4 {
        al[i] = alpha[i].iter().sum();
    }
    (
        at,
        c,
        [m[0], m[1], m[2], m[3]],
        [m[0] - mh[0], m[1] - mh[1], m[2] - mh[2], m[3] - mh[3]],
        al,
    )
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: i64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(50);
    let rtol: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1e-6);
    let (a, c, m, e, al) = tableau();
    println!("A {a:?}\nC {c:?}\nm {m:?}\ne {e:?}\nalpha {al:?}");
    let machine = scenario::machine("uflex", Some(n)).expect("preset");
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    let mut model = Model::new(machine).expect("valid preset");
    let len = model.state_len();
    let mut y = vec![0.0; len];
    model.initial_state(&mut y);
    let atol = model.abs_tolerances(rtol);
    let mut jac = DMatrix::zeros(len, len);
    let mut u = vec![vec![0.0; len]; 4];
    let (mut st, mut f, mut yn) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    let mut t = 0.0;
    let mut h: f64 = 1e-4;
    let (mut acc, mut rej, mut rhs) = (0, 0, 0);
    let mut err_old: f64 = 1e-4;
    for k in 0..5000 {
        let tc = k as f64 * 1e-3;
        let mut value = InputValues::zeros(nr, ns);
        let mut rate = InputValues::zeros(nr, ns);
        (value.v_ref, rate.v_ref) = scenario::v_ref(tc);
        model
            .set_inputs(InputRamp {
                t0: tc,
                value,
                rate,
            })
            .expect("inputs of this machine");
        let t_stop = tc + 1e-3;
        model.state_jacobian(t, &y, &mut jac);
        while t < t_stop {
            let room = t_stop - t;
            let reach = h >= room * (1.0 - 1e-12);
            let hh = if reach { room } else { h };
            let w =
                DMatrix::from_fn(len, len, |i, j| if i == j { 1.0 / (hh * G) } else { 0.0 }) - &jac;
            let lu = w.lu();
            for s in 0..4 {
                for i in 0..len {
                    st[i] = y[i];
                    for j in 0..s {
                        st[i] += a[s][j] * u[j][i];
                    }
                }
                model.rhs(t + al[s] * hh, &st, &mut f);
                rhs += 1;
                for i in 0..len {
                    for j in 0..s {
                        f[i] += c[s][j] / hh * u[j][i];
                    }
                }
                let x = lu
                    .solve(&DVector::from_column_slice(&f))
                    .expect("W is regular");
                u[s].copy_from_slice(x.as_slice());
            }
            let mut worst = 0.0f64;
            for i in 0..len {
                yn[i] = y[i] + (0..4).map(|s| m[s] * u[s][i]).sum::<f64>();
            }
            for i in 0..len {
                let er: f64 = (0..4).map(|s| e[s] * u[s][i]).sum();
                let sc = atol[i] + rtol * y[i].abs().max(yn[i].abs());
                worst = worst.max((er / sc).abs());
            }
            if !worst.is_finite() {
                worst = 1e10;
            }
            let expo = 1.0 / 3.0 - 0.75 * 0.04;
            if worst <= 1.0 {
                y.copy_from_slice(&yn);
                t = if reach { t_stop } else { t + hh };
                acc += 1;
                let fac = (worst.max(1e-300).powf(expo) / err_old.powf(0.04) / 0.9).clamp(0.1, 5.0);
                let hn = hh / fac;
                h = if reach { hn.max(h) } else { hn };
                err_old = worst.max(1e-4);
            } else {
                rej += 1;
                h = hh / (worst.powf(expo) / 0.9).min(5.0);
            }
        }
    }
    println!("n {n} rtol {rtol}: accepted {acc} rejected {rej} rhs {rhs}");
    let lay = model.layout().clone();
    let mid = lay.strings[0].w + 24;
    println!("T0 {} w_50(span0) {}", y[lay.tension(0)], y[mid]);
}

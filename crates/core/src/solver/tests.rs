//! The methods against theory on the harmonic oscillator y'' = -y.
use super::*;

struct Oscillator;
impl System for Oscillator {
    fn len(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
}

const METHODS: [Method; 3] = Method::ALL;

#[test]
fn method_indices_round_trip_and_refuse_others() {
    for m in Method::ALL {
        assert_eq!(Method::from_index(m.index()), Some(m));
    }
    for i in [-1, 3, i64::MAX, i64::MIN] {
        assert_eq!(Method::from_index(i), None);
    }
}

fn tol(rtol: f64, atol: f64) -> Tolerances {
    Tolerances::new(rtol, vec![atol; 2])
}

#[test]
fn norms_combine_as_documented_and_catch_nan() {
    let mut t = Tolerances::new(0.0, vec![1.0; 2]);
    let zero = [0.0; 2];
    assert_eq!(error_norm(&t, &[3.0, 4.0], &zero, &zero), (12.5f64).sqrt());
    t.norm = Norm::Max;
    assert_eq!(error_norm(&t, &[3.0, -4.0], &zero, &zero), 4.0);
    for norm in [Norm::Rms, Norm::Max] {
        t.norm = norm;
        assert_eq!(
            error_norm(&t, &[1.0, f64::NAN], &zero, &zero),
            f64::INFINITY
        );
    }
}

/// The four-lane max norm and the fused difference against the plain
/// definition, for lengths that are and are not multiples of the lanes,
/// with the largest ratio and a NaN in either part.
#[test]
fn lane_norms_equal_the_definition_bit_for_bit() {
    for len in [1usize, 3, 4, 7, 406] {
        // Deterministic, varied data (no two ratios alike).
        let x = |k: usize, s: f64| ((k as f64 + 1.0) * s).sin() * 10f64.powi((k % 7) as i32 - 3);
        let p: Vec<f64> = (0..len).map(|k| x(k, 0.7)).collect();
        let q: Vec<f64> = (0..len).map(|k| x(k, 1.3)).collect();
        let a: Vec<f64> = (0..len).map(|k| x(k, 2.1)).collect();
        let b: Vec<f64> = (0..len).map(|k| x(k, 0.4)).collect();
        let atol: Vec<f64> = (0..len).map(|k| 1e-6 * (1.0 + k as f64)).collect();
        let e: Vec<f64> = p.iter().zip(&q).map(|(p, q)| 0.3 * (p - q)).collect();
        for norm in [Norm::Max, Norm::Rms] {
            let tol = Tolerances {
                rtol: 1e-5,
                atol: atol.clone(),
                norm,
            };
            let ratios: Vec<f64> = (0..len)
                .map(|i| (e[i] / (atol[i] + 1e-5 * a[i].abs().max(b[i].abs()))).abs())
                .collect();
            let expected = match norm {
                Norm::Max => ratios.iter().copied().fold(0.0, f64::max),
                Norm::Rms => (ratios.iter().map(|r| r * r).sum::<f64>() / len as f64).sqrt(),
            };
            let fused = error_norm_of_difference(&tol, 0.3, &p, &q, &a, &b);
            assert_eq!(error_norm(&tol, &e, &a, &b).to_bits(), expected.to_bits());
            assert_eq!(fused.to_bits(), expected.to_bits(), "{norm:?} len {len}");
            for at in [0, len - 1] {
                let mut bad = p.clone();
                bad[at] = f64::NAN;
                let fused = error_norm_of_difference(&tol, 0.3, &bad, &q, &a, &b);
                assert_eq!(fused, f64::INFINITY, "{norm:?} len {len} NaN at {at}");
            }
        }
    }
}

fn error_at(y: &[f64], t: f64) -> f64 {
    ((y[0] - t.cos()).powi(2) + (y[1] + t.sin()).powi(2)).sqrt()
}

#[test]
fn global_error_follows_tolerance_and_lands_on_stop_time() {
    for method in METHODS {
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let mut s = Stepper::new(method, tol(rtol, rtol));
            s.set_stop_time(10.0);
            let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
            while t < 10.0 {
                s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            }
            assert_eq!(t, 10.0);
            let err = error_at(&y, 10.0);
            assert!(err < 100.0 * rtol, "{method:?} rtol {rtol}: error {err}");
        }
    }
}

/// One step of size h: local error ~ h^(p+1), so halving h divides it
/// by 2^(p+1).
fn local_order<M: Scheme>() -> f64 {
    let local = |h: f64| {
        let mut s = ExplicitRk::<M>::new(tol(1.0, 1e3));
        s.set_next_step(h);
        s.set_stop_time(h);
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        error_at(&y, h)
    };
    (local(0.2) / local(0.1)).log2() - 1.0
}

#[test]
fn local_orders_match_theory() {
    let p5 = local_order::<DormandPrince54>();
    assert!((p5 - 5.0).abs() < 0.3, "DP5 order {p5}");
    let p4 = local_order::<Rk43>();
    assert!((p4 - 4.0).abs() < 0.3, "RK4 order {p4}");
    // Verner's R(z) matches exp(z) in z^7 to 2e-3 of its size (gamma_7 =
    // 1/5050 against 1/5040), so on a linear problem the slope leans
    // towards 7 (measured 6.68); the nonlinear test below checks 6.
    let p6 = local_order::<Verner65>();
    assert!(p6 > 5.7 && p6 < 7.3, "Verner 6(5) order {p6}");
}

/// A nonlinear, non-autonomous pendulum: the order conditions beyond the
/// linear ones (which the oscillator alone cannot tell apart).
struct Pendulum;
impl System for Pendulum {
    fn len(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0].sin() + 0.3 * t.cos() * y[1] * y[1];
    }
}

/// One step of size `h` of `M` from (0.7, 0.4), with the error estimate of
/// that step (max norm, tolerance 1 in absolute terms).
fn pendulum_step<M: Scheme>(h: f64) -> (Vec<f64>, f64) {
    let mut tol = Tolerances::new(0.0, vec![1.0; 2]);
    tol.norm = Norm::Max;
    let mut scheme = M::new(2);
    let y = [0.7, 0.4];
    let mut f0 = [0.0; 2];
    Pendulum.rhs(0.0, &y, &mut f0);
    let at = Interval {
        t0: 0.0,
        h,
        t_new: h,
    };
    let err = scheme.attempt(&mut Pendulum, at, &y, &f0, &tol);
    (scheme.y_new().to_vec(), err)
}

#[test]
fn verner_orders_on_a_nonlinear_problem() {
    // Reference: 256 steps of the same pair (global error ~1e-18 here).
    let reference = |h: f64| {
        let mut s = ExplicitRk::<Verner65>::new(tol(1.0, 1e3));
        let (mut t, mut y) = (0.0, vec![0.7, 0.4]);
        for k in 1..=256 {
            s.set_next_step(h / 256.0);
            s.set_stop_time(h * k as f64 / 256.0);
            s.step(&mut Pendulum, &mut t, &mut y).expect("step");
        }
        y
    };
    let local = |h: f64| {
        let (y, est) = pendulum_step::<Verner65>(h);
        let r = reference(h);
        ((y[0] - r[0]).abs().max((y[1] - r[1]).abs()), est)
    };
    let ((e1, est1), (e2, est2)) = (local(0.2), local(0.1));
    // Local error of the 6th-order solution ~ h^7 (measured slope 7.4, the
    // reference limits the smaller one), of the 5th-order estimate ~ h^6
    // (measured 6.4).
    let p = (e1 / e2).log2() - 1.0;
    let q = (est1 / est2).log2() - 1.0;
    assert!(p > 5.7, "order of the propagated solution {p}");
    assert!((q - 5.0).abs() < 0.6, "order of the embedded solution {q}");
    assert!(est2 > 10.0 * e2, "the estimate is of the lower order");

    // The continuous extension at 0.3 of a step: error ~ h^5 or smaller
    // (measured slope 6.75: here the order-5 residuals are small beside the
    // higher terms).
    let dense = |h: f64| {
        let mut s = ExplicitRk::<Verner65>::new(tol(1.0, 1e3));
        s.set_next_step(h);
        s.set_stop_time(h);
        let (mut t, mut y) = (0.0, vec![0.7, 0.4]);
        s.step(&mut Pendulum, &mut t, &mut y).expect("step");
        let mut out = [0.0; 2];
        s.interpolate(0.3 * h, &mut out).expect("inside");
        let r = reference(0.3 * h);
        (out[0] - r[0]).abs().max((out[1] - r[1]).abs())
    };
    let d = (dense(0.2) / dense(0.1)).log2() - 1.0;
    assert!(d > 3.7, "order of the continuous extension {d}");
}

/// The continuous extensions' order: the error at mid-step of one step
/// of size h ~ h^(q+1) (cubic Hermite: q = 3; Dormand-Prince's and
/// Verner's: 4).
#[test]
fn dense_output_orders() {
    for (method, q) in [
        (Method::Rk43, 3.0),
        (Method::DormandPrince54, 4.0),
        (Method::Verner65, 4.0),
    ] {
        let mid = |h: f64| {
            let mut s = Stepper::new(method, tol(1e6, 1e6));
            let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
            s.set_next_step(h);
            s.set_stop_time(h);
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            let mut out = [0.0; 2];
            s.interpolate(0.5 * h, &mut out).expect("inside");
            error_at(&out, 0.5 * h)
        };
        let order = (mid(0.2) / mid(0.1)).log2() - 1.0;
        // Verner's extension meets the linear order-5 conditions too
        // (measured 5.0 here); the nonlinear test below checks its 4.
        let linear_bonus = if method == Method::Verner65 { 1.0 } else { 0.0 };
        assert!(
            order > q - 0.3 && order < q + linear_bonus + 0.3,
            "{method:?}: dense order {order}"
        );
    }
}

/// `|R(iy)|` of one step on `y' = i*y`, from the method itself: the
/// oscillator's step of size h multiplies (cos, -sin) by R(ih).
fn amplification(method: Method, h: f64) -> f64 {
    let mut s = Stepper::new(method, tol(1e6, 1e6));
    let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
    s.set_next_step(h);
    s.set_stop_time(h);
    s.step(&mut Oscillator, &mut t, &mut y).expect("step");
    (y[0] * y[0] + y[1] * y[1]).sqrt()
}

#[test]
fn imaginary_axis_stability_matches_the_tableaux() {
    // The values of the stability polynomials R(z) = sum gamma_k z^k with
    // gamma_k = b^T A^(k-1) 1 from each tableau (docs/PERFORMANCE.md,
    // "Explicit pairs measured"): RK4 damps to 2.83, Dormand-Prince grows
    // beyond 0.998, Verner 6(5) damps (slightly) to 2.58.
    let cases = [
        (Method::Rk43, 2.0, 0.745_356),
        (Method::Rk43, 2.8, 0.930_666),
        (Method::DormandPrince54, 1.5, 1.003_018),
        (Method::Verner65, 1.5, 0.999_893),
        (Method::Verner65, 2.0, 0.999_308),
        (Method::Verner65, 2.5, 0.999_301),
    ];
    for (method, h, expected) in cases {
        let r = amplification(method, h);
        assert!(
            (r - expected).abs() < 2e-3 * (1.0 - expected).abs().max(1e-3),
            "{method:?}: |R({h}i)| = {r}, expected {expected}"
        );
    }
    assert!(amplification(Method::Verner65, 2.55) <= 1.0);
    assert!(amplification(Method::Verner65, 2.65) > 1.0);
}

#[test]
fn rk4_and_verner_damp_on_the_imaginary_axis_where_dormand_prince_grows() {
    // Fixed steps on y' = i*y (as the oscillator): RK4 damps at h = 2.7,
    // Verner 6(5) at 2.5 (its interval ends at 2.58), Dormand-Prince
    // (stable only to about 1) grows.
    let grow = |method: Method, h: f64| {
        let mut s = Stepper::new(method, tol(1e6, 1e6));
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        for k in 1..=50 {
            s.set_next_step(h);
            s.set_stop_time(h * k as f64);
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        }
        (y[0] * y[0] + y[1] * y[1]).sqrt()
    };
    assert!(grow(Method::Rk43, 2.7) < 1.0);
    assert!(grow(Method::Verner65, 2.5) < 1.0);
    assert!(grow(Method::Verner65, 2.7) > 1.0);
    assert!(grow(Method::DormandPrince54, 2.7) > 1e3);
}

#[test]
fn dense_output_accuracy() {
    for (method, limit) in [
        (Method::Rk43, 1e-6),
        (Method::DormandPrince54, 1e-7),
        (Method::Verner65, 1e-8), // measured 1.4e-9
    ] {
        let mut s = Stepper::new(method, tol(1e-9, 1e-9));
        s.set_stop_time(5.0);
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        let mut out = [0.0; 2];
        let mut worst: f64 = 0.0;
        while t < 5.0 {
            let info = s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            for q in 1..4 {
                let tq = info.t_old + (info.t_new - info.t_old) * q as f64 / 4.0;
                s.interpolate(tq, &mut out).expect("inside the step");
                worst = worst.max((out[0] - tq.cos()).abs());
            }
        }
        assert!(worst < limit, "{method:?}: dense output error {worst}");
        // Outside the last step there is no continuous extension.
        for t_out in [4.0, 5.0 + 1e-3, f64::NAN] {
            assert!(
                s.interpolate(t_out, &mut out).is_err(),
                "{method:?}: t = {t_out} accepted"
            );
        }
        assert!(s.interpolate(5.0, &mut out).is_ok());
    }
    let fresh = Stepper::new(Method::Rk43, tol(1e-9, 1e-9));
    assert!(fresh.interpolate(0.0, &mut [0.0; 2]).is_err());
}

#[test]
fn retake_equals_a_fresh_step_to_the_same_time() {
    for method in METHODS {
        let mut s = Stepper::new(method, tol(1e-6, 1e-6));
        s.set_stop_time(1.0);
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        let (t0, y0) = (t, y.clone());
        let info = s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        let t_end = info.t_old + 0.3 * (info.t_new - info.t_old);
        assert!(s
            .retake(&mut Oscillator, info.t_new + 1.0, &mut t, &mut y)
            .is_err());
        s.retake(&mut Oscillator, t_end, &mut t, &mut y)
            .expect("inside the step");
        assert_eq!(t, t_end);
        let mut fresh = Stepper::new(method, tol(1e6, 1e6));
        fresh.set_next_step(1.0);
        fresh.set_stop_time(t_end);
        let (mut tf, mut yf) = (t0, y0);
        fresh.step(&mut Oscillator, &mut tf, &mut yf).expect("step");
        assert_eq!((tf, &yf), (t, &y), "{method:?}");
        // The continuous extension is the retaken step's, and so is
        // the derivative that starts the next step.
        let mut out = [0.0; 2];
        s.interpolate(t_end, &mut out)
            .expect("end of the retaken step");
        assert_eq!(out.as_slice(), y.as_slice());
        assert!(s.interpolate(info.t_new, &mut out).is_err());
        s.set_stop_time(1.0);
        fresh.set_stop_time(1.0);
        s.set_next_step(0.1);
        fresh.set_next_step(0.1);
        s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        fresh.step(&mut Oscillator, &mut tf, &mut yf).expect("step");
        assert_eq!(yf, y, "{method:?}: the step after");
    }
}

#[test]
fn checkpoint_replays_bit_for_bit() {
    for method in METHODS {
        let mut s = Stepper::new(method, tol(1e-7, 1e-7));
        let (mut t, mut y) = (0.0, vec![1.0, 0.0]);
        s.set_stop_time(1.0);
        while t < 1.0 {
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        }
        let (c, t_c, y_c) = (s.checkpoint(), t, y.clone());
        let run = |s: &mut Stepper, mut t: f64, mut y: Vec<f64>| {
            s.set_stop_time(2.0);
            while t < 2.0 {
                s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            }
            y
        };
        let first = run(&mut s, t_c, y_c.clone());
        s.restore(&c).expect("same system");
        let second = run(&mut s, t_c, y_c);
        assert_eq!(first[0].to_bits(), second[0].to_bits());
        assert_eq!(first[1].to_bits(), second[1].to_bits());
    }
}

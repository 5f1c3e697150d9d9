//! Classical 4th-order Runge-Kutta with an embedded 3rd-order estimate that
//! costs nothing extra: the derivative at the new point (first same as last)
//! gives `y3 = y + h*(k1/6 + k2/3 + k3/3 + k5/6)`, so the error estimate is
//! `y4 - y3 = h*(k4 - k5)/6`. (The weights satisfy the four 3rd-order
//! conditions with the nodes `0, 1/2, 1/2, 1, 1`.) Dense output: the cubic
//! Hermite interpolant of the step's ends and their derivatives.

use super::{Interval, Scheme, System, Tolerances};

/// Stage buffers of RK4(3).
#[derive(Debug, Clone)]
pub struct Rk43 {
    k: [Vec<f64>; 4], // k2..k5 (k1 is the driver's FSAL derivative)
    y_new: Vec<f64>,
    stage: Vec<f64>,
    // Continuous extension: y0, y1 - y0, h*f0, h*f1.
    dense: [Vec<f64>; 4],
}

impl Scheme for Rk43 {
    const ORDER: i32 = 4;
    const ESTIMATE_ORDER: i32 = 3;
    const EVALS: u64 = 4;

    fn new(len: usize) -> Self {
        let v = || vec![0.0; len];
        Rk43 {
            k: [v(), v(), v(), v()],
            y_new: v(),
            stage: v(),
            dense: [v(), v(), v(), v()],
        }
    }

    fn attempt<S: System>(
        &mut self,
        sys: &mut S,
        at: Interval,
        y: &[f64],
        f0: &[f64],
        tol: &Tolerances,
    ) -> f64 {
        let Interval { t0, h, t_new } = at;
        let n = y.len();
        // Equal-length slices let the compiler drop the bounds checks.
        let (y, k1) = (&y[..n], &f0[..n]);
        let [k2, k3, k4, k5] = &mut self.k;
        let st = &mut self.stage[..n];
        let half = 0.5 * h;
        for i in 0..n {
            st[i] = y[i] + half * k1[i];
        }
        sys.rhs(t0 + half, st, k2);
        let k2 = &k2[..n];
        for i in 0..n {
            st[i] = y[i] + half * k2[i];
        }
        sys.rhs(t0 + half, st, k3);
        let k3 = &k3[..n];
        for i in 0..n {
            st[i] = y[i] + h * k3[i];
        }
        sys.rhs(t_new, st, k4);
        let k4 = &k4[..n];
        let yn = &mut self.y_new[..n];
        let h6 = h / 6.0;
        for i in 0..n {
            yn[i] = y[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        sys.rhs(t_new, yn, k5);
        let k5 = &k5[..n];
        // The stage buffer is free again: it takes y4 - y3.
        for i in 0..n {
            st[i] = h6 * (k4[i] - k5[i]);
        }
        super::error_norm(tol, st, y, yn)
    }

    fn y_new(&self) -> &[f64] {
        &self.y_new
    }

    fn f_new(&mut self) -> &mut Vec<f64> {
        &mut self.k[3]
    }

    fn store_dense(&mut self, y: &[f64], f0: &[f64], h: f64) {
        let n = y.len();
        let (y, f0, yn, f1) = (&y[..n], &f0[..n], &self.y_new[..n], &self.k[3][..n]);
        let [r0, r1, r2, r3] = &mut self.dense;
        let (r0, r1, r2, r3) = (&mut r0[..n], &mut r1[..n], &mut r2[..n], &mut r3[..n]);
        for i in 0..n {
            r0[i] = y[i];
            r1[i] = yn[i] - y[i];
            r2[i] = h * f0[i];
            r3[i] = h * f1[i];
        }
    }

    fn dense(&self, theta: f64, out: &mut [f64]) {
        // Hermite basis: y0 + theta*dy + theta*(theta-1)*((1-2 theta)*dy + (theta-1)*h f0 + theta*h f1).
        let [r0, r1, r2, r3] = &self.dense;
        let a = theta * (theta - 1.0);
        for i in 0..out.len() {
            out[i] = r0[i]
                + theta * r1[i]
                + a * ((1.0 - 2.0 * theta) * r1[i] + (theta - 1.0) * r2[i] + theta * r3[i]);
        }
    }
}

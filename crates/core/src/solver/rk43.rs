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
    /// The stages' states, then the new solution: the last stage needs no
    /// state of its own, and one buffer fewer keeps more of a step's
    /// vectors in the first-level cache.
    y_new: Vec<f64>,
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
        let st = &mut self.y_new[..n];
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
        let yn = st;
        let h6 = h / 6.0;
        for i in 0..n {
            yn[i] = y[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        sys.rhs(t_new, yn, k5);
        let k5 = &k5[..n];
        // y4 - y3, weighted as it is formed.
        super::error_norm_of_difference(tol, h6, k4, k5, y, yn)
    }

    fn y_new(&self) -> &[f64] {
        &self.y_new
    }

    fn f_new(&mut self) -> &mut Vec<f64> {
        &mut self.k[3]
    }

    fn dense(&self, theta: f64, h: f64, y_start: &[f64], f_end: &[f64], out: &mut [f64]) {
        // Hermite: y0 + theta*dy + theta*(theta-1)*((1-2 theta)*dy + (theta-1)*h f0 + theta*h f1).
        let n = out.len();
        let (y0, y1, f0, f1) = (
            &y_start[..n],
            &self.y_new[..n],
            &self.k[3][..n],
            &f_end[..n],
        );
        let a = theta * (theta - 1.0);
        for i in 0..n {
            let dy = y1[i] - y0[i];
            out[i] = y0[i]
                + theta * dy
                + a * ((1.0 - 2.0 * theta) * dy + (theta - 1.0) * h * f0[i] + theta * h * f1[i]);
        }
    }
}

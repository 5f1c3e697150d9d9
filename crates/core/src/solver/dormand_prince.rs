//! The Dormand-Prince 5(4) pair (Dormand & Prince 1980) with Hairer's
//! 4th-order continuous extension.

use super::stages::{difference, stage};
use super::{Interval, Scheme, System, Tolerances};

// Butcher tableau of DOPRI5 (Dormand & Prince 1980).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's contd5 coefficients).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Stage buffers of Dormand-Prince 5(4).
#[derive(Debug, Clone)]
pub struct DormandPrince54 {
    k: [Vec<f64>; 6], // k2..k7 (k1 is the driver's FSAL derivative)
    y_new: Vec<f64>,
}

impl Scheme for DormandPrince54 {
    const ORDER: i32 = 5;
    const ESTIMATE_ORDER: i32 = 4;
    const EVALS: u64 = 6;

    fn new(len: usize) -> Self {
        let v = || vec![0.0; len];
        DormandPrince54 {
            k: [v(), v(), v(), v(), v(), v()],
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
        let [k2, k3, k4, k5, k6, k7] = &mut self.k;
        let ys = &mut self.y_new[..n];
        stage(ys, y, h, [(A21, k1)]);
        sys.rhs(t0 + C2 * h, ys, k2);
        let k2s = &k2[..n];
        stage(ys, y, h, [(A31, k1), (A32, k2s)]);
        sys.rhs(t0 + C3 * h, ys, k3);
        let k3 = &k3[..n];
        stage(ys, y, h, [(A41, k1), (A42, k2s), (A43, k3)]);
        sys.rhs(t0 + C4 * h, ys, k4);
        let k4 = &k4[..n];
        stage(ys, y, h, [(A51, k1), (A52, k2s), (A53, k3), (A54, k4)]);
        sys.rhs(t0 + C5 * h, ys, k5);
        let k5 = &k5[..n];
        stage(
            ys,
            y,
            h,
            [(A61, k1), (A62, k2s), (A63, k3), (A64, k4), (A65, k5)],
        );
        sys.rhs(t_new, ys, k6);
        let k6 = &k6[..n];
        stage(
            ys,
            y,
            h,
            [(A71, k1), (A73, k3), (A74, k4), (A75, k5), (A76, k6)],
        );
        sys.rhs(t_new, ys, k7);
        let k7 = &k7[..n];
        // 5th-order minus embedded 4th-order solution, weighted by both ends.
        // k2 is not needed after the stages (nor by the dense output): it
        // takes the difference of the 5th- and embedded 4th-order solutions.
        let e = &mut k2[..n];
        difference(
            e,
            h,
            [(E1, k1), (E3, k3), (E4, k4), (E5, k5), (E6, k6), (E7, k7)],
        );
        super::error_norm(tol, e, y, &self.y_new)
    }

    fn y_new(&self) -> &[f64] {
        &self.y_new
    }

    fn f_new(&mut self) -> &mut Vec<f64> {
        &mut self.k[5]
    }

    fn dense(&self, theta: f64, h: f64, y_start: &[f64], f_end: &[f64], out: &mut [f64]) {
        let n = out.len();
        let (y, ys, k7) = (&y_start[..n], &self.y_new[..n], &f_end[..n]);
        let [_, k3, k4, k5, k6, k1] = &self.k;
        let (k1, k3, k4, k5, k6) = (&k1[..n], &k3[..n], &k4[..n], &k5[..n], &k6[..n]);
        let theta1 = 1.0 - theta;
        for i in 0..n {
            let dy = ys[i] - y[i];
            let bspl = h * k1[i] - dy;
            let r4 = dy - h * k7[i] - bspl;
            let r5 =
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            out[i] = y[i] + theta * (dy + theta1 * (bspl + theta * (r4 + theta1 * r5)));
        }
    }
}

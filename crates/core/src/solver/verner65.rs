//! Verner's "most efficient" 6(5) pair: 9 stages, the last first same as
//! last, so 8 evaluations a step, 6th-order propagation with local
//! extrapolation and a 5th-order embedded estimate (J. H. Verner,
//! "Numerically optimal Runge-Kutta pairs with interpolants", Numerical
//! Algorithms 53 (2010) 383-396; the tableau of his pair
//! RKV65.IIIXb.Efficient, 2008).
//!
//! Why this pair beside RK4(3) and Dormand-Prince 5(4): its stability
//! polynomial (degree 8) keeps `|R(iy)| <= 1` up to `y = 2.58` on the
//! imaginary axis and damps slightly inside (`|R(2i)| = 0.9993`), where
//! Dormand-Prince's ends at 0.998 and amplifies beyond it, and Tsitouras'
//! 5(4) at 0.48 (docs/PERFORMANCE.md, "Explicit pairs measured"). So on
//! coarse string grids neither the grid's top mode nor the idlers' lightly
//! damped axial modes hold it at short communication steps, and its 6th
//! order lets the step grow where the accuracy of physical string modes
//! sets it. On fine grids the top mode does (8 evaluations for 2.58, where
//! RK4 takes 4 for 2.83), which is why it is not the default.
//!
//! Dense output: a 4th-order continuous extension from the step's own
//! stages, derived here (bench/verner65_dense_output.py, which prints the
//! constants `W*` below): `y(t0 + theta*h) = y0 + h*sum b_i(theta) k_i` with
//! quintic `b_i(theta)` that meet the eight order-4 conditions for every
//! theta and `b_i(1) = b_i`, and come closest to the order-5 ones. Verner's
//! own interpolants need further stages, which [`Scheme::dense`] cannot
//! evaluate; the extension only locates events inside a step, which the
//! simulation then retakes exactly.

use super::stages::{difference, stage};
use super::{Interval, Scheme, System, Tolerances};

// Nodes (c1 = 0, c8 = c9 = 1).
const C2: f64 = 0.06;
const C3: f64 = 0.095_933_333_333_333_33;
const C4: f64 = 0.1439;
const C5: f64 = 0.4973;
const C6: f64 = 0.9725;
const C7: f64 = 0.9995;
// Stage coefficients; the column of stage 2 is zero from stage 4 on.
const A21: f64 = 0.06;
const A31: f64 = 0.019_239_962_962_962_962;
const A32: f64 = 0.076_693_370_370_370_37;
const A41: f64 = 0.035975;
const A43: f64 = 0.107925;
const A51: f64 = 1.318_683_415_233_148_3;
const A53: f64 = -5.042_058_063_628_562;
const A54: f64 = 4.220_674_648_395_414;
const A61: f64 = -41.872_591_664_327_515;
const A63: f64 = 159.432_562_163_137_5;
const A64: f64 = -122.119_213_565_010_03;
const A65: f64 = 5.531_743_066_200_054;
const A71: f64 = -54.430_156_935_316_504;
const A73: f64 = 207.067_251_365_018_48;
const A74: f64 = -158.610_813_784_59;
const A75: f64 = 6.991_816_585_950_242;
const A76: f64 = -0.018_597_231_062_203_234;
const A81: f64 = -54.663_741_787_281_98;
const A83: f64 = 207.952_806_255_389_36;
const A84: f64 = -159.288_957_474_499_5;
const A85: f64 = 7.018_743_740_796_944;
const A86: f64 = -0.018_338_785_905_045_722;
const A87: f64 = -0.000_511_948_499_788_209_9;
// 6th-order weights (stage 9 is evaluated at the new solution: b9 = 0).
const B1: f64 = 0.034_389_578_683_570_36;
const B4: f64 = 0.258_262_455_563_350_37;
const B5: f64 = 0.420_937_118_967_353_7;
const B6: f64 = 4.405_396_469_669_31;
const B7: f64 = -176.483_119_024_298_65;
const B8: f64 = 172.364_133_401_415_07;
// 6th- minus embedded 5th-order weights.
const E1: f64 = 0.008_623_404_282_200_854;
const E4: f64 = -0.019_434_029_953_152_708;
const E5: f64 = 0.028_450_072_588_037_983;
const E6: f64 = -2.109_711_061_065_291_4;
const E7: f64 = 103.458_542_899_963_97;
const E8: f64 = -101.399_804_619_149_12;
const E9: f64 = 1.0 / 30.0;
// Continuous extension: b_i(theta) = sum_p W_i[p-1] theta^p (stages 2 and
// 3 do not take part; stage 9 is the derivative at the new point).
const W1: [f64; 5] = [
    0.9853151985235385,
    -5.494265024785012,
    11.059172302500334,
    -9.390177621698097,
    2.874344724142807,
];
const W4: [f64; 5] = [
    0.033094223846450666,
    6.703341394692535,
    -18.05132818260101,
    17.118473321582698,
    -5.5453183019573205,
];
const W5: [f64; 5] = [
    -0.048447649407365456,
    -1.6669548679609396,
    9.97717208536961,
    -12.606555699294027,
    4.7657232502600735,
];
const W6: [f64; 5] = [
    3.5926285033393435,
    3.4244800318508677,
    -22.73944281962792,
    39.26928355496977,
    -19.141552800862755,
];
const W7: [f64; 5] = [
    -176.17962808652246,
    -1.321063926419002,
    8.760049697714678,
    -15.0742732708226,
    7.331796561750707,
];
const W8: [f64; 5] = [
    172.67380116787385,
    -1.3479856958552245,
    8.938566360625046,
    -15.381601724832716,
    7.481353293604116,
];
const W9: [f64; 5] = [
    -0.056763357653419444,
    -0.29755191152323196,
    2.055810556019262,
    -3.9351485599050204,
    2.23365327306241,
];

/// Stage buffers of Verner 6(5).
#[derive(Debug, Clone)]
pub struct Verner65 {
    k: [Vec<f64>; 8], // k2..k9 (k1 is the driver's FSAL derivative)
    y_new: Vec<f64>,
}

impl Scheme for Verner65 {
    const ORDER: i32 = 6;
    const ESTIMATE_ORDER: i32 = 5;
    const EVALS: u64 = 8;

    fn new(len: usize) -> Self {
        let v = || vec![0.0; len];
        Verner65 {
            k: [v(), v(), v(), v(), v(), v(), v(), v()],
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
        let [k2, k3, k4, k5, k6, k7, k8, k9] = &mut self.k;
        // The new solution's buffer holds the stages until the last.
        let ys = &mut self.y_new[..n];
        stage(ys, y, h, [(A21, k1)]);
        sys.rhs(t0 + C2 * h, ys, k2);
        let k2s = &k2[..n];
        stage(ys, y, h, [(A31, k1), (A32, k2s)]);
        sys.rhs(t0 + C3 * h, ys, k3);
        let k3 = &k3[..n];
        stage(ys, y, h, [(A41, k1), (A43, k3)]);
        sys.rhs(t0 + C4 * h, ys, k4);
        let k4 = &k4[..n];
        stage(ys, y, h, [(A51, k1), (A53, k3), (A54, k4)]);
        sys.rhs(t0 + C5 * h, ys, k5);
        let k5 = &k5[..n];
        stage(ys, y, h, [(A61, k1), (A63, k3), (A64, k4), (A65, k5)]);
        sys.rhs(t0 + C6 * h, ys, k6);
        let k6 = &k6[..n];
        let a7 = [(A71, k1), (A73, k3), (A74, k4), (A75, k5), (A76, k6)];
        stage(ys, y, h, a7);
        sys.rhs(t0 + C7 * h, ys, k7);
        let k7 = &k7[..n];
        let a8 = [
            (A81, k1),
            (A83, k3),
            (A84, k4),
            (A85, k5),
            (A86, k6),
            (A87, k7),
        ];
        stage(ys, y, h, a8);
        sys.rhs(t_new, ys, k8);
        let k8 = &k8[..n];
        let b = [(B1, k1), (B4, k4), (B5, k5), (B6, k6), (B7, k7), (B8, k8)];
        stage(ys, y, h, b);
        sys.rhs(t_new, ys, k9);
        let k9 = &k9[..n];
        // k2 is needed by stage 3 only (nor by the dense output): it takes
        // the difference of the 6th- and embedded 5th-order solutions.
        let e = &mut k2[..n];
        let d = [
            (E1, k1),
            (E4, k4),
            (E5, k5),
            (E6, k6),
            (E7, k7),
            (E8, k8),
            (E9, k9),
        ];
        difference(e, h, d);
        super::error_norm(tol, e, y, &self.y_new)
    }

    fn y_new(&self) -> &[f64] {
        &self.y_new
    }

    fn f_new(&mut self) -> &mut Vec<f64> {
        &mut self.k[7]
    }

    fn dense(&self, theta: f64, h: f64, y_start: &[f64], f_end: &[f64], out: &mut [f64]) {
        // h*b_i(theta) by Horner.
        let weight = |w: &[f64; 5]| {
            h * theta * (w[0] + theta * (w[1] + theta * (w[2] + theta * (w[3] + theta * w[4]))))
        };
        let (w1, w4, w5, w6) = (weight(&W1), weight(&W4), weight(&W5), weight(&W6));
        let (w7, w8, w9) = (weight(&W7), weight(&W8), weight(&W9));
        let n = out.len();
        // After the first-same-as-last swap the last buffer holds k1, and
        // the end derivative is k9.
        let [_, _, k4, k5, k6, k7, k8, k1] = &self.k;
        let (y0, k9) = (&y_start[..n], &f_end[..n]);
        let (k1, k4, k5, k6) = (&k1[..n], &k4[..n], &k5[..n], &k6[..n]);
        let (k7, k8) = (&k7[..n], &k8[..n]);
        for i in 0..n {
            out[i] = y0[i]
                + (w1 * k1[i]
                    + w4 * k4[i]
                    + w5 * k5[i]
                    + w6 * k6[i]
                    + w7 * k7[i]
                    + w8 * k8[i]
                    + w9 * k9[i]);
        }
    }
}

//! The number type the right-hand side is written over: `f64` for time
//! integration, and forward-mode dual numbers ([`Dual64`] from `num-dual`)
//! for directional derivatives exact to rounding (`model::derivatives`).
//!
//! A small trait of our own rather than `num_dual::DualNum` as the bound:
//! - on `f64` every method is the plain call (`std`, or [`crate::math`] for
//!   the transcendental ones), so the monomorphised right-hand side is as
//!   fast as a hand-written one;
//! - the model's non-smooth functions (`max(T, 0)`, `|v|`, the branches on
//!   `T > 0` and on the sign of `v`) take their branch from the real part
//!   through [`Scalar::re`], and the derivative is the one of the branch the
//!   `f64` evaluation takes at that point (one-sided at the switch itself);
//! - the bound stays readable: arithmetic with itself and with `f64`
//!   constants on the right, and the six functions the model uses.
//!
//! Constants multiply from the right (`x * 2.0`, not `2.0 * x`): IEEE
//! multiplication and addition are commutative, so this does not change a
//! bit of the `f64` results.

use crate::math;
use num_dual::{Dual64, DualNum};
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A real number, or a real number carrying one directional derivative.
pub trait Scalar:
    Copy
    + Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
{
    /// A constant (zero derivative).
    fn cst(x: f64) -> Self;
    /// `x` moving in a direction at rate `dx` (the derivative is dropped for `f64`).
    fn seeded(x: f64, dx: f64) -> Self;
    /// The real part: the value every branch of the model is decided on.
    fn re(self) -> f64;
    /// The derivative part (0 for `f64`).
    fn eps(self) -> f64;
    fn sqrt(self) -> Self;
    fn powi(self, n: i32) -> Self;
    fn sin_cos(self) -> (Self, Self);
    /// `|x|`; derivative `sign(x)*dx`, with the sign bit deciding as `f64::abs` does.
    fn abs(self) -> Self;
    /// `max(x, floor)`: `x` while `x > floor`, else the constant `floor`, as
    /// `f64::max` decides (a NaN gives `floor`).
    fn max(self, floor: f64) -> Self;
    /// `e^x` (`crate::math::exp`).
    fn exp_m(self) -> Self;
    /// `x^y` for a constant real `y` and `x > 0` (`crate::math::powf`).
    fn pow_m(self, y: f64) -> Self;
}

impl Scalar for f64 {
    #[inline(always)]
    fn cst(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn seeded(x: f64, _dx: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn eps(self) -> f64 {
        0.0
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn powi(self, n: i32) -> f64 {
        f64::powi(self, n)
    }
    #[inline(always)]
    fn sin_cos(self) -> (f64, f64) {
        math::sin_cos(self)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn max(self, floor: f64) -> f64 {
        f64::max(self, floor)
    }
    #[inline(always)]
    fn exp_m(self) -> f64 {
        math::exp(self)
    }
    #[inline(always)]
    fn pow_m(self, y: f64) -> f64 {
        math::powf(self, y)
    }
}

impl Scalar for Dual64 {
    #[inline]
    fn cst(x: f64) -> Dual64 {
        Dual64::new(x, 0.0)
    }
    #[inline]
    fn seeded(x: f64, dx: f64) -> Dual64 {
        Dual64::new(x, dx)
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn eps(self) -> f64 {
        self.eps
    }
    #[inline]
    fn sqrt(self) -> Dual64 {
        DualNum::sqrt(&self)
    }
    #[inline]
    fn powi(self, n: i32) -> Dual64 {
        // num-dual forms x^n as x^(n-3)*x*x*x; the real part is kept the
        // f64 one so that branches downstream see the f64 value.
        let d = DualNum::powi(&self, n);
        Dual64::new(self.re.powi(n), d.eps)
    }
    #[inline]
    fn sin_cos(self) -> (Dual64, Dual64) {
        // As num-dual's, with the values of crate::math (the f64 ones, the
        // same on every platform) instead of the C library's.
        let (s, c) = math::sin_cos(self.re);
        (Dual64::new(s, self.eps * c), Dual64::new(c, -self.eps * s))
    }
    #[inline]
    fn abs(self) -> Dual64 {
        if self.re.is_sign_negative() {
            -self
        } else {
            self
        }
    }
    #[inline]
    fn max(self, floor: f64) -> Dual64 {
        if self.re > floor {
            self
        } else {
            Dual64::new(floor, 0.0)
        }
    }
    #[inline]
    fn exp_m(self) -> Dual64 {
        let e = math::exp(self.re);
        Dual64::new(e, self.eps * e)
    }
    #[inline]
    fn pow_m(self, y: f64) -> Dual64 {
        let p = math::powf(self.re, y);
        // d(x^y) = y*x^(y-1)*dx, formed from x^y itself (x > 0).
        Dual64::new(p, self.eps * y * p / self.re)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_smooth_functions_follow_the_f64_branch() {
        for x in [-2.0, -0.0, 0.0, 1e-300, 3.0, f64::NAN] {
            let d = Dual64::new(x, 1.0);
            let (m, a) = (Scalar::max(d, 0.0), Scalar::abs(d));
            assert_eq!(m.re.to_bits(), x.max(0.0).to_bits(), "max({x}, 0)");
            assert_eq!(m.eps, if x > 0.0 { 1.0 } else { 0.0 }, "d max({x}, 0)");
            assert_eq!(a.re.to_bits(), x.abs().to_bits(), "|{x}|");
            assert_eq!(a.eps, if x.is_sign_negative() { -1.0 } else { 1.0 });
        }
    }

    #[test]
    fn powi_keeps_the_f64_value_and_has_the_exact_derivative() {
        let x = Dual64::new(1.1, 1.0);
        let p = Scalar::powi(x, 4);
        assert_eq!(p.re.to_bits(), 1.1f64.powi(4).to_bits());
        assert!((p.eps - 4.0 * 1.1f64.powi(3)).abs() <= 4e-16 * p.eps);
    }

    #[test]
    fn sin_cos_keeps_the_f64_value_and_has_the_exact_derivative() {
        for x in [-7.5, -0.0, 0.3, 2.0, 1e3] {
            let (s, c) = Scalar::sin_cos(Dual64::new(x, 2.0));
            let (fs, fc) = Scalar::sin_cos(x);
            assert_eq!(
                (s.re.to_bits(), c.re.to_bits()),
                (fs.to_bits(), fc.to_bits())
            );
            // Against num-dual's own (the C library's cos and sin): 1 ulp.
            let (ns, nc) = DualNum::sin_cos(&Dual64::new(x, 2.0));
            assert!(
                (s.eps - ns.eps).abs() <= 2.0 * f64::EPSILON * ns.eps.abs(),
                "{x}"
            );
            assert!(
                (c.eps - nc.eps).abs() <= 2.0 * f64::EPSILON * nc.eps.abs(),
                "{x}"
            );
        }
    }
}

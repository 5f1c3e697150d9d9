//! The web path of a line with geometry (LINES.md §1) and the dancers'
//! kinematics (LINES.md §2), as pure functions of the roll centres, radii
//! and wrap senses.
//!
//! Everything is generic over [`Scalar`], so the same code gives the `f64`
//! values the model integrates and, on dual numbers, the exact directional
//! derivatives of its Jacobian. The closed-form time derivatives that the
//! moving-end span equation needs are in [`rates`]; the derivation is in
//! docs/model.md, "Real lines: geometry and moving ends".
//!
//! Not wired into the model yet: nothing in `model` or `machine` calls this.

pub mod dancer;
pub mod rates;
pub mod span;
pub mod span_equation;

pub use dancer::DancerGuide;
pub use rates::{RollMotion, SpanRates};
pub use span::{
    check_rolls_apart, line_geometry, tangent, tangent_span, wrap_angle, LineGeometry, Span,
};

use crate::math;
use crate::model::scalar::Scalar;
use crate::numbers::Short;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A vector in the schematic's plane (m; y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vec2<S> {
    pub x: S,
    pub y: S,
}

impl<S: Scalar> Vec2<S> {
    pub fn new(x: S, y: S) -> Self {
        Vec2 { x, y }
    }
    /// A constant vector (zero derivative on dual numbers).
    pub fn cst(x: f64, y: f64) -> Self {
        Vec2::new(S::cst(x), S::cst(y))
    }
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y
    }
    /// The z component of `self x o`: positive when `o` is to the left.
    pub fn cross(self, o: Self) -> S {
        self.x * o.y - self.y * o.x
    }
    /// Rotated by +90 degrees (`R90` of LINES.md §1).
    pub fn rot90(self) -> Self {
        Vec2::new(-self.y, self.x)
    }
    pub fn norm_sq(self) -> S {
        self.dot(self)
    }
    pub fn norm(self) -> S {
        self.norm_sq().sqrt()
    }
    pub fn scale(self, k: S) -> Self {
        Vec2::new(self.x * k, self.y * k)
    }
    pub fn re(self) -> Vec2<f64> {
        Vec2 {
            x: self.x.re(),
            y: self.y.re(),
        }
    }
}

impl<S: Scalar> Add for Vec2<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl<S: Scalar> Sub for Vec2<S> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl<S: Scalar> Neg for Vec2<S> {
    type Output = Self;
    fn neg(self) -> Self {
        Vec2::new(-self.x, -self.y)
    }
}

impl<S: Scalar> Mul<f64> for Vec2<S> {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        Vec2::new(self.x * k, self.y * k)
    }
}

/// The sense in which the web turns round a roll (`wrap` of LINES.md §1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sense {
    /// Counter-clockwise: the roll's centre on the web's left.
    Ccw,
    /// Clockwise: the centre on the web's right.
    Cw,
}

impl Sense {
    /// `s` of LINES.md §1: +1 for ccw, -1 for cw.
    pub fn sign(self) -> f64 {
        match self {
            Sense::Ccw => 1.0,
            Sense::Cw => -1.0,
        }
    }
}

/// A roll as the web path sees it: a circle and the sense the web turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollCircle<S> {
    pub centre: Vec2<S>,
    /// The current outer radius (a winder's changes with the wound web).
    pub radius: S,
    pub sense: Sense,
}

/// Why a line's geometry has no web path.
#[derive(Clone, Debug, PartialEq)]
pub enum GeometryError {
    /// The two rolls of a span admit no common tangent with their senses.
    NoTangent {
        upstream: usize,
        downstream: usize,
        /// `|D|`, the distance of the centres (m).
        distance: f64,
        /// `Delta = s_b*r_b - s_a*r_a` (m).
        delta: f64,
        /// The rolls' senses are opposite (a cross wrap).
        crossed: bool,
    },
    /// A roll's centre or radius is not a finite number, or its radius not positive.
    BadRoll {
        roll: usize,
        quantity: &'static str,
        value: f64,
    },
    /// Two rolls' circles overlap: no real line has them.
    Overlap {
        first: usize,
        second: usize,
        /// `|D|` (m).
        distance: f64,
        /// `r_first + r_second` (m).
        radii: f64,
    },
    /// A line has at least its two winders.
    TooFewRolls { rolls: usize },
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            GeometryError::NoTangent {
                upstream,
                downstream,
                distance,
                delta,
                crossed,
            } => {
                let why = if crossed {
                    "the rolls overlap or touch (a cross wrap needs |D| > r_a + r_b)"
                } else {
                    "one roll lies inside the other"
                };
                write!(
                    f,
                    "rolls {upstream} and {downstream} admit no common tangent with their \
                     wrap senses: the centres are |D| = {} m apart, not more than \
                     |s_b*r_b - s_a*r_a| = {} m: {why}",
                    Short(distance),
                    Short(delta.abs())
                )
            }
            GeometryError::BadRoll {
                roll,
                quantity,
                value,
            } => write!(
                f,
                "roll {roll}: {quantity} = {} is not a finite number{}",
                Short(value),
                if quantity == "radius" {
                    " greater than 0"
                } else {
                    ""
                }
            ),
            GeometryError::Overlap {
                first,
                second,
                distance,
                radii,
            } => write!(
                f,
                "rolls {first} and {second} overlap: their centres are {} m apart, less \
                 than the sum of their radii, {} m",
                Short(distance),
                Short(radii)
            ),
            GeometryError::TooFewRolls { rolls } => write!(
                f,
                "a line needs at least two rolls (its winders) for a web path, not {rolls}"
            ),
        }
    }
}

impl std::error::Error for GeometryError {}

/// `atan2(y, x)` over any [`Scalar`]: the value from [`math::atan2`] (the
/// same bits on every platform) and the derivative `(x*dy - y*dx)/(x^2 +
/// y^2)`, carried by a term whose real part is exactly 0 (`y.re*x.re -
/// x.re*y.re` cancels in IEEE arithmetic), so on `f64` this is `atan2`.
/// Why not a method of `Scalar`: that trait is the model's, kept to what
/// the model evaluates.
pub fn angle_of<S: Scalar>(y: S, x: S) -> S {
    let (yr, xr) = (y.re(), x.re());
    S::cst(math::atan2(yr, xr)) + (y * xr - x * yr) / (xr * xr + yr * yr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    #[test]
    fn angle_of_is_atan2_with_its_derivative() {
        for (y, x, dy, dx) in [
            (0.3, 0.9, 1.0, 0.0),
            (-0.3, -0.9, 0.2, -0.7),
            (2.0, -1e-3, -1.0, 3.0),
        ] {
            assert_eq!(angle_of(y, x), math::atan2(y, x));
            let d = angle_of(Dual64::new(y, dy), Dual64::new(x, dx));
            assert_eq!(d.re, math::atan2(y, x));
            let want = (x * dy - y * dx) / (x * x + y * y);
            assert!((d.eps - want).abs() <= 1e-15 * want.abs().max(1.0));
        }
    }
}

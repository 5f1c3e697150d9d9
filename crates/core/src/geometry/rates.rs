//! Time derivatives of a span's length and direction when its rolls move
//! or change radius: what the moving-end span equation of LINES.md §1 and
//! the string's moving end nodes need (derivation in docs/model.md, "Real
//! lines: geometry and moving ends").
//!
//! Closed forms from `D = l*d + Delta*n` with `d = (cos phi, sin phi)`,
//! `n = R90*d`, so `d' = phi'*n` and `n' = -phi'*d`:
//!
//! ```text
//! D' = (l' - Delta*phi')*d + (l*phi' + Delta')*n
//! ```
//!
//! and projecting on `n` and on `d`:
//!
//! ```text
//! phi' = (n.D' - Delta')/l,     l' = d.D' + Delta*phi'.
//! ```

use super::{RollCircle, Span, Vec2};
use crate::model::scalar::Scalar;

/// How a roll moves: its centre's velocity (m/s) and its radius rate (m/s;
/// a winder's `dR/dt`, 0 for a roll of fixed radius).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollMotion<S> {
    pub velocity: Vec2<S>,
    pub radius_rate: S,
}

impl<S: Scalar> RollMotion<S> {
    /// A roll that does not move.
    pub fn at_rest() -> Self {
        RollMotion {
            velocity: Vec2::cst(0.0, 0.0),
            radius_rate: S::cst(0.0),
        }
    }
}

/// The rates of one span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpanRates<S> {
    /// `dL_i/dt` (m/s).
    pub length_rate: S,
    /// `dphi/dt` (rad/s) of the span's direction angle: one straight web, so
    /// the same at both its ends (at a roll, the arriving and the leaving
    /// span each have their own).
    pub angle_rate: S,
}

/// `l'` and `phi'` of `span` from its rolls' motion.
#[inline]
pub fn span_rates<S: Scalar>(
    span: &Span<S>,
    upstream: &RollCircle<S>,
    downstream: &RollCircle<S>,
    upstream_motion: &RollMotion<S>,
    downstream_motion: &RollMotion<S>,
) -> SpanRates<S> {
    let centres_rate = downstream_motion.velocity - upstream_motion.velocity;
    let delta_rate = downstream_motion.radius_rate * downstream.sense.sign()
        - upstream_motion.radius_rate * upstream.sense.sign();
    let angle_rate = (span.normal.dot(centres_rate) - delta_rate) * span.inverse_length;
    SpanRates {
        length_rate: span.direction.dot(centres_rate) + span.delta * angle_rate,
        angle_rate,
    }
}

/// The velocity of a span's tangent point on `roll` (either end):
/// `p = c - s*r*n`, so `p' = c' - s*r'*n + s*r*phi'*d`. The last term is the
/// point sliding round the roll's surface at `s*r*phi'`, which is why the
/// web's speed relative to the moving end is [`relative_end_speed`].
pub fn tangent_point_velocity<S: Scalar>(
    span: &Span<S>,
    rates: &SpanRates<S>,
    roll: &RollCircle<S>,
    motion: &RollMotion<S>,
) -> Vec2<S> {
    let s = roll.sense.sign();
    motion.velocity - span.normal.scale(motion.radius_rate * s)
        + span.direction.scale(roll.radius * rates.angle_rate * s)
}

/// The component of that velocity along the span's normal, `n.c' - s*r'`:
/// what moves the string's end node (MODEL.md §4's radius term is the case
/// `c' = 0`). The slide along `d` does not enter it.
pub fn end_normal_velocity<S: Scalar>(
    span: &Span<S>,
    roll: &RollCircle<S>,
    motion: &RollMotion<S>,
) -> S {
    span.normal.dot(motion.velocity) - motion.radius_rate * roll.sense.sign()
}

/// `V' = R*Omega - s*R*phi'`: the web's speed along the span relative to
/// its moving end on a roll of surface speed `R*Omega` (LINES.md §1).
pub fn relative_end_speed<S: Scalar>(surface_speed: S, roll: &RollCircle<S>, angle_rate: S) -> S {
    surface_speed - roll.radius * angle_rate * roll.sense.sign()
}

/// The rates of every span of a line (`motions[k]` is roll `k`'s; a
/// shorter `rolls` or `motions` gives rates for the spans they cover).
pub fn line_rates<S: Scalar>(
    spans: &[Span<S>],
    rolls: &[RollCircle<S>],
    motions: &[RollMotion<S>],
) -> Vec<SpanRates<S>> {
    spans
        .iter()
        .zip(rolls.windows(2).zip(motions.windows(2)))
        .map(|(span, (r, m))| span_rates(span, &r[0], &r[1], &m[0], &m[1]))
        .collect()
}

/// `d(beta_k)/dt` of an interior roll from the rates of its arriving and
/// leaving spans: `beta = s*(phi_out - phi_in)` up to a multiple of `2*pi`.
pub fn wrap_rate<S: Scalar>(
    roll: &RollCircle<S>,
    arriving: &SpanRates<S>,
    leaving: &SpanRates<S>,
) -> S {
    (leaving.angle_rate - arriving.angle_rate) * roll.sense.sign()
}

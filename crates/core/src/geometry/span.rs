//! Spans as common tangents of their two rolls, and the wrap angles
//! between them (LINES.md §1).

use super::{angle_of, GeometryError, RollCircle, Vec2};
use crate::model::scalar::Scalar;
use std::f64::consts::TAU;

/// One span's straight web between its two tangent points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span<S> {
    /// `l = sqrt(|D|^2 - Delta^2)` (m).
    pub length: S,
    /// `d`, the unit direction of travel.
    pub direction: Vec2<S>,
    /// `n = R90*d`, the left normal.
    pub normal: Vec2<S>,
    /// `p_a`, where the web leaves the upstream roll.
    pub start: Vec2<S>,
    /// `p_b`, where it meets the downstream roll.
    pub end: Vec2<S>,
    /// `Delta = s_b*r_b - s_a*r_a` (m), kept for the rates.
    pub delta: S,
    /// `1/l` (1/m): the span's rates, its tension equation and its strain
    /// rate each divide by `l`; one division, formed here, serves them all.
    pub inverse_length: S,
}

/// The span from `upstream` (roll `index`) to `downstream` (roll `index +
/// 1`) along the tangent that keeps each centre on the side its sense says.
///
/// Why `d = (l*D - Delta*R90*D)/|D|^2`: the tangent points are `p = c -
/// s*r*n`, so `p_b - p_a = D - Delta*n` must be `l*d`; with `n = R90*d` that
/// is `D = (l + Delta*R90)*d`, and `(l + Delta*R90)` inverts to `(l -
/// Delta*R90)/(l^2 + Delta^2)` with `l^2 + Delta^2 = |D|^2`.
#[inline]
pub fn tangent_span<S: Scalar>(
    upstream: &RollCircle<S>,
    downstream: &RollCircle<S>,
    index: usize,
) -> Result<Span<S>, GeometryError> {
    check_roll(upstream, index)?;
    check_roll(downstream, index + 1)?;
    tangent(upstream, downstream).ok_or_else(|| {
        let (sa, sb) = (upstream.sense.sign(), downstream.sense.sign());
        GeometryError::NoTangent {
            upstream: index,
            downstream: index + 1,
            distance: (downstream.centre - upstream.centre).norm_sq().re().sqrt(),
            delta: (downstream.radius * sb - upstream.radius * sa).re(),
            crossed: sa != sb,
        }
    })
}

/// [`tangent_span`] without the rolls' checks, `None` where there is no
/// tangent (a NaN included): the model's evaluation, on rolls whose
/// centres and radii validation and the run's end at the core keep
/// finite and positive, in every evaluation.
#[inline]
pub fn tangent<S: Scalar>(upstream: &RollCircle<S>, downstream: &RollCircle<S>) -> Option<Span<S>> {
    let (sa, sb) = (upstream.sense.sign(), downstream.sense.sign());
    let centres = downstream.centre - upstream.centre;
    let distance_sq = centres.norm_sq();
    let delta = downstream.radius * sb - upstream.radius * sa;
    let length_sq = distance_sq - delta * delta;
    // `x > 0` is false for NaN too, so a NaN is refused here as well.
    let has_tangent = length_sq.re() > 0.0;
    if !has_tangent {
        return None;
    }
    let length = length_sq.sqrt();
    let inverse_distance_sq = S::cst(1.0) / distance_sq;
    let direction = Vec2::new(
        (centres.x * length + centres.y * delta) * inverse_distance_sq,
        (centres.y * length - centres.x * delta) * inverse_distance_sq,
    );
    let normal = direction.rot90();
    Some(Span {
        length,
        direction,
        normal,
        start: upstream.centre - normal.scale(upstream.radius * sa),
        end: downstream.centre - normal.scale(downstream.radius * sb),
        delta,
        inverse_length: S::cst(1.0) / length,
    })
}

#[inline]
fn check_roll<S: Scalar>(roll: &RollCircle<S>, index: usize) -> Result<(), GeometryError> {
    let bad = |quantity, value| GeometryError::BadRoll {
        roll: index,
        quantity,
        value,
    };
    let (x, y, r) = (roll.centre.x.re(), roll.centre.y.re(), roll.radius.re());
    if !x.is_finite() {
        return Err(bad("x", x));
    }
    if !y.is_finite() {
        return Err(bad("y", y));
    }
    if !(r.is_finite() && r > 0.0) {
        return Err(bad("radius", r));
    }
    Ok(())
}

/// The wrap angle of a roll with sense `sign` (+1 ccw, -1 cw): the turn
/// from the arriving direction to the leaving one in the roll's sense, in
/// `[0, 2*pi)`. A turn against the sense is the long way round (a wrap
/// beyond 180 degrees), hence the `+ 2*pi`. A straight path gives 0 when
/// its two directions are equal to the bit; a rounding-level turn against
/// the sense gives nearly `2*pi`, which is where the geometry's tangent
/// really is, so it is not rounded away.
pub fn wrap_angle<S: Scalar>(arriving: Vec2<S>, leaving: Vec2<S>, sign: f64) -> S {
    let turn = angle_of(arriving.cross(leaving), arriving.dot(leaving)) * sign;
    if turn.re() < 0.0 {
        turn + TAU
    } else {
        turn
    }
}

/// The web path of a whole line.
#[derive(Clone, Debug, PartialEq)]
pub struct LineGeometry<S> {
    /// Span `i` runs from roll `i` to roll `i + 1`.
    pub spans: Vec<Span<S>>,
    /// Each roll's wrap angle (rad); `None` for the two winders, where the
    /// web is wound rather than wrapped.
    pub wraps: Vec<Option<S>>,
}

impl<S: Scalar> LineGeometry<S> {
    /// The free length plus the length wrapped on the rolls between the
    /// winders: `sum l_i + sum R_k*beta_k` (m), the path whose rate the web
    /// length bookkeeping of LINES.md §1 balances.
    pub fn path_length(&self, rolls: &[RollCircle<S>]) -> S {
        let mut total = S::cst(0.0);
        for span in &self.spans {
            total += span.length;
        }
        for (roll, wrap) in rolls.iter().zip(&self.wraps) {
            if let Some(beta) = *wrap {
                total += roll.radius * beta;
            }
        }
        total
    }
}

/// All spans and wraps of the line through `rolls`, in web order (the
/// unwinder first). Allocates; the model will keep the spans in its
/// workspace and call [`tangent_span`] and [`wrap_angle`] directly.
pub fn line_geometry<S: Scalar>(rolls: &[RollCircle<S>]) -> Result<LineGeometry<S>, GeometryError> {
    if rolls.len() < 2 {
        return Err(GeometryError::TooFewRolls { rolls: rolls.len() });
    }
    let spans = rolls
        .windows(2)
        .enumerate()
        .map(|(i, pair)| tangent_span(&pair[0], &pair[1], i))
        .collect::<Result<Vec<_>, _>>()?;
    let last = rolls.len() - 1;
    let wraps = (0..rolls.len())
        .map(|k| {
            (k > 0 && k < last).then(|| {
                wrap_angle(
                    spans[k - 1].direction,
                    spans[k].direction,
                    rolls[k].sense.sign(),
                )
            })
        })
        .collect();
    Ok(LineGeometry { spans, wraps })
}

/// Refuses any two rolls whose circles overlap (touching is allowed: a
/// nip). The tangent construction does not need this (equal senses have a
/// tangent however close the rolls are), so [`line_geometry`] does not call
/// it: a machine's validation does, once, over every pair.
pub fn check_rolls_apart(rolls: &[RollCircle<f64>]) -> Result<(), GeometryError> {
    for (i, a) in rolls.iter().enumerate() {
        for (j, b) in rolls.iter().enumerate().skip(i + 1) {
            let distance = (b.centre - a.centre).norm();
            let radii = a.radius + b.radius;
            if distance < radii {
                return Err(GeometryError::Overlap {
                    first: i,
                    second: j,
                    distance,
                    radii,
                });
            }
        }
    }
    Ok(())
}

//! The span equation of LINES.md §1 with moving ends, as a pure function
//! for the model to call once it has geometry (derivation in
//! docs/model.md, "The moving-end span equation").

use crate::model::scalar::Scalar;

/// `dT~/dt` of a span of length `length` changing at `length_rate`, from
/// the web's speeds relative to its moving ends (`V'`,
/// [`super::rates::relative_end_speed`]) and the tensions those speeds
/// carry across them (upwind, as MODEL.md §3: `carried_in` is `T_in` when
/// `V'_i >= 0`, else the span's `T`; `carried_out` the span's `T` when
/// `V'_{i+1} >= 0`, else the next span's):
///
/// ```text
/// L*dT~/dt = EA*(V'_{i+1} - V'_i) + carried_in*V'_i - carried_out*V'_{i+1} + (EA - T~)*dL/dt
/// ```
///
/// The stretching term carries the elastic `T~`, not the transmitted
/// tension: it is the rate of the stored unstretched length `L*(1 -
/// T~/EA)`, so the web-length identity stays exact with `web.D > 0`.
#[allow(clippy::too_many_arguments)] // the equation's own symbols, one each
pub fn elastic_tension_rate<S: Scalar>(
    ea: f64,
    length: S,
    length_rate: S,
    upstream_speed: S,
    downstream_speed: S,
    carried_in: S,
    carried_out: S,
    elastic: S,
) -> S {
    ((downstream_speed - upstream_speed) * ea + carried_in * upstream_speed
        - carried_out * downstream_speed
        + (-elastic + ea) * length_rate)
        / length
}

/// The span's strain rate `(V'_{i+1} - V'_i + dL/dt)/L`: what the
/// Kelvin-Voigt damping of MODEL.md §3 multiplies when the ends move (a
/// rigid rotation of the span strains nothing).
pub fn strain_rate<S: Scalar>(
    length: S,
    length_rate: S,
    upstream_speed: S,
    downstream_speed: S,
) -> S {
    (downstream_speed - upstream_speed + length_rate) / length
}

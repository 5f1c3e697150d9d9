//! MODEL.md §3: span tension, Kelvin-Voigt damping, slack, upwind transport.
//! Generic over [`Scalar`]; the branches are taken on the real part.

use super::scalar::Scalar;

/// Transmitted tension of a span: `max(T~ + D*(V_down - V_up)/L, 0)` when the
/// web is taut (`T~ > 0`), 0 while slack (`T~ <= 0`: the slack must be taken
/// up before tension returns).
pub fn transmitted<T: Scalar>(t_elastic: T, damping: f64, v_up: T, v_down: T, length: f64) -> T {
    if t_elastic.re() > 0.0 {
        (t_elastic + (v_down - v_up) * damping / length).max(0.0)
    } else {
        T::cst(0.0)
    }
}

/// [`transmitted`] with moving ends (LINES.md §1): the Kelvin-Voigt term
/// on the strain rate `stretching/L`, `stretching = V'_down - V'_up +
/// dL/dt`, on the current length (given as `1/L`).
pub fn transmitted_stretching<T: Scalar>(
    t_elastic: T,
    damping: f64,
    stretching: T,
    inverse_length: T,
) -> T {
    if t_elastic.re() > 0.0 {
        (t_elastic + stretching * damping * inverse_length).max(0.0)
    } else {
        T::cst(0.0)
    }
}

/// Tension transported across a roll of surface speed `v`, taken upwind:
/// the tension of the material arriving at the roll. `t_before` is the
/// tension upstream of the roll, `t_after` downstream.
pub fn transport_flux<T: Scalar>(v: T, t_before: T, t_after: T) -> T {
    if v.re() >= 0.0 {
        t_before * v
    } else {
        t_after * v
    }
}

/// `dT~/dt` of a span of length `length` (seed 3.33, generalised):
/// `L*dT~/dt = EA*(V_down - V_up) + flux_in - flux_out`, with the fluxes of
/// [`transport_flux`] at the upstream and downstream roll. The same flux
/// leaves one span and enters the next, so the sum over spans telescopes.
pub fn tension_rate<T: Scalar>(
    length: f64,
    ea: f64,
    v_up: T,
    v_down: T,
    flux_in: T,
    flux_out: T,
) -> T {
    ((v_down - v_up) * ea + flux_in - flux_out) / length
}

//! MODEL.md §3: span tension, Kelvin-Voigt damping, slack, upwind transport.

/// Transmitted tension of a span: `max(T~ + D*(V_down - V_up)/L, 0)` when the
/// web is taut (`T~ > 0`), 0 while slack (`T~ <= 0`: the slack must be taken
/// up before tension returns).
pub fn transmitted(t_elastic: f64, damping: f64, v_up: f64, v_down: f64, length: f64) -> f64 {
    if t_elastic > 0.0 {
        (t_elastic + damping * (v_down - v_up) / length).max(0.0)
    } else {
        0.0
    }
}

/// Tension transported across a roll of surface speed `v`, taken upwind:
/// the tension of the material arriving at the roll. `t_before` is the
/// tension upstream of the roll, `t_after` downstream.
pub fn transport_flux(v: f64, t_before: f64, t_after: f64) -> f64 {
    if v >= 0.0 {
        t_before * v
    } else {
        t_after * v
    }
}

/// `dT~/dt` of a span of length `length` (seed 3.33, generalised):
/// `L*dT~/dt = EA*(V_down - V_up) + flux_in - flux_out`, with the fluxes of
/// [`transport_flux`] at the upstream and downstream roll. The same flux
/// leaves one span and enters the next, so the sum over spans telescopes.
pub fn tension_rate(
    length: f64,
    ea: f64,
    v_up: f64,
    v_down: f64,
    flux_in: f64,
    flux_out: f64,
) -> f64 {
    (ea * (v_down - v_up) + flux_in - flux_out) / length
}

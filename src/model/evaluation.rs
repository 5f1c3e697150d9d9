//! One evaluation of the model, written once over [`Scalar`]: the
//! quantities of MODEL.md in its order ([`evaluate`]), then the
//! right-hand side ([`derivatives_of`]) or the outputs ([`outputs_of`]).
//! `Model` runs them on `f64`, `derivatives` on dual numbers.

use super::scalar::Scalar;
use super::{
    control, energy, ramp, roll, string, tension, Buffers, InputRamp, InputValues, Outputs,
    RollOutputs, SpanOutputs, StateLayout,
};
use crate::machine::{ControlMode, Machine};
use string::EndNodes;

/// Value at `t` of input `value` moving in direction `du` (0 when `du` has
/// no entry `k`, as for the `f64` evaluation).
fn input<T: Scalar>(value: f64, du: &[f64], k: usize) -> T {
    T::seeded(value, direction(du, k))
}

/// Entry `k` of a direction (0 when absent, as for the `f64` evaluation).
fn direction(du: &[f64], k: usize) -> f64 {
    du.get(k).copied().unwrap_or(0.0)
}

/// Fills `sc` with everything but the string accelerations: rolls,
/// tensions, roll accelerations, span speeds and end nodes, in the order of
/// MODEL.md (each quantity from the ones before it). `du` is the direction
/// of the inputs' values and of their rates (empty for `f64`).
#[allow(clippy::too_many_arguments)]
pub(super) fn evaluate<T: Scalar>(
    machine: &Machine,
    inertia: &[roll::Inertia],
    grids: &[string::Grid],
    lay: &StateLayout,
    inputs: &InputRamp,
    du: (&InputValues, &InputValues),
    t: f64,
    y: &[T],
    sc: &mut Buffers<T>,
) {
    let (du, du_rate) = du;
    let p = &machine.parameters;
    let web = &machine.web;
    let (h, rho_w, ea, m) = (web.h, web.rho, web.ea(), web.mass_per_length());
    let dt = t - inputs.t0;
    // The rate of v_ref is its input derivative plus the input v_ref_rate
    // (itself `value + rate*dt`): Model Exchange gives the rate that way.
    let (v_ref, v_ref_rate): (T, T) = (
        T::seeded(inputs.value.v_ref + inputs.rate.v_ref * dt, du.v_ref),
        T::seeded(
            inputs.rate.v_ref + (inputs.value.v_ref_rate + inputs.rate.v_ref_rate * dt),
            du_rate.v_ref + (du.v_ref_rate + du_rate.v_ref_rate * dt),
        ),
    );
    let nr = machine.rolls.len();
    let ns = machine.spans.len();
    let zero = T::cst(0.0);

    // Rolls: radius, inertia and their rates, surface speed (§2).
    for (k, roll) in machine.rolls.iter().enumerate() {
        let theta = y[lay.theta(k)];
        let r = roll::radius(roll, h, theta);
        let omega = if p.r2r_coupled {
            y[lay.omega(k)]
        } else {
            v_ref / r
        };
        let dr = roll::radius_rate(roll, h, omega);
        sc.r[k] = r;
        sc.dr[k] = dr;
        sc.j[k] = roll::inertia(&inertia[k], rho_w, r);
        sc.dj[k] = roll::inertia_rate(&inertia[k], rho_w, r, dr);
        sc.omega[k] = omega;
        sc.v[k] = r * omega;
    }

    if p.r2r_coupled {
        // Transmitted tensions (§3).
        for (i, span) in machine.spans.iter().enumerate() {
            sc.tension[i] =
                tension::transmitted(y[lay.tension(i)], web.D, sc.v[i], sc.v[i + 1], span.L);
        }
        // Roll accelerations (§2), torque from §5 or the input.
        for (k, roll) in machine.rolls.iter().enumerate() {
            let t_down = if k < ns { sc.tension[k] } else { zero };
            let t_up = if k > 0 { sc.tension[k - 1] } else { zero };
            let friction = roll::friction_torque(roll, sc.omega[k], p.friction_eps);
            let tau = if !roll.kind.has_motor() {
                zero
            } else if p.control_mode == ControlMode::SpeedRegulation {
                control::computed_torque(
                    &control::RollDynamics {
                        r: sc.r[k],
                        dr: sc.dr[k],
                        j: sc.j[k],
                        dj: sc.dj[k],
                        v: sc.v[k],
                        t_down,
                        t_up,
                        friction,
                    },
                    v_ref,
                    v_ref_rate,
                    p.lambda,
                    p.inertia_rate_term,
                )
            } else {
                input(
                    ramp(&inputs.value.tau, &inputs.rate.tau, k, dt).0,
                    &du.tau,
                    k,
                )
            };
            sc.tau[k] = tau;
            sc.domega[k] = roll::acceleration(
                sc.j[k],
                sc.r[k],
                t_down,
                t_up,
                tau,
                friction,
                sc.dj[k],
                sc.omega[k],
                p.inertia_rate_term,
            );
            sc.dv[k] = sc.r[k] * sc.domega[k] + sc.omega[k] * sc.dr[k];
        }
        // Span tension rates with upwind transport (§3).
        for (i, span) in machine.spans.iter().enumerate() {
            let t_in = if i == 0 {
                T::cst(p.T_unwind)
            } else {
                sc.tension[i - 1]
            };
            // Web unwound from the rewinder carries the last span's tension.
            let t_next = if i + 1 < ns {
                sc.tension[i + 1]
            } else {
                sc.tension[i]
            };
            let flux_in = tension::transport_flux(sc.v[i], t_in, sc.tension[i]);
            let flux_out = tension::transport_flux(sc.v[i + 1], sc.tension[i], t_next);
            sc.dtension[i] =
                tension::tension_rate(span.L, ea, sc.v[i], sc.v[i + 1], flux_in, flux_out);
            sc.speed[i] = (sc.v[i] + sc.v[i + 1]) * 0.5;
            sc.dspeed[i] = (sc.dv[i] + sc.dv[i + 1]) * 0.5;
        }
    } else {
        // Prescribed transport (§6): kinematics only, tensions held.
        for k in 0..nr {
            sc.tau[k] = zero;
            sc.dv[k] = v_ref_rate;
            sc.domega[k] = v_ref_rate / sc.r[k] - v_ref * sc.dr[k] / (sc.r[k] * sc.r[k]);
        }
        for (i, span) in machine.spans.iter().enumerate() {
            sc.tension[i] =
                tension::transmitted(y[lay.tension(i)], web.D, sc.v[i], sc.v[i + 1], span.L);
            sc.dtension[i] = zero;
            sc.speed[i] = v_ref;
            sc.dspeed[i] = v_ref_rate;
        }
    }

    // End nodes of every string (§4): roll-borne sources, the
    // disturbance input upstream, boundary control at either end.
    let n = lay.n;
    for (i, span) in machine.spans.iter().enumerate() {
        let (up, down) = (&machine.rolls[i], &machine.rolls[i + 1]);
        let (mut w0, mut w0_rate) = string::roll_boundary(
            up.kind.is_winder(),
            p.radius_coupling,
            sc.r[i],
            up.R0,
            sc.dr[i],
            up.e,
            y[lay.theta(i)],
            sc.omega[i],
        );
        let (dist, dist_rate) = ramp(&inputs.value.disturbance, &inputs.rate.disturbance, i, dt);
        w0 += input(dist, &du.disturbance, i);
        w0_rate += input(dist_rate, &du_rate.disturbance, i);
        // The input disturbance_rate adds to the disturbance's rate, as
        // v_ref_rate does to v_ref's (Model Exchange has no input derivatives).
        let given = ramp(
            &inputs.value.disturbance_rate,
            &inputs.rate.disturbance_rate,
            i,
            dt,
        )
        .0;
        w0_rate += T::seeded(
            given,
            direction(&du.disturbance_rate, i) + direction(&du_rate.disturbance_rate, i) * dt,
        );
        let b = lay.strings[i];
        let dx = grids[i].dx;
        // Upstream control displaces the contact point from its roll-borne
        // position (MODEL.md §4): w_0 = source + disturbance + z_0.
        let mut z0_rate = zero;
        if let Some(e) = b.w_start {
            w0 += y[e];
            if sc.tension[i].re() > 0.0 {
                let c = (sc.tension[i] / m).sqrt();
                z0_rate = string::upstream_control_rate(
                    span.g_v_up,
                    span.g_c_up,
                    sc.speed[i],
                    c,
                    w0,
                    y[b.w],
                    dx,
                );
            }
            w0_rate += z0_rate;
        }
        let (wn, wn_rate) = match b.w_end {
            Some(e) => {
                let wn = y[e];
                let rate = if sc.tension[i].re() > 0.0 {
                    let c = (sc.tension[i] / m).sqrt();
                    string::boundary_control_rate(
                        span.g_v,
                        span.g_c,
                        sc.speed[i],
                        c,
                        wn,
                        y[b.w + n - 2],
                        dx,
                    )
                } else {
                    zero
                };
                (wn, rate)
            }
            None => string::roll_boundary(
                down.kind.is_winder(),
                p.radius_coupling,
                sc.r[i + 1],
                down.R0,
                sc.dr[i + 1],
                down.e,
                y[lay.theta(i + 1)],
                sc.omega[i + 1],
            ),
        };
        sc.ends[i] = EndNodes {
            w0,
            w0_rate,
            wn,
            wn_rate,
            z0_rate,
        };
    }
}

/// The right-hand side `dy` from an evaluated `sc` at state `y`.
pub(super) fn derivatives_of<T: Scalar>(
    machine: &Machine,
    grids: &[string::Grid],
    lay: &StateLayout,
    sc: &Buffers<T>,
    y: &[T],
    dy: &mut [T],
) {
    for k in 0..lay.rolls {
        dy[lay.theta(k)] = sc.omega[k];
        dy[lay.omega(k)] = sc.domega[k];
    }
    for i in 0..lay.spans {
        dy[lay.tension(i)] = sc.dtension[i];
    }
    let m = machine.web.mass_per_length();
    let d_over_m = machine.web.d / m;
    // Interior nodes of a span: w_1..w_{n-1}, then wdot_1..wdot_{n-1}.
    let nodes = lay.n - 1;
    for (i, &grid) in grids.iter().enumerate() {
        let b = lay.strings[i];
        let ends = &sc.ends[i];
        let tension = sc.tension[i];
        let (dw, dwdot) = dy[b.w..b.wdot + nodes].split_at_mut(b.wdot - b.w);
        if tension.re() <= 0.0 {
            // Slack web is no string: its transverse states are held.
            dw.fill(T::cst(0.0));
            dwdot.fill(T::cst(0.0));
            if let Some(e) = b.w_end {
                dy[e] = T::cst(0.0);
            }
            if let Some(e) = b.w_start {
                dy[e] = T::cst(0.0);
            }
            continue;
        }
        let coef = string::StringCoefficients {
            v: sc.speed[i],
            dv: sc.dspeed[i],
            c2: tension / m,
            damping: d_over_m,
            grid,
        };
        string::accelerations(
            &coef,
            &y[b.w..b.w + nodes],
            &y[b.wdot..b.wdot + nodes],
            ends,
            dw,
            dwdot,
        );
        if let Some(e) = b.w_end {
            dy[e] = ends.wn_rate;
        }
        if let Some(e) = b.w_start {
            dy[e] = ends.z0_rate;
        }
    }
}

/// Every output from an evaluated `sc` at state `y`: the real parts into
/// `out`, the derivative parts into `d_out` when given.
pub(super) fn outputs_of<T: Scalar>(
    machine: &Machine,
    lay: &StateLayout,
    sc: &Buffers<T>,
    y: &[T],
    out: &mut Outputs,
    mut d_out: Option<&mut Outputs>,
) {
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    for o in std::iter::once(&mut *out).chain(d_out.as_deref_mut()) {
        if o.rolls.len() != nr {
            o.rolls = vec![RollOutputs::default(); nr];
        }
        if o.spans.len() != ns {
            o.spans = vec![SpanOutputs::default(); ns];
        }
    }
    let m = machine.web.mass_per_length();
    let n = lay.n;
    for k in 0..nr {
        let values = [
            sc.omega[k],
            y[lay.theta(k)],
            sc.r[k],
            sc.j[k],
            sc.v[k],
            sc.tau[k],
        ];
        out.rolls[k] = RollOutputs::from_values(values.map(T::re));
        if let Some(d) = d_out.as_deref_mut() {
            d.rolls[k] = RollOutputs::from_values(values.map(T::eps));
        }
    }
    for i in 0..ns {
        let span = &machine.spans[i];
        let b = lay.strings[i];
        let w = &y[b.w..b.w + n - 1];
        let wdot = &y[b.wdot..b.wdot + n - 1];
        let ends = &sc.ends[i];
        let tension = sc.tension[i];
        let c = (tension / m).sqrt();
        let v = sc.speed[i];
        let at = |s: f64| string::interpolate(w, ends.w0, ends.wn, s);
        let values = [
            tension,
            v,
            energy::v_star(v, c),
            at(0.25),
            at(0.5),
            at(0.75),
            at(span.x_probe),
            at(0.5) - (ends.w0 + ends.wn) * 0.5,
            energy::span_energy(m, tension, v, span.L / n as f64, w, wdot, ends),
            energy::first_frequency(v, c, span.L, tension),
        ];
        let slack = tension.re() <= 0.0;
        out.spans[i] = SpanOutputs::from_values(values.map(T::re), slack);
        if let Some(d) = d_out.as_deref_mut() {
            d.spans[i] = SpanOutputs::from_values(values.map(T::eps), false);
        }
    }
}

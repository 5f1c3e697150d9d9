//! One evaluation of the model, written once over [`Scalar`]: the
//! quantities of MODEL.md in its order ([`evaluate`]), then the
//! right-hand side ([`derivatives_of`]) or the outputs ([`outputs_of`]).
//! `Model` runs them on `f64`, `derivatives` on dual numbers.

use super::scalar::Scalar;
use super::{
    control, energy, ramp, roll, string, tension, Buffers, InputRamp, InputValues, Outputs,
    RollOutputs, RollState, SpanOutputs, StateLayout,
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
    let d_over_m = web.d / m;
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
    let zero = T::cst(0.0);
    // Cut once to their lengths (validation: one roll more than spans, span
    // i between rolls i and i+1), so that the loops below index within
    // bounds the compiler can see.
    let ns = machine.spans.len();
    let nr = ns + 1;
    debug_assert_eq!(machine.rolls.len(), nr);
    let rolls = &mut sc.rolls[..nr];
    let spans = &mut sc.spans[..ns];
    let inertia = &inertia[..nr];

    // Rolls: radius, inertia and their rates, surface speed (§2).
    for (k, (roll, law)) in machine.rolls.iter().zip(inertia).enumerate() {
        let theta = y[lay.theta(k)];
        let r = roll::radius(roll, h, theta);
        let omega = if p.r2r_coupled {
            y[lay.omega(k)]
        } else {
            v_ref / r
        };
        let dr = roll::radius_rate(roll, h, omega);
        rolls[k] = RollState {
            r,
            dr,
            j: roll::inertia(law, rho_w, r),
            dj: roll::inertia_rate(law, rho_w, r, dr),
            omega,
            // Set below, for either kind of transport.
            domega: zero,
            v: r * omega,
            dv: zero,
            tau: zero,
        };
    }

    if p.r2r_coupled {
        // Transmitted tensions (§3).
        for (i, span) in machine.spans.iter().enumerate() {
            spans[i].tension =
                tension::transmitted(y[lay.tension(i)], web.D, rolls[i].v, rolls[i + 1].v, span.L);
        }
        // Roll accelerations (§2), torque from §5 or the input.
        for (k, roll) in machine.rolls.iter().enumerate() {
            let t_down = if k < ns { spans[k].tension } else { zero };
            let t_up = if k > 0 { spans[k - 1].tension } else { zero };
            let st = &mut rolls[k];
            let friction = roll::friction_torque(roll, st.omega, p.friction_eps);
            let tau = if !roll.kind.has_motor() {
                zero
            } else if p.control_mode == ControlMode::SpeedRegulation {
                control::computed_torque(
                    &control::RollDynamics {
                        r: st.r,
                        dr: st.dr,
                        j: st.j,
                        dj: st.dj,
                        v: st.v,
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
            st.tau = tau;
            st.domega = roll::acceleration(
                st.j,
                st.r,
                t_down,
                t_up,
                tau,
                friction,
                st.dj,
                st.omega,
                p.inertia_rate_term,
            );
            st.dv = st.r * st.domega + st.omega * st.dr;
        }
        // Span tension rates with upwind transport (§3).
        for (i, span) in machine.spans.iter().enumerate() {
            let t_in = if i == 0 {
                T::cst(p.T_unwind)
            } else {
                spans[i - 1].tension
            };
            // Web unwound from the rewinder carries the last span's tension.
            let t_next = if i + 1 < ns {
                spans[i + 1].tension
            } else {
                spans[i].tension
            };
            let (up, down) = (&rolls[i], &rolls[i + 1]);
            let st = &mut spans[i];
            let flux_in = tension::transport_flux(up.v, t_in, st.tension);
            let flux_out = tension::transport_flux(down.v, st.tension, t_next);
            st.dtension = tension::tension_rate(span.L, ea, up.v, down.v, flux_in, flux_out);
            st.speed = (up.v + down.v) * 0.5;
            st.dspeed = (up.dv + down.dv) * 0.5;
        }
    } else {
        // Prescribed transport (§6): kinematics only, tensions held.
        for st in rolls.iter_mut() {
            st.tau = zero;
            st.dv = v_ref_rate;
            st.domega = v_ref_rate / st.r - v_ref * st.dr / (st.r * st.r);
        }
        for (i, span) in machine.spans.iter().enumerate() {
            let st = &mut spans[i];
            st.tension =
                tension::transmitted(y[lay.tension(i)], web.D, rolls[i].v, rolls[i + 1].v, span.L);
            st.dtension = zero;
            st.speed = v_ref;
            st.dspeed = v_ref_rate;
        }
    }

    // End nodes of every string (§4): roll-borne sources, the
    // disturbance input upstream, boundary control at either end.
    let n = lay.n;
    for (i, span) in machine.spans.iter().enumerate() {
        let (up, down) = (&machine.rolls[i], &machine.rolls[i + 1]);
        let (at_up, at_down) = (&rolls[i], &rolls[i + 1]);
        let (mut w0, mut w0_rate) = string::roll_boundary(
            up.kind.is_winder(),
            p.radius_coupling,
            at_up.r,
            up.R0,
            at_up.dr,
            up.e,
            y[lay.theta(i)],
            at_up.omega,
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
        let st = &mut spans[i];
        // Upstream control displaces the contact point from its roll-borne
        // position (MODEL.md §4): w_0 = source + disturbance + z_0.
        let mut z0_rate = zero;
        if let Some(e) = b.w_start {
            w0 += y[e];
            if st.tension.re() > 0.0 {
                let c = (st.tension / m).sqrt();
                z0_rate = string::upstream_control_rate(
                    span.g_v_up,
                    span.g_c_up,
                    st.speed,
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
                let rate = if st.tension.re() > 0.0 {
                    let c = (st.tension / m).sqrt();
                    string::boundary_control_rate(
                        span.g_v,
                        span.g_c,
                        st.speed,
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
                at_down.r,
                down.R0,
                at_down.dr,
                down.e,
                y[lay.theta(i + 1)],
                at_down.omega,
            ),
        };
        st.ends = EndNodes {
            w0,
            w0_rate,
            wn,
            wn_rate,
            z0_rate,
        };
        // For every span here, before any span's nodes (`derivatives_of`):
        // the spans' divisions then overlap.
        st.stencil = string::StringCoefficients {
            v: st.speed,
            dv: st.dspeed,
            c2: st.tension / m,
            damping: d_over_m,
            grid: grids[i],
        }
        .stencil();
    }
}

/// The right-hand side `dy` from an evaluated `sc` at state `y`.
pub(super) fn derivatives_of<T: Scalar>(lay: &StateLayout, sc: &Buffers<T>, y: &[T], dy: &mut [T]) {
    for (k, st) in sc.rolls.iter().enumerate() {
        dy[lay.theta(k)] = st.omega;
        dy[lay.omega(k)] = st.domega;
    }
    for (i, st) in sc.spans.iter().enumerate() {
        dy[lay.tension(i)] = st.dtension;
    }
    // Interior nodes of a span: w_1..w_{n-1}, then wdot_1..wdot_{n-1}.
    let nodes = lay.n - 1;
    for (i, st) in sc.spans.iter().enumerate() {
        let b = lay.strings[i];
        let (dw, dwdot) = dy[b.w..b.wdot + nodes].split_at_mut(b.wdot - b.w);
        if st.tension.re() <= 0.0 {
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
        string::accelerations(
            &st.stencil,
            &y[b.w..b.w + nodes],
            &y[b.wdot..b.wdot + nodes],
            &st.ends,
            dw,
            dwdot,
        );
        if let Some(e) = b.w_end {
            dy[e] = st.ends.wn_rate;
        }
        if let Some(e) = b.w_start {
            dy[e] = st.ends.z0_rate;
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
    for (k, st) in sc.rolls.iter().enumerate() {
        let values = [st.omega, y[lay.theta(k)], st.r, st.j, st.v, st.tau];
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
        let st = &sc.spans[i];
        let ends = &st.ends;
        let tension = st.tension;
        let c = (tension / m).sqrt();
        let v = st.speed;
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

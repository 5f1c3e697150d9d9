//! One evaluation of the model, written once over [`Scalar`]: the
//! quantities of MODEL.md in its order ([`evaluate`]), then the
//! right-hand side ([`derivatives_of`]) or the outputs ([`outputs_of`]).
//! `Model` runs them on `f64`, `derivatives` on dual numbers.

use super::line::{LineData, Modes};
use super::modal::{self, Basis};
use super::scalar::Scalar;
use super::traction::{self, SpanLinear, TractionData};
use super::{
    control, energy, line_rhs, ramp, roll, string, tension, Buffers, DancerOutputs, InputRamp,
    InputValues, LoadCellOutputs, Outputs, RollOutputs, RollState, SpanOutputs, SpanState,
    StateLayout, TractionOutputs,
};
use crate::geometry::Vec2;
use crate::machine::{ControlMode, Machine};
use string::EndNodes;

/// Value at `t` of input `value` moving in direction `du` (0 when `du` has
/// no entry `k`, as for the `f64` evaluation).
pub(super) fn input<T: Scalar>(value: f64, du: &[f64], k: usize) -> T {
    T::seeded(value, direction(du, k))
}

/// Entry `k` of a direction (0 when absent, as for the `f64` evaluation).
pub(super) fn direction(du: &[f64], k: usize) -> f64 {
    du.get(k).copied().unwrap_or(0.0)
}

/// Fills `sc` with everything but the string accelerations: rolls,
/// tensions, roll accelerations, span speeds and end nodes, in the order of
/// MODEL.md (each quantity from the ones before it). `du` is the direction
/// of the inputs' values and of their rates (empty for `f64`).
#[allow(clippy::too_many_arguments)]
pub(super) fn evaluate<T: Scalar>(
    machine: &Machine,
    (line, grip): (Option<&LineData>, Option<&TractionData>),
    modes: &Modes,
    inertia: &[roll::Inertia],
    grids: &[string::Grid],
    basis: Option<&Basis>,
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
            vw: r * omega,
        };
    }

    if let Some(line) = line {
        line_rhs::evaluate_line(
            machine,
            (line, grip),
            modes,
            basis,
            lay,
            inputs,
            (du, du_rate),
            dt,
            y,
            sc,
            (v_ref, v_ref_rate),
        );
        return;
    }

    if p.r2r_coupled {
        // Transmitted tensions (§3) at the web's speeds over the rolls.
        let tensions = |spans: &mut [SpanState<T>], rolls: &[RollState<T>]| {
            for (i, span) in machine.spans.iter().enumerate() {
                spans[i].tension = tension::transmitted(
                    y[lay.tension(i)],
                    web.D,
                    rolls[i].vw,
                    rolls[i + 1].vw,
                    span.L,
                );
            }
        };
        tensions(&mut sc.spans[..ns], &sc.rolls[..nr]);
        // Traction (LINES.md §3): the web's speed over each slipping roll.
        if let Some(grip) = grip {
            let rate_form = web.D == 0.0;
            let slipping = traction::traction_pass(
                grip,
                modes,
                inputs,
                (du, du_rate),
                dt,
                rate_form,
                sc,
                |_, _| zero,
                |i, sc| thesis_linear(machine, y, lay, sc, i, rate_form),
            );
            if slipping {
                tensions(&mut sc.spans[..ns], &sc.rolls[..nr]);
            }
        }
        let rolls = &mut sc.rolls[..nr];
        let spans = &mut sc.spans[..ns];
        accelerate_rolls(
            machine,
            &modes.brake,
            rolls,
            spans,
            inputs,
            du,
            dt,
            (v_ref, v_ref_rate),
        );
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
            let flux_in = tension::transport_flux(up.vw, t_in, st.tension);
            let flux_out = tension::transport_flux(down.vw, st.tension, t_next);
            st.dtension = tension::tension_rate(span.L, ea, up.vw, down.vw, flux_in, flux_out);
            st.speed = (up.vw + down.vw) * 0.5;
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

    let rolls = &sc.rolls[..nr];
    let spans = &mut sc.spans[..ns];
    // End nodes of every string (§4): roll-borne sources, the
    // disturbance input upstream, boundary control at either end.
    for (i, span) in machine.spans.iter().enumerate() {
        let (up, down) = (&machine.rolls[i], &machine.rolls[i + 1]);
        let (at_up, at_down) = (&rolls[i], &rolls[i + 1]);
        let source_up = string::roll_boundary(
            up.kind.is_winder(),
            p.radius_coupling,
            at_up.r,
            up.R0,
            at_up.dr,
            up.e,
            y[lay.theta(i)],
            at_up.omega,
        );
        let source_down = || {
            string::roll_boundary(
                down.kind.is_winder(),
                p.radius_coupling,
                at_down.r,
                down.R0,
                at_down.dr,
                down.e,
                y[lay.theta(i + 1)],
                at_down.omega,
            )
        };
        let st = &mut spans[i];
        let b = lay.strings[i];
        let neighbours = match basis {
            None => Neighbours::Grid {
                first: y[b.w],
                last: y[b.w + lay.n - 2],
                dx: grids[i].dx,
            },
            Some(basis) => Neighbours::Modal {
                basis,
                q: &y[b.w..b.wdot],
                length: T::cst(span.L),
            },
        };
        st.ends = end_nodes(
            span,
            lay,
            i,
            y,
            (st.tension, st.speed),
            m,
            source_up,
            source_down,
            disturbance(inputs, (du, du_rate), i, dt),
            neighbours,
        );
        if basis.is_some() {
            st.modal = modal::Coefficients {
                v: st.speed,
                dv: st.dspeed,
                c2: st.tension / m,
                damping: d_over_m,
                length: T::cst(span.L),
            };
            continue;
        }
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

/// What boundary control reads next to a controlled end: the grid's first
/// and last interior nodes and its interval (`f64` on a fixed length, `T`
/// on a line whose spans change length), or the modal string's
/// coefficients and length, whose end slopes are exact.
pub(super) enum Neighbours<'a, T, D> {
    Grid {
        first: T,
        last: T,
        dx: D,
    },
    Modal {
        basis: &'a Basis,
        q: &'a [T],
        length: T,
    },
}

/// Span `i`'s transmitted tension (`rate_form`: its rate, `web.D = 0`) on
/// a line without geometry as a linear function of the slip speeds at its
/// ends (LINES.md §3; docs/model.md, "Traction"). A slack span's is 0.
fn thesis_linear<T: Scalar>(
    machine: &Machine,
    y: &[T],
    lay: &StateLayout,
    sc: &Buffers<T>,
    i: usize,
    rate_form: bool,
) -> SpanLinear<T> {
    let zero = T::cst(0.0);
    let st = &sc.spans[i];
    let slack = SpanLinear {
        base: zero,
        up: zero,
        down: zero,
    };
    let elastic = y[lay.tension(i)];
    if elastic.re() <= 0.0 {
        return slack;
    }
    let l = machine.spans[i].L;
    let (up, down) = (&sc.rolls[i], &sc.rolls[i + 1]);
    if !rate_form {
        // Kelvin-Voigt before the clamp at 0 of `tension::transmitted`: at
        // the surface speeds the damped tension may be below 0, and the web
        // slipping over the roll is what brings it back.
        let g = machine.web.D / l;
        return SpanLinear {
            base: elastic + (down.vw - up.vw) * g,
            up: T::cst(-g),
            down: T::cst(g),
        };
    }
    if st.tension.re() <= 0.0 {
        return slack;
    }
    let ea = machine.web.ea();
    let (t_in, t_next) = neighbour_tensions(machine, &sc.spans, i);
    let t = st.tension;
    let flux_in = tension::transport_flux(up.vw, t_in, t);
    let flux_out = tension::transport_flux(down.vw, t, t_next);
    rate_linear(
        tension::tension_rate(l, ea, up.vw, down.vw, flux_in, flux_out),
        ea,
        (up.vw, down.vw),
        (t_in, t, t_next),
        T::cst(l),
    )
}

/// The tension arriving at span `i` (`T_unwind` for the first) and the one
/// after it (its own for the last: web unwound from the rewinder).
pub(super) fn neighbour_tensions<T: Scalar>(
    machine: &Machine,
    spans: &[SpanState<T>],
    i: usize,
) -> (T, T) {
    let ns = spans.len();
    let t_in = if i == 0 {
        T::cst(machine.parameters.T_unwind)
    } else {
        spans[i - 1].tension
    };
    let t_next = if i + 1 < ns {
        spans[i + 1].tension
    } else {
        spans[i].tension
    };
    (t_in, t_next)
}

/// A tension rate `base` as a linear form in its ends' speeds: from
/// `L*dT~/dt = EA*(V_d - V_u) + flux(V_u) - flux(V_d) + ...`, the upwind
/// fluxes carrying the tension behind each end (MODEL.md §3).
pub(super) fn rate_linear<T: Scalar>(
    base: T,
    ea: f64,
    (v_up, v_down): (T, T),
    (t_in, t, t_next): (T, T, T),
    length: T,
) -> SpanLinear<T> {
    let carried_in = if v_up.re() >= 0.0 { t_in } else { t };
    let carried_out = if v_down.re() >= 0.0 { t } else { t_next };
    SpanLinear {
        base,
        up: (carried_in - ea) / length,
        down: (-carried_out + ea) / length,
    }
}

/// Span `i`'s disturbance input at `t`: its value, its rate as an input
/// derivative and the rate given as the input `disturbance_rate` (Model
/// Exchange has no input derivatives), each seeded with its direction.
pub(super) fn disturbance<T: Scalar>(
    inputs: &InputRamp,
    (du, du_rate): (&InputValues, &InputValues),
    i: usize,
    dt: f64,
) -> (T, T, T) {
    let (dist, dist_rate) = ramp(&inputs.value.disturbance, &inputs.rate.disturbance, i, dt);
    let given = ramp(
        &inputs.value.disturbance_rate,
        &inputs.rate.disturbance_rate,
        i,
        dt,
    )
    .0;
    (
        input(dist, &du.disturbance, i),
        input(dist_rate, &du_rate.disturbance, i),
        T::seeded(
            given,
            direction(&du.disturbance_rate, i) + direction(&du_rate.disturbance_rate, i) * dt,
        ),
    )
}

/// The end nodes of span `i`'s string (MODEL.md §4): the roll-borne
/// source upstream plus the disturbance (value, rate, given rate) plus the
/// upstream control displacement `z_0`; downstream the control state `w_n`
/// or the roll-borne source. Boundary control reads `neighbours`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn end_nodes<T, D>(
    span: &crate::machine::Span,
    lay: &StateLayout,
    i: usize,
    y: &[T],
    (tension, speed): (T, T),
    m: f64,
    (mut w0, mut w0_rate): (T, T),
    source_down: impl FnOnce() -> (T, T),
    (dist, dist_rate, given): (T, T, T),
    neighbours: Neighbours<'_, T, D>,
) -> EndNodes<T>
where
    T: Scalar + std::ops::Div<D, Output = T>,
    D: Copy,
{
    let zero = T::cst(0.0);
    w0 += dist;
    w0_rate += dist_rate;
    w0_rate += given;
    let b = lay.strings[i];
    // The modal string's end slopes need both ends' values (its lifting).
    let (wn, source_rate) = match b.w_end {
        Some(e) => (y[e], None),
        None => {
            let (w, rate) = source_down();
            (w, Some(rate))
        }
    };
    let slopes = |w0: T| match &neighbours {
        Neighbours::Modal { basis, q, length } => Some(basis.end_slopes(q, w0, wn, *length)),
        Neighbours::Grid { .. } => None,
    };
    // Upstream control displaces the contact point from its roll-borne
    // position (MODEL.md §4): w_0 = source + disturbance + z_0.
    let mut z0_rate = zero;
    if let Some(e) = b.w_start {
        w0 += y[e];
        if tension.re() > 0.0 {
            let c = (tension / m).sqrt();
            let (g_v, g_c) = (span.g_v_up, span.g_c_up);
            z0_rate = match (&neighbours, slopes(w0)) {
                (Neighbours::Grid { first, dx, .. }, _) => {
                    string::upstream_control_rate(g_v, g_c, speed, c, w0, *first, *dx)
                }
                (_, Some((up, _))) => modal::upstream_control_rate(g_v, g_c, speed, c, up),
                (_, None) => zero,
            };
        }
        w0_rate += z0_rate;
    }
    let wn_rate = match source_rate {
        Some(rate) => rate,
        None if tension.re() > 0.0 => {
            let c = (tension / m).sqrt();
            let (g_v, g_c) = (span.g_v, span.g_c);
            match (&neighbours, slopes(w0)) {
                (Neighbours::Grid { last, dx, .. }, _) => {
                    string::boundary_control_rate(g_v, g_c, speed, c, wn, *last, *dx)
                }
                (_, Some((_, down))) => modal::boundary_control_rate(g_v, g_c, speed, c, down),
                (_, None) => zero,
            }
        }
        None => zero,
    };
    EndNodes {
        w0,
        w0_rate,
        wn,
        wn_rate,
        z0_rate,
    }
}

/// Roll accelerations (MODEL.md §2) from the spans' transmitted tensions,
/// the torque from §5 or the input.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn accelerate_rolls<T: Scalar>(
    machine: &Machine,
    brake: &[i8],
    rolls: &mut [RollState<T>],
    spans: &[SpanState<T>],
    inputs: &InputRamp,
    du: &InputValues,
    dt: f64,
    (v_ref, v_ref_rate): (T, T),
) {
    let p = &machine.parameters;
    let ns = spans.len();
    let zero = T::cst(0.0);
    // The braked rolls' modes in web order (MODEL.md §2).
    let mut braked = brake.iter();
    for (k, roll) in machine.rolls.iter().enumerate() {
        let t_down = if k < ns { spans[k].tension } else { zero };
        let t_up = if k > 0 { spans[k - 1].tension } else { zero };
        let st = &mut rolls[k];
        let mode = if roll.has_brake() {
            braked.next().copied()
        } else {
            None
        };
        let friction = match mode {
            None => roll::friction_torque(roll, st.omega, p.friction_eps),
            Some(m) => roll::brake_torque(roll, m, st.omega),
        };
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
        // Held: `Omega' = 0` exactly, so its rows of the Jacobian are zero.
        st.domega = if mode == Some(0) {
            zero
        } else {
            roll::acceleration(
                st.j,
                st.r,
                t_down,
                t_up,
                tau,
                friction,
                st.dj,
                st.omega,
                p.inertia_rate_term,
            )
        };
        st.dv = st.r * st.domega + st.omega * st.dr;
    }
}

/// The right-hand side `dy` from an evaluated `sc` at state `y`.
pub(super) fn derivatives_of<T: Scalar>(
    line: Option<&LineData>,
    lay: &StateLayout,
    basis: Option<&Basis>,
    sc: &Buffers<T>,
    y: &[T],
    dy: &mut [T],
) {
    for (k, st) in sc.rolls.iter().enumerate() {
        dy[lay.theta(k)] = st.omega;
        dy[lay.omega(k)] = st.domega;
    }
    if let Some(line) = line {
        // LINES.md §2: q' and q'' (0 at a stop, where q' is 0 too).
        for (st, &q) in sc.dancers.iter().zip(&lay.dancers) {
            dy[q] = st.q_rate;
            dy[q + 1] = st.q_accel;
        }
        // LINES.md §4: tau_lc*F_lc' = F_web.a - F_lc.
        for ((cell, f), at) in line.cells.iter().zip(&sc.cells).zip(&lay.cells) {
            if let Some(at) = *at {
                let along = f.dot(Vec2::cst(cell.axis.x, cell.axis.y));
                dy[at] = (along - y[at]) / cell.lag;
            }
        }
    }
    for (i, st) in sc.spans.iter().enumerate() {
        dy[lay.tension(i)] = st.dtension;
    }
    // Interior nodes of a span: w_1..w_{n-1}, then wdot_1..wdot_{n-1}
    // (a modal string: q_1..q_K, then r_1..r_K).
    let nodes = lay.nodes();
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
        match basis {
            None => string::accelerations(
                &st.stencil,
                &y[b.w..b.w + nodes],
                &y[b.wdot..b.wdot + nodes],
                &st.ends,
                dw,
                dwdot,
            ),
            Some(basis) => basis.accelerations(
                &st.modal,
                &y[b.w..b.w + nodes],
                &y[b.wdot..b.wdot + nodes],
                &st.ends,
                dw,
                dwdot,
            ),
        }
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
#[allow(clippy::too_many_arguments)]
pub(super) fn outputs_of<T: Scalar>(
    machine: &Machine,
    (line, grip): (Option<&LineData>, Option<&TractionData>),
    modes: &Modes,
    lay: &StateLayout,
    basis: Option<&Basis>,
    sc: &Buffers<T>,
    y: &[T],
    out: &mut Outputs,
    mut d_out: Option<&mut Outputs>,
) {
    let (nr, ns) = (machine.rolls.len(), machine.spans.len());
    let (nd, nc) = line.map_or((0, 0), |l| (l.dancers.len(), l.cells.len()));
    for o in std::iter::once(&mut *out).chain(d_out.as_deref_mut()) {
        if o.rolls.len() != nr {
            o.rolls = vec![RollOutputs::default(); nr];
        }
        if o.spans.len() != ns {
            o.spans = vec![SpanOutputs::default(); ns];
        }
        if o.dancers.len() != nd {
            o.dancers = vec![DancerOutputs::default(); nd];
        }
        if o.load_cells.len() != nc {
            o.load_cells = vec![LoadCellOutputs::default(); nc];
        }
        if o.traction.len() != sc.traction.len() {
            o.traction = vec![TractionOutputs::default(); sc.traction.len()];
        }
    }
    // LINES.md §3: each traction roll's web speed, mode, coefficient, film.
    for (j, st) in sc.traction.iter().enumerate() {
        let k = grip.map_or(0, |g| g.rolls[j].roll);
        let values = [sc.rolls[k].vw, st.mu_eff, st.h_air];
        let slip = i32::from(modes.slip.get(j).copied().unwrap_or(0));
        let air = grip.is_some_and(|g| g.air.is_some());
        out.traction[j] = TractionOutputs::from_values(values.map(T::re), slip, air);
        if let Some(d) = d_out.as_deref_mut() {
            d.traction[j] = TractionOutputs::from_values(values.map(T::eps), 0, air);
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
    let nodes = lay.nodes();
    for i in 0..ns {
        let span = &machine.spans[i];
        let b = lay.strings[i];
        let w = &y[b.w..b.w + nodes];
        let wdot = &y[b.wdot..b.wdot + nodes];
        let st = &sc.spans[i];
        let ends = &st.ends;
        let tension = st.tension;
        let c = (tension / m).sqrt();
        let v = st.speed;
        let at = |s: f64| match basis {
            None => string::interpolate(w, ends.w0, ends.wn, s),
            Some(basis) => basis.displacement(w, ends.w0, ends.wn, s),
        };
        let (energy, f1) = match (line, basis) {
            // The modal field's own energy, on its length.
            (_, Some(basis)) => {
                let length = st.modal.length;
                (
                    basis.energy(m, tension, v, length, w, wdot, ends),
                    energy::first_frequency(v, c, length, tension),
                )
            }
            // On the span's current length (LINES.md §1).
            (Some(_), None) => {
                let length = sc.paths[i].span.length;
                (
                    energy::span_energy(m, tension, v, length / n as f64, w, wdot, ends),
                    energy::first_frequency(v, c, length, tension),
                )
            }
            (None, None) => (
                energy::span_energy(m, tension, v, span.L / n as f64, w, wdot, ends),
                energy::first_frequency(v, c, span.L, tension),
            ),
        };
        let values = [
            tension,
            v,
            energy::v_star(v, c),
            at(0.25),
            at(0.5),
            at(0.75),
            at(span.x_probe),
            at(0.5) - (ends.w0 + ends.wn) * 0.5,
            energy,
            f1,
        ];
        let slack = tension.re() <= 0.0;
        let broken = modes.broken.get(i).copied().unwrap_or(false);
        out.spans[i] = SpanOutputs::from_values(values.map(T::re), slack, broken);
        if let Some(d) = d_out.as_deref_mut() {
            d.spans[i] = SpanOutputs::from_values(values.map(T::eps), false, false);
        }
    }
    let Some(line) = line else { return };
    for (d, st) in sc.dancers.iter().enumerate() {
        let values = [st.q, st.q_rate, st.generalised_web_force];
        let stop = i32::from(modes.stops[d]);
        out.dancers[d] = DancerOutputs::from_values(values.map(T::re), stop);
        if let Some(o) = d_out.as_deref_mut() {
            o.dancers[d] = DancerOutputs::from_values(values.map(T::eps), 0);
        }
    }
    for (c, (cell, f)) in line.cells.iter().zip(&sc.cells).enumerate() {
        let axis = Vec2::cst(cell.axis.x, cell.axis.y);
        let measured = match lay.cells[c] {
            Some(at) => y[at],
            None => f.dot(axis),
        };
        // An indicator calibrated for equal tensions T either side reads
        // F_lc/|(d_out - d_in).a| on the path at the start (LINES.md §4).
        let values = [f.x, f.y, measured, measured / cell.gain];
        out.load_cells[c] = LoadCellOutputs::from_values(values.map(T::re));
        if let Some(o) = d_out.as_deref_mut() {
            o.load_cells[c] = LoadCellOutputs::from_values(values.map(T::eps));
        }
    }
}

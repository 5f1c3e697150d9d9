//! The evaluation of a line with geometry (LINES.md §1, §2, §4, §5): the
//! same quantities as `evaluation::evaluate`, in its order, with the web
//! path at the current radii and dancer positions. Each span's ends move:
//! its tension equation gains the stretching term and uses the web's
//! speeds relative to the moving tangent points, its string lives on the
//! current length, and its end nodes follow the tangent points along the
//! reference normal. The derivation is in docs/model.md, "Real lines".

use super::evaluation::{accelerate_rolls, disturbance, end_nodes, input, Neighbours};
use super::evaluation::{neighbour_tensions, rate_linear};
use super::line::{self, LineData, Modes};
use super::modal::{self, Basis};
use super::scalar::Scalar;
use super::traction::{self, SpanLinear, TractionData};
use super::{ramp, roll, string, tension, Buffers, InputRamp, InputValues, StateLayout};
use crate::geometry::dancer::generalised_force;
use crate::geometry::Vec2;
use crate::machine::Machine;

/// Fills `sc` for a line with geometry; `sc.rolls` holds the rolls'
/// radii, speeds and their rates already.
#[allow(clippy::too_many_arguments)]
pub(super) fn evaluate_line<T: Scalar>(
    machine: &Machine,
    (line, grip): (&LineData, Option<&TractionData>),
    modes: &Modes,
    basis: Option<&Basis>,
    lay: &StateLayout,
    inputs: &InputRamp,
    (du, du_rate): (&InputValues, &InputValues),
    dt: f64,
    y: &[T],
    sc: &mut Buffers<T>,
    (v_ref, v_ref_rate): (T, T),
) {
    let p = &machine.parameters;
    let web = &machine.web;
    let (h, ea, m) = (web.h, web.ea(), web.mass_per_length());
    let d_over_m = web.d / m;
    let zero = T::cst(0.0);
    let ns = machine.spans.len();
    let n = lay.n;
    let sign = |k: usize| line.senses[k].sign();

    // Dancers' positions and guides (§2), then every span's path (§1).
    for ((st, data), &at) in sc.dancers.iter_mut().zip(&line.dancers).zip(&lay.dancers) {
        st.q = y[at];
        st.q_rate = y[at + 1];
        st.centre_rate = data.guide.centre_rate(st.q);
        st.centre_curvature = data.guide.centre_curvature(st.q);
    }
    let rolls = &sc.rolls;
    line::paths(
        line,
        |k| (rolls[k].r, rolls[k].dr),
        &sc.dancers,
        &mut sc.paths,
    );
    // The web's speeds relative to the moving ends, and the transmitted
    // tensions there; a broken span carries none (§5).
    let ends = |sc: &mut Buffers<T>| {
        for (i, path) in sc.paths.iter_mut().enumerate() {
            // `geometry::rates::relative_end_speed`, operation for operation.
            let (a, b) = (&sc.rolls[i], &sc.rolls[i + 1]);
            path.v_up = a.vw - a.r * path.angle_rate * sign(i);
            path.v_down = b.vw - b.r * path.angle_rate * sign(i + 1);
        }
        for (i, st) in sc.spans.iter_mut().enumerate() {
            let path = &sc.paths[i];
            st.tension = if modes.broken[i] {
                zero
            } else {
                tension::transmitted_stretching(
                    y[lay.tension(i)],
                    web.D,
                    path.stretching_speed(),
                    path.span.inverse_length,
                )
            };
        }
    };
    ends(sc);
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
            |k, sc| {
                let (d_in, d_out) = line::roll_directions(&sc.paths, k);
                traction::path_wrap(d_in, d_out, sign(k))
            },
            |i, sc| path_linear(machine, y, lay, modes, sc, i, rate_form),
        );
        if slipping {
            ends(sc);
        }
    }

    if p.r2r_coupled {
        accelerate_rolls(
            machine,
            &modes.brake,
            &mut sc.rolls,
            &sc.spans,
            inputs,
            du,
            dt,
            (v_ref, v_ref_rate),
        );
    } else {
        // Prescribed transport (MODEL.md §6): kinematics only. Validation
        // refuses dancers here, so only the winders' radii move the path.
        for st in sc.rolls.iter_mut() {
            st.tau = zero;
            st.dv = v_ref_rate;
            st.domega = v_ref_rate / st.r - v_ref * st.dr / (st.r * st.r);
        }
    }

    // The dancers' accelerations from the web's force (§2).
    for (d, data) in line.dancers.iter().enumerate() {
        let k = data.roll;
        let f = {
            let (t_in, t_out) = side_tensions(&sc.spans, k);
            line::roll_force(&sc.paths, t_in, t_out, k)
        };
        let st = &mut sc.dancers[d];
        st.web_force = f;
        st.generalised_web_force = generalised_force(f, st.centre_rate);
        let q_in = input(
            ramp(&inputs.value.load, &inputs.rate.load, k, dt).0,
            &du.load,
            k,
        );
        line::dancer_acceleration(data, st, q_in, modes.stops[d]);
    }
    for (cell, f) in line.cells.iter().zip(sc.cells.iter_mut()) {
        let k = cell.roll;
        *f = {
            let (t_in, t_out) = side_tensions(&sc.spans, k);
            line::roll_force(&sc.paths, t_in, t_out, k)
        };
    }

    // The spans' turning rates' rates, for the rates of V' (the string's
    // transport speed changes as the ends turn), then the tension rates.
    for (i, st) in sc.spans.iter_mut().enumerate() {
        let path = &mut sc.paths[i];
        let (ca, aa) = line::centre_motion(line, &sc.dancers, i);
        let (cb, ab) = line::centre_motion(line, &sc.dancers, i + 1);
        let (a, b) = (&sc.rolls[i], &sc.rolls[i + 1]);
        // R'' from Omega' (R' is linear in Omega).
        let (ra2, rb2) = (
            roll::radius_rate(&machine.rolls[i], h, a.domega),
            roll::radius_rate(&machine.rolls[i + 1], h, b.domega),
        );
        let delta_accel = rb2 * sign(i + 1) - ra2 * sign(i);
        path.angle_accel = line::angle_acceleration(path, cb - ca, ab - aa, delta_accel);
        let w = path.angle_rate;
        let dv_up = a.dv - (a.dr * w + a.r * path.angle_accel) * sign(i);
        let dv_down = b.dv - (b.dr * w + b.r * path.angle_accel) * sign(i + 1);
        st.speed = (path.v_up + path.v_down) * 0.5;
        st.dspeed = (dv_up + dv_down) * 0.5;
    }
    for i in 0..ns {
        let elastic = y[lay.tension(i)];
        let rate = if !p.r2r_coupled || modes.broken[i] {
            zero
        } else {
            let t_in = if i == 0 {
                T::cst(p.T_unwind)
            } else {
                sc.spans[i - 1].tension
            };
            let t_next = if i + 1 < ns {
                sc.spans[i + 1].tension
            } else {
                sc.spans[i].tension
            };
            let path = &sc.paths[i];
            let t = sc.spans[i].tension;
            let flux_in = tension::transport_flux(path.v_up, t_in, t);
            let flux_out = tension::transport_flux(path.v_down, t, t_next);
            // L*dT~/dt = EA*(V'd - V'u) + flux_in - flux_out + (EA - T~)*dL/dt.
            ((path.v_down - path.v_up) * ea + flux_in - flux_out
                + (-elastic + ea) * path.length_rate)
                * path.span.inverse_length
        };
        sc.spans[i].dtension = rate;
    }

    // End nodes (MODEL.md §4): each follows its tangent point along the
    // reference normal, plus the roll's eccentricity (no radius term: the
    // tangent point carries it), the disturbance and the controls.
    for (i, span) in machine.spans.iter().enumerate() {
        let path = sc.paths[i];
        let reference = &line.reference[i];
        let normal = Vec2::cst(reference.normal.x, reference.normal.y);
        let end = |k: usize, point: Vec2<T>, rest: Vec2<f64>| -> (T, T) {
            let roll = &machine.rolls[k];
            let at = &sc.rolls[k];
            let (e, e_rate) = string::roll_boundary(
                false,
                false,
                at.r,
                roll.R0,
                at.dr,
                roll.e,
                y[lay.theta(k)],
                at.omega,
            );
            let (centre_rate, _) = line::centre_motion(line, &sc.dancers, k);
            let s = sign(k);
            // p' = c' - s*r'*n + s*r*phi'*d (geometry::rates::tangent_point_velocity).
            let velocity = centre_rate - path.span.normal.scale(at.dr * s)
                + path.span.direction.scale(at.r * path.angle_rate * s);
            let moved = point - Vec2::cst(rest.x, rest.y);
            (e + normal.dot(moved), e_rate + normal.dot(velocity))
        };
        let source_up = end(i, path.span.start, reference.start);
        let source_down = || end(i + 1, path.span.end, reference.end);
        let dx = path.span.length / n as f64;
        let st = &mut sc.spans[i];
        let b = lay.strings[i];
        let neighbours = match basis {
            None => Neighbours::Grid {
                first: y[b.w],
                last: y[b.w + n - 2],
                dx,
            },
            Some(basis) => Neighbours::Modal {
                basis,
                q: &y[b.w..b.wdot],
                length: path.span.length,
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
        // The grid stretches with the span: the transport speed relative to
        // it changes by `-u*L'/L` (docs/model.md, "Real lines"); the modes
        // live on the same stretching coordinate.
        let dv = st.dspeed - st.speed * path.length_rate * path.span.inverse_length;
        if basis.is_some() {
            st.modal = modal::Coefficients {
                v: st.speed,
                dv,
                c2: st.tension / m,
                damping: d_over_m,
                length: path.span.length,
            };
            continue;
        }
        let inv_dx = path.span.inverse_length * n as f64;
        st.stencil = string::Stencil::on_length(st.speed, dv, st.tension / m, d_over_m, inv_dx);
    }
}

/// Span `i`'s transmitted tension (`rate_form`: its rate, `web.D = 0`) on
/// a line with geometry as a linear function of the slip speeds at its ends
/// (LINES.md §3; docs/model.md, "Traction"): the relative end speeds move
/// with the web's. A slack or broken span's is 0.
fn path_linear<T: Scalar>(
    machine: &Machine,
    y: &[T],
    lay: &StateLayout,
    modes: &Modes,
    sc: &Buffers<T>,
    i: usize,
    rate_form: bool,
) -> SpanLinear<T> {
    let zero = T::cst(0.0);
    let st = &sc.spans[i];
    let elastic = y[lay.tension(i)];
    let slack = SpanLinear {
        base: zero,
        up: zero,
        down: zero,
    };
    if modes.broken[i] || elastic.re() <= 0.0 {
        return slack;
    }
    let path = &sc.paths[i];
    let l = path.span.length;
    if !rate_form {
        // Before the clamp at 0 (as on a line without geometry).
        let g = T::cst(machine.web.D) * path.span.inverse_length;
        return SpanLinear {
            base: elastic + path.stretching_speed() * g,
            up: -g,
            down: g,
        };
    }
    if st.tension.re() <= 0.0 {
        return slack;
    }
    let ea = machine.web.ea();
    let (t_in, t_next) = neighbour_tensions(machine, &sc.spans, i);
    let t = st.tension;
    let flux_in = tension::transport_flux(path.v_up, t_in, t);
    let flux_out = tension::transport_flux(path.v_down, t, t_next);
    let base = ((path.v_down - path.v_up) * ea + flux_in - flux_out
        + (-elastic + ea) * path.length_rate)
        * path.span.inverse_length;
    rate_linear(base, ea, (path.v_up, path.v_down), (t_in, t, t_next), l)
}

/// The transmitted tensions of the spans either side of roll `k` (a
/// winder's missing side is 0).
pub(super) fn side_tensions<T: Scalar>(spans: &[super::SpanState<T>], k: usize) -> (T, T) {
    let zero = T::cst(0.0);
    (
        k.checked_sub(1).map_or(zero, |i| spans[i].tension),
        spans.get(k).map_or(zero, |s| s.tension),
    )
}

//! LINES.md §2 kinematics and §1's web-length bookkeeping with a moving
//! dancer: guides, the web's and gravity's generalised forces, the
//! equilibrium of a 180 degree dancer, the free-oscillation frequency
//! against the eigenvalue of the linearised coordinate, and the path
//! length's rate against the closed-form span and wrap rates.

use num_dual::Dual64;
use r2r_core::geometry::dancer::{
    free_oscillation_frequency, generalised_force, parallel_spans_equilibrium_tension, web_force,
    DancerDynamics, DancerError,
};
use r2r_core::geometry::rates::{line_rates, wrap_rate};
use r2r_core::geometry::{line_geometry, DancerGuide, RollCircle, RollMotion, Sense, Vec2};
use r2r_core::model::scalar::Scalar;

const EA: f64 = 2.0e5;

fn v(x: f64, y: f64) -> Vec2<f64> {
    Vec2 { x, y }
}

fn roll<S: Scalar>(centre: Vec2<S>, r: f64, sense: Sense) -> RollCircle<S> {
    RollCircle {
        centre,
        radius: S::cst(r),
        sense,
    }
}

/// Unwinder, idler, dancer (index 2), idler, rewinder: an asymmetric line,
/// so that the two dancer spans differ in length and slope.
fn line<S: Scalar>(guide: &DancerGuide, q: S, unwinder_radius: S) -> Vec<RollCircle<S>> {
    let c = |x, y| Vec2::cst(x, y);
    vec![
        RollCircle {
            centre: c(-1.0, 0.3),
            radius: unwinder_radius,
            sense: Sense::Cw,
        },
        roll(c(0.0, 0.0), 0.05, Sense::Cw),
        roll(guide.centre(q), 0.06, Sense::Ccw),
        roll(c(0.7, 0.05), 0.05, Sense::Cw),
        roll(c(1.6, 0.4), 0.2, Sense::Cw),
    ]
}

fn pendulum() -> DancerGuide {
    DancerGuide::pendulum(v(0.6, 0.2), v(0.3, -0.6)).expect("a pendulum")
}

fn slanted_linear() -> DancerGuide {
    DancerGuide::linear(v(0.3, -0.6), -70.0).expect("a linear guide")
}

fn guides() -> [(&'static str, DancerGuide); 2] {
    [("pendulum", pendulum()), ("linear", slanted_linear())]
}

/// `(dL_i/dq, dphi_i/dq)` of every span from the closed forms.
fn sensitivities(guide: &DancerGuide, q: f64) -> (Vec<f64>, Vec<f64>) {
    let rolls = line(guide, q, 0.25);
    let g = line_geometry(&rolls).expect("geometry");
    let mut motions = vec![RollMotion::at_rest(); rolls.len()];
    motions[2] = guide.motion_per_unit_rate(q);
    let rates = line_rates(&g.spans, &rolls, &motions);
    (
        rates.iter().map(|r| r.length_rate).collect(),
        rates.iter().map(|r| r.angle_rate).collect(),
    )
}

#[test]
fn guides_give_their_centres_rates_and_curvatures() {
    let h = 1e-5;
    for (name, guide) in guides() {
        for q in [-0.3, 0.0, 0.2] {
            let c = |q| guide.centre(q);
            let fd_rate = (c(q + h) - c(q - h)).scale(1.0 / (2.0 * h));
            let fd_curv = (c(q + h) - c(q).scale(2.0) + c(q - h)).scale(1.0 / (h * h));
            let rate = guide.centre_rate(q);
            let curv = guide.centre_curvature(q);
            // Measured: 1.6e-11 and 2.2e-6 (the second difference's rounding).
            assert!((rate - fd_rate).norm() < 1e-10, "{name} q = {q}");
            assert!((curv - fd_curv).norm() < 5e-6, "{name} q = {q}");
            let dual = guide.centre(Dual64::new(q, 1.0));
            assert_eq!((dual.x.re, dual.y.re), (c(q).x, c(q).y));
            assert!((v(dual.x.eps, dual.y.eps) - rate).norm() < 1e-16, "{name}");
            let dual_rate = guide.centre_rate(Dual64::new(q, 1.0));
            assert!(
                (v(dual_rate.x.eps, dual_rate.y.eps) - curv).norm() < 1e-16,
                "{name}"
            );
        }
    }
    // The pendulum keeps its arm; the linear guide runs along its angle.
    let p = pendulum();
    let arm = (v(0.3, -0.6) - v(0.6, 0.2)).norm();
    for q in [-1.0, 0.4, 3.0] {
        assert!(((p.centre(q) - v(0.6, 0.2)).norm() - arm).abs() < 1e-15);
        assert!(p.centre_rate(q).dot(p.centre(q) - v(0.6, 0.2)).abs() < 1e-15);
    }
    let down = DancerGuide::linear(v(1.0, 2.0), -90.0).expect("guide");
    let c = down.centre(0.5);
    assert!((c - v(1.0, 1.5)).norm() < 1e-15, "{c:?}");
}

#[test]
fn degenerate_guides_are_refused_by_name() {
    let e = DancerGuide::pendulum(v(0.5, 0.5), v(0.5, 0.5)).expect_err("no arm");
    assert_eq!(e, DancerError::ArmOfZeroLength { pivot: v(0.5, 0.5) });
    assert!(
        e.to_string().contains("(pivot_x, pivot_y) = (0.5, 0.5) m"),
        "{e}"
    );
    let e = DancerGuide::linear(v(0.0, 0.0), f64::INFINITY).expect_err("no angle");
    assert_eq!(e.to_string(), "angle = inf is not a finite number");
    let e = DancerGuide::pendulum(v(f64::NAN, 0.0), v(0.5, 0.5)).expect_err("no pivot");
    assert!(e.to_string().starts_with("pivot_x = NaN"), "{e}");
}

/// With equal tensions either side, `|F_web| = 2*T*sin(beta/2)` (LINES.md
/// §4), and the force bisects the wrap towards the roll's centre.
#[test]
fn web_force_of_equal_tensions_is_twice_t_sin_half_the_wrap() {
    let t = 350.0;
    let mut checked = 0;
    for (name, guide) in guides() {
        for k in 0..40 {
            let q = -0.4 + 0.02 * k as f64;
            let rolls = line(&guide, q, 0.25);
            let g = line_geometry(&rolls).expect("geometry");
            #[allow(clippy::needless_range_loop)] // r indexes rolls, spans and wraps
            for r in 1..4 {
                let beta = g.wraps[r].expect("interior");
                let (d_in, d_out) = (g.spans[r - 1].direction, g.spans[r].direction);
                let f = web_force(t, d_in, t, d_out);
                let want = 2.0 * t * (beta / 2.0).sin();
                // Measured: 6.5e-16 relative.
                assert!(
                    (f.norm() - want).abs() < 5e-15 * t,
                    "{name} q = {q} roll {r}"
                );
                // Within a half turn it points from the wrapped arc to the
                // centre, along the sum of the two inward radii.
                let centre = rolls[r].centre;
                let inward = (centre - g.spans[r - 1].end) + (centre - g.spans[r].start);
                if beta < 3.0 {
                    assert!(f.dot(inward) > 0.0, "{name} q = {q} roll {r}");
                    let across = f.cross(inward).abs() / (f.norm() * inward.norm());
                    assert!(across < 1e-12, "{name} q = {q} roll {r}: {across:e}");
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 240);
    // A 180 degree wrap: 2T.
    let f = web_force(t, v(0.0, -1.0), t, v(0.0, 1.0));
    assert_eq!(f.norm(), 2.0 * t);
}

/// A vertical linear dancer hanging below two idlers (`u` down, both spans
/// along `u`): at the tension of LINES.md §2 the coordinate's equation
/// balances, with the web's force taken from the geometry.
#[test]
fn hanging_dancer_balances_at_half_its_load_plus_weight() {
    let guide = DancerGuide::linear(v(0.1, -1.0), -90.0).expect("guide");
    let dynamics = DancerDynamics {
        inertia: 8.0,
        stiffness: 1500.0,
        free_position: -0.05,
        damping: 40.0,
        gravity_mass: 8.0,
    };
    let axis = guide.centre_rate::<f64>(0.0);
    for (q, input) in [(0.0, 200.0), (0.12, -50.0), (-0.2, 0.0)] {
        let c = |x, y| Vec2::cst(x, y);
        let rolls = [
            roll(c(-1.0, 0.3), 0.3, Sense::Cw),
            roll(c(0.0, 0.0), 0.05, Sense::Cw),
            roll(guide.centre(q), 0.05, Sense::Ccw),
            roll(c(0.2, 0.0), 0.05, Sense::Cw),
            roll(c(1.2, 0.3), 0.3, Sense::Cw),
        ];
        let g = line_geometry(&rolls).expect("geometry");
        let beta = g.wraps[2].expect("interior");
        assert!((beta - std::f64::consts::PI).abs() < 1e-15, "{beta}");
        let t = parallel_spans_equilibrium_tension(&dynamics, q, input, axis);
        // Its weight adds tension: 8 kg * 9.81 / 2 beside the load.
        let want = (input - 1500.0 * (q + 0.05) + 8.0 * 9.81) / 2.0;
        assert!((t - want).abs() < 1e-12 * want.abs(), "{t} vs {want}");
        let force = web_force(t, g.spans[1].direction, t, g.spans[2].direction);
        let web = generalised_force(force, guide.centre_rate(q));
        let accel = dynamics.acceleration(q, 0.0, web, input, guide.centre_rate(q));
        // Measured: 1.8e-15 m/s^2 against forces of ~ 1e3 N / 8 kg.
        assert!(accel.abs() < 2e-14, "q = {q}: q'' = {accel:e}");
    }
}

/// The elastic energy of the spans when the dancer leaves `q_eq` with every
/// span's unstretched length fixed at its length there: `sum EA*(L_i -
/// L_i*)^2/(2*L_i*)`.
fn span_energy(guide: &DancerGuide, q_eq: f64, q: f64) -> f64 {
    let rest = line_geometry(&line(guide, q_eq, 0.25)).expect("geometry");
    let now = line_geometry(&line(guide, q, 0.25)).expect("geometry");
    rest.spans
        .iter()
        .zip(&now.spans)
        .map(|(r, n)| EA * (n.length - r.length).powi(2) / (2.0 * r.length))
        .sum()
}

/// The frequency formula of LINES.md §2 against the eigenvalue of the
/// linearised coordinate `[q, q']' = [[0, 1], [-K/M, -c/M]] [q, q']`, with `K`
/// the second difference of the spans' elastic energy plus `k_d`: the
/// formula's `sum EA*(dL_i/dq)^2/L_i` is that energy's curvature.
#[test]
fn free_oscillation_frequency_is_the_linearised_eigenvalue() {
    for (name, guide, inertia, k_d) in [
        ("pendulum", pendulum(), 0.4, 30.0),
        ("linear", slanted_linear(), 6.0, 800.0),
    ] {
        for q_eq in [-0.1, 0.0, 0.15] {
            let h = 1e-4;
            let e = |q| span_energy(&guide, q_eq, q);
            let stiffness = k_d + (e(q_eq + h) - 2.0 * e(q_eq) + e(q_eq - h)) / (h * h);
            let system = nalgebra::Matrix2::new(0.0, 1.0, -stiffness / inertia, 0.0);
            let omega = system
                .complex_eigenvalues()
                .iter()
                .map(|z| z.im.abs())
                .fold(0.0, f64::max);
            let numerical = omega / (2.0 * std::f64::consts::PI);
            let (dl_dq, _) = sensitivities(&guide, q_eq);
            let lengths: Vec<f64> = line_geometry(&line(&guide, q_eq, 0.25))
                .expect("geometry")
                .spans
                .iter()
                .map(|s| s.length)
                .collect();
            let formula = free_oscillation_frequency(
                k_d,
                EA,
                dl_dq.iter().copied().zip(lengths.iter().copied()),
                inertia,
            )
            .expect("oscillates");
            let rel = (formula - numerical).abs() / numerical;
            // Measured: 1.2e-9 (the second difference, h = 1e-4).
            assert!(
                rel < 1e-8,
                "{name} q = {q_eq}: {formula} Hz vs {numerical} Hz ({rel:e})"
            );
            assert!(formula > 1.0, "{name}: {formula} Hz");
        }
    }
    assert_eq!(free_oscillation_frequency(0.0, EA, [], 1.0), None);
    assert_eq!(
        free_oscillation_frequency(10.0, EA, [(1.0, 1.0)], 0.0),
        None
    );
}

/// LINES.md §1's bookkeeping, geometrically: the path between the winders
/// (free spans plus wraps `R*beta`) changes at `sum dL_i/dq + sum
/// R*dbeta/dq`, which telescopes to the centres' motion along the spans
/// and the winders' tangent-point drift; and with one tension `T` the
/// web's generalised force on the dancer is `-T` times that rate (virtual
/// work), the dancer being two rolls away from either winder.
#[test]
fn path_length_rate_is_the_span_and_wrap_rates() {
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for (name, guide) in guides() {
        for q in [-0.2, 0.0, 0.1] {
            let path = |q| {
                let rolls = line(&guide, q, 0.25);
                line_geometry(&rolls).expect("geometry").path_length(&rolls)
            };
            let fd = (path(q + h) - path(q - h)) / (2.0 * h);
            let rolls = line(&guide, q, 0.25);
            let g = line_geometry(&rolls).expect("geometry");
            let mut motions = vec![RollMotion::at_rest(); rolls.len()];
            motions[2] = guide.motion_per_unit_rate(q);
            let rates = line_rates(&g.spans, &rolls, &motions);
            let spans: f64 = rates.iter().map(|r| r.length_rate).sum();
            let wraps: f64 = (1..4)
                .map(|k| rolls[k].radius * wrap_rate(&rolls[k], &rates[k - 1], &rates[k]))
                .sum();
            worst = worst.max((spans + wraps - fd).abs());
            let dc = guide.centre_rate(q);
            let (d_in, d_out) = (g.spans[1].direction, g.spans[2].direction);
            let telescoped = (d_in - d_out).dot(dc);
            worst = worst.max((spans + wraps - telescoped).abs());
            let t = 500.0;
            let web = generalised_force(web_force(t, d_in, t, d_out), dc);
            worst = worst.max((web + t * fd).abs() / t);
            // The dancer moves the spans either side of it, not the winders'.
            assert_eq!(
                (rates[0].length_rate, rates[3].length_rate),
                (0.0, 0.0),
                "{name}"
            );
        }
    }
    // Measured: 2.6e-10 (the differences, h = 1e-6).
    assert!(worst < 1e-9, "{worst:e}");
}

/// The same with the unwinder's radius falling and the dancer moving, in
/// time and on dual numbers: `d(path)/dt = sum_i d_i . D_i' +
/// s_N*r_N*phi'_N - s_0*r_0*phi'_0`, exact to rounding; the winders' terms are the drift of
/// their tangent points round them, which is part of what they exchange.
#[test]
fn path_length_rate_with_a_winder_unwinding_and_the_dancer_moving() {
    let (q0, q_rate, r0, r_rate) = (0.05, 0.3, 0.25, -0.01);
    for (name, guide) in guides() {
        let rolls = line(&guide, Dual64::new(q0, q_rate), Dual64::new(r0, r_rate));
        let g = line_geometry(&rolls).expect("geometry");
        let dual_rate = g.path_length(&rolls).eps;
        let plain = line(&guide, q0, r0);
        let gp = line_geometry(&plain).expect("geometry");
        let mut motions = vec![RollMotion::at_rest(); plain.len()];
        motions[0].radius_rate = r_rate;
        motions[2].velocity = guide.centre_rate(q0).scale(q_rate);
        let rates = line_rates(&gp.spans, &plain, &motions);
        let along: f64 = gp
            .spans
            .iter()
            .enumerate()
            .map(|(i, s)| {
                s.direction
                    .dot(motions[i + 1].velocity - motions[i].velocity)
            })
            .sum();
        let last = plain.len() - 1;
        let drift = plain[last].sense.sign() * plain[last].radius * rates[last - 1].angle_rate
            - plain[0].sense.sign() * plain[0].radius * rates[0].angle_rate;
        let closed = along + drift;
        // Measured: 1.1e-16 m/s.
        assert!(
            (dual_rate - closed).abs() < 1e-15,
            "{name}: {dual_rate:e} vs {closed:e}"
        );
        assert!(rates[0].angle_rate != 0.0, "the unwinder's span turns");
    }
}

/// The coordinate's acceleration through the geometry on dual numbers (the
/// exact linearisation the Jacobian will need) against central differences.
#[test]
fn dancer_acceleration_derivative_is_exact_on_dual_numbers() {
    let dynamics = DancerDynamics {
        inertia: 0.4,
        stiffness: 30.0,
        free_position: 0.0,
        damping: 2.0,
        gravity_mass: 3.0,
    };
    let (t_in, t_out, input) = (400.0, 430.0, 12.0);
    let accel = |q: Dual64| {
        let guide = pendulum();
        let rolls = line(&guide, q, Dual64::cst(0.25));
        let g = line_geometry(&rolls).expect("geometry");
        let (d_in, d_out) = (g.spans[1].direction, g.spans[2].direction);
        let dc = guide.centre_rate(q);
        let f = web_force(Dual64::cst(t_in), d_in, Dual64::cst(t_out), d_out);
        dynamics.acceleration(
            q,
            Dual64::cst(0.1),
            generalised_force(f, dc),
            Dual64::cst(input),
            dc,
        )
    };
    for q in [-0.2, 0.0, 0.3] {
        let h = 1e-6;
        let fd = (accel(Dual64::cst(q + h)).re - accel(Dual64::cst(q - h)).re) / (2.0 * h);
        let exact = accel(Dual64::new(q, 1.0)).eps;
        let rel = (exact - fd).abs() / fd.abs();
        // Measured: 2.8e-10.
        assert!(rel < 3e-9, "q = {q}: {exact} vs {fd} ({rel:e})");
    }
}

/// What the moving-end span equation makes of the frequency formula: with
/// every roll held (`Omega = 0`; `T/L` neglected as in the formula), the
/// equation's `L*dT~/dt = EA*(V'_{i+1} - V'_i + L')` is `EA*d_i.D_i'`
/// (the tangent points slide over held rolls without stretching the span),
/// so its stiffness is `sum EA*(d_i.dc/dq)^2/L_i`. That is LINES.md's
/// `sum EA*(dL_i/dq)^2/L_i` exactly when the spans run along the guide
/// (`dphi/dq = 0`, the dancer_line preset), and differs by the slide
/// `Delta_i*dphi_i/dq` otherwise: measured here, for the wiring's 1 % check.
#[test]
fn span_equation_stiffness_against_the_frequency_formula() {
    use r2r_core::geometry::rates::relative_end_speed;
    use r2r_core::geometry::span_equation::elastic_tension_rate;
    let hanging = DancerGuide::linear(v(0.1, -1.0), -90.0).expect("guide");
    let hanging_line = |q: f64| {
        let c = |x, y| Vec2::cst(x, y);
        vec![
            roll(c(-1.0, 0.3), 0.3, Sense::Cw),
            roll(c(0.0, 0.0), 0.05, Sense::Cw),
            roll(hanging.centre(q), 0.05, Sense::Ccw),
            roll(c(0.2, 0.0), 0.05, Sense::Cw),
            roll(c(1.2, 0.3), 0.3, Sense::Cw),
        ]
    };
    for (name, guide, rolls) in [
        ("hanging", hanging, hanging_line(0.02)),
        ("pendulum", pendulum(), line(&pendulum(), 0.02, 0.25)),
        (
            "linear",
            slanted_linear(),
            line(&slanted_linear(), 0.02, 0.25),
        ),
    ] {
        let g = line_geometry(&rolls).expect("geometry");
        let mut motions = vec![RollMotion::at_rest(); rolls.len()];
        motions[2] = guide.motion_per_unit_rate(0.02);
        let rates = line_rates(&g.spans, &rolls, &motions);
        let (mut equation, mut formula) = (0.0, 0.0);
        for i in [1, 2] {
            let (span, rate) = (&g.spans[i], &rates[i]);
            let up = relative_end_speed(0.0, &rolls[i], rate.angle_rate);
            let down = relative_end_speed(0.0, &rolls[i + 1], rate.angle_rate);
            let dt_dq =
                elastic_tension_rate(EA, span.length, rate.length_rate, up, down, 0.0, 0.0, 0.0);
            let along = span
                .direction
                .dot(motions[i + 1].velocity - motions[i].velocity);
            assert!(
                (dt_dq - EA * along / span.length).abs() < 1e-9 * EA,
                "{name} span {i}"
            );
            equation += EA * along * along / span.length;
            formula += EA * rate.length_rate * rate.length_rate / span.length;
        }
        let rel = (formula - equation) / equation;
        // Measured: 0 (hanging), +0.547 (pendulum: 24 % in frequency),
        // -0.069 (slanted linear: 3.5 %).
        let (low, high) = match name {
            "hanging" => (0.0, 1e-12),
            "pendulum" => (0.2, 2.0),
            _ => (0.02, 0.3),
        };
        assert!(rel.abs() >= low && rel.abs() <= high, "{name}: {rel:e}");
    }
}

//! LINES.md §1's check of the moving-end span equation: the unstretched web
//! length in the line (free in the spans, wrapped on the rolls, exchanged
//! with the winders) is conserved while a pendulum dancer swings and both
//! winders change radius, with Kelvin-Voigt damping on; and the form with
//! the transmitted `T` in the stretching term drifts by exactly
//! `Int sum (T - T~)*dL/dt/EA`.

use num_dual::Dual64;
use r2r_core::geometry::rates::{line_rates, relative_end_speed};
use r2r_core::geometry::span_equation::{elastic_tension_rate, strain_rate};
use r2r_core::geometry::{line_geometry, DancerGuide, RollCircle, RollMotion, Sense, Vec2};
use r2r_core::model::scalar::Scalar;

const EA: f64 = 2.0e5;
const DAMPING: f64 = 200.0; // web.D, N s: T - T~ reaches ~ 1e2 N here
const T_UNWIND: f64 = 300.0;
const SPANS: usize = 4;
const AMPLITUDE: f64 = 0.1; // rad
const OMEGA: f64 = 2.0 * std::f64::consts::PI * 2.0;

fn guide() -> DancerGuide {
    DancerGuide::pendulum(Vec2 { x: 0.6, y: 0.2 }, Vec2 { x: 0.3, y: -0.6 }).expect("pendulum")
}

/// The line at time `t`, on dual numbers seeded with d/dt.
fn rolls(t: f64) -> Vec<RollCircle<Dual64>> {
    let q = Dual64::new(
        AMPLITUDE * (OMEGA * t).sin(),
        AMPLITUDE * OMEGA * (OMEGA * t).cos(),
    );
    let c = |x, y| Vec2::cst(x, y);
    let fixed = |centre, r, sense| RollCircle {
        centre,
        radius: Dual64::cst(r),
        sense,
    };
    vec![
        RollCircle {
            centre: c(-1.0, 0.3),
            radius: Dual64::new(0.25 - 0.01 * t, -0.01),
            sense: Sense::Cw,
        },
        fixed(c(0.0, 0.0), 0.05, Sense::Cw),
        fixed(guide().centre(q), 0.06, Sense::Ccw),
        fixed(c(0.7, 0.05), 0.05, Sense::Cw),
        RollCircle {
            centre: c(1.6, 0.4),
            radius: Dual64::new(0.2 + 0.01 * t, 0.01),
            sense: Sense::Cw,
        },
    ]
}

/// Every roll's surface speed `R*Omega` (m/s): the line accelerating.
fn surface_speed(t: f64) -> f64 {
    1.0 + 0.2 * t
}

/// States of each form (the span equation, then the one with `T` in the
/// stretching term): `T~` of every span, the arcs' unstretched changes,
/// the unwinder's output, the rewinder's intake; then the predicted drift
/// of the second form.
const BLOCK: usize = SPANS + 3 + 2;
const STATES: usize = 2 * BLOCK + 1;

fn rhs(t: f64, y: &[f64; STATES]) -> [f64; STATES] {
    let dual = rolls(t);
    let plain: Vec<RollCircle<f64>> = dual
        .iter()
        .map(|r| RollCircle {
            centre: r.centre.re(),
            radius: r.radius.re,
            sense: r.sense,
        })
        .collect();
    let motions: Vec<RollMotion<f64>> = dual
        .iter()
        .map(|r| RollMotion {
            velocity: Vec2::new(r.centre.x.eps, r.centre.y.eps),
            radius_rate: r.radius.eps,
        })
        .collect();
    let g = line_geometry(&plain).expect("geometry");
    let rates = line_rates(&g.spans, &plain, &motions);
    // The arcs' rates from dual numbers, independently of the closed forms.
    let gd = line_geometry(&dual).expect("geometry");
    let v = surface_speed(t);
    let mut dy = [0.0; STATES];
    let mut drift_rate = 0.0;
    for form in 0..2 {
        let mut carried_in = T_UNWIND;
        for i in 0..SPANS {
            let (l, l_rate) = (g.spans[i].length, rates[i].length_rate);
            let up = relative_end_speed(v, &plain[i], rates[i].angle_rate);
            let down = relative_end_speed(v, &plain[i + 1], rates[i].angle_rate);
            assert!(up > 0.0 && down > 0.0, "forward transport");
            let base = form * BLOCK;
            let elastic = y[base + i];
            let transmitted = elastic + strain_rate(l, l_rate, up, down) * DAMPING;
            // The second form puts the transmitted T where T~ belongs.
            let stretched = if form == 0 { elastic } else { transmitted };
            dy[base + i] =
                elastic_tension_rate(EA, l, l_rate, up, down, carried_in, transmitted, stretched);
            if i == 0 {
                dy[base + SPANS + 3] = up * (1.0 - T_UNWIND / EA);
            }
            if i + 1 < SPANS {
                // The arc on roll i + 1 carries this span's tension.
                let k = i + 1;
                let wrap_rate = gd.wraps[k].expect("interior").eps;
                dy[base + SPANS + i] = (1.0 - transmitted / EA) * plain[k].radius * wrap_rate;
            } else {
                dy[base + SPANS + 4] = down * (1.0 - transmitted / EA);
            }
            if form == 1 {
                drift_rate += (transmitted - elastic) * l_rate / EA;
            }
            carried_in = transmitted;
        }
    }
    dy[2 * BLOCK] = drift_rate;
    dy
}

/// The unstretched web in the spans plus the arcs' and winders' books.
fn web_length(t: f64, y: &[f64; STATES], form: usize) -> f64 {
    let plain: Vec<RollCircle<f64>> = rolls(t)
        .iter()
        .map(|r| RollCircle {
            centre: r.centre.re(),
            radius: r.radius.re,
            sense: r.sense,
        })
        .collect();
    let g = line_geometry(&plain).expect("geometry");
    let b = form * BLOCK;
    let spans: f64 = (0..SPANS)
        .map(|i| g.spans[i].length * (1.0 - y[b + i] / EA))
        .sum();
    // The arcs' books start at 0: their unstretched changes since t = 0.
    let arcs: f64 = y[b + SPANS..b + SPANS + 3].iter().sum();
    spans + arcs - y[b + SPANS + 3] + y[b + SPANS + 4]
}

#[test]
fn web_length_is_conserved_with_moving_ends_and_damping() {
    let mut y = [0.0; STATES];
    y[..SPANS].fill(T_UNWIND);
    y[BLOCK..BLOCK + SPANS].fill(T_UNWIND);
    let start = [web_length(0.0, &y, 0), web_length(0.0, &y, 1)];
    let h = 1e-3;
    let mut t = 0.0;
    let mut worst: f64 = 0.0;
    let mut max_difference: f64 = 0.0;
    for _ in 0..1000 {
        let add = |a: &[f64; STATES], b: &[f64; STATES], s: f64| {
            let mut out = *a;
            out.iter_mut().zip(b).for_each(|(o, b)| *o += s * b);
            out
        };
        let k1 = rhs(t, &y);
        let k2 = rhs(t + h / 2.0, &add(&y, &k1, h / 2.0));
        let k3 = rhs(t + h / 2.0, &add(&y, &k2, h / 2.0));
        let k4 = rhs(t + h, &add(&y, &k3, h));
        for j in 0..STATES {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        t += h;
        worst = worst.max((web_length(t, &y, 0) - start[0]).abs());
        max_difference = max_difference.max((y[2] - y[BLOCK + 2]).abs());
    }
    let moved = y[SPANS + 3];
    assert!(moved > 1.0, "{moved} m unwound");
    // Measured: 1.1e-12 m of 1.10 m moved (RK4, h = 1 ms).
    assert!(worst < 1e-11 * moved, "identity off by {worst:e} m");
    // The other form drifts by what the derivation says, and visibly.
    let drift = web_length(t, &y, 1) - start[1];
    let predicted = y[2 * BLOCK];
    // Measured: the dancer's spans' T~ differ by up to 35 N between the
    // forms, the drift is 4.03e-4 m (3e8 times the identity's error) and
    // matches its prediction to 2.6e-9 relative.
    assert!(max_difference > 3.0, "{max_difference} N");
    assert!(drift.abs() > 1e3 * worst.max(1e-15), "{drift:e}");
    assert!(
        (drift - predicted).abs() < 3e-8 * drift.abs(),
        "{drift:e} vs {predicted:e}"
    );
}

//! LINES.md §1: spans as common tangents, wrap angles, and the closed-form
//! rates of docs/model.md ("Real lines: geometry and moving ends") against
//! independent constructions, finite differences and dual numbers.

use num_dual::Dual64;
use r2r_core::geometry::rates::{
    end_normal_velocity, line_rates, relative_end_speed, span_rates, tangent_point_velocity,
    wrap_rate,
};
use r2r_core::geometry::{
    check_rolls_apart, line_geometry, tangent_span, GeometryError, RollCircle, RollMotion, Sense,
    Vec2,
};
use std::f64::consts::{FRAC_PI_6, PI};

fn roll(x: f64, y: f64, r: f64, sense: Sense) -> RollCircle<f64> {
    RollCircle {
        centre: Vec2 { x, y },
        radius: r,
        sense,
    }
}

/// A fixed linear congruential sequence in [0, 1): reproducible, no crate.
fn uniform() -> impl FnMut() -> f64 {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    move || {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Random pairs of rolls that admit a tangent: centres up to 2 m apart,
/// radii 0.02..0.5 m, all four sense combinations.
fn random_pairs(count: usize) -> Vec<(RollCircle<f64>, RollCircle<f64>)> {
    let mut u = uniform();
    let mut pairs = Vec::new();
    while pairs.len() < count {
        let sense = |x: f64| if x < 0.5 { Sense::Ccw } else { Sense::Cw };
        let a = roll(
            4.0 * u() - 2.0,
            4.0 * u() - 2.0,
            0.02 + 0.48 * u(),
            sense(u()),
        );
        let b = roll(
            4.0 * u() - 2.0,
            4.0 * u() - 2.0,
            0.02 + 0.48 * u(),
            sense(u()),
        );
        let delta = b.radius * b.sense.sign() - a.radius * a.sense.sign();
        let (dx, dy) = (b.centre.x - a.centre.x, b.centre.y - a.centre.y);
        if (dx * dx + dy * dy).sqrt() > delta.abs() * 1.01 {
            pairs.push((a, b));
        }
    }
    pairs
}

/// Each tangent point is at distance r from its centre, perpendicular to
/// d, with the centre on the side the sense says; and `p_b - p_a = l*d`.
#[test]
fn tangent_points_touch_their_rolls_on_the_sensed_side() {
    let mut worst: f64 = 0.0;
    for (a, b) in random_pairs(2000) {
        let s = tangent_span(&a, &b, 4).expect("a tangent");
        assert!((s.direction.norm() - 1.0).abs() < 1e-14);
        for (c, p) in [(&a, s.start), (&b, s.end)] {
            let radial = c.centre - p;
            worst = worst.max((radial.norm() - c.radius).abs());
            worst = worst.max(radial.dot(s.direction).abs());
            // Left of the web (ccw) is cross(d, c - p) > 0.
            worst = worst.max((s.direction.cross(radial) - c.sense.sign() * c.radius).abs());
        }
        let chord = s.end - s.start;
        worst = worst.max((chord - s.direction.scale(s.length)).norm());
    }
    // Measured: 1.5e-15 m.
    assert!(worst < 1e-14, "{worst:e} m");
}

/// The textbook lengths: the external tangent `sqrt(|D|^2 - (r_a -
/// r_b)^2)` for equal senses, the internal (crossing) one `sqrt(|D|^2 -
/// (r_a + r_b)^2)` for opposite senses.
#[test]
fn span_length_is_the_external_or_internal_tangent() {
    for (a, b) in random_pairs(500) {
        let s = tangent_span(&a, &b, 0).expect("a tangent");
        let (dx, dy) = (b.centre.x - a.centre.x, b.centre.y - a.centre.y);
        let offset = if a.sense == b.sense {
            a.radius - b.radius
        } else {
            a.radius + b.radius
        };
        let want = (dx * dx + dy * dy - offset * offset).sqrt();
        assert!(
            (s.length - want).abs() <= 1e-14 * want.max(1.0),
            "{} vs {want}",
            s.length
        );
    }
}

/// An independent construction: walk the upstream roll's circumference for
/// the point whose tangent line (travelling in the roll's sense) has the
/// downstream centre at signed distance `s_b*r_b` ahead; the span is that
/// line's run to the downstream roll.
#[test]
fn span_matches_a_search_round_the_upstream_roll() {
    for (a, b) in random_pairs(200) {
        let s = tangent_span(&a, &b, 0).expect("a tangent");
        let (sa, sb) = (a.sense.sign(), b.sense.sign());
        // At angle t the web, turning in the sense sa, heads along sa*(-sin t, cos t).
        let residual = |t: f64| {
            let p = (
                a.centre.x + a.radius * t.cos(),
                a.centre.y + a.radius * t.sin(),
            );
            let d = (-sa * t.sin(), sa * t.cos());
            let to_b = (b.centre.x - p.0, b.centre.y - p.1);
            let ahead = d.0 * to_b.0 + d.1 * to_b.1;
            (d.0 * to_b.1 - d.1 * to_b.0 - sb * b.radius, ahead, p, d)
        };
        let grid = 3600;
        let mut found = None;
        for k in 0..grid {
            let (mut lo, mut hi) = (
                2.0 * PI * k as f64 / grid as f64,
                2.0 * PI * (k + 1) as f64 / grid as f64,
            );
            if residual(lo).0.signum() == residual(hi).0.signum() || residual(lo).1 <= 0.0 {
                continue;
            }
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if residual(mid).0.signum() == residual(lo).0.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            found = Some(residual(0.5 * (lo + hi)));
            break;
        }
        let (_, ahead, p, d) = found.expect("a tangent point on the upstream roll");
        assert!((ahead - s.length).abs() < 1e-10, "{ahead} vs {}", s.length);
        assert!((p.0 - s.start.x).abs() < 1e-10 && (p.1 - s.start.y).abs() < 1e-10);
        assert!((d.0 - s.direction.x).abs() < 1e-10 && (d.1 - s.direction.y).abs() < 1e-10);
    }
}

#[test]
fn rolls_without_a_tangent_are_refused_by_index_and_value() {
    // One roll inside the other, equal senses.
    let e = tangent_span(
        &roll(0.0, 0.0, 0.5, Sense::Cw),
        &roll(0.1, 0.0, 0.2, Sense::Cw),
        2,
    )
    .expect_err("nested rolls");
    assert_eq!(
        e,
        GeometryError::NoTangent {
            upstream: 2,
            downstream: 3,
            distance: 0.1,
            delta: 0.3,
            crossed: false
        }
    );
    let text = e.to_string();
    assert!(
        text.contains("rolls 2 and 3") && text.contains("0.1 m") && text.contains("0.3 m"),
        "{text}"
    );
    assert!(text.contains("inside"), "{text}");
    // Overlapping rolls, opposite senses: no crossing tangent.
    let e = tangent_span(
        &roll(0.0, 0.0, 0.2, Sense::Ccw),
        &roll(0.3, 0.0, 0.2, Sense::Cw),
        0,
    )
    .expect_err("overlapping rolls");
    assert!(e.to_string().contains("overlap"), "{e}");
    // Coincident equal rolls: |D| = |Delta| = 0.
    assert!(tangent_span(
        &roll(1.0, 1.0, 0.2, Sense::Cw),
        &roll(1.0, 1.0, 0.2, Sense::Cw),
        0
    )
    .is_err());
    let e = tangent_span(
        &roll(0.0, 0.0, -0.1, Sense::Cw),
        &roll(1.0, 0.0, 0.1, Sense::Cw),
        5,
    )
    .expect_err("negative radius");
    assert_eq!(
        e.to_string(),
        "roll 5: radius = -0.1 is not a finite number greater than 0"
    );
    let e = tangent_span(
        &roll(0.0, 0.0, 0.1, Sense::Cw),
        &roll(f64::NAN, 0.0, 0.1, Sense::Cw),
        5,
    )
    .expect_err("NaN centre");
    assert!(e.to_string().starts_with("roll 6: x = NaN"), "{e}");
    let lone = [roll(0.0, 0.0, 0.1, Sense::Cw)];
    assert_eq!(
        line_geometry(&lone).expect_err("one roll"),
        GeometryError::TooFewRolls { rolls: 1 }
    );
}

/// A straight line wraps 0, a 180 degree dancer wrap is pi, an S-wrap's two
/// rolls turn by the crossing tangent's angle, a wrap past 180 degrees is
/// the long way round.
#[test]
fn wrap_angles_of_simple_paths() {
    let r = 0.05;
    let straight = [
        roll(0.0, 0.0, r, Sense::Cw),
        roll(1.0, 0.0, r, Sense::Cw),
        roll(2.5, 0.0, r, Sense::Cw),
    ];
    let g = line_geometry(&straight).expect("geometry");
    assert_eq!(g.wraps, vec![None, Some(0.0), None]);

    // Down from an idler, round the bottom of a dancer (ccw), up to an idler.
    let dancer = [
        roll(0.0, 0.0, r, Sense::Cw),
        roll(0.1, -1.0, r, Sense::Ccw),
        roll(0.2, 0.0, r, Sense::Cw),
    ];
    let g = line_geometry(&dancer).expect("geometry");
    let beta = g.wraps[1].expect("an interior roll");
    assert!((beta - PI).abs() < 1e-15, "{beta}");
    assert!((g.spans[0].direction.y + 1.0).abs() < 1e-15);

    // S-wrap: in along the bottom of P (ccw), crossing to the top of Q (cw),
    // out horizontally: the crossing tangent rises at asin(2r/|D|) = 30 degrees.
    let r = 0.1;
    let s_wrap = [
        roll(-1.0, 0.0, r, Sense::Ccw),
        roll(0.0, 0.0, r, Sense::Ccw),
        roll(0.4, 0.0, r, Sense::Cw),
        roll(1.4, 0.0, r, Sense::Cw),
    ];
    let g = line_geometry(&s_wrap).expect("geometry");
    for k in [1, 2] {
        let beta = g.wraps[k].expect("interior");
        assert!((beta - FRAC_PI_6).abs() < 1e-15, "roll {k}: {beta}");
    }

    // 270 degrees ccw: in heading right under P, out heading down off its left side.
    let long_way = [
        roll(-1.0, 0.0, r, Sense::Ccw),
        roll(0.0, 0.0, r, Sense::Ccw),
        roll(-0.2, -1.0, r, Sense::Cw),
    ];
    let g = line_geometry(&long_way).expect("geometry");
    let beta = g.wraps[1].expect("interior");
    assert!((beta - 1.5 * PI).abs() < 1e-15, "{beta}");
    // The path: free spans plus the wraps.
    let want = g.spans[0].length + g.spans[1].length + r * 1.5 * PI;
    assert!((g.path_length(&long_way) - want).abs() < 1e-15);
}

/// Rolls moving at constant velocities and radius rates from `rolls`.
fn moved(rolls: &[RollCircle<f64>], motions: &[RollMotion<f64>], t: f64) -> Vec<RollCircle<f64>> {
    rolls
        .iter()
        .zip(motions)
        .map(|(r, m)| RollCircle {
            centre: r.centre + m.velocity.scale(t),
            radius: r.radius + m.radius_rate * t,
            sense: r.sense,
        })
        .collect()
}

/// The angle of a direction (std is fine in a test).
fn angle(d: Vec2<f64>) -> f64 {
    d.y.atan2(d.x)
}

/// `dL/dt`, `dphi/dt`, the tangent points' velocities and the wrap rates
/// against central differences of the geometry (to 1e-7 relative) and
/// against dual numbers (to rounding).
#[test]
fn rates_match_finite_differences_and_dual_numbers() {
    let mut u = uniform();
    let mut worst_fd: f64 = 0.0;
    let mut worst_dual: f64 = 0.0;
    for (a, b) in random_pairs(300) {
        let mid = roll(
            0.5 * (a.centre.x + b.centre.x) + 3.0,
            0.5 * (a.centre.y + b.centre.y),
            0.1,
            Sense::Ccw,
        );
        let rolls = [a, b, mid];
        if line_geometry(&rolls).is_err() {
            continue;
        }
        let mut motion = || RollMotion {
            velocity: Vec2::new(u() - 0.5, u() - 0.5),
            radius_rate: 0.02 * (u() - 0.5),
        };
        let motions = [motion(), motion(), motion()];
        let g = line_geometry(&rolls).expect("geometry");
        let rates = line_rates(&g.spans, &rolls, &motions);
        let h = 1e-5;
        let plus = line_geometry(&moved(&rolls, &motions, h)).expect("geometry");
        let minus = line_geometry(&moved(&rolls, &motions, -h)).expect("geometry");
        let rel = |got: f64, want: f64, scale: f64| (got - want).abs() / want.abs().max(scale);
        for i in 0..2 {
            let fd_l = (plus.spans[i].length - minus.spans[i].length) / (2.0 * h);
            let mut dphi = angle(plus.spans[i].direction) - angle(minus.spans[i].direction);
            dphi -= (dphi / (2.0 * PI)).round() * 2.0 * PI;
            let fd_phi = dphi / (2.0 * h);
            worst_fd = worst_fd.max(rel(rates[i].length_rate, fd_l, 1.0));
            worst_fd = worst_fd.max(rel(rates[i].angle_rate, fd_phi, 1.0));
            let (up, down) = (&rolls[i], &rolls[i + 1]);
            for (r, m, p_plus, p_minus) in [
                (up, &motions[i], plus.spans[i].start, minus.spans[i].start),
                (down, &motions[i + 1], plus.spans[i].end, minus.spans[i].end),
            ] {
                let v = tangent_point_velocity(&g.spans[i], &rates[i], r, m);
                let fd = (p_plus - p_minus).scale(1.0 / (2.0 * h));
                worst_fd = worst_fd.max((v - fd).norm() / fd.norm().max(1.0));
                let normal = end_normal_velocity(&g.spans[i], r, m);
                worst_fd = worst_fd.max((normal - g.spans[i].normal.dot(v)).abs());
            }
        }
        let mut dbeta = plus.wraps[1].expect("interior") - minus.wraps[1].expect("interior");
        dbeta -= (dbeta / (2.0 * PI)).round() * 2.0 * PI;
        let fd_beta = dbeta / (2.0 * h);
        worst_fd = worst_fd.max(rel(
            wrap_rate(&rolls[1], &rates[0], &rates[1]),
            fd_beta,
            1.0,
        ));

        // Dual numbers: time as the seeded variable.
        let dual: Vec<RollCircle<Dual64>> = rolls
            .iter()
            .zip(&motions)
            .map(|(r, m)| RollCircle {
                centre: Vec2::new(
                    Dual64::new(r.centre.x, m.velocity.x),
                    Dual64::new(r.centre.y, m.velocity.y),
                ),
                radius: Dual64::new(r.radius, m.radius_rate),
                sense: r.sense,
            })
            .collect();
        let gd = line_geometry(&dual).expect("geometry");
        for ((sd, sf), rate) in gd.spans.iter().zip(&g.spans).zip(&rates) {
            assert_eq!(sd.length.re, sf.length);
            worst_dual = worst_dual.max(rel(sd.length.eps, rate.length_rate, 1.0));
            // d' = phi'*n.
            let dd = Vec2::new(sd.direction.x.eps, sd.direction.y.eps);
            worst_dual = worst_dual.max((dd - sf.normal.scale(rate.angle_rate)).norm());
        }
        let beta_rate = gd.wraps[1].expect("interior").eps;
        worst_dual = worst_dual.max(rel(
            beta_rate,
            wrap_rate(&rolls[1], &rates[0], &rates[1]),
            1.0,
        ));
    }
    // Measured: 9.7e-9 (differences, h = 1e-5) and 7.4e-16 (dual numbers).
    assert!(worst_fd < 1e-7, "{worst_fd:e}");
    assert!(worst_dual < 5e-15, "{worst_dual:e}");
}

/// `V' = R*Omega - s*R*phi'`: a cw roll whose span turns ccw lets the web
/// leave faster than its surface (the tangent point slides back).
#[test]
fn relative_end_speed_subtracts_the_tangent_points_slide() {
    let r = roll(0.0, 0.0, 0.2, Sense::Cw);
    assert_eq!(relative_end_speed(1.0, &r, 0.5), 1.1);
    let r = roll(0.0, 0.0, 0.2, Sense::Ccw);
    assert_eq!(relative_end_speed(1.0, &r, 0.5), 0.9);
    // A span between rolls at rest has no rates.
    let (a, b) = (
        roll(0.0, 0.0, 0.1, Sense::Cw),
        roll(1.0, 0.3, 0.2, Sense::Ccw),
    );
    let s = tangent_span(&a, &b, 0).expect("tangent");
    let still = RollMotion::at_rest();
    let rates = span_rates(&s, &a, &b, &still, &still);
    assert_eq!((rates.length_rate, rates.angle_rate), (0.0, 0.0));
}

/// Overlapping rolls are refused by index and both numbers, whichever two
/// of the line they are; touching rolls (a nip) are not.
#[test]
fn overlapping_rolls_are_refused_by_index_and_value() {
    let line = [
        roll(0.0, 0.0, 0.2, Sense::Cw),
        roll(1.0, 0.0, 0.1, Sense::Cw),
        roll(2.0, 0.0, 0.1, Sense::Ccw),
        roll(0.25, 0.0, 0.1, Sense::Cw),
    ];
    let e = check_rolls_apart(&line).expect_err("rolls 0 and 3 overlap");
    assert_eq!(
        e,
        GeometryError::Overlap {
            first: 0,
            second: 3,
            distance: 0.25,
            radii: 0.30000000000000004
        }
    );
    assert_eq!(
        e.to_string(),
        "rolls 0 and 3 overlap: their centres are 0.25 m apart, less than the sum of their radii, 0.3 m"
    );
    // Equal senses still have a tangent: the construction alone would pass them.
    assert!(tangent_span(&line[0], &line[3], 0).is_ok());
    let nip = [
        roll(0.0, 0.0, 0.1, Sense::Cw),
        roll(0.25, 0.0, 0.15, Sense::Ccw),
    ];
    assert!(check_rolls_apart(&nip).is_ok());
    assert!(check_rolls_apart(&line[..3]).is_ok());
}

//! The drawing of a line with geometry (LINES.md §1, §2, §4): rolls at
//! their centres (a dancer at `q_init`), the web along its true path at the
//! start (the common tangents of `r2r_core::geometry::line_geometry` and the
//! wrap arcs between them, in each roll's wrap sense), each dancer's stroke
//! (the guide from `q_min` to `q_max`, or the pendulum's arc with its pivot
//! and arm) and each load cell's axis.
//!
//! Everything is laid out in metres (y up, the machine's plane) and turned
//! into pixels at the end (SVG's y points down), so the bounding box, the
//! labels included, is known before the first element is written. Labels
//! go where they cross no span, roll, stroke or other label, if one of a
//! few places around their roll or span is free (the first place tried is
//! the side away from the web). Trigonometry through `r2r_core::math`, so
//! the drawing (and the FMU page that carries it) has the same bytes on
//! every platform.

use super::{xml, LABEL_ROOM, MARGIN, SCALE};
use r2r_core::geometry::{line_geometry, DancerGuide, LineGeometry, RollCircle, Vec2};
use r2r_core::machine::Machine;
use r2r_core::math;
use r2r_core::numbers::significant;
use std::f64::consts::PI;
use std::fmt::Write;

type P = Vec2<f64>;

/// Pixels as metres of the drawing.
fn m(px: f64) -> f64 {
    px / SCALE
}

/// A label's box (m) and its lines of text (size px, text, SVG attributes).
struct Label {
    min: P,
    max: P,
    lines: Vec<(f64, String, &'static str)>,
}

/// What a label must not cross.
#[derive(Default)]
struct Obstacles {
    segments: Vec<(P, P)>,
    circles: Vec<(P, f64)>,
    boxes: Vec<(P, P)>,
}

impl Obstacles {
    fn hit(&self, min: P, max: P) -> bool {
        self.segments
            .iter()
            .any(|&(a, b)| segment_meets_box(a, b, min, max))
            || self.circles.iter().any(|&(c, r)| {
                let q = P::cst(c.x.clamp(min.x, max.x), c.y.clamp(min.y, max.y));
                (q - c).norm() < r
            })
            || self
                .boxes
                .iter()
                .any(|&(a, b)| a.x < max.x && min.x < b.x && a.y < max.y && min.y < b.y)
    }
}

/// Whether segment `a`-`b` meets the box: an end inside, or a crossing of
/// one of its edges (Liang-Barsky clipping, the segment as `a + t*(b - a)`).
fn segment_meets_box(a: P, b: P, min: P, max: P) -> bool {
    let d = b - a;
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x - min.x),
        (d.x, max.x - a.x),
        (-d.y, a.y - min.y),
        (d.y, max.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                lo = lo.max(t);
            } else {
                hi = hi.min(t);
            }
        }
    }
    lo <= hi
}

/// A box of `w` x `h` (m) beside `anchor` on the side `dir` points to.
fn box_beside(anchor: P, dir: P, w: f64, h: f64) -> (P, P) {
    let x0 = if dir.x > 0.38 {
        anchor.x
    } else if dir.x < -0.38 {
        anchor.x - w
    } else {
        anchor.x - 0.5 * w
    };
    let y0 = if dir.y > 0.38 {
        anchor.y
    } else if dir.y < -0.38 {
        anchor.y - h
    } else {
        anchor.y - 0.5 * h
    };
    (P::cst(x0, y0), P::cst(x0 + w, y0 + h))
}

/// `v` of length 1; a zero `v` (no direction to prefer) points down.
fn unit(v: P) -> P {
    let n = v.norm();
    if n > 0.0 {
        v.scale(1.0 / n)
    } else {
        P::cst(0.0, -1.0)
    }
}

/// The first free place of the candidates `(anchor, dir)`, or the first
/// (the callers give 6 or 8, never none).
fn place(
    candidates: &[(P, P)],
    lines: Vec<(f64, String, &'static str)>,
    obstacles: &mut Obstacles,
) -> Label {
    // Text width: about 0.6 em a character in a sans-serif face.
    let w = lines
        .iter()
        .map(|(size, text, _)| m(0.6 * size * text.chars().count() as f64))
        .fold(0.0, f64::max);
    let h = lines.iter().map(|(size, _, _)| m(size + 2.0)).sum::<f64>();
    let boxes: Vec<(P, P)> = candidates
        .iter()
        .map(|&(a, d)| box_beside(a, d, w, h))
        .collect();
    let (min, max) = boxes
        .iter()
        .copied()
        .find(|&(a, b)| !obstacles.hit(a, b))
        .unwrap_or(boxes[0]);
    obstacles.boxes.push((min, max));
    Label { min, max, lines }
}

/// Eight directions, the one nearest `preferred` first.
fn directions(preferred: P) -> Vec<P> {
    let mut dirs: Vec<P> = (0..8)
        .map(|k| {
            let a = k as f64 * PI / 4.0;
            let (sin, cos) = math::sin_cos(a);
            P::cst(cos, sin)
        })
        .collect();
    dirs.sort_by(|a, b| b.dot(preferred).total_cmp(&a.dot(preferred)));
    dirs
}

/// A dancer's stroke in metres: the points of the guide from `q_min` to
/// `q_max` (two for a line, an arc's samples for a pendulum).
fn stroke_points(guide: &DancerGuide, lo: f64, hi: f64) -> Vec<P> {
    match guide {
        DancerGuide::Linear { .. } => vec![guide.centre(lo), guide.centre(hi)],
        DancerGuide::Pendulum { .. } => (0..=32)
            .map(|k| guide.centre(lo + (hi - lo) * k as f64 / 32.0))
            .collect(),
    }
}

/// The SVG of a machine with geometry, or `None` when it has no web path
/// at the start (a description validation refuses).
pub(super) fn svg(machine: &Machine) -> Option<String> {
    let circles = machine.initial_circles()?;
    let geo = line_geometry(&circles).ok()?;
    let strokes: Vec<(usize, DancerGuide, f64, f64)> = machine
        .dancers()
        .filter_map(|k| {
            let r = &machine.rolls[k];
            let (lo, hi) = r.stops()?;
            Some((k, r.guide()?, lo, hi))
        })
        .collect();
    let cells: Vec<(usize, P, P)> = machine
        .load_cells()
        .filter_map(|k| {
            let angle = machine.rolls[k].load_cell_angle?.to_radians();
            let c = &circles[k];
            let (sin, cos) = math::sin_cos(angle);
            let axis = P::cst(cos, sin);
            Some((k, c.centre, c.centre + axis.scale(c.radius + m(22.0))))
        })
        .collect();

    let mut obstacles = Obstacles::default();
    for s in &geo.spans {
        obstacles.segments.push((s.start, s.end));
    }
    obstacles
        .circles
        .extend(circles.iter().map(|c| (c.centre, c.radius)));
    for (_, guide, lo, hi) in &strokes {
        let pts = stroke_points(guide, *lo, *hi);
        obstacles
            .segments
            .extend(pts.windows(2).map(|w| (w[0], w[1])));
        if let DancerGuide::Pendulum { pivot, .. } = guide {
            obstacles.segments.push((*pivot, guide.centre(0.0)));
        }
    }
    obstacles
        .segments
        .extend(cells.iter().map(|&(_, a, b)| (a, b)));

    // Roll labels first, then the spans' around them.
    let centroid = circles
        .iter()
        .fold(P::cst(0.0, 0.0), |s, c| s + c.centre)
        .scale(1.0 / circles.len() as f64);
    let roll_labels: Vec<Label> = (0..circles.len())
        .map(|k| {
            let (c, r) = (circles[k].centre, &machine.rolls[k]);
            // Away from where the web touches the roll.
            let touch = web_side(&geo, &circles, k);
            let preferred = unit(c - touch);
            let candidates: Vec<(P, P)> = directions(preferred)
                .into_iter()
                .map(|d| (c + d.scale(circles[k].radius + m(6.0)), d))
                .collect();
            let lines = vec![
                (12.0, xml(&r.name), r#"class="roll-name""#),
                (
                    10.0,
                    format!("{}, R0 = {} m", r.kind.name(), r.R0),
                    r##"fill="#555" font-size="10""##,
                ),
            ];
            place(&candidates, lines, &mut obstacles)
        })
        .collect();
    let span_labels: Vec<Label> = geo
        .spans
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mid = (s.start + s.end).scale(0.5);
            let away = if s.normal.dot(mid - centroid) >= 0.0 {
                s.normal
            } else {
                -s.normal
            };
            let mut candidates = Vec::new();
            for side in [away, -away] {
                for t in [0.5, 0.3, 0.7] {
                    let at = s.start + (s.end - s.start).scale(t);
                    candidates.push((at + side.scale(m(14.0)), side));
                }
            }
            let text = format!(
                "{} (L = {} m)",
                Machine::span_name(i),
                significant(machine.spans[i].L, 4)
            );
            place(
                &candidates,
                vec![(12.0, text, r#"class="span-name""#)],
                &mut obstacles,
            )
        })
        .collect();

    // The bounding box: every roll, stroke, pivot, load cell and label.
    let mut min = P::cst(f64::INFINITY, f64::INFINITY);
    let mut max = P::cst(f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut grow = |p: P, r: f64| {
        min = P::cst(min.x.min(p.x - r), min.y.min(p.y - r));
        max = P::cst(max.x.max(p.x + r), max.y.max(p.y + r));
    };
    for c in &circles {
        grow(c.centre, c.radius);
    }
    for (k, guide, lo, hi) in &strokes {
        for p in stroke_points(guide, *lo, *hi) {
            grow(p, circles[*k].radius);
        }
        if let DancerGuide::Pendulum { pivot, .. } = guide {
            grow(*pivot, m(4.0));
        }
    }
    for &(_, _, tip) in &cells {
        grow(tip, m(6.0));
    }
    for l in roll_labels.iter().chain(&span_labels) {
        grow(l.min, 0.0);
        grow(l.max, 0.0);
    }
    let pad = MARGIN + 0.5 * LABEL_ROOM;
    let width = (max.x - min.x) * SCALE + 2.0 * pad;
    let height = (max.y - min.y) * SCALE + 2.0 * pad;
    let px = |p: P| ((p.x - min.x) * SCALE + pad, (max.y - p.y) * SCALE + pad);

    let mut s = String::new();
    // Writing to a String cannot fail; the results are ignored deliberately.
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.1} {height:.1}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(
        s,
        "<title>{}: {} rolls, {} spans, the web path at the start (to scale, {SCALE:.0} px/m)</title>",
        xml(&machine.model_identifier()),
        machine.rolls.len(),
        machine.spans.len()
    );
    let _ = writeln!(
        s,
        r##"<defs><marker id="arrow" viewBox="0 0 10 10" refX="5" refY="5" markerWidth="7" markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#c0392b"/></marker><marker id="cell" viewBox="0 0 10 10" refX="8" refY="5" markerWidth="6" markerHeight="6" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#2471a3"/></marker></defs>"##
    );
    // Under the rolls: a pendulum's arm and pivot, and the roll's outline
    // at each stop.
    for (k, guide, lo, hi) in &strokes {
        let name = xml(&machine.rolls[*k].name);
        if let DancerGuide::Pendulum { pivot, .. } = guide {
            let (p, c) = (
                px(*pivot),
                px(guide.centre(machine.rolls[*k].initial_position())),
            );
            let _ = writeln!(
                s,
                r##"<line class="arm" data-name="{name}" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#34495e" stroke-width="3"/>"##,
                p.0, p.1, c.0, c.1
            );
            let _ = writeln!(
                s,
                r##"<circle class="pivot" data-name="{name}" cx="{:.2}" cy="{:.2}" r="4" fill="#34495e"/>"##,
                p.0, p.1
            );
        }
        for q in [*lo, *hi] {
            let c = px(guide.centre(q));
            let _ = writeln!(
                s,
                r##"<circle class="at-stop" data-name="{name}" cx="{:.2}" cy="{:.2}" r="{:.3}" fill="none" stroke="#95a5a6" stroke-dasharray="2,2"/>"##,
                c.0,
                c.1,
                circles[*k].radius * SCALE
            );
        }
    }
    for (k, roll) in machine.rolls.iter().enumerate() {
        let (cx, cy) = px(circles[k].centre);
        let _ = writeln!(
            s,
            r##"<circle class="roll" data-name="{}" data-r0="{}" cx="{cx:.2}" cy="{cy:.2}" r="{:.3}" fill="#dfe6ee" stroke="#34495e" stroke-width="1.5"/>"##,
            xml(&roll.name),
            roll.R0,
            roll.R0 * SCALE
        );
        if let (true, Some(rc)) = (roll.kind.is_winder(), roll.Rc) {
            let _ = writeln!(
                s,
                r##"<circle class="core" cx="{cx:.2}" cy="{cy:.2}" r="{:.3}" fill="none" stroke="#7f8c8d" stroke-dasharray="3,2"/>"##,
                rc * SCALE
            );
        }
    }
    // Over the rolls (a stroke is often shorter than the roll is wide):
    // each dancer's guide from q_min to q_max, a tick across it at each stop.
    for (k, guide, lo, hi) in &strokes {
        let name = xml(&machine.rolls[*k].name);
        let style = r##"fill="none" stroke="#566573" stroke-width="1.5" stroke-dasharray="5,2""##;
        let (a, b) = (px(guide.centre(*lo)), px(guide.centre(*hi)));
        match guide {
            DancerGuide::Linear { .. } => {
                let _ = writeln!(
                    s,
                    r#"<line class="stroke" data-name="{name}" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {style}/>"#,
                    a.0, a.1, b.0, b.1
                );
            }
            DancerGuide::Pendulum { pivot, rest_centre } => {
                let arm = (*rest_centre - *pivot).norm() * SCALE;
                // q grows ccw in the machine's plane, ccw on the screen too,
                // which SVG (y down) calls the negative sweep.
                let large = u8::from(hi - lo > PI);
                let _ = writeln!(
                    s,
                    r#"<path class="stroke" data-name="{name}" d="M{:.2},{:.2} A{arm:.2},{arm:.2} 0 {large} 0 {:.2},{:.2}" {style}/>"#,
                    a.0, a.1, b.0, b.1
                );
            }
        }
        for q in [*lo, *hi] {
            let c = guide.centre(q);
            let across = unit(guide.centre_rate(q)).rot90().scale(m(7.0));
            let (a, b) = (px(c - across), px(c + across));
            let _ = writeln!(
                s,
                r##"<line class="stop" data-name="{name}" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#566573" stroke-width="2"/>"##,
                a.0, a.1, b.0, b.1
            );
        }
    }
    // The web: wraps, then spans with their arrows.
    for (k, wrap) in geo.wraps.iter().enumerate() {
        let Some(beta) = *wrap else { continue };
        if beta <= 0.0 {
            continue;
        }
        let (a, b) = (px(geo.spans[k - 1].end), px(geo.spans[k].start));
        let r = circles[k].radius * SCALE;
        let large = u8::from(beta > PI);
        // ccw in the machine's plane is SVG's negative sweep (y down).
        let sweep = u8::from(circles[k].sense.sign() < 0.0);
        let _ = writeln!(
            s,
            r##"<path class="wrap" data-name="{}" data-beta="{}" d="M{:.2},{:.2} A{r:.3},{r:.3} 0 {large} {sweep} {:.2},{:.2}" fill="none" stroke="#c0392b" stroke-width="2"/>"##,
            xml(&machine.rolls[k].name),
            significant(beta.to_degrees(), 4),
            a.0,
            a.1,
            b.0,
            b.1
        );
    }
    for (i, sp) in geo.spans.iter().enumerate() {
        let (a, b) = (px(sp.start), px(sp.end));
        let _ = writeln!(
            s,
            r##"<path class="span" data-name="{}" d="M{:.2},{:.2} L{:.2},{:.2}" fill="none" stroke="#c0392b" stroke-width="2"/>"##,
            Machine::span_name(i),
            a.0,
            a.1,
            b.0,
            b.1
        );
        // The direction of travel: a short arrow beside the span's middle,
        // on its label's side.
        let label = &span_labels[i];
        let mid = (sp.start + sp.end).scale(0.5);
        let centre = (label.min + label.max).scale(0.5);
        let side = if sp.normal.dot(centre - mid) >= 0.0 {
            sp.normal
        } else {
            -sp.normal
        };
        let at = mid + side.scale(m(8.0));
        let (t0, t1) = (
            px(at - sp.direction.scale(m(18.0))),
            px(at + sp.direction.scale(m(18.0))),
        );
        let _ = writeln!(
            s,
            r##"<line class="travel" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#c0392b" marker-end="url(#arrow)"/>"##,
            t0.0, t0.1, t1.0, t1.1
        );
    }
    for &(k, a, b) in &cells {
        let (a, b) = (px(a), px(b));
        let _ = writeln!(
            s,
            r##"<line class="load-cell" data-name="{}" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#2471a3" stroke-width="2" marker-end="url(#cell)"/>"##,
            xml(&machine.rolls[k].name),
            a.0,
            a.1,
            b.0,
            b.1
        );
    }
    for l in roll_labels.iter().chain(&span_labels) {
        let (x, top) = px(P::cst(0.5 * (l.min.x + l.max.x), l.max.y));
        let mut y = top;
        for (size, text, attrs) in &l.lines {
            y += size + 2.0;
            let _ = writeln!(
                s,
                r#"<text {attrs} x="{x:.2}" y="{:.2}" text-anchor="middle">{text}</text>"#,
                y - 2.0
            );
        }
    }
    s.push_str("</svg>\n");
    Some(s)
}

/// Where the web touches roll `k`: the middle of its wrap, or the tangent
/// point of a winder.
fn web_side(geo: &LineGeometry<f64>, circles: &[RollCircle<f64>], k: usize) -> P {
    let last = circles.len() - 1;
    match k {
        0 => geo.spans[0].start,
        k if k == last => geo.spans[last - 1].end,
        k => {
            let c = circles[k].centre;
            let (a, b) = (geo.spans[k - 1].end - c, geo.spans[k].start - c);
            let half = geo.wraps[k].unwrap_or(0.0) * 0.5 * circles[k].sense.sign();
            // `a` turned by half the wrap, in the roll's sense.
            let (sin, cos) = math::sin_cos(half);
            let mid = P::cst(a.x * cos - a.y * sin, a.x * sin + a.y * cos);
            if mid.norm() > 0.0 {
                c + mid
            } else {
                c + b
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{attrs, num};
    use super::*;

    const LINES: [&str; 2] = ["dancer_line", "pendulum_dancer"];

    fn preset(name: &str) -> Machine {
        Machine::preset(name).expect("preset")
    }

    /// The numbers of each `d="..."` of the elements of `class`.
    fn path_numbers(svg: &str, class: &str) -> Vec<Vec<f64>> {
        attrs(svg, class, "d")
            .iter()
            .map(|d| {
                d.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
                    .filter(|s| !s.is_empty())
                    .map(|s| s.parse::<f64>().expect("number"))
                    .collect()
            })
            .collect()
    }

    fn size(svg: &str) -> (f64, f64) {
        let head = svg.lines().next().expect("svg");
        let get = |key: &str| {
            let start = head.find(&format!(" {key}=\"")).expect(key) + key.len() + 3;
            head[start..]
                .split('"')
                .next()
                .expect(key)
                .parse::<f64>()
                .expect(key)
        };
        (get("width"), get("height"))
    }

    /// A span is a path between its tangent points, on its two rolls' circles
    /// and of the span's length; each roll between the winders has its wrap.
    #[test]
    fn spans_run_along_their_tangents_and_wrap_their_rolls() {
        for name in LINES {
            let m = preset(name);
            let svg = svg(&m).expect("a web path");
            let spans = path_numbers(&svg, "span");
            assert_eq!(spans.len(), m.spans.len(), "{name}: a path per span");
            assert_eq!(
                attrs(&svg, "span", "data-name"),
                (0..m.spans.len())
                    .map(Machine::span_name)
                    .collect::<Vec<_>>()
            );
            let (cx, cy, r) = (
                num(&attrs(&svg, "roll", "cx")),
                num(&attrs(&svg, "roll", "cy")),
                num(&attrs(&svg, "roll", "r")),
            );
            assert_eq!(cx.len(), m.rolls.len(), "{name}: a circle per roll");
            for (i, d) in spans.iter().enumerate() {
                let &[x1, y1, x2, y2] = d.as_slice() else {
                    panic!("{name}: span {i}: {d:?}")
                };
                let len = ((x2 - x1).powi(2) + (y2 - y1).powi(2)).sqrt() / SCALE;
                // Ends printed to 0.01 px, 2.5e-5 m at 400 px/m.
                assert!((len - m.spans[i].L).abs() < 1e-4, "{name}: span {i}: {len}");
                for (x, y, k) in [(x1, y1, i), (x2, y2, i + 1)] {
                    let off = ((x - cx[k]).powi(2) + (y - cy[k]).powi(2)).sqrt() - r[k];
                    assert!(
                        off.abs() < 0.02,
                        "{name}: span {i} end off roll {k} by {off} px"
                    );
                }
            }
            // The wraps of the rolls between the winders, with the geometry's angles.
            let geo = line_geometry(&m.initial_circles().expect("circles")).expect("path");
            let wraps = num(&attrs(&svg, "wrap", "data-beta"));
            let want: Vec<f64> = geo.wraps.iter().flatten().map(|b| b.to_degrees()).collect();
            assert_eq!(wraps.len(), want.len(), "{name}");
            for (got, want) in wraps.iter().zip(&want) {
                assert!((got - want).abs() < 1e-3 * want, "{name}: {got} vs {want}");
            }
            // Each wrap arc starts where the arriving span ends and ends
            // where the leaving one starts.
            for (k, arc) in path_numbers(&svg, "wrap").iter().enumerate() {
                let (before, after) = (&spans[k], &spans[k + 1]);
                assert_eq!((arc[0], arc[1]), (before[2], before[3]), "{name}: wrap {k}");
                assert_eq!((arc[7], arc[8]), (after[0], after[1]), "{name}: wrap {k}");
            }
        }
    }

    /// The dancer's wrap turns the way its wrap sense says: ccw round the
    /// bottom of the roll (below its centre on the screen), the idlers' cw
    /// over their tops.
    #[test]
    fn wraps_turn_in_the_rolls_sense() {
        let m = preset("dancer_line");
        let svg = svg(&m).expect("a web path");
        let arcs = path_numbers(&svg, "wrap");
        // M x,y A r,r 0 large sweep x,y: the sweep flag is the 7th number.
        let sweeps: Vec<f64> = arcs.iter().map(|a| a[6]).collect();
        // cw idler1, ccw dancer, cw idler2; SVG's y points down, so a ccw
        // turn in the machine's plane is sweep 0.
        assert_eq!(sweeps, [1.0, 0.0, 1.0]);
    }

    /// A stroke element per dancer, the stroke's length from the stops, and
    /// the roll drawn at `q_init`.
    #[test]
    fn each_dancer_has_its_stroke_and_starts_at_q_init() {
        let linear = preset("dancer_line");
        let svg_l = svg(&linear).expect("a web path");
        assert_eq!(attrs(&svg_l, "stroke", "data-name"), ["dancer"]);
        let (x1, y1, x2, y2) = (
            num(&attrs(&svg_l, "stroke", "x1"))[0],
            num(&attrs(&svg_l, "stroke", "y1"))[0],
            num(&attrs(&svg_l, "stroke", "x2"))[0],
            num(&attrs(&svg_l, "stroke", "y2"))[0],
        );
        let (lo, hi) = linear.rolls[2].stops().expect("stops");
        let len = ((x2 - x1).powi(2) + (y2 - y1).powi(2)).sqrt();
        assert!((len - (hi - lo) * SCALE).abs() < 0.02, "{len}");
        // u points down: q_max is lower on the screen.
        assert!(y2 > y1 && (x2 - x1).abs() < 1e-9);
        assert_eq!(attrs(&svg_l, "at-stop", "data-name").len(), 2);

        let pendulum = preset("pendulum_dancer");
        let svg_p = svg(&pendulum).expect("a web path");
        assert_eq!(attrs(&svg_p, "stroke", "data-name"), ["dancer"]);
        let arc = &path_numbers(&svg_p, "stroke")[0];
        let r = &pendulum.rolls[2];
        let arm = ((r.x.expect("x") - r.pivot_x.expect("pivot_x")).powi(2)
            + (r.y.expect("y") - r.pivot_y.expect("pivot_y")).powi(2))
        .sqrt();
        assert!((arc[2] - arm * SCALE).abs() < 0.01, "{arc:?}");
        assert_eq!(attrs(&svg_p, "pivot", "data-name"), ["dancer"]);
        assert_eq!(attrs(&svg_p, "arm", "data-name"), ["dancer"]);

        // q_init moves the roll along u (down) against a fixed idler.
        for (mut m, dy) in [
            (linear.clone(), 0.03),
            (pendulum.clone(), 0.3 * 0.1_f64.sin()),
        ] {
            let base = svg(&m).expect("a web path");
            m.rolls[2].q_init = Some(if m.rolls[2].M.is_some() { 0.03 } else { 0.1 });
            let moved = svg(&m).expect("a web path");
            let drop = |s: &str| {
                let cy = num(&attrs(s, "roll", "cy"));
                cy[2] - cy[1]
            };
            let got = (drop(&moved) - drop(&base)) / SCALE;
            assert!((got - dy).abs() < 1e-4, "{}: {got} vs {dy}", m.name);
        }
    }

    /// A load cell's arrow points along its axis (the screen's y flipped).
    #[test]
    fn load_cells_point_along_their_axis() {
        for name in LINES {
            let m = preset(name);
            let svg = svg(&m).expect("a web path");
            assert_eq!(attrs(&svg, "load-cell", "data-name"), ["idler2"], "{name}");
            let v: Vec<f64> = ["x1", "y1", "x2", "y2"]
                .iter()
                .map(|a| num(&attrs(&svg, "load-cell", a))[0])
                .collect();
            let angle = (-(v[3] - v[1])).atan2(v[2] - v[0]).to_degrees();
            let want = m.rolls[3].load_cell_angle.expect("angle");
            assert!((angle - want).abs() < 0.1, "{name}: {angle}");
        }
    }

    /// The picture holds every roll, every roll at either stop, the pivot
    /// and the labels' anchors, also with a stroke that reaches far out.
    #[test]
    fn the_bounding_box_holds_every_roll() {
        let mut far = preset("dancer_line");
        far.rolls[2].q_max = Some(1.5);
        let mut left = preset("pendulum_dancer");
        left.rolls[2].q_min = Some(-2.5);
        for m in [preset("dancer_line"), preset("pendulum_dancer"), far, left] {
            let svg = svg(&m).expect("a web path");
            let (w, h) = size(&svg);
            for class in ["roll", "at-stop", "pivot"] {
                let (cx, cy, r) = (
                    num(&attrs(&svg, class, "cx")),
                    num(&attrs(&svg, class, "cy")),
                    num(&attrs(&svg, class, "r")),
                );
                for k in 0..cx.len() {
                    assert!(
                        cx[k] - r[k] >= 0.0
                            && cx[k] + r[k] <= w
                            && cy[k] - r[k] >= 0.0
                            && cy[k] + r[k] <= h,
                        "{}: {class} {k} at ({}, {}) r {} outside {w} x {h}",
                        m.name,
                        cx[k],
                        cy[k],
                        r[k]
                    );
                }
            }
            for class in ["roll-name", "span-name"] {
                for (x, y) in num(&attrs(&svg, class, "x"))
                    .into_iter()
                    .zip(num(&attrs(&svg, class, "y")))
                {
                    assert!(
                        (0.0..=w).contains(&x) && (0.0..=h).contains(&y),
                        "{}: {class}",
                        m.name
                    );
                }
            }
        }
    }

    /// The labels of the thesis's drawing, on the real one.
    #[test]
    fn names_of_rolls_and_spans_are_present() {
        for name in LINES {
            let m = preset(name);
            let svg = svg(&m).expect("a web path");
            for roll in &m.rolls {
                assert!(
                    svg.contains(&format!(">{}</text>", roll.name)),
                    "{name}: {}",
                    roll.name
                );
                assert!(
                    svg.contains(&format!(">{}, R0 = {} m</text>", roll.kind.name(), roll.R0)),
                    "{name}: {}",
                    roll.name
                );
            }
            for i in 0..m.spans.len() {
                let label = format!(
                    ">{} (L = {} m)</text>",
                    Machine::span_name(i),
                    significant(m.spans[i].L, 4)
                );
                assert!(svg.contains(&label), "{name}: {label}");
            }
            assert_eq!(
                attrs(&svg, "travel", "x1").len(),
                m.spans.len(),
                "{name}: arrows"
            );
        }
    }
}

//! The machine drawn: an SVG schematic of a line from its description
//! (MODEL.md §1, §9), so a user sees which roll is which and where each
//! `span[i]` runs.
//!
//! Rolls are circles to scale (radius `R0`; a winder's core `Rc` dashed
//! inside), centres on one horizontal line in web order. Each span is the
//! upper common tangent of its two rolls, of length `L_i` to the same scale:
//! the centre distance is `sqrt(L^2 + (R_i - R_{i+1})^2)`, which makes the
//! tangent exactly `L` long. The description has no roll positions, so the
//! straight path is the layout (wrap angles are not drawn). Arrows give the
//! direction of travel, unwinder to rewinder.
//!
//! A machine with geometry (LINES.md §1) is drawn as it stands instead, its
//! web along the real path, with its dancers' strokes and load cells
//! (`schematic/real_line.rs`).

mod real_line;

use r2r_core::machine::Machine;
use std::fmt::Write;

/// Pixels per metre of the drawing.
const SCALE: f64 = 400.0;
/// Margin around the drawing, px.
const MARGIN: f64 = 40.0;
/// Room above the web for span labels, below the rolls for roll labels, px.
const LABEL_ROOM: f64 = 46.0;

/// Geometry of the drawing in metres (x to the right, y up, centres at y = 0).
struct Layout {
    centres: Vec<f64>,
    /// Tangent points (start, end) of each span.
    spans: Vec<((f64, f64), (f64, f64))>,
}

fn layout(machine: &Machine) -> Layout {
    let mut centres = Vec::with_capacity(machine.rolls.len());
    let mut x = 0.0;
    for (k, roll) in machine.rolls.iter().enumerate() {
        if k > 0 {
            let dr = machine.rolls[k - 1].R0 - roll.R0;
            x += (machine.spans[k - 1].L.powi(2) + dr * dr).sqrt();
        }
        centres.push(x);
    }
    let spans = machine
        .spans
        .iter()
        .enumerate()
        .map(|(i, _)| {
            let (r1, r2) = (machine.rolls[i].R0, machine.rolls[i + 1].R0);
            let d = centres[i + 1] - centres[i];
            // Unit normal of the upper external tangent: n.(c2 - c1) = r1 - r2.
            let nx = (r1 - r2) / d;
            let ny = (1.0 - nx * nx).max(0.0).sqrt();
            (
                (centres[i] + r1 * nx, r1 * ny),
                (centres[i + 1] + r2 * nx, r2 * ny),
            )
        })
        .collect();
    Layout { centres, spans }
}

/// Escapes the characters XML reserves in text and attribute values.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The SVG schematic of `machine` (a complete, standalone SVG document).
pub fn svg(machine: &Machine) -> String {
    if machine.has_geometry() {
        // Without a web path (refused by validation) the row below is drawn.
        if let Some(s) = real_line::svg(machine) {
            return s;
        }
    }
    let geo = layout(machine);
    let r_max = machine.rolls.iter().map(|r| r.R0).fold(0.0, f64::max);
    let first_r = machine.rolls.first().map_or(0.0, |r| r.R0);
    let last_r = machine.rolls.last().map_or(0.0, |r| r.R0);
    let x_min = -first_r;
    let x_max = geo.centres.last().copied().unwrap_or(0.0) + last_r;
    let width = (x_max - x_min) * SCALE + 2.0 * MARGIN;
    let height = 2.0 * r_max * SCALE + 2.0 * LABEL_ROOM + 2.0 * MARGIN;
    // Metres to pixels: y flips (SVG y points down).
    let px = |x: f64| (x - x_min) * SCALE + MARGIN;
    let py = |y: f64| MARGIN + LABEL_ROOM + r_max * SCALE - y * SCALE;

    let mut s = String::new();
    // Writing to a String cannot fail; the results are ignored deliberately.
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.1} {height:.1}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(
        s,
        "<title>{}: {} rolls, {} spans (rolls to scale, {SCALE:.0} px/m)</title>",
        xml(&machine.model_identifier()),
        machine.rolls.len(),
        machine.spans.len()
    );
    let _ = writeln!(
        s,
        r##"<defs><marker id="arrow" viewBox="0 0 10 10" refX="5" refY="5" markerWidth="7" markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#c0392b"/></marker></defs>"##
    );
    for (k, roll) in machine.rolls.iter().enumerate() {
        let (cx, cy) = (px(geo.centres[k]), py(0.0));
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
        let _ = writeln!(
            s,
            r##"<text class="roll-name" x="{cx:.2}" y="{:.2}" text-anchor="middle">{}</text>"##,
            py(-r_max) + 16.0,
            xml(&roll.name)
        );
        let _ = writeln!(
            s,
            r##"<text x="{cx:.2}" y="{:.2}" text-anchor="middle" fill="#555" font-size="10">{}, R0 = {} m</text>"##,
            py(-r_max) + 30.0,
            roll.kind.name(),
            roll.R0
        );
    }
    for (i, ((x1, y1), (x2, y2))) in geo.spans.iter().enumerate() {
        let (xa, ya, xb, yb) = (px(*x1), py(*y1), px(*x2), py(*y2));
        let _ = writeln!(
            s,
            r##"<line class="span" data-name="{}" x1="{xa:.2}" y1="{ya:.2}" x2="{xb:.2}" y2="{yb:.2}" stroke="#c0392b" stroke-width="2"/>"##,
            Machine::span_name(i)
        );
        // Direction of travel: a short arrow just above the span's middle.
        let (xm, ym) = (0.5 * (xa + xb), 0.5 * (ya + yb) - 8.0);
        let _ = writeln!(
            s,
            r##"<line class="travel" x1="{:.2}" y1="{ym:.2}" x2="{:.2}" y2="{ym:.2}" stroke="#c0392b" marker-end="url(#arrow)"/>"##,
            xm - 18.0,
            xm + 18.0
        );
        let _ = writeln!(
            s,
            r##"<text class="span-name" x="{xm:.2}" y="{:.2}" text-anchor="middle">{} (L = {} m)</text>"##,
            ym - 10.0,
            Machine::span_name(i),
            machine.spans[i].L
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of `attr="..."` in each element of `class` in the SVG.
    pub(super) fn attrs(svg: &str, class: &str, attr: &str) -> Vec<String> {
        svg.lines()
            .filter(|l| l.contains(&format!(r#"class="{class}""#)))
            .filter_map(|l| {
                let key = format!(r#" {attr}=""#);
                let start = l.find(&key)? + key.len();
                Some(l[start..].split('"').next()?.to_string())
            })
            .collect()
    }

    pub(super) fn num(v: &[String]) -> Vec<f64> {
        v.iter()
            .map(|s| s.parse::<f64>().expect("number"))
            .collect()
    }

    #[test]
    fn rolls_are_circles_to_scale_and_spans_have_their_lengths() {
        for (name, _) in r2r_core::machine::PRESETS {
            let mut m = Machine::preset(name).expect("preset");
            if m.has_geometry() {
                continue; // drawn where it stands: real_line's tests
            }
            // Perturbed radii and lengths, so the check cannot pass on the presets' symmetry.
            for (k, r) in m.rolls.iter_mut().enumerate() {
                r.R0 *= 1.0 + 0.1 * k as f64;
            }
            for (i, sp) in m.spans.iter_mut().enumerate() {
                sp.L *= 1.0 + 0.25 * i as f64;
            }
            let svg = svg(&m);
            let radii = num(&attrs(&svg, "roll", "r"));
            assert_eq!(radii.len(), m.rolls.len(), "{name}: one circle per roll");
            for (r, roll) in radii.iter().zip(&m.rolls) {
                // Printed to 3 decimals of a pixel.
                assert!(
                    (r / roll.R0 - SCALE).abs() < 1e-3 / roll.R0,
                    "{name}: {} radius {r}",
                    roll.name
                );
            }
            let (x1, y1) = (
                num(&attrs(&svg, "span", "x1")),
                num(&attrs(&svg, "span", "y1")),
            );
            let (x2, y2) = (
                num(&attrs(&svg, "span", "x2")),
                num(&attrs(&svg, "span", "y2")),
            );
            assert_eq!(x1.len(), m.spans.len(), "{name}: one line per span");
            let cx = num(&attrs(&svg, "roll", "cx"));
            let cy = num(&attrs(&svg, "roll", "cy"));
            for i in 0..m.spans.len() {
                let len = ((x2[i] - x1[i]).powi(2) + (y2[i] - y1[i]).powi(2)).sqrt() / SCALE;
                assert!(
                    (len - m.spans[i].L).abs() < 1e-4,
                    "{name}: span {i} length {len}"
                );
                // Each end lies on its roll's circle (tangent points), to the printed precision.
                for (x, y, k) in [(x1[i], y1[i], i), (x2[i], y2[i], i + 1)] {
                    let d = ((x - cx[k]).powi(2) + (y - cy[k]).powi(2)).sqrt();
                    assert!(
                        (d - radii[k]).abs() < 0.02,
                        "{name}: span {i} end off roll {k}: {d} vs {}",
                        radii[k]
                    );
                }
                // Web order: each span runs left to right, the direction of travel.
                assert!(x2[i] > x1[i]);
            }
            assert_eq!(
                attrs(&svg, "travel", "x1").len(),
                m.spans.len(),
                "{name}: one arrow per span"
            );
        }
    }

    #[test]
    fn names_of_rolls_and_spans_are_present() {
        for (name, _) in r2r_core::machine::PRESETS {
            let m = Machine::preset(name).expect("preset");
            let svg = svg(&m);
            assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
            for roll in &m.rolls {
                assert!(
                    svg.contains(&format!(">{}</text>", roll.name)),
                    "{name}: roll {}",
                    roll.name
                );
            }
            for i in 0..m.spans.len() {
                assert!(
                    svg.contains(&format!(">{} (L = ", Machine::span_name(i))),
                    "{name}: span {i}"
                );
            }
            assert_eq!(
                svg.matches("<circle class=\"core\"").count(),
                2,
                "{name}: two winder cores"
            );
        }
    }

    /// Every preset is drawn as the gallery shows it: docs/studies/<preset>.svg
    /// (studies/gallery.py writes them through examples/schematic.rs). So a
    /// machine without geometry keeps the drawing it had before the real
    /// line's was added, to the byte. After a deliberate change of the
    /// drawing, `REGENERATE=1 cargo test -p r2r-interface schematic` writes
    /// the files and then fails on purpose; review them and rerun without it.
    #[test]
    fn presets_are_drawn_as_in_the_gallery() {
        let regenerate = std::env::var_os("REGENERATE").is_some();
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/studies");
        let mut stale = Vec::new();
        for (name, _) in r2r_core::machine::PRESETS {
            let drawn = svg(&Machine::preset(name).expect("preset"));
            let path = dir.join(format!("{name}.svg"));
            if regenerate {
                std::fs::write(&path, &drawn).expect("write");
                stale.push(format!("{} (regenerated)", path.display()));
            } else if std::fs::read_to_string(&path).ok().as_deref() != Some(drawn.as_str()) {
                stale.push(path.display().to_string());
            }
        }
        assert!(
            !regenerate,
            "REGENERATE is set: wrote {stale:?}; review and rerun without it"
        );
        assert!(stale.is_empty(), "the drawing differs from {stale:?}");
    }

    #[test]
    fn names_are_escaped() {
        let mut m = Machine::preset("one_span").expect("preset");
        m.rolls[0].name = "a<b&c".into();
        let svg = svg(&m);
        assert!(svg.contains(">a&lt;b&amp;c</text>") && !svg.contains("a<b"));
    }
}

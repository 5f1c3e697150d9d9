//! The real line's description (LINES.md §1, §2, §4, §5): roll centres and
//! wrap senses, dancers, load cells, and the rules between these keys.
//!
//! Every key is optional: a machine that gives none is the thesis's line,
//! computed exactly as before. The per-field ranges are the parameter rows
//! (`line_rows.rs`); what is written here is what a row cannot say: all
//! rolls or none, which keys a dancer needs, the stroke inside the stops,
//! the web path at every position the run can reach, and the given `L`
//! against the geometry's.

use super::{FieldError, Machine, Roll, RollKind};
use crate::geometry::{
    check_rolls_apart, tangent_span, DancerGuide, GeometryError, RollCircle, Sense, Vec2,
};
use crate::model::scalar::Scalar;
use crate::numbers::Short;
use serde::{Deserialize, Serialize};

/// `wrap` of LINES.md §1: the sense in which the web turns round a roll.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Wrap {
    Ccw,
    Cw,
}

impl Wrap {
    pub fn sense(self) -> Sense {
        match self {
            Wrap::Ccw => Sense::Ccw,
            Wrap::Cw => Sense::Cw,
        }
    }
}

/// `dancer` of LINES.md §2: how the dancer's centre moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DancerType {
    /// Along a straight guide at `angle`; `q` in m, moving mass `M`.
    Linear,
    /// On an arm about (`pivot_x`, `pivot_y`); `q` in rad, `J_arm`.
    Pendulum,
}

/// Some of a roll's optional keys, by name.
type Keys<'a> = &'a [(&'a str, Option<f64>)];

/// Relative agreement a given `[[span]] L` must have with the geometry.
/// The smallest `|(d_out - d_in).a|` a load cell's indicator divides by.
pub const LOAD_CELL_MIN_GAIN: f64 = 1e-9;

/// A load cell's measuring axis `a` from `load_cell_angle` (degrees).
pub fn load_cell_axis(angle_degrees: f64) -> Vec2<f64> {
    let (s, c) = crate::math::sin_cos(angle_degrees.to_radians());
    Vec2 { x: c, y: s }
}

/// `|(d_out - d_in).a|` of roll `k` from the spans' `directions` (a
/// winder's missing side is 0): what an indicator calibrated for equal
/// tensions divides the measured force by (LINES.md §4).
pub fn load_cell_gain(directions: &[Vec2<f64>], k: usize, axis: Vec2<f64>) -> f64 {
    let zero = Vec2::cst(0.0, 0.0);
    let d_in = k
        .checked_sub(1)
        .and_then(|i| directions.get(i))
        .copied()
        .unwrap_or(zero);
    let d_out = directions.get(k).copied().unwrap_or(zero);
    (d_out - d_in).dot(axis).abs()
}

pub const LENGTH_AGREEMENT: f64 = 1e-9;

/// What a span length absent from the TOML reads as until the geometry
/// gives it ([`Machine::resolve_lengths`]); TOML cannot write NaN by
/// accident (it spells `nan`), and without geometry validation refuses it.
pub(super) fn length_from_geometry() -> f64 {
    f64::NAN
}

impl Roll {
    pub fn is_dancer(&self) -> bool {
        self.kind == RollKind::Dancer
    }
    /// The roll gives any key of the geometry (`x`, `y`, `wrap`).
    pub fn has_geometry_keys(&self) -> bool {
        self.x.is_some() || self.y.is_some() || self.wrap.is_some()
    }
    pub fn has_load_cell(&self) -> bool {
        self.load_cell_angle.is_some()
    }
    /// Its dancer's kind, for a roll of kind "dancer" that names one.
    pub fn dancer_type(&self) -> Option<DancerType> {
        self.dancer.filter(|_| self.is_dancer())
    }
    /// The dancer's guide from its keys (`None` for any other roll, or when
    /// a key it needs is missing: validation says which).
    pub fn guide(&self) -> Option<DancerGuide> {
        let rest = Vec2::cst(self.x?, self.y?);
        match self.dancer_type()? {
            DancerType::Linear => DancerGuide::linear(rest, self.angle?).ok(),
            DancerType::Pendulum => {
                DancerGuide::pendulum(Vec2::cst(self.pivot_x?, self.pivot_y?), rest).ok()
            }
        }
    }
    /// The stops `(q_min, q_max)`.
    pub fn stops(&self) -> Option<(f64, f64)> {
        Some((self.q_min?, self.q_max?))
    }
    /// `q_init` (default 0).
    pub fn initial_position(&self) -> f64 {
        self.q_init.unwrap_or(0.0)
    }
    /// `m_g`: given, or `M` for a linear dancer, 0 for a pendulum.
    pub fn gravity_mass(&self) -> f64 {
        match (self.m_g, self.dancer_type()) {
            (Some(m), _) => m,
            (None, Some(DancerType::Linear)) => self.M.unwrap_or(0.0),
            _ => 0.0,
        }
    }
    /// `M_q`: `M` (linear) or `J_arm` (pendulum).
    pub fn dancer_inertia(&self) -> Option<f64> {
        match self.dancer_type()? {
            DancerType::Linear => self.M,
            DancerType::Pendulum => self.J_arm,
        }
    }
}

impl Machine {
    /// The machine describes its line's geometry (LINES.md §1).
    pub fn has_geometry(&self) -> bool {
        self.rolls.iter().any(Roll::has_geometry_keys)
    }

    /// The dancers' roll indices, in web order.
    pub fn dancers(&self) -> impl Iterator<Item = usize> + '_ {
        self.rolls
            .iter()
            .enumerate()
            .filter(|(_, r)| r.is_dancer())
            .map(|(k, _)| k)
    }

    /// The load cells' roll indices, in web order.
    pub fn load_cells(&self) -> impl Iterator<Item = usize> + '_ {
        self.rolls
            .iter()
            .enumerate()
            .filter(|(_, r)| r.has_load_cell())
            .map(|(k, _)| k)
    }

    /// `gravity` of `[parameters]` (default true).
    pub fn gravity_on(&self) -> bool {
        self.parameters.gravity.unwrap_or(true)
    }

    /// Roll `k`'s circle with radius `radius` and, for a dancer, at position
    /// `q`; `None` without geometry.
    pub fn circle<S: Scalar>(&self, k: usize, radius: S, q: S) -> Option<RollCircle<S>> {
        let r = self.rolls.get(k)?;
        let sense = r.wrap?.sense();
        let centre = match r.guide() {
            Some(g) => g.centre(q),
            None => Vec2::cst(r.x?, r.y?),
        };
        Some(RollCircle {
            centre,
            radius,
            sense,
        })
    }

    /// Every roll's circle at the start: winders at `R0`, dancers at `q_init`.
    pub fn initial_circles(&self) -> Option<Vec<RollCircle<f64>>> {
        (0..self.rolls.len())
            .map(|k| {
                let r = &self.rolls[k];
                self.circle(k, r.R0, r.initial_position())
            })
            .collect()
    }

    /// The span lengths the geometry gives at the start (`None` without
    /// geometry or when it has no web path).
    pub fn geometric_lengths(&self) -> Option<Vec<f64>> {
        let c = self.initial_circles()?;
        c.windows(2)
            .enumerate()
            .map(|(i, p)| tangent_span(&p[0], &p[1], i).ok().map(|s| s.length))
            .collect()
    }

    /// Fills every span length the TOML left out from the geometry at the
    /// start; a length given stays (validation compares it).
    pub fn resolve_lengths(&mut self) {
        if let Some(lengths) = self.geometric_lengths() {
            for (span, l) in self.spans.iter_mut().zip(lengths) {
                if span.L.is_nan() {
                    span.L = l;
                }
            }
        }
    }

    /// The rules of LINES.md §1, §2, §4 between fields, each error naming
    /// the roll, the key, the values and the reason.
    pub(super) fn validate_line(&self, err: &mut dyn FnMut(String, String)) {
        let geometry = self.has_geometry();
        for (k, r) in self.rolls.iter().enumerate() {
            let f = |key: &str| format!("{}.{}", r.name, key);
            if geometry {
                for (key, given) in [
                    ("x", r.x.is_some()),
                    ("y", r.y.is_some()),
                    ("wrap", r.wrap.is_some()),
                ] {
                    if !given {
                        err(
                            f(key),
                            "missing: geometry is given for all rolls or none (LINES.md §1), \
                             and another roll gives it"
                                .into(),
                        );
                    }
                }
            }
            let dancer_keys = [
                ("angle", r.angle),
                ("M", r.M),
                ("J_arm", r.J_arm),
                ("pivot_x", r.pivot_x),
                ("pivot_y", r.pivot_y),
                ("k_d", r.k_d),
                ("q_0", r.q_0),
                ("c_d", r.c_d),
                ("m_g", r.m_g),
                ("q_min", r.q_min),
                ("q_max", r.q_max),
                ("q_init", r.q_init),
            ];
            if !r.is_dancer() {
                if r.dancer.is_some() {
                    err(
                        f("dancer"),
                        format!("only a roll of kind = \"dancer\" has a dancer (this roll is kind = \"{}\")", r.kind.name()),
                    );
                }
                for (key, v) in dancer_keys {
                    if v.is_some() {
                        err(f(key), "a dancer's key, on a roll that is no dancer".into());
                    }
                }
            } else {
                self.validate_dancer(k, &mut *err);
            }
            if (r.has_load_cell() || r.tau_lc.is_some()) && !geometry {
                err(
                    f(if r.has_load_cell() {
                        "load_cell_angle"
                    } else {
                        "tau_lc"
                    }),
                    "a load cell needs the line's geometry (x, y, wrap on every roll): the \
                     web's force on the roll comes from the span directions"
                        .into(),
                );
            }
            if r.tau_lc.is_some() && !r.has_load_cell() {
                err(
                    f("tau_lc"),
                    "the lag of a load cell, on a roll without load_cell_angle".into(),
                );
            }
        }
        // With geometry too: its table has no `gravity` without dancers.
        if self.parameters.gravity.is_some() && self.dancers().next().is_none() {
            err(
                "gravity".into(),
                "only a machine with dancers uses gravity".into(),
            );
        }
        if !geometry {
            for (i, s) in self.spans.iter().enumerate() {
                if s.L.is_nan() {
                    err(
                        format!("{}.L", Machine::span_name(i)),
                        "required: the machine gives no geometry (x, y, wrap) to take it from"
                            .into(),
                    );
                }
            }
            if self.web.sigma_break.is_some() {
                err(
                    "web.sigma_break".into(),
                    "a web break needs the line's geometry (x, y, wrap on every roll): the \
                     thesis's line without it cannot break (LINES.md §5)"
                        .into(),
                );
            }
            return;
        }
        if !self.parameters.radius_coupling {
            err(
                "radius_coupling".into(),
                "false is not available with geometry: the web's contact points are where \
                 the geometry puts them, at the winders' current radii"
                    .into(),
            );
        }
        if let Some(sigma) = self.web.sigma_break {
            let limit = sigma * self.web.area();
            let start = self.parameters.T_init.max(self.parameters.T_unwind);
            if start >= limit {
                err(
                    "web.sigma_break".into(),
                    format!(
                        "{} Pa breaks the web at {} N, and the run starts at {} N",
                        Short(sigma),
                        Short(limit),
                        Short(start)
                    ),
                );
            }
        }
        if !self.parameters.r2r_coupled && self.dancers().next().is_some() {
            err(
                "r2r_coupled".into(),
                "false is not available with dancers: prescribed transport holds the \
                 tensions, and a dancer moves with them"
                    .into(),
            );
        }
        if self.rolls.iter().any(|r| r.wrap.is_none())
            || self.rolls.iter().any(|r| r.x.is_none() || r.y.is_none())
        {
            return;
        }
        if self.dancers().any(|k| self.rolls[k].guide().is_none()) {
            return;
        }
        self.validate_path(&mut *err);
    }

    fn validate_dancer(&self, k: usize, err: &mut dyn FnMut(String, String)) {
        let r = &self.rolls[k];
        let f = |key: &str| format!("{}.{}", r.name, key);
        if !self.has_geometry() {
            err(
                f("dancer"),
                "a dancer needs the line's geometry (x, y, wrap on every roll, LINES.md §2)".into(),
            );
        }
        let Some(kind) = r.dancer else {
            err(
                f("dancer"),
                "required for a roll of kind = \"dancer\": \"linear\" or \"pendulum\"".into(),
            );
            return;
        };
        let (needed, foreign): (Keys, Keys) = match kind {
            DancerType::Linear => (
                &[("angle", r.angle), ("M", r.M)],
                &[
                    ("J_arm", r.J_arm),
                    ("pivot_x", r.pivot_x),
                    ("pivot_y", r.pivot_y),
                ],
            ),
            DancerType::Pendulum => (
                &[
                    ("J_arm", r.J_arm),
                    ("pivot_x", r.pivot_x),
                    ("pivot_y", r.pivot_y),
                ],
                &[("angle", r.angle), ("M", r.M)],
            ),
        };
        let kind_name = match kind {
            DancerType::Linear => "linear",
            DancerType::Pendulum => "pendulum",
        };
        for (key, v) in needed {
            if v.is_none() {
                err(f(key), format!("required for a {kind_name} dancer"));
            }
        }
        for (key, v) in foreign {
            if v.is_some() {
                err(f(key), format!("not a key of a {kind_name} dancer"));
            }
        }
        if let (Some(px), Some(py), Some(x), Some(y)) = (r.pivot_x, r.pivot_y, r.x, r.y) {
            if px == x && py == y {
                err(
                    f("pivot_x"),
                    format!(
                        "the pivot ({}, {}) m is the roll's centre: an arm of length 0",
                        Short(px),
                        Short(py)
                    ),
                );
            }
        }
        match (r.q_min, r.q_max) {
            (None, _) | (_, None) => {
                for (key, v) in [("q_min", r.q_min), ("q_max", r.q_max)] {
                    if v.is_none() {
                        err(
                            f(key),
                            "required: a dancer's stroke has two end stops".into(),
                        );
                    }
                }
            }
            (Some(lo), Some(hi)) if lo.is_finite() && hi.is_finite() => {
                if lo >= hi {
                    err(
                        f("q_max"),
                        format!(
                            "must be greater than q_min = {} (got {})",
                            Short(lo),
                            Short(hi)
                        ),
                    );
                } else {
                    let q = r.initial_position();
                    if q.is_finite() && !(lo..=hi).contains(&q) {
                        err(
                            f("q_init"),
                            format!(
                                "must lie between the stops q_min = {} and q_max = {} (got {})",
                                Short(lo),
                                Short(hi),
                                Short(q)
                            ),
                        );
                    }
                    if kind == DancerType::Pendulum && (hi - lo) >= std::f64::consts::TAU {
                        err(
                            f("q_max"),
                            format!(
                                "a pendulum's stroke q_max - q_min = {} rad must be below one turn",
                                Short(hi - lo)
                            ),
                        );
                    }
                }
            }
            _ => {} // not finite: the rows refuse them
        }
    }

    /// The web path at the start and at every extreme the run can reach
    /// (each dancer at either stop, the winders full or at their cores),
    /// and the given span lengths against the geometry's.
    fn validate_path(&self, err: &mut dyn FnMut(String, String)) {
        let Some(start) = self.initial_circles() else {
            return;
        };
        let names: Vec<&str> = self.rolls.iter().map(|r| r.name.as_str()).collect();
        // `stop`: the dancer's stop that takes the path there, which is the
        // key to change, rather than the roll the geometry trips over.
        let mut report = |e: GeometryError, at: &str, stop: &Option<String>| {
            let (field, what) = match &e {
                GeometryError::NoTangent { downstream, .. } => {
                    (format!("{}.x", names[*downstream]), e.to_string())
                }
                GeometryError::Overlap { second, .. } => {
                    (format!("{}.x", names[*second]), e.to_string())
                }
                GeometryError::BadRoll { roll, .. } => {
                    (format!("{}.x", names[*roll]), e.to_string())
                }
                GeometryError::TooFewRolls { .. } => ("roll".into(), e.to_string()),
            };
            // The geometry names rolls by index; the message by name too.
            let what = rename_rolls(&what, &names);
            err(stop.clone().unwrap_or(field), format!("{what} ({at})"));
        };
        let mut cases: Vec<(String, Option<String>, Vec<RollCircle<f64>>)> =
            vec![("at the start".into(), None, start.clone())];
        for k in self.dancers() {
            let r = &self.rolls[k];
            if let Some((lo, hi)) = r.stops() {
                for (stop, q) in [("q_min", lo), ("q_max", hi)] {
                    let mut c = start.clone();
                    if let Some(circle) = self.circle(k, r.R0, q) {
                        c[k] = circle;
                        cases.push((
                            format!("with {} at {stop} = {}", r.name, Short(q)),
                            Some(format!("{}.{stop}", r.name)),
                            c,
                        ));
                    }
                }
            }
        }
        if let Some((full_unwinder, full_rewinder)) = self.end_of_run_radii() {
            let last = self.rolls.len() - 1;
            let mut c = start.clone();
            c[0].radius = full_unwinder;
            c[last].radius = full_rewinder;
            cases.push((
                "at the end of the run, the unwinder at its core".into(),
                None,
                c,
            ));
        }
        for (at, stop, circles) in &cases {
            if let Err(e) = check_rolls_apart(circles) {
                report(e, at, stop);
                return;
            }
            for (i, p) in circles.windows(2).enumerate() {
                if let Err(e) = tangent_span(&p[0], &p[1], i) {
                    report(e, at, stop);
                    return;
                }
            }
        }
        // LINES.md §4: the indicator divides by |(d_out - d_in).a| on the
        // path at the start (its calibration); an axis across the
        // resultant's direction measures nothing of the tension.
        let directions: Vec<_> = start
            .windows(2)
            .enumerate()
            .filter_map(|(i, p)| tangent_span(&p[0], &p[1], i).ok())
            .map(|s| s.direction)
            .collect();
        for (k, r) in self.rolls.iter().enumerate() {
            let Some(angle) = r.load_cell_angle else {
                continue;
            };
            let gain = load_cell_gain(&directions, k, load_cell_axis(angle));
            if gain < LOAD_CELL_MIN_GAIN {
                err(
                    format!("{}.load_cell_angle", r.name),
                    format!(
                        "{} degrees is across the web's force on the roll at the start: \
                         the cell would read {} of the tension (at least {} needed)",
                        Short(angle),
                        Short(gain),
                        Short(LOAD_CELL_MIN_GAIN)
                    ),
                );
            }
        }
        if let Some(lengths) = self.geometric_lengths() {
            for (i, (s, l)) in self.spans.iter().zip(lengths).enumerate() {
                if s.L.is_finite() && (s.L - l).abs() > LENGTH_AGREEMENT * l {
                    err(
                        format!("{}.L", Machine::span_name(i)),
                        format!(
                            "the geometry gives {} m from {} to {} at the start, and L = {} m \
                             is given: they must agree to {} relative (leave L out to take \
                             the geometry's)",
                            Short(l),
                            names[i],
                            names[i + 1],
                            Short(s.L),
                            LENGTH_AGREEMENT
                        ),
                    );
                }
            }
        }
    }

    /// The winders' radii when the unwinder reaches its core: the unwinder
    /// at `Rc`, the rewinder grown by the area the unwinder gave up
    /// (`R^2 = R0^2 + R0_u^2 - Rc_u^2`).
    fn end_of_run_radii(&self) -> Option<(f64, f64)> {
        let (u, w) = (self.rolls.first()?, self.rolls.last()?);
        let rc = u.Rc?;
        let grown = (w.R0 * w.R0 + u.R0 * u.R0 - rc * rc).sqrt();
        (rc.is_finite() && grown.is_finite() && rc > 0.0).then_some((rc, grown))
    }
}

/// Which rolls a geometry message names by index, by name: "(roll 1 is
/// idler, roll 2 is dancer)".
fn rename_rolls(text: &str, names: &[&str]) -> String {
    let named: Vec<String> = match text.split_whitespace().collect::<Vec<_>>()[..] {
        ["rolls", a, "and", b, ..] => [a, b]
            .iter()
            .filter_map(|s| s.parse::<usize>().ok())
            .collect::<Vec<_>>(),
        ["roll", a, ..] => a
            .trim_end_matches(':')
            .parse::<usize>()
            .ok()
            .into_iter()
            .collect(),
        _ => Vec::new(),
    }
    .into_iter()
    .filter_map(|k| names.get(k).map(|n| format!("roll {k} is {n}")))
    .collect();
    if named.is_empty() {
        text.to_string()
    } else {
        format!("{text} ({}, counting from 0)", named.join(", "))
    }
}

/// A validation error of the line, for `validate.rs`.
pub(super) fn field_error(field: String, reason: String) -> FieldError {
    FieldError::new(field, reason)
}

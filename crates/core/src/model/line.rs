//! The real line in the model (LINES.md §1, §2, §4, §5): the web path at
//! the current radii and dancer positions, the spans' moving ends, the
//! dancers' equations, the load cells and the web's breaks.
//!
//! [`LineData`] holds what the description fixes (guides, senses, the
//! reference line of each string, the dancers' and cells' parameters);
//! [`Modes`] the discrete state (dancers at a stop, spans broken) that the
//! events change; the per-evaluation quantities live in the model's
//! buffers ([`PathState`], [`DancerState`]). Everything is generic over
//! [`Scalar`], so the Jacobian is exact through the new terms. The
//! derivation is in docs/model.md, "Real lines: geometry and moving ends".

use super::scalar::Scalar;
use crate::geometry::dancer::{generalised_force, web_force, DancerDynamics};
use crate::geometry::rates::{span_rates, RollMotion};
use crate::geometry::{tangent, tangent_span, DancerGuide, RollCircle, Sense, Span, Vec2};
use crate::machine::{load_cell_axis, load_cell_gain, Machine};

/// One dancer's fixed data.
#[derive(Debug, Clone, PartialEq)]
pub struct DancerData {
    /// Its roll's index.
    pub roll: usize,
    pub guide: DancerGuide,
    pub dynamics: DancerDynamics,
    pub q_min: f64,
    pub q_max: f64,
    pub q_init: f64,
}

/// One load cell's fixed data.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCellData {
    pub roll: usize,
    /// The measuring axis `a` (unit).
    pub axis: Vec2<f64>,
    /// `tau_lc` (s); 0: no lag (no state).
    pub lag: f64,
    /// `|(d_out - d_in).a|` on the path at the start: the indicator's
    /// calibration for equal tensions, held as a real one is.
    pub gain: f64,
}

/// What the description of a line with geometry fixes.
#[derive(Debug, Clone, PartialEq)]
pub struct LineData {
    /// Each roll's fixed centre (a dancer's at `q = 0`) and sense.
    pub centres: Vec<Vec2<f64>>,
    pub senses: Vec<Sense>,
    /// Each roll's dancer, as an index into `dancers`.
    pub dancer_of: Vec<Option<usize>>,
    pub dancers: Vec<DancerData>,
    pub cells: Vec<LoadCellData>,
    /// Each span's reference line, the path at the start: the string's
    /// displacement `w` is measured along `normal` from it, and an end
    /// node moves by its tangent point's displacement along it.
    pub reference: Vec<Span<f64>>,
    /// `sigma_break*A` (N), if the web can break.
    pub breaking_tension: Option<f64>,
}

/// The discrete state of a line: each dancer's stop (-1 at `q_min`, 0
/// free, +1 at `q_max`), each span's break and each traction roll's slip. Kept in the FMU state; a
/// machine without dancers or breaks has empty or all-false vectors.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Modes {
    /// One per dancer, in web order.
    pub stops: Vec<i8>,
    /// One per span.
    pub broken: Vec<bool>,
    /// One per roll with traction (LINES.md §3), in web order: 0 sticking,
    /// +1 the roll faster than the web, -1 slower.
    pub slip: Vec<i8>,
    /// One per roll with a breakaway torque `C_static` (MODEL.md §2), in
    /// web order: +1 turning forward, -1 backward, 0 held at rest.
    pub brake: Vec<i8>,
}

impl Modes {
    pub fn new(dancers: usize, spans: usize, traction: usize) -> Modes {
        Modes {
            stops: vec![0; dancers],
            broken: vec![false; spans],
            slip: vec![0; traction],
            brake: Vec::new(),
        }
    }
}

impl LineData {
    /// The line of a validated machine with geometry; `None` without it.
    pub fn of(machine: &Machine) -> Option<LineData> {
        if !machine.has_geometry() {
            return None;
        }
        let mut centres = Vec::new();
        let mut senses = Vec::new();
        let mut dancer_of = Vec::new();
        let mut dancers = Vec::new();
        let gravity = machine.gravity_on();
        for (k, r) in machine.rolls.iter().enumerate() {
            centres.push(Vec2::cst(r.x?, r.y?));
            senses.push(r.wrap?.sense());
            if r.is_dancer() {
                let (q_min, q_max) = r.stops()?;
                dancer_of.push(Some(dancers.len()));
                dancers.push(DancerData {
                    roll: k,
                    guide: r.guide()?,
                    dynamics: DancerDynamics {
                        inertia: r.dancer_inertia()?,
                        stiffness: r.k_d.unwrap_or(0.0),
                        free_position: r.q_0.unwrap_or(0.0),
                        damping: r.c_d.unwrap_or(0.0),
                        gravity_mass: if gravity { r.gravity_mass() } else { 0.0 },
                    },
                    q_min,
                    q_max,
                    q_init: r.initial_position(),
                });
            } else {
                dancer_of.push(None);
            }
        }
        let circles = machine.initial_circles()?;
        let reference = circles
            .windows(2)
            .enumerate()
            .map(|(i, p)| tangent_span(&p[0], &p[1], i).ok())
            .collect::<Option<Vec<_>>>()?;
        let directions: Vec<_> = reference.iter().map(|s| s.direction).collect();
        let cells = machine
            .rolls
            .iter()
            .enumerate()
            .filter_map(|(k, r)| {
                let axis = load_cell_axis(r.load_cell_angle?);
                Some(LoadCellData {
                    roll: k,
                    axis,
                    lag: r.tau_lc.unwrap_or(0.0),
                    gain: load_cell_gain(&directions, k, axis),
                })
            })
            .collect();
        Some(LineData {
            centres,
            senses,
            dancer_of,
            dancers,
            cells,
            reference,
            breaking_tension: machine.web.sigma_break.map(|s| s * machine.web.area()),
        })
    }

    /// The web's force on roll `k` in the start state: tension `t` in
    /// both adjacent spans (one for a winder), along the reference path.
    pub fn start_force(&self, k: usize, t: f64) -> Vec2<f64> {
        let zero = Vec2::cst(0.0, 0.0);
        let (t_in, d_in) = match k.checked_sub(1).and_then(|i| self.reference.get(i)) {
            Some(s) => (t, s.direction),
            None => (0.0, zero),
        };
        let (t_out, d_out) = match self.reference.get(k) {
            Some(s) => (t, s.direction),
            None => (0.0, zero),
        };
        web_force(t_in, d_in, t_out, d_out)
    }

    /// Roll `k`'s circle of radius `radius`, a dancer at `q`.
    #[inline]
    pub fn circle<T: Scalar>(&self, k: usize, radius: T, q: T) -> RollCircle<T> {
        let centre = match self.dancer_of[k] {
            Some(d) => self.dancers[d].guide.centre(q),
            None => Vec2::cst(self.centres[k].x, self.centres[k].y),
        };
        RollCircle {
            centre,
            radius,
            sense: self.senses[k],
        }
    }
}

/// One span's path at one instant.
#[derive(Debug, Clone, Copy)]
pub struct PathState<T> {
    pub span: Span<T>,
    /// `dL/dt` and `dphi/dt`.
    pub length_rate: T,
    pub angle_rate: T,
    /// `d2phi/dt2` (for the rate of the web's speed relative to the ends).
    pub angle_accel: T,
    /// The web's speed relative to the upstream and downstream tangent
    /// points, `V' = R*Omega - s*R*phi'` (LINES.md §1).
    pub v_up: T,
    pub v_down: T,
}

impl<T: Scalar> PathState<T> {
    pub fn zero() -> Self {
        let z = T::cst(0.0);
        let v = Vec2::new(z, z);
        PathState {
            span: Span {
                length: T::cst(1.0),
                direction: v,
                normal: v,
                start: v,
                end: v,
                delta: z,
                inverse_length: T::cst(1.0),
            },
            length_rate: z,
            angle_rate: z,
            angle_accel: z,
            v_up: z,
            v_down: z,
        }
    }

    /// The span's strain rate `(V'_down - V'_up + dL/dt)/L` times `L`: what
    /// the Kelvin-Voigt term multiplies by `D/L`.
    pub fn stretching_speed(&self) -> T {
        self.v_down - self.v_up + self.length_rate
    }
}

/// One dancer's quantities at one instant.
#[derive(Debug, Clone, Copy)]
pub struct DancerState<T> {
    pub q: T,
    pub q_rate: T,
    /// `dc/dq` and `d2c/dq2` at `q`.
    pub centre_rate: Vec2<T>,
    pub centre_curvature: Vec2<T>,
    /// The web's force on the roll and its component along `dc/dq`.
    pub web_force: Vec2<T>,
    pub generalised_web_force: T,
    /// `q''` (0 at a stop).
    pub q_accel: T,
    /// The net generalised force off the stop (the stop's reaction is its
    /// negative while the dancer is held).
    pub net_force: T,
}

impl<T: Scalar> DancerState<T> {
    pub fn zero() -> Self {
        let z = T::cst(0.0);
        DancerState {
            q: z,
            q_rate: z,
            centre_rate: Vec2::new(z, z),
            centre_curvature: Vec2::new(z, z),
            web_force: Vec2::new(z, z),
            generalised_web_force: z,
            q_accel: z,
            net_force: z,
        }
    }
}

/// The paths of every span from the rolls' radii and radius rates and the
/// dancers' positions and speeds (already in `dancers`). A span whose
/// rolls admit no tangent (validation excludes every position the run can
/// reach: this is a guard, not a mode) keeps its reference path.
pub fn paths<T: Scalar>(
    line: &LineData,
    radii: impl Fn(usize) -> (T, T),
    dancers: &[DancerState<T>],
    out: &mut [PathState<T>],
) {
    let motion = |k: usize| -> (RollCircle<T>, RollMotion<T>) {
        let (r, dr) = radii(k);
        match line.dancer_of[k] {
            Some(d) => {
                let st = &dancers[d];
                (
                    line.circle(k, r, st.q),
                    RollMotion {
                        velocity: st.centre_rate.scale(st.q_rate),
                        radius_rate: dr,
                    },
                )
            }
            None => (
                line.circle(k, r, T::cst(0.0)),
                RollMotion {
                    velocity: Vec2::cst(0.0, 0.0),
                    radius_rate: dr,
                },
            ),
        }
    };
    // Each roll's circle and motion once, shared by its two spans.
    let mut upstream = motion(0);
    for (i, st) in out.iter_mut().enumerate() {
        let downstream = motion(i + 1);
        let ((a, ma), (b, mb)) = (upstream, downstream);
        upstream = downstream;
        let span = match tangent(&a, &b) {
            Some(s) => s,
            None => {
                let r = &line.reference[i];
                Span {
                    length: T::cst(r.length),
                    direction: Vec2::cst(r.direction.x, r.direction.y),
                    normal: Vec2::cst(r.normal.x, r.normal.y),
                    start: Vec2::cst(r.start.x, r.start.y),
                    end: Vec2::cst(r.end.x, r.end.y),
                    delta: T::cst(r.delta),
                    inverse_length: T::cst(r.inverse_length),
                }
            }
        };
        let rates = span_rates(&span, &a, &b, &ma, &mb);
        st.span = span;
        st.length_rate = rates.length_rate;
        st.angle_rate = rates.angle_rate;
    }
}

/// `d2phi/dt2` of span `i` from its rolls' centre accelerations and radius
/// accelerations: differentiating `phi' = (n.D' - Delta')/l` with
/// `n' = -phi'*d` gives `phi'' = (n.D'' - phi'*d.D' - Delta'' - phi'*l')/l`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn angle_acceleration<T: Scalar>(
    path: &PathState<T>,
    centres_rate: Vec2<T>,
    centres_accel: Vec2<T>,
    delta_accel: T,
) -> T {
    let s = &path.span;
    let w = path.angle_rate;
    (s.normal.dot(centres_accel)
        - w * s.direction.dot(centres_rate)
        - delta_accel
        - w * path.length_rate)
        * s.inverse_length
}

/// The centre velocity and acceleration of roll `k` (0 for fixed rolls).
#[inline]
pub fn centre_motion<T: Scalar>(
    line: &LineData,
    dancers: &[DancerState<T>],
    k: usize,
) -> (Vec2<T>, Vec2<T>) {
    match line.dancer_of[k] {
        Some(d) => {
            let st = &dancers[d];
            (
                st.centre_rate.scale(st.q_rate),
                st.centre_rate.scale(st.q_accel) + st.centre_curvature.scale(st.q_rate * st.q_rate),
            )
        }
        None => (Vec2::cst(0.0, 0.0), Vec2::cst(0.0, 0.0)),
    }
}

/// The web's force on roll `k`, `T_out*d_out - T_in*d_in`, from the
/// transmitted tensions either side (a winder has one side: its other
/// tension and direction are 0).
pub fn roll_force<T: Scalar>(paths: &[PathState<T>], t_in: T, t_out: T, k: usize) -> Vec2<T> {
    let (d_in, d_out) = roll_directions(paths, k);
    web_force(t_in, d_in, t_out, d_out)
}

/// The directions either side of roll `k` (0 for a winder's missing side).
pub fn roll_directions<T: Scalar>(paths: &[PathState<T>], k: usize) -> (Vec2<T>, Vec2<T>) {
    let zero = Vec2::new(T::cst(0.0), T::cst(0.0));
    let d_in = k.checked_sub(1).map_or(zero, |i| paths[i].span.direction);
    let d_out = paths.get(k).map_or(zero, |p| p.span.direction);
    (d_in, d_out)
}

/// The dancer's acceleration and net generalised force at its mode: held
/// at a stop (`q'' = 0`), else its equation (LINES.md §2).
pub fn dancer_acceleration<T: Scalar>(
    data: &DancerData,
    st: &mut DancerState<T>,
    input: T,
    stop: i8,
) {
    let d = &data.dynamics;
    let net = d.net_force(
        st.q,
        st.q_rate,
        st.generalised_web_force,
        input,
        st.centre_rate,
    );
    st.net_force = net;
    st.q_accel = if stop == 0 {
        net / d.inertia
    } else {
        T::cst(0.0)
    };
}

/// The input `Q_in` that holds a dancer at `q` with tension `t` in both
/// adjacent spans (the start value of `<name>.F`, `<name>.tau`).
pub fn holding_input(line: &LineData, data: &DancerData, t: f64) -> f64 {
    // The path at the start is the reference; its directions give the force.
    let f = line.start_force(data.roll, t);
    let cr = data.guide.centre_rate(data.q_init);
    // At rest (q' = 0) with no input, the net force is what the input
    // must cancel.
    -data
        .dynamics
        .net_force(data.q_init, 0.0, generalised_force(f, cr), 0.0, cr)
}

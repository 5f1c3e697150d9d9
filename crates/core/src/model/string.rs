//! MODEL.md §4: the axially moving string of one span on `n` equal
//! intervals, its boundary sources (radius change, eccentricity,
//! disturbance) and the boundary control that makes `w_n` (downstream) and
//! the control displacement `z_0` of `w_0` (upstream) states.
//! Generic over [`Scalar`] (states and their derivatives); the grid and the
//! gains are parameters, plain `f64`.

use super::scalar::Scalar;
use crate::math;
use std::f64::consts::PI;

/// Coefficients of one span's string equation at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StringCoefficients<T = f64> {
    /// Transport speed `v` and its rate.
    pub v: T,
    pub dv: T,
    /// Squared wave speed `c^2 = T/m`.
    pub c2: T,
    /// Air damping per mass `d/m` (1/s).
    pub damping: f64,
    /// The span's grid.
    pub grid: Grid,
}

/// The factors of one span's stencil at one instant:
/// `wdd_j = slope*(w_{j+1} - w_{j-1}) + mixed*(wdot_{j+1} - wdot_{j-1})
///          + curvature*(w_{j+1} - 2 w_j + w_{j-1}) - damping*wdot_j`
/// (the equation of [`accelerations`] with its constant factors gathered).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stencil<T = f64> {
    pub slope: T,
    pub mixed: T,
    pub curvature: T,
    pub damping: f64,
}

impl<T: Scalar> StringCoefficients<T> {
    /// The stencil's factors. The evaluation forms them for every span
    /// before any span's nodes, so that the spans' divisions overlap instead
    /// of each waiting in front of its own span's loop.
    pub fn stencil(&self) -> Stencil<T> {
        let inv2dx = self.grid.inv2dx;
        Stencil {
            slope: -(self.dv + self.v * self.damping) * inv2dx,
            mixed: self.v * -2.0 * inv2dx,
            curvature: -(self.v * self.v - self.c2) / self.grid.dx2,
            damping: self.damping,
        }
    }
}

impl<T: Scalar> Stencil<T> {
    /// The factors of [`StringCoefficients::stencil`] on a grid whose
    /// interval `dx = L(t)/n` moves with the span's length (LINES.md §1;
    /// `v`, `dv` are then the web's speed relative to the stretching grid
    /// and its rate, docs/model.md "Real lines"), given as `1/dx = n/L`.
    pub fn on_length(v: T, dv: T, c2: T, damping: f64, inv_dx: T) -> Stencil<T> {
        let inv2dx = inv_dx * 0.5;
        Stencil {
            slope: -(dv + v * damping) * inv2dx,
            mixed: v * -2.0 * inv2dx,
            curvature: -(v * v - c2) * (inv_dx * inv_dx),
            damping,
        }
    }
}

/// The grid of one span: the interval `dx = L/n` and the factors of the
/// stencil that depend on it alone, formed once per model rather than in
/// every evaluation (the same operations, so the same bits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Grid interval `L/n`.
    pub dx: f64,
    /// `1/(2dx)`, the central difference's factor.
    pub inv2dx: f64,
    /// `dx^2`, the second difference's divisor.
    pub dx2: f64,
}

impl Grid {
    /// The grid of a span of length `length` on `n` intervals.
    pub fn new(length: f64, n: usize) -> Grid {
        let dx = length / n as f64;
        Grid {
            dx,
            inv2dx: 0.5 / dx,
            dx2: dx * dx,
        }
    }
}

/// Displacement and rate of the two end nodes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EndNodes<T = f64> {
    pub w0: T,
    pub w0_rate: T,
    pub wn: T,
    pub wn_rate: T,
    /// Rate of the upstream control displacement `z_0` (0 without upstream
    /// control); already included in `w0_rate`.
    pub z0_rate: T,
}

/// Value and rate of a roll-borne boundary source: the tangent point of a
/// winder moves with its radius (`R - R(0)`, rate `dR/dt`, only with
/// `radius_coupling`), and an eccentric roll adds `e*sin(theta)`, rate
/// `e*cos(theta)*Omega`.
#[allow(clippy::too_many_arguments)]
pub fn roll_boundary<T: Scalar>(
    winder: bool,
    radius_coupling: bool,
    r: T,
    r0: f64,
    dr: T,
    e: f64,
    theta: T,
    omega: T,
) -> (T, T) {
    let (mut w, mut rate) = if winder && radius_coupling {
        (r - r0, dr)
    } else {
        (T::cst(0.0), T::cst(0.0))
    };
    if e != 0.0 {
        let (s, c) = Scalar::sin_cos(theta);
        w += s * e;
        rate += c * e * omega;
    }
    (w, rate)
}

/// Boundary control at the downstream end (seed 6.13, 6.23):
/// `dw_n/dt = -max(g_v*v + g_c*c, 0)*(w_n - w_{n-1})/dx`.
/// The gain `max(., 0)` has derivative 0 where the f64 branch takes 0.
pub fn boundary_control_rate<T, D>(g_v: f64, g_c: f64, v: T, c: T, wn: T, wn1: T, dx: D) -> T
where
    T: Scalar + std::ops::Div<D, Output = T>,
{
    -(v * g_v + c * g_c).max(0.0) * (wn - wn1) / dx
}

/// Boundary control at the upstream end (MODEL.md §4, "Boundary control
/// at the upstream end"): the control displacement `z_0` of `w_0` obeys
/// `dz_0/dt = max(g_c_up*c - g_v_up*v, 0)*(w_1 - w_0)/dx`, the mirror of
/// [`boundary_control_rate`] (`c -> -c`, forward difference: upwind for the
/// wave leaving through `x = 0` at speed `c - v`). `g_v_up = g_c_up = 1` is
/// the characteristic condition `w_t = (c - v)*w_x`.
pub fn upstream_control_rate<T, D>(g_v_up: f64, g_c_up: f64, v: T, c: T, w0: T, w1: T, dx: D) -> T
where
    T: Scalar + std::ops::Div<D, Output = T>,
{
    (c * g_c_up - v * g_v_up).max(0.0) * (w1 - w0) / dx
}

/// Accelerations `wdd_j`, `j = 1..n-1`, by central differences (MODEL.md §4):
///
/// `wdd_j = -2v*(wdot_{j+1} - wdot_{j-1})/(2dx) - (v^2 - c^2)*(w_{j+1} - 2w_j + w_{j-1})/dx^2
///          - dv/dt*wx_j - (d/m)*(wdot_j + v*wx_j)`, `wx_j = (w_{j+1} - w_{j-1})/(2dx)`.
///
/// `stencil` holds the factors ([`StringCoefficients::stencil`]), `w`,
/// `wdot` are the interior states (length n-1), `ends` the end nodes;
/// `wdd` receives the accelerations and `dw` the displacements' rates, which
/// are the velocities `wdot` themselves: written in the same pass, so that
/// each velocity is read once. Allocation-free.
pub fn accelerations<T: Scalar>(
    stencil: &Stencil<T>,
    w: &[T],
    wdot: &[T],
    ends: &EndNodes<T>,
    dw: &mut [T],
    wdd: &mut [T],
) {
    let m = w.len();
    let Stencil {
        slope,
        mixed,
        curvature,
        damping,
    } = *stencil;
    let node = |wl: T, wc: T, wr: T, dl: T, dc: T, dr: T| -> T {
        slope * (wr - wl) + mixed * (dr - dl) + curvature * (wr - wc * 2.0 + wl) - dc * damping
    };
    if m == 1 {
        wdd[0] = node(ends.w0, w[0], ends.wn, ends.w0_rate, wdot[0], ends.wn_rate);
        dw[0] = wdot[0];
        return;
    }
    wdd[0] = node(ends.w0, w[0], w[1], ends.w0_rate, wdot[0], wdot[1]);
    dw[0] = wdot[0];
    dw[m - 1] = wdot[m - 1];
    // Three-node windows of equal-length slices: no bounds checks, so the
    // interior loop (the hottest in the model) vectorises.
    let (wdot, inner, rates) = (&wdot[..m], &mut wdd[1..m - 1], &mut dw[1..m - 1]);
    let windows = w.windows(3).zip(wdot.windows(3));
    for ((out, rate), (wl, dl)) in inner.iter_mut().zip(rates).zip(windows) {
        *out = node(wl[0], wl[1], wl[2], dl[0], dl[1], dl[2]);
        *rate = dl[1];
    }
    wdd[m - 1] = node(
        w[m - 2],
        w[m - 1],
        ends.wn,
        wdot[m - 2],
        wdot[m - 1],
        ends.wn_rate,
    );
}

/// Initial displacement `a0*sin(a0_mode*pi*x/L)` at `x/L = s` (generalised seed 3.59).
pub fn initial_displacement(a0: f64, mode: i64, s: f64) -> f64 {
    a0 * math::sin(mode as f64 * PI * s)
}

/// Initial velocity `b0*exp(x/L)*sin(pi*x/L)` at `x/L = s` (generalised seed 3.60).
pub fn initial_velocity(b0: f64, s: f64) -> f64 {
    b0 * math::exp(s) * math::sin(PI * s)
}

/// Displacement at `x/L = s` in [0, 1], linear between the nodes
/// `w_0, w_1..w_{n-1}, w_n` (interior states `w`, end nodes `w0`, `wn`).
pub fn interpolate<T: Scalar>(w: &[T], w0: T, wn: T, s: f64) -> T {
    let n = w.len() + 1;
    let at = |j: usize| -> T {
        if j == 0 {
            w0
        } else if j >= n {
            wn
        } else {
            w[j - 1]
        }
    };
    let pos = (s.clamp(0.0, 1.0)) * n as f64;
    let j = (pos.floor() as usize).min(n - 1);
    let frac = pos - j as f64;
    at(j) + (at(j + 1) - at(j)) * frac
}

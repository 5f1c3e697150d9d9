//! MODEL.md §4: the axially moving string of one span on `n` equal
//! intervals, its boundary sources (radius change, eccentricity,
//! disturbance) and the boundary control that makes `w_n` a state.

use std::f64::consts::PI;

/// Coefficients of one span's string equation at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StringCoefficients {
    /// Transport speed `v` and its rate.
    pub v: f64,
    pub dv: f64,
    /// Squared wave speed `c^2 = T/m`.
    pub c2: f64,
    /// Air damping per mass `d/m` (1/s).
    pub damping: f64,
    /// Grid interval `L/n`.
    pub dx: f64,
}

/// Displacement and rate of the two end nodes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EndNodes {
    pub w0: f64,
    pub w0_rate: f64,
    pub wn: f64,
    pub wn_rate: f64,
}

/// Value and rate of a roll-borne boundary source: the tangent point of a
/// winder moves with its radius (`R - R(0)`, rate `dR/dt`, only with
/// `radius_coupling`), and an eccentric roll adds `e*sin(theta)`, rate
/// `e*cos(theta)*Omega`.
#[allow(clippy::too_many_arguments)]
pub fn roll_boundary(
    winder: bool,
    radius_coupling: bool,
    r: f64,
    r0: f64,
    dr: f64,
    e: f64,
    theta: f64,
    omega: f64,
) -> (f64, f64) {
    let (mut w, mut rate) = if winder && radius_coupling {
        (r - r0, dr)
    } else {
        (0.0, 0.0)
    };
    if e != 0.0 {
        let (s, c) = theta.sin_cos();
        w += e * s;
        rate += e * c * omega;
    }
    (w, rate)
}

/// Boundary control at the downstream end (seed 6.13, 6.23):
/// `dw_n/dt = -max(g_v*v + g_c*c, 0)*(w_n - w_{n-1})/dx`.
pub fn boundary_control_rate(
    g_v: f64,
    g_c: f64,
    v: f64,
    c: f64,
    wn: f64,
    wn1: f64,
    dx: f64,
) -> f64 {
    -(g_v * v + g_c * c).max(0.0) * (wn - wn1) / dx
}

/// Accelerations `wdd_j`, `j = 1..n-1`, by central differences (MODEL.md §4):
///
/// `wdd_j = -2v*(wdot_{j+1} - wdot_{j-1})/(2dx) - (v^2 - c^2)*(w_{j+1} - 2w_j + w_{j-1})/dx^2
///          - dv/dt*wx_j - (d/m)*(wdot_j + v*wx_j)`, `wx_j = (w_{j+1} - w_{j-1})/(2dx)`.
///
/// `w`, `wdot` are the interior states (length n-1), `ends` the end nodes;
/// `wdd` receives the accelerations. Allocation-free.
pub fn accelerations(
    k: &StringCoefficients,
    w: &[f64],
    wdot: &[f64],
    ends: &EndNodes,
    wdd: &mut [f64],
) {
    let m = w.len();
    // The equation of the doc comment with its constant factors gathered
    // once per span: wdd = slope*(w_{j+1} - w_{j-1}) + mixed*(wdot_{j+1} - wdot_{j-1})
    //                      + curvature*(w_{j+1} - 2 w_j + w_{j-1}) - damping*wdot_j.
    let inv2dx = 0.5 / k.dx;
    let slope = -(k.dv + k.damping * k.v) * inv2dx;
    let mixed = -2.0 * k.v * inv2dx;
    let curvature = -(k.v * k.v - k.c2) / (k.dx * k.dx);
    let damping = k.damping;
    let node = |wl: f64, wc: f64, wr: f64, dl: f64, dc: f64, dr: f64| -> f64 {
        slope * (wr - wl) + mixed * (dr - dl) + curvature * (wr - 2.0 * wc + wl) - damping * dc
    };
    if m == 1 {
        wdd[0] = node(ends.w0, w[0], ends.wn, ends.w0_rate, wdot[0], ends.wn_rate);
        return;
    }
    wdd[0] = node(ends.w0, w[0], w[1], ends.w0_rate, wdot[0], wdot[1]);
    // Three-node windows of equal-length slices: no bounds checks, so the
    // interior loop (the hottest in the model) vectorises.
    let (wdot, inner) = (&wdot[..m], &mut wdd[1..m - 1]);
    for ((out, wl), dl) in inner.iter_mut().zip(w.windows(3)).zip(wdot.windows(3)) {
        *out = node(wl[0], wl[1], wl[2], dl[0], dl[1], dl[2]);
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
    a0 * (mode as f64 * PI * s).sin()
}

/// Initial velocity `b0*exp(x/L)*sin(pi*x/L)` at `x/L = s` (generalised seed 3.60).
pub fn initial_velocity(b0: f64, s: f64) -> f64 {
    b0 * s.exp() * (PI * s).sin()
}

/// Displacement at `x/L = s` in [0, 1], linear between the nodes
/// `w_0, w_1..w_{n-1}, w_n` (interior states `w`, end nodes `w0`, `wn`).
pub fn interpolate(w: &[f64], w0: f64, wn: f64, s: f64) -> f64 {
    let n = w.len() + 1;
    let at = |j: usize| -> f64 {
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
    at(j) + frac * (at(j + 1) - at(j))
}

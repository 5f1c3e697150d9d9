//! MODEL.md §4 (energy, first natural frequency, dimensionless speed) and
//! §10 (the discrete Hamiltonian the fixed-end grid conserves). The output
//! functions are generic over [`Scalar`] for their exact derivatives.

use super::scalar::Scalar;

/// Smallest wave speed used in `v*` (m/s).
pub const MIN_WAVE_SPEED: f64 = 1e-9;

/// `v* = |v|/max(c, 1e-9 m/s)`.
pub fn v_star<T: Scalar>(v: T, c: T) -> T {
    v.abs() / c.max(MIN_WAVE_SPEED)
}

/// First natural frequency (Wickert and Mote, fixed ends):
/// `f1 = c/(2L)*(1 - v*^2)` Hz, 0 when slack or supercritical.
pub fn first_frequency<
    T: Scalar + std::ops::Div<L, Output = T>,
    L: Copy + std::ops::Mul<f64, Output = L>,
>(
    v: T,
    c: T,
    length: L,
    tension: T,
) -> T {
    let vs = v_star(v, c);
    if tension.re() <= 0.0 || vs.re() >= 1.0 {
        T::cst(0.0)
    } else {
        c / (length * 2.0) * (T::cst(1.0) - vs * vs)
    }
}

/// Node `j` (0..=n) of a span with interior values `a` and ends `a0`, `an`.
fn node<T: Scalar>(a: &[T], a0: T, an: T, j: usize) -> T {
    if j == 0 {
        a0
    } else if j > a.len() {
        an
    } else {
        a[j - 1]
    }
}

/// Seed 6.4, cell by cell:
/// `E = sum_cells [0.5*m*(w_t + v*w_x)^2 + 0.5*T*w_x^2]*dx`,
/// `w_x = (w_{j+1} - w_j)/dx`, `w_t = (wdot_{j+1} + wdot_j)/2`; the end
/// nodes' rates are the boundary rates.
#[allow(clippy::too_many_arguments)]
pub fn span_energy<T, L>(
    m: f64,
    tension: T,
    v: T,
    dx: L,
    w: &[T],
    wdot: &[T],
    ends: &super::string::EndNodes<T>,
) -> T
where
    T: Scalar + std::ops::Div<L, Output = T> + std::ops::Mul<L, Output = T>,
    L: Copy,
{
    let n = w.len() + 1;
    let mut kinetic = T::cst(0.0);
    let mut strain = T::cst(0.0);
    for j in 0..n {
        let wx = (node(w, ends.w0, ends.wn, j + 1) - node(w, ends.w0, ends.wn, j)) / dx;
        let wt = (node(wdot, ends.w0_rate, ends.wn_rate, j + 1)
            + node(wdot, ends.w0_rate, ends.wn_rate, j))
            * 0.5;
        let u = wt + v * wx;
        kinetic += u * u;
        strain += wx * wx;
    }
    (kinetic * m + tension * strain) * 0.5 * dx
}

/// MODEL.md §10, fixed ends (`w_0 = w_n = 0`), constant `v` and `T`:
/// `H = 0.5*m*(sum_{j=1..n-1} wdot_j^2*dx + (c^2 - v^2)*sum_cells ((w_{j+1} - w_j)/dx)^2*dx)`.
pub fn hamiltonian(m: f64, c2: f64, v: f64, dx: f64, w: &[f64], wdot: &[f64]) -> f64 {
    let n = w.len() + 1;
    let kinetic: f64 = wdot.iter().map(|x| x * x).sum();
    let mut strain = 0.0;
    for j in 0..n {
        let wx = (node(w, 0.0, 0.0, j + 1) - node(w, 0.0, 0.0, j)) / dx;
        strain += wx * wx;
    }
    0.5 * m * (kinetic + (c2 - v * v) * strain) * dx
}

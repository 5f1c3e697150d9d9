//! The Wickert-Mote modal solution of the axially moving string with fixed
//! ends (MODEL.md §10), the reference the grid solution converges to.
//!
//! Dimensionless (x by L, t by L/c, w by L, speed v by c):
//!
//! ```text
//! w(x,t)  = sum_k 2*Re[ c_k * phi_k(x) * exp(i*omega_k*t) ]
//! phi_k   = exp(i*k*pi*v*x) * sin(k*pi*x),   omega_k = k*pi*(1 - v^2)
//! c_k     = ( Int conj(i*omega_k*phi_k)*b dx + (1-v^2)*Int conj(phi_k')*a' dx )
//!           / (k^2*pi^2*(1 - v^2))
//! ```
//!
//! for initial displacement `a(x)` and velocity `b(x)`. The denominator is the
//! energy norm of the mode `[phi_k; i*omega_k*phi_k]`, in which the string's
//! operator is skew-adjoint; the conjugate modes `-omega_k` carry `conj(c_k)`.
//!
//! The displacement integral is taken by parts so that only `a`, not `a'`,
//! is needed: `Int conj(phi')*a' = [conj(phi')*a]_0^1 - Int conj(phi'')*a`.
//!
//! Quadrature: composite Gauss-Legendre, 16 points on each of `2K + 16`
//! panels (K modes). The integrands `a*phi_k''`, `b*phi_k` are analytic for
//! the smooth initial shapes of MODEL.md §4 and oscillate at wavenumbers up
//! to `K*pi*(1+|v|) < 2*K*pi`, i.e. less than half a turn of phase per
//! panel; a 16-point rule is exact to degree 31, and its error on such a
//! panel is far below round-off (measured: 1.1e-15 absolute on
//! `Int_0^1 exp(x) sin(150*pi*x)`, 216 panels). Initial shapes with kinks or sharper features
//! than mode `K` need more panels: [`WickertMote::with_panels`].
//!
//! Truncation: for the seed's initial velocity (`b` vanishes at the ends,
//! `b'` does not) `c_k` falls like `k^-3`. With `K = 150` this reproduces the
//! independent implementation's golden `wickert_mote.*` columns (g3) to
//! round-off; `K = 50` differs from it by 7e-5 of the peak.

use super::modal::SpanParameters;
use super::quadrature::Quadrature;
use nalgebra::Complex;
use std::f64::consts::PI;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum WickertMoteError {
    InvalidParameter { field: &'static str, reason: String },
}

impl fmt::Display for WickertMoteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WickertMoteError::InvalidParameter { field, reason } => write!(f, "{field}: {reason}"),
        }
    }
}

impl std::error::Error for WickertMoteError {}

fn invalid<T>(field: &'static str, reason: &str) -> Result<T, WickertMoteError> {
    Err(WickertMoteError::InvalidParameter {
        field,
        reason: reason.to_string(),
    })
}

/// The dimensionless modal solution, modes `k = 1..K`.
#[derive(Debug, Clone, PartialEq)]
pub struct WickertMote {
    v: f64,
    /// `omega_k`, index `k - 1`.
    omega: Vec<f64>,
    /// `c_k`, index `k - 1`.
    coefficients: Vec<Complex<f64>>,
}

impl WickertMote {
    /// Modes `1..=modes` for dimensionless speed `v` (`|v| < 1`, subcritical)
    /// and dimensionless initial displacement `a(x)` and velocity `b(x)` on
    /// `0 <= x <= 1`.
    pub fn new(
        v: f64,
        modes: usize,
        a: impl Fn(f64) -> f64,
        b: impl Fn(f64) -> f64,
    ) -> Result<WickertMote, WickertMoteError> {
        Self::with_panels(v, modes, 2 * modes + 16, a, b)
    }

    /// As [`WickertMote::new`] with `panels` Gauss-Legendre panels of 16
    /// points for the `c_k` integrals.
    pub fn with_panels(
        v: f64,
        modes: usize,
        panels: usize,
        a: impl Fn(f64) -> f64,
        b: impl Fn(f64) -> f64,
    ) -> Result<WickertMote, WickertMoteError> {
        if !(v.is_finite() && v.abs() < 1.0) {
            return invalid(
                "v",
                "dimensionless speed must satisfy |v| < 1 (subcritical)",
            );
        }
        if modes == 0 {
            return invalid("modes", "at least one mode");
        }
        if panels == 0 {
            return invalid("panels", "at least one panel");
        }
        let q = Quadrature::composite(panels, 16);
        let a_at: Vec<f64> = q.nodes.iter().map(|&x| a(x)).collect();
        let b_at: Vec<f64> = q.nodes.iter().map(|&x| b(x)).collect();
        if a_at.iter().chain(&b_at).any(|z| !z.is_finite()) {
            return invalid("a, b", "initial shapes must be finite on [0, 1]");
        }
        let (a0, a1) = (a(0.0), a(1.0));
        let s = 1.0 - v * v;
        let mut omega = Vec::with_capacity(modes);
        let mut coefficients = Vec::with_capacity(modes);
        for k in 1..=modes {
            let kappa = k as f64 * PI;
            let beta = kappa * v;
            let om = kappa * s;
            // Int conj(phi)*b and Int conj(phi'')*a
            let mut int_b = Complex::new(0.0, 0.0);
            let mut int_a = Complex::new(0.0, 0.0);
            for ((&x, &w), (&ax, &bx)) in q.nodes.iter().zip(&q.weights).zip(a_at.iter().zip(&b_at))
            {
                let e = Complex::from_polar(1.0, -beta * x); // conj(exp(i*beta*x))
                let (sn, cs) = (kappa * x).sin_cos();
                int_b += e * (w * bx * sn);
                // conj(phi'') = conj(e^{i beta x}) * (-(beta^2+kappa^2) sin - 2i beta kappa cos)
                int_a +=
                    e * Complex::new(
                        -(beta * beta + kappa * kappa) * sn,
                        -2.0 * beta * kappa * cs,
                    ) * (w * ax);
            }
            // boundary term [conj(phi')*a]_0^1, phi'(0) = kappa,
            // phi'(1) = exp(i*beta)*kappa*cos(kappa)
            let boundary = Complex::from_polar(kappa * kappa.cos(), -beta) * a1
                - Complex::new(kappa * a0, 0.0);
            let int_da = boundary - int_a;
            let numerator = Complex::new(0.0, -om) * int_b + int_da * s;
            coefficients.push(numerator / (kappa * kappa * s));
            omega.push(om);
        }
        Ok(WickertMote {
            v,
            omega,
            coefficients,
        })
    }

    /// Number of modes `K`.
    pub fn modes(&self) -> usize {
        self.omega.len()
    }

    /// `omega_k`, `k = 1..=K` (None outside).
    pub fn omega(&self, k: usize) -> Option<f64> {
        self.omega.get(k.checked_sub(1)?).copied()
    }

    /// `c_k`, `k = 1..=K` (None outside).
    pub fn coefficient(&self, k: usize) -> Option<Complex<f64>> {
        self.coefficients.get(k.checked_sub(1)?).copied()
    }

    /// `sum_k 2*Re[c_k*phi_k(x)*(i*omega_k)^order*exp(i*omega_k*t)]`.
    fn series(&self, x: f64, t: f64, order: u32) -> f64 {
        let mut sum = 0.0;
        for (k, (&om, &ck)) in self.omega.iter().zip(&self.coefficients).enumerate() {
            let kappa = (k + 1) as f64 * PI;
            let phase = kappa * self.v * x + om * t;
            let term = ck * Complex::from_polar((kappa * x).sin(), phase);
            let term = match order {
                0 => term,
                _ => term * Complex::new(0.0, om),
            };
            sum += 2.0 * term.re;
        }
        sum
    }

    /// Dimensionless displacement `w(x, t)`.
    pub fn displacement(&self, x: f64, t: f64) -> f64 {
        self.series(x, t, 0)
    }

    /// Dimensionless transverse velocity `w_t(x, t)`.
    pub fn velocity(&self, x: f64, t: f64) -> f64 {
        self.series(x, t, 1)
    }
}

/// The modal solution in SI units for a span of length `L`, tension `T`,
/// mass per length `m`, transport speed `v`.
#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct DimensionalWickertMote {
    pub solution: WickertMote,
    pub L: f64,
    /// Wave speed `sqrt(T/m)` (m/s).
    pub c: f64,
}

impl DimensionalWickertMote {
    /// `a(x)` (m) and `b(x)` (m/s) for `0 <= x <= L` (m). Scaling:
    /// `w* = w/L`, `x* = x/L`, `t* = t*c/L`, so `a*(x*) = a(x*L)/L` and
    /// `b*(x*) = b(x*L)/c`.
    #[allow(non_snake_case)]
    pub fn new(
        v: f64,
        T: f64,
        m: f64,
        L: f64,
        modes: usize,
        a: impl Fn(f64) -> f64,
        b: impl Fn(f64) -> f64,
    ) -> Result<DimensionalWickertMote, WickertMoteError> {
        if !(T.is_finite() && T > 0.0) {
            return invalid("T", "must be positive and finite");
        }
        if !(m.is_finite() && m > 0.0) {
            return invalid("m", "must be positive and finite");
        }
        if !(L.is_finite() && L > 0.0) {
            return invalid("L", "must be positive and finite");
        }
        let c = (T / m).sqrt();
        let solution = WickertMote::new(v / c, modes, |x| a(x * L) / L, |x| b(x * L) / c)?;
        Ok(DimensionalWickertMote { solution, L, c })
    }

    /// As [`DimensionalWickertMote::new`] for a span of the model at one
    /// state ([`SpanParameters::of_span`]): its speed, tension, mass per
    /// length and length. The closed form is the undamped continuum, so a
    /// span with air damping is refused; the grid `n` plays no part.
    pub fn of_span(
        p: &SpanParameters,
        modes: usize,
        a: impl Fn(f64) -> f64,
        b: impl Fn(f64) -> f64,
    ) -> Result<DimensionalWickertMote, WickertMoteError> {
        if p.d != 0.0 {
            return invalid(
                "d",
                "the Wickert-Mote solution is undamped: needs web.d = 0",
            );
        }
        Self::new(p.v, p.T, p.m, p.L, modes, a, b)
    }

    /// Displacement (m) at `x` (m), time `t` (s).
    pub fn displacement(&self, x: f64, t: f64) -> f64 {
        self.L * self.solution.displacement(x / self.L, t * self.c / self.L)
    }

    /// Transverse velocity (m/s) at `x` (m), time `t` (s).
    pub fn velocity(&self, x: f64, t: f64) -> f64 {
        self.c * self.solution.velocity(x / self.L, t * self.c / self.L)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_the_initial_conditions() {
        // seed's initial velocity and a displacement in mode 2
        let a = |x: f64| 0.02 * (2.0 * PI * x).sin();
        let b = |x: f64| 0.01 * x.exp() * (PI * x).sin();
        for v in [0.0, 0.1, 0.5] {
            let wm = WickertMote::new(v, 200, a, b).unwrap();
            for x in [0.1, 0.25, 0.5, 0.75, 0.9] {
                let dw = (wm.displacement(x, 0.0) - a(x)).abs();
                let dv = (wm.velocity(x, 0.0) - b(x)).abs();
                assert!(dw < 1e-7, "v={v} x={x}: w error {dw:e}");
                assert!(dv < 1e-4 * 0.03, "v={v} x={x}: w_t error {dv:e}");
            }
        }
    }

    #[test]
    fn static_string_single_mode_is_a_standing_wave() {
        // v = 0, a = sin(pi x), b = 0: w = cos(pi t) sin(pi x) exactly
        let wm = WickertMote::new(0.0, 5, |x| (PI * x).sin(), |_| 0.0).unwrap();
        for (x, t) in [(0.3, 0.0), (0.5, 0.7), (0.8, 1.9)] {
            let exact = (PI * t).cos() * (PI * x).sin();
            assert!((wm.displacement(x, t) - exact).abs() < 1e-13);
        }
        assert!(wm.coefficient(2).unwrap().norm() < 1e-14);
        assert!((wm.omega(1).unwrap() - PI).abs() < 1e-15);
        assert!(wm.omega(0).is_none() && wm.coefficient(6).is_none());
    }

    #[test]
    fn rejects_supercritical_speed() {
        assert!(matches!(
            WickertMote::new(1.0, 10, |_| 0.0, |_| 0.0),
            Err(WickertMoteError::InvalidParameter { field: "v", .. })
        ));
    }
}

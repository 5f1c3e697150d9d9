//! Eigenfrequencies and mode shapes of one discretised span (MODEL.md §4,
//! §10): the string on `n` intervals with fixed ends, constant transport
//! speed `v` and tension `T`, as the first-order system
//!
//! ```text
//! d/dt [w; wdot] = [ 0                          , I                ] [w; wdot]
//!                  [ (c^2-v^2)*D2 - (d/m)*v*D1  , -2*v*D1 - (d/m)*I ]
//! ```
//!
//! on the `n-1` interior nodes, `D1`, `D2` the central differences of §4
//! with `w_0 = w_n = 0`. (Not the seed's appendix A4/A5: its extra `v*G`
//! stiffness term is erroneous.)
//!
//! Eigenvalues come from nalgebra's real Schur decomposition of the whole
//! first-order matrix, after Parlett-Reinsch balancing. This does not assume
//! the structure that makes the undamped eigenvalues purely imaginary
//! (gyroscopic: `D1` skew, `-D2` positive definite), so the tests can check it.
//! nalgebra 0.33 gives no eigenvectors of a general real matrix, so each mode
//! shape is found by inverse iteration on the quadratic pencil
//! `Q(lambda) = lambda^2*I + lambda*(2*v*D1 + (d/m)*I) - (c^2-v^2)*D2 + (d/m)*v*D1`
//! (same eigenvalues: `wdot = lambda*w`), with nalgebra's dense complex LU.
//! Everything is dense, O(n^3): fine to n of a few hundred (n = 200: about
//! a second for every mode shape), slow at the grid's limit of 5000.

use crate::model::{energy, Model};
use nalgebra::{Complex, DMatrix, DVector};
use std::fmt;

/// Parameters of one span for the modal analysis (SI units): the span of a
/// [`Model`] at one state frozen in time ([`SpanParameters::of_span`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)]
pub struct SpanParameters {
    /// Transport speed (m/s).
    pub v: f64,
    /// Tension (N).
    pub T: f64,
    /// Mass per unit length (kg/m).
    pub m: f64,
    /// Span length (m).
    pub L: f64,
    /// Grid intervals (`n - 1` interior nodes).
    pub n: usize,
    /// Air damping `web.d` (N.s/m2); 0 for the conservative string.
    pub d: f64,
}

impl SpanParameters {
    /// Span `i` of `model` at time `t` and state `y`, as the model sees it
    /// there: its transport speed and transmitted tension
    /// ([`Model::span_speed`], [`Model::span_tension`]), the web's mass per
    /// length and air damping, the span's length and the model's grid `n`.
    /// Validated like [`SpanParameters`] itself (a slack span has no modes).
    pub fn of_span(
        model: &Model,
        t: f64,
        y: &[f64],
        i: usize,
    ) -> Result<SpanParameters, ModalError> {
        let machine = model.machine();
        let Some(span) = machine.spans.get(i) else {
            return Err(ModalError::InvalidParameter {
                field: "span",
                reason: format!(
                    "span index {i} out of range: the machine has {} spans",
                    machine.spans.len()
                ),
            });
        };
        if y.len() != model.state_len() {
            return Err(ModalError::InvalidParameter {
                field: "y",
                reason: format!(
                    "state has {} values, the model {}",
                    y.len(),
                    model.state_len()
                ),
            });
        }
        let p = SpanParameters {
            v: model.span_speed(t, i, y),
            T: model.span_tension(t, i, y),
            m: machine.web.mass_per_length(),
            L: span.L,
            n: model.layout().n,
            d: machine.web.d,
        };
        p.validate()?;
        Ok(p)
    }

    /// Wave speed `c = sqrt(T/m)`.
    pub fn wave_speed(&self) -> f64 {
        (self.T / self.m).sqrt()
    }

    /// Dimensionless speed `v*`, the model's definition ([`energy::v_star`],
    /// the `v_star` output).
    pub fn v_star(&self) -> f64 {
        energy::v_star(self.v, self.wave_speed())
    }

    /// Wickert-Mote frequency of mode `k` of the continuum (rad/s):
    /// `2*pi*k*f1`, `f1 = c/(2L)*(1 - v*^2)` the model's first frequency
    /// ([`energy::first_frequency`], the `f1` output), so 0 at or beyond the
    /// critical speed.
    pub fn continuum_omega(&self, k: usize) -> f64 {
        let f1 = energy::first_frequency(self.v, self.wave_speed(), self.L, self.T);
        2.0 * std::f64::consts::PI * k as f64 * f1
    }

    fn validate(&self) -> Result<(), ModalError> {
        let bad = |field: &'static str, reason: &str| {
            Err(ModalError::InvalidParameter {
                field,
                reason: reason.to_string(),
            })
        };
        if !self.v.is_finite() {
            return bad("v", "must be finite");
        }
        if !(self.T.is_finite() && self.T > 0.0) {
            return bad(
                "T",
                "must be positive and finite (a slack span has no modes)",
            );
        }
        if !(self.m.is_finite() && self.m > 0.0) {
            return bad("m", "must be positive and finite");
        }
        if !(self.L.is_finite() && self.L > 0.0) {
            return bad("L", "must be positive and finite");
        }
        if self.n < 2 {
            return bad("n", "must be at least 2");
        }
        if !(self.d.is_finite() && self.d >= 0.0) {
            return bad("d", "must be non-negative and finite");
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    InvalidParameter {
        field: &'static str,
        reason: String,
    },
    /// The Schur iteration did not converge.
    NoConvergence,
    /// The modes do not span the state space (a repeated, defective
    /// eigenvalue), so no modal expansion exists.
    Defective,
    /// Inverse iteration could not factor `Q(mu)` for a mode shape.
    SingularShift {
        mode: usize,
    },
}

impl fmt::Display for ModalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModalError::InvalidParameter { field, reason } => write!(f, "{field}: {reason}"),
            ModalError::NoConvergence => write!(f, "Schur decomposition did not converge"),
            ModalError::SingularShift { mode } => {
                write!(f, "inverse iteration failed for mode {mode}")
            }
            ModalError::Defective => write!(f, "the modes do not span the state space"),
        }
    }
}

impl std::error::Error for ModalError {}

/// One mode of the discretised span.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Eigenvalue `lambda` of the first-order system (1/s); the motion is
    /// `Re[shape * exp(lambda*t)]`. Purely imaginary without air damping.
    pub eigenvalue: Complex<f64>,
    /// Circular frequency `Im(lambda)` (rad/s), non-negative.
    pub omega: f64,
    /// Frequency `omega/(2*pi)` (Hz).
    pub hz: f64,
    /// Displacement at the interior nodes `x_j = j*L/n`, `j = 1..n-1`,
    /// scaled so that its entry of largest modulus is exactly 1.
    pub shape: DVector<Complex<f64>>,
}

/// `D1` and `D2` of MODEL.md §4 on the interior nodes, fixed ends.
fn difference_matrices(n: usize, dx: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let k = n - 1;
    let mut d1 = DMatrix::zeros(k, k);
    let mut d2 = DMatrix::zeros(k, k);
    for j in 0..k {
        d2[(j, j)] = -2.0 / (dx * dx);
        if j + 1 < k {
            d1[(j, j + 1)] = 0.5 / dx;
            d1[(j + 1, j)] = -0.5 / dx;
            d2[(j, j + 1)] = 1.0 / (dx * dx);
            d2[(j + 1, j)] = 1.0 / (dx * dx);
        }
    }
    (d1, d2)
}

/// The first-order system matrix `A` (size `2(n-1)`), states `[w; wdot]`.
pub fn system_matrix(p: &SpanParameters) -> Result<DMatrix<f64>, ModalError> {
    p.validate()?;
    let k = p.n - 1;
    let dx = p.L / p.n as f64;
    let (d1, d2) = difference_matrices(p.n, dx);
    let c2 = p.T / p.m;
    let dm = p.d / p.m;
    let stiffness = d2 * (c2 - p.v * p.v) - &d1 * (dm * p.v);
    let gyro = d1 * (-2.0 * p.v) - DMatrix::identity(k, k) * dm;
    let mut a = DMatrix::zeros(2 * k, 2 * k);
    a.view_mut((0, k), (k, k)).fill_with_identity();
    a.view_mut((k, 0), (k, k)).copy_from(&stiffness);
    a.view_mut((k, k), (k, k)).copy_from(&gyro);
    Ok(a)
}

/// Every eigenvalue of the first-order system (`2(n-1)` of them), unsorted.
pub fn eigenvalues(p: &SpanParameters) -> Result<Vec<Complex<f64>>, ModalError> {
    let mut a = system_matrix(p)?;
    // Balancing evens out the scale between the displacement and velocity
    // blocks (they differ by the frequencies, up to 2c/dx), which keeps the
    // rounding of the Schur iteration small relative to the low modes.
    let _ = nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
    let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 100_000)
        .ok_or(ModalError::NoConvergence)?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// The modes of the span, one per conjugate pair (and each real eigenvalue
/// once), sorted by frequency ascending, then by growth rate; at most
/// `count` of them, with their shapes.
pub fn modes(p: &SpanParameters, count: usize) -> Result<Vec<Mode>, ModalError> {
    let mut lambdas: Vec<Complex<f64>> = eigenvalues(p)?
        .into_iter()
        // Schur gives conjugate pairs exactly conjugate and real eigenvalues
        // with an imaginary part of exactly 0: keep one of each pair.
        .filter(|l| l.im >= 0.0)
        .collect();
    lambdas.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    lambdas.truncate(count);

    let k = p.n - 1;
    let dx = p.L / p.n as f64;
    let (d1, d2) = difference_matrices(p.n, dx);
    let dm = p.d / p.m;
    let c1: DMatrix<Complex<f64>> = (d1.clone() * (2.0 * p.v)).map(Complex::from);
    let c0: DMatrix<Complex<f64>> =
        (d2 * (p.v * p.v - p.T / p.m) + d1 * (dm * p.v)).map(Complex::from);
    let scale = lambdas
        .iter()
        .map(|l| l.norm())
        .fold(1.0 / (p.L / p.wave_speed()), f64::max);

    lambdas
        .iter()
        .enumerate()
        .map(|(i, &lambda)| {
            let shape = shape_by_inverse_iteration(lambda, scale, &c1, &c0, dm, k)
                .ok_or(ModalError::SingularShift { mode: i + 1 })?;
            Ok(Mode {
                eigenvalue: lambda,
                omega: lambda.im,
                hz: lambda.im / (2.0 * std::f64::consts::PI),
                shape,
            })
        })
        .collect()
}

/// The exact solution of the discretised span (fixed ends, constant `v`,
/// `T`) from an initial state, as a sum over every mode of the first-order
/// system: `[w; wdot](t) = Re sum_j alpha_j * z_j * exp(lambda_j*t)`, with
/// `z_j = [shape; lambda_j*shape]` and the conjugate modes. It separates the
/// grid's discretisation error from the time integration's.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeResponse {
    lambdas: Vec<Complex<f64>>,
    vectors: Vec<DVector<Complex<f64>>>,
    alpha: DVector<Complex<f64>>,
}

impl FreeResponse {
    /// `w0`, `wdot0`: displacement and velocity at the `n-1` interior nodes.
    pub fn new(p: &SpanParameters, w0: &[f64], wdot0: &[f64]) -> Result<FreeResponse, ModalError> {
        p.validate()?;
        let k = p.n - 1;
        if w0.len() != k || wdot0.len() != k {
            return Err(ModalError::InvalidParameter {
                field: "w0, wdot0",
                reason: format!("need {k} interior values each"),
            });
        }
        let mut lambdas = Vec::with_capacity(2 * k);
        let mut vectors = Vec::with_capacity(2 * k);
        for mode in modes(p, usize::MAX)? {
            let lambda = mode.eigenvalue;
            let mut z = DVector::zeros(2 * k);
            z.rows_mut(0, k).copy_from(&mode.shape);
            z.rows_mut(k, k).copy_from(&(&mode.shape * lambda));
            if lambda.im > 0.0 {
                lambdas.push(lambda.conj());
                vectors.push(z.map(|c| c.conj()));
            }
            lambdas.push(lambda);
            vectors.push(z);
        }
        if vectors.len() != 2 * k {
            return Err(ModalError::Defective);
        }
        let basis = DMatrix::from_columns(&vectors);
        let y0 = DVector::from_iterator(2 * k, w0.iter().chain(wdot0).map(|&x| Complex::from(x)));
        let alpha = basis.lu().solve(&y0).ok_or(ModalError::Defective)?;
        Ok(FreeResponse {
            lambdas,
            vectors,
            alpha,
        })
    }

    /// `[w_1..w_{n-1}, wdot_1..wdot_{n-1}]` at time `t` after the start.
    pub fn state(&self, t: f64) -> Vec<f64> {
        let mut y = vec![0.0; self.vectors.first().map_or(0, |v| v.len())];
        for ((lambda, z), a) in self
            .lambdas
            .iter()
            .zip(&self.vectors)
            .zip(self.alpha.iter())
        {
            let factor = a * (lambda * t).exp();
            for (yi, zi) in y.iter_mut().zip(z.iter()) {
                *yi += (factor * zi).re;
            }
        }
        y
    }
}

/// Null vector of `Q(lambda) = lambda^2*I + lambda*(C1 + dm*I) + C0` by
/// inverse iteration at the shift `lambda` itself. (An offset shift would
/// converge to the smallest singular vector of `Q(mu)`, which for a quadratic
/// pencil differs from the mode by O(|mu - lambda|).) The factorisation of
/// the numerically singular `Q(lambda)` is what inverse iteration wants; only
/// if a pivot is exactly 0 is the shift moved, by 1e-14 of the spectrum.
fn shape_by_inverse_iteration(
    lambda: Complex<f64>,
    scale: f64,
    c1: &DMatrix<Complex<f64>>,
    c0: &DMatrix<Complex<f64>>,
    dm: f64,
    k: usize,
) -> Option<DVector<Complex<f64>>> {
    for offset in [0.0, 1e-14, 1e-12] {
        let mu = lambda + Complex::new(0.0, offset * scale);
        if let Some(x) = inverse_iteration_at(mu, c1, c0, dm, k) {
            return Some(x);
        }
    }
    None
}

fn inverse_iteration_at(
    mu: Complex<f64>,
    c1: &DMatrix<Complex<f64>>,
    c0: &DMatrix<Complex<f64>>,
    dm: f64,
    k: usize,
) -> Option<DVector<Complex<f64>>> {
    let mut q = c1 * mu + c0;
    for j in 0..k {
        q[(j, j)] += mu * mu + mu * dm;
    }
    let lu = q.lu();
    // A fixed pseudo-random start (never orthogonal to a mode by symmetry,
    // as a constant vector would be to the antisymmetric ones).
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut x = DVector::from_fn(k, |_, _| {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        Complex::new(((seed >> 11) as f64) / ((1u64 << 53) as f64) + 0.5, 0.0)
    });
    for _ in 0..3 {
        x = lu.solve(&x)?;
        let norm = x.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        x /= Complex::from(norm);
    }
    let (jmax, _) = x
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))?;
    let pivot = x[jmax];
    x /= pivot;
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one_span preset's span at rest state, moving at `v_star*c` on
    /// `n` intervals, as the model sees it.
    fn span(v_star: f64, n: i64) -> SpanParameters {
        let mut machine = crate::Machine::preset("one_span").unwrap();
        let c = (machine.parameters.T_init / machine.web.mass_per_length()).sqrt();
        machine.parameters.v0 = v_star * c;
        machine.parameters.n = n;
        machine.web.d = 0.0;
        let model = Model::new(machine).unwrap();
        let mut y = vec![0.0; model.state_len()];
        model.initial_state(&mut y);
        let p = SpanParameters::of_span(&model, 0.0, &y, 0).unwrap();
        assert!((p.v_star() - v_star).abs() < 1e-12);
        p
    }

    #[test]
    fn static_string_matches_the_discrete_sine_modes() {
        // v = 0: the grid modes are sin(k*pi*x_j) with
        // omega_k = (2c/dx) sin(k*pi*dx/(2L)) exactly.
        let p = span(0.0, 20);
        let c = p.wave_speed();
        let dx = p.L / p.n as f64;
        let m = modes(&p, 19).unwrap();
        assert_eq!(m.len(), 19);
        for (i, mode) in m.iter().enumerate() {
            let k = (i + 1) as f64;
            let exact = 2.0 * c / dx * (k * std::f64::consts::PI * dx / 2.0).sin();
            assert!((mode.omega - exact).abs() < 1e-9 * exact, "{k}");
        }
    }

    #[test]
    fn free_response_starts_at_the_initial_state_and_conserves_h() {
        let p = span(0.5, 16);
        let k = p.n - 1;
        let w0: Vec<f64> = (1..=k).map(|j| (j as f64 * 0.37).sin() * 1e-3).collect();
        let wd0: Vec<f64> = (1..=k).map(|j| (j as f64 * 0.11).cos() * 1e-2).collect();
        let r = FreeResponse::new(&p, &w0, &wd0).unwrap();
        let y = r.state(0.0);
        for j in 0..k {
            assert!((y[j] - w0[j]).abs() < 1e-12 && (y[k + j] - wd0[j]).abs() < 1e-11);
        }
        // the discrete Hamiltonian of MODEL.md §10 is conserved exactly
        let dx = p.L / p.n as f64;
        let h = |y: &[f64]| energy::hamiltonian(p.m, p.T / p.m, p.v, dx, &y[..k], &y[k..]);
        let h0 = h(&y);
        // every column is an eigenvector of the first-order system
        let a = system_matrix(&p).unwrap().map(Complex::from);
        for (l, z) in r.lambdas.iter().zip(&r.vectors) {
            let res = (&a * z - z * *l).norm() / (z.norm() * l.norm());
            assert!(res < 1e-12, "lambda {l}: residual {res:e}");
        }
        for t in [0.1, 1.0, 7.3] {
            assert!((h(&r.state(t)) - h0).abs() < 1e-10 * h0, "t={t}");
        }
    }

    #[test]
    fn invalid_parameters_are_named() {
        let mut p = span(0.1, 10);
        p.T = 0.0;
        match system_matrix(&p) {
            Err(ModalError::InvalidParameter { field, .. }) => assert_eq!(field, "T"),
            other => panic!("{other:?}"),
        }
        p.T = 30.0;
        p.n = 1;
        assert!(matches!(
            modes(&p, 1),
            Err(ModalError::InvalidParameter { field: "n", .. })
        ));
    }
}

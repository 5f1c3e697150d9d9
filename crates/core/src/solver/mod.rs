//! Error-controlled time integration: explicit embedded Runge-Kutta pairs
//! behind one small interface ([`Integrator`]), with PI step-size control,
//! exact stop times, continuous extensions and a checkpoint of the complete
//! hidden state.
//!
//! Why this is written here rather than taken from a crate: the FMU must
//! take and restore its complete state between communication steps and
//! replay an interval bit for bit, which needs the integrator's hidden
//! state (next trial step, the controller's error history, the FSAL
//! derivative) to be readable and writable. `ode_solvers` integrates a whole
//! interval into a result vector and keeps that state private; `diffsol`
//! brings a matrix/BDF stack the coupled model does not need; neither offers
//! per-state absolute tolerances with allocation-free steps on a plain
//! `&[f64]`. The methods are textbook ones (Hairer, Norsett, Wanner,
//! "Solving ODEs I", II.4-II.6) and their tests check the orders against
//! theory.
//!
//! Three pairs are provided (docs/PERFORMANCE.md has the measurements):
//! - [`Method::Rk43`], classical RK4 with a 3rd-order FSAL error estimate:
//!   the default. The coupled model's fast modes (grid string modes, the
//!   lightly damped axial roll/tension modes) sit on or near the imaginary
//!   axis. RK4 is stable there up to |h*lambda| = 2.83, and damps inside
//!   that interval, with 4 evaluations a step. Dormand-Prince is stable only
//!   to about 1 and slightly amplifies beyond it, so with long communication
//!   steps its axial modes ride at the edge of stability and the tensions
//!   carry integration noise of some 20x rtol: results then depend on the
//!   communication step beyond the tolerance. RK4(3) holds them to about
//!   2x rtol at the same cost.
//! - [`Method::DormandPrince54`], the 5(4) pair, for smooth problems at very
//!   tight tolerances where accuracy, not stability, limits the step.
//! - [`Method::Verner65`], Verner's efficient 6(5) pair: 8 evaluations a
//!   step, stable on the imaginary axis to 2.58 (and slightly damping), so
//!   on coarse string grids the accuracy of the physical modes sets its
//!   step, and its errors at a given tolerance are 5-75x smaller than
//!   RK4(3)'s. On fine grids (uflex at n = 200) the grid's top string mode
//!   holds it at `h*omega_max = 2.58` with 8 evaluations, where RK4 has 2.83
//!   with 4: there it needs 1.8x RK4(3)'s evaluations.
//!
//! The FMUs take the method from the `integrator` parameter
//! ([`Method::from_index`]). No stiff method is offered: on the benchmark
//! RK4(3)'s step is held by the accuracy of physical string modes, not by
//! stability, and an L-stable Rosenbrock method measured there took more
//! steps (docs/PERFORMANCE.md, "Issue 12").

// The stage loops index several parallel buffers; iterators would hide the formulas.
#![allow(clippy::needless_range_loop)]

mod dormand_prince;
mod rk43;
mod stages;
mod verner65;

use crate::math;

pub use dormand_prince::DormandPrince54;
pub use rk43::Rk43;
pub use verner65::Verner65;

/// A first-order system `dy/dt = f(t, y)`. `rhs` must not allocate.
#[allow(clippy::len_without_is_empty)] // a system of no states is not a use case
pub trait System {
    fn len(&self) -> usize;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);
}

/// Counters of the work done.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SolverStats {
    pub rhs_evals: u64,
    pub accepted: u64,
    pub rejected: u64,
}

/// How the weighted errors of the states combine into one number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Norm {
    /// Root mean square (Hairer's choice).
    #[default]
    Rms,
    /// The largest: every state is held to its own tolerance.
    Max,
}

/// Relative tolerance, one absolute tolerance per state, and the norm.
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: Vec<f64>,
    pub norm: Norm,
}

impl Tolerances {
    /// With the RMS norm.
    pub fn new(rtol: f64, atol: Vec<f64>) -> Tolerances {
        Tolerances {
            rtol,
            atol,
            norm: Norm::Rms,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolverError {
    /// The step size fell below round-off of `t` (the solution blows up or
    /// the right-hand side is not finite).
    StepSizeUnderflow { t: f64 },
    /// `interpolate` was asked for a time outside the last accepted step
    /// (or before any step).
    OutsideStep { t: f64, t_old: f64, t_new: f64 },
    /// A checkpoint of a system of another size.
    CheckpointSize { expected: usize, found: usize },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            SolverError::StepSizeUnderflow { t } => {
                write!(
                    f,
                    "the step size fell to round-off at t = {}",
                    crate::numbers::Short(t)
                )
            }
            SolverError::OutsideStep { t, t_old, t_new } => write!(
                f,
                "t = {} is outside the last step [{}, {}]: no continuous extension there",
                crate::numbers::Short(t),
                crate::numbers::Short(t_old),
                crate::numbers::Short(t_new)
            ),
            SolverError::CheckpointSize { expected, found } => write!(
                f,
                "the checkpoint has {found} states, the system {expected}"
            ),
        }
    }
}

impl std::error::Error for SolverError {}

/// One accepted step from `t_old` to `t_new`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfo {
    pub t_old: f64,
    pub t_new: f64,
}

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Classical RK4 with an embedded 3rd-order FSAL estimate.
    #[default]
    Rk43,
    /// Dormand-Prince 5(4).
    DormandPrince54,
    /// Verner's efficient 6(5) pair.
    Verner65,
}

impl Method {
    /// Every method, in the order of its index (the `integrator` parameter).
    pub const ALL: [Method; 3] = [Method::Rk43, Method::DormandPrince54, Method::Verner65];

    /// The method of the `integrator` parameter's value, if there is one.
    pub fn from_index(i: i64) -> Option<Method> {
        usize::try_from(i)
            .ok()
            .and_then(|i| Method::ALL.get(i).copied())
    }

    /// The `integrator` parameter's value of this method.
    pub fn index(self) -> i64 {
        match self {
            Method::Rk43 => 0,
            Method::DormandPrince54 => 1,
            Method::Verner65 => 2,
        }
    }
}

/// What a method exposes to the stepping core.
pub trait Integrator {
    /// Steps never pass this time; the step that reaches it ends exactly on it.
    fn set_stop_time(&mut self, t_stop: f64);
    /// One accepted step of `sys` from `*t`, updating `t` and `y` in place.
    fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<StepInfo, SolverError>;
    /// The solution inside the last accepted step, at `t` in `[t_old, t_new]`;
    /// any other time is refused.
    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError>;
    /// The right-hand side changed discontinuously (new inputs): the stored
    /// derivative at the current point is stale.
    fn invalidate_derivative(&mut self);
    /// Start afresh from the current point, as after a switch of the
    /// equations located inside the last step: a new derivative there and
    /// no error history from the other side of the switch (the trial step
    /// stays). Every field it touches is in the [`Checkpoint`].
    fn restart(&mut self);
    /// Takes the last accepted step again, from its start to `t_end` inside
    /// it, leaving `t` and `y` there: a switch of the equations was located
    /// at `t_end`, and the step's own stages (and so its continuous
    /// extension) saw the right-hand side beyond it. The shorter step is
    /// accepted as it is (its stages see one side only); it counts its
    /// evaluations, not a second accepted step.
    fn retake<S: System>(
        &mut self,
        sys: &mut S,
        t_end: f64,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<(), SolverError>;
    fn checkpoint(&self) -> Checkpoint;
    /// Back to a checkpoint of a system of the same size.
    fn restore(&mut self, c: &Checkpoint) -> Result<(), SolverError>;
    fn stats(&self) -> SolverStats;
    fn tolerances(&self) -> &Tolerances;
}

/// The integrator's complete hidden state (the same for every method),
/// tolerances included: restoring it needs nothing else.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    pub tolerances: Tolerances,
    pub h_next: f64,
    pub err_old: f64,
    pub last_rejected: bool,
    pub derivative_valid: bool,
    pub derivative: Vec<f64>,
    pub t_stop: f64,
    pub stats: SolverStats,
}

/// The interval of one attempt: from `t0`, step `h`, ending exactly at `t_new`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    pub t0: f64,
    pub h: f64,
    pub t_new: f64,
}

/// One method's stages: what differs between pairs. The driver
/// ([`ExplicitRk`]) owns the controller, the FSAL derivative and the stop time.
pub trait Scheme {
    /// Order of the propagated solution.
    const ORDER: i32;
    /// Order of the embedded solution; the controller's exponent is 1/(this+1).
    const ESTIMATE_ORDER: i32;
    /// Right-hand-side evaluations of one attempt.
    const EVALS: u64;
    fn new(len: usize) -> Self;
    /// One attempt from `(t0, y, f0)` with step `h` ending at `t_new`:
    /// leaves the new solution in `y_new()` and its derivative in
    /// `f_new()`, and returns the error estimate, weighted by `tol`.
    fn attempt<S: System>(
        &mut self,
        sys: &mut S,
        at: Interval,
        y: &[f64],
        f0: &[f64],
        tol: &Tolerances,
    ) -> f64;
    fn y_new(&self) -> &[f64];
    /// Derivative at the end of the attempt (first same as last).
    fn f_new(&mut self) -> &mut Vec<f64>;
    /// The continuous extension of the last accepted step of size `h` at
    /// fraction `theta`, from its start `y_start`, the stage buffers and the
    /// new solution (built only when asked: events are rare, steps are not).
    /// After the driver's first-same-as-last swap, `f_new()` holds the
    /// derivative at the start and `f_end` the one at the end.
    fn dense(&self, theta: f64, h: f64, y_start: &[f64], f_end: &[f64], out: &mut [f64]);
}

// Step-size controller (Hairer's defaults).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2; // the step shrinks at most 5x
const FAC_MAX: f64 = 10.0; // and grows at most 10x
const BETA: f64 = 0.04; // PI stabilisation
/// The controller's error history before any step (and its floor).
const ERR_OLD_START: f64 = 1e-4;

/// An embedded explicit Runge-Kutta pair with PI step-size control.
#[derive(Debug, Clone)]
pub struct ExplicitRk<M: Scheme> {
    tol: Tolerances,
    h_max: f64,
    scheme: M,
    f0: Vec<f64>,
    /// Start of the last accepted step (continuous extension).
    y_start: Vec<f64>,
    scratch: Vec<f64>,
    scratch2: Vec<f64>,
    dense_t_old: f64,
    dense_h: f64,
    /// End of the last accepted step as stepped to (the stop time exactly).
    dense_t_new: f64,
    h_next: f64,
    err_old: f64,
    last_rejected: bool,
    derivative_valid: bool,
    t_stop: f64,
    stats: SolverStats,
}

/// The weighted error `e_i/(atol_i + rtol*max(|a_i|, |b_i|))` of every
/// state, combined by `tol.norm`; non-finite errors give infinity, so the
/// step is rejected.
pub(crate) fn error_norm(tol: &Tolerances, e: &[f64], a: &[f64], b: &[f64]) -> f64 {
    weighted_norm::<false>(tol, a, b, e, e, 1.0)
}

/// [`error_norm`] of `e = c*(p - q)` without storing `e` (RK4(3)'s estimate
/// `h/6*(k4 - k5)`): one pass over the states instead of two.
pub(crate) fn error_norm_of_difference(
    tol: &Tolerances,
    c: f64,
    p: &[f64],
    q: &[f64],
    a: &[f64],
    b: &[f64],
) -> f64 {
    weighted_norm::<true>(tol, a, b, p, q, c)
}

/// Independent accumulators of the max norm: a float reduction in one
/// accumulator is a chain of dependent operations (about 4 cycles each, 1 600
/// a step for 406 states) that the compiler may not reorder; four chains
/// vectorise. The maximum does not depend on the order, so the result is
/// the same bit for bit.
const LANES: usize = 4;

/// The norm of `e_i = c*(p_i - q_i)` when `DIFFERENCE`, else of `e_i = p_i`.
fn weighted_norm<const DIFFERENCE: bool>(
    tol: &Tolerances,
    a: &[f64],
    b: &[f64],
    p: &[f64],
    q: &[f64],
    c: f64,
) -> f64 {
    let n = p.len();
    let rtol = tol.rtol;
    // Equal-length slices and comparisons instead of `f64::max` (whose NaN
    // rule blocks vectorisation): NaN is caught by the sum.
    let ratio = move |p: f64, q: f64, a: f64, b: f64, atol: f64| {
        let e = if DIFFERENCE { c * (p - q) } else { p };
        let (a, b) = (a.abs(), b.abs());
        (e / (atol + rtol * if a > b { a } else { b })).abs()
    };
    let (p, q, a, b, atol) = (&p[..n], &q[..n], &a[..n], &b[..n], &tol.atol[..n]);
    let value = match tol.norm {
        Norm::Rms => {
            // One accumulator: the sum's order is part of the result.
            let mut sum2 = 0.0f64;
            for i in 0..n {
                let r = ratio(p[i], q[i], a[i], b[i], atol[i]);
                sum2 += r * r;
            }
            (sum2 / n.max(1) as f64).sqrt()
        }
        Norm::Max => {
            let (mut worst, mut sum) = ([0.0f64; LANES], [0.0f64; LANES]);
            let body = n - n % LANES;
            let chunks = p[..body]
                .chunks_exact(LANES)
                .zip(q[..body].chunks_exact(LANES))
                .zip(a[..body].chunks_exact(LANES))
                .zip(b[..body].chunks_exact(LANES))
                .zip(atol[..body].chunks_exact(LANES));
            for ((((p, q), a), b), atol) in chunks {
                for l in 0..LANES {
                    let r = ratio(p[l], q[l], a[l], b[l], atol[l]);
                    worst[l] = if r > worst[l] { r } else { worst[l] };
                    sum[l] += r;
                }
            }
            for i in body..n {
                let r = ratio(p[i], q[i], a[i], b[i], atol[i]);
                worst[0] = if r > worst[0] { r } else { worst[0] };
                sum[0] += r;
            }
            let worst = worst.iter().fold(0.0f64, |w, &r| if r > w { r } else { w });
            if sum.iter().sum::<f64>().is_finite() {
                worst
            } else {
                f64::NAN
            }
        }
    };
    if value.is_finite() {
        value
    } else {
        f64::INFINITY
    }
}

impl<M: Scheme> ExplicitRk<M> {
    pub fn new(tol: Tolerances) -> Self {
        let n = tol.atol.len();
        ExplicitRk {
            scheme: M::new(n),
            tol,
            h_max: f64::INFINITY,
            f0: vec![0.0; n],
            y_start: vec![0.0; n],
            scratch: vec![0.0; n],
            scratch2: vec![0.0; n],
            dense_t_old: 0.0,
            dense_h: 0.0,
            dense_t_new: 0.0,
            h_next: 0.0,
            err_old: ERR_OLD_START,
            last_rejected: false,
            derivative_valid: false,
            t_stop: f64::INFINITY,
            stats: SolverStats::default(),
        }
    }

    /// Largest step the controller may take.
    pub fn set_max_step(&mut self, h_max: f64) {
        self.h_max = if h_max > 0.0 { h_max } else { f64::INFINITY };
    }

    /// Sets the next trial step (tests of the local order).
    pub fn set_next_step(&mut self, h: f64) {
        self.h_next = h;
    }

    /// Initial step (Hairer's `hinit`): the step for which an Euler step's
    /// change and the second derivative's contribution are both at tolerance.
    fn initial_step<S: System>(&mut self, sys: &mut S, t: f64, y: &[f64], room: f64) -> f64 {
        let d0 = error_norm(&self.tol, y, y, y);
        let d1 = error_norm(&self.tol, &self.f0, y, y);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(room).min(self.h_max);
        for i in 0..y.len() {
            self.scratch[i] = y[i] + h0 * self.f0[i];
        }
        sys.rhs(t + h0, &self.scratch, &mut self.scratch2);
        self.stats.rhs_evals += 1;
        for i in 0..y.len() {
            self.scratch[i] = (self.scratch2[i] - self.f0[i]) / h0;
        }
        let d2 = error_norm(&self.tol, &self.scratch, y, y);
        let dmax = d1.max(d2);
        let h1 = if dmax <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            math::powf(0.01 / dmax, 1.0 / (M::ORDER as f64 + 1.0))
        };
        (100.0 * h0).min(h1).min(room).min(self.h_max)
    }
}

impl<M: Scheme> Integrator for ExplicitRk<M> {
    fn set_stop_time(&mut self, t_stop: f64) {
        self.t_stop = t_stop;
    }

    fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<StepInfo, SolverError> {
        let t0 = *t;
        if !self.derivative_valid {
            sys.rhs(t0, y, &mut self.f0);
            self.stats.rhs_evals += 1;
            self.derivative_valid = true;
        }
        let room = self.t_stop - t0;
        if self.h_next <= 0.0 {
            self.h_next = self.initial_step(sys, t0, y, room);
        }
        let expo = 1.0 / (M::ESTIMATE_ORDER as f64 + 1.0) - 0.75 * BETA;
        let mut h = self.h_next.min(self.h_max);
        loop {
            let h_proposed = h;
            let reaches_stop = h >= room * (1.0 - 1e-12);
            if reaches_stop {
                h = room;
            }
            let t_new = if reaches_stop { self.t_stop } else { t0 + h };
            if h <= 16.0 * f64::EPSILON * t0.abs().max(1e-300) || !h.is_finite() {
                return Err(SolverError::StepSizeUnderflow { t: t0 });
            }
            let err = self
                .scheme
                .attempt(sys, Interval { t0, h, t_new }, y, &self.f0, &self.tol);
            self.stats.rhs_evals += M::EVALS;

            if err.is_finite() && err <= 1.0 {
                self.y_start.copy_from_slice(y);
                self.dense_t_old = t0;
                self.dense_h = h;
                self.dense_t_new = t_new;
                y.copy_from_slice(self.scheme.y_new());
                // First same as last: the end derivative starts the next step.
                std::mem::swap(&mut self.f0, self.scheme.f_new());
                *t = t_new;
                self.stats.accepted += 1;

                let fac11 = math::powf(err.max(1e-300), expo);
                let fac = (fac11 / math::powf(self.err_old, BETA) / SAFETY)
                    .clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_rejected {
                    h_new = h_new.min(h);
                }
                // A step shortened to land on the stop time says nothing
                // against the step that was proposed.
                if reaches_stop {
                    h_new = h_new.max(h_proposed);
                }
                self.err_old = err.max(ERR_OLD_START);
                self.last_rejected = false;
                self.h_next = h_new.min(self.h_max);
                return Ok(StepInfo { t_old: t0, t_new });
            }

            // Reject: shrink and retry from the same point.
            self.stats.rejected += 1;
            self.last_rejected = true;
            let shrink = if err.is_finite() {
                (math::powf(err, expo) / SAFETY).min(1.0 / FAC_MIN)
            } else {
                1.0 / FAC_MIN
            };
            h /= shrink;
        }
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        let (t_old, t_new) = (self.dense_t_old, self.dense_t_new);
        // t_old + h and the stepped-to end may differ by round-off: both count.
        let inside = t >= t_old && t <= t_new.max(t_old + self.dense_h);
        if self.dense_h <= 0.0 || !inside {
            return Err(SolverError::OutsideStep { t, t_old, t_new });
        }
        let theta = ((t - t_old) / self.dense_h).clamp(0.0, 1.0);
        // The ends exactly, and without touching the end derivative (which
        // is not finite when a step is being abandoned).
        let n = out.len();
        if theta <= 0.0 {
            out.copy_from_slice(&self.y_start[..n]);
        } else if theta >= 1.0 {
            out.copy_from_slice(&self.scheme.y_new()[..n]);
        } else {
            self.scheme
                .dense(theta, self.dense_h, &self.y_start, &self.f0, out);
        }
        Ok(())
    }

    fn invalidate_derivative(&mut self) {
        self.derivative_valid = false;
    }

    fn restart(&mut self) {
        self.derivative_valid = false;
        self.err_old = ERR_OLD_START;
        self.last_rejected = false;
    }

    fn retake<S: System>(
        &mut self,
        sys: &mut S,
        t_end: f64,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<(), SolverError> {
        let t0 = self.dense_t_old;
        let h = t_end - t0;
        if self.dense_h <= 0.0 || !(h > 0.0 && t_end <= self.dense_t_new) {
            return Err(SolverError::OutsideStep {
                t: t_end,
                t_old: t0,
                t_new: self.dense_t_new,
            });
        }
        // After the first-same-as-last swap the scheme holds the derivative
        // at the step's start.
        self.scratch.copy_from_slice(self.scheme.f_new());
        let at = Interval {
            t0,
            h,
            t_new: t_end,
        };
        self.scheme
            .attempt(sys, at, &self.y_start, &self.scratch, &self.tol);
        self.stats.rhs_evals += M::EVALS;
        self.dense_h = h;
        self.dense_t_new = t_end;
        y.copy_from_slice(self.scheme.y_new());
        // As after an accepted step: the end derivative starts the next
        // step, the start derivative stays with the scheme (its extension).
        std::mem::swap(&mut self.f0, self.scheme.f_new());
        self.scheme.f_new().copy_from_slice(&self.scratch);
        *t = t_end;
        Ok(())
    }

    fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            tolerances: self.tol.clone(),
            h_next: self.h_next,
            err_old: self.err_old,
            last_rejected: self.last_rejected,
            derivative_valid: self.derivative_valid,
            derivative: self.f0.clone(),
            t_stop: self.t_stop,
            stats: self.stats,
        }
    }

    fn restore(&mut self, c: &Checkpoint) -> Result<(), SolverError> {
        let expected = self.f0.len();
        for found in [c.tolerances.atol.len(), c.derivative.len()] {
            if found != expected {
                return Err(SolverError::CheckpointSize { expected, found });
            }
        }
        self.tol.clone_from(&c.tolerances);
        self.h_next = c.h_next;
        self.err_old = c.err_old;
        self.last_rejected = c.last_rejected;
        self.derivative_valid = c.derivative_valid;
        self.f0.copy_from_slice(&c.derivative);
        self.t_stop = c.t_stop;
        self.stats = c.stats;
        // The continuous extension belongs to a step before the checkpoint.
        self.dense_h = 0.0;
        Ok(())
    }

    fn stats(&self) -> SolverStats {
        self.stats
    }

    fn tolerances(&self) -> &Tolerances {
        &self.tol
    }
}

macro_rules! dispatch {
    ($self:ident, $s:ident => $e:expr) => {
        match $self {
            Stepper::Rk43($s) => $e,
            Stepper::DormandPrince54($s) => $e,
            Stepper::Verner65($s) => $e,
        }
    };
}

/// Either method, chosen at run time.
#[derive(Debug, Clone)]
pub enum Stepper {
    Rk43(ExplicitRk<Rk43>),
    DormandPrince54(ExplicitRk<DormandPrince54>),
    Verner65(ExplicitRk<Verner65>),
}

impl Stepper {
    pub fn new(method: Method, tol: Tolerances) -> Stepper {
        match method {
            Method::Rk43 => Stepper::Rk43(ExplicitRk::new(tol)),
            Method::DormandPrince54 => Stepper::DormandPrince54(ExplicitRk::new(tol)),
            Method::Verner65 => Stepper::Verner65(ExplicitRk::new(tol)),
        }
    }

    /// Sets the next trial step (tests of stability and order).
    pub fn set_next_step(&mut self, h: f64) {
        dispatch!(self, s => s.set_next_step(h))
    }

    pub fn method(&self) -> Method {
        match self {
            Stepper::Rk43(_) => Method::Rk43,
            Stepper::DormandPrince54(_) => Method::DormandPrince54,
            Stepper::Verner65(_) => Method::Verner65,
        }
    }
}

impl Integrator for Stepper {
    fn set_stop_time(&mut self, t_stop: f64) {
        dispatch!(self, s => s.set_stop_time(t_stop))
    }
    fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<StepInfo, SolverError> {
        dispatch!(self, s => s.step(sys, t, y))
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        dispatch!(self, s => s.interpolate(t, out))
    }
    fn invalidate_derivative(&mut self) {
        dispatch!(self, s => s.invalidate_derivative())
    }
    fn restart(&mut self) {
        dispatch!(self, s => s.restart())
    }
    fn retake<S: System>(
        &mut self,
        sys: &mut S,
        t_end: f64,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<(), SolverError> {
        dispatch!(self, s => s.retake(sys, t_end, t, y))
    }
    fn checkpoint(&self) -> Checkpoint {
        dispatch!(self, s => s.checkpoint())
    }
    fn restore(&mut self, c: &Checkpoint) -> Result<(), SolverError> {
        dispatch!(self, s => s.restore(c))
    }
    fn stats(&self) -> SolverStats {
        dispatch!(self, s => s.stats())
    }
    fn tolerances(&self) -> &Tolerances {
        dispatch!(self, s => s.tolerances())
    }
}

#[cfg(test)]
mod tests;

//! Error-controlled time integration: the Dormand-Prince 5(4) embedded pair
//! with its 4th-order continuous extension, PI step-size control, exact stop
//! times, and a checkpoint of its complete internal state.
//!
//! Why this is written here rather than taken from a crate: the FMU must
//! take and restore its complete state between communication steps and
//! replay an interval bit for bit, which needs the integrator's hidden
//! state (next trial step, the controller's error history, the FSAL
//! derivative) to be readable and writable. `ode_solvers` integrates a whole
//! interval into a result vector and keeps that state private; `diffsol`
//! exposes checkpoints but brings a sparse-matrix/BDF stack the coupled model
//! does not need, and neither allows per-state absolute tolerances together
//! with preallocated, allocation-free steps on a plain `&[f64]`. The method is
//! the textbook one (Hairer, Norsett, Wanner, "Solving ODEs I", II.4-II.6)
//! and `tests` check its order against theory.

// The stage loops index seven parallel buffers; iterators would hide the formulas.
#![allow(clippy::needless_range_loop)]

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

/// Relative tolerance and one absolute tolerance per state.
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: Vec<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolverError {
    /// The step size fell below round-off of `t` (the solution blows up or
    /// the right-hand side is not finite).
    StepSizeUnderflow { t: f64 },
}

/// One accepted step from `t_old` to `t_new`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfo {
    pub t_old: f64,
    pub t_new: f64,
}

/// What a method exposes to the stepping core.
pub trait Integrator {
    type Checkpoint: Clone;
    /// Steps never pass this time; the step that reaches it ends exactly on it.
    fn set_stop_time(&mut self, t_stop: f64);
    /// One accepted step of `sys` from `*t`, updating `t` and `y` in place.
    fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<StepInfo, SolverError>;
    /// The solution inside the last accepted step, at `t` in `[t_old, t_new]`.
    fn interpolate(&self, t: f64, out: &mut [f64]);
    /// The right-hand side changed discontinuously (new inputs): the stored
    /// derivative at the current point is stale.
    fn invalidate_derivative(&mut self);
    fn checkpoint(&self) -> Self::Checkpoint;
    fn restore(&mut self, c: &Self::Checkpoint);
    fn stats(&self) -> SolverStats;
}

// Butcher tableau of DOPRI5 (Dormand & Prince 1980).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's contd5 coefficients).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

// Step-size controller (Hairer's defaults for dopri5).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2; // the step shrinks at most 5x
const FAC_MAX: f64 = 10.0; // and grows at most 10x
const BETA: f64 = 0.04; // PI stabilisation

/// The integrator's complete hidden state.
#[derive(Debug, Clone, PartialEq)]
pub struct DormandPrinceCheckpoint {
    pub h_next: f64,
    pub err_old: f64,
    pub last_rejected: bool,
    pub derivative_valid: bool,
    pub derivative: Vec<f64>,
    pub t_stop: f64,
    pub stats: SolverStats,
}

/// Dormand-Prince 5(4) with preallocated stage buffers.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    tol: Tolerances,
    h_max: f64,
    k: [Vec<f64>; 7],
    y_stage: Vec<f64>,
    y_old: Vec<f64>,
    // Continuous extension of the last step.
    dense: [Vec<f64>; 5],
    dense_t_old: f64,
    dense_h: f64,
    h_next: f64,
    err_old: f64,
    last_rejected: bool,
    derivative_valid: bool,
    t_stop: f64,
    stats: SolverStats,
}

impl DormandPrince {
    pub fn new(tol: Tolerances) -> DormandPrince {
        let n = tol.atol.len();
        let v = || vec![0.0; n];
        DormandPrince {
            tol,
            h_max: f64::INFINITY,
            k: [v(), v(), v(), v(), v(), v(), v()],
            y_stage: v(),
            y_old: v(),
            dense: [v(), v(), v(), v(), v()],
            dense_t_old: 0.0,
            dense_h: 0.0,
            h_next: 0.0,
            err_old: 1e-4,
            last_rejected: false,
            derivative_valid: false,
            t_stop: f64::INFINITY,
            stats: SolverStats::default(),
        }
    }

    /// Largest step the controller may take (e.g. to resolve a known forcing).
    pub fn set_max_step(&mut self, h_max: f64) {
        self.h_max = if h_max > 0.0 { h_max } else { f64::INFINITY };
    }

    pub fn tolerances(&self) -> &Tolerances {
        &self.tol
    }

    fn weight(&self, i: usize, a: f64, b: f64) -> f64 {
        self.tol.atol[i] + self.tol.rtol * a.abs().max(b.abs())
    }

    /// Weighted RMS norm of `v` with weights from `y`.
    fn norm(&self, v: &[f64], y: &[f64]) -> f64 {
        let n = v.len().max(1) as f64;
        let s: f64 = v
            .iter()
            .zip(y)
            .enumerate()
            .map(|(i, (vi, yi))| {
                let w = self.weight(i, *yi, *yi);
                (vi / w) * (vi / w)
            })
            .sum();
        (s / n).sqrt()
    }

    /// Initial step (Hairer's `hinit`): the step for which an Euler step's
    /// change and the second derivative's contribution are both at tolerance.
    fn initial_step<S: System>(&mut self, sys: &mut S, t: f64, y: &[f64], room: f64) -> f64 {
        let d0 = self.norm(y, y);
        let d1 = self.norm(&self.k[0], y);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(room).min(self.h_max);
        for i in 0..y.len() {
            self.y_stage[i] = y[i] + h0 * self.k[0][i];
        }
        let (k0, rest) = self.k.split_at_mut(1);
        sys.rhs(t + h0, &self.y_stage, &mut rest[0]);
        self.stats.rhs_evals += 1;
        for i in 0..y.len() {
            self.y_old[i] = (rest[0][i] - k0[0][i]) / h0;
        }
        let d2 = self.norm(&self.y_old, y);
        let dmax = d1.max(d2);
        let h1 = if dmax <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / dmax).powf(0.2)
        };
        (100.0 * h0).min(h1).min(room).min(self.h_max)
    }
}

impl Integrator for DormandPrince {
    type Checkpoint = DormandPrinceCheckpoint;

    fn set_stop_time(&mut self, t_stop: f64) {
        self.t_stop = t_stop;
    }

    fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64],
    ) -> Result<StepInfo, SolverError> {
        let n = y.len();
        let t0 = *t;
        if !self.derivative_valid {
            sys.rhs(t0, y, &mut self.k[0]);
            self.stats.rhs_evals += 1;
            self.derivative_valid = true;
        }
        let room = self.t_stop - t0;
        if self.h_next <= 0.0 {
            self.h_next = self.initial_step(sys, t0, y, room);
        }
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

            let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
            let ys = &mut self.y_stage;
            for i in 0..n {
                ys[i] = y[i] + h * A21 * k1[i];
            }
            sys.rhs(t0 + C2 * h, ys, k2);
            for i in 0..n {
                ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
            }
            sys.rhs(t0 + C3 * h, ys, k3);
            for i in 0..n {
                ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            sys.rhs(t0 + C4 * h, ys, k4);
            for i in 0..n {
                ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            sys.rhs(t0 + C5 * h, ys, k5);
            for i in 0..n {
                ys[i] = y[i]
                    + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            sys.rhs(t_new, ys, k6);
            for i in 0..n {
                ys[i] = y[i]
                    + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            sys.rhs(t_new, ys, k7);
            self.stats.rhs_evals += 6;

            // Error estimate, weighted by both ends of the step.
            let mut sum = 0.0;
            for i in 0..n {
                let e = h
                    * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                let w = self.tol.atol[i] + self.tol.rtol * y[i].abs().max(ys[i].abs());
                sum += (e / w) * (e / w);
            }
            let err = (sum / n.max(1) as f64).sqrt();

            if err.is_finite() && err <= 1.0 {
                // Accept: keep the continuous extension, then advance.
                let [r1, r2, r3, r4, r5] = &mut self.dense;
                for i in 0..n {
                    let dy = ys[i] - y[i];
                    let bspl = h * k1[i] - dy;
                    r1[i] = y[i];
                    r2[i] = dy;
                    r3[i] = bspl;
                    r4[i] = dy - h * k7[i] - bspl;
                    r5[i] = h
                        * (D1 * k1[i]
                            + D3 * k3[i]
                            + D4 * k4[i]
                            + D5 * k5[i]
                            + D6 * k6[i]
                            + D7 * k7[i]);
                }
                self.dense_t_old = t0;
                self.dense_h = h;
                self.y_old.copy_from_slice(y);
                y.copy_from_slice(ys);
                // First same as last: k7 is f(t_new, y_new).
                std::mem::swap(k1, k7);
                *t = t_new;
                self.stats.accepted += 1;

                let fac11 = err.max(1e-300).powf(0.2 - 0.75 * BETA);
                let fac =
                    (fac11 / self.err_old.powf(BETA) / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_rejected {
                    h_new = h_new.min(h);
                }
                // A step shortened to land on the stop time says nothing
                // against the step that was proposed.
                if reaches_stop {
                    h_new = h_new.max(h_proposed);
                }
                self.err_old = err.max(1e-4);
                self.last_rejected = false;
                self.h_next = h_new.min(self.h_max);
                return Ok(StepInfo { t_old: t0, t_new });
            }

            // Reject: shrink and retry from the same point.
            self.stats.rejected += 1;
            self.last_rejected = true;
            let shrink = if err.is_finite() {
                (err.powf(0.2 - 0.75 * BETA) / SAFETY).min(1.0 / FAC_MIN)
            } else {
                1.0 / FAC_MIN
            };
            h /= shrink;
        }
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) {
        let theta = if self.dense_h > 0.0 {
            ((t - self.dense_t_old) / self.dense_h).clamp(0.0, 1.0)
        } else {
            1.0
        };
        let theta1 = 1.0 - theta;
        let [r1, r2, r3, r4, r5] = &self.dense;
        for i in 0..out.len() {
            out[i] = r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (r4[i] + theta1 * r5[i])));
        }
    }

    fn invalidate_derivative(&mut self) {
        self.derivative_valid = false;
    }

    fn checkpoint(&self) -> DormandPrinceCheckpoint {
        DormandPrinceCheckpoint {
            h_next: self.h_next,
            err_old: self.err_old,
            last_rejected: self.last_rejected,
            derivative_valid: self.derivative_valid,
            derivative: self.k[0].clone(),
            t_stop: self.t_stop,
            stats: self.stats,
        }
    }

    fn restore(&mut self, c: &DormandPrinceCheckpoint) {
        self.h_next = c.h_next;
        self.err_old = c.err_old;
        self.last_rejected = c.last_rejected;
        self.derivative_valid = c.derivative_valid && c.derivative.len() == self.k[0].len();
        if self.derivative_valid {
            self.k[0].copy_from_slice(&c.derivative);
        }
        self.t_stop = c.t_stop;
        self.stats = c.stats;
        // The continuous extension belongs to a step before the checkpoint.
        self.dense_h = 0.0;
    }

    fn stats(&self) -> SolverStats {
        self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator y'' = -y: exact solution (cos t, -sin t).
    struct Oscillator;
    impl System for Oscillator {
        fn len(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -y[0];
        }
    }

    fn solve(rtol: f64, t_end: f64) -> (Vec<f64>, SolverStats) {
        let mut s = DormandPrince::new(Tolerances {
            rtol,
            atol: vec![rtol; 2],
        });
        s.set_stop_time(t_end);
        let mut t = 0.0;
        let mut y = vec![1.0, 0.0];
        while t < t_end {
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        }
        assert_eq!(t, t_end, "lands exactly on the stop time");
        (y, s.stats())
    }

    #[test]
    fn global_error_follows_tolerance() {
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let (y, _) = solve(rtol, 10.0);
            let err = ((y[0] - 10f64.cos()).powi(2) + (y[1] + 10f64.sin()).powi(2)).sqrt();
            assert!(err < 50.0 * rtol, "rtol {rtol}: error {err}");
        }
    }

    #[test]
    fn fifth_order_local_error() {
        // One step of size h from the same point: the 5th-order local error
        // scales as h^6, so halving h divides it by about 64.
        let local = |h: f64| {
            let mut s = DormandPrince::new(Tolerances {
                rtol: 1.0,
                atol: vec![1e3; 2],
            });
            s.h_next = h;
            s.set_stop_time(h);
            let mut t = 0.0;
            let mut y = vec![1.0, 0.0];
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            ((y[0] - h.cos()).powi(2) + (y[1] + h.sin()).powi(2)).sqrt()
        };
        let ratio = local(0.2) / local(0.1);
        assert!(
            (ratio.log2() - 6.0).abs() < 0.3,
            "order {}",
            ratio.log2() - 1.0
        );
    }

    #[test]
    fn dense_output_is_fourth_order_accurate() {
        let mut s = DormandPrince::new(Tolerances {
            rtol: 1e-9,
            atol: vec![1e-9; 2],
        });
        s.set_stop_time(5.0);
        let mut t = 0.0;
        let mut y = vec![1.0, 0.0];
        let mut out = [0.0; 2];
        let mut worst: f64 = 0.0;
        while t < 5.0 {
            let info = s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            for q in 1..4 {
                let tq = info.t_old + (info.t_new - info.t_old) * q as f64 / 4.0;
                s.interpolate(tq, &mut out);
                worst = worst.max((out[0] - tq.cos()).abs());
            }
        }
        assert!(worst < 1e-7, "dense output error {worst}");
    }

    #[test]
    fn checkpoint_replays_bit_for_bit() {
        let mut s = DormandPrince::new(Tolerances {
            rtol: 1e-7,
            atol: vec![1e-7; 2],
        });
        let mut t = 0.0;
        let mut y = vec![1.0, 0.0];
        s.set_stop_time(1.0);
        while t < 1.0 {
            s.step(&mut Oscillator, &mut t, &mut y).expect("step");
        }
        let (c, t_c, y_c) = (s.checkpoint(), t, y.clone());
        let run = |s: &mut DormandPrince, mut t: f64, mut y: Vec<f64>| {
            s.set_stop_time(2.0);
            while t < 2.0 {
                s.step(&mut Oscillator, &mut t, &mut y).expect("step");
            }
            y
        };
        let first = run(&mut s, t_c, y_c.clone());
        s.restore(&c);
        let second = run(&mut s, t_c, y_c);
        assert_eq!(first[0].to_bits(), second[0].to_bits());
        assert_eq!(first[1].to_bits(), second[1].to_bits());
    }
}

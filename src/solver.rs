//! Error-controlled time integration (placeholder API; the numerics helper
//! fills it in): an embedded Runge-Kutta pair behind a small interface.

/// A first-order system `dy/dt = f(t, y)`. `rhs` must not allocate.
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

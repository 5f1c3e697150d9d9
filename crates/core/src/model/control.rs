//! MODEL.md §5: speed regulation by computed torque (seed 6.14-6.22).

use super::scalar::Scalar;

/// What the computed-torque law needs of one roll.
#[derive(Debug, Clone, Copy)]
pub struct RollDynamics<T = f64> {
    /// Radius and its rate.
    pub r: T,
    pub dr: T,
    /// Inertia and its rate.
    pub j: T,
    pub dj: T,
    /// Surface speed `R*Omega`.
    pub v: T,
    /// Tensions of the span leaving and the span arriving (0 where none).
    pub t_down: T,
    pub t_up: T,
    /// Friction torque `C*sgn(Omega) + b_v*Omega`.
    pub friction: T,
}

/// Motor torque that makes the speed error `e = V - v_d` obey
/// `d/dt(J*e/R) = -lambda*(J/R)*e`:
///
/// `tau = d/dt(J*v_d/R) - lambda*(J/R)*(V - v_d) - R*(T_down - T_up) + friction`
///
/// with `d/dt(J*v_d/R) = (dJ/dt*v_d + J*dv_d/dt)/R - J*v_d*(dR/dt)/R^2`; the
/// `dJ/dt*v_d/R` term only with `inertia_rate_term`, to match the roll equation.
#[inline(always)]
pub fn computed_torque<T: Scalar>(
    roll: &RollDynamics<T>,
    v_d: T,
    dv_d: T,
    lambda: f64,
    inertia_rate_term: bool,
) -> T {
    let RollDynamics {
        r,
        dr,
        j,
        dj,
        v,
        t_down,
        t_up,
        friction,
    } = *roll;
    let mut momentum_rate = j * dv_d / r - j * v_d * dr / (r * r);
    if inertia_rate_term {
        momentum_rate += dj * v_d / r;
    }
    momentum_rate - (j / r) * lambda * (v - v_d) - r * (t_down - t_up) + friction
}

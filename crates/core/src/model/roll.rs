//! MODEL.md §2: winder radius and inertia, the roll equation, friction.
//! Generic over [`Scalar`] so that the same code gives exact derivatives.

use super::scalar::Scalar;
use crate::machine::{Roll, RollKind};
use std::f64::consts::PI;

/// Radius of roll `roll` at angle `theta` (seed 3.18, 3.19); constant for
/// idlers and driven rolls. `h` is the web thickness.
pub fn radius<T: Scalar>(roll: &Roll, h: f64, theta: T) -> T {
    match roll.kind {
        RollKind::Unwinder => T::cst(roll.R0) - theta * h / (2.0 * PI),
        RollKind::Rewinder => theta * h / (2.0 * PI) + roll.R0,
        RollKind::Idler | RollKind::Driven | RollKind::Dancer => T::cst(roll.R0),
    }
}

/// `dR/dt` at angular speed `omega`: one web thickness per turn.
pub fn radius_rate<T: Scalar>(roll: &Roll, h: f64, omega: T) -> T {
    match roll.kind {
        RollKind::Unwinder => omega * -h / (2.0 * PI),
        RollKind::Rewinder => omega * h / (2.0 * PI),
        RollKind::Idler | RollKind::Driven | RollKind::Dancer => T::cst(0.0),
    }
}

/// How a roll's moment of inertia follows from its description: a winder's
/// from its core and the wound web, other rolls' constant. Built once from
/// a validated machine ([`Inertia::of`]), so the equations below need no
/// fallback for a missing field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Inertia {
    Winder {
        core_radius: f64,
        core_density: f64,
        width: f64,
    },
    Constant(f64),
}

impl Inertia {
    /// The law of `roll`, or `None` when its description lacks the fields
    /// its kind needs (which validation refuses).
    pub fn of(roll: &Roll) -> Option<Inertia> {
        if roll.kind.is_winder() {
            Some(Inertia::Winder {
                core_radius: roll.Rc?,
                core_density: roll.rho_r?,
                width: roll.W?,
            })
        } else {
            roll.J_roll.map(Inertia::Constant)
        }
    }
}

/// Moment of inertia at radius `r` (seed 3.27 for winders, `J_roll` otherwise).
/// `rho_w` is the web density: the wound web replaces core material beyond `Rc`.
pub fn inertia<T: Scalar>(law: &Inertia, rho_w: f64, r: T) -> T {
    match *law {
        Inertia::Winder {
            core_radius: rc,
            core_density: rho_r,
            width: w,
        } => (r.powi(4) * rho_w + rc.powi(4) * (rho_r - rho_w)) * (0.5 * PI * w),
        Inertia::Constant(j) => T::cst(j),
    }
}

/// `dJ/dt = 2*pi*W*rho_w*R^3*dR/dt` for winders, 0 otherwise.
pub fn inertia_rate<T: Scalar>(law: &Inertia, rho_w: f64, r: T, dr: T) -> T {
    match *law {
        Inertia::Winder { width: w, .. } => r.powi(3) * (2.0 * PI * w * rho_w) * dr,
        Inertia::Constant(_) => T::cst(0.0),
    }
}

/// Regularised sign `Omega/sqrt(Omega^2 + eps^2)` (MODEL.md §2 erratum: the
/// seed's constant `C` spins a resting roll backwards).
pub fn friction_sign<T: Scalar>(omega: T, eps: f64) -> T {
    omega / (omega * omega + eps * eps).sqrt()
}

/// Friction torque opposing motion: `C*sgn(Omega) + b_v*Omega`.
pub fn friction_torque<T: Scalar>(roll: &Roll, omega: T, eps: f64) -> T {
    friction_sign(omega, eps) * roll.C + omega * roll.b_v
}

/// A braked roll's friction in its mode (MODEL.md §2): turning (`mode`
/// +1 or -1) exact Coulomb `C*mode + b_v*Omega`, no regularisation (the
/// stiction's events take the place of the smooth sign); held (0) none
/// here, since the held roll's equation is `Omega' = 0`.
pub fn brake_torque<T: Scalar>(roll: &Roll, mode: i8, omega: T) -> T {
    if mode == 0 {
        return T::cst(0.0);
    }
    omega * roll.b_v + f64::from(mode) * roll.C
}

/// Angular acceleration from the roll equation:
/// `J*dOmega/dt = R*(T_down - T_up) + tau - friction [- dJ/dt*Omega]`, the
/// last term only with `inertia_rate_term` (the seed's d(J*Omega)/dt form).
#[allow(clippy::too_many_arguments)]
pub fn acceleration<T: Scalar>(
    j: T,
    r: T,
    t_down: T,
    t_up: T,
    tau: T,
    friction: T,
    dj: T,
    omega: T,
    inertia_rate_term: bool,
) -> T {
    let mut torque = r * (t_down - t_up) + tau - friction;
    if inertia_rate_term {
        torque = torque - dj * omega;
    }
    torque / j
}

//! Dancer kinematics and the forces on its coordinate (LINES.md §2).
//!
//! A dancer's centre moves with one coordinate `q`; the equation of `q`
//!
//! ```text
//! M_q*q'' = F_web . dc/dq + Q_in - k_d*(q - q_0) - c_d*q' + m_g*(g . dc/dq)
//! ```
//!
//! needs `c(q)`, `dc/dq` (the generalised forces are the forces' components
//! along it, by virtual work) and, for the centre's acceleration that moves
//! the adjacent strings' end nodes, `d2c/dq2`.

use super::{RollMotion, Vec2};
use crate::math;
use crate::model::scalar::Scalar;
use crate::numbers::Short;
use std::f64::consts::TAU;
use std::fmt;

/// Gravity's acceleration (m/s^2), `g = (0, -9.81)` in the schematic's
/// plane (y up).
pub const GRAVITY: f64 = 9.81;

/// `g` as a vector.
pub fn gravity<S: Scalar>() -> Vec2<S> {
    Vec2::cst(0.0, -GRAVITY)
}

/// The guide that constrains a dancer's centre to one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DancerGuide {
    /// `c(q) = c0 + q*u`, `q` in m.
    Linear {
        rest_centre: Vec2<f64>,
        /// `u = (cos psi, sin psi)`.
        axis: Vec2<f64>,
    },
    /// `c(q) = pivot + Rot(q)*(c0 - pivot)`, `q` the arm's angle from rest
    /// (rad, ccw positive).
    Pendulum {
        pivot: Vec2<f64>,
        rest_centre: Vec2<f64>,
    },
}

/// A dancer guide that cannot move the roll.
#[derive(Clone, Debug, PartialEq)]
pub enum DancerError {
    /// The pendulum's arm has no length: the roll's centre is on the pivot.
    ArmOfZeroLength { pivot: Vec2<f64> },
    /// A number of the guide is not finite.
    NotFinite { quantity: &'static str, value: f64 },
}

impl fmt::Display for DancerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DancerError::ArmOfZeroLength { pivot } => write!(
                f,
                "the pendulum's pivot (pivot_x, pivot_y) = ({}, {}) m is the roll's centre: \
                 an arm of length 0 cannot move it",
                Short(pivot.x),
                Short(pivot.y)
            ),
            DancerError::NotFinite { quantity, value } => {
                write!(f, "{quantity} = {} is not a finite number", Short(*value))
            }
        }
    }
}

impl std::error::Error for DancerError {}

fn finite(quantity: &'static str, value: f64) -> Result<f64, DancerError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DancerError::NotFinite { quantity, value })
    }
}

impl DancerGuide {
    /// A linear guide along `angle` (degrees from the x axis, as the TOML
    /// key `angle`).
    pub fn linear(rest_centre: Vec2<f64>, angle_degrees: f64) -> Result<Self, DancerError> {
        finite("x", rest_centre.x)?;
        finite("y", rest_centre.y)?;
        let (sin, cos) = math::sin_cos(finite("angle", angle_degrees)?.to_radians());
        Ok(DancerGuide::Linear {
            rest_centre,
            axis: Vec2 { x: cos, y: sin },
        })
    }

    /// A pendulum about `pivot` with the roll's rest centre at the arm's end.
    pub fn pendulum(pivot: Vec2<f64>, rest_centre: Vec2<f64>) -> Result<Self, DancerError> {
        finite("x", rest_centre.x)?;
        finite("y", rest_centre.y)?;
        finite("pivot_x", pivot.x)?;
        finite("pivot_y", pivot.y)?;
        if pivot == rest_centre {
            return Err(DancerError::ArmOfZeroLength { pivot });
        }
        Ok(DancerGuide::Pendulum { pivot, rest_centre })
    }

    /// `c(q)`, the roll's centre.
    #[inline]
    pub fn centre<S: Scalar>(&self, q: S) -> Vec2<S> {
        match *self {
            DancerGuide::Linear { rest_centre, axis } => {
                Vec2::new(q * axis.x + rest_centre.x, q * axis.y + rest_centre.y)
            }
            DancerGuide::Pendulum { pivot, .. } => {
                let arm = self.arm(q);
                Vec2::new(arm.x + pivot.x, arm.y + pivot.y)
            }
        }
    }

    /// `dc/dq`: `u`, or the arm turned by +90 degrees.
    #[inline]
    pub fn centre_rate<S: Scalar>(&self, q: S) -> Vec2<S> {
        match *self {
            DancerGuide::Linear { axis, .. } => Vec2::cst(axis.x, axis.y),
            DancerGuide::Pendulum { .. } => self.arm(q).rot90(),
        }
    }

    /// `d2c/dq2`: 0, or the centripetal `-(c - pivot)`.
    #[inline]
    pub fn centre_curvature<S: Scalar>(&self, q: S) -> Vec2<S> {
        match *self {
            DancerGuide::Linear { .. } => Vec2::cst(0.0, 0.0),
            DancerGuide::Pendulum { .. } => -self.arm(q),
        }
    }

    /// The roll's motion per unit `q'`: its velocity is `dc/dq*q'`, so the
    /// span rates from this are `dL/dq` and `dphi/dq`.
    pub fn motion_per_unit_rate<S: Scalar>(&self, q: S) -> RollMotion<S> {
        RollMotion {
            velocity: self.centre_rate(q),
            radius_rate: S::cst(0.0),
        }
    }

    /// `Rot(q)*(c0 - pivot)` (zero for a linear guide).
    fn arm<S: Scalar>(&self, q: S) -> Vec2<S> {
        match *self {
            DancerGuide::Linear { .. } => Vec2::cst(0.0, 0.0),
            DancerGuide::Pendulum { pivot, rest_centre } => {
                let rest = rest_centre - pivot;
                let (sin, cos) = Scalar::sin_cos(q);
                Vec2::new(cos * rest.x - sin * rest.y, sin * rest.x + cos * rest.y)
            }
        }
    }
}

/// `F_web = T_out*d_out - T_in*d_in`: the web's force on the roll from the
/// transmitted tensions of its arriving and leaving spans.
pub fn web_force<S: Scalar>(t_in: S, d_in: Vec2<S>, t_out: S, d_out: Vec2<S>) -> Vec2<S> {
    d_out.scale(t_out) - d_in.scale(t_in)
}

/// A force's generalised force on `q`: its component along `dc/dq`.
pub fn generalised_force<S: Scalar>(force: Vec2<S>, centre_rate: Vec2<S>) -> S {
    force.dot(centre_rate)
}

/// Gravity's generalised force `m_g*(g . dc/dq)`.
pub fn gravity_generalised_force<S: Scalar>(m_g: f64, centre_rate: Vec2<S>) -> S {
    gravity::<S>().dot(centre_rate) * m_g
}

/// The dancer's parameters of LINES.md §2 that enter its equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DancerDynamics {
    /// `M_q`: `M` (kg) or `J_arm` (kg m^2).
    pub inertia: f64,
    /// `k_d` (N/m or N m/rad).
    pub stiffness: f64,
    /// `q_0`, the spring's free position.
    pub free_position: f64,
    /// `c_d` (N s/m or N m s/rad).
    pub damping: f64,
    /// `m_g` (kg), the mass gravity acts on (0 without gravity).
    pub gravity_mass: f64,
}

impl DancerDynamics {
    /// `q''` off the stops, from the web's generalised force and the input
    /// `Q_in` (`<name>.F` or `<name>.tau`).
    pub fn acceleration<S: Scalar>(
        &self,
        q: S,
        q_rate: S,
        web: S,
        input: S,
        centre_rate: Vec2<S>,
    ) -> S {
        self.net_force(q, q_rate, web, input, centre_rate) / self.inertia
    }

    /// The right-hand side of the equation, `M_q*q''` off the stops:
    /// `web + Q_in - k_d*(q - q_0) - c_d*q' + m_g*(g . dc/dq)`. At a stop
    /// the stop's reaction is its negative.
    pub fn net_force<S: Scalar>(
        &self,
        q: S,
        q_rate: S,
        web: S,
        input: S,
        centre_rate: Vec2<S>,
    ) -> S {
        web + input - (q - self.free_position) * self.stiffness - q_rate * self.damping
            + gravity_generalised_force(self.gravity_mass, centre_rate)
    }
}

/// The frequency (Hz) of small free oscillations of `q` with the rolls
/// either side held: `sqrt((k_d + sum_i EA*(dL_i/dq)^2/L_i)/M_q)/(2*pi)`,
/// each adjacent span a spring `EA/L_i` stretched by `dL_i/dq` per unit `q`
/// (the tension's geometric stiffness `T*d2L/dq2` and the roll's spin
/// neglected, as LINES.md §2 states). `spans` gives `(dL_i/dq, L_i)`.
/// With the rolls held, the moving-end span equation stretches span `i` by
/// `d_i.dD_i/dq` instead (the tangent points slide over the held rolls):
/// pass that for the equation's own frequency. The two agree when the spans
/// run along the guide (`dphi/dq = 0`); `tests/core/geometry_dancer.rs`
/// measures how far apart they are otherwise.
/// `None` when the stiffness or `M_q` is not positive (no oscillation).
pub fn free_oscillation_frequency(
    stiffness: f64,
    ea: f64,
    spans: impl IntoIterator<Item = (f64, f64)>,
    inertia: f64,
) -> Option<f64> {
    let web: f64 = spans
        .into_iter()
        .map(|(dl_dq, l)| ea * dl_dq * dl_dq / l)
        .sum();
    let total = stiffness + web;
    (total > 0.0 && inertia > 0.0).then(|| (total / inertia).sqrt() / TAU)
}

/// The tension in both spans of a linear dancer whose spans run parallel
/// to `u` (a 180 degree wrap) at equilibrium: the web pulls `-2*T*u`, so
/// `T = (Q_in - k_d*(q - q_0) + m_g*g.u)/2`.
pub fn parallel_spans_equilibrium_tension(
    dynamics: &DancerDynamics,
    q: f64,
    input: f64,
    axis: Vec2<f64>,
) -> f64 {
    (input - dynamics.stiffness * (q - dynamics.free_position)
        + dynamics.gravity_mass * gravity::<f64>().dot(axis))
        / 2.0
}

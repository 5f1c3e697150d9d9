//! A sampled PI controller with output limits and back-calculation
//! anti-windup (Åström and Hägglund, "Advanced PID Control", ISA 2006,
//! §3.5: the integrator is driven back by `(u - v)/Tt`, the amount the
//! limited output `u` differs from the unlimited `v`).
//!
//! The command is `v = base + g*(Kp*e + I)`, `u = clamp(v, u_min, u_max)`:
//! `base` is the feed-forward, `g` turns the PI's own unit into the
//! command's (a radius for a tension loop, see `tension_pi.rs`), and
//! `dI/dt = Ki*e + (u - v)/(g*Tt)`.
//!
//! Discretisation over one communication step `h`: the error is sampled at
//! the start of the step and held (the importer holds every input), and so
//! is the limiting. With both held, `dI/dt` is `Ki*e` (unlimited) or affine
//! in `I` with rate `-1/Tt` (limited), and both are integrated exactly:
//! `I += Ki*e*h`, or a first-order relaxation with `exp(-h/Tt)`. The exact
//! relaxation keeps any `Tt/h` stable, where forward Euler would need
//! `h < 2*Tt`. A hand-written update because it is two lines and no crate
//! offers a sampled PI with this anti-windup; tested against the
//! closed-loop theory in `tests/controllers_units.rs`.

use crate::machine::FieldError;
use crate::math;

use super::field_error;

/// Gains and limits of one PI loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pi {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain (per second).
    pub ki: f64,
    /// Back-calculation tracking time (s): how fast the integrator follows
    /// the limit. `Tt = Kp/Ki` (the integral time) leaves the limit when
    /// the error crosses zero on a ramp (`tests/controllers_units.rs`).
    pub tt: f64,
    /// Limits of the command.
    pub u_min: f64,
    pub u_max: f64,
}

/// The command for one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiCommand {
    /// Limited command `u`.
    pub u: f64,
    /// Unlimited command `v`.
    pub v: f64,
}

impl PiCommand {
    pub fn limited(&self) -> bool {
        self.u != self.v
    }
}

impl Pi {
    /// The rule between the limits (each gain and limit alone is checked
    /// by its row, `super::rows`): `u_min < u_max`, named `u_max`.
    pub fn validate_limits(&self, u_min: &str, u_max: &str, errs: &mut Vec<FieldError>) {
        if self.u_min.is_finite() && self.u_max.is_finite() && self.u_min >= self.u_max {
            errs.push(field_error(
                u_max,
                format!("must be greater than {u_min} ({})", self.u_min),
            ));
        }
    }

    /// `v = base + g*(Kp*e + I)` and its limited value.
    pub fn command(&self, base: f64, g: f64, e: f64, integral: f64) -> PiCommand {
        let v = base + g * (self.kp * e + integral);
        PiCommand {
            u: v.clamp(self.u_min, self.u_max),
            v,
        }
    }

    /// The integrator after a step `h` with `e` and the limiting held
    /// (module docs). `g` must not be 0.
    pub fn advance(&self, base: f64, g: f64, e: f64, integral: f64, h: f64) -> f64 {
        let cmd = self.command(base, g, e, integral);
        if !cmd.limited() {
            return integral + self.ki * e * h;
        }
        // dI/dt = a - I/Tt with the limit u held: I relaxes towards a*Tt.
        let a = self.ki * e + (cmd.u - base - g * self.kp * e) / (g * self.tt);
        // I + (a*Tt - I)*(1 - exp(-h/Tt)), with expm1 so that a long Tt
        // (little anti-windup) loses no digits.
        integral - (a * self.tt - integral) * math::exp_m1(-h / self.tt)
    }
}

//! A motor drive (docs/coupling.md, `r2r_drive.fmu`): torque command in,
//! shaft torque out, through the closed current loop of the converter seen
//! as a first-order lag with time constant `T_i`, a torque limit on the
//! command and a limit on the rate of the shaft torque:
//!
//! ```text
//! dtau/dt = clamp( (sat(tau_ref) - tau)/T_i, -rate_max, rate_max )
//! sat(x)  = clamp(x, -tau_max, tau_max)
//! ```
//!
//! The shaft torque is the state, so the output does not feed through from
//! the command (a drive answers a new command one current-loop lag later).
//!
//! Discretisation: the command is held over the step, so the equation above
//! is solved exactly: a straight line at the rate limit while the distance
//! `|sat(tau_ref) - tau|` exceeds `rate_max*T_i`, then the exponential
//! `exp(-t/T_i)` over the rest. Exact, because the communication step is
//! often of the order of `T_i` (1-2 ms both), where forward Euler is
//! inaccurate and beyond `h = 2*T_i` unstable; tested against the closed
//! forms in `tests/controllers_units.rs`.

use crate::machine::FieldError;
use crate::math;

use super::{check_step, field_error, Block, BlockError, LimitNotice};

#[derive(Debug, Clone, PartialEq)]
#[allow(non_snake_case)]
pub struct DriveParameters {
    /// Current-loop time constant (s).
    pub T_i: f64,
    /// Torque limit, both directions (N.m).
    pub tau_max: f64,
    /// Limit of the shaft torque's rate (N.m/s).
    pub rate_max: f64,
    /// Shaft torque at the start (N.m), e.g. the plant's holding torque.
    pub tau_start: f64,
}

impl Default for DriveParameters {
    /// A drive for the thesis machines: 1 ms current loop, 10 N.m (the
    /// uflex unwinder holds 30 N at 0.15 m with 4.5 N.m), 1000 N.m/s.
    fn default() -> Self {
        DriveParameters {
            T_i: 1e-3,
            tau_max: 10.0,
            rate_max: 1000.0,
            tau_start: 0.0,
        }
    }
}

impl DriveParameters {
    /// Every invalid field with its reason: each against its row
    /// (`rows::DRIVE_PARAMETERS`), then the start within the limit.
    pub fn validate(&self) -> Result<(), Vec<FieldError>> {
        let rows: [&[_]; 1] = [&super::rows::DRIVE_PARAMETERS];
        let mut errs = super::rows::check_rows(&rows, Some(self), None, None, &[], |_| 1);
        let both_finite = self.tau_start.is_finite() && self.tau_max.is_finite();
        if both_finite && self.tau_start.abs() > self.tau_max {
            errs.push(field_error(
                "tau_start",
                format!(
                    "must be within the torque limit +-tau_max (got {}, tau_max {})",
                    self.tau_start, self.tau_max
                ),
            ));
        }
        super::all_valid(errs)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveInputs {
    /// Torque command (N.m).
    pub tau_ref: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveOutputs {
    /// Shaft torque (N.m).
    pub tau: f64,
    /// The command is beyond the torque limit.
    pub torque_limited: bool,
    /// The shaft torque moves at the rate limit.
    pub rate_limited: bool,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveState {
    pub t: f64,
    pub tau: f64,
    pub inputs: DriveInputs,
    /// Inside a torque-limit episode (for the once-per-episode notice).
    pub torque_limited: bool,
}

#[derive(Debug, Clone)]
pub struct Drive {
    params: DriveParameters,
    state: DriveState,
}

/// Shaft torque after `h` from `tau` towards the held target `target`
/// (already within the torque limit), for time constant `t_i` and rate
/// limit `rate_max` (module docs).
pub fn lag_with_rate_limit(tau: f64, target: f64, t_i: f64, rate_max: f64, h: f64) -> f64 {
    let d = target - tau;
    let knee = rate_max * t_i;
    let ramp_time = (d.abs() - knee) / rate_max;
    if ramp_time <= 0.0 {
        return target - d * math::exp(-h / t_i);
    }
    let s = d.signum();
    if h <= ramp_time {
        return tau + s * rate_max * h;
    }
    target - s * knee * math::exp(-(h - ramp_time) / t_i)
}

impl Drive {
    pub fn new(params: DriveParameters) -> Result<Drive, BlockError> {
        params.validate().map_err(BlockError::Invalid)?;
        let state = DriveState {
            t: 0.0,
            tau: params.tau_start,
            inputs: DriveInputs {
                tau_ref: params.tau_start,
            },
            torque_limited: false,
        };
        Ok(Drive { params, state })
    }

    /// As [`Drive::new`], starting at time `t0`.
    pub fn starting_at(params: DriveParameters, t0: f64) -> Result<Drive, BlockError> {
        let mut d = Drive::new(params)?;
        d.state.t = t0;
        Ok(d)
    }

    pub fn parameters(&self) -> &DriveParameters {
        &self.params
    }

    /// Tunable parameters (`T_i`, `tau_max`, `rate_max`): validated as a
    /// whole, nothing applied on error. `tau_start` acts only at the start.
    pub fn set_parameters(&mut self, params: DriveParameters) -> Result<(), BlockError> {
        params.validate().map_err(BlockError::Invalid)?;
        self.params = params;
        Ok(())
    }

    fn target(&self) -> f64 {
        let m = self.params.tau_max;
        self.state.inputs.tau_ref.clamp(-m, m)
    }
}

impl Block for Drive {
    type Inputs = DriveInputs;
    type Outputs = DriveOutputs;
    type State = DriveState;

    fn time(&self) -> f64 {
        self.state.t
    }

    fn set_inputs(&mut self, inputs: &DriveInputs) -> Result<(), BlockError> {
        let rows: [&[_]; 1] = [&super::rows::DRIVE_SIGNALS];
        let errs = super::rows::check_rows(&rows, None, Some(inputs), None, &[], |_| 1);
        super::all_valid(errs).map_err(BlockError::Invalid)?;
        self.state.inputs = *inputs;
        Ok(())
    }

    fn outputs(&self) -> DriveOutputs {
        let p = &self.params;
        let target = self.target();
        DriveOutputs {
            tau: self.state.tau,
            torque_limited: target != self.state.inputs.tau_ref,
            rate_limited: (target - self.state.tau).abs() > p.rate_max * p.T_i,
        }
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        check_step(self.state.t, t, h)?;
        let p = &self.params;
        let target = self.target();
        let mut notices = Vec::new();
        let limited = target != self.state.inputs.tau_ref;
        if limited && !self.state.torque_limited {
            notices.push(LimitNotice {
                variable: "tau_ref".into(),
                message: format!(
                    "torque command {:.3} N.m at t = {:.4} s is beyond the torque limit \
                     tau_max = {:.3} N.m: the shaft torque is limited to {:.3} N.m",
                    self.state.inputs.tau_ref, self.state.t, p.tau_max, target
                ),
            });
        }
        self.state.torque_limited = limited;
        self.state.tau = lag_with_rate_limit(self.state.tau, target, p.T_i, p.rate_max, h);
        self.state.t += h;
        Ok(notices)
    }

    fn snapshot(&self) -> DriveState {
        self.state
    }

    fn restore(&mut self, state: &DriveState) {
        self.state = *state;
    }
}

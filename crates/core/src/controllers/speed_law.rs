//! MODEL.md §5's computed-torque speed law as an external controller
//! (docs/coupling.md, `r2r_<machine>_speed_law.fmu`): the plant's own law,
//! [`crate::model::control::computed_torque`], evaluated on measurements.
//!
//! The law reads, per motor roll, the radius `R`, the inertia `J`, the
//! angular speed `omega` and the tensions of the adjacent spans; their rates
//! `dR/dt` and `dJ/dt` follow from `omega` and the roll's geometry exactly
//! as in the plant ([`crate::model::roll`]). Its parameters are the plant's
//! own (`lambda`, `inertia_rate_term`, `friction_eps`, `<roll>.C`,
//! `<roll>.b_v`, the web and winder data), taken from the same machine
//! description and validated by it, so that both sides name them alike.
//!
//! The law is static: the torque at a communication point follows from the
//! inputs there, and the importer holds it over the step. That hold is the
//! only difference from the built-in `control_mode = 1`
//! (`tests/controllers_loop.rs` measures it). [`SpeedLaw::output_rates`]
//! gives the torque's exact time derivative from the inputs' rates, for a
//! master that extrapolates instead (`tests/speed_law_extrapolation.rs`:
//! over coarse steps that is worse than the hold, docs/coupling.md).

use crate::machine::Machine;
use crate::model::roll::Inertia;
use crate::model::scalar::Scalar;
use crate::model::{control, roll};
use num_dual::Dual64;

use super::{check_step, inertia_laws, motor_rolls, Block, BlockError, LimitNotice, LineInputs};

#[derive(Debug, Clone, PartialEq)]
pub struct SpeedLawOutputs {
    /// Motor torque per motor roll (N.m), `<roll>.tau`.
    pub tau: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SpeedLawState {
    pub t: f64,
    pub inputs: LineInputs,
}

#[derive(Debug, Clone)]
pub struct SpeedLaw {
    /// The parameters: those of the plant's machine description that the
    /// law reads.
    machine: Machine,
    /// The inertia law of every roll of `machine`.
    laws: Vec<Inertia>,
    motors: Vec<usize>,
    state: SpeedLawState,
}

impl SpeedLaw {
    /// The law for `machine` (validated as the plant validates it), at time
    /// `t0`, with the inputs of a line at rest at its initial radii.
    pub fn new(machine: Machine, t0: f64) -> Result<SpeedLaw, BlockError> {
        let laws = inertia_laws(&machine)?;
        if !t0.is_finite() {
            return Err(BlockError::InvalidStep("start time must be finite".into()));
        }
        let motors = motor_rolls(&machine);
        let inputs = rest_inputs(&machine, &laws, &motors);
        Ok(SpeedLaw {
            machine,
            laws,
            motors,
            state: SpeedLawState { t: t0, inputs },
        })
    }

    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    /// Web-order indices of the rolls whose torques [`SpeedLaw::outputs`] gives.
    pub fn motors(&self) -> &[usize] {
        &self.motors
    }

    /// Tunable parameters (`lambda`, `<roll>.C`, `<roll>.b_v`): the machine
    /// is validated as a whole and nothing is applied on error.
    pub fn set_machine(&mut self, machine: Machine) -> Result<(), BlockError> {
        let laws = inertia_laws(&machine)?;
        if motor_rolls(&machine) != self.motors || machine.spans.len() != self.machine.spans.len() {
            return Err(BlockError::Invalid(vec![super::field_error(
                "machine",
                "the rolls and spans are fixed for a run",
            )]));
        }
        self.machine = machine;
        self.laws = laws;
        Ok(())
    }

    /// The time derivative of every torque of [`Block::outputs`] when the
    /// inputs move at `rates` (each field the rate of the input of that
    /// name: `v_ref` the rate of `v_ref`, `v_ref_rate` its second derivative,
    /// `rolls[m].omega` the angular acceleration, `T` the tension rates):
    /// the chain rule through the law, exact to rounding (dual numbers).
    /// In process only: the component FMU declares
    /// `maxOutputDerivativeOrder = 0`, because extrapolating the torque with
    /// this rate does not make the loop converge to the built-in law over
    /// the steps that matter (docs/coupling.md).
    pub fn output_rates(&self, rates: &LineInputs) -> Result<Vec<f64>, BlockError> {
        rates
            .validate_rates(&self.machine, &self.motors)
            .map_err(BlockError::Invalid)?;
        let u = &self.state.inputs;
        Ok((0..self.motors.len())
            .map(|m| self.torque(m, Dual64::seeded, u, rates).eps)
            .collect())
    }

    /// MODEL.md §5 for motor `m` (index into [`SpeedLaw::motors`]), every
    /// input `x` of `u` lifted to `lift(x, dx)` with `dx` its entry in `du`.
    fn torque<T: Scalar>(
        &self,
        m: usize,
        lift: impl Fn(f64, f64) -> T,
        u: &LineInputs,
        du: &LineInputs,
    ) -> T {
        let machine = &self.machine;
        let p = &machine.parameters;
        let ns = machine.spans.len();
        let k = self.motors[m];
        let r = &machine.rolls[k];
        let (meas, dmeas) = (&u.rolls[m], &du.rolls[m]);
        let omega = lift(meas.omega, dmeas.omega);
        let radius = lift(meas.R, dmeas.R);
        let dr = roll::radius_rate(r, machine.web.h, omega);
        let tension = |i: usize| lift(u.T[i], du.T[i]);
        let dynamics = control::RollDynamics {
            r: radius,
            dr,
            j: lift(meas.J, dmeas.J),
            dj: roll::inertia_rate(&self.laws[k], machine.web.rho, radius, dr),
            v: radius * omega,
            t_down: if k < ns { tension(k) } else { T::cst(0.0) },
            t_up: if k > 0 { tension(k - 1) } else { T::cst(0.0) },
            friction: roll::friction_torque(r, omega, p.friction_eps),
        };
        control::computed_torque(
            &dynamics,
            lift(u.v_ref, du.v_ref),
            lift(u.v_ref_rate, du.v_ref_rate),
            p.lambda,
            p.inertia_rate_term,
        )
    }

    /// Spans whose tension the law reads (0-based): those next to a motor roll.
    pub fn tension_inputs(&self) -> Vec<usize> {
        adjacent_spans(&self.machine, &self.motors)
    }
}

/// Spans next to any of `motors` (0-based, ascending).
pub fn adjacent_spans(machine: &Machine, motors: &[usize]) -> Vec<usize> {
    let ns = machine.spans.len();
    let mut spans: Vec<usize> = motors
        .iter()
        .flat_map(|&k| [k.checked_sub(1), (k < ns).then_some(k)])
        .flatten()
        .collect();
    spans.sort_unstable();
    spans.dedup();
    spans
}

/// The inputs of the machine at rest in its initial state (MODEL.md §7).
pub(crate) fn rest_inputs(machine: &Machine, laws: &[Inertia], motors: &[usize]) -> LineInputs {
    let p = &machine.parameters;
    LineInputs {
        v_ref: p.v0,
        v_ref_rate: 0.0,
        rolls: motors
            .iter()
            .map(|&k| {
                let r = &machine.rolls[k];
                super::RollMeasurement {
                    omega: p.v0 / r.R0,
                    R: r.R0,
                    J: roll::inertia(&laws[k], machine.web.rho, r.R0),
                }
            })
            .collect(),
        T: vec![p.T_init.max(0.0); machine.spans.len()],
        v_line: p.v0,
        dancers: machine
            .dancers()
            .map(|k| super::DancerMeasurement {
                q: machine.rolls[k].initial_position(),
                qdot: 0.0,
            })
            .collect(),
        T_ind: vec![p.T_init.max(0.0); machine.load_cells().count()],
    }
}

impl Block for SpeedLaw {
    type Inputs = LineInputs;
    type Outputs = SpeedLawOutputs;
    type State = SpeedLawState;

    fn time(&self) -> f64 {
        self.state.t
    }

    fn set_inputs(&mut self, inputs: &LineInputs) -> Result<(), BlockError> {
        inputs
            .validate(&self.machine, &self.motors)
            .map_err(BlockError::Invalid)?;
        self.state.inputs = inputs.clone();
        Ok(())
    }

    /// MODEL.md §5 per motor roll, from the measurements.
    fn outputs(&self) -> SpeedLawOutputs {
        let u = &self.state.inputs;
        let tau = (0..self.motors.len())
            .map(|m| self.torque(m, |x: f64, _| x, u, u))
            .collect();
        SpeedLawOutputs { tau }
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError> {
        check_step(self.state.t, t, h)?;
        self.state.t += h;
        Ok(Vec::new())
    }

    fn snapshot(&self) -> SpeedLawState {
        self.state.clone()
    }

    fn restore(&mut self, state: &SpeedLawState) {
        self.state = state.clone();
    }
}

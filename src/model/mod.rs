//! The coupled model of MODEL.md §1-8: state layout, right-hand side and
//! outputs. Each equation lives in the file named after it:
//! `roll` (§2), `tension` (§3), `string` (§4 grid, boundary sources and
//! boundary control), `control` (§5), `energy` (§4 energy, f1, v*).
//!
//! This module knows nothing of FMI: the FMI layer and the tests drive it
//! through [`crate::simulation::Simulation`].

pub mod control;
pub mod energy;
pub mod layout;
pub mod roll;
pub mod string;
pub mod tension;

pub use layout::{StateKind, StateLayout};

use crate::machine::{FieldError, Machine};
use crate::solver::System;

/// Values of every input, or their rates (same shape).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputValues {
    /// Motor torque per roll, in web order (N.m); ignored for idlers.
    pub tau: Vec<f64>,
    /// Transverse displacement imposed at each span's upstream end (m).
    pub disturbance: Vec<f64>,
    /// Speed set-point / prescribed speed (m/s).
    pub v_ref: f64,
}

impl InputValues {
    pub fn zeros(rolls: usize, spans: usize) -> InputValues {
        InputValues {
            tau: vec![0.0; rolls],
            disturbance: vec![0.0; spans],
            v_ref: 0.0,
        }
    }
}

/// Inputs across one integration interval: `value + rate*(t - t0)`, rate `rate`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputRamp {
    pub t0: f64,
    pub value: InputValues,
    pub rate: InputValues,
}

/// Outputs of one span (FMU.md "Outputs").
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct SpanOutputs {
    pub T: f64,
    pub v: f64,
    pub v_star: f64,
    pub w_25: f64,
    pub w_50: f64,
    pub w_75: f64,
    pub w_probe: f64,
    pub w_50_rel: f64,
    pub E: f64,
    pub f1: f64,
    pub slack: bool,
}

/// Outputs of one roll (FMU.md "Outputs"); `tau_motor` is 0 for idlers.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct RollOutputs {
    pub omega: f64,
    pub theta: f64,
    pub R: f64,
    pub J: f64,
    pub V: f64,
    pub tau_motor: f64,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    pub spans: Vec<SpanOutputs>,
    pub rolls: Vec<RollOutputs>,
}

/// The model of one machine: parameters, state layout, current inputs and
/// the scratch buffers the right-hand side works in (it allocates nothing).
#[derive(Debug, Clone)]
pub struct Model {
    machine: Machine,
    layout: StateLayout,
    inputs: InputRamp,
}

impl Model {
    /// Validates the machine and lays out the state vector.
    pub fn new(machine: Machine) -> Result<Model, Vec<FieldError>> {
        machine.validate()?;
        let layout = StateLayout::new(&machine);
        let inputs = InputRamp {
            t0: 0.0,
            value: InputValues::zeros(machine.rolls.len(), machine.spans.len()),
            rate: InputValues::zeros(machine.rolls.len(), machine.spans.len()),
        };
        Ok(Model {
            machine,
            layout,
            inputs,
        })
    }

    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    /// Write access for the tunable parameters (FMU.md: `control_mode`,
    /// `lambda`, `<roll>.C`, `<roll>.b_v`, `span[i].x_probe`). Anything that
    /// decides the state layout (`n`, gains, the rolls and spans) must not
    /// change here; the caller enforces that.
    pub fn machine_mut(&mut self) -> &mut Machine {
        &mut self.machine
    }

    pub fn layout(&self) -> &StateLayout {
        &self.layout
    }

    pub fn state_len(&self) -> usize {
        self.layout.len()
    }

    /// MODEL.md §7 and §4 initial shape.
    pub fn initial_state(&self, y: &mut [f64]) {
        let _ = y;
    }

    /// Absolute tolerance of every state for relative tolerance `rtol`,
    /// per kind of state and scaled by the machine's own magnitudes.
    pub fn abs_tolerances(&self, rtol: f64) -> Vec<f64> {
        vec![rtol; self.state_len()]
    }

    pub fn inputs(&self) -> &InputRamp {
        &self.inputs
    }

    pub fn set_inputs(&mut self, ramp: InputRamp) {
        self.inputs = ramp;
    }

    /// Every output at time `t` for state `y`.
    pub fn outputs(&mut self, t: f64, y: &[f64], out: &mut Outputs) {
        let _ = (t, y, out);
    }

    /// Distance of the nearest winder from the end of the run (m):
    /// `R - (Rc - CORE_RADIUS_MARGIN)`, minimum over winders. The run ends
    /// when it reaches 0 (MODEL.md §8).
    pub fn end_of_web(&self, y: &[f64]) -> f64 {
        let _ = y;
        f64::INFINITY
    }

    /// The winder (0-based roll index) whose radius is at or below its end
    /// of run, if any (MODEL.md §8).
    pub fn winder_at_core(&self, y: &[f64]) -> Option<usize> {
        let _ = y;
        None
    }
}

impl System for Model {
    fn len(&self) -> usize {
        self.state_len()
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let _ = (t, y);
        dy.fill(0.0);
    }
}

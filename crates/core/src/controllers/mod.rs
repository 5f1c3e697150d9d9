//! Controller and drive models for closed loops around the plant
//! (docs/coupling.md): the computed-torque speed law of MODEL.md §5 as an
//! external controller ([`speed_law`]), decentralised tension PI control
//! ([`tension_pi`], built on the discrete PI of [`pi`]) and a motor drive
//! ([`drive`]).
//!
//! Like [`crate::model`], nothing here knows FMI. Every model has the same
//! shape, the [`Block`] trait, so that one co-simulation wrapper can serve
//! all of them: a parameter struct validated as a whole (every invalid field
//! named, [`FieldError`]), an input struct, an output struct computed from
//! the inputs and the state at the current time, a state that can be
//! snapshotted, and `step(t, h)`, which advances the state over one
//! communication step with the inputs held (zero-order hold, as an importer
//! without input derivatives gives them).

pub mod drive;
pub mod pi;
pub mod rows;
pub mod speed_law;
pub mod tension_pi;
pub mod winder;
pub mod winder_rows;

use crate::machine::{FieldError, Machine};
use crate::model::roll::Inertia;
use crate::model::Outputs;

/// Web-order indices of the rolls with a motor (unwinder, rewinder, driven
/// rolls): the rolls a controller gives a torque, in the order of every
/// per-motor vector here.
pub fn motor_rolls(machine: &Machine) -> Vec<usize> {
    (0..machine.rolls.len())
        .filter(|&k| machine.rolls[k].kind.has_motor())
        .collect()
}

/// What a controller measures of one motor roll: the plant's outputs
/// `<roll>.omega`, `<roll>.R`, `<roll>.J` (FMU.md).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct RollMeasurement {
    pub omega: f64,
    pub R: f64,
    pub J: f64,
}

/// The inputs of a line controller: the speed reference and the plant's
/// measurements (docs/coupling.md).
#[derive(Debug, Clone, PartialEq, Default)]
#[allow(non_snake_case)]
pub struct LineInputs {
    /// Line speed reference (m/s) and its rate (m/s2).
    pub v_ref: f64,
    pub v_ref_rate: f64,
    /// One per motor roll, in the order of [`motor_rolls`].
    pub rolls: Vec<RollMeasurement>,
    /// Tension of every span `span[i].T` (N), in web order; a controller
    /// reads only the spans next to its motor rolls.
    pub T: Vec<f64>,
    /// Measured line speed `v_line` (m/s, an idler's surface speed
    /// `<idler>.V`): the tension PI's diameter estimator reads it.
    pub v_line: f64,
    /// One per dancer (`Machine::dancers`): `<dancer>.q`, `<dancer>.qdot`.
    pub dancers: Vec<DancerMeasurement>,
    /// One per load cell (`Machine::load_cells`): `<roll>.T_ind` (N).
    pub T_ind: Vec<f64>,
}

/// What a controller measures of one dancer (LINES.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DancerMeasurement {
    pub q: f64,
    pub qdot: f64,
}

impl LineInputs {
    /// A line controller's inputs from the plant's outputs (the measurements
    /// a master feeds back, docs/coupling.md: each motor roll's `omega`, `R`,
    /// `J` and every span's `T`) and the speed reference. Given the plant's
    /// output rates instead, it gives the inputs' rates. `motors` are
    /// [`motor_rolls`] of the machine whose outputs `out` are.
    pub fn from_outputs(
        out: &Outputs,
        motors: &[usize],
        v_ref: f64,
        v_ref_rate: f64,
    ) -> LineInputs {
        LineInputs {
            v_ref,
            v_ref_rate,
            rolls: motors
                .iter()
                .map(|&k| RollMeasurement {
                    omega: out.rolls[k].omega,
                    R: out.rolls[k].R,
                    J: out.rolls[k].J,
                })
                .collect(),
            T: out.spans.iter().map(|s| s.T).collect(),
            // The reference until `with_line_speed` names a roll to read.
            v_line: v_ref,
            dancers: out
                .dancers
                .iter()
                .map(|d| DancerMeasurement {
                    q: d.q,
                    qdot: d.qdot,
                })
                .collect(),
            T_ind: out.load_cells.iter().map(|c| c.T_ind).collect(),
        }
    }

    /// The same with `v_line` the surface speed of `roll` (web order).
    pub fn with_line_speed(mut self, out: &Outputs, roll: usize) -> LineInputs {
        if let Some(r) = out.rolls.get(roll) {
            self.v_line = r.V;
        }
        self
    }

    /// Every value its row refuses (`rows::line_inputs`: finite, radius
    /// and inertia > 0), named as in docs/coupling.md; the shape first.
    pub(crate) fn validate(
        &self,
        machine: &Machine,
        motors: &[usize],
    ) -> Result<(), Vec<FieldError>> {
        let mut errs = Vec::new();
        require_len(&mut errs, "rolls", self.rolls.len(), motors.len());
        require_len(&mut errs, "span[i].T", self.T.len(), machine.spans.len());
        if errs.is_empty() {
            let rows: rows::LineInputRows<(), ()> = rows::line_inputs();
            errs = rows::check_rows(
                &rows.groups(),
                None,
                Some(self),
                Some(machine),
                motors,
                rows::items(machine, motors),
            );
        }
        all_valid(errs)
    }

    /// Rates of the inputs (same shape, no sign rules): every value finite,
    /// named `der(<input>)`.
    pub(crate) fn validate_rates(
        &self,
        machine: &Machine,
        motors: &[usize],
    ) -> Result<(), Vec<FieldError>> {
        let mut errs = Vec::new();
        require_finite(&mut errs, &[self.v_ref], |_| "der(v_ref)".into());
        require_finite(&mut errs, &[self.v_ref_rate], |_| "der(v_ref_rate)".into());
        require_len(&mut errs, "rolls", self.rolls.len(), motors.len());
        require_len(&mut errs, "span[i].T", self.T.len(), machine.spans.len());
        for (m, &k) in self.rolls.iter().zip(motors) {
            let name = &machine.rolls[k].name;
            for (field, v) in [("omega", m.omega), ("R", m.R), ("J", m.J)] {
                require_finite(&mut errs, &[v], |_| format!("der({name}.{field})"));
            }
        }
        require_finite(&mut errs, &self.T, |i| {
            format!("der({}.T)", Machine::span_name(i))
        });
        all_valid(errs)
    }
}

/// `Ok` when no field was found invalid.
pub(crate) fn all_valid(errs: Vec<FieldError>) -> Result<(), Vec<FieldError>> {
    if errs.is_empty() {
        Ok(())
    } else {
        Err(errs)
    }
}

/// The start of an episode the importer should hear about (logged once per
/// episode and returned as a warning, like the plant's slack notices).
#[derive(Debug, Clone, PartialEq)]
pub struct LimitNotice {
    /// The variable whose limit is reached, as docs/coupling.md names it.
    pub variable: String,
    /// What happened, with the numbers a reader needs.
    pub message: String,
}

/// Why a step or an input was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum BlockError {
    /// Invalid parameters or inputs, each named with its reason.
    Invalid(Vec<FieldError>),
    /// `t` is not the block's time, or `h` is not a positive finite number.
    InvalidStep(String),
}

impl std::fmt::Display for BlockError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BlockError::Invalid(errs) => {
                let parts: Vec<String> = errs.iter().map(|e| e.to_string()).collect();
                write!(f, "{}", parts.join("; "))
            }
            BlockError::InvalidStep(m) => write!(f, "invalid communication step: {m}"),
        }
    }
}

impl std::error::Error for BlockError {}

/// One controller or drive, as a co-simulation slave sees it.
pub trait Block {
    type Inputs;
    type Outputs;
    type State: Clone;

    /// Current time of the block.
    fn time(&self) -> f64;
    /// Inputs from now on (held over the next step). Refused as a whole, with
    /// every bad field named, if any value is not finite or out of range.
    fn set_inputs(&mut self, inputs: &Self::Inputs) -> Result<(), BlockError>;
    /// Outputs at the current time for the current inputs and state.
    fn outputs(&self) -> Self::Outputs;
    /// Advances the state from `t` (which must be the block's time) to `t + h`
    /// with the inputs held; returns the limit episodes that began.
    fn step(&mut self, t: f64, h: f64) -> Result<Vec<LimitNotice>, BlockError>;
    fn snapshot(&self) -> Self::State;
    fn restore(&mut self, state: &Self::State);
}

/// Checks `step(t, h)` against the block's own time `now`, accepting an
/// importer's `n*h` round-off of `1e-9*max(1, |t|)` as FMU.md does.
pub(crate) fn check_step(now: f64, t: f64, h: f64) -> Result<(), BlockError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(BlockError::InvalidStep(format!(
            "step size {h} must be finite and > 0"
        )));
    }
    if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
        return Err(BlockError::InvalidStep(format!(
            "communication point {t} is not the block's time {now}"
        )));
    }
    Ok(())
}

/// Collects a [`FieldError`] for every value in `values` that is not finite,
/// named `name(k)`.
pub(crate) fn require_finite(
    errs: &mut Vec<FieldError>,
    values: &[f64],
    name: impl Fn(usize) -> String,
) {
    for (k, v) in values.iter().enumerate() {
        if !v.is_finite() {
            errs.push(FieldError {
                field: name(k),
                reason: format!("must be finite (got {v})"),
            });
        }
    }
}

/// A [`FieldError`] for `field` with `reason`.
/// The inertia law of every roll (MODEL.md §2) of `machine`, which is
/// validated first as the plant validates it.
pub(crate) fn inertia_laws(machine: &Machine) -> Result<Vec<Inertia>, BlockError> {
    machine.validate().map_err(|e| BlockError::Invalid(e.0))?;
    machine
        .rolls
        .iter()
        .map(|r| {
            Inertia::of(r).ok_or_else(|| {
                BlockError::Invalid(vec![field_error(
                    format!("{}.J_roll", r.name),
                    "the roll has no inertia",
                )])
            })
        })
        .collect()
}

pub(crate) fn field_error(field: impl Into<String>, reason: impl Into<String>) -> FieldError {
    FieldError {
        field: field.into(),
        reason: reason.into(),
    }
}

/// Checks that a vector input has one value per item.
pub(crate) fn require_len(errs: &mut Vec<FieldError>, field: &str, got: usize, expected: usize) {
    if got != expected {
        errs.push(field_error(
            field,
            format!("needs {expected} values, got {got}"),
        ));
    }
}

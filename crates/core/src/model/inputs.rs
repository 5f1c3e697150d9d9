//! The model's inputs (FMU.md's torques, disturbances, `v_ref`, loads and
//! their rates) as ramps over an integration interval, and how the model
//! takes them: shaped for its machine or refused, copied in place step
//! after step, and compared bit for bit with the ones it has.

use super::{start_inputs, Model};

/// Values of every input, or their rates (same shape).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputValues {
    /// Motor torque per roll, in web order (N.m); ignored for idlers.
    pub tau: Vec<f64>,
    /// Transverse displacement imposed at each span's upstream end (m).
    pub disturbance: Vec<f64>,
    /// Speed set-point / prescribed speed (m/s).
    pub v_ref: f64,
    /// Rate of each span's disturbance given as a value (m/s), added to the
    /// rate of `disturbance`: Model Exchange has no input derivatives, so an
    /// importer feeding a moving disturbance gives its rate here.
    pub disturbance_rate: Vec<f64>,
    /// Rate of `v_ref` given as a value (m/s2), added to the rate of
    /// `v_ref` (the speed law's feed-forward, MODEL.md §5).
    pub v_ref_rate: f64,
    /// Loading force or torque per roll, in web order (LINES.md §2: the
    /// input `<dancer>.F` or `<dancer>.tau`); read only for dancers.
    pub load: Vec<f64>,
}

impl InputValues {
    pub fn zeros(rolls: usize, spans: usize) -> InputValues {
        InputValues {
            tau: vec![0.0; rolls],
            disturbance: vec![0.0; spans],
            v_ref: 0.0,
            disturbance_rate: vec![0.0; spans],
            v_ref_rate: 0.0,
            load: vec![0.0; rolls],
        }
    }

    /// Whether the vectors fit a machine of `rolls` rolls and `spans` spans.
    pub fn fits(&self, rolls: usize, spans: usize) -> bool {
        self.tau.len() == rolls
            && self.disturbance.len() == spans
            && self.disturbance_rate.len() == spans
            && self.load.len() == rolls
    }

    /// Becomes a copy of `other` in its own vectors (`Vec::clone_from`):
    /// no allocation when the shapes agree, as they do step after step.
    pub fn copy_from(&mut self, other: &InputValues) {
        // Destructured, so that a new field cannot be forgotten here.
        let InputValues {
            tau,
            disturbance,
            v_ref,
            disturbance_rate,
            v_ref_rate,
            load,
        } = other;
        self.tau.clone_from(tau);
        self.disturbance.clone_from(disturbance);
        self.v_ref = *v_ref;
        self.disturbance_rate.clone_from(disturbance_rate);
        self.v_ref_rate = *v_ref_rate;
        self.load.clone_from(load);
    }

    /// Every value set to 0, the shape kept.
    pub fn clear(&mut self) {
        let InputValues {
            tau,
            disturbance,
            v_ref,
            disturbance_rate,
            v_ref_rate,
            load,
        } = self;
        for v in [tau, disturbance, disturbance_rate, load] {
            v.fill(0.0);
        }
        (*v_ref, *v_ref_rate) = (0.0, 0.0);
    }

    /// Every value, for finiteness checks.
    pub fn all(&self) -> impl Iterator<Item = &f64> {
        self.tau
            .iter()
            .chain(&self.disturbance)
            .chain(&self.disturbance_rate)
            .chain(&self.load)
            .chain([&self.v_ref, &self.v_ref_rate])
    }
}

/// Inputs across one integration interval: `value + rate*(t - t0)`, rate `rate`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputRamp {
    pub t0: f64,
    pub value: InputValues,
    pub rate: InputValues,
}

/// Value at `t` of input `k` of a ramp: `value + rate*(t - t0)`, and its rate.
/// `k` is in range: [`Model::set_inputs`] refuses inputs of another shape.
pub(super) fn ramp(values: &[f64], rates: &[f64], k: usize, dt: f64) -> (f64, f64) {
    (values[k] + rates[k] * dt, rates[k])
}

/// Inputs shaped for another machine than the model's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputShapeError {
    /// Torques expected (one per roll).
    pub rolls: usize,
    /// Disturbances expected (one per span).
    pub spans: usize,
}

impl std::fmt::Display for InputShapeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "inputs of another machine: {} torques and {} disturbances expected",
            self.rolls, self.spans
        )
    }
}

impl std::error::Error for InputShapeError {}

impl Model {
    /// The inputs over the current interval.
    pub fn inputs(&self) -> &InputRamp {
        &self.inputs
    }

    /// The start inputs ([`start_inputs`]: holding torques, `v_ref = v0`)
    /// held from `t0` on; shaped by the machine itself, so never refused.
    pub fn hold_start_inputs(&mut self, t0: f64) {
        let (nr, ns) = (self.machine.rolls.len(), self.machine.spans.len());
        self.inputs = InputRamp {
            t0,
            value: start_inputs(&self.machine),
            rate: InputValues::zeros(nr, ns),
        };
    }

    /// Replaces the inputs, refusing values or rates shaped for another
    /// machine (one torque per roll, one disturbance per span), so the
    /// evaluation reads every input it needs and never a default.
    pub fn set_inputs(&mut self, ramp: InputRamp) -> Result<(), InputShapeError> {
        let (rolls, spans) = (self.machine.rolls.len(), self.machine.spans.len());
        if !(ramp.value.fits(rolls, spans) && ramp.rate.fits(rolls, spans)) {
            return Err(InputShapeError { rolls, spans });
        }
        self.inputs = ramp;
        Ok(())
    }

    /// [`Model::set_inputs`] of the ramp `(t0, value, rate)` copied into the
    /// model's own vectors (no allocation, for a step loop), returning
    /// [`Model::inputs_agree_at_start`] of it.
    pub fn copy_inputs(
        &mut self,
        t0: f64,
        value: &InputValues,
        rate: &InputValues,
    ) -> Result<bool, InputShapeError> {
        let (rolls, spans) = (self.machine.rolls.len(), self.machine.spans.len());
        if !(value.fits(rolls, spans) && rate.fits(rolls, spans)) {
            return Err(InputShapeError { rolls, spans });
        }
        let unchanged = self.inputs_agree_at(t0, value, rate);
        self.inputs.t0 = t0;
        self.inputs.value.copy_from(value);
        self.inputs.rate.copy_from(rate);
        Ok(unchanged)
    }

    /// Whether `ramp` gives every input, at its start time `ramp.t0`, the
    /// same value and rate, bit for bit, as the current inputs do there: the
    /// right-hand side at that time is then unchanged. The values are formed
    /// as the evaluation forms them (`value + rate*(t - t0)`), so "the same"
    /// is exact. Inputs of another shape never agree.
    pub fn inputs_agree_at_start(&self, ramp: &InputRamp) -> bool {
        self.inputs_agree_at(ramp.t0, &ramp.value, &ramp.rate)
    }

    /// [`Model::inputs_agree_at_start`] of the ramp `(t0, value, rate)`.
    fn inputs_agree_at(&self, t0: f64, nv: &InputValues, nr: &InputValues) -> bool {
        let old = &self.inputs;
        // The new ramp's `t - t0` at its own start is +0 (t0 is finite).
        let (dt_old, dt_new) = (t0 - old.t0, 0.0);
        let same = |v_new: f64, r_new: f64, v_old: f64, r_old: f64| {
            (v_new + r_new * dt_new).to_bits() == (v_old + r_old * dt_old).to_bits()
                && r_new.to_bits() == r_old.to_bits()
        };
        let all_same = |new_v: &[f64], new_r: &[f64], old_v: &[f64], old_r: &[f64]| {
            let n = old_v.len();
            new_v.len() == n
                && new_r.len() == n
                && old_r.len() == n
                && (0..n).all(|k| same(new_v[k], new_r[k], old_v[k], old_r[k]))
        };
        let (ov, or) = (&old.value, &old.rate);
        same(nv.v_ref, nr.v_ref, ov.v_ref, or.v_ref)
            && all_same(&nv.tau, &nr.tau, &ov.tau, &or.tau)
            && all_same(
                &nv.disturbance,
                &nr.disturbance,
                &ov.disturbance,
                &or.disturbance,
            )
            && same(nv.v_ref_rate, nr.v_ref_rate, ov.v_ref_rate, or.v_ref_rate)
            && all_same(
                &nv.disturbance_rate,
                &nr.disturbance_rate,
                &ov.disturbance_rate,
                &or.disturbance_rate,
            )
            && all_same(&nv.load, &nr.load, &ov.load, &or.load)
    }

    /// `v_ref` at time `t` and its rate (the input derivative plus the
    /// input `v_ref_rate`, as the speed law reads it).
    pub fn v_ref(&self, t: f64) -> (f64, f64) {
        let i = &self.inputs;
        let dt = t - i.t0;
        (
            i.value.v_ref + i.rate.v_ref * dt,
            i.rate.v_ref + (i.value.v_ref_rate + i.rate.v_ref_rate * dt),
        )
    }
}

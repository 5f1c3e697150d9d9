//! fmi2GetReal/Integer/Boolean and fmi2SetReal/Integer/Boolean of an
//! instance: values by value reference, read from the parameters, the
//! inputs, the core's outputs (or before the run the initial state's) and
//! states, and written all or nothing after every value is checked against
//! its row and the state.

use super::{Instance, Phase, ERROR, OK};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::machine::FieldError;
use r2r_core::model::{InputRamp, InputValues, Model, Outputs};
use r2r_interface::{
    input_slot, read_input, Binding, Causality, Value, VarType, Variability, Variable,
};

impl Instance {
    pub(crate) fn lookup(&self, fname: &str, vr: u32, ty: VarType) -> Result<&Variable, String> {
        let v = self
            .table
            .get(vr)
            .ok_or_else(|| format!("{fname}: unknown value reference {vr}"))?;
        if v.ty != ty {
            return Err(wrong_type(fname, vr, v, ty.name()));
        }
        Ok(v)
    }

    /// Outputs at the current time for the current inputs and parameters:
    /// from the core, or before it exists from the initial state. A free
    /// function of the fields it needs, so that the table can read them
    /// beside it.
    fn outputs<'a>(
        phase: &'a mut Phase,
        t: f64,
        inputs: &InputValues,
        rates: &InputValues,
    ) -> Result<&'a Outputs, String> {
        match phase {
            Phase::Running(sim) => Ok(sim.outputs()),
            Phase::Exchange(ex) => Ok(ex.outputs()),
            Phase::Setup { machine, preview } => {
                if preview.is_none() {
                    let mut model = Model::new(machine.clone())
                        .map_err(|errs| format!("outputs cannot be computed: {errs}"))?;
                    let mut y = vec![0.0; model.state_len()];
                    model.initial_state(&mut y);
                    model
                        .set_inputs(InputRamp {
                            t0: t,
                            value: inputs.clone(),
                            rate: rates.clone(),
                        })
                        .map_err(|e| format!("outputs cannot be computed: {e}"))?;
                    let mut out = Outputs::default();
                    model.outputs(t, &y, &mut out);
                    *preview = Some(out);
                }
                preview
                    .as_ref()
                    .ok_or_else(|| "outputs unavailable".to_string())
            }
        }
    }

    /// Values of `vrs`, all of type `ty`.
    pub fn get(&mut self, fname: &str, vrs: &[u32], ty: VarType) -> Result<Vec<Value>, fmi2Status> {
        if self.component.is_some() {
            return crate::hosted::get(self, fname, vrs, ty);
        }
        let mut bindings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.lookup(fname, vr, ty) {
                Ok(v) => bindings.push((v.causality, v.binding)),
                Err(msg) => return Err(self.error(&msg)),
            }
        }
        let mut values = Vec::with_capacity(vrs.len());
        for (causality, binding) in bindings {
            let value = match (causality, binding) {
                (Causality::Parameter, Binding::Parameter(p)) => self.machine().parameter(p),
                (Causality::Parameter, _) => None,
                (Causality::Input, _) => read_input(&self.inputs, binding).map(Value::Real),
                (Causality::Output, _) => match Instance::outputs(
                    &mut self.phase,
                    self.start_time,
                    &self.inputs,
                    &self.rates,
                ) {
                    Ok(out) => self.table.read_output(out, binding),
                    Err(msg) => return Err(self.error(&format!("{fname}: {msg}"))),
                },
                (Causality::Local, _) => match self.local_value(binding) {
                    Ok(x) => Some(Value::Real(x)),
                    Err(msg) => return Err(self.error(&format!("{fname}: {msg}"))),
                },
            };
            match value {
                Some(v) => values.push(v),
                None => {
                    return Err(self.error(&format!("{fname}: internal: no value for {binding:?}")))
                }
            }
        }
        Ok(values)
    }

    /// Why `value` may not be written to `v` now, or None.
    fn refuse_write(&self, fname: &str, v: &Variable, value: &Value) -> Option<String> {
        let name = &v.name;
        if v.causality == Causality::Output {
            return Some(format!("{fname}: {name} is an output and cannot be set"));
        }
        if v.causality == Causality::Local {
            return Some(format!(
                "{fname}: {name} is a continuous state or derivative; states are set with {} (Model Exchange)",
                self.api.set_continuous_states
            ));
        }
        if v.variability == Variability::Fixed && self.state.initialized() {
            return Some(format!(
                "{fname}: {name} is a fixed parameter and cannot be set after {}",
                self.api.exit_initialization_mode
            ));
        }
        let x = match *value {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(_) => return None,
        };
        if !x.is_finite() {
            return Some(format!(
                "{fname}: {name} = {x} refused: the value is not finite"
            ));
        }
        // The range is the row's (parameters) or none (inputs). The refused
        // value is printed exactly (`{x}`, not numbers::Short): rounded, it
        // could read as the very bound it breaks.
        v.range
            .violation(x)
            .map(|why| format!("{fname}: {name} = {x} is out of range: {why}"))
    }

    /// Writes `values` to `vrs`: everything is checked first, and on any
    /// refusal nothing is applied.
    pub fn set(&mut self, fname: &str, vrs: &[u32], values: &[Value], ty: VarType) -> fmi2Status {
        if self.component.is_some() {
            return crate::hosted::set(self, fname, vrs, values, ty);
        }
        let mut refusals = Vec::new();
        let mut targets = Vec::with_capacity(vrs.len());
        for (&vr, value) in vrs.iter().zip(values) {
            match self.lookup(fname, vr, ty) {
                Ok(v) => match self.refuse_write(fname, v, value) {
                    Some(msg) => refusals.push(msg),
                    None => targets.push((v.causality, v.binding)),
                },
                Err(msg) => refusals.push(msg),
            }
        }
        if !refusals.is_empty() {
            for msg in &refusals {
                self.error(msg);
            }
            if refusals.len() < vrs.len() {
                self.error(&format!("{fname}: nothing of this call was applied"));
            }
            return ERROR;
        }
        // Parameters of a running core are all or nothing too: tried on a
        // copy first (tunable parameters are a handful, the copy is cheap).
        let running = match &self.phase {
            Phase::Running(sim) => Some(sim.model()),
            Phase::Exchange(ex) => Some(ex.model()),
            Phase::Setup { .. } => None,
        };
        if let Some(model) = running {
            let mut trial = model.clone();
            for ((_, binding), value) in targets.iter().zip(values) {
                if let Binding::Parameter(p) = binding {
                    if let Err(errs) = trial.set_parameter(*p, *value) {
                        return self.log_field_errors(fname, &errs);
                    }
                }
            }
        }
        for ((_, binding), value) in targets.into_iter().zip(values) {
            if let Err(errs) = self.apply(binding, *value) {
                return self.log_field_errors(fname, &errs);
            }
        }
        self.inputs_changed();
        OK
    }

    /// Writes one checked value: a parameter into the one machine (the
    /// setup's, or the running core's through its validating setter), an
    /// input into the inputs.
    fn apply(&mut self, binding: Binding, value: Value) -> Result<(), Vec<FieldError>> {
        match (binding, &mut self.phase) {
            (Binding::Parameter(p), Phase::Setup { machine, .. }) => {
                machine.set_parameter(p, value).map_err(|e| vec![e])
            }
            (Binding::Parameter(p), Phase::Running(sim)) => {
                sim.set_parameter(p, value).map_err(|e| e.0)
            }
            (Binding::Parameter(p), Phase::Exchange(ex)) => {
                ex.set_parameter(p, value).map_err(|e| e.0)
            }
            (b, _) => {
                if let (Some(slot), Value::Real(x)) = (input_slot(&mut self.inputs, b), value) {
                    *slot = x;
                }
                Ok(())
            }
        }
    }

    /// fmi2Get/SetString: this FMU has no String variables.
    pub fn no_strings(&self, fname: &str, vrs: &[u32]) -> fmi2Status {
        for &vr in vrs {
            let msg = match self.table.get(vr) {
                Some(v) => wrong_type(fname, vr, v, "String"),
                None => format!("{fname}: unknown value reference {vr}"),
            };
            self.error(&msg);
        }
        if vrs.is_empty() {
            OK
        } else {
            ERROR
        }
    }
}

/// The refusal of `v` (at `vr`) read or written as a `wanted`.
pub(crate) fn wrong_type(fname: &str, vr: u32, v: &Variable, wanted: &str) -> String {
    format!(
        "{fname}: value reference {vr} ({}) is a {}, not a {wanted}",
        v.name,
        v.ty.name()
    )
}

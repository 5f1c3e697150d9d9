//! fmi2GetDirectionalDerivative, exact: the model's own equations on
//! forward-mode dual numbers (`Model::rhs_jvp`, `Model::outputs_jvp`, see
//! `r2r_core::model::derivatives`), one evaluation per call. Knowns are the
//! continuous states (Model Exchange) and the Real inputs; unknowns are the
//! state derivatives (Model Exchange) and the Real outputs.

use super::{Instance, Kind, Phase, OK};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::model::{Direction, Model, Outputs, SpanProfile};
use r2r_interface::{input_slot, Binding, Causality, Value, VarType};

impl Instance {
    /// The model at the current point: (model, time, states).
    pub(crate) fn model_here(&self) -> Result<(Model, f64, Vec<f64>), String> {
        match &self.phase {
            Phase::Exchange(ex) => Ok((ex.model().clone(), ex.time(), ex.states().to_vec())),
            Phase::Running(sim) => Ok((sim.model().clone(), sim.time(), sim.state().to_vec())),
            Phase::Setup { .. } => {
                let (model, y) = self.setup_model()?;
                Ok((model, self.start_time, y))
            }
        }
    }

    /// The model here and the direction of the knowns `knowns` (value
    /// references) seeded with `dv_known`, or the refusal (logged).
    fn known_direction(
        &mut self,
        knowns: &[u32],
        dv_known: &[f64],
    ) -> Result<(Model, f64, Vec<f64>, Direction), fmi2Status> {
        let f = self.api.directional_derivative;
        let (model, t, y) = match self.model_here() {
            Ok(m) => m,
            Err(msg) => return Err(self.error(&format!("{f}: {msg}"))),
        };
        let me = self.kind == Kind::ModelExchange;
        let mut dir = model.zero_direction();
        for (&vr, &dv) in knowns.iter().zip(dv_known) {
            let v = match self.table.get(vr) {
                Some(v) if v.ty == VarType::Real => v,
                _ => {
                    return Err(self.error(&format!(
                        "{f}: known value reference {vr} is not a Real variable of this FMU"
                    )))
                }
            };
            if !dv.is_finite() {
                return Err(
                    self.error(&format!("{f}: dvKnown for {} = {dv} is not finite", v.name))
                );
            }
            match v.binding {
                Binding::State(j) if me && j < dir.states.len() => dir.states[j] += dv,
                Binding::Input(..) => {
                    if let Some(slot) = input_slot(&mut dir.inputs, v.binding) {
                        *slot += dv;
                    }
                }
                _ => {
                    return Err(self.error(&format!(
                        "{f}: {} is not a known: knowns are the inputs{}",
                        v.name,
                        if me {
                            " and the continuous states"
                        } else {
                            " (Co-Simulation)"
                        }
                    )))
                }
            }
        }
        Ok((model, t, y, dir))
    }

    /// Every span's profile's directional derivative along the knowns
    /// (the FMI 3.0 arrays' derivatives; the knowns as for
    /// [`Instance::directional_derivative`]).
    pub fn profiles_directional(
        &mut self,
        knowns: &[u32],
        dv_known: &[f64],
    ) -> Result<Vec<SpanProfile>, fmi2Status> {
        let (mut model, t, y, dir) = self.known_direction(knowns, dv_known)?;
        Ok(model.span_profiles_jvp(t, &y, &dir).1)
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> fmi2Status {
        let f = self.api.directional_derivative;
        let me = self.kind == Kind::ModelExchange;
        let (mut model, t, y, dir) = match self.known_direction(knowns, dv_known) {
            Ok(d) => d,
            Err(s) => return s,
        };
        let mut need_rhs = false;
        let mut need_outputs = false;
        for &vr in unknowns {
            match self.table.get(vr) {
                Some(v) if me && matches!(v.binding, Binding::Derivative(_)) => need_rhs = true,
                Some(v) if v.causality == Causality::Output && v.ty == VarType::Real => {
                    need_outputs = true
                }
                Some(v) => {
                    return self.error(&format!(
                        "{f}: {} is not an unknown: unknowns are the Real outputs{}",
                        v.name,
                        if me {
                            " and the state derivatives"
                        } else {
                            " (Co-Simulation)"
                        }
                    ))
                }
                None => {
                    return self.error(&format!("{f}: unknown value reference {vr}"));
                }
            }
        }
        let n = y.len();
        let (mut dy, mut jvp) = (vec![0.0; n], vec![0.0; n]);
        if need_rhs {
            model.rhs_jvp(t, &y, &dir, &mut dy, &mut jvp);
        }
        let (mut out, mut d_out) = (Outputs::default(), Outputs::default());
        if need_outputs {
            model.outputs_jvp(t, &y, &dir, &mut out, &mut d_out);
        }
        for (slot, &vr) in dv_unknown.iter_mut().zip(unknowns) {
            let Some(v) = self.table.get(vr) else {
                continue;
            };
            *slot = match v.binding {
                Binding::Derivative(j) => jvp.get(j).copied().unwrap_or(0.0),
                b => match self.table.read_output(&d_out, b) {
                    Some(Value::Real(x)) => x,
                    _ => return self.error(&format!("{f}: internal: no derivative of {}", v.name)),
                },
            };
        }
        OK
    }
}

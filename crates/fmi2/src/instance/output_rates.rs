//! fmi2GetRealOutputDerivatives (Co-Simulation): the exact first time
//! derivative of Real outputs at the current communication point,
//! `Simulation::output_rates` (one dual evaluation along the state rate and
//! the inputs' rates). The order it gives is the interface's
//! `OUTPUT_DERIVATIVE_ORDER`, which the XML declares as
//! `maxOutputDerivativeOrder`; the component FMUs declare 0 and refuse.
//!
//! The rate is that of the values fmi2GetReal returns now: with the inputs
//! the core holds and their rates (after fmi2DoStep, the step's ramp
//! continued; after fmi2SetReal or fmi2SetRealInputDerivatives, the values
//! and rates set for the next step). Where an output is piecewise (a span's
//! tension at zero when slack, `f1` at 0, `v_star` = |v|/c at v = 0) it is
//! the rate of the branch the value was computed on: one-sided at the switch.

use super::{Instance, Phase, OK};
use fmi_sys::fmi2::fmi2Status;
use r2r_core::model::SpanProfile;
use r2r_interface::{Causality, Value, VarType, OUTPUT_DERIVATIVE_ORDER};

impl Instance {
    /// Writes the derivative of order `orders[i]` of output `vrs[i]` into
    /// `values[i]`; on any refusal every refused entry is logged and nothing
    /// is written.
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> fmi2Status {
        let f = self.api.output_derivatives;
        if self.component.is_some() {
            return self.error(&format!(
                "{f}: not provided by this component FMU (maxOutputDerivativeOrder = 0)"
            ));
        }
        let mut refusals = Vec::new();
        let mut bindings = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let Some(v) = self.table.get(vr) else {
                refusals.push(format!("{f}: unknown value reference {vr}"));
                continue;
            };
            let name = &v.name;
            if v.causality != Causality::Output {
                refusals.push(format!(
                    "{f}: {name} is not an output; derivatives are given for outputs only"
                ));
            } else if v.ty != VarType::Real {
                refusals.push(format!(
                    "{f}: {name} is a {} output; derivatives are given for Real outputs only",
                    v.ty.name()
                ));
            } else if !(1..=OUTPUT_DERIVATIVE_ORDER).contains(&order) {
                refusals.push(format!(
                    "{f}: {name}: derivative order {order} refused; this FMU gives order 1 only (maxOutputDerivativeOrder = {OUTPUT_DERIVATIVE_ORDER})"
                ));
            } else {
                bindings.push(v.binding);
            }
        }
        if !refusals.is_empty() {
            for msg in &refusals {
                self.error(msg);
            }
            return super::ERROR;
        }
        // The state machine admits this call only after initialization
        // (StepComplete, StepFailed, Terminated, Error); an error during
        // fmi2ExitInitializationMode leaves no run to differentiate.
        let Phase::Running(sim) = &mut self.phase else {
            return self.error(&format!(
                "{f}: there is no run yet ({} did not succeed)",
                self.api.exit_initialization_mode
            ));
        };
        let rates = sim.output_rates();
        for (slot, binding) in values.iter_mut().zip(bindings) {
            match self.table.read_output(&rates, binding) {
                Some(Value::Real(x)) => *slot = x,
                _ => return self.error(&format!("{f}: internal: no rate for {binding:?}")),
            }
        }
        OK
    }

    /// Every span's profile's first time derivative now, as
    /// [`Instance::output_derivatives`] takes the outputs' (the FMI 3.0
    /// arrays' fmi3GetOutputDerivatives): `Model::span_profile_rates`.
    pub fn span_profile_rates(&mut self) -> Result<Vec<SpanProfile>, fmi2Status> {
        let f = self.api.output_derivatives;
        let Phase::Running(sim) = &self.phase else {
            return Err(self.error(&format!(
                "{f}: there is no run yet ({} did not succeed)",
                self.api.exit_initialization_mode
            )));
        };
        let mut model = sim.model().clone();
        Ok(model.span_profile_rates(sim.time(), sim.state()))
    }
}

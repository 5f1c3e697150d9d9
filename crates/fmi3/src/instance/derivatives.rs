//! fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative and
//! fmi3GetOutputDerivatives over scalar and array variables. The unknowns
//! may be the arrays `span[i].w` and `span[i].wdot` (outputs) beside the
//! core's scalar unknowns; their elements are serialized as fmi3GetFloat64
//! gives them (upstream node first), so `nSeed` and `nSensitivity` count
//! elements. The knowns (inputs, continuous states) are all scalar
//! variables here. Every value is exact: the scalars from the core's
//! directional derivative, the arrays from the same direction through
//! `Model::span_profiles_jvp` (dual numbers), the adjoint one column per
//! known of the directional one.

use super::{Instance, Status, Target};
use r2r_core::model::SpanProfile;
use r2r_fmi2::instance::OK;
use r2r_interface::fmi3::ArrayKind;
use r2r_interface::{Binding, Causality, VarType, OUTPUT_DERIVATIVE_ORDER};

/// Where the values of one unknown come from.
#[derive(Clone, Copy)]
enum Source {
    /// The core's (a scalar output or state derivative).
    Core,
    /// Span `.0`'s profile `.1`.
    Profile(usize, ArrayKind),
}

/// Profile `kind` of `p`.
fn profile(p: &SpanProfile, kind: ArrayKind) -> &[f64] {
    match kind {
        ArrayKind::W => &p.w,
        ArrayKind::Wdot => &p.wdot,
        ArrayKind::X => &p.x,
    }
}

/// Why a variable is refused as an unknown of a derivative.
const NOT_AN_UNKNOWN: &str =
    "is not an unknown: the unknowns are the Float64 outputs (arrays included) and the state derivatives";

impl Instance {
    /// A variable's name for a message.
    fn name_of(&self, vr: u32) -> String {
        if let Some(v) = self.table().get(vr) {
            return v.name.clone();
        }
        if let Some(a) = self.layout.array(vr) {
            return a.name.clone();
        }
        if let Some(i) = self.layout.indicator(vr) {
            return i.name.clone();
        }
        if vr == r2r_interface::fmi3::TIME_VR {
            return "time".into();
        }
        format!("value reference {vr}")
    }

    /// The element counts of `vrs` (Float64 variables) and their sum, or
    /// the refusal: an unknown reference, another type, or `given`
    /// (`what`, e.g. "nSeed") not the sum.
    fn counted(
        &self,
        f: &str,
        vrs: &[u32],
        what: &str,
        given: usize,
        role: &str,
    ) -> Result<Vec<usize>, String> {
        let sizes = self.sizes(f, vrs, VarType::Real)?;
        let total: usize = sizes.iter().sum();
        if total != given {
            return Err(format!(
                "{f}: {what} = {given}, but the {role} hold {total} values (an array counts each of its elements)"
            ));
        }
        Ok(sizes)
    }

    /// The knowns are the core's (the inputs; in Model Exchange the
    /// states too), refused here so that the message names the call.
    fn check_knowns(&self, f: &str, knowns: &[u32]) -> Result<(), String> {
        let me = self.kind == crate::state_machine::Kind::ModelExchange;
        for &vr in knowns {
            let known = matches!(self.target(vr), Some(Target::Scalar))
                && self.table().get(vr).is_some_and(|v| {
                    v.causality == Causality::Input
                        || (me && matches!(v.binding, Binding::State(_)))
                });
            if !known {
                return Err(format!(
                    "{f}: {} is not a known: the knowns are the inputs{} (scalar variables)",
                    self.name_of(vr),
                    if me { " and the continuous states" } else { "" }
                ));
            }
        }
        Ok(())
    }

    /// Where each unknown's values come from; the arrays that are not
    /// outputs (`span[i].x`, fixed), time and the indicators are refused.
    fn sources(&self, f: &str, unknowns: &[u32], why: &str) -> Result<Vec<Source>, String> {
        unknowns
            .iter()
            .map(|&vr| match self.target(vr) {
                Some(Target::Scalar) => Ok(Source::Core),
                Some(Target::Array(span, kind)) if kind != ArrayKind::X => {
                    Ok(Source::Profile(span, kind))
                }
                _ => Err(format!("{f}: {} {why}", self.name_of(vr))),
            })
            .collect()
    }

    /// Writes the scalar values `core` (in order) and the arrays' elements
    /// from `profiles` into `out`, serialized as `sources` says.
    fn assemble(
        &self,
        f: &str,
        sources: &[Source],
        core: &[f64],
        profiles: &[SpanProfile],
        out: &mut [f64],
    ) -> Result<(), String> {
        let (mut at, mut next_core) = (0, core.iter());
        for s in sources {
            match *s {
                Source::Core => {
                    let Some(&x) = next_core.next() else {
                        return Err(format!("{f}: internal: missing scalar"));
                    };
                    out[at] = x;
                    at += 1;
                }
                Source::Profile(span, kind) => {
                    let Some(p) = profiles.get(span) else {
                        return Err(format!("{f}: internal: no span {span}"));
                    };
                    let values = profile(p, kind);
                    let Some(slot) = out.get_mut(at..at + values.len()) else {
                        return Err(format!("{f}: internal: {} values", values.len()));
                    };
                    slot.copy_from_slice(values);
                    at += values.len();
                }
            }
        }
        Ok(())
    }

    /// `sensitivity = J * seed` over the serialized unknowns and knowns.
    pub fn directional(
        &mut self,
        f: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Status {
        let checked = self
            .counted(f, knowns, "nSeed", seed.len(), "knowns")
            .and_then(|_| self.counted(f, unknowns, "nSensitivity", sensitivity.len(), "unknowns"))
            .and_then(|_| self.check_knowns(f, knowns))
            .and_then(|()| self.sources(f, unknowns, NOT_AN_UNKNOWN));
        let sources = match checked {
            Ok(s) => s,
            Err(m) => return self.error(&m),
        };
        self.directional_unchecked(f, unknowns, knowns, seed, &sources, sensitivity)
    }

    fn directional_unchecked(
        &mut self,
        f: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sources: &[Source],
        sensitivity: &mut [f64],
    ) -> Status {
        let scalars: Vec<u32> = unknowns
            .iter()
            .zip(sources)
            .filter(|(_, s)| matches!(s, Source::Core))
            .map(|(&vr, _)| vr)
            .collect();
        let mut core = vec![0.0; scalars.len()];
        if !scalars.is_empty() {
            let st = self
                .core
                .directional_derivative(&scalars, knowns, seed, &mut core)
                as Status;
            if st != OK as Status {
                return st;
            }
        }
        let profiles = if scalars.len() < unknowns.len() {
            match self.core.profiles_directional(knowns, seed) {
                Ok(p) => p,
                Err(s) => return s as Status,
            }
        } else {
            Vec::new()
        };
        match self.assemble(f, sources, &core, &profiles, sensitivity) {
            Ok(()) => OK as Status,
            Err(m) => self.error(&m),
        }
    }

    /// `sensitivity^T = seed^T * J`: one exact directional derivative per
    /// known (the Jacobian's column, every element of every unknown),
    /// weighted by the seed.
    pub fn adjoint(
        &mut self,
        f: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Status {
        let checked = self
            .counted(f, unknowns, "nSeed", seed.len(), "unknowns")
            .and_then(|_| self.counted(f, knowns, "nSensitivity", sensitivity.len(), "knowns"))
            .and_then(|_| self.check_knowns(f, knowns))
            .and_then(|()| self.sources(f, unknowns, NOT_AN_UNKNOWN));
        let sources = match checked {
            Ok(s) => s,
            Err(m) => return self.error(&m),
        };
        let mut column = vec![0.0; seed.len()];
        // The knowns are scalars (checked): element j is known j.
        for (j, &known) in knowns.iter().enumerate() {
            let st =
                self.directional_unchecked(f, unknowns, &[known], &[1.0], &sources, &mut column);
            if st != OK as Status {
                return st;
            }
            sensitivity[j] = column.iter().zip(seed).map(|(d, w)| d * w).sum();
        }
        OK as Status
    }

    /// The derivatives of order `orders[i]` of the outputs `vrs[i]`, arrays
    /// serialized, `values.len()` in all (Co-Simulation).
    pub fn output_derivatives(
        &mut self,
        f: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Status {
        let checked = self
            .counted(f, vrs, "nValues", values.len(), "value references")
            .and_then(|_| {
                self.sources(
                    f,
                    vrs,
                    "is not an output; derivatives are given for outputs only",
                )
            });
        let sources = match checked {
            Ok(s) => s,
            Err(m) => return self.error(&m),
        };
        let (mut scalars, mut scalar_orders) = (Vec::new(), Vec::new());
        for ((&vr, &order), s) in vrs.iter().zip(orders).zip(&sources) {
            match s {
                Source::Core => {
                    scalars.push(vr);
                    scalar_orders.push(order);
                }
                Source::Profile(..) if !(1..=OUTPUT_DERIVATIVE_ORDER).contains(&order) => {
                    return self.error(&format!(
                        "{f}: {}: derivative order {order} refused; this FMU gives order 1 only (maxOutputDerivativeOrder = {OUTPUT_DERIVATIVE_ORDER})",
                        self.name_of(vr)
                    ));
                }
                Source::Profile(..) => {}
            }
        }
        let mut core = vec![0.0; scalars.len()];
        if !scalars.is_empty() {
            let st = self
                .core
                .output_derivatives(&scalars, &scalar_orders, &mut core)
                as Status;
            if st != OK as Status {
                return st;
            }
        }
        let profiles = if scalars.len() < vrs.len() {
            match self.core.span_profile_rates() {
                Ok(p) => p,
                Err(s) => return s as Status,
            }
        } else {
            Vec::new()
        };
        match self.assemble(f, &sources, &core, &profiles, values) {
            Ok(()) => OK as Status,
            Err(m) => self.error(&m),
        }
    }
}
